//! The importer side used by the suites: callbacks with a capturing logger, instantiate
//! helpers, typed get/set wrappers, the variable picks of a model's table, and one
//! "plausible valid arguments" call per function.
//!
//! The methods take `fmi2Component`s as opaque handles and pass them on to the FMU,
//! including null and garbage ones on purpose: robustness against them is what is being
//! tested. Hence they are safe functions, and `clippy::not_unsafe_ptr_arg_deref` is allowed.
#![allow(clippy::not_unsafe_ptr_arg_deref)]

use std::ffi::{CStr, CString};
use std::marker::PhantomData;
use std::ptr::{null, null_mut};

use super::capture::{capture_logger, LogRecord, LogSink};
use super::oracle::Op;
use crate::ffi::*;
use crate::model::{Fmi2Model, ScalarType, Start, ValueRef, VariableSpec};

/// A value for a typed set.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(fmi2Boolean),
    /// `None` is a null `fmi2String`.
    Str(Option<CString>),
}

/// The start value of a row, or a neutral value inside its bounds.
pub fn start_value(v: &VariableSpec) -> Value {
    let clamp = |x: f64| {
        let x = v.min.map_or(x, |m| x.max(m));
        v.max.map_or(x, |m| x.min(m))
    };
    match (v.scalar_type, v.start) {
        (ScalarType::Real, Start::Real(x)) => Value::Real(x),
        (ScalarType::Real, _) => Value::Real(clamp(0.0)),
        (ScalarType::Integer, Start::Integer(i)) => Value::Integer(i),
        (ScalarType::Integer, _) => Value::Integer(clamp(0.0) as i32),
        (ScalarType::Boolean, Start::Boolean(b)) => Value::Boolean(b as fmi2Boolean),
        (ScalarType::Boolean, _) => Value::Boolean(fmi2False),
        (ScalarType::String, Start::String(s)) => {
            Value::Str(Some(CString::new(s).unwrap_or_default()))
        }
        (ScalarType::String, _) => Value::Str(Some(CString::default())),
    }
}

/// The importer side of one test run against one model.
pub struct Harness<'f, M: Fmi2Model> {
    pub f: &'f Fmi2Functions,
    pub sink: Box<LogSink>,
    callbacks: Box<fmi2CallbackFunctions>,
    pub name: CString,
    pub guid: CString,
    pub location: CString,
    _model: PhantomData<M>,
}

impl<'f, M: Fmi2Model> Harness<'f, M> {
    pub fn new(f: &'f Fmi2Functions) -> Self {
        let sink = Box::new(LogSink::new());
        let callbacks = Box::new(fmi2CallbackFunctions {
            logger: capture_logger(),
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: sink.env(),
        });
        let dir = std::env::temp_dir();
        let location = format!("file://{}", dir.display()).replace(' ', "%20");
        Self {
            f,
            sink,
            callbacks,
            name: CString::new("conformance").expect("no NUL"),
            guid: CString::new(M::GUID).expect("GUID without NUL"),
            location: CString::new(location).unwrap_or_default(),
            _model: PhantomData,
        }
    }

    pub fn callbacks(&self) -> *const fmi2CallbackFunctions {
        &*self.callbacks
    }

