//! ns per `MrDamper::step_mut` (physics only, no FMI) at h = 0.005 s, stroke 0.1 m sin(2π f t),
//! 10 V, for each model and f = 1, 2 Hz. Median of 7 repeats of 20 s (4000 steps) each.
//!
//! `cargo bench -p mr-damper --bench step`

use mr_damper::{Inputs, ModelKind, MrDamper, Params};
use std::hint::black_box;
use std::time::Instant;

fn run(kind: ModelKind, freq: f64) -> (f64, f64) {
    let h = 0.005;
    let steps = 4000;
    let w = 2.0 * std::f64::consts::PI * freq;
    let mut times = Vec::new();
    let mut evals = 0usize;
    for _ in 0..7 {
        let mut d = MrDamper::new(kind, Params::default(), 1).unwrap();
        evals = 0;
        let start = Instant::now();
        for k in 0..steps {
            let t = k as f64 * h;
            let inp = Inputs {
                x: 0.1 * (w * t).sin(),
                v: 0.1 * w * (w * t).cos(),
                voltage: 10.0,
            };
            evals += d.step_mut(black_box(&inp), h).unwrap().evaluations;
            black_box(d.outputs(&inp));
        }
        times.push(start.elapsed().as_nanos() as f64 / steps as f64);
    }
    times.sort_by(f64::total_cmp);
    (times[times.len() / 2], evals as f64 / steps as f64)
}

fn main() {
    for kind in [
        ModelKind::ModifiedBoucWen,
        ModelKind::BoucWen,
        ModelKind::Bingham,
    ] {
        for freq in [1.0, 2.0] {
            let (ns, evals) = run(kind, freq);
            println!(
                "mr-damper step_mut {kind:?} h=0.005 s, 0.1 m @ {freq} Hz, 10 V: {ns:.0} ns/step ({evals:.1} rhs evals/step, sinusoid eval included)"
            );
        }
    }
}
