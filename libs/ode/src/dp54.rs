//! The adaptive Dormand–Prince 5(4) integrator: stages, error norm, step control, FSAL.

use crate::tableau::{A, C, E};
use crate::{CutStep, EndRule, NonFinite, Scale, Settings, System};
use std::fmt;

/// Errors at or below which the growth factor is its maximum 5 (with a margin:
/// 0.9 · (1.8e-4)^(−1/5) = 5.05): the factor is then known without `powf`.
const ERR_MAX_GROWTH: f64 = 1.8e-4;

/// Counters of sub-steps and right-hand-side evaluations.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct Stats {
    /// Accepted sub-steps.
    pub accepted: u64,
    /// Rejected sub-steps.
    pub rejected: u64,
    /// Right-hand-side evaluations.
    pub evaluations: u64,
}

/// Why an interval could not be integrated.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Error {
    /// [`Settings::max_attempts`] sub-steps were tried.
    TooManySubsteps {
        /// Sub-steps tried in this call.
        attempts: u64,
    },
    /// The proposed sub-step fell below 1e-14 of the interval.
    StepUnderflow {
        /// Sub-steps tried in this call.
        attempts: u64,
    },
    /// The error estimate is not finite ([`NonFinite::Fail`]).
    NotFinite {
        /// Sub-steps tried in this call.
        attempts: u64,
    },
}

impl Error {
    /// Sub-steps tried in the failed call.
    pub fn attempts(&self) -> u64 {
        match *self {
            Error::TooManySubsteps { attempts }
            | Error::StepUnderflow { attempts }
            | Error::NotFinite { attempts } => attempts,
        }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::TooManySubsteps { .. } => f.write_str("too many sub-steps"),
            Error::StepUnderflow { .. } => f.write_str("step size underflow"),
            Error::NotFinite { .. } => f.write_str("state is not finite"),
        }
    }
}

impl std::error::Error for Error {}

/// Every closure `f(t, y, dy)` is a [`System`] without a stiffness bound.
impl<F: FnMut(f64, &[f64], &mut [f64])> System for F {
    fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) {
        self(t, y, dy)
    }
}

/// Workspace and step-size memory of the integrator; `S` is the storage of one state
/// (`Vec<f64>`, or an array for a small fixed size kept on the stack).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Dp54<S = Vec<f64>> {
    k: [S; 7],
    stage: S,
    /// Largest |yᵢ| seen so far (for [`Scale::Peak`]).
    peak: S,
    /// First sub-step of the next call \[s\]; 0 or not finite: not known yet (the first
    /// sub-step is then `min(h_max / 100, t1 − t0)`). Set on every successful call.
    pub h_next: f64,
}

impl Dp54<Vec<f64>> {
    /// A workspace for states of `n` components.
    pub fn new(n: usize) -> Self {
        Self::with_storage(vec![0.0; n])
    }
}

impl<S: AsRef<[f64]> + AsMut<[f64]> + Clone> Dp54<S> {
    /// A workspace whose vectors are copies of `zeros` (which sets the number of components).
    pub fn with_storage(zeros: S) -> Self {
        Self {
            k: std::array::from_fn(|_| zeros.clone()),
            stage: zeros.clone(),
            peak: zeros,
            h_next: 0.0,
        }
    }

