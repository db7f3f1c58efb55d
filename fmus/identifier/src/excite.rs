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
//! # Change detection, covariance reset, fading memory (AMFF-RLS, [`crate::mff`])
//! ```text
//! z_k  as (2) with debiased means (÷ 1 − (1 − w)ⁿ after n samples): no start-up window
//! S_k  = max(0, S_{k−1} + w_c (‖e_k‖²/⟨‖e‖²⟩_long,k−1 − 1 − κ)),  w_c = min(1, Δt/T_c)
//!        S_k > h: a change, S_k = 0                                          CUSUM   (7)
//! on a change: P_ii ← max(P_ii, (r θ̂_i)²/σ²),  σ² = ⟨‖e‖²⟩_long/m                   (8)
//! λ̃_i ≤ 1 − min(g_i, g_y) Δt/T_f   for every parameter that may change (λ_min < 1)   (9)
//! ```
//! `κ`, `h` = [`CUSUM_K`], [`CUSUM_H`] (the Kalman filters' values, [`crate::excite_kf`]);
//! `r` = [`RESET_SD_RLS`]; `T_c` = [`T_CUSUM`], `T_f` = [`T_FADE_RLS`].
//!
//! Measured below: runs meeting all three targets of the robust study
//! (`studies::robust`; `results/identification/robust/rls_summary.md`) over the 540
//! excitation-aware rows there (3 cases × 1, 3, 5 % noise × damage at the chapter-5 times, 5 s
//! and 10 s later × seeds 1–20), and their false drops: the final update 330, 1826 (2DOF
//! case 1 154/180, case 2 142/180, 3DOF 34/180), each entry with one element changed.
//!
//! - *Start-up window*: both residual means are exponential means started at 0; without
//!   debiasing z ≫ 1 for the first `T_long` = 5 s and forgetting is fully on until then,
//!   whatever the data say (the chapter-5 damages fall at the end of that window). Without
//!   debiasing: 318, 2228 (2DOF 165 and 147/180, but 3DOF 6/180).
//! - *Sudden change*: the CUSUM on the residual-power ratio (Page 1954, "Continuous
//!   inspection schemes", Biometrika 41; Willsky & Jones 1976, IEEE TAC 21) and a covariance
//!   reset on a detected change (Fortescue, Kershenbaum & Ydstie 1981; Salgado, Goodwin &
//!   Middleton 1988), added to the diagonal as in the Kalman filters. P is the covariance
//!   for unit noise, hence the division by the residual level before the change. Without
//!   (7)–(8): 98, 3364. The reset is smaller than the Kalman filters' ([`RESET_SD`] = 0.1):
//!   in the first samples after the reset the residual of the damaged storey's step is
//!   spread over every parameter and the others jolt (3DOF: k̂₂ 15 % low for 20 ms after the
//!   k₁ step at `r` = 0.03); `r` = 0.1: 252, 0.05: 285, 0.03: 310, 0.02: 330, 0.015: 318,
//!   0.01: 237 (the 2DOF steps then take longer than 3 s). The increments are weighted by
//!   `Δt/T_c` below `T_c` = 10 ms: the RLS residual carries the integrated measurement noise
//!   of the regressors, which is correlated over many samples at 1000 samples/s (3DOF
//!   case), and per-sample increments report a change several times a second there (per
//!   sample: 299, 3DOF 3/180).
//! - *Gradual change* (2DOF case 2: k₂ 9 → 7 over 5 s): neither (2) nor (7) sees a ramp;
//!   with λ from (5-43) near 1 the estimate lags the ramp by more than 10 %. (9) bounds
//!   the memory to `T_f` while the data excite (exponential forgetting, the RLS form of the
//!   Kalman filters' fading memory, Sorenson & Sacks 1971). Without (9): 278 (case 2
//!   63/180, case 1 171/180, 3DOF 44/180, 1136 false drops); `T_f` = 2 s: 280, 1 s: 299
//!   (case 2 103/180), 0.7 s: 330, 0.5 s: 205 (case 1 53/180): a compromise between the
//!   ramp's lag and the noise a short memory lets through.
//!
//! # The filter's free response
//! The regressors and the left side are the data passed through the same filter `HP²`
//! ([`crate::regress`]); the relation `y = Φθ` holds for constant θ only. After a step Δθ at
//! `t₀` the residual of the true new parameters is `HP²(Δθ·φ·1[t < t₀])`: the free response
//! of the filter from its state at `t₀`, `α_i ρʲ + β_i j ρʲ` in row i, j samples after the
//! step (a double pole at ρ = exp(−2π f_c Δt); time constant 3.2 s at f_c = 0.05 Hz). It
//! was the cause of the other storey's dip while the damaged one was tracked: measured
//! without noise on 2DOF case 1, k̂₂ sat 13.8 % below the new truth for more than 0.6 s
//! after the reset (+3.8 % with the damage 10 s later: the size depends on the filter's
//! state), and the residual it left in row 1 pulled k̂₁. With [`crate::mff::Mff::filter_transient`]
//! the update estimates the two coefficients per row with θ from the first detected change
//! on (regressors `ρʲ`, `(1 − ρ) j ρʲ`, zero mean, variance of the peak power of y; a
//! later change re-origins the same functions, [`Transient::restart`]; dropped once both
//! are below [`TRANSIENT_END`] or a sample has fewer rows, i.e. a bad sensor): a
//! disturbance of known shape and unknown size, estimated jointly with θ by augmenting
//! the regression (how a filter's unknown initial state is handled in least squares). With
//! it, on 2DOF case 1 at 1 % noise (seed 1), k̂₁ stays within 4 % of its truth while k̂₂ is
//! tracked (within 10 % after 1.2 s with the damage at 5 s, 0.9 s at 15 s). Without the free
//! response: 83, 3953.
//!
//! # What the RLS update does not meet
//! The targets on every run. At 3–5 % noise the 3DOF case keeps an errors-in-variables bias
//! of the stiffnesses (noise integrated into the regressors): 5 of its 120 runs meet the
//! targets, with hundreds of false drops per 20 runs. Compensating the bias
//! ([`crate::bias`]) removes its mean but not its spread at the case's filter corner; with
//! a three times higher corner it cuts the false drops to tens, and with a corner of
//! several Hz (the regression then rests on the storeys' free vibrations) the 3DOF case
//! meets the targets at 3–5 % in 19–20 of 20 runs (module docs there). At 1 % on 3DOF the short jolt of the
//! undamaged storeys after the reset (above) is one false drop in most runs with the damage
//! at 5 s (1/20 meet the targets); 17/20 and 11/20 with the damage 5 s and 10 s later. At 5 %
//! on the 2DOF cases 8–15/20 (case 1) and 5–14/20 (case 2) runs meet them; at 1 and 3 %
//! 15–20/20. The Kalman filters' excitation-aware update ([`crate::excite_kf`]) meets them
//! in all but a few runs of these cases (`results/identification/robust/summary.md`).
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
/// RLS family: on a detected change every parameter's sd is raised to at least this fraction
/// of |θ̂| (module docs: the Kalman filters' [`RESET_SD`] makes the other parameters jolt).
pub const RESET_SD_RLS: f64 = 0.02;
/// RLS family: time over which the change detector's increments add up to one sample's
/// (a sample period below it weighs `Δt/T_CUSUM`) \[s\].
pub const T_CUSUM: f64 = 0.01;
/// RLS family: fading memory of the parameters while the data excite \[s\].
pub const T_FADE_RLS: f64 = 0.7;

