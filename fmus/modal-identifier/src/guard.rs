//! The identifier behind a bad-sensor check: a floor accelerometer that goes silent (stuck
//! at one value), saturates (clipped at ±L) or delivers a non-finite value is detected by
//! the shared detector ([`sensor_health`], the rules of chapter 5's identifier), reported,
//! and excluded from the identification — never read as a stiffness loss; once it has
//! delivered sound samples long enough it is readmitted.
//!
//! # Rule
//! Every received sample is checked per channel (the floors read, then `ag`). When a floor
//! channel is not usable ([`sensor_health::Channel::check`] false: non-finite, saturated,
//! or stuck longer than [`sensor_health::EXCLUDE_AFTER`]) it is **excluded**, and the
//! identifier is **restarted** on the remaining floors ([`Identifier::restarted_at`]: same
//! settings, same decimation phase, fresh RLS): the ARX model's outputs share one
//! regressor, so a channel cannot be dropped from a running fit without biasing the
//! others, and the samples a stuck or clipped channel delivered before it was recognised
//! are discarded with the old fit. For `resettle` seconds after a restart the modes are
//! reported not identified (the fresh fit converges; the memory of the window is 10 s), so
//! the damage alarm, which reads them, sees no data rather than a transient: its timer
//! resets, its baseline (learnt before the failure) is kept. An excluded ground channel
//! (the ARX model's input) stops the identification, as does the loss of every floor.
//!
//! # Readmission
//! The detector goes on checking an excluded channel. Let `t_s` be the time of the first
//! of its samples since which every one has been usable, and `n` the number of times this
//! channel was readmitted before. At the sample `t` with
//!
//! ```text
//! t − t_s ≥ T_r · 2ⁿ        (T_r = readmit, default 10 s; T_r = 0: never)
//! ```
//!
//! it is **readmitted**: the identifier restarts with it (as above: same phase, fresh RLS,
//! the modes resettle; for the ground channel, on the floors in use then). One unusable
//! sample sets `t_s` again. The doubling
//! keeps an intermittent fault (a sensor clipping at every strong excursion) from
//! restarting the fit again and again: a channel readmitted twice has proved itself 10 s,
//! then 20 s, then 40 s. A stuck channel that moves again, a NaN burst that ends, come
//! back after `T_r`; a readmission is never an alarm (the alarm sees no data while the
//! modes resettle). A channel that never becomes bad is used bit for bit as without the
//! guard.

use crate::identifier::Identifier;
use sensor_health::{Sensors, Status, STUCK_WINDOW};

/// Settings of the check.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct GuardConfig {
    /// Check for stuck and saturated channels (false: only non-finite samples are caught).
    pub check: bool,
    /// A channel holding one value this long is reported stuck \[s\] (it is excluded
    /// already after [`sensor_health::EXCLUDE_AFTER`]).
    pub stuck_window: f64,
    /// Modes reported not identified for this long after a restart \[s\].
    pub resettle: f64,
    /// An excluded channel that has passed the check for this long without a break is
    /// readmitted \[s\] (the identifier restarted with it); 0: never readmitted.
    #[serde(default = "readmit_default")]
    pub readmit: f64,
}

fn readmit_default() -> f64 {
    READMIT
}

/// The default readmission window \[s\]: 10 s of sound samples (a stuck channel then
/// delivers 2000 different values, a clipped one has stayed below its clip level 5 times
/// [`sensor_health::SAT_CLEAR`]).
pub const READMIT: f64 = 10.0;

impl Default for GuardConfig {
    /// Stuck window 0.5 s; 20 s of resettling (the alarm's default settling time);
    /// readmission after 10 s of sound samples.
    fn default() -> Self {
        Self {
            check: true,
            stuck_window: STUCK_WINDOW,
            resettle: 20.0,
            readmit: READMIT,
        }
    }
}

impl GuardConfig {
    /// Checks the settings; an error names the bad one.
    pub fn validate(&self) -> Result<(), String> {
        if !(self.stuck_window.is_finite() && self.stuck_window > 0.0) {
            return Err(format!(
                "sensor stuck window must be finite and > 0, got {}",
                self.stuck_window
            ));
        }
        if !(self.resettle.is_finite() && self.resettle >= 0.0) {
            return Err(format!(
                "sensor resettling time must be finite and ≥ 0, got {}",
                self.resettle
            ));
        }
        if !(self.readmit.is_finite() && self.readmit >= 0.0) {
            return Err(format!(
                "sensor readmission window must be finite and ≥ 0, got {}",
                self.readmit
            ));
        }
        Ok(())
    }
}

