//! The generic entry points: one `pub unsafe fn` per fmi2 function, generic over the
//! model. [`crate::export_fmi2!`] emits the `#[no_mangle] extern "C"` symbols, each a
//! one-line call of the function of the same name here, e.g.
//! `fmi2DoStep(..)` → `fmi2_export::abi::do_step::<M>(..)`.
//!
//! Every function here is panic-free towards its caller (see [`crate::guard`]) and
//! returns the fmi2 status the standard prescribes; the rules live in the modules they
//! belong to ([`crate::state`], [`crate::values`], [`crate::clock`], [`crate::uri`],
//! [`crate::logging`], [`crate::instance`]).
//!
//! # Safety
//! All functions share the contract of the C API: pointers are null or valid for the
//! lengths given, components come from `fmi2Instantiate` of the same model and have not
//! been freed, and one instance is not called from two threads at the same time.

mod access;
mod cosim;
mod fmu_state;
mod lifecycle;
mod unsupported;

pub use access::*;
pub use cosim::*;
pub use fmu_state::*;
pub use lifecycle::*;
pub use unsupported::*;

use std::os::raw::c_char;

/// `fmi2GetTypesPlatform` → `"default"`.
pub fn get_types_platform() -> *const c_char {
    c"default".as_ptr()
}

/// `fmi2GetVersion` → `"2.0"`.
pub fn get_version() -> *const c_char {
    c"2.0".as_ptr()
}
