//! The placement's J1–J3 of a (layout, case) come from a lean run that records only the 41
//! signals the three peaks need and folds them into running maxima
//! (`Evaluator::case_objectives_with`). They must be, to the last bit, the first three of the
//! full J1–J17 of the same co-simulation through `cosim benchmark`'s path (every signal
//! recorded in memory, `CaseSignals::responses`, `criteria`): a running campaign's memo
//! and resume compare objectives by their bits. Checked for actuators and MR dampers, with
//! the default (iterated) exchange, on El Centro 1.0 and two layouts.
//!
//! FMUs packed from the release libraries (`cargo build --release` first); needs the
//! records in `../shared/data/ground-motions` (fails, never skips, without them).

mod common;

use cosim_master::archive::TempDir;
use cosim_studies::benchmark::systems;
use cosim_studies::placement::chromosome::Layout;
use cosim_studies::placement::{Evaluator, Kind, Sources};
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

#[test]
fn lean_objectives_are_the_full_criteria_bit_for_bit() {
    let records = root().join("../shared/data/ground-motions");
    assert!(records.is_dir(), "{} is missing", records.display());
    let tmp = TempDir::new("placement-objectives").unwrap();
    let src = Sources {
        records: Some(records.display().to_string()),
        cases: "elcentro-1.0".into(),
        fmus: Some(fmus(&tmp)),
        normalisers: Some(root().join("results/uncontrolled/normalisers.csv")),
        step: 0.005,
        algorithm: systems::DEFAULT_EXCHANGE,
        yield_scale: None,
    };
    let mut seven: Layout = [0; 20];
    for s in [7, 8, 10, 18, 18, 20, 20] {
        seven[s - 1] += 1;
    }
    let mut two: Layout = [0; 20];
    two[0] = 1;
    two[12] = 1;
    for kind in [Kind::Active, Kind::SemiActive] {
        let ev = Evaluator::new(kind, &src).unwrap();
        for layout in [seven, two] {
            let d = ev.design(&layout).unwrap();
            let lean = ev.case_objectives_with(&layout, 0, &d).unwrap();
            let full = ev
                .run_case_with(&layout, 0, &d)
                .unwrap()
                .criteria(&ev.normalisers[0]);
            println!(
                "{} {layout:?}: J1 {:.6} J2 {:.6} J3 {:.6}",
                kind.name(),
                lean[0],
                lean[1],
                lean[2]
            );
            for k in 0..3 {
                assert_eq!(
                    lean[k].to_bits(),
                    full[k].to_bits(),
                    "{} {layout:?} J{}: lean {:e}, full {:e}",
                    kind.name(),
                    k + 1,
                    lean[k],
                    full[k]
                );
                // a controlled response, normalised by the uncontrolled one: of order 1
                assert!(lean[k] > 0.1 && lean[k] < 3.0, "J{} = {}", k + 1, lean[k]);
            }
        }
    }
}
