//! Storeys, damage schedules and the validated configuration of a shear building.
//!
//! # Storey laws (storey i joins floor i−1 to floor i; drift d = x_i − x_{i−1})
//! - [`Law::Linear`]: storey shear `s = c ḋ + r`, `r = k d`.
//! - [`Law::BoucWen`]: `s = c ḋ + r`, `r = α k d + (1 − α) k z`,
//!   `ż = A ḋ − β |ḋ| |z|^{n−1} z − γ ḋ |z|^n` (z in metres). Thesis §5.3.2.1, eqs (5-21),
//!   (5-22) is the case α = 0, A = 1: `m ẍ + c ẋ + k r = −m ẍ_g`,
//!   `ṙ = ẋ − β|ẋ||r|^{α−1} r − γ ẋ |r|^α` (the thesis's exponent α is our n).
//! - [`Law::BoucWenForce`]: thesis §5.4.3.1, eq (5-55) after Lin et al. (2001): the storey
//!   force r is itself the state and carries the damping,
//!   `ṙ = c d̈ + k ḋ − β |ḋ| |r|^{n−1} r − γ ḋ |r|^n`, `s = r` (no separate c ḋ term).
//!   β and γ have units N^{1−n}/m (the thesis quotes them per kN: β_SI = β_kN·1000^{1−n}).
//!
//! # Damage schedule
//! A list of [`DamageEvent`]s, each changing `k` or `c` of one storey to `value`: a step at
//! `t0` when `t1 == t0`, else a linear ramp from the value the earlier events give at `t0` to
//! `value` at `t1`. Events on the same parameter are applied in order of `t0` (stable for
//! equal `t0`). A step is right-continuous: at t = t0 the new value holds. The integrator
//! splits every communication step at the event times, so a step at a time inside a
//! communication step is resolved exactly.

use std::fmt;

/// Maximum number of storeys.
pub const MAX_STOREYS: usize = 20;

/// Restoring-force law of a storey.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Law {
    Linear,
    BoucWen,
    BoucWenForce,
}

impl Law {
    /// FMU code: 0 linear, 1 Bouc–Wen (displacement form), 2 Bouc–Wen force form.
    pub fn from_code(c: i32) -> Option<Self> {
        match c {
            0 => Some(Law::Linear),
            1 => Some(Law::BoucWen),
            2 => Some(Law::BoucWenForce),
            _ => None,
        }
    }
    pub fn code(self) -> i32 {
        match self {
            Law::Linear => 0,
            Law::BoucWen => 1,
            Law::BoucWenForce => 2,
        }
    }
}

/// One storey: the mass of the floor above it and the storey's properties (SI).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Storey {
    /// Mass of floor i \[kg\].
    pub m: f64,
    /// Stiffness [N/m].
    pub k: f64,
    /// Damping [N·s/m].
    pub c: f64,
    pub law: Law,
    /// Post-yield (linear) stiffness ratio α of [`Law::BoucWen`].
    pub alpha: f64,
    /// Bouc–Wen A.
    pub a: f64,
    pub beta: f64,
    pub gamma: f64,
    /// Bouc–Wen exponent n ≥ 1.
    pub n: f64,
}

impl Storey {
    pub fn linear(m: f64, k: f64, c: f64) -> Self {
        Self {
            m,
            k,
            c,
            law: Law::Linear,
            alpha: 0.0,
            a: 1.0,
            beta: 0.0,
            gamma: 0.0,
            n: 1.0,
        }
    }
}

/// Which storey parameter a damage event changes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Target {
    Stiffness,
    Damping,
}

/// A step (`t1 == t0`) or a linear ramp (`t1 > t0`) of `k` or `c` of storey `storey`
/// (1-based, as the floors) to `value`.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct DamageEvent {
    pub storey: usize,
    pub target: Target,
    pub t0: f64,
    pub t1: f64,
    pub value: f64,
}

/// A harmonic load `amp · sin(ω t)` \[N\] on one floor, evaluated at the integrator's stage
/// times (not held), added to the input `p`.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Harmonic {
    pub floor: usize,
    pub amp: f64,
    pub omega: f64,
}

