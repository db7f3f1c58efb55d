//! The adapter through the plain `Fmi2Model` trait (no C ABI): start values equal the physics
//! defaults, value references are unique per type, and a run matches `mr-damper` directly.

use fmi2_export::{Causality, Fmi2Model, InstantiateContext, ScalarType, Start};
use mr_damper::{Inputs, ModelKind, MrDamper, Params};
use mr_damper_fmu::{variables as vr, MrDamperFmu};
use std::collections::HashSet;

fn ctx() -> InstantiateContext {
    InstantiateContext {
        instance_name: "d".into(),
        resource_dir: None,
        logging_on: false,
    }
}

#[test]
fn start_values_are_the_physics_defaults() {
    let m = MrDamperFmu::instantiate(&ctx()).unwrap();
    let p = Params::default();
    let expected = [
        (vr::V_MAX, p.v_max),
        (vr::C0A, p.c0a),
        (vr::C0B, p.c0b),
        (vr::K0, p.k0),
        (vr::C1A, p.c1a),
        (vr::C1B, p.c1b),
        (vr::K1, p.k1),
        (vr::X0, p.x0),
        (vr::ALPHA_A, p.alpha_a),
        (vr::ALPHA_B, p.alpha_b),
        (vr::ALPHA_C, p.alpha_c),
        (vr::GAMMA, p.gamma),
        (vr::BETA, p.beta),
        (vr::A, p.a),
        (vr::N, p.n),
        (vr::ETA, p.eta),
        (vr::FC, p.fc),
        (vr::C_BINGHAM, p.c_bingham),
        (vr::F0, p.f0),
        (vr::TOLERANCE, mr_damper::DEFAULT_RTOL),
    ];
    for (r, value) in expected {
        assert_eq!(m.get_real(r).unwrap(), value, "vr {r}");
    }
    assert_eq!(m.get_integer(vr::MODEL).unwrap(), 1);
    assert_eq!(m.get_integer(vr::N_DEVICES).unwrap(), 1);
}

#[test]
fn table_is_consistent() {
    let mut seen = HashSet::new();
    for s in MrDamperFmu::VARIABLES {
        assert!(
            seen.insert((s.scalar_type, s.value_reference)),
            "{} duplicates a vr",
            s.name
        );
        if s.scalar_type == ScalarType::Real && s.causality != Causality::Output {
            assert!(
                matches!(s.start, Start::Real(_)),
                "{} needs a start",
                s.name
            );
        }
    }
    let outputs: HashSet<_> = MrDamperFmu::VARIABLES
        .iter()
        .filter(|s| s.causality == Causality::Output)
        .map(|s| s.value_reference)
        .collect();
    let listed: HashSet<_> = vr::FEEDTHROUGH.iter().map(|(o, _)| *o).collect();
    assert_eq!(outputs, listed);
}

#[test]
fn a_run_through_the_trait_matches_the_physics_crate() {
    for (code, kind) in [
        (1, ModelKind::ModifiedBoucWen),
        (2, ModelKind::BoucWen),
        (3, ModelKind::Bingham),
    ] {
        let mut m = MrDamperFmu::instantiate(&ctx()).unwrap();
        m.set_integer(vr::MODEL, code).unwrap();
        m.set_integer(vr::N_DEVICES, 3).unwrap();
        m.set_real(vr::ETA, 80.0).unwrap();
        m.exit_initialization().unwrap();
        assert!(
            m.set_real(vr::ETA, 90.0).is_err(),
            "fixed after initialization"
        );
        let p = Params {
            eta: 80.0,
            ..Params::default()
        };
        let mut d = MrDamper::new(kind, p, 3).unwrap();
        let h = 0.005;
        for k in 0..600 {
            let t = k as f64 * h;
            let inp = Inputs {
                x: 0.08 * (7.0 * t).sin(),
                v: 0.56 * (7.0 * t).cos(),
                voltage: if k % 200 < 100 { 10.0 } else { 1.5 },
            };
            m.set_real(vr::X, inp.x).unwrap();
            m.set_real(vr::V_IN, inp.v).unwrap();
            m.set_real(vr::VOLTAGE, inp.voltage).unwrap();
            m.do_step(t, h).unwrap();
            d.step_mut(&inp, h).unwrap();
            let o = d.outputs(&inp);
            for (r, value) in [
                (vr::FORCE, o.force),
                (vr::U, o.u),
                (vr::Z, o.z),
                (vr::POWER, o.power),
                (vr::Y, o.y),
                (vr::FORCE_PER_DEVICE, o.force_per_device),
                (vr::ENERGY, o.energy),
            ] {
                assert_eq!(
                    m.get_real(r).unwrap(),
                    value,
                    "model {code} vr {r} step {k}"
                );
            }
        }
        // Direct feedthrough: a new v changes the force before the next step.
        let before = m.get_real(vr::FORCE).unwrap();
        m.set_real(vr::V_IN, 1.0).unwrap();
        assert_ne!(m.get_real(vr::FORCE).unwrap(), before);
    }
}

#[test]
fn invalid_parameters_fail_at_exit_initialization() {
    let mut m = MrDamperFmu::instantiate(&ctx()).unwrap();
    m.set_real(vr::ETA, 0.0).unwrap();
    let e = m.exit_initialization().unwrap_err();
    assert!(e.message.contains("eta"), "{e}");
    // Outputs during initialization come from a provisional damper.
    let mut m = MrDamperFmu::instantiate(&ctx()).unwrap();
    m.set_real(vr::X, 0.1).unwrap();
    let f = m.get_real(vr::FORCE).unwrap();
    // At rest: ẏ = k0 x / (c0 + c1), F = c1 ẏ + k1 (x − x0).
    let p = Params::default();
    let expected = p.c1a * p.k0 * 0.1 / (p.c0a + p.c1a) + p.k1 * (0.1 - p.x0);
    assert!((f - expected).abs() < 1e-12, "{f} vs {expected}");
}
