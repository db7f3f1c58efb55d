//! The `cosim` command line as a user meets it, run from a folder that is not the repository:
//! where the FMUs and records come from (flag, environment variable, working directory; the
//! sources printed), one error for a missing folder or file (never one copy per case), the
//! messages of a bad parameter or record, and no result file behind a failed run.
//! Release FMUs packed into a temporary folder (`cargo build --release` first).

use cosim_master::archive::TempDir;
use cosim_master::pack::{pack_one, PackOptions};
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

// The workspace's FMU list, which the `cosim` binary owns.
#[path = "../src/fmus.rs"]
mod fmus;
use fmus::FMUS as REGISTRY;

fn pack(dir: &Path, ids: &[&str]) {
    let o = PackOptions::new(dir.to_path_buf(), "release", None);
    for id in ids {
        let p = REGISTRY.iter().find(|p| p.id == *id).expect("registered");
        assert!(
            o.cdylib_path(p).is_file(),
            "run `cargo build --release` first"
        );
        pack_one(p, &o).expect("pack + validate");
    }
}

/// `cosim ARGS` in `cwd` with none of the COSIM_* path variables unless given in `env`.
fn cosim(cwd: &Path, args: &[&str], env: &[(&str, &Path)]) -> Output {
    let mut c = Command::new(env!("CARGO_BIN_EXE_cosim"));
    c.current_dir(cwd).args(args);
    for v in ["COSIM_FMUS", "COSIM_RECORDS", "COSIM_NORMALISERS"] {
        c.env_remove(v);
    }
    for (k, v) in env {
        c.env(k, v);
    }
    c.output().expect("cosim runs")
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

const FMUS: [&str; 3] = ["ground_motion", "building", "mr_damper"];

#[test]
fn benchmark_sources_and_single_errors() {
    let tmp = TempDir::new("cli-paths").unwrap();
    let fmus: PathBuf = tmp.path().join("fmus");
    pack(&fmus, &FMUS);
    let empty = tmp.path().join("empty");
    std::fs::create_dir_all(&empty).unwrap();
    let work = tmp.path().join("work");
    std::fs::create_dir_all(&work).unwrap();

    // a folder without the FMUs, by flag and by variable: one error naming the source
    let o = cosim(
        &work,
        &["benchmark", "passive-on", "--fmus", "../empty"],
        &[],
    );
    let e = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{e}");
    assert_eq!(e.matches("has no ground_motion.fmu").count(), 1, "{e}");
    assert!(!e.contains("[passive-on]"), "no case ran: {e}");
    let o = cosim(
        &work,
        &["benchmark", "passive-on"],
        &[("COSIM_FMUS", &empty)],
    );
    let e = stderr(&o);
    assert!(
        e.contains("from COSIM_FMUS") && e.contains("--fmus DIR"),
        "{e}"
    );
    let o = cosim(
        &work,
        &["benchmark", "passive-on"],
        &[("COSIM_FMUS", &work.join("nope"))],
    );
    assert!(stderr(&o).contains("COSIM_FMUS=") && stderr(&o).contains("not a folder"));

    // records: a missing folder, an empty one: one error each, the synthetic motion named
    let o = cosim(
        &work,
        &[
            "benchmark",
            "passive-on",
            "--fmus",
            "../fmus",
            "--records",
            "none",
        ],
        &[],
    );
    let e = stderr(&o);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        e.contains("--records none: not a folder") && e.contains("synthetic"),
        "{e}"
    );
    let o = cosim(
        &work,
        &[
            "benchmark",
            "passive-on",
            "--fmus",
            "../fmus",
            "--records",
            "../empty",
        ],
        &[],
    );
    let e = stderr(&o);
    assert_eq!(e.matches("error:").count(), 1, "{e}");
    assert!(
        e.contains("elcentro_1940_ns.txt") && e.contains("kobe_1995_jma_ns.txt"),
        "{e}"
    );
    assert!(!e.contains("[passive-on]"), "{e}");

    // a run: FMUs from the variable, the synthetic motion chosen by name, sources printed
    let o = cosim(
        &work,
        &[
            "benchmark",
            "passive-off",
            "--records",
            "synthetic",
            "--cases",
            "synthetic-0.5",
            "--out",
            "b",
        ],
        &[("COSIM_FMUS", &fmus)],
    );
    let e = stderr(&o);
    assert!(o.status.success(), "{e}");
    assert!(
        e.contains("fmus: ") && e.contains("(from COSIM_FMUS)"),
        "{e}"
    );
    assert!(
        e.contains("records: the seeded synthetic motion") && e.contains("from --records"),
        "{e}"
    );
    let md = std::fs::read_to_string(work.join("b/table.md")).unwrap();
    let head = md.lines().nth(2).unwrap();
    assert!(head.contains("--records synthetic"), "{head}");
    assert!(
        !head.contains(&*tmp.path().to_string_lossy()),
        "no machine path: {head}"
    );

    // the working directory's dist/ when neither flag nor variable is given
    std::fs::rename(&fmus, work.join("dist")).unwrap();
    let o = cosim(
        &work,
        &[
            "benchmark",
            "passive-off",
            "--cases",
            "synthetic-0.5",
            "--out",
            "c",
        ],
        &[],
    );
    let e = stderr(&o);
    assert!(o.status.success(), "{e}");
    assert!(e.contains("(from the working directory)"), "{e}");
    assert!(
        e.contains("records: the seeded synthetic motion") && e.contains("default"),
        "{e}"
    );
}

