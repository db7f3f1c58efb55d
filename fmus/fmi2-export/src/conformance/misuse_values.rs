//! Misuse checks of `fmi2Get*` / `fmi2Set*`: causality and variability rules per phase,
//! unknown and wrong-type value references, null arrays, non-finite and out-of-bounds
//! values, and the lifetime of strings from `fmi2GetString`.

use std::ffi::CStr;
use std::ptr::{null, null_mut};

use super::harness::{start_value, Value};
use super::misuse::{get_all, Checker};
use super::oracle::{may_set, Phase};
use crate::ffi::*;
use crate::model::{Fmi2Model, ScalarType, ValueRef, VariableSpec};

const TYPES: [ScalarType; 4] = [
    ScalarType::Real,
    ScalarType::Integer,
    ScalarType::Boolean,
    ScalarType::String,
];

/// Values outside what `v` accepts (non-finite, beyond bounds).
fn bad_values(v: &VariableSpec) -> Vec<(String, Value)> {
    let mut out = Vec::new();
    match v.scalar_type {
        ScalarType::Real => {
            for x in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
                out.push((format!("{x}"), Value::Real(x)));
            }
            if let Some(min) = v.min {
                let x = min - min.abs().max(1.0) * 1e-3;
                if x < min && x.is_finite() {
                    out.push((format!("{x} < min {min}"), Value::Real(x)));
                }
            }
            if let Some(max) = v.max {
                let x = max + max.abs().max(1.0) * 1e-3;
                if x > max && x.is_finite() {
                    out.push((format!("{x} > max {max}"), Value::Real(x)));
                }
            }
        }
        ScalarType::Integer => {
            if let Some(min) = v.min.filter(|m| *m > f64::from(i32::MIN)) {
                let x = (min.ceil() as i32) - 1;
                out.push((format!("{x} < min {min}"), Value::Integer(x)));
            }
            if let Some(max) = v.max.filter(|m| *m < f64::from(i32::MAX)) {
                let x = (max.floor() as i32) + 1;
                out.push((format!("{x} > max {max}"), Value::Integer(x)));
            }
        }
        ScalarType::String => out.push(("NULL".into(), Value::Str(None))),
        ScalarType::Boolean => {}
    }
    out
}

pub(super) fn values_in<M: Fmi2Model>(ck: &mut Checker<M>, phase: Phase) {
    let h = ck.h;
    let c = ck.instance_in(phase, 0.0, None);
    // Causality/variability rules, with start values (valid as values).
    for v in h.vars() {
        let what = format!(
            "set '{}' ({:?}, {:?}) in {phase:?}",
            v.name, v.causality, v.variability
        );
        let set = || h.set(c, v.scalar_type, &[v.value_reference], &[start_value(v)]);
        if may_set(v, phase) {
            ck.ok(&what, set());
            for (desc, bad) in bad_values(v) {
                let what = format!("set '{}' = {desc} in {phase:?}", v.name);
                ck.error(&what, || {
                    h.set(c, v.scalar_type, &[v.value_reference], &[bad])
                });
                // One bad element spoils the whole call.
                let what = format!(
                    "set ['{}' good, '{}' = {desc}] in {phase:?}",
                    v.name, v.name
                );
                let pair = [start_value(v), bad_values(v).remove(0).1];
                let vrs = [v.value_reference; 2];
                ck.error(&what, || h.set(c, v.scalar_type, &vrs, &pair));
            }
        } else {
            ck.error(&what, set);
        }
    }
    let unknown = h.unknown_vr();
    for ty in TYPES {
        let value = match ty {
            ScalarType::Real => Value::Real(0.0),
            ScalarType::Integer => Value::Integer(0),
            ScalarType::Boolean => Value::Boolean(0),
            ScalarType::String => Value::Str(Some(Default::default())),
        };
        for vr in [unknown, u32::MAX] {
            ck.error(&format!("set unknown {ty:?} vr {vr} in {phase:?}"), || {
                h.set(c, ty, &[vr], std::slice::from_ref(&value))
            });
            ck.error(&format!("get unknown {ty:?} vr {vr} in {phase:?}"), || {
                h.get(c, ty, &[vr])
            });
        }
        if let Some(vr) = h.wrong_type_vr(ty) {
            ck.error(
                &format!("set {ty:?} with a vr {vr} of another type in {phase:?}"),
                || h.set(c, ty, &[vr], std::slice::from_ref(&value)),
            );
            ck.error(
                &format!("get {ty:?} with a vr {vr} of another type in {phase:?}"),
                || h.get(c, ty, &[vr]),
            );
        }
        null_arrays(ck, c, ty, phase);
    }
    get_all(ck, c, &format!("in {phase:?}"));
    string_lifetime(ck, c);
    ck.h.free(c);
}

