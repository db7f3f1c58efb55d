//! The sampled FMUs give the same answer under the Jacobi and the Gauss–Seidel exchange when
//! they are told (`input_timing`) which instant the master's inputs belong to.
//!
//! The identifier: the SDOF Bouc–Wen system (`examples/identification/ssp/twodof_amff` with
//! `sb.preset=1 id.preset=1`, UKF, El Centro at PGA 0.15 g, noise off).
//! - Same structure response under both exchanges: Jacobi holds a_g(t_k) over [t_k, t_k+h],
//!   Gauss–Seidel (ground motion stepped first) a_g(t_{k+1}); with the record delayed by h
//!   for the Gauss–Seidel run both hold the same value, the structure's response is the same
//!   (checked), and the estimates must agree to round-off (1e-9 relative) at every row.
//! - The same record under both exchanges (what a user runs): the structure's loads differ by
//!   one step, the final estimates agree within 1e-3 and both are within the Jacobi figures
//!   of the truth; with the Jacobi timing under Gauss–Seidel they are 10–30 % off (the
//!   misalignment this parameter removes).
//! - Identifier at 0.01 s, structure at 0.005 s (step multiple 2): Gauss–Seidel delivers the
//!   structure's response at t_k + h, an instant Jacobi never samples at this rate, so the
//!   two agree to the decimation error (2 %), not to round-off; the Jacobi timing under
//!   Gauss–Seidel is still worse (c +8 %).
//!
//! The controller: fed by a ground-motion source directly (no plant in between), its voltage
//! sequence under Gauss–Seidel with `input_timing = 1` equals the Jacobi sequence to
//! round-off, and differs without it.
//!
//! Needs the packed FMUs in dist/ (`target/release/cosim pack --out dist`) and the El Centro
//! record in `../shared/data/ground-motions`.

use cosim_master::algorithm::{Algorithm, Execution, RunConfig};
use cosim_master::archive::TempDir;
use cosim_master::observer::TimeSeries;
use cosim_master::ssp;
use cosim_master::system::{SystemSpec, Value};
use std::path::{Path, PathBuf};

mod common;
use common::{dist, root};

const H: f64 = 0.01;
/// Truth of `shear_building` preset 1.
const K_TRUE: f64 = 9.0;
const C_TRUE: f64 = 0.3;

fn el_centro() -> PathBuf {
    let p = root().join("../shared/data/ground-motions/elcentro_1940_ns.txt");
    assert!(p.is_file(), "El Centro record required at {}", p.display());
    p
}

/// The record with every time moved by `dt` (same values, same text of the values).
fn delayed(src: &Path, dt: f64, dir: &Path) -> PathBuf {
    let text = std::fs::read_to_string(src).unwrap();
    let mut out = String::new();
    for line in text.lines() {
        let mut it = line.split_whitespace();
        match (it.next().map(str::parse::<f64>), it.next()) {
            (Some(Ok(t)), Some(a)) => out.push_str(&format!("{:?} {a}\n", t + dt)),
            _ => out.push_str(&format!("{line}\n")),
        }
    }
    let p = dir.join("delayed.txt");
    std::fs::write(&p, out).unwrap();
    p
}

fn set(spec: &mut SystemSpec, inst: &str, var: &str, v: Value) {
    let c = spec.find_mut(inst).unwrap();
    c.params.retain(|(n, _)| n != var);
    c.params.push((var.to_string(), v));
}

