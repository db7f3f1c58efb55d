//! Fixed-step co-simulation algorithms and the execution that drives a system
//! (libcosim: "algorithm" + "execution").
//!
//! Time is an integer base-step index k, t_k = t0 + k·h; N = [`crate::run::step_count`]
//! (the largest N with t0 + N·h ≤ stop). Instance i steps at the k with k mod m_i = 0 and
//! k + m_i ≤ N, by `fmi2DoStep(t_k, m_i·h)` (its step multiple m_i; the others hold their
//! outputs).
//!
//! # Call order
//! 1. every instance: `fmi2Instantiate` (names resolved), `fmi2SetupExperiment(t0, stop)`,
//!    start values settable in *instantiated*; `fmi2EnterInitializationMode`; the remaining
//!    start values ([`crate::run`]'s two phases, the same as a single-FMU run);
//! 2. initial exchange ([`InitialExchange::Propagate`], libcosim's): n rounds (n = number of
//!    instances) of "get every connected output, set every connected input", in
//!    initialisation mode, so that initial values propagate along chains;
//! 3. `fmi2ExitInitializationMode`, outputs read into the caches, the row at t0;
//! 4. per base step k, for the due instances:
//!    - [`Algorithm::Jacobi`] (fmpy, libcosim, OMSimulator): all set their inputs from the
//!      caches (outputs after step k−1, i.e. at t_k), all step, then all outputs are read:
//!      an input sees its source one step late;
//!    - [`Algorithm::GaussSeidel`]: in the order of [`crate::system::graph`], each sets its
//!      inputs, steps and immediately refreshes its outputs, so later instances see t_{k+1}
//!      values;
//!    - [`Algorithm::IteratedGaussSeidel`]: the Gauss–Seidel sweep repeated with rollback
//!      (`fmi2GetFMUstate` / `fmi2SetFMUstate`) until the outputs read across backward edges
//!      agree with the values the sweep was given: the implicit coupling ([`iterate`] has
//!      the fixed-point equations, the tolerances and what is iterated);
//!
//!    then the row at t_{k+1};
//! 5. when h does not divide stop − t0 ([`crate::run::Grid`]): one final round in which
//!    every instance steps from its last communication point to the stop time (a shorter
//!    step, the same exchange as above), then the row at the stop time — the rule fmpy's
//!    `simulate_fmu` applies to one FMU. A slave that cannot handle a variable step size
//!    makes such a run an error before any slave is initialised (as does, for any run, a
//!    slave whose largest step is below its m_i·h);
//! 6. `fmi2Terminate` and `fmi2FreeInstance` for every instance.
//!
//! # Failures
//! A failed call ends the run with an [`Error`] that names the instance, the fmi2 function,
//! the status, the slave's last message and, for `fmi2DoStep`, the communication point
//! ([`crate::FmuError`]). Before the error is returned, every slave that has left
//! initialisation mode is terminated (`fmi2Terminate`), except one whose last call returned
//! fmi2Error or fmi2Fatal: FMI 2.0 allows only `fmi2FreeInstance` (or `fmi2Reset`) then.
//!
//! # Slaves
//! The algorithms drive the [`crate::slave::Slave`] trait, not the FMU import directly:
//! [`Execution::new`] loads the system's FMUs as [`crate::import::Instance`]s,
//! [`Execution::with_slaves`] runs any slaves (in-process models, the mock slaves of the
//! tests) under the same rules.
//!
//! With [`InitialExchange::Zero`] (fmpy's `simulate_ssp`) step 2 is skipped and the inputs of
//! the first step are 0 (times the connection factor, plus its offset).
//!
//! Nothing is looked up by name while stepping: inputs and outputs move in one
//! `fmi2SetReal` / `fmi2GetReal` batch per instance and step. The time spent inside FMU
//! calls is measured ([`RunStats::in_fmu`]) so that the master's own overhead is known.

mod build;
mod config;
pub mod iterate;
mod record;

pub use config::{
    Algorithm, InitialExchange, Iteration, IterationOptions, IterationStats, Predictor, Relaxation,
    RunConfig, RunStats,
};

use crate::error::{Error, FmuError, Result};
use crate::observer::{Observer, Progress};
use crate::run::Grid;
use crate::slave::Slave;
use crate::system::SystemSpec;
use std::time::{Duration, Instant};

/// A loaded, ready-to-run system.
pub struct Execution {
    slaves: Vec<build::Bound>,
    /// Per slave: whether it has left initialisation mode and may be terminated.
    live: Vec<bool>,
    order: Vec<usize>,
    caches: Vec<Vec<f64>>,
    cfg: RunConfig,
    in_fmu: Duration,
    coupling: iterate::Coupling,
    /// Recorded names read only every N base steps ([`Execution::record_sparsely`]).
    sparse: Vec<(String, u64)>,
}

