//! Accelerometers: mask, noise, optional A/D quantisation.
//!
//! A sensor on floor i outputs the voltage `e_i = s·a_i + n_i` (s the sensitivity [V/(m/s²)],
//! n_i Gaussian white noise of RMS σ \[V\], seeded), clipped to ±range and, when `bits > 0`,
//! quantised to the A/D step `2·range/2^bits`; the controller works with `y_i = e_i / s`.
//! Defaults (reference sheet, *unverified* there): σ = 0.03 V, range ±10 V, 12 bits; the
//! sensitivity s = 10 V/g = 10/9.80665 V/(m/s²) is our documented choice (±1 g full scale),
//! so σ corresponds to 0.0294 m/s² and one A/D step to 0.0048 m/s².

use rng::{NormalPairs, SplitMix64};

/// The noise generator: the workspace's SplitMix64 with its state starting at
/// `seed ^ GAMMA` (so that seed 0 does not start at state 0), and Box–Muller normals that use
/// both values of each pair ([`rng::NormalPairs`]: `uniform`, `normal`, `next_u64`).
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct Rng(NormalPairs<SplitMix64>);

impl Rng {
    pub fn new(seed: u64) -> Self {
        Self(NormalPairs::from_bits(SplitMix64::new(
            seed ^ SplitMix64::GAMMA,
        )))
    }
}

impl std::ops::Deref for Rng {
    type Target = NormalPairs<SplitMix64>;
    fn deref(&self) -> &Self::Target {
        &self.0
    }
}

impl std::ops::DerefMut for Rng {
    fn deref_mut(&mut self) -> &mut Self::Target {
        &mut self.0
    }
}

/// Sensor settings.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SensorSpec {
    /// Noise RMS \[V\].
    pub noise_rms: f64,
    /// Sensitivity [V/(m/s²)].
    pub sensitivity: f64,
    /// Full-scale range ±range \[V\].
    pub range: f64,
    /// A/D bits; 0 = no quantisation.
    pub bits: u32,
}

impl Default for SensorSpec {
    fn default() -> Self {
        Self {
            noise_rms: 0.03,
            sensitivity: 10.0 / 9.80665,
            range: 10.0,
            bits: 12,
        }
    }
}

impl SensorSpec {
    pub fn validate(&self) -> Result<(), String> {
        if !(self.noise_rms >= 0.0 && self.sensitivity > 0.0 && self.range > 0.0) {
            return Err(format!("sensor settings out of range: {self:?}"));
        }
        if self.bits > 24 {
            return Err(format!("adc_bits = {} must be 0…24", self.bits));
        }
        Ok(())
    }

    /// A/D step \[V\] (0 without quantisation).
    pub fn lsb(&self) -> f64 {
        if self.bits == 0 {
            0.0
        } else {
            2.0 * self.range / f64::from(1u32 << self.bits)
        }
    }

    /// One reading [m/s²] of the true acceleration `a`.
    pub fn measure(&self, a: f64, rng: &mut Rng) -> f64 {
        let noise = if self.noise_rms > 0.0 {
            self.noise_rms * rng.normal()
        } else {
            0.0
        };
        let mut e = (self.sensitivity * a + noise).clamp(-self.range, self.range);
        let lsb = self.lsb();
        if lsb > 0.0 {
            e = (e / lsb).round() * lsb;
        }
        e / self.sensitivity
    }
}
