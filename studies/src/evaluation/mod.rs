//! The benchmark's evaluation criteria J1–J17 (Ohtori et al. 2004; thesis §4.5, Table 4-1),
//! computed from the recorded signals of one earthquake case and normalised by the
//! uncontrolled response to the same case. **All definitions are here**; every controller and
//! every table uses them.
//!
//! # Signals and norms
//! A case is recorded at t_k = t₀ + k·h, k = 0…N (communication points). For a signal q:
//! - peak: `max_k |q_k|` (all samples);
//! - normed value: `‖q‖ = sqrt((1/t_f) Σ_{k=1..N} q_k² h)`, the rectangle rule at step ends
//!   (the initial sample is left out), as the building crate's running norms
//!   (`fmus/building/src/response.rs`). t_f is the length of the excitation (the record), not
//!   the run: `cosim benchmark` runs one step longer than the record because the ground
//!   motion reaches the structure through a zero-order hold one step late (see
//!   `results/benchmark/README.md`), and the extra sample is at rest-equivalent zero
//!   excitation. Dividing by t_f keeps the norms those of the record.
//!
//! # Structure (i = storey/floor 1…20, h_i storey height, m_i floor mass of the frame)
//! | J | definition | normaliser (uncontrolled, same case; `normalisers.csv` column) |
//! |---|---|---|
//! | J1 | max_{t,i} \|d_i\|/h_i | δ^max `peak_drift_ratio` |
//! | J2 | max_{t,i} \|a_i\| (absolute floor acceleration) | a^max `peak_accel_m_s2` |
//! | J3 | max_t \|V_b\|, V_b = Σ_i m_i a_i (`base_shear`) | V^max `peak_base_shear_N` |
//! | J4 | max_i ‖d_i‖/h_i | ‖δ‖^max `rms_drift_ratio` |
//! | J5 | max_i ‖a_i‖ | ‖a‖^max `rms_accel_m_s2` |
//! | J6 | ‖V_b‖ | ‖V‖^max `rms_base_shear_N` |
//!
//! # Damage (member ends j; φ curvature, φ_yj = M_yj/EI_j, μ_j = \|φ_j\|/φ_yj)
//! The member-end signals stay inside the building FMU; it reports their running measures and
//! the criteria use the values at the end of the run (definitions in `docs/building.md`):
//! | J | definition | normaliser |
//! |---|---|---|
//! | J7 | max_{t,j} μ_j (`peak_ductility`) | `peak_ductility` |
//! | J8 | max_j E_j/(M_yj φ_yj), E_j plastic work of end j (`energy_norm`, m) | `energy_norm_m` |
//! | J9 | number of member ends that yielded (`plastic_connections`) | `plastic_connections` |
//! | J10 | max_j ‖μ_j‖ (`rms_ductility`, rescaled from the FMU's run time t_r to t_f by sqrt(t_r/t_f)) | `rms_ductility` |
//!
//! A ratio whose normaliser is 0 (an elastic uncontrolled case: J8, J9) is 0 when the
//! controlled value is 0 too (as the thesis prints 0.000) and +∞ otherwise.
//!
//! # Control devices (l = one device; a storey group of n devices shares stroke and force)
//! W is the seismic weight the modelled frame carries: g·Σ (ground + floors 1–20) of the frame
//! masses (half the building's; see [`SEISMIC_WEIGHT_FRAME`]). The devices act on that frame.
//! The thesis divides by the whole building's weight (twice ours) with the same 25 devices,
//! so its J11, J13, J14 compare with ours ÷ 2.
//! | J | definition | normaliser |
//! |---|---|---|
//! | J11 | max_{t,l} \|f_l\| / W (f_l = group force / n) | — |
//! | J12 | max_{t,l} \|y_l\| (stroke = storey drift d_i of the device's storey) | x^max `peak_disp_m` (max_{t,i} \|x_i\|) |
//! | J13 | max_t Σ_l \|f_l ẏ_l\| / W | ẋ^max `peak_vel_m_s` (max_{t,i} \|v_i\|) |
//! | J14 | (1/t_f) Σ_{k=1..N} Σ_l \|f_l ẏ_l\| h / W | ẋ^max `peak_vel_m_s` |
//!
//! P_l = \|f_l ẏ_l\| is the mechanical power the device handles (the `power` output of
//! `mr_damper`, per device, in absolute value); the thesis's P-ON values (J13 ≈ 0.009) are of
//! this size, not of an MR damper's electrical power.
//!
//! # Control system (not normalised)
//! J15 number of devices, J16 number of sensors, J17 dimension of the discrete controller's
//! state (0 for passive and uncontrolled systems).