/// A slave's failed call as an [`Error`]; a failed `fmi2DoStep` carries its time `t`.
fn step_err(e: FmuError, t: f64) -> Error {
    let mut e = e;
    e.time.get_or_insert(t);
    Error::Fmu(e)
}

impl Execution {
    /// Load every FMU, instantiate, resolve names, derive the order (see the module docs).
    pub fn new(spec: &SystemSpec, cfg: RunConfig) -> Result<Execution> {
        Self::check_config(&cfg)?;
        let slaves = build::load(spec, &cfg)?;
        Self::with_slaves(spec, slaves, cfg)
    }

    /// Run `slaves` (one per component of `spec`, in its order and named as its components;
    /// their sources are not read) as the system `spec` describes: its start values,
    /// connections and step multiples.
    pub fn with_slaves(
        spec: &SystemSpec,
        slaves: Vec<Box<dyn Slave>>,
        cfg: RunConfig,
    ) -> Result<Execution> {
        Self::check_config(&cfg)?;
        let b = build::bind(spec, &cfg, slaves)?;
        let grid = Grid::new(cfg.start, cfg.stop, cfg.step);
        for sl in &b.slaves {
            let caps = sl.inst.capabilities();
            if !caps.can_handle_variable_step_size {
                grid.refuse_partial(
                    &format!("instance {}", sl.name),
                    cfg.start,
                    cfg.stop,
                    cfg.step,
                )?;
            }
            let h = sl.multiple as f64 * cfg.step;
            if let Some(max) = caps.max_step.filter(|&m| h > m) {
                return Err(Error::config(format!(
                    "instance {}: its communication step {h} s (step multiple {} × {} s) is \
                     above the largest it accepts, {max} s",
                    sl.name, sl.multiple, cfg.step
                )));
            }
        }
        if cfg.algorithm.iteration().is_some() {
            iterate::check_state_support(&b.slaves, &b.order)?;
        }
        Ok(Execution {
            coupling: iterate::Coupling::default(),
            live: vec![false; b.slaves.len()],
            caches: Vec::new(),
            slaves: b.slaves,
            order: b.order,
            cfg,
            in_fmu: Duration::ZERO,
            sparse: Vec::new(),
        })
    }

    /// The stepping order (instance names); Jacobi: declaration order.
    pub fn order(&self) -> Vec<&str> {
        self.order
            .iter()
            .map(|&i| self.slaves[i].name.as_str())
            .collect()
    }

    fn check_config(cfg: &RunConfig) -> Result<()> {
        if !(cfg.step > 0.0 && cfg.step.is_finite()) {
            return Err(Error::config(format!(
                "the step size must be > 0, not {}",
                cfg.step
            )));
        }
        if cfg.stop < cfg.start {
            return Err(Error::config("the stop time is before the start time"));
        }
        if let Some(it) = cfg.algorithm.iteration() {
            it.check()?;
        }
        Ok(())
    }

    /// The exchanged input values of `s` into its `in_end`.
    #[inline]
    fn gather_inputs(&mut self, s: usize, zero: bool) {
        let caches = &self.caches;
        let sl = &mut self.slaves[s];
        for (x, &(src, pos, f, o)) in sl.in_end.iter_mut().zip(&sl.in_src) {
            let y = if zero { 0.0 } else { caches[src][pos] };
            *x = f * y + o;
        }
    }

    /// Set the inputs of `s` for its step: the exchanged values, or for an instance with
    /// [`crate::system::InputHold::Average`] their mean with the values at the step's start.
    #[inline]
    fn set_inputs(&mut self, s: usize, zero: bool) -> Result<()> {
        self.gather_inputs(s, zero);
        self.set_gathered(s)
    }

    /// Set the gathered inputs `in_end` of `s` (averaged where asked).
    #[inline]
    fn set_gathered(&mut self, s: usize) -> Result<()> {
        let sl = &mut self.slaves[s];
        if sl.average {
            let v = sl.in_val.iter_mut().zip(&sl.in_continuous);
            for ((x, &c), (a, b)) in v.zip(sl.in_start.iter().zip(&sl.in_end)) {
                *x = if c { 0.5 * (a + b) } else { *b };
            }
        } else {
            sl.in_val.copy_from_slice(&sl.in_end);
        }
        if !sl.in_vr.is_empty() {
            sl.inst.set_real(&sl.in_vr, &sl.in_val)?;
        }
        Ok(())
    }

    /// The step of `s` is final: its exchanged inputs are the next step's start values.
    #[inline]
    fn commit_inputs(&mut self, s: usize) {
        let sl = &mut self.slaves[s];
        if sl.average {
            sl.in_start.copy_from_slice(&sl.in_end);
        }
    }