/// Null `vr` / `value` with nvr = 1 → Error; nvr = 0 with both null → OK.
fn null_arrays<M: Fmi2Model>(ck: &mut Checker<M>, c: fmi2Component, ty: ScalarType, phase: Phase) {
    let f = ck.h.f;
    let some =
        ck.h.vars()
            .iter()
            .find(|v| v.scalar_type == ty)
            .map(|v| v.value_reference)
            .unwrap_or(0);
    let vr = [some];
    let (mut real, mut int, mut string) = ([0.0f64], [0i32], [c"".as_ptr()]);
    let (rp, ip, sp) = (real.as_mut_ptr(), int.as_mut_ptr(), string.as_mut_ptr());
    // Null-or-buffer pointers; the buffers above outlive every call below.
    let pick = |null_val: bool| -> (*mut f64, *mut i32, *mut fmi2String) {
        if null_val {
            (null_mut(), null_mut(), null_mut())
        } else {
            (rp, ip, sp)
        }
    };
    // SAFETY: the arrays passed are either null or of length 1; the FMU must not touch
    // a null array.
    let set = |vr: *const ValueRef, null_val: bool, n: usize| unsafe {
        let (r, i, s) = pick(null_val);
        match ty {
            ScalarType::Real => (f.set_real)(c, vr, n, r),
            ScalarType::Integer => (f.set_integer)(c, vr, n, i),
            ScalarType::Boolean => (f.set_boolean)(c, vr, n, i),
            ScalarType::String => (f.set_string)(c, vr, n, s),
        }
    };
    // SAFETY: as above.
    let get = |vr: *const ValueRef, null_val: bool, n: usize| unsafe {
        let (r, i, s) = pick(null_val);
        match ty {
            ScalarType::Real => (f.get_real)(c, vr, n, r),
            ScalarType::Integer => (f.get_integer)(c, vr, n, i),
            ScalarType::Boolean => (f.get_boolean)(c, vr, n, i),
            ScalarType::String => (f.get_string)(c, vr, n, s),
        }
    };
    type Call<'a> = &'a dyn Fn(*const ValueRef, bool, usize) -> fmi2Status;
    let calls: [(&str, Call); 2] = [("set", &set), ("get", &get)];
    for (kind, call) in calls {
        ck.error(
            &format!("{kind} {ty:?} with vr = NULL, nvr = 1 in {phase:?}"),
            || call(null(), false, 1),
        );
        ck.error(
            &format!("{kind} {ty:?} with value = NULL, nvr = 1 in {phase:?}"),
            || call(vr.as_ptr(), true, 1),
        );
        ck.ok(
            &format!("{kind} {ty:?} with NULL arrays, nvr = 0 in {phase:?}"),
            call(null(), true, 0),
        );
    }
    let _ = (&mut real, &mut int, &mut string);
}

/// Strings from `fmi2GetString` stay readable across other calls until the next
/// `fmi2GetString`.
fn string_lifetime<M: Fmi2Model>(ck: &mut Checker<M>, c: fmi2Component) {
    let vrs: Vec<ValueRef> =
        ck.h.vars()
            .iter()
            .filter(|v| v.scalar_type == ScalarType::String)
            .map(|v| v.value_reference)
            .collect();
    if vrs.is_empty() {
        return;
    }
    let f = ck.h.f;
    let mut out = vec![null(); vrs.len()];
    // SAFETY: arrays of matching lengths; the strings are read before the next GetString.
    unsafe {
        ck.ok(
            "fmi2GetString of all strings",
            (f.get_string)(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()),
        );
        let before: Vec<String> = out
            .iter()
            .map(|p| CStr::from_ptr(*p).to_string_lossy().into_owned())
            .collect();
        get_all_but_strings(ck, c);
        let after: Vec<String> = out
            .iter()
            .map(|p| CStr::from_ptr(*p).to_string_lossy().into_owned())
            .collect();
        ck.report.checks += 1;
        assert_eq!(
            before, after,
            "conformance: fmi2GetString results changed before the next fmi2GetString"
        );
    }
}

fn get_all_but_strings<M: Fmi2Model>(ck: &mut Checker<M>, c: fmi2Component) {
    for ty in [ScalarType::Real, ScalarType::Integer, ScalarType::Boolean] {
        let vrs: Vec<ValueRef> =
            ck.h.vars()
                .iter()
                .filter(|v| v.scalar_type == ty)
                .map(|v| v.value_reference)
                .collect();
        let s = ck.h.get(c, ty, &vrs);
        ck.ok("get between fmi2GetString calls", s);
    }
}

pub(super) fn gets_in_terminated<M: Fmi2Model>(ck: &mut Checker<M>) {
    let c = ck.instance_in(Phase::Terminated, 0.0, None);
    get_all(ck, c, "in Terminated");
    for v in ck.h.vars() {
        let h = ck.h;
        let what = format!("set '{}' in Terminated", v.name);
        ck.error(&what, || {
            h.set(c, v.scalar_type, &[v.value_reference], &[start_value(v)])
        });
    }
    ck.h.free(c);
}
