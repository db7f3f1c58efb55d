//! The adapter through the plain `Fmi2Model` trait: sampling and hold, equality with the
//! controller crate driven directly, the design file parameter, TSKInv with the model
//! shipped in the resources folder (and refused without it), MaxMin's forward-model tolerance,
//! the active law's saturation.

use controller::design::{compute_gains, default_gains, DesignFile};
use controller::{
    Config, Controller, Inputs, Law, Weights, DEFAULT_LAYOUT, DEFAULT_MODES, DEFAULT_SENSORS,
};
use controller_fmu::{variables as vr, ControllerFmu};
use fmi2_export::{Fmi2Model, InstantiateContext};

fn fmu() -> ControllerFmu {
    ControllerFmu::instantiate(&InstantiateContext {
        instance_name: "c".into(),
        resource_dir: None,
        logging_on: false,
    })
    .unwrap()
}

/// The design the FMU computes with its defaults (default layout, sensors, weights, 5 ms).
fn default_design() -> std::sync::Arc<controller::Gains> {
    default_gains(
        DEFAULT_MODES,
        &DEFAULT_LAYOUT,
        &DEFAULT_SENSORS,
        &Weights::default(),
        0.005,
    )
    .unwrap()
}

fn drive(f: &mut ControllerFmu, c: &mut Controller, steps: usize, h: f64) {
    for k in 0..steps {
        let t = k as f64 * h;
        let mut inp = Inputs::default();
        for i in 0..20 {
            let s = (i + 1) as f64;
            inp.a[i] = 0.3 * s / 20.0 * (6.0 * t).sin();
            inp.d[i] = 1e-3 * (6.0 * t).sin();
            inp.dv[i] = 6e-3 * (6.0 * t).cos();
            inp.f_meas[i] = 2e5 * (6.0 * t + 0.3).cos();
            f.set_real(vr::A0 + 1 + i as u32, inp.a[i]).unwrap();
            f.set_real(vr::D0 + 1 + i as u32, inp.d[i]).unwrap();
            f.set_real(vr::DV0 + 1 + i as u32, inp.dv[i]).unwrap();
            f.set_real(vr::F_MEAS0 + 1 + i as u32, inp.f_meas[i])
                .unwrap();
        }
        f.do_step(t, h).unwrap();
        c.advance_mut(t, h, &inp);
    }
}

