//! `cosim demo mr-damper`: force–displacement loops of the MR damper FMU.
//!
//! Stroke x(t) = A·sin(2πf·t), v(t) = 2πf·A·cos(2πf·t) with A = 0.1 m, f = 1 Hz, 3 cycles,
//! h = 5 ms, at constant voltages 0, 2.5, 5, 7.5 and 10 V, through the importer and the same
//! run loop as `cosim run`. Writes `loops.csv` (long format, fmpy CSV style: columns
//! time, x, v, voltage, force; one block per voltage) and `loops.png` (force in kN against
//! displacement in mm, one curve per voltage).

use crate::plot::{loops_png, Series};
use cosim_master::import::Fmu;
use cosim_master::io::{CsvWriter, InputTable};
use cosim_master::run::{RunOptions, Simulation};
use std::f64::consts::PI;
use std::path::Path;

/// Amplitude \[m\], frequency \[Hz\], cycles, step \[s\], voltages \[V\].
pub const STROKE: (f64, f64, u32, f64) = (0.1, 1.0, 3, 0.005);
/// Command voltages of the demo \[V\].
pub const VOLTAGES: [f64; 5] = [0.0, 2.5, 5.0, 7.5, 10.0];

fn stroke(t: f64) -> (f64, f64) {
    let (a, f, _, _) = STROKE;
    let w = 2.0 * PI * f;
    (a * (w * t).sin(), a * w * (w * t).cos())
}

/// Run the demo; writes `out/loops.csv` and `out/loops.png`.
pub fn mr_damper(fmu_path: &Path, out: &Path) -> Result<(), String> {
    let (_, f, cycles, h) = STROKE;
    let stop = f64::from(cycles) / f;
    let n = (stop / h).round() as usize;
    let fmu = Fmu::load(fmu_path)?;
    std::fs::create_dir_all(out).map_err(|e| format!("{}: {e}", out.display()))?;
    let csv_path = out.join("loops.csv");
    let file =
        std::fs::File::create(&csv_path).map_err(|e| format!("{}: {e}", csv_path.display()))?;
    let mut csv = CsvWriter::new(
        std::io::BufWriter::new(file),
        &["time", "x", "v", "voltage", "force"],
    )
    .map_err(|e| e.to_string())?;
    let mut series = Vec::new();
    for (i, &u) in VOLTAGES.iter().enumerate() {
        eprintln!("[{}/{}] {u} V: {n} steps of {h} s", i + 1, VOLTAGES.len());
        let time: Vec<f64> = (0..=n).map(|k| k as f64 * h).collect();
        let (xs, vs): (Vec<f64>, Vec<f64>) = time.iter().map(|&t| stroke(t)).unzip();
        let table = InputTable {
            names: vec!["x".into(), "v".into(), "voltage".into()],
            columns: vec![xs, vs, vec![u; n + 1]],
            time,
        };
        let opts = RunOptions {
            start_time: 0.0,
            stop_time: stop,
            step: h,
            params: vec![],
            outputs: Some(vec!["force".into()]),
            verbose: false,
        };
        let sim = Simulation::new(&fmu, Some(&table), opts)?;
        let mut points = Vec::with_capacity(n + 1);
        sim.run(|row| {
            let (t, force) = (row[0], row[1]);
            let (x, v) = stroke(t);
            points.push((x * 1e3, force / 1e3));
            Ok(csv.row(&[t, x, v, u, force])?)
        })?;
        series.push(Series {
            label: format!("{u} V"),
            points,
        });
    }
    csv.finish().map_err(|e| e.to_string())?;
    let png = out.join("loops.png");
    let note = loops_png(
        &png,
        "MR damper: force-displacement loops (0.1 m, 1 Hz)",
        "displacement x [mm]",
        "force [kN]",
        &series,
    )?;
    if let Some(n) = note {
        eprintln!("note: {n}");
    }
    println!("wrote {} and {}", csv_path.display(), png.display());
    Ok(())
}
