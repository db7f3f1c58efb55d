//! Floor outputs and the running peaks and norms behind the criteria J1–J10.
//!
//! For floors/storeys i = 1…20 (floor 0 = ground, x_0 = 0):
//! `x_i`, `v_i` relative to the ground, `a_i = ü_i + a_g` absolute, `d_i = x_i − x_{i−1}`,
//! `dv_i = v_i − v_{i−1}`, base shear `V_b = Σ_i m_i a_i` (frame masses).
//!
//! Running norms use `‖q‖ = sqrt((1/t) Σ_k q_k² h)` over the steps so far (rectangle rule at
//! step ends). Damage measures (definitions in one place, `docs/building.md`):
//! - curvature ductility of a member end `μ = |M/EI + θ_p/L_p| / (M_y/EI)`;
//!   `peak_ductility = max_{t,j} μ_j` (J7), `rms_ductility = max_j ‖μ_j‖` (J10);
//! - `hysteretic_energy = Σ_j W_j` (plastic work of all hinges \[J\]) and
//!   `energy_norm = max_j W_j / (M_yj φ_yj)` \[m\] (J8);
//! - `plastic_connections`: member ends that have yielded (θ_p ≠ 0) at least once (J9).

use crate::geometry::{storey_height, GROUND, N_FLOORS};
use crate::newmark::Simulator;

/// Outputs at the current time.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub struct FloorResponse {
    pub a: [f64; N_FLOORS],
    pub x: [f64; N_FLOORS],
    pub v: [f64; N_FLOORS],
    pub d: [f64; N_FLOORS],
    pub dv: [f64; N_FLOORS],
    pub base_shear: f64,
}

impl FloorResponse {
    pub fn of(sim: &Simulator) -> Self {
        let mut r = Self::default();
        let f = &sim.frame;
        for i in 0..N_FLOORS {
            let k = f.floor_dofs[i];
            r.x[i] = sim.u[k];
            r.v[i] = sim.v[k];
            r.a[i] = sim.a[k] + sim.ag;
            let (x0, v0) = if i == 0 {
                (0.0, 0.0)
            } else {
                (r.x[i - 1], r.v[i - 1])
            };
            r.d[i] = r.x[i] - x0;
            r.dv[i] = r.v[i] - v0;
            r.base_shear += f.floor_mass[i] * r.a[i];
        }
        r
    }
}

/// The drift ratios d_i / h_i of the storeys.
fn drift_ratios(r: &FloorResponse) -> [f64; N_FLOORS] {
    std::array::from_fn(|i| r.d[i] / storey_i_height(i + 1))
}

/// Height of storey i (1…20) \[m\].
pub fn storey_i_height(i: usize) -> f64 {
    storey_height(GROUND + i - 1)
}

/// Running peaks and norms.
#[derive(Debug, serde::Serialize, serde::Deserialize)]
pub struct Tracker {
    pub duration: f64,
    pub peak_drift_ratio: f64,
    pub peak_accel: f64,
    pub peak_base_shear: f64,
    pub peak_disp: f64,
    pub peak_vel: f64,
    /// Per-floor peaks (envelopes): |d_i|/h_i and |a_i|.
    pub drift_envelope: [f64; N_FLOORS],
    pub accel_envelope: [f64; N_FLOORS],
    sum_drift2: [f64; N_FLOORS],
    sum_accel2: [f64; N_FLOORS],
    sum_shear2: f64,
    hinge_peak: Vec<[f64; 2]>,
    hinge_sum2: Vec<[f64; 2]>,
}

crate::clone_by_fields!(Tracker {
    duration,
    peak_drift_ratio,
    peak_accel,
    peak_base_shear,
    peak_disp,
    peak_vel,
    drift_envelope,
    accel_envelope,
    sum_drift2,
    sum_accel2,
    sum_shear2,
    hinge_peak,
    hinge_sum2,
});

impl Tracker {
    pub fn new(n_elements: usize) -> Self {
        Self {
            duration: 0.0,
            peak_drift_ratio: 0.0,
            peak_accel: 0.0,
            peak_base_shear: 0.0,
            peak_disp: 0.0,
            peak_vel: 0.0,
            drift_envelope: [0.0; N_FLOORS],
            accel_envelope: [0.0; N_FLOORS],
            sum_drift2: [0.0; N_FLOORS],
            sum_accel2: [0.0; N_FLOORS],
            sum_shear2: 0.0,
            hinge_peak: vec![[0.0; 2]; n_elements],
            hinge_sum2: vec![[0.0; 2]; n_elements],
        }
    }

