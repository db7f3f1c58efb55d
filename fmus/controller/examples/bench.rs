//! Cost of the design (gains at initialisation) and of one controller sample, per law:
//! `cargo run --release -p controller --example bench -- [n_modes] [samples]`.
//! Layout: the study's Table 3-4 layout; inputs: a deterministic pseudo-response.

use controller::design::default_gains;
use controller::{Config, Controller, Inputs, Law, Weights, DEFAULT_SENSORS, N};
use std::time::Instant;

const STUDY_LAYOUT: [u32; N] = [2, 3, 0, 2, 0, 2, 1, 0, 3, 2, 1, 1, 2, 1, 1, 0, 1, 1, 1, 1];

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let modes: usize = args.get(1).and_then(|s| s.parse().ok()).unwrap_or(20);
    let samples: usize = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(10_748);
    let t0 = Instant::now();
    let gains = default_gains(
        modes,
        &STUDY_LAYOUT,
        &DEFAULT_SENSORS,
        &Weights::default(),
        0.005,
    )
    .expect("design");
    println!(
        "design ({modes} modes, {} states): {:.1} ms",
        gains.order(),
        t0.elapsed().as_secs_f64() * 1e3
    );
    let inputs: Vec<Inputs> = (0..samples)
        .map(|k| {
            let t = k as f64 * 0.005;
            let mut inp = Inputs::default();
            for i in 0..N {
                let w = 1.0 + 0.3 * i as f64;
                inp.a[i] = (w * t).sin() * (1.0 + 0.05 * i as f64);
                inp.d[i] = 1e-3 * (w * t).sin();
                inp.dv[i] = 1e-3 * w * (w * t).cos();
                inp.f_meas[i] = 1e5 * (w * t + 0.3).sin();
            }
            inp.ag = (2.0 * t).sin();
            inp
        })
        .collect();
    for law in [Law::Active, Law::Coc, Law::Mcoc, Law::MaxMin, Law::Lyapunov] {
        let cfg = Config {
            law,
            ..Config::default()
        };
        let mut c = Controller::new(cfg, gains.clone()).expect("controller");
        let t0 = Instant::now();
        let mut acc = 0.0;
        for inp in &inputs {
            c.sample_mut(inp);
            acc += c.outputs().voltage[19] + c.outputs().f_des[0] * 1e-9;
        }
        let dt = t0.elapsed().as_secs_f64();
        println!(
            "{:>10}: {samples} samples {:.3} ms, {:.2} µs/sample (checksum {acc:.12e})",
            law.name(),
            dt * 1e3,
            dt / samples as f64 * 1e6
        );
    }
}
