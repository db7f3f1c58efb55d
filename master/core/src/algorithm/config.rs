//! How a system is run ([`RunConfig`]: times, step, [`Algorithm`], [`InitialExchange`],
//! start values) and what a run measured ([`RunStats`]).

use crate::error::{Error, Result};
use crate::system::{SystemSpec, Value, VarRef};
use std::time::Duration;

/// The exchange algorithm.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Algorithm {
    /// Parallel (Jacobi) exchange: inputs of step k are outputs after step k−1.
    #[default]
    Jacobi,
    /// Sequential (Gauss–Seidel) exchange in the order derived from output dependencies.
    GaussSeidel,
    /// Gauss–Seidel sweeps repeated with rollback until the coupling variables agree
    /// (implicit coupling, [`super::iterate`]), with its settings.
    IteratedGaussSeidel(Iteration),
}

impl Algorithm {
    /// The name `--algorithm` and the SSD annotation use: `jacobi`, `gauss-seidel` or
    /// `iterated-gauss-seidel`.
    pub fn name(self) -> &'static str {
        match self {
            Algorithm::Jacobi => "jacobi",
            Algorithm::GaussSeidel => "gauss-seidel",
            Algorithm::IteratedGaussSeidel(_) => "iterated-gauss-seidel",
        }
    }

    /// The name and, for the iterated scheme, its settings (`iterated-gauss-seidel
    /// (rtol 1e-3, atol 1e-9, ≤ 8 sweeps, Aitken, linear predictor)`).
    pub fn describe(self) -> String {
        match self {
            Algorithm::IteratedGaussSeidel(it) => format!("{} ({})", self.name(), it.describe()),
            _ => self.name().to_string(),
        }
    }

    /// Whether the instances step in the Gauss–Seidel order (plain or iterated).
    pub fn sequential(self) -> bool {
        !matches!(self, Algorithm::Jacobi)
    }

    /// The iteration settings of the iterated scheme.
    pub fn iteration(self) -> Option<Iteration> {
        match self {
            Algorithm::IteratedGaussSeidel(it) => Some(it),
            _ => None,
        }
    }
}

impl std::str::FromStr for Algorithm {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self> {
        match s {
            "jacobi" => Ok(Algorithm::Jacobi),
            "gauss-seidel" | "gauss_seidel" | "gs" => Ok(Algorithm::GaussSeidel),
            "iterated-gauss-seidel" | "gauss-seidel-iterated" | "igs" => {
                Ok(Algorithm::IteratedGaussSeidel(Iteration::default()))
            }
            _ => Err(Error::config(format!(
                "unknown algorithm {s} (jacobi, gauss-seidel or iterated-gauss-seidel)"
            ))),
        }
    }
}

/// Settings of the iterated exchange given on a command line (`--coupling-tolerance`,
/// `--coupling-abs-tolerance`, `--max-iterations`); `None` keeps the scheme's own.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct IterationOptions {
    /// Relative tolerance.
    pub rel_tol: Option<f64>,
    /// Absolute tolerance.
    pub abs_tol: Option<f64>,
    /// The most sweeps per step.
    pub max_iterations: Option<u32>,
}

impl IterationOptions {
    /// Whether any setting is given.
    pub fn any(&self) -> bool {
        self.rel_tol.is_some() || self.abs_tol.is_some() || self.max_iterations.is_some()
    }
}

impl Algorithm {
    /// `self` with the settings of `o`; an error when `o` gives one and `self` is not the
    /// iterated scheme (the settings would be ignored), or when they are invalid.
    pub fn with_options(self, o: &IterationOptions) -> Result<Algorithm> {
        match self {
            Algorithm::IteratedGaussSeidel(mut it) => {
                it.rel_tol = o.rel_tol.unwrap_or(it.rel_tol);
                it.abs_tol = o.abs_tol.unwrap_or(it.abs_tol);
                it.max_iterations = o.max_iterations.unwrap_or(it.max_iterations);
                it.check()?;
                Ok(Algorithm::IteratedGaussSeidel(it))
            }
            a if o.any() => Err(Error::config(format!(
                "--coupling-tolerance, --coupling-abs-tolerance and --max-iterations apply to \
                 the iterated-gauss-seidel exchange, not to {}",
                a.name()
            ))),
            a => Ok(a),
        }
    }
}

/// How the coupling variables of the next sweep are formed from the last two.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Relaxation {
    /// u ← G(u): the outputs of the last sweep as they are.
    None,
    /// Aitken's Δ² on the vector of coupling variables (Irons–Tuck), ω clamped to
    /// [0.01, 2].
    #[default]
    Aitken,
}

/// The first iterate of the coupling variables of a step.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Predictor {
    /// Their values at the start of the step (what plain Gauss–Seidel uses).
    Hold,
    /// Linear extrapolation of the last two communication points, u_k + (u_k − u_{k−1}).
    #[default]
    Linear,
}

