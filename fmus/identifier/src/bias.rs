//! Bias compensation of the excitation-aware RLS update for noisy regressors (errors in
//! variables).
//!
//! # The bias
//! The regressors are integrated from the measured accelerations ([`crate::regress`]):
//! `Φ_k = Φ⁰_k + N_k`, `y_k = y⁰_k + w_k` with `N_k`, `w_k` the white acceleration noise
//! passed through the integrators and high-pass filters. Least squares solves
//! `(Σ ΦᵀΦ) θ̂ = Σ Φᵀy` and, since `E[N_kᵀN_k] ≠ 0`,
//!
//! ```text
//! θ̂ → (Σ Φ⁰ᵀΦ⁰ + Σ E[NᵀN])⁻¹ (Σ Φ⁰ᵀΦ⁰ θ + Σ E[Nᵀw])                          (1)
//! ```
//!
//! `E[NᵀN]` is positive: the stiffnesses are pulled toward zero. Its size: a unit white
//! input through the double leaky integrator `L²` has the stationary variance
//! `Σ_j h_x(j)² ≈ Δt/(4ε³)` (`ε = 2πf_c`), the left side's noise `HP²` about 1; the noise of
//! the storey-force term `k·x` against the inertia noise `m·a` is `(k/m)² Δt/(4ε³)` ≈ 220 in
//! the 3DOF case (k/m ≈ 5.2e3 s⁻², f_c = 0.5 Hz, Δt = 1 ms) and ≈ 8 in the 2DOF cases:
//! the integrated noise, not the noise of y, sets the bias. The cross term `E[Nᵀw]` is of
//! order `2ε²m/k` of the `NᵀN` term (0.4 % in the 3DOF case, 2 % in the 2DOF cases).
//!
//! # The compensation (bias-compensated least squares)
//! Subtract the noise's expected contribution from the information and from the normal
//! equations' right side (Sagara & Wada 1977, "On-line modified least-squares parameter
//! estimation of linear discrete dynamical systems", Int. J. Control 25; Stoica & Söderström
//! 1982, "Bias correction in least-squares identification", Int. J. Control 35; Zheng 1998,
//! "A bias correction method for identification of linear dynamic errors-in-variables
//! models", Automatica 34). Per sample, with the sample weight `w_k` and the same forgetting
//! as the information (`D = W P W`, [`crate::excite`] (5)):
//!
//! ```text
//! Δ_k = w_k Σ_c σ_c² G_c(k),   δ_k = w_k Σ_c σ_c² H_c(k)       noise moments        (2)
//! R_k = D⁻¹ + w_k ΦᵀΦ − Δ_k                                     information          (3)
//! θ̂_k = θ̂_{k−1} + P_k (w_k Φᵀ e_k + Δ_k θ̂_{k−1} − δ_k),  P_k = R_k⁻¹               (4)
//! ```
//!
//! (4) is the exact recursion of `R_k θ̂_k = D⁻¹θ̂_{k−1} + w_k Φᵀy − δ_k`: the forgotten,
//! weighted sums of `ΦᵀΦ − E[NᵀN]` and `Φᵀy − E[Nᵀw]`, whose expectations are the noise-free
//! normal equations. `P_k` is computed from the update without compensation `P'`
//! (Joseph form, [`crate::mff`]) as `P_k = (I − P'Δ_k)⁻¹ P'`. Removing information can make
//! `R_k` indefinite where the data carry little more than noise (the known weakness of
//! BCLS at low signal-to-noise ratio); the removed part is bounded per sample by a share of
//! what the sample adds, `tr(P'Δ_k) ≤ min(1, tr(Φ̃P'Φ̃ᵀ))·`[`MAX_SHARE`] (`Δ_k`, `δ_k`
//! scaled down otherwise; Φ̃ the weighted regressor), which keeps the eigenvalues of `P'Δ_k`
//! below 1 and `P_k` positive definite by induction. The compensation starts after
//! [`T_START`]: in the initial convergence (P₀ up to 1e20) the realised noise of the first,
//! strongly correlated samples is far from its expectation, and compensating from the first
//! sample left residuals large enough to inflate the change detector's 5 s reference
//! (3DOF, 1 %, seed 4: the detection of the 5 s damage came 48 ms late and the undamaged
//! storeys dipped 40 %).
//!
//! # What it does and does not do (measured, `results/identification/rls_diagnostics/bias*`)
//! It removes the *mean* of the bias. In off-line least squares over 10–25 s the 3DOF
//! stiffnesses at 5 % noise are −29, −28, −20 % off with the noisy regressors, 0 with the
//! noiseless ones, −9, −8, −5 % compensated (the 2DOF cases: −23, −18 % → −0.4, −2.9 %).
//! In the recursive update it cannot remove the *fluctuation* of the realised noise
//! energy over the estimator's memory: the noise of `L²` is correlated over `≈ 2/ε` (0.6 s
//! at the 3DOF corner f_c = 0.5 Hz, 6 s at the 2DOF cases' 0.05 Hz), as long as the memory
//! itself (≈ 0.7 s, [`crate::excite::T_FADE_RLS`]), so the realised `Σ NᵀN` over the
//! memory is a few independent draws and the compensated estimate is unbiased but noisier:
//! 3DOF after 10 s, 5 %, seeds 1–5, k errors −8.2 ± 5.2, −6.2 ± 8.3, −6.1 ± 6.8 % without,
//! +2.1 ± 17.7, +3.3 ± 19.4, +2.1 ± 12.8 % with; on the 2DOF cases at their corner it
//! diverges at 3–5 %. With the regressors' filter corner three times higher the noise
//! variance of `L²` falls by 27 (`∝ ε⁻³`) and its correlation time by 3: then −4.5 ± 2.0,
//! −4.1 ± 3.5, −3.8 ± 3.9 % without and +1.4 ± 2.4, +2.7 ± 4.5, +1.3 ± 4.5 % with. On the
//! robust study's targets (seeds 1–20, `rls_diagnostics/bias_corner_sweep.md`) the 3DOF case
//! at 5 % meets them in 18, 20, 3 of 20 runs (damage at 5 s, 10 s, 15 s) at a corner of 6 Hz
//! without and in 20, 20, 20 with the compensation (at 0.5 Hz: 0, 0, 0 either way).
//!
//! # The noise moments
//! Channel c (a floor's or the ground's acceleration, white, variance σ_c²) enters entry
//! (r, j) of Φ as `A_c[r, j]·(F_j ∗ n_c)` and row r of y as `B_c[r]·(Y ∗ n_c)`, with `F_j` the
//! filter of column j (`X = L²` for a displacement, `V = HP·L` for a velocity) and `Y = HP²`
//! ([`crate::regress::ShearRegressor::noise_structure`]). With `M_ab(k) = Σ_{i≤k} a(i) b(i)`
//! the cumulative products of the unit impulse responses (exact from the first sample on,
//! while the filters' noise variance still builds up; [`Moments`]):
//!
//! ```text
//! G_c(k)[j, l] = M_{F_j F_l}(k) [A_cᵀA_c]_{jl},   H_c(k)[j] = M_{F_j Y}(k) [A_cᵀB_c]_j      (5)
//! ```
//!
//! The noise variances σ_c² are known, as the Kalman filters' measurement noise R is
//! ([`crate::studies::kalman`]).

