//! Adaptive Dormand–Prince 5(4) integration of a damper over one communication step.
//!
//! Inside a communication step [t, t + h] the inputs x, ẋ and the command v are held at
//! their values at t (zero-order hold), so each model is an autonomous ODE s' = f(s) in the
//! state s = (y, z, u, E) (E = ∫F·ẋ dt, the energy absorbed by one device).
//!
//! ## Scheme
//! The explicit embedded pair of Dormand & Prince (1980), order 5 with an order-4 error
//! estimate, FSAL (6 new evaluations per accepted sub-step), local extrapolation: the
//! workspace's one implementation, [`ode::Dp54`], with the damper's settings below.
//!
//! ## Error control
//! err = maxᵢ |ŝᵢ − sᵢ| / (rtol·(refᵢ + max(|sᵢ(t)|, |sᵢ(t+δ)|))), with per-component
//! reference magnitudes `refᵢ` given by the model (z_max for z, v_max for u, 1 mm for y;
//! E is integrated but not controlled). A sub-step is accepted when err ≤ 1; the next size is
//! δ·clamp(0.9·err^(−1/5), 0.2, 5).
//!
//! ## Stiffness-aware step limit
//! The Bouc–Wen equation is stiff (|∂ż/∂z| up to ~10³ s⁻¹, plus η for the filter). An
//! explicit method is stable on the negative real axis only for δ·λ ≲ 3.3 (DP5), and near
//! that limit an error controller keeps rejecting steps. Each sub-step is therefore capped
//! at δ ≤ [`STABILITY_LIMIT`] / λ_est with the model's bound λ_est of the Jacobian's
//! spectral radius at the start of the sub-step. The controller decides everything else;
//! the sub-step size is carried from one communication step to the next as a first guess.
//!
//! ## Measured error and cost (`tests/reference_rk4.rs`)
//! Against a fixed-step RK4 reference with 1000 sub-steps per 5 ms step, over 3 s of
//! 0.05–0.1 m sinusoids at 1–2 Hz and 0–10 V, the max force error relative to the peak
//! force is ≤ 1.9e-8 at the default rtol = 1e-9 (≤ 1.4e-7 at 1e-8, ≤ 2.4e-5 at 1e-6),
//! with 15–25 right-hand-side evaluations per 5 ms step.

use crate::error::DamperError;

/// Number of state components (y, z, u, E).
pub const N: usize = 4;
/// A model state: (y \[m\], z \[m\], u \[V\], E \[J\]).
pub type State = [f64; N];

/// Cap δ·λ_est of a sub-step (inside the DP5 real-axis stability interval of ≈ 3.31).
pub const STABILITY_LIMIT: f64 = 3.0;
/// Sub-steps allowed in one communication step before the step fails.
pub const MAX_SUBSTEPS: usize = 200_000;

/// An autonomous ODE with held inputs.
pub trait System {
    /// The rate s' = f(s).
    fn rhs(&self, s: &State) -> State;
    /// An upper bound λ_est ≥ 0 of the spectral radius of ∂f/∂s at `s` [1/s].
    fn stiffness(&self, s: &State) -> f64;
}

/// Counters of one communication step.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct StepStats {
    pub accepted: usize,
    pub rejected: usize,
    /// Right-hand-side evaluations.
    pub evaluations: usize,
}

/// Error-control settings: relative tolerance and per-component reference magnitudes
/// (`f64::INFINITY` leaves a component uncontrolled).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Tolerance {
    pub rtol: f64,
    pub reference: State,
}

/// The step control of the damper: no largest sub-step, the stiffness cap above, a sub-step
/// that reaches the end is the last, a cut sub-step keeps the proposal, a rejected one
/// shrinks by at least 0.2, and a non-finite sub-step is rejected.
const SETTINGS: ode::Settings = ode::Settings {
    min_shrink: 0.2,
    h_max: f64::INFINITY,
    stability_limit: STABILITY_LIMIT,
    max_attempts: MAX_SUBSTEPS as u64,
    end: ode::EndRule::Reach,
    cut: ode::CutStep::KeepProposal,
    non_finite: ode::NonFinite::Reject,
};

/// A [`System`] seen by the generic integrator (which passes the time; a held-input model
/// does not use it).
struct Held<'a, S>(&'a S);