    #[inline]
    fn get_outputs(&mut self, s: usize) -> Result<()> {
        let sl = &mut self.slaves[s];
        if !sl.out_vr.is_empty() {
            sl.inst.get_real(&sl.out_vr, &mut self.caches[s])?;
        }
        Ok(())
    }

    /// Set the inputs of `s`, step it and (`get`) read its outputs.
    #[inline]
    fn step_one(&mut self, s: usize, t: f64, h: f64, zero: bool, get: bool) -> Result<()> {
        self.gather_inputs(s, zero);
        self.step_gathered(s, t, h, get)
    }

    /// Step `s` with its gathered inputs (see [`Execution::step_one`]).
    #[inline]
    fn step_gathered(&mut self, s: usize, t: f64, h: f64, get: bool) -> Result<()> {
        self.set_gathered(s)?;
        let sl = &mut self.slaves[s];
        sl.inst.do_step(t, h).map_err(|e| step_err(e, t))?;
        if sl.average && !sl.in_vr.is_empty() {
            // the outputs at t + h see the inputs at t + h
            sl.inst.set_real(&sl.in_vr, &sl.in_end)?;
        }
        if get {
            self.get_outputs(s)?;
        }
        Ok(())
    }

    fn initialize(&mut self) -> Result<()> {
        let (t0, stop) = (self.cfg.start, self.cfg.stop);
        for sl in &mut self.slaves {
            sl.inst.setup_experiment(None, t0, Some(stop))?;
            for (v, text) in &sl.params {
                if settable_phase1(v) {
                    crate::run::set_start_value(sl.inst.as_mut(), v, text)
                        .map_err(|e| e.context(format!("start value {}.", sl.name)))?;
                }
            }
            sl.inst.enter_initialization_mode()?;
            for (v, text) in &sl.params {
                if !settable_phase1(v) {
                    crate::run::set_start_value(sl.inst.as_mut(), v, text)
                        .map_err(|e| e.context(format!("start value {}.", sl.name)))?;
                }
            }
        }
        if self.cfg.initial == InitialExchange::Propagate {
            for _ in 0..self.slaves.len() {
                for s in 0..self.slaves.len() {
                    self.get_outputs(s)?;
                }
                for s in 0..self.slaves.len() {
                    self.set_inputs(s, false)?;
                }
            }
        }
        for (sl, live) in self.slaves.iter_mut().zip(&mut self.live) {
            sl.inst.exit_initialization_mode()?;
            *live = true;
        }
        let zero = self.cfg.initial == InitialExchange::Zero;
        for s in 0..self.slaves.len() {
            self.get_outputs(s)?;
        }
        for s in 0..self.slaves.len() {
            self.gather_inputs(s, zero);
            self.commit_inputs(s);
        }
        Ok(())
    }

    /// Run from t0 to the stop time, recording `record` (`instance.variable`) into every
    /// observer after initialisation and after every base step; terminates the instances
    /// (after a failure too: see the module docs).
    pub fn run<S: AsRef<str>>(
        mut self,
        record: &[S],
        observers: &mut [&mut dyn Observer],
    ) -> Result<RunStats> {
        let wall = Instant::now();
        let steps = match self
            .step_all(record, observers)
            .and_then(|n| self.free_states().map(|()| n))
        {
            Ok(steps) => steps,
            Err(e) => {
                let _ = self.free_states();
                self.terminate_after(&e);
                return Err(e);
            }
        };
        let mut first = None;
        for (sl, live) in self.slaves.iter_mut().zip(&mut self.live) {
            if std::mem::take(live) {
                if let Err(e) = sl.inst.terminate() {
                    first.get_or_insert(e);
                }
            }
        }
        if let Some(e) = first {
            return Err(e.into());
        }
        for o in observers.iter_mut() {
            o.finish()?;
        }
        Ok(RunStats {
            steps,
            wall: wall.elapsed(),
            in_fmu: self.in_fmu,
            iteration: self.coupling.stats,
        })
    }

    /// `fmi2Terminate` for every slave out of initialisation mode, after the run failed with
    /// `e`, but not for the one whose call returned fmi2Error or fmi2Fatal (FMI 2.0 allows
    /// only `fmi2FreeInstance` or `fmi2Reset` then). Their own errors are not reported: `e`
    /// is.
    fn terminate_after(&mut self, e: &Error) {
        use fmi2_export::ffi::{fmi2Error, fmi2Fatal};
        let broken = e
            .fmu()
            .filter(|f| f.status == fmi2Error || f.status == fmi2Fatal)
            .map(|f| f.instance.as_str());
        for (sl, live) in self.slaves.iter_mut().zip(&mut self.live) {
            if std::mem::take(live) && broken != Some(sl.name.as_str()) {
                let _ = sl.inst.terminate();
            }
        }
    }

