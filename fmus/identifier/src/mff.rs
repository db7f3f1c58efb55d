//! RLS with multiple forgetting factors: RLS-MFF (5-37 – 5-42), the adaptive factors of
//! AMFF-RLS (5-43) and the unknown-input form AMFF-RLS-UI (5-44 – 5-53).
//!
//! Each parameter θ_i has a scalar "covariance" `P_i` and its own factor `λ_i`; with
//! `y_k ∈ ℝᵐ`, `Φ_k` m × n and `φ_i` its i-th column, `D = diag(P_{i,k−1}/λ_i)`:
//!
//! ```text
//! L*_k = D Φᵀ (I_m + Φ D Φᵀ)⁻¹                     (5-42; for m = 1 exactly the thesis's
//!                                                   [P_iφ_i/λ_i]/(1 + Σ P_iφ_i²/λ_i))
//! e_k  = y_k − Φ_k θ̂_{k−1}
//! θ̂_k = θ̂_{k−1} + L*_k e_k                         (5-41)
//! P_{i,k} = (1/λ_i)(1 − L_{i,k}‖φ_i‖²)P_{i,k−1} = P_{i,k−1} / (λ_i + P_{i,k−1}‖φ_i‖²)
//!           with the per-parameter gain L_{i,k} = P_{i,k−1}/(λ_i + ‖φ_i‖²P_{i,k−1}) (5-38)
//! ```
//!
//! For m > 1 the rows of a sample are one vector update (the factors act once per sample).
//!
//! # Adaptive factors (5-43), with bounds
//! `λ_{i,k+1} = 1 − (‖e_k‖²/ξ)·(1 − ‖φ_i‖²P_{i,k−1}/(λ_{i,k} + ‖φ_i‖²P_{i,k−1}))`, clipped to
//! `[λ_min_i, λ_max_i]`. ξ is the expected squared error level (the thesis: "the initial
//! error"); a factor fixed by prior knowledge has `λ_min_i = λ_max_i` (e.g. 1 for a parameter
//! known not to change).
//!
//! # Unknown input (5-44 – 5-53)
//! `y_k = Φ_k θ + η f*_k + v_k` with `η` m × r known (the thesis writes `−η*`; the sign is
//! absorbed in η), f* the unknown input. Minimising the weighted error over θ and f*_k gives
//! (Yang, Pan & Lin 2007, the LSE-UI on which (5-50) – (5-53) are based)
//!
//! ```text
//! S_k  = [ηᵀ (I − Φ L*) η]⁻¹                        (5-53)
//! f̂*_k = S_k ηᵀ (I − Φ L*) e_k                       (5-50)
//! θ̂_k = θ̂_{k−1} + L* (e_k − η f̂*_k)                 (5-50)
//! P_{i,k} = P_{i,k−1}/(λ_i + P_{i,k−1}‖φ_i‖²) + [L* η S ηᵀ L*ᵀ]_ii          (5-52)
//! ```
//!
//! The last line is the diagonal of (5-52), `P = (I + L*ηSηᵀΦ)(I − L*Φ)P/λ`, rewritten with
//! `Φ(I − L*Φ)D = L*ᵀ` as `P_known + L*ηSηᵀL*ᵀ` (Woodbury): the information lost to the
//! unknown input adds a positive term. (Taking `(1 + [L*ηSηᵀΦ]_ii)` as a scalar factor instead
//! can make it negative and collapse P; we tried it.) The factors use the error left after
//! the input, `e_k − η f̂*_k`. The unknown input is
//! identifiable only when m > r (the thesis's condition (i)): for m = r the residual is
//! absorbed entirely by f̂* and θ never moves (shown in the SDOF study).

use crate::excite::Excitation;
use crate::linalg::{inv_spd, symmetrise};
use crate::unknown_input;
use nalgebra::{DMatrix, DVector};

