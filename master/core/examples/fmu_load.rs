//! The cost of loading an FMU: `cargo run --release -p cosim-master --example fmu_load --
//! <archive.fmu> [N]` loads the archive N times (default 200), instantiating and freeing one
//! instance each time as a case does, first through the cache and then uncached, and prints
//! the mean wall time per load of each. Run it under `/usr/bin/time` with
//! `COSIM_FMU_CACHE=0` / unset and one mode only (`cached` / `uncached` as third argument)
//! for user CPU time.

use cosim_master::import::{cache, Fmu, Instance};
use std::path::PathBuf;
use std::time::Instant;

fn run(path: &std::path::Path, n: usize, cached: bool) -> f64 {
    cache::set_enabled(cached);
    let t = Instant::now();
    for i in 0..n {
        let fmu = Fmu::load(path).expect("load");
        let inst = Instance::new(&fmu, &format!("i{i}"), false).expect("instantiate");
        drop(inst);
    }
    t.elapsed().as_secs_f64() / n as f64
}

fn main() {
    let mut args = std::env::args().skip(1);
    let path = PathBuf::from(
        args.next()
            .expect("usage: fmu_load <archive.fmu> [N] [cached|uncached]"),
    );
    let n: usize = args.next().map_or(200, |s| s.parse().expect("N"));
    let mode = args.next();
    for (name, cached) in [("cached", true), ("uncached", false)] {
        if mode.as_deref().is_some_and(|m| m != name) {
            continue;
        }
        let per = run(&path, n, cached);
        println!("{name}: {n} loads, {:.3} ms per load (wall)", per * 1e3);
    }
}
