//! `fmi2DoStep`, `fmi2CancelStep` and the `fmi2Get*Status` family.
//!
//! `fmi2DoStep` checks the request with [`crate::clock::Clock::check`] (a refused request
//! is fmi2Error with the state unchanged: nothing was computed), then calls
//! `model.do_step(time, h)` with the clock's time. On success the clock advances; on a
//! model error the clock does not advance, the call returns fmi2Error and the instance goes
//! to `Error` (fmi2Fatal / `Fatal` for a fatal error or a panic).
//! `noSetFMUStatePriorToCurrentPoint` is irrelevant without FMU-state support and ignored.
//!
//! Steps are synchronous, so `fmi2CancelStep` is never allowed (its only state,
//! `StepInProgress`, is never entered) and returns fmi2Error.
//!
//! Status queries (allowed in StepComplete, StepFailed, Terminated):
//!
//! | function / kind                            | result                                  |
//! |--------------------------------------------|-----------------------------------------|
//! | `fmi2GetRealStatus(fmi2LastSuccessfulTime)`| fmi2OK, end time of the last good step  |
//! | `fmi2GetBooleanStatus(fmi2Terminated)`     | fmi2OK, `fmi2False` (the slave never asks to stop) |
//! | `fmi2GetStatus(fmi2DoStepStatus)`          | fmi2Discard (no asynchronous step)      |
//! | `fmi2GetStringStatus(fmi2PendingStatus)`   | fmi2Discard (no asynchronous step)      |
//! | any other valid kind for a function        | fmi2Discard ("status not available", §4.2.3) |
//! | a kind outside `fmi2StatusKind`, or a null `value` | fmi2Error                       |

use crate::ffi::*;
use crate::instance::{call, rejected, Fail, Instance, Success};
use crate::model::Fmi2Model;
use crate::state::Func;

/// `fmi2DoStep`.
///
/// # Safety
/// See [`crate::abi`].
pub unsafe fn do_step<M: Fmi2Model>(
    c: fmi2Component,
    current_communication_point: fmi2Real,
    communication_step_size: fmi2Real,
    _no_set_fmu_state_prior_to_current_point: fmi2Boolean,
) -> fmi2Status {
    let (t, h) = (current_communication_point, communication_step_size);
    unsafe {
        call::<M>(c, Func::DoStep, |inst| {
            inst.clock.check(t, h).map_err(Fail::Rejected)?;
            let now = inst.clock.time();
            inst.model()?.do_step(now, h)?;
            inst.clock.advance(h);
            Ok(Success::Ok)
        })
    }
}

/// `fmi2CancelStep`: always refused (see the module docs).
///
/// # Safety
/// See [`crate::abi`].
pub unsafe fn cancel_step<M: Fmi2Model>(c: fmi2Component) -> fmi2Status {
    unsafe { call::<M>(c, Func::CancelStep, |_| rejected("steps are synchronous")) }
}

fn check_kind(kind: fmi2StatusKind) -> Result<(), Fail> {
    if (fmi2DoStepStatus..=fmi2Terminated).contains(&kind) {
        Ok(())
    } else {
        rejected(format!("{kind} is not an fmi2StatusKind"))
    }
}

/// Shared body: check the kind and the out pointer, then `answer` (None → fmi2Discard).
unsafe fn status<M: Fmi2Model, T>(
    c: fmi2Component,
    func: Func,
    kind: fmi2StatusKind,
    value: *mut T,
    answer: impl FnOnce(&Instance<M>, fmi2StatusKind) -> Option<T>,
) -> fmi2Status {
    unsafe {
        call::<M>(c, func, |inst| {
            check_kind(kind)?;
            if value.is_null() {
                return rejected("value is NULL");
            }
            match answer(inst, kind) {
                Some(v) => {
                    *value = v;
                    Ok(Success::Ok)
                }
                None => Ok(Success::Discard),
            }
        })
    }
}

/// `fmi2GetStatus`.
///
/// # Safety
/// See [`crate::abi`].
pub unsafe fn get_status<M: Fmi2Model>(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Status,
) -> fmi2Status {
    unsafe { status::<M, _>(c, Func::GetStatus, s, value, |_, _| None) }
}

/// `fmi2GetRealStatus`.
///
/// # Safety
/// See [`crate::abi`].
pub unsafe fn get_real_status<M: Fmi2Model>(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    unsafe {
        status::<M, _>(c, Func::GetRealStatus, s, value, |inst, kind| {
            (kind == fmi2LastSuccessfulTime).then(|| inst.clock.time())
        })
    }
}

/// `fmi2GetIntegerStatus`.
///
/// # Safety
/// See [`crate::abi`].
pub unsafe fn get_integer_status<M: Fmi2Model>(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Integer,
) -> fmi2Status {
    unsafe { status::<M, _>(c, Func::GetIntegerStatus, s, value, |_, _| None) }
}

/// `fmi2GetBooleanStatus`.
///
/// # Safety
/// See [`crate::abi`].
pub unsafe fn get_boolean_status<M: Fmi2Model>(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    unsafe {
        status::<M, _>(c, Func::GetBooleanStatus, s, value, |_, kind| {
            (kind == fmi2Terminated).then_some(fmi2False)
        })
    }
}

/// `fmi2GetStringStatus`.
///
/// # Safety
/// See [`crate::abi`].
pub unsafe fn get_string_status<M: Fmi2Model>(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2String,
) -> fmi2Status {
    unsafe { status::<M, _>(c, Func::GetStringStatus, s, value, |_, _| None) }
}
