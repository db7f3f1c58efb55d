//! The default LQG primary controller controls: the active system (ideal 1000 kN actuators,
//! the controller's default weights, design order and sensors) of the monolithic reference
//! at h = T = 5 ms keeps the peak and normed drift and acceleration criteria J1, J2, J4, J5
//! below the uncontrolled building's (1) on El Centro 1.0, Northridge 1.0 and the synthetic
//! motion of `cosim demo semi-active` (intensities 0.5, 1.0, 1.5), except Northridge 1.0's
//! J2, which no weight of the study brings below 1 together with the others
//! (docs/controller.md, "Weights"): there it must stay below 1.06 (default design: 1.050; the
//! thesis-weight design: 1.070).
//!
//! Normalisers: `results/uncontrolled/normalisers.csv` for the records, the uncontrolled
//! reference on the same synthetic motion. Needs the records in
//! `../shared/data/ground-motions` (fails, never skips, without them); run in release.

use cosim_studies::benchmark::{self as bm, systems};
use cosim_studies::evaluation::NormaliserTable;
use cosim_studies::lqg_weights::uncontrolled_normalisers;
use cosim_studies::reference::{run_case, Settings};
use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

#[test]
fn the_default_active_lqg_keeps_j1_j2_j4_j5_below_1() {
    let records = root().join("../shared/data/ground-motions");
    assert!(records.is_dir(), "{} is missing", records.display());
    let s = Settings::new(0.005, 0.005, Some(records), &root());
    let table = NormaliserTable::read(&root().join("results/uncontrolled/normalisers.csv"))
        .expect("normalisers file");
    let mut cases = bm::select(bm::ten_cases(), "elcentro-1.0,northridge-1.0").unwrap();
    let mut norms: Vec<_> = cases
        .iter()
        .map(|c| *table.get(&c.file, c.scale).expect("normaliser row"))
        .collect();
    let synthetic = bm::synthetic_cases();
    norms.extend(uncontrolled_normalisers(&synthetic, &s).unwrap());
    cases.extend(synthetic);
    let active = systems::Variant::Controlled(systems::ACTIVE);
    let mut failures = Vec::new();
    for (c, n) in cases.iter().zip(&norms) {
        let j = run_case(active, c, &s).unwrap().criteria(n);
        println!(
            "{}: J1 {:.3} J2 {:.3} J4 {:.3} J5 {:.3}",
            c.id, j[0], j[1], j[3], j[4]
        );
        for k in [0, 1, 3, 4] {
            let bound = if c.id == "northridge-1.0" && k == 1 {
                1.06
            } else {
                1.0
            };
            if j[k].is_nan() || j[k] >= bound {
                failures.push(format!("{} J{} = {:.4} (bound {bound})", c.id, k + 1, j[k]));
            }
        }
    }
    assert!(failures.is_empty(), "{failures:?}");
}
