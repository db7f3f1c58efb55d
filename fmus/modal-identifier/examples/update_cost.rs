//! Cost of one identifier update (RLS step and modal map) with 10 floor channels and 0, 1, 3
//! or 16 device-force channels: `cargo run --release -p modal-identifier --example
//! update_cost`. Random inputs (the cost does not depend on them); prints the regressor
//! length n and the mean time per update, the RLS step alone and with the modal map.

use modal_identifier::rls::{History, Rls};
use modal_identifier::{Config, Identifier};
use std::time::Instant;

fn main() {
    let (m, updates) = (10, 20_000);
    let base = [0.26173, 0.75543, 1.30581, 1.83849, 2.42011];
    let mut state = 0x9e37_79b9_7f4a_7c15_u64;
    let mut next = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    };
    println!("| force channels | regressor n | RLS step [µs] | update with modal map [µs] |");
    println!("|---|---|---|---|");
    for q in [0usize, 1, 3, 16] {
        let mut rls = Rls::with_inputs(m, 2, 1 + q, 0.99, 1e3).unwrap();
        let mut h = History::with_inputs(m, 2, 1 + q);
        let (mut u, mut y) = (vec![0.0; 1 + q], vec![0.0; m]);
        let t = Instant::now();
        for _ in 0..updates {
            u.iter_mut().for_each(|v| *v = next());
            y.iter_mut().for_each(|v| *v = next());
            rls.update_inputs(&h, &u, &y);
            h.push_inputs(&u, &y);
        }
        let rls_us = t.elapsed().as_secs_f64() * 1e6 / updates as f64;
        let mut id = Identifier::new(Config::chosen(m, &base).with_forces(q)).unwrap();
        let samples = updates / 4 * id.config.ratio;
        let t = Instant::now();
        for _ in 0..samples {
            y.iter_mut().for_each(|v| *v = next());
            for v in u.iter_mut().skip(1) {
                *v = 1e5 * next();
            }
            id.push_forces(next(), &u[1..], &y);
        }
        let all_us = t.elapsed().as_secs_f64() * 1e6 / (updates / 4) as f64;
        println!("| {q} | {} | {rls_us:.1} | {all_us:.1} |", rls.n());
    }
}
