//! FMI 2.0 Co-Simulation export layer.
//!
//! A model implements the plain trait [`Fmi2Model`] (module [`model`]); one line,
//! `fmi2_export::export_fmi2!(MyModel);`, in a `cdylib` crate exports the 34 `fmi2*`
//! functions of FMI 2.0 (common + Co-Simulation) for it. This crate is the only place in
//! the workspace with `extern "C"`.
//!
//! Layers, one job each:
//! - [`export`]: the macros [`export_fmi2!`] and [`fmi2_functions!`];
//! - [`abi`]: the generic entry points the macro delegates to;
//! - [`instance`]: the instance behind an `fmi2Component`, the call wrapper
//!   (pointer check, state check, panic guard, `Result` → `fmi2Status`);
//! - [`state`]: the state machine as one table of allowed states per function;
//! - [`values`]: value-reference lookup, set rules, value checks;
//! - [`clock`]: step counting and the communication-point check;
//! - [`fmu_state`]: FMU states (get, set, free) and what a model does to support them;
//! - [`state_codec`]: serialised FMU states;
//! - [`uri`]: resource-location parsing;
//! - [`logging`]: the logger callback, categories;
//! - [`guard`]: `catch_unwind` and the panic hook;
//! - [`heap`]: freed heap memory back to the system when the binary is unloaded;
//! - [`conformance`]: reusable misuse and random-sequence tests for any exported model.

pub mod abi;
pub mod clock;
pub mod conformance;
pub mod export;
pub mod ffi;
pub mod fmu_state;
pub mod guard;
pub mod heap;
pub mod instance;
pub mod logging;
pub mod model;
pub mod state;
pub mod state_codec;
pub mod uri;
pub mod values;

pub use fmu_state::FmuStateOps;
pub use model::*;