mod normalisers;
mod table;
#[cfg(test)]
mod tests;

pub use normalisers::{NormaliserTable, Normalisers};
pub use table::{write_csv, write_markdown, CaseColumn};

/// Standard gravity used for the seismic weight [m/s²].
pub const GRAVITY: f64 = 9.81;

/// Storey heights h_1…h_20 of the benchmark frame \[m\]: 18 ft (ground → floor 1), 13 ft above.
pub const STOREY_HEIGHTS: [f64; 20] = {
    let mut h = [13.0 * 0.3048; 20];
    h[0] = 18.0 * 0.3048;
    h
};

/// Seismic mass of the modelled N-S frame \[kg\]: half of ground 5.3122e5, floor 1 5.6332e5,
/// floors 2–19 5.5164e5, roof 5.8376e5 (the building's 1.1608e7 kg, reference sheet).
pub const SEISMIC_MASS_FRAME: f64 = (5.3122e5 + 5.6332e5 + 18.0 * 5.5164e5 + 5.8376e5) / 2.0;

/// W of J11, J13, J14 \[N\]: g × [`SEISMIC_MASS_FRAME`].
pub const SEISMIC_WEIGHT_FRAME: f64 = GRAVITY * SEISMIC_MASS_FRAME;

/// The building's damage measures at the end of a run (outputs of the `building` FMU).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Damage {
    /// max_{t,j} μ_j.
    pub peak_ductility: f64,
    /// max_j ‖μ_j‖ over the FMU's run time `run_time`.
    pub rms_ductility: f64,
    /// max_j E_j/(M_yj φ_yj) \[m\].
    pub energy_norm: f64,
    /// Member ends that yielded.
    pub plastic_connections: f64,
    /// The time over which the FMU accumulated `rms_ductility` \[s\].
    pub run_time: f64,
}

/// One storey's group of identical devices.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct DeviceGroup {
    /// Storey 1…20.
    pub storey: usize,
    /// Devices in the group.
    pub n_devices: u32,
    /// Total force of the group f(t_k) \[N\].
    pub force: Vec<f64>,
    /// Stroke y(t_k) = storey drift \[m\].
    pub stroke: Vec<f64>,
    /// Stroke velocity ẏ(t_k) [m/s].
    pub velocity: Vec<f64>,
}

/// The counts of J15–J17.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct ControlSystem {
    /// J15.
    pub devices: u32,
    /// J16.
    pub sensors: u32,
    /// J17.
    pub controller_states: u32,
}

/// The recorded signals of one case.
#[derive(Debug, Clone, Default)]
pub struct CaseSignals {
    /// Communication step h \[s\].
    pub h: f64,
    /// t_f, the length of the excitation \[s\].
    pub duration: f64,
    /// d_i(t_k), one vector per storey (index i − 1) \[m\].
    pub drift: Vec<Vec<f64>>,
    /// a_i(t_k), one vector per floor [m/s²].
    pub accel: Vec<Vec<f64>>,
    /// V_b(t_k) \[N\].
    pub base_shear: Vec<f64>,
    /// End-of-run damage measures.
    pub damage: Damage,
    /// max_{t,i} |x_i| and max_{t,i} |v_i| (the building's running peaks at the end) [m, m/s].
    pub peak_disp: f64,
    /// See `peak_disp`.
    pub peak_vel: f64,
    /// Device groups (empty: uncontrolled).
    pub devices: Vec<DeviceGroup>,
    /// J15–J17.
    pub control: ControlSystem,
}

