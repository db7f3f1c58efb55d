//! Ground-motion sources for the `ground_motion` FMU: playback of recorded accelerograms
//! (two-column text or PEER NGA `.AT2`, with units and a scale factor) and a seeded
//! synthetic generator (Kanai–Tajimi filtered white noise, Jennings envelope, scaled to a
//! PGA). Plain Rust; the FMU is a thin adapter.
//!
//! - [`record`]: file formats, units (g = [`G`] = 9.81 m/s²), linear interpolation;
//! - [`synthetic`]: the generator and its PRNG.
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

pub mod record;
pub mod synthetic;

pub use record::{Record, RecordError, Units, G};
pub use synthetic::{Rng, Synthetic};

/// A ground motion: a record (from a file or generated) times a scale factor.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct GroundMotion {
    pub record: Record,
    pub scale: f64,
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
        Ok(Self { record, scale })
    }

    /// `scale · a(t)`.
    pub fn at(&self, t: f64) -> f64 {
        self.scale * self.record.at(t)
    }

    /// Peak |ag| over the samples, after scaling.
    pub fn pga(&self) -> f64 {
        self.scale.abs() * self.record.pga()
    }
}
