//! The unknown-input step shared by RLS-UI and AMFF-RLS-UI (least-squares estimation with
//! unknown inputs, Yang, Pan & Lin 2007): with the gain `L`, the prior residual `e = y − Φθ`
//! and the input influence matrix `η`,
//!
//! `A = I − ΦL`, `S = (ηᵀAη)⁻¹`, `f̂ = S ηᵀ A e`, `e_used = e − η f̂`,
//!
//! and the covariance gains the term `(Lη) S (Lη)ᵀ`.

use nalgebra::{DMatrix, DVector};

/// The estimated unknown input, the residual it leaves and the covariance term.
pub(crate) struct UnknownInputStep {
    pub f_hat: DVector<f64>,
    pub e_used: DVector<f64>,
    pub cov_term: DMatrix<f64>,
}

/// One unknown-input step; `singular` is the error when `ηᵀAη` cannot be inverted.
pub(crate) fn step(
    eta: &DMatrix<f64>,
    phi: &DMatrix<f64>,
    l: &DMatrix<f64>,
    e: &DVector<f64>,
    singular: &str,
) -> Result<UnknownInputStep, String> {
    let m = phi.nrows();
    let a = DMatrix::identity(m, m) - phi * l;
    let sk = (eta.transpose() * &a * eta)
        .try_inverse()
        .ok_or_else(|| singular.to_string())?;
    let f_hat = &sk * eta.transpose() * &a * e;
    let le = l * eta;
    let cov_term = &le * &sk * le.transpose();
    let e_used = e - eta * &f_hat;
    Ok(UnknownInputStep {
        f_hat,
        e_used,
        cov_term,
    })
}
