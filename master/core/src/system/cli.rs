//! `cosim run SYSTEM`: run an SSP (a `.ssp`, a folder with `SystemStructure.ssd`, or an
//! `.ssd`) and write fmpy-style CSV of the recorded variables.
//!
//! Defaults come from the SSD: start/stop from `DefaultExperiment`, the step from the OSP
//! `FixedStepAlgorithm baseStepSize`; the command line overrides them. Recorded by default:
//! every output of every instance, named `instance.variable`.
//!
//! The exchange ([`exchange`]): `--algorithm` if given, else the one the SSD names in its
//! annotation `<cosim:Exchange algorithm="…"/>`, else Jacobi (what fmpy and libcosim do);
//! [`run`] prints which one and why on stderr, and after an iterated run its sweeps per step
//! (a warning when steps did not converge).

use crate::algorithm::{
    Algorithm, Execution, InitialExchange, IterationOptions, RunConfig, RunStats,
};
use crate::error::{Error, Result};
use crate::observer::CsvObserver;
use crate::system::{Value, VarRef};
use std::path::{Path, PathBuf};

/// The options of `cosim run SYSTEM`.
#[derive(Debug, Clone, Default)]
pub struct RunArgs {
    /// The system.
    pub system: PathBuf,
    /// Overrides of the default experiment.
    pub start_time: Option<f64>,
    /// Stop time \[s\].
    pub stop_time: Option<f64>,
    /// Base step \[s\].
    pub step: Option<f64>,
    /// Exchange algorithm (`None`: the SSD's annotation, else Jacobi).
    pub algorithm: Option<Algorithm>,
    /// Settings of the iterated exchange.
    pub iteration: IterationOptions,
    /// First-step exchange.
    pub initial: InitialExchange,
    /// CSV file (default stdout).
    pub output: Option<PathBuf>,
    /// `instance.variable` to record (default every output).
    pub record: Option<Vec<String>>,
    /// Keep every N-th row.
    pub decimate: u64,
    /// Variables recorded too, but read from their instance only every `sparse_every`
    /// base steps and at the last row ([`Execution::record_sparsely`]).
    pub sparse: Vec<String>,
    /// The read interval of `sparse` in base steps.
    pub sparse_every: u64,
    /// `instance.variable=value` overrides.
    pub params: Vec<String>,
    /// Print every FMU log line.
    pub verbose: bool,
    /// Show a progress bar on stderr.
    pub progress: bool,
}

/// Whether `path` names a system rather than a single FMU.
pub fn is_system(path: &Path) -> bool {
    path.is_dir() || path.extension().is_some_and(|e| e == "ssp" || e == "ssd")
}

/// Read, load and run; returns the timing.
pub fn run(a: &RunArgs) -> Result<RunStats> {
    let ssp = crate::ssp::read(&a.system)?;
    let mut spec = ssp.spec.clone();
    if let Some(t) = a.start_time {
        spec.experiment.start = t;
    }
    if let Some(t) = a.stop_time {
        spec.experiment.stop = Some(t);
    }
    if let Some(h) = a.step {
        spec.experiment.step = Some(h);
    }
    let (algorithm, why) = exchange(a.algorithm, &spec);
    let algorithm = algorithm.with_options(&a.iteration)?;
    eprintln!(
        "{}: {} exchange ({why})",
        a.system.display(),
        algorithm.describe()
    );
    let mut cfg = RunConfig::from_spec(&spec)?.algorithm(algorithm);
    cfg.initial = a.initial;
    cfg.verbose = a.verbose;
    cfg.progress = a.progress;
    for p in &a.params {
        let (k, v) = p
            .split_once('=')
            .ok_or_else(|| Error::config(format!("--param {p}: expected INSTANCE.NAME=VALUE")))?;
        let r = VarRef::parse(k.trim()).map_err(|e| e.context(format!("--param {p}: ")))?;
        cfg.params.push((r, Value::Text(v.to_string())));
    }
    let mut record: Vec<String> = match &a.record {
        Some(r) => r.clone(),
        None => default_record(&spec)?,
    };
    for v in &a.sparse {
        if !record.contains(v) {
            record.push(v.clone());
        }
    }
    let mut ex = Execution::new(&spec, cfg)?;
    ex.record_sparsely(&a.sparse, a.sparse_every);
    let sink: Box<dyn std::io::Write + Send> = match &a.output {
        Some(p) => Box::new(std::io::BufWriter::new(
            std::fs::File::create(p).map_err(|e| Error::io("", p, e))?,
        )),
        None => Box::new(std::io::BufWriter::new(crate::io::StdoutSink::new())),
    };
    let mut csv = CsvObserver::new(sink, a.decimate);
    let st = ex.run(&record, &mut [&mut csv])?;
    if algorithm.iteration().is_some() {
        eprintln!("{}: {}", a.system.display(), st.iteration.summary());
    }
    Ok(st)
}

/// The exchange of a run and why: `flag` (`--algorithm`) wins, then the SSD's annotation,
/// then Jacobi.
pub fn exchange(
    flag: Option<Algorithm>,
    spec: &crate::system::SystemSpec,
) -> (Algorithm, &'static str) {
    match (flag, spec.experiment.algorithm) {
        (Some(a), _) => (a, "--algorithm"),
        (None, Some(a)) => (a, "named by the SSD's annotation"),
        (None, None) => (
            Algorithm::Jacobi,
            "default: the SSD names none; --algorithm gauss-seidel to change",
        ),
    }
}

fn default_record(spec: &crate::system::SystemSpec) -> Result<Vec<String>> {
    let mut out = Vec::new();
    for c in &spec.components {
        let md = crate::ssp::fmu_model_description(&c.source)?;
        for v in &md.model_variables {
            if v.causality == crate::model_description::Causality::Output
                && v.var_type != crate::model_description::VarType::String
            {
                out.push(format!("{}.{}", c.name, v.name));
            }
        }
    }
    Ok(out)
}
