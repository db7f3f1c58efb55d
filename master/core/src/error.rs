//! The master's one error type, [`Error`]: every fallible function of this crate returns
//! [`Result<T>`](Result). Each variant keeps what a user (or a program) needs to act on the
//! failure as data — the instance, the FMI function, the `fmi2Status`, the FMU's last logged
//! message and the communication time for a failed FMU call ([`FmuError`]); the file and line
//! for modelDescription.xml, SSD and SSV problems; the archive for unsafe or missing entries;
//! the path for I/O — and its `Display` is the message the `cosim` command line prints.
//! Text is made only at the edges (the command line, the studies): `String::from(error)` or
//! `error.to_string()`.
//!
//! [`Error::Context`] puts a prefix in front of another error (`initialisation: …`,
//! `instance gm: dist/gm.fmu: …`) without losing it: [`Error::root`] is the error under every
//! prefix.

use crate::archive::ArchiveError;
use crate::model_description::ParseError;
use crate::ssp::SspError;
use fmi2_export::ffi::{fmi2Status, status_short_name};
use std::fmt;
use std::path::{Path, PathBuf};

/// The result of the master's fallible functions.
pub type Result<T, E = Error> = std::result::Result<T, E>;

/// An fmi2 call that returned Error, Fatal, Discard or Pending.
#[derive(Debug, Clone, PartialEq)]
pub struct FmuError {
    /// Instance name.
    pub instance: String,
    /// The fmi2 function (e.g. "fmi2DoStep").
    pub function: &'static str,
    /// The returned `fmi2Status`.
    pub status: fmi2Status,
    /// The FMU's last logged Warning-or-worse message, if any.
    pub last_message: Option<String>,
    /// The communication point of a failed `fmi2DoStep` (its `currentCommunicationPoint`).
    pub time: Option<f64>,
}

impl FmuError {
    /// The FMU's reason: its last logged message without the `fmi2Xxx: ` prefix that
    /// exporters (ours included) put in front.
    pub fn reason(&self) -> Option<&str> {
        let m = self.last_message.as_deref()?;
        Some(match m.split_once(": ") {
            Some((f, rest)) if f.starts_with("fmi2") && !f.contains(' ') => rest,
            _ => m,
        })
    }
}

/// `instance: the FMU's reason (fmi2Xxx returned fmi2Error)`: the reason first, the call
/// after it; without a logged message, `instance: fmi2Xxx returned fmi2Error`. A failed
/// `fmi2DoStep` names its time: `(fmi2DoStep at t = 0.5 s returned fmi2Error)`.
impl fmt::Display for FmuError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let s = status_short_name(self.status);
        let at = self
            .time
            .map(|t| format!(" at t = {t} s"))
            .unwrap_or_default();
        match self.reason() {
            Some(m) => write!(
                f,
                "{}: {m} ({}{at} returned fmi2{s})",
                self.instance, self.function
            ),
            None => write!(
                f,
                "{}: {}{at} returned fmi2{s}",
                self.instance, self.function
            ),
        }
    }
}

impl std::error::Error for FmuError {}

