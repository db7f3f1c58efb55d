//! A generic FMI 2.0 Co-Simulation master: parse, validate, unpack, load, connect, run and pack
//! FMI 2.0 CS FMUs and SSP systems.
//!
//! It depends on the FMI ABI types (`fmi2-export`'s `ffi`, `fmi2-description`) and on
//! general-purpose crates only; the structural-control studies (`cosim-studies`) and the command
//! line (`cosim-cli`, binary `cosim`) are built on it. `examples/two_fmus.rs` builds a two-FMU
//! system in code.
#![warn(missing_docs)]

pub use error::{Error, FmuError, Result};

pub mod algorithm;
pub mod archive;
pub mod error;
pub mod import;
pub mod io;
pub mod model_description;
pub mod observer;
pub mod pack;
pub mod run;
pub mod slave;
pub mod ssp;
pub mod system;
pub mod validate;