    pub fn vars(&self) -> &'static [VariableSpec] {
        M::VARIABLES
    }

    /// `fmi2Instantiate` with explicit (possibly bad) arguments.
    pub fn instantiate_with(
        &self,
        name: Option<&CStr>,
        ty: fmi2Type,
        guid: Option<&CStr>,
        location: Option<&CStr>,
        callbacks: *const fmi2CallbackFunctions,
    ) -> fmi2Component {
        let p = |s: Option<&CStr>| s.map_or(null(), CStr::as_ptr);
        // SAFETY: all pointers are null or valid C strings / callbacks.
        unsafe {
            (self.f.instantiate)(
                p(name),
                ty,
                p(guid),
                p(location),
                callbacks,
                fmi2False,
                fmi2False,
            )
        }
    }

    /// A good `fmi2Instantiate`; panics if it returns NULL.
    pub fn instantiate(&self) -> fmi2Component {
        let c = self.instantiate_with(
            Some(&self.name),
            fmi2CoSimulation,
            Some(&self.guid),
            Some(&self.location),
            self.callbacks(),
        );
        assert!(
            !c.is_null(),
            "fmi2Instantiate with good arguments returned NULL; log: {:#?}",
            self.sink.records()
        );
        c
    }

    pub fn free(&self, c: fmi2Component) {
        // SAFETY: `c` came from this harness' instantiate.
        unsafe { (self.f.free_instance)(c) }
    }

    /// Records logged since index `from` with status fmi2Error or fmi2Fatal.
    pub fn errors_since(&self, from: usize) -> Vec<LogRecord> {
        self.sink
            .since(from)
            .into_iter()
            .filter(|r| r.status == fmi2Error || r.status == fmi2Fatal)
            .collect()
    }

    /// The typed set of `values` to `vrs` (`ty` decides the function).
    pub fn set(
        &self,
        c: fmi2Component,
        ty: ScalarType,
        vrs: &[ValueRef],
        values: &[Value],
    ) -> fmi2Status {
        let n = vrs.len();
        // SAFETY: arrays of length n, strings valid for the call.
        unsafe {
            match ty {
                ScalarType::Real => {
                    let v: Vec<f64> = values
                        .iter()
                        .map(|x| if let Value::Real(r) = x { *r } else { 0.0 })
                        .collect();
                    (self.f.set_real)(c, vrs.as_ptr(), n, v.as_ptr())
                }
                ScalarType::Integer => {
                    let v: Vec<i32> = values
                        .iter()
                        .map(|x| if let Value::Integer(i) = x { *i } else { 0 })
                        .collect();
                    (self.f.set_integer)(c, vrs.as_ptr(), n, v.as_ptr())
                }
                ScalarType::Boolean => {
                    let v: Vec<i32> = values
                        .iter()
                        .map(|x| if let Value::Boolean(b) = x { *b } else { 0 })
                        .collect();
                    (self.f.set_boolean)(c, vrs.as_ptr(), n, v.as_ptr())
                }
                ScalarType::String => {
                    let v: Vec<fmi2String> = values
                        .iter()
                        .map(|x| match x {
                            Value::Str(Some(s)) => s.as_ptr(),
                            _ => null(),
                        })
                        .collect();
                    (self.f.set_string)(c, vrs.as_ptr(), n, v.as_ptr())
                }
            }
        }
    }

    /// The typed get of `vrs`; the values are discarded except that strings are checked
    /// to be non-null.
    pub fn get(&self, c: fmi2Component, ty: ScalarType, vrs: &[ValueRef]) -> fmi2Status {
        let n = vrs.len();
        // SAFETY: output arrays of length n.
        unsafe {
            match ty {
                ScalarType::Real => {
                    (self.f.get_real)(c, vrs.as_ptr(), n, vec![0.0; n].as_mut_ptr())
                }
                ScalarType::Integer => {
                    (self.f.get_integer)(c, vrs.as_ptr(), n, vec![0; n].as_mut_ptr())
                }
                ScalarType::Boolean => {
                    (self.f.get_boolean)(c, vrs.as_ptr(), n, vec![0; n].as_mut_ptr())
                }
                ScalarType::String => {
                    let mut out = vec![null::<fmi2Char>(); n];
                    let s = (self.f.get_string)(c, vrs.as_ptr(), n, out.as_mut_ptr());
                    if s == fmi2OK {
                        assert!(
                            out.iter().all(|p| !p.is_null()),
                            "fmi2GetString returned OK with a NULL string"
                        );
                    }
                    s
                }
            }
        }
    }

    /// `fmi2GetRealStatus(fmi2LastSuccessfulTime)`.
    pub fn last_successful_time(&self, c: fmi2Component) -> (fmi2Status, f64) {
        let mut t = f64::NAN;
        // SAFETY: valid out pointer.
        let s = unsafe { (self.f.get_real_status)(c, fmi2LastSuccessfulTime, &mut t) };
        (s, t)
    }

    /// A settable-somewhere variable of type `ty` (input or fixed/tunable parameter).
    pub fn some_settable(&self, ty: ScalarType) -> Option<&'static VariableSpec> {
        use crate::model::{Causality as C, Variability as V};
        M::VARIABLES.iter().find(|v| {
            v.scalar_type == ty
                && v.variability != V::Constant
                && (v.causality == C::Input
                    || (v.causality == C::Parameter
                        && matches!(v.variability, V::Fixed | V::Tunable)))
        })
    }

    /// A vr unknown for every type.
    pub fn unknown_vr(&self) -> ValueRef {
        M::VARIABLES
            .iter()
            .map(|v| v.value_reference)
            .max()
            .map_or(0, |m| m.saturating_add(1))
    }

    /// A vr that exists for another type but not for `ty`.
    pub fn wrong_type_vr(&self, ty: ScalarType) -> Option<ValueRef> {
        M::VARIABLES
            .iter()
            .filter(|v| v.scalar_type != ty)
            .map(|v| v.value_reference)
            .find(|&vr| {
                !M::VARIABLES
                    .iter()
                    .any(|w| w.scalar_type == ty && w.value_reference == vr)
            })
    }

    /// Call `op` with plausible, valid arguments (`time` = the expected communication
    /// point). Used to check that a function is refused in a state.
    pub fn invoke(&self, c: fmi2Component, op: Op, time: f64) -> fmi2Status {
        let f = self.f;
        let ty_of = |op: Op| match op {
            Op::GetReal | Op::SetReal => ScalarType::Real,
            Op::GetInteger | Op::SetInteger => ScalarType::Integer,
            Op::GetBoolean | Op::SetBoolean => ScalarType::Boolean,
            _ => ScalarType::String,
        };
        // SAFETY: every pointer is valid for the call.
        unsafe {
            match op {
                Op::SetDebugLogging => (f.set_debug_logging)(c, fmi2False, 0, null()),
                Op::SetupExperiment => (f.setup_experiment)(c, fmi2False, 0.0, 0.0, fmi2False, 0.0),
                Op::EnterInitializationMode => (f.enter_initialization_mode)(c),
                Op::ExitInitializationMode => (f.exit_initialization_mode)(c),
                Op::Terminate => (f.terminate)(c),
                Op::Reset => (f.reset)(c),
                Op::GetReal | Op::GetInteger | Op::GetBoolean | Op::GetString => {
                    let ty = ty_of(op);
                    let vrs: Vec<_> = M::VARIABLES
                        .iter()
                        .filter(|v| v.scalar_type == ty)
                        .map(|v| v.value_reference)
                        .take(1)
                        .collect();
                    self.get(c, ty, &vrs)
                }
                Op::SetReal | Op::SetInteger | Op::SetBoolean | Op::SetString => {
                    let ty = ty_of(op);
                    match self.some_settable(ty) {
                        Some(v) => self.set(c, ty, &[v.value_reference], &[start_value(v)]),
                        None => self.set(c, ty, &[], &[]),
                    }
                }
                Op::GetFMUstate => {
                    let mut s = null_mut();
                    let status = (f.get_fmu_state)(c, &mut s);
                    if !s.is_null() {
                        (f.free_fmu_state)(c, &mut s);
                    }
                    status
                }
                Op::SetFMUstate => (f.set_fmu_state)(c, null_mut()),
                Op::FreeFMUstate => (f.free_fmu_state)(c, &mut null_mut()),
                Op::SerializedFMUstateSize => (f.serialized_fmu_state_size)(c, null_mut(), &mut 0),
                Op::SerializeFMUstate => {
                    (f.serialize_fmu_state)(c, null_mut(), [0; 8].as_mut_ptr(), 8)
                }
                Op::DeSerializeFMUstate => {
                    (f.de_serialize_fmu_state)(c, [0; 8].as_ptr(), 8, &mut null_mut())
                }
                Op::GetDirectionalDerivative => {
                    (f.get_directional_derivative)(c, null(), 0, null(), 0, null(), null_mut())
                }
                Op::SetRealInputDerivatives => {
                    (f.set_real_input_derivatives)(c, null(), 0, null(), null())
                }
                Op::GetRealOutputDerivatives => {
                    (f.get_real_output_derivatives)(c, null(), 0, null(), null_mut())
                }
                Op::DoStep => (f.do_step)(c, time, 1e-3, fmi2True),
                Op::CancelStep => (f.cancel_step)(c),
                Op::GetStatus => (f.get_status)(c, fmi2DoStepStatus, &mut 0),
                Op::GetRealStatus => (f.get_real_status)(c, fmi2LastSuccessfulTime, &mut 0.0),
                Op::GetIntegerStatus => (f.get_integer_status)(c, fmi2DoStepStatus, &mut 0),
                Op::GetBooleanStatus => (f.get_boolean_status)(c, fmi2Terminated, &mut 0),
                Op::GetStringStatus => (f.get_string_status)(c, fmi2PendingStatus, &mut null()),
            }
        }
    }
}
