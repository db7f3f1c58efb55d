//! Simulation time of one instance: integer step counting and the communication-point check.
//!
//! Time is never advanced by repeated `t += h`. While every step has the same size
//! (bitwise), `t = t0 + n·h` with the integer step count `n`, so a million steps of
//! `0.009999999999999998` end where the master expects. When the step size changes, the
//! clock switches to a compensated (Neumaier) running sum, started from the current time,
//! which keeps the sum of the step sizes exact to about one rounding.
//!
//! `fmi2DoStep(t, h)` is accepted when
//! - `h` is finite and `h > 0`,
//! - `t` is close to the expected point, `|t − time| ≤ tol(time)` with
//!   `tol(x) = 1e-9 · max(1, |x|)` (relative plus absolute: masters compute `t` as
//!   `t0 + k·h` or by summation, and both differ from ours by a few roundings),
//! - with a stop time, `time + h ≤ stop + tol(stop)`.
//!
//! The model is always called with the clock's `time`, not the master's `t`. A step with
//! `h < tol` cannot be told apart from a repeated point; that is accepted.

/// Relative-and-absolute tolerance used for communication points and the stop time.
pub fn tolerance(x: f64) -> f64 {
    1e-9 * x.abs().max(1.0)
}

/// The clock of one instance.
#[derive(Debug, Clone, PartialEq)]
pub struct Clock {
    start: f64,
    stop: Option<f64>,
    steps: u64,
    constant_h: Option<f64>,
    sum: f64,
    compensation: f64,
}

impl Clock {
    pub fn new(start: f64, stop: Option<f64>) -> Self {
        Self {
            start,
            stop,
            steps: 0,
            constant_h: None,
            sum: start,
            compensation: 0.0,
        }
    }

    /// The end of the last successful step (the start time before the first step).
    pub fn time(&self) -> f64 {
        match self.constant_h {
            Some(h) => self.start + self.steps as f64 * h,
            None => self.sum + self.compensation,
        }
    }

    pub fn steps(&self) -> u64 {
        self.steps
    }

    /// Check a `fmi2DoStep(t, h)` request against the rules of the module docs.
    pub fn check(&self, t: f64, h: f64) -> Result<(), String> {
        if !h.is_finite() || h <= 0.0 {
            return Err(format!(
                "communicationStepSize = {h} must be finite and > 0"
            ));
        }
        let now = self.time();
        if !t.is_finite() || (t - now).abs() > tolerance(now) {
            return Err(format!(
                "currentCommunicationPoint = {t:?} does not match the end of the last step, \
                 {now:?} (tolerance {:e})",
                tolerance(now)
            ));
        }
        if let Some(stop) = self.stop {
            if now + h > stop + tolerance(stop) {
                return Err(format!(
                    "the step from {now:?} by {h:?} passes the stop time {stop:?}"
                ));
            }
        }
        Ok(())
    }

    /// Record a successful step of size `h`.
    pub fn advance(&mut self, h: f64) {
        match self.constant_h {
            None if self.steps == 0 => self.constant_h = Some(h),
            Some(c) if c.to_bits() == h.to_bits() => {}
            Some(_) => {
                // Step size changed: continue as a compensated sum from the current time.
                self.sum = self.time();
                self.compensation = 0.0;
                self.constant_h = None;
                self.add(h);
            }
            None => self.add(h),
        }
        self.steps += 1;
    }

    /// Write every field (bit for bit) for a serialised FMU state
    /// ([`crate::state_codec`]).
    pub fn encode(&self, w: &mut crate::state_codec::Writer<'_>) {
        w.f64(self.start);
        w.opt_f64(self.stop);
        w.u64(self.steps);
        w.opt_f64(self.constant_h);
        w.f64(self.sum);
        w.f64(self.compensation);
    }

    /// Read what [`Clock::encode`] wrote; the times must be finite.
    pub fn decode(r: &mut crate::state_codec::Reader<'_>) -> Result<Self, String> {
        let c = Self {
            start: r.f64("clock start")?,
            stop: r.opt_f64("clock stop")?,
            steps: r.u64("clock steps")?,
            constant_h: r.opt_f64("clock step size")?,
            sum: r.f64("clock sum")?,
            compensation: r.f64("clock compensation")?,
        };
        let finite = [c.start, c.sum, c.compensation]
            .into_iter()
            .chain(c.stop)
            .chain(c.constant_h)
            .all(f64::is_finite);
        if !finite {
            return Err(format!("the clock holds a non-finite time: {c:?}"));
        }
        Ok(c)
    }

    fn add(&mut self, h: f64) {
        let t = self.sum + h;
        if self.sum.abs() >= h.abs() {
            self.compensation += (self.sum - t) + h;
        } else {
            self.compensation += (h - t) + self.sum;
        }
        self.sum = t;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn constant_steps_do_not_drift() {
        let h = 0.009999999999999998;
        let mut c = Clock::new(0.0, Some(10_000.0));
        for k in 0..1_000_000u64 {
            let t = k as f64 * h;
            c.check(t, h).unwrap();
            c.advance(h);
        }
        assert_eq!(c.time(), 1_000_000.0 * h);
        assert_eq!(c.steps(), 1_000_000);
    }

    #[test]
    fn accumulated_master_points_are_accepted() {
        let h = 0.01;
        let mut c = Clock::new(0.0, None);
        let mut t = 0.0;
        for _ in 0..100_000 {
            c.check(t, h).unwrap();
            c.advance(h);
            t += h;
        }
    }

    #[test]
    fn varying_steps_sum_exactly() {
        let mut c = Clock::new(1.0, None);
        let hs = [0.1, 0.2, 0.3, 0.001, 0.1];
        for _ in 0..1000 {
            for h in hs {
                c.advance(h);
            }
        }
        let exact = 1.0 + 1000.0 * 0.701;
        assert!((c.time() - exact).abs() < 1e-12, "{}", c.time());
    }

    #[test]
    fn bad_requests_are_rejected() {
        let mut c = Clock::new(0.0, Some(1.0));
        c.advance(0.5);
        for (t, h) in [
            (0.5, 0.0),
            (0.5, -0.1),
            (0.5, f64::NAN),
            (0.5, f64::INFINITY),
            (f64::NAN, 0.1),
            (0.4, 0.1),
            (0.5 + 1e-6, 0.1),
            (0.5, 0.6),
        ] {
            assert!(c.check(t, h).is_err(), "({t}, {h})");
        }
        c.check(0.5, 0.5).unwrap();
        c.check(0.5 + 1e-12, 0.5 + 1e-12).unwrap();
    }
}