/// The guarded identifier.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct Guarded {
    /// Its settings.
    pub guard: GuardConfig,
    health: Sensors,
    /// The usable flags of the last checked sample (floors…, `ag`).
    usable: Vec<bool>,
    /// Per floor channel (the order given): excluded, and when \[s from the first sample\].
    excluded: Vec<Option<f64>>,
    ag_excluded: Option<f64>,
    /// Per channel (floors…, `ag`): while excluded, the time since which every sample has
    /// been usable (None: the last one was not).
    #[serde(default)]
    sound_since: Vec<Option<f64>>,
    /// Readmissions so far (channels), and per channel (floors…, `ag`).
    #[serde(default)]
    readmitted: usize,
    #[serde(default)]
    readmissions: Vec<u32>,
    /// The settings of the identifier (for a restart when none runs).
    config: crate::identifier::Config,
    /// The channels in use (indices into the floor channels), ascending.
    used: Vec<usize>,
    id: Option<Identifier>,
    buf: Vec<f64>,
    /// Samples since the identifier (re)started; restarts so far.
    since: usize,
    restarts: usize,
    /// Samples seen; identifier steps over all restarts.
    k: usize,
    steps: usize,
    sumsq: f64,
    count: usize,
    rms: f64,
}

impl Guarded {
    /// The guard around `id` (its `config.outputs` floor channels, in the order the caller
    /// passes them).
    pub fn new(id: Identifier, guard: GuardConfig) -> Result<Self, String> {
        guard.validate()?;
        let m = id.config.outputs;
        Ok(Self {
            health: Sensors::new(m, guard.stuck_window, guard.check),
            guard,
            usable: vec![true; m + 1],
            excluded: vec![None; m],
            ag_excluded: None,
            sound_since: vec![None; m + 1],
            readmitted: 0,
            readmissions: vec![0; m + 1],
            config: id.config.clone(),
            used: (0..m).collect(),
            buf: vec![0.0; m],
            id: Some(id),
            since: 0,
            restarts: 0,
            k: 0,
            steps: 0,
            sumsq: 0.0,
            count: 0,
            rms: 0.0,
        })
    }

    /// Check one received sample (ground `ag`, floors `y`, before any noise the caller adds
    /// inside); a floor or ground channel found unusable for the first time is excluded
    /// here, an excluded one that has been usable for [`GuardConfig::readmit`] seconds is
    /// readmitted (either way the identifier is restarted). Call once per sample, before
    /// [`Self::push`].
    pub fn check(&mut self, ag: f64, y: &[f64]) {
        let dt = self.dt_in();
        let t = self.k as f64 * dt;
        self.k += 1;
        self.usable = self.health.check(t, dt, y, ag);
        let m = self.excluded.len();
        let mut changed = false;
        // readmission: an excluded channel whose samples have all been usable for the window
        // (judged on the samples before this one; this one must be usable too)
        if self.guard.readmit > 0.0 {
            for i in 0..=m {
                let out = if i < m {
                    self.excluded[i].is_some()
                } else {
                    self.ag_excluded.is_some()
                };
                if !out {
                    continue;
                }
                if !self.usable[i] {
                    self.sound_since[i] = None;
                    continue;
                }
                let since = *self.sound_since[i].get_or_insert(t);
                // a channel readmitted before and failed again must prove itself twice as
                // long each time (an intermittent fault does not restart the fit often)
                let window = self.guard.readmit * 2f64.powi(self.readmissions[i].min(30) as i32);
                if t - since >= window - 0.5 * dt {
                    self.readmissions[i] += 1;
                    if i < m {
                        self.excluded[i] = None;
                    } else {
                        self.ag_excluded = None;
                    }
                    self.sound_since[i] = None;
                    self.readmitted += 1;
                    changed = true;
                }
            }
        }
        if !self.usable[m] && self.ag_excluded.is_none() {
            self.ag_excluded = Some(t);
            self.sound_since[m] = None;
        }
        for i in 0..m {
            if !self.usable[i] && self.excluded[i].is_none() {
                self.excluded[i] = Some(t);
                self.sound_since[i] = None;
                changed = true;
            }
        }
        if self.ag_excluded.is_some() {
            self.id = None;
            if changed {
                self.restarts += 1;
                self.since = 0;
            }
            self.used.retain(|&i| self.excluded[i].is_none());
            return;
        }
        if changed {
            self.used = (0..m).filter(|&i| self.excluded[i].is_none()).collect();
            self.buf.resize(self.used.len(), 0.0);
            self.id = if self.used.is_empty() {
                None
            } else {
                // the samples pushed so far are k − 1 (this one comes next): same phase
                Identifier::restarted_at(&self.config, self.used.len(), self.k - 1).ok()
            };
            self.since = 0;
            self.restarts += 1;
        }
    }

