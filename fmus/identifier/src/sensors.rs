//! Bad sensors: a measured channel that goes silent, saturates or delivers non-finite values
//! is detected, reported and excluded from the update ([`crate::masked`]); it is never a
//! damage ([`crate::alarm`] is suspended for the storeys it identifies).
//!
//! # Rules, per channel (each `a_meas[i]` and `ag`), on the values as received
//! With `x_k` the sample, `x̄` the largest finite |x| seen on the channel so far:
//!
//! | status | condition | excluded samples | reported |
//! |---|---|---|---|
//! | 3 non-finite | `x_k` NaN or ±∞ | that sample | at once, while it lasts |
//! | 2 saturated | a repeat `x_k = x_{k−1}` with `|x_k| ≥ (1 − 10⁻⁹) x̄` (a plateau at the channel's peak magnitude: clipping) | every sample with `|x_k| ≥ (1 − 10⁻⁹) L`, L the clip level, from the plateau's second sample on | from the detection until [`SAT_CLEAR`] s without a sample at ±L |
//! | 1 stuck / silent | a run of bit-identical samples `x_k = x_{k−1} = …` (not at the peak magnitude) | every repeated sample, from the first repeat | once the run is longer than the window `stuck_window` (default [`STUCK_WINDOW`] s), until a new value arrives |
//! | 0 ok | otherwise | | |
//!
//! A channel is checked for stuck values and saturation only once it is *alive*: once it has
//! delivered two different finite values. A channel that is constant from the start (a
//! structure at rest before the shaking with noiseless data, or `ag` = 0 when there is no
//! ground motion, as in the 3DOF case) is used as it is and reported 0. Exact repeats are
//! what a stuck or clipping sensor delivers (a held digital value); a sensor carrying
//! measurement noise repeats a value by chance with probability ≈ 0 (for a coarsely
//! quantised sensor, a repeat costs that one sample, and a run longer than the window is
//! reported). Excluding from the first repeat, before the report, keeps the first window
//! of a frozen channel out of the estimates; the first sample of a stuck run (the jump to
//! the stuck value) cannot be told from data and is used.

/// Default window of identical samples after which a channel is reported stuck \[s\].
pub const STUCK_WINDOW: f64 = 0.5;
/// Time without a sample at the clip level after which saturation is cleared \[s\].
pub const SAT_CLEAR: f64 = 2.0;
/// Relative tolerance of "at the peak magnitude" / "at the clip level".
const AT_LEVEL: f64 = 1e-9;

/// Reported status of a channel (the FMU's `sensor_status`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
pub enum Status {
    #[default]
    Ok = 0,
    Stuck = 1,
    Saturated = 2,
    NonFinite = 3,
}

/// Health of one channel.
#[derive(Debug, Clone, Default, serde::Serialize, serde::Deserialize)]
pub struct Channel {
    last: Option<f64>,
    alive: bool,
    /// Duration of the current run of identical samples \[s\].
    run: f64,
    peak: f64,
    clip: Option<f64>,
    last_clip_t: f64,
    pub status: Status,
}

impl Channel {
    /// Classify sample `x` at `t` (period `dt`, stuck window `window`); returns whether the
    /// sample may be used.
    pub fn check(&mut self, t: f64, dt: f64, x: f64, window: f64) -> bool {
        if !x.is_finite() {
            self.status = Status::NonFinite;
            return false;
        }
        let repeat = self.last == Some(x);
        if self.last.is_some() && !repeat {
            self.alive = true;
        }
        self.last = Some(x);
        if !self.alive {
            self.peak = self.peak.max(x.abs());
            self.status = Status::Ok;
            return true;
        }
        let at = |l: f64| l > 0.0 && x.abs() >= (1.0 - AT_LEVEL) * l;
        if repeat && at(self.peak) {
            self.clip = Some(self.peak);
        }
        self.run = if repeat { self.run + dt } else { 0.0 };
        if let Some(l) = self.clip {
            if at(l) {
                self.last_clip_t = t;
                self.status = Status::Saturated;
                return false;
            }
            if t - self.last_clip_t > SAT_CLEAR {
                self.clip = None;
            }
        }
        self.peak = self.peak.max(x.abs());
        self.status = if repeat && self.run > window - 0.5 * dt {
            Status::Stuck
        } else if self.clip.is_some() {
            Status::Saturated
        } else {
            Status::Ok
        };
        !repeat
    }
}

/// The health of every channel: `a_meas[0..n]` and `ag` (the last).
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct Sensors {
    pub ch: Vec<Channel>,
    /// Stuck window \[s\].
    pub window: f64,
    /// `false`: only non-finite values are excluded (stuck and saturation not checked).
    pub check: bool,
}

impl Sensors {
    pub fn new(n: usize, window: f64, check: bool) -> Self {
        Self {
            ch: vec![Channel::default(); n + 1],
            window,
            check,
        }
    }

    /// Check the sample; returns per channel whether it may be used (`a_meas`…, `ag`).
    pub fn check(&mut self, t: f64, dt: f64, a: &[f64], ag: f64) -> Vec<bool> {
        let n = self.ch.len() - 1;
        (0..=n)
            .map(|i| {
                let x = if i < n { a[i] } else { ag };
                if self.check {
                    self.ch[i].check(t, dt, x, self.window)
                } else {
                    let ok = x.is_finite();
                    self.ch[i].status = if ok { Status::Ok } else { Status::NonFinite };
                    ok
                }
            })
            .collect()
    }

    /// Channels reported bad (status ≠ 0).
    pub fn n_bad(&self) -> usize {
        self.ch.iter().filter(|c| c.status != Status::Ok).count()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(xs: &[f64]) -> Vec<(bool, Status)> {
        let mut c = Channel::default();
        xs.iter()
            .enumerate()
            .map(|(k, &x)| {
                let ok = c.check(k as f64 * 0.1, 0.1, x, 0.5);
                (ok, c.status)
            })
            .collect()
    }

    #[test]
    fn a_stuck_channel_is_excluded_from_the_first_repeat_and_reported_after_the_window() {
        let r = run(&[0.1, -0.2, 0.3, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.25]);
        assert!(r[..4].iter().all(|(ok, s)| *ok && *s == Status::Ok));
        // repeats from sample 4: excluded at once, reported when the run reaches 0.5 s
        assert!(r[4..10].iter().all(|(ok, _)| !ok));
        assert_eq!(r[7].1, Status::Ok);
        assert_eq!(r[8].1, Status::Stuck);
        assert_eq!(r[10], (true, Status::Ok));
    }

    #[test]
    fn a_clipped_channel_is_saturated_and_its_clip_level_samples_excluded() {
        let r = run(&[0.1, 0.5, 0.6, 0.6, 0.2, -0.6, -0.6, 0.3]);
        assert_eq!(r[2], (true, Status::Ok)); // first sample at the level: not yet known
        assert_eq!(r[3], (false, Status::Saturated));
        assert_eq!(r[4], (true, Status::Saturated)); // below the level: used
        assert_eq!(r[5], (false, Status::Saturated)); // the other sign, first sample
        assert_eq!(r[7], (true, Status::Saturated));
    }

    #[test]
    fn non_finite_values_are_excluded_and_a_constant_channel_from_the_start_is_not_a_fault() {
        let r = run(&[
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.1,
            f64::NAN,
            f64::INFINITY,
            0.2,
        ]);
        assert!(r[..8].iter().all(|(ok, s)| *ok && *s == Status::Ok));
        assert_eq!(r[8], (false, Status::NonFinite));
        assert_eq!(r[9], (false, Status::NonFinite));
        assert_eq!(r[10], (true, Status::Ok));
    }
}
