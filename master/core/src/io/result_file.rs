//! A result file that appears only when the run succeeds: rows go to a hidden temporary
//! file beside the target (`.NAME.partial-PID`), renamed onto the target by
//! [`ResultFile::commit`]; dropped without a commit (a failed run), the temporary file is
//! removed and the target is left as it was (no header-only CSV behind).

use crate::error::{Error, Result};
use std::path::{Path, PathBuf};

/// The temporary file of one run's result.
#[derive(Debug)]
pub struct ResultFile {
    target: PathBuf,
    tmp: PathBuf,
    done: bool,
}

impl ResultFile {
    /// Prepare `target` (its folder must exist); nothing is created yet.
    pub fn new(target: &Path) -> ResultFile {
        let name = target
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_else(|| "result".into());
        let tmp = target.with_file_name(format!(".{name}.partial-{}", std::process::id()));
        ResultFile {
            target: target.to_path_buf(),
            tmp,
            done: false,
        }
    }

    /// The temporary path to write to.
    pub fn path(&self) -> &Path {
        &self.tmp
    }

    /// Create the temporary file for writing; the error names the target.
    pub fn create(&self) -> Result<std::fs::File> {
        std::fs::File::create(&self.tmp).map_err(|e| Error::io("", &self.target, e))
    }

    /// Move the finished file onto the target.
    pub fn commit(mut self) -> Result<PathBuf> {
        std::fs::rename(&self.tmp, &self.target).map_err(|e| Error::io("", &self.target, e))?;
        self.done = true;
        Ok(self.target.clone())
    }
}

impl Drop for ResultFile {
    fn drop(&mut self) {
        if !self.done {
            let _ = std::fs::remove_file(&self.tmp);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::ResultFile;
    use std::io::Write;

    #[test]
    fn only_a_committed_file_appears() {
        let dir = std::env::temp_dir().join(format!("cosim-result-file-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let target = dir.join("out.csv");
        std::fs::write(&target, "old\n").unwrap();
        {
            let r = ResultFile::new(&target);
            r.create().unwrap().write_all(b"\"time\"\n").unwrap();
            // dropped: a failed run
        }
        assert_eq!(std::fs::read_to_string(&target).unwrap(), "old\n");
        assert_eq!(
            std::fs::read_dir(&dir).unwrap().count(),
            1,
            "temporary file left"
        );
        let r = ResultFile::new(&target);
        r.create().unwrap().write_all(b"new\n").unwrap();
        r.commit().unwrap();
        assert_eq!(std::fs::read_to_string(&target).unwrap(), "new\n");
        assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 1);
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
