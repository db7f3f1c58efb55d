//! Loading an FMU binary and resolving its 34 fmi2 functions.
//!
//! # libpython for pythonfmu FMUs
//! FMUs built with pythonfmu link against libpython without declaring it as a dependency:
//! they expect its symbols to be global in the host process already. `cosim` therefore
//! loads the libraries named in `COSIM_PRELOAD` (colon-separated paths) or by `--preload`
//! with `RTLD_NOW | RTLD_GLOBAL` before loading the FMU ([`preload_global`]).
//! `LD_PRELOAD=/path/to/libpython3.x.so` works as well.

use crate::error::{Error, Result};
use fmi2_export::ffi::*;
use libloading::os::unix::{Library, RTLD_GLOBAL, RTLD_LOCAL, RTLD_NOW};
use std::path::Path;

/// The environment variable naming libraries to load globally before any FMU.
pub const PRELOAD_ENV: &str = "COSIM_PRELOAD";

/// Load each library of the colon-separated `list` with `RTLD_NOW | RTLD_GLOBAL` and keep it
/// loaded for the life of the process.
pub fn preload_global(list: &str) -> Result<()> {
    for path in list.split(':').filter(|p| !p.is_empty()) {
        // SAFETY: loading a library runs its initialisers; the user asked for this library.
        let lib = unsafe { Library::open(Some(path), RTLD_NOW | RTLD_GLOBAL) }.map_err(|e| {
            Error::Binary {
                path: path.into(),
                message: format!("cannot preload {path} globally: {e}"),
            }
        })?;
        std::mem::forget(lib);
    }
    Ok(())
}

/// Preload what `COSIM_PRELOAD` names, if set.
pub fn preload_from_env() -> Result<()> {
    match std::env::var(PRELOAD_ENV) {
        Ok(list) => preload_global(&list),
        Err(_) => Ok(()),
    }
}

/// A loaded FMU binary and its resolved function table.
pub struct Binary {
    /// The functions; valid while `_lib` is loaded.
    pub functions: Fmi2Functions,
    _lib: Library,
}

macro_rules! resolve {
    ($lib:expr, $path:expr, $($field:ident = $sym:literal),* $(,)?) => {{
        let mut missing: Vec<&str> = Vec::new();
        $(
            // SAFETY: the symbol is declared by FMI 2.0 with exactly this signature.
            let $field = match unsafe { $lib.get(concat!($sym, "\0").as_bytes()) } {
                Ok(s) => Some(*s),
                Err(_) => { missing.push($sym); None }
            };
        )*
        if !missing.is_empty() {
            return Err(Error::Binary {
                path: $path.to_path_buf(),
                message: format!(
                    "{} does not export {} of the 34 fmi2 functions: {}",
                    $path.display(), missing.len(), missing.join(", ")
                ),
            });
        }
        Fmi2Functions { $($field: $field.unwrap()),* }
    }};
}

impl Binary {
    /// Load the shared library at `path` (`RTLD_NOW | RTLD_LOCAL`) and resolve all 34
    /// functions; a missing symbol is an error naming it.
    pub fn load(path: &Path) -> Result<Binary> {
        // SAFETY: loading an FMU binary runs its initialisers; that is what importing means.
        let lib = unsafe { Library::open(Some(path), RTLD_NOW | RTLD_LOCAL) }.map_err(|e| {
            Error::Binary {
                path: path.to_path_buf(),
                message: format!(
                    "cannot load {}: {e} (a pythonfmu FMU needs libpython loaded globally: set {PRELOAD_ENV} or pass --preload)",
                    path.display()
                ),
            }
        })?;
        let functions = resolve!(
            lib,
            path,
            get_types_platform = "fmi2GetTypesPlatform",
            get_version = "fmi2GetVersion",
            set_debug_logging = "fmi2SetDebugLogging",
            instantiate = "fmi2Instantiate",
            free_instance = "fmi2FreeInstance",
            setup_experiment = "fmi2SetupExperiment",
            enter_initialization_mode = "fmi2EnterInitializationMode",
            exit_initialization_mode = "fmi2ExitInitializationMode",
            terminate = "fmi2Terminate",
            reset = "fmi2Reset",
            get_real = "fmi2GetReal",
            get_integer = "fmi2GetInteger",
            get_boolean = "fmi2GetBoolean",
            get_string = "fmi2GetString",
            set_real = "fmi2SetReal",
            set_integer = "fmi2SetInteger",
            set_boolean = "fmi2SetBoolean",
            set_string = "fmi2SetString",
            get_fmu_state = "fmi2GetFMUstate",
            set_fmu_state = "fmi2SetFMUstate",
            free_fmu_state = "fmi2FreeFMUstate",
            serialized_fmu_state_size = "fmi2SerializedFMUstateSize",
            serialize_fmu_state = "fmi2SerializeFMUstate",
            de_serialize_fmu_state = "fmi2DeSerializeFMUstate",
            get_directional_derivative = "fmi2GetDirectionalDerivative",
            set_real_input_derivatives = "fmi2SetRealInputDerivatives",
            get_real_output_derivatives = "fmi2GetRealOutputDerivatives",
            do_step = "fmi2DoStep",
            cancel_step = "fmi2CancelStep",
            get_status = "fmi2GetStatus",
            get_real_status = "fmi2GetRealStatus",
            get_integer_status = "fmi2GetIntegerStatus",
            get_boolean_status = "fmi2GetBooleanStatus",
            get_string_status = "fmi2GetStringStatus",
        );
        Ok(Binary {
            functions,
            _lib: lib,
        })
    }
}
