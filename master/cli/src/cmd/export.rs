//! `cosim export`: write a system or a built-in benchmark system as a self-contained SSP.

use clap::Args;
use std::path::PathBuf;

#[derive(Args)]
pub struct ExportArgs {
    /// The system, or a built-in benchmark system name (see below; FMUs from the FMU folder).
    pub system: PathBuf,
    /// Built-in systems: the folder of packed FMUs (default: env COSIM_FMUS, else ./dist,
    /// else dist/ beside the executable or of the repository it was built in).
    #[arg(long)]
    pub fmus: Option<PathBuf>,
    /// Output .ssp file (or folder).
    #[arg(long)]
    pub out: PathBuf,
    /// With a built-in system name: write the folder --out as SystemStructure.ssd +
    /// resources/<instance>.ssv that reference the FMUs in dist/ (relative paths)
    /// instead of copying them (examples/benchmark/ssp/).
    #[arg(long)]
    pub ssd_only: bool,
    /// Built-in systems: coupling step h [s], the SSD's base step (not with --ssd-only, which
    /// writes the defaults).
    #[arg(long = "coupling-step", visible_alias = "step", default_value_t = cosim_studies::benchmark::systems::DEFAULT_COUPLING_STEP)]
    pub coupling_step: f64,
    /// Built-in systems: control step T [s] (the controller's dt_control), an integer
    /// multiple of the coupling step (not with --ssd-only).
    #[arg(long = "control-step", default_value_t = cosim_studies::benchmark::systems::DEFAULT_CONTROL_STEP)]
    pub control_step: f64,
    /// Built-in systems: devices per storey 1..20 (default: the benchmark's 25; not with
    /// --ssd-only).
    #[arg(long)]
    pub layout: Option<String>,
    /// Built-in systems: floors of the controller's accelerometers, comma separated
    /// (default: 2,4,…,20; not with --ssd-only).
    #[arg(long)]
    pub sensors: Option<String>,
    /// Built-in systems: factor on the frame's yield stresses (the building's fy_column and
    /// fy_beam; 1: the benchmark frame; not with --ssd-only). `cosim benchmark` of the file
    /// then needs --normalisers of that frame, e.g. the normalisers.csv of `cosim benchmark
    /// uncontrolled --yield-scale S`.
    #[arg(long = "yield-scale", default_value_t = 1.0, value_name = "S")]
    pub yield_scale: f64,
}

/// Export the system (a file, or a built-in benchmark system name).
pub fn run(a: ExportArgs) -> Result<(), String> {
    if a.ssd_only {
        let d = cosim_studies::benchmark::systems::Steps::default();
        if a.coupling_step != d.coupling || a.control_step != d.control {
            return Err(
                "--ssd-only writes the default coupling and control steps (0.005 s); \
                 --coupling-step / --control-step need the self-contained export (without --ssd-only)"
                    .into(),
            );
        }
        if a.layout.is_some() || a.sensors.is_some() || a.yield_scale != 1.0 {
            return Err(
                "--ssd-only writes the benchmark's layout, accelerometers and frame; --layout \
                 / --sensors / --yield-scale need the self-contained export (without \
                 --ssd-only)"
                    .into(),
            );
        }
        return cosim_studies::benchmark::export::export_cli(&a.system, a.fmus.as_deref(), &a.out);
    }
    // a built-in benchmark system name (coc, active, passive-on, …; FMUs from dist/)
    let builtin = a
        .system
        .to_str()
        .filter(|_| !a.system.exists())
        .and_then(cosim_studies::benchmark::monitored::Builtin::parse);
    let spec = match builtin {
        Some(v) => {
            let dist = cosim_master::io::locate::fmus(a.fmus.as_deref())?;
            eprintln!("FMUs: {dist}");
            let steps =
                cosim_studies::benchmark::systems::Steps::new(a.coupling_step, a.control_step)?;
            let layout = match &a.layout {
                Some(l) => cosim_studies::benchmark::systems::parse_layout(l)
                    .map_err(|e| format!("--layout: {e}"))?,
                None => cosim_studies::benchmark::systems::DEFAULT_LAYOUT,
            };
            let sensors = a
                .sensors
                .as_deref()
                .map(cosim_studies::benchmark::systems::parse_sensors)
                .transpose()?;
            let mut spec = cosim_studies::benchmark::export::builtin_spec_placed(
                &v.name(),
                &dist.path,
                steps,
                &layout,
                sensors.as_ref(),
            )?;
            if let Some(x) =
                cosim_studies::benchmark::systems::yield_scale_option(a.yield_scale, false)?
            {
                cosim_studies::benchmark::systems::set_yield_scale(&mut spec, x)?;
            }
            spec
        }
        None if a.layout.is_some() || a.sensors.is_some() || a.yield_scale != 1.0 => {
            return Err(format!(
                "--layout / --sensors / --yield-scale apply to the built-in systems; {} is a \
                 system file",
                a.system.display()
            ))
        }
        None => cosim_master::ssp::read(&a.system)?.spec,
    };
    let p = cosim_master::ssp::write_ssp(&spec, &a.out)?;
    super::say(format_args!("wrote {}", p.display()))?;
    Ok(())
}
