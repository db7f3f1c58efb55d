//! Undamped modes of the linear model and the Rayleigh damping coefficients.
//!
//! The rotational DOFs carry no mass, so they are condensed out statically (exact for
//! massless DOFs): with `m` the massive and `o` the massless DOFs,
//!
//! ```text
//! K* = K_mm - K_mo K_oo⁻¹ K_om,    (M_m^{-1/2} K* M_m^{-1/2}) y = ω² y,   φ_m = M_m^{-1/2} y,
//! φ_o = -K_oo⁻¹ K_om φ_m.
//! ```
//!
//! Rayleigh damping `C = α M + β K_0` with ratio ζ at the anchor modes i, j:
//! `α = 2ζ ω_i ω_j / (ω_i + ω_j)`, `β = 2ζ / (ω_i + ω_j)`.

use crate::frame::Frame;
use nalgebra::{DMatrix, DVector};

/// Whether a mode is mainly horizontal (sway) or vertical (beams and column axial).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ModeKind {
    Lateral,
    Vertical,
}

/// One undamped mode.
#[derive(Debug, Clone)]
pub struct Mode {
    /// Circular frequency [rad/s].
    pub omega: f64,
    /// Mass-normalised shape over all DOFs (φᵀ M φ = 1).
    pub shape: DVector<f64>,
    /// Share of the kinetic energy on the horizontal DOFs.
    pub lateral_share: f64,
    pub kind: ModeKind,
}

impl Mode {
    pub fn frequency_hz(&self) -> f64 {
        self.omega / (2.0 * std::f64::consts::PI)
    }
}

/// All modes of the massive DOFs, in ascending frequency.
pub fn modes(frame: &Frame) -> Vec<Mode> {
    let k = frame.k_initial().to_dense();
    let massive: Vec<usize> = (0..frame.n_dofs())
        .filter(|&i| frame.mass[i] > 0.0)
        .collect();
    let massless: Vec<usize> = (0..frame.n_dofs())
        .filter(|&i| frame.mass[i] == 0.0)
        .collect();
    let pick = |rows: &[usize], cols: &[usize]| {
        DMatrix::from_fn(rows.len(), cols.len(), |a, b| k[(rows[a], cols[b])])
    };
    let kmm = pick(&massive, &massive);
    let kmo = pick(&massive, &massless);
    let koo = pick(&massless, &massless);
    let chol = koo.cholesky().expect("K_oo is positive definite");
    let x = chol.solve(&kmo.transpose()); // K_oo⁻¹ K_om
    let kstar = &kmm - &kmo * &x;
    let s: DVector<f64> = DVector::from_iterator(
        massive.len(),
        massive.iter().map(|&i| 1.0 / frame.mass[i].sqrt()),
    );
    let a = DMatrix::from_fn(massive.len(), massive.len(), |p, q| {
        s[p] * kstar[(p, q)] * s[q]
    });
    let a = (&a + a.transpose()) * 0.5;
    let eig = a.symmetric_eigen();
    let mut order: Vec<usize> = (0..massive.len()).collect();
    order.sort_by(|&p, &q| eig.eigenvalues[p].total_cmp(&eig.eigenvalues[q]));
    order
        .into_iter()
        .map(|p| {
            let y = eig.eigenvectors.column(p);
            let phi_m = y.component_mul(&s);
            let phi_o = -(&x * &phi_m);
            let mut shape = DVector::zeros(frame.n_dofs());
            for (a, &i) in massive.iter().enumerate() {
                shape[i] = phi_m[a];
            }
            for (a, &i) in massless.iter().enumerate() {
                shape[i] = phi_o[a];
            }
            let lateral_share: f64 = (0..frame.n_dofs())
                .filter(|&i| frame.influence[i] > 0.0)
                .map(|i| frame.mass[i] * shape[i] * shape[i])
                .sum();
            Mode {
                omega: eig.eigenvalues[p].max(0.0).sqrt(),
                shape,
                lateral_share,
                kind: if lateral_share >= 0.5 {
                    ModeKind::Lateral
                } else {
                    ModeKind::Vertical
                },
            }
        })
        .collect()
}

/// Rayleigh coefficients (α, β) for ratio `zeta` at circular frequencies `wi`, `wj`.
pub fn rayleigh(zeta: f64, wi: f64, wj: f64) -> (f64, f64) {
    (2.0 * zeta * wi * wj / (wi + wj), 2.0 * zeta / (wi + wj))
}
