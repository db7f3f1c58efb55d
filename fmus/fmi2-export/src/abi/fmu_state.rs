//! `fmi2GetFMUstate`, `fmi2SetFMUstate`, `fmi2FreeFMUstate`: the rules and checks are in
//! [`crate::fmu_state`].

use crate::ffi::*;
use crate::fmu_state::{self, Saved};
use crate::instance::{call, rejected, Success};
use crate::model::Fmi2Model;
use crate::state::Func;

/// `fmi2GetFMUstate`.
///
/// # Safety
/// See [`crate::abi`]; a non-null `*s` is null, or a state of this FMU.
pub unsafe fn get_fmu_state<M: Fmi2Model>(c: fmi2Component, s: *mut fmi2FMUstate) -> fmi2Status {
    unsafe {
        call::<M>(c, Func::GetFMUstate, |inst| {
            let ops = fmu_state::ops::<M>()?;
            if s.is_null() {
                return rejected("the FMUstate pointer is NULL");
            }
            let Some(model) = inst.model.as_ref() else {
                return rejected("no model: the last fmi2Reset failed");
            };
            if (*s).is_null() {
                let saved = Saved::new(
                    inst.id,
                    inst.state,
                    inst.experiment,
                    inst.clock.clone(),
                    (ops.snapshot)(model),
                );
                *s = fmu_state::boxed(saved);
            } else {
                let saved = fmu_state::checked::<M>(inst, *s)?;
                (ops.restore)(&mut saved.model, model);
                saved.state = inst.state;
                saved.experiment = inst.experiment;
                saved.clock.clone_from(&inst.clock);
            }
            Ok(Success::Ok)
        })
    }
}

/// `fmi2SetFMUstate`.
///
/// # Safety
/// See [`crate::abi`]; `s` is null or a state of this FMU.
pub unsafe fn set_fmu_state<M: Fmi2Model>(c: fmi2Component, s: fmi2FMUstate) -> fmi2Status {
    unsafe {
        call::<M>(c, Func::SetFMUstate, |inst| {
            let ops = fmu_state::ops::<M>()?;
            let saved = fmu_state::checked::<M>(inst, s)?;
            match inst.model.as_mut() {
                Some(model) => (ops.restore)(model, &saved.model),
                None => inst.model = Some((ops.snapshot)(&saved.model)),
            }
            inst.state = saved.state;
            inst.experiment = saved.experiment;
            inst.clock.clone_from(&saved.clock);
            Ok(Success::Ok)
        })
    }
}

/// `fmi2FreeFMUstate`.
///
/// # Safety
/// See [`crate::abi`]; a non-null `*s` is null or a state of this FMU.
pub unsafe fn free_fmu_state<M: Fmi2Model>(c: fmi2Component, s: *mut fmi2FMUstate) -> fmi2Status {
    unsafe {
        call::<M>(c, Func::FreeFMUstate, |inst| {
            fmu_state::ops::<M>()?;
            if s.is_null() {
                return rejected("the FMUstate pointer is NULL");
            }
            if (*s).is_null() {
                return Ok(Success::Ok);
            }
            let saved = fmu_state::checked::<M>(inst, *s)?;
            fmu_state::free(saved);
            *s = std::ptr::null_mut();
            Ok(Success::Ok)
        })
    }
}