#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct Mff {
    pub theta: DVector<f64>,
    /// Scalar covariances P_i.
    pub p: DVector<f64>,
    pub lambda: DVector<f64>,
    pub lambda_min: DVector<f64>,
    pub lambda_max: DVector<f64>,
    /// Adapt the factors by (5-43); `false` = RLS-MFF with constant factors.
    pub adaptive: bool,
    pub xi: f64,
    /// Unknown-input influence matrix η (m × r), `None` = known input.
    pub eta: Option<DMatrix<f64>>,
    /// Last unknown-input estimate f̂* (length r).
    pub f_hat: DVector<f64>,
    /// Floor on P_i (keeps it positive under round-off).
    pub p_floor: f64,
    /// Ceiling on P_i (anti-windup: with φ ≈ 0 and λ < 1, P_i/λ would grow without bound
    /// while the structure is at rest); default P₀.
    pub p_ceiling: DVector<f64>,
    /// Excitation-aware (directional) forgetting, [`crate::excite`]; `None` = the thesis's
    /// update.
    pub excitation: Option<Excitation>,
    /// Full covariance of the excitation-aware update (its diagonal is `p`).
    pub p_full: Option<DMatrix<f64>>,
}

/// Largest initial variance of the full covariance (beyond it round-off breaks definiteness).
pub const P_FULL_MAX: f64 = 1e14;

impl Mff {
    pub fn new(theta0: DVector<f64>, p0: f64, lambda0: f64) -> Self {
        let n = theta0.len();
        Self {
            theta: theta0,
            p: DVector::from_element(n, p0),
            lambda: DVector::from_element(n, lambda0),
            lambda_min: DVector::from_element(n, lambda0),
            lambda_max: DVector::from_element(n, 1.0),
            adaptive: false,
            xi: 1.0,
            eta: None,
            f_hat: DVector::zeros(0),
            p_floor: 1e-300,
            p_ceiling: DVector::from_element(n, p0),
            excitation: None,
            p_full: None,
        }
    }

    /// Per-parameter initial covariances (also the ceilings): `P_{i,0} = p0·s_i²` puts the
    /// parameters in units `s_i` — the MFF is not invariant to the units of θ (its P is
    /// diagonal), so one `P₀` for parameters of very different magnitudes (N/m and 1/(N·m))
    /// makes the first updates load the wrong parameters.
    pub fn with_p0(mut self, p0: &[f64]) -> Self {
        self.p = DVector::from_column_slice(p0);
        self.p_ceiling = self.p.clone();
        self
    }

    /// AMFF-RLS: adaptive factors in `[lmin, 1]` with error scale `xi`.
    pub fn adaptive(mut self, xi: f64, lmin: f64) -> Self {
        self.adaptive = true;
        self.xi = xi;
        self.lambda_min.fill(lmin);
        self.lambda.fill(1.0);
        self
    }

    /// Bounds for parameter `i`.
    pub fn bound(mut self, i: usize, lo: f64, hi: f64) -> Self {
        self.lambda_min[i] = lo;
        self.lambda_max[i] = hi;
        self.lambda[i] = self.lambda[i].clamp(lo, hi);
        self
    }

    /// AMFF-RLS-UI with influence matrix `eta` (m × r).
    pub fn unknown_input(mut self, eta: DMatrix<f64>) -> Self {
        self.f_hat = DVector::zeros(eta.ncols());
        self.eta = Some(eta);
        self
    }

    /// Forget only in excited directions ([`crate::excite`]), sample period `dt`.
    pub fn excitation_aware(mut self, dt: f64) -> Self {
        self.excitation = Some(Excitation::new(self.theta.len() + 1, dt));
        self
    }

    /// One update; returns the error `e_k` (minus `η f̂*` with unknown input).
    pub fn update(&mut self, phi: &DMatrix<f64>, y: &DVector<f64>) -> Result<DVector<f64>, String> {
        if self.excitation.is_some() {
            return self.update_full(phi, y);
        }
        let (m, n) = (phi.nrows(), phi.ncols());
        let phi2: Vec<f64> = (0..n).map(|i| phi.column(i).norm_squared()).collect();
        let lam: Vec<f64> = self.lambda.iter().copied().collect();
        let d = DVector::from_fn(n, |i, _| self.p[i] / lam[i]);
        let dphit = DMatrix::from_fn(n, m, |i, j| d[i] * phi[(j, i)]);
        let s = DMatrix::identity(m, m) + phi * &dphit;
        let lstar = &dphit * inv_spd(&s)?;
        let e = y - phi * &self.theta;
        let mut add = vec![0.0; n];
        let e_used = match &self.eta {
            None => e.clone(),
            Some(eta) => {
                let ui = unknown_input::step(
                    eta,
                    phi,
                    &lstar,
                    &e,
                    "AMFF-RLS-UI: ηᵀ(I − ΦL*)η is singular",
                )?;
                self.f_hat = ui.f_hat;
                for i in 0..n {
                    add[i] = ui.cov_term[(i, i)].max(0.0);
                }
                ui.e_used
            }
        };
        self.theta += &lstar * &e_used;
        let err2 = e_used.norm_squared();
        for i in 0..n {
            let (pi, li) = (self.p[i], lam[i]);
            let denom = li + pi * phi2[i];
            if self.adaptive {
                let lam = 1.0 - err2 / self.xi * (1.0 - pi * phi2[i] / denom);
                self.lambda[i] = lam.clamp(self.lambda_min[i], self.lambda_max[i]);
            }
            self.p[i] = (pi / denom + add[i]).clamp(self.p_floor, self.p_ceiling[i]);
        }
        Ok(e_used)
    }

