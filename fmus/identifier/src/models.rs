//! Joint state–parameter models of the Kalman-filter studies (thesis §5.3.2).
//!
//! - [`BoucWenSdof`]: (5-21) – (5-24), `X = [x, ẋ, r, c, k, β, γ, α]`,
//!   `ẋ₂ = −ẍ_g − (x₂x₄ + x₃x₅)/m`, `ẋ₃ = x₂ − x₆|x₂||x₃|^{x₈−1}x₃ − x₇x₂|x₃|^{x₈}`,
//!   parameters constant; `y = −(x₂x₄ + x₃x₅)/m` (absolute acceleration). `|r|^{α−1}r` is
//!   evaluated as `sign(r)|r|^α` with α floored at 0.1, so sigma points with α < 1 stay finite.
//! - [`ShearLinear`]: (5-25) for N storeys, `X = [x₁, ẋ₁, …, x_N, ẋ_N, k₁…k_N, c₁…c_N]`
//!   (the thesis's order for N = 2), `y_i = (p_i − q_i + q_{i+1})/m_i` the absolute floor
//!   accelerations with `q_i = k_i d_i + c_i ḋ_i`. Input `u = [ẍ_g, p₁ … p_N]`.

use crate::model::Model;

#[derive(Debug, Clone, Copy)]
pub struct BoucWenSdof {
    pub m: f64,
}

fn sgn_pow(r: f64, a: f64) -> (f64, f64) {
    let a = a.max(0.1);
    let p = r.abs().powf(a);
    (r.signum() * p, p)
}

impl Model for BoucWenSdof {
    fn nx(&self) -> usize {
        8
    }
    fn ny(&self) -> usize {
        1
    }
    fn f(&self, x: &[f64], u: &[f64], _t: f64, dx: &mut [f64]) {
        let (p1, p2) = sgn_pow(x[2], x[7]);
        dx[0] = x[1];
        dx[1] = -u[0] - (x[1] * x[3] + x[2] * x[4]) / self.m;
        dx[2] = x[1] - x[5] * x[1].abs() * p1 - x[6] * x[1] * p2;
        dx[3..8].fill(0.0);
    }
    fn h(&self, x: &[f64], _u: &[f64], y: &mut [f64]) {
        y[0] = -(x[1] * x[3] + x[2] * x[4]) / self.m;
    }
    fn scale(&self, j: usize) -> f64 {
        [0.1, 0.3, 0.1, 0.3, 9.0, 2.0, 1.0, 2.0][j]
    }
}

#[derive(Debug, Clone)]
pub struct ShearLinear {
    pub m: Vec<f64>,
}

impl ShearLinear {
    fn n(&self) -> usize {
        self.m.len()
    }
    /// Absolute accelerations from `x`.
    fn acc(&self, x: &[f64], u: &[f64], out: &mut [f64]) {
        let n = self.n();
        let q = |i: usize| -> f64 {
            let (d, dv) = if i == 0 {
                (x[0], x[1])
            } else {
                (x[2 * i] - x[2 * i - 2], x[2 * i + 1] - x[2 * i - 1])
            };
            x[2 * n + i] * d + x[3 * n + i] * dv
        };
        for i in 0..n {
            let above = if i + 1 < n { q(i + 1) } else { 0.0 };
            let p = u.get(1 + i).copied().unwrap_or(0.0);
            out[i] = (p - q(i) + above) / self.m[i];
        }
    }
}

impl Model for ShearLinear {
    fn nx(&self) -> usize {
        4 * self.n()
    }
    fn ny(&self) -> usize {
        self.n()
    }
    fn f(&self, x: &[f64], u: &[f64], _t: f64, dx: &mut [f64]) {
        let n = self.n();
        let mut a = vec![0.0; n];
        self.acc(x, u, &mut a);
        for i in 0..n {
            dx[2 * i] = x[2 * i + 1];
            dx[2 * i + 1] = a[i] - u[0];
        }
        dx[2 * n..].fill(0.0);
    }
    fn h(&self, x: &[f64], u: &[f64], y: &mut [f64]) {
        self.acc(x, u, y);
    }
    fn scale(&self, j: usize) -> f64 {
        if j < 2 * self.n() {
            0.1
        } else {
            1.0
        }
    }
}
