//! The process-wide FMU cache ([`cosim_master::import::cache`]): a second load of an
//! unchanged archive is the same `Arc<Fmu>` and runs bit-identically to a fresh, uncached
//! copy; an archive rewritten on disk (even with its size and mtime kept) is loaded again and
//! the old copy evicted; an FMU with `canBeInstantiatedOnlyOncePerProcess` is never shared
//! (and one loaded copy refuses a second live instance);
//! two threads loading one archive at once get one FMU. Release FMUs packed into a temporary
//! folder (`cargo build --release` first).

use cosim_master::algorithm::{Execution, RunConfig};
use cosim_master::archive::TempDir;
use cosim_master::import::{cache, Fmu, Instance};
use cosim_master::observer::TimeSeries;
use cosim_master::pack::{pack_one, PackOptions};
use cosim_master::run::{RunOptions, Simulation};
use cosim_master::system::{SystemSpec, Value};
use std::io::{Read, Write};
use std::path::{Path, PathBuf};
use std::sync::{Arc, Barrier};

// The workspace's FMU list, which the `cosim` binary owns.
#[path = "../../cli/src/fmus.rs"]
mod fmus;
use fmus::FMUS as REGISTRY;

fn damper(dir: &TempDir) -> PathBuf {
    // No test of this file switches the cache off; this overrides COSIM_FMU_CACHE=0.
    cache::set_enabled(true);
    let o = PackOptions::new(dir.path().to_path_buf(), "release", None);
    let p = REGISTRY.iter().find(|p| p.id == "mr_damper").unwrap();
    assert!(
        o.cdylib_path(p).is_file(),
        "run `cargo build --release` first"
    );
    pack_one(p, &o).expect("pack + validate")
}

/// Copy the archive `src` to `dst` with its modelDescription.xml edited by `edit` (stored
/// uncompressed, so an edit of equal length keeps the archive's size).
fn rewrite(src: &Path, dst: &Path, edit: impl Fn(&str) -> String) {
    let mut zin = zip::ZipArchive::new(std::fs::File::open(src).unwrap()).unwrap();
    let mut zout = zip::ZipWriter::new(std::fs::File::create(dst).unwrap());
    let stored = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Stored)
        .last_modified_time(zip::DateTime::default());
    for i in 0..zin.len() {
        let mut e = zin.by_index(i).unwrap();
        if e.name_raw() == b"modelDescription.xml" {
            let mut text = String::new();
            e.read_to_string(&mut text).unwrap();
            zout.start_file("modelDescription.xml", stored).unwrap();
            zout.write_all(edit(&text).as_bytes()).unwrap();
        } else {
            drop(e);
            zout.raw_copy_file(zin.by_index_raw(i).unwrap()).unwrap();
        }
    }
    zout.finish().unwrap();
}

/// The force, u and z rows of a 40-step run of one instance from non-zero states.
fn run(fmu: &Arc<Fmu>) -> Vec<Vec<u64>> {
    let opts = RunOptions {
        start_time: 0.0,
        stop_time: 0.2,
        step: 0.005,
        params: [("y0", "0.01"), ("z0", "0.001"), ("u0", "5"), ("v", "0.3")]
            .iter()
            .map(|(a, b)| (a.to_string(), b.to_string()))
            .collect(),
        outputs: Some(["force", "u", "z"].iter().map(|s| s.to_string()).collect()),
        verbose: false,
    };
    let mut rows = Vec::new();
    Simulation::new(fmu, None, opts)
        .unwrap()
        .run(|r| {
            rows.push(r.iter().map(|x| x.to_bits()).collect());
            Ok(())
        })
        .unwrap();
    assert_eq!(rows.len(), 41);
    rows
}

#[test]
fn a_second_load_is_the_same_fmu_and_runs_like_a_fresh_copy() {
    let dir = TempDir::new("cache-same").unwrap();
    let path = damper(&dir);
    let a = Fmu::load(&path).unwrap();
    assert!(cache::is_cached(&path));
    // Another spelling of the same file is the same archive.
    let other = dir.path().join(".").join(path.file_name().unwrap());
    let b = Fmu::load(&other).unwrap();
    assert!(Arc::ptr_eq(&a, &b), "the second load was unpacked again");
    let fresh = Fmu::load_uncached(&path).unwrap();
    assert!(!Arc::ptr_eq(&a, &fresh));
    assert_ne!(a.dir, fresh.dir);
    let reference = run(&fresh);
    // The states moved: the run is not trivially constant.
    assert_ne!(reference[1], reference[40]);
    assert_eq!(run(&a), reference);
    // Twice from the shared binary, the second after the first instance was freed.
    assert_eq!(run(&b), reference);
}