/// The settings of [`Algorithm::IteratedGaussSeidel`] (see [`super::iterate`]): a step has
/// converged when every coupling variable u_i changed in the last sweep by at most
/// `abs_tol + rel_tol · s_i`, s_i the largest |u_i| of the run so far.
#[derive(Debug, Clone, Copy)]
pub struct Iteration {
    /// Relative tolerance (of the run's largest magnitude of each variable).
    pub rel_tol: f64,
    /// Absolute tolerance (in each variable's own unit).
    pub abs_tol: f64,
    /// The most sweeps per step (≥ 1); a step not converged then keeps its last sweep and
    /// is counted ([`IterationStats::non_converged`]).
    pub max_iterations: u32,
    /// Relaxation of the coupling variables between sweeps.
    pub relaxation: Relaxation,
    /// First iterate.
    pub predictor: Predictor,
}

impl Default for Iteration {
    fn default() -> Self {
        Iteration::DEFAULT
    }
}

impl Iteration {
    /// The defaults (chosen by measurement on the benchmark systems,
    /// docs/benchmark-accuracy.md).
    pub const DEFAULT: Iteration = Iteration {
        rel_tol: 1e-3,
        abs_tol: 1e-9,
        max_iterations: 8,
        relaxation: Relaxation::Aitken,
        predictor: Predictor::Linear,
    };

    /// The settings in words.
    pub fn describe(&self) -> String {
        format!(
            "rtol {:e}, atol {:e}, ≤ {} sweeps, {}, {} predictor",
            self.rel_tol,
            self.abs_tol,
            self.max_iterations,
            match self.relaxation {
                Relaxation::None => "no relaxation",
                Relaxation::Aitken => "Aitken",
            },
            match self.predictor {
                Predictor::Hold => "hold",
                Predictor::Linear => "linear",
            }
        )
    }

    /// Checked settings: tolerances finite and ≥ 0, not both 0, at least one sweep.
    pub fn check(&self) -> Result<()> {
        let ok = |x: f64| x.is_finite() && x >= 0.0;
        if !ok(self.rel_tol) || !ok(self.abs_tol) {
            return Err(Error::config(format!(
                "the coupling tolerances must be finite and ≥ 0 (relative {}, absolute {})",
                self.rel_tol, self.abs_tol
            )));
        }
        if self.rel_tol == 0.0 && self.abs_tol == 0.0 {
            return Err(Error::config(
                "the relative and the absolute coupling tolerance are both 0",
            ));
        }
        if self.max_iterations == 0 {
            return Err(Error::config("the most iterations per step must be ≥ 1"));
        }
        Ok(())
    }
}

impl Iteration {
    /// The settings from the attributes of the SSD annotation `<cosim:Exchange
    /// algorithm="iterated-gauss-seidel" …>` (`get(name)`): `relativeTolerance`,
    /// `absoluteTolerance`, `maxIterations`, `relaxation` (`aitken` or `none`), `predictor`
    /// (`linear` or `hold`); a missing one keeps its default.
    pub fn from_attributes<'a>(
        get: impl Fn(&str) -> Option<&'a str>,
    ) -> std::result::Result<Iteration, String> {
        let mut it = Iteration::default();
        let num = |a: &str| -> std::result::Result<Option<f64>, String> {
            get(a)
                .map(|s| {
                    s.trim()
                        .parse::<f64>()
                        .map_err(|_| format!("{a}=\"{s}\" is not a number"))
                })
                .transpose()
        };
        if let Some(x) = num("relativeTolerance")? {
            it.rel_tol = x;
        }
        if let Some(x) = num("absoluteTolerance")? {
            it.abs_tol = x;
        }
        if let Some(s) = get("maxIterations") {
            it.max_iterations = s
                .trim()
                .parse()
                .map_err(|_| format!("maxIterations=\"{s}\" is not a whole number"))?;
        }
        if let Some(s) = get("relaxation") {
            it.relaxation = match s.trim() {
                "aitken" => Relaxation::Aitken,
                "none" => Relaxation::None,
                _ => return Err(format!("relaxation=\"{s}\" is not aitken or none")),
            };
        }
        if let Some(s) = get("predictor") {
            it.predictor = match s.trim() {
                "linear" => Predictor::Linear,
                "hold" => Predictor::Hold,
                _ => return Err(format!("predictor=\"{s}\" is not linear or hold")),
            };
        }
        it.check().map_err(|e| e.to_string())?;
        Ok(it)
    }

    /// The attributes [`Iteration::from_attributes`] reads back, every one written.
    pub fn attributes(&self) -> [(&'static str, String); 5] {
        [
            ("relativeTolerance", format!("{:e}", self.rel_tol)),
            ("absoluteTolerance", format!("{:e}", self.abs_tol)),
            ("maxIterations", self.max_iterations.to_string()),
            (
                "relaxation",
                match self.relaxation {
                    Relaxation::Aitken => "aitken",
                    Relaxation::None => "none",
                }
                .into(),
            ),
            (
                "predictor",
                match self.predictor {
                    Predictor::Linear => "linear",
                    Predictor::Hold => "hold",
                }
                .into(),
            ),
        ]
    }
}

