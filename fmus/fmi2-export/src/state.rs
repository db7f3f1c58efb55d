//! The FMI 2.0 Co-Simulation state machine as data: one table of allowed states per
//! function (FMI 2.0.x, §4.2.4, "state machine of calling sequence from master to slave").
//!
//! Every instance function first checks `Func::allowed().contains(state)`. A call in a
//! state the table does not list returns `fmi2Error` with a log line and **leaves the state
//! unchanged**: the call was refused before anything was touched, so the instance is as good
//! as before (the practice of the Reference-FMUs, whose `allowedState()` check does the
//! same). The standard lets an FMU enter its error state after any `fmi2Error`; refusing
//! without a transition is the more useful choice for a master that probes capabilities.
//!
//! Deliberate deviations from the standard's table (both are extensions, never refusals
//! of a call the standard allows):
//! - `fmi2Get*` is also allowed in `Instantiated`. The model holds every variable at its
//!   start value (or the value set since) from `instantiate` on, so the values are well
//!   defined, and importers do read start values this way.
//! - `fmi2FreeInstance` is also allowed in `Fatal`: the standard allows no call at all
//!   there, which would leak the instance.
//!
//! `StepInProgress`, `StepFailed` and `StepCanceled` are in the table so that it reads like
//! the standard, but this layer never enters them: `fmi2DoStep` is synchronous (never
//! returns `fmi2Pending`) and never returns `fmi2Discard`. A model error inside a step
//! returns `fmi2Error` and the instance goes to `Error`, as §4.2.4 prescribes for that
//! status. `StartAndEnd` is the state before `fmi2Instantiate` / after `fmi2FreeInstance`;
//! an instance object is never in it.

use crate::ffi::FMI2_CS_FUNCTION_NAMES;

/// A state of the FMI 2.0 Co-Simulation state machine.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[repr(u16)]
pub enum State {
    StartAndEnd = 1 << 0,
    Instantiated = 1 << 1,
    InitializationMode = 1 << 2,
    StepComplete = 1 << 3,
    StepInProgress = 1 << 4,
    StepFailed = 1 << 5,
    StepCanceled = 1 << 6,
    Terminated = 1 << 7,
    Error = 1 << 8,
    Fatal = 1 << 9,
}

impl State {
    pub const ALL: [State; 10] = [
        State::StartAndEnd,
        State::Instantiated,
        State::InitializationMode,
        State::StepComplete,
        State::StepInProgress,
        State::StepFailed,
        State::StepCanceled,
        State::Terminated,
        State::Error,
        State::Fatal,
    ];
}

/// A set of states, as a bitmask.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct StateMask(u16);

impl StateMask {
    pub const fn of(states: &[State]) -> Self {
        let mut bits = 0;
        let mut i = 0;
        while i < states.len() {
            bits |= states[i] as u16;
            i += 1;
        }
        Self(bits)
    }

    pub const fn contains(self, state: State) -> bool {
        self.0 & state as u16 != 0
    }

    /// The states of the mask, for log messages.
    pub fn states(self) -> Vec<State> {
        State::ALL
            .into_iter()
            .filter(|s| self.contains(*s))
            .collect()
    }
}

/// The 34 fmi2 functions (common + Co-Simulation), in the order of
/// [`FMI2_CS_FUNCTION_NAMES`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Func {
    GetTypesPlatform,
    GetVersion,
    SetDebugLogging,
    Instantiate,
    FreeInstance,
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

use State::*;

/// Every state but `StartAndEnd` and `Fatal`: where the standard allows the
/// "administrative" calls (SetDebugLogging, Reset, FMU-state functions).
const ANY_LIVE: StateMask = StateMask::of(&[
    Instantiated,
    InitializationMode,
    StepComplete,
    StepInProgress,
    StepFailed,
    StepCanceled,
    Terminated,
    Error,
]);
const NOT_IN_PROGRESS: StateMask = StateMask::of(&[
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    StepCanceled,
    Terminated,
    Error,
]);
const GET: StateMask = StateMask::of(&[
    Instantiated, // extension, see the module docs
    InitializationMode,
    StepComplete,
    StepFailed,
    StepCanceled,
    Terminated,
    Error,
]);
const SET: StateMask = StateMask::of(&[Instantiated, InitializationMode, StepComplete]);
const STATUS: StateMask = StateMask::of(&[StepComplete, StepInProgress, StepFailed, Terminated]);

