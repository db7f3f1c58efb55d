//! Instantiate, free, logging control, experiment setup, initialization, terminate, reset.
//!
//! `fmi2Instantiate` returns NULL, with a log line when a logger is available, for: a null
//! `functions` (no logger, so silently), a null or empty `instanceName`, `fmuType` other
//! than `fmi2CoSimulation`, a null GUID or one that differs from `M::GUID` (byte for byte,
//! braces included), a variable table with duplicate value references, a failing or
//! panicking `M::instantiate`. `allocateMemory`/`freeMemory` are not used (Rust's
//! allocator is), so they may be null. A null or empty `fmuResourceLocation` gives
//! `resource_dir = None`; an unparsable one logs a warning and gives `None` as well.
//!
//! `fmi2SetupExperiment` validates and stores the experiment; the model receives it in
//! `fmi2EnterInitializationMode`, just before `enter_initialization`, so a model sees
//! exactly one `setup_experiment` per instantiation even when the master calls the C
//! function several times or never (then: start 0, no stop time, no tolerance).
//!
//! `fmi2Reset` drops the model, calls `M::instantiate` again with the saved context and
//! returns to `Instantiated` (experiment, clock and returned strings cleared; the current
//! debug-logging setting is kept). If `instantiate` fails the instance is in `Error` with
//! no model: Get/Set are refused and `fmi2Reset` may be tried again.

use std::ffi::{CStr, CString};

use crate::ffi::*;
use crate::guard;
use crate::instance::{call, rejected, Instance, Success};
use crate::logging::{Category, Logger};
use crate::model::{Experiment, Fmi2Model, InstantiateContext};
use crate::state::{Func, State};
use crate::uri::parse_resource_location;
use crate::values::{slice, VarIndex};

/// `fmi2Instantiate`.
///
/// # Safety
/// See [`crate::abi`].
pub unsafe fn instantiate<M: Fmi2Model>(
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    fmu_guid: fmi2String,
    fmu_resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    if functions.is_null() {
        return std::ptr::null_mut();
    }
    // SAFETY: non-null, and the importer promises a valid struct.
    let callbacks = unsafe { *functions };
    // SAFETY (all CStr::from_ptr below): non-null C strings per the C API.
    let name = if instance_name.is_null() {
        CString::default()
    } else {
        unsafe { CStr::from_ptr(instance_name) }.to_owned()
    };
    let log = Logger::new(
        callbacks.logger,
        callbacks.componentEnvironment,
        name.clone(),
        logging_on != fmi2False,
    );
    let guid = (!fmu_guid.is_null()).then(|| unsafe { CStr::from_ptr(fmu_guid) });
    let location = (!fmu_resource_location.is_null())
        .then(|| unsafe { CStr::from_ptr(fmu_resource_location) });
    let result = guard::catch(|| -> Result<Box<Instance<M>>, String> {
        if instance_name.is_null() || name.is_empty() {
            return Err("instanceName is NULL or empty".into());
        }
        if fmu_type != fmi2CoSimulation {
            return Err(format!(
                "fmuType = {fmu_type}: this FMU supports only fmi2CoSimulation (1)"
            ));
        }
        match guid {
            None => return Err("fmuGUID is NULL".into()),
            Some(g) if g.to_bytes() != M::GUID.as_bytes() => {
                return Err(format!(
                    "fmuGUID '{}' does not match this binary's GUID '{}'",
                    g.to_string_lossy(),
                    M::GUID
                ))
            }
            Some(_) => {}
        }
        let resource_dir = match location.map(|l| l.to_string_lossy()) {
            None => None,
            Some(l) if l.is_empty() => None,
            Some(l) => match parse_resource_location(&l) {
                Ok(p) => Some(p),
                Err(e) => {
                    log.warning(&format!(
                        "fmi2Instantiate: {e}; continuing without resources"
                    ));
                    None
                }
            },
        };
        let vars = VarIndex::build(M::VARIABLES)?;
        let context = InstantiateContext {
            instance_name: name.to_string_lossy().into_owned(),
            resource_dir,
            logging_on: logging_on != fmi2False,
        };
        let model = M::instantiate(&context).map_err(|e| e.message)?;
        Ok(Box::new(Instance::new(model, context, log.clone(), vars)))
    });
    match result {
        Ok(Ok(inst)) => {
            inst.log
                .trace(|| format!("fmi2Instantiate: {} instantiated", M::MODEL_IDENTIFIER));
            Box::into_raw(inst) as fmi2Component
        }
        Ok(Err(msg)) => {
            log.error(&format!("fmi2Instantiate: {msg}"));
            std::ptr::null_mut()
        }
        Err(panic) => {
            log.fatal(&format!("fmi2Instantiate: the model panicked: {panic}"));
            std::ptr::null_mut()
        }
    }
}

/// `fmi2FreeInstance`: null is a no-op; so is a pointer that fails the magic check.
///
/// # Safety
/// See [`crate::abi`].
pub unsafe fn free_instance<M: Fmi2Model>(c: fmi2Component) {
    // SAFETY: forwarded contract.
    let Some(inst) = (unsafe { Instance::<M>::from_ptr(c) }) else {
        return;
    };
    inst.log.trace(|| "fmi2FreeInstance".to_string());
    inst.retire();
    // SAFETY: the pointer came from Box::into_raw in `instantiate`.
    let boxed = unsafe { Box::from_raw(inst as *mut Instance<M>) };
    // A panicking Drop of the model must not unwind into the importer; nothing is left to
    // report it to once the instance is gone, so the message is dropped.
    let _ = guard::catch(move || drop(boxed));
}

