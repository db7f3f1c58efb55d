//! Invariants over seeded random inputs and edge cases: the bound |z| ≤ (A/(γ+β))^(1/n)
//! (γ = β), the sign convention, n_devices scaling, NaN inputs and bad parameters.

mod common;
use common::*;
use mr_damper::{DamperError, Inputs, ModelKind, MrDamper, Params};

fn random_inputs(rng: &mut Rng) -> (Inputs, f64) {
    let inp = Inputs {
        x: rng.uniform(-0.2, 0.2),
        v: rng.uniform(-2.0, 2.0),
        voltage: rng.uniform(-2.0, 12.0),
    };
    (inp, rng.uniform(1e-4, 0.05))
}

#[test]
fn z_stays_within_its_bound_under_random_inputs() {
    for seed in 0..8 {
        let mut rng = Rng::new(seed);
        let mut p = Params::default();
        p.gamma = rng.uniform(10.0, 400.0);
        p.beta = p.gamma;
        p.a = rng.uniform(100.0, 2000.0);
        p.n = if seed % 2 == 0 {
            2.0
        } else {
            rng.uniform(1.0, 3.0)
        };
        let z_max = p.z_max();
        for kind in [ModelKind::ModifiedBoucWen, ModelKind::BoucWen] {
            let mut d = MrDamper::new(kind, p, 1).unwrap();
            let mut reached = 0.0f64;
            for _ in 0..2000 {
                let (inp, h) = random_inputs(&mut rng);
                d.step_mut(&inp, h).unwrap();
                let z = d.outputs(&inp).z;
                assert!(
                    z.abs() <= z_max * (1.0 + 1e-6),
                    "{kind:?} seed {seed}: {z} > {z_max}"
                );
                reached = reached.max(z.abs());
            }
            assert!(
                reached > 0.99 * z_max,
                "the bound is not vacuous: {reached} vs {z_max}"
            );
        }
    }
}

#[test]
fn force_resists_motion_and_scales_with_n_devices() {
    let p = Params::default();
    for kind in ALL_MODELS {
        for voltage in [0.0, 5.0, 10.0] {
            let mut one = MrDamper::new(kind, p, 1).unwrap();
            let mut four = MrDamper::new(kind, p, 4).unwrap();
            for dir in [1.0, -1.0] {
                let inp = Inputs {
                    x: 0.0,
                    v: 0.2 * dir,
                    voltage,
                };
                for _ in 0..100 {
                    one.step_mut(&inp, 0.005).unwrap();
                    four.step_mut(&inp, 0.005).unwrap();
                }
                let (a, b) = (one.outputs(&inp), four.outputs(&inp));
                assert!(
                    a.force * dir > 0.0,
                    "{kind:?} {voltage} V dir {dir}: {}",
                    a.force
                );
                assert!(a.power > 0.0);
                assert_eq!(b.force, 4.0 * a.force);
                assert_eq!(b.force_per_device, a.force);
                assert_eq!(b.energy, 4.0 * a.energy);
                assert_eq!((b.u, b.z, b.y), (a.u, a.z, a.y));
            }
        }
    }
}

#[test]
fn non_finite_inputs_are_errors_and_leave_the_state_unchanged() {
    let mut rng = Rng::new(3);
    for kind in ALL_MODELS {
        let mut d = MrDamper::new(kind, Params::default(), 2).unwrap();
        for _ in 0..50 {
            let (inp, h) = random_inputs(&mut rng);
            d.step_mut(&inp, h).unwrap();
        }
        let before = d.clone();
        let good = Inputs {
            x: 0.01,
            v: 0.1,
            voltage: 3.0,
        };
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            for i in 0..3 {
                let mut inp = good;
                match i {
                    0 => inp.x = bad,
                    1 => inp.v = bad,
                    _ => inp.voltage = bad,
                }
                let e = d.step_mut(&inp, 0.005).unwrap_err();
                assert!(matches!(e, DamperError::NonFiniteInput { .. }), "{e}");
            }
            for h in [bad, 0.0, -0.005] {
                assert!(matches!(
                    d.step_mut(&good, h),
                    Err(DamperError::InvalidStepSize(_))
                ));
            }
        }
        assert_eq!(d, before);
        assert!(d.step_mut(&good, 0.005).is_ok());
    }
}

#[test]
fn bad_parameters_are_rejected() {
    type Breaker = fn(&mut Params);
    let cases: [(&str, Breaker); 6] = [
        ("eta", |p| p.eta = 0.0),
        ("n", |p| p.n = 0.5),
        ("c0a", |p| p.c0a = f64::NAN),
        ("v_max", |p| p.v_max = -1.0),
        ("A", |p| p.a = f64::INFINITY),
        ("c1a", |p| {
            p.c0a = 0.0;
            p.c1a = 0.0
        }),
    ];
    for (name, break_it) in cases {
        let mut p = Params::default();
        break_it(&mut p);
        match MrDamper::new(ModelKind::ModifiedBoucWen, p, 1) {
            Err(DamperError::InvalidParameter { name: n, .. }) => assert_eq!(n, name),
            other => panic!("{name}: {other:?}"),
        }
    }
    assert!(MrDamper::new(ModelKind::BoucWen, Params::default(), 0).is_err());
    let d = MrDamper::new(ModelKind::BoucWen, Params::default(), 1).unwrap();
    assert!(d.clone().with_initial_state(0.0, f64::NAN, 0.0).is_err());
    assert!(d.with_tolerance(0.0).is_err());
}
