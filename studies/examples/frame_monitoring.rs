//! Online identification of the frame's first modal frequencies over three records, against
//! the tangent truth: CSV per record and sensor set, summary lines, optional sweep.
//!
//! ```text
//! cargo run --release -p cosim-studies --example frame_monitoring -- --records DIR [--out DIR] [--sweep] [--only RECORD]
//! ```
//!
//! `--only northridge|kobe|elcentro`: that record with the controller's sensors only.

use cosim_studies::monitoring::run::{baseline, csv, run, Row, Run, Sensors, K};
use cosim_studies::monitoring::Config;
use cosim_studies::plot::{loops_png, Series};
use ground_motion::{Record, Units};
use std::path::PathBuf;

const CASES: [(&str, &str, f64); 3] = [
    ("northridge", "northridge_1994_sylmar_360.txt", 1.0),
    ("kobe", "kobe_1995_jma_ns.txt", 1.0),
    ("elcentro", "elcentro_1940_ns.txt", 0.5),
];

/// Seconds after which the estimates are compared (RLS start-up).
const WARM: f64 = 0.0;

fn arg(args: &[String], key: &str) -> Option<String> {
    args.iter()
        .position(|a| a == key)
        .and_then(|i| args.get(i + 1).cloned())
}

/// Summary of a run after `warm` seconds.
fn summary(r: &Run, warm: f64) -> String {
    let rows: Vec<_> = r.rows.iter().filter(|x| x.t >= warm).collect();
    let flag = rows
        .iter()
        .find(|x| x.est[0] < 0.9 * r.elastic[0])
        .map(|x| x.t);
    let flag_end = rows
        .iter()
        .rev()
        .find(|x| x.est[0] < 0.9 * r.elastic[0])
        .map(|x| x.t);
    let yield0 = rows.iter().find(|x| x.active > 0).map(|x| x.t);
    let yield1 = rows.iter().rev().find(|x| x.active > 0).map(|x| x.t);
    let mut s = format!(
        "  f1 < 0.9 elastic (flag): first {flag:?} s, last {flag_end:?} s; hinges active first {yield0:?} s, last {yield1:?} s\n"
    );
    for k in 0..K {
        let ok: Vec<_> = rows.iter().filter(|x| x.est[k].is_finite()).collect();
        let dev = ok
            .iter()
            .map(|x| (x.est[k] / r.elastic[k] - 1.0).abs())
            .fold(0.0, f64::max);
        let rms_t = (ok
            .iter()
            .map(|x| (x.est[k] - x.truth[k]).powi(2))
            .sum::<f64>()
            / ok.len().max(1) as f64)
            .sqrt();
        let rms_w = (ok
            .iter()
            .map(|x| (x.est[k] - x.truth_window[k]).powi(2))
            .sum::<f64>()
            / ok.len().max(1) as f64)
            .sqrt();
        let (emin, tmin) = ok
            .iter()
            .map(|x| (x.est[k], x.t))
            .fold((f64::MAX, 0.0), |a, b| if b.0 < a.0 { b } else { a });
        let (wmin, wt) = rows
            .iter()
            .map(|x| (x.truth_window[k], x.t))
            .fold((f64::MAX, 0.0), |a, b| if b.0 < a.0 { b } else { a });
        let (tmn, tt) = rows
            .iter()
            .map(|x| (x.truth[k], x.t))
            .fold((f64::MAX, 0.0), |a, b| if b.0 < a.0 { b } else { a });
        s += &format!(
            "  f{}: valid {}/{}; max |est/elastic−1| {:.3}; rms err vs tangent {:.4} Hz, vs windowed {:.4} Hz; \
             min est {:.4} Hz ({:+.1} %) at {:.1} s; min windowed truth {:.4} at {:.1} s; min tangent {:.4} at {:.1} s\n",
            k + 1,
            ok.len(),
            rows.len(),
            dev,
            rms_t,
            rms_w,
            emin,
            100.0 * (emin / r.elastic[k] - 1.0),
            tmin,
            wmin,
            wt,
            tmn,
            tt
        );
    }
    s
}

