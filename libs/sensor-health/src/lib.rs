//! Bad sensors: a measured channel that goes silent, saturates or delivers non-finite values
//! is detected and reported, so that the identifier using it can exclude it from its update
//! (chapter 5's `identifier::masked`, the frame's `modal_identifier::guard`) and never read
//! it as a damage.
//!
//! # Rules, per channel (each `a_meas[i]` and `ag`), on the values as received
//! With `x_k` the sample, `x̄` the largest finite |x| seen on the channel so far:
//!
//! | status | condition | excluded samples | reported |
//! |---|---|---|---|
//! | 3 non-finite | `x_k` NaN or ±∞ | that sample | at once, while it lasts |
//! | 2 saturated | a run of identical samples at the channel's peak magnitude `|x_k| ≥ (1 − 10⁻⁹) x̄` that returns to the magnitude of an earlier such run, or lasts longer than [`EXCLUDE_AFTER`] (plateaus at ±L: clipping) | every sample while saturated (the samples between the plateaus too: a filter that sees only the small part of a clipped record is pulled off, measured) | from the detection until [`SAT_CLEAR`] s without a sample at the clip level ±L |
//! | 1 stuck / silent | a run of bit-identical samples `x_k = x_{k−1} = …` | the whole run once it is longer than [`EXCLUDE_AFTER`] s (or the window, if shorter) | once the run is longer than the window `stuck_window` (default [`STUCK_WINDOW`] s), until a new value arrives |
//! | 0 ok | otherwise | | |
//!
//! A channel is checked for stuck values and saturation only once it is *alive*: once it has
//! delivered two different finite values. A channel that is constant from the start (a
//! structure at rest before the shaking with noiseless data, or `ag` = 0 when there is no
//! ground motion, as in the 3DOF case) is used as it is and reported 0. Exact repeats are
//! what a stuck or clipping sensor delivers (a held digital value); a noisy sensor repeats a
//! value by chance with probability ≈ 0, a digitised record interpolated to a finer step
//! repeats for its own flat stretches (El Centro: ≤ 0.04 s), shorter than
//! [`EXCLUDE_AFTER`]. A run is recognised after its first samples have been processed:
//! the channel reports in [`Channel::redo`] how many, and an identifier that keeps its
//! state before them (chapter 5's `identifier::online::Online`) processes them again
//! without the channel.

/// Default window of identical samples after which a channel is reported stuck \[s\].
pub const STUCK_WINDOW: f64 = 0.5;
/// A run of identical samples longer than this is excluded, from its first sample \[s\]
/// (shorter runs occur in digitised records: El Centro holds a value up to 0.04 s).
pub const EXCLUDE_AFTER: f64 = 0.1;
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
    /// Identical samples after the first of the current run.
    reps: usize,
    peak: f64,
    /// Magnitude and start sample of the last run at the peak magnitude.
    peak_run: Option<(f64, usize)>,
    k: usize,
    clip: Option<f64>,
    last_clip_t: f64,
    excluding_run: bool,
    /// Samples before this one to process again without the channel (module docs).
    pub redo: usize,
    pub status: Status,
}

impl Channel {
    /// Classify sample `x` at `t` (period `dt`, stuck window `window`); returns whether the
    /// sample may be used.
    pub fn check(&mut self, t: f64, dt: f64, x: f64, window: f64) -> bool {
        self.redo = 0;
        self.k += 1;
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
        self.reps = if repeat { self.reps + 1 } else { 0 };
        if !repeat {
            self.excluding_run = false;
        }
        let run = self.reps as f64 * dt;
        let long = run > EXCLUDE_AFTER.min(window) - 0.5 * dt;
        if repeat && at(self.peak) {
            let start = self.k - self.reps;
            let again = self
                .peak_run
                .is_some_and(|(l, s0)| s0 < start && (x.abs() - l).abs() <= AT_LEVEL * l);
            if self.clip.is_none() && (again || long) {
                self.clip = Some(self.peak);
                self.last_clip_t = t;
                self.redo = self.reps;
                self.excluding_run = true;
            }
            if self.reps == 1 && !again {
                self.peak_run = Some((x.abs(), start));
            }
        }
        if let Some(l) = self.clip {
            if at(l) {
                self.last_clip_t = t;
            }
            if t - self.last_clip_t > SAT_CLEAR {
                self.clip = None;
            } else {
                self.status = Status::Saturated;
                return false;
            }
        }
        self.peak = self.peak.max(x.abs());
        if repeat && long && !self.excluding_run {
            self.excluding_run = true;
            self.redo = self.reps;
        }
        self.status = if repeat && run > window - 0.5 * dt {
            Status::Stuck
        } else {
            Status::Ok
        };
        !(repeat && self.excluding_run)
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
                let ok = c.check(k as f64 * 0.01, 0.01, x, 0.5);
                (ok, c.status)
            })
            .collect()
    }

    #[test]
    fn a_stuck_channel_is_excluded_with_its_whole_run_and_reported_after_the_window() {
        let mut xs = vec![0.1, -0.2, 0.3];
        xs.extend([0.0; 8]);
        xs.push(0.25);
        let mut c = Channel::default();
        let r: Vec<(bool, Status, usize)> = xs
            .iter()
            .enumerate()
            .map(|(k, &x)| {
                let ok = c.check(k as f64 * 0.05, 0.05, x, 0.3);
                (ok, c.status, c.redo)
            })
            .collect();
        // run from sample 3; longer than 0.1 s at sample 5: excluded, samples 3, 4 redone
        assert!(r[..5].iter().all(|(ok, s, _)| *ok && *s == Status::Ok));
        assert_eq!(r[5], (false, Status::Ok, 2));
        assert!(r[6..11].iter().all(|(ok, _, redo)| !ok && *redo == 0));
        assert_eq!(r[8].1, Status::Ok);
        assert_eq!(r[9].1, Status::Stuck); // 6 repeats · 0.05 s > 0.3 s
        assert_eq!(r[11], (true, Status::Ok, 0));
    }

    #[test]
    fn a_clipped_channel_is_saturated_at_its_second_plateau_and_excluded_while_so() {
        let r = run(&[0.1, 0.5, 0.6, 0.6, 0.2, -0.6, -0.6, 0.3]);
        // the first plateau could be a flat stretch of a record: used
        assert!(r[..5].iter().all(|(ok, s)| *ok && *s == Status::Ok));
        // back at the same magnitude: clipping, from the second plateau's first sample on
        assert_eq!(r[6], (false, Status::Saturated));
        assert_eq!(r[7], (false, Status::Saturated));
    }

    #[test]
    fn short_flat_stretches_are_used_and_non_finite_values_excluded() {
        let r = run(&[0.0, 0.0, 0.0, 0.1, 0.1, 0.2, f64::NAN, f64::INFINITY, 0.3]);
        assert!(r[..6].iter().all(|(ok, s)| *ok && *s == Status::Ok));
        assert_eq!(r[6], (false, Status::NonFinite));
        assert_eq!(r[7], (false, Status::NonFinite));
        assert_eq!(r[8], (true, Status::Ok));
    }
}
