//! Damage alarm from the identified modal frequencies: a global stiffness-loss alarm with a
//! hold rule, called once per identifier step.
//!
//! # Size and confidence
//! For each monitored mode k (default: mode 2 only, docs/monitoring.md) with baseline
//! frequency `f_ref,k`, the equivalent stiffness loss and its significance are
//!
//! ```text
//! d_k = 1 − (f̂_k / f_ref,k)²          (f ∝ √k: the loss of the mode's modal stiffness)
//! D_k = median of the last n_med values of d_k    (running median, robust to one-step outliers)
//! z_k = D_k / s_k                      s_k = max(s_min, sd of d_k over the baseline window)
//! ```
//!
//! The running median (n_med steps, default 9 = 0.9 s) removes the single-step jumps of the
//! tracked pole (one step to a neighbouring or spurious pole) that would otherwise both
//! reset the hold inside a real drop and, with a short hold, raise an alarm on their own.
//!
//! # Excitation gate
//! The data *excite* while the running RMS of the measured floor accelerations,
//! `a = √ms`, `ms ← ms + α (a_step² − ms)`, `α = min(1, Δt/T_g)`, is at least `a_min`:
//! below it the estimates are driven by sensor noise. `a_step` is the RMS of the measured
//! floor accelerations over the identifier step (the caller's `rms_a`).
//!
//! # Baseline
//! The first `settle` seconds of excited steps with the mode identified let the identifier
//! converge; the next `window` seconds of such steps are the baseline window: `f_ref,k` is
//! the given baseline when > 0, else the mean of f̂_k over the window, and
//! `s_k = max(s_min, √var(f̂_k²) / f_ref,k²)`. Until the window is complete the mode cannot
//! alarm. The structure must be intact during it (a loss before becomes the baseline).
//!
//! **Stable baseline.** The window completes only if its scatter resolves the alarm's
//! threshold, `s_k ≤ s_max` (default 0.02 = d_min / z_min at the defaults: a baseline that
//! wanders by z_min · s_k > d_min cannot tell a drop of d_min from its own wander). Otherwise
//! the window slides — the oldest step leaves, the next excited, identified step enters —
//! and the test is repeated at every such step; the mode arms at the first window of
//! `window` seconds whose scatter is below the bound (the sums of that window are formed
//! from its values in order, so the first window is summed exactly as without the test).
//!
//! # Rule
//! `C_k = D_k > d_min ∧ z_k > z_min`. A timer τ_k runs while `C_k` holds and the data
//! excite; it is reset when `C_k` fails (or the mode is not identified) while the data
//! excite, and held (neither runs nor resets) while they do not, so an unexcited stretch
//! can never raise the alarm. When `τ_k ≥ T_hold` the alarm is raised and latched (until
//! [`FrequencyAlarm::reset`]): `time` = the step it was raised, `mode` = k (1-based),
//! `size` = the peak of `D_k` while `C_k` held from then on, `confidence` = `z_k` at that
//! peak. The detection delay after a loss at t_d is `time − t_d`, the hold included.
//!
//! # Region
//! A modal frequency is a property of the whole structure: the alarm is global
//! (`region` = 0). Localising from the mode shapes at the sensor floors was not attempted:
//! on the benchmark frame the windowed truth loses stiffness in every storey at once
//! (docs/monitoring.md).

use crate::identifier::Identifier;

/// Settings of the alarm (the FMU's parameters).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct AlarmConfig {
    /// Monitored modes, 0-based indices of the identifier's tracked modes (1 = f2).
    pub modes: Vec<usize>,
    /// Size threshold `d_min` (equivalent stiffness loss) \[-\].
    pub threshold: f64,
    /// Significance `z_min` in baseline standard deviations.
    pub z_min: f64,
    /// Hold time `T_hold` \[s\].
    pub hold: f64,
    /// Excitation gate `a_min` on the running RMS of the measured floor accelerations
    /// \[m/s²\].
    pub a_min: f64,
    /// Time constant `T_g` of the running RMS \[s\].
    pub gate_time: f64,
    /// Excited, identified time before the baseline window \[s\].
    pub settle: f64,
    /// Length of the baseline window \[s\].
    pub window: f64,
    /// Floor `s_min` on the baseline standard deviation of the size \[-\].
    pub sd_min: f64,
    /// Length `n_med` of the running median of the size, in identifier steps (1 = none).
    pub median: usize,
    /// Bound `s_max` on the baseline's scatter `s_k`: the baseline window completes only
    /// when `s_k ≤ s_max`, else it slides on \[-\].
    pub sd_max: f64,
}

