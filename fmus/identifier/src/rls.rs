//! Recursive least squares with a single forgetting factor (thesis (5-26) – (5-33)).
//!
//! Model `y_k = Φ_k θ + v_k`, `y_k ∈ ℝᵐ`, `Φ_k` m × n (the thesis's `φ'_k`). With forgetting
//! factor `λ ∈ (0, 1]` (λ = 1: plain RLS (5-28) – (5-30)):
//!
//! ```text
//! L_k = P_{k−1} Φ_kᵀ (λ I_m + Φ_k P_{k−1} Φ_kᵀ)⁻¹        (5-32)
//! θ̂_k = θ̂_{k−1} + L_k (y_k − Φ_k θ̂_{k−1})              (5-28)
//! P_k = (I_n − L_k Φ_k) P_{k−1} / λ, symmetrised          (5-33)
//! ```

use crate::linalg::{inv_spd, symmetrise};
use nalgebra::{DMatrix, DVector};

#[derive(Debug, Clone)]
pub struct Rls {
    pub theta: DVector<f64>,
    pub p: DMatrix<f64>,
    pub lambda: f64,
}

impl Rls {
    /// `P₀ = p0·I`.
    pub fn new(theta0: DVector<f64>, p0: f64, lambda: f64) -> Self {
        let n = theta0.len();
        Self {
            theta: theta0,
            p: DMatrix::identity(n, n) * p0,
            lambda,
        }
    }

    /// One update; returns the prior residual `y − Φθ̂_{k−1}`.
    pub fn update(&mut self, phi: &DMatrix<f64>, y: &DVector<f64>) -> Result<DVector<f64>, String> {
        let m = y.len();
        let e = y - phi * &self.theta;
        let s = DMatrix::identity(m, m) * self.lambda + phi * &self.p * phi.transpose();
        let l = &self.p * phi.transpose() * inv_spd(&s)?;
        self.theta += &l * &e;
        let n = self.theta.len();
        self.p = (DMatrix::identity(n, n) - &l * phi) * &self.p / self.lambda;
        symmetrise(&mut self.p);
        Ok(e)
    }
}
