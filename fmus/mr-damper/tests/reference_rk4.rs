//! Integrator accuracy: the adaptive DP5(4) result against a very fine fixed-step classical
//! RK4 reference written here from eq. 2-3 and 2-4 (general `powf` form, no fast path),
//! under the same zero-order-hold inputs (h = 5 ms, 1000 RK4 sub-steps per step, so
//! δ·λ ≤ 0.01 and the reference error is ~1e-12 of the peak force).
//!
//! Run with `--nocapture` to see the measured errors per tolerance.

mod common;
use common::*;
use mr_damper::{Inputs, ModelKind, MrDamper, Params};

/// Reference right-hand side on (y, z, u); returns (rates, force).
fn reference_rhs(kind: ModelKind, p: &Params, s: [f64; 3], inp: &Inputs) -> ([f64; 3], f64) {
    let [y, z, u] = s;
    let v = inp.voltage.clamp(0.0, p.v_max);
    let c0 = p.c0a + p.c0b * u;
    let alpha = p.alpha_a + p.alpha_b * u + p.alpha_c * u * u;
    let bw = |w: f64| {
        -p.gamma * w.abs() * z * z.abs().powf(p.n - 1.0) - p.beta * w * z.abs().powf(p.n) + p.a * w
    };
    let udot = -p.eta * (u - v);
    match kind {
        ModelKind::ModifiedBoucWen => {
            let c1 = p.c1a + p.c1b * u;
            let ydot = (alpha * z + c0 * inp.v + p.k0 * (inp.x - y)) / (c0 + c1);
            let f = c1 * ydot + p.k1 * (inp.x - p.x0);
            ([ydot, bw(inp.v - ydot), udot], f)
        }
        ModelKind::BoucWen => {
            let f = c0 * inp.v + p.k0 * (inp.x - p.x0) + alpha * z;
            ([0.0, bw(inp.v), udot], f)
        }
        ModelKind::Bingham => unreachable!(),
    }
}

fn rk4_history(kind: ModelKind, p: &Params, inputs: &[Inputs], h: f64, sub: usize) -> Vec<f64> {
    let mut s = [0.0; 3];
    let d = h / sub as f64;
    let add =
        |s: [f64; 3], k: [f64; 3], c: f64| [s[0] + c * k[0], s[1] + c * k[1], s[2] + c * k[2]];
    inputs
        .iter()
        .map(|inp| {
            for _ in 0..sub {
                let k1 = reference_rhs(kind, p, s, inp).0;
                let k2 = reference_rhs(kind, p, add(s, k1, d / 2.0), inp).0;
                let k3 = reference_rhs(kind, p, add(s, k2, d / 2.0), inp).0;
                let k4 = reference_rhs(kind, p, add(s, k3, d), inp).0;
                for i in 0..3 {
                    s[i] += d / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
                }
            }
            reference_rhs(kind, p, s, inp).1
        })
        .collect()
}

#[test]
fn dp5_matches_fine_rk4_reference() {
    let p = Params::default();
    let h = 0.005;
    let steps = 600; // 3 s
    for kind in [ModelKind::ModifiedBoucWen, ModelKind::BoucWen] {
        for (amp, freq, voltage) in [(0.1, 1.0, 10.0), (0.1, 2.0, 0.0), (0.05, 2.0, 5.0)] {
            let inputs: Vec<Inputs> = (0..steps)
                .map(|k| sinusoid(amp, freq, k as f64 * h, voltage))
                .collect();
            let reference = rk4_history(kind, &p, &inputs, h, 1000);
            let peak = reference.iter().fold(0.0f64, |m, f| m.max(f.abs()));
            for rtol in [1e-6, 1e-8, 1e-9, 1e-10] {
                let mut d = MrDamper::new(kind, p, 1)
                    .unwrap()
                    .with_tolerance(rtol)
                    .unwrap();
                let mut evals = 0;
                let mut err = 0.0f64;
                for (inp, f_ref) in inputs.iter().zip(&reference) {
                    evals += d.step_mut(inp, h).unwrap().evaluations;
                    err = err.max((d.outputs(inp).force - f_ref).abs());
                }
                println!(
                    "{kind:?} {amp} m {freq} Hz {voltage} V rtol={rtol:e}: max |F - F_ref| / peak = {:.2e} (peak {peak:.4e} N), {:.1} evals/step",
                    err / peak,
                    evals as f64 / steps as f64
                );
                let bound = 50.0 * rtol;
                assert!(err <= bound * peak, "{kind:?} rtol {rtol}: {}", err / peak);
                if rtol == mr_damper::DEFAULT_RTOL {
                    assert!(err <= 1e-7 * peak, "{kind:?}: {}", err / peak);
                }
            }
        }
    }
}