impl Default for AlarmConfig {
    /// The values chosen by measurement (docs/monitoring.md).
    fn default() -> Self {
        Self {
            modes: vec![1],
            threshold: 0.06,
            z_min: 3.0,
            hold: 1.5,
            a_min: 0.05,
            gate_time: 1.0,
            settle: 20.0,
            window: 30.0,
            sd_min: 0.002,
            median: 9,
            sd_max: 0.02,
        }
    }
}

impl AlarmConfig {
    /// Checks the settings; an error names the bad one.
    pub fn validate(&self) -> Result<(), String> {
        if self.modes.is_empty() {
            return Err("the alarm needs at least one monitored mode".into());
        }
        for (i, m) in self.modes.iter().enumerate() {
            if self.modes[..i].contains(m) {
                return Err(format!("monitored mode {} listed twice", m + 1));
            }
        }
        let pos = |v: f64, name: &str| {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(format!("alarm {name} must be finite and > 0, got {v}"))
            }
        };
        let nonneg = |v: f64, name: &str| {
            if v.is_finite() && v >= 0.0 {
                Ok(())
            } else {
                Err(format!("alarm {name} must be finite and ≥ 0, got {v}"))
            }
        };
        if !(self.threshold > 0.0 && self.threshold < 1.0) {
            return Err(format!(
                "alarm threshold must lie in (0, 1), got {}",
                self.threshold
            ));
        }
        nonneg(self.z_min, "z_min")?;
        nonneg(self.hold, "hold time")?;
        nonneg(self.a_min, "excitation gate")?;
        pos(self.gate_time, "gate time constant")?;
        nonneg(self.settle, "settling time")?;
        pos(self.window, "baseline window")?;
        pos(self.sd_min, "sd floor")?;
        pos(self.sd_max, "sd bound")?;
        if self.sd_max < self.sd_min {
            return Err(format!(
                "alarm sd bound {} must not be below the sd floor {}",
                self.sd_max, self.sd_min
            ));
        }
        if self.median == 0 || self.median > 1000 {
            return Err(format!(
                "alarm median length must lie in 1…1000 steps, got {}",
                self.median
            ));
        }
        Ok(())
    }
}

/// The outputs after a step; every field is finite.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct AlarmState {
    /// Latched alarm.
    pub alarm: bool,
    /// Time the alarm was raised \[s\] (−1 before).
    pub time: f64,
    /// Peak equivalent stiffness loss of the alarming mode while its condition held after
    /// the alarm (0 before).
    pub size: f64,
    /// `z` at that peak (0 before).
    pub confidence: f64,
    /// The mode that raised the alarm, 1-based (0 before).
    pub mode: usize,
    /// Region: 0 = global (always; a frequency alarm does not localise).
    pub region: usize,
    /// The largest current size over the monitored modes (0 until the baselines exist).
    pub current_size: f64,
    /// `z` of that mode now.
    pub current_confidence: f64,
    /// The condition `C_k` holds for some mode now, with the data exciting.
    pub active: bool,
    /// The data excite now.
    pub excited: bool,
    /// Every monitored mode has its baseline.
    pub ready: bool,
    /// Time the last monitored mode completed its baseline \[s\] (−1 before).
    #[serde(default = "not_yet")]
    pub ready_time: f64,
}

fn not_yet() -> f64 {
    -1.0
}

impl AlarmState {
    fn quiet() -> Self {
        Self {
            alarm: false,
            time: -1.0,
            size: 0.0,
            confidence: 0.0,
            mode: 0,
            region: 0,
            current_size: 0.0,
            current_confidence: 0.0,
            active: false,
            excited: false,
            ready: false,
            ready_time: -1.0,
        }
    }
}

