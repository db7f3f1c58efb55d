//! The export layer's conformance suites on `identifier` (misuse, random call sequences) and
//! the adapter through the trait: the FMU identifies `shear_building` presets in a loop.

use fmi2_export::{Experiment, Fmi2Model, InstantiateContext, ScalarType};
use identifier_fmu::{variables as vr, IdentifierFmu};
use shear_building::{preset, Inputs, ShearBuilding};

#[test]
fn misuse_suite() {
    let funcs = fmi2_export::fmi2_functions!(identifier_fmu);
    let report = fmi2_export::conformance::misuse_suite::<IdentifierFmu>(&funcs);
    println!("{report}");
}

#[test]
fn random_sequences() {
    let funcs = fmi2_export::fmi2_functions!(identifier_fmu);
    let report = fmi2_export::conformance::random_sequences::<IdentifierFmu>(&funcs, 2_000, 0x1d);
    println!("{report}");
}

fn set(m: &mut IdentifierFmu, name: &str, value: f64) {
    let s = vr::VARIABLES
        .iter()
        .find(|s| s.name == name)
        .unwrap_or_else(|| panic!("{name}"));
    match s.scalar_type {
        ScalarType::Real => m.set_real(s.value_reference, value).unwrap(),
        _ => m.set_integer(s.value_reference, value as i32).unwrap(),
    }
}

/// Broadband deterministic excitation.
fn ag(t: f64) -> f64 {
    (3.0 * t).sin() + 0.6 * (7.3 * t).cos() + 0.4 * (1.7 * t).sin() + 0.3 * (13.0 * t).sin()
}

/// The identifier FMU (preset, algorithm) on the shear_building preset, 20 s at 100 Hz.
fn run(plant: i32, algorithm: i32, noise: f64) -> IdentifierFmu {
    run_with(plant, algorithm, noise, &[])
}

/// [`run`] with further parameters set before initialisation.
fn run_with(plant: i32, algorithm: i32, noise: f64, extra: &[(&str, f64)]) -> IdentifierFmu {
    let cfg = (preset(plant).unwrap().build)();
    let n = cfg.n();
    let mut b = ShearBuilding::new(cfg, 0.0).unwrap();
    let ctx = InstantiateContext {
        instance_name: "id".into(),
        resource_dir: None,
        logging_on: false,
    };
    let mut m = IdentifierFmu::instantiate(&ctx).unwrap();
    set(&mut m, "preset", plant as f64);
    set(&mut m, "algorithm", algorithm as f64);
    set(&mut m, "noise_ratio", noise);
    set(&mut m, "sigma_a", 0.02);
    for (name, v) in extra {
        set(&mut m, name, *v);
    }
    m.setup_experiment(&Experiment {
        start_time: 0.0,
        stop_time: None,
        tolerance: None,
    })
    .unwrap();
    m.enter_initialization().unwrap();
    m.exit_initialization().unwrap();
    let h = 0.01;
    for k in 0..2000 {
        let t = k as f64 * h;
        let u = Inputs {
            ag: ag(t),
            ..Default::default()
        };
        let o = b.outputs(&u);
        m.set_real(vr::AG, u.ag).unwrap();
        for i in 0..n {
            m.set_real(vr::A_MEAS + 1 + i as u32, o.a[i]).unwrap();
        }
        m.do_step(t, h).unwrap();
        b.advance(&u, t, h).unwrap();
    }
    m
}

#[test]
fn ukf_identifies_the_2dof_building() {
    let m = run(2, 3, 0.01);
    for (i, truth) in [12.0, 10.0].iter().enumerate() {
        let k = m.get_real(vr::K_HAT + 1 + i as u32).unwrap();
        assert!((k - truth).abs() < 0.02 * truth, "k_hat[{}] = {k}", i + 1);
    }
    let c = m.get_real(vr::C_HAT + 1).unwrap();
    assert!((c - 0.6).abs() < 0.05 * 0.6, "c_hat[1] = {c}");
}