use crate::regress::{HighPass, Leaky};
use nalgebra::{DMatrix, DVector};

/// Largest share of the information a sample adds, `min(1, tr(Φ̃P'Φ̃ᵀ))`, that its
/// compensation may remove (as `tr(P'Δ_k)`, module docs).
pub const MAX_SHARE: f64 = 0.5;
/// The compensation starts after this time \[s\] (module docs).
pub const T_START: f64 = 1.0;

/// Filter of a regressor column.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Kind {
    /// `X = L²` (displacement).
    Disp = 0,
    /// `V = HP·L` (velocity).
    Vel = 1,
}

/// Cumulative products `M_ab(k)` of the unit impulse responses of `X`, `V`, `Y` (index 0, 1,
/// 2).
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct Moments {
    lv: Leaky,
    lx: Leaky,
    hv: HighPass,
    hy: [HighPass; 2],
    k: usize,
    pub m: [[f64; 3]; 3],
}

impl Moments {
    pub fn new(dt: f64, fc: f64) -> Self {
        Self {
            lv: Leaky::new(dt, fc),
            lx: Leaky::new(dt, fc),
            hv: HighPass::new(dt, fc),
            hy: [HighPass::new(dt, fc); 2],
            k: 0,
            m: [[0.0; 3]; 3],
        }
    }

    /// Next sample: the impulse responses at it, added to the sums.
    pub fn advance(&mut self) {
        let u = if self.k == 0 { 1.0 } else { 0.0 };
        self.k += 1;
        let v = self.lv.step(u);
        let h = [self.lx.step(v), self.hv.step(v), {
            let a = self.hy[0].step(u);
            self.hy[1].step(a)
        }];
        for a in 0..3 {
            for b in 0..3 {
                self.m[a][b] += h[a] * h[b];
            }
        }
    }
}

