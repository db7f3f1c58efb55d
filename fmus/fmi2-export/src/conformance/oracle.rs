//! The reference model of the state machine the suites check against.
//!
//! Written from the FMI 2.0 standard (§4.2.4 table, §2.1.7 and §4.2.3 on status returns)
//! plus this crate's documented extensions, **independently of** `crate::state`: it does
//! not read the implementation's table, so a wrong entry there shows up as a mismatch.
//!
//! Conventions it encodes:
//! - a call not allowed in the current phase returns fmi2Error and changes nothing;
//! - a call with a bad argument returns fmi2Error and changes nothing;
//! - Get is allowed in Instantiated (extension); FreeInstance is allowed everywhere;
//! - unsupported functions (derivatives, CancelStep; FMU state where the model declares no
//!   support) always return fmi2Error;
//! - a model never fails on values the suites consider valid (start values of parameters,
//!   inputs near their start values inside their bounds).

use crate::model::{Causality, ScalarType, Variability, VariableSpec};

/// The phases the oracle distinguishes (StepInProgress/Failed/Canceled are unreachable).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Phase {
    Instantiated,
    Initialization,
    StepComplete,
    Terminated,
    Error,
    Fatal,
}

/// The instance functions (all but Instantiate, FreeInstance and the static queries).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Op {
    SetDebugLogging,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    GetReal,
    GetInteger,
    GetBoolean,
    GetString,
    SetReal,
    SetInteger,
    SetBoolean,
    SetString,
    GetFMUstate,
    SetFMUstate,
    FreeFMUstate,
    SerializedFMUstateSize,
    SerializeFMUstate,
    DeSerializeFMUstate,
    GetDirectionalDerivative,
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    GetStatus,
    GetRealStatus,
    GetIntegerStatus,
    GetBooleanStatus,
    GetStringStatus,
}

impl Op {
    pub const ALL: [Op; 30] = [
        Op::SetDebugLogging,
        Op::SetupExperiment,
        Op::EnterInitializationMode,
        Op::ExitInitializationMode,
        Op::Terminate,
        Op::Reset,
        Op::GetReal,
        Op::GetInteger,
        Op::GetBoolean,
        Op::GetString,
        Op::SetReal,
        Op::SetInteger,
        Op::SetBoolean,
        Op::SetString,
        Op::GetFMUstate,
        Op::SetFMUstate,
        Op::FreeFMUstate,
        Op::SerializedFMUstateSize,
        Op::SerializeFMUstate,
        Op::DeSerializeFMUstate,
        Op::GetDirectionalDerivative,
        Op::SetRealInputDerivatives,
        Op::GetRealOutputDerivatives,
        Op::DoStep,
        Op::CancelStep,
        Op::GetStatus,
        Op::GetRealStatus,
        Op::GetIntegerStatus,
        Op::GetBooleanStatus,
        Op::GetStringStatus,
    ];

    /// Whether the standard (plus the extensions) lets `self` be called in `p`.
    pub fn allowed_in(self, p: Phase) -> bool {
        use Phase::*;
        match self {
            // Administrative calls: anywhere but Fatal.
            Op::SetDebugLogging
            | Op::Reset
            | Op::GetFMUstate
            | Op::SetFMUstate
            | Op::FreeFMUstate
            | Op::SerializedFMUstateSize
            | Op::SerializeFMUstate
            | Op::DeSerializeFMUstate => p != Fatal,
            Op::SetupExperiment | Op::EnterInitializationMode => p == Instantiated,
            Op::ExitInitializationMode => p == Initialization,
            Op::Terminate | Op::DoStep => p == StepComplete,
            Op::GetReal | Op::GetInteger | Op::GetBoolean | Op::GetString => {
                matches!(
                    p,
                    Instantiated | Initialization | StepComplete | Terminated | Error
                )
            }
            Op::SetReal
            | Op::SetInteger
            | Op::SetBoolean
            | Op::SetString
            | Op::SetRealInputDerivatives => {
                matches!(p, Instantiated | Initialization | StepComplete)
            }
            Op::GetDirectionalDerivative => {
                matches!(p, Initialization | StepComplete | Terminated | Error)
            }
            Op::GetRealOutputDerivatives => matches!(p, StepComplete | Terminated | Error),
            Op::CancelStep => false,
            Op::GetStatus
            | Op::GetRealStatus
            | Op::GetIntegerStatus
            | Op::GetBooleanStatus
            | Op::GetStringStatus => matches!(p, StepComplete | Terminated),
        }
    }

