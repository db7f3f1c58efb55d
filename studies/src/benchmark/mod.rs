//! `cosim benchmark SYSTEM…`: the ten earthquake cases of the 20-storey benchmark through one
//! or more systems, the criteria J1–J17 of [`crate::evaluation`] per case and their maximum,
//! written as `table.csv` / `table.md` (layout of thesis Table 4-1) and a per-case summary
//! `cases.csv`.
//!
//! A SYSTEM is a built-in name (`uncontrolled`, `passive-off`, `passive-on`: [`systems`]) or
//! a system file/folder that [`load_system`] reads; its ground-motion instance is `gm` and its
//! frame `bldg`, dampers `damper_<storey>` (the names of [`systems::build`]).
//!
//! Per case the driver sets `gm.record` (absolute path) and `gm.scale`, runs from 0 to the
//! record's end with Gauss–Seidel exchange (order gm → bldg → dampers: the frame's step
//! k → k+1 sees a_g(t_{k+1}) and the damper forces computed from the state at t_k, the same
//! loads as `cargo run -p building --example uncontrolled`), and records d\[i\], a\[i\],
//! base_shear and the dampers' forces in memory ([`cosim_master::observer::TimeSeries`]); the end
//! values of the frame's damage outputs give J7–J10. Cases run on `jobs` threads.
//!
//! Normalisers: with records, the file `--normalisers` or the one [`cosim_master::io::locate`] finds
//! (`results/uncontrolled/normalisers.csv`); with the synthetic motion, or when no file is
//! found, the uncontrolled system co-simulated on the same cases.

mod cli;
pub mod export;
pub mod monitored;
mod plots;
mod report;
pub mod seeds;
pub mod sources;
pub mod systems;
pub mod with_design;

pub use cli::{benchmark, repo_root, semi_active_demo, BenchmarkArgs, DemoSystem, STUDY};
pub use report::{columns, write_outputs, CaseResult, Envelopes, Trace};

use crate::evaluation::{self as ev, CaseSignals, Damage, DeviceGroup};
use cosim_master::algorithm::{Algorithm, Execution, RunConfig};
use cosim_master::observer::TimeSeries;
use cosim_master::system::{SystemSpec, Value};
use std::path::{Path, PathBuf};
use std::time::Instant;

/// One earthquake case.
#[derive(Debug, Clone, PartialEq)]
pub struct Case {
    /// `elcentro-1.0`.
    pub id: String,
    /// `El Centro`.
    pub earthquake: String,
    /// Record file name in the records folder (empty: synthetic).
    pub file: String,
    /// Intensity.
    pub scale: f64,
}

/// The ten cases of the benchmark, in the column order of Table 4-1.
pub fn ten_cases() -> Vec<Case> {
    building::cases::BENCHMARK_RECORDS
        .iter()
        .flat_map(|r| {
            r.scales.iter().map(move |&s| Case {
                id: format!("{}-{s:.1}", r.id),
                earthquake: r.name.to_string(),
                file: r.file.to_string(),
                scale: s,
            })
        })
        .collect()
}

/// The synthetic stand-ins (no records folder): the ground_motion FMU's seeded default at
/// intensities 0.5, 1.0, 1.5.
pub fn synthetic_cases() -> Vec<Case> {
    [0.5, 1.0, 1.5]
        .iter()
        .map(|&s| Case {
            id: format!("synthetic-{s:.1}"),
            earthquake: "Synthetic".into(),
            file: String::new(),
            scale: s,
        })
        .collect()
}

/// Select `all` or a comma-separated list of ids from `cases`.
pub fn select(cases: Vec<Case>, which: &str) -> Result<Vec<Case>, String> {
    if which == "all" {
        return Ok(cases);
    }
    let ids: Vec<&str> = which.split(',').map(str::trim).collect();
    for id in &ids {
        if !cases.iter().any(|c| c.id == *id) {
            let known: Vec<&str> = cases.iter().map(|c| c.id.as_str()).collect();
            let synthetic_only = cases.iter().all(|c| c.id.starts_with("synthetic-"));
            let hint = if synthetic_only && !id.starts_with("synthetic-") {
                " (the record cases need a records folder: --records DIR or COSIM_RECORDS=DIR)"
            } else {
                ""
            };
            return Err(format!(
                "--cases: unknown case {id}{hint}; known: {}",
                known.join(",")
            ));
        }
    }
    Ok(cases
        .into_iter()
        .filter(|c| ids.contains(&c.id.as_str()))
        .collect())
}

