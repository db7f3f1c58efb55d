//! The benchmark systems as SSP folders (`examples/benchmark/ssp/<name>`, written by
//! `cosim export <name> --ssd-only`): the committed files are what the command writes now,
//! and `cosim run` of each folder gives bit-for-bit the built-in system's result. Needs the
//! packed FMUs in dist/ (`cargo build --release --workspace && target/release/cosim pack
//! --out dist`).

use cosim_master::algorithm::{Execution, RunConfig};
use cosim_master::archive::TempDir;
use cosim_master::observer::CsvObserver;
use cosim_studies::benchmark::export::{builtin_spec, export_builtin};
use std::path::{Path, PathBuf};
use std::process::Command;

const SYSTEMS: [&str; 3] = ["uncontrolled", "passive-off", "passive-on"];

mod common;
use common::{dist, root};

fn example(name: &str) -> PathBuf {
    root().join("examples/benchmark/ssp").join(name)
}

/// Every file under `dir`, relative to it.
fn files_under(dir: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    let mut todo = vec![dir.to_path_buf()];
    while let Some(d) = todo.pop() {
        for e in std::fs::read_dir(&d).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                todo.push(p);
            } else {
                out.push(p.strip_prefix(dir).unwrap().to_path_buf());
            }
        }
    }
    out
}

#[test]
fn committed_examples_are_what_export_writes() {
    let tmp = TempDir::new("bench-ssp").unwrap();
    // the same relative layout as the repository: T/dist → dist, T/examples/benchmark/ssp/…
    std::os::unix::fs::symlink(dist(), tmp.path().join("dist")).unwrap();
    for name in SYSTEMS {
        let out = tmp.path().join("examples/benchmark/ssp").join(name);
        let files = export_builtin(name, &tmp.path().join("dist"), &out).unwrap();
        let mut committed = files_under(&example(name));
        committed.sort();
        let mut written: Vec<PathBuf> = files
            .iter()
            .map(|f| f.strip_prefix(&out).unwrap().to_path_buf())
            .collect();
        written.sort();
        assert_eq!(committed, written, "{name}: files");
        for rel in written {
            let want = std::fs::read_to_string(out.join(&rel)).unwrap();
            let have = std::fs::read_to_string(example(name).join(&rel)).unwrap();
            assert!(
                want == have,
                "{name}/{}: out of date, rerun `cosim export {name} --ssd-only --out \
                 examples/benchmark/ssp/{name}`",
                rel.display()
            );
        }
    }
}

#[test]
fn cosim_run_of_the_examples_equals_the_builtin_systems() {
    let tmp = TempDir::new("bench-ssp-run").unwrap();
    let mut record: Vec<String> = Vec::new();
    for i in 1..=20 {
        record.push(format!("bldg.a[{i}]"));
        record.push(format!("bldg.d[{i}]"));
    }
    for name in SYSTEMS {
        let mut rec = record.clone();
        if name != "uncontrolled" {
            rec.extend(["damper_01.force".into(), "damper_20.force".into()]);
        }
        // the example through the command line (its default experiment, shortened)
        let ours = tmp.path().join(format!("{name}-ssp.csv"));
        let out = Command::new(env!("CARGO_BIN_EXE_cosim"))
            .arg("run")
            .arg(example(name))
            .args(["--stop-time", "2", "--quiet", "--record", &rec.join(",")])
            .arg("--output")
            .arg(&ours)
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{name}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        // the built-in system, same defaults as `cosim run` (the exchange the system names,
        // Gauss–Seidel; initial propagation)
        let spec = builtin_spec(name, &dist()).unwrap();
        let mut cfg = RunConfig::from_spec(&spec).unwrap();
        cfg.stop = 2.0;
        let builtin = tmp.path().join(format!("{name}-builtin.csv"));
        let mut csv = CsvObserver::new(std::fs::File::create(&builtin).unwrap(), 1);
        let stats = Execution::new(&spec, cfg)
            .unwrap()
            .run(&rec, &mut [&mut csv])
            .unwrap();
        assert_eq!(stats.steps, 400);
        let (a, b) = (
            std::fs::read_to_string(&ours).unwrap(),
            std::fs::read_to_string(&builtin).unwrap(),
        );
        assert_eq!(a.lines().count(), 402, "{name}: header + 401 rows");
        assert!(
            a == b,
            "{name}: the SSP folder's result differs from the built-in"
        );
        if name == "passive-on" {
            // the dampers do act: the roof drift differs from the uncontrolled run
            let un = std::fs::read_to_string(tmp.path().join("uncontrolled-ssp.csv")).unwrap();
            let floors = |s: &str| -> Vec<String> {
                let last = s.lines().last().unwrap();
                last.split(',').take(41).map(String::from).collect()
            };
            assert_ne!(floors(&un), floors(&a));
        }
    }
}

/// `cosim ARGS` run in `dir`: (success, stderr).
fn cosim_in(dir: &Path, args: &[&str]) -> (bool, String) {
    let o = Command::new(env!("CARGO_BIN_EXE_cosim"))
        .current_dir(dir)
        .args(args)
        .output()
        .unwrap();
    (
        o.status.success(),
        String::from_utf8_lossy(&o.stderr).into_owned(),
    )
}

/// The rows of `dir/table.csv` without the system's name column.
fn table_values(dir: &Path) -> Vec<String> {
    std::fs::read_to_string(dir.join("table.csv"))
        .unwrap()
        .lines()
        .map(|l| {
            let mut c: Vec<&str> = l.split(',').collect();
            c.remove(1); // the system's name
            c.join(",")
        })
        .collect()
}