#[test]
fn an_archive_rewritten_on_disk_is_loaded_again_and_the_old_copy_evicted() {
    let dir = TempDir::new("cache-rewrite").unwrap();
    let packed = damper(&dir);
    let path = dir.path().join("rewritten.fmu");
    let tool = "generationTool=\"hand-written\"";
    rewrite(&packed, &path, |t| t.to_string());
    let old = Fmu::load(&path).unwrap();
    let old_dir = old.dir.clone();
    let mtime = std::fs::metadata(&path).unwrap().modified().unwrap();
    let len = std::fs::metadata(&path).unwrap().len();
    // Same length, same mtime: only the entry CRC tells the archives apart.
    rewrite(&packed, &path, |t| {
        assert!(t.contains(tool));
        t.replace(tool, "generationTool=\"hand-writteN\"")
    });
    std::fs::File::options()
        .write(true)
        .open(&path)
        .unwrap()
        .set_modified(mtime)
        .unwrap();
    assert_eq!(std::fs::metadata(&path).unwrap().len(), len);
    assert!(!cache::is_cached(&path));
    let new = Fmu::load(&path).unwrap();
    assert!(
        !Arc::ptr_eq(&old, &new),
        "a changed archive was not reloaded"
    );
    assert_eq!(
        new.model_description.generation_tool.as_deref(),
        Some("hand-writteN")
    );
    assert_eq!(
        old.model_description.generation_tool.as_deref(),
        Some("hand-written")
    );
    assert!(Arc::ptr_eq(&new, &Fmu::load(&path).unwrap()));
    // Evicted: the test holds the only reference, and dropping it removes the folder.
    assert_eq!(Arc::strong_count(&old), 1);
    assert!(old_dir.is_dir());
    assert_eq!(run(&old), run(&new));
    drop(old);
    assert!(!old_dir.exists(), "the evicted FMU's folder is left behind");
}

#[test]
fn an_fmu_instantiable_only_once_per_process_is_never_shared() {
    let dir = TempDir::new("cache-once").unwrap();
    let packed = damper(&dir);
    let path = dir.path().join("once.fmu");
    let flag = "canBeInstantiatedOnlyOncePerProcess=\"false\"";
    rewrite(&packed, &path, |t| {
        assert!(t.contains(flag));
        t.replace(flag, "canBeInstantiatedOnlyOncePerProcess=\"true\"")
    });
    let a = Fmu::load(&path).unwrap();
    let cs = a.model_description.co_simulation.as_ref().unwrap();
    assert!(cs.can_be_instantiated_only_once_per_process);
    assert!(!cache::is_cached(&path));
    let b = Fmu::load(&path).unwrap();
    assert!(!Arc::ptr_eq(&a, &b));
    assert_ne!(a.dir, b.dir, "two loads share one unpacked folder");
    assert_eq!(run(&a), run(&b));
    // One live instance per loaded copy: a second is refused before fmi2Instantiate.
    let first = Instance::new(&a, "first", false).unwrap();
    let e = Instance::new(&a, "second", false).err().expect("refused");
    let msg = e.to_string();
    assert!(
        msg.contains("second") && msg.contains("canBeInstantiatedOnlyOncePerProcess"),
        "{msg}"
    );
    let other_copy = Instance::new(&b, "second", false).unwrap();
    drop(first);
    let again = Instance::new(&a, "third", false).unwrap();
    drop((other_copy, again));
    // A system with two components of it loads a copy for each, and they run like two
    // components of the shared plain FMU.
    let step = |source: &Path| {
        let mut s = SystemSpec::new("once");
        for inst in ["a", "b"] {
            s.component(inst, source);
            s.param(inst, "z0", Value::Real(0.001));
            s.param(inst, "v", Value::Real(0.3));
        }
        s.experiment.stop = Some(0.05);
        s.experiment.step = Some(0.005);
        let mut ts = TimeSeries::default();
        Execution::new(&s, RunConfig::from_spec(&s).unwrap())
            .unwrap()
            .run(&["a.force", "b.force"], &mut [&mut ts])
            .unwrap();
        ts
    };
    let (once, plain) = (step(&path), step(&packed));
    assert_eq!(once.time.len(), 11);
    assert_ne!(
        once.values[0][1], once.values[0][10],
        "the force does not move"
    );
    assert_eq!(once.time, plain.time);
    assert_eq!(once.values, plain.values);
}

#[test]
fn two_threads_loading_one_archive_at_once_get_one_fmu() {
    let dir = TempDir::new("cache-threads").unwrap();
    let path = damper(&dir);
    let reference = run(&Fmu::load_uncached(&path).unwrap());
    let start = Barrier::new(2);
    let (a, b) = std::thread::scope(|s| {
        let go = || {
            start.wait();
            let f = Fmu::load(&path).unwrap();
            // Both threads run an instance of the shared binary at the same time.
            let rows = run(&f);
            (f, rows)
        };
        let t1 = s.spawn(go);
        let t2 = s.spawn(go);
        (t1.join().unwrap(), t2.join().unwrap())
    });
    assert!(Arc::ptr_eq(&a.0, &b.0), "the archive was loaded twice");
    assert_eq!(a.1, reference);
    assert_eq!(b.1, reference);
}
