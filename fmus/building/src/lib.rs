//! The 20-storey nonlinear benchmark building (Ohtori et al. 2004) as a plane-frame
//! finite-element model of one N-S moment frame.
//!
//! - [`sections`]: A, I, Z from the nominal dimensions;
//! - [`geometry`]: levels, member schedule, masses, DOF numbering;
//! - [`element`] and [`hinge`]: the elastic beam-column with bilinear (kinematic hardening)
//!   plastic hinges at both ends;
//! - [`frame`]: assembly, P-Δ, the linear model (M, C, K, r, G, floor DOFs);
//! - [`modal`]: undamped modes and Rayleigh damping;
//! - [`monitor_truth`]: tangent frequencies, tangent storey stiffness and hinge state per
//!   storey (the truth for structural health monitoring);
//! - [`banded`]: banded Cholesky;
//! - [`cases`]: the benchmark's ten earthquake cases (records and scales);
//! - [`newmark`]: Newmark average acceleration with Newton iterations (and a snapshot of the
//!   committed state, to take a step again with other loads);
//! - [`pushover`]: static displacement-controlled pushover (first yield, mechanism);
//! - [`response`]: the floor outputs and the running peaks and norms of J1–J10.
//!
//! Ground-motion records are read and interpolated by the `ground-motion` crate
//! (`ground_motion::Record`: `read`, `at`, `resample` to the analysis times).
//!
//! Conventions (docs/interface-contract.md): SI units; floors 1…20; displacements relative to the
//! ground; storey i carries the device force F_i as −F_i on floor i and +F_i on floor i−1.

pub mod banded;
pub mod cases;
pub mod element;
pub mod frame;
pub mod geometry;
pub mod hinge;
pub mod modal;
pub mod monitor_truth;
pub mod newmark;
pub mod pushover;
pub mod response;
pub mod reuse_clone;
pub mod sections;

pub use frame::{Frame, LinearModel, Params};
pub use newmark::{Settings, Simulator, Snapshot, StepError};
pub use response::{FloorResponse, Tracker};
