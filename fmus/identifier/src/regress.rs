//! Online regressors for the RLS family from noisy accelerations (thesis §5.4.3).
//!
//! # Velocities and displacements: leaky integration with consistent filtering
//! Relative velocities and displacements are integrated online from the measured relative
//! accelerations by the leaky trapezoidal integrator
//! `L: v_k = ρ v_{k−1} + (Δt/2)(a_k + a_{k−1})`, `ρ = exp(−ε Δt)`, `ε = 2π f_c`
//! (default f_c = 0.05 Hz). A pure integrator turns the white measurement noise into a random
//! walk (velocity) and an integrated random walk (displacement) that dominates within
//! seconds; the leak bounds the drift. In z, `L = T·HP` with `T` the trapezoidal integrator
//! and `HP(z) = (1 − z⁻¹)/(1 − ρz⁻¹)` a first-order high-pass. So `v̂ = HP(v)` and
//! `x̂ = L(v̂) = HP²(x)`: the estimated kinematics are *high-passed* true kinematics. To keep
//! the regression `y = Φθ` exact, every other column and the left side are passed through
//! the same filter (`HP²` for the displacement form, `HP` for the corrector form): a linear
//! time-invariant filter applied to both sides of a linear relation with constant
//! coefficients preserves it. What is left is the O(Δt²) trapezoid error and, after a
//! parameter change, a filter transient of time constant 1/ε ≈ 3 s.
//!
//! # Shear building, displacement form ([`ShearRegressor`])
//! Row i (floor i): `m_i a_i − p_i = −k_i d_i − c_i ḋ_i + k_{i+1} d_{i+1} + c_{i+1} ḋ_{i+1}`,
//! `θ = [k₁…k_N, c₁…c_N]`, a_i the absolute acceleration. With unknown ground motion
//! (AMFF-RLS-UI) the sensors give accelerations relative to the ground, as the thesis assumes
//! (the relative kinematics are otherwise unknown), and row i reads
//! `m_i ẍ_i − p_i = (…)θ − m_i ẍ_g`: η = −m, f* = HP²(ẍ_g).
//!
//! # SDOF Bouc–Wen, corrector form ([`CorrectorSdof`], (5-56) – (5-59))
//! `r = p − m a` (5-56), `ṙ = c ẍ + k ẋ − β|ẋ||r|^{n−1}r − γẋ|r|^n` (5-55), and the
//! third-order corrector (5-57) `r_k − r_{k−1} = (Δt/12)(5ṙ_k + 8ṙ_{k−1} − ṙ_{k−2})` give
//! `y_k = (12/Δt)(r_k − r_{k−1}) = φ_kᵀ[c, k, β, γ]` with
//! `φ = [Σw ẍ, Σw ẋ, −Σw |ẋ||r|^{n−1}r, −Σw ẋ|r|^n]`, `Σw g = 5g_k + 8g_{k−1} − g_{k−2}`.
//! Only the velocity is integrated (one leaky integrator); y and φ₁, φ₃, φ₄ get one `HP`.

use nalgebra::{DMatrix, DVector};

/// Leaky trapezoidal integrator `L`.
#[derive(Debug, Clone, Copy, serde::Serialize, serde::Deserialize)]
pub struct Leaky {
    rho: f64,
    dt: f64,
    prev_in: f64,
    pub out: f64,
}

impl Leaky {
    pub fn new(dt: f64, fc: f64) -> Self {
        Self {
            rho: (-2.0 * std::f64::consts::PI * fc * dt).exp(),
            dt,
            prev_in: 0.0,
            out: 0.0,
        }
    }
    pub fn step(&mut self, a: f64) -> f64 {
        self.out = self.rho * self.out + 0.5 * self.dt * (a + self.prev_in);
        self.prev_in = a;
        self.out
    }
}

/// First-order high-pass `HP(z) = (1 − z⁻¹)/(1 − ρz⁻¹)`.
#[derive(Debug, Clone, Copy, serde::Serialize, serde::Deserialize)]
pub struct HighPass {
    rho: f64,
    prev_in: f64,
    pub out: f64,
}

impl HighPass {
    pub fn new(dt: f64, fc: f64) -> Self {
        Self {
            rho: (-2.0 * std::f64::consts::PI * fc * dt).exp(),
            prev_in: 0.0,
            out: 0.0,
        }
    }
    pub fn step(&mut self, u: f64) -> f64 {
        self.out = self.rho * self.out + u - self.prev_in;
        self.prev_in = u;
        self.out
    }
}

/// Regressor of an N-storey linear shear building (displacement form).
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct ShearRegressor {
    m: Vec<f64>,
    vel: Vec<Leaky>,
    disp: Vec<Leaky>,
    hp_v: Vec<HighPass>,
    hp_y: Vec<[HighPass; 2]>,
}

impl ShearRegressor {
    pub fn new(m: Vec<f64>, dt: f64, fc: f64) -> Self {
        let n = m.len();
        Self {
            m,
            vel: vec![Leaky::new(dt, fc); n],
            disp: vec![Leaky::new(dt, fc); n],
            hp_v: vec![HighPass::new(dt, fc); n],
            hp_y: vec![[HighPass::new(dt, fc); 2]; n],
        }
    }

    /// `η = −m` (unknown ground acceleration).
    pub fn eta_ground(&self) -> DMatrix<f64> {
        DMatrix::from_fn(self.m.len(), 1, |i, _| -self.m[i])
    }