    /// The excitation-aware update ([`crate::excite`]): the factors `λ̃_i` applied to a full
    /// covariance, `D = W P W` with `W = diag(λ̃_i^{−1/2})`, then the RLS step on D
    /// (Joseph form); the unknown input as [`crate::rls::Rls::unknown_input`]; the factors
    /// adapted by (5-43) from the diagonal of P; `P_ii` bounded by the ceiling (row and
    /// column i scaled down).
    fn update_full(
        &mut self,
        phi: &DMatrix<f64>,
        y: &DVector<f64>,
    ) -> Result<DVector<f64>, String> {
        let (m, n) = (phi.nrows(), phi.ncols());
        let phi2: Vec<f64> = (0..n).map(|i| phi.column(i).norm_squared()).collect();
        let e = y - phi * &self.theta;
        let x = self.excitation.as_mut().ok_or("no excitation gate")?;
        let c = x.change(e.norm_squared());
        let mut pw = phi2.clone();
        pw.push(y.norm_squared());
        let g = x.gates(&pw);
        let lam: Vec<f64> = (0..n)
            .map(|i| 1.0 - (1.0 - self.lambda[i]) * g[i].min(g[n]) * c)
            .collect();
        // information weighting: the sample counts with weight w = g_y^q
        let sw = g[n].powf(0.5 * x.q);
        let phi = &(phi * sw);
        let e = &e * sw;
        let p = self
            .p_full
            .get_or_insert_with(|| DMatrix::from_diagonal(&self.p.map(|v| v.min(P_FULL_MAX))));
        let p_prior: Vec<f64> = (0..n).map(|i| p[(i, i)]).collect();
        let d = DMatrix::from_fn(n, n, |i, j| p[(i, j)] / (lam[i] * lam[j]).sqrt());
        let s = DMatrix::identity(m, m) + phi * &d * phi.transpose();
        let l = &d * phi.transpose() * inv_spd(&s)?;
        let mut extra = DMatrix::zeros(n, n);
        let e_used = match &self.eta {
            None => e,
            Some(eta) => {
                let ui =
                    unknown_input::step(eta, phi, &l, &e, "AMFF-RLS-UI: ηᵀ(I − ΦL)η is singular")?;
                self.f_hat = ui.f_hat;
                extra = ui.cov_term;
                ui.e_used
            }
        };
        self.theta += &l * &e_used;
        let ilp = DMatrix::identity(n, n) - &l * phi;
        let mut pn = &ilp * &d * ilp.transpose() + &l * l.transpose() + extra;
        symmetrise(&mut pn);
        for i in 0..n {
            let cap = self.p_ceiling[i].min(P_FULL_MAX);
            if pn[(i, i)] > cap {
                let f = (cap / pn[(i, i)]).sqrt();
                for j in 0..n {
                    pn[(i, j)] *= f;
                    pn[(j, i)] *= f;
                }
            }
        }
        let err2 = e_used.norm_squared();
        for i in 0..n {
            if self.adaptive {
                let (pi, li) = (p_prior[i], self.lambda[i]);
                let lam = 1.0 - err2 / self.xi * (1.0 - pi * phi2[i] / (li + pi * phi2[i]));
                self.lambda[i] = lam.clamp(self.lambda_min[i], self.lambda_max[i]);
            }
            self.p[i] = pn[(i, i)].max(self.p_floor);
        }
        self.p_full = Some(pn);
        // back to the unweighted sample: residual and unknown input
        if sw > 0.0 {
            self.f_hat /= sw;
            Ok(e_used / sw)
        } else {
            Ok(e_used)
        }
    }
}
