//! The monitored benchmark systems (`NAME-monitored`, `NAME-monitored-all-floors`: the modal
//! identifier FMU reading the loop's accelerations): the identifier only listens. Under the
//! systems' iterated Gauss–Seidel exchange it is stepped last, once per step after the
//! frame–damper sweeps (its outputs feed nothing, so it holds no coupling variable), and the
//! control response — every drift and acceleration of the frame, the damper forces and the
//! controller's voltages — is bit for bit that of the system without it, with the same
//! sweeps; under plain Gauss–Seidel and Jacobi too. The committed examples under examples/monitoring/ are what `cosim export
//! --ssd-only` writes and run as the built-in systems. Needs the packed FMUs in dist/
//! (`target/release/cosim pack --out dist`).

use cosim_master::algorithm::{Algorithm, Execution, RunConfig, RunStats};
use cosim_master::archive::TempDir;
use cosim_master::observer::{CsvObserver, TimeSeries};
use cosim_studies::benchmark::export::{builtin_spec, export_builtin};
use cosim_studies::benchmark::monitored::IDENTIFIER;
use cosim_studies::monitoring::closed_loop::response_names;
use std::path::PathBuf;
use std::process::Command;

mod common;
use common::{dist, root};

/// The committed monitored examples.
const EXAMPLES: [&str; 2] = ["coc-monitored", "coc-monitored-all-floors"];

fn run(
    name: &str,
    stop: f64,
    record: &[String],
    algorithm: Option<Algorithm>,
) -> (TimeSeries, RunStats, Vec<String>) {
    let spec = builtin_spec(name, &dist()).unwrap();
    let mut cfg = RunConfig::from_spec(&spec).unwrap();
    if let Some(a) = algorithm {
        cfg = cfg.algorithm(a);
    }
    cfg.stop = stop;
    let ex = Execution::new(&spec, cfg).unwrap();
    let order = ex.order().iter().map(|s| s.to_string()).collect();
    let mut ts = TimeSeries::default();
    let stats = ex.run(record, &mut [&mut ts]).unwrap();
    (ts, stats, order)
}

#[test]
fn the_identifier_changes_no_bit_of_the_control_response() {
    let plain_spec = builtin_spec("coc", &dist()).unwrap();
    let response = response_names(&plain_spec);
    assert!(response.len() > 60, "{response:?}");
    // the systems' exchange (iterated Gauss–Seidel), then plain Gauss–Seidel and Jacobi
    for algorithm in [None, Some(Algorithm::GaussSeidel), Some(Algorithm::Jacobi)] {
        listen_only(&response, algorithm);
    }
}

fn listen_only(response: &[String], algorithm: Option<Algorithm>) {
    let (plain, plain_stats, plain_order) = run("coc", 3.0, response, algorithm);
    for name in EXAMPLES {
        let mut record = response.to_vec();
        record.extend(
            ["updates", "f_est[1]", "rms_a"]
                .iter()
                .map(|v| format!("{IDENTIFIER}.{v}")),
        );
        let (mon, stats, order) = run(name, 3.0, &record, algorithm);
        let name = format!("{name} ({algorithm:?})");
        if algorithm != Some(Algorithm::Jacobi) {
            // stepped last, the others in the same order
            assert_eq!(order.last().map(String::as_str), Some(IDENTIFIER), "{name}");
            assert_eq!(order[..order.len() - 1], plain_order[..], "{name}");
        }
        // the same sweeps
        assert_eq!(stats.iteration, plain_stats.iteration, "{name}");
        if algorithm.is_none() {
            assert!(
                stats.iteration.sweeps > stats.iteration.steps,
                "{name}: it iterates"
            );
        }
        for n in response {
            let (a, b) = (mon.get(n).unwrap(), plain.get(n).unwrap());
            assert_eq!(a.len(), b.len());
            let same = a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits());
            assert!(same, "{name}: {n} differs with the identifier");
        }
        // the identifier did run: an update every 0.1 s, on a signal it measured
        let updates = mon.get(&format!("{IDENTIFIER}.updates")).unwrap();
        let last = *updates.last().unwrap();
        assert!(
            (29.0..=30.0).contains(&last),
            "{name}: {last} updates in 3 s"
        );
        let rms = mon.get(&format!("{IDENTIFIER}.rms_a")).unwrap();
        assert!(rms.iter().any(|&r| r > 0.0), "{name}: rms_a stays 0");
    }
}

