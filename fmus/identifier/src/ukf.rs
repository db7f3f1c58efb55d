//! Unscented and iterated unscented Kalman filters (thesis §5.3.1.3–4).
//!
//! # Sigma points and weights (5-14, 5-15)
//! `χ₀ = x̄`, `χ_i = x̄ ± (√((L+λ)P))_i` (columns of the lower Cholesky factor), with
//! `λ = α²(L+κ) − L` (the thesis's γ), `w₀ᵐ = λ/(L+λ)`, `w₀ᶜ = w₀ᵐ + 1 − α² + β`,
//! `w_iᵐ = w_iᶜ = 1/(2(L+λ))`. Defaults `α = 1, β = 2, κ = 0` ([`Scaling::default`]):
//! `α = 1` keeps every weight positive for the small L here (with α ≪ 1 the centre weight is
//! a large negative number and `P⁻` can lose definiteness); β = 2 is optimal for Gaussian
//! priors; κ = 0 as the thesis.
//!
//! # Time update (5-16)
//! Each sigma point is propagated by the RK4 map; `x̂⁻ = Σ wᵐ χ`, `P⁻ = Σ wᶜ (χ−x̂⁻)(χ−x̂⁻)ᵀ + Q`
//! (the thesis writes `wᶜ` in the mean; `wᵐ` is the unscented transform).
//!
//! # Measurement sigma points
//! [`SigmaMode::Redraw`] (default) draws a fresh set from `(x̂⁻, P⁻)` — exact for linear
//! models, so the UKF equals the Kalman filter there. [`SigmaMode::Augmented`] is the
//! thesis's (5-16) set `[χ_{0:2L}, χ₀ ± ν√Q]` with weights for `Lᵃ = 2L`, `ν = √(Lᵃ+λᵃ)`
//! (Van der Merwe 2004), which saves the second factorisation but is not exact for linear
//! models (its covariance is `(L+κ)/(2L+κ)·ΦPΦᵀ + Q`).
//!
//! # Measurement update (5-17)
//! `K = P_xy P_yy⁻¹`, `x̂ = x̂⁻ + K(y − ŷ⁻)`, `P = P⁻ − K P_yy Kᵀ`, symmetrised; a failed
//! Cholesky at the next sigma set is repaired with jitter ([`crate::linalg::sqrt_spd`]).
//!
//! # Lower bounds ([`Ukf::lower`], excitation-aware update only)
//! Entries with a lower bound (the stiffnesses and dampings, `0.01·|θ₀|`) are clipped at it
//! in every sigma point and in the updated mean: sigma-point clipping and estimate
//! projection (Kandepu, Foss & Imsland 2008, "Applying the unscented Kalman filter for
//! nonlinear state estimation", J. Process Control 18; Simon 2010, "Kalman filtering with
//! state constraints: a survey", IET Control Theory Appl. 4). Without them a parameter
//! whose spread `√(L+λ)·σ` exceeds its value yields sigma points with a negative stiffness,
//! an unstable model whose propagated spread grows without bound: measured on the 3DOF
//! case (σ_k = 2k₀ at the start), P reached 1e46 within 10 s and the Cholesky factorisation
//! failed. Empty (the default, the thesis's filter): nothing is clipped.
//!
//! # IUKF (5-18 – 5-20)
//! After the UKF update (`x̂_{k,1}, P_{k,1}`), with `g = 1`: for j = 2…N, sigma points from
//! `(x̂_{k,j−1}, P_{k,j−1})` (5-18); `ŷ_{k,j}, P_yy, P_xy, K_j` as (5-19);
//! `x̂_{k,j} = x̂_{k,j−1} + g K_j (y − ŷ_{k,j})`. The
//! iterate is accepted while (5-20) holds,
//! `x̃ᵀP_{k,j−1}⁻¹x̃ + ỹ_jᵀR⁻¹ỹ_j < ỹ_{j−1}ᵀR⁻¹ỹ_{j−1}` (`ỹ_j = y − h(x̂_{k,j})`), and then
//! `g ← η g`. The covariance recursion `P_{k,j} = P_{k,j−1} − K_j P_yy K_jᵀ` is the thesis's
//! ([`Ukf::iukf_shrink`] = true, default); it subtracts the information of the same
//! measurement once per accepted iteration, so with many iterations P collapses (in the
//! §5.3.2.1 study with 4 updates, 4 seeds of 10 then fail). `iukf_shrink = false` keeps the
//! UKF-updated `P_{k,1}` and iterates the mean only. On the first failure the last *accepted* iterate is kept (the thesis's step 7
//! keeps `x̂_{k,j}`; we discard an iterate that increased the cost — documented deviation).

use crate::linalg::{inv_spd, sqrt_spd, symmetrise};
use crate::model::{observe, rk4, Model};
use nalgebra::{DMatrix, DVector};

