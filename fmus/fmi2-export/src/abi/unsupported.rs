//! Functions behind capability flags this layer declares `false`
//! (`canSerializeFMUstate`, `providesDirectionalDerivative`,
//! `canInterpolateInputs`, `maxOutputDerivativeOrder = 0`); FMU-state get/set/free are in
//! [`crate::fmu_state`]. They exist, because importers
//! resolve all 34 symbols, and return fmi2Error with a log line ("not supported"), state
//! unchanged. The state table is still checked first, so the log line says which of the
//! two reasons applies.

use crate::ffi::*;
use crate::instance::{call, rejected};
use crate::model::Fmi2Model;
use crate::state::Func;

unsafe fn refuse<M: Fmi2Model>(c: fmi2Component, func: Func, flag: &str) -> fmi2Status {
    unsafe {
        call::<M>(c, func, |_| {
            rejected(format!("not supported ({flag} is false)"))
        })
    }
}

/// `fmi2SerializedFMUstateSize`.
///
/// # Safety
/// See [`crate::abi`].
pub unsafe fn serialized_fmu_state_size<M: Fmi2Model>(
    c: fmi2Component,
    _s: fmi2FMUstate,
    _size: *mut usize,
) -> fmi2Status {
    unsafe { refuse::<M>(c, Func::SerializedFMUstateSize, "canSerializeFMUstate") }
}

/// `fmi2SerializeFMUstate`.
///
/// # Safety
/// See [`crate::abi`].
pub unsafe fn serialize_fmu_state<M: Fmi2Model>(
    c: fmi2Component,
    _s: fmi2FMUstate,
    _bytes: *mut fmi2Byte,
    _size: usize,
) -> fmi2Status {
    unsafe { refuse::<M>(c, Func::SerializeFMUstate, "canSerializeFMUstate") }
}

/// `fmi2DeSerializeFMUstate`.
///
/// # Safety
/// See [`crate::abi`].
pub unsafe fn de_serialize_fmu_state<M: Fmi2Model>(
    c: fmi2Component,
    _bytes: *const fmi2Byte,
    _size: usize,
    _s: *mut fmi2FMUstate,
) -> fmi2Status {
    unsafe { refuse::<M>(c, Func::DeSerializeFMUstate, "canSerializeFMUstate") }
}

/// `fmi2GetDirectionalDerivative`.
///
/// # Safety
/// See [`crate::abi`].
pub unsafe fn get_directional_derivative<M: Fmi2Model>(
    c: fmi2Component,
    _unknown: *const fmi2ValueReference,
    _n_unknown: usize,
    _known: *const fmi2ValueReference,
    _n_known: usize,
    _dv_known: *const fmi2Real,
    _dv_unknown: *mut fmi2Real,
) -> fmi2Status {
    unsafe {
        refuse::<M>(
            c,
            Func::GetDirectionalDerivative,
            "providesDirectionalDerivative",
        )
    }
}

/// `fmi2SetRealInputDerivatives`.
///
/// # Safety
/// See [`crate::abi`].
pub unsafe fn set_real_input_derivatives<M: Fmi2Model>(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *const fmi2Real,
) -> fmi2Status {
    unsafe { refuse::<M>(c, Func::SetRealInputDerivatives, "canInterpolateInputs") }
}

/// `fmi2GetRealOutputDerivatives`.
///
/// # Safety
/// See [`crate::abi`].
pub unsafe fn get_real_output_derivatives<M: Fmi2Model>(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *mut fmi2Real,
) -> fmi2Status {
    unsafe {
        refuse::<M>(
            c,
            Func::GetRealOutputDerivatives,
            "maxOutputDerivativeOrder > 0",
        )
    }
}
