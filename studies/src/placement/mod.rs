//! Optimal number and placement of control devices (actuators or MR dampers) in the
//! 20-storey benchmark by the integer-coded NSGA-II of the `nsga2` crate (Laplace crossover,
//! power mutation, truncation of integer genes), as resumable campaigns.
//!
//! - [`chromosome`]: one gene per device, the storey it acts in; layout = devices per storey;
//! - [`evaluate`]: a layout's J1–J3 (worst case over the benchmark cases, normalised by the
//!   uncontrolled responses) through the benchmark systems with the LQG redesigned for the
//!   layout (active: ideal actuators; semi-active: LQG + clipped-optimal control of MR
//!   dampers);
//! - [`design`]: the layout's LQG designed once and handed to every case's controller FMU;
//! - [`campaign`]: the ask/tell loop with the memo of evaluated layouts;
//! - [`state`]: the state on disk after every generation (atomic), the random state;
//! - [`backend`]: evaluations on local threads or on a Dask cluster (`cosim place eval`
//!   shards);
//! - [`picks`]: trade-off point and the minimum of each objective;
//! - [`hypervolume`]: the fronts' hypervolume per generation (convergence);
//! - [`report`], [`plots`]: the front files, figures and J1–J17 of the picks;
//! - [`count`]: the loop over the number of devices against a reference performance;
//! - [`assess`]: J1–J17 of every layout of a front, and which keep chosen criteria below 1.
//!
//! The user guide is docs/placement.md.

pub mod assess;
pub mod backend;
pub mod campaign;
pub mod chromosome;
pub mod count;
pub mod design;
pub mod evaluate;
pub mod hypervolume;
pub mod picks;
pub mod plots;
pub mod report;
pub mod state;

pub use campaign::{Campaign, Settings};
pub use evaluate::{Evaluator, Kind, Outcome, Sources};
