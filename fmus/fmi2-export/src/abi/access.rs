//! `fmi2Get{Real,Integer,Boolean,String}` and `fmi2Set{Real,Integer,Boolean,String}`:
//! pointer → slice conversion, then the checks and dispatch of [`crate::values`].

use crate::ffi::*;
use crate::instance::call;
use crate::model::{Fmi2Model, ScalarType};
use crate::state::Func;
use crate::values::{self, c_strs, check_number, slice, slice_mut};

/// `fmi2GetReal`.
///
/// # Safety
/// See [`crate::abi`].
pub unsafe fn get_real<M: Fmi2Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    unsafe {
        call::<M>(c, Func::GetReal, |inst| {
            let (vrs, out) = (slice(vr, nvr, "vr")?, slice_mut(value, nvr, "value")?);
            values::get(inst, ScalarType::Real, vrs, out, |m, r| m.get_real(r))
        })
    }
}

/// `fmi2GetInteger`.
///
/// # Safety
/// See [`crate::abi`].
pub unsafe fn get_integer<M: Fmi2Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    unsafe {
        call::<M>(c, Func::GetInteger, |inst| {
            let (vrs, out) = (slice(vr, nvr, "vr")?, slice_mut(value, nvr, "value")?);
            values::get(inst, ScalarType::Integer, vrs, out, |m, r| m.get_integer(r))
        })
    }
}

/// `fmi2GetBoolean`.
///
/// # Safety
/// See [`crate::abi`].
pub unsafe fn get_boolean<M: Fmi2Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    unsafe {
        call::<M>(c, Func::GetBoolean, |inst| {
            let (vrs, out) = (slice(vr, nvr, "vr")?, slice_mut(value, nvr, "value")?);
            values::get(inst, ScalarType::Boolean, vrs, out, |m, r| {
                m.get_boolean(r)
                    .map(|b| if b { fmi2True } else { fmi2False })
            })
        })
    }
}

/// `fmi2GetString`: the strings stay valid until the next `fmi2GetString` on `c`.
///
/// # Safety
/// See [`crate::abi`].
pub unsafe fn get_string<M: Fmi2Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    unsafe {
        call::<M>(c, Func::GetString, |inst| {
            let (vrs, out) = (slice(vr, nvr, "vr")?, slice_mut(value, nvr, "value")?);
            values::get_strings(inst, vrs, out)
        })
    }
}

/// `fmi2SetReal`.
///
/// # Safety
/// See [`crate::abi`].
pub unsafe fn set_real<M: Fmi2Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    unsafe {
        call::<M>(c, Func::SetReal, |inst| {
            let (vrs, vals) = (slice(vr, nvr, "vr")?, slice(value, nvr, "value")?);
            values::set(
                inst,
                ScalarType::Real,
                vrs,
                vals,
                check_number,
                |m, r, x| m.set_real(r, x),
            )
        })
    }
}

/// `fmi2SetInteger`.
///
/// # Safety
/// See [`crate::abi`].
pub unsafe fn set_integer<M: Fmi2Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    unsafe {
        call::<M>(c, Func::SetInteger, |inst| {
            let (vrs, vals) = (slice(vr, nvr, "vr")?, slice(value, nvr, "value")?);
            let check = |v: &_, x: fmi2Integer| check_number(v, f64::from(x));
            values::set(inst, ScalarType::Integer, vrs, vals, check, |m, r, x| {
                m.set_integer(r, x)
            })
        })
    }
}

/// `fmi2SetBoolean`: any non-zero value is `true`.
///
/// # Safety
/// See [`crate::abi`].
pub unsafe fn set_boolean<M: Fmi2Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    unsafe {
        call::<M>(c, Func::SetBoolean, |inst| {
            let (vrs, vals) = (slice(vr, nvr, "vr")?, slice(value, nvr, "value")?);
            let check = |_: &_, _: fmi2Boolean| Ok(());
            values::set(inst, ScalarType::Boolean, vrs, vals, check, |m, r, x| {
                m.set_boolean(r, x != fmi2False)
            })
        })
    }
}

/// `fmi2SetString`: null elements and non-UTF-8 strings are refused.
///
/// # Safety
/// See [`crate::abi`].
pub unsafe fn set_string<M: Fmi2Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    unsafe {
        call::<M>(c, Func::SetString, |inst| {
            let (vrs, ptrs) = (slice(vr, nvr, "vr")?, slice(value, nvr, "value")?);
            let strs = c_strs(ptrs)?;
            let check = |_: &_, _: &str| Ok(());
            values::set(inst, ScalarType::String, vrs, &strs, check, |m, r, x| {
                m.set_string(r, x)
            })
        })
    }
}
