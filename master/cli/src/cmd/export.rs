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
            cosim_studies::benchmark::export::builtin_spec_steps(&v.name(), &dist.path, steps)?
        }
        None => cosim_master::ssp::read(&a.system)?.spec,
    };
    let p = cosim_master::ssp::write_ssp(&spec, &a.out)?;
    super::say(format_args!("wrote {}", p.display()))?;
    Ok(())
}
