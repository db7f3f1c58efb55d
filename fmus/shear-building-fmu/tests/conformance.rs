//! The export layer's conformance suites on `shear_building` (misuse, 10 000 random call
//! sequences); the adapter through the trait against the physics crate; presets vs the
//! documented parameter sets in `examples/shear-building/*.csv`.

use fmi2_export::{Experiment, Fmi2Model, InstantiateContext, ScalarType};
use shear_building::{preset, Inputs, Law, ShearBuilding, PRESETS};
use shear_building_fmu::{variables as vr, ShearBuildingFmu};

#[test]
fn misuse_suite() {
    let funcs = fmi2_export::fmi2_functions!(shear_building_fmu);
    let report = fmi2_export::conformance::misuse_suite::<ShearBuildingFmu>(&funcs);
    println!("{report}");
}

#[test]
fn random_sequences() {
    let funcs = fmi2_export::fmi2_functions!(shear_building_fmu);
    let report =
        fmi2_export::conformance::random_sequences::<ShearBuildingFmu>(&funcs, 10_000, 0x7362);
    println!("{report}");
}

fn ctx() -> InstantiateContext {
    InstantiateContext {
        instance_name: "sb".into(),
        resource_dir: None,
        logging_on: false,
    }
}

fn init(m: &mut ShearBuildingFmu) {
    m.setup_experiment(&Experiment {
        start_time: 0.0,
        stop_time: None,
        tolerance: None,
    })
    .unwrap();
    m.enter_initialization().unwrap();
    m.exit_initialization().unwrap();
}

fn set_by_name(m: &mut ShearBuildingFmu, name: &str, value: f64) {
    let s = vr::VARIABLES
        .iter()
        .find(|s| s.name == name)
        .unwrap_or_else(|| panic!("no variable {name}"));
    match s.scalar_type {
        ScalarType::Real => m.set_real(s.value_reference, value).unwrap(),
        ScalarType::Integer => m.set_integer(s.value_reference, value as i32).unwrap(),
        t => panic!("{name}: {t:?}"),
    }
}

/// A deterministic, broadband excitation (held per step).
fn ag(t: f64) -> f64 {
    (7.0 * t).sin() + 0.5 * (23.0 * t).cos() + 0.3 * (2.1 * t).sin()
}

fn run(m: &mut ShearBuildingFmu, steps: usize, h: f64) -> Vec<f64> {
    let mut out = Vec::new();
    for k in 0..steps {
        let t = k as f64 * h;
        m.set_real(vr::AG, ag(t)).unwrap();
        m.set_real(vr::F + 1, 0.01 * (3.0 * t).sin()).unwrap();
        m.do_step(t, h).unwrap();
        for base in [vr::A, vr::X, vr::R, vr::K_NOW] {
            for i in 1..=3 {
                out.push(m.get_real(base + i).unwrap());
            }
        }
        out.push(m.get_real(vr::BASE_SHEAR).unwrap());
    }
    out
}

#[test]
fn example_parameter_sets_equal_the_presets() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples/shear-building");
    let mut seen = 0;
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().and_then(|e| e.to_str()) != Some("csv") {
            continue;
        }
        let text = std::fs::read_to_string(&path).unwrap();
        let id: i32 = text
            .lines()
            .find_map(|l| l.split("preset = ").nth(1))
            .and_then(|s| s.split(';').next())
            .and_then(|s| s.trim().parse().ok())
            .expect("the CSV names its preset");
        let mut by_csv = ShearBuildingFmu::instantiate(&ctx()).unwrap();
        for line in text
            .lines()
            .filter(|l| !l.starts_with('#') && *l != "name,value")
        {
            let (name, value) = line.split_once(',').unwrap();
            set_by_name(&mut by_csv, name, value.parse().unwrap());
        }
        let mut by_preset = ShearBuildingFmu::instantiate(&ctx()).unwrap();
        by_preset.set_integer(vr::PRESET, id).unwrap();
        init(&mut by_csv);
        init(&mut by_preset);
        // the effective parameters read back equal the preset's
        let cfg = (preset(id).unwrap().build)();
        assert_eq!(
            by_preset.get_integer(vr::N_STOREYS).unwrap(),
            cfg.n() as i32
        );
        for (i, s) in cfg.storeys.iter().enumerate() {
            let i = i as u32 + 1;
            assert_eq!(by_preset.get_real(vr::K + i).unwrap(), s.k);
            assert_eq!(by_csv.get_real(vr::M + i).unwrap(), s.m, "{path:?}");
            assert_eq!(by_csv.get_real(vr::K + i).unwrap(), s.k, "{path:?}");
            assert_eq!(by_csv.get_real(vr::CD + i).unwrap(), s.c, "{path:?}");
            if s.law != Law::Linear {
                assert_eq!(by_csv.get_real(vr::BETA + i).unwrap(), s.beta, "{path:?}");
            }
        }
        let (a, b) = (run(&mut by_csv, 600, 0.01), run(&mut by_preset, 600, 0.01));
        for (x, y) in a.iter().zip(&b) {
            assert!(
                (x - y).abs() <= 1e-12 * y.abs().max(1e-6),
                "{path:?}: {x} vs {y}"
            );
        }
        seen += 1;
    }
    assert_eq!(seen, PRESETS.len());
}

#[test]
fn fmu_equals_the_physics_crate() {
    let mut m = ShearBuildingFmu::instantiate(&ctx()).unwrap();
    m.set_integer(vr::PRESET, 6).unwrap();
    init(&mut m);
    let mut b = ShearBuilding::new((preset(6).unwrap().build)(), 0.0).unwrap();
    let h = 0.01;
    let mut u = Inputs::default();
    for k in 0..1200 {
        let t = k as f64 * h;
        u.ag = ag(t);
        u.f[0] = 0.01 * (3.0 * t).sin();
        m.set_real(vr::AG, u.ag).unwrap();
        m.set_real(vr::F + 1, u.f[0]).unwrap();
        m.do_step(t, h).unwrap();
        b.advance(&u, t, h).unwrap();
        let o = b.outputs(&u);
        assert_eq!(m.get_real(vr::X + 2).unwrap(), o.x[1]);
        assert_eq!(m.get_real(vr::A + 1).unwrap(), o.a[0]);
        assert_eq!(m.get_real(vr::X + 3).unwrap(), 0.0); // above n_storeys
    }
    // direct feedthrough: a later set of f[2] changes a[1] and a[2] at once
    let a1 = m.get_real(vr::A + 1).unwrap();
    m.set_real(vr::F + 2, 1.0).unwrap();
    assert!((m.get_real(vr::A + 1).unwrap() - (a1 + 1.0)).abs() < 1e-12);
    assert!(m.set_real(vr::K + 1, 1.0).is_err());
}

#[test]
fn invalid_parameters_fail_at_exit_initialization() {
    for (vr_int, value) in [(vr::N_STOREYS, 21), (vr::PRESET, 9), (vr::STOREY_LAW, 5)] {
        let mut m = ShearBuildingFmu::instantiate(&ctx()).unwrap();
        m.set_integer(vr_int, value).unwrap();
        assert!(m.exit_initialization().is_err(), "{vr_int} = {value}");
    }
    let mut m = ShearBuildingFmu::instantiate(&ctx()).unwrap();
    m.set_integer(vr::DMG_STOREY + 1, 5).unwrap(); // storey 5 of a 2-storey building
    assert!(m.exit_initialization().is_err());
}
