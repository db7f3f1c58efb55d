//! Online structural health monitoring of the 20-storey frame: the modal identifier
//! ([`modal_identifier`], its method and what is identifiable are in that crate's docs) run
//! beside the frame simulator, with the tangent truth read from the same simulator; its
//! frequency damage alarm scored against that truth over the benchmark cases.

pub mod alarm;
pub mod campaign;
pub mod run;

pub use modal_identifier::{filter, modes, rls, AlarmConfig, AlarmState, Config, Identifier};
