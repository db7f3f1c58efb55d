//! Excitation-aware update for the RLS family: learn from what the data say, hold what they
//! do not.
//!
//! # Why the thesis's update drifts
//! With forgetting factors λ < 1 the information `R = P⁻¹` decays as `R_k = ΛR_{k−1}Λ + ΦᵀΦ`
//! whether or not the new sample carries information. When the shaking fades the left side
//! `y` (the inertia forces, white measurement noise on top) falls toward its noise floor, but
//! the regressors `Φ` (displacements and velocities integrated from noisy accelerations, see
//! [`crate::regress`]) keep the low-frequency power of the integrated noise. The estimator
//! keeps forgetting, the old information is replaced by samples that are mostly noise in Φ,
//! and the errors-in-variables bias of least squares pulls the stiffnesses toward zero: a
//! false stiffness loss (measured: `results/identification/robust/`).
//!
//! # The update (`update` = 1 of the FMU)
//! Per sample, with `π_j` the running power (time constant [`T_POWER`]) of the regressor
//! column φ_j (j ≤ n) and of the left side y (j = n + 1), `π̄_j` its largest value so far:
//!
//! ```text
//! g_j   = min(1, π_j / (ρ π̄_j))                      excitation of direction j   (1)
//! z_k   = ⟨‖e‖²⟩_short / ⟨‖e‖²⟩_long                   residual-power ratio        (2)
//! c_k   = clamp((z_k − 1)/(z_full − 1), c_min, 1)     evidence of a change
//! λ̃_i  = 1 − (1 − λ_i) · min(g_i, g_y) · c_k         the factor applied           (3)
//! w_k   = g_y                                         weight of the sample         (4)
//! D     = W P W,  W = diag(λ̃_i^{−1/2})               forgetting, full covariance  (5)
//! Φ̃, ỹ, ẽ = √w (Φ, y, e);  L = DΦ̃ᵀ(I + Φ̃DΦ̃ᵀ)⁻¹;  θ̂ += L ẽ
//! P     = (I − LΦ̃) D (I − LΦ̃)ᵀ + LLᵀ,  P_ii ≤ P_max (row and column i scaled)   (6)
//! ```
//!
//! λ_i itself still adapts by the thesis's rule (5-43). (1)+(3) are *directional forgetting*
//! (Kulhavý 1987, "Restricted exponential forgetting in real-time identification",
//! Automatica 23; Cao & Schwartz 2000, Automatica 36): information is discounted only in
//! directions the current data renew, measured on the left side y as well because the
//! integrated noise in Φ looks like excitation. (2) makes the forgetting rate follow the
//! evidence of a change, as the variable forgetting of Fortescue, Kershenbaum & Ydstie (1981,
//! Automatica 17) does: with no change the memory is T/c_min. (4) is information weighting:
//! a sample whose left side is at the noise floor adds (almost) no information, so it can
//! neither move θ̂ nor shrink P. (6) is the upper bound of the two-sided covariance bound of
//! Salgado, Goodwin & Middleton (1988, "EFRA", Int. J. Control 47); the lower bound is the
//! accumulated information itself, which (3) no longer erodes in quiet periods. The full
//! covariance (the thesis's MFF keeps only its diagonal) is what lets the estimates converge
//! once the memory is long: with a diagonal P and λ = 1 the gain decays before the coupled
//! parameters have converged (measured: the estimates froze 10–15 % off).
//!
//! With `update` = 0 none of this runs: the thesis's AMFF-RLS, bit for bit.

/// Power averaging time T_π \[s\].
pub const T_POWER: f64 = 1.0;
/// Fraction ρ of the peak power below which forgetting is scaled down.
pub const RHO: f64 = 0.3;
/// Short and long averaging times of the residual power \[s\].
pub const T_SHORT: f64 = 0.5;
pub const T_LONG: f64 = 5.0;
/// Residual-power ratio z at which forgetting is fully on.
pub const Z_FULL: f64 = 2.0;
/// Floor of the change evidence (memory without evidence of change: T/C_MIN).
pub const C_MIN: f64 = 0.1;
/// Exponent of the sample weight.
pub const Q: f64 = 1.0;

/// CUSUM drift κ and threshold h of the change detector ([`Cusum`]).
pub const CUSUM_K: f64 = 1.0;
pub const CUSUM_H: f64 = 50.0;
/// On a detected change every parameter's sd is raised to at least this fraction of |θ̂|.
pub const RESET_SD: f64 = 0.1;

/// One-sided CUSUM (Page 1954) on the ratio `r_k = ‖e_k‖²/⟨‖e‖²⟩_long,k−1` of a residual's
/// power to its long (debiased) mean before the sample: `S_k = max(0, S_{k−1} + r_k − 1 − κ)`;
/// `S_k > h` reports a change and restarts `S = 0`. With white residuals `E r = 1` and the
/// statistic stays near 0; a sudden change of the system raises `r` well above `1 + κ`
/// (the innovation-based jump detection of Willsky & Jones 1976). Used by the Kalman filters
/// ([`crate::excite_kf`]).
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct Cusum {
    pub drift: f64,
    pub threshold: f64,
    /// Weight of a sample's increment (1: per sample).
    #[serde(default = "one")]
    pub weight: f64,
    s: f64,
    detections: usize,
}

