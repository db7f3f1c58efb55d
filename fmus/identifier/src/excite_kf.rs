//! Excitation-aware process noise for the joint state–parameter Kalman filters.
//!
//! The thesis's filters model the parameters as a random walk with a tiny, constant
//! process noise (`q_θ = 1e-10·s²`): they hold their estimates when the shaking fades, but
//! after a real stiffness loss their parameter covariance is so small that they follow it
//! only over tens of seconds. Making `q_θ` large would let them track, and also let them
//! wander on noise once the data say nothing. Here the parameter process noise is opened
//! only on evidence of a change while the data excite (the Kalman counterpart of
//! [`crate::excite`]; variable process noise as in covariance resetting, Salgado, Goodwin &
//! Middleton 1988), and the velocities' process noise with it:
//!
//! ```text
//! g_y  = min(1, π_y / (ρ π̄_y))                       excitation of the measurements (y power)
//! z_k  = ⟨‖ν‖²⟩_short / ⟨‖ν‖²⟩_long                    innovation-power ratio (debiased means)
//! c_k  = clamp((z_k − 1)/(z_full − 1), 0, 1)           evidence of a change
//! S_k  = max(0, S_{k−1} + ‖ν_k‖²/⟨‖ν‖²⟩_long,k−1 − 1 − κ)   CUSUM; S_k > h: a change, S_k = 0
//! Q_θθ = q_θ + R_θ s_θ² Δt · g_y · c_k + P_θθ Δt/T_f · g_y      per parameter
//! Q_vv = q_v + T_u (‖ν_k‖²/n_y) Δt · c_k               per velocity state
//! on a detected change: P_θθ ← max(P_θθ, (r θ̂)²)
//! P_θθ ≤ s_θ²                                          (rows and columns scaled down)
//! ```
//!
//! `R_θ` = [`RATE`], `T_u` = [`T_U`], `T_f` = [`T_FADE`], `κ`, `h` = [`CUSUM_K`],
//! [`CUSUM_H`], `r` = [`RESET_SD`]; the innovation `ν_k = y_k − h(x̂⁻_k, u_k)`, `s_θ` the
//! parameter's scale (the initial uncertainty). When the data do not excite (g_y = 0) and
//! show no change, `Q = q`: the thesis's random walk, the estimates hold.
//!
//! # Why the velocities too
//! After a sudden loss the model's predicted motion leaves the true one within a fraction of
//! a period. With the states' noise at its tiny base value only the parameters can absorb
//! that mismatch, and in the joint filter a parameter moves along its correlations with the
//! states (the data see the product `k·d`): measured on the 3DOF case, the other storeys'
//! stiffnesses were pulled to 0 within 0.2 s of the loss of storey 1. Treating the
//! unexplained acceleration as an unknown input while there is evidence of a change — its
//! power `‖ν‖²/n_y` integrated into the velocities over `T_u` — lets the states re-converge
//! while the parameters track: innovation-based adaptive process noise (Mehra 1972,
//! "Approaches to adaptive filtering", IEEE TAC 17; Mohamed & Schwarz 1999, "Adaptive Kalman
//! filtering for INS/GPS", J. Geodesy 73).
//!
//! # Three time scales of change
//! - *Sudden* (a storey lost in one sample): the CUSUM on the innovation-power ratio (Page
//!   1954, "Continuous inspection schemes", Biometrika 41; the innovation-based detection of
//!   Willsky & Jones 1976, "A generalized likelihood ratio approach to the detection and
//!   estimation of jumps in linear systems", IEEE TAC 21) reports it within a few samples,
//!   and every parameter's variance is raised to at least `(r θ̂)²`: a covariance reset on a
//!   detected change (Fortescue, Kershenbaum & Ydstie 1981; Salgado, Goodwin & Middleton
//!   1988), added to the diagonal only (a scaling of the rows and columns, tried first, kept
//!   the correlations and made P numerically singular on the 3DOF case: Cholesky failures).
//!   The filter then meets the change with a fresh covariance and sorts out *which*
//!   parameter changed from the data of the next periods.
//! - *Over a second* (a real drop seen through noise): the ratio `c_k` of the short and the
//!   long innovation power opens `Q_θθ` and `Q_vv` as before.
//! - *Gradual* (a ramp, 2DOF case 2: k₂ 9 → 7 over 5 s): neither detector sees it, and a
//!   covariance collapsed to 0.5 % lagged the ramp by up to 19 %. The fading term
//!   `P_θθ Δt/T_f` (exponential forgetting of the parameter covariance, the fading-memory
//!   filter of Sorenson & Sacks 1971, "Recursive fading memory filtering", Information
//!   Sciences 3) bounds the memory to about `T_f` while the data excite (g_y), and only then:
//!   it scales with the information, so the same `T_f` suits the 2DOF (100 samples/s) and
//!   the 3DOF case (1000 samples/s), which a fixed variance rate did not (measured: a
//!   relative rate of 1e-4/s that let the 2DOF filters follow the ramp drove the 3DOF top
//!   storeys 14 % off).
//!
//! # No start-up window
//! Both innovation means are exponential means started at 0; without debiasing (dividing
//! by `1 − (1 − w)ⁿ`) `z ≫ 1` for the first `T_long` = 5 s and the parameter noise was fully
//! open until then. The chapter-5 damages fall at 5 s, the end of that window: the first
//! version of this update met them with a fresh covariance by accident (moved to 10 s, the
//! 2DOF case 1 runs meeting the targets fell from 10/10 to 0–3/10). The means are debiased
//! and the fresh covariance comes from the detector instead; `results/identification/robust`
//! scores the chapter-5 damages and the same damages 5 s and 10 s later.
//!
//! # Displacement noise and bounds (set by the identifier, [`displacement_noise`],
//! [`lower_bounds`])
//! The excitation-aware filters use `q_x = q_v Δt²/3` and clip the parameters' sigma points
//! at `0.01·|θ₀|` ([`crate::ukf`]).