#[test]
fn an_exported_placed_system_equals_the_builtin_one() {
    // `cosim export mcoc --layout … --sensors …` writes a self-contained .ssp whose J1–J17
    // through `cosim benchmark FILE` are, bit for bit, those of the built-in system with the
    // same --layout and --sensors (the 7 placed devices, five accelerometers); a system file
    // with --layout, or --ssd-only with --sensors, is refused.
    let records = root().join("../shared/data/ground-motions");
    assert!(records.is_dir(), "{} is missing", records.display());
    let tmp = TempDir::new("bench-ssp-placed").unwrap();
    let layout = "0,0,1,2,0,0,1,0,0,0,1,1,0,0,0,1,0,0,0,0";
    let placed = ["--layout", layout, "--sensors", "4,8,12,16,20"];
    let cosim = |args: &[&str]| cosim_in(tmp.path(), args);
    let dist = dist().display().to_string();
    let ssp = tmp.path().join("mcoc.ssp").display().to_string();
    let (ok, e) = cosim(
        &[
            &["export", "mcoc", "--fmus", &dist, "--out", &ssp],
            &placed[..],
        ]
        .concat(),
    );
    assert!(ok, "{e}");
    let r = records.display().to_string();
    let common = ["--records", &r, "--cases", "elcentro-1.0", "--fmus", &dist];
    let (ok, e) = cosim(&[&["benchmark", &ssp, "--out", "from-ssp"], &common[..]].concat());
    assert!(ok, "{e}");
    let (ok, e) = cosim(
        &[
            &["benchmark", "mcoc", "--out", "builtin"],
            &common[..],
            &placed[..],
        ]
        .concat(),
    );
    assert!(ok, "{e}");
    let values = |dir: &str| table_values(&tmp.path().join(dir));
    let (a, b) = (values("from-ssp"), values("builtin"));
    assert_eq!(a, b);
    let row = |j: &str| {
        a.iter()
            .find(|l| l.starts_with(&format!("{j},")))
            .unwrap()
            .clone()
    };
    assert!(row("J15").ends_with(",7.0"), "{}", row("J15"));
    assert!(row("J16").ends_with(",11.0"), "{}", row("J16"));

    let (ok, e) = cosim(&[&["export", &ssp, "--out", "again.ssp"], &placed[..2]].concat());
    assert!(!ok && e.contains("built-in systems"), "{e}");
    let (ok, e) = cosim(&[
        "export",
        "mcoc",
        "--ssd-only",
        "--sensors",
        "4,8",
        "--out",
        "d",
    ]);
    assert!(!ok && e.contains("--ssd-only"), "{e}");
}

#[test]
fn an_exported_system_on_another_frame_equals_the_builtin_one() {
    // `cosim export active --yield-scale 1.4` writes the building's fy_column, fy_beam into
    // the .ssp; through `cosim benchmark FILE --normalisers N` (N: the normalisers.csv that
    // `cosim benchmark … --yield-scale 1.4` wrote from its uncontrolled run) its J1–J17 are
    // the built-in system's with --yield-scale 1.4 bit for bit; without --normalisers the
    // benchmark frame's file found by the search is refused, naming the parameters; and
    // --ssd-only takes no yield scale.
    let records = root().join("../shared/data/ground-motions");
    assert!(records.is_dir(), "{} is missing", records.display());
    let tmp = TempDir::new("bench-ssp-frame").unwrap();
    let cosim = |args: &[&str]| cosim_in(tmp.path(), args);
    let dist = dist().display().to_string();
    let ssp = tmp.path().join("active-14.ssp").display().to_string();
    let (ok, e) = cosim(&[
        "export",
        "active",
        "--yield-scale",
        "1.4",
        "--fmus",
        &dist,
        "--out",
        &ssp,
    ]);
    assert!(ok, "{e}");
    let r = records.display().to_string();
    let common = [
        "--records",
        &r,
        "--cases",
        "northridge-1.0",
        "--fmus",
        &dist,
    ];
    let (ok, e) = cosim(
        &[
            &[
                "benchmark",
                "active",
                "--yield-scale",
                "1.4",
                "--out",
                "builtin",
            ],
            &common[..],
        ]
        .concat(),
    );
    assert!(ok, "{e}");
    let n = tmp
        .path()
        .join("builtin/normalisers.csv")
        .display()
        .to_string();
    let (ok, e) = cosim(
        &[
            &["benchmark", &ssp, "--normalisers", &n, "--out", "from-ssp"],
            &common[..],
        ]
        .concat(),
    );
    assert!(ok, "{e}");
    assert!(
        e.contains("bldg.fy_beam"),
        "the run says which file normalises it: {e}"
    );
    let values = |dir: &str| table_values(&tmp.path().join(dir));
    assert_eq!(values("from-ssp"), values("builtin"));
    let (ok, e) = cosim(&[&["benchmark", &ssp, "--out", "refused"], &common[..]].concat());
    assert!(
        !ok && e.contains("bldg.fy_column") && e.contains("--normalisers"),
        "{e}"
    );
    let (ok, e) = cosim(&[
        "export",
        "active",
        "--ssd-only",
        "--yield-scale",
        "1.4",
        "--out",
        "d",
    ]);
    assert!(!ok && e.contains("--ssd-only"), "{e}");
}
