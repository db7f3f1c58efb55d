//! Multi-output ARX model estimated by recursive least squares with exponential forgetting.
//!
//! Model (m outputs y ∈ ℝ^m, q inputs u = (u⁽¹⁾, …, u⁽q⁾), order p), at the decimated step k:
//!
//! ```text
//! y_k = Σ_{i=1..p} A_i y_{k−i} + Σ_c Σ_{i=0..p} b_{c,i} u⁽ᶜ⁾_{k−i} + e_k,
//! φ_k = [y_{k−1}; …; y_{k−p}; u⁽¹⁾_k; …; u⁽¹⁾_{k−p}; …; u⁽q⁾_k; …; u⁽q⁾_{k−p}] ∈ ℝ^n,
//! n = p m + q (p + 1),   y_kᵀ = φ_kᵀ Θ + e_kᵀ,   Θ ∈ ℝ^{n×m}.
//! ```
//!
//! The monitoring's model has the ground acceleration as input 1 and, optionally, measured
//! device forces as inputs 2…q ([`crate::identifier`]); with q = 1 the regressor and every
//! operation are those of the single-input model.
//!
//! All outputs share the regressor, so one covariance P (n×n) serves all columns of Θ
//! (Ljung, *System Identification*, 2nd ed., §11.2, RLS with forgetting factor λ):
//!
//! ```text
//! g = P φ / (λ + φᵀ P φ),   ε = y − Θᵀ φ,   Θ ← Θ + g εᵀ,   P ← (P − g φᵀ P) / λ,
//! ```
//!
//! which minimises `Σ_j λ^{k−j} |y_j − Θᵀ φ_j|²` — an exponential window of memory
//! `T_w ≈ Δt / (1 − λ)`. To keep P bounded when the excitation fades (covariance wind-up),
//! P is scaled down to trace `tr_max` whenever its trace exceeds it. P is symmetrised after
//! each update. Cost per update: O(n² + n m) flops.

/// The recursive ARX estimator.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct Rls {
    /// Outputs m.
    pub m: usize,
    /// AR order p.
    pub p: usize,
    /// Inputs q (1: the ground acceleration alone).
    #[serde(default = "one")]
    pub q: usize,
    /// Forgetting factor λ.
    pub lambda: f64,
    trace_max: f64,
    /// Θ, row-major n × m.
    pub theta: Vec<f64>,
    /// P, row-major n × n.
    p_mat: Vec<f64>,
    phi: Vec<f64>,
    pphi: Vec<f64>,
    err: Vec<f64>,
    /// Decimated samples seen.
    pub updates: usize,
}

fn one() -> usize {
    1
}

impl Rls {
    /// A single-input estimator with Θ = 0 and P = δ I.
    pub fn new(m: usize, p: usize, lambda: f64, delta: f64) -> Result<Self, String> {
        Self::with_inputs(m, p, 1, lambda, delta)
    }

    /// An estimator of `q` inputs with Θ = 0 and P = δ I.
    pub fn with_inputs(
        m: usize,
        p: usize,
        q: usize,
        lambda: f64,
        delta: f64,
    ) -> Result<Self, String> {
        if m == 0 || p == 0 || q == 0 {
            return Err("ARX model needs ≥ 1 output, ≥ 1 input and order ≥ 1".into());
        }
        if !(lambda > 0.0 && lambda <= 1.0 && delta > 0.0) {
            return Err(format!(
                "forgetting factor {lambda} must lie in (0, 1], initial covariance {delta} > 0"
            ));
        }
        let n = p * m + q * (p + 1);
        let mut p_mat = vec![0.0; n * n];
        (0..n).for_each(|i| p_mat[i * n + i] = delta);
        Ok(Self {
            m,
            p,
            q,
            lambda,
            trace_max: delta * n as f64,
            theta: vec![0.0; n * m],
            p_mat,
            phi: vec![0.0; n],
            pphi: vec![0.0; n],
            err: vec![0.0; m],
            updates: 0,
        })
    }

    /// Regressor length n.
    pub fn n(&self) -> usize {
        self.p * self.m + self.q * (self.p + 1)
    }

    /// One update of a single-input model with the new sample (u_k, y_k); `hist` holds the
    /// past outputs and inputs (the caller's [`History`]). Returns the a-priori prediction
    /// error RMS.
    pub fn update(&mut self, hist: &History, u: f64, y: &[f64]) -> f64 {
        self.update_inputs(hist, &[u], y)
    }