/// `gains` on the design model `dm` written as the design file `name` in a fresh temporary
/// folder `prefix-<pid>`: (folder, file).
fn write_design(
    prefix: &str,
    name: &str,
    dm: &controller::DesignModel,
    gains: &controller::Gains,
) -> (std::path::PathBuf, std::path::PathBuf) {
    let dir = std::env::temp_dir().join(format!("{prefix}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    DesignFile::new(dm, &building::Params::default(), Some(gains))
        .write(&path)
        .unwrap();
    (dir, path)
}

#[test]
fn the_fmu_equals_the_crate_and_holds_between_samples() {
    let mut f = fmu();
    f.set_integer(vr::LAW, Law::Mcoc as i32).unwrap();
    f.exit_initialization().unwrap();
    let g = default_design();
    let mut c = Controller::new(
        Config {
            law: Law::Mcoc,
            ..Config::default()
        },
        g,
    )
    .unwrap();
    // Communication step 1 ms: one sample every five steps.
    drive(&mut f, &mut c, 203, 0.001);
    assert_eq!(c.samples(), 41);
    for i in 0..20u32 {
        let o = c.outputs();
        assert_eq!(
            f.get_real(vr::VOLTAGE0 + 1 + i).unwrap(),
            o.voltage[i as usize]
        );
        assert_eq!(f.get_real(vr::F_DES0 + 1 + i).unwrap(), o.f_des[i as usize]);
    }
    assert!(f.get_real(vr::F_DES0 + 1).unwrap() != 0.0);
    assert_eq!(
        f.get_real(vr::F_DES0 + 3).unwrap(),
        0.0,
        "no device in storey 3"
    );
    assert_eq!(
        f.get_real(vr::A_MEAS0 + 1).unwrap(),
        0.0,
        "no sensor on floor 1"
    );
    assert!(
        f.set_real(vr::V_MAX, 5.0).is_err(),
        "fixed after initialisation"
    );
}

#[test]
fn a_design_file_sets_the_gains_and_tskinv_without_its_model_is_refused() {
    let dm = controller::DesignModel::new(&building::Params::default(), 3).unwrap();
    let mut layout = [0u32; 20];
    layout[0] = 4;
    let mut mask = [false; 20];
    mask[19] = true;
    let w = Weights::default();
    let g = compute_gains(&dm, &layout, &mask, &w, 0.005).unwrap();
    let (dir, _) = write_design("controller-fmu", "d.json", &dm, &g);
    let mut f = ControllerFmu::instantiate(&InstantiateContext {
        instance_name: "c".into(),
        resource_dir: Some(dir.clone()),
        logging_on: false,
    })
    .unwrap();
    f.set_string(vr::DESIGN, "d.json").unwrap(); // relative: found in the resources folder
    for i in 0..20u32 {
        f.set_integer(vr::N_DEV0 + 1 + i, layout[i as usize] as i32)
            .unwrap();
        f.set_boolean(vr::SENSOR0 + 1 + i, mask[i as usize])
            .unwrap();
    }
    f.set_integer(vr::LAW, Law::Active as i32).unwrap();
    f.exit_initialization().unwrap();
    f.set_real(vr::A0 + 20, 1.0).unwrap();
    for k in 0..10 {
        f.do_step(k as f64 * 0.005, 0.005).unwrap();
    }
    let fd = f.get_real(vr::F_DES0 + 1).unwrap();
    let fa = f.get_real(vr::F_ACT0 + 1).unwrap();
    assert!(fd != 0.0 && fa == fd.clamp(-4e6, 4e6));
    let mut t = fmu();
    t.set_integer(vr::LAW, 5).unwrap();
    let e = t.exit_initialization().unwrap_err();
    assert!(e.message.contains("TSKInv"), "{}", e.message);
    let mut m = fmu();
    m.set_string(vr::DESIGN, "/nonexistent/design.json")
        .unwrap();
    assert!(m.exit_initialization().is_err());
    std::fs::remove_dir_all(&dir).ok();
}

/// A design file made with weight profiles and a ground accelerometer (weights that have no
/// FMU parameter) is used as it is by an FMU whose scalar weights match: the FMU gives the
/// samples of the crate's controller with the file's gains, not those of a flat design.
#[test]
fn a_design_file_keeps_its_weight_profiles_and_ground_accelerometer() {
    let dm = controller::DesignModel::new(&building::Params::default(), 4).unwrap();
    let mut accel_profile = [1.0; 20];
    accel_profile[..3].copy_from_slice(&[4.0; 3]);
    let mut drift_profile = [1.0; 20];
    drift_profile[..5].copy_from_slice(&[2.0; 5]);
    let w = Weights {
        accel_profile,
        drift_profile,
        ground_noise: 0.5,
        ..Weights::default()
    };
    let g = compute_gains(&dm, &DEFAULT_LAYOUT, &DEFAULT_SENSORS, &w, 0.005).unwrap();
    let flat = compute_gains(
        &dm,
        &DEFAULT_LAYOUT,
        &DEFAULT_SENSORS,
        &Weights::default(),
        0.005,
    )
    .unwrap();
    assert_ne!(g.k, flat.k);
    let (dir, path) = write_design("controller-fmu-prof", "profiles.json", &dm, &g);
    let run = |gains: controller::Gains| {
        let mut f = fmu();
        f.set_string(vr::DESIGN, path.to_str().unwrap()).unwrap();
        f.set_integer(vr::LAW, Law::Active as i32).unwrap();
        f.exit_initialization().unwrap();
        let mut c = Controller::new(
            Config {
                law: Law::Active,
                ..Config::default()
            },
            gains.into(),
        )
        .unwrap();
        drive(&mut f, &mut c, 40, 0.005);
        (0..20u32)
            .map(|i| {
                (
                    f.get_real(vr::F_DES0 + 1 + i).unwrap(),
                    c.outputs().f_des[i as usize],
                )
            })
            .collect::<Vec<_>>()
    };
    let with_file = run(g.clone());
    assert!(with_file.iter().any(|(fmu, _)| *fmu != 0.0));
    for (fmu, crate_) in &with_file {
        assert_eq!(fmu, crate_, "the FMU uses the file's gains");
    }
    let against_flat = run(flat);
    assert!(
        against_flat.iter().any(|(fmu, crate_)| fmu != crate_),
        "a flat design gives other samples"
    );
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn tskinv_reads_its_model_from_the_resources_folder_and_equals_the_crate() {
    let res = std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("resources");
    let mut f = ControllerFmu::instantiate(&InstantiateContext {
        instance_name: "c".into(),
        resource_dir: Some(res.clone()),
        logging_on: false,
    })
    .unwrap();
    assert_eq!(
        f.get_string(vr::TSK_INVERSE).unwrap(),
        "tskinv-inverse.json"
    );
    f.set_integer(vr::LAW, Law::TskInv as i32).unwrap();
    f.exit_initialization().unwrap();
    let tsk = std::sync::Arc::new(controller::tsk::TskInv {
        inverse: controller::tsk::TskMap::load(&res.join("tskinv-inverse.json"), 0.005, true)
            .unwrap(),
        forward: None,
    });
    let g = default_design();
    let mut c = Controller::new(
        Config {
            law: Law::TskInv,
            tsk: Some(tsk),
            ..Config::default()
        },
        g,
    )
    .unwrap();
    drive(&mut f, &mut c, 400, 0.005);
    let mut nonzero = 0;
    for i in 0..20u32 {
        let v = f.get_real(vr::VOLTAGE0 + 1 + i).unwrap();
        assert_eq!(v, c.outputs().voltage[i as usize]);
        assert!((0.0..=10.0).contains(&v));
        nonzero += usize::from(v > 0.0);
    }
    assert!(nonzero > 0);
    // A forward model that is not a force model is refused.
    let mut b = ControllerFmu::instantiate(&InstantiateContext {
        instance_name: "c".into(),
        resource_dir: Some(res),
        logging_on: false,
    })
    .unwrap();
    b.set_integer(vr::LAW, Law::TskInv as i32).unwrap();
    b.set_string(vr::TSK_FORWARD, "tskinv-inverse.json")
        .unwrap();
    assert!(b.exit_initialization().is_err());
}

/// `input_timing` = 1: the inputs set before the step at t are used at the next step, the
/// first step uses those set during initialisation; 2 is refused.
#[test]
fn input_timing_uses_the_inputs_one_step_later() {
    let h = 0.005;
    let a = |k: usize| 0.5 * (7.0 * k as f64 * h).sin() + 0.1;
    let (mut start, mut end) = (fmu(), fmu());
    end.set_integer(vr::INPUT_TIMING, 1).unwrap();
    for f in [&mut start, &mut end] {
        f.set_integer(vr::LAW, Law::Active as i32).unwrap();
        f.set_real(vr::A0 + 20, a(0)).unwrap(); // the value of the initial exchange
        f.exit_initialization().unwrap();
    }
    for k in 0..200 {
        let t = k as f64 * h;
        start.set_real(vr::A0 + 20, a(k)).unwrap();
        end.set_real(vr::A0 + 20, a(k + 1)).unwrap(); // Gauss-Seidel: the value at t + h
        start.do_step(t, h).unwrap();
        end.do_step(t, h).unwrap();
        for i in 1..=20 {
            assert_eq!(
                start.get_real(vr::F_DES0 + i).unwrap(),
                end.get_real(vr::F_DES0 + i).unwrap(),
                "f_des[{i}] after step {k}"
            );
        }
    }
    assert!(start.get_real(vr::F_DES0 + 1).unwrap() != 0.0);
    let mut bad = fmu();
    bad.set_integer(vr::INPUT_TIMING, 2).unwrap();
    let e = bad.exit_initialization().unwrap_err();
    assert!(format!("{e:?}").contains("input_timing = 2"), "{e:?}");
}

/// MaxMin's forward model integrates at `forward_tolerance`: the FMU passes it to the
/// controller (its voltages equal the crate's with the same tolerance), the default is the
/// crate's, and a tolerance outside (0, 0.01] is refused at initialization, naming it.
#[test]
fn maxmin_forward_tolerance_reaches_the_forward_model_and_is_checked() {
    let g = default_design();
    assert_eq!(
        Config::default().forward_tolerance,
        controller::runtime::DEFAULT_FORWARD_TOLERANCE
    );
    for tol in [None, Some(1e-9)] {
        let mut f = fmu();
        f.set_integer(vr::LAW, Law::MaxMin as i32).unwrap();
        if let Some(t) = tol {
            f.set_real(vr::FORWARD_TOLERANCE, t).unwrap();
        }
        f.exit_initialization().unwrap();
        let mut c = Controller::new(
            Config {
                law: Law::MaxMin,
                forward_tolerance: tol.unwrap_or(Config::default().forward_tolerance),
                ..Config::default()
            },
            g.clone(),
        )
        .unwrap();
        drive(&mut f, &mut c, 400, 0.005);
        for i in 0..20u32 {
            assert_eq!(
                f.get_real(vr::VOLTAGE0 + 1 + i).unwrap().to_bits(),
                c.outputs().voltage[i as usize].to_bits(),
                "tolerance {tol:?}, storey {}",
                i + 1
            );
        }
    }
    for bad in [0.0, 0.02] {
        let mut f = fmu();
        f.set_integer(vr::LAW, Law::MaxMin as i32).unwrap();
        let refused_at_set = f.set_real(vr::FORWARD_TOLERANCE, bad).is_err();
        if !refused_at_set {
            let e = f.exit_initialization().unwrap_err().to_string();
            assert!(e.contains("tolerance"), "{bad}: {e}");
        }
    }
}

#[test]
fn the_saturation_parameter_reaches_the_active_law_and_is_checked() {
    // A capacity of 20 kN per device, far below the demand of `drive`'s inputs: the FMU with
    // `saturation` 0 and 1 equals the crate with the same setting bit for bit, and the two
    // settings give different forces.
    let g = default_design();
    let mut forces = Vec::new();
    for sat in [0, 1] {
        let mut f = fmu();
        f.set_integer(vr::LAW, Law::Active as i32).unwrap();
        f.set_real(vr::F_CAPACITY, 2e4).unwrap();
        f.set_integer(vr::SATURATION, sat).unwrap();
        f.exit_initialization().unwrap();
        let mut c = Controller::new(
            Config {
                law: Law::Active,
                f_capacity: 2e4,
                saturation: sat,
                ..Config::default()
            },
            g.clone(),
        )
        .unwrap();
        drive(&mut f, &mut c, 200, 0.005);
        let fa: Vec<f64> = (0..20u32)
            .map(|i| f.get_real(vr::F_ACT0 + 1 + i).unwrap())
            .collect();
        for (i, x) in fa.iter().enumerate() {
            assert_eq!(
                x.to_bits(),
                c.outputs().f_act[i].to_bits(),
                "storey {}",
                i + 1
            );
        }
        forces.push(fa);
    }
    assert_ne!(forces[0], forces[1]);
    let mut f = fmu();
    f.set_integer(vr::LAW, Law::Active as i32).unwrap();
    if f.set_integer(vr::SATURATION, 2).is_ok() {
        let e = f.exit_initialization().unwrap_err().to_string();
        assert!(e.contains("saturation"), "{e}");
    }
}
