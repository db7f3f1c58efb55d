//! The structural-control studies, built on the master library (`cosim-master`) and the domain
//! crates: the 20-storey benchmark (systems, runs, report), its evaluation criteria J1–J17, the
//! demos, the plots, TSK fuzzy training and the master-overhead bench.
#![warn(missing_docs)]

pub mod bench;
pub mod benchmark;
pub mod demo;
pub mod evaluation;
pub mod lqg_weights;
pub mod monitoring;
pub mod placement;
pub mod plot;
pub mod reference;
pub mod tsk;
pub mod tsk_loop;
