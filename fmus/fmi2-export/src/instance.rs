//! The instance behind an `fmi2Component`, and the one wrapper every instance entry uses.
//!
//! An `fmi2Component` is a `Box<Instance<M>>` turned into a raw pointer. The instance owns
//! copies of every string the importer passed (instance name, resource folder), the model,
//! the state of the state machine, the clock and the strings handed out by
//! `fmi2GetString`. What of it defines the instance's future (model, state, experiment,
//! clock) is what an FMU state saves ([`crate::fmu_state`]).
//!
//! Pointer checks: a null component returns fmi2Error (there is no logger to tell). The
//! first field is a magic number, checked on every entry and overwritten by
//! `fmi2FreeInstance`, so an obviously wrong pointer (another library's component, a
//! recently freed instance whose memory was not reused) is refused with fmi2Error instead
//! of being used. A dangling pointer in general cannot be detected: reading its header is
//! already undefined behaviour. It is the importer's duty not to pass one.
//!
//! Errors: inside the layer a call returns `Result<Success, Fail>`; [`call`] turns it into
//! an `fmi2Status` and the state transition:
//! - `Fail::Rejected` (bad argument, refused value, unsupported function): fmi2Error, log
//!   line, state unchanged;
//! - `Fail::Model(e)` (the model failed while advancing: setup, initialization, step,
//!   terminate, reset): fmi2Error and state `Error`, or fmi2Fatal and state `Fatal` when
//!   `e.fatal`;
//! - a panic: fmi2Fatal, state `Fatal`, log line with the panic message.

use std::ffi::CString;

use crate::clock::Clock;
use crate::ffi::{fmi2Component, fmi2Discard, fmi2Error, fmi2Fatal, fmi2OK, fmi2Status};
use crate::guard;
use crate::logging::Logger;
use crate::model::{Experiment, Fmi2Model, InstantiateContext, ModelError};
use crate::state::{Func, State};
use crate::values::VarIndex;

const MAGIC_LIVE: u64 = 0x464d_4932_5253_4c56; // "FMI2RSLV"
const MAGIC_FREED: u64 = 0x464d_4932_4652_4545; // "FMI2FREE"

/// Source of [`Instance::id`]: never reused within a process (an address could be).
static NEXT_ID: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(1);

/// Success statuses of an internal call.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Success {
    Ok,
    Discard,
}

/// Failure of an internal call (see the module docs for the mapping).
#[derive(Debug, Clone, PartialEq)]
pub enum Fail {
    Rejected(String),
    Model(ModelError),
}

impl From<ModelError> for Fail {
    fn from(e: ModelError) -> Self {
        Fail::Model(e)
    }
}

impl Fail {
    /// A model error from a value access: the value is refused (state unchanged) unless
    /// the model says it is fatal.
    pub fn refused(e: ModelError) -> Self {
        if e.fatal {
            Fail::Model(e)
        } else {
            Fail::Rejected(e.message)
        }
    }
}

pub type CallResult = Result<Success, Fail>;

pub fn rejected<T>(message: impl Into<String>) -> Result<T, Fail> {
    Err(Fail::Rejected(message.into()))
}

/// One FMU instance.
#[repr(C)]
pub struct Instance<M: Fmi2Model> {
    magic: u64,
    /// Unique in the process; an FMU state records the id of the instance that made it
    /// (see [`crate::fmu_state`]).
    pub id: u64,
    pub state: State,
    /// `None` only after a failed `fmi2Reset`.
    pub model: Option<M>,
    pub context: InstantiateContext,
    pub log: Logger,
    pub vars: VarIndex,
    /// Set by `fmi2SetupExperiment`; handed to the model at `fmi2EnterInitializationMode`.
    pub experiment: Option<Experiment>,
    pub clock: Clock,
    /// Strings returned by the last `fmi2GetString`, valid until the next one (or
    /// `fmi2Reset` / `fmi2FreeInstance`).
    pub strings: Vec<CString>,
}

impl<M: Fmi2Model> Instance<M> {
    pub fn new(model: M, context: InstantiateContext, log: Logger, vars: VarIndex) -> Self {
        Self {
            magic: MAGIC_LIVE,
            id: NEXT_ID.fetch_add(1, std::sync::atomic::Ordering::Relaxed),
            state: State::Instantiated,
            model: Some(model),
            context,
            log,
            vars,
            experiment: None,
            clock: Clock::new(0.0, None),
            strings: Vec::new(),
        }
    }

    /// # Safety
    /// `c` is null or a pointer returned by `fmi2Instantiate` of this model type.
    pub unsafe fn from_ptr<'a>(c: fmi2Component) -> Option<&'a mut Self> {
        let p = c as *mut Self;
        if p.is_null() || !p.is_aligned() {
            return None;
        }
        // SAFETY: per the contract above; the magic number catches obvious garbage.
        let inst = unsafe { &mut *p };
        (inst.magic == MAGIC_LIVE).then_some(inst)
    }

    /// Mark as freed (called just before the box is dropped).
    pub fn retire(&mut self) {
        self.magic = MAGIC_FREED;
    }

    pub fn model(&mut self) -> Result<&mut M, Fail> {
        self.model
            .as_mut()
            .ok_or_else(|| Fail::Rejected("no model: the last fmi2Reset failed".into()))
    }

    /// Log the failure of `func` and apply its state transition.
    fn fail(&mut self, func: Func, fail: Fail) -> fmi2Status {
        match fail {
            Fail::Rejected(msg) => {
                self.log.error(&format!("{}: {msg}", func.name()));
                fmi2Error
            }
            Fail::Model(e) if e.fatal => {
                self.state = State::Fatal;
                self.log.fatal(&format!("{}: {}", func.name(), e.message));
                fmi2Fatal
            }
            Fail::Model(e) => {
                self.state = State::Error;
                self.log.error(&format!("{}: {}", func.name(), e.message));
                fmi2Error
            }
        }
    }
}

/// The wrapper of every entry that takes an `fmi2Component` (all but the static queries,
/// `fmi2Instantiate` and `fmi2FreeInstance`): pointer check, state check, panic guard,
/// `Result` → `fmi2Status`.
///
/// # Safety
/// `c` is null or a component of this model type that has not been freed.
pub unsafe fn call<M: Fmi2Model>(
    c: fmi2Component,
    func: Func,
    body: impl FnOnce(&mut Instance<M>) -> CallResult,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    let Some(inst) = (unsafe { Instance::<M>::from_ptr(c) }) else {
        return fmi2Error;
    };
    let outcome = guard::catch(|| {
        if !func.allowed().contains(inst.state) {
            let msg = format!(
                "not allowed in state {:?} (allowed in {:?})",
                inst.state,
                func.allowed().states()
            );
            return inst.fail(func, Fail::Rejected(msg));
        }
        inst.log
            .trace(|| format!("{} in state {:?}", func.name(), inst.state));
        match body(inst) {
            Ok(Success::Ok) => fmi2OK,
            Ok(Success::Discard) => fmi2Discard,
            Err(fail) => inst.fail(func, fail),
        }
    });
    outcome.unwrap_or_else(|panic| {
        inst.state = State::Fatal;
        inst.log
            .fatal(&format!("{}: the model panicked: {panic}", func.name()));
        fmi2Fatal
    })
}
