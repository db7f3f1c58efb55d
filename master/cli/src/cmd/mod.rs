//! One module per `cosim` command: its clap arguments and the function that runs it.

pub mod accuracy;
pub mod bench;
pub mod benchmark;
pub mod demo;
pub mod design;
pub mod export;
pub mod lqg_weights;
pub mod monitor;
pub mod pack;
pub mod place;
pub mod run;
pub mod tsk;
pub mod validate;

use std::path::PathBuf;

/// A comma-separated list of numbers (`--steps 0.005,0.001`), empty entries skipped; a bad
/// entry names its option (`what`, without the dashes).
pub(crate) fn number_list<T: std::str::FromStr>(s: &str, what: &str) -> Result<Vec<T>, String> {
    s.split(',')
        .filter(|x| !x.trim().is_empty())
        .map(|x| {
            x.trim()
                .parse::<T>()
                .map_err(|_| format!("--{what}: {x:?} is not a number"))
        })
        .collect()
}

/// The settings of the iterated Gauss–Seidel exchange (`--algorithm iterated-gauss-seidel`).
#[derive(clap::Args, Debug, Clone, Default)]
pub struct IterationArgs {
    /// Iterated exchange: relative tolerance of the coupling variables (of each one's largest
    /// magnitude in the run so far; default 1e-3).
    #[arg(long)]
    pub coupling_tolerance: Option<f64>,
    /// Iterated exchange: absolute tolerance of the coupling variables, in their own units
    /// (default 1e-9).
    #[arg(long)]
    pub coupling_abs_tolerance: Option<f64>,
    /// Iterated exchange: the most Gauss–Seidel sweeps per step (default 8); a step not
    /// converged then is kept and counted in a warning.
    #[arg(long)]
    pub max_iterations: Option<u32>,
}

impl IterationArgs {
    /// As the master library's options.
    pub fn options(&self) -> cosim_master::algorithm::IterationOptions {
        cosim_master::algorithm::IterationOptions {
            rel_tol: self.coupling_tolerance,
            abs_tol: self.coupling_abs_tolerance,
            max_iterations: self.max_iterations,
        }
    }
}

/// Print `line` on the standard output. A reader that closed the pipe early (`cosim validate
/// … | head`) is no error: the rest of the output is dropped quietly (never a panic).
pub fn say(line: impl std::fmt::Display) -> Result<(), String> {
    use std::io::Write;
    match writeln!(std::io::stdout().lock(), "{line}") {
        Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => {
            Err(format!("writing to the standard output: {e}"))
        }
        _ => Ok(()),
    }
}

/// This run's command line for a "Made by" line of a results file, with the machine's paths
/// left out: the values of the path options become placeholders (`--records DIR` unless
/// `synthetic`, `--normalisers FILE`, `--fmus DIR`, `--out OUT` when absolute), so a committed
/// table names the command, not the folder it ran in.
pub fn made_by_command() -> String {
    command_line_without_paths(std::env::args().skip(1))
}

fn command_line_without_paths(args: impl Iterator<Item = String>) -> String {
    let placeholder = |opt: &str, value: &str| -> Option<&'static str> {
        match opt {
            "--records" if value != "synthetic" => Some("DIR"),
            "--normalisers" => Some("FILE"),
            "--fmus" => Some("DIR"),
            "--out" if std::path::Path::new(value).is_absolute() => Some("OUT"),
            _ => None,
        }
    };
    let mut out: Vec<String> = Vec::new();
    let mut pending: Option<String> = None;
    for a in args {
        if let Some(opt) = pending.take() {
            out.push(placeholder(&opt, &a).map_or(a, str::to_string));
            continue;
        }
        if let Some((opt, value)) = a.split_once('=').filter(|(o, _)| o.starts_with("--")) {
            out.push(match placeholder(opt, value) {
                Some(p) => format!("{opt}={p}"),
                None => a.clone(),
            });
            continue;
        }
        if matches!(
            a.as_str(),
            "--records" | "--normalisers" | "--fmus" | "--out"
        ) {
            pending = Some(a.clone());
        }
        out.push(a);
    }
    out.join(" ")
}

/// `--fmu FILE`, else `NAME` in the FMU folder ([`cosim_master::io::locate::fmus`]).
fn fmu_or_default(fmu: Option<PathBuf>, name: &str) -> Result<PathBuf, String> {
    use cosim_master::io::locate;
    match fmu {
        Some(f) => Ok(f),
        None => {
            let dir = locate::fmus(None)?;
            locate::require(&dir, &[name])?;
            eprintln!("fmu: {}", dir.path.join(name).display());
            Ok(dir.path.join(name))
        }
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn made_by_lines_hold_no_machine_path() {
        // absolute paths made at run time (none of this machine in the source)
        let abs = |name: &str| std::env::temp_dir().join(name).display().to_string();
        let args = [
            "lqg-weights".to_string(),
            "--records".into(),
            abs("records"),
            format!("--normalisers={}", abs("n.csv")),
            "--fmus".into(),
            "dist".into(),
            "--out".into(),
            abs("o"),
            "--q".into(),
            "3e9".into(),
        ];
        assert_eq!(
            super::command_line_without_paths(args.into_iter()),
            "lqg-weights --records DIR --normalisers=FILE --fmus DIR --out OUT --q 3e9"
        );
        let rel = ["accuracy", "--records", "synthetic", "--out", "results/x"];
        assert_eq!(
            super::command_line_without_paths(rel.iter().map(|s| s.to_string())),
            "accuracy --records synthetic --out results/x"
        );
    }
}