/// Unscented-transform scaling.
#[derive(Debug, Clone, Copy, serde::Serialize, serde::Deserialize)]
pub struct Scaling {
    pub alpha: f64,
    pub beta: f64,
    pub kappa: f64,
}

impl Default for Scaling {
    fn default() -> Self {
        Self {
            alpha: 1.0,
            beta: 2.0,
            kappa: 0.0,
        }
    }
}

impl Scaling {
    /// `(λ, wᵐ₀, wᶜ₀, w_i)` for dimension `l`.
    pub fn weights(&self, l: usize) -> (f64, f64, f64, f64) {
        let l = l as f64;
        let lam = self.alpha * self.alpha * (l + self.kappa) - l;
        let wm0 = lam / (l + lam);
        let wc0 = wm0 + 1.0 - self.alpha * self.alpha + self.beta;
        (lam, wm0, wc0, 0.5 / (l + lam))
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum SigmaMode {
    Redraw,
    Augmented,
}

/// UKF (`max_iter = 1`) or IUKF (`max_iter > 1`).
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct Ukf {
    pub x: DVector<f64>,
    pub p: DMatrix<f64>,
    pub q: DMatrix<f64>,
    pub r: DMatrix<f64>,
    pub scaling: Scaling,
    pub mode: SigmaMode,
    pub substeps: usize,
    /// Total measurement updates per sample (1 = UKF).
    pub max_iter: usize,
    /// IUKF gain decay η.
    pub eta: f64,
    /// IUKF: shrink P at every accepted iteration (the thesis's (5-19), default); `false`
    /// keeps the UKF-updated `P_{k,1}` and iterates the mean only.
    pub iukf_shrink: bool,
    /// Lower bounds `(index, bound)` of some entries (excitation-aware update: parameter
    /// positivity, module docs); empty: none (the thesis's filter).
    #[serde(default)]
    pub lower: Vec<(usize, f64)>,
    /// Propagated sigma points of the last prediction (Augmented mode).
    chi: Vec<DVector<f64>>,
    pub last_iter: usize,
}

fn sigma(
    x: &DVector<f64>,
    p: &mut DMatrix<f64>,
    s: &Scaling,
    lower: &[(usize, f64)],
) -> Result<Vec<DVector<f64>>, String> {
    let l = x.len();
    let (lam, ..) = s.weights(l);
    let sq = sqrt_spd(p)? * (l as f64 + lam).sqrt();
    let mut pts = Vec::with_capacity(2 * l + 1);
    pts.push(x.clone());
    for i in 0..l {
        pts.push(x + sq.column(i));
    }
    for i in 0..l {
        pts.push(x - sq.column(i));
    }
    for pt in pts.iter_mut() {
        clip(pt, lower);
    }
    Ok(pts)
}

/// Entries below their lower bound set to it.
fn clip(x: &mut DVector<f64>, lower: &[(usize, f64)]) {
    for &(i, b) in lower {
        if x[i] < b {
            x[i] = b;
        }
    }
}

/// Weighted mean and covariance (`wm`, `wc` per point).
fn moments(pts: &[DVector<f64>], wm: &[f64], wc: &[f64]) -> (DVector<f64>, DMatrix<f64>) {
    let n = pts[0].len();
    let mut mean = DVector::zeros(n);
    for (p, w) in pts.iter().zip(wm) {
        mean.axpy(*w, p, 1.0);
    }
    let mut cov = DMatrix::zeros(n, n);
    for (p, w) in pts.iter().zip(wc) {
        let d = p - &mean;
        cov.ger(*w, &d, &d, 1.0);
    }
    (mean, cov)
}

fn weight_vecs(s: &Scaling, l: usize, npts: usize) -> (Vec<f64>, Vec<f64>) {
    let (_, wm0, wc0, wi) = s.weights(l);
    let mut wm = vec![wi; npts];
    let mut wc = vec![wi; npts];
    wm[0] = wm0;
    wc[0] = wc0;
    (wm, wc)
}

/// One unscented measurement step from points `pts` around `xbar`.
struct Meas {
    yhat: DVector<f64>,
    pyy: DMatrix<f64>,
    pxy: DMatrix<f64>,
}

fn measure<M: Model + ?Sized>(
    m: &M,
    pts: &[DVector<f64>],
    xbar: &DVector<f64>,
    wm: &[f64],
    wc: &[f64],
    r: &DMatrix<f64>,
    u: &[f64],
) -> Meas {
    let ys: Vec<DVector<f64>> = pts.iter().map(|p| observe(m, p.as_slice(), u)).collect();
    let (yhat, pyy) = moments(&ys, wm, wc);
    let mut pxy = DMatrix::zeros(xbar.len(), yhat.len());
    for ((p, y), w) in pts.iter().zip(&ys).zip(wc) {
        pxy.ger(*w, &(p - xbar), &(y - &yhat), 1.0);
    }
    Meas {
        yhat,
        pyy: pyy + r,
        pxy,
    }
}

impl Ukf {
    pub fn new(x0: DVector<f64>, p0: DMatrix<f64>, q: DMatrix<f64>, r: DMatrix<f64>) -> Self {
        Self {
            x: x0,
            p: p0,
            q,
            r,
            scaling: Scaling::default(),
            mode: SigmaMode::Redraw,
            substeps: 1,
            max_iter: 1,
            eta: 0.5,
            iukf_shrink: true,
            lower: Vec::new(),
            chi: Vec::new(),
            last_iter: 0,
        }
    }

    /// IUKF with up to `max_iter` updates per sample and gain decay `eta`.
    pub fn iterated(mut self, max_iter: usize, eta: f64) -> Self {
        self.max_iter = max_iter.max(1);
        self.eta = eta;
        self
    }

    /// Time update over `[t, t + dt]` (5-14 – 5-16).
    pub fn predict<M: Model + ?Sized>(
        &mut self,
        m: &M,
        u: &[f64],
        t: f64,
        dt: f64,
    ) -> Result<(), String> {
        let l = self.x.len();
        let pts = sigma(&self.x, &mut self.p, &self.scaling, &self.lower)?;
        let prop: Vec<DVector<f64>> = pts
            .iter()
            .map(|p| DVector::from_vec(rk4(m, p.as_slice(), u, t, dt, self.substeps)))
            .collect();
        let (wm, wc) = weight_vecs(&self.scaling, l, 2 * l + 1);
        let (mean, cov) = moments(&prop, &wm, &wc);
        self.x = mean;
        self.p = cov + &self.q;
        symmetrise(&mut self.p);
        self.chi = prop;
        Ok(())
    }

    /// Measurement update (5-16 – 5-20).
    pub fn update<M: Model + ?Sized>(
        &mut self,
        m: &M,
        y: &DVector<f64>,
        u: &[f64],
    ) -> Result<(), String> {
        let l = self.x.len();
        let (pts, wm, wc) = match self.mode {
            SigmaMode::Redraw => {
                let (wm, wc) = weight_vecs(&self.scaling, l, 2 * l + 1);
                (
                    sigma(&self.x, &mut self.p, &self.scaling, &self.lower)?,
                    wm,
                    wc,
                )
            }
            SigmaMode::Augmented => {
                let la = 2 * l;
                let (lam_a, ..) = self.scaling.weights(la);
                let nu = (la as f64 + lam_a).sqrt();
                let mut q = self.q.clone();
                let sq = sqrt_spd(&mut q)? * nu;
                let mut pts = self.chi.clone();
                for i in 0..l {
                    pts.push(&self.chi[0] + sq.column(i));
                }
                for i in 0..l {
                    pts.push(&self.chi[0] - sq.column(i));
                }
                let (wm, wc) = weight_vecs(&self.scaling, la, pts.len());
                (pts, wm, wc)
            }
        };
        let ms = measure(m, &pts, &self.x, &wm, &wc, &self.r, u);
        let k = &ms.pxy * inv_spd(&ms.pyy)?;
        let mut x = &self.x + &k * (y - &ms.yhat);
        let mut p = &self.p - &k * &ms.pyy * k.transpose();
        symmetrise(&mut p);
        self.last_iter = 1;
        if self.max_iter > 1 {
            let rinv = inv_spd(&self.r)?;
            let cost = |z: &DVector<f64>| {
                let e = y - observe(m, z.as_slice(), u);
                (e.transpose() * &rinv * &e)[(0, 0)]
            };
            let (wm, wc) = weight_vecs(&self.scaling, l, 2 * l + 1);
            let mut g = 1.0;
            let mut c_prev = cost(&x);
            for _ in 1..self.max_iter {
                let mut pj = p.clone();
                let pts = sigma(&x, &mut pj, &self.scaling, &self.lower)?;
                let ms = measure(m, &pts, &x, &wm, &wc, &self.r, u);
                let kj = &ms.pxy * inv_spd(&ms.pyy)?;
                let xn = &x + &kj * (y - &ms.yhat) * g;
                let mut pn = &pj - &kj * &ms.pyy * kj.transpose();
                symmetrise(&mut pn);
                let dx = &xn - &x;
                let pinv = match inv_spd(&pj) {
                    Ok(v) => v,
                    Err(_) => break,
                };
                let c_new = cost(&xn);
                let lhs = (dx.transpose() * pinv * &dx)[(0, 0)] + c_new;
                if lhs >= c_prev || lhs.is_nan() {
                    break;
                }
                x = xn;
                if self.iukf_shrink {
                    p = pn;
                }
                c_prev = c_new;
                g *= self.eta;
                self.last_iter += 1;
            }
        }
        clip(&mut x, &self.lower);
        self.x = x;
        self.p = p;
        Ok(())
    }
}
