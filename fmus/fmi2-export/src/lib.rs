//! FMI 2.0 Co-Simulation export layer.
//!
//! A model implements the plain trait [`Fmi2Model`] (module [`model`]); one line,
//! `fmi2_export::export_fmi2!(MyModel);`, in a `cdylib` crate exports the 34 `fmi2*`
//! functions of FMI 2.0 (common + Co-Simulation) for it. This crate is the only place in
//! the workspace with `extern "C"`.

pub mod ffi;
pub mod model;

pub use model::*;
