//! The frame's frequency damage alarm over the ten benchmark cases × noise seeds: per-run
//! CSV, per-case table (detection delay, missed detections, false alarms), and the sweep of
//! the alarm's settings on separate tuning seeds.
//!
//! ```text
//! cargo run --release -p cosim-studies --example frame_alarm -- --records DIR [--out DIR] [--seeds N] [--sensors even|all]
//! ```
//!
//! Reported seeds 1…N (default 10); tuning seeds 11…10+N (the sweep, `sweep_<sensors>.md`).
//! The table uses `AlarmConfig::default()`.

use cosim_studies::benchmark::ten_cases;
use cosim_studies::monitoring::campaign::{
    evaluate, runs_csv, simulate, sweep, sweep_configs, sweep_md, table_md,
};
use cosim_studies::monitoring::run::Sensors;
use cosim_studies::monitoring::AlarmConfig;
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
    let out = PathBuf::from(arg(&args, "--out").unwrap_or("results/monitoring/alarm".into()));
    std::fs::create_dir_all(&out).map_err(|e| e.to_string())?;
    let n: u64 = arg(&args, "--seeds")
        .map_or(Ok(10), |s| s.parse())
        .map_err(|e| format!("--seeds: {e}"))?;
    let (label, sensors) = match arg(&args, "--sensors").as_deref().unwrap_or("even") {
        "even" => ("even_floors", Sensors::controller()),
        "all" => ("all_floors", Sensors::all_floors()),
        s => return Err(format!("--sensors even|all, not {s}")),
    };
    let report: Vec<u64> = (1..=n).collect();
    let tune: Vec<u64> = (11..=10 + n).collect();
    let all: Vec<u64> = report.iter().chain(&tune).copied().collect();
    let t0 = std::time::Instant::now();
    let cases = simulate(&records, &ten_cases(), &all, &sensors, &mut |c, s, t| {
        println!(
            "{} seed {s}: D_peak {:.4} at {:.1} s, first active hinge {:?} s ({:.0} s)",
            c.id,
            t.peak,
            t.t_peak,
            t.first_hinge,
            t0.elapsed().as_secs_f64()
        );
    })?;
    let rows = sweep(&cases, &tune, &sweep_configs())?;
    std::fs::write(out.join(format!("sweep_{label}.md")), sweep_md(&rows))
        .map_err(|e| e.to_string())?;
    let cfg = AlarmConfig::default();
    for (name, seeds) in [("", &report), ("_tuning_seeds", &tune)] {
        let scored = evaluate(&cases, seeds, &cfg)?;
        std::fs::write(
            out.join(format!("runs_{label}{name}.csv")),
            runs_csv(&cases, &scored),
        )
        .map_err(|e| e.to_string())?;
        let table = table_md(&cases, &scored);
        println!("\nseeds {seeds:?}, {cfg:?}\n{table}");
        std::fs::write(out.join(format!("table_{label}{name}.md")), table)
            .map_err(|e| e.to_string())?;
    }
    Ok(())
}
