//! The frequency damage alarm ([`modal_identifier::alarm`]) over the benchmark cases, scored
//! against the frame's own tangent truth.
//!
//! # Truth
//! The identifier sees the stiffness averaged over its exponential window, so the truth is
//! the tangent f2 smoothed by that window (`Row::truth_window`, memory 10 s) as an
//! equivalent stiffness loss
//!
//! ```text
//! D(t) = 1 − (f2_win(t) / f2_elastic)²,     D_peak = max_t D(t).
//! ```
//!
//! (The hinges unload elastically: the tangent returns to elastic after the shaking, so a
//! loss is an episode, not a permanent state.) A run has a **stiffness-loss event** when
//! `D_peak ≥ D_event` ([`D_EVENT`]); it is **intact** when `D_peak < D_event / 2`; in between
//! it is *marginal* (an alarm there is neither a detection nor a false alarm).
//!
//! # Scoring one run
//! - an alarm raised before the first active hinge (first row with a hinge end active or
//!   yielded; the truth is exactly elastic until then, the ambient prelude included) is
//!   **false**;
//! - event: alarm → **detected**, delay = alarm time − time of the first active hinge
//!   (the onset of yielding; the hold included); no alarm → **missed**;
//! - intact: alarm → **false**, none → quiet (correct);
//! - marginal: alarmed or not, reported apart.

use super::run::{Row, Run, K};
use modal_identifier::{AlarmConfig, AlarmState, FrequencyAlarm};

/// Event threshold on the windowed-truth equivalent stiffness loss of mode 2.
pub const D_EVENT: f64 = 0.05;

/// The truth of one run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Truth {
    /// Peak windowed equivalent stiffness loss of mode 2, `D_peak`.
    pub peak: f64,
    /// Time of the peak \[s\].
    pub t_peak: f64,
    /// First time `D ≥ D_EVENT` \[s\].
    pub t_event: Option<f64>,
    /// First identifier step with a hinge end active (plastically loading) or yielded so
    /// far \[s\] (the rows are 0.1 s apart; `yielded` catches a hinge active only between
    /// them).
    pub first_hinge: Option<f64>,
    /// Peak windowed equivalent loss of mode 1 (for information).
    pub peak_f1: f64,
}

/// The truth of `run`.
pub fn truth(run: &Run) -> Truth {
    let d = |r: &Row, k: usize| 1.0 - (r.truth_window[k] / run.elastic[k]).powi(2);
    let (mut peak, mut t_peak, mut peak_f1) = (0.0f64, 0.0, 0.0f64);
    for r in &run.rows {
        if d(r, 1) > peak {
            (peak, t_peak) = (d(r, 1), r.t);
        }
        peak_f1 = peak_f1.max(d(r, 0));
    }
    Truth {
        peak,
        t_peak,
        t_event: run.rows.iter().find(|r| d(r, 1) >= D_EVENT).map(|r| r.t),
        first_hinge: run
            .rows
            .iter()
            .find(|r| r.active > 0 || r.yielded > 0)
            .map(|r| r.t),
        peak_f1,
    }
}

/// The alarm over the rows of `run` (estimates and measured RMS per identifier step), as
/// the FMU would run it beside the identifier; the final state.
pub fn replay(run: &Run, config: &AlarmConfig) -> Result<AlarmState, String> {
    if let Some(m) = config.modes.iter().find(|&&m| m >= K) {
        return Err(format!("the runs hold modes 1…{K}, not {}", m + 1));
    }
    let mut a = FrequencyAlarm::new(config.clone(), &[])?;
    let dt = run.rows.get(1).map_or(0.1, |r| r.t - run.rows[0].t);
    let mut f = vec![0.0; config.modes.len()];
    for r in &run.rows {
        for (v, &m) in f.iter_mut().zip(&config.modes) {
            *v = r.est[m];
        }
        a.step(r.t, dt, &f, r.rms_y);
    }
    Ok(*a.state())
}

/// The class of a run's truth.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Class {
    /// `D_peak ≥ D_EVENT`.
    Event,
    /// `D_EVENT/2 ≤ D_peak < D_EVENT`.
    Marginal,
    /// `D_peak < D_EVENT/2`.
    Intact,
}

impl Truth {
    /// The class.
    pub fn class(&self) -> Class {
        if self.peak >= D_EVENT {
            Class::Event
        } else if self.peak >= 0.5 * D_EVENT {
            Class::Marginal
        } else {
            Class::Intact
        }
    }
}

