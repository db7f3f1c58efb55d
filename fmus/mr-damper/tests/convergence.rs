//! Dependence on the communication step.
//!
//! 1. With the inputs held, the result is independent of how an interval is split into
//!    communication steps (only the input hold couples the result to h).
//! 2. With a smooth input re-sampled at the start of each step (zero-order hold), the force
//!    converges to the continuous-input solution at first order in h (the order of the hold).
//!    Measured (modified Bouc–Wen, 0.1 m at 1 Hz, 7.5 V): max error / peak force = 14 %, 7 %,
//!    3.5 %, 1.7 % for h = 8, 4, 2, 1 ms. The held velocity lags the stroke by ~h/2·ẋ, which
//!    is comparable to the yield displacement z_max/A ≈ 1.7 mm of this damper.

mod common;
use common::*;
use mr_damper::{Inputs, ModelKind, MrDamper, Params};

#[test]
fn held_inputs_give_the_same_result_for_any_split() {
    let p = Params::default();
    let mut rng = Rng::new(11);
    for kind in ALL_MODELS {
        let inp = Inputs {
            x: 0.013,
            v: 0.45,
            voltage: 6.0,
        };
        let mut one = MrDamper::new(kind, p, 1).unwrap();
        one.step_mut(&inp, 0.1).unwrap();
        let f_one = one.outputs(&inp);
        for _ in 0..5 {
            let mut d = MrDamper::new(kind, p, 1).unwrap();
            let mut t = 0.0;
            while t < 0.1 {
                let h = rng.uniform(1e-4, 0.012).min(0.1 - t);
                d.step_mut(&inp, h).unwrap();
                t += h;
            }
            let f = d.outputs(&inp);
            assert!(
                (f.force - f_one.force).abs() < 1e-7 * f_one.force.abs(),
                "{kind:?}"
            );
            assert!((f.z - f_one.z).abs() < 1e-7 * p.z_max());
            assert!((f.energy - f_one.energy).abs() < 1e-6 * f_one.energy.abs());
        }
    }
}

#[test]
fn zero_order_hold_error_is_first_order_in_h() {
    let p = Params::default();
    let t_end: f64 = 1.024; // a multiple of every h below
    for kind in ALL_MODELS {
        let mut d_fine = MrDamper::new(kind, p, 1).unwrap();
        let h_fine = 1e-5;
        // Reference: sampled every 8 ms (the coarsest grid).
        let mut reference = Vec::new();
        let n_fine = (t_end / h_fine).round() as usize;
        let every = (0.008 / h_fine).round() as usize;
        for k in 0..n_fine {
            let inp = sinusoid(0.1, 1.0, k as f64 * h_fine, 7.5);
            d_fine.step_mut(&inp, h_fine).unwrap();
            if (k + 1) % every == 0 {
                // Compare the state-dependent part: outputs at the exact inputs of the grid time.
                reference.push(
                    d_fine
                        .outputs(&sinusoid(0.1, 1.0, (k + 1) as f64 * h_fine, 7.5))
                        .force,
                );
            }
        }
        let peak = reference.iter().fold(0.0f64, |m, f| m.max(f.abs()));
        let mut errors = Vec::new();
        for h in [0.008f64, 0.004, 0.002, 0.001] {
            let mut d = MrDamper::new(kind, p, 1).unwrap();
            let n = (t_end / h).round() as usize;
            let every = (0.008 / h).round() as usize;
            let mut err = 0.0f64;
            for k in 0..n {
                d.step_mut(&sinusoid(0.1, 1.0, k as f64 * h, 7.5), h)
                    .unwrap();
                if (k + 1) % every == 0 {
                    let f = d
                        .outputs(&sinusoid(0.1, 1.0, (k + 1) as f64 * h, 7.5))
                        .force;
                    err = err.max((f - reference[(k + 1) / every - 1]).abs());
                }
            }
            errors.push(err / peak);
        }
        println!("{kind:?}: ZOH error / peak for h = 8, 4, 2, 1 ms: {errors:.3?}");
        if kind == ModelKind::Bingham {
            // Memoryless in the motion: the force at a grid point depends only on the inputs
            // there and on u, which the motion does not drive, so the hold leaves no error.
            assert!(errors.iter().all(|e| *e < 1e-7), "{errors:?}");
            continue;
        }
        for w in errors.windows(2) {
            let order = (w[0] / w[1]).log2();
            assert!(
                (0.8..1.3).contains(&order),
                "{kind:?}: order {order} ({errors:?})"
            );
        }
        assert!(errors[3] < 0.03, "{kind:?}: {errors:?}");
    }
}
