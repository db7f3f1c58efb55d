//! `cosim monitor`: one earthquake case through a monitored benchmark system
//! ([`crate::benchmark::monitored`]: ground motion, frame, MR dampers, controller and the
//! `modal_identifier` FMU listening) and through the same system without the identifier.
//!
//! Recorded from the monitored run:
//! - the identifier's estimates `f_est[k]`, `zeta_est[k]`, `identified[k]`, `updates`,
//!   `rms_a` and, when its FMU has them, `alarm`, `alarm_time`, `alarm_size`,
//!   `alarm_confidence`, `alarm_mode`;
//! - the frame's tangent truth `f_tangent[k]` and hinge counts `active_hinges_total`,
//!   `plastic_connections`, read from the frame *only at the identifier's rate* (every
//!   `decimation` base steps, [`cosim_master::algorithm::Execution::record_sparsely`]): one
//!   truth evaluation costs about 17 frame steps, and the building computes it only when
//!   read;
//! - the control response of both runs: drifts `d[i]`, absolute accelerations `a[i]`, the
//!   device forces and the controller's voltages, compared sample by sample (the identifier
//!   only listens, so they must be equal bit for bit).

use crate::benchmark::monitored::{Builtin, IDENTIFIER};
use crate::benchmark::{self, systems, Case};
use cosim_master::algorithm::{Execution, RunConfig};
use cosim_master::observer::{Observer, TimeSeries};
use cosim_master::system::{SystemSpec, Value};
use std::path::{Path, PathBuf};
use std::time::Instant;

/// Modes compared with the truth.
pub const K: usize = 3;

/// The identifier's alarm outputs (read when its FMU declares them).
pub const ALARM_OUTPUTS: [&str; 8] = [
    "alarm",
    "alarm_time",
    "alarm_size",
    "alarm_confidence",
    "alarm_mode",
    "alarm_ready",
    "alarm_excited",
    "alarm_current_size",
];

/// The alarm's baseline outputs (each read when its FMU declares it): the baseline f_ref,
/// the scatter of the last baseline window tested, the time it armed.
pub const BASELINE_OUTPUTS: [&str; 3] = ["alarm_baseline", "alarm_baseline_sd", "alarm_ready_time"];

/// The identifier's bad-sensor outputs (each read when its FMU declares it): channels
/// excluded so far, the ground channel's status.
pub const SENSOR_OUTPUTS: [&str; 2] = ["sensors_excluded", "ag_status"];

/// What to run.
#[derive(Debug, Clone)]
pub struct MonitorCase {
    /// The monitored system.
    pub system: Builtin,
    /// The case.
    pub case: Case,
    /// Records folder (None: the synthetic motion).
    pub records: Option<PathBuf>,
    /// Stop earlier than the record's end \[s\] (time of the record, after the prelude).
    pub stop_time: Option<f64>,
    /// Seconds of ambient ground noise before the record (the ground motion's `prelude`;
    /// 0: none), so that the identifier has settled when the record starts.
    pub prelude: f64,
    /// Seed of the ambient prelude (the ground motion's `prelude_seed`), of the controller's
    /// accelerometer noise and of the identifier's internal sensor noise (their `seed`);
    /// None: the FMUs' defaults.
    pub seed: Option<u32>,
    /// Progress lines on stderr.
    pub progress: bool,
}

/// One run's recording and cost.
#[derive(Debug, Clone)]
pub struct RunResult {
    /// Every recorded column at every base step.
    pub series: TimeSeries,
    /// Simulated seconds.
    pub simulated: f64,
    /// Wall seconds.
    pub wall: f64,
    /// CPU seconds of the thread that ran it.
    pub cpu: f64,
    /// Base steps.
    pub steps: u64,
}

impl RunResult {
    /// Simulated over CPU seconds.
    pub fn real_time_factor(&self) -> f64 {
        self.simulated / self.cpu.max(1e-9)
    }
}

/// The names of a system's control response: d\[i\], a\[i\], device forces, voltages.
pub fn response_names(s: &SystemSpec) -> Vec<String> {
    let mut names: Vec<String> = Vec::new();
    for q in ["d", "a"] {
        names.extend((1..=20).map(|i| format!("bldg.{q}[{i}]")));
    }
    let devices = systems::device_forces(s);
    names.extend(devices.iter().map(|(_, f, _)| f.clone()));
    if s.find(systems::CONTROLLER).is_some() && !systems::dampers(s).is_empty() {
        names.extend(
            devices
                .iter()
                .map(|(i, _, _)| format!("{}.voltage[{i}]", systems::CONTROLLER)),
        );
    }
    names
}

