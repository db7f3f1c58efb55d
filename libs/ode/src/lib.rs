//! Adaptive explicit Runge–Kutta integration: the Dormand–Prince 5(4) pair used by the
//! physics crates of the workspace (the MR damper and the shear building), in one copy.
//!
//! [`Dp54::integrate`] advances `y' = f(t, y)` over one interval [t0, t1] with the
//! fifth-order solution (local extrapolation), the embedded fourth-order solution for the
//! error estimate, FSAL (six new evaluations per accepted sub-step) and a step size carried
//! from one call to the next. What the two models need differently is a parameter
//! ([`Settings`]), not a second copy: the error scale ([`Scale`]), an optional stiffness cap
//! ([`System::stiffness`]), the rule for the last sub-step ([`EndRule`]), how a sub-step that
//! was cut short proposes the next one ([`CutStep`]), the smallest shrink factor, the largest
//! step, the attempt limit and what a non-finite step does ([`NonFinite`]).
//!
//! The arithmetic is fixed (the order of every sum is part of the contract), so a model gets
//! bit-identical results from one release to the next.
//!
//! Depends on std only.

#![warn(missing_docs)]

mod dp54;
mod tableau;

pub use dp54::{Dp54, Error, Stats};

/// The ODE `y' = f(t, y)` over one interval.
pub trait System {
    /// Write `f(t, y)` into `dy`.
    fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]);

    /// An upper bound λ ≥ 0 of the spectral radius of ∂f/∂y at `y` \[1/s\], if the system
    /// wants its sub-steps capped at `stability_limit / λ` (see [`Settings::stability_limit`]).
    /// The default: no cap.
    fn stiffness(&mut self, _y: &[f64]) -> Option<f64> {
        None
    }
}

/// The scale `sᵢ` of the error test `maxᵢ |eᵢ| / sᵢ ≤ 1`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Scale<'a> {
    /// `sᵢ = rtol · (refᵢ + max(|yᵢ(t)|, |yᵢ(t+δ)|))`, with per-component reference
    /// magnitudes (`f64::INFINITY` leaves a component uncontrolled).
    Reference {
        /// Relative tolerance.
        rtol: f64,
        /// Reference magnitude of each component.
        reference: &'a [f64],
    },
    /// `sᵢ = rtol · max(|yᵢ(t)|, |yᵢ(t+δ)|, peakᵢ) + atolᵢ`, where `peakᵢ` is the largest
    /// `|yᵢ|` seen so far by this [`Dp54`] (so quantities near zero are controlled relative
    /// to their own peak, not to zero) and `atolᵢ` a floor.
    Peak {
        /// Relative tolerance.
        rtol: f64,
        /// Absolute floor of each component.
        atol: &'a [f64],
    },
}

/// When a sub-step is the last one of the interval.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum EndRule {
    /// When the step reaches the end: `δ ≥ t1 − t`.
    Reach,
    /// When it reaches the end up to a slack: `t + δ ≥ t1 − slack · max(t1 − t0, 1)`.
    Slack(f64),
}

/// The next proposal after an accepted sub-step that was cut short (to the end of the
/// interval, or by the stiffness cap), with `fac` the controller's factor.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum CutStep {
    /// `max(proposal, δ · fac)`: the proposal survives the cut.
    KeepProposal,
    /// `max(proposal, δ) · fac`: the larger of the two is grown.
    GrowLarger,
}

/// What a sub-step whose result is not finite does.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum NonFinite {
    /// A sub-step whose new state is not finite is rejected and shrunk by the smallest factor.
    Reject,
    /// A non-finite error estimate ends the integration with [`Error::NotFinite`].
    Fail,
}

/// Step-control settings (see the crate docs). The factor after an accepted sub-step is
/// `clamp(0.9 · err^(−1/5), 0.2, 5)`, after a rejected one `clamp(0.9 · err^(−1/5),
/// min_shrink, 0.9)`.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Settings {
    /// Smallest step-size factor after a rejected sub-step.
    pub min_shrink: f64,
    /// Largest sub-step \[s\] (`f64::INFINITY`: none).
    pub h_max: f64,
    /// Cap of `δ · λ` when the system gives a stiffness bound λ (inside the DP5 real-axis
    /// stability interval of ≈ 3.31).
    pub stability_limit: f64,
    /// Sub-step attempts (accepted and rejected) allowed in one call.
    pub max_attempts: u64,
    /// When a sub-step is the last one.
    pub end: EndRule,
    /// The proposal after a cut sub-step.
    pub cut: CutStep,
    /// What a non-finite sub-step does.
    pub non_finite: NonFinite,
}