/// Why a master operation failed.
#[derive(Debug)]
#[non_exhaustive]
pub enum Error {
    /// An fmi2 call of an instance failed.
    Fmu(FmuError),
    /// `fmi2Instantiate` returned NULL.
    Instantiate {
        /// The instance name.
        instance: String,
        /// The FMU's last logged Warning-or-worse message, if any.
        last_message: Option<String>,
    },
    /// An FMU's shared library cannot be loaded, or lacks fmi2 functions.
    Binary {
        /// The shared library.
        path: PathBuf,
        /// What is wrong.
        message: String,
    },
    /// A modelDescription.xml that is not well-formed or not valid FMI 2.0 (the lines are in
    /// `source`: [`Error::line`]).
    ModelDescription {
        /// The file (inside an `.fmu`: `archive.fmu/modelDescription.xml`).
        file: PathBuf,
        /// The parse error, with its line(s).
        source: ParseError,
    },
    /// A problem in an SSD or SSV file, with its file, line and element.
    Ssp(SspError),
    /// A zip archive (FMU or SSP) that cannot be read or unpacked safely, or lacks an entry.
    Archive {
        /// The archive.
        archive: PathBuf,
        /// What is wrong (an unsafe entry names it).
        source: ArchiveError,
    },
    /// Reading or writing a file failed.
    Io {
        /// The file or folder, when there is one.
        path: Option<PathBuf>,
        /// What was being done (`cannot read`, `cannot create`, …; empty: nothing to add).
        action: &'static str,
        /// The I/O error.
        source: std::io::Error,
    },
    /// A table of inputs (CSV) that cannot be read.
    InputTable {
        /// The 1-based line, when the problem is in one.
        line: Option<usize>,
        /// What is wrong.
        message: String,
    },
    /// Gauss–Seidel refused a cycle of direct feedthrough between connected variables.
    AlgebraicLoop {
        /// The variables around the cycle (`instance.variable`), the first repeated last.
        cycle: Vec<String>,
    },
    /// The system, a name, a value or an option is not usable (the message says which).
    Config(String),
    /// `context` put in front of `source` (`initialisation: `, `instance gm: `).
    Context {
        /// The prefix, with its separator.
        context: String,
        /// The error it explains.
        source: Box<Error>,
    },
}

impl Error {
    /// A configuration error.
    pub fn config(message: impl Into<String>) -> Error {
        Error::Config(message.into())
    }

    /// An I/O error about `path`, shown as `action path: source` (`path: source` when
    /// `action` is empty).
    pub fn io(action: &'static str, path: &Path, source: std::io::Error) -> Error {
        Error::Io {
            path: Some(path.to_path_buf()),
            action,
            source,
        }
    }

    /// This error with `context` (its separator included) in front.
    pub fn context(self, context: impl Into<String>) -> Error {
        Error::Context {
            context: context.into(),
            source: Box::new(self),
        }
    }

    /// The error under every [`Error::Context`].
    pub fn root(&self) -> &Error {
        match self {
            Error::Context { source, .. } => source.root(),
            e => e,
        }
    }

    /// The failed FMU call, if that is what this is.
    pub fn fmu(&self) -> Option<&FmuError> {
        match self.root() {
            Error::Fmu(e) => Some(e),
            _ => None,
        }
    }

    /// The file a modelDescription, SSD/SSV, archive or I/O error is about.
    pub fn file(&self) -> Option<&Path> {
        match self.root() {
            Error::ModelDescription { file, .. } => Some(file),
            Error::Ssp(e) => Some(&e.file),
            Error::Archive { archive, .. } => Some(archive),
            Error::Io { path, .. } => path.as_deref(),
            Error::Binary { path, .. } => Some(path),
            _ => None,
        }
    }

    /// The 1-based line of a modelDescription (its first problem), SSD/SSV or input-table
    /// error.
    pub fn line(&self) -> Option<usize> {
        match self.root() {
            Error::ModelDescription { source, .. } => match source {
                ParseError::Xml(x) => Some(x.line),
                ParseError::Schema(p) => p.iter().find_map(|p| p.line),
            },
            Error::Ssp(e) => e.line,
            Error::InputTable { line, .. } => *line,
            _ => None,
        }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::Fmu(e) => e.fmt(f),
            Error::Instantiate {
                instance,
                last_message,
            } => {
                write!(f, "fmi2Instantiate of {instance} returned NULL")?;
                match last_message {
                    Some(m) => write!(f, " ({m})"),
                    None => Ok(()),
                }
            }
            Error::Binary { message, .. } => f.write_str(message),
            Error::ModelDescription { source, .. } => source.fmt(f),
            Error::Ssp(e) => e.fmt(f),
            Error::Archive { source, .. } => source.fmt(f),
            Error::Io {
                path,
                action,
                source,
            } => match (path, action.is_empty()) {
                (Some(p), true) => write!(f, "{}: {source}", p.display()),
                (Some(p), false) => write!(f, "{action} {}: {source}", p.display()),
                (None, true) => source.fmt(f),
                (None, false) => write!(f, "{action}: {source}"),
            },
            Error::AlgebraicLoop { cycle } => write!(
                f,
                "algebraic loop (Gauss–Seidel needs an acyclic direct-feedthrough graph; use \
                 --algorithm jacobi): {}",
                cycle.join(" → ")
            ),
            Error::InputTable { line, message } => match line {
                Some(l) => write!(f, "input CSV line {l}: {message}"),
                None => f.write_str(message),
            },
            Error::Config(m) => f.write_str(m),
            Error::Context { context, source } => write!(f, "{context}{source}"),
        }
    }
}

