//! What the integration tests of the studies share: the benchmark's FMUs packed from the
//! release libraries into a temporary folder.

use cosim_master::archive::TempDir;
use cosim_master::pack::{pack_one, PackOptions};
use std::path::PathBuf;

// The workspace's FMU list, which the `cosim` binary owns.
#[path = "../../../master/cli/src/fmus.rs"]
mod fmus;

/// Packs and validates the FMUs `ids` (registry ids, e.g. "building") from the release
/// libraries into `dir`; fails, naming the library, when `cargo build --release` has not run.
pub fn pack_fmus(dir: &TempDir, ids: &[&str]) -> PathBuf {
    let o = PackOptions::new(dir.path().to_path_buf(), "release", None);
    for id in ids {
        let p = fmus::FMUS.iter().find(|p| p.id == *id).expect("registered");
        assert!(
            o.cdylib_path(p).is_file(),
            "{} is missing: run `cargo build --release` first",
            o.cdylib_path(p).display()
        );
        pack_one(p, &o).expect("pack + validate");
    }
    dir.path().to_path_buf()
}
