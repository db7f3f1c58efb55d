//! Where a command finds its inputs — the folder of packed FMUs here, and through [`search`]
//! any other file or folder (the studies' records and normalisers) — in one order for every
//! command, decided at run time (no path is fixed when `cosim` is built):
//!
//! 1. the command-line flag (`--fmus DIR`);
//! 2. the environment variable ([`FMUS_ENV`]);
//! 3. the working directory: `./dist`;
//! 4. the executable's layout: `dist/` beside the `cosim` executable, or, for an executable
//!    built by cargo (`<repository>/target/<profile>/cosim`), the repository's `dist/`.
//!
//! A flag or variable that names a missing folder is an error (never a silent fallback).
//! [`Found`] says where a path came from; the commands print it.

use crate::error::{Error, Result};
use std::path::{Path, PathBuf};

/// Environment variable: the folder of packed FMUs.
pub const FMUS_ENV: &str = "COSIM_FMUS";

/// A path and the source it came from (`--fmus`, `COSIM_FMUS`, `working directory`, …).
#[derive(Debug, Clone, PartialEq)]
pub struct Found {
    /// The path.
    pub path: PathBuf,
    /// Where it came from.
    pub from: String,
}

impl std::fmt::Display for Found {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{} (from {})", self.path.display(), self.from)
    }
}

/// The repository a cargo-built executable lives in: the parent of the nearest `target`
/// folder above it that sits beside a `Cargo.toml` (None for an installed executable).
pub fn build_repository() -> Option<PathBuf> {
    let exe = std::env::current_exe().ok()?;
    let exe = exe.canonicalize().unwrap_or(exe);
    exe.ancestors()
        .skip(1)
        .find(|a| a.file_name().is_some_and(|n| n == "target"))
        .and_then(Path::parent)
        .filter(|r| r.join("Cargo.toml").is_file())
        .map(Path::to_path_buf)
}

/// The candidates of step 4 for `rel` (e.g. `dist`), with their descriptions.
fn executable_layout(rel: &str) -> Vec<(PathBuf, String)> {
    let mut out = Vec::new();
    if let Some(dir) = std::env::current_exe()
        .ok()
        .and_then(|e| e.parent().map(Path::to_path_buf))
    {
        out.push((dir.join(rel), "beside the cosim executable".to_string()));
    }
    if let Some(r) = build_repository() {
        out.push((
            r.join(rel),
            "the repository the cosim executable was built in".to_string(),
        ));
    }
    out
}

/// The value of the environment variable `name`, None when unset or blank.
pub fn env(name: &str) -> Option<String> {
    std::env::var(name).ok().filter(|v| !v.trim().is_empty())
}

/// Steps 1–4 for a folder (`dir`) or file; `rel` is the working-directory / layout path.
/// `Ok(Err(tried))` when nothing is found; the error of a flag or variable naming nothing.
pub fn search(
    flag: Option<&Path>,
    flag_name: &str,
    env_name: &str,
    rel: &str,
    dir: bool,
) -> Result<Result<Found, Vec<PathBuf>>> {
    let ok = |p: &Path| if dir { p.is_dir() } else { p.is_file() };
    let kind = if dir { "folder" } else { "file" };
    if let Some(p) = flag {
        return match ok(p) {
            true => Ok(Ok(Found {
                path: p.to_path_buf(),
                from: flag_name.to_string(),
            })),
            false => Err(Error::config(format!(
                "{flag_name} {}: not a {kind}",
                p.display()
            ))),
        };
    }
    if let Some(v) = env(env_name) {
        let p = PathBuf::from(&v);
        return match ok(&p) {
            true => Ok(Ok(Found {
                path: p,
                from: env_name.to_string(),
            })),
            false => Err(Error::config(format!("{env_name}={v}: not a {kind}"))),
        };
    }
    let mut tried = vec![(PathBuf::from(rel), "the working directory".to_string())];
    tried.extend(executable_layout(rel));
    for (p, from) in &tried {
        if ok(p) {
            return Ok(Ok(Found {
                path: p.clone(),
                from: from.clone(),
            }));
        }
    }
    Ok(Err(tried.into_iter().map(|(p, _)| p).collect()))
}

/// The paths, absolute, comma-separated (for "looked in …" messages).
pub fn shown(paths: &[PathBuf]) -> String {
    paths
        .iter()
        .map(|p| {
            std::path::absolute(p)
                .unwrap_or(p.clone())
                .display()
                .to_string()
        })
        .collect::<Vec<_>>()
        .join(", ")
}

/// The folder of packed FMUs (steps 1–4 with `dist`); the error says how to give one.
pub fn fmus(flag: Option<&Path>) -> Result<Found> {
    search(flag, "--fmus", FMUS_ENV, "dist", true)?.map_err(|tried| {
        Error::config(format!(
            "no folder of packed FMUs: give --fmus DIR or set {FMUS_ENV}=DIR \
             (`cosim pack --out DIR` makes one); looked in {}",
            shown(&tried)
        ))
    })
}

/// Check that every one of `files` is in the folder `dir`; one error lists the missing.
pub fn require(dir: &Found, files: &[&str]) -> Result<()> {
    let missing: Vec<&str> = files
        .iter()
        .copied()
        .filter(|f| !dir.path.join(f).is_file())
        .collect();
    match missing.as_slice() {
        [] => Ok(()),
        m => Err(Error::config(format!(
            "{} has no {}{}",
            dir,
            m.join(", "),
            if dir.from == "--fmus" {
                String::new()
            } else {
                " (give the folder of packed FMUs with --fmus DIR)".to_string()
            }
        ))),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_flag_naming_nothing_is_an_error() {
        let e = fmus(Some(Path::new("/nonexistent/dist")))
            .unwrap_err()
            .to_string();
        assert!(e.contains("--fmus /nonexistent/dist: not a folder"), "{e}");
    }

    #[test]
    fn flag_sources() {
        let d = std::env::temp_dir();
        let f = fmus(Some(&d)).unwrap();
        assert_eq!((f.path, f.from.as_str()), (d.clone(), "--fmus"));
        let missing = require(
            &Found {
                path: d,
                from: "--fmus".into(),
            },
            &["surely_not_here.fmu"],
        )
        .unwrap_err()
        .to_string();
        assert!(missing.contains("surely_not_here.fmu"), "{missing}");
    }
}
