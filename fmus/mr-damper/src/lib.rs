//! MR damper models of thesis §2.2.2, as plain Rust (no FMI):
//!
//! - [`models::modified_bouc_wen`] — the modified Bouc–Wen model of Spencer et al. (1997),
//!   eq. 2-4 (default);
//! - [`models::bouc_wen`] — the Bouc–Wen model, eq. 2-3;
//! - [`models::bingham`] — the Bingham model, eq. 2-2;
//!
//! all driven through the first-order voltage filter [`filter`] (u̇ = −η(u − v)) and
//! integrated over a communication step with held inputs by the adaptive Dormand–Prince
//! 5(4) scheme of [`integrator`]. [`MrDamper`] is a group of identical devices.
//!
//! Units are SI; the defaults ([`Params::default`]) are the 1000 kN damper of Table 2-1.
//! Sign: the force is positive when it resists positive stroke velocity.
//!
//! ```
//! use mr_damper::{Inputs, ModelKind, MrDamper, Params};
//! let mut d = MrDamper::new(ModelKind::ModifiedBoucWen, Params::default(), 1).unwrap();
//! let inp = Inputs { x: 0.0, v: 0.1, voltage: 10.0 };
//! for _ in 0..100 {
//!     d.step_mut(&inp, 0.005).unwrap();
//! }
//! assert!(d.outputs(&inp).force > 0.0);
//! ```

pub mod damper;
pub mod error;
pub mod filter;
pub mod hysteresis;
pub mod integrator;
pub mod models;
pub mod params;

pub use damper::{Inputs, MrDamper, Outputs, Ramp, DEFAULT_RTOL};
pub use error::DamperError;
pub use integrator::StepStats;
pub use params::{ModelKind, Params};
