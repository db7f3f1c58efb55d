//! `placement::assess` (the engine of `cosim place assess`): the worst-case J1–J17 of the
//! layouts of a front file, checked
//!
//! - against the campaign's own objectives: J1–J3 of the assessment are, bit for bit, the
//!   worst case of the lean peaks-only runs the optimiser uses (`case_objectives_with`);
//! - against an independent integrator: J1, J2, J4 and J5 within 1 % of the monolithic
//!   reference (frame, ideal actuators and LQG in one plain-Rust loop, no FMI) with the same
//!   layout, accelerometers (floors 4, 8, 12, 16, 20) and weights;
//! - and the condition column: `below` is yes exactly when the chosen J are all < 1.
//!
//! Cases El Centro 1.0 and Kobe 1.0; the 20-actuator layout of the placement study that keeps
//! J1, J2, J4 and J5 below 1, and a 3-actuator one that does not. FMUs packed from the release
//! libraries (`cargo build --release` first); needs the records in
//! `../shared/data/ground-motions` (fails, never skips, without them).

mod common;

use cosim_master::archive::TempDir;
use cosim_studies::benchmark::systems::{self, Variant, ACTIVE};
use cosim_studies::placement::assess;
use cosim_studies::placement::chromosome::{key, parse_layout};
use cosim_studies::placement::evaluate::{sensor_mask, WEIGHTS};
use cosim_studies::placement::{Evaluator, Kind, Sources};
use cosim_studies::reference::{self, control::Design, Settings};
use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

#[test]
fn assessed_criteria_match_the_campaign_and_the_monolithic_reference() {
    let records = root().join("../shared/data/ground-motions");
    assert!(records.is_dir(), "{} is missing", records.display());
    let tmp = TempDir::new("placement-assess").unwrap();
    let fmus = common::pack_fmus(
        &tmp,
        &["building", "mr_damper", "ground_motion", "controller"],
    );
    let src = Sources {
        records: Some(records.display().to_string()),
        cases: "elcentro-1.0,kobe-1.0".into(),
        fmus: Some(fmus),
        normalisers: Some(root().join("results/uncontrolled/normalisers.csv")),
        step: 0.005,
        algorithm: systems::DEFAULT_EXCHANGE,
        yield_scale: None,
    };
    let ev = Evaluator::new(Kind::Active, &src).unwrap();

    let placed = "0,2,2,3,1,1,1,0,0,1,2,0,1,0,1,1,0,1,1,2";
    let three = "3,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0";
    let header: Vec<String> = (1..=20).map(|k| format!("s{k}")).collect();
    let front = format!(
        "J1,J2,J3,status,{}\n1,1,1,ok,{placed}\n1000,1000,1000,failed,{placed}\n1,1,1,ok,{three}\n",
        header.join(",")
    );
    let file = tmp.path().join("front.csv");
    std::fs::write(&file, front).unwrap();
    let layouts = assess::read_front(&file).unwrap();
    assert_eq!(layouts.iter().map(key).collect::<Vec<_>>(), [placed, three]);

    let rows = assess::assess(&ev, &layouts, 2, 1, &|_, _| {});
    let chosen = assess::parse_criteria("J1,J2,J4,J5").unwrap();
    for r in &rows {
        let j = r.worst.as_ref().unwrap();
        println!(
            "{}: J1 {:.4} J2 {:.4} J4 {:.4} J5 {:.4}",
            key(&r.layout),
            j[0],
            j[1],
            j[3],
            j[4]
        );
        // J1-J3: the optimiser's lean runs, bit for bit
        let d = ev.design(&r.layout).unwrap();
        let mut lean = [0.0f64; 3];
        for c in 0..ev.cases.len() {
            let o = ev.case_objectives_with(&r.layout, c, &d).unwrap();
            for k in 0..3 {
                lean[k] = lean[k].max(o[k]);
            }
        }
        for k in 0..3 {
            assert_eq!(j[k].to_bits(), lean[k].to_bits(), "J{}", k + 1);
        }
        // the monolithic reference, same layout, sensors and weights
        let mut s = Settings::new(0.005, 0.005, Some(records.clone()), &root());
        s.layout = r.layout;
        s.design = Design {
            weights: WEIGHTS,
            n_modes: systems::STUDY_MODES as usize,
            sensors: sensor_mask(),
            saturation: 0,
        };
        let mut reference = [0.0f64; 17];
        for (case, n) in ev.cases.iter().zip(&ev.normalisers) {
            let c = reference::run_case(Variant::Controlled(ACTIVE), case, &s)
                .unwrap()
                .criteria(n);
            for (a, b) in reference.iter_mut().zip(c) {
                *a = a.max(b);
            }
        }
        for &k in &chosen {
            let rel = (j[k] - reference[k]).abs() / reference[k];
            assert!(
                rel < 0.01,
                "{} J{}: co-simulation {:.5}, reference {:.5} ({:.2} %)",
                key(&r.layout),
                k + 1,
                j[k],
                reference[k],
                100.0 * rel
            );
        }
    }
    // the placed 20 actuators keep J1, J2, J4, J5 < 1 on both cases, 3 in storey 1 do not
    assert!(rows[0].meets(&chosen), "{:?}", rows[0].worst);
    assert!(!rows[1].meets(&chosen), "{:?}", rows[1].worst);
    let out = tmp.path().join("assess");
    assess::write(&out, &rows, &chosen, "test front", "elcentro-1.0, kobe-1.0").unwrap();
    let csv = std::fs::read_to_string(out.join("assess.csv")).unwrap();
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(lines.len(), 3);
    assert!(
        lines[1].ends_with(&format!("{placed},yes,")),
        "{}",
        lines[1]
    );
    assert!(lines[2].ends_with(&format!("{three},no,")), "{}", lines[2]);
    let png = std::fs::metadata(out.join("assess.png")).unwrap();
    assert!(png.len() > 1000, "assess.png of {} bytes", png.len());
    let md = std::fs::read_to_string(out.join("assess.md")).unwrap();
    assert!(md.contains("met by **1 of 2** layouts"), "{md}");
    assert_eq!(parse_layout(placed).unwrap(), layouts[0]);

    // three noise seeds: every criterion of the worst case is, per case, the median (the
    // middle one) of the three seeded runs; seed 1 is the FMU's default seed
    let three = assess::assess(&ev, &layouts[..1], 2, 3, &|_, _| {});
    let j3 = three[0].worst.as_ref().unwrap();
    let per_seed: Vec<Vec<[f64; 17]>> = (1..=3)
        .map(|s| {
            let e = ev.with_seed(s);
            e.criteria(&layouts[0])
                .unwrap()
                .iter()
                .zip(&e.normalisers)
                .map(|(r, n)| r.criteria(n))
                .collect()
        })
        .collect();
    assert_eq!(
        per_seed[0],
        ev.criteria(&layouts[0])
            .unwrap()
            .iter()
            .zip(&ev.normalisers)
            .map(|(r, n)| r.criteria(n))
            .collect::<Vec<_>>(),
        "seed 1 is the default"
    );
    assert_ne!(per_seed[0], per_seed[1], "another seed, another noise");
    for k in [0usize, 1, 3, 4] {
        let worst_of_medians = (0..ev.cases.len())
            .map(|c| {
                let mut v: Vec<f64> = per_seed.iter().map(|s| s[c][k]).collect();
                v.sort_by(f64::total_cmp);
                v[1]
            })
            .fold(0.0, f64::max);
        assert_eq!(j3[k], worst_of_medians, "J{}", k + 1);
    }
}

