//! `cosim monitor`: the files it writes, the identifier's rate of the truth rows, the
//! listen-only check it reports. Needs the packed FMUs in dist/.

use cosim_master::archive::TempDir;
use std::process::Command;

mod common;
use common::dist;

#[test]
fn monitor_writes_the_estimates_the_truth_at_0_1_s_and_both_responses() {
    let tmp = TempDir::new("monitor-cmd").unwrap();
    let out = tmp.path().join("out");
    let o = Command::new(env!("CARGO_BIN_EXE_cosim"))
        .args([
            "monitor",
            "--law",
            "coc",
            "--records",
            "synthetic",
            "--stop-time",
            "3",
            "--prelude",
            "0",
        ])
        .arg("--fmus")
        .arg(dist())
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{stderr}");
    assert!(stderr.contains("100 %"), "progress on stderr: {stderr}");
    for f in [
        "monitor.csv",
        "response.csv",
        "summary.md",
        "frequencies.png",
        "peak_drift.png",
        "peak_accel.png",
    ] {
        assert!(out.join(f).is_file(), "{f} missing");
    }
    let csv = std::fs::read_to_string(out.join("monitor.csv")).unwrap();
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |n: &str| {
        header
            .iter()
            .position(|h| *h == n)
            .unwrap_or_else(|| panic!("{n}: {header:?}"))
    };
    let (t, f1, up) = (
        col("time"),
        col("bldg.f_tangent[1]"),
        col("modal_id.updates"),
    );
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    // one row per identifier update: t = 0, 0.1, …, 3.0
    assert_eq!(rows.len(), 31);
    for (k, r) in rows.iter().enumerate() {
        assert!(
            (r[t] - 0.1 * k as f64).abs() < 1e-9,
            "row {k}: t = {}",
            r[t]
        );
        assert_eq!(r[up], k as f64, "row {k}: one update per row");
    }
    // the truth is read: the frame's elastic first frequency (docs/building.md: 0.2617 Hz)
    assert!((rows[0][f1] - 0.2617).abs() < 1e-4, "{}", rows[0][f1]);
    // both runs, the same peaks
    let resp = std::fs::read_to_string(out.join("response.csv")).unwrap();
    let peaks: Vec<Vec<f64>> = resp
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    assert_eq!(peaks.len(), 20);
    for p in &peaks {
        assert!(p[1] > 0.0 && p[2] > 0.0, "{p:?}");
        assert_eq!(
            (p[1], p[2]),
            (p[3], p[4]),
            "with and without the identifier"
        );
    }
    let summary = std::fs::read_to_string(out.join("summary.md")).unwrap();
    assert!(summary.contains("bit-identical"), "{summary}");
}

#[test]
fn with_a_prelude_the_times_are_from_the_records_start() {
    let tmp = TempDir::new("monitor-prelude").unwrap();
    let out = tmp.path().join("out");
    let o = Command::new(env!("CARGO_BIN_EXE_cosim"))
        .args([
            "monitor",
            "--law",
            "coc",
            "--records",
            "synthetic",
            "--stop-time",
            "1",
        ])
        .args(["--prelude", "1.5", "--no-baseline"])
        .arg("--fmus")
        .arg(dist())
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let csv = std::fs::read_to_string(out.join("monitor.csv")).unwrap();
    let times: Vec<f64> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').next().unwrap().parse().unwrap())
        .collect();
    assert!(csv.starts_with("time_from_record_start,"));
    // 1.5 s of prelude and 1 s of the record at 0.1 s
    assert_eq!(times.len(), 26);
    assert!(
        (times[0] + 1.5).abs() < 1e-9 && (times[25] - 1.0).abs() < 1e-9,
        "{times:?}"
    );
    let summary = std::fs::read_to_string(out.join("summary.md")).unwrap();
    assert!(
        summary.contains("--prelude 1.5") && !summary.contains("Listen-only"),
        "{summary}"
    );
}

#[test]
fn the_alarm_table_writes_one_row_per_case_and_seed_and_a_row_per_case() {
    let tmp = TempDir::new("monitor-table").unwrap();
    let out = tmp.path().join("out");
    let o = Command::new(env!("CARGO_BIN_EXE_cosim"))
        .args(["monitor", "--law", "coc", "--records", "synthetic"])
        .args(["--cases", "synthetic-0.5,synthetic-1.0", "--seeds", "2"])
        .args(["--stop-time", "1", "--prelude", "2", "--jobs", "2"])
        .arg("--fmus")
        .arg(dist())
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{stderr}");
    // progress: one line per finished run
    assert_eq!(stderr.matches("/4] synthetic-").count(), 4, "{stderr}");
    let csv = std::fs::read_to_string(out.join("runs.csv")).unwrap();
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(lines.len(), 5, "{csv}");
    assert!(lines[0].starts_with("case,seed,prelude_s,"), "{csv}");
    // in the order of the cases, then of the seeds
    for (l, (case, seed)) in lines[1..].iter().zip([
        ("synthetic-0.5", 1),
        ("synthetic-0.5", 2),
        ("synthetic-1.0", 1),
        ("synthetic-1.0", 2),
    ]) {
        assert!(l.starts_with(&format!("{case},{seed},2,")), "{l}");
        // 2 s of prelude: the baseline (20 s + 30 s) is not complete, no alarm
        assert!(l.contains(",0,0,-1.00,"), "{l}");
    }
    let md = std::fs::read_to_string(out.join("table.md")).unwrap();
    assert!(
        md.contains("| synthetic-0.5 |") && md.contains("| synthetic-1.0 |"),
        "{md}"
    );
    assert!(
        md.contains("not complete at the record's start: 4 of 4 runs"),
        "{md}"
    );
}

