//! `cosim bench`: the master's overhead per step against bare DoStep calls.

use clap::Args;
use std::path::PathBuf;

#[derive(Args)]
pub struct BenchArgs {
    /// The .fmu (default: mr_damper.fmu of the FMU folder: COSIM_FMUS, else ./dist, else
    /// dist/ of the executable's layout).
    #[arg(long)]
    pub fmu: Option<PathBuf>,
    /// Steps per measurement.
    #[arg(long, default_value_t = 200_000)]
    pub steps: u64,
}

/// Measure and print the overhead.
pub fn run(a: BenchArgs) -> Result<(), String> {
    let fmu = super::fmu_or_default(a.fmu, "mr_damper.fmu")?;
    let r = cosim_studies::bench::master_overhead(&fmu, a.steps)?;
    super::say(format_args!("{r}"))?;
    Ok(())
}
