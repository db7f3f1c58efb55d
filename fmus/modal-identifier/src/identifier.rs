//! The online identifier: prefilter + decimation ([`crate::filter`]), recursive ARX
//! ([`crate::rls`]) and the modal map ([`crate::modes`]) chained per simulation sample.

use crate::filter::Decimator;
use crate::modes::{companion, physical, poles_to_modes, track, Mode, ModeFilter};
use crate::rls::{History, Rls};

/// Settings of the identifier.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Config {
    /// Number of measured floors m.
    pub outputs: usize,
    /// Step of the incoming samples \[s\] (the simulation's 5 ms).
    pub dt_in: f64,
    /// Decimation ratio r: the identifier's step is Δt = r · dt_in.
    pub ratio: usize,
    /// Anti-alias low-pass cutoff \[Hz\].
    pub cutoff: f64,
    /// AR order p.
    pub order: usize,
    /// Forgetting factor λ per identifier step.
    pub lambda: f64,
    /// Initial covariance δ (P₀ = δ I, also the trace bound δ n).
    pub delta: f64,
    /// The physical-mode filter.
    pub filter: ModeFilter,
    /// Compute the modes every this many identifier steps.
    pub modes_every: usize,
    /// Baseline frequencies for mode tracking \[Hz\] (a reference identification of the
    /// intact structure; here the elastic design model's), ascending.
    pub baseline: Vec<f64>,
}

impl Config {
    /// The settings chosen by measurement (docs/monitoring.md): Δt = 100 ms (r = 20 from
    /// 5 ms), cutoff 2 Hz, order 2, λ = 0.99 (memory ≈ 10 s), modes every step.
    pub fn chosen(outputs: usize, baseline: &[f64]) -> Self {
        Self {
            outputs,
            dt_in: 0.005,
            ratio: 20,
            cutoff: 2.0,
            order: 2,
            lambda: 0.99,
            delta: 1e3,
            filter: ModeFilter {
                f_min: 0.05,
                f_max: 2.5,
                zeta_max: 0.25,
            },
            modes_every: 1,
            baseline: baseline.to_vec(),
        }
    }

    /// The identifier's step Δt \[s\].
    pub fn dt(&self) -> f64 {
        self.dt_in * self.ratio as f64
    }

    /// The memory of the exponential window, Δt / (1 − λ) \[s\].
    pub fn memory(&self) -> f64 {
        self.dt() / (1.0 - self.lambda).max(1e-12)
    }
}

/// The identifier's state.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct Identifier {
    /// Its settings.
    pub config: Config,
    dec: Decimator,
    hist: History,
    /// The recursive estimator.
    pub rls: Rls,
    /// The tracked modes of the last modal evaluation (one per baseline frequency).
    pub modes: Vec<Option<Mode>>,
}

impl Identifier {
    /// A fresh identifier.
    pub fn new(config: Config) -> Result<Self, String> {
        let m = config.outputs;
        Ok(Self {
            dec: Decimator::new(m, config.ratio, config.cutoff, config.dt_in)?,
            hist: History::new(m, config.order),
            rls: Rls::new(m, config.order, config.lambda, config.delta)?,
            modes: vec![None; config.baseline.len()],
            config,
        })
    }

    /// A fresh identifier with the same settings but `outputs` floor channels, at the same
    /// decimation phase (its first step comes when this one's next would): the restart
    /// after a sensor is excluded ([`crate::guard`]).
    pub fn restarted(&self, outputs: usize) -> Result<Self, String> {
        let mut id = Self::new(Config {
            outputs,
            ..self.config.clone()
        })?;
        id.dec.count = self.dec.count % self.config.ratio.max(1);
        Ok(id)
    }

    /// One incoming sample: measured ground acceleration `ag` and floor accelerations `y`.
    /// Returns true when an identifier step (RLS update) was made.
    pub fn push(&mut self, ag: f64, y: &[f64]) -> bool {
        let Some(u) = self.dec.push(ag, y) else {
            return false;
        };
        self.rls.update(&self.hist, u, &self.dec.y);
        self.hist.push(u, &self.dec.y);
        if self.rls.updates.is_multiple_of(self.config.modes_every) {
            self.modes = self.evaluate_modes();
        }
        true
    }

    /// The tracked physical modes of the current model.
    pub fn evaluate_modes(&self) -> Vec<Option<Mode>> {
        let ar: Vec<Vec<f64>> = (1..=self.config.order).map(|i| self.rls.ar(i)).collect();
        let all = poles_to_modes(companion(&ar, self.config.outputs), self.config.dt());
        let flt = &self.config.filter;
        track(&physical(&all, flt), &self.config.baseline, flt)
    }

    /// Frequency of the k-th physical mode (0-based) or NaN.
    pub fn frequency(&self, k: usize) -> f64 {
        self.modes
            .get(k)
            .copied()
            .flatten()
            .map_or(f64::NAN, |m| m.f)
    }

    /// Damping ratio of the k-th physical mode (0-based) or NaN.
    pub fn damping(&self, k: usize) -> f64 {
        self.modes
            .get(k)
            .copied()
            .flatten()
            .map_or(f64::NAN, |m| m.zeta)
    }
}