/// How each noise channel enters the regression (module docs, (5)).
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct Structure {
    /// Filter of each column of Φ.
    pub kinds: Vec<Kind>,
    /// Rows of Φ (a sample with fewer rows, i.e. a bad sensor, is not compensated).
    pub rows: usize,
    /// Per channel `A_cᵀA_c` (n × n) and `A_cᵀB_c` (n).
    pub g: Vec<DMatrix<f64>>,
    pub h: Vec<DVector<f64>>,
}

impl Structure {
    /// From the per-channel coefficients `A_c` (m × n) and `B_c` (m).
    pub fn new(kinds: Vec<Kind>, a: &[DMatrix<f64>], b: &[DVector<f64>]) -> Self {
        Self {
            kinds,
            rows: a.first().map_or(0, |a| a.nrows()),
            g: a.iter().map(|a| a.transpose() * a).collect(),
            h: a.iter().zip(b).map(|(a, b)| a.transpose() * b).collect(),
        }
    }

    pub fn channels(&self) -> usize {
        self.g.len()
    }
}

/// The compensation of one estimator: structure, noise variances, moments so far.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct Compensation {
    pub structure: Structure,
    /// Noise variance σ_c² of each channel.
    pub sigma2: Vec<f64>,
    pub moments: Moments,
    /// Samples before the compensation starts ([`T_START`]).
    pub start: usize,
}

impl Compensation {
    pub fn new(structure: Structure, sigma2: Vec<f64>, dt: f64, fc: f64) -> Self {
        Self {
            structure,
            sigma2,
            moments: Moments::new(dt, fc),
            start: (T_START / dt).round() as usize,
        }
    }

    /// Past the start ([`T_START`]).
    pub fn active(&self) -> bool {
        self.moments.k > self.start
    }

    /// Advance to the next sample; its expected noise moments `(Σ_c σ_c² G_c, Σ_c σ_c² H_c)`
    /// (unweighted, module docs (2)).
    pub fn step(&mut self) -> (DMatrix<f64>, DVector<f64>) {
        self.moments.advance();
        self.current()
    }

    /// The moments at the current sample.
    pub fn current(&self) -> (DMatrix<f64>, DVector<f64>) {
        let s = &self.structure;
        let n = s.kinds.len();
        let m = &self.moments.m;
        let mut big = DMatrix::zeros(n, n);
        let mut small = DVector::zeros(n);
        for (c, &s2) in self.sigma2.iter().enumerate() {
            if s2 <= 0.0 {
                continue;
            }
            for j in 0..n {
                let kj = s.kinds[j] as usize;
                small[j] += s2 * m[kj][2] * s.h[c][j];
                for l in 0..n {
                    big[(j, l)] += s2 * m[kj][s.kinds[l] as usize] * s.g[c][(j, l)];
                }
            }
        }
        (big, small)
    }
}