    /// Account for a jump of the response at the current time (device forces that jump,
    /// [`Simulator::jump_device_forces_mut`]) from `before` (the left limit, the end of the
    /// last step, already accounted for) to `after` (the right limit), ahead of steps of
    /// length `dt_next`.
    ///
    /// The peaks take the right limit. The mean squares are sums over the step ends,
    /// Σ q(t_k)² dt: for a continuous q that is the trapezoidal rule up to the end terms
    /// (the half weights of the interior points telescope), but across a jump the
    /// trapezoidal rule weighs the right limit, `dt/2 (q⁺(t_k)² + q(t_k + dt)²)` for the next
    /// step. Adding `dt/2 (q⁺² − q⁻²)` at every jump keeps the sums equal to the trapezoidal
    /// rule of the jumping signal (second order in dt) instead of reading it by its left
    /// limits only (a first-order error that does not vanish with the number of jumps:
    /// one jump per control step).
    pub fn jump(&mut self, before: &FloorResponse, after: &FloorResponse, dt_next: f64) {
        // the displacements do not jump, so the drift sums need no correction
        self.take_peaks(after, &drift_ratios(after));
        let w = 0.5 * dt_next;
        for (s, (a1, a0)) in self
            .sum_accel2
            .iter_mut()
            .zip(after.a.iter().zip(&before.a))
        {
            *s += w * (a1 * a1 - a0 * a0);
        }
        let (v1, v0) = (after.base_shear, before.base_shear);
        self.sum_shear2 += w * (v1 * v1 - v0 * v0);
    }

    /// Account for the step just taken (of length `dt`) with its end-of-step response.
    pub fn update(&mut self, sim: &Simulator, r: &FloorResponse, dt: f64) {
        self.duration += dt;
        let drift = drift_ratios(r);
        self.take_peaks(r, &drift);
        for (i, &dr) in drift.iter().enumerate() {
            self.sum_drift2[i] += dr * dr * dt;
            self.sum_accel2[i] += r.a[i] * r.a[i] * dt;
        }
        self.sum_shear2 += r.base_shear * r.base_shear * dt;
        for (k, (e, s)) in sim.frame.elements.iter().zip(&sim.elements).enumerate() {
            let mu = e.hinge.ductilities(s.hinge.moment, s.hinge.theta_p);
            let ends = self.hinge_peak[k].iter_mut().zip(&mut self.hinge_sum2[k]);
            for ((peak, sum2), mu) in ends.zip(mu) {
                *peak = peak.max(mu);
                *sum2 += mu * mu * dt;
            }
        }
    }

    /// The running peaks and envelopes with the response `r`.
    fn take_peaks(&mut self, r: &FloorResponse, drift: &[f64; N_FLOORS]) {
        for (i, &dr) in drift.iter().enumerate() {
            self.drift_envelope[i] = self.drift_envelope[i].max(dr.abs());
            self.accel_envelope[i] = self.accel_envelope[i].max(r.a[i].abs());
            self.peak_disp = self.peak_disp.max(r.x[i].abs());
            self.peak_vel = self.peak_vel.max(r.v[i].abs());
        }
        self.peak_drift_ratio = self.drift_envelope.iter().fold(0.0, |m, &x| m.max(x));
        self.peak_accel = self.accel_envelope.iter().fold(0.0, |m, &x| m.max(x));
        self.peak_base_shear = self.peak_base_shear.max(r.base_shear.abs());
    }

    fn rms(sum: f64, t: f64) -> f64 {
        if t > 0.0 {
            (sum / t).sqrt()
        } else {
            0.0
        }
    }

