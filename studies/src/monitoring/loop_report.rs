//! The files of `cosim monitor` ([`super::closed_loop`]): `monitor.csv` (the identifier's
//! estimates and the frame's truth at the identifier's rate), `response.csv` (peak drift
//! ratio and acceleration per storey with and without the identifier), `summary.md`, and the
//! plots `frequencies.png` (f1–f3 estimate vs tangent truth), `peak_drift.png`,
//! `peak_accel.png` and, when the identifier has alarm outputs, `alarm.png`.

use super::closed_loop::{differences, MonitorCase, Pair, RunResult, K};
use crate::benchmark::monitored::Sensors;
use crate::evaluation::STOREY_HEIGHTS;
use crate::plot::{lines_png, loops_png, Series};
use plotters::prelude::SeriesLabelPosition;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

fn col<'a>(r: &'a RunResult, n: &str) -> Result<&'a [f64], String> {
    r.series.get(n).ok_or(format!("not recorded: {n}"))
}

fn peak(x: &[f64]) -> f64 {
    x.iter().fold(0.0_f64, |m, v| m.max(v.abs()))
}

/// Peak drift ratio and peak absolute acceleration per storey.
pub fn peaks(r: &RunResult) -> Result<Vec<(f64, f64)>, String> {
    (1..=20)
        .map(|i| {
            let d = peak(col(r, &format!("bldg.d[{i}]"))?) / STOREY_HEIGHTS[i - 1];
            Ok((d, peak(col(r, &format!("bldg.a[{i}]"))?)))
        })
        .collect()
}

/// The rows at the identifier's rate: indices k with k mod every = 0 (and the last).
pub fn rate_rows(r: &RunResult, every: u64) -> Vec<usize> {
    let n = r.series.time.len();
    (0..n)
        .filter(|&k| (k as u64).is_multiple_of(every) || k + 1 == n)
        .collect()
}

