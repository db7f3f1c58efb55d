//! The sensor-noise ensemble (`cosim accuracy ensemble`): the seed of the accelerometers'
//! noise reaches the reference's controller and the co-simulated controller FMU, and the
//! ensemble's table reports the spread over the seeds.
//!
//! The active system on El Centro 1.0 at h = T = 5 ms: a smooth system, whose criteria move
//! with the noise realisation but little. Seeds 1 and 2 give different bits (the seed is
//! used), the same seed the same bits (the run is reproducible), and the reference's and the
//! co-simulation's medians over two seeds agree as their single runs do (0.2 % on J1,
//! docs/benchmark-accuracy.md).
//!
//! Needs the release libraries (`cargo build --release`) and the records in
//! `../shared/data/ground-motions` (fails, never skips, without them).

mod common;

use cosim_master::algorithm::Algorithm;
use cosim_master::archive::TempDir;
use cosim_studies::benchmark::{self as bm, systems::Variant};
use cosim_studies::evaluation::NormaliserTable;
use cosim_studies::reference::ensemble::{ensemble, Run};
use cosim_studies::reference::study::Inputs;
use cosim_studies::reference::{self, Settings};
use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn records() -> PathBuf {
    let r = root().join("../shared/data/ground-motions");
    assert!(r.is_dir(), "{} is missing", r.display());
    r
}

#[test]
fn the_seed_reaches_the_controller_of_the_reference_and_of_the_co_simulation() {
    let cases = bm::select(bm::ten_cases(), "elcentro-1.0").unwrap();
    let active = Variant::Controlled(11);
    let run = |seed: u64| {
        let mut s = Settings::new(0.005, 0.005, Some(records()), &root());
        s.seed = seed;
        let r = reference::run_case(active, &cases[0], &s).unwrap();
        [
            r.responses.peak_drift_ratio,
            r.responses.peak_accel,
            r.responses.rms_accel,
        ]
    };
    let (a, b, a2) = (run(1), run(2), run(1));
    assert_eq!(a.map(f64::to_bits), a2.map(f64::to_bits), "seed 1 twice");
    assert_ne!(
        a.map(f64::to_bits),
        b.map(f64::to_bits),
        "seeds 1 and 2 alike"
    );
    for (x, y) in a.iter().zip(&b) {
        assert!(
            (x - y).abs() < 0.01 * y.abs(),
            "active: seed 1 {x}, seed 2 {y}"
        );
    }

    let dir = TempDir::new("noise-ensemble").unwrap();
    let fmus = common::pack_fmus(&dir, &["building", "ground_motion", "controller"]);
    let file = root().join("results/uncontrolled/normalisers.csv");
    let table = NormaliserTable::read(&file).unwrap();
    let inputs = Inputs {
        records: records(),
        normalisers: cases
            .iter()
            .map(|c| *table.get(&c.file, c.scale).unwrap())
            .collect(),
        cases,
        normalisers_file: file,
        jobs: 1,
        fmus: Some(fmus),
        root: root(),
        newmark: None,
    };
    let runs = [
        Run::Reference(0.005),
        Run::Cosim(0.005, "iterated-gauss-seidel".parse::<Algorithm>().unwrap()),
    ];
    let t = ensemble(&[active], &runs, 0.005, 2, &inputs).unwrap();
    let col = |name: &str| t.header.iter().position(|h| h == name).unwrap();
    let num = |row: usize, name: &str| t.rows[row][col(name)].parse::<f64>().unwrap();
    assert_eq!(t.rows.len(), 2);
    for row in 0..2 {
        // two realisations, two values: the co-simulation's FMU takes the seed too
        assert!(
            num(row, "J2_min") < num(row, "J2_max"),
            "row {row}: {:?}",
            t.rows[row]
        );
    }
    assert_eq!(num(0, "J1_median_change_pct"), 0.0);
    assert!(num(1, "J1_median_change_pct") < 1.0, "{:?}", t.rows[1]);
}
