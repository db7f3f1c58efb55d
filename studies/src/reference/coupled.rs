//! One time step of the frame and its dampers solved together.
//!
//! Over a Newmark average-acceleration step [t_n, t_n + h] every storey drift moves with a
//! constant acceleration, `d(τ) = d_n + ḋ_n τ + (ḋ_{n+1} − ḋ_n) τ² / (2h)` (the scheme's own
//! interpolant, which ends at d_{n+1} = d_n + h(ḋ_n + ḋ_{n+1})/2). The device force F_{n+1}
//! that loads the frame at the end of the step must be the force the damper develops along
//! that motion, and that motion depends on F_{n+1}: the step is the fixed point
//!
//! ```text
//! F = D(S(F)),   S: storey forces → frame step (ground acceleration a_g(t_{n+1})),
//!                D: damper ODEs integrated along the drift ramp of the step (adaptive DP5(4),
//!                   the mr-damper crate's tolerance) with the command voltage held,
//!                   force read at (d_{n+1}, ḋ_{n+1}).
//! ```
//!
//! solved by iteration from the linear extrapolation of the last two steps' forces: the frame
//! is restored to t_n ([`building::Snapshot`]) and stepped again with the new forces until no
//! storey force changes by more than `tol` per device. The iterates are relaxed by Aitken's
//! Δ² (Irons–Tuck: F ← F + ω_k r_k, r_k = D(S(F_k)) − F_k,
//! ω_k = −ω_{k−1} r_{k−1}·(r_k − r_{k−1}) / |r_k − r_{k−1}|², ω_0 = 1, ω clamped to
//! [0.05, 2]). The contraction factor is about
//! (∂F/∂ḋ · h/2 + ∂F/∂d · h²/4) · 2/m_floor ≈ 0.01–0.1 at h = 5 ms for the 1000 kN damper
//! (c ≈ 1.25 MN·s/m at 10 V, pre-yield αA ≈ 0.5 GN/m, m ≈ 2.8e5 kg), so a few iterations
//! reach 1 N. At convergence device force and storey motion agree at every step end, and the
//! damper state has followed the frame's motion inside the step — no zero-order hold of the
//! coupling, no delay: the only approximations left are Newmark's and the damper
//! integrator's, both controlled by h and the tolerances.
//!
//! An active system (ideal actuators) applies the controller's held forces directly.

// Index loops over the storeys mirror the formulas.
#![allow(clippy::needless_range_loop)]

use building::geometry::N_FLOORS;
use building::{FloorResponse, Simulator, Snapshot};
use mr_damper::{Inputs, MrDamper, Ramp};

/// The frame, one damper group per storey with devices, and the coupling iteration.
#[derive(Debug, Clone)]
pub struct Plant {
    /// The frame.
    pub sim: Simulator,
    /// Storey i's group (index i − 1), None without devices or in an active system.
    pub dampers: Vec<Option<MrDamper>>,
    /// Command voltage of each group, held over the step \[V\].
    pub voltage: [f64; N_FLOORS],
    /// Storey forces at the current time \[N\] (damper groups, or the actuators).
    pub forces: [f64; N_FLOORS],
    /// The floor response at the current time.
    pub response: FloorResponse,
    /// Coupling tolerance per device \[N\].
    pub tol: f64,
    /// Coupling iterations allowed per step.
    pub max_iterations: usize,
    /// Frame steps taken, counting repeats (statistics).
    pub frame_steps: u64,
    /// Coupling steps.
    pub steps: u64,
    prev_forces: [f64; N_FLOORS],
    snap: Snapshot,
}

impl Plant {
    /// A plant at rest in equilibrium with `ag0` (no device force at rest).
    pub fn new(mut sim: Simulator, dampers: Vec<Option<MrDamper>>, ag0: f64, tol: f64) -> Self {
        let forces = [0.0; N_FLOORS];
        sim.initialize_mut(ag0, &forces);
        let response = FloorResponse::of(&sim);
        Self {
            sim,
            dampers,
            voltage: [0.0; N_FLOORS],
            forces,
            response,
            tol,
            max_iterations: 100,
            frame_steps: 0,
            steps: 0,
            prev_forces: forces,
            snap: Snapshot::default(),
        }
    }

