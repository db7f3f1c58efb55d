//! Where the benchmark finds its ground-motion records and its uncontrolled normalisers, in
//! the order of [`cosim_master::io::locate`]:
//!
//! 1. the command-line flag (`--records DIR|synthetic`, `--normalisers FILE`);
//! 2. the environment variable ([`RECORDS_ENV`], [`NORMALISERS_ENV`]);
//! 3. normalisers only: the working directory's `results/uncontrolled/normalisers.csv`;
//! 4. normalisers only: the executable's layout (the repository a cargo-built `cosim` lives
//!    in).
//!
//! Records are not searched for: without a flag or variable the embedded, seeded synthetic
//! motion of the `ground_motion` FMU is used.

use cosim_master::io::locate::{env, search, Found};
use std::path::{Path, PathBuf};

/// Environment variable: the records folder, or `synthetic`.
pub const RECORDS_ENV: &str = "COSIM_RECORDS";
/// Environment variable: the normalisers file.
pub const NORMALISERS_ENV: &str = "COSIM_NORMALISERS";

/// The records of a run: a folder, or the embedded synthetic motion.
#[derive(Debug, Clone, PartialEq)]
pub enum Records {
    /// The seeded synthetic motion of the `ground_motion` FMU; `from` says why.
    Synthetic {
        /// `--records synthetic`, `COSIM_RECORDS`, or `default`.
        from: String,
    },
    /// A folder of record files.
    Folder(Found),
}

impl std::fmt::Display for Records {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Records::Synthetic { from } => write!(
                f,
                "the seeded synthetic motion of the ground_motion FMU (from {from})"
            ),
            Records::Folder(d) => d.fmt(f),
        }
    }
}

/// `--records DIR|synthetic`, else [`RECORDS_ENV`], else the synthetic motion.
pub fn records(flag: Option<&str>) -> Result<Records, String> {
    let (value, from) = match (flag, env(RECORDS_ENV)) {
        (Some(f), _) => (f.to_string(), "--records"),
        (None, Some(v)) => (v, RECORDS_ENV),
        (None, None) => {
            return Ok(Records::Synthetic {
                from: "default; --records DIR for a records folder".into(),
            })
        }
    };
    if value.trim().eq_ignore_ascii_case("synthetic") {
        return Ok(Records::Synthetic { from: from.into() });
    }
    let p = PathBuf::from(&value);
    if !p.is_dir() {
        let sep = if from == "--records" { " " } else { "=" };
        return Err(format!(
            "{from}{sep}{value}: not a folder (give a folder of record files, or `synthetic`)"
        ));
    }
    Ok(Records::Folder(Found {
        path: p,
        from: from.into(),
    }))
}

/// The normalisers file (steps 1–4 with `results/uncontrolled/normalisers.csv`), or None.
pub fn normalisers(flag: Option<&Path>) -> Result<Option<Found>, String> {
    Ok(search(
        flag,
        "--normalisers",
        NORMALISERS_ENV,
        "results/uncontrolled/normalisers.csv",
        false,
    )?
    .ok())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_flag_naming_nothing_is_an_error() {
        let e = records(Some("/nonexistent/records")).unwrap_err();
        assert!(e.contains("not a folder") && e.contains("synthetic"), "{e}");
        let e = normalisers(Some(Path::new("/nonexistent/n.csv"))).unwrap_err();
        assert!(e.contains("--normalisers"), "{e}");
    }

    #[test]
    fn synthetic_by_name() {
        assert_eq!(
            records(Some("synthetic")).unwrap(),
            Records::Synthetic {
                from: "--records".into()
            }
        );
    }
}