/// Write the files into `out`; returns them and the summary text.
pub fn write(mc: &MonitorCase, p: &Pair, out: &Path) -> Result<(Vec<PathBuf>, String), String> {
    std::fs::create_dir_all(out).map_err(|e| format!("{}: {e}", out.display()))?;
    let mut files = Vec::new();
    let err = |f: &Path, e: std::io::Error| format!("writing {}: {e}", f.display());
    let m = &p.monitored;
    // monitor.csv
    let rows = rate_rows(m, p.every);
    let cols: Vec<&String> = p.identifier.iter().chain(&p.truth).collect();
    let data: Vec<&[f64]> = cols.iter().map(|n| col(m, n)).collect::<Result<_, _>>()?;
    let mut csv = String::from(if mc.prelude > 0.0 {
        "time_from_record_start"
    } else {
        "time"
    });
    for n in &cols {
        write!(csv, ",{n}").unwrap();
    }
    csv.push('\n');
    for &k in &rows {
        write!(csv, "{}", m.series.time[k] - mc.prelude).unwrap();
        for c in &data {
            write!(csv, ",{}", c[k]).unwrap();
        }
        csv.push('\n');
    }
    let f = out.join("monitor.csv");
    std::fs::write(&f, csv).map_err(|e| err(&f, e))?;
    files.push(f);
    // response.csv
    let pm = peaks(m)?;
    let pp = p.plain.as_ref().map(peaks).transpose()?;
    let mut csv = String::from(
        "storey,peak_drift_ratio_monitored,peak_accel_monitored_m_s2,peak_drift_ratio_without,peak_accel_without_m_s2\n",
    );
    for (i, &(d, a)) in pm.iter().enumerate() {
        let (d0, a0) = pp.as_ref().map_or((f64::NAN, f64::NAN), |v| v[i]);
        writeln!(csv, "{},{d},{a},{d0},{a0}", i + 1).unwrap();
    }
    let f = out.join("response.csv");
    std::fs::write(&f, csv).map_err(|e| err(&f, e))?;
    files.push(f);
    // plots
    let mut notes = Vec::new();
    // time from the record's start (negative in the prelude)
    let t = |k: usize| m.series.time[k] - mc.prelude;
    let mut fs = Vec::new();
    for k in 1..=K {
        let est = col(m, &format!("modal_id.f_est[{k}]"))?;
        let ok = col(m, &format!("modal_id.identified[{k}]"))?;
        let truth = col(m, &format!("bldg.f_tangent[{k}]"))?;
        fs.push(Series {
            label: format!("f{k} truth (tangent)"),
            points: rows.iter().map(|&r| (t(r), truth[r])).collect(),
        });
        fs.push(Series {
            label: format!("f{k} estimate"),
            // not identified: a gap
            points: rows
                .iter()
                .map(|&r| (t(r), if ok[r] != 0.0 { est[r] } else { f64::NAN }))
                .collect(),
        });
    }
    let title = format!("{}: {} modal frequencies", mc.system.name(), mc.case.id);
    let f = out.join("frequencies.png");
    let mid = SeriesLabelPosition::MiddleRight;
    notes.extend(lines_png(
        &f,
        &title,
        "time [s]",
        "frequency [Hz]",
        &fs,
        mid,
    )?);
    files.push(f);
    let same = p.plain.as_ref().is_some_and(|b| {
        differences(&m.series, &b.series, &p.response)
            .iter()
            .all(|d| d.1 == 0)
    });
    for (name, what, unit, pick) in [
        ("peak_drift.png", "peak drift ratio", "[%]", 0usize),
        ("peak_accel.png", "peak absolute acceleration", "[m/s2]", 1),
    ] {
        let pts = |v: &[(f64, f64)]| -> Vec<(f64, f64)> {
            v.iter()
                .enumerate()
                .map(|(i, x)| {
                    let y = if pick == 0 { 100.0 * x.0 } else { x.1 };
                    (y, (i + 1) as f64)
                })
                .collect()
        };
        let mut s = vec![Series {
            label: "monitoring on".into(),
            points: pts(&pm),
        }];
        if let Some(v) = &pp {
            s.push(Series {
                label: "without the identifier".into(),
                points: pts(v),
            });
        }
        let f = out.join(name);
        let title = format!("{}: {} {what}", mc.system.name(), mc.case.id);
        if same {
            // the curves coincide: the legend says so
            s[1].label = "without the identifier (bit-identical)".into();
        }
        let (x, right) = (format!("{what} {unit}"), SeriesLabelPosition::UpperRight);
        notes.extend(lines_png(&f, &title, &x, "storey", &s, right)?);
        files.push(f);
    }
    let command = format!(
        "cosim monitor --law {}{} --records {} --case {}{}",
        mc.system.variant.name(),
        if mc.system.monitor == Some(Sensors::AllFloors) {
            " --all-floors"
        } else {
            ""
        },
        if mc.records.is_some() {
            "DIR"
        } else {
            "synthetic"
        },
        mc.case.id,
        mc.stop_time
            .map(|t| format!(" --stop-time {t}"))
            .unwrap_or_default()
            + &format!(" --prelude {}", mc.prelude)
            + &mc.seed.map(|s| format!(" --seed {s}")).unwrap_or_default()
    );
    let mut summary = format!(
        "# Monitoring: {} on {}\n\nMade by `{command}` (iterated Gauss–Seidel exchange, h = {} s); the frame's truth read every {} base steps (the identifier's rate).\n\n",
        mc.system.name(),
        mc.case.id,
        crate::benchmark::systems::DEFAULT_COUPLING_STEP,
        p.every
    );
    if mc.prelude > 0.0 {
        writeln!(
            summary,
            "{} s of ambient ground noise before the record (times from the record's start; the table below over the record only).\n",
            mc.prelude
        )
        .unwrap();
    }
    if p.alarms {
        let f = out.join("alarm.png");
        let a = col(m, "modal_id.alarm")?;
        let c = col(m, "modal_id.alarm_confidence")?;
        let s = [
            Series {
                label: "alarm (0/1)".into(),
                points: rows.iter().map(|&r| (t(r), a[r])).collect(),
            },
            Series {
                label: "alarm confidence".into(),
                points: rows.iter().map(|&r| (t(r), c[r])).collect(),
            },
        ];
        let title = format!("{}: {} damage alarm", mc.system.name(), mc.case.id);
        notes.extend(loops_png(&f, &title, "time [s]", "", &s)?);
        files.push(f);
        let (line, tr, a, o, ready0) =
            super::loop_score::row(m, &rows, mc.prelude, &mc.case.id, mc.seed)?;
        writeln!(
            summary,
            "Alarm at the end: {} (alarm_time {:.2} s from the record's start, alarm_size {:.4}, alarm_confidence {:.3}, alarm_mode {}); baseline ready at the record's start: {}.\n",
            u8::from(a.alarm),
            a.time,
            a.size,
            a.confidence,
            a.mode,
            if ready0 { "yes" } else { "no (the alarm learnt its baseline during the record or not at all)" }
        )
        .unwrap();
        let (name, delay) = super::loop_score::outcome_name(o);
        writeln!(
            summary,
            "Truth (the bare frame's windowed tangent f2 loss): peak {:.4} at {:.2} s, first hinge {}, {}; the alarm: {name}{}.\n",
            tr.peak,
            tr.t_peak,
            tr.first_hinge.map_or("none".into(), |h| format!("at {h:.2} s")),
            super::loop_score::class_name(tr.class()),
            if delay.is_nan() { String::new() } else { format!(", delay {delay:.2} s after the first hinge") }
        )
        .unwrap();
        if let Some(n) = super::loop_score::sensors_excluded(m, *rows.last().ok_or("no rows")?) {
            writeln!(
                summary,
                "Bad-sensor check: at most {n} channel(s) excluded from the identification at once (modal_id.sensors_excluded; a readmitted channel counts until readmitted).\n"
            )
            .unwrap();
        }
        let f = out.join("alarm_score.csv");
        std::fs::write(&f, format!("{}\n{line}\n", super::loop_score::HEADER))
            .map_err(|e| err(&f, e))?;
        files.push(f);
    } else {
        let note = "the identifier has no alarm outputs (alarm, alarm_time, alarm_size, \
                    alarm_confidence, alarm_mode): alarm timeline skipped";
        eprintln!("note: {note}");
        writeln!(summary, "Note: {note}.\n").unwrap();
    }
    for n in notes {
        eprintln!("note: {n}");
    }
    // summary: the record's rows (not the prelude)
    let rows: Vec<usize> = rows.iter().copied().filter(|&r| t(r) >= -1e-9).collect();
    summary.push_str(
        "| mode | identified (of the identifier's updates) | mean estimate while identified [Hz] | mean truth then [Hz] | min truth [Hz] |\n|---|---|---|---|---|\n",
    );
    for k in 1..=K {
        let est = col(m, &format!("modal_id.f_est[{k}]"))?;
        let ok = col(m, &format!("modal_id.identified[{k}]"))?;
        let tr = col(m, &format!("bldg.f_tangent[{k}]"))?;
        let on: Vec<usize> = rows.iter().copied().filter(|&r| ok[r] != 0.0).collect();
        let mean = |v: &[f64]| on.iter().map(|&r| v[r]).sum::<f64>() / on.len().max(1) as f64;
        let min = rows.iter().map(|&r| tr[r]).fold(f64::INFINITY, f64::min);
        writeln!(
            summary,
            "| f{k} | {:.0} % | {:.4} | {:.4} | {min:.4} |",
            100.0 * on.len() as f64 / rows.len().max(1) as f64,
            mean(est),
            mean(tr)
        )
        .unwrap();
    }
    let rt = |r: &RunResult| {
        format!(
            "{:.2} s CPU, {:.2} s wall for {:.2} s simulated: {:.1}× real time (CPU)",
            r.cpu,
            r.wall,
            r.simulated,
            r.real_time_factor()
        )
    };
    writeln!(summary, "\nMonitored run: {}.", rt(m)).unwrap();
    if let Some(b) = &p.plain {
        writeln!(summary, "Without the identifier: {}.", rt(b)).unwrap();
        let d = differences(&m.series, &b.series, &p.response);
        let bad: Vec<_> = d.iter().filter(|x| x.1 > 0).collect();
        if bad.is_empty() {
            writeln!(
                summary,
                "\nListen-only: the control response ({} columns: drifts, accelerations, device forces, voltages) is bit-identical with and without the identifier.",
                d.len()
            )
            .unwrap();
        } else {
            writeln!(
                summary,
                "\nListen-only FAILED: {} of {} response columns differ (first: {} at {} samples, largest |difference| {:e}).",
                bad.len(),
                d.len(),
                bad[0].0,
                bad[0].1,
                bad[0].2
            )
            .unwrap();
        }
    }
    let f = out.join("summary.md");
    std::fs::write(&f, &summary).map_err(|e| err(&f, e))?;
    files.push(f);
    Ok((files, summary))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::benchmark::monitored::Builtin;
    use crate::benchmark::Case;
    use cosim_master::archive::TempDir;
    use cosim_master::observer::TimeSeries;

    /// A run of `n` base steps with the given columns: column j at step k is `f(j, k)`.
    fn run(names: &[String], n: usize, f: impl Fn(&str, usize) -> f64) -> RunResult {
        RunResult {
            series: TimeSeries {
                names: names.to_vec(),
                time: (0..n).map(|k| 0.005 * k as f64).collect(),
                values: names
                    .iter()
                    .map(|c| (0..n).map(|k| f(c, k)).collect())
                    .collect(),
            },
            simulated: 0.005 * (n - 1) as f64,
            wall: 1.0,
            cpu: 0.5,
            steps: n as u64 - 1,
        }
    }

    fn pair(alarms: bool, differ: bool) -> (MonitorCase, Pair) {
        let response: Vec<String> = ["d", "a"]
            .iter()
            .flat_map(|q| (1..=20).map(move |i| format!("bldg.{q}[{i}]")))
            .collect();
        let mut identifier: Vec<String> = Vec::new();
        for k in 1..=K {
            for v in ["f_est", "zeta_est", "identified"] {
                identifier.push(format!("modal_id.{v}[{k}]"));
            }
        }
        identifier.extend(["modal_id.updates".into(), "modal_id.rms_a".into()]);
        if alarms {
            identifier
                .extend(super::super::closed_loop::ALARM_OUTPUTS.map(|a| format!("modal_id.{a}")));
        }
        let truth = super::super::closed_loop::truth_names();
        let all: Vec<String> = response
            .iter()
            .chain(&identifier)
            .chain(&truth)
            .cloned()
            .collect();
        // drift of storey i peaks at i mm, acceleration at i m/s2; f_est[k] = k/4 Hz from
        // step 40 on; the alarm rises at step 60
        let value = |c: &str, k: usize| -> f64 {
            let idx = |p: &str| {
                c.strip_prefix(p)
                    .and_then(|r| r.trim_end_matches(']').parse::<f64>().ok())
            };
            let s = (k as f64 * 0.3).sin();
            if let Some(i) = idx("bldg.d[") {
                1e-3 * i * s
            } else if let Some(i) = idx("bldg.a[") {
                i * s
            } else if let Some(j) = idx("modal_id.f_est[") {
                if k >= 40 {
                    j / 4.0
                } else {
                    0.0
                }
            } else if c.starts_with("modal_id.identified") {
                f64::from(u8::from(k >= 40))
            } else if let Some(j) = idx("bldg.f_tangent[") {
                j / 4.0 + 0.01
            } else if c == "modal_id.alarm" {
                f64::from(u8::from(k >= 60))
            } else if c == "modal_id.alarm_time" {
                if k >= 60 {
                    0.3
                } else {
                    0.0
                }
            } else {
                0.5
            }
        };
        let mon = run(&all, 101, value);
        let plain = run(&response, 101, |c, k| {
            value(c, k) + if differ && k == 7 { 1e-9 } else { 0.0 }
        });
        let mc = MonitorCase {
            system: Builtin::parse("coc-monitored").unwrap(),
            case: Case {
                id: "test-1.0".into(),
                earthquake: "Test".into(),
                file: String::new(),
                scale: 1.0,
            },
            records: None,
            stop_time: None,
            prelude: 0.0,
            seed: None,
            progress: false,
        };
        let p = Pair {
            monitored: mon,
            plain: Some(plain),
            response,
            identifier,
            alarms,
            truth,
            every: 20,
        };
        (mc, p)
    }

    #[test]
    fn files_rows_at_the_identifiers_rate_and_the_alarm_panel_when_the_outputs_exist() {
        let dir = TempDir::new("loop-report").unwrap();
        for alarms in [false, true] {
            let out = dir.path().join(format!("alarms-{alarms}"));
            let (mc, p) = pair(alarms, false);
            let (files, summary) = write(&mc, &p, &out).unwrap();
            assert_eq!(out.join("alarm.png").is_file(), alarms);
            assert_eq!(files.len(), 6 + 2 * usize::from(alarms));
            assert_eq!(out.join("alarm_score.csv").is_file(), alarms);
            if alarms {
                // a constant truth (intact) with hinge counts > 0 from the first row on and
                // an alarm at 0.3 s: scored false; one row under the header
                let score = std::fs::read_to_string(out.join("alarm_score.csv")).unwrap();
                let lines: Vec<&str> = score.lines().collect();
                assert_eq!(lines.len(), 2, "{score}");
                assert_eq!(lines[0], super::super::loop_score::HEADER);
                assert!(
                    lines[1].starts_with("test-1.0,default,0,0.0000,"),
                    "{score}"
                );
                assert!(lines[1].contains(",intact,1,1,0.30,"), "{score}");
                assert!(lines[1].ends_with(",false_alarm,,"), "{score}");
                assert!(summary.contains("the alarm: false_alarm."), "{summary}");
            }
            let csv = std::fs::read_to_string(out.join("monitor.csv")).unwrap();
            // steps 0, 20, …, 100
            assert_eq!(csv.lines().count(), 1 + 6, "{csv}");
            assert_eq!(
                csv.lines().next().unwrap().contains("modal_id.alarm_mode"),
                alarms
            );
            let resp = std::fs::read_to_string(out.join("response.csv")).unwrap();
            let row20: Vec<f64> = resp
                .lines()
                .nth(20)
                .unwrap()
                .split(',')
                .map(|x| x.parse().unwrap())
                .collect();
            // storey 20: peak drift 20 mm over its height, peak |a| 20·max|sin|
            let peak = (0..101)
                .map(|k| (k as f64 * 0.3).sin().abs())
                .fold(0.0, f64::max);
            assert!(
                (row20[1] - 0.02 * peak / STOREY_HEIGHTS[19]).abs() < 1e-12,
                "{row20:?}"
            );
            assert!((row20[2] - 20.0 * peak).abs() < 1e-12, "{row20:?}");
            assert_eq!(row20[1..3], row20[3..5]);
            assert!(summary.contains("bit-identical"), "{summary}");
            // identified from step 40 on: 4 of the 6 rows; mean estimate 1/4 Hz for f1
            assert!(
                summary.contains("| f1 | 67 % | 0.2500 | 0.2600 |"),
                "{summary}"
            );
            assert_eq!(summary.contains("Alarm at the end: 1"), alarms, "{summary}");
            assert_eq!(
                summary.contains("alarm timeline skipped"),
                !alarms,
                "{summary}"
            );
        }
        // one sample off in the run without the identifier: reported
        let (mc, p) = pair(false, true);
        let (_, summary) = write(&mc, &p, &dir.path().join("differ")).unwrap();
        assert!(
            summary.contains("Listen-only FAILED: 40 of 40"),
            "{summary}"
        );
    }
}