/// `--yield-scale 1.4` (the frame of the thesis's Table C.1): the evaluator runs the frame
/// with the building's yield stresses × 1.4 and normalises by that frame's uncontrolled
/// co-simulation — J1–J3 of the benchmark's 25 devices on Northridge 1.0 within 1 % of the
/// monolithic reference on the same frame, normalised by its own uncontrolled run; Dask
/// workers get the scale; a normalisers file with a yield scale is refused.
#[test]
fn a_yield_scale_evaluates_the_frame_of_that_scale() {
    let records = root().join("../shared/data/ground-motions");
    assert!(records.is_dir(), "{} is missing", records.display());
    let tmp = TempDir::new("placement-yield").unwrap();
    let fmus = common::pack_fmus(
        &tmp,
        &["building", "ground_motion", "controller", "mr_damper"],
    );
    let mut src = Sources {
        records: Some(records.display().to_string()),
        cases: "northridge-1.0".into(),
        fmus: Some(fmus),
        normalisers: Some(root().join("results/uncontrolled/normalisers.csv")),
        step: 0.005,
        algorithm: systems::DEFAULT_EXCHANGE,
        yield_scale: Some(1.4),
    };
    let e = Evaluator::new(Kind::Active, &src).unwrap_err();
    assert!(
        e.contains("--yield-scale") && e.contains("--normalisers"),
        "{e}"
    );
    src.normalisers = None;
    let ev = Evaluator::new(Kind::Active, &src).unwrap();
    let args = ev.eval_args();
    let at = args
        .iter()
        .position(|a| a == "--yield-scale")
        .expect("--yield-scale passed on");
    assert_eq!(args[at + 1], "1.4");
    assert!(!args.iter().any(|a| a == "--normalisers"));

    let layout = systems::DEFAULT_LAYOUT;
    let j = ev.evaluate(&layout).objectives();
    let mut s = Settings::new(0.005, 0.005, Some(records), &root());
    s.frame.fy_column *= 1.4;
    s.frame.fy_beam *= 1.4;
    s.design = Design {
        weights: WEIGHTS,
        n_modes: systems::STUDY_MODES as usize,
        sensors: sensor_mask(),
        saturation: 0,
    };
    let case = &ev.cases[0];
    let unc = reference::run_case(Variant::Uncontrolled, case, &s).unwrap();
    let n = cosim_studies::evaluation::normalisers_from(&unc.responses);
    let reference = reference::run_case(Variant::Controlled(ACTIVE), case, &s)
        .unwrap()
        .criteria(&n);
    for k in 0..3 {
        let rel = (j[k] - reference[k]).abs() / reference[k];
        println!("J{}: {:.4} against {:.4}", k + 1, j[k], reference[k]);
        assert!(rel < 0.01, "J{}: {} against {}", k + 1, j[k], reference[k]);
    }
    // the uncontrolled peak acceleration of that frame (Table C.1: 8.51 m/s²)
    assert!((ev.normalisers[0].peak_accel - unc.responses.peak_accel).abs() < 1e-3 * 8.5);
}