    /// One sample into the identifier (the channels in use; `ag` and `y` as checked, or with
    /// the caller's noise added). Returns true when an identifier step was made; the RMS of
    /// the floor channels in use over that step's samples is then [`Self::rms`].
    pub fn push(&mut self, ag: f64, y: &[f64]) -> bool {
        self.push_forces(ag, &[], y)
    }

    /// [`Self::push`] with the measured device forces `f` ([`Identifier::push_forces`]; not
    /// checked: the forces are the controller's measurements, read as given).
    pub fn push_forces(&mut self, ag: f64, f: &[f64], y: &[f64]) -> bool {
        let Some(id) = self.id.as_mut() else {
            return false;
        };
        for (b, &i) in self.buf.iter_mut().zip(&self.used) {
            *b = y[i];
            self.sumsq += *b * *b;
        }
        self.count += self.used.len();
        self.since += 1;
        let stepped = if id.config.forces > 0 {
            id.push_forces(ag, f, &self.buf)
        } else {
            id.push(ag, &self.buf)
        };
        if stepped {
            self.steps += 1;
            self.rms = (self.sumsq / self.count.max(1) as f64).sqrt();
            (self.sumsq, self.count) = (0.0, 0);
        }
        stepped
    }

    /// [`Self::check`] then [`Self::push`] of the same values.
    pub fn step(&mut self, ag: f64, y: &[f64]) -> bool {
        self.check(ag, y);
        self.push(ag, y)
    }

    fn dt_in(&self) -> f64 {
        self.config.dt_in
    }

    /// The identifier (None: stopped, no ground channel or no floor left).
    pub fn identifier(&self) -> Option<&Identifier> {
        self.id.as_ref()
    }

    /// The modes are reported: an identifier runs and, after a restart, has resettled.
    pub fn settled(&self) -> bool {
        let Some(id) = &self.id else {
            return false;
        };
        let need = (self.guard.resettle / id.config.dt_in).round() as usize;
        self.restarts == 0 || self.since >= need
    }

    /// Frequency of the k-th tracked mode (0-based) or NaN (not identified, not settled).
    pub fn frequency(&self, k: usize) -> f64 {
        match &self.id {
            Some(id) if self.settled() => id.frequency(k),
            _ => f64::NAN,
        }
    }

    /// Damping ratio of the k-th tracked mode (0-based) or NaN.
    pub fn damping(&self, k: usize) -> f64 {
        match &self.id {
            Some(id) if self.settled() => id.damping(k),
            _ => f64::NAN,
        }
    }

    /// Identifier steps so far, over all restarts.
    pub fn steps(&self) -> usize {
        self.steps
    }

    /// RMS of the floor channels in use over the last step's samples (0 before the first).
    pub fn rms(&self) -> f64 {
        self.rms
    }

    /// Restarts of the identifier so far (one per sample at which channels were lost).
    pub fn restarts(&self) -> usize {
        self.restarts
    }

    /// The detector's status of floor channel `i` now.
    pub fn status(&self, i: usize) -> Status {
        self.health.ch.get(i).map_or(Status::Ok, |c| c.status)
    }

    /// The detector's status of the ground channel now.
    pub fn ag_status(&self) -> Status {
        self.health.ch.last().map_or(Status::Ok, |c| c.status)
    }

    /// When floor channel `i` was excluded \[s from the first sample\] (None: in use).
    pub fn excluded(&self, i: usize) -> Option<f64> {
        self.excluded.get(i).copied().flatten()
    }

    /// When the ground channel was excluded (None: in use).
    pub fn ag_excluded(&self) -> Option<f64> {
        self.ag_excluded
    }

    /// Readmissions so far (a channel readmitted twice counts twice).
    pub fn readmitted(&self) -> usize {
        self.readmitted
    }