/// f/f_elastic of the tangent truth and of the estimates of f1, f2 over the record.
fn plot(r: &Run, path: &std::path::Path, name: &str, scale: f64) -> Result<(), String> {
    let rows: Vec<_> = r.rows.iter().filter(|x| x.t >= -5.0).collect();
    let series = |label: &str, f: &dyn Fn(&Row) -> f64| Series {
        label: label.into(),
        points: rows
            .iter()
            .map(|x| (x.t, f(x)))
            .filter(|p| p.1.is_finite())
            .collect(),
    };
    let s = [
        series("f1 tangent truth", &|x| x.truth[0] / r.elastic[0]),
        series("f1 estimate", &|x| x.est[0] / r.elastic[0]),
        series("f2 tangent truth", &|x| x.truth[1] / r.elastic[1]),
        series("f2 estimate", &|x| x.est[1] / r.elastic[1]),
        series("f1 truth, identifier window", &|x| {
            x.truth_window[0] / r.elastic[0]
        }),
    ];
    let note = loops_png(
        path,
        &format!("{name} x{scale}: frequency / elastic (sensors on floors 2,4,...,20)"),
        "time from record start [s]",
        "f / f_elastic",
        &s,
    )?;
    if let Some(n) = note {
        println!("  {n}");
    }
    Ok(())
}

fn main() -> Result<(), String> {
    let args: Vec<String> = std::env::args().collect();
    let records = arg(&args, "--records")
        .map(PathBuf::from)
        .ok_or("--records DIR is required: the folder of the three record files")?;
    let out = PathBuf::from(arg(&args, "--out").unwrap_or("results/monitoring".into()));
    std::fs::create_dir_all(&out).map_err(|e| e.to_string())?;
    let sweep = args.iter().any(|a| a == "--sweep");
    let f0 = baseline();
    // `--only NAME`: one record, controller sensors only (for instruction counts)
    let only = arg(&args, "--only");
    for (name, file, scale) in CASES {
        if only.as_deref().is_some_and(|o| o != name) {
            continue;
        }
        let rec = Record::read(records.join(file), Units::Auto).map_err(|e| e.to_string())?;
        let ag = rec.resample(0.005, scale);
        let mut configs = vec![("chosen".to_string(), Config::chosen(10, &f0))];
        if sweep {
            for (ratio, cutoff, order, lambda) in [
                (10, 3.0, 2, 0.995),
                (10, 3.0, 3, 0.995),
                (10, 3.0, 4, 0.995),
                (10, 3.0, 4, 0.99),
                (20, 2.0, 3, 0.99),
            ] {
                let c = Config {
                    ratio,
                    cutoff,
                    order,
                    lambda,
                    ..Config::chosen(10, &f0)
                };
                configs.push((format!("r{ratio}_fc{cutoff}_p{order}_l{lambda}"), c));
            }
        }
        for (label, c) in configs {
            for (sname, sensors) in [
                ("even_floors", Sensors::controller()),
                ("all_floors", Sensors::all_floors()),
            ] {
                if (sweep || only.is_some()) && sname == "all_floors" {
                    continue;
                }
                let r = run(&ag, &sensors, c.clone())?;
                println!(
                    "{name} x{scale} {sname} {label} (Δt {} s, memory {:.0} s): identifier {:.1} µs per step ({} steps; loaded machine)",
                    c.dt(),
                    c.memory(),
                    1e6 * r.id_seconds / r.id_steps as f64,
                    r.id_steps
                );
                print!("{}", summary(&r, WARM));
                if label == "chosen" {
                    let p = out.join(format!("monitoring_{name}_{scale:.1}_{sname}.csv"));
                    std::fs::write(&p, csv(&r)).map_err(|e| e.to_string())?;
                    if sname == "even_floors" {
                        plot(
                            &r,
                            &out.join(format!("monitoring_{name}_{scale:.1}.png")),
                            name,
                            scale,
                        )?;
                    }
                }
            }
        }
    }
    Ok(())
}
