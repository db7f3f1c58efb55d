//! The export layer's conformance suites on `ground_motion` (misuse, 10 000 random call
//! sequences), and the adapter through the trait: the synthetic default and a record file
//! play back as the physics crate does; a missing file is an error at exit initialization.

use fmi2_export::{Experiment, Fmi2Model, InstantiateContext};
use ground_motion::{Record, Synthetic, Units};
use ground_motion_fmu::{variables as vr, GroundMotionFmu};

#[test]
fn misuse_suite() {
    let funcs = fmi2_export::fmi2_functions!(ground_motion_fmu);
    let report = fmi2_export::conformance::misuse_suite::<GroundMotionFmu>(&funcs);
    println!("{report}");
}

#[test]
fn random_sequences() {
    let funcs = fmi2_export::fmi2_functions!(ground_motion_fmu);
    let report =
        fmi2_export::conformance::random_sequences::<GroundMotionFmu>(&funcs, 10_000, 0x676d);
    println!("{report}");
}

fn ctx() -> InstantiateContext {
    InstantiateContext {
        instance_name: "gm".into(),
        resource_dir: None,
        logging_on: false,
    }
}

fn start(m: &mut GroundMotionFmu) {
    m.setup_experiment(&Experiment {
        start_time: 0.0,
        stop_time: None,
        tolerance: None,
    })
    .unwrap();
    m.enter_initialization().unwrap();
    m.exit_initialization().unwrap();
}

#[test]
fn synthetic_default_through_the_trait() {
    let mut m = GroundMotionFmu::instantiate(&ctx()).unwrap();
    m.set_real(vr::SCALE, 2.0).unwrap();
    start(&mut m);
    let rec = Synthetic::default().generate().unwrap();
    assert_eq!(m.get_real(vr::AG).unwrap(), 0.0);
    let h = 0.0123;
    for k in 0..2000 {
        m.do_step(k as f64 * h, h).unwrap();
        let t = (k + 1) as f64 * h;
        let got = m.get_real(vr::AG).unwrap();
        assert!((got - 2.0 * rec.at(t)).abs() < 1e-12, "t {t}");
    }
    assert!((m.get_real(vr::PGA).unwrap() - 2.0 * 0.3 * 9.81).abs() < 1e-12);
    assert_eq!(m.get_real(vr::END_TIME).unwrap(), 20.0);
    assert!(m.set_real(vr::SCALE, 1.0).is_err());
}

#[test]
fn record_file_and_errors() {
    let dir = std::env::temp_dir().join(format!("gm-fmu-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join("r.txt");
    std::fs::write(&p, "# t a\n0 0\n0.02 100\n0.04 -50\n").unwrap();
    let mut m = GroundMotionFmu::instantiate(&ctx()).unwrap();
    m.set_string(vr::RECORD, p.to_str().unwrap()).unwrap();
    m.set_string(vr::UNITS, "gal").unwrap();
    start(&mut m);
    let r = Record::read(p.to_str().unwrap(), Units::CmPerS2).unwrap();
    for (k, want) in [(1, 0.5), (2, 1.0), (3, 0.25), (4, -0.5), (5, 0.0)] {
        m.do_step((k - 1) as f64 * 0.01, 0.01).unwrap();
        let got = m.get_real(vr::AG).unwrap();
        assert!((got - want).abs() < 1e-15 && (got - r.at(k as f64 * 0.01)).abs() < 1e-15);
    }
    let mut bad = GroundMotionFmu::instantiate(&ctx()).unwrap();
    bad.set_string(vr::RECORD, "/nonexistent/record.txt")
        .unwrap();
    assert!(bad.exit_initialization().is_err());
    let mut bad = GroundMotionFmu::instantiate(&ctx()).unwrap();
    bad.set_string(vr::UNITS, "furlongs").unwrap();
    assert!(bad.exit_initialization().is_err());
}

/// Reads during initialization see the parameters set so far: the motion built for a read
/// is dropped by every later set (scale, seed, record, units), and the motion kept at exit
/// is that of the final parameters.
#[test]
fn initialization_reads_follow_every_set() {
    let mut m = GroundMotionFmu::instantiate(&ctx()).unwrap();
    m.enter_initialization().unwrap();
    let pga1 = m.get_real(vr::PGA).unwrap();
    assert_eq!(m.get_real(vr::PGA).unwrap(), pga1, "a repeated read");
    m.set_real(vr::SCALE, 3.0).unwrap();
    let pga3 = m.get_real(vr::PGA).unwrap();
    assert!(
        (pga3 - 3.0 * pga1).abs() < 1e-12 * pga3,
        "{pga3} vs 3 × {pga1}"
    );
    m.set_integer(vr::SEED, 5).unwrap();
    let seed5 = Synthetic {
        seed: 5,
        ..Synthetic::default()
    }
    .generate()
    .unwrap();
    let want_t = 2.0;
    m.setup_experiment(&Experiment {
        start_time: want_t,
        stop_time: None,
        tolerance: None,
    })
    .unwrap();
    assert!((m.get_real(vr::AG).unwrap() - 3.0 * seed5.at(want_t)).abs() < 1e-12);
    let dir = std::env::temp_dir().join(format!("gm-fmu-init-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join("r.txt");
    std::fs::write(&p, "0 0\n0.02 100\n0.04 -50\n").unwrap();
    m.set_string(vr::RECORD, p.to_str().unwrap()).unwrap();
    m.set_string(vr::UNITS, "gal").unwrap();
    assert!(
        (m.get_real(vr::PGA).unwrap() - 3.0).abs() < 1e-12,
        "3 × 100 gal"
    );
    m.set_string(vr::UNITS, "m/s2").unwrap();
    assert!(
        (m.get_real(vr::PGA).unwrap() - 300.0).abs() < 1e-9,
        "3 × 100 m/s²"
    );
    m.exit_initialization().unwrap();
    assert!((m.get_real(vr::PGA).unwrap() - 300.0).abs() < 1e-9);
    assert_eq!(m.get_real(vr::END_TIME).unwrap(), 0.04);
    std::fs::remove_dir_all(&dir).ok();
}