    /// The largest of `xs` (and 0), over four lanes so that it vectorises. A maximum is
    /// exact in any order, and `x > m` skips a NaN as `f64::max` does: the same bits as
    /// `fold(0.0, f64::max)`.
    fn max_of(xs: &[f64]) -> f64 {
        let mut m4 = [0.0f64; 4];
        let chunks = xs.chunks_exact(4);
        let rest = chunks.remainder();
        for c in chunks {
            for l in 0..4 {
                m4[l] = if c[l] > m4[l] { c[l] } else { m4[l] };
            }
        }
        rest.iter()
            .chain(&m4)
            .fold(0.0, |m, &x| if x > m { x } else { m })
    }

    /// The largest norm of a family of sums: `max_j sqrt(s_j / t) = sqrt(max_j s_j / t)`
    /// to the last bit (s_j ≥ 0, t > 0: a correctly rounded division by t and square root
    /// never reverse an order), so one division and one root instead of one per member.
    fn max_rms(sums: &[f64], t: f64) -> f64 {
        Self::rms(Self::max_of(sums), t)
    }

    /// max_i ‖d_i‖/h_i.
    pub fn rms_drift_ratio(&self) -> f64 {
        Self::max_rms(&self.sum_drift2, self.duration)
    }

    /// max_i ‖a_i‖.
    pub fn rms_accel(&self) -> f64 {
        Self::max_rms(&self.sum_accel2, self.duration)
    }

    /// ‖V_b‖.
    pub fn rms_base_shear(&self) -> f64 {
        Self::rms(self.sum_shear2, self.duration)
    }

    /// Peak so far of the curvature ductility of each member end (element order).
    pub fn hinge_peaks(&self) -> &[[f64; 2]] {
        &self.hinge_peak
    }

    /// max_{t,j} μ_j.
    pub fn peak_ductility(&self) -> f64 {
        Self::max_of(self.hinge_peak.as_flattened())
    }

    /// max_j ‖μ_j‖.
    pub fn rms_ductility(&self) -> f64 {
        Self::max_rms(self.hinge_sum2.as_flattened(), self.duration)
    }
}

/// Damage totals that come straight from the simulator state.
pub fn hysteretic_energy(sim: &Simulator) -> f64 {
    sim.hinge_work.iter().flatten().sum()
}

/// max_j W_j / (M_yj φ_yj) \[m\].
pub fn energy_norm(sim: &Simulator) -> f64 {
    sim.frame
        .elements
        .iter()
        .zip(&sim.hinge_work)
        .flat_map(|(e, w)| {
            let myphiy = e.hinge.my * e.hinge.my / e.hinge.ei;
            w.map(|wa| wa / myphiy)
        })
        .fold(0.0, f64::max)
}

/// Member ends that have yielded so far.
pub fn plastic_connections(sim: &Simulator) -> usize {
    sim.elements
        .iter()
        .map(|s| s.hinge.theta_p.iter().filter(|&&t| t != 0.0).count())
        .sum()
}

#[cfg(test)]
mod tests {
    use super::Tracker;

    /// The lane maxima give the bits of the per-member definitions (`fold(0.0, f64::max)`
    /// of the values, of `sqrt(s/t)`), for every remainder length and with NaN and zeros.
    #[test]
    fn lane_maxima_match_the_definitions() {
        let mut x = 0x2545_f491_4f6c_dd1du64;
        for len in 0..40 {
            for trial in 0..50 {
                let v: Vec<f64> = (0..len)
                    .map(|k| {
                        x ^= x << 13;
                        x ^= x >> 7;
                        x ^= x << 17;
                        match (x % 11, trial % 3) {
                            (0, 0) => f64::NAN,
                            (1, _) => 0.0,
                            _ => (x >> 11) as f64 * 2f64.powi(-53) * 10f64.powi(k % 7 - 3),
                        }
                    })
                    .collect();
                let want = v.iter().fold(0.0, |m: f64, &y| m.max(y));
                assert_eq!(Tracker::max_of(&v).to_bits(), want.to_bits(), "{v:?}");
                let finite: Vec<f64> = v.iter().copied().filter(|y| !y.is_nan()).collect();
                for t in [0.005, 1.0, 53.74, 0.0] {
                    let want = finite
                        .iter()
                        .map(|&s| Tracker::rms(s, t))
                        .fold(0.0, f64::max);
                    let got = Tracker::max_rms(&finite, t);
                    assert_eq!(got.to_bits(), want.to_bits(), "t = {t}, {finite:?}");
                }
            }
        }
    }
}
