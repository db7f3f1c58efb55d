//! Online modal identification of a building from measured absolute floor accelerations and
//! the measured ground acceleration: the first lateral modal frequencies and damping ratios,
//! recursively, one update per decimated sample (the 20-storey frame's monitoring).
//!
//! **Method** (chosen by measurement, docs/monitoring.md):
//!
//! 1. Prefilter and decimate ([`filter`]): a 2nd-order Butterworth low-pass at f_c = 2 Hz on
//!    the ground and every floor channel, keep every 20th 5 ms sample (Δt = 100 ms). The same
//!    filter on input and outputs leaves the structural poles unchanged.
//! 2. Multi-output ARX by recursive least squares with exponential forgetting ([`rls`]):
//!    `y_k = Σ_{i=1..p} A_i y_{k−i} + Σ_{i=0..p} b_i ẍ_{g,k−i} + e_k` with y the m measured
//!    absolute floor accelerations, order p = 2, λ = 0.99 (memory Δt/(1−λ) = 10 s).
//!    An order-2 vector AR of m outputs has m modes — the modal model of an m-sensor
//!    structure — so p = 2 fits the physics.
//! 3. Modal map ([`modes`]): the eigenvalues z of the block companion matrix of A_1…A_p,
//!    `f = |ln z|/(2π Δt)`, `ζ = −Re ln z / |ln z|`; the physical modes are those with
//!    Im z > 0, 0 < ζ < 0.25 and 0.05 ≤ f ≤ 2.5 Hz; mode k is the least-damped of them in
//!    the band between the geometric means of the baseline (intact) frequencies
//!    f_{k−1}, f_k, f_{k+1} ([`modes::track`]); none in the band → not identified this step.
//! 4. The identifier runs continuously: the studies' frame runs start with 60 s of ambient
//!    (white, 0.3 m/s² RMS at 5 ms, ≈ 0.04 m/s² in the 0–2 Hz band) ground vibration so that
//!    it has converged on the intact structure at the earthquake's start.
//!
//! **What is identifiable.** From m floor accelerometers and the ground input: at most m modes
//! (frequencies, damping, the mode shapes at the sensor floors); in practice the first 2–3,
//! the ones the ground motion excites above the sensor noise. The tangent storey stiffness of
//! 20 storeys is *not*: 10 sensors cannot separate 20 unknowns, and even with 20 sensors a
//! shear-model inversion of the identified modes is ill-posed for a frame whose stiffness is
//! not a chain of storey springs. The identifier sees an *effective* (secant-like) stiffness
//! averaged over its window: the tangent truth flickers on the time scale of one step as
//! hinges load and unload, and the fitted linear model can only follow averages over a few
//! periods of the mode. Since hinges unload elastically, the tangent (and the estimate)
//! return to the elastic values after yielding; permanent damage (yielded hinges, residual
//! drift) does not show in the frequencies.
//!
//! **Damage alarm** ([`alarm`]): a global stiffness-loss alarm on the identified f2 (f1 added
//! only false alarms, measured): size `d = 1 − (f̂2/f2_ref)²` (the equivalent loss of the
//! mode's stiffness) as a running median over 0.9 s, baseline f2_ref and the scatter of d
//! learnt from excited intact data (20 s settle + 30 s window), confidence z = size / that
//! scatter, an excitation gate on the RMS of the measured floor accelerations, and a hold
//! (1.5 s above d > 0.06, z > 3) before it latches with its time, size and confidence. It
//! flags the *episode* of softening while hinges yield (the frequencies return after it) and
//! does not localise: region 0 = global. Call [`FrequencyAlarm::update`] once per
//! identifier step.
//!
//! **Device forces as inputs** (optional, [`Config::forces`], [`Identifier::push_forces`]):
//! measured device forces F_j, scaled by [`Config::force_scale`], prefiltered and decimated
//! like the ground acceleration, enter the model as further inputs,
//! `… + Σ_j Σ_{i=0..p} c_{j,i} F_{j,k−i}`: a device whose force is measured is then a known
//! input, not a part of the identified dynamics. This needs forces that are not a fixed
//! linear function of the structure's state: a device acting as a linear spring in ambient
//! motion (MR dampers pre-yield) makes its force regressors collinear with the state the AR
//! part describes, and with many such channels no physical pole is left (measured,
//! docs/monitoring.md). Without force channels (the default) every result is bit for bit
//! the single-input model's.
//!
//! **Device response removed** (optional, [`DeviceResponse`]): the measured device forces
//! drive a modal model of the intact structure ([`ForceModel`]: its frequencies, damping, mode
//! shapes, the forces' input path and feedthrough), and its force-driven absolute floor
//! accelerations are subtracted from the measured ones before the prefilter. What is left is
//! the structure's response to the ground acceleration alone, so the identified poles are the
//! bare structure's even when the device forces are a linear function of its state (where
//! fitting them as inputs fails, above). Needs every device force and a model of the intact
//! structure; a loss of stiffness shows in the ground-driven part, the removed part being the
//! intact model's.
//!
//! **Bad sensors** ([`guard`]): [`Guarded`] checks every received sample with the detector
//! shared with chapter 5's identifier ([`sensor_health`]); a stuck, saturated or non-finite
//! floor channel is excluded and the identifier restarted on the others (the modes reported
//! not identified while it resettles), so a bad sensor is reported, never read as a
//! stiffness loss; a channel sound again for the readmission window is readmitted the same
//! way.

pub mod alarm;
pub mod device_response;
pub mod filter;
pub mod guard;
pub mod identifier;
pub mod modes;
pub mod rls;
#[cfg(test)]
mod test_frame;

pub use alarm::{AlarmConfig, AlarmState, FrequencyAlarm};
pub use device_response::{DeviceResponse, ForceModel};
pub use guard::{GuardConfig, Guarded};
pub use identifier::{Config, Identifier};
pub use sensor_health::Status as SensorStatus;