/// The library is being unloaded (or the process exits): let the model free its statics
/// ([`Fmi2Model::unload`]), give the freed heap memory back to the system
/// ([`crate::heap`]) and remove this binary's panic hook ([`guard`]). Not an fmi2
/// function: [`crate::export_fmi2!`] registers it as the binary's finaliser. A panic is
/// stopped here (there is no instance left to report it to).
pub fn unload<M: Fmi2Model>() {
    let _ = std::panic::catch_unwind(M::unload);
    crate::heap::release_free_memory();
    guard::uninstall_hook();
}

/// `fmi2SetDebugLogging`.
///
/// # Safety
/// See [`crate::abi`].
pub unsafe fn set_debug_logging<M: Fmi2Model>(
    c: fmi2Component,
    logging_on: fmi2Boolean,
    n_categories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    unsafe {
        call::<M>(c, Func::SetDebugLogging, |inst| {
            let on = logging_on != fmi2False;
            let ptrs = slice(categories, n_categories, "categories")?;
            let mut parsed = Vec::with_capacity(ptrs.len());
            for (i, &p) in ptrs.iter().enumerate() {
                if p.is_null() {
                    return rejected(format!("categories[{i}] is NULL"));
                }
                let name = CStr::from_ptr(p).to_string_lossy();
                match Category::from_name(&name) {
                    Some(cat) => parsed.push(cat),
                    None => return rejected(format!("unknown log category '{name}'")),
                }
            }
            if parsed.is_empty() {
                inst.log.set_all(on);
            }
            for cat in parsed {
                inst.log.set(cat, on);
            }
            Ok(Success::Ok)
        })
    }
}

/// `fmi2SetupExperiment`.
///
/// # Safety
/// See [`crate::abi`].
pub unsafe fn setup_experiment<M: Fmi2Model>(
    c: fmi2Component,
    tolerance_defined: fmi2Boolean,
    tolerance: fmi2Real,
    start_time: fmi2Real,
    stop_time_defined: fmi2Boolean,
    stop_time: fmi2Real,
) -> fmi2Status {
    unsafe {
        call::<M>(c, Func::SetupExperiment, |inst| {
            if !start_time.is_finite() {
                return rejected(format!("startTime = {start_time} is not finite"));
            }
            let tolerance = (tolerance_defined != fmi2False).then_some(tolerance);
            if tolerance.is_some_and(|t| !(t.is_finite() && t > 0.0)) {
                return rejected(format!("tolerance = {tolerance:?} must be finite and > 0"));
            }
            let stop_time = (stop_time_defined != fmi2False).then_some(stop_time);
            if stop_time.is_some_and(|s| !(s.is_finite() && s >= start_time)) {
                return rejected(format!(
                    "stopTime = {stop_time:?} must be finite and >= startTime = {start_time}"
                ));
            }
            inst.experiment = Some(Experiment {
                start_time,
                stop_time,
                tolerance,
            });
            Ok(Success::Ok)
        })
    }
}

/// `fmi2EnterInitializationMode`.
///
/// # Safety
/// See [`crate::abi`].
pub unsafe fn enter_initialization_mode<M: Fmi2Model>(c: fmi2Component) -> fmi2Status {
    unsafe {
        call::<M>(c, Func::EnterInitializationMode, |inst| {
            let exp = inst.experiment.unwrap_or(Experiment {
                start_time: 0.0,
                stop_time: None,
                tolerance: None,
            });
            inst.experiment = Some(exp);
            let model = inst.model()?;
            model.setup_experiment(&exp)?;
            model.enter_initialization()?;
            inst.clock = crate::clock::Clock::new(exp.start_time, exp.stop_time);
            inst.state = State::InitializationMode;
            Ok(Success::Ok)
        })
    }
}

/// `fmi2ExitInitializationMode`.
///
/// # Safety
/// See [`crate::abi`].
pub unsafe fn exit_initialization_mode<M: Fmi2Model>(c: fmi2Component) -> fmi2Status {
    unsafe {
        call::<M>(c, Func::ExitInitializationMode, |inst| {
            inst.model()?.exit_initialization()?;
            inst.state = State::StepComplete;
            Ok(Success::Ok)
        })
    }
}

/// `fmi2Terminate`.
///
/// # Safety
/// See [`crate::abi`].
pub unsafe fn terminate<M: Fmi2Model>(c: fmi2Component) -> fmi2Status {
    unsafe {
        call::<M>(c, Func::Terminate, |inst| {
            inst.model()?.terminate()?;
            inst.state = State::Terminated;
            Ok(Success::Ok)
        })
    }
}

/// `fmi2Reset`.
///
/// # Safety
/// See [`crate::abi`].
pub unsafe fn reset<M: Fmi2Model>(c: fmi2Component) -> fmi2Status {
    unsafe {
        call::<M>(c, Func::Reset, |inst| {
            inst.model = None;
            inst.experiment = None;
            inst.strings.clear();
            inst.clock = crate::clock::Clock::new(0.0, None);
            let model = M::instantiate(&inst.context)?;
            inst.model = Some(model);
            inst.state = State::Instantiated;
            Ok(Success::Ok)
        })
    }
}
