//! The exchange a system is meant for: `cosim export` names the iterated Gauss–Seidel (with
//! its settings) for the built-in benchmark systems in the SSD annotation
//! `<cosim:Exchange algorithm="…"/>`, and `cosim run` without `--algorithm` uses it; an SSD without the annotation runs Jacobi (as fmpy and
//! libcosim); `--algorithm` wins; a bad value is an error with file and line. Needs the packed
//! FMUs in dist/.

use cosim_master::archive::TempDir;
use std::path::Path;
use std::process::Command;

mod common;
use common::{dist, root};

/// `cosim run SYSTEM --stop-time 1 --record … EXTRA`: (CSV text, stderr).
fn run(system: &Path, out: &Path, record: &str, extra: &[&str]) -> (String, String) {
    let o = Command::new(env!("CARGO_BIN_EXE_cosim"))
        .arg("run")
        .arg(system)
        .args(["--stop-time", "1", "--quiet", "--record", record])
        .args(extra)
        .arg("--output")
        .arg(out)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr).into_owned();
    assert!(o.status.success(), "{err}");
    (std::fs::read_to_string(out).unwrap(), err)
}

#[test]
fn exported_benchmark_system_runs_the_exchange_it_names() {
    let t = TempDir::new("exchange-export").unwrap();
    let dir = t.path().join("passive-on");
    let o = Command::new(env!("CARGO_BIN_EXE_cosim"))
        .args(["export", "passive-on", "--ssd-only", "--fmus"])
        .arg(dist())
        .arg("--out")
        .arg(&dir)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let ssd = std::fs::read_to_string(dir.join("SystemStructure.ssd")).unwrap();
    assert!(
        ssd.contains("<ssc:Annotation type=\"com.github.cosim\"><cosim:Exchange algorithm=\"iterated-gauss-seidel\" relativeTolerance=\"1e-3\" absoluteTolerance=\"1e-9\" maxIterations=\"8\" relaxation=\"aitken\" predictor=\"linear\"/></ssc:Annotation>"),
        "{ssd}"
    );
    assert!(
        ssd.contains("<cosim:InputHold mode=\"average\"/>"),
        "the dampers hold the step average: {ssd}"
    );
    let rec = "bldg.a[20],bldg.d[1],damper_01.force";
    let p = |n: &str| t.path().join(n);
    let (plain, why) = run(&dir, &p("plain.csv"), rec, &[]);
    let (gs, flag) = run(
        &dir,
        &p("gs.csv"),
        rec,
        &["--algorithm", "iterated-gauss-seidel"],
    );
    let (plain_gs, _) = run(&dir, &p("pgs.csv"), rec, &["--algorithm", "gauss-seidel"]);
    let (jac, _) = run(&dir, &p("jacobi.csv"), rec, &["--algorithm", "jacobi"]);
    assert_eq!(plain.lines().count(), 202);
    assert!(
        plain == gs,
        "no --algorithm = the annotation's iterated-gauss-seidel"
    );
    assert!(plain != plain_gs, "plain gauss-seidel gives another result");
    assert!(
        plain != jac,
        "jacobi gives another result: the comparison can fail"
    );
    assert!(
        why.contains("iterated-gauss-seidel (rtol 1e-3, atol 1e-9, ≤ 8 sweeps, Aitken, linear predictor) exchange (named by the SSD's annotation)"),
        "{why}"
    );
    assert!(
        flag.contains("iterated-gauss-seidel (rtol 1e-3, atol 1e-9, ≤ 8 sweeps, Aitken, linear predictor) exchange (--algorithm)"),
        "{flag}"
    );
    // the committed example is the same export
    let (ex, _) = run(
        &root().join("examples/benchmark/ssp/passive-on"),
        &p("example.csv"),
        rec,
        &[],
    );
    assert!(ex == plain);
}

/// examples/ssp/gm_shear (no annotation) copied into `dir` with its sources made absolute,
/// `annotation` (an `<ssc:Annotation>`, or "") added to the default experiment; returns the
/// 1-based line of the annotation's `<cosim:Exchange>` element.
fn foreign(dir: &Path, annotation: &str) -> usize {
    let src = root().join("examples/ssp/gm_shear");
    std::fs::create_dir_all(dir).unwrap();
    std::fs::copy(src.join("gm.ssv"), dir.join("gm.ssv")).unwrap();
    let text = std::fs::read_to_string(src.join("SystemStructure.ssd")).unwrap();
    assert!(!text.contains("Exchange"), "gm_shear names no exchange");
    let d = format!("{}/", dist().display());
    let mut text = text.replace("../../../dist/", &d);
    if !annotation.is_empty() {
        let end = "</ssc:Annotation></ssd:Annotations>";
        assert!(text.contains(end));
        text = text.replace(
            end,
            &format!("</ssc:Annotation>\n{annotation}</ssd:Annotations>"),
        );
    }
    std::fs::write(dir.join("SystemStructure.ssd"), &text).unwrap();
    text.lines()
        .position(|l| l.contains("Exchange"))
        .map_or(0, |i| i + 1)
}

#[test]
fn a_system_without_annotation_runs_jacobi_and_a_bad_value_is_an_error() {
    let t = TempDir::new("exchange-foreign").unwrap();
    let dir = t.path().join("plain");
    assert_eq!(foreign(&dir, ""), 0);
    let p = |n: &str| t.path().join(n);
    let (plain, why) = run(&dir, &p("plain.csv"), "sb.x[1]", &[]);
    let (jac, _) = run(
        &dir,
        &p("jacobi.csv"),
        "sb.x[1]",
        &["--algorithm", "jacobi"],
    );
    let (gs, _) = run(
        &dir,
        &p("gs.csv"),
        "sb.x[1]",
        &["--algorithm", "gauss-seidel"],
    );
    assert!(plain == jac, "no annotation, no --algorithm: Jacobi");
    assert!(plain != gs, "gauss-seidel gives another result");
    assert!(why.contains("jacobi exchange (default"), "{why}");
    // an annotation naming jacobi: --algorithm still wins
    let named = t.path().join("named");
    foreign(
        &named,
        "<ssc:Annotation type=\"com.github.cosim\"><cosim:Exchange xmlns:cosim=\"https://github.com/cosim/annotations\" algorithm=\"jacobi\"/></ssc:Annotation>",
    );
    let (over, _) = run(
        &named,
        &p("over.csv"),
        "sb.x[1]",
        &["--algorithm", "gauss-seidel"],
    );
    assert!(over == gs);
    // an unknown value: the file and the line
    let bad = t.path().join("bad");
    let line = foreign(
        &bad,
        "<ssc:Annotation type=\"com.github.cosim\">\n  <cosim:Exchange xmlns:cosim=\"https://github.com/cosim/annotations\" algorithm=\"seidel\"/></ssc:Annotation>",
    );
    assert!(line > 1);
    let o = Command::new(env!("CARGO_BIN_EXE_cosim"))
        .arg("run")
        .arg(&bad)
        .args(["--quiet", "--output"])
        .arg(p("bad.csv"))
        .output()
        .unwrap();
    assert!(!o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    let want = format!(
        "{}:{line}: <Exchange>: algorithm=\"seidel\" is not jacobi, gauss-seidel or iterated-gauss-seidel",
        bad.join("SystemStructure.ssd").display()
    );
    assert!(err.contains(&want), "{err}\nwant {want}");
    assert!(!p("bad.csv").exists());
}
