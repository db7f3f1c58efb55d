//! Damage alarm per storey from the stiffness estimates `k̂_s` and their standard deviations
//! `σ_s` (`sd_k`).
//!
//! # Excitation
//! `g_k = min(1, π_k/(ρ π̄_k))`, the excitation measure of the excitation-aware update
//! ([`crate::excite::Excitation`], same `T_π` and ρ): `π_k` the running power (1 s) of the
//! healthy measured accelerations `Σ a_i²`, `π̄_k` its largest value so far. The data
//! *excite* while `g_k ≥ g_on` ([`G_ON`]).
//!
//! # Baseline `k_ref,s`
//! The parameter `k_ref[s]` when it is > 0; otherwise estimated in the first well-excited
//! window: the first [`T_SETTLE`] s (cumulated) of samples that excite with storey s not
//! frozen ([`crate::masked`]) let the estimate converge; the baseline is the mean of `k̂_s`
//! over the next [`T_BASE`] s of such samples whose estimate is informed,
//! `σ_s ≤ `[`SD_BASE`]`·k̂_s`. Until the baseline exists the storey cannot alarm. The
//! structure must be undamaged during that window (a loss before it becomes the baseline);
//! give `k_ref[s]` when the undamaged stiffness is known.
//!
//! # Rule
//! ```text
//! d_s = 1 − k̂_s / k_ref,s                 alarm_size: the estimated relative stiffness loss
//! z_s = (k_ref,s − k̂_s) / σ_s             alarm_confidence: the drop in standard deviations
//! C_s = d_s > d_min  ∧  z_s > z_min        (defaults d_min = 0.10, z_min = 3)
//! ```
//! A timer τ_s runs while `C_s` holds and the data excite; it is reset when `C_s` fails
//! while the data excite, whenever storey s is frozen and for the first [`T_THAW`] s of
//! excited samples after (a bad sensor never counts towards an alarm, nor the
//! re-convergence after it); while the data do not excite it is held (neither runs nor resets).
//! When `τ_s ≥ T_hold` (default 1 s for the Kalman filters, 2 s for the RLS family: their
//! estimate of an undamaged storey dips 10–15 % for about a second while a damaged
//! neighbour is tracked) the alarm is raised: `alarm[s]` = 1, latched until the
//! identifier is re-initialised, `alarm_time[s]` = the time it was raised (−1 before); the
//! detection delay after a loss at t_d is `alarm_time − t_d`, the hold included.
//! `alarm_size` and `alarm_confidence` are the current `d_s`, `z_s` at every sample once the
//! baseline exists (0 before).

use crate::excite::{Excitation, RHO, T_POWER};

/// Excitation level `g` at or above which the data excite.
pub const G_ON: f64 = 1.0;
/// Settling time \[s\] of well-excited, informed samples before the baseline.
pub const T_SETTLE: f64 = 2.0;
/// Baseline length \[s\] of well-excited, informed samples.
pub const T_BASE: f64 = 1.0;
/// Excited time after a storey was last frozen before it may count towards an alarm \[s\].
pub const T_THAW: f64 = 3.0;
/// Hold time by default \[s\]: Kalman filters, RLS family.
pub const HOLD_KF: f64 = 1.0;
pub const HOLD_RLS: f64 = 2.0;
/// Baseline samples need `σ ≤ SD_BASE·k̂`.
pub const SD_BASE: f64 = 0.10;

/// Settings of the alarm (the FMU's parameters).
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct AlarmSettings {
    /// Relative drop `d_min` \[-\].
    pub threshold: f64,
    /// Significance `z_min` in standard deviations.
    pub z: f64,
    /// Hold time \[s\] (≤ 0: [`HOLD_KF`] for the Kalman filters, [`HOLD_RLS`] for the RLS
    /// family).
    pub hold: f64,
    /// Given baselines per storey (≤ 0: estimated).
    pub k_ref: Vec<f64>,
}

impl Default for AlarmSettings {
    fn default() -> Self {
        Self {
            threshold: 0.10,
            z: 3.0,
            hold: 0.0,
            k_ref: Vec::new(),
        }
    }
}

/// State and outputs of one storey.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct Storey {
    pub k_ref: Option<f64>,
    base_sum: f64,
    base_t: f64,
    base_n: f64,
    timer: f64,
    /// Excited time since the storey was last frozen.
    thawed: f64,
    pub alarm: bool,
    /// Time the alarm was raised (−1 before).
    pub time: f64,
    pub size: f64,
    pub confidence: f64,
}