/// The identifier's outputs the run records (alarm and bad-sensor outputs only if its FMU
/// has them).
pub fn identifier_names(s: &SystemSpec) -> Result<(Vec<String>, bool), String> {
    let c = s
        .find(IDENTIFIER)
        .ok_or(format!("the system has no instance {IDENTIFIER}"))?;
    let md = cosim_master::ssp::fmu_model_description(&c.source)?;
    let mut names: Vec<String> = Vec::new();
    for k in 1..=K {
        for v in ["f_est", "zeta_est", "identified"] {
            names.push(format!("{v}[{k}]"));
        }
    }
    names.extend(["updates".into(), "rms_a".into()]);
    let alarms = ALARM_OUTPUTS.iter().all(|a| md.variable(a).is_some());
    if alarms {
        names.extend(ALARM_OUTPUTS.iter().map(|a| a.to_string()));
    }
    names.extend(
        SENSOR_OUTPUTS
            .iter()
            .chain(BASELINE_OUTPUTS.iter().filter(|_| alarms))
            .filter(|n| md.variable(n).is_some())
            .map(|n| n.to_string()),
    );
    for n in &names {
        if md.variable(n).is_none() {
            return Err(format!(
                "{}: no output {n} (the modal identifier's interface)",
                c.source.display()
            ));
        }
    }
    Ok((
        names
            .into_iter()
            .map(|n| format!("{IDENTIFIER}.{n}"))
            .collect(),
        alarms,
    ))
}

/// The frame's monitoring truth read at the identifier's rate.
pub fn truth_names() -> Vec<String> {
    let mut v: Vec<String> = (1..=K).map(|k| format!("bldg.f_tangent[{k}]")).collect();
    v.extend([
        "bldg.active_hinges_total".into(),
        "bldg.plastic_connections".into(),
    ]);
    v
}

/// The identifier's rate in base steps: its `decimation` (the system's start value, else its
/// FMU's default).
pub fn identifier_every(s: &SystemSpec) -> Result<u64, String> {
    let c = s
        .find(IDENTIFIER)
        .ok_or(format!("the system has no instance {IDENTIFIER}"))?;
    let own = c
        .params
        .iter()
        .find(|(p, _)| p == "decimation")
        .and_then(|(_, v)| match v {
            Value::Integer(n) => Some(*n as i64),
            Value::Text(t) | Value::String(t) => t.trim().parse().ok(),
            _ => None,
        });
    let n = match own {
        Some(n) => n,
        None => cosim_master::ssp::fmu_model_description(&c.source)?
            .variable("decimation")
            .and_then(|v| v.start.as_deref())
            .and_then(|t| t.trim().parse().ok())
            .ok_or("modal identifier: no start value of decimation")?,
    };
    u64::try_from(n)
        .ok()
        .filter(|&n| n >= 1)
        .ok_or(format!("decimation {n} must be ≥ 1"))
}

/// The case's record, scale, prelude and stop time set on `s`; returns the stop time
/// (prelude + the record's end, or + `stop_time`).
pub fn set_case(s: &mut SystemSpec, mc: &MonitorCase) -> Result<f64, String> {
    let end = match &mc.records {
        Some(dir) => {
            let p = std::path::absolute(dir.join(&mc.case.file)).map_err(|e| e.to_string())?;
            let end = benchmark::record_end(&p)?;
            s.param("gm", "record", Value::String(p.display().to_string()));
            end
        }
        None => {
            let gm = s.find("gm").ok_or("the system has no instance \"gm\"")?;
            cosim_master::ssp::fmu_model_description(&gm.source)?
                .variable("duration")
                .and_then(|v| v.start.as_deref())
                .and_then(|t| t.trim().parse().ok())
                .ok_or("gm: no start value of duration")?
        }
    };
    s.param("gm", "scale", Value::Real(mc.case.scale));
    if !(mc.prelude.is_finite() && mc.prelude >= 0.0) {
        return Err(format!("the prelude {} s must be ≥ 0", mc.prelude));
    }
    // always set: a monitored system may carry its own prelude
    s.param("gm", "prelude", Value::Real(mc.prelude));
    if let Some(seed) = mc.seed {
        let seed = i32::try_from(seed).map_err(|_| format!("seed {seed} must be < 2^31"))?;
        s.param("gm", "prelude_seed", Value::Integer(seed));
        // the controller's accelerometer noise is what the identifier reads by default
        for c in [IDENTIFIER, systems::CONTROLLER] {
            if s.find(c).is_some() {
                s.param(c, "seed", Value::Integer(seed));
            }
        }
    }
    let stop = mc.prelude + mc.stop_time.map_or(end, |t| t.min(end));
    s.experiment.start = 0.0;
    s.experiment.stop = Some(stop);
    Ok(stop)
}

/// CPU time of the calling thread \[s\] (Linux `schedstat`; 0 where it cannot be read).
pub fn thread_cpu() -> f64 {
    std::fs::read_to_string("/proc/thread-self/schedstat")
        .ok()
        .and_then(|s| s.split_whitespace().next()?.parse::<f64>().ok())
        .map_or(0.0, |ns| ns * 1e-9)
}

/// A line on stderr at every tenth of the run.
struct Progress {
    label: String,
    total: u64,
    next: u64,
    h: f64,
    start: Instant,
}