/// The score of one run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Outcome {
    /// Event alarmed after the first active hinge; delay from it \[s\].
    Detected(f64),
    /// Event, no alarm.
    Missed,
    /// Alarm before any hinge was active, or on an intact run.
    False,
    /// Intact, no alarm.
    Quiet,
    /// Marginal truth; alarmed or not.
    Marginal(bool),
}

/// Score the final alarm state `a` of a run against its truth `t`.
pub fn score(t: &Truth, a: &AlarmState) -> Outcome {
    if a.alarm && t.first_hinge.is_none_or(|h| a.time < h) {
        return Outcome::False;
    }
    match (t.class(), a.alarm) {
        (Class::Event, true) => Outcome::Detected(a.time - t.first_hinge.unwrap_or(0.0)),
        (Class::Event, false) => Outcome::Missed,
        (Class::Intact, true) => Outcome::False,
        (Class::Intact, false) => Outcome::Quiet,
        (Class::Marginal, x) => Outcome::Marginal(x),
    }
}

/// Counts over a set of runs.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Tally {
    /// Runs.
    pub runs: usize,
    /// Runs with an event.
    pub events: usize,
    /// Detected events and their delays \[s\].
    pub delays: Vec<f64>,
    /// Missed events.
    pub missed: usize,
    /// False alarms.
    pub false_alarms: usize,
    /// Marginal runs, and of them alarmed.
    pub marginal: usize,
    /// Marginal runs alarmed.
    pub marginal_alarmed: usize,
}

impl Tally {
    /// Add one outcome.
    pub fn add(&mut self, t: &Truth, o: Outcome) {
        self.runs += 1;
        if t.class() == Class::Event {
            self.events += 1;
        }
        match o {
            Outcome::Detected(d) => self.delays.push(d),
            Outcome::Missed => self.missed += 1,
            Outcome::False => {
                self.false_alarms += 1;
                if t.class() == Class::Event {
                    self.missed += 1;
                }
            }
            Outcome::Quiet => {}
            Outcome::Marginal(x) => {
                self.marginal += 1;
                self.marginal_alarmed += usize::from(x);
            }
        }
    }
    /// Median and maximum of the delays (NaN if none).
    pub fn delay_median_max(&self) -> (f64, f64) {
        let mut d = self.delays.clone();
        d.sort_by(f64::total_cmp);
        if d.is_empty() {
            return (f64::NAN, f64::NAN);
        }
        let n = d.len();
        let med = if n % 2 == 1 {
            d[n / 2]
        } else {
            0.5 * (d[n / 2 - 1] + d[n / 2])
        };
        (med, d[n - 1])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn t(peak: f64, first_hinge: Option<f64>) -> Truth {
        Truth {
            peak,
            t_peak: 5.0,
            t_event: None,
            first_hinge,
            peak_f1: 0.0,
        }
    }
    fn a(alarm: bool, time: f64) -> AlarmState {
        let mut s = *FrequencyAlarm::new(AlarmConfig::default(), &[])
            .unwrap()
            .state();
        s.alarm = alarm;
        s.time = if alarm { time } else { -1.0 };
        s
    }

    #[test]
    fn scoring_follows_the_truth_classes() {
        let ev = t(0.08, Some(3.0));
        assert_eq!(score(&ev, &a(true, 5.5)), Outcome::Detected(2.5));
        assert_eq!(score(&ev, &a(false, 0.0)), Outcome::Missed);
        // before the first hinge: false, even on an event run
        assert_eq!(score(&ev, &a(true, 1.0)), Outcome::False);
        let intact = t(0.01, None);
        assert_eq!(score(&intact, &a(true, 5.0)), Outcome::False);
        assert_eq!(score(&intact, &a(false, 0.0)), Outcome::Quiet);
        assert_eq!(
            score(&t(0.03, Some(2.0)), &a(true, 4.0)),
            Outcome::Marginal(true)
        );
        let mut tally = Tally::default();
        tally.add(&ev, Outcome::Detected(2.0));
        tally.add(&ev, Outcome::Detected(4.0));
        tally.add(&ev, Outcome::False);
        assert_eq!(tally.delay_median_max(), (3.0, 4.0));
        assert_eq!((tally.missed, tally.false_alarms, tally.events), (1, 1, 3));
    }
}