/// [`select`], where an id `RECORD-SCALE` that is not one of `cases` but names the record of
/// one of them at another intensity (a finite SCALE > 0, e.g. `northridge-1.5`) is that
/// record at that intensity: for the commands that need no normalisers of the case (the
/// benchmark's J1–J17 are normalised by the uncontrolled responses of the ten cases).
pub fn select_scaled(cases: Vec<Case>, which: &str) -> Result<Vec<Case>, String> {
    if which == "all" {
        return Ok(cases);
    }
    let mut out = Vec::new();
    for id in which.split(',').map(str::trim) {
        if let Some(c) = cases.iter().find(|c| c.id == id) {
            out.push(c.clone());
            continue;
        }
        let scaled = id.rsplit_once('-').and_then(|(rec, sc)| {
            let scale: f64 = sc
                .parse()
                .ok()
                .filter(|s: &f64| s.is_finite() && *s > 0.0)?;
            let base = cases
                .iter()
                .find(|c| c.id.rsplit_once('-').map(|p| p.0) == Some(rec))?;
            Some(Case {
                id: id.to_string(),
                scale,
                ..base.clone()
            })
        });
        match scaled {
            Some(c) => out.push(c),
            // the error of the plain selection (unknown record, hint on the records folder)
            None => {
                return Err(select(cases, id)
                    .err()
                    .unwrap_or_else(|| format!("--cases: unknown case {id}")))
            }
        }
    }
    Ok(out)
}

/// What to run.
#[derive(Debug, Clone)]
pub struct Options {
    /// Records folder (None: synthetic).
    pub records: Option<PathBuf>,
    /// The cases.
    pub cases: Vec<Case>,
    /// Threads.
    pub jobs: usize,
    /// Uncontrolled normalisers file (records only; None: the normalisers come from
    /// co-simulated uncontrolled runs).
    pub normalisers: Option<PathBuf>,
    /// Exchange algorithm (default Gauss–Seidel).
    pub algorithm: Algorithm,
    /// Print a line per finished case.
    pub progress: bool,
}

/// The system of a SYSTEM argument: a built-in name (with the coupling and control steps
/// `steps`) or an SSP file/folder (its own steps; kept alive with the system: a `.ssp`
/// archive is unpacked into a temporary folder).
pub fn load_system(
    arg: &str,
    fmu_dir: &Path,
    layout: &systems::Layout,
    steps: systems::Steps,
) -> Result<(SystemSpec, Option<cosim_master::ssp::Ssp>), String> {
    match monitored::Builtin::parse(arg) {
        Some(b) => Ok((b.build(layout, fmu_dir, steps), None)),
        None => {
            let ssp = cosim_master::ssp::read(Path::new(arg)).map_err(|e| e.to_string())?;
            Ok((ssp.spec.clone(), Some(ssp)))
        }
    }
}

/// The end time of a two-column `time accel` record (its last sample).
pub fn record_end(path: &Path) -> Result<f64, String> {
    ground_motion::Record::read(path, ground_motion::Units::Auto)
        .map(|r| r.end_time())
        .map_err(|e| e.to_string())
}

fn synthetic_duration(spec: &SystemSpec) -> Result<f64, String> {
    let gm = spec.find("gm").ok_or("the system has no instance \"gm\"")?;
    let fmu = cosim_master::import::Fmu::load(&gm.source)?;
    let v = fmu
        .model_description
        .variable("duration")
        .ok_or("gm: no parameter duration")?;
    v.start
        .as_deref()
        .and_then(|s| s.parse().ok())
        .ok_or("gm: duration has no start value".into())
}

