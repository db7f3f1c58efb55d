//! Excitation-aware forgetting for the RLS family: forget only in the directions the data
//! currently excite.
//!
//! With forgetting factor λ < 1 the RLS information `R = P⁻¹` decays as `R_k = λR_{k−1} +
//! ΦᵀΦ` whether or not the new sample carries information. When the shaking fades, `ΦᵀΦ`
//! falls to the noise floor, `R` decays to it, `P` grows (to its ceiling), and the estimate
//! follows the noisy regressors — whose errors-in-variables bias pulls the stiffnesses toward
//! zero: a false stiffness loss. This is the "estimator wind-up" of exponential forgetting.
//!
//! The remedy used here is *directional forgetting* (Kulhavý 1987; Bittanti, Bolzern &
//! Campi 1990): information is discounted only in the directions that the current data
//! renew, so information about directions the data no longer excite is kept. For the
//! diagonal (per-parameter) covariances of the multiple-forgetting-factor RLS the direction
//! of parameter i is its regressor column φ_i, and the rule reads, per parameter,
//!
//! ```text
//! π_{i,k}  = π_{i,k−1} + w (‖φ_{i,k}‖² − π_{i,k−1})        running power, w = Δt/T_π
//! π̄_i      = max_{j ≤ k} π_{i,j}                          the strongest excitation so far
//! g_{i,k}  = min(1, π_{i,k} / (ρ π̄_i))                     excitation of direction i ∈ [0, 1]
//! λ̃_{i,k} = 1 − (1 − λ_{i,k}) g_{i,k}                     the factor actually applied
//! ```
//!
//! i.e. the forgetting rate `1 − λ` is scaled by how strongly direction i is excited now,
//! relative to the strongest excitation seen (ρ = [`RHO`]: below ρ of the peak power the
//! data are taken as saying little). With `g = 1` this is the thesis's update; with `g → 0`
//! it is RLS without forgetting: `P_i` shrinks as information accumulates, never grows, and
//! the estimate holds. For the single-factor RLS with full P the same gate is applied to
//! the scalar λ with `π = ‖Φ‖²_F` (the trace of the information added).
//!
//! The covariance then stays bounded between a lower bound set by the accumulated
//! information and the upper bound `P₀` (the ceiling of [`crate::mff::Mff`]), the
//! two-sided bound that Salgado, Goodwin & Middleton (1988, "EFRA") impose explicitly.

/// Power averaging time T_π \[s\].
pub const T_POWER: f64 = 1.0;
/// Fraction ρ of the peak power below which forgetting is scaled down.
pub const RHO: f64 = 0.1;
/// Short and long averaging times of the residual power \[s\].
pub const T_SHORT: f64 = 0.5;
pub const T_LONG: f64 = 5.0;
/// Residual-power ratio z at which forgetting is fully on.
pub const Z_FULL: f64 = 2.0;

/// Per-direction excitation gate `g_i` (module docs).
#[derive(Debug, Clone)]
pub struct Excitation {
    w: f64,
    w_short: f64,
    w_long: f64,
    e_short: f64,
    e_long: f64,
    /// Residual-power ratio at which forgetting is fully on.
    pub z_full: f64,
    rho: f64,
    bar: Vec<f64>,
    peak: Vec<f64>,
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
            rho,
            bar: vec![0.0; n],
            peak: vec![0.0; n],
        }
    }

    /// Change evidence `c_k ∈ [0, 1]` from the prior residual power `‖e_k‖²` (module docs).
    pub fn change(&mut self, e2: f64) -> f64 {
        self.e_short += self.w_short * (e2 - self.e_short);
        self.e_long += self.w_long * (e2 - self.e_long);
        if self.e_long <= 0.0 {
            return 1.0;
        }
        let z = self.e_short / self.e_long;
        ((z - 1.0) / (self.z_full - 1.0)).clamp(0.0, 1.0)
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
