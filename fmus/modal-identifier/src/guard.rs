//! The identifier behind a bad-sensor check: a floor accelerometer that goes silent (stuck
//! at one value), saturates (clipped at ±L) or delivers a non-finite value is detected by
//! the shared detector ([`sensor_health`], the rules of chapter 5's identifier), reported,
//! and excluded from the identification — never read as a stiffness loss.
//!
//! # Rule
//! Every received sample is checked per channel (the floors read, then `ag`). The first
//! time a floor channel is not usable ([`sensor_health::Channel::check`] false: non-finite,
//! saturated, or stuck longer than [`sensor_health::EXCLUDE_AFTER`]) it is **excluded for
//! the rest of the run** (a sensor that failed once is not trusted again), and the
//! identifier is **restarted** on the remaining floors ([`Identifier::restarted`]: same
//! settings, same decimation phase, fresh RLS): the ARX model's outputs share one
//! regressor, so a channel cannot be dropped from a running fit without biasing the
//! others, and the samples a stuck or clipped channel delivered before it was recognised
//! are discarded with the old fit. For `resettle` seconds after a restart the modes are
//! reported not identified (the fresh fit converges; the memory of the window is 10 s), so
//! the damage alarm, which reads them, sees no data rather than a transient: its timer
//! resets, its baseline (learnt before the failure) is kept. An excluded ground channel
//! (the ARX model's input) stops the identification for the rest of the run, as does the
//! loss of every floor. A channel that never becomes bad is used bit for bit as without
//! the guard.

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
}

impl Default for GuardConfig {
    /// Stuck window 0.5 s; 20 s of resettling (the alarm's default settling time).
    fn default() -> Self {
        Self {
            check: true,
            stuck_window: STUCK_WINDOW,
            resettle: 20.0,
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
    /// here (the identifier restarted). Call once per sample, before [`Self::push`].
    pub fn check(&mut self, ag: f64, y: &[f64]) {
        let dt = self.dt_in();
        let t = self.k as f64 * dt;
        self.k += 1;
        self.usable = self.health.check(t, dt, y, ag);
        let m = self.excluded.len();
        if !self.usable[m] && self.ag_excluded.is_none() {
            self.ag_excluded = Some(t);
            self.id = None;
        }
        let mut lost = false;
        for i in 0..m {
            if !self.usable[i] && self.excluded[i].is_none() {
                self.excluded[i] = Some(t);
                lost = true;
            }
        }
        if lost {
            self.used.retain(|&i| self.excluded[i].is_none());
            self.buf.truncate(self.used.len());
            self.id = match self.id.take() {
                Some(old) if !self.used.is_empty() => old.restarted(self.used.len()).ok(),
                _ => None,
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
        self.id.as_ref().map_or(1.0, |id| id.config.dt_in)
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

    /// Excluded channels, the ground's included.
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
    }
}