/// `spec` set up for `case`: the record (absolute path) and intensity of `gm`, from 0 to the
/// record's end (or the synthetic motion's duration) at the spec's step (default 5 ms).
/// Returns the system, the step and the stop time.
fn case_system(
    spec: &SystemSpec,
    case: &Case,
    opts: &Options,
) -> Result<(SystemSpec, f64, f64), String> {
    let mut s = spec.clone();
    let h = s.experiment.step.unwrap_or(0.005);
    let stop = match &opts.records {
        Some(dir) => {
            let p = std::path::absolute(dir.join(&case.file)).map_err(|e| e.to_string())?;
            let end = record_end(&p)?;
            s.find("gm").ok_or("the system has no instance \"gm\"")?;
            s.param("gm", "record", Value::String(p.display().to_string()));
            end
        }
        None => synthetic_duration(&s)?,
    };
    s.param("gm", "scale", Value::Real(case.scale));
    s.experiment.start = 0.0;
    s.experiment.stop = Some(stop);
    s.experiment.step = Some(h);
    Ok((s, h, stop))
}

/// The three peak responses of one case that J1–J3 normalise ([`run_case_peaks`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Peaks {
    /// max over storeys and time of |dᵢ(t)|/hᵢ (= [`ev::Responses::peak_drift_ratio`]).
    pub drift_ratio: f64,
    /// max over floors and time of |ẍ_ai(t)| (= [`ev::Responses::peak_accel`]).
    pub accel: f64,
    /// max over time of |F_b(t)| (= [`ev::Responses::peak_base_shear`]).
    pub base_shear: f64,
}

impl Peaks {
    /// J1, J2, J3 with the uncontrolled normalisers `n` (the first three of
    /// [`ev::criteria`]).
    pub fn objectives(&self, n: &ev::Normalisers) -> [f64; 3] {
        [
            ev::ratio(self.drift_ratio, n.peak_drift_ratio),
            ev::ratio(self.accel, n.peak_accel),
            ev::ratio(self.base_shear, n.peak_base_shear),
        ]
    }
}

/// The running max |x| of every recorded column (from 0, over every row including the one
/// at t0): the fold of [`ev::peak`] over the column, one row at a time, in the same order.
#[derive(Debug, Default)]
struct PeakObserver {
    peak: Vec<f64>,
}

impl cosim_master::observer::Observer for PeakObserver {
    fn start(&mut self, columns: &[String]) -> cosim_master::Result<()> {
        self.peak = vec![0.0; columns.len() - 1];
        Ok(())
    }
    fn sample(&mut self, _step: u64, row: &[f64], _last: bool) -> cosim_master::Result<()> {
        for (m, x) in self.peak.iter_mut().zip(&row[1..]) {
            *m = m.max(x.abs());
        }
        Ok(())
    }
}

/// Run one case through `spec` for J1–J3 only: the same co-simulation as [`run_case`], but
/// only the 41 signals the three peaks need are recorded (the master reads nothing else but
/// the exchanged variables) and, instead of being kept, folded into running maxima as they
/// come. The peaks are those of [`CaseResult::responses`] to the last
/// bit (a maximum is exact, and the fold runs over the same values in the same order).
pub fn run_case_peaks(spec: &SystemSpec, case: &Case, opts: &Options) -> Result<Peaks, String> {
    let (s, _, _) = case_system(spec, case, opts)?;
    let mut names: Vec<String> = Vec::with_capacity(41);
    for q in ["d", "a"] {
        names.extend((1..=20).map(|i| format!("bldg.{q}[{i}]")));
    }
    names.push("bldg.base_shear".into());
    names.extend(RUNNING_PEAKS.iter().map(|n| format!("bldg.{n}")));
    let cfg = RunConfig::from_spec(&s)?.algorithm(opts.algorithm);
    let ex = Execution::new(&s, cfg)?;
    let mut obs = PeakObserver::default();
    let stats = ex.run(&names, &mut [&mut obs])?;
    if stats.iteration.non_converged > 0 {
        eprintln!("[{}] {}: {}", spec.name, case.id, stats.iteration.summary());
    }
    let p = &obs.peak;
    let fold = |it: &mut dyn Iterator<Item = f64>| it.fold(0.0, f64::max);
    Ok(Peaks {
        drift_ratio: fold(
            &mut p[..20]
                .iter()
                .zip(&ev::STOREY_HEIGHTS)
                .map(|(d, hi)| d / hi),
        ),
        accel: fold(&mut p[20..40].iter().copied()).max(p[41]),
        base_shear: p[40].max(p[42]),
    })
}