/// The unnormalised responses of one case (the numerators of J1–J14).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Responses {
    /// max_{t,i} |d_i|/h_i.
    pub peak_drift_ratio: f64,
    /// max_{t,i} |a_i| [m/s²].
    pub peak_accel: f64,
    /// max_t |V_b| \[N\].
    pub peak_base_shear: f64,
    /// max_i ‖d_i‖/h_i.
    pub rms_drift_ratio: f64,
    /// max_i ‖a_i‖ [m/s²].
    pub rms_accel: f64,
    /// ‖V_b‖ \[N\].
    pub rms_base_shear: f64,
    /// Damage at the end, J10's norm rescaled to t_f.
    pub damage: Damage,
    /// max_{t,i} |x_i| \[m\] (normaliser of J12 when uncontrolled).
    pub peak_disp: f64,
    /// max_{t,i} |v_i| [m/s] (normaliser of J13, J14 when uncontrolled).
    pub peak_vel: f64,
    /// max_{t,l} |f_l| \[N\].
    pub peak_device_force: f64,
    /// max_{t,l} |y_l| \[m\].
    pub peak_stroke: f64,
    /// max_t Σ_l |f_l ẏ_l| \[W\].
    pub peak_power: f64,
    /// (1/t_f) Σ_k Σ_l |f_l ẏ_l| h \[W\].
    pub mean_power: f64,
}

/// max_k |q_k|.
pub fn peak(q: &[f64]) -> f64 {
    q.iter().fold(0.0, |m, &x| m.max(x.abs()))
}

/// ‖q‖ = sqrt((1/t_f) Σ_{k≥1} q_k² h).
pub fn rms(q: &[f64], h: f64, duration: f64) -> f64 {
    if duration <= 0.0 {
        return 0.0;
    }
    (q.iter().skip(1).map(|x| x * x).sum::<f64>() * h / duration).sqrt()
}

/// (1/t_f) Σ_{k≥1} q_k h.
pub fn time_average(q: &[f64], h: f64, duration: f64) -> f64 {
    if duration <= 0.0 {
        return 0.0;
    }
    // `+ 0.0`: the sum of no samples is −0.0.
    q.iter().skip(1).sum::<f64>() * h / duration + 0.0
}

/// num/den with 0/0 = 0 and x/0 = +∞ (x > 0).
pub fn ratio(num: f64, den: f64) -> f64 {
    if den == 0.0 {
        if num == 0.0 {
            0.0
        } else {
            f64::INFINITY
        }
    } else {
        num / den
    }
}

