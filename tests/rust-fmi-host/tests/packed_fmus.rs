//! Every packed FMU (dist/*.fmu) run in rust-fmi, the Rust ecosystem's FMI importer (the `fmi`
//! crate: `fmi::import::from_path`, `Fmi2Import::instantiate_cs`, `do_step`), and in our master
//! (`cosim run`) on the same inputs, compared output by output.
//!
//! Same experiment in both hosts: start values as the FMU declares them (no parameter set),
//! `fmi2SetupExperiment(no tolerance, 0, STOP)`, the inputs at t0 set in initialisation mode,
//! then for k = 0..N: inputs at t_k, `fmi2DoStep(t_k, t_{k+1} - t_k)` with t_k = k·H, outputs
//! read after initialisation and after every step. The inputs are tabulated on the step grid
//! (one CSV row per t_k, written in round-trip precision), so `cosim`'s interpolation gives
//! exactly the values set here. `cosim run` records its default outputs (every non-String
//! output); this host reads the same names from the CSV header and gets them through
//! `fmi2GetReal`/`fmi2GetInteger`.
//!
//! The FMUs are deterministic and both hosts make the same calls with the same arguments, so
//! the results must agree to the last bit; the tolerance (relative to each column's peak) is
//! TOL, and the largest difference found is printed (`cargo test -- --nocapture`).
//!
//! Needs `target/release/cosim` (or the binary `COSIM_BIN` names) and `dist/` (build with
//! `cargo build --release --workspace && target/release/cosim pack --out dist`).

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common};
use fmi::fmi2::schema::{Causality, ScalarVariableElement};
use std::path::{Path, PathBuf};
use std::process::Command;

const H: f64 = 0.005;
const N: usize = 200;
const STOP: f64 = H * N as f64;
const TOL: f64 = 1e-12;

fn repo_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .canonicalize()
        .expect("repository root")
}

fn cosim_exe() -> PathBuf {
    std::env::var_os("COSIM_BIN")
        .map(PathBuf::from)
        .unwrap_or_else(|| repo_root().join("target/release/cosim"))
}

const HINT: &str =
    "build with `cargo build --release --workspace && target/release/cosim pack --out dist`";

/// The input signal of the `i`-th Real input: a sine whose amplitude suits the quantity (the
/// interface contract's names: `ag`, `a[..]`, `a_meas[..]` [m/s2]; damper forces `f[..]`,
/// `f_meas[..]` [N]; other floor loads `p[..]` [N], small (the identifier's estimator rejects
/// loads of damper size that its measured accelerations do not show); `x`, `d[..]` [m];
/// `v`, `dv[..]` [m/s]; `voltage` [V]; rust-fmi's model description has no units), its
/// frequency and phase different for every input, so that each input matters on its own.
fn signal(name: &str, i: usize, t: f64) -> f64 {
    let w = std::f64::consts::TAU * (0.7 + 0.13 * i as f64);
    let s = (w * t + 0.4 * i as f64).sin();
    let base = name.split('[').next().unwrap_or(name);
    match base {
        "ag" | "a" | "a_meas" => 1.5 * s,
        "f" | "f_meas" => 2.0e5 * s,
        "p" => 1.0e3 * s,
        "x" | "d" => 0.01 * s,
        "v" | "dv" => 0.05 * s,
        "voltage" => 2.5 + 2.5 * s,
        _ => s,
    }
}

struct Input {
    name: String,
    vr: u32,
}

fn real_inputs(import: &Fmi2Import) -> Vec<Input> {
    let md = fmi::traits::FmiImport::model_description(import);
    md.get_model_variables()
        .filter(|v| v.causality == Causality::Input)
        .map(|v| {
            assert!(
                matches!(v.elem, ScalarVariableElement::Real(_)),
                "input {} is not a Real; this test drives Real inputs only",
                v.name
            );
            Input {
                name: v.name.clone(),
                vr: v.value_reference,
            }
        })
        .collect()
}

fn grid(k: usize) -> f64 {
    k as f64 * H
}

