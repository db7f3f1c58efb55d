//! What the frame's yielding does to the criteria (`cosim accuracy yielding`,
//! `studies::reference::yielding`), on Northridge 1.0 through the monolithic reference at
//! h = T = 5 ms:
//!
//! - a frame whose yield stresses are scaled by 10⁶ never yields and responds linearly (the
//!   uncontrolled peak floor acceleration of intensity 1.0 is twice that of 0.5), while the
//!   benchmark frame yields and its peak acceleration is capped well below the elastic one;
//! - the table's J2 is the controlled peak over the uncontrolled peak *of the same frame*;
//! - the finding of docs/benchmark-accuracy.md ("The frame's yield strength"): the active
//!   LQG's J2 is above 1 on the benchmark frame and below 0.9 on the frame with 1.4 × its
//!   yield stresses, the frame whose uncontrolled responses match the thesis's Table C.1.
//!
//! Needs the records in `../shared/data/ground-motions` (fails, never skips, without them);
//! run in release.

use cosim_studies::benchmark::{self as bm, systems::Variant};
use cosim_studies::reference::yielding::{yielding, YieldScale};
use cosim_studies::reference::{run_case, Settings};
use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn settings() -> Settings {
    let records = root().join("../shared/data/ground-motions");
    assert!(records.is_dir(), "{} is missing", records.display());
    Settings::new(0.005, 0.005, Some(records), &root())
}

#[test]
fn a_frame_that_never_yields_responds_linearly() {
    let s = settings();
    let mut elastic = s.clone();
    elastic.frame.fy_column *= 1e6;
    elastic.frame.fy_beam *= 1e6;
    let cases = bm::select(bm::ten_cases(), "northridge-0.5,northridge-1.0").unwrap();
    let run = |s: &Settings, c| run_case(Variant::Uncontrolled, c, s).unwrap().responses;
    let (half, full) = (run(&elastic, &cases[0]), run(&elastic, &cases[1]));
    assert_eq!(half.damage.plastic_connections, 0.0);
    assert_eq!(full.damage.plastic_connections, 0.0);
    let ratio = full.peak_accel / half.peak_accel;
    assert!((ratio - 2.0).abs() < 1e-9, "elastic peak ratio {ratio}");
    let benchmark = run(&s, &cases[1]);
    assert!(
        benchmark.damage.plastic_connections > 100.0,
        "the benchmark frame yields on Northridge 1.0: {}",
        benchmark.damage.plastic_connections
    );
    assert!(
        benchmark.peak_accel < 0.6 * full.peak_accel,
        "yielding caps the peak acceleration: {} against {} elastic",
        benchmark.peak_accel,
        full.peak_accel
    );
}

#[test]
fn the_active_j2_above_1_is_the_frame_s_yield_strength() {
    let s = settings();
    let cases = bm::select(bm::ten_cases(), "northridge-1.0").unwrap();
    let tab = yielding(
        &[Variant::parse("active").unwrap()],
        &cases,
        &[YieldScale::both(1.0), YieldScale::both(1.4)],
        &s,
        2,
    )
    .unwrap();
    let col = |name: &str| tab.header.iter().position(|h| h == name).unwrap();
    let (scale, case, j2) = (col("yield_scale"), col("case"), col("J2"));
    let (peak, unc) = (col("peak_accel_m_s2"), col("uncontrolled_peak_accel_m_s2"));
    let row = |x: &str| {
        tab.rows
            .iter()
            .find(|r| r[scale] == x && r[case] == "northridge-1.0")
            .unwrap()
    };
    let num = |r: &Vec<String>, k: usize| r[k].parse::<f64>().unwrap();
    for x in ["1", "1.4"] {
        let r = row(x);
        let ratio = num(r, peak) / num(r, unc);
        assert!(
            (num(r, j2) - ratio).abs() < 2e-4,
            "scale {x}: J2 {} against {ratio}",
            r[j2]
        );
    }
    let (bench, calibrated) = (num(row("1"), j2), num(row("1.4"), j2));
    println!("active J2 on Northridge 1.0: benchmark frame {bench}, 1.4 x yield {calibrated}");
    assert!(bench > 1.0, "benchmark frame: J2 {bench}");
    assert!(calibrated < 0.9, "1.4 x yield stresses: J2 {calibrated}");
    // the uncontrolled frame with 1.4 x yield stresses is the thesis's (Table C.1: 8.51 m/s²)
    let u = num(row("1.4"), unc);
    assert!((u - 8.51).abs() < 0.05 * 8.51, "uncontrolled peak {u}");
}
