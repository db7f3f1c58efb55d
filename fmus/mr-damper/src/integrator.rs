//! Adaptive Dormand–Prince 5(4) integration of a damper over one communication step.
//!
//! Inside a communication step [t, t + h] the inputs x, ẋ and the command v are held at
//! their values at t (zero-order hold), so each model is an autonomous ODE s' = f(s) in the
//! state s = (y, z, u, E) (E = ∫F·ẋ dt, the energy absorbed by one device).
//!
//! ## Scheme
//! The explicit embedded pair of Dormand & Prince (1980), order 5 with an order-4 error
//! estimate, FSAL (6 new evaluations per accepted sub-step), local extrapolation.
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
/// A model state: (y [m], z [m], u [V], E [J]).
pub type State = [f64; N];

/// Cap δ·λ_est of a sub-step (inside the DP5 real-axis stability interval of ≈ 3.31).
pub const STABILITY_LIMIT: f64 = 3.0;
/// Sub-steps allowed in one communication step before the step fails.
pub const MAX_SUBSTEPS: usize = 200_000;

/// Errors at or below which the step-size factor is clamped to its maximum 5 (with a margin:
/// 0.9 · (1.8e-4)^(−1/5) = 5.05), and at or above which it is clamped to its minimum 0.2
/// (0.9 · 1900^(−1/5) = 0.199): the factor is then known without `powf`.
const ERR_MAX_GROWTH: f64 = 1.8e-4;
const ERR_MIN_SHRINK: f64 = 1900.0;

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
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tolerance {
    pub rtol: f64,
    pub reference: State,
}

const A21: f64 = 1.0 / 5.0;
const A31: f64 = 3.0 / 40.0;
const A32: f64 = 9.0 / 40.0;
const A41: f64 = 44.0 / 45.0;
const A42: f64 = -56.0 / 15.0;
const A43: f64 = 32.0 / 9.0;
const A51: f64 = 19372.0 / 6561.0;
const A52: f64 = -25360.0 / 2187.0;
const A53: f64 = 64448.0 / 6561.0;
const A54: f64 = -212.0 / 729.0;
const A61: f64 = 9017.0 / 3168.0;
const A62: f64 = -355.0 / 33.0;
const A63: f64 = 46732.0 / 5247.0;
const A64: f64 = 49.0 / 176.0;
const A65: f64 = -5103.0 / 18656.0;
const B1: f64 = 35.0 / 384.0;
const B3: f64 = 500.0 / 1113.0;
const B4: f64 = 125.0 / 192.0;
const B5: f64 = -2187.0 / 6784.0;
const B6: f64 = 11.0 / 84.0;
// E = b − b̂ (5th minus 4th order weights).
const E1: f64 = 71.0 / 57600.0;
const E3: f64 = -71.0 / 16695.0;
const E4: f64 = 71.0 / 1920.0;
const E5: f64 = -17253.0 / 339200.0;
const E6: f64 = 22.0 / 525.0;
const E7: f64 = -1.0 / 40.0;

#[inline(always)]
fn combine(s: &State, d: f64, terms: &[(f64, &State)]) -> State {
    let mut out = *s;
    for (i, o) in out.iter_mut().enumerate() {
        let mut acc = 0.0;
        for (c, k) in terms {
            acc += c * k[i];
        }
        *o += d * acc;
    }
    out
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
    let mut stats = StepStats::default();
    let mut x = *s;
    let mut t = 0.0;
    let mut k1 = sys.rhs(&x);
    stats.evaluations += 1;
    let mut proposal = if h_sub.is_finite() && *h_sub > 0.0 {
        *h_sub
    } else {
        h
    };
    while t < h {
        if stats.accepted + stats.rejected >= MAX_SUBSTEPS || proposal < 1e-14 * h {
            return Err(DamperError::IntegrationFailed {
                h,
                substeps: stats.accepted + stats.rejected,
            });
        }
        let remaining = h - t;
        let lambda = sys.stiffness(&x);
        let mut d = proposal;
        let mut limited = false;
        if lambda * d > STABILITY_LIMIT {
            d = STABILITY_LIMIT / lambda;
            limited = true;
        }
        let last = d >= remaining;
        if last {
            d = remaining;
            limited = true;
        }
        let k2 = sys.rhs(&combine(&x, d, &[(A21, &k1)]));
        let k3 = sys.rhs(&combine(&x, d, &[(A31, &k1), (A32, &k2)]));
        let k4 = sys.rhs(&combine(&x, d, &[(A41, &k1), (A42, &k2), (A43, &k3)]));
        let k5 = sys.rhs(&combine(
            &x,
            d,
            &[(A51, &k1), (A52, &k2), (A53, &k3), (A54, &k4)],
        ));
        let k6 = sys.rhs(&combine(
            &x,
            d,
            &[(A61, &k1), (A62, &k2), (A63, &k3), (A64, &k4), (A65, &k5)],
        ));
        let xn = combine(
            &x,
            d,
            &[(B1, &k1), (B3, &k3), (B4, &k4), (B5, &k5), (B6, &k6)],
        );
        let k7 = sys.rhs(&xn);
        stats.evaluations += 6;
        let mut err: f64 = 0.0;
        let mut finite = true;
        for i in 0..N {
            finite &= xn[i].is_finite();
            let e =
                d * (E1 * k1[i] + E3 * k3[i] + E4 * k4[i] + E5 * k5[i] + E6 * k6[i] + E7 * k7[i]);
            let sc = tol.rtol * (tol.reference[i] + x[i].abs().max(xn[i].abs()));
            err = err.max(e.abs() / sc);
        }
        if finite && err <= 1.0 {
            stats.accepted += 1;
            x = xn;
            k1 = k7;
            t = if last { h } else { t + d };
            // 0.9·err^(−1/5) ≥ 5 for err ≤ 0.18⁵ = 1.89e-4: below ERR_MAX_GROWTH the clamp
            // gives 5 without evaluating the power (the same value, no `powf`)
            let fac = if err > ERR_MAX_GROWTH {
                (0.9 * err.powf(-0.2)).clamp(0.2, 5.0)
            } else {
                5.0
            };
            proposal = if limited {
                proposal.max(d * fac)
            } else {
                d * fac
            };
        } else {
            stats.rejected += 1;
            // 0.9·err^(−1/5) ≤ 0.2 for err ≥ 4.5⁵ = 1845: above ERR_MIN_SHRINK the clamp gives
            // 0.2 (the same value, no `powf`)
            let fac = if finite && err < ERR_MIN_SHRINK {
                (0.9 * err.powf(-0.2)).clamp(0.2, 0.9)
            } else {
                0.2
            };
            proposal = d * fac;
        }
    }
    *s = x;
    *h_sub = proposal;
    Ok(stats)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_clamp_thresholds_give_the_clamped_factors() {
        // just inside the thresholds the power is already beyond the clamp
        assert!(0.9 * ERR_MAX_GROWTH.powf(-0.2) > 5.0);
        assert!(0.9 * ERR_MIN_SHRINK.powf(-0.2) < 0.2);
    }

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
