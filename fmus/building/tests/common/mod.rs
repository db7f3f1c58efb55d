//! Shared test helpers: the benchmark records beside the repository, the benchmark frame's
//! simulator.

#![allow(dead_code)]

use building::{Frame, Params, Settings, Simulator};
use ground_motion::{Record, Units};
use std::path::PathBuf;

/// `../shared/data/ground-motions` relative to the repository root. Missing files fail
/// the test (they are never copied into the repository).
pub fn records_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../../shared/data/ground-motions")
}

pub fn record(name: &str) -> Record {
    let p = records_dir().join(name);
    Record::read(&p, Units::Auto).unwrap_or_else(|e| panic!("ground motion record required: {e}"))
}

/// The benchmark frame (default parameters) at rest, stepped at `h` with the default
/// settings otherwise.
pub fn benchmark_simulator(h: f64) -> Simulator {
    Simulator::new(
        Frame::benchmark(Params::default()),
        Settings {
            dt: h,
            ..Settings::default()
        },
    )
    .unwrap()
}
