//! The co-simulation's coupling error against the monolithic reference at the default
//! settings (`cosim accuracy coupling` measures the full table; docs/benchmark-accuracy.md).
//!
//! passive-on and COC on El Centro 1.0 and Northridge 1.0, control step T = 5 ms, coupling
//! step h = 5 ms (the defaults), co-simulated with the benchmark systems' default exchange
//! (the iterated Gauss–Seidel with rollback, dampers holding the step average of their
//! stroke), against the reference at h = 0.5 ms (converged to 0.03 % on J1–J6 for
//! passive-on):
//! - passive-on: J1–J7 and J10 within 1 %, J8 and J9 within 0.02; plain Gauss–Seidel at the
//!   same step misses (its J2 is more than 5 % off in the worse case: the first-order lag of
//!   the explicit exchange), so the comparison can fail;
//! - COC: the drift, base-shear, ductility and energy criteria J1, J4, J6, J7, J10 within 1 %,
//!   J8 and J9 within 0.02. COC's peak and normed accelerations J2, J3, J5 hang on single
//!   switching spikes; the monolithic reference itself moves them by more than 1 % between
//!   integration steps (results/benchmark-accuracy/), so they are not held here.
//!
//! Needs the release libraries (`cargo build --release`) and the records in
//! `../shared/data/ground-motions` (fails, never skips, without them).

mod common;

use cosim_master::algorithm::Algorithm;
use cosim_master::archive::TempDir;
use cosim_studies::benchmark::{self as bm, systems, CaseResult, Options};
use cosim_studies::evaluation::{Criteria, NormaliserTable};
use cosim_studies::reference::{self, Settings};
use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn fmus(dir: &TempDir) -> PathBuf {
    common::pack_fmus(
        dir,
        &["building", "mr_damper", "ground_motion", "controller"],
    )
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

fn cosim(
    v: systems::Variant,
    algorithm: Algorithm,
    dir: &Path,
    cases: &[bm::Case],
) -> (Vec<Criteria>, Vec<CaseResult>) {
    let steps = systems::Steps::new(
        systems::DEFAULT_COUPLING_STEP,
        systems::DEFAULT_CONTROL_STEP,
    )
    .unwrap();
    let spec = systems::build_steps(v, &systems::DEFAULT_LAYOUT, dir, steps);
    let o = Options {
        records: Some(records()),
        cases: cases.to_vec(),
        jobs: 2,
        normalisers: Some(root().join("results/uncontrolled/normalisers.csv")),
        algorithm,
        progress: false,
    };
    let r = bm::run_cases(&spec, &o).unwrap();
    (criteria(&r, cases), r)
}

#[test]
fn the_default_exchange_at_the_default_step_is_within_1_percent_of_the_reference() {
    assert!(
        systems::DEFAULT_EXCHANGE.iteration().is_some(),
        "the benchmark systems' default exchange is the iterated one"
    );
    let tmp = TempDir::new("coupling-accuracy").unwrap();
    let dir = fmus(&tmp);
    let cases = bm::select(bm::ten_cases(), "elcentro-1.0,northridge-1.0").unwrap();
    for v in [
        systems::Variant::PassiveOn,
        systems::Variant::Controlled(2),
        systems::Variant::Controlled(systems::ACTIVE),
    ] {
        let s = Settings::new(
            0.0005,
            systems::DEFAULT_CONTROL_STEP,
            Some(records()),
            &root(),
        );
        let r = criteria(&reference::run_cases(v, &cases, &s, 2).unwrap(), &cases);
        let (c, runs) = cosim(v, systems::DEFAULT_EXCHANGE, &dir, &cases);
        // J1–J7 and J10; COC's peaks and RMS accelerations are not converged in the step
        // (docs/benchmark-accuracy.md), its drift, shear, ductility and energy criteria are
        let held: &[usize] = if v == systems::Variant::Controlled(2) {
            &[0, 3, 5, 6, 9]
        } else {
            &[0, 1, 2, 3, 4, 5, 6, 9]
        };
        for (k, case) in cases.iter().enumerate() {
            let it = runs[k].iteration;
            assert_eq!(it.non_converged, 0, "{} {}: {it:?}", v.name(), case.id);
            assert!(it.steps > 0 && it.mean_sweeps() >= 1.0, "{it:?}");
            let e = |c: &[Criteria], j: usize| (c[k][j] - r[k][j]).abs() / r[k][j].abs();
            for &j in held {
                assert!(
                    e(&c, j) <= 0.01,
                    "{} {}: J{} {} vs reference {}",
                    v.name(),
                    case.id,
                    j + 1,
                    c[k][j],
                    r[k][j]
                );
            }
            for j in [7, 8] {
                assert!(
                    (c[k][j] - r[k][j]).abs() <= 0.02,
                    "{} {}: J{}",
                    v.name(),
                    case.id,
                    j + 1
                );
            }
            eprintln!(
                "{} {}: J1 {:.3} %, J2 {:.3} %, J5 {:.3} % off the reference; {:.2} sweeps per step",
                v.name(),
                case.id,
                100.0 * e(&c, 0),
                100.0 * e(&c, 1),
                100.0 * e(&c, 4),
                it.mean_sweeps()
            );
        }
        if v == systems::Variant::PassiveOn {
            // plain Gauss–Seidel at the same step: the lag the iteration removes
            let (g, _) = cosim(v, Algorithm::GaussSeidel, &dir, &cases);
            let worst = (0..cases.len())
                .map(|k| (g[k][1] - r[k][1]).abs() / r[k][1])
                .fold(0.0, f64::max);
            assert!(worst > 0.05, "plain Gauss–Seidel J2 only {worst} off");
        }
    }
}
