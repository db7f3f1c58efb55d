//! Anti-alias prefilter and decimation of the 5 ms simulation samples.
//!
//! A second-order Butterworth low-pass (bilinear transform, prewarped cutoff f_c, Δt_s the
//! simulation step): with `K = tan(π f_c Δt_s)`, `n = 1 + √2 K + K²`,
//!
//! ```text
//! b0 = K²/n, b1 = 2 b0, b2 = b0,   a1 = 2(K² − 1)/n,   a2 = (1 − √2 K + K²)/n,
//! w_k = x_k − a1 w_{k−1} − a2 w_{k−2},   y_k = b0 w_k + b1 w_{k−1} + b2 w_{k−2},
//! ```
//!
//! (direct form II), unit gain at DC. Every r-th filtered sample is kept. The same filter is
//! applied to the input (ground acceleration) and to every output (floor accelerations):
//! for a linear model `A(q) y = B(q) u + e` the filtered signals obey
//! `A(q) (L y) = B(q) (L u) + L e`, so the poles that the identifier estimates are those of
//! the structure, not of the filter; only the equation error is coloured.

/// A second-order Butterworth low-pass section.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct Butterworth2 {
    b0: f64,
    a1: f64,
    a2: f64,
    w1: f64,
    w2: f64,
}

impl Butterworth2 {
    /// The section for cutoff `fc` \[Hz\] at sample step `dt` \[s\]; needs 0 < fc < 1/(2 dt).
    pub fn new(fc: f64, dt: f64) -> Result<Self, String> {
        if !(fc > 0.0 && dt > 0.0 && fc * dt < 0.5) {
            return Err(format!(
                "low-pass cutoff {fc} Hz must lie in (0, {}) Hz for the step {dt} s",
                0.5 / dt
            ));
        }
        let k = (std::f64::consts::PI * fc * dt).tan();
        let s2 = std::f64::consts::SQRT_2;
        let n = 1.0 + s2 * k + k * k;
        Ok(Self {
            b0: k * k / n,
            a1: 2.0 * (k * k - 1.0) / n,
            a2: (1.0 - s2 * k + k * k) / n,
            w1: 0.0,
            w2: 0.0,
        })
    }

    /// Filter one sample.
    pub fn push(&mut self, x: f64) -> f64 {
        let w = x - self.a1 * self.w1 - self.a2 * self.w2;
        let y = self.b0 * (w + 2.0 * self.w1 + self.w2);
        self.w2 = self.w1;
        self.w1 = w;
        y
    }
}

/// Low-pass filters for one input, optional extra inputs (the device forces) and `m`
/// outputs, and the decimation counter.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct Decimator {
    input: Butterworth2,
    /// The extra inputs' filters (none by default).
    #[serde(default)]
    extra: Vec<Butterworth2>,
    /// The last kept (filtered) extra input samples.
    #[serde(default)]
    pub extra_u: Vec<f64>,
    outputs: Vec<Butterworth2>,
    ratio: usize,
    /// Samples pushed so far (the decimation phase is `count % ratio`).
    pub(crate) count: usize,
    /// The last kept (filtered) output samples.
    pub y: Vec<f64>,
}

impl Decimator {
    /// Keep every `ratio`-th sample of signals sampled at `dt`, low-passed at `fc`.
    pub fn new(m: usize, ratio: usize, fc: f64, dt: f64) -> Result<Self, String> {
        if ratio == 0 {
            return Err("decimation ratio must be ≥ 1".into());
        }
        let f = Butterworth2::new(fc, dt)?;
        Ok(Self {
            input: f.clone(),
            extra: Vec::new(),
            extra_u: Vec::new(),
            outputs: vec![f; m],
            ratio,
            count: 0,
            y: vec![0.0; m],
        })
    }

    /// The same with `extra` further inputs, filtered alike.
    pub fn with_extra(mut self, extra: usize) -> Self {
        self.extra = vec![self.input.clone(); extra];
        self.extra_u = vec![0.0; extra];
        self
    }

    /// Filter one simulation sample with the extra inputs `x` (as many as
    /// [`Self::with_extra`] set); when it is kept, their filtered values are in
    /// [`Self::extra_u`]. Returns what [`Self::push`] returns.
    pub fn push_extra(&mut self, u: f64, x: &[f64], y: &[f64]) -> Option<f64> {
        let keep = self.count % self.ratio == self.ratio - 1;
        for (i, (f, &v)) in self.extra.iter_mut().zip(x).enumerate() {
            let v = f.push(v);
            if keep {
                self.extra_u[i] = v;
            }
        }
        self.push(u, y)
    }

    /// Filter one simulation sample; returns the filtered input when this sample is kept
    /// (the filtered outputs are then in [`Self::y`]).
    pub fn push(&mut self, u: f64, y: &[f64]) -> Option<f64> {
        let uf = self.input.push(u);
        let keep = self.count % self.ratio == self.ratio - 1;
        for (i, (f, &v)) in self.outputs.iter_mut().zip(y).enumerate() {
            let v = f.push(v);
            if keep {
                self.y[i] = v;
            }
        }
        self.count += 1;
        keep.then_some(uf)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Gain of the section for a steady sine against the prewarped analogue Butterworth
    /// magnitude `1/√(1 + r⁴)`, `r = tan(π f Δt)/tan(π f_c Δt)`: 1/√2 at the cutoff.
    #[test]
    fn butterworth_gain() {
        let dt = 0.005;
        let fc = 4.0;
        for f in [1.0, fc, 12.0] {
            let r = (std::f64::consts::PI * f * dt).tan() / (std::f64::consts::PI * fc * dt).tan();
            let expect = 1.0 / (1.0 + r.powi(4)).sqrt();
            let mut b = Butterworth2::new(fc, dt).unwrap();
            let n = (60.0 / (f * dt)) as usize;
            let mut peak: f64 = 0.0;
            for k in 0..n {
                let y = b.push((2.0 * std::f64::consts::PI * f * k as f64 * dt).sin());
                if k > n / 2 {
                    peak = peak.max(y.abs());
                }
            }
            assert!(
                (peak - expect).abs() < 2e-3,
                "f {f}: gain {peak}, expected {expect}"
            );
        }
        let mut b = Butterworth2::new(fc, dt).unwrap();
        let y = (0..20_000).map(|_| b.push(1.0)).last().unwrap();
        assert!((y - 1.0).abs() < 1e-12);
        assert!(Butterworth2::new(100.0, dt).is_err());
    }
}
