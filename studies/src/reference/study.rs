//! The accuracy studies around the monolithic reference (`cosim accuracy`), each written as
//! CSV + markdown:
//!
//! - [`convergence`]: the reference's own convergence in its integration step h at a fixed
//!   control step T — worst-case J1–J6 per h and the largest relative change against the
//!   finest h over the cases;
//! - [`rate`]: J1–J6 (worst case over the cases) against the control step T, from the
//!   reference and from the Gauss–Seidel co-simulation at a given coupling step;
//! - [`coupling`]: the co-simulation's error against the reference at the same T, per
//!   exchange scheme and coupling step: the largest relative error over the cases of J1–J7
//!   and J10, the largest absolute error of J8 and J9, and the wall time (× real time).
//!
//! Every J is normalised by the same uncontrolled normalisers (the benchmark's file), so a
//! relative difference of two J is the relative difference of the raw responses.

use crate::benchmark::systems::{self, Steps, Variant};
use crate::benchmark::{self as bm, Case, CaseResult, Options};
use crate::evaluation::{Criteria, Normalisers};
use cosim_master::algorithm::Algorithm;
use cosim_master::system::SystemSpec;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use super::{run_cases, Settings};

/// What every study needs.
#[derive(Debug, Clone)]
pub struct Inputs {
    /// Records folder.
    pub records: PathBuf,
    /// The cases.
    pub cases: Vec<Case>,
    /// Uncontrolled normalisers, one per case.
    pub normalisers: Vec<Normalisers>,
    /// The normalisers file (co-simulation runs read it again).
    pub normalisers_file: PathBuf,
    /// Threads.
    pub jobs: usize,
    /// Folder of the packed FMUs (co-simulation studies).
    pub fmus: Option<PathBuf>,
    /// Repository root (TSKInv's model).
    pub root: PathBuf,
    /// Newmark (γ, β) of the reference's frame (None: average acceleration).
    pub newmark: Option<(f64, f64)>,
}

/// A table of text cells.
#[derive(Debug, Clone, Default)]
pub struct Table {
    /// Column names.
    pub header: Vec<String>,
    /// Rows.
    pub rows: Vec<Vec<String>>,
}

impl Table {
    /// CSV (cells contain no commas).
    pub fn csv(&self) -> String {
        let mut s = self.header.join(",") + "\n";
        for r in &self.rows {
            s += &(r.join(",") + "\n");
        }
        s
    }

    /// A markdown table.
    pub fn markdown(&self) -> String {
        let mut s = format!("| {} |\n", self.header.join(" | "));
        let _ = writeln!(s, "|{}", "---|".repeat(self.header.len()));
        for r in &self.rows {
            let _ = writeln!(s, "| {} |", r.join(" | "));
        }
        s
    }

    /// Write `name.csv` and `name.md` (with `title` and `note` above the table) into `out`.
    pub fn write(
        &self,
        out: &Path,
        name: &str,
        title: &str,
        note: &str,
    ) -> Result<Vec<PathBuf>, String> {
        std::fs::create_dir_all(out).map_err(|e| format!("{}: {e}", out.display()))?;
        let (c, m) = (
            out.join(format!("{name}.csv")),
            out.join(format!("{name}.md")),
        );
        std::fs::write(&c, self.csv()).map_err(|e| format!("{}: {e}", c.display()))?;
        let md = format!("# {title}\n\n{note}\n\n{}", self.markdown());
        std::fs::write(&m, md).map_err(|e| format!("{}: {e}", m.display()))?;
        Ok(vec![c, m])
    }
}

pub(super) fn criteria(r: &[CaseResult], n: &[Normalisers]) -> Vec<Criteria> {
    r.iter().zip(n).map(|(r, n)| r.criteria(n)).collect()
}

pub(super) fn worst(c: &[Criteria], j: usize) -> f64 {
    c.iter().map(|c| c[j]).fold(f64::NEG_INFINITY, f64::max)
}

pub(super) fn rel(a: f64, b: f64) -> f64 {
    if a == b {
        0.0
    } else {
        (a - b).abs() / b.abs()
    }
}

/// The largest relative difference of J_{j+1} over the cases.
fn max_rel(a: &[Criteria], b: &[Criteria], j: usize) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| rel(x[j], y[j]))
        .fold(0.0, f64::max)
}

fn max_abs(a: &[Criteria], b: &[Criteria], j: usize) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x[j] - y[j]).abs())
        .fold(0.0, f64::max)
}

/// The reference's settings at step `h`, control step `t` for the inputs `i` (default
/// layout, the inputs' Newmark scheme).
pub fn reference_settings(h: f64, t: f64, i: &Inputs) -> Settings {
    let mut s = Settings::new(h, t, Some(i.records.clone()), &i.root);
    s.newmark = i.newmark;
    s.layout = systems::DEFAULT_LAYOUT;
    s
}