/// The building's running peaks of the floor accelerations and the base shear: read at the
/// end and folded into J2 and J3, as they also hold the values between communication points
/// (the sub-steps, and the right limits after a jump of the device forces with
/// `force_jumps`); a building stepping once per communication step without jumps has the
/// sampled peaks there, to the bit.
const RUNNING_PEAKS: [&str; 2] = ["peak_accel", "peak_base_shear"];

/// The building's running RMS floor acceleration and base shear: J5 and J6 of a system
/// whose building applies the device forces as jumps (`force_jumps`), where the sampled
/// series hold only the left limits at the jumps.
const JUMP_RMS: [&str; 2] = ["rms_accel", "rms_base_shear"];

/// Run one case through `spec` and compute its responses.
pub fn run_case(spec: &SystemSpec, case: &Case, opts: &Options) -> Result<CaseResult, String> {
    let (s, h, stop) = case_system(spec, case, opts)?;
    let dampers = systems::device_forces(&s);
    let trace_vars = trace_variables(&s);
    let mut names: Vec<String> = Vec::new();
    for q in ["d", "dv", "a"] {
        names.extend((1..=20).map(|i| format!("bldg.{q}[{i}]")));
    }
    names.push("bldg.base_shear".into());
    let end_names = [
        "peak_ductility",
        "rms_ductility",
        "energy_norm",
        "plastic_connections",
        "peak_disp",
        "peak_vel",
        RUNNING_PEAKS[0],
        RUNNING_PEAKS[1],
        JUMP_RMS[0],
        JUMP_RMS[1],
    ];
    names.extend(end_names.iter().map(|n| format!("bldg.{n}")));
    names.extend(dampers.iter().map(|(_, f, _)| f.clone()));
    names.extend(trace_vars.iter().flatten().cloned());
    let desired: Vec<String> = match s.find(systems::CONTROLLER) {
        Some(_) => dampers
            .iter()
            .map(|(i, _, _)| format!("ctrl.f_des[{i}]"))
            .collect(),
        None => Vec::new(),
    };
    names.extend(desired.iter().cloned());
    let cfg = RunConfig::from_spec(&s)?.algorithm(opts.algorithm);
    let t = Instant::now();
    let mut ex = Execution::new(&s, cfg)?;
    // Only their end values are used: read at t0 and at the last row, not after every step
    // (the frame evaluates energy_norm, the ductilities and the plastic connections when
    // asked); the last row reads the same state, so the same values.
    let end_columns: Vec<String> = end_names.iter().map(|n| format!("bldg.{n}")).collect();
    ex.record_sparsely(&end_columns, u64::MAX);
    let mut ts = TimeSeries::default();
    let stats = ex.run(&names, &mut [&mut ts])?;
    let wall = t.elapsed().as_secs_f64();
    if stats.iteration.non_converged > 0 {
        eprintln!("[{}] {}: {}", spec.name, case.id, stats.iteration.summary());
    }
    let col = |n: &str| {
        ts.get(n)
            .map(<[f64]>::to_vec)
            .ok_or(format!("not recorded: {n}"))
    };
    let last = |n: &str| col(&format!("bldg.{n}")).map(|c| c.last().copied().unwrap_or(0.0));
    let series = |q: &str| {
        (1..=20)
            .map(|i| col(&format!("bldg.{q}[{i}]")))
            .collect::<Result<Vec<_>, _>>()
    };
    let duration = match cosim_master::run::Grid::new(0.0, stop, h).partial {
        None => stats.steps as f64 * h,
        Some(_) => stop, // the run ends with a shorter step at the record's end
    };
    let drift = series("d")?;
    let dv = series("dv")?;
    let signals = CaseSignals {
        h,
        duration,
        accel: series("a")?,
        base_shear: col("bldg.base_shear")?,
        damage: Damage {
            peak_ductility: last("peak_ductility")?,
            rms_ductility: last("rms_ductility")?,
            energy_norm: last("energy_norm")?,
            plastic_connections: last("plastic_connections")?,
            run_time: duration,
        },
        peak_disp: last("peak_disp")?,
        peak_vel: last("peak_vel")?,
        devices: dampers
            .iter()
            .map(|(i, d, n)| {
                Ok(DeviceGroup {
                    storey: *i,
                    n_devices: *n,
                    force: col(d)?,
                    stroke: drift[i - 1].clone(),
                    velocity: dv[i - 1].clone(),
                })
            })
            .collect::<Result<_, String>>()?,
        control: systems::control_counts(&s, &dampers),
        drift,
    };
    let envelopes = Envelopes {
        drift_ratio: (0..20)
            .map(|i| peak(&signals.drift[i]) / ev::STOREY_HEIGHTS[i])
            .collect(),
        accel: signals.accel.iter().map(|a| peak(a)).collect(),
    };
    let tracking = if desired.is_empty() {
        None
    } else {
        let (mut e2, mut d2) = (0.0, 0.0);
        for ((_, f, _), fd) in dampers.iter().zip(&desired) {
            for (a, b) in col(f)?.iter().zip(col(fd)?) {
                e2 += (a - b) * (a - b);
                d2 += b * b;
            }
        }
        Some(if d2 > 0.0 { (e2 / d2).sqrt() } else { 0.0 })
    };
    let trace = match &trace_vars {
        Some([fd, f, v]) => Some(Trace {
            storey: TRACE_STOREY,
            h,
            f_des: col(fd)?,
            force: col(f)?,
            voltage: col(v)?,
        }),
        None => None,
    };
    let mut responses = signals.responses(&ev::STOREY_HEIGHTS)?;
    responses.peak_accel = responses.peak_accel.max(last(RUNNING_PEAKS[0])?);
    responses.peak_base_shear = responses.peak_base_shear.max(last(RUNNING_PEAKS[1])?);
    if systems::building_force_jumps(&s) {
        // the samples are left limits of jumping signals: the building's own sums weigh
        // the right limits too (`building::Tracker::jump`)
        responses.rms_accel = last(JUMP_RMS[0])?;
        responses.rms_base_shear = last(JUMP_RMS[1])?;
    }
    Ok(CaseResult {
        case: case.clone(),
        responses,
        control: signals.control,
        steps: stats.steps,
        wall,
        overhead: stats.overhead(),
        envelopes,
        trace,
        tracking,
        iteration: stats.iteration,
    })
}