/// `--first-seed S --seeds N` runs seeds S…S+N−1 (the held-out seeds of a table), in order,
/// and the table says so.
#[test]
fn the_alarm_table_runs_the_seeds_from_first_seed() {
    let tmp = TempDir::new("monitor-first-seed").unwrap();
    let out = tmp.path().join("out");
    let o = Command::new(env!("CARGO_BIN_EXE_cosim"))
        .args(["monitor", "--law", "coc", "--records", "synthetic"])
        .args([
            "--cases",
            "synthetic-0.5",
            "--seeds",
            "2",
            "--first-seed",
            "11",
        ])
        .args(["--stop-time", "1", "--prelude", "2", "--jobs", "2"])
        .arg("--fmus")
        .arg(dist())
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let csv = std::fs::read_to_string(out.join("runs.csv")).unwrap();
    let seeds: Vec<&str> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').nth(1).unwrap())
        .collect();
    assert_eq!(seeds, ["11", "12"], "{csv}");
    let md = std::fs::read_to_string(out.join("table.md")).unwrap();
    assert!(
        md.contains("seeds 11–12") && md.contains("--seeds 2 --first-seed 11"),
        "{md}"
    );
    // seed 0 is refused
    let o = Command::new(env!("CARGO_BIN_EXE_cosim"))
        .args(["monitor", "--law", "coc", "--records", "synthetic"])
        .args(["--cases", "synthetic-0.5", "--first-seed", "0"])
        .arg("--fmus")
        .arg(dist())
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    assert!(!o.status.success());
}

/// The COC loop with the measured device forces of every storey with devices wired into the
/// identifier and their response through the intact frame's model removed (`coc-monitored`,
/// `remove_device_response`): on El Centro 0.5, an intact case, the identified f2 in the
/// ambient prelude is the bare frame's (0.7554 Hz; the design model's 0.7575 Hz; the
/// dampers' pre-yield stiffness gave 0.92 Hz without the forces, and 0.77–0.90 Hz with the
/// forces fitted as ARX inputs), it scatters as little as the bare frame's, so the alarm arms
/// *in the prelude* on it (the fitted forces never let it arm there), and it raises nothing.
/// Needs the records in `../shared/data/ground-motions` (fails, never skips, without them).
#[test]
fn the_coc_loop_with_the_device_response_removed_arms_in_the_prelude_and_stays_quiet() {
    let records = common::root().join("../shared/data/ground-motions");
    assert!(
        records.join("elcentro_1940_ns.txt").is_file(),
        "records missing in {}",
        records.display()
    );
    let tmp = TempDir::new("monitor-forces").unwrap();
    let out = tmp.path().join("out");
    let o = Command::new(env!("CARGO_BIN_EXE_cosim"))
        .args(["monitor", "--law", "coc", "--case", "elcentro-0.5"])
        .args(["--seed", "3", "--no-baseline", "--records"])
        .arg(&records)
        .arg("--fmus")
        .arg(dist())
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let csv = std::fs::read_to_string(out.join("monitor.csv")).unwrap();
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |n: &str| {
        header
            .iter()
            .position(|h| *h == n)
            .unwrap_or_else(|| panic!("{n}: {header:?}"))
    };
    let (t, f2, id2, alarm, ready) = (
        col("time_from_record_start"),
        col("modal_id.f_est[2]"),
        col("modal_id.identified[2]"),
        col("modal_id.alarm"),
        col("modal_id.alarm_ready"),
    );
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    assert!(rows.iter().all(|r| r[alarm] == 0.0), "alarm raised");
    // armed before the record starts, on a baseline within 1 % of the bare frame's f2 and
    // within the scatter bound
    let first_ready = rows
        .iter()
        .find(|r| r[ready] == 1.0)
        .map(|r| r[t])
        .expect("the alarm never armed");
    assert!(
        first_ready < 0.0,
        "armed at {first_ready} s from the record's start"
    );
    let (tested, f_ref) = (
        col("modal_id.alarm_baseline_sd"),
        col("modal_id.alarm_baseline"),
    );
    let last = rows.last().unwrap();
    assert!(
        (last[f_ref] / 0.7554 - 1.0).abs() < 0.01,
        "baseline {} Hz",
        last[f_ref]
    );
    assert!(
        last[tested] > 0.0 && last[tested] <= 0.02,
        "{}",
        last[tested]
    );
    // f2 identified in nearly every update of the prelude's last 40 s, at the bare frame's
    let pre: Vec<f64> = rows
        .iter()
        .filter(|r| (-40.0..0.0).contains(&r[t]))
        .map(|r| if r[id2] == 1.0 { r[f2] } else { f64::NAN })
        .collect();
    let identified: Vec<f64> = pre.iter().copied().filter(|f| f.is_finite()).collect();
    assert!(
        identified.len() as f64 > 0.95 * pre.len() as f64,
        "f2 identified in {} of {} prelude updates",
        identified.len(),
        pre.len()
    );
    let (lo, hi) = identified
        .iter()
        .fold((f64::INFINITY, 0.0f64), |(a, b), &f| (a.min(f), b.max(f)));
    assert!(lo > 0.74 && hi < 0.78, "prelude f2 {lo}–{hi} Hz");
    let score = std::fs::read_to_string(out.join("alarm_score.csv")).unwrap();
    assert!(
        score.contains(",intact,") && score.contains(",quiet,"),
        "{score}"
    );
}
