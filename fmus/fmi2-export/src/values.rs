//! `fmi2Get*` / `fmi2Set*`: value-reference lookup, the set rules and the value checks.
//!
//! Lookup: value references are per type (FMI 2.0 §2.2.7), so the index is keyed by
//! `(ScalarType, vr)`. It is built once per instance from [`Fmi2Model::VARIABLES`]; a table
//! with a duplicate `(type, vr)` makes `fmi2Instantiate` fail. An unknown vr, or a vr that
//! only exists for another type, is refused with fmi2Error.
//!
//! Set rules (FMI 2.0 CS, §4.2.4 table, footnotes on fmi2SetXXX), checked after the state
//! table has allowed `fmi2Set*` at all (Instantiated, InitializationMode, StepComplete):
//!
//! | causality / variability           | Instantiated | InitializationMode | StepComplete |
//! |-----------------------------------|:------------:|:------------------:|:------------:|
//! | parameter, fixed                  | yes          | yes                | no           |
//! | parameter, tunable                | yes          | yes                | yes          |
//! | input (not constant)              | yes          | yes                | yes          |
//! | output, local, calculatedParameter, independent, any constant | no | no | no |
//!
//! Value checks: a Real must be finite; Reals and Integers must lie inside `[min, max]`
//! when the table declares bounds; a String must be a non-null UTF-8 C string. A Boolean is
//! `false` for `fmi2False` (0) and `true` for any other value (C truthiness).
//!
//! Atomicity: every reference and value of a call is checked **before** the model sees the
//! first one, so a refused call changes nothing. A model error in the middle of a set (the
//! model refuses a value the table allows) leaves the earlier values of that call applied.
//!
//! Array pointers: `vr` and `value` may be null when `nvr == 0` (the call is then OK); with
//! `nvr > 0` a null array is refused.

use std::collections::HashMap;
use std::ffi::CStr;

use crate::ffi::fmi2String;
use crate::instance::{rejected, CallResult, Fail, Instance, Success};
use crate::model::{
    Causality, Fmi2Model, ModelResult, ScalarType, ValueRef, Variability, VariableSpec,
};
use crate::state::State;

/// `(type, vr)` → row of the variable table.
#[derive(Debug, Clone)]
pub struct VarIndex {
    map: HashMap<(ScalarType, ValueRef), &'static VariableSpec>,
}

impl VarIndex {
    pub fn build(table: &'static [VariableSpec]) -> Result<Self, String> {
        let mut map = HashMap::with_capacity(table.len());
        for v in table {
            if let Some(prev) = map.insert((v.scalar_type, v.value_reference), v) {
                return Err(format!(
                    "the variable table gives {:?} value reference {} to both '{}' and '{}'",
                    v.scalar_type, v.value_reference, prev.name, v.name
                ));
            }
        }
        Ok(Self { map })
    }

    /// The row for `(ty, vr)`, or a message saying why there is none.
    pub fn lookup(&self, ty: ScalarType, vr: ValueRef) -> Result<&'static VariableSpec, Fail> {
        if let Some(v) = self.map.get(&(ty, vr)) {
            return Ok(v);
        }
        let other: Vec<String> = [
            ScalarType::Real,
            ScalarType::Integer,
            ScalarType::Boolean,
            ScalarType::String,
        ]
        .into_iter()
        .filter_map(|t| {
            self.map
                .get(&(t, vr))
                .map(|v| format!("{t:?} '{}'", v.name))
        })
        .collect();
        if other.is_empty() {
            rejected(format!("unknown {ty:?} value reference {vr}"))
        } else {
            rejected(format!(
                "value reference {vr} is not a {ty:?} variable (it is {})",
                other.join(", ")
            ))
        }
    }
}

/// Whether `v` may be set in `state` (the table of the module docs).
pub fn check_settable(v: &VariableSpec, state: State) -> Result<(), Fail> {
    let ok = match (v.causality, v.variability) {
        (_, Variability::Constant) => false,
        (Causality::Parameter, Variability::Fixed) => {
            matches!(state, State::Instantiated | State::InitializationMode)
        }
        (Causality::Parameter, Variability::Tunable) | (Causality::Input, _) => matches!(
            state,
            State::Instantiated | State::InitializationMode | State::StepComplete
        ),
        _ => false,
    };
    if ok {
        Ok(())
    } else {
        rejected(format!(
            "'{}' ({:?}, {:?}) may not be set in state {:?}",
            v.name, v.causality, v.variability, state
        ))
    }
}