fn reference(v: Variant, h: f64, t: f64, i: &Inputs) -> Result<Vec<CaseResult>, String> {
    let r = run_cases(v, &i.cases, &reference_settings(h, t, i), i.jobs)?;
    eprintln!(
        "reference {} h = {h} s, T = {t} s: {:.1} s wall over {} case(s)",
        v.name(),
        r.iter().map(|c| c.wall).sum::<f64>(),
        r.len()
    );
    Ok(r)
}

/// The benchmark system `v` of the packed FMUs of `i` at `steps` (default layout).
pub(super) fn cosim_spec(v: Variant, steps: Steps, i: &Inputs) -> Result<SystemSpec, String> {
    let dir = i
        .fmus
        .as_ref()
        .ok_or("the co-simulation runs need the packed FMUs (--fmus DIR)")?;
    Ok(systems::build_steps(
        v,
        &systems::DEFAULT_LAYOUT,
        dir,
        steps,
    ))
}

/// `spec` through the cases of `i` with `algorithm`.
pub(super) fn run_spec(
    spec: &SystemSpec,
    algorithm: Algorithm,
    i: &Inputs,
) -> Result<Vec<CaseResult>, String> {
    let o = Options {
        records: Some(i.records.clone()),
        cases: i.cases.clone(),
        jobs: i.jobs,
        normalisers: Some(i.normalisers_file.clone()),
        algorithm,
        progress: false,
    };
    bm::run_cases(spec, &o)
}

fn cosim(
    v: Variant,
    steps: Steps,
    algorithm: Algorithm,
    i: &Inputs,
) -> Result<Vec<CaseResult>, String> {
    let r = run_spec(&cosim_spec(v, steps, i)?, algorithm, i)?;
    eprintln!(
        "co-simulation {} {} h = {} s, T = {} s: {:.1} s wall",
        v.name(),
        algorithm.describe(),
        steps.coupling,
        steps.control,
        r.iter().map(|c| c.wall).sum::<f64>()
    );
    Ok(r)
}

/// A short name of an exchange scheme for the tables (no commas).
pub(super) fn scheme_label(a: Algorithm) -> String {
    match a {
        Algorithm::Jacobi => "Jacobi".to_string(),
        Algorithm::GaussSeidel => "Gauss-Seidel".to_string(),
        Algorithm::IteratedGaussSeidel(it) => format!(
            "iterated GS rtol={:e} max={}{}",
            it.rel_tol,
            it.max_iterations,
            match it.predictor {
                cosim_master::algorithm::Predictor::Linear => "",
                cosim_master::algorithm::Predictor::Hold => " hold",
            }
        ),
    }
}

pub(super) fn f4(x: f64) -> String {
    format!("{x:.4}")
}

pub(super) fn pct(x: f64) -> String {
    format!("{:.3}", 100.0 * x)
}

const J16: [&str; 6] = ["J1", "J2", "J3", "J4", "J5", "J6"];

/// The reference at every h of `steps` (T fixed): worst-case J1–J6 and the largest relative
/// change (%) of each against the finest h over the cases.
pub fn convergence(
    systems: &[Variant],
    steps: &[f64],
    t: f64,
    i: &Inputs,
) -> Result<Table, String> {
    let mut tab = Table {
        header: ["system", "h_s"]
            .iter()
            .map(|s| s.to_string())
            .chain(J16.iter().map(|j| format!("{j}_worst")))
            .chain(J16.iter().map(|j| format!("{j}_change_pct")))
            .chain(["wall_s_per_case".to_string()])
            .collect(),
        rows: Vec::new(),
    };
    for &v in systems {
        let runs = steps
            .iter()
            .map(|&h| reference(v, h, t, i))
            .collect::<Result<Vec<_>, _>>()?;
        let crit: Vec<Vec<Criteria>> = runs.iter().map(|r| criteria(r, &i.normalisers)).collect();
        let fine = crit.last().ok_or("no steps")?;
        for ((h, c), r) in steps.iter().zip(&crit).zip(&runs) {
            let mut row = vec![v.name().to_string(), h.to_string()];
            row.extend((0..6).map(|j| f4(worst(c, j))));
            row.extend((0..6).map(|j| pct(max_rel(c, fine, j))));
            row.push(format!(
                "{:.1}",
                r.iter().map(|c| c.wall).sum::<f64>() / r.len() as f64
            ));
            tab.rows.push(row);
        }
    }
    Ok(tab)
}