/// The inputs at t_k, in `inputs` order.
fn input_values(inputs: &[Input], k: usize) -> Vec<f64> {
    inputs
        .iter()
        .enumerate()
        .map(|(i, inp)| signal(&inp.name, i, grid(k)))
        .collect()
}

/// `cosim run` with the input table; returns the header (without `time`) and the rows.
fn run_cosim(fmu: &Path, inputs: &[Input], work: &Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let exe = cosim_exe();
    assert!(exe.is_file(), "{} is missing; {HINT}", exe.display());
    let mut args: Vec<String> = vec![
        "run".into(),
        fmu.display().to_string(),
        "--stop-time".into(),
        format!("{STOP:?}"),
        "--step".into(),
        format!("{H:?}"),
        "--output".into(),
    ];
    let out = work.join("cosim.csv");
    args.push(out.display().to_string());
    if !inputs.is_empty() {
        let mut csv = String::from("time");
        for inp in inputs {
            csv.push(',');
            csv.push_str(&inp.name);
        }
        csv.push('\n');
        for k in 0..=N {
            csv.push_str(&format!("{:?}", grid(k)));
            for x in input_values(inputs, k) {
                csv.push_str(&format!(",{x:?}"));
            }
            csv.push('\n');
        }
        let path = work.join("input.csv");
        std::fs::write(&path, csv).expect("write the input CSV");
        args.push("--input".into());
        args.push(path.display().to_string());
    }
    let p = Command::new(&exe).args(&args).output().expect("run cosim");
    assert!(
        p.status.success(),
        "`cosim {}` failed:\n{}",
        args.join(" "),
        String::from_utf8_lossy(&p.stderr)
    );
    let text = std::fs::read_to_string(&out).expect("read cosim's CSV");
    let mut lines = text.lines();
    let header: Vec<String> = lines
        .next()
        .expect("a header")
        .split(',')
        .map(|h| h.trim_matches('"').to_string())
        .collect();
    assert_eq!(header[0], "time");
    let rows: Vec<Vec<f64>> = lines
        .map(|l| {
            l.split(',')
                .map(|x| x.parse::<f64>().unwrap_or_else(|e| panic!("{x:?}: {e}")))
                .collect()
        })
        .collect();
    (header[1..].to_vec(), rows)
}

enum Output {
    Real(u32),
    Integer(u32),
    Boolean(u32),
}

/// The same experiment in rust-fmi; one row per grid point, the columns of `names`.
fn run_rust_fmi(import: &Fmi2Import, inputs: &[Input], names: &[String]) -> Vec<Vec<f64>> {
    let md = fmi::traits::FmiImport::model_description(import);
    let outputs: Vec<Output> = names
        .iter()
        .map(|n| {
            let v = md
                .model_variable_by_name(n)
                .unwrap_or_else(|e| panic!("rust-fmi finds no variable {n}: {e:?}"));
            match v.elem {
                ScalarVariableElement::Real(_) => Output::Real(v.value_reference),
                ScalarVariableElement::Integer(_) | ScalarVariableElement::Enumeration => {
                    Output::Integer(v.value_reference)
                }
                ScalarVariableElement::Boolean(_) => Output::Boolean(v.value_reference),
                ScalarVariableElement::String => panic!("{n}: cosim recorded a String by default"),
            }
        })
        .collect();
    let in_vr: Vec<u32> = inputs.iter().map(|i| i.vr).collect();
    let mut inst = import
        .instantiate_cs("rust-fmi", false, true)
        .expect("fmi2Instantiate");
    inst.setup_experiment(None, 0.0, Some(STOP))
        .expect("fmi2SetupExperiment");
    inst.enter_initialization_mode()
        .expect("fmi2EnterInitializationMode");
    if !in_vr.is_empty() {
        inst.set_real(&in_vr, &input_values(inputs, 0))
            .expect("fmi2SetReal");
    }
    inst.exit_initialization_mode()
        .expect("fmi2ExitInitializationMode");
    let sample = |inst: &mut fmi::fmi2::instance::InstanceCS, t: f64| -> Vec<f64> {
        let mut row = vec![t];
        for o in &outputs {
            row.push(match *o {
                Output::Real(vr) => {
                    let mut x = [0.0];
                    inst.get_real(&[vr], &mut x).expect("fmi2GetReal");
                    x[0]
                }
                Output::Integer(vr) => {
                    let mut x = [0];
                    inst.get_integer(&[vr], &mut x).expect("fmi2GetInteger");
                    f64::from(x[0])
                }
                Output::Boolean(vr) => {
                    let mut x = [0];
                    inst.get_boolean(&[vr], &mut x).expect("fmi2GetBoolean");
                    f64::from(u8::from(x[0] != 0))
                }
            });
        }
        row
    };
    let mut rows = vec![sample(&mut inst, 0.0)];
    for k in 0..N {
        let (t, next) = (grid(k), grid(k + 1));
        if !in_vr.is_empty() {
            inst.set_real(&in_vr, &input_values(inputs, k))
                .expect("fmi2SetReal");
        }
        inst.do_step(t, next - t, true)
            .unwrap_or_else(|e| panic!("fmi2DoStep({t}, {}) failed: {e:?}", next - t));
        rows.push(sample(&mut inst, next));
    }
    inst.terminate().expect("fmi2Terminate");
    rows
}

