//! `cosim validate`: list the problems of FMUs, model descriptions and systems.

use clap::Args;
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Args)]
pub struct ValidateArgs {
    /// .fmu archives, .xml files, or systems.
    #[arg(required = true)]
    pub files: Vec<PathBuf>,
}

/// Print each file's problems; exit 1 if any file has one.
pub fn run(a: ValidateArgs) -> Result<ExitCode, String> {
    let mut bad = 0;
    for f in &a.files {
        let problems: Vec<String> = if cosim_master::system::cli::is_system(f) {
            cosim_master::ssp::validate(f)
                .iter()
                .map(ToString::to_string)
                .collect()
        } else {
            cosim_master::validate::validate_path(f)
                .iter()
                .map(ToString::to_string)
                .collect()
        };
        if problems.is_empty() {
            super::say(format_args!("{}: no problems found", f.display()))?;
        } else {
            bad += 1;
            super::say(format_args!(
                "{}: {} problem(s)",
                f.display(),
                problems.len()
            ))?;
            for p in problems {
                super::say(format_args!("  {p}"))?;
            }
        }
    }
    Ok(if bad == 0 {
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    })
}
