//! Bingham model (eq. 2-2) against its closed form: with the command held from rest,
//! u(t) = v (1 − e^(−ηt)) and F = fc·sgn(ẋ)·u + c·ẋ + f0 at the held ẋ.

mod common;
use common::*;
use mr_damper::{Inputs, ModelKind, MrDamper, Params};

#[test]
fn bingham_force_matches_closed_form() {
    let p = Params::default();
    let h = 0.005;
    for voltage in [0.0, 2.5, 7.5, 10.0, 14.0] {
        let samples = run_sinusoid(ModelKind::Bingham, p, 0.1, 1.5, voltage, h, 800);
        let v = voltage.min(p.v_max);
        let peak = peak_force(&samples);
        for s in &samples {
            let u = v * (1.0 - (-p.eta * s.t).exp());
            let sgn = if s.inputs.v > 0.0 {
                1.0
            } else if s.inputs.v < 0.0 {
                -1.0
            } else {
                0.0
            };
            let f = p.fc * sgn * u + p.c_bingham * s.inputs.v + p.f0;
            assert!(
                (s.out.force - f).abs() <= 1e-7 * peak,
                "V={voltage} t={}: {} vs {f}",
                s.t,
                s.out.force
            );
            assert!((s.out.u - u).abs() <= 1e-8 * p.v_max);
        }
    }
}

#[test]
fn bingham_coulomb_term_vanishes_at_rest() {
    let mut d = MrDamper::new(ModelKind::Bingham, Params::default(), 1).unwrap();
    let inp = Inputs {
        x: 0.02,
        v: 0.0,
        voltage: 10.0,
    };
    for _ in 0..200 {
        d.step_mut(&inp, 0.005).unwrap();
    }
    let out = d.outputs(&inp);
    assert!((out.force - Params::default().f0).abs() < 1e-9);
    assert!((out.u - 10.0).abs() < 1e-6);
}