#[test]
fn amff_rls_tracks_the_2dof_damage() {
    let m = run(5, 6, 0.01);
    let k2 = m.get_real(vr::K_HAT + 2).unwrap();
    assert!(
        (k2 - 5.0).abs() < 0.05 * 5.0,
        "k_hat[2] = {k2} (true 5 after the damage)"
    );
    let l = m.get_real(vr::LAMBDA_K + 2).unwrap();
    assert!((0.9..=1.0).contains(&l), "lambda_k[2] = {l}");
}

#[test]
fn invalid_combinations_are_refused_at_initialisation() {
    let ctx = InstantiateContext {
        instance_name: "id".into(),
        resource_dir: None,
        logging_on: false,
    };
    let mut m = IdentifierFmu::instantiate(&ctx).unwrap();
    set(&mut m, "algorithm", 7.0);
    set(&mut m, "n_storeys", 1.0);
    m.setup_experiment(&Experiment {
        start_time: 0.0,
        stop_time: None,
        tolerance: None,
    })
    .unwrap();
    m.enter_initialization().unwrap();
    assert!(m.exit_initialization().is_err());
}

#[test]
fn an_unknown_input_timing_is_refused_at_initialisation() {
    let ctx = InstantiateContext {
        instance_name: "id".into(),
        resource_dir: None,
        logging_on: false,
    };
    let mut m = IdentifierFmu::instantiate(&ctx).unwrap();
    set(&mut m, "input_timing", 2.0);
    m.enter_initialization().unwrap();
    let e = m.exit_initialization().unwrap_err();
    assert!(format!("{e:?}").contains("input_timing = 2"), "{e:?}");
}

#[test]
fn the_excitation_aware_update_and_the_standard_deviations_through_the_adapter() {
    // AMFF-RLS and UKF with update = 1 on the 2DOF damage case (k2 10 → 5 at 5 s)
    for alg in [6, 3] {
        let m = run_with(5, alg, 0.01, &[("update", 1.0)]);
        let k2 = m.get_real(vr::K_HAT + 2).unwrap();
        let sd2 = m.get_real(vr::SD_K + 2).unwrap();
        assert!(
            (k2 - 5.0).abs() < 0.05 * 5.0,
            "algorithm {alg}: k_hat[2] = {k2}"
        );
        assert!(
            sd2 > 0.0 && sd2 < 0.05 * 5.0,
            "algorithm {alg}: sd_k[2] = {sd2}"
        );
        // storeys above n_storeys report 0
        assert_eq!(m.get_real(vr::SD_K + 3).unwrap(), 0.0);
    }
}

#[test]
fn bias_compensation_reaches_the_engine_and_is_refused_where_it_does_not_apply() {
    // AMFF-RLS, update = 1, compensated (sigma_a = sigma_ag = 0.01 as the added noise's
    // order): it runs and tracks the 2DOF drop; the same with the UKF, with update = 0 or
    // with an unknown value is refused at initialisation, naming the setting
    let m = run_with(5, 6, 0.01, &[("update", 1.0), ("bias_compensation", 1.0)]);
    let k2 = m.get_real(vr::K_HAT + 2).unwrap();
    assert!((k2 - 5.0).abs() < 0.1 * 5.0, "k_hat[2] = {k2}");
    let ctx = InstantiateContext {
        instance_name: "id".into(),
        resource_dir: None,
        logging_on: false,
    };
    for (params, want) in [
        (
            &[
                ("algorithm", 3.0),
                ("update", 1.0),
                ("bias_compensation", 1.0),
            ][..],
            "bias compensation needs",
        ),
        (
            &[
                ("algorithm", 6.0),
                ("update", 0.0),
                ("bias_compensation", 1.0),
            ][..],
            "bias compensation needs",
        ),
        (&[("bias_compensation", 2.0)][..], "bias_compensation = 2"),
    ] {
        let mut m = IdentifierFmu::instantiate(&ctx).unwrap();
        for (n, v) in params {
            set(&mut m, n, *v);
        }
        m.enter_initialization().unwrap();
        let e = m.exit_initialization().unwrap_err();
        assert!(format!("{e:?}").contains(want), "{params:?}: {e:?}");
    }
}

#[test]
fn an_unknown_update_is_refused_at_initialisation() {
    let ctx = InstantiateContext {
        instance_name: "id".into(),
        resource_dir: None,
        logging_on: false,
    };
    let mut m = IdentifierFmu::instantiate(&ctx).unwrap();
    set(&mut m, "update", 2.0);
    m.enter_initialization().unwrap();
    let e = m.exit_initialization().unwrap_err();
    assert!(format!("{e:?}").contains("update = 2"), "{e:?}");
}

