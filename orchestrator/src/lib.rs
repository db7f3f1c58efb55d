//! The co-simulation master `cosim`: parse, validate, unpack, load, run and pack FMI 2.0
//! Co-Simulation FMUs.
#![warn(missing_docs)]

pub mod algorithm;
pub mod archive;
pub mod bench;
pub mod benchmark;
pub mod demo;
pub mod evaluation;
pub mod import;
pub mod io;
pub mod model_description;
pub mod observer;
pub mod pack;
pub mod plot;
pub mod run;
pub mod ssp;
pub mod system;
pub mod validate;
