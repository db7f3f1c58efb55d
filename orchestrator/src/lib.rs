//! The co-simulation master `cosim`: parse, validate, unpack, load, run and pack FMI 2.0
//! Co-Simulation FMUs.
#![warn(missing_docs)]

pub mod archive;
pub mod import;
pub mod model_description;
pub mod validate;
pub mod io;
pub mod run;