    /// Channels excluded now, the ground's included.
    pub fn n_excluded(&self) -> usize {
        self.excluded.iter().filter(|e| e.is_some()).count()
            + usize::from(self.ag_excluded.is_some())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::identifier::Config;
    use rng::{NormalPairs, SplitMix64};

    /// A channel's reading from sample `from` on, from its sound value.
    type Fault = dyn Fn(usize, f64) -> f64;

    fn guarded(m: usize) -> Guarded {
        let id = Identifier::new(Config::chosen(m, &[0.26, 0.76, 1.31])).unwrap();
        Guarded::new(id, GuardConfig::default()).unwrap()
    }

    /// `n` samples of noise on `m` floors and the ground, channel `bad` replaced by `f(k)`
    /// from sample `from` on.
    fn feed(
        g: &mut Guarded,
        n: usize,
        m: usize,
        bad: usize,
        from: usize,
        f: impl Fn(usize, f64) -> f64,
    ) -> Vec<bool> {
        let mut rng: NormalPairs<SplitMix64> = NormalPairs::new(3);
        let mut y = vec![0.0; m];
        (0..n)
            .map(|k| {
                for (i, v) in y.iter_mut().enumerate() {
                    let x = 0.1 * rng.normal();
                    *v = if i == bad && k >= from { f(k, x) } else { x };
                }
                let ag = 0.1 * rng.normal();
                g.step(ag, &y)
            })
            .collect()
    }

    #[test]
    fn good_channels_are_the_plain_identifier_bit_for_bit() {
        let m = 4;
        let mut g = guarded(m);
        let mut plain = Identifier::new(Config::chosen(m, &[0.26, 0.76, 1.31])).unwrap();
        let mut rng: NormalPairs<SplitMix64> = NormalPairs::new(3);
        let mut y = vec![0.0; m];
        for _ in 0..4000 {
            y.iter_mut().for_each(|v| *v = 0.1 * rng.normal());
            let ag = 0.1 * rng.normal();
            assert_eq!(g.step(ag, &y), plain.push(ag, &y));
        }
        assert_eq!(g.steps(), plain.rls.updates);
        assert_eq!(g.n_excluded(), 0);
        let id = g.identifier().unwrap();
        assert_eq!(id.rls.theta, plain.rls.theta);
        for k in 0..3 {
            assert_eq!(g.frequency(k).to_bits(), plain.frequency(k).to_bits());
        }
    }

    #[test]
    fn a_stuck_clipped_or_non_finite_floor_is_excluded_and_the_identifier_restarted_in_phase() {
        let (m, n, from) = (4, 8000, 2000);
        let stuck = |_: usize, _: f64| 0.0123;
        // the excitation grows tenfold and the sensor saturates at ±0.5 (above the peak so far)
        let clipped = |_: usize, x: f64| (10.0 * x).clamp(-0.5, 0.5);
        let nan = |_: usize, _: f64| f64::NAN;
        let cases: [(&Fault, Status); 3] = [
            (&stuck, Status::Stuck),
            (&clipped, Status::Saturated),
            (&nan, Status::NonFinite),
        ];
        for (f, status) in cases {
            let mut g = guarded(m);
            let stepped = feed(&mut g, n, m, 2, from, f);
            let t = g.excluded(2).expect("excluded");
            // recognised within 0.1 s of a stuck run or at the clip's second plateau
            assert!(
                (from as f64 * 0.005..from as f64 * 0.005 + 1.0).contains(&t),
                "{status:?} at {t}"
            );
            assert_eq!(g.n_excluded(), 1);
            assert_eq!(
                (g.excluded(0), g.excluded(1), g.excluded(3)),
                (None, None, None)
            );
            assert_eq!(g.restarts(), 1);
            assert_eq!(g.identifier().unwrap().config.outputs, 3);
            // still one step every 20 samples, on the same phase
            for (k, s) in stepped.iter().enumerate() {
                assert_eq!(*s, k % 20 == 19, "{status:?}: sample {k}");
            }
            assert_eq!(g.steps(), n / 20);
            // resettled after 20 s (4000 samples after the restart, the feed went on 6000)
            assert!(g.settled());
            if status == Status::NonFinite {
                assert_eq!(g.status(2), Status::NonFinite);
            }
        }
        // while resettling the modes are not reported
        let mut g = guarded(m);
        feed(&mut g, from + 1000, m, 2, from, nan);
        assert!(!g.settled());
        assert!((0..3).all(|k| g.frequency(k).is_nan()));
    }

    #[test]
    fn a_recovered_channel_is_readmitted_after_the_window_and_not_before() {
        let (m, n, from, to) = (4, 12000, 2000, 3000);
        // stuck or NaN for 5 s (samples 2000…2999), sound again from 15 s
        let stuck = move |k: usize, x: f64| if k < to { 0.0123 } else { x };
        let nan = move |k: usize, x: f64| if k < to { f64::NAN } else { x };
        let cases: [&Fault; 2] = [&stuck, &nan];
        for f in cases {
            let mut g = guarded(m);
            // 1 s short of the window after the recovery: still excluded
            let stepped = feed(&mut g, to + 1800, m, 2, from, f);
            assert!(g.excluded(2).is_some());
            assert_eq!((g.n_excluded(), g.readmitted(), g.restarts()), (1, 0, 1));
            assert_eq!(g.identifier().unwrap().config.outputs, 3);
            assert!(stepped
                .iter()
                .enumerate()
                .all(|(k, &s)| s == (k % 20 == 19)));
            let mut g = guarded(m);
            let stepped = feed(&mut g, n, m, 2, from, f);
            // readmitted 10 s (2000 samples) after its first sound sample, the identifier
            // restarted on all four floors in phase, and resettled 20 s later
            assert_eq!(g.excluded(2), None);
            assert_eq!((g.n_excluded(), g.readmitted(), g.restarts()), (0, 1, 2));
            assert_eq!(g.identifier().unwrap().config.outputs, m);
            assert_eq!(g.status(2), Status::Ok);
            for (k, s) in stepped.iter().enumerate() {
                assert_eq!(*s, k % 20 == 19, "sample {k}");
            }
            assert_eq!(g.steps(), n / 20);
            assert!(g.settled());
        }
        // the window 0: never readmitted
        let id = Identifier::new(Config::chosen(m, &[0.26, 0.76, 1.31])).unwrap();
        let never = GuardConfig {
            readmit: 0.0,
            ..GuardConfig::default()
        };
        let mut g = Guarded::new(id, never).unwrap();
        feed(&mut g, n, m, 2, from, stuck);
        assert!(g.excluded(2).is_some());
        assert_eq!((g.readmitted(), g.restarts()), (0, 1));
        assert!(GuardConfig {
            readmit: -1.0,
            ..GuardConfig::default()
        }
        .validate()
        .is_err());
    }

    #[test]
    fn a_channel_failing_again_inside_the_window_is_not_readmitted() {
        let (m, n, from) = (3, 10000, 2000);
        // stuck 2000…2999, sound 3000…4199 (6 s), NaN at 4200, sound from 4201 on
        let f = |k: usize, x: f64| match k {
            _ if k < 3000 => 0.5,
            4200 => f64::NAN,
            _ => x,
        };
        let mut g = guarded(m);
        feed(&mut g, 6100, m, 1, from, f);
        // 4201 + 2000 samples needed: not yet at 6100
        assert!(g.excluded(1).is_some());
        let mut g = guarded(m);
        feed(&mut g, n, m, 1, from, f);
        assert_eq!((g.excluded(1), g.readmitted()), (None, 1));
    }

    #[test]
    fn a_bad_ground_channel_stops_the_identification() {
        let m = 3;
        let mut g = guarded(m);
        let mut rng: NormalPairs<SplitMix64> = NormalPairs::new(5);
        let mut y = vec![0.0; m];
        let mut sample = |g: &mut Guarded, ag: Option<f64>| {
            y.iter_mut().for_each(|v| *v = 0.1 * rng.normal());
            let ag = ag.unwrap_or_else(|| 0.1 * rng.normal());
            g.step(ag, &y)
        };
        assert!(!(0..19).any(|_| sample(&mut g, None)));
        assert!(!sample(&mut g, Some(f64::NAN)));
        assert_eq!((g.ag_excluded(), g.n_excluded()), (Some(19.0 * 0.005), 1));
        assert!(g.identifier().is_none() && !g.settled());
        assert!(!(0..100).any(|_| sample(&mut g, None)));
        assert!(g.frequency(1).is_nan());
        // sound for the readmission window (10 s from its first sound sample, 20): back at
        // sample 2020, on the same decimation phase (5 steps in the last 100 samples)
        let stepped: Vec<bool> = (0..2000).map(|_| sample(&mut g, None)).collect();
        assert_eq!(
            (g.ag_excluded(), g.n_excluded(), g.readmitted()),
            (None, 0, 1)
        );
        assert!(g.identifier().is_some());
        assert_eq!(stepped.iter().filter(|&&s| s).count(), 5);
        for (k, s) in stepped.iter().enumerate() {
            assert_eq!(*s, k + 120 > 2020 && (k + 120) % 20 == 19, "sample {k}");
        }
    }
}
