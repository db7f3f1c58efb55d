//! With the FMU cache switched off ([`cosim_master::import::cache::set_enabled`], as
//! `COSIM_FMU_CACHE=0` does), every load unpacks and loads a fresh copy and nothing is
//! cached. Its own test binary: the switch is process-wide. Release FMUs packed into a
//! temporary folder (`cargo build --release` first).

use cosim_master::archive::TempDir;
use cosim_master::import::{cache, Fmu};
use cosim_master::pack::{pack_one, PackOptions};
use std::sync::Arc;

// The workspace's FMU list, which the `cosim` binary owns.
#[path = "../../cli/src/fmus.rs"]
mod fmus;
use fmus::FMUS as REGISTRY;

#[test]
fn switched_off_every_load_is_a_fresh_copy() {
    cache::set_enabled(false);
    assert!(!cache::enabled());
    let dir = TempDir::new("cache-off").unwrap();
    let o = PackOptions::new(dir.path().to_path_buf(), "release", None);
    let p = REGISTRY.iter().find(|p| p.id == "mr_damper").unwrap();
    assert!(
        o.cdylib_path(p).is_file(),
        "run `cargo build --release` first"
    );
    let path = pack_one(p, &o).expect("pack + validate");
    let a = Fmu::load(&path).unwrap();
    let b = Fmu::load(&path).unwrap();
    assert!(!Arc::ptr_eq(&a, &b));
    assert_ne!(a.dir, b.dir);
    assert!(!cache::is_cached(&path));
    cache::set_enabled(true);
    let c = Fmu::load(&path).unwrap();
    assert!(cache::is_cached(&path));
    assert!(Arc::ptr_eq(&c, &Fmu::load(&path).unwrap()));
    // Evicting drops the cache's reference only.
    let c_dir = c.dir.clone();
    cache::clear();
    assert!(!cache::is_cached(&path));
    assert_eq!(Arc::strong_count(&c), 1);
    drop(c);
    assert!(!c_dir.exists());
}