/// The SDOF Bouc–Wen identification system on `record`, base step `h`, identifier every
/// `multiple` steps.
fn sdof(record: &Path, timing: i32, h: f64, multiple: u32) -> SystemSpec {
    dist();
    let mut spec = ssp::read(&root().join("examples/identification/ssp/twodof_amff"))
        .unwrap()
        .spec;
    set(&mut spec, "gm", "scale", Value::Real(0.43064));
    let rec = record.to_str().unwrap().to_string();
    set(&mut spec, "gm", "record", Value::String(rec));
    set(&mut spec, "sb", "preset", Value::Integer(1));
    for (v, x) in [
        ("preset", 1),
        ("algorithm", 3),
        ("input_timing", timing),
        ("seed", 1),
    ] {
        set(&mut spec, "id", v, Value::Integer(x));
    }
    set(&mut spec, "id", "noise_ratio", Value::Real(0.0));
    spec.find_mut("id").unwrap().step_multiple = multiple;
    spec.experiment.step = Some(h);
    spec.experiment.stop = Some(30.0);
    spec
}

fn run(spec: &SystemSpec, a: Algorithm, rec: &[&str]) -> TimeSeries {
    let cfg = RunConfig::from_spec(spec).unwrap().algorithm(a);
    let mut ts = TimeSeries::default();
    Execution::new(spec, cfg)
        .unwrap()
        .run(rec, &mut [&mut ts])
        .unwrap();
    ts
}

const EST: [&str; 3] = ["id.k_hat[1]", "id.c_hat[1]", "sb.a[1]"];

fn last(ts: &TimeSeries, name: &str) -> f64 {
    *ts.get(name).unwrap().last().unwrap()
}

/// (k error, c error) of the final estimates, relative.
fn errors(ts: &TimeSeries) -> (f64, f64) {
    (
        last(ts, "id.k_hat[1]") / K_TRUE - 1.0,
        last(ts, "id.c_hat[1]") / C_TRUE - 1.0,
    )
}

fn max_rel_diff(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len());
    let scale = a.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
    a.iter()
        .zip(b)
        .fold(0.0_f64, |m, (x, y)| m.max((x - y).abs() / scale))
}

#[test]
fn identifier_same_response_same_estimates_under_both_exchanges() {
    let tmp = TempDir::new("exchange").unwrap();
    let a = el_centro();
    let b = delayed(&a, H, tmp.path());
    let j = run(&sdof(&a, 0, H, 1), Algorithm::Jacobi, &EST);
    let g = run(&sdof(&b, 1, H, 1), Algorithm::GaussSeidel, &EST);
    // the structure saw the same loads
    let resp = max_rel_diff(j.get("sb.a[1]").unwrap(), g.get("sb.a[1]").unwrap());
    assert!(resp < 1e-12, "structure response differs by {resp:e}");
    for v in ["id.k_hat[1]", "id.c_hat[1]"] {
        let (x, y) = (j.get(v).unwrap(), g.get(v).unwrap());
        for (k, (p, q)) in x.iter().zip(y).enumerate() {
            assert!(
                (p - q).abs() <= 1e-9 * p.abs(),
                "{v} at t = {}: Jacobi {p}, Gauss-Seidel {q}",
                j.time[k]
            );
        }
    }
    let (ek, ec) = errors(&j);
    eprintln!(
        "same response: Jacobi k {:+.4} %, c {:+.4} %",
        100.0 * ek,
        100.0 * ec
    );
    // without the timing the same data give other estimates (the test can fail)
    let wrong = run(&sdof(&b, 0, H, 1), Algorithm::GaussSeidel, &EST);
    let (wk, wc) = errors(&wrong);
    eprintln!(
        "same response, Gauss-Seidel with input_timing 0: k {:+.4} %, c {:+.4} %",
        100.0 * wk,
        100.0 * wc
    );
    assert!(wk.abs() > 0.05 && wc.abs() > 0.1, "{wk} {wc}");
}

