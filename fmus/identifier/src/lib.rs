//! Online structural identification (thesis chapter 5) as plain Rust: the `identifier` FMU is
//! a thin adapter over it.
//!
//! | module | algorithm | thesis |
//! |---|---|---|
//! | [`model`] | the user model `ẋ = f(x,u,t)`, `y = h(x,u)`, RK4 map, Jacobians | (5-1) – (5-4) |
//! | [`ekf`] | EKF (Joseph form) and IEKF | (5-5) – (5-13) |
//! | [`ukf`] | UKF and IUKF | (5-14) – (5-20) |
//! | [`rls`] | RLS with a single forgetting factor | (5-26) – (5-33) |
//! | [`mff`] | RLS-MFF, AMFF-RLS, AMFF-RLS-UI | (5-37) – (5-53) |
//! | [`excite`] | excitation-aware (directional) forgetting for the RLS family | Kulhavý 1987 |
//! | [`bias`] | bias compensation of the excitation-aware RLS for noisy regressors | Sagara & Wada 1977 |
//! | [`excite_kf`] | excitation-aware parameter noise for the Kalman filters | |
//! | [`models`] | Bouc–Wen SDOF and N-storey linear joint models | (5-21) – (5-25) |
//! | [`regress`] | RLS regressors from noisy accelerations (leaky integration) | (5-55) – (5-60) |
//! | [`study`] | simulated, noisy measurements from the `shear-building` presets | §5.3.2, §5.4.3 |
//! | [`linalg`] | symmetrisation, Cholesky with jitter, SPD checks | |
//! | [`sensors`] | stuck, saturated and non-finite measurement channels | |
//! | [`masked`] | the update without excluded channels; frozen parameters | |
//! | [`alarm`] | damage alarm from k̂ and its standard deviation | |
//! | [`monitor`] | sensor checks and alarm around an online identifier | |

// Index loops mirror the matrix formulas.
#![allow(clippy::needless_range_loop)]

pub mod alarm;
pub mod bias;
pub mod ekf;
pub mod excite;
pub mod excite_kf;
pub mod linalg;
pub mod masked;
pub mod mff;
pub mod model;
pub mod models;
pub mod monitor;
pub mod online;
pub mod regress;
pub mod rls;
/// The bad-sensor detector, shared with the frame's modal identifier ([`sensor_health`]).
pub use sensor_health as sensors;
pub mod studies;
pub mod study;
pub mod ukf;
mod unknown_input;

pub use ekf::Ekf;
pub use mff::Mff;
pub use model::Model;
pub use rls::Rls;
pub use ukf::{Scaling, SigmaMode, Ukf};