#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct Alarms {
    pub s: AlarmSettings,
    pub storeys: Vec<Storey>,
    gate: Excitation,
    /// The excitation measure of the last sample.
    pub g: f64,
}

impl Alarms {
    /// `kalman`: the identifier is a Kalman filter (sets the default hold).
    pub fn new(n: usize, dt: f64, mut s: AlarmSettings, kalman: bool) -> Self {
        if s.hold <= 0.0 {
            s.hold = if kalman { HOLD_KF } else { HOLD_RLS };
        }
        let storeys = (0..n)
            .map(|i| {
                let k = s.k_ref.get(i).copied().unwrap_or(0.0);
                Storey {
                    k_ref: (k > 0.0).then_some(k),
                    base_sum: 0.0,
                    base_t: 0.0,
                    base_n: 0.0,
                    timer: 0.0,
                    thawed: f64::INFINITY,
                    alarm: false,
                    time: -1.0,
                    size: 0.0,
                    confidence: 0.0,
                }
            })
            .collect();
        Self {
            s,
            storeys,
            gate: Excitation::with(1, dt, T_POWER, RHO),
            g: 0.0,
        }
    }

    /// One sample at `t` (period `dt`): estimates `k`, `sd`, frozen storeys, and the power
    /// `y2` of the healthy measured accelerations.
    pub fn step(&mut self, t: f64, dt: f64, k: &[f64], sd: &[f64], frozen: &[bool], y2: f64) {
        let g = self.gate.gates(&[y2])[0];
        self.g = g;
        let excite = g >= G_ON;
        for (i, st) in self.storeys.iter_mut().enumerate() {
            let (ki, si) = (k[i], sd[i]);
            let valid = ki.is_finite() && si.is_finite() && ki > 0.0;
            if frozen[i] || !valid {
                st.timer = 0.0;
                if frozen[i] {
                    st.thawed = 0.0;
                }
                continue;
            }
            let Some(kr) = st.k_ref else {
                if excite {
                    st.base_t += dt;
                    if st.base_t > T_SETTLE + 0.5 * dt && si <= SD_BASE * ki {
                        st.base_sum += ki * dt;
                        st.base_n += dt;
                    }
                    if st.base_n >= T_BASE - 0.5 * dt {
                        st.k_ref = Some(st.base_sum / st.base_n);
                    }
                }
                continue;
            };
            st.size = 1.0 - ki / kr;
            st.confidence = if si > 0.0 { (kr - ki) / si } else { 0.0 };
            if !excite {
                continue;
            }
            st.thawed += dt;
            if st.thawed < T_THAW {
                st.timer = 0.0;
                continue;
            }
            if st.size > self.s.threshold && st.confidence > self.s.z {
                st.timer += dt;
                if !st.alarm && st.timer >= self.s.hold - 0.5 * dt {
                    st.alarm = true;
                    st.time = t;
                }
            } else {
                st.timer = 0.0;
            }
        }
    }

    /// Any storey alarmed, and the earliest alarm time (−1 if none).
    pub fn overall(&self) -> (bool, f64) {
        let t = self
            .storeys
            .iter()
            .filter(|s| s.alarm)
            .map(|s| s.time)
            .fold(f64::INFINITY, f64::min);
        (t.is_finite(), if t.is_finite() { t } else { -1.0 })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// k = 10 with sd 0.1 until t_d, then `k_after`; steady excitation.
    fn run(k_after: f64, frozen_from: Option<f64>) -> Alarms {
        let dt = 0.01;
        let mut a = Alarms::new(1, dt, AlarmSettings::default(), true);
        for j in 0..1000 {
            let t = j as f64 * dt;
            let k = if t >= 5.0 { k_after } else { 10.0 };
            let fr = frozen_from.is_some_and(|f| t >= f);
            a.step(t, dt, &[k], &[0.1], &[fr], 1.0);
        }
        a
    }

    #[test]
    fn a_significant_persistent_drop_alarms_after_the_hold_and_a_small_one_does_not() {
        let a = run(7.0, None);
        let s = &a.storeys[0];
        assert!((s.k_ref.unwrap() - 10.0).abs() < 1e-12);
        assert!(s.alarm && (s.time - 6.0).abs() < 0.015, "time {}", s.time);
        assert!((s.size - 0.3).abs() < 1e-12 && (s.confidence - 30.0).abs() < 1e-9);
        assert!(!run(9.5, None).storeys[0].alarm);
        // a frozen storey never alarms
        assert!(!run(7.0, Some(4.0)).storeys[0].alarm);
    }
}
