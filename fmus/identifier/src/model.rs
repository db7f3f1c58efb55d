//! The user-supplied continuous model and its discretisation.
//!
//! A model is `ẋ = f(x, u, t)` (5-1) with observation `y = h(x, u)` (5-2), `x` of dimension
//! [`Model::nx`] (states and parameters joined: parameters have `ḟ = 0`), `y` of dimension
//! [`Model::ny`]. The input `u` (ground acceleration, known loads) is held over a sample
//! (zero-order hold, the FMI co-simulation convention).
//!
//! # Discretisation (5-4, 5-5)
//! `F(x_k) = x_k + ∫ f dt` is evaluated by [`rk4`]: classical fourth-order Runge–Kutta with
//! `substeps` equal steps inside the sample.
//!
//! # Jacobians (5-7, 5-10)
//! The EKF needs `Φ = ∂F/∂x` and `H = ∂h/∂x`. [`Model::jac_h`] may be overridden with an
//! analytic Jacobian; the default is central finite differences with step
//! `δ_j = ε^{1/3}·max(|x_j|, 1e-3·scale_j)` (ε the machine epsilon, `scale_j` =
//! [`Model::scale`]), error O(δ²). `Φ` is the central-difference Jacobian of the RK4 map
//! itself — (5-7) `I + Δt ∂f/∂x` is its first-order truncation; using the full map makes the
//! EKF exact for linear models (the property tested against the Kalman filter).
//! Complex-step differentiation is not used: it would require every model in complex
//! arithmetic and the Bouc–Wen `|·|` terms are not holomorphic.

use nalgebra::{DMatrix, DVector};

/// A continuous state-space model for joint state–parameter estimation.
pub trait Model {
    fn nx(&self) -> usize;
    fn ny(&self) -> usize;
    /// `dx = f(x, u, t)`.
    fn f(&self, x: &[f64], u: &[f64], t: f64, dx: &mut [f64]);
    /// `y = h(x, u)`.
    fn h(&self, x: &[f64], u: &[f64], y: &mut [f64]);
    /// Typical magnitude of each state (sets finite-difference steps); default 1.
    fn scale(&self, _j: usize) -> f64 {
        1.0
    }
    /// Analytic `∂h/∂x` (ny × nx) if available; `None` selects finite differences.
    fn jac_h(&self, _x: &[f64], _u: &[f64]) -> Option<DMatrix<f64>> {
        None
    }
}

/// One RK4 step of `dt` split into `substeps`, `u` held; returns `F(x)`.
pub fn rk4<M: Model + ?Sized>(
    m: &M,
    x: &[f64],
    u: &[f64],
    t: f64,
    dt: f64,
    substeps: usize,
) -> Vec<f64> {
    let n = x.len();
    let h = dt / substeps.max(1) as f64;
    let mut y = x.to_vec();
    let (mut k1, mut k2, mut k3, mut k4) = (vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    let mut tmp = vec![0.0; n];
    for s in 0..substeps.max(1) {
        let ts = t + s as f64 * h;
        m.f(&y, u, ts, &mut k1);
        for i in 0..n {
            tmp[i] = y[i] + 0.5 * h * k1[i];
        }
        m.f(&tmp, u, ts + 0.5 * h, &mut k2);
        for i in 0..n {
            tmp[i] = y[i] + 0.5 * h * k2[i];
        }
        m.f(&tmp, u, ts + 0.5 * h, &mut k3);
        for i in 0..n {
            tmp[i] = y[i] + h * k3[i];
        }
        m.f(&tmp, u, ts + h, &mut k4);
        for i in 0..n {
            y[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
    }
    y
}

fn fd_step<M: Model + ?Sized>(m: &M, x: &[f64], j: usize) -> f64 {
    f64::EPSILON.cbrt() * x[j].abs().max(1e-3 * m.scale(j))
}

/// Central-difference Jacobian of any vector map `g: ℝⁿ → ℝᵐ`.
fn central<M: Model + ?Sized>(
    m: &M,
    x: &[f64],
    rows: usize,
    mut g: impl FnMut(&[f64]) -> Vec<f64>,
) -> DMatrix<f64> {
    let n = x.len();
    let mut jac = DMatrix::zeros(rows, n);
    let mut xp = x.to_vec();
    for j in 0..n {
        let d = fd_step(m, x, j);
        xp[j] = x[j] + d;
        let gp = g(&xp);
        xp[j] = x[j] - d;
        let gm = g(&xp);
        xp[j] = x[j];
        for i in 0..rows {
            jac[(i, j)] = (gp[i] - gm[i]) / (2.0 * d);
        }
    }
    jac
}

/// `Φ = ∂F/∂x` of the RK4 map at `x`.
pub fn jac_map<M: Model + ?Sized>(
    m: &M,
    x: &[f64],
    u: &[f64],
    t: f64,
    dt: f64,
    substeps: usize,
) -> DMatrix<f64> {
    central(m, x, x.len(), |z| rk4(m, z, u, t, dt, substeps))
}

/// `H = ∂h/∂x` at `x` (analytic when the model provides it).
pub fn jac_obs<M: Model + ?Sized>(m: &M, x: &[f64], u: &[f64]) -> DMatrix<f64> {
    if let Some(j) = m.jac_h(x, u) {
        return j;
    }
    central(m, x, m.ny(), |z| {
        let mut y = vec![0.0; m.ny()];
        m.h(z, u, &mut y);
        y
    })
}

/// `h(x, u)` as a vector.
pub fn observe<M: Model + ?Sized>(m: &M, x: &[f64], u: &[f64]) -> DVector<f64> {
    let mut y = vec![0.0; m.ny()];
    m.h(x, u, &mut y);
    DVector::from_vec(y)
}
