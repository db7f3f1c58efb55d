//! Cost of the modal identifier FMU per sample (one `fmi2DoStep` of 5 ms through the model
//! trait: prefilter on every channel, and every 20th sample an RLS update and the modal map)
//! and per identifier update (the samples that update, and the modal map alone: the real
//! Schur decomposition of the p·m × p·m companion matrix), for 10 sensors (floors 2, 4, …,
//! 20) and 20 sensors. Seeded white inputs; the margin is the real-time budget (5 ms per
//! sample, 100 ms per update) over the cost. `cargo bench -p modal-identifier-fmu --bench step`
//! (`-- 10` or `-- 20`: one configuration).

use fmi2_export::Fmi2Model;
use modal_identifier::{Config, Identifier};
use modal_identifier_fmu::variables as vr;
use rng::{NormalPairs, SplitMix64};
use std::hint::black_box;
use std::time::Instant;

#[path = "../tests/common/mod.rs"]
mod common;

const N: usize = 40_000;

fn row(name: &str, ns: f64, budget_ns: f64) {
    println!("| {name} | {:.2} µs | {:.0}× |", ns / 1e3, budget_ns / ns);
}

fn inputs(n: usize) -> Vec<[f64; 21]> {
    let mut r: NormalPairs<SplitMix64> = NormalPairs::new(42);
    (0..n)
        .map(|_| std::array::from_fn(|_| r.normal()))
        .collect()
}

fn fmu(sensors: usize, data: &[[f64; 21]]) {
    let all: Vec<(String, f64)> = (1..=20).map(|i| (format!("sensor[{i}]"), 1.0)).collect();
    let params: Vec<(&str, f64)> = if sensors == 20 {
        all.iter().map(|(n, x)| (n.as_str(), *x)).collect()
    } else {
        Vec::new()
    };
    let mut m = common::new_fmu(&params);
    m.exit_initialization().unwrap();
    let t0 = Instant::now();
    for (k, s) in data.iter().enumerate() {
        m.set_real(vr::AG, s[20]).unwrap();
        for (i, a) in s[..20].iter().enumerate() {
            m.set_real(vr::A_MEAS + 1 + i as u32, *a).unwrap();
        }
        m.do_step(k as f64 * 0.005, 0.005).unwrap();
    }
    let ns = t0.elapsed().as_nanos() as f64 / data.len() as f64;
    black_box(m.get_real(vr::F_EST + 1).unwrap());
    row(
        &format!("FMU fmi2DoStep per 5 ms sample ({sensors} sensors, order 2)"),
        ns,
        5e6,
    );
}

fn physics(sensors: usize, data: &[[f64; 21]]) {
    let base = vr::BASELINE_DEFAULT;
    let mut id = Identifier::new(Config::chosen(sensors, &base)).unwrap();
    let step = 20 / sensors;
    let mut y = vec![0.0; sensors];
    let (mut upd_ns, mut upd) = (0u128, 0usize);
    for s in data {
        for (j, v) in y.iter_mut().enumerate() {
            *v = s[step * j + step - 1];
        }
        let t0 = Instant::now();
        let stepped = id.push(s[20], &y);
        let dt = t0.elapsed().as_nanos();
        if stepped {
            upd_ns += dt;
            upd += 1;
        }
    }
    row(
        &format!("identifier update: RLS + modal map ({sensors} sensors, order 2)"),
        upd_ns as f64 / upd as f64,
        1e8,
    );
    let reps = 2_000;
    let t0 = Instant::now();
    for _ in 0..reps {
        black_box(id.evaluate_modes());
    }
    row(
        &format!(
            "modal map alone ({0}×{0} companion, {sensors} sensors)",
            2 * sensors
        ),
        t0.elapsed().as_nanos() as f64 / reps as f64,
        1e8,
    );
}

fn main() {
    println!("| step (configuration) | cost | margin to real time |");
    println!("|---|---|---|");
    let data = inputs(N);
    // `-- 10` or `-- 20` runs one configuration (e.g. under callgrind)
    let only: Vec<usize> = std::env::args().filter_map(|a| a.parse().ok()).collect();
    for sensors in [10, 20] {
        if !only.is_empty() && !only.contains(&sensors) {
            continue;
        }
        fmu(sensors, &data);
        physics(sensors, &data);
    }
}
