//! The monolithic reference of the 20-storey benchmark: the nonlinear frame (`building`
//! crate), its MR dampers (`mr-damper`, modified Bouc–Wen, 1000 kN devices, `n_i` per
//! storey) and the sampled controller (`controller`) integrated in one solve in plain Rust,
//! no FMI and no co-simulation exchange.
//!
//! - frame and dampers: one coupled Newmark step of length h ([`coupled`]): the damper ODEs
//!   are integrated along the frame's motion inside the step and the step is iterated until
//!   device force and storey motion agree (tolerance `tol` N per device);
//! - ground motion: `scale · a(t)` of the record (linear interpolation, the `ground-motion`
//!   crate as in the `ground_motion` FMU), a_g(t_{n+1}) at the end of each step (Newmark's
//!   loads at the step ends), the structure at rest in equilibrium with a_g(0) at t = 0;
//! - controller: samples at t_k = k·T (T = `dt_control`, an integer multiple of h) with the
//!   plant's state at t_k — accelerometers (noise, A/D, seed), storey drifts and velocities,
//!   the dampers' forces f(t_k) — and holds its voltages (or, active, its forces) over
//!   [t_k, t_k + T): a zero-order hold with no computation delay, the sampled-data system
//!   the Gauss–Seidel co-simulation tends to as its coupling step shrinks. The voltages reach
//!   the dampers' coils through their first-order filter (the force stays continuous); the
//!   active system's forces jump at t_k ([`building::Simulator::jump_device_forces_mut`],
//!   so the held force is not smeared into a ramp over the step);
//! - evaluation: every step end is a sample of [`crate::evaluation::CaseSignals`] (sample
//!   interval h); J7–J10 from the frame's [`building::Tracker`] updated every step, as the
//!   `building` FMU does. In the active system the floor accelerations jump with the
//!   actuator forces at each t_k: the peaks (J2, J3) also take the values just after the
//!   jumps.
//!
//! The systems, layout, sensors, noise, design model, weights and damper parameters are those
//! of [`crate::benchmark::systems`] and the FMUs' defaults ([`control`]).

pub mod control;
pub mod coupled;
pub mod diagnose;
pub mod ensemble;
mod run;
pub mod study;
pub mod switching;
pub mod yielding;

pub use run::{run_case, run_cases, run_observed, run_with_accelerations, Settings};
