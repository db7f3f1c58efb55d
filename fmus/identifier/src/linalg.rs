//! Covariance hygiene shared by the filters.
//!
//! - [`symmetrise`]: `P ← (P + Pᵀ)/2` after every update (round-off makes `P` drift from
//!   symmetry, and an asymmetric `P` is not a covariance).
//! - [`sqrt_spd`]: the lower Cholesky factor `S` (`S Sᵀ = P`) used for sigma points. If the
//!   factorisation fails (P lost definiteness to round-off or an aggressive update), jitter
//!   `δ·I` is added with `δ = 1e-12·max(tr P / n, 1e-300)`, multiplied by 10 up to 12 times;
//!   the repaired `P` is returned so the filter continues from a valid covariance.
//! - [`is_spd`]: symmetric to 1e-9 relative and Cholesky succeeds.

use nalgebra::{Cholesky, DMatrix};

pub fn symmetrise(p: &mut DMatrix<f64>) {
    let n = p.nrows();
    for i in 0..n {
        for j in 0..i {
            let v = 0.5 * (p[(i, j)] + p[(j, i)]);
            p[(i, j)] = v;
            p[(j, i)] = v;
        }
    }
}

/// Lower Cholesky factor of `p` (repaired in place with jitter if needed).
pub fn sqrt_spd(p: &mut DMatrix<f64>) -> Result<DMatrix<f64>, String> {
    symmetrise(p);
    if let Some(c) = Cholesky::new(p.clone()) {
        return Ok(c.l());
    }
    let n = p.nrows();
    let mut delta = 1e-12 * (p.trace().abs() / n as f64).max(1e-300);
    for _ in 0..12 {
        let q = &*p + DMatrix::identity(n, n) * delta;
        if let Some(c) = Cholesky::new(q.clone()) {
            *p = q;
            return Ok(c.l());
        }
        delta *= 10.0;
    }
    Err("covariance is not positive definite (jitter failed)".into())
}

/// Symmetric (to 1e-9 relative) and positive definite.
pub fn is_spd(p: &DMatrix<f64>) -> bool {
    let scale = p.amax().max(1e-300);
    let asym = (p - p.transpose()).amax();
    asym <= 1e-9 * scale && Cholesky::new(p.clone()).is_some()
}

/// Inverse of a symmetric positive-definite innovation covariance.
pub fn inv_spd(s: &DMatrix<f64>) -> Result<DMatrix<f64>, String> {
    let mut s = s.clone();
    symmetrise(&mut s);
    Cholesky::new(s)
        .map(|c| c.inverse())
        .ok_or_else(|| "innovation covariance is not positive definite".into())
}
