//! `fmi2Get*` / `fmi2Set*`: value-reference lookup, the set rules and the value checks.
//!
//! Lookup: value references are per type (FMI 2.0 §2.2.7), so the index is keyed by
//! `(ScalarType, vr)`: a direct table per type indexed by vr (see [`VarIndex`]), built once
//! per instance from [`Fmi2Model::VARIABLES`] (microseconds, at `fmi2Instantiate`); a table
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

use std::ffi::CStr;

use crate::ffi::fmi2String;
use crate::instance::{rejected, CallResult, Fail, Instance, Success};
use crate::model::{
    Causality, Fmi2Model, ModelResult, ScalarType, ValueRef, Variability, VariableSpec,
};
use crate::state::State;

/// `(type, vr)` → row of the variable table: per type, a direct table indexed by the
/// value reference (`None` = no variable), or, for a type whose largest vr is far beyond
/// its number of variables (more than 16 slots a variable + 4096), a vr-sorted list
/// searched by bisection. No hashing: a look-up
/// is one bounds check and one load in the common (dense) case.
#[derive(Debug, Clone)]
pub struct VarIndex {
    by_type: [TypeIndex; 4],
}

#[derive(Debug, Clone)]
enum TypeIndex {
    Dense(Vec<Option<&'static VariableSpec>>),
    Sorted(Vec<(ValueRef, &'static VariableSpec)>),
}

impl TypeIndex {
    fn get(&self, vr: ValueRef) -> Option<&'static VariableSpec> {
        match self {
            Self::Dense(d) => d.get(vr as usize).copied().flatten(),
            Self::Sorted(s) => s
                .binary_search_by_key(&vr, |&(r, _)| r)
                .ok()
                .map(|i| s[i].1),
        }
    }
}

fn type_slot(ty: ScalarType) -> usize {
    match ty {
        ScalarType::Real => 0,
        ScalarType::Integer => 1,
        ScalarType::Boolean => 2,
        ScalarType::String => 3,
    }
}

impl VarIndex {
    pub fn build(table: &'static [VariableSpec]) -> Result<Self, String> {
        let mut rows: [Vec<(ValueRef, &'static VariableSpec)>; 4] = Default::default();
        for v in table {
            rows[type_slot(v.scalar_type)].push((v.value_reference, v));
        }
        let mut by_type: [TypeIndex; 4] = std::array::from_fn(|_| TypeIndex::Sorted(Vec::new()));
        for (slot, mut list) in rows.into_iter().enumerate() {
            // stable: of two rows with one vr, the earlier comes first (named first below)
            list.sort_by_key(|&(r, _)| r);
            if let Some(w) = list.windows(2).find(|w| w[0].0 == w[1].0) {
                let (prev, v) = (w[0].1, w[1].1);
                return Err(format!(
                    "the variable table gives {:?} value reference {} to both '{}' and '{}'",
                    v.scalar_type, v.value_reference, prev.name, v.name
                ));
            }
            let len = list.last().map_or(0, |&(r, _)| r as usize + 1);
            // dense up to 16 slots per variable plus 4096 (≤ 8 bytes a slot): every table
            // of this project (e.g. the building's 150 vrs up to 1008) is dense
            by_type[slot] = if len <= 16 * list.len() + 4096 {
                let mut d = vec![None; len];
                for (r, v) in list {
                    d[r as usize] = Some(v);
                }
                TypeIndex::Dense(d)
            } else {
                TypeIndex::Sorted(list)
            };
        }
        Ok(Self { by_type })
    }

    fn get(&self, ty: ScalarType, vr: ValueRef) -> Option<&'static VariableSpec> {
        self.by_type[type_slot(ty)].get(vr)
    }

    /// The row for `(ty, vr)`, or a message saying why there is none.
    #[inline]
    pub fn lookup(&self, ty: ScalarType, vr: ValueRef) -> Result<&'static VariableSpec, Fail> {
        match self.get(ty, vr) {
            Some(v) => Ok(v),
            None => self.missing(ty, vr),
        }
    }

    #[cold]
    fn missing(&self, ty: ScalarType, vr: ValueRef) -> Result<&'static VariableSpec, Fail> {
        let other: Vec<String> = [
            ScalarType::Real,
            ScalarType::Integer,
            ScalarType::Boolean,
            ScalarType::String,
        ]
        .into_iter()
        .filter_map(|t| self.get(t, vr).map(|v| format!("{t:?} '{}'", v.name)))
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

#[cfg(test)]
mod tests {
    use super::*;

    fn table(rows: &[(&'static str, ScalarType, ValueRef)]) -> &'static [VariableSpec] {
        let v: Vec<VariableSpec> = rows
            .iter()
            .map(|&(name, ty, vr)| VariableSpec {
                scalar_type: ty,
                ..VariableSpec::real(
                    name,
                    vr,
                    Causality::Output,
                    Variability::Continuous,
                    None,
                    crate::model::Start::None,
                    "",
                )
            })
            .collect();
        Box::leak(v.into_boxed_slice())
    }

    #[test]
    fn dense_and_sorted_tables_find_the_same_rows() {
        use ScalarType::*;
        // Real: dense (vr up to 1008 for 3 rows); Integer: sparse enough to be sorted
        let t = table(&[
            ("a", Real, 0),
            ("b", Real, 1008),
            ("c", Real, 7),
            ("i", Integer, 7),
            ("j", Integer, 4_000_000_000),
        ]);
        let ix = VarIndex::build(t).unwrap();
        assert!(matches!(ix.by_type[0], TypeIndex::Dense(_)));
        assert!(matches!(ix.by_type[1], TypeIndex::Sorted(_)));
        for v in t {
            assert_eq!(
                ix.lookup(v.scalar_type, v.value_reference).unwrap().name,
                v.name
            );
        }
        for (ty, vr) in [
            (Real, 8),
            (Real, 1009),
            (Integer, 8),
            (Boolean, 0),
            (String, 7),
        ] {
            assert!(ix.lookup(ty, vr).is_err(), "{ty:?} {vr}");
        }
        assert!(ix.get(Real, u32::MAX).is_none());
    }

    #[test]
    fn a_duplicate_reference_of_one_type_is_refused() {
        use ScalarType::*;
        let e = VarIndex::build(table(&[("a", Real, 3), ("b", Integer, 3), ("c", Real, 3)]))
            .unwrap_err();
        assert!(e.contains("'a' and 'c'"), "{e}");
    }
}