    /// The step's length (the frame's Newmark step).
    pub fn h(&self) -> f64 {
        self.sim.settings.dt
    }

    /// Advance by the frame's step h to t + h with the ground acceleration `ag1` = a_g(t + h)
    /// and, in an active system, the actuator forces `active` (held over the step).
    pub fn step_mut(&mut self, ag1: f64, active: Option<&[f64; N_FLOORS]>) -> Result<(), String> {
        let h = self.h();
        let t = self.sim.time;
        let fail = |e: building::StepError| format!("frame step at t = {t:.4} s: {e}");
        if let Some(f) = active {
            self.sim.step_mut(ag1, f).map_err(fail)?;
            self.frame_steps += 1;
            self.prev_forces = self.forces;
            self.forces = *f;
            self.response = FloorResponse::of(&self.sim);
            self.steps += 1;
            return Ok(());
        }
        if self.dampers.iter().all(Option::is_none) {
            self.sim.step_mut(ag1, &[0.0; N_FLOORS]).map_err(fail)?;
            self.frame_steps += 1;
            self.response = FloorResponse::of(&self.sim);
            self.steps += 1;
            return Ok(());
        }
        let start = self.response;
        self.sim.save_into(&mut self.snap);
        let mut f = [0.0; N_FLOORS];
        for i in 0..N_FLOORS {
            if self.dampers[i].is_some() {
                f[i] = 2.0 * self.forces[i] - self.prev_forces[i];
            }
        }
        let mut trial: Vec<Option<MrDamper>> = self.dampers.clone();
        let (mut omega, mut r_prev) = (1.0, [0.0; N_FLOORS]);
        for it in 0..=self.max_iterations {
            if it > 0 {
                self.sim.restore_mut(&self.snap);
            }
            self.sim.step_mut(ag1, &f).map_err(fail)?;
            self.frame_steps += 1;
            let end = FloorResponse::of(&self.sim);
            let mut change = 0.0f64;
            let mut next = f;
            for i in 0..N_FLOORS {
                let Some(d0) = &self.dampers[i] else {
                    continue;
                };
                let mut d = d0.clone();
                let ramp = Ramp {
                    x: start.d[i],
                    v: start.dv[i],
                    accel: (end.dv[i] - start.dv[i]) / h,
                };
                d.step_ramp_mut(&ramp, self.voltage[i], h)
                    .map_err(|e| format!("storey {} dampers at t = {t:.4} s: {e}", i + 1))?;
                let fi = d
                    .outputs(&Inputs {
                        x: end.d[i],
                        v: end.dv[i],
                        voltage: self.voltage[i],
                    })
                    .force;
                change = change.max((fi - f[i]).abs() / f64::from(d.n_devices()));
                next[i] = fi;
                trial[i] = Some(d);
            }
            if change <= self.tol {
                self.dampers = trial;
                self.prev_forces = self.forces;
                // the damper forces at the end point (they differ from the frame's load by
                // at most tol per device)
                self.forces = next;
                self.response = end;
                self.steps += 1;
                return Ok(());
            }
            // Aitken's Δ² on the force vector (Irons–Tuck): ω_k = −ω_{k−1}·r_{k−1}·(r_k −
            // r_{k−1}) / |r_k − r_{k−1}|², F ← F + ω_k r_k, plain substitution first
            let mut r = [0.0; N_FLOORS];
            for i in 0..N_FLOORS {
                r[i] = next[i] - f[i];
            }
            if it > 0 {
                let (mut num, mut den) = (0.0, 0.0);
                for i in 0..N_FLOORS {
                    let dr = r[i] - r_prev[i];
                    num += r_prev[i] * dr;
                    den += dr * dr;
                }
                if den > 0.0 {
                    omega = (-omega * num / den).clamp(0.05, 2.0);
                }
            }
            for i in 0..N_FLOORS {
                f[i] += omega * r[i];
            }
            r_prev = r;
        }
        Err(format!(
            "frame–damper coupling did not converge in {} iterations at t = {t:.4} s \
             (h = {h} s, tolerance {} N per device)",
            self.max_iterations, self.tol
        ))
    }
}