/// A complete, validated configuration.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Config {
    pub storeys: Vec<Storey>,
    pub damage: Vec<DamageEvent>,
    pub harmonic: Option<Harmonic>,
    /// Relative tolerance of the internal DP5(4) integrator.
    pub rtol: f64,
}

#[derive(Debug, Clone, PartialEq)]
pub struct ConfigError(pub String);

impl fmt::Display for ConfigError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for ConfigError {}

/// Default relative tolerance of the integrator.
pub const DEFAULT_RTOL: f64 = 1e-9;

impl Config {
    pub fn new(storeys: Vec<Storey>) -> Self {
        Self {
            storeys,
            damage: Vec::new(),
            harmonic: None,
            rtol: DEFAULT_RTOL,
        }
    }

    pub fn with_damage(mut self, e: DamageEvent) -> Self {
        self.damage.push(e);
        self
    }

    pub fn n(&self) -> usize {
        self.storeys.len()
    }

    /// Check every value; the message names the offending parameter.
    pub fn validate(&self) -> Result<(), ConfigError> {
        let err = |s: String| Err(ConfigError(s));
        let n = self.storeys.len();
        if n == 0 || n > MAX_STOREYS {
            return err(format!("n_storeys = {n} must be in 1..={MAX_STOREYS}"));
        }
        for (i, s) in self.storeys.iter().enumerate() {
            let i = i + 1;
            let fin = [s.m, s.k, s.c, s.alpha, s.a, s.beta, s.gamma, s.n];
            if fin.iter().any(|v| !v.is_finite()) {
                return err(format!("storey {i}: a parameter is not finite"));
            }
            if s.m <= 0.0 {
                return err(format!("m[{i}] = {} must be > 0", s.m));
            }
            if s.k < 0.0 || s.c < 0.0 {
                return err(format!("k[{i}] and c[{i}] must be >= 0"));
            }
            if s.law != Law::Linear {
                if s.n < 1.0 {
                    return err(format!("bw_n[{i}] = {} must be >= 1", s.n));
                }
                if !(0.0..=1.0).contains(&s.alpha) {
                    return err(format!("alpha[{i}] = {} must be in [0, 1]", s.alpha));
                }
            }
        }
        for (j, e) in self.damage.iter().enumerate() {
            let j = j + 1;
            if e.storey == 0 || e.storey > n {
                return err(format!("damage {j}: storey {} not in 1..={n}", e.storey));
            }
            if !(e.t0.is_finite() && e.t1.is_finite() && e.value.is_finite()) {
                return err(format!("damage {j}: times and value must be finite"));
            }
            if e.t1 < e.t0 {
                return err(format!("damage {j}: t1 = {} < t0 = {}", e.t1, e.t0));
            }
            if e.value < 0.0 {
                return err(format!("damage {j}: value {} must be >= 0", e.value));
            }
        }
        if let Some(h) = self.harmonic {
            if h.floor == 0 || h.floor > n || !h.amp.is_finite() || !h.omega.is_finite() {
                return err(format!("harmonic load on floor {} is invalid", h.floor));
            }
        }
        if !(self.rtol > 0.0 && self.rtol < 1.0) {
            return err(format!("tolerance = {} must be in (0, 1)", self.rtol));
        }
        Ok(())
    }

    /// Events sorted by start time (stable), as the schedule applies them.
    pub(crate) fn sorted_damage(&self) -> Vec<DamageEvent> {
        let mut d = self.damage.clone();
        d.sort_by(|a, b| a.t0.total_cmp(&b.t0));
        d
    }
}

/// Which side of a breakpoint a schedule is evaluated on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Side {
    /// The limit from the left (just before a step).
    Left,
    /// The limit from the right (the value that holds from a step onward).
    Right,
}

/// Value of one parameter at time `t` after the sorted `events` for it, from `base`.
pub fn scheduled(base: f64, events: &[DamageEvent], t: f64, side: Side) -> f64 {
    let mut v = base;
    for e in events {
        let started = match side {
            Side::Right => t >= e.t0,
            Side::Left => t > e.t0,
        };
        if !started {
            break;
        }
        if t >= e.t1 {
            v = e.value;
        } else {
            v += (e.value - v) * (t - e.t0) / (e.t1 - e.t0);
        }
    }
    v
}
