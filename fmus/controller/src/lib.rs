//! Semi-active and active control of the 20-storey benchmark building (thesis ch. 4) as
//! plain Rust (no FMI):
//!
//! - [`linalg`]: matrix exponential, zero-order hold, Lyapunov equation;
//! - [`riccati`]: continuous algebraic Riccati equation (sign function + Newton–Kleinman);
//! - [`design_model`]: reduced-order design model (static condensation + modal truncation);
//! - [`lqg`]: LQG regulator and Kalman estimator (eq. 4.25–4.40), discretised;
//! - [`design`]: the versioned JSON design file and the runtime gains;
//! - [`sensors`]: accelerometer noise and quantisation;
//! - [`laws`]: the voltage laws (eq. 4.7–4.23, 4.41) and active clipping;
//! - [`layout`]: devices per storey, the default layouts and their parser;
//! - [`tsk`]: TSKInv, the inverse TSK model law (law 5);
//! - [`runtime`]: the sampled controller;
//! - [`design_cmd`]: the design command (`cosim design`).
//!
//! Conventions: docs/interface-contract.md (SI; storey force positive when it resists positive drift
//! velocity; floor/storey i at index i − 1).

pub mod design;
pub mod design_cmd;
pub mod design_model;
pub mod laws;
pub mod layout;
pub mod linalg;
pub mod lqg;
pub mod matvec;
pub mod profile;
pub mod riccati;
pub mod runtime;
pub mod sensors;
pub mod tsk;

pub use design::{DesignFile, Gains};
pub use design_model::{DesignModel, N};
pub use laws::Law;
pub use layout::{parse_layout, Layout, DEFAULT_LAYOUT, LOWER_STOREYS_LAYOUT};
pub use lqg::Weights;
pub use runtime::{Config, Controller, Inputs, Outputs};

/// Default sensors: floors 2, 4, …, 20.
pub const DEFAULT_SENSORS: [bool; N] = {
    let mut m = [false; N];
    let mut i = 1;
    while i < N {
        m[i] = true;
        i += 2;
    }
    m
};

/// Default number of modes of the design model: all 20 (state dimension 40). With the
/// thesis' acceleration-only weights 8 modes are the least that control the Table 3-4 layout
/// well through El Centro (docs/controller.md, "Design order"); with the drift weight of the
/// default [`Weights`] a truncated design excites its truncated modes (the weight study,
/// docs/controller.md "Weights"), the full one does not.
pub const DEFAULT_MODES: usize = 20;

/// Default control period \[s\].
pub const DEFAULT_DT: f64 = 0.005;
