//! An ambient prelude: seeded white ground noise played before the record.
//!
//! A monitoring system runs continuously; at an earthquake's start its identifier has been
//! listening to ambient vibration for a long time. A co-simulation that starts with the record
//! gives the identifier a cold start instead. The prelude models the ambient vibration before
//! the record: samples w_k ~ N(0, σ²) at t_k = k·Δt, k = 0 … n−1 with n = round(P/Δt), and
//! the value 0 at t = P, linear in between (the ground motion's interpolation); the record
//! (times its scale) follows, shifted by P:
//!
//! a(t) = prelude(t) for t < P,  a(t) = scale · record(t − P) for t ≥ P.
//!
//! The noise is white at Δt (its power spreads evenly up to 1/(2Δt)); σ is its RMS. The same
//! seed gives the same prelude on every platform ([`rng::NormalPairs`] over
//! [`rng::SplitMix64`]).

use crate::record::Record;

/// Settings of the prelude.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Prelude {
    /// Length P \[s\]; 0 means no prelude.
    pub seconds: f64,
    /// RMS σ of the white ground acceleration \[m/s²\].
    pub rms: f64,
    /// Sample interval Δt \[s\].
    pub dt: f64,
    /// Seed of the noise.
    pub seed: u64,
}

impl Prelude {
    /// Reject settings that cannot make a prelude.
    pub fn validate(&self) -> Result<(), String> {
        if !(self.seconds.is_finite() && self.seconds >= 0.0) {
            return Err(format!(
                "prelude = {} s must be finite and >= 0",
                self.seconds
            ));
        }
        if !(self.rms.is_finite() && self.rms >= 0.0) {
            return Err(format!(
                "prelude_rms = {} m/s2 must be finite and >= 0",
                self.rms
            ));
        }
        if self.seconds > 0.0 && !(self.dt.is_finite() && self.dt > 0.0) {
            return Err(format!("prelude_dt = {} s must be > 0", self.dt));
        }
        if self.seconds > 0.0 && self.seconds / self.dt > 1e8 {
            return Err(format!(
                "prelude = {} s at prelude_dt = {} s is more than 1e8 samples",
                self.seconds, self.dt
            ));
        }
        Ok(())
    }

    /// The noise as a record on [0, P] (empty when P = 0).
    pub fn record(&self) -> Result<Record, String> {
        self.validate()?;
        if self.seconds == 0.0 {
            return Ok(Record {
                times: Vec::new(),
                values: Vec::new(),
            });
        }
        let n = ((self.seconds / self.dt).round() as usize).max(1);
        let mut rng: rng::NormalPairs<rng::SplitMix64> = rng::NormalPairs::new(self.seed);
        let mut times: Vec<f64> = (0..n).map(|k| k as f64 * self.dt).collect();
        let mut values: Vec<f64> = (0..n).map(|_| self.rms * rng.normal()).collect();
        times.push(self.seconds);
        values.push(0.0);
        Ok(Record { times, values })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rms_and_length_are_as_asked() {
        let p = Prelude {
            seconds: 60.0,
            rms: 0.3,
            dt: 0.005,
            seed: 3,
        };
        let r = p.record().unwrap();
        assert_eq!(r.times.len(), 12_001);
        assert_eq!(*r.times.last().unwrap(), 60.0);
        let n = r.values.len() - 1;
        let mean = r.values[..n].iter().sum::<f64>() / n as f64;
        let rms = (r.values[..n].iter().map(|v| v * v).sum::<f64>() / n as f64).sqrt();
        // 12 000 samples: the sample RMS is within ±2 % (≈ 3 sd), the mean within 3 σ/√n
        assert!((rms / 0.3 - 1.0).abs() < 0.02, "rms {rms}");
        assert!(mean.abs() < 3.0 * 0.3 / (n as f64).sqrt(), "mean {mean}");
    }

    #[test]
    fn bad_settings_are_errors() {
        let ok = Prelude {
            seconds: 1.0,
            rms: 0.1,
            dt: 0.01,
            seed: 1,
        };
        assert!(Prelude {
            seconds: -1.0,
            ..ok
        }
        .validate()
        .is_err());
        assert!(Prelude {
            rms: f64::NAN,
            ..ok
        }
        .validate()
        .is_err());
        assert!(Prelude { dt: 0.0, ..ok }.validate().is_err());
        assert!(Prelude {
            seconds: 0.0,
            dt: 0.0,
            ..ok
        }
        .record()
        .unwrap()
        .times
        .is_empty());
    }
}
