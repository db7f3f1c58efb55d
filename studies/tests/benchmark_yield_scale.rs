//! `cosim benchmark --yield-scale S`: the built-in systems on a frame with its yield
//! stresses × S, normalised by the uncontrolled system of that frame.
//! - the co-simulated active system on Northridge 1.0 at S = 1.4 (the FMUs' `fy_column`,
//!   `fy_beam` set by the command) is within 1 % of the monolithic reference on the frame
//!   with the same yield stresses, normalised by that reference's own uncontrolled run: the
//!   scale reaches the building FMU and the normalisers are of the same frame;
//! - its J2 is below 1 there (0.82; 1.05 on the benchmark frame: docs/benchmark-accuracy.md,
//!   "The frame's yield strength");
//! - the uncontrolled responses it co-simulated are written as `normalisers.csv`, equal to
//!   the reference's uncontrolled run of that frame;
//! - a normalisers file with a yield scale, and a scale ≤ 0, are refused before any run;
//! - an SSP system whose building sets `fy_beam` is refused with the benchmark frame's
//!   normalisers found by the search, and runs with a normalisers file given.
//!
//! Needs the records in `../shared/data/ground-motions` (fails, never skips, without them).

mod common;

use cosim_master::archive::TempDir;
use cosim_studies::benchmark::{self as bm, systems, BenchmarkArgs};
use cosim_studies::evaluation::normalisers_from;
use cosim_studies::reference::{run_case, Settings};
use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn records() -> PathBuf {
    let r = root().join("../shared/data/ground-motions");
    assert!(r.is_dir(), "{} is missing", r.display());
    r
}

fn args(fmus: &Path, out: PathBuf, yield_scale: f64) -> BenchmarkArgs {
    BenchmarkArgs {
        systems: vec!["active".into()],
        records: Some(records().display().to_string()),
        out,
        cases: "northridge-1.0".into(),
        jobs: 1,
        fmus: Some(fmus.to_path_buf()),
        layout: None,
        sensors: None,
        normalisers: None,
        algorithm: systems::DEFAULT_EXCHANGE,
        step: systems::DEFAULT_COUPLING_STEP,
        control_step: systems::DEFAULT_CONTROL_STEP,
        design: None,
        seeds: 1,
        yield_scale,
    }
}

/// criterion → value of the table.csv column of the one case and system.
fn column(path: &Path) -> Vec<(String, f64)> {
    let text = std::fs::read_to_string(path).unwrap();
    text.lines()
        .skip(1)
        .map(|l| {
            let f: Vec<&str> = l.split(',').collect();
            (f[0].to_string(), f[2].parse().unwrap())
        })
        .collect()
}

#[test]
fn a_yield_scale_runs_and_normalises_the_frame_of_that_scale() {
    let dir = TempDir::new("benchmark-yield-scale").unwrap();
    let fmus = common::pack_fmus(&dir, &["building", "ground_motion", "controller"]);
    let out = dir.path().join("out");
    bm::benchmark(&args(&fmus, out.clone(), 1.4)).unwrap();
    let cosim = column(&out.join("table.csv"));

    let mut s = Settings::new(0.005, 0.005, Some(records()), &root());
    s.frame.fy_column *= 1.4;
    s.frame.fy_beam *= 1.4;
    let case = &bm::select(bm::ten_cases(), "northridge-1.0").unwrap()[0];
    let unc = run_case(systems::Variant::Uncontrolled, case, &s).unwrap();
    let active = run_case(systems::Variant::Controlled(systems::ACTIVE), case, &s).unwrap();
    let reference = active.criteria(&normalisers_from(&unc.responses));
    for (k, name) in [(0, "J1"), (1, "J2"), (3, "J4"), (4, "J5")] {
        let c = cosim.iter().find(|(n, _)| n == name).unwrap().1;
        let r = reference[k];
        println!("{name}: co-simulation {c:.4}, reference {r:.4}");
        assert!((c - r).abs() < 0.01 * r, "{name}: {c} against {r}");
    }
    let j2 = cosim.iter().find(|(n, _)| n == "J2").unwrap().1;
    assert!(j2 < 1.0, "active J2 on the frame of yield scale 1.4: {j2}");
    // the co-simulated uncontrolled responses are written as a normalisers file: they are
    // the reference's uncontrolled run of the same frame
    let t = cosim_studies::evaluation::NormaliserTable::read(&out.join("normalisers.csv")).unwrap();
    let n = t.get(&case.file, case.scale).expect("the case's row");
    let rel = (n.peak_accel - unc.responses.peak_accel).abs() / unc.responses.peak_accel;
    assert!(
        rel < 1e-3,
        "uncontrolled peak {} against {}",
        n.peak_accel,
        unc.responses.peak_accel
    );
    assert!(n.plastic_connections > 100.0, "{}", n.plastic_connections);
}

#[test]
fn a_yield_scale_with_a_normalisers_file_or_not_positive_is_refused() {
    let dir = TempDir::new("benchmark-yield-scale-bad").unwrap();
    let out = dir.path().join("out");
    let mut a = args(dir.path(), out.clone(), 1.4);
    a.normalisers = Some(root().join("results/uncontrolled/normalisers.csv"));
    let e = bm::benchmark(&a).unwrap_err();
    assert!(
        e.contains("--yield-scale") && e.contains("--normalisers"),
        "{e}"
    );
    for bad in [0.0, -1.0, f64::NAN] {
        let e = bm::benchmark(&args(dir.path(), out.clone(), bad)).unwrap_err();
        assert!(
            e.contains("--yield-scale") && e.contains("> 0"),
            "{bad}: {e}"
        );
    }
    assert!(!out.exists(), "nothing is written");
}

/// An SSP system whose building sets its beams' yield stress (`fy_beam`) away from the
/// benchmark's: with the normalisers file found by the search (the benchmark frame's) it is
/// refused, naming the parameter; with a normalisers file given it runs.
#[test]
fn a_system_with_another_frame_needs_its_own_normalisers() {
    let dir = TempDir::new("benchmark-other-frame").unwrap();
    let fmus = common::pack_fmus(&dir, &["building", "ground_motion"]);
    let mut spec = cosim_studies::benchmark::export::builtin_spec("uncontrolled", &fmus).unwrap();
    spec.param(
        "bldg",
        "fy_beam",
        cosim_master::system::Value::Real(1.4 * building::Params::default().fy_beam),
    );
    let ssp = dir.path().join("stronger-beams");
    std::fs::create_dir_all(ssp.join("resources")).unwrap();
    let sources: Vec<String> = spec
        .components
        .iter()
        .map(|c| c.source.display().to_string())
        .collect();
    let ssd = cosim_master::ssp::write_ssd(&spec, &sources).unwrap();
    std::fs::write(ssp.join("SystemStructure.ssd"), ssd).unwrap();
    for (rel, text) in cosim_master::ssp::write_ssvs(&spec).unwrap() {
        std::fs::write(ssp.join(rel), text).unwrap();
    }
    let mut a = args(&fmus, dir.path().join("out"), 1.0);
    a.systems = vec![ssp.display().to_string()];
    a.cases = "elcentro-0.5".into();
    let e = bm::benchmark(&a).unwrap_err();
    assert!(
        e.contains("bldg.fy_beam") && e.contains("--normalisers"),
        "{e}"
    );
    a.normalisers = Some(root().join("results/uncontrolled/normalisers.csv"));
    bm::benchmark(&a).unwrap();
    assert!(dir.path().join("out/table.csv").is_file());
}