/// The storey whose desired / produced force and voltage are kept (Figs. 4.13–4.16).
pub const TRACE_STOREY: usize = 20;

fn peak(x: &[f64]) -> f64 {
    x.iter().fold(0.0_f64, |m, v| m.max(v.abs()))
}

/// `ctrl.f_des[20]`, the storey-20 force and `ctrl.voltage[20]` of a controlled system.
fn trace_variables(s: &SystemSpec) -> Option<[String; 3]> {
    s.find(systems::CONTROLLER)?;
    let i = TRACE_STOREY;
    let force = systems::device_forces(s).into_iter().find(|d| d.0 == i)?.1;
    Some([
        format!("ctrl.f_des[{i}]"),
        force,
        format!("ctrl.voltage[{i}]"),
    ])
}

/// Run every case of `opts` through `spec` on `opts.jobs` threads; results in case order.
/// The first failing case stops the run: no further case starts, and its error (prefixed
/// `[system] case:`) is returned once — never one copy per case.
pub fn run_cases(spec: &SystemSpec, opts: &Options) -> Result<Vec<CaseResult>, String> {
    use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
    let next = AtomicUsize::new(0);
    let done = AtomicUsize::new(0);
    let failed = AtomicBool::new(false);
    let n = opts.cases.len();
    let mut out: Vec<Option<Result<CaseResult, String>>> = (0..n).map(|_| None).collect();
    let slots = std::sync::Mutex::new(&mut out);
    std::thread::scope(|sc| {
        for _ in 0..opts.jobs.clamp(1, n.max(1)) {
            sc.spawn(|| loop {
                if failed.load(Ordering::SeqCst) {
                    break;
                }
                let k = next.fetch_add(1, Ordering::SeqCst);
                if k >= n {
                    break;
                }
                let r = run_case(spec, &opts.cases[k], opts)
                    .map_err(|e| format!("[{}] {}: {e}", spec.name, opts.cases[k].id));
                let m = done.fetch_add(1, Ordering::SeqCst) + 1;
                match &r {
                    Ok(c) if opts.progress => eprintln!(
                        "[{}] [{m}/{n}] {}: {} steps in {:.2} s; peak drift {:.3} %, accel {:.2} m/s2, base shear {:.0} kN",
                        spec.name, c.case.id, c.steps, c.wall, 100.0 * c.responses.peak_drift_ratio,
                        c.responses.peak_accel, c.responses.peak_base_shear / 1e3
                    ),
                    Ok(_) => {}
                    Err(_) => failed.store(true, Ordering::SeqCst),
                }
                slots.lock().expect("no panics while holding")[k] = Some(r);
            });
        }
    });
    if let Some(e) = out.iter().flatten().find_map(|r| r.as_ref().err()) {
        return Err(e.clone());
    }
    out.into_iter()
        .map(|r| r.expect("every case ran"))
        .collect()
}