impl Observer for Progress {
    fn sample(&mut self, step: u64, _row: &[f64], last: bool) -> cosim_master::Result<()> {
        if step >= self.next || last {
            let pct = 100 * step / self.total.max(1);
            eprintln!(
                "[{}] {pct:3} %: {:.1} s simulated, {:.1} s wall",
                self.label,
                step as f64 * self.h,
                self.start.elapsed().as_secs_f64()
            );
            self.next = step + self.total.div_ceil(10).max(1);
        }
        Ok(())
    }
}

/// Run `s` (experiment set) recording `names`, `sparse` among them read every `every` steps.
pub fn run_system(
    s: &SystemSpec,
    names: &[String],
    sparse: &[String],
    every: u64,
    label: Option<String>,
) -> Result<RunResult, String> {
    let cfg = RunConfig::from_spec(s)?;
    let (h, stop) = (cfg.step, cfg.stop);
    let (t, c) = (Instant::now(), thread_cpu());
    let mut ex = Execution::new(s, cfg)?;
    ex.record_sparsely(sparse, every);
    let mut ts = TimeSeries::default();
    let total = cosim_master::run::Grid::new(0.0, stop, h).steps();
    let stats = match label {
        Some(label) => {
            let mut p = Progress {
                label,
                total,
                next: 0,
                h,
                start: t,
            };
            ex.run(names, &mut [&mut ts, &mut p])?
        }
        None => ex.run(names, &mut [&mut ts])?,
    };
    if stats.iteration.non_converged > 0 {
        eprintln!("[{}] {}", s.name, stats.iteration.summary());
    }
    Ok(RunResult {
        simulated: stop,
        wall: t.elapsed().as_secs_f64(),
        cpu: thread_cpu() - c,
        steps: stats.steps,
        series: ts,
    })
}

/// The two runs of a case.
pub struct Pair {
    /// The monitored system's run.
    pub monitored: RunResult,
    /// The same system without the identifier (None: not run).
    pub plain: Option<RunResult>,
    /// The control response's names.
    pub response: Vec<String>,
    /// Identifier outputs recorded (with the instance prefix).
    pub identifier: Vec<String>,
    /// Whether the alarm outputs exist.
    pub alarms: bool,
    /// Truth names (read every `every` steps).
    pub truth: Vec<String>,
    /// The identifier's rate in base steps.
    pub every: u64,
}

/// Run the case through the monitored system and (`baseline`) without the identifier, on
/// one thread each when `parallel`.
pub fn run_pair(
    mc: &MonitorCase,
    fmu_dir: &Path,
    baseline: bool,
    parallel: bool,
) -> Result<Pair, String> {
    let steps = systems::Steps::default();
    let mut mon = mc.system.build(&systems::DEFAULT_LAYOUT, fmu_dir, steps);
    mon.experiment.algorithm = Some(systems::DEFAULT_EXCHANGE);
    set_case(&mut mon, mc)?;
    let mut plain = mc
        .system
        .unmonitored()
        .build(&systems::DEFAULT_LAYOUT, fmu_dir, steps);
    plain.experiment.algorithm = Some(systems::DEFAULT_EXCHANGE);
    set_case(&mut plain, mc)?;
    let response = response_names(&mon);
    let (identifier, alarms) = identifier_names(&mon)?;
    let truth = truth_names();
    let every = identifier_every(&mon)?;
    let mut names = response.clone();
    names.extend(identifier.iter().cloned());
    names.extend(truth.iter().cloned());
    let label = |n: &str| mc.progress.then(|| format!("{n} {}", mc.case.id));
    let run_mon = || run_system(&mon, &names, &truth, every, label(&mon.name));
    let run_plain = || run_system(&plain, &response, &[], 1, label(&plain.name));
    let (m, p) = if baseline && parallel {
        std::thread::scope(|sc| {
            let a = sc.spawn(run_mon);
            let b = run_plain();
            (a.join().expect("no panic"), Some(b))
        })
    } else {
        (run_mon(), baseline.then(run_plain))
    };
    Ok(Pair {
        monitored: m?,
        plain: p.transpose()?,
        response,
        identifier,
        alarms,
        truth,
        every,
    })
}

/// Per response column of two runs: samples that differ and the largest |difference|.
pub fn differences(a: &TimeSeries, b: &TimeSeries, names: &[String]) -> Vec<(String, usize, f64)> {
    names
        .iter()
        .map(|n| {
            let (x, y) = (a.get(n).unwrap_or(&[]), b.get(n).unwrap_or(&[]));
            let mut count = x.len().abs_diff(y.len());
            let mut worst: f64 = 0.0;
            for (p, q) in x.iter().zip(y) {
                if p.to_bits() != q.to_bits() {
                    count += 1;
                    worst = worst.max((p - q).abs());
                }
            }
            (n.clone(), count, worst)
        })
        .collect()
}