impl Func {
    pub const ALL: [Func; 34] = [
        Func::GetTypesPlatform,
        Func::GetVersion,
        Func::SetDebugLogging,
        Func::Instantiate,
        Func::FreeInstance,
        Func::SetupExperiment,
        Func::EnterInitializationMode,
        Func::ExitInitializationMode,
        Func::Terminate,
        Func::Reset,
        Func::GetReal,
        Func::GetInteger,
        Func::GetBoolean,
        Func::GetString,
        Func::SetReal,
        Func::SetInteger,
        Func::SetBoolean,
        Func::SetString,
        Func::GetFMUstate,
        Func::SetFMUstate,
        Func::FreeFMUstate,
        Func::SerializedFMUstateSize,
        Func::SerializeFMUstate,
        Func::DeSerializeFMUstate,
        Func::GetDirectionalDerivative,
        Func::SetRealInputDerivatives,
        Func::GetRealOutputDerivatives,
        Func::DoStep,
        Func::CancelStep,
        Func::GetStatus,
        Func::GetRealStatus,
        Func::GetIntegerStatus,
        Func::GetBooleanStatus,
        Func::GetStringStatus,
    ];

    /// The C name, e.g. `"fmi2DoStep"`.
    pub const fn name(self) -> &'static str {
        FMI2_CS_FUNCTION_NAMES[self as usize]
    }

    /// The table: the states in which the function may be called.
    pub const fn allowed(self) -> StateMask {
        match self {
            Func::GetTypesPlatform | Func::GetVersion => StateMask::of(&State::ALL),
            Func::SetDebugLogging => ANY_LIVE,
            Func::Instantiate => StateMask::of(&[StartAndEnd]),
            Func::FreeInstance => StateMask::of(&[
                Instantiated,
                InitializationMode,
                StepComplete,
                StepFailed,
                StepCanceled,
                Terminated,
                Error,
                Fatal, // extension, see the module docs
            ]),
            Func::SetupExperiment | Func::EnterInitializationMode => StateMask::of(&[Instantiated]),
            Func::ExitInitializationMode => StateMask::of(&[InitializationMode]),
            Func::Terminate => StateMask::of(&[StepComplete, StepFailed]),
            Func::Reset => NOT_IN_PROGRESS,
            Func::GetReal | Func::GetInteger | Func::GetBoolean | Func::GetString => GET,
            Func::SetReal | Func::SetInteger | Func::SetBoolean | Func::SetString => SET,
            Func::GetFMUstate
            | Func::SetFMUstate
            | Func::FreeFMUstate
            | Func::SerializedFMUstateSize
            | Func::SerializeFMUstate
            | Func::DeSerializeFMUstate => NOT_IN_PROGRESS,
            Func::GetDirectionalDerivative => StateMask::of(&[
                InitializationMode,
                StepComplete,
                StepFailed,
                StepCanceled,
                Terminated,
                Error,
            ]),
            Func::SetRealInputDerivatives => SET,
            Func::GetRealOutputDerivatives => {
                StateMask::of(&[StepComplete, StepFailed, StepCanceled, Terminated, Error])
            }
            Func::DoStep => StateMask::of(&[StepComplete]),
            Func::CancelStep => StateMask::of(&[StepInProgress]),
            Func::GetStatus
            | Func::GetRealStatus
            | Func::GetIntegerStatus
            | Func::GetBooleanStatus
            | Func::GetStringStatus => STATUS,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn order_matches_the_names_table() {
        for (i, f) in Func::ALL.iter().enumerate() {
            assert_eq!(*f as usize, i);
            assert_eq!(f.name(), FMI2_CS_FUNCTION_NAMES[i]);
        }
    }

    #[test]
    fn fatal_allows_only_free_and_the_static_queries() {
        let allowed: Vec<_> = Func::ALL
            .into_iter()
            .filter(|f| f.allowed().contains(Fatal))
            .collect();
        assert_eq!(
            allowed,
            [Func::GetTypesPlatform, Func::GetVersion, Func::FreeInstance]
        );
    }

    #[test]
    fn do_step_only_in_step_complete() {
        assert_eq!(Func::DoStep.allowed().states(), [StepComplete]);
        assert!(!Func::Terminate.allowed().contains(Terminated));
        assert!(Func::Reset.allowed().contains(Error));
    }
}
