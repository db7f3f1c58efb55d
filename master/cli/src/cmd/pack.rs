//! `cosim pack`: pack the workspace's FMUs and validate them.

use clap::Args;
use std::path::PathBuf;

#[derive(Args)]
pub struct PackArgs {
    /// Output folder.
    #[arg(long)]
    pub out: PathBuf,
    /// Cargo profile folder of the binaries.
    #[arg(long, default_value = "release")]
    pub profile: String,
    /// Workspace root (default: the repository the cosim executable was built in, found
    /// from its path at run time, else the working directory).
    #[arg(long)]
    pub workspace: Option<PathBuf>,
    /// Pack only this model identifier.
    #[arg(long)]
    pub only: Option<String>,
}

/// Pack every FMU of the workspace ([`crate::fmus::FMUS`]), or `--only` one, into `--out`.
pub fn run(a: PackArgs) -> Result<(), String> {
    let o = cosim_master::pack::PackOptions::new(a.out, &a.profile, a.workspace);
    for f in cosim_master::pack::pack_all(crate::fmus::FMUS, &o, a.only.as_deref())? {
        super::say(format_args!("packed and validated {}", f.display()))?;
    }
    Ok(())
}