fn example(name: &str) -> PathBuf {
    root().join("examples/monitoring").join(name)
}

#[test]
fn committed_examples_are_what_export_writes_and_run_as_the_builtin() {
    let tmp = TempDir::new("monitoring-ssp").unwrap();
    std::os::unix::fs::symlink(dist(), tmp.path().join("dist")).unwrap();
    for name in EXAMPLES {
        let out = tmp.path().join("examples/monitoring").join(name);
        for f in export_builtin(name, &tmp.path().join("dist"), &out).unwrap() {
            let rel = f.strip_prefix(&out).unwrap();
            let have = std::fs::read_to_string(example(name).join(rel)).unwrap_or_default();
            assert!(
                std::fs::read_to_string(&f).unwrap() == have,
                "{name}/{}: out of date, rerun `cosim export {name} --ssd-only --out \
                 examples/monitoring/{name}`",
                rel.display()
            );
        }
        let record = format!(
            "bldg.a[20],bldg.d[1],damper_20.force,ctrl.voltage[20],{IDENTIFIER}.f_est[1],{IDENTIFIER}.updates"
        );
        let ours = tmp.path().join(format!("{name}-ssp.csv"));
        let out = Command::new(env!("CARGO_BIN_EXE_cosim"))
            .arg("run")
            .arg(example(name))
            .args(["--stop-time", "1", "--quiet", "--record", &record])
            .arg("--output")
            .arg(&ours)
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{name}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let spec = builtin_spec(name, &dist()).unwrap();
        let mut cfg = RunConfig::from_spec(&spec).unwrap();
        cfg.stop = 1.0;
        let builtin = tmp.path().join(format!("{name}-builtin.csv"));
        let mut csv = CsvObserver::new(std::fs::File::create(&builtin).unwrap(), 1);
        let names: Vec<&str> = record.split(',').collect();
        Execution::new(&spec, cfg)
            .unwrap()
            .run(&names, &mut [&mut csv])
            .unwrap();
        let (a, b) = (
            std::fs::read_to_string(&ours).unwrap(),
            std::fs::read_to_string(&builtin).unwrap(),
        );
        assert_eq!(a.lines().count(), 202, "{name}: header + 201 rows");
        assert!(
            a == b,
            "{name}: the SSP folder's result differs from the built-in"
        );
    }
}

#[test]
fn sparse_truth_rows_equal_the_truth_read_every_step() {
    // `--record-sparse` reads the frame's truth only on the written rows (every 20 steps):
    // those rows are the ones of reading it after every step and sweep
    let tmp = TempDir::new("monitoring-sparse").unwrap();
    let truth = "bldg.f_tangent[1],bldg.f_tangent[3]";
    let run = |sparse: bool| {
        let out = tmp.path().join(format!("{sparse}.csv"));
        let mut c = Command::new(env!("CARGO_BIN_EXE_cosim"));
        c.arg("run").arg(example("coc-monitored")).args([
            "--stop-time",
            "1",
            "--quiet",
            "--decimate",
            "20",
        ]);
        if sparse {
            c.args([
                "--record",
                "bldg.d[1]",
                "--record-sparse",
                truth,
                "--sparse-every",
                "20",
            ]);
        } else {
            c.args(["--record", &format!("bldg.d[1],{truth}")]);
        }
        let o = c.arg("--output").arg(&out).output().unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        std::fs::read_to_string(out).unwrap()
    };
    let (a, b) = (run(true), run(false));
    assert_eq!(a.lines().count(), 12, "{a}");
    assert_eq!(a, b);
}
