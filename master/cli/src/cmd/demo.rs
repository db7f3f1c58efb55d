//! `cosim demo`: the damper loops and the semi-active benchmark study.

use clap::Args;
use std::path::PathBuf;

#[derive(Args)]
pub struct DemoArgs {
    /// Which demo: mr-damper or semi-active.
    pub name: String,
    /// mr-damper: the .fmu (default: mr_damper.fmu of the FMU folder); semi-active: the
    /// FMUs of its folder are used.
    #[arg(long)]
    pub fmu: Option<PathBuf>,
    /// semi-active: folder of the packed FMUs (see the order above).
    #[arg(long)]
    pub fmus: Option<PathBuf>,
    /// Output folder (default out/damper-demo or out/semi-active).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// semi-active: folder of the benchmark records, or `synthetic` (default: COSIM_RECORDS,
    /// else the synthetic motion).
    #[arg(long, value_name = "DIR|synthetic")]
    pub records: Option<String>,
    /// semi-active: cases run in parallel.
    #[arg(long, default_value_t = 2)]
    pub jobs: usize,
    /// semi-active: coupling step h [s] (the master's communication step).
    #[arg(long = "coupling-step", visible_alias = "step", default_value_t = cosim_studies::benchmark::systems::DEFAULT_COUPLING_STEP)]
    pub coupling_step: f64,
    /// semi-active: control step T [s] (the controller's sampling period), an integer
    /// multiple of the coupling step.
    #[arg(long = "control-step", default_value_t = cosim_studies::benchmark::systems::DEFAULT_CONTROL_STEP)]
    pub control_step: f64,
    /// semi-active: devices per storey 1..20 (default: the benchmark's 25), e.g. a layout
    /// of a `cosim place` front.
    #[arg(long)]
    pub layout: Option<String>,
    /// semi-active: floors of the controller's accelerometers, comma separated (default:
    /// 2,4,…,20), e.g. 4,8,12,16,20 (the placement campaigns').
    #[arg(long)]
    pub sensors: Option<String>,
    /// semi-active: factor on the frame's yield stresses (1: the benchmark frame; 1.4: the
    /// frame whose uncontrolled responses match the thesis's uncontrolled table).
    #[arg(long = "yield-scale", default_value_t = 1.0, value_name = "S")]
    pub yield_scale: f64,
}

/// Run the demo named `a.name`.
pub fn run(a: DemoArgs) -> Result<(), String> {
    match a.name.as_str() {
        "mr-damper" => {
            let out = a.out.unwrap_or_else(|| "out/damper-demo".into());
            let fmu = super::fmu_or_default(a.fmu, "mr_damper.fmu")?;
            cosim_studies::demo::mr_damper(&fmu, &out)
        }
        "semi-active" => {
            let out = a.out.unwrap_or_else(|| "out/semi-active".into());
            let dir = a.fmus.or_else(|| {
                a.fmu.map(|f| {
                    f.parent()
                        .filter(|p| !p.as_os_str().is_empty())
                        .map_or_else(|| PathBuf::from("."), PathBuf::from)
                })
            });
            let steps =
                cosim_studies::benchmark::systems::Steps::new(a.coupling_step, a.control_step)?;
            let system = cosim_studies::benchmark::DemoSystem {
                layout: a.layout,
                sensors: a.sensors,
                yield_scale: a.yield_scale,
            };
            let files = cosim_studies::benchmark::semi_active_demo(
                a.records, &out, dir, a.jobs, steps, system,
            )?;
            for f in files {
                super::say(format_args!("wrote {}", f.display()))?;
            }
            Ok(())
        }
        other => Err(format!(
            "unknown demo {other}; known: mr-damper, semi-active"
        )),
    }
}