use crate::excite::{Cusum, Excitation, RHO, T_POWER};
pub use crate::excite::{CUSUM_H, CUSUM_K, RESET_SD};
use nalgebra::{DMatrix, DVector};

/// Relative variance rate of a parameter on full evidence \[1/s\].
pub const RATE: f64 = 0.02;
/// Time over which an unexplained acceleration enters the velocities on full evidence \[s\].
pub const T_U: f64 = 0.1;
/// Fading memory of the parameters while the data excite \[s\].
pub const T_FADE: f64 = 2.0;

#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct ParamNoise {
    x: Excitation,
    dt: f64,
    /// State indices of the parameters, their scale² and base noise.
    idx: Vec<usize>,
    s2: Vec<f64>,
    q_base: Vec<f64>,
    /// Velocity state indices and their base noise (empty: velocities untouched).
    #[serde(default)]
    vel: Vec<(usize, f64)>,
    /// Change detector on the innovation-power ratio.
    #[serde(default)]
    cusum: Cusum,
}

impl ParamNoise {
    pub fn new(dt: f64, idx: Vec<usize>, s2: Vec<f64>, q_base: Vec<f64>) -> Self {
        let mut x = Excitation::with(1, dt, T_POWER, RHO);
        x.c_min = 0.0;
        x.debias = true;
        Self {
            x,
            dt,
            idx,
            s2,
            q_base,
            vel: Vec::new(),
            cusum: Cusum::default(),
        }
    }

    /// State indices of the parameters.
    pub fn parameters(&self) -> &[usize] {
        &self.idx
    }

    /// Also open the noise of the velocity states `(index, base noise)` (module docs).
    pub fn with_velocities(mut self, vel: Vec<(usize, f64)>) -> Self {
        self.vel = vel;
        self
    }

    /// Changes the detector has reported so far.
    pub fn detections(&self) -> usize {
        self.cusum.detections()
    }

    /// Before the measurement update: set the parameter and velocity rows of `q` from the
    /// innovation power `innov2` over `ny` rows and the measurement power `y2`, and bound
    /// `p` (module docs); `x` the prior state.
    pub fn apply(
        &mut self,
        innov2: f64,
        ny: usize,
        y2: f64,
        x: &DVector<f64>,
        q: &mut DMatrix<f64>,
        p: &mut DMatrix<f64>,
    ) {
        let reference = self.x.long();
        let c = self.x.change(innov2);
        let g = self.x.gates(&[y2])[0];
        let detected = self.cusum.step(innov2, reference);
        let n = p.nrows();
        let per_row = innov2 / ny.max(1) as f64;
        for &(i, b) in &self.vel {
            q[(i, i)] = b + T_U * per_row * self.dt * c;
        }
        for (j, &i) in self.idx.iter().enumerate() {
            q[(i, i)] = self.q_base[j]
                + RATE * self.s2[j] * self.dt * g * c
                + p[(i, i)] * self.dt / T_FADE * g;
            if p[(i, i)] > self.s2[j] {
                let f = (self.s2[j] / p[(i, i)]).sqrt();
                for k in 0..n {
                    p[(i, k)] *= f;
                    p[(k, i)] *= f;
                }
            } else if detected {
                let lo = (RESET_SD * x[i]).powi(2).min(self.s2[j]);
                p[(i, i)] = p[(i, i)].max(lo);
            }
        }
    }
}

/// Lower bounds `(index, LOWER_FRAC·|θ₀|)` of the parameters `idx` of `x0` (positivity of the
/// sigma points, [`crate::ukf`]).
pub fn lower_bounds(x0: &[f64], idx: &[usize]) -> Vec<(usize, f64)> {
    idx.iter().map(|&i| (i, LOWER_FRAC * x0[i].abs())).collect()
}

/// Lower bound of a parameter as a fraction of its initial guess.
pub const LOWER_FRAC: f64 = 0.01;

/// Displacement process noise of the excitation-aware filters from the velocity noise
/// `q_v` (per sample) and the step `dt`: `q_v Δt²/3`, the displacement term of the
/// discretised continuous white-noise acceleration (Bar-Shalom, Li & Kirubarajan 2001,
/// "Estimation with Applications to Tracking and Navigation", §6.2.2). The thesis's
/// `1e-12` per sample is a displacement random walk of 3 % of the 3DOF case's response
/// amplitude per √s at Δt = 1 ms; measured there with the debiased gate (see "The start-up
/// window"), it let the stiffness of the top storey drift 15–30 % low before the damage
/// (with `q_v Δt²/3`: 20/20 runs meeting the targets at 1 %).
pub fn displacement_noise(q_v: f64, dt: f64) -> f64 {
    q_v * dt * dt / 3.0
}