    /// `η = e_floor` (unknown load on `floor`, 1-based).
    pub fn eta_load(&self, floor: usize) -> DMatrix<f64> {
        DMatrix::from_fn(
            self.m.len(),
            1,
            |i, _| if i + 1 == floor { 1.0 } else { 0.0 },
        )
    }

    /// From relative accelerations `a_rel`, the left side `lhs_i` (`m_i a_i − p_i` with a_i
    /// absolute, or `m_i ẍ_i − p_i` with unknown ground motion) → `(Φ, y)`.
    pub fn step(&mut self, a_rel: &[f64], lhs: &[f64]) -> (DMatrix<f64>, DVector<f64>) {
        let n = self.m.len();
        let mut x = vec![0.0; n];
        let mut v = vec![0.0; n];
        for i in 0..n {
            let vi = self.vel[i].step(a_rel[i]);
            x[i] = self.disp[i].step(vi);
            v[i] = self.hp_v[i].step(vi);
        }
        let d = |s: &[f64], i: usize| s[i] - if i > 0 { s[i - 1] } else { 0.0 };
        let mut phi = DMatrix::zeros(n, 2 * n);
        let mut y = DVector::zeros(n);
        for i in 0..n {
            phi[(i, i)] = -d(&x, i);
            phi[(i, n + i)] = -d(&v, i);
            if i + 1 < n {
                phi[(i, i + 1)] = d(&x, i + 1);
                phi[(i, n + i + 1)] = d(&v, i + 1);
            }
            let h1 = self.hp_y[i][0].step(lhs[i]);
            y[i] = self.hp_y[i][1].step(h1);
        }
        (phi, y)
    }
}

impl ShearRegressor {
    /// How the white noise of each acceleration channel enters `(Φ, y)` ([`crate::bias`]):
    /// channels 0…N−1 the floors' accelerations (the left side's `m_i a_i` and, through the
    /// relative acceleration, the regressors), channel N the ground's (`ground`: the relative
    /// accelerations are formed as `a_i − a_g`; otherwise they are measured, and channel N does
    /// not enter).
    pub fn noise_structure(&self, ground: bool) -> crate::bias::Structure {
        use crate::bias::Kind;
        let n = self.m.len();
        // coefficient of channel c in the relative acceleration of floor i, and in storey i's
        // drift (floor i minus floor i − 1)
        let rel = |i: usize, c: usize| {
            f64::from(u8::from(c == i)) - if ground && c == n { 1.0 } else { 0.0 }
        };
        let drift = |i: usize, c: usize| rel(i, c) - if i > 0 { rel(i - 1, c) } else { 0.0 };
        let mut a = Vec::new();
        let mut b = Vec::new();
        for c in 0..=n {
            let mut ac = DMatrix::zeros(n, 2 * n);
            for i in 0..n {
                ac[(i, i)] = -drift(i, c);
                ac[(i, n + i)] = -drift(i, c);
                if i + 1 < n {
                    ac[(i, i + 1)] = drift(i + 1, c);
                    ac[(i, n + i + 1)] = drift(i + 1, c);
                }
            }
            a.push(ac);
            b.push(DVector::from_fn(
                n,
                |i, _| if i == c { self.m[i] } else { 0.0 },
            ));
        }
        let mut kinds = vec![Kind::Disp; n];
        kinds.extend(vec![Kind::Vel; n]);
        crate::bias::Structure::new(kinds, &a, &b)
    }
}

/// Regressor of the SDOF Bouc–Wen force form (corrector form, (5-56) – (5-59)).
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct CorrectorSdof {
    m: f64,
    n: f64,
    dt: f64,
    vel: Leaky,
    hp: [HighPass; 4],
    /// Last three (ẍ, ẋ, r).
    hist: [[f64; 3]; 3],
    count: usize,
}

impl CorrectorSdof {
    pub fn new(m: f64, n: f64, dt: f64, fc: f64) -> Self {
        Self {
            m,
            n,
            dt,
            vel: Leaky::new(dt, fc),
            hp: [HighPass::new(dt, fc); 4],
            hist: [[0.0; 3]; 3],
            count: 0,
        }
    }

    /// From absolute `a`, relative `a_rel` accelerations and load `p` → `(φ, y)`, `None`
    /// for the first two samples.
    pub fn step(&mut self, a: f64, a_rel: f64, p: f64) -> Option<(DMatrix<f64>, DVector<f64>)> {
        let v = self.vel.step(a_rel);
        let r = p - self.m * a;
        self.hist = [[a_rel, v, r], self.hist[0], self.hist[1]];
        self.count += 1;
        if self.count < 3 {
            return None;
        }
        let w = [5.0, 8.0, -1.0];
        let (mut f1, mut f3, mut f4) = (0.0, 0.0, 0.0);
        let mut f2 = 0.0;
        for (j, h) in self.hist.iter().enumerate() {
            let [acc, vel, rr] = *h;
            let pn = rr.abs().powf(self.n);
            f1 += w[j] * acc;
            f2 += w[j] * vel;
            f3 -= w[j] * vel.abs() * rr.signum() * pn;
            f4 -= w[j] * vel * pn;
        }
        let y = 12.0 / self.dt * (self.hist[0][2] - self.hist[1][2]);
        let phi = DMatrix::from_row_slice(
            1,
            4,
            &[
                self.hp[0].step(f1),
                f2,
                self.hp[1].step(f3),
                self.hp[2].step(f4),
            ],
        );
        Some((phi, DVector::from_element(1, self.hp[3].step(y))))
    }
}