/// J1–J6 (worst case) of every system against the control step T: the reference at step
/// `ref_h` and the Gauss–Seidel co-simulation at the coupling step `cosim_h` (None: no
/// co-simulation). Each T must be a multiple of both steps.
pub fn rate(
    systems: &[Variant],
    control_steps: &[f64],
    ref_h: f64,
    cosim_h: Option<f64>,
    i: &Inputs,
) -> Result<Table, String> {
    let mut tab = Table {
        header: ["system", "T_s", "source"]
            .iter()
            .map(|s| s.to_string())
            .chain(J16.iter().map(|j| j.to_string()))
            .collect(),
        rows: Vec::new(),
    };
    for &v in systems {
        for &t in control_steps {
            let row = |src: String, r: Result<Vec<CaseResult>, String>| {
                let mut row = vec![v.name().to_string(), t.to_string(), src.clone()];
                match r {
                    Ok(r) => {
                        let c = criteria(&r, &i.normalisers);
                        row.extend((0..6).map(|j| f4(worst(&c, j))));
                    }
                    // a law that cannot run at T (TSKInv's lags are whole multiples of
                    // 5 ms) gets a row that says so; the other rows still come
                    Err(e) => {
                        eprintln!("{} T = {t} s, {src}: not run: {e}", v.name());
                        row.extend((0..6).map(|_| "n/a".to_string()));
                    }
                }
                row
            };
            let src = format!("reference h={ref_h}");
            tab.rows.push(row(src, reference(v, ref_h, t, i)));
            if let Some(h) = cosim_h {
                let src = format!("Gauss-Seidel h={h}");
                let r = Steps::new(h, t).and_then(|s| cosim(v, s, Algorithm::GaussSeidel, i));
                tab.rows.push(row(src, r));
            }
        }
    }
    Ok(tab)
}

/// The co-simulation error against the reference (step `ref_h`, the same T) for every
/// system, scheme and coupling step (and of the reference itself at each coupling step): largest relative error (%) over the cases of J1–J7 and
/// J10, largest absolute error of J8 and J9, wall time per case and × real time.
pub fn coupling(
    systems: &[Variant],
    coupling_steps: &[f64],
    algorithms: &[Algorithm],
    t: f64,
    ref_h: f64,
    i: &Inputs,
) -> Result<Table, String> {
    let rel_j = [0usize, 1, 2, 3, 4, 5, 6, 9];
    let mut tab = Table {
        header: ["system", "scheme", "h_s"]
            .iter()
            .map(|s| s.to_string())
            .chain(rel_j.iter().map(|j| format!("J{}_err_pct", j + 1)))
            .chain(["J8_err_abs".into(), "J9_err_abs".into()])
            .chain([
                "max_rel_err_pct".into(),
                "wall_s_per_case".into(),
                "x_real_time".into(),
                "sweeps_per_step".into(),
                "non_converged_steps".into(),
            ])
            .collect(),
        rows: Vec::new(),
    };
    for &v in systems {
        let r = reference(v, ref_h, t, i)?;
        let rc = criteria(&r, &i.normalisers);
        let simulated: f64 = r.iter().map(|c| c.responses.damage.run_time).sum();
        let mut push = |scheme: String, h: String, c: &[Criteria], wall: f64, it: &[_]| {
            let mut row = vec![v.name().to_string(), scheme, h];
            let errs: Vec<f64> = rel_j.iter().map(|&j| max_rel(c, &rc, j)).collect();
            row.extend(errs.iter().map(|&e| pct(e)));
            row.push(f4(max_abs(c, &rc, 7)));
            row.push(f4(max_abs(c, &rc, 8)));
            row.push(pct(errs.iter().copied().fold(0.0, f64::max)));
            row.push(format!("{:.2}", wall / c.len() as f64));
            row.push(format!("{:.0}", simulated / wall));
            let its: &[cosim_master::algorithm::IterationStats] = it;
            let (steps, sweeps) = its
                .iter()
                .fold((0, 0), |(a, b), s| (a + s.steps, b + s.sweeps));
            row.push(if steps > 0 {
                format!("{:.2}", sweeps as f64 / steps as f64)
            } else {
                "-".into()
            });
            row.push(its.iter().map(|s| s.non_converged).sum::<u64>().to_string());
            tab.rows.push(row);
        };
        push(
            "reference".into(),
            ref_h.to_string(),
            &rc,
            r.iter().map(|c| c.wall).sum(),
            &[],
        );
        // the monolithic solution at each coupling step: what no coupling can beat there
        for &h in coupling_steps.iter().filter(|&&h| h != ref_h) {
            let m = reference(v, h, t, i)?;
            push(
                "reference".into(),
                h.to_string(),
                &criteria(&m, &i.normalisers),
                m.iter().map(|c| c.wall).sum(),
                &[],
            );
        }
        for &a in algorithms {
            for &h in coupling_steps {
                let steps = Steps::new(h, t)?;
                let c = cosim(v, steps, a, i)?;
                let name = scheme_label(a);
                let its: Vec<_> = c.iter().map(|c| c.iteration).collect();
                push(
                    name,
                    h.to_string(),
                    &criteria(&c, &i.normalisers),
                    c.iter().map(|c| c.wall).sum(),
                    &its,
                );
            }
        }
    }
    Ok(tab)
}
