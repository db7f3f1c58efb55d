//! The voltage filter u̇ = −η(u − v) in every model: closed form from rest, a switching
//! command (exact piecewise solution) and the clamp of the command to [0, v_max].

mod common;
use common::*;
use mr_damper::{Inputs, MrDamper, Params};

#[test]
fn filter_from_rest_matches_closed_form_in_every_model() {
    let p = Params::default();
    for kind in ALL_MODELS {
        for voltage in [2.5, 10.0] {
            let samples = run_sinusoid(kind, p, 0.1, 1.0, voltage, 0.005, 200);
            for s in &samples {
                let exact = voltage * (1.0 - (-p.eta * s.t).exp());
                assert!(
                    (s.out.u - exact).abs() < 1e-7 * p.v_max,
                    "{kind:?} t={}: {} vs {exact}",
                    s.t,
                    s.out.u
                );
            }
        }
    }
}

#[test]
fn filter_follows_a_switching_command_and_the_clamp() {
    let p = Params::default();
    let mut rng = Rng::new(7);
    for kind in ALL_MODELS {
        let mut d = MrDamper::new(kind, p, 1).unwrap();
        let mut u_exact = 0.0;
        for _ in 0..400 {
            let cmd = rng.uniform(-3.0, 13.0);
            let h = rng.uniform(0.001, 0.02);
            let inp = Inputs {
                x: rng.uniform(-0.1, 0.1),
                v: rng.uniform(-0.5, 0.5),
                voltage: cmd,
            };
            d.step_mut(&inp, h).unwrap();
            let v = cmd.clamp(0.0, p.v_max);
            u_exact = v + (u_exact - v) * (-p.eta * h).exp();
            let u = d.outputs(&inp).u;
            assert!(
                (u - u_exact).abs() < 1e-6 * p.v_max,
                "{kind:?}: {u} vs {u_exact}"
            );
            assert!((-1e-9..=p.v_max + 1e-9).contains(&u));
        }
    }
}
