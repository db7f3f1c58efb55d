//! Unpacking an FMU (a zip archive) into a private temporary folder, safely.
//!
//! Every entry name is checked before anything is written: absolute paths, `..` components,
//! drive prefixes (`C:`), backslashes, NUL bytes and symbolic links are refused, and the
//! error names the bad entry. Nothing is ever written outside the temporary folder, which is
//! removed when the [`TempDir`] is dropped.

use std::fs;
use std::io;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

/// A uniquely named folder under the system temp dir, removed on drop.
#[derive(Debug)]
pub struct TempDir {
    path: PathBuf,
}

impl TempDir {
    /// Create a fresh folder `<tmp>/cosim-<prefix>-<pid>-<n>-<nanos>`.
    pub fn new(prefix: &str) -> io::Result<TempDir> {
        static COUNTER: AtomicU64 = AtomicU64::new(0);
        let nanos = std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map_or(0, |d| d.subsec_nanos());
        let n = COUNTER.fetch_add(1, Ordering::Relaxed);
        let path =
            std::env::temp_dir().join(format!("cosim-{prefix}-{}-{n}-{nanos}", std::process::id()));
        fs::create_dir(&path)?;
        Ok(TempDir { path })
    }

    /// The folder.
    pub fn path(&self) -> &Path {
        &self.path
    }
}

impl Drop for TempDir {
    fn drop(&mut self) {
        let _ = fs::remove_dir_all(&self.path);
    }
}

/// Why an archive could not be unpacked.
#[derive(Debug)]
pub enum ArchiveError {
    /// Reading the file or writing into the temp folder failed.
    Io(String),
    /// Not a zip archive, or a corrupt one.
    Zip(String),
    /// An entry whose name or kind is refused.
    UnsafeEntry {
        /// The entry name as stored in the archive.
        entry: String,
        /// Why it is refused.
        reason: &'static str,
    },
    /// An entry the archive must hold is not in it.
    Missing {
        /// The entry name (e.g. `modelDescription.xml`).
        entry: String,
        /// The message shown.
        message: String,
    },
}

impl std::fmt::Display for ArchiveError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ArchiveError::Io(m)
            | ArchiveError::Zip(m)
            | ArchiveError::Missing { message: m, .. } => f.write_str(m),
            ArchiveError::UnsafeEntry { entry, reason } => {
                write!(f, "refusing to unpack zip entry \"{entry}\": {reason}")
            }
        }
    }
}

impl std::error::Error for ArchiveError {}

/// The relative path of entry `name`, or why it is refused.
pub fn safe_entry_path(name: &str) -> Result<PathBuf, &'static str> {
    if name.contains('\0') {
        return Err("the name contains a NUL byte");
    }
    if name.contains('\\') {
        return Err("the name contains a backslash (zip paths use forward slashes)");
    }
    if name.starts_with('/') {
        return Err("it is an absolute path");
    }
    let b = name.as_bytes();
    if b.len() >= 2 && b[1] == b':' && b[0].is_ascii_alphabetic() {
        return Err("it starts with a drive prefix");
    }
    let mut out = PathBuf::new();
    for part in name.split('/') {
        match part {
            "" | "." => {}
            ".." => return Err("it contains a '..' component"),
            p => out.push(p),
        }
    }
    if out.as_os_str().is_empty() {
        return Err("the name is empty");
    }
    Ok(out)
}

/// Unpack the zip archive at `fmu` into a new temporary folder.
pub fn unpack(fmu: &Path) -> Result<TempDir, ArchiveError> {
    let file = fs::File::open(fmu)
        .map_err(|e| ArchiveError::Io(format!("cannot open {}: {e}", fmu.display())))?;
    let mut zip = zip::ZipArchive::new(file).map_err(|e| {
        ArchiveError::Zip(format!(
            "{} is not a readable zip archive: {e}",
            fmu.display()
        ))
    })?;
    // Check every entry before writing anything.
    let mut plan = Vec::with_capacity(zip.len());
    for i in 0..zip.len() {
        let entry = zip
            .by_index(i)
            .map_err(|e| ArchiveError::Zip(format!("entry {i}: {e}")))?;
        let name = String::from_utf8_lossy(entry.name_raw()).into_owned();
        if entry.is_symlink() {
            return Err(ArchiveError::UnsafeEntry {
                entry: name,
                reason: "it is a symbolic link",
            });
        }
        let rel = safe_entry_path(&name).map_err(|reason| ArchiveError::UnsafeEntry {
            entry: name.clone(),
            reason,
        })?;
        plan.push((i, rel, entry.is_dir()));
    }
    let dir = TempDir::new("fmu")
        .map_err(|e| ArchiveError::Io(format!("cannot create a temp folder: {e}")))?;
    let io_err =
        |p: &Path, e: io::Error| ArchiveError::Io(format!("cannot write {}: {e}", p.display()));
    for (i, rel, is_dir) in plan {
        let target = dir.path().join(&rel);
        if is_dir {
            fs::create_dir_all(&target).map_err(|e| io_err(&target, e))?;
            continue;
        }
        if let Some(parent) = target.parent() {
            fs::create_dir_all(parent).map_err(|e| io_err(parent, e))?;
        }
        let mut entry = zip
            .by_index(i)
            .map_err(|e| ArchiveError::Zip(format!("entry {i}: {e}")))?;
        let mut out = fs::File::create(&target).map_err(|e| io_err(&target, e))?;
        io::copy(&mut entry, &mut out)
            .map_err(|e| ArchiveError::Zip(format!("cannot extract {}: {e}", rel.display())))?;
    }
    Ok(dir)
}

#[cfg(test)]
mod tests {
    use super::safe_entry_path as p;

    #[test]
    fn entry_names() {
        assert_eq!(
            p("binaries/linux64/a.so").unwrap(),
            std::path::Path::new("binaries/linux64/a.so")
        );
        assert!(p("./modelDescription.xml").is_ok());
        for bad in [
            "../evil",
            "a/../../b",
            "/abs",
            "C:/x",
            "c:x",
            "a\\b",
            "",
            "a/..",
            "x\0y",
        ] {
            assert!(p(bad).is_err(), "{bad:?} accepted");
        }
    }
}