/// One-sided CUSUM (Page 1954) on the ratio `r_k = ‖e_k‖²/⟨‖e‖²⟩_long,k−1` of a residual's
/// power to its long (debiased) mean before the sample: `S_k = max(0, S_{k−1} + r_k − 1 − κ)`;
/// `S_k > h` reports a change and restarts `S = 0`. With white residuals `E r = 1` and the
/// statistic stays near 0; a sudden change of the system raises `r` well above `1 + κ`
/// (the innovation-based jump detection of Willsky & Jones 1976). Shared by the RLS family
/// ([`crate::mff`]) and the Kalman filters ([`crate::excite_kf`]).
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

/// Free response `b_{2i} ρ^j + b_{2i+1} (1 − ρ) j ρ^j` of the filter `HP²` in row i, j
/// samples after its origin (module docs, "The filter's free response").
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct Transient {
    rho: f64,
    j: f64,
    b: Vec<f64>,
}

/// The free response is dropped once both basis functions are below this.
pub const TRANSIENT_END: f64 = 1e-3;

impl Transient {
    pub fn new(rho: f64, rows: usize) -> Self {
        Self {
            rho,
            j: 0.0,
            b: vec![0.0; 2 * rows],
        }
    }

    pub fn rows(&self) -> usize {
        self.b.len() / 2
    }

    /// The two basis functions at the current sample.
    pub fn basis(&self) -> (f64, f64) {
        let u = self.rho.powf(self.j);
        (u, (1.0 - self.rho) * self.j * u)
    }

    /// Predicted free response per row.
    pub fn predict(&self) -> nalgebra::DVector<f64> {
        let (u, w) = self.basis();
        nalgebra::DVector::from_fn(self.rows(), |i, _| {
            self.b[2 * i] * u + self.b[2 * i + 1] * w
        })
    }

    /// After the update of this sample: add the coefficients' step, move to the next sample.
    pub fn advance(&mut self, step: &[f64]) {
        for (b, s) in self.b.iter_mut().zip(step) {
            *b += s;
        }
        self.j += 1.0;
    }

    pub fn decayed(&self) -> bool {
        let (u, w) = self.basis();
        self.j > 0.0 && u.max(w) < TRANSIENT_END
    }

    /// A new change while a free response is still running: the same functions from a new
    /// origin (the span is shift-invariant: with j = j' + d, `(b₀, b₁) → ρ^d (b₀ + (1 − ρ) d
    /// b₁, b₁)`), the coefficients' rows and columns of the joint covariance `p` (θ first,
    /// `n` entries) transformed alike and their variances raised to at least `var`.
    pub fn restart(&mut self, p: &mut nalgebra::DMatrix<f64>, n: usize, var: f64) {
        let d = self.j;
        let r = self.rho.powf(d);
        let a = (1.0 - self.rho) * d;
        let na = p.nrows();
        let mut t = nalgebra::DMatrix::identity(na, na);
        for i in 0..self.rows() {
            let (k0, k1) = (n + 2 * i, n + 2 * i + 1);
            t[(k0, k0)] = r;
            t[(k0, k1)] = r * a;
            t[(k1, k1)] = r;
            let (b0, b1) = (self.b[2 * i], self.b[2 * i + 1]);
            self.b[2 * i] = r * (b0 + a * b1);
            self.b[2 * i + 1] = r * b1;
        }
        *p = &t * &*p * t.transpose();
        for k in n..na {
            p[(k, k)] = p[(k, k)].max(var);
        }
        self.j = 0.0;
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

    /// Largest running power so far of direction `i`.
    pub fn peak(&self, i: usize) -> f64 {
        self.peak[i]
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