impl CaseSignals {
    /// The numerators of J1–J14; `heights` are h_1…h_n of the recorded storeys.
    pub fn responses(&self, heights: &[f64]) -> Result<Responses, String> {
        if self.drift.len() > heights.len() {
            return Err(format!(
                "{} storey drifts but {} storey heights",
                self.drift.len(),
                heights.len()
            ));
        }
        let (h, tf) = (self.h, self.duration);
        let fold = |it: &mut dyn Iterator<Item = f64>| it.fold(0.0, f64::max);
        let mut r = Responses {
            peak_drift_ratio: fold(&mut self.drift.iter().zip(heights).map(|(d, hi)| peak(d) / hi)),
            peak_accel: fold(&mut self.accel.iter().map(|a| peak(a))),
            peak_base_shear: peak(&self.base_shear),
            rms_drift_ratio: fold(
                &mut self
                    .drift
                    .iter()
                    .zip(heights)
                    .map(|(d, hi)| rms(d, h, tf) / hi),
            ),
            rms_accel: fold(&mut self.accel.iter().map(|a| rms(a, h, tf))),
            rms_base_shear: rms(&self.base_shear, h, tf),
            damage: self.damage,
            peak_disp: self.peak_disp,
            peak_vel: self.peak_vel,
            ..Responses::default()
        };
        if self.damage.run_time > 0.0 && tf > 0.0 {
            r.damage.rms_ductility *= (self.damage.run_time / tf).sqrt();
        }
        let n = self
            .devices
            .iter()
            .map(|g| g.force.len())
            .max()
            .unwrap_or(0);
        let mut power = vec![0.0; n];
        for g in self.devices.iter().filter(|g| g.n_devices > 0) {
            let nd = f64::from(g.n_devices);
            r.peak_device_force = r.peak_device_force.max(peak(&g.force) / nd);
            r.peak_stroke = r.peak_stroke.max(peak(&g.stroke));
            if g.force.len() != g.velocity.len() {
                return Err(format!(
                    "storey {}: force and velocity lengths differ",
                    g.storey
                ));
            }
            // Σ over the group's n devices of |f_l ẏ_l| = |F ẏ| (F = n f_l).
            for (p, (f, v)) in power.iter_mut().zip(g.force.iter().zip(&g.velocity)) {
                *p += (f * v).abs();
            }
        }
        r.peak_power = peak(&power);
        r.mean_power = time_average(&power, h, tf);
        Ok(r)
    }
}

/// J1…J17 of one case (index 0 = J1).
pub type Criteria = [f64; 17];

/// J1–J17 from the responses, the uncontrolled normalisers of the same case, W and the counts.
pub fn criteria(r: &Responses, n: &Normalisers, w: f64, c: ControlSystem) -> Criteria {
    [
        ratio(r.peak_drift_ratio, n.peak_drift_ratio),
        ratio(r.peak_accel, n.peak_accel),
        ratio(r.peak_base_shear, n.peak_base_shear),
        ratio(r.rms_drift_ratio, n.rms_drift_ratio),
        ratio(r.rms_accel, n.rms_accel),
        ratio(r.rms_base_shear, n.rms_base_shear),
        ratio(r.damage.peak_ductility, n.peak_ductility),
        ratio(r.damage.energy_norm, n.energy_norm),
        ratio(r.damage.plastic_connections, n.plastic_connections),
        ratio(r.damage.rms_ductility, n.rms_ductility),
        ratio(r.peak_device_force, w),
        ratio(r.peak_stroke, n.peak_disp),
        ratio(r.peak_power, n.peak_vel * w),
        ratio(r.mean_power, n.peak_vel * w),
        f64::from(c.devices),
        f64::from(c.sensors),
        f64::from(c.controller_states),
    ]
}

/// The "Max" column: the maximum of each criterion over the cases (NaN-free inputs).
pub fn worst_case(cases: &[Criteria]) -> Criteria {
    let mut m: Criteria = [0.0; 17];
    for c in cases {
        for (a, b) in m.iter_mut().zip(c) {
            *a = a.max(*b);
        }
    }
    m
}

/// The responses of an uncontrolled run as normalisers (the same definitions both ways).
pub fn normalisers_from(r: &Responses) -> Normalisers {
    Normalisers {
        peak_drift_ratio: r.peak_drift_ratio,
        peak_accel: r.peak_accel,
        peak_base_shear: r.peak_base_shear,
        peak_disp: r.peak_disp,
        peak_vel: r.peak_vel,
        rms_drift_ratio: r.rms_drift_ratio,
        rms_accel: r.rms_accel,
        rms_base_shear: r.rms_base_shear,
        peak_ductility: r.damage.peak_ductility,
        rms_ductility: r.damage.rms_ductility,
        energy_norm: r.damage.energy_norm,
        plastic_connections: r.damage.plastic_connections,
    }
}