#[test]
fn identifier_same_record_under_both_exchanges() {
    let a = el_centro();
    // the identifier samples at H = 0.01 s; with multiple 2 the structure runs at H/2
    for multiple in [1, 2] {
        let h = H / multiple as f64;
        let j = run(&sdof(&a, 0, h, multiple), Algorithm::Jacobi, &EST);
        let g = run(&sdof(&a, 1, h, multiple), Algorithm::GaussSeidel, &EST);
        let w = run(&sdof(&a, 0, h, multiple), Algorithm::GaussSeidel, &EST);
        let (jk, jc) = errors(&j);
        let (gk, gc) = errors(&g);
        let (wk, wc) = errors(&w);
        eprintln!(
            "identifier at {multiple}h: Jacobi k {:+.4} % c {:+.4} %; Gauss-Seidel, input_timing 1: \
             k {:+.4} % c {:+.4} %; input_timing 0: k {:+.4} % c {:+.4} %",
            100.0 * jk,
            100.0 * jc,
            100.0 * gk,
            100.0 * gc,
            100.0 * wk,
            100.0 * wc
        );
        // at 2h the exchanges sample the structure at different instants (Jacobi at t_k,
        // Gauss-Seidel at t_k + h): they agree to the decimation error, not to round-off
        let tol = if multiple == 1 { 1e-3 } else { 2e-2 };
        assert!((jk - gk).abs() < tol, "k: Jacobi {jk}, Gauss-Seidel {gk}");
        assert!((jc - gc).abs() < tol, "c: Jacobi {jc}, Gauss-Seidel {gc}");
        assert!(jk.abs() < 0.01 && gk.abs() < 0.01, "k {jk} {gk}");
        assert!(jc.abs() < 0.04 && gc.abs() < 0.04, "c {jc} {gc}");
        // the Jacobi timing under Gauss-Seidel: one step (h) of misalignment
        if multiple == 1 {
            assert!(wk > 0.1 && wc > 0.2, "k {wk}, c {wc}");
        } else {
            assert!(wc > 0.05, "c {wc}");
        }
    }
}

/// Ground motion → controller (law 11, active LQG): `ag` and the accelerometers of floors
/// 2, 4, …, 20 read the ground motion times a factor per floor, so the measured signal does
/// not depend on any plant.
fn open_loop_controller(timing: i32) -> SystemSpec {
    let d = dist();
    let mut s = SystemSpec::new("controller_open_loop");
    s.component("gm", d.join("ground_motion.fmu"));
    s.component("ctrl", d.join("controller.fmu"));
    s.param("gm", "seed", Value::Integer(5));
    s.param("ctrl", "law", Value::Integer(11));
    s.param("ctrl", "input_timing", Value::Integer(timing));
    s.connect("gm.ag", "ctrl.ag").unwrap();
    for f in (2..=20).step_by(2) {
        s.connect_linear("gm.ag", &format!("ctrl.a[{f}]"), 0.1 * f as f64, 0.0)
            .unwrap();
    }
    s.experiment.stop = Some(10.0);
    s.experiment.step = Some(0.005);
    s
}

#[test]
fn controller_output_sequence_is_the_same_under_both_exchanges() {
    let rec = ["ctrl.f_des[1]", "ctrl.f_des[20]", "ctrl.a_meas[20]"];
    let j = run(&open_loop_controller(0), Algorithm::Jacobi, &rec);
    let g = run(&open_loop_controller(1), Algorithm::GaussSeidel, &rec);
    let w = run(&open_loop_controller(0), Algorithm::GaussSeidel, &rec);
    let fd = j.get("ctrl.f_des[20]").unwrap();
    assert!(
        fd.iter().any(|x| x.abs() > 1e3),
        "the controller acts: peak desired force {}",
        fd.iter().fold(0.0_f64, |m, x| m.max(x.abs()))
    );
    for v in rec {
        let d = max_rel_diff(j.get(v).unwrap(), g.get(v).unwrap());
        assert!(
            d <= 1e-12,
            "{v}: Jacobi and Gauss-Seidel (input_timing 1) differ by {d:e}"
        );
        let dw = max_rel_diff(j.get(v).unwrap(), w.get(v).unwrap());
        eprintln!("{v}: Gauss-Seidel with input_timing 0 differs by {dw:.3e} of the peak");
        assert!(dw > 1e-3, "{v}: the timing makes no difference ({dw:e})");
    }
}