/// Baseline accumulation and timer of one monitored mode.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
struct Track {
    given: Option<f64>,
    f_ref: f64,
    sd: f64,
    ready: bool,
    /// `s_k` of the last complete baseline window tested (the accepted one once ready;
    /// 0 before the first).
    #[serde(default)]
    tested_sd: f64,
    settled: f64,
    n: f64,
    s1: f64,
    s2: f64,
    s4: f64,
    /// The frequencies of the baseline window so far, oldest first (emptied once ready).
    win: std::collections::VecDeque<f64>,
    timer: f64,
    /// The last `n_med` sizes (ring), and the next slot.
    recent: Vec<f64>,
    next: usize,
}

impl Track {
    /// Drops the oldest frequency of the baseline window and forms the sums of the rest
    /// from its values in order.
    fn slide(&mut self) {
        self.win.pop_front();
        (self.n, self.s1, self.s2, self.s4) = (0.0, 0.0, 0.0, 0.0);
        for &f in &self.win {
            let f2 = f * f;
            self.n += 1.0;
            self.s1 += f;
            self.s2 += f2;
            self.s4 += f2 * f2;
        }
    }
}

/// The alarm's state.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct FrequencyAlarm {
    /// Its settings.
    pub config: AlarmConfig,
    tracks: Vec<Track>,
    ms: Option<f64>,
    state: AlarmState,
}

impl FrequencyAlarm {
    /// A fresh alarm. `baseline`: `f_ref` per monitored mode \[Hz\], in the order of
    /// `config.modes` (0 = learn it in the baseline window); empty: learn all.
    pub fn new(config: AlarmConfig, baseline: &[f64]) -> Result<Self, String> {
        config.validate()?;
        if !baseline.is_empty() && baseline.len() != config.modes.len() {
            return Err(format!(
                "alarm baseline has {} frequencies for {} monitored modes",
                baseline.len(),
                config.modes.len()
            ));
        }
        if let Some(b) = baseline.iter().find(|b| !(b.is_finite() && **b >= 0.0)) {
            return Err(format!(
                "alarm baseline frequency must be finite and ≥ 0 (0 = learn), got {b}"
            ));
        }
        let tracks = (0..config.modes.len())
            .map(|j| {
                let b = baseline.get(j).copied().unwrap_or(0.0);
                Track {
                    given: (b > 0.0).then_some(b),
                    f_ref: 0.0,
                    sd: 0.0,
                    ready: false,
                    tested_sd: 0.0,
                    settled: 0.0,
                    n: 0.0,
                    s1: 0.0,
                    s2: 0.0,
                    s4: 0.0,
                    win: std::collections::VecDeque::new(),
                    timer: 0.0,
                    recent: Vec::with_capacity(config.median),
                    next: 0,
                }
            })
            .collect();
        Ok(Self {
            config,
            tracks,
            ms: None,
            state: AlarmState::quiet(),
        })
    }

    /// Back to the fresh state (baselines forgotten, alarm cleared).
    pub fn reset(&mut self) {
        let given: Vec<f64> = self.tracks.iter().map(|t| t.given.unwrap_or(0.0)).collect();
        *self = Self::new(self.config.clone(), &given).expect("settings checked in new");
    }

    /// One identifier step at time `t`: reads the tracked frequencies of the monitored modes
    /// from `id` (a mode index beyond the identifier's tracked modes is never identified,
    /// so it never alarms) with `rms_a` the RMS of the measured floor accelerations over
    /// the step \[m/s²\].
    pub fn update(&mut self, t: f64, id: &Identifier, rms_a: f64) -> &AlarmState {
        let f: Vec<f64> = self.config.modes.iter().map(|&k| id.frequency(k)).collect();
        self.step(t, id.config.dt(), &f, rms_a)
    }

