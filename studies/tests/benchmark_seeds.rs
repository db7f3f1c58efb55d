//! `cosim benchmark --seeds N` on El Centro 1.0: the systems with a controller run once per
//! sensor-noise seed and the table holds the per-criterion medians; a system without a
//! controller runs once.
//! - the table's J1–J14 of COC are the medians of the three runs in seeds.csv (computed here
//!   from the file, not by the module);
//! - the three COC runs differ (the seed reaches the controller FMU) and seed 1 is the
//!   single run of `--seeds 1`;
//! - passive-off has one row in seeds.csv and its table column is that run;
//! - `--seeds 0` is an error.
//!
//! Needs the records in `../shared/data/ground-motions` (fails, never skips, without them).

mod common;

use cosim_master::archive::TempDir;
use cosim_studies::benchmark::{self as bm, systems, BenchmarkArgs};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

fn args(fmus: &Path, out: PathBuf, seeds: u64) -> BenchmarkArgs {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let records = root.join("../shared/data/ground-motions");
    assert!(records.is_dir(), "{} is missing", records.display());
    BenchmarkArgs {
        systems: vec!["coc".into(), "passive-off".into()],
        records: Some(records.display().to_string()),
        out,
        cases: "elcentro-1.0".into(),
        jobs: 1,
        fmus: Some(fmus.to_path_buf()),
        layout: None,
        sensors: None,
        normalisers: Some(root.join("results/uncontrolled/normalisers.csv")),
        algorithm: systems::DEFAULT_EXCHANGE,
        step: systems::DEFAULT_COUPLING_STEP,
        control_step: systems::DEFAULT_CONTROL_STEP,
        design: None,
        seeds,
        yield_scale: 1.0,
    }
}

/// (system, criterion) → values of the table.csv column of the one case.
fn table(path: &Path) -> BTreeMap<(String, String), f64> {
    let text = std::fs::read_to_string(path).unwrap();
    text.lines()
        .skip(1)
        .map(|l| {
            let f: Vec<&str> = l.split(',').collect();
            ((f[1].to_string(), f[0].to_string()), f[2].parse().unwrap())
        })
        .collect()
}

/// system → rows of J1..J14 of seeds.csv, in seed order.
fn seed_rows(path: &Path) -> BTreeMap<String, Vec<(u64, Vec<f64>)>> {
    let text = std::fs::read_to_string(path).unwrap();
    let mut m: BTreeMap<String, Vec<(u64, Vec<f64>)>> = BTreeMap::new();
    for l in text.lines().skip(1) {
        let f: Vec<&str> = l.split(',').collect();
        assert_eq!(f[1], "elcentro-1.0");
        let j = f[3..17].iter().map(|x| x.parse().unwrap()).collect();
        m.entry(f[0].to_string())
            .or_default()
            .push((f[2].parse().unwrap(), j));
    }
    m
}

fn median3(mut v: [f64; 3]) -> f64 {
    v.sort_by(f64::total_cmp);
    v[1]
}

#[test]
fn the_table_holds_the_medians_over_the_noise_seeds() {
    let dir = TempDir::new("benchmark-seeds").unwrap();
    let fmus = common::pack_fmus(
        &dir,
        &["building", "mr_damper", "ground_motion", "controller"],
    );
    let three = dir.path().join("three");
    let one = dir.path().join("one");
    bm::benchmark(&args(&fmus, three.clone(), 3)).unwrap();
    bm::benchmark(&args(&fmus, one.clone(), 1)).unwrap();
    assert!(
        !one.join("seeds.csv").exists(),
        "one seed writes no seeds.csv"
    );

    let rows = seed_rows(&three.join("seeds.csv"));
    let coc = &rows["coc"];
    assert_eq!(
        coc.iter().map(|r| r.0).collect::<Vec<_>>(),
        [1, 2, 3],
        "COC runs seeds 1, 2, 3"
    );
    assert_eq!(rows["passive-off"].len(), 1, "no controller: one run");

    let t3 = table(&three.join("table.csv"));
    let t1 = table(&one.join("table.csv"));
    for j in 0..14 {
        let key = |s: &str| (s.to_string(), format!("J{}", j + 1));
        let m = median3([coc[0].1[j], coc[1].1[j], coc[2].1[j]]);
        let t = t3[&key("coc")];
        assert!(
            (t - m).abs() <= 1e-12 * m.abs().max(1e-300),
            "COC J{}: table {t}, median of the seeds {m}",
            j + 1
        );
        // seed 1 of the ensemble is the one run of --seeds 1 (the FMU's default seed)
        assert_eq!(coc[0].1[j], t1[&key("coc")], "COC J{} seed 1", j + 1);
        assert_eq!(
            t3[&key("passive-off")],
            t1[&key("passive-off")],
            "passive-off J{}",
            j + 1
        );
    }
    // the seed reaches the controller: another noise draw, other switching
    let j2: Vec<f64> = coc.iter().map(|r| r.1[1]).collect();
    assert!(
        j2[0] != j2[1] && j2[1] != j2[2],
        "COC J2 over seeds 1-3: {j2:?}"
    );
    let spread = std::fs::read_to_string(three.join("spread.md")).unwrap();
    assert!(spread.contains("| coc | 3 | J2 |"), "{spread}");

    let e = bm::benchmark(&args(&fmus, dir.path().join("zero"), 0)).unwrap_err();
    assert!(e.contains("--seeds"), "{e}");
}
