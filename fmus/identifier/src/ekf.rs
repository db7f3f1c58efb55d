//! Extended and iterated extended Kalman filters (thesis §5.3.1.1–2).
//!
//! # Time update (5-5 – 5-7)
//! `x̂⁻_k = F(x̂_{k−1})` by RK4 within the sample ([`crate::model::rk4`]),
//! `P⁻_k = Φ_k P_{k−1} Φ_kᵀ + Q`, with `Φ_k = ∂F/∂x` at `x̂_{k−1}` (the Jacobian of the RK4
//! map; (5-7) is its first-order truncation).
//!
//! # Measurement update (5-8 – 5-10), Joseph form
//! `K = P⁻Hᵀ(HP⁻Hᵀ + R)⁻¹`, `x̂ = x̂⁻ + K(y − h(x̂⁻))`,
//! `P = (I − KH)P⁻(I − KH)ᵀ + KRKᵀ`, then symmetrised — symmetric positive semi-definite by
//! construction for any gain, unlike `(I − KH)P⁻`.
//!
//! # IEKF (5-11 – 5-13)
//! `x̂_{k,0} = x̂⁻`; for j = 0, 1, …: `H_j = ∂h/∂x(x̂_{k,j})`,
//! `K_j = P⁻H_jᵀ(H_jP⁻H_jᵀ + R)⁻¹`, `x̂_{k,j+1} = x̂⁻ + K_j[y − h(x̂_{k,j}) − H_j(x̂⁻ − x̂_{k,j})]`,
//! stopping when `‖x̂_{k,j+1} − x̂_{k,j}‖ ≤ V_th` or after `max_iter` iterations. The norm is
//! weighted by the prior standard deviations, `‖(Δx)_i / √P⁻_ii‖₂`, so states of different
//! units (metres, N/m) are comparable (the thesis's `V_th = 0.08` is unweighted). The final
//! covariance uses the Joseph form with the last `K_j, H_j`. With `max_iter = 1` the IEKF is
//! the EKF exactly.

use crate::linalg::{inv_spd, symmetrise};
use crate::model::{jac_map, jac_obs, observe, rk4, Model};
use nalgebra::{DMatrix, DVector};

/// EKF (`max_iter = 1`) or IEKF (`max_iter > 1`).
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct Ekf {
    pub x: DVector<f64>,
    pub p: DMatrix<f64>,
    pub q: DMatrix<f64>,
    pub r: DMatrix<f64>,
    /// RK4 steps within a sample.
    pub substeps: usize,
    /// Measurement-update iterations (1 = EKF).
    pub max_iter: usize,
    /// IEKF threshold on the weighted state change.
    pub v_th: f64,
    /// Iterations used by the last update.
    pub last_iter: usize,
}

impl Ekf {
    pub fn new(x0: DVector<f64>, p0: DMatrix<f64>, q: DMatrix<f64>, r: DMatrix<f64>) -> Self {
        Self {
            x: x0,
            p: p0,
            q,
            r,
            substeps: 1,
            max_iter: 1,
            v_th: 1e-3,
            last_iter: 0,
        }
    }

    /// IEKF with `max_iter` iterations and threshold `v_th`.
    pub fn iterated(mut self, max_iter: usize, v_th: f64) -> Self {
        self.max_iter = max_iter.max(1);
        self.v_th = v_th;
        self
    }

    /// Time update over `[t, t + dt]` with `u` held (5-5, 5-6).
    pub fn predict<M: Model + ?Sized>(&mut self, m: &M, u: &[f64], t: f64, dt: f64) {
        let x = self.x.as_slice();
        let phi = jac_map(m, x, u, t, dt, self.substeps);
        self.x = DVector::from_vec(rk4(m, x, u, t, dt, self.substeps));
        self.p = &phi * &self.p * phi.transpose() + &self.q;
        symmetrise(&mut self.p);
    }

    /// Measurement update with `y` (5-8 – 5-13).
    pub fn update<M: Model + ?Sized>(
        &mut self,
        m: &M,
        y: &DVector<f64>,
        u: &[f64],
    ) -> Result<(), String> {
        let n = self.x.len();
        let xm = self.x.clone();
        let sd: Vec<f64> = (0..n).map(|i| self.p[(i, i)].max(1e-300).sqrt()).collect();
        let mut xj = xm.clone();
        let mut last = None;
        self.last_iter = 0;
        for _ in 0..self.max_iter {
            let hj = jac_obs(m, xj.as_slice(), u);
            let s = &hj * &self.p * hj.transpose() + &self.r;
            let k = &self.p * hj.transpose() * inv_spd(&s)?;
            let innov = y - observe(m, xj.as_slice(), u) - &hj * (&xm - &xj);
            let xn = &xm + &k * innov;
            let step: f64 = (0..n)
                .map(|i| ((xn[i] - xj[i]) / sd[i]).powi(2))
                .sum::<f64>()
                .sqrt();
            xj = xn;
            last = Some((k, hj));
            self.last_iter += 1;
            if step <= self.v_th {
                break;
            }
        }
        let (k, hj) = last.expect("max_iter >= 1");
        let ikh = DMatrix::identity(n, n) - &k * &hj;
        self.p = &ikh * &self.p * ikh.transpose() + &k * &self.r * k.transpose();
        symmetrise(&mut self.p);
        self.x = xj;
        Ok(())
    }
}
