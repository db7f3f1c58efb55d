//! The benchmark chain end to end on El Centro 1.0: the built-in systems packed from the
//! release libraries (`cargo build --release` first), co-simulated, evaluated.
//! - uncontrolled: J1–J10 against `results/uncontrolled/normalisers.csv` (the building
//!   crate's own run) within 1e-6 (the file's 7 significant digits are the limit);
//! - passive-off / passive-on: the Table 4-1 columns, printed, with the thesis's El Centro 1.0
//!   values as plausibility bounds.
//!
//! Needs the records in `../shared/data/ground-motions` (fails, never skips, without them).

mod common;

use cosim_master::algorithm::Algorithm;
use cosim_master::archive::TempDir;
use cosim_studies::benchmark::{self as bm, systems, CaseResult, Options};
use cosim_studies::evaluation::{self as ev, CaseColumn};
use std::path::PathBuf;

fn fmus(dir: &TempDir) -> PathBuf {
    common::pack_fmus(dir, &["building", "mr_damper", "ground_motion"])
}

fn options(case: &str) -> Options {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let records = root.join("../shared/data/ground-motions");
    assert!(records.is_dir(), "{} is missing", records.display());
    Options {
        records: Some(records),
        cases: bm::select(bm::ten_cases(), case).unwrap(),
        jobs: 2,
        normalisers: Some(root.join("results/uncontrolled/normalisers.csv")),
        algorithm: Algorithm::GaussSeidel,
        progress: false,
    }
}

fn run(v: systems::Variant, dir: &std::path::Path, o: &Options) -> Vec<CaseResult> {
    let spec = systems::build(v, &systems::DEFAULT_LAYOUT, dir, 0.005);
    bm::run_cases(&spec, o).unwrap()
}

#[test]
fn ten_cases_and_the_default_layout() {
    let c = bm::ten_cases();
    assert_eq!(c.len(), 10);
    assert_eq!(c[1].id, "elcentro-1.0");
    assert_eq!(c[9].id, "kobe-1.0");
    assert_eq!(systems::DEFAULT_LAYOUT.iter().sum::<u32>(), 25);
    assert_eq!(
        systems::DEFAULT_LAYOUT.iter().filter(|&&n| n > 0).count(),
        16
    );
    let e = bm::select(c, "elcentro-2.0").unwrap_err();
    assert!(
        e.contains("unknown case") && !e.contains("--records"),
        "{e}"
    );
    // without records only the synthetic cases exist: asking for a record case says how
    let e = bm::select(bm::synthetic_cases(), "elcentro-1.0").unwrap_err();
    assert!(
        e.contains("--records DIR") && e.contains("synthetic-1.0"),
        "{e}"
    );
    let l = systems::parse_layout(&["1"; 20].join(",")).unwrap();
    assert_eq!(l, [1; 20]);
    assert!(systems::parse_layout("1,2").is_err());
}

#[test]
fn el_centro_uncontrolled_reproduces_the_normalisers_and_passive_tables() {
    let dir = TempDir::new("benchmark").unwrap();
    let dir = fmus(&dir);
    let o = options("elcentro-1.0");
    let norms = bm::normalisers(&o, None).unwrap();
    let u = run(systems::Variant::Uncontrolled, &dir, &o);
    let j = u[0].criteria(&norms[0]);
    for (k, x) in j.iter().take(10).enumerate() {
        assert!((x - 1.0).abs() < 1e-6, "uncontrolled J{} = {x}", k + 1);
    }
    assert_eq!(&j[10..], &[0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
    // The co-simulated uncontrolled run as its own normaliser is exactly 1.
    let own = ev::normalisers_from(&u[0].responses);
    assert!(u[0].criteria(&own)[..10].iter().all(|&x| x == 1.0));

    let mut tables = Vec::new();
    for v in [systems::Variant::PassiveOff, systems::Variant::PassiveOn] {
        let r = run(v, &dir, &o);
        tables.push((v.name().to_string(), bm::columns(&r, &norms)));
    }
    println!("{}", ev::write_markdown(&tables));
    let col = |k: usize| -> &CaseColumn { &tables[k].1[0] };
    let (off, on) = (col(0).criteria, col(1).criteria);
    // Thesis El Centro 1.0: P-OFF J1 0.811, P-ON 0.598; ours within ±0.1.
    assert!((off[0] - 0.811).abs() < 0.1, "passive-off J1 {}", off[0]);
    assert!((on[0] - 0.598).abs() < 0.1, "passive-on J1 {}", on[0]);
    assert!(on[0] < off[0] && on[3] < off[3]);
    // J11: one 1000 kN device at 10 V / W_frame; thesis (÷ whole building W) 0.00898.
    assert!(
        (on[10] / 2.0 - 0.00898).abs() < 0.0015,
        "passive-on J11 {}",
        on[10]
    );
    assert!(off[10] < on[10] / 4.0);
    assert_eq!((off[14], on[14], on[15], on[16]), (25.0, 25.0, 0.0, 0.0));
}