// Compared by bits: settings are equal when they were given the same.
impl PartialEq for Iteration {
    fn eq(&self, o: &Self) -> bool {
        self.rel_tol.to_bits() == o.rel_tol.to_bits()
            && self.abs_tol.to_bits() == o.abs_tol.to_bits()
            && self.max_iterations == o.max_iterations
            && self.relaxation == o.relaxation
            && self.predictor == o.predictor
    }
}
impl Eq for Iteration {}

/// What connected inputs see in the first step.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum InitialExchange {
    /// libcosim / OMSimulator: initial outputs propagated in initialisation mode.
    #[default]
    Propagate,
    /// fmpy `simulate_ssp`: connected inputs are 0 in the first step.
    Zero,
}

/// How to run a system.
#[derive(Debug, Clone)]
pub struct RunConfig {
    /// t0 \[s\].
    pub start: f64,
    /// Stop time \[s\].
    pub stop: f64,
    /// Base step h \[s\].
    pub step: f64,
    /// Exchange algorithm.
    pub algorithm: Algorithm,
    /// First-step exchange.
    pub initial: InitialExchange,
    /// Start-value overrides (after the system's own bindings).
    pub params: Vec<(VarRef, Value)>,
    /// Print every FMU log line (otherwise Warning and worse), prefixed `[instance]`.
    pub verbose: bool,
    /// Progress bar on stderr (when it is a terminal and the run has ≥ 1000 steps).
    pub progress: bool,
}

impl RunConfig {
    /// Start, stop and step from the system's default experiment (errors if missing); the
    /// exchange it names (SSD annotation), else Jacobi.
    pub fn from_spec(spec: &SystemSpec) -> Result<RunConfig> {
        let e = &spec.experiment;
        Ok(RunConfig {
            start: e.start,
            stop: e.stop.ok_or_else(|| {
                Error::config("no stop time (DefaultExperiment stopTime or --stop-time)")
            })?,
            step: e
                .step
                .ok_or_else(|| Error::config("no step (OSP baseStepSize or --step)"))?,
            algorithm: e.algorithm.unwrap_or_default(),
            initial: InitialExchange::Propagate,
            params: Vec::new(),
            verbose: false,
            progress: false,
        })
    }

    /// With `algorithm`.
    pub fn algorithm(mut self, a: Algorithm) -> Self {
        self.algorithm = a;
        self
    }
}

/// What the iterated exchange did over a run (all 0 for the other exchanges).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct IterationStats {
    /// Steps that were iterated (every step but a first one with zero inputs).
    pub steps: u64,
    /// Gauss–Seidel sweeps over those steps (each ≥ 1).
    pub sweeps: u64,
    /// The most sweeps one step took.
    pub max_sweeps: u32,
    /// Steps that had not converged after the most sweeps allowed.
    pub non_converged: u64,
    /// The first such step's communication point \[s\] (None: every step converged).
    pub first_non_converged: Option<f64>,
    /// The largest residual left in a non-converged step, in units of its tolerance (> 1).
    pub worst_residual: f64,
}

impl IterationStats {
    /// Mean sweeps per iterated step.
    pub fn mean_sweeps(&self) -> f64 {
        if self.steps == 0 {
            0.0
        } else {
            self.sweeps as f64 / self.steps as f64
        }
    }

    /// A one-line summary; a warning when steps did not converge.
    pub fn summary(&self) -> String {
        let mut s = format!(
            "{:.2} sweeps per step (at most {})",
            self.mean_sweeps(),
            self.max_sweeps
        );
        if self.non_converged > 0 {
            s += &format!(
                "; warning: {} of {} steps did not converge (first at t = {} s, residual up \
                 to {:.1}× the tolerance): raise --max-iterations or the tolerance",
                self.non_converged,
                self.steps,
                self.first_non_converged.unwrap_or(f64::NAN),
                self.worst_residual
            );
        }
        s
    }
}

/// Timing of a run.
#[derive(Debug, Clone, Copy, Default)]
pub struct RunStats {
    /// Steps taken: the full base steps, plus one for a final partial step.
    pub steps: u64,
    /// Wall time of initialisation + stepping + termination.
    pub wall: Duration,
    /// Time inside FMU calls (set, step, get) during stepping and initialisation.
    pub in_fmu: Duration,
    /// The iterated exchange's sweeps and convergence.
    pub iteration: IterationStats,
}

impl RunStats {
    /// The master's own share of the wall time, (wall − in_fmu) / wall.
    pub fn overhead(&self) -> f64 {
        let w = self.wall.as_secs_f64();
        if w > 0.0 {
            (w - self.in_fmu.as_secs_f64()) / w
        } else {
            0.0
        }
    }
}