/// Run one packed FMU in both hosts and compare every recorded output.
fn compare(name: &str) {
    let fmu = repo_root().join("dist").join(format!("{name}.fmu"));
    assert!(fmu.is_file(), "{} is missing; {HINT}", fmu.display());
    let import: Fmi2Import = fmi::import::from_path(&fmu)
        .unwrap_or_else(|e| panic!("rust-fmi cannot import {}: {e}", fmu.display()));
    let inputs = real_inputs(&import);
    let work = tempfile::Builder::new()
        .prefix(&format!("rust-fmi-{name}-"))
        .tempdir()
        .expect("temp dir");
    let (names, ours) = run_cosim(&fmu, &inputs, work.path());
    assert!(!names.is_empty(), "{name}: cosim recorded no outputs");
    assert_eq!(ours.len(), N + 1, "{name}: cosim wrote {} rows", ours.len());
    let theirs = run_rust_fmi(&import, &inputs, &names);
    let mut worst = (0.0f64, String::new());
    let mut moving = 0;
    for (j, col) in std::iter::once("time".to_string())
        .chain(names.iter().cloned())
        .enumerate()
    {
        let a: Vec<f64> = ours.iter().map(|r| r[j]).collect();
        let b: Vec<f64> = theirs.iter().map(|r| r[j]).collect();
        let peak = a.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        let diff = a
            .iter()
            .zip(&b)
            .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
        let rel = if peak > 0.0 { diff / peak } else { diff };
        assert!(
            rel <= TOL,
            "{name}.{col}: rust-fmi and cosim differ by {diff:.3e} (peak {peak:.3e})"
        );
        if rel >= worst.0 {
            worst = (rel, col.clone());
        }
        if a.iter().any(|x| *x != a[0]) {
            moving += 1;
        }
    }
    // the run does something: outputs move (columns that stay constant prove little)
    assert!(moving > 1, "{name}: no output changes over the run");
    println!(
        "{name}: {} outputs ({} of them change) x {} rows, {} inputs; largest difference rust-fmi vs cosim: {:.3e} of the peak ({})",
        names.len(),
        moving - 1,
        N + 1,
        inputs.len(),
        worst.0,
        worst.1
    );
}

#[test]
fn mr_damper_matches_cosim() {
    compare("mr_damper");
}

#[test]
fn building_matches_cosim() {
    compare("building");
}

#[test]
fn shear_building_matches_cosim() {
    compare("shear_building");
}

#[test]
fn ground_motion_matches_cosim() {
    compare("ground_motion");
}

#[test]
fn controller_matches_cosim() {
    compare("controller");
}

#[test]
fn identifier_matches_cosim() {
    compare("identifier");
}

#[test]
fn modal_identifier_matches_cosim() {
    compare("modal_identifier");
}