#[test]
fn parameter_and_record_messages_and_no_file_behind_a_failed_run() {
    let tmp = TempDir::new("cli-messages").unwrap();
    pack(tmp.path(), &["mr_damper", "ground_motion"]);
    let damper = tmp.path().join("mr_damper.fmu");
    let gm = tmp.path().join("ground_motion.fmu");
    let d = damper.to_str().unwrap();
    let out = tmp.path().join("out.csv");
    let o = cosim(
        tmp.path(),
        &[
            "run",
            d,
            "--stop-time",
            "0.01",
            "--step",
            "0.005",
            "--param",
            "model=7",
            "--output",
            out.to_str().unwrap(),
        ],
        &[],
    );
    let e = stderr(&o);
    assert!(!o.status.success());
    assert!(
        e.contains("--param model=7: 7 is above the maximum 3"),
        "{e}"
    );
    assert!(
        e.contains("allowed: 1 to 3") && e.contains("Bingham"),
        "{e}"
    );
    assert!(!e.contains("--param mr_damper"), "{e}");
    assert!(!out.exists(), "a failed run leaves no CSV");
    let o = cosim(
        tmp.path(),
        &[
            "run",
            d,
            "--stop-time",
            "0.01",
            "--step",
            "0.005",
            "--param",
            "n_devices=0",
        ],
        &[],
    );
    let e = stderr(&o);
    assert!(
        e.contains("n_devices=0: 0 is below the minimum 1; allowed: ≥ 1"),
        "{e}"
    );
    assert_eq!(
        e.matches("mr_damper").count(),
        0,
        "the instance is not repeated: {e}"
    );

    // a record with a third column: the file and line; an earlier result stays untouched
    std::fs::write(&out, "earlier result\n").unwrap();
    let rec = tmp.path().join("three.txt");
    std::fs::write(&rec, "0 0\n0.01 1 9\n").unwrap();
    let o = cosim(
        tmp.path(),
        &[
            "run",
            gm.to_str().unwrap(),
            "--stop-time",
            "0.02",
            "--step",
            "0.01",
            "--param",
            &format!("record={}", rec.display()),
            "--output",
            out.to_str().unwrap(),
        ],
        &[],
    );
    let e = stderr(&o);
    assert!(!o.status.success());
    assert!(
        e.contains("three.txt") && e.contains("line 2") && e.contains("3 columns"),
        "{e}"
    );
    assert!(
        !e.contains("fmi2Error (fmi2"),
        "the FMU's reason first: {e}"
    );
    assert_eq!(std::fs::read_to_string(&out).unwrap(), "earlier result\n");
    let left: Vec<_> = std::fs::read_dir(tmp.path())
        .unwrap()
        .filter_map(|e| e.ok())
        .filter(|e| e.file_name().to_string_lossy().contains("partial"))
        .collect();
    assert!(left.is_empty(), "temporary file left behind");
    // a missing record: named, from the FMU's own message
    let o = cosim(
        tmp.path(),
        &[
            "run",
            gm.to_str().unwrap(),
            "--stop-time",
            "0.02",
            "--step",
            "0.01",
            "--param",
            "record=missing.txt",
        ],
        &[],
    );
    let e = stderr(&o);
    assert!(
        e.contains("error: ground_motion: cannot read record \"missing.txt\""),
        "{e}"
    );
}