#[test]
fn bad_sensors_and_the_damage_alarm_through_the_adapter() {
    // UKF, update = 1, on the 2DOF damage case (k2 10 → 5 at 5 s); a NaN burst on a_meas[2]
    // over 8.0-8.3 s, a_meas[1] stuck at 0 from 15 s
    let cfg = (preset(5).unwrap().build)();
    let mut b = ShearBuilding::new(cfg, 0.0).unwrap();
    let ctx = InstantiateContext {
        instance_name: "id".into(),
        resource_dir: None,
        logging_on: false,
    };
    let mut m = IdentifierFmu::instantiate(&ctx).unwrap();
    for (name, v) in [
        ("preset", 5.0),
        ("algorithm", 3.0),
        ("noise_ratio", 0.01),
        ("sigma_a", 0.02),
        ("update", 1.0),
    ] {
        set(&mut m, name, v);
    }
    let int = |m: &IdentifierFmu, v: u32| m.get_integer(v).unwrap();
    assert_eq!(int(&m, vr::SENSOR_CHECK), 1);
    m.enter_initialization().unwrap();
    m.exit_initialization().unwrap();
    let h = 0.01;
    for k in 0..2000 {
        let t = k as f64 * h;
        let u = Inputs {
            ag: ag(t),
            ..Default::default()
        };
        let o = b.outputs(&u);
        let a1 = if t >= 15.0 { 0.0 } else { o.a[0] };
        let a2 = if (8.0..8.3).contains(&t) {
            f64::NAN
        } else {
            o.a[1]
        };
        m.set_real(vr::AG, u.ag).unwrap();
        m.set_real(vr::A_MEAS + 1, a1).unwrap();
        m.set_real(vr::A_MEAS + 2, a2).unwrap();
        m.do_step(t, h).unwrap();
        b.advance(&u, t, h).unwrap();
        let st2 = int(&m, vr::SENSOR_STATUS + 2);
        assert_eq!(st2, if (8.0..8.3).contains(&t) { 3 } else { 0 }, "t = {t}");
        for v in [vr::K_HAT + 1, vr::K_HAT + 2, vr::SD_K + 1, vr::SD_K + 2] {
            assert!(m.get_real(v).unwrap().is_finite(), "t = {t}");
        }
        if t > 12.0 && t < 15.0 {
            assert_eq!(int(&m, vr::N_BAD_SENSORS), 0);
        }
    }
    // a_meas[1] stuck: reported, storeys 1 and 2 frozen
    assert_eq!(int(&m, vr::SENSOR_STATUS + 1), 1);
    assert_eq!(int(&m, vr::SENSOR_STATUS_AG), 0);
    assert_eq!(int(&m, vr::N_BAD_SENSORS), 1);
    assert_eq!((int(&m, vr::FROZEN + 1), int(&m, vr::FROZEN + 2)), (1, 1));
    // the real loss of storey 2 alarmed after the damage, storey 1 not
    assert_eq!((int(&m, vr::ALARM + 1), int(&m, vr::ALARM + 2)), (0, 1));
    assert_eq!(int(&m, vr::ALARM_ANY), 1);
    let t2 = m.get_real(vr::ALARM_TIME + 2).unwrap();
    assert!(t2 > 5.0 && t2 < 8.0, "alarm_time[2] = {t2}");
    assert_eq!(m.get_real(vr::ALARM_FIRST_TIME).unwrap(), t2);
    assert_eq!(m.get_real(vr::ALARM_TIME + 1).unwrap(), -1.0);
    let size = m.get_real(vr::ALARM_SIZE + 2).unwrap();
    assert!((size - 0.5).abs() < 0.1, "alarm_size[2] = {size}");
    assert!(m.get_real(vr::ALARM_CONFIDENCE + 2).unwrap() > 3.0);
    // storeys above n_storeys
    assert_eq!(int(&m, vr::ALARM + 3), 0);
    assert_eq!(m.get_real(vr::ALARM_TIME + 3).unwrap(), -1.0);
}
