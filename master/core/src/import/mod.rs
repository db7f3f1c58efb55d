//! Importing an FMI 2.0 Co-Simulation FMU: unpack ([`crate::archive`]), parse
//! `modelDescription.xml`, load `binaries/linux64/<modelIdentifier>.so` ([`library`]), and
//! drive instances through the safe [`Instance`] wrapper (`fmi2Status` → `Result` here, at
//! the boundary).
//!
//! Call order an [`Instance`] supports (the one fmpy and libcosim use): instantiate →
//! setup_experiment → [set parameters] → enter_initialization_mode → [set inputs] →
//! exit_initialization_mode → loop { set inputs; do_step(t, h); get } → terminate → drop
//! (fmi2FreeInstance).
//!
//! [`Fmu::load`] goes through the process-wide [`cache`]: loading an archive already loaded
//! in this process (same canonical path, size, mtime and entry CRCs) returns the same
//! `Arc<Fmu>`; FMUs with `canBeInstantiatedOnlyOncePerProcess` are never shared.
//! `COSIM_FMU_CACHE=0` or [`cache::set_enabled`] switches it off; [`Fmu::load_uncached`]
//! always unpacks and loads a fresh copy.

pub mod cache;
mod instance;
pub mod library;
mod logger;

pub use crate::error::FmuError;
pub use instance::Instance;
pub use library::{preload_from_env, preload_global, Binary, PRELOAD_ENV};
pub use logger::LogSink;

use crate::archive::{unpack, ArchiveError, TempDir};
use crate::error::{Error, Result};
use crate::model_description::ModelDescription;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// An unpacked, parsed and loaded FMU, shared by its instances.
pub struct Fmu {
    /// The parsed modelDescription.xml.
    pub model_description: ModelDescription,
    /// The loaded binary and its functions.
    pub binary: Binary,
    /// `file:///…/resources/` of the unpacked folder.
    pub resource_uri: String,
    /// The unpacked folder (removed when the Fmu is dropped, after the binary is unloaded;
    /// a cached Fmu is dropped when evicted or at process exit).
    pub dir: PathBuf,
    /// Live instances; at most one if `canBeInstantiatedOnlyOncePerProcess`.
    live: std::sync::atomic::AtomicUsize,
    _tmp: Option<TempDir>,
}

impl Fmu {
    /// The loaded FMU of the archive `path`: the cached one if this process already loaded
    /// this archive unchanged, else unpacked into a temp folder and loaded (see [`cache`]).
    pub fn load(path: &Path) -> Result<Arc<Fmu>> {
        if cache::enabled() {
            cache::load(path)
        } else {
            Self::load_uncached(path)
        }
    }

    /// Unpack `path` (an .fmu) into a fresh temp folder and load it, bypassing the cache.
    pub fn load_uncached(path: &Path) -> Result<Arc<Fmu>> {
        let tmp = unpack(path).map_err(|source| Error::Archive {
            archive: path.to_path_buf(),
            source,
        })?;
        let dir = tmp.path().to_path_buf();
        Self::load_dir(&dir, path, Some(tmp))
    }

    /// Load an already unpacked FMU folder.
    pub fn load_unpacked(dir: &Path) -> Result<Arc<Fmu>> {
        Self::load_dir(dir, dir, None)
    }

    /// Load the FMU unpacked in `dir`; errors about its archive name `archive`.
    fn load_dir(dir: &Path, archive: &Path, tmp: Option<TempDir>) -> Result<Arc<Fmu>> {
        let file = dir.join("modelDescription.xml");
        let text =
            std::fs::read_to_string(&file).map_err(|e| Error::io("cannot read", &file, e))?;
        let md = ModelDescription::parse(&text)
            .map_err(|source| Error::ModelDescription { file, source })?;
        let id = md
            .model_identifier()
            .ok_or_else(|| {
                Error::config("the FMU does not support Co-Simulation (no <CoSimulation>)")
            })?
            .to_string();
        let so = dir
            .join("binaries")
            .join("linux64")
            .join(format!("{id}.so"));
        if !so.is_file() {
            return Err(Error::Archive {
                archive: archive.to_path_buf(),
                source: ArchiveError::Missing {
                    entry: format!("binaries/linux64/{id}.so"),
                    message: format!("the FMU has no binary binaries/linux64/{id}.so"),
                },
            });
        }
        let binary = Binary::load(&so)?;
        let resource_uri = file_uri(&dir.join("resources"), true);
        Ok(Arc::new(Fmu {
            model_description: md,
            binary,
            resource_uri,
            dir: dir.to_path_buf(),
            live: Default::default(),
            _tmp: tmp,
        }))
    }
}

impl Fmu {
    /// Whether the modelDescription says `canBeInstantiatedOnlyOncePerProcess="true"`: such
    /// an FMU is never cached and allows one live [`Instance`] per loaded copy.
    pub fn once_per_process(&self) -> bool {
        self.model_description
            .co_simulation
            .as_ref()
            .is_some_and(|c| c.can_be_instantiated_only_once_per_process)
    }
}

/// `file://` URI of an absolute path, percent-encoding everything but unreserved
/// characters and `/` (RFC 3986); with `trailing_slash`, ends in `/`.
pub fn file_uri(path: &Path, trailing_slash: bool) -> String {
    let abs = std::path::absolute(path).unwrap_or_else(|_| path.to_path_buf());
    let mut s = String::from("file://");
    for &b in abs.as_os_str().as_encoded_bytes() {
        if b.is_ascii_alphanumeric() || b"-._~/".contains(&b) {
            s.push(b as char);
        } else {
            s.push_str(&format!("%{b:02X}"));
        }
    }
    if trailing_slash && !s.ends_with('/') {
        s.push('/');
    }
    s
}

#[cfg(test)]
mod tests {
    #[test]
    fn uri_is_percent_encoded() {
        let u = super::file_uri(std::path::Path::new("/tmp/a b/ü%"), true);
        assert_eq!(u, "file:///tmp/a%20b/%C3%BC%25/");
    }
}
