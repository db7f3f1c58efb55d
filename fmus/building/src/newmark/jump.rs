//! A jump of the device forces at the current time (a zero-order-hold actuator command that
//! changes at a sample instant).
//!
//! [`Simulator::step_mut`] takes the loads at the step's end and, through the committed
//! acceleration a_n, those at its start: a force held over [t_k, t_k + T) that jumps at t_k
//! would enter the step as a ramp from the old to the new value (first-order error in h).
//! [`Simulator::jump_device_forces_mut`] instead makes the new forces act from the current
//! time on: the committed loads become `p_n⁺ = p_ground + G F⁺` and the acceleration jumps
//! with them, `a_n⁺ = a_n + M⁻¹ G (F⁺ − F_n)` (G acts on the massive floor DOFs only),
//! displacement and velocity unchanged. Energies: the device input of the next step uses
//! p_n⁺ (the work of a force jump over zero displacement is zero).

use super::Simulator;
use crate::geometry::N_FLOORS;

impl Simulator {
    /// Let `forces` act from the current time on (see the module docs). Non-finite forces
    /// are refused and change nothing.
    pub fn jump_device_forces_mut(
        &mut self,
        forces: &[f64; N_FLOORS],
    ) -> Result<(), super::StepError> {
        if forces.iter().any(|f| !f.is_finite()) {
            return Err(super::StepError::NonFinite);
        }
        let mut delta = [0.0; N_FLOORS];
        for (d, (new, old)) in delta.iter_mut().zip(forces.iter().zip(&self.forces)) {
            *d = new - old;
        }
        // The load increment G ΔF lives on the floor DOFs only (distinct DOFs, one per
        // floor): floor i takes −ΔF_i and, below the roof, +ΔF_{i+1}, summed from +0 in the
        // order of `Frame::add_device_forces` — the same bits as scattering into a zeroed
        // vector, without one.
        for i in 0..N_FLOORS {
            let mut x = 0.0 - delta[i];
            if i + 1 < N_FLOORS {
                x += delta[i + 1];
            }
            if x != 0.0 {
                let k = self.frame.floor_dofs[i];
                let m = self.frame.mass[k];
                if m > 0.0 {
                    self.a[k] += x / m;
                }
                self.p_dev[k] += x;
            }
        }
        self.forces = *forces;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use crate::{Frame, Params, Settings, Simulator};

    /// A force switched on at t = 0 and held: the jump route converges at second order in h
    /// against a fine run, the ramp route (the force given as the first step's end load) at
    /// first order.
    #[test]
    fn held_force_from_a_jump_converges_faster_than_a_ramp() {
        let frame = Frame::benchmark(Params::default());
        let base = Simulator::new(frame, Settings::default()).unwrap();
        let mut f = [0.0; 20];
        f[19] = 5e5;
        f[9] = -3e5;
        let run = |h: f64, jump: bool| {
            let mut s = base.clone();
            s.set_dt_mut(h).unwrap();
            if jump {
                s.jump_device_forces_mut(&f).unwrap();
            }
            let steps = (0.2 / h).round() as usize;
            for _ in 0..steps {
                s.step_mut(0.0, &f).unwrap();
            }
            let k = s.frame.floor_dofs[19];
            s.u[k]
        };
        let fine = run(0.0001, true);
        let e = |h: f64, j: bool| (run(h, j) - fine).abs();
        let (j1, j2) = (e(0.004, true), e(0.002, true));
        let (r1, r2) = (e(0.004, false), e(0.002, false));
        assert!(j2 < j1 / 3.0, "jump: {j1:e} then {j2:e}");
        assert!(r2 > r1 / 3.0, "ramp: {r1:e} then {r2:e}");
        assert!(j2 < r2, "jump {j2:e} vs ramp {r2:e}");
    }

    /// Forces that jump every 5 ms (a held actuator command, here a square wave on two
    /// floors): the RMS floor acceleration read at the 5 ms step ends with the jump
    /// correction of [`crate::Tracker::jump`] agrees with the one read every 0.1 ms to 0.3 %,
    /// while the left limits alone are off by more than that.
    #[test]
    fn rms_of_a_jumping_response_needs_the_jump_correction() {
        use crate::{FloorResponse, Tracker};
        let frame = Frame::benchmark(Params::default());
        let n_el = frame.elements.len();
        let base = Simulator::new(frame, Settings::default()).unwrap();
        let t_ctrl = 0.005;
        let run = |sub: usize, correct: bool| {
            let mut s = base.clone();
            let h = t_ctrl / sub as f64;
            s.set_dt_mut(h).unwrap();
            let mut tr = Tracker::new(n_el);
            let mut r = FloorResponse::of(&s);
            for k in 0..200 {
                let mut f = [0.0; 20];
                let sign = if (k / 3) % 2 == 0 { 1.0 } else { -1.0 };
                f[19] = 4e5 * sign;
                f[9] = -2e5 * sign * (k % 2) as f64;
                s.jump_device_forces_mut(&f).unwrap();
                let after = FloorResponse::of(&s);
                if correct {
                    tr.jump(&r, &after, h);
                }
                for _ in 0..sub {
                    s.step_mut(0.0, &f).unwrap();
                    r = FloorResponse::of(&s);
                    tr.update(&s, &r, h);
                }
            }
            (tr.rms_accel(), tr.rms_base_shear(), tr.peak_accel)
        };
        let fine = run(50, true);
        let with = run(1, true);
        let without = run(1, false);
        let rel = |a: f64, b: f64| (a - b).abs() / b;
        assert!(
            rel(with.0, fine.0) < 3e-3,
            "corrected {} vs {}",
            with.0,
            fine.0
        );
        assert!(
            rel(with.1, fine.1) < 3e-3,
            "corrected {} vs {}",
            with.1,
            fine.1
        );
        assert!(
            rel(without.0, fine.0) > 3e-3,
            "uncorrected {} vs {}",
            without.0,
            fine.0
        );
        // the right limits count for the peak
        assert!(with.2 > without.2, "peaks {} vs {}", with.2, without.2);
    }
}