    /// One update with the new sample (u_k ∈ ℝ^q, y_k); `hist` holds the past outputs and
    /// inputs. Returns the a-priori prediction error RMS.
    pub fn update_inputs(&mut self, hist: &History, u: &[f64], y: &[f64]) -> f64 {
        let (m, p, n) = (self.m, self.p, self.n());
        for i in 0..p {
            self.phi[i * m..(i + 1) * m].copy_from_slice(hist.y(i));
        }
        for (c, &uc) in u.iter().enumerate().take(self.q) {
            let base = p * m + c * (p + 1);
            self.phi[base] = uc;
            for i in 0..p {
                self.phi[base + 1 + i] = hist.input(c, i);
            }
        }
        // P φ and φᵀ P φ
        let mut s = self.lambda;
        for r in 0..n {
            let row = &self.p_mat[r * n..(r + 1) * n];
            let v: f64 = row.iter().zip(&self.phi).map(|(a, b)| a * b).sum();
            self.pphi[r] = v;
            s += self.phi[r] * v;
        }
        // prediction error and Θ update
        let mut e2 = 0.0;
        let err = &mut self.err;
        for (j, e) in err.iter_mut().enumerate() {
            let pred: f64 = (0..n).map(|r| self.phi[r] * self.theta[r * m + j]).sum();
            *e = y[j] - pred;
            e2 += *e * *e;
        }
        for r in 0..n {
            let g = self.pphi[r] / s;
            for (t, e) in self.theta[r * m..(r + 1) * m].iter_mut().zip(err.iter()) {
                *t += g * e;
            }
        }
        // P ← (P − Pφ φᵀP / s) / λ, symmetric
        let il = 1.0 / self.lambda;
        let mut tr = 0.0;
        for r in 0..n {
            for c in r..n {
                let v = (self.p_mat[r * n + c] - self.pphi[r] * self.pphi[c] / s) * il;
                self.p_mat[r * n + c] = v;
                self.p_mat[c * n + r] = v;
            }
            tr += self.p_mat[r * n + r];
        }
        if tr > self.trace_max {
            let f = self.trace_max / tr;
            self.p_mat.iter_mut().for_each(|v| *v *= f);
        }
        self.updates += 1;
        (e2 / m as f64).sqrt()
    }

    /// The coefficient of input `c` (0-based) at lag `i` (0…p) for output `o`: `b_{c,i}[o]`.
    pub fn input_gain(&self, c: usize, i: usize, o: usize) -> f64 {
        let r = self.p * self.m + c * (self.p + 1) + i;
        self.theta[r * self.m + o]
    }

    /// A_i (i = 1…p) as row-major m × m: `A_i[o][j] = Θ[(i−1) m + j][o]`.
    pub fn ar(&self, i: usize) -> Vec<f64> {
        let m = self.m;
        let mut a = vec![0.0; m * m];
        for o in 0..m {
            for j in 0..m {
                a[o * m + j] = self.theta[((i - 1) * m + j) * m + o];
            }
        }
        a
    }
}

/// The last p outputs and inputs (most recent first).
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct History {
    m: usize,
    p: usize,
    ys: Vec<f64>,
    /// Input c's last p samples at `c p .. (c + 1) p`.
    us: Vec<f64>,
}

impl History {
    /// Zero history of a single-input model.
    pub fn new(m: usize, p: usize) -> Self {
        Self::with_inputs(m, p, 1)
    }

    /// Zero history of a `q`-input model.
    pub fn with_inputs(m: usize, p: usize, q: usize) -> Self {
        Self {
            m,
            p,
            ys: vec![0.0; m * p],
            us: vec![0.0; q * p],
        }
    }
    /// y_{k−1−i}.
    pub fn y(&self, i: usize) -> &[f64] {
        &self.ys[i * self.m..(i + 1) * self.m]
    }
    /// u_{k−1−i} (input 1).
    pub fn u(&self, i: usize) -> f64 {
        self.us[i]
    }
    /// u⁽ᶜ⁾_{k−1−i} (input c, 0-based).
    pub fn input(&self, c: usize, i: usize) -> f64 {
        self.us[c * self.p + i]
    }
    /// Shift in the sample (u_k, y_k) of a single-input model.
    pub fn push(&mut self, u: f64, y: &[f64]) {
        self.push_inputs(&[u], y);
    }
    /// Shift in the sample (u_k ∈ ℝ^q, y_k).
    pub fn push_inputs(&mut self, u: &[f64], y: &[f64]) {
        let (m, p) = (self.m, self.p);
        self.ys.copy_within(0..m * (p - 1), m);
        self.ys[..m].copy_from_slice(y);
        for (c, &uc) in u.iter().enumerate().take(self.us.len() / p) {
            let h = &mut self.us[c * p..(c + 1) * p];
            h.copy_within(0..p - 1, 1);
            h[0] = uc;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A known 2-output, order-2 ARX system driven by a deterministic pseudo-random input,
    /// noise-free: RLS (λ = 1) recovers Θ up to the bias of the prior P₀⁻¹ = I/δ.
    #[test]
    fn recovers_a_known_arx_system() {
        let (m, p) = (2, 2);
        let a1 = [1.2, 0.1, -0.05, 1.5];
        let a2 = [-0.5, 0.0, 0.02, -0.7];
        let b = [[0.3, -0.2], [0.1, 0.4], [0.05, 0.0]];
        let mut rls = Rls::new(m, p, 1.0, 1e6).unwrap();
        let mut h = History::new(m, p);
        let mut r = rng::Xoshiro256StarStar::new(7);
        let mut us = [0.0f64; 3];
        for _ in 0..400 {
            us.rotate_right(1);
            us[0] = rng::Bits64::unit_open0(&mut r) - 0.5;
            let mut y = [0.0; 2];
            for o in 0..m {
                y[o] = (0..m)
                    .map(|j| a1[o * m + j] * h.y(0)[j] + a2[o * m + j] * h.y(1)[j])
                    .sum::<f64>()
                    + (0..3).map(|i| b[i][o] * us[i]).sum::<f64>();
            }
            rls.update(&h, us[0], &y);
            h.push(us[0], &y);
        }
        let (e1, e2) = (rls.ar(1), rls.ar(2));
        for i in 0..4 {
            assert!((e1[i] - a1[i]).abs() < 1e-4, "A1 {e1:?}");
            assert!((e2[i] - a2[i]).abs() < 1e-4, "A2 {e2:?}");
        }
    }
}