/// The normalisers of each case: from the file (records) or from `uncontrolled` runs.
pub fn normalisers(
    opts: &Options,
    uncontrolled: Option<&[CaseResult]>,
) -> Result<Vec<ev::Normalisers>, String> {
    match (&opts.normalisers, uncontrolled) {
        (_, Some(u)) => Ok(u
            .iter()
            .map(|r| ev::normalisers_from(&r.responses))
            .collect()),
        (Some(file), None) if opts.records.is_some() => {
            let t = ev::NormaliserTable::read(file)?;
            opts.cases
                .iter()
                .map(|c| {
                    t.get(&c.file, c.scale).copied().ok_or_else(|| {
                        format!("{}: no row for {} x{}", file.display(), c.file, c.scale)
                    })
                })
                .collect()
        }
        _ => Err(
            "synthetic cases, or records without a normalisers file, need the uncontrolled \
             runs as normalisers"
                .into(),
        ),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_record_at_another_intensity_is_a_case_where_scaled_cases_are_allowed() {
        let c = select_scaled(ten_cases(), "northridge-1.5,elcentro-0.5").unwrap();
        assert_eq!(c.len(), 2);
        assert_eq!(c[0].id, "northridge-1.5");
        assert_eq!(c[0].scale, 1.5);
        assert_eq!(c[0].file, "northridge_1994_sylmar_360.txt");
        assert_eq!(c[1], ten_cases()[0]);
        assert_eq!(select_scaled(ten_cases(), "all").unwrap(), ten_cases());
        for bad in [
            "northridge-0",
            "northridge--1",
            "northridge-nan",
            "mars-1.0",
            "kobe",
        ] {
            let e = select_scaled(ten_cases(), bad).unwrap_err();
            assert!(e.contains("unknown case"), "{bad}: {e}");
        }
        // the plain selection keeps to the ten
        assert!(select(ten_cases(), "northridge-1.5").is_err());
        let s = select_scaled(synthetic_cases(), "synthetic-2.0").unwrap();
        assert_eq!((s[0].scale, s[0].file.as_str()), (2.0, ""));
    }
}
