//! Where the frame softens: the tangent storey stiffness of the monitoring truth
//! (`building::monitor_truth`, equivalent shear-model k_i) smoothed by the identifier's
//! exponential window (memory 10 s), as a loss `1 − k_i,win / k_i,elastic` per storey, at the
//! peak of the windowed mode-2 loss `D = 1 − (f2_win/f2_el)²` — the figure behind the damage
//! alarm's "global" region (docs/monitoring.md). Uncontrolled frame, no sensors, no prelude.
//!
//! ```text
//! cargo run --release -p cosim-studies --example frame_storey_loss -- --records DIR [--cases northridge-1.0,kobe-1.0]
//! ```

use building::monitor_truth::{active_masks, Monitor, Truth};
use building::{Frame, Params, Settings, Simulator};
use cosim_studies::benchmark::{select, ten_cases};
use ground_motion::{Record, Units};
use std::path::PathBuf;

fn arg(args: &[String], key: &str) -> Option<String> {
    args.iter()
        .position(|a| a == key)
        .and_then(|i| args.get(i + 1).cloned())
}

fn main() -> Result<(), String> {
    let args: Vec<String> = std::env::args().collect();
    let records = arg(&args, "--records")
        .map(PathBuf::from)
        .ok_or("--records DIR is required: the folder of the benchmark's record files")?;
    let which = arg(&args, "--cases").unwrap_or("northridge-1.0,kobe-1.0".into());
    for case in select(ten_cases(), &which)? {
        let rec = Record::read(records.join(&case.file), Units::Auto).map_err(|e| e.to_string())?;
        let ag = rec.resample(0.005, case.scale);
        let frame = Frame::benchmark(Params::default());
        let mon = Monitor::new(&frame);
        let mut sim = Simulator::new(frame, Settings::default()).map_err(|e| e.to_string())?;
        sim.initialize_mut(ag[0], &[0.0; 20]);
        let (k_el, f2_el) = (mon.elastic.storey_stiffness, mon.elastic.frequencies[1]);
        // the identifier's window per 5 ms sample: (1 − λ)/r with λ = 0.99, r = 20
        let a = 0.01 / 20.0;
        let (mut k_win, mut f2_win) = (k_el, f2_el);
        let mut last: Option<(Vec<u8>, Truth)> = None;
        let mut best = (0.0f64, 0.0f64, [0.0f64; 20]);
        for (n, &g) in ag.iter().enumerate().skip(1) {
            sim.step_mut(g, &[0.0; 20]).map_err(|e| e.to_string())?;
            let mask = active_masks(&sim.elements);
            let truth = if mask.iter().all(|&m| m == 0) {
                mon.elastic
            } else if let Some((_, t)) = last.as_ref().filter(|(m, _)| *m == mask) {
                *t
            } else {
                let t = mon.evaluate(&sim.frame, &mask);
                last = Some((mask, t));
                t
            };
            for (w, k) in k_win.iter_mut().zip(truth.storey_stiffness) {
                *w += a * (k - *w);
            }
            f2_win += a * (truth.frequencies[1] - f2_win);
            let d = 1.0 - (f2_win / f2_el).powi(2);
            if d > best.1 {
                best = (
                    n as f64 * sim.settings.dt,
                    d,
                    std::array::from_fn(|i| 1.0 - k_win[i] / k_el[i]),
                );
            }
        }
        let losses: Vec<String> = best.2.iter().map(|l| format!("{l:.3}")).collect();
        println!(
            "{}: windowed D peak {:.3} at {:.1} s; windowed storey loss 1…20 then: {}",
            case.id,
            best.1,
            best.0,
            losses.join(" ")
        );
    }
    Ok(())
}