    /// Functions that return fmi2Error even where they are allowed, with the arguments of
    /// [`super::harness::Harness::invoke`], for a model that supports FMU states
    /// (`get_set`, `canGetAndSetFMUstate`) or not. With support, `GetFMUstate` (into a new
    /// state) and `FreeFMUstate` (of a NULL state) succeed; the others are handed a NULL
    /// state or garbage bytes.
    pub fn never_succeeds(self, get_set: bool) -> bool {
        if get_set && matches!(self, Op::GetFMUstate | Op::FreeFMUstate) {
            return false;
        }
        matches!(
            self,
            Op::GetFMUstate
                | Op::SetFMUstate
                | Op::FreeFMUstate
                | Op::SerializedFMUstateSize
                | Op::SerializeFMUstate
                | Op::DeSerializeFMUstate
                | Op::GetDirectionalDerivative
                | Op::SetRealInputDerivatives
                | Op::GetRealOutputDerivatives
                | Op::CancelStep
        )
    }

    pub fn set_of(ty: ScalarType) -> Op {
        match ty {
            ScalarType::Real => Op::SetReal,
            ScalarType::Integer => Op::SetInteger,
            ScalarType::Boolean => Op::SetBoolean,
            ScalarType::String => Op::SetString,
        }
    }

    pub fn get_of(ty: ScalarType) -> Op {
        match ty {
            ScalarType::Real => Op::GetReal,
            ScalarType::Integer => Op::GetInteger,
            ScalarType::Boolean => Op::GetBoolean,
            ScalarType::String => Op::GetString,
        }
    }
}

/// Whether variable `v` may be set in phase `p` (FMI 2.0 CS footnotes on fmi2SetXXX).
pub fn may_set(v: &VariableSpec, p: Phase) -> bool {
    let before_steps = matches!(p, Phase::Instantiated | Phase::Initialization);
    let while_stepping = p == Phase::StepComplete;
    match v.causality {
        Causality::Input => {
            v.variability != Variability::Constant && (before_steps || while_stepping)
        }
        Causality::Parameter => match v.variability {
            Variability::Fixed => before_steps,
            Variability::Tunable => before_steps || while_stepping,
            _ => false,
        },
        _ => false,
    }
}

/// Tolerance the oracle grants for communication points (looser than any sane
/// implementation needs; the generator keeps invalid points far outside it).
pub fn time_close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9 * a.abs().max(b.abs()).max(1.0)
}

/// The oracle's view of one live instance.
#[derive(Debug, Clone, PartialEq)]
pub struct Oracle {
    pub phase: Phase,
    /// Experiment from the last good SetupExperiment (start, stop).
    pub pending: Option<(f64, Option<f64>)>,
    pub time: f64,
    pub stop: Option<f64>,
}

impl Default for Oracle {
    fn default() -> Self {
        Self::new()
    }
}

impl Oracle {
    pub fn new() -> Self {
        Self {
            phase: Phase::Instantiated,
            pending: None,
            time: 0.0,
            stop: None,
        }
    }

    /// Apply the effect of a successful call of `op` (with its step size, for DoStep).
    pub fn on_success(&mut self, op: Op, h: f64) {
        match op {
            Op::EnterInitializationMode => {
                let (start, stop) = self.pending.unwrap_or((0.0, None));
                self.time = start;
                self.stop = stop;
                self.phase = Phase::Initialization;
            }
            Op::ExitInitializationMode => self.phase = Phase::StepComplete,
            Op::Terminate => self.phase = Phase::Terminated,
            Op::Reset => *self = Oracle::new(),
            Op::DoStep => self.time += h,
            _ => {}
        }
    }

    /// Whether a step of `h` from the current time clearly passes the stop time.
    pub fn passes_stop(&self, h: f64) -> bool {
        self.stop
            .is_some_and(|s| self.time + h > s + 1e-9 * s.abs().max(1.0))
    }
}