    /// Integrate `y` from `t0` to `t1` in place, adding to `stats`. The right-hand side is
    /// evaluated at `t + cᵢ δ`, and at exactly `t1` for the last two stages of the last
    /// sub-step (so it can tell the interval's end point). On error `y` holds the last
    /// accepted state.
    #[allow(clippy::too_many_arguments)]
    pub fn integrate<F: System + ?Sized>(
        &mut self,
        sys: &mut F,
        y: &mut [f64],
        t0: f64,
        t1: f64,
        scale: Scale<'_>,
        set: &Settings,
        stats: &mut Stats,
    ) -> Result<(), Error> {
        let n = y.len();
        let span = t1 - t0;
        if span <= 0.0 {
            return Ok(());
        }
        let peaked = matches!(scale, Scale::Peak { .. });
        if peaked {
            for (p, v) in self.peak.as_mut().iter_mut().zip(y.iter()) {
                *p = p.max(v.abs());
            }
        }
        // 0.9·err^(−1/5) ≤ min_shrink from (0.9/min_shrink)⁵ on; with a margin, above this
        // the clamp gives min_shrink (the same value, no `powf`).
        let err_min_shrink = (0.9 / set.min_shrink).powi(5) * 1.03;
        let mut t = t0;
        let mut h = if self.h_next.is_finite() && self.h_next > 0.0 {
            self.h_next
        } else {
            (0.01 * set.h_max).min(span)
        };
        h = h.min(set.h_max);
        sys.rhs(t, y, self.k[0].as_mut());
        stats.evaluations += 1;
        let mut attempts = 0u64;
        while t < t1 {
            if attempts >= set.max_attempts {
                return Err(Error::TooManySubsteps { attempts });
            }
            if h < 1e-14 * span || h < 1e-300 {
                return Err(Error::StepUnderflow { attempts });
            }
            attempts += 1;
            let mut d = h;
            let mut cut = false;
            if let Some(lambda) = sys.stiffness(y) {
                if lambda * d > set.stability_limit {
                    d = set.stability_limit / lambda;
                    cut = true;
                }
            }
            let last = match set.end {
                EndRule::Reach => d >= t1 - t,
                EndRule::Slack(s) => t + d >= t1 - s * span.max(1.0),
            };
            if last {
                d = t1 - t;
                cut = true;
            }
            // Stages 1…6, written out so that each one's coefficients are constants of
            // the code (its sums unrolled); the same sums in the same order.
            macro_rules! stage {
                ($s:literal) => {{
                    let (done, rest) = self.k.split_at_mut($s);
                    let stage = self.stage.as_mut();
                    for i in 0..n {
                        let mut acc = 0.0;
                        for &(j, a) in A[$s] {
                            acc += a * done[j].as_ref()[i];
                        }
                        stage[i] = y[i] + d * acc;
                    }
                    let tau = if $s >= 5 && last { t1 } else { t + C[$s] * d };
                    sys.rhs(tau, stage, rest[0].as_mut());
                }};
            }
            stage!(1);
            stage!(2);
            stage!(3);
            stage!(4);
            stage!(5);
            stage!(6);
            stats.evaluations += 6;
            // Stage 7 was evaluated at the fifth-order solution (FSAL).
            let y_new = self.stage.as_ref();
            let peak = self.peak.as_ref();
            let mut err: f64 = 0.0;
            let mut finite = true;
            for i in 0..n {
                finite &= y_new[i].is_finite();
                let mut e = 0.0;
                for &(s, w) in &E {
                    e += w * self.k[s].as_ref()[i];
                }
                e *= d;
                let sc = match scale {
                    Scale::Reference { rtol, reference } => {
                        rtol * (reference[i] + y[i].abs().max(y_new[i].abs()))
                    }
                    Scale::Peak { rtol, atol } => {
                        rtol * y[i].abs().max(y_new[i].abs()).max(peak[i]) + atol[i]
                    }
                };
                err = err.max(e.abs() / sc);
            }
            let usable = match set.non_finite {
                NonFinite::Reject => finite,
                NonFinite::Fail if !err.is_finite() => {
                    return Err(Error::NotFinite { attempts });
                }
                NonFinite::Fail => true,
            };
            if usable && err <= 1.0 {
                stats.accepted += 1;
                y.copy_from_slice(y_new);
                if peaked {
                    for (p, v) in self.peak.as_mut().iter_mut().zip(y.iter()) {
                        *p = p.max(v.abs());
                    }
                }
                let (k0, rest) = self.k.split_at_mut(1);
                k0[0].as_mut().copy_from_slice(rest[5].as_ref());
                t = if last { t1 } else { t + d };
                let fac = if err > ERR_MAX_GROWTH {
                    (0.9 * err.powf(-0.2)).clamp(0.2, 5.0)
                } else {
                    5.0
                };
                h = if !cut {
                    d * fac
                } else {
                    match set.cut {
                        CutStep::KeepProposal => h.max(d * fac),
                        CutStep::GrowLarger => h.max(d) * fac,
                    }
                };
                h = h.min(set.h_max);
            } else {
                stats.rejected += 1;
                let fac = if usable && err < err_min_shrink {
                    (0.9 * err.powf(-0.2)).clamp(set.min_shrink, 0.9)
                } else {
                    set.min_shrink
                };
                h = d * fac;
            }
        }
        self.h_next = h;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_clamp_thresholds_give_the_clamped_factors() {
        assert!(0.9 * ERR_MAX_GROWTH.powf(-0.2) > 5.0);
        for min in [0.1f64, 0.2, 0.5] {
            let thr: f64 = (0.9 / min).powi(5) * 1.03;
            assert!(0.9 * thr.powf(-0.2) < min, "{min}");
        }
    }
}