/// Finite and inside the declared bounds (Real and Integer values, as `f64`).
pub fn check_number(v: &VariableSpec, x: f64) -> Result<(), Fail> {
    if !x.is_finite() {
        return rejected(format!("'{}': {x} is not a finite number", v.name));
    }
    if let Some(min) = v.min {
        if x < min {
            return rejected(format!("'{}': {x} is below its min {min}", v.name));
        }
    }
    if let Some(max) = v.max {
        if x > max {
            return rejected(format!("'{}': {x} is above its max {max}", v.name));
        }
    }
    Ok(())
}

/// A C array as a slice; null is allowed only for `n == 0`.
///
/// # Safety
/// A non-null `p` points to `n` valid elements.
pub unsafe fn slice<'a, T>(p: *const T, n: usize, what: &str) -> Result<&'a [T], Fail> {
    if n == 0 {
        Ok(&[])
    } else if p.is_null() {
        rejected(format!("{what} is NULL with nvr = {n}"))
    } else {
        // SAFETY: caller's contract.
        Ok(unsafe { std::slice::from_raw_parts(p, n) })
    }
}

/// Mutable variant of [`slice()`].
///
/// # Safety
/// A non-null `p` points to `n` writable elements.
pub unsafe fn slice_mut<'a, T>(p: *mut T, n: usize, what: &str) -> Result<&'a mut [T], Fail> {
    if n == 0 {
        Ok(&mut [])
    } else if p.is_null() {
        rejected(format!("{what} is NULL with nvr = {n}"))
    } else {
        // SAFETY: caller's contract.
        Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
    }
}

/// Check every `(vr, value)` pair, then hand them to the model with `apply`.
pub fn set<M: Fmi2Model, T: Copy>(
    inst: &mut Instance<M>,
    ty: ScalarType,
    vrs: &[ValueRef],
    values: &[T],
    check: impl Fn(&VariableSpec, T) -> Result<(), Fail>,
    mut apply: impl FnMut(&mut M, ValueRef, T) -> ModelResult<()>,
) -> CallResult {
    for (&vr, &x) in vrs.iter().zip(values) {
        let v = inst.vars.lookup(ty, vr)?;
        check_settable(v, inst.state)?;
        check(v, x)?;
    }
    let model = inst.model()?;
    for (&vr, &x) in vrs.iter().zip(values) {
        apply(model, vr, x).map_err(Fail::refused)?;
    }
    Ok(Success::Ok)
}

/// Look up every vr, then read each value with `read` into `out`.
pub fn get<M: Fmi2Model, T>(
    inst: &mut Instance<M>,
    ty: ScalarType,
    vrs: &[ValueRef],
    out: &mut [T],
    read: impl Fn(&M, ValueRef) -> ModelResult<T>,
) -> CallResult {
    for &vr in vrs {
        inst.vars.lookup(ty, vr)?;
    }
    let model = inst.model()?;
    for (&vr, slot) in vrs.iter().zip(out.iter_mut()) {
        *slot = read(model, vr).map_err(Fail::refused)?;
    }
    Ok(Success::Ok)
}

/// `fmi2GetString`: the returned pointers stay valid until the next `fmi2GetString` on
/// the instance (they point into `inst.strings`).
pub fn get_strings<M: Fmi2Model>(
    inst: &mut Instance<M>,
    vrs: &[ValueRef],
    out: &mut [fmi2String],
) -> CallResult {
    for &vr in vrs {
        inst.vars.lookup(ScalarType::String, vr)?;
    }
    let mut strings = Vec::with_capacity(vrs.len());
    {
        let model = inst.model()?;
        for &vr in vrs {
            let s = model.get_string(vr).map_err(Fail::refused)?;
            strings.push(crate::logging::to_c_string(s));
        }
    }
    inst.strings = strings;
    for (slot, s) in out.iter_mut().zip(&inst.strings) {
        *slot = s.as_ptr();
    }
    Ok(Success::Ok)
}

/// Borrow C strings as `&str`, refusing null pointers and invalid UTF-8.
///
/// # Safety
/// Every non-null pointer is a NUL-terminated string that outlives the call.
pub unsafe fn c_strs<'a>(ptrs: &[fmi2String]) -> Result<Vec<&'a str>, Fail> {
    ptrs.iter()
        .enumerate()
        .map(|(i, &p)| {
            if p.is_null() {
                return rejected(format!("value[{i}] is NULL"));
            }
            // SAFETY: caller's contract.
            unsafe { CStr::from_ptr(p) }
                .to_str()
                .or_else(|_| rejected(format!("value[{i}] is not UTF-8")))
        })
        .collect()
}
