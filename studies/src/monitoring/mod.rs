//! Online structural health monitoring of the 20-storey frame: the modal identifier
//! ([`modal_identifier`], its method and what is identifiable are in that crate's docs) run
//! beside the frame simulator, with the tangent truth read from the same simulator
//! ([`run`]); its frequency damage alarm scored against that truth over the benchmark cases
//! ([`alarm`], [`campaign`]); and the same identifier as an FMU listening to the co-simulated
//! benchmark loop (`cosim monitor`: [`cli`], [`closed_loop`], [`loop_report`]), its alarm scored
//! ([`loop_score`]) and tabled over the cases × seeds ([`loop_table`]).

pub mod alarm;
pub mod campaign;
pub mod cli;
pub mod closed_loop;
pub mod loop_report;
pub mod loop_score;
pub mod loop_table;
pub mod run;

pub use modal_identifier::{filter, modes, rls, AlarmConfig, AlarmState, Config, Identifier};
