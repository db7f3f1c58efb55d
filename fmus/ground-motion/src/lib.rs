//! Ground-motion sources for the `ground_motion` FMU: playback of recorded accelerograms
//! (two-column text or PEER NGA `.AT2`, with units and a scale factor) and a seeded
//! synthetic generator (Kanai–Tajimi filtered white noise, Jennings envelope, scaled to a
//! PGA). Plain Rust; the FMU is a thin adapter.
//!
//! - [`record`]: file formats, units (g = [`G`] = 9.81 m/s²), linear interpolation;
//! - [`synthetic`]: the generator and its PRNG;
//! - [`prelude`]: seeded ambient white noise played before the record (for monitoring runs,
//!   whose identifier must have settled on the intact structure when the earthquake starts).
//!
//! # Output over a communication step
//! The FMU's output `ag` at a communication point t is `scale · a(t)`, the record's value at
//! the FMU's current time: after `fmi2DoStep(t_k, h)` it is `a(t_{k+1})`, the value at the
//! step's end. It is a function of the current time only (no look-ahead, the same value at
//! t₀ after initialisation and at every later point), so a master that holds it over the next
//! step — the zero-order hold of the plant's input — feeds the plant `a(t_k)` on
//! [t_k, t_{k+1}]: with a communication step equal to the record's dt that is exactly the
//! discrete-time convention of the benchmark (sample k acts over [t_k, t_{k+1}]).

// Index loops mirror the matrix formulas.
#![allow(clippy::needless_range_loop)]

pub mod prelude;
pub mod record;
pub mod synthetic;

pub use prelude::Prelude;
pub use record::{Record, RecordError, Units, G};
pub use synthetic::{Rng, Synthetic};

/// A ground motion: a record (from a file or generated) times a scale factor, optionally
/// after an ambient prelude ([`prelude`]).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct GroundMotion {
    pub record: Record,
    pub scale: f64,
    /// The prelude's noise on [0, P] (already in m/s², not scaled); `None`: the record
    /// starts at t = 0.
    #[serde(default)]
    pub prelude: Option<Record>,
}

impl GroundMotion {
    /// From a file (`path` non-empty) or the synthetic generator (`path` empty).
    pub fn load(path: &str, units: Units, scale: f64, synth: &Synthetic) -> Result<Self, String> {
        if !scale.is_finite() {
            return Err(format!("scale = {scale} must be finite"));
        }
        let record = if path.trim().is_empty() {
            synth.generate()?
        } else {
            Record::read(path.trim(), units).map_err(|e| e.to_string())?
        };
        Ok(Self {
            record,
            scale,
            prelude: None,
        })
    }

    /// The same motion after the ambient prelude `p` (none when `p.seconds` = 0).
    pub fn with_prelude(mut self, p: &Prelude) -> Result<Self, String> {
        let r = p.record()?;
        self.prelude = (!r.times.is_empty()).then_some(r);
        Ok(self)
    }

    /// Length P of the prelude \[s\] (0 without one): the record's t = 0 is at t = P.
    pub fn offset(&self) -> f64 {
        self.prelude.as_ref().map_or(0.0, Record::end_time)
    }

    /// `prelude(t)` for t < P, else `scale · a(t − P)`.
    pub fn at(&self, t: f64) -> f64 {
        match &self.prelude {
            Some(p) if t < p.end_time() => p.at(t),
            Some(p) => {
                // t − P rounds: a point within 1e-9 s past the record's end is its end
                let end = self.record.end_time();
                let tr = t - p.end_time();
                let tr = if tr > end && tr - end < 1e-9 { end } else { tr };
                self.scale * self.record.at(tr)
            }
            None => self.scale * self.record.at(t),
        }
    }

    /// Peak |ag| over the samples of the scaled record (the prelude not counted).
    pub fn pga(&self) -> f64 {
        self.scale.abs() * self.record.pga()
    }

    /// Time of the record's last sample on the motion's clock (P + the record's end).
    pub fn end_time(&self) -> f64 {
        self.offset() + self.record.end_time()
    }
}