impl<S: System> ode::System for Held<'_, S> {
    #[inline(always)]
    fn rhs(&mut self, _t: f64, y: &[f64], dy: &mut [f64]) {
        let y: &State = y.try_into().expect("a damper state has N components");
        dy.copy_from_slice(&self.0.rhs(y));
    }

    #[inline(always)]
    fn stiffness(&mut self, y: &[f64]) -> Option<f64> {
        let y: &State = y.try_into().expect("a damper state has N components");
        Some(self.0.stiffness(y))
    }
}

/// Advance `s` over `h` seconds in place. `h_sub` is the first sub-step guess and receives
/// the controller's proposal for the next step. On error `s` is left unchanged.
pub fn integrate_mut<S: System>(
    sys: &S,
    s: &mut State,
    h: f64,
    h_sub: &mut f64,
    tol: &Tolerance,
) -> Result<StepStats, DamperError> {
    advance(&mut Held(sys), s, h, h_sub, tol)
}

/// One DP5(4) integration of `sys` over [0, h] from `s` (unchanged on error), the sub-step
/// guess in and out through `h_sub`: the common part of [`integrate_mut`] and
/// [`integrate_varying_mut`].
fn advance<Y: ode::System>(
    sys: &mut Y,
    s: &mut State,
    h: f64,
    h_sub: &mut f64,
    tol: &Tolerance,
) -> Result<StepStats, DamperError> {
    let mut x = *s;
    let mut dp = ode::Dp54::with_storage([0.0; N]);
    dp.h_next = *h_sub;
    let mut stats = ode::Stats::default();
    let scale = ode::Scale::Reference {
        rtol: tol.rtol,
        reference: &tol.reference,
    };
    dp.integrate(sys, &mut x, 0.0, h, scale, &SETTINGS, &mut stats)
        .map_err(|e| DamperError::IntegrationFailed {
            h,
            substeps: e.attempts() as usize,
        })?;
    *s = x;
    *h_sub = dp.h_next;
    Ok(StepStats {
        accepted: stats.accepted as usize,
        rejected: stats.rejected as usize,
        evaluations: stats.evaluations as usize,
    })
}

/// A model whose inputs change along the step: `make(t)` is the model with the inputs at
/// time t ∈ [0, h] of the step.
struct Varying<M> {
    make: M,
    /// Time of the last right-hand side, where the stiffness bound is taken.
    t: f64,
}

impl<S: System, M: Fn(f64) -> S> ode::System for Varying<M> {
    #[inline(always)]
    fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) {
        let y: &State = y.try_into().expect("a damper state has N components");
        self.t = t;
        dy.copy_from_slice(&(self.make)(t).rhs(y));
    }

    #[inline(always)]
    fn stiffness(&mut self, y: &[f64]) -> Option<f64> {
        let y: &State = y.try_into().expect("a damper state has N components");
        Some((self.make)(self.t).stiffness(y))
    }
}

/// As [`integrate_mut`], with inputs that vary over the step: `make(t)` gives the model with
/// its inputs at t ∈ [0, h] (for a stroke prescribed along the step instead of held). The
/// stiffness cap of a sub-step uses the inputs at the last right-hand-side evaluation.
pub fn integrate_varying_mut<S: System, M: Fn(f64) -> S>(
    make: M,
    s: &mut State,
    h: f64,
    h_sub: &mut f64,
    tol: &Tolerance,
) -> Result<StepStats, DamperError> {
    advance(&mut Varying { make, t: 0.0 }, s, h, h_sub, tol)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// s' = −λ (s − 1) in every component: exact solution 1 + (s0 − 1) e^(−λt).
    struct Linear(f64);
    impl System for Linear {
        fn rhs(&self, s: &State) -> State {
            s.map(|v| -self.0 * (v - 1.0))
        }
        fn stiffness(&self, _s: &State) -> f64 {
            self.0
        }
    }

    #[test]
    fn stiff_linear_decay_is_accurate_and_stable() {
        let tol = Tolerance {
            rtol: 1e-9,
            reference: [1.0; N],
        };
        for &lambda in &[10.0, 1e3, 1e5] {
            let mut s = [0.0; N];
            let mut h_sub = 0.005;
            let stats = integrate_mut(&Linear(lambda), &mut s, 0.005, &mut h_sub, &tol).unwrap();
            let exact = 1.0 - (-lambda * 0.005f64).exp();
            assert!(
                (s[0] - exact).abs() < 1e-8,
                "λ={lambda}: {} vs {exact}",
                s[0]
            );
            assert!(stats.rejected <= stats.accepted / 4 + 2, "{stats:?}");
        }
    }
}
