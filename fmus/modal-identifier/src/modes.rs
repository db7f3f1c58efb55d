//! Modal parameters from the AR part of the identified model.
//!
//! The AR polynomial `A(z) = I − Σ A_i z^{−i}` has as roots the eigenvalues of the block
//! companion matrix (pm × pm)
//!
//! ```text
//!     ⎡ A_1  A_2  …  A_{p−1}  A_p ⎤
//! C = ⎢ I    0    …  0        0   ⎥
//!     ⎢ ⋮              ⋱          ⎥
//!     ⎣ 0    0    …  I        0   ⎦ ,
//! ```
//!
//! and a discrete pole z of the sampled system (step Δt) maps to the continuous pole
//! `s = ln z / Δt`, i.e. (Ljung; Juang, *Applied System Identification*, ch. 5)
//!
//! ```text
//! f = |ln z| / (2π Δt),    ζ = −Re(ln z) / |ln z|.
//! ```
//!
//! The physical modes are the poles with Im z > 0 that pass the stability / damping filter
//! `0 < ζ < ζ_max`, `f_min ≤ f ≤ f_max` (noise and truncation poles are heavily damped or
//! real); they are reported in ascending frequency.

use nalgebra::DMatrix;

/// One identified mode.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Mode {
    /// Frequency \[Hz\].
    pub f: f64,
    /// Damping ratio.
    pub zeta: f64,
}

/// The filter that picks the physical modes.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ModeFilter {
    /// Lowest frequency kept \[Hz\].
    pub f_min: f64,
    /// Highest frequency kept \[Hz\].
    pub f_max: f64,
    /// Largest damping ratio kept.
    pub zeta_max: f64,
}

/// The block companion matrix of A_1…A_p (each row-major m × m).
pub fn companion(ar: &[Vec<f64>], m: usize) -> DMatrix<f64> {
    let p = ar.len();
    let mut c = DMatrix::zeros(p * m, p * m);
    for (i, a) in ar.iter().enumerate() {
        for r in 0..m {
            for j in 0..m {
                c[(r, i * m + j)] = a[r * m + j];
            }
        }
    }
    for r in m..p * m {
        c[(r, r - m)] = 1.0;
    }
    c
}

/// All modes (Im z > 0) of the companion matrix `c` at step `dt`, ascending in f; empty if
/// the real Schur decomposition does not converge within 200 iterations.
pub fn poles_to_modes(c: DMatrix<f64>, dt: f64) -> Vec<Mode> {
    let Some(schur) = nalgebra::linalg::Schur::try_new(c, 1e-12, 200) else {
        return Vec::new();
    };
    let mut out: Vec<Mode> = schur
        .complex_eigenvalues()
        .iter()
        .filter(|z| z.im > 1e-12)
        .map(|z| {
            let l = z.ln();
            let w = l.norm();
            Mode {
                f: w / (2.0 * std::f64::consts::PI * dt),
                zeta: -l.re / w,
            }
        })
        .collect();
    out.sort_by(|a, b| a.f.total_cmp(&b.f));
    out
}

/// The modes that pass `flt`, ascending in f.
pub fn physical(modes: &[Mode], flt: &ModeFilter) -> Vec<Mode> {
    modes
        .iter()
        .copied()
        .filter(|md| {
            md.zeta > 0.0 && md.zeta < flt.zeta_max && md.f >= flt.f_min && md.f <= flt.f_max
        })
        .collect()
}

/// Mode tracking against a baseline (reference) identification `f_ref` (ascending): mode k is
/// searched in the band between the geometric means of its neighbours,
/// `[√(f_{k−1} f_k), √(f_k f_{k+1})]` (`f_min` below the first, `f_max` above the last), and
/// the least-damped physical pole in that band is taken; `None` when the band is empty.
pub fn track(modes: &[Mode], f_ref: &[f64], flt: &ModeFilter) -> Vec<Option<Mode>> {
    let n = f_ref.len();
    (0..n)
        .map(|k| {
            let lo = if k == 0 {
                flt.f_min
            } else {
                (f_ref[k - 1] * f_ref[k]).sqrt()
            };
            let hi = if k + 1 == n {
                flt.f_max
            } else {
                (f_ref[k] * f_ref[k + 1]).sqrt()
            };
            modes
                .iter()
                .filter(|md| md.f >= lo && md.f < hi)
                .min_by(|a, b| a.zeta.total_cmp(&b.zeta))
                .copied()
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Two decoupled sampled oscillators (exact discrete poles z = exp(s Δt)) written as a
    /// 2-output AR(2): the map returns their f and ζ.
    #[test]
    fn companion_poles_give_f_and_zeta() {
        let dt = 0.05;
        let modes = [(0.26, 0.02), (0.75, 0.05)];
        let mut a1 = vec![0.0; 4];
        let mut a2 = vec![0.0; 4];
        for (i, &(f, z)) in modes.iter().enumerate() {
            let w = 2.0 * std::f64::consts::PI * f;
            let (re, im) = (-z * w * dt, w * (1.0 - z * z).sqrt() * dt);
            // (1 − z1 q⁻¹)(1 − z̄1 q⁻¹) = 1 − 2 Re z1 q⁻¹ + |z1|² q⁻²
            a1[i * 2 + i] = 2.0 * re.exp() * im.cos();
            a2[i * 2 + i] = -(2.0 * re).exp();
        }
        let got = poles_to_modes(companion(&[a1, a2], 2), dt);
        assert_eq!(got.len(), 2);
        for (g, &(f, z)) in got.iter().zip(&modes) {
            assert!((g.f - f).abs() < 1e-9 && (g.zeta - z).abs() < 1e-9, "{g:?}");
        }
        let flt = ModeFilter {
            f_min: 0.5,
            f_max: 5.0,
            zeta_max: 0.2,
        };
        assert_eq!(physical(&got, &flt).len(), 1);
        // tracking: a reference (0.3, 0.8) puts the 0.26 Hz pole in band 1, 0.75 Hz in band 2
        let flt = ModeFilter { f_min: 0.05, ..flt };
        let t = track(&got, &[0.3, 0.8], &flt);
        assert!((t[0].unwrap().f - 0.26).abs() < 1e-9 && (t[1].unwrap().f - 0.75).abs() < 1e-9);
        assert!(track(&got, &[2.0, 2.2, 2.4], &flt)[2].is_none());
    }
}
