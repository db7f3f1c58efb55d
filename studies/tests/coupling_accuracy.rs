//! The co-simulation's coupling error against the monolithic reference (`cosim accuracy
//! coupling` measures the full table; docs/benchmark-accuracy.md).
//!
//! passive-on and COC on El Centro 1.0 and Northridge 1.0, control step T = 5 ms (the
//! default), co-simulated with Gauss–Seidel at the coupling step h = 1 ms, against the
//! reference at h = 1 ms (its own change from 1 to 0.5 ms is below 0.1 % on J1–J6 for
//! passive-on): J1, J3, J4, J6, J7 and J10 within 1 %, J8 and J9 within 0.02, and for
//! passive-on the peak and normed accelerations J2, J5 — the criteria the coupling error hits
//! hardest — within 5 % (COC's J2, J5 are not converged quantities even in the reference).
//! At the default coupling step (5 ms) the same comparison misses 1 % (passive-on J2 is
//! ≈ 13 % high): the first-order coupling error of the explicit exchange, also checked here
//! (the 5 ms error on J2 is at least twice the 1 ms one).
//!
//! Needs the release libraries (`cargo build --release`) and the records in
//! `../shared/data/ground-motions` (fails, never skips, without them).

use cosim_master::algorithm::Algorithm;
use cosim_master::archive::TempDir;
use cosim_master::pack::{pack_one, PackOptions};
#[path = "../../master/cli/src/fmus.rs"]
mod fmus;
use cosim_studies::benchmark::{self as bm, systems, CaseResult, Options};
use cosim_studies::evaluation::{Criteria, NormaliserTable};
use cosim_studies::reference::{self, Settings};
use fmus::FMUS as REGISTRY;
use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn fmus(dir: &TempDir) -> PathBuf {
    let o = PackOptions::new(dir.path().to_path_buf(), "release", None);
    for id in ["building", "mr_damper", "ground_motion", "controller"] {
        let p = REGISTRY.iter().find(|p| p.id == id).expect("registered");
        assert!(
            o.cdylib_path(p).is_file(),
            "{} is missing: run `cargo build --release` first",
            o.cdylib_path(p).display()
        );
        pack_one(p, &o).expect("pack + validate");
    }
    dir.path().to_path_buf()
}

fn records() -> PathBuf {
    let r = root().join("../shared/data/ground-motions");
    assert!(r.is_dir(), "{} is missing", r.display());
    r
}

fn criteria(r: &[CaseResult], cases: &[bm::Case]) -> Vec<Criteria> {
    let file = root().join("results/uncontrolled/normalisers.csv");
    let t = NormaliserTable::read(&file).expect("normalisers");
    r.iter()
        .zip(cases)
        .map(|(r, c)| r.criteria(t.get(&c.file, c.scale).expect("row")))
        .collect()
}

fn cosim(v: systems::Variant, h: f64, dir: &Path, cases: &[bm::Case]) -> Vec<Criteria> {
    let steps = systems::Steps::new(h, systems::DEFAULT_CONTROL_STEP).unwrap();
    let spec = systems::build_steps(v, &systems::DEFAULT_LAYOUT, dir, steps);
    let o = Options {
        records: Some(records()),
        cases: cases.to_vec(),
        jobs: 2,
        normalisers: Some(root().join("results/uncontrolled/normalisers.csv")),
        algorithm: Algorithm::GaussSeidel,
        progress: false,
    };
    criteria(&bm::run_cases(&spec, &o).unwrap(), cases)
}

#[test]
fn gauss_seidel_at_1_ms_is_within_1_percent_of_the_reference() {
    let tmp = TempDir::new("coupling-accuracy").unwrap();
    let dir = fmus(&tmp);
    let cases = bm::select(bm::ten_cases(), "elcentro-1.0,northridge-1.0").unwrap();
    for v in [systems::Variant::PassiveOn, systems::Variant::Controlled(2)] {
        let s = Settings::new(
            0.001,
            systems::DEFAULT_CONTROL_STEP,
            Some(records()),
            &root(),
        );
        let r = criteria(&reference::run_cases(v, &cases, &s, 2).unwrap(), &cases);
        let c1 = cosim(v, 0.001, &dir, &cases);
        let c5 = cosim(v, 0.005, &dir, &cases);
        for (k, case) in cases.iter().enumerate() {
            let e = |c: &[Criteria], j: usize| (c[k][j] - r[k][j]).abs() / r[k][j].abs();
            for j in [0, 2, 3, 5, 6, 9] {
                assert!(
                    e(&c1, j) <= 0.01,
                    "{} {}: J{} {} vs reference {}",
                    v.name(),
                    case.id,
                    j + 1,
                    c1[k][j],
                    r[k][j]
                );
            }
            // COC's peak and normed accelerations hang on single switching spikes: the
            // reference's own J2, J5 scatter by 10-20 % between integration steps
            // (results/benchmark-accuracy/convergence.md), so they are held for passive-on only
            if v == systems::Variant::PassiveOn {
                for j in [1, 4] {
                    assert!(e(&c1, j) <= 0.05, "{} {}: J{}", v.name(), case.id, j + 1);
                }
            }
            for j in [7, 8] {
                assert!(
                    (c1[k][j] - r[k][j]).abs() <= 0.02,
                    "{} {}: J{}",
                    v.name(),
                    case.id,
                    j + 1
                );
            }
            if v == systems::Variant::PassiveOn {
                assert!(
                    e(&c5, 1) >= 2.0 * e(&c1, 1),
                    "{}: J2 error at 5 ms {} vs 1 ms {}",
                    case.id,
                    e(&c5, 1),
                    e(&c1, 1)
                );
            }
            eprintln!(
                "{} {}: J2 error 5 ms {:.2} %, 1 ms {:.2} %",
                v.name(),
                case.id,
                100.0 * e(&c5, 1),
                100.0 * e(&c1, 1)
            );
        }
    }
}
