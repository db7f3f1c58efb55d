//! The monitoring truth over three records: tangent lateral frequencies, tangent storey
//! stiffness of the equivalent shear model and the hinge counts at every step (CSV), the
//! drops of the first frequency and of the most-softened storey, and the cost of one
//! evaluation.
//!
//! ```text
//! cargo run --release -p building --example monitor_truth -- --records DIR --out DIR
//! ```
//!
//! `--records DIR` (required): the folder of northridge_1994_sylmar_360.txt,
//! kobe_1995_jma_ns.txt and elcentro_1940_ns.txt. Writes `truth_<record>_<scale>.csv` into
//! `--out` (default `results/monitor-truth`): time, f1…f5 \[Hz\], k1…k20 \[N/m\], the active
//! and yielded hinge ends (totals), the status.

use building::banded::BandCholesky;
use building::monitor_truth::{
    active_masks, tangent_stiffness, HingeSummary, Monitor, Truth, N_MODES,
};
use building::{response, Frame, Params, Settings, Simulator};
use ground_motion::{Record, Units};
use std::fmt::Write as _;
use std::path::PathBuf;
use std::time::Instant;

#[path = "../common/mod.rs"]
mod common;
use common::arg;

const CASES: [(&str, &str, f64); 3] = [
    ("northridge", "northridge_1994_sylmar_360.txt", 1.0),
    ("kobe", "kobe_1995_jma_ns.txt", 1.0),
    ("elcentro", "elcentro_1940_ns.txt", 0.5),
];

fn main() -> Result<(), String> {
    let args: Vec<String> = std::env::args().collect();
    let records = arg(&args, "--records")
        .map(PathBuf::from)
        .ok_or("--records DIR is required: the folder of the three record files")?;
    let out = PathBuf::from(arg(&args, "--out").unwrap_or("results/monitor-truth".into()));
    std::fs::create_dir_all(&out).map_err(|e| e.to_string())?;
    let frame = Frame::benchmark(Params::default());
    let mon = Monitor::new(&frame);
    let (f0, k0) = (mon.elastic.frequencies, mon.elastic.storey_stiffness);
    println!("elastic f = {f0:.4?} Hz");

    for (name, file, scale) in CASES {
        let rec = Record::read(records.join(file), Units::Auto).map_err(|e| e.to_string())?;
        let mut sim =
            Simulator::new(frame.clone(), Settings::default()).map_err(|e| e.to_string())?;
        let h = sim.settings.dt;
        let ag = rec.resample(h, scale);
        sim.initialize_mut(ag[0], &[0.0; 20]);
        let mut csv = String::new();
        write!(csv, "time_s").unwrap();
        (1..=N_MODES).for_each(|k| write!(csv, ",f{k}_Hz").unwrap());
        (1..=20).for_each(|i| write!(csv, ",k{i}_N_m").unwrap());
        writeln!(csv, ",active_hinges,yielded_hinges,status").unwrap();
        let mut last: Option<(Vec<u8>, Truth)> = None;
        let (mut evals, mut eval_time, mut fallbacks) = (0u32, 0.0, 0u32);
        let mut min_f1 = (f0[0], 0.0);
        let mut min_ratio = [1.0f64; 20];
        let mut worst_t = [0.0f64; 20];
        let mut sim_time = 0.0;
        for (n, &g) in ag.iter().enumerate().skip(1) {
            let t0 = Instant::now();
            sim.step_mut(g, &[0.0; 20])
                .map_err(|e| format!("step {n}: {e}"))?;
            sim_time += t0.elapsed().as_secs_f64();
            let mask = active_masks(&sim.elements);
            let truth = if mask.iter().all(|&m| m == 0) {
                mon.elastic
            } else if let Some((_, t)) = last.as_ref().filter(|(m, _)| *m == mask) {
                *t
            } else {
                let t0 = Instant::now();
                let t = mon.evaluate(&sim.frame, &mask);
                eval_time += t0.elapsed().as_secs_f64();
                evals += 1;
                // (untimed) did the subspace iteration converge, or was the dense fallback used?
                let k = tangent_stiffness(&sim.frame, &mask);
                if BandCholesky::new(k)
                    .ok()
                    .and_then(|c| mon.frequencies_subspace(&sim.frame, &c))
                    .is_none()
                {
                    fallbacks += 1;
                }
                last = Some((mask, t));
                t
            };
            let time = n as f64 * h;
            if truth.frequencies[0] < min_f1.0 {
                min_f1 = (truth.frequencies[0], time);
            }
            for i in 0..20 {
                let r = truth.storey_stiffness[i] / k0[i];
                if r < min_ratio[i] {
                    (min_ratio[i], worst_t[i]) = (r, time);
                }
            }
            let hs = HingeSummary::of(&sim.frame, &sim.elements, None);
            write!(csv, "{time:.3}").unwrap();
            truth
                .frequencies
                .iter()
                .for_each(|f| write!(csv, ",{f:.6e}").unwrap());
            truth
                .storey_stiffness
                .iter()
                .for_each(|k| write!(csv, ",{k:.6e}").unwrap());
            writeln!(
                csv,
                ",{},{},{}",
                hs.active_total,
                response::plastic_connections(&sim),
                truth.status
            )
            .unwrap();
        }
        let path = out.join(format!("truth_{name}_{scale:.1}.csv"));
        std::fs::write(&path, csv).map_err(|e| e.to_string())?;
        let worst = (0..20)
            .min_by(|&a, &b| min_ratio[a].total_cmp(&min_ratio[b]))
            .unwrap();
        let end = mon.evaluate_states(&sim.frame, &sim.elements);
        println!(
            "{name} x{scale}: f1 min {:.4} Hz ({:+.1} %) at {:.2} s; most softened storey {} k/k0 min {:.3} ({:+.1} %) at {:.2} s; \
             at the end f1 {:.4} Hz, {} ends yielded so far; {} evaluations over {} steps ({} dense fallbacks), {:.0} µs each; stepping {:.0} µs/step",
            min_f1.0,
            100.0 * (min_f1.0 / f0[0] - 1.0),
            min_f1.1,
            worst + 1,
            min_ratio[worst],
            100.0 * (min_ratio[worst] - 1.0),
            worst_t[worst],
            end.frequencies[0],
            response::plastic_connections(&sim),
            evals,
            ag.len() - 1,
            fallbacks,
            1e6 * eval_time / evals.max(1) as f64,
            1e6 * sim_time / (ag.len() - 1) as f64,
        );
        println!("  min k/k0 per storey: {:.3?}", min_ratio);
        println!("  wrote {}", path.display());
    }
    Ok(())
}