impl std::error::Error for Error {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            Error::Fmu(e) => Some(e),
            Error::ModelDescription { source, .. } => Some(source),
            Error::Ssp(e) => Some(e),
            Error::Archive { source, .. } => Some(source),
            Error::Io { source, .. } => Some(source),
            Error::Context { source, .. } => Some(source.as_ref()),
            _ => None,
        }
    }
}

impl From<FmuError> for Error {
    fn from(e: FmuError) -> Self {
        Error::Fmu(e)
    }
}

/// An I/O error without a path (a stream: the standard output, a pipe).
impl From<std::io::Error> for Error {
    fn from(source: std::io::Error) -> Self {
        Error::Io {
            path: None,
            action: "",
            source,
        }
    }
}

impl From<SspError> for Error {
    fn from(e: SspError) -> Self {
        Error::Ssp(e)
    }
}

/// The message, for callers that report errors as text (the command line, the studies).
impl From<Error> for String {
    fn from(e: Error) -> String {
        e.to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use fmi2_export::ffi::{fmi2Discard, fmi2Error};

    fn failed(status: fmi2Status, last: Option<&str>, time: Option<f64>) -> FmuError {
        FmuError {
            instance: "gm".into(),
            function: "fmi2DoStep",
            status,
            last_message: last.map(Into::into),
            time,
        }
    }

    #[test]
    fn the_reason_comes_first_without_the_exporters_prefix() {
        let e = failed(fmi2Error, Some("fmi2DoStep: record ended"), None);
        assert_eq!(e.reason(), Some("record ended"));
        assert_eq!(
            e.to_string(),
            "gm: record ended (fmi2DoStep returned fmi2Error)"
        );
        let e = failed(fmi2Discard, None, Some(0.25));
        assert_eq!(
            e.to_string(),
            "gm: fmi2DoStep at t = 0.25 s returned fmi2Discard"
        );
    }

    #[test]
    fn contexts_keep_the_error_underneath() {
        let e = Error::from(failed(fmi2Error, Some("bad"), Some(1.0)))
            .context("initialisation: ")
            .context("system s: ");
        assert_eq!(
            e.to_string(),
            "system s: initialisation: gm: bad (fmi2DoStep at t = 1 s returned fmi2Error)"
        );
        let f = e.fmu().expect("an FMU error");
        assert_eq!((f.instance.as_str(), f.status), ("gm", fmi2Error));
        assert_eq!(f.last_message.as_deref(), Some("bad"));
        assert!(std::error::Error::source(&e).is_some());
    }

    #[test]
    fn ssp_errors_keep_file_and_line() {
        let e = Error::from(SspError {
            file: PathBuf::from("sys/SystemStructure.ssd"),
            line: Some(12),
            element: Some("Connection".into()),
            message: "unknown".into(),
        })
        .context("run: ");
        assert_eq!(e.file(), Some(Path::new("sys/SystemStructure.ssd")));
        assert_eq!(e.line(), Some(12));
        assert_eq!(
            String::from(e),
            "run: sys/SystemStructure.ssd:12: <Connection>: unknown"
        );
    }

    #[test]
    fn model_description_errors_keep_the_line() {
        let text = "<?xml version=\"1.0\"?>\n<fmiModelDescription\n  fmiVersion=\"2.0\">\n<x>";
        let source = crate::model_description::ModelDescription::parse(text).unwrap_err();
        let e = Error::ModelDescription {
            file: PathBuf::from("a.fmu/modelDescription.xml"),
            source,
        };
        assert!(e.line().is_some_and(|l| l >= 2), "{e:?}");
        assert_eq!(e.file(), Some(Path::new("a.fmu/modelDescription.xml")));
    }
}