/// Apply the compensation (module docs (3)–(4)) to the update without it: `p` the covariance
/// `P'` after the sample, `theta_prev` θ̂_{k−1}, `grad` = `w Φᵀe` (all in the first `n` of the
/// possibly augmented dimensions), `big`, `small` = Δ_k, δ_k (n × n, n) already weighted.
/// Returns `P_k` and the step of θ̂.
pub fn apply(
    p: &DMatrix<f64>,
    theta_prev: &DVector<f64>,
    grad: &DVector<f64>,
    big: &DMatrix<f64>,
    small: &DVector<f64>,
    added: f64,
) -> Result<(DMatrix<f64>, DVector<f64>), String> {
    let na = p.nrows();
    let n = big.nrows();
    let mut dl = DMatrix::zeros(na, na);
    dl.view_mut((0, 0), (n, n)).copy_from(big);
    let mut ds = DVector::zeros(na);
    ds.rows_mut(0, n).copy_from(small);
    // bound the information removed by this sample by a share of what it adds
    let removed = (p * &dl).trace();
    let cap = (MAX_SHARE * added).min(MAX_SHARE);
    if removed > cap {
        let f = cap / removed;
        dl *= f;
        ds *= f;
    }
    let a = DMatrix::identity(na, na) - p * &dl;
    let mut pk = a
        .lu()
        .solve(p)
        .ok_or("bias compensation: singular update")?;
    crate::linalg::symmetrise(&mut pk);
    let g = grad + &dl * theta_prev - ds;
    let step = &pk * g;
    Ok((pk, step))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mff::Mff;
    use crate::regress::ShearRegressor;
    use crate::studies::rls::{Driver, Est};
    use ground_motion::Rng;
    use std::f64::consts::PI;

    /// The moments against the continuous-time limits of the filters (ε = 2πf_c, εΔt ≪ 1):
    /// `L²`: impulse response `Δt·t e^{−εt}`, `Σ h² → Δt/(4ε³)`; `HP·L`: `Δt(1 − εt)e^{−εt}`,
    /// `Σ h² → Δt/(4ε)`, orthogonal to the former (`∫ t(1 − εt)e^{−2εt} dt = 0`).
    #[test]
    fn moments_match_the_continuous_filters() {
        let (dt, fc) = (1e-3, 0.5);
        let eps = 2.0 * PI * fc;
        let mut m = Moments::new(dt, fc);
        for _ in 0..(20.0 / (eps * dt)) as usize {
            m.advance();
        }
        let xx = m.m[0][0] * 4.0 * eps.powi(3) / dt;
        let vv = m.m[1][1] * 4.0 * eps / dt;
        let xv = m.m[0][1] / (m.m[0][0] * m.m[1][1]).sqrt();
        assert!((xx - 1.0).abs() < 0.01, "Σ h_x² · 4ε³/Δt = {xx}");
        assert!((vv - 1.0).abs() < 0.01, "Σ h_v² · 4ε/Δt = {vv}");
        assert!(xv.abs() < 0.01, "correlation of X and V: {xv}");
        assert!((m.m[2][2] - 1.0).abs() < 0.02, "Σ h_y² = {}", m.m[2][2]);
    }

    /// The structure against the regressor itself: white noise alone on every channel through
    /// [`ShearRegressor`], the sample mean of `ΦᵀΦ` and `Φᵀy` against `Σ σ² G`, `Σ σ² H`.
    #[test]
    fn noise_structure_matches_the_regressor_on_pure_noise() {
        let (dt, fc, n) = (0.01, 0.5, 2);
        let mut reg = ShearRegressor::new(vec![2.0, 1.0], dt, fc);
        let sd = [0.3, 0.5, 0.2]; // floors 1, 2, ground
        let s2: Vec<f64> = sd.iter().map(|s| s * s).collect();
        let mut c = Compensation::new(reg.noise_structure(true), s2, dt, fc);
        let mut rng = Rng::new(3);
        let (mut a, mut b) = (DMatrix::zeros(2 * n, 2 * n), DVector::zeros(2 * n));
        let mut y2 = 0.0;
        let (skip, samples) = (2000, 400_000);
        for k in 0..skip + samples {
            let noise: Vec<f64> = sd.iter().map(|s| s * rng.normal()).collect();
            let rel = [noise[0] - noise[2], noise[1] - noise[2]];
            let lhs = [2.0 * noise[0], noise[1]];
            let (phi, y) = reg.step(&rel, &lhs);
            c.step();
            if k >= skip {
                a += phi.transpose() * &phi;
                b += phi.transpose() * &y;
                y2 += y.norm_squared();
            }
        }
        a /= samples as f64;
        b /= samples as f64;
        y2 /= samples as f64;
        let (g, h) = c.current();
        for i in 0..2 * n {
            let r = a[(i, i)] / g[(i, i)];
            assert!(
                (r - 1.0).abs() < 0.1,
                "E[ΦᵀΦ]_{i}{i}: measured/expected {r}"
            );
        }
        // the coupling of storey 1's and 2's stiffness columns (shared floor-1 noise)
        let r = a[(0, 1)] / g[(0, 1)];
        assert!((r - 1.0).abs() < 0.15, "E[ΦᵀΦ]_01: measured/expected {r}");
        // the cross term E[Φᵀw], as a correlation of a column with y
        for i in 0..2 * n {
            let scale = (a[(i, i)] * y2).sqrt();
            assert!(
                (b[i] - h[i]).abs() < 0.03 * scale,
                "E[Φᵀy]_{i}: measured {} expected {} (scale {scale})",
                b[i],
                h[i]
            );
        }
    }

    /// One storey with a known motion `x = sin 2πt + 0.05 sin 2π·10t` (the acceleration
    /// dominated by the fast component, the displacement by the slow one, as in the 3DOF
    /// case): `y = m a − p = −k x − c ẋ`, the acceleration measured with white noise (15 % of
    /// its RMS; ≈ 7 % of the displacement power in the regressor). The excitation-aware AMFF-RLS alone underestimates k (errors in variables);
    /// with the compensation the mean over 20–60 s is within 2 % of k (seeds 11–13: plain
    /// −7.8, −6.0, −6.8 %, compensated −0.0, +2.0, +1.1 %).
    #[test]
    fn compensated_update_removes_the_errors_in_variables_bias() {
        let (dt, fc, m, k, c) = (0.002, 0.3, 1.0, 400.0, 2.0);
        let steps = (60.0 / dt) as usize;
        let (w, amp) = ([2.0 * PI, 2.0 * PI * 10.0], [1.0, 0.05]);
        let motion = |t: f64| {
            let (mut x, mut v, mut a) = (0.0, 0.0, 0.0);
            for i in 0..2 {
                x += amp[i] * (w[i] * t).sin();
                v += amp[i] * w[i] * (w[i] * t).cos();
                a -= amp[i] * w[i] * w[i] * (w[i] * t).sin();
            }
            (x, v, a)
        };
        let rms_a =
            (0.5 * ((amp[0] * w[0] * w[0]).powi(2) + (amp[1] * w[1] * w[1]).powi(2))).sqrt();
        let sd = 0.15 * rms_a;
        let run = |compensated: bool, seed: u64| {
            let mut reg = ShearRegressor::new(vec![m], dt, fc);
            let mut d = Driver::new(Est::Amff, &[300.0, 1.0], &[1e8, 1e8], dt, &[0.5, 2.0], None)
                .excitation_aware(dt);
            if compensated {
                let s = reg.noise_structure(true);
                d = d.bias_compensation(s, vec![sd * sd, 0.0], dt, fc);
            }
            let mut rng = Rng::new(seed);
            let (mut sum, mut cnt) = (0.0, 0.0);
            for j in 0..steps {
                let t = j as f64 * dt;
                let (x, v, a) = motion(t);
                let p = m * a + k * x + c * v;
                let an = a + sd * rng.normal();
                let (phi, y) = reg.step(&[an], &[m * an - p]);
                d.step(&phi, &y).expect("update");
                if t >= 20.0 {
                    sum += d.s.theta()[0];
                    cnt += 1.0;
                }
            }
            sum / cnt / k - 1.0
        };
        let (mut plain, mut comp) = (0.0, 0.0);
        for seed in [11, 12, 13] {
            let (p, q) = (run(false, seed), run(true, seed));
            assert!(
                q.abs() < 0.5 * p.abs(),
                "seed {seed}: plain {p:+.4}, compensated {q:+.4}"
            );
            plain += p / 3.0;
            comp += q / 3.0;
        }
        assert!(
            plain < -0.04,
            "plain update: k off by {plain:+.4} on average"
        );
        assert!(
            comp.abs() < 0.02,
            "compensated: k off by {comp:+.4} on average"
        );
    }

    /// The thesis's AMFF-RLS ignores the compensation (its update has none), bit for bit; the
    /// excitation-aware update with zero noise variances equals the one without to round-off.
    #[test]
    fn compensation_leaves_the_thesis_update_and_zero_noise_unchanged() {
        let (dt, fc) = (0.01, 0.05);
        let mut reg = ShearRegressor::new(vec![1.0, 1.0], dt, fc);
        let s = reg.noise_structure(true);
        let mk = |aware: bool, comp: Option<Vec<f64>>| {
            let mut m = Mff::new(DVector::from_vec(vec![5.0, 5.0, 0.2, 0.2]), 1e10, 1.0)
                .adaptive(1.0, 0.95);
            if aware {
                m = m.excitation_aware(dt);
            }
            if let Some(s2) = comp {
                m = m.bias_compensation(Compensation::new(s.clone(), s2, dt, fc));
            }
            m
        };
        let mut pairs = [
            (mk(false, None), mk(false, Some(vec![0.01; 3]))),
            (mk(true, None), mk(true, Some(vec![0.0; 3]))),
        ];
        let mut rng = Rng::new(5);
        for j in 0..3000 {
            let t = j as f64 * dt;
            let a = [(3.0 * t).sin() + 0.1 * rng.normal(), (5.0 * t).cos()];
            let (phi, y) = reg.step(&a, &[-10.0 * a[0], -7.0 * a[1]]);
            for (u, v) in pairs.iter_mut() {
                u.update(&phi, &y).expect("update");
                v.update(&phi, &y).expect("update");
            }
        }
        let (u, v) = &pairs[0];
        assert_eq!(u.theta, v.theta, "thesis update changed");
        assert_eq!(u.p, v.p);
        let (u, v) = &pairs[1];
        for i in 0..4 {
            let r = (u.theta[i] - v.theta[i]).abs() / u.theta[i].abs().max(1e-12);
            assert!(r < 1e-9, "θ_{i}: {} vs {}", u.theta[i], v.theta[i]);
        }
    }
}
