//! Errors of the damper models: bad parameters, non-finite inputs, a failed step.

use std::fmt;

/// Why a damper could not be built or stepped. The damper is left unchanged by a failed
/// step, so the caller may retry with other inputs.
#[derive(Debug, Clone, PartialEq)]
pub enum DamperError {
    /// A constant is outside its admissible range.
    InvalidParameter {
        name: &'static str,
        value: f64,
        reason: &'static str,
    },
    /// An input (`x`, `v`, `voltage`) or an initial state is NaN or infinite.
    NonFiniteInput { name: &'static str, value: f64 },
    /// The communication step is not finite and > 0.
    InvalidStepSize(f64),
    /// The integrator needed more than its sub-step budget or the state became non-finite.
    IntegrationFailed { h: f64, substeps: usize },
}

impl DamperError {
    pub(crate) fn invalid(name: &'static str, value: f64, reason: &'static str) -> Self {
        Self::InvalidParameter {
            name,
            value,
            reason,
        }
    }
}

impl fmt::Display for DamperError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::InvalidParameter {
                name,
                value,
                reason,
            } => write!(f, "parameter {name} = {value}: {reason}"),
            Self::NonFiniteInput { name, value } => {
                write!(f, "input {name} = {value} is not finite")
            }
            Self::InvalidStepSize(h) => write!(f, "step size {h} is not finite and > 0"),
            Self::IntegrationFailed { h, substeps } => write!(
                f,
                "integration over a step of {h} s failed after {substeps} sub-steps"
            ),
        }
    }
}

impl std::error::Error for DamperError {}