fn one() -> f64 {
    1.0
}

impl Default for Cusum {
    fn default() -> Self {
        Self {
            drift: CUSUM_K,
            threshold: CUSUM_H,
            weight: 1.0,
            s: 0.0,
            detections: 0,
        }
    }
}

impl Cusum {
    /// One sample: residual power `e2` against the long mean `reference` before it (no
    /// update when `reference ≤ 0`); `true` on a detected change.
    pub fn step(&mut self, e2: f64, reference: f64) -> bool {
        if reference <= 0.0 {
            return false;
        }
        self.s = if self.weight == 1.0 {
            (self.s + e2 / reference - 1.0 - self.drift).max(0.0)
        } else {
            (self.s + self.weight * (e2 / reference - 1.0 - self.drift)).max(0.0)
        };
        if self.s > self.threshold {
            self.s = 0.0;
            self.detections += 1;
            true
        } else {
            false
        }
    }

    /// The statistic `S_k`.
    pub fn statistic(&self) -> f64 {
        self.s
    }

    /// Changes reported so far.
    pub fn detections(&self) -> usize {
        self.detections
    }
}

/// Per-direction excitation gate `g_i` (module docs).
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct Excitation {
    w: f64,
    w_short: f64,
    w_long: f64,
    e_short: f64,
    e_long: f64,
    /// Residual-power ratio at which forgetting is fully on.
    pub z_full: f64,
    /// Floor of the change evidence: without evidence, forgetting at this fraction.
    pub c_min: f64,
    /// Exponent q of the sample weight `w = g_y^q`.
    pub q: f64,
    rho: f64,
    bar: Vec<f64>,
    peak: Vec<f64>,
    /// Debias the residual means (divide by `1 − (1 − w)ⁿ` after n samples): no start-up
    /// window ([`crate::excite_kf`]); `false`: both means start at 0.
    #[serde(default)]
    pub debias: bool,
    #[serde(default)]
    n: f64,
}

impl Excitation {
    /// `n` directions, sample period `dt`, defaults [`T_POWER`], [`RHO`].
    pub fn new(n: usize, dt: f64) -> Self {
        Self::with(n, dt, T_POWER, RHO)
    }

    pub fn with(n: usize, dt: f64, t_power: f64, rho: f64) -> Self {
        Self {
            w: (dt / t_power).min(1.0),
            w_short: (dt / T_SHORT).min(1.0),
            w_long: (dt / T_LONG).min(1.0),
            e_short: 0.0,
            e_long: 0.0,
            z_full: Z_FULL,
            c_min: C_MIN,
            q: Q,
            rho,
            bar: vec![0.0; n],
            peak: vec![0.0; n],
            debias: false,
            n: 0.0,
        }
    }

    /// Change evidence `c_k ∈ [0, 1]` from the prior residual power `‖e_k‖²` (module docs).
    pub fn change(&mut self, e2: f64) -> f64 {
        self.n += 1.0;
        self.e_short += self.w_short * (e2 - self.e_short);
        self.e_long += self.w_long * (e2 - self.e_long);
        if self.e_long <= 0.0 {
            return 1.0;
        }
        let z = self.ratio();
        ((z - 1.0) / (self.z_full - 1.0)).clamp(self.c_min, 1.0)
    }

    /// Short over long residual power (debiased if [`Excitation::debias`]).
    pub fn ratio(&self) -> f64 {
        if !self.debias {
            return self.e_short / self.e_long;
        }
        let b = |w: f64| 1.0 - (1.0 - w).powf(self.n);
        (self.e_short / b(self.w_short)) / (self.e_long / b(self.w_long))
    }

    /// Long residual power (debiased if [`Excitation::debias`]).
    pub fn long(&self) -> f64 {
        if self.debias && self.n > 0.0 {
            self.e_long / (1.0 - (1.0 - self.w_long).powf(self.n))
        } else {
            self.e_long
        }
    }

    /// A sample without data: the short residual power relaxes to the long one (ratio → 1).
    pub fn idle(&mut self) {
        self.e_short += self.w_short * (self.e_long - self.e_short);
    }

    /// Number of directions.
    pub fn len(&self) -> usize {
        self.bar.len()
    }

    pub fn is_empty(&self) -> bool {
        self.bar.is_empty()
    }

    /// Update with the powers `‖φ_i‖²` of this sample; returns the gates `g_i`.
    pub fn gates(&mut self, power: &[f64]) -> Vec<f64> {
        power
            .iter()
            .enumerate()
            .map(|(i, &p)| {
                self.bar[i] += self.w * (p - self.bar[i]);
                self.peak[i] = self.peak[i].max(self.bar[i]);
                let r = self.rho * self.peak[i];
                if r > 0.0 {
                    (self.bar[i] / r).min(1.0)
                } else {
                    0.0
                }
            })
            .collect()
    }
}
