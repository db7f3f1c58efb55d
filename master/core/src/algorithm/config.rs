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
}

impl Algorithm {
    /// The name `--algorithm` and the SSD annotation use: `jacobi` or `gauss-seidel`.
    pub fn name(self) -> &'static str {
        match self {
            Algorithm::Jacobi => "jacobi",
            Algorithm::GaussSeidel => "gauss-seidel",
        }
    }
}

impl std::str::FromStr for Algorithm {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self> {
        match s {
            "jacobi" => Ok(Algorithm::Jacobi),
            "gauss-seidel" | "gauss_seidel" | "gs" => Ok(Algorithm::GaussSeidel),
            _ => Err(Error::config(format!(
                "unknown algorithm {s} (jacobi or gauss-seidel)"
            ))),
        }
    }
}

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

/// Timing of a run.
#[derive(Debug, Clone, Copy, Default)]
pub struct RunStats {
    /// Steps taken: the full base steps, plus one for a final partial step.
    pub steps: u64,
    /// Wall time of initialisation + stepping + termination.
    pub wall: Duration,
    /// Time inside FMU calls (set, step, get) during stepping and initialisation.
    pub in_fmu: Duration,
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