    /// Initialise and step to the stop time, feeding the observers; the number of steps.
    fn step_all<S: AsRef<str>>(
        &mut self,
        record: &[S],
        observers: &mut [&mut dyn Observer],
    ) -> Result<u64> {
        let cols = record
            .iter()
            .map(|n| self.resolve(n.as_ref()))
            .collect::<Result<Vec<_>, _>>()?;
        self.caches = self
            .slaves
            .iter()
            .map(|s| vec![0.0; s.out_vr.len()])
            .collect();
        let mut names = vec!["time".to_string()];
        names.extend(record.iter().map(|n| n.as_ref().to_string()));
        for o in observers.iter_mut() {
            o.start(&names)?;
        }
        let (t0, h, stop) = (self.cfg.start, self.cfg.step, self.cfg.stop);
        let grid = Grid::new(t0, stop, h);
        let n = grid.full;
        let mut row = vec![0.0; names.len()];
        let t = Instant::now();
        self.initialize()
            .map_err(|e| e.context("initialisation: "))?;
        self.in_fmu = t.elapsed(); // initialisation counted as FMU time
        self.row(&cols, t0, 0, grid.steps() == 0, &mut row)?;
        for o in observers.iter_mut() {
            o.sample(0, &row, grid.steps() == 0)?;
        }
        let mut zero = self.cfg.initial == InitialExchange::Zero;
        let mut bar = Progress::new(grid.steps(), self.cfg.progress);
        let order = std::mem::take(&mut self.order);
        let mut sweep: Vec<(usize, f64, f64)> = Vec::with_capacity(order.len());
        for k in 0..n {
            let tk = t0 + k as f64 * h;
            let due = |m: u64| k.is_multiple_of(m) && k + m <= n;
            // One timer per base step around the FMU calls of all instances (the input
            // gathering, a few multiply-adds per input, is inside the timed block).
            let c = Instant::now();
            match self.cfg.algorithm {
                Algorithm::Jacobi => {
                    for &s in &order {
                        let m = self.slaves[s].multiple;
                        if due(m) {
                            self.step_one(s, tk, m as f64 * h, zero, false)?;
                            self.commit_inputs(s);
                        }
                    }
                    for &s in &order {
                        if due(self.slaves[s].multiple) {
                            self.get_outputs(s)?;
                        }
                    }
                }
                Algorithm::GaussSeidel => {
                    for &s in &order {
                        let m = self.slaves[s].multiple;
                        if due(m) {
                            self.step_one(s, tk, m as f64 * h, zero, true)?;
                            self.commit_inputs(s);
                        }
                    }
                }
                Algorithm::IteratedGaussSeidel(it) => {
                    sweep.clear();
                    for &s in &order {
                        let m = self.slaves[s].multiple;
                        if due(m) {
                            sweep.push((s, tk, m as f64 * h));
                        }
                    }
                    if zero {
                        for &(s, t, hs) in &sweep {
                            self.step_one(s, t, hs, true, true)?;
                            self.commit_inputs(s);
                        }
                    } else {
                        self.iterated_step(&sweep, it, 1.0)?;
                    }
                }
            }
            self.in_fmu += c.elapsed();
            zero = false;
            let t1 = t0 + (k + 1) as f64 * h;
            self.row(&cols, t1, k + 1, k + 1 == grid.steps(), &mut row)?;
            for o in observers.iter_mut() {
                o.sample(k + 1, &row, k + 1 == grid.steps())?;
            }
            bar.update(k + 1, t1);
        }
        if grid.partial.is_some() {
            // every instance from its last communication point to the stop time
            let c = Instant::now();
            let last = |m: u64| t0 + ((n / m) * m) as f64 * h;
            match self.cfg.algorithm.iteration() {
                Some(it) if !zero => {
                    sweep.clear();
                    for &s in &order {
                        let tl = last(self.slaves[s].multiple);
                        sweep.push((s, tl, stop - tl));
                    }
                    let ratio = (stop - (t0 + n as f64 * h)) / h;
                    self.iterated_step(&sweep, it, ratio)?;
                }
                _ => {
                    for &s in &order {
                        let tl = last(self.slaves[s].multiple);
                        let gs = self.cfg.algorithm.sequential();
                        self.step_one(s, tl, stop - tl, zero, gs)?;
                        self.commit_inputs(s);
                    }
                }
            }
            if self.cfg.algorithm == Algorithm::Jacobi {
                for &s in &order {
                    self.get_outputs(s)?;
                }
            }
            self.in_fmu += c.elapsed();
            self.row(&cols, stop, n + 1, true, &mut row)?;
            for o in observers.iter_mut() {
                o.sample(n + 1, &row, true)?;
            }
            bar.update(n + 1, stop);
        }
        self.order = order;
        Ok(grid.steps())
    }
}

fn settable_phase1(v: &crate::model_description::ScalarVariable) -> bool {
    crate::run::settable_in_instantiated(v)
}