    /// The same from the frequencies `f` of the monitored modes (order of `config.modes`,
    /// NaN = not identified) and the step `dt` \[s\]. A non-finite `t` or a `dt` that is
    /// not finite and > 0 leaves the state as it was.
    pub fn step(&mut self, t: f64, dt: f64, f: &[f64], rms_a: f64) -> &AlarmState {
        if !(t.is_finite() && dt.is_finite() && dt > 0.0) {
            return &self.state;
        }
        let c = &self.config;
        let a2 = if rms_a.is_finite() {
            rms_a * rms_a
        } else {
            0.0
        };
        let ms = match self.ms {
            None => a2,
            Some(ms) => ms + (dt / c.gate_time).min(1.0) * (a2 - ms),
        };
        self.ms = Some(ms);
        let excited = ms.sqrt() >= c.a_min;
        let st = &mut self.state;
        st.excited = excited;
        st.active = false;
        let (mut cur_d, mut cur_z) = (f64::NEG_INFINITY, 0.0);
        for (j, tr) in self.tracks.iter_mut().enumerate() {
            let fj = f.get(j).copied().unwrap_or(f64::NAN);
            let valid = fj.is_finite() && fj > 0.0;
            if !tr.ready {
                if excited && valid {
                    tr.settled += dt;
                    if tr.settled > c.settle + 0.5 * dt {
                        let f2 = fj * fj;
                        tr.n += 1.0;
                        tr.s1 += fj;
                        tr.s2 += f2;
                        tr.s4 += f2 * f2;
                        tr.win.push_back(fj);
                        if tr.n * dt >= c.window - 0.5 * dt {
                            let f_ref = tr.given.unwrap_or(tr.s1 / tr.n);
                            let var = (tr.s4 / tr.n - (tr.s2 / tr.n).powi(2)).max(0.0);
                            let sd = (var.sqrt() / (f_ref * f_ref)).max(c.sd_min);
                            tr.tested_sd = sd;
                            if sd <= c.sd_max {
                                (tr.f_ref, tr.sd, tr.ready) = (f_ref, sd, true);
                                tr.win = std::collections::VecDeque::new();
                            } else {
                                tr.slide();
                            }
                        }
                    }
                }
                continue;
            }
            if valid {
                let d = 1.0 - (fj / tr.f_ref).powi(2);
                if tr.recent.len() < c.median {
                    tr.recent.push(d);
                } else {
                    tr.recent[tr.next] = d;
                }
                tr.next = (tr.next + 1) % c.median;
            }
            let d = median(&tr.recent);
            let z = d / tr.sd;
            if d > cur_d {
                (cur_d, cur_z) = (d, z);
            }
            if !excited {
                continue;
            }
            if valid && d > c.threshold && z > c.z_min {
                tr.timer += dt;
                st.active = true;
                if !st.alarm && tr.timer >= c.hold - 0.5 * dt {
                    st.alarm = true;
                    st.time = t;
                    st.mode = c.modes[j] + 1;
                    st.size = d;
                    st.confidence = z;
                } else if st.alarm && st.mode == c.modes[j] + 1 && d > st.size {
                    st.size = d;
                    st.confidence = z;
                }
            } else {
                tr.timer = 0.0;
            }
        }
        let ready = self.tracks.iter().all(|t| t.ready);
        if ready && !st.ready {
            st.ready_time = t;
        }
        st.ready = ready;
        if cur_d.is_finite() {
            st.current_size = cur_d;
            st.current_confidence = cur_z;
        }
        &self.state
    }

    /// The outputs of the last step.
    pub fn state(&self) -> &AlarmState {
        &self.state
    }

    /// Baseline `f_ref` per monitored mode \[Hz\] (NaN until learnt).
    pub fn baseline(&self) -> Vec<f64> {
        self.tracks
            .iter()
            .map(|t| if t.ready { t.f_ref } else { f64::NAN })
            .collect()
    }

    /// Scatter `s_k` of the last complete baseline window tested per monitored mode: the
    /// accepted window's once the mode is ready, before that the last window that was
    /// rejected for `s_k > s_max` (0 before the first complete window). It tells a user
    /// why the alarm is not ready: the baseline wanders more than the bound.
    pub fn window_sd(&self) -> Vec<f64> {
        self.tracks.iter().map(|t| t.tested_sd).collect()
    }

    /// Baseline standard deviation `s_k` of the size per monitored mode (NaN until learnt).
    pub fn baseline_sd(&self) -> Vec<f64> {
        self.tracks
            .iter()
            .map(|t| if t.ready { t.sd } else { f64::NAN })
            .collect()
    }
}

/// The median of `v` (0 when empty).
fn median(v: &[f64]) -> f64 {
    if v.is_empty() {
        return 0.0;
    }
    let mut w = v.to_vec();
    w.sort_by(f64::total_cmp);
    let n = w.len();
    if n % 2 == 1 {
        w[n / 2]
    } else {
        0.5 * (w[n / 2 - 1] + w[n / 2])
    }
}

#[cfg(test)]
mod tests;