#[test]
fn system_messages_name_the_instance_once_and_the_reason() {
    use cosim_master::algorithm::{Execution, RunConfig};
    use cosim_master::system::{SystemSpec, Value};
    let tmp = TempDir::new("system-messages").unwrap();
    pack(tmp.path(), &["mr_damper", "ground_motion"]);
    let run = |s: &SystemSpec| {
        let cfg = RunConfig::from_spec(s).unwrap();
        Execution::new(s, cfg)
            .and_then(|ex| ex.run(&["gm.ag"], &mut []))
            .unwrap_err()
            .to_string()
    };
    let mut s = SystemSpec::new("messages");
    s.component("gm", tmp.path().join("ground_motion.fmu"));
    s.component("damper_1", tmp.path().join("mr_damper.fmu"));
    s.connect("gm.ag", "damper_1.v").unwrap();
    s.experiment.stop = Some(0.02);
    s.experiment.step = Some(0.01);
    s.param("gm", "record", Value::String("missing.txt".into()));
    let e = run(&s);
    assert!(
        e.starts_with("initialisation: gm: cannot read record \"missing.txt\""),
        "{e}"
    );
    s.param("gm", "record", Value::String(String::new()));
    s.param("damper_1", "n_devices", Value::Integer(0));
    let e = run(&s);
    assert!(
        e.contains("start value damper_1.n_devices=0: 0 is below the minimum 1; allowed: ≥ 1"),
        "{e}"
    );
    assert_eq!(e.matches("damper_1").count(), 1, "{e}");

    // `cosim run SYSTEM` that fails in initialisation leaves no result file
    s.param("damper_1", "n_devices", Value::Integer(1));
    s.find_mut("gm").unwrap().params.clear(); // the synthetic motion by default
    let ssp = cosim_master::ssp::write_ssp(&s, &tmp.path().join("sys.ssp")).unwrap();
    let out = tmp.path().join("sys.csv");
    let o = cosim(
        tmp.path(),
        &[
            "run",
            ssp.to_str().unwrap(),
            "--param",
            "gm.record=missing.txt",
            "--output",
            out.to_str().unwrap(),
            "--quiet",
        ],
        &[],
    );
    assert!(!o.status.success());
    assert!(stderr(&o).contains("cannot read record"), "{}", stderr(&o));
    assert!(!out.exists(), "a failed system run leaves no CSV");
    let o = cosim(
        tmp.path(),
        &[
            "run",
            ssp.to_str().unwrap(),
            "--output",
            out.to_str().unwrap(),
            "--quiet",
        ],
        &[],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(out.is_file());
}

#[test]
fn bad_weight_study_options_fail_before_any_run() {
    // A force factor of 0, an unknown saturation, a --seeds 0, a layout of 3 storeys, an
    // accelerometer on floor 21, a yield scale of 0 or -1 (benchmark, demo), a criterion J11 in the condition of `place assess` and a
    // missing campaign folder are refused with the option named, before any record is read
    // (no records folder is given at all).
    let tmp = TempDir::new("cli-weights").unwrap();
    let out = tmp.path().join("out");
    let o_str = out.display().to_string();
    let one = format!("1{}", ",0".repeat(19));
    let missing = tmp.path().join("no-campaign").display().to_string();
    for (args, needle) in [
        (
            vec![
                "lqg-weights",
                "--force-profile",
                "flat,1-2x0",
                "--out",
                &o_str,
            ],
            "--force-profile 1-2x0",
        ),
        (
            vec!["lqg-weights", "--saturation", "clip,soft", "--out", &o_str],
            "--saturation",
        ),
        (
            vec!["benchmark", "active", "--seeds", "0", "--out", &o_str],
            "--seeds",
        ),
        (
            vec!["lqg-weights", "--layout", "1,2,3", "--out", &o_str],
            "--layout",
        ),
        (
            vec!["benchmark", "active", "--sensors", "4,21", "--out", &o_str],
            "--sensors",
        ),
        (
            vec!["benchmark", "active", "--yield-scale", "0", "--out", &o_str],
            "--yield-scale 0",
        ),
        (
            vec!["demo", "semi-active", "--yield-scale=-1", "--out", &o_str],
            "--yield-scale -1",
        ),
        (
            vec![
                "place",
                "assess",
                "--layouts",
                &one,
                "--below",
                "J1,J11",
                "--out",
                &o_str,
            ],
            "--below \"J11\"",
        ),
        (
            vec!["place", "assess", "--front", &missing, "--out", &o_str],
            "front.csv",
        ),
        (
            vec![
                "place",
                "assess",
                "--layouts",
                &one,
                "--seeds",
                "0",
                "--out",
                &o_str,
            ],
            "--seeds",
        ),
    ] {
        let o = cosim(tmp.path(), &args, &[]);
        assert!(!o.status.success(), "{args:?} must fail");
        let e = stderr(&o);
        assert!(e.contains(needle), "{args:?}: {e}");
        assert!(!out.exists(), "{args:?} left {}", out.display());
    }
}

#[test]
fn the_semi_active_demo_takes_a_layout_and_accelerometers() {
    // `cosim demo semi-active --layout … --sensors …` on the synthetic motion: the seven
    // systems run with the 7 given devices (J15) and the active controller reads the five
    // accelerometers (J16; COC: five plus a force sensor in each of the six storeys with
    // devices), and the table's header names both options.
    let tmp = TempDir::new("cli-demo-placed").unwrap();
    let fmus = tmp.path().join("fmus");
    pack(
        &fmus,
        &["ground_motion", "building", "mr_damper", "controller"],
    );
    let out = tmp.path().join("out");
    let layout = "0,0,1,2,0,0,1,0,0,0,1,1,0,0,0,1,0,0,0,0";
    let o = cosim(
        tmp.path(),
        &[
            "demo",
            "semi-active",
            "--records",
            "synthetic",
            "--layout",
            layout,
            "--sensors",
            "4,8,12,16,20",
            "--fmus",
            &fmus.display().to_string(),
            "--out",
            &out.display().to_string(),
        ],
        &[],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let table = std::fs::read_to_string(out.join("table.csv")).unwrap();
    let max = |j: &str, system: &str| -> f64 {
        let row = table
            .lines()
            .find(|l| l.starts_with(&format!("{j},{system},")))
            .unwrap_or_else(|| panic!("no row {j} {system}"));
        row.rsplit(',').next().unwrap().parse().unwrap()
    };
    for system in ["active", "coc", "mcoc", "passive-on"] {
        assert_eq!(max("J15", system), 7.0, "{system}");
    }
    assert_eq!(max("J16", "active"), 5.0);
    assert_eq!(max("J16", "coc"), 11.0);
    let md = std::fs::read_to_string(out.join("table.md")).unwrap();
    assert!(
        md.contains(&format!("--layout {layout} --sensors 4,8,12,16,20")),
        "{}",
        md.lines().nth(2).unwrap_or("")
    );
}
