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

use crate::bias::Compensation;
use crate::excite::{Cusum, Excitation, Transient, RESET_SD_RLS, T_CUSUM, T_FADE_RLS};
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
    /// Change detector of the excitation-aware update ([`crate::excite`]): on a detected
    /// change the covariance is reset.
    #[serde(default)]
    pub detector: Option<Cusum>,
    /// Sample period of the excitation-aware update.
    #[serde(default)]
    pub dt_fade: f64,
    /// Pole ρ of the regressors' filter ([`Mff::filter_transient`]); `None`: not modelled.
    #[serde(default)]
    pub transient_rho: Option<f64>,
    /// The filter's free response after the last detected change, while it lasts.
    #[serde(default)]
    transient: Option<Transient>,
    /// Joint covariance of θ and the transient's coefficients (θ's block is `p_full`).
    #[serde(default)]
    p_aug: Option<DMatrix<f64>>,
    /// Excitation-aware update, known input only: bias compensation for the noise in the
    /// regressors ([`crate::bias`]); `None`: not compensated.
    #[serde(default)]
    pub bias: Option<Compensation>,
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
            detector: None,
            dt_fade: 0.0,
            transient_rho: None,
            transient: None,
            p_aug: None,
            bias: None,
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
        let mut x = Excitation::new(self.theta.len() + 1, dt);
        x.debias = true;
        self.excitation = Some(x);
        let mut cusum = Cusum::default();
        cusum.weight = (dt / T_CUSUM).min(1.0);
        self.detector = Some(cusum);
        self.dt_fade = dt;
        self
    }

    /// Excitation-aware update only: the regressors and the left side are the data passed
    /// through the same filter with a double pole at `rho` (`HP²` of [`crate::regress`]);
    /// after a detected change the filter's free response is estimated with θ
    /// ([`crate::excite`], "The filter's free response").
    pub fn filter_transient(mut self, rho: f64) -> Self {
        self.transient_rho = Some(rho);
        self
    }

    /// Excitation-aware update with a known input only: compensate the bias of the noise in
    /// the regressors ([`crate::bias`]).
    pub fn bias_compensation(mut self, c: Compensation) -> Self {
        self.bias = Some(c);
        self
    }

    /// A sample without data: the filter's free response moves on by one sample.
    pub fn idle(&mut self) {
        if let Some(b) = self.bias.as_mut() {
            b.step();
        }
        if let Some(t) = self.transient.as_mut() {
            t.advance(&[]);
        }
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
    /// column i scaled down). On a detected change the covariance is reset and, with
    /// [`Mff::filter_transient`], the filter's free response is estimated with θ.
    fn update_full(
        &mut self,
        phi: &DMatrix<f64>,
        y: &DVector<f64>,
    ) -> Result<DVector<f64>, String> {
        let (m, n) = (phi.nrows(), phi.ncols());
        if self.transient.as_ref().is_some_and(|t| t.rows() != m) {
            // a sample with fewer rows (bad sensors): the transient is dropped
            self.transient = None;
            self.p_aug = None;
        }
        let phi2: Vec<f64> = (0..n).map(|i| phi.column(i).norm_squared()).collect();
        let mut e = y - phi * &self.theta;
        if let Some(t) = &self.transient {
            e -= t.predict();
        }
        let x = self.excitation.as_mut().ok_or("no excitation gate")?;
        let e2 = e.norm_squared();
        let reference = x.long();
        let c = x.change(e2);
        let detected = self
            .detector
            .as_mut()
            .is_some_and(|d| d.step(e2, reference));
        let mut pw = phi2.clone();
        pw.push(y.norm_squared());
        let g = x.gates(&pw);
        let peak_y = x.peak(n);
        let lam: Vec<f64> = (0..n)
            .map(|i| {
                let l = 1.0 - (1.0 - self.lambda[i]) * g[i].min(g[n]) * c;
                if self.lambda_min[i] < 1.0 {
                    // fading memory while the data excite (T_FADE_RLS)
                    l.min(1.0 - self.dt_fade / T_FADE_RLS * g[i].min(g[n]))
                } else {
                    l
                }
            })
            .collect();
        // information weighting: the sample counts with weight w = g_y^q
        let sw = g[n].powf(0.5 * x.q);
        let e = &e * sw;
        let p = self
            .p_full
            .get_or_insert_with(|| DMatrix::from_diagonal(&self.p.map(|v| v.min(P_FULL_MAX))));
        let s2 = reference / m as f64;
        if detected {
            // covariance reset: sd of θ̂_i ≥ RESET_SD_RLS·|θ̂_i| for the residual level before
            // the change, σ² = ⟨‖e‖²⟩_long / m (P is the covariance for unit noise)
            for i in 0..n {
                let cap = self.p_ceiling[i].min(P_FULL_MAX);
                let lo = ((RESET_SD_RLS * self.theta[i]).powi(2) / s2).min(cap);
                p[(i, i)] = p[(i, i)].max(lo);
            }
            if let Some(rho) = self.transient_rho {
                // the filter's free response, coefficients of the size of y's peak RMS
                let var = (peak_y / m as f64 / s2).min(P_FULL_MAX);
                match self.transient.as_mut() {
                    Some(t) => t.restart(self.p_aug.as_mut().ok_or("no joint covariance")?, n, var),
                    None => {
                        self.transient = Some(Transient::new(rho, m));
                        let mut pa = DMatrix::zeros(n + 2 * m, n + 2 * m);
                        for i in 0..2 * m {
                            pa[(n + i, n + i)] = var;
                        }
                        self.p_aug = Some(pa);
                    }
                }
            }
        }
        // the joint system [θ; b] with the transient's basis, or θ alone
        let na = n + self.transient.as_ref().map_or(0, |t| 2 * t.rows());
        let (phi_a, p) = match (&self.transient, self.p_aug.as_mut()) {
            (Some(t), Some(pa)) => {
                pa.view_mut((0, 0), (n, n)).copy_from(p);
                let mut f = DMatrix::zeros(m, na);
                f.view_mut((0, 0), (m, n)).copy_from(phi);
                let (u, w) = t.basis();
                for i in 0..m {
                    f[(i, n + 2 * i)] = u;
                    f[(i, n + 2 * i + 1)] = w;
                }
                (f * sw, &*pa)
            }
            _ => (phi * sw, &*p),
        };
        let phi = &phi_a;
        let lam_a = |i: usize| if i < n { lam[i] } else { 1.0 };
        let p_prior: Vec<f64> = (0..n).map(|i| p[(i, i)]).collect();
        let d = DMatrix::from_fn(na, na, |i, j| p[(i, j)] / (lam_a(i) * lam_a(j)).sqrt());
        let s = DMatrix::identity(m, m) + phi * &d * phi.transpose();
        let l = &d * phi.transpose() * inv_spd(&s)?;
        let mut extra = DMatrix::zeros(na, na);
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
        let ilp = DMatrix::identity(na, na) - &l * phi;
        let mut pa = &ilp * &d * ilp.transpose() + &l * l.transpose() + extra;
        symmetrise(&mut pa);
        let moments = self
            .bias
            .as_mut()
            .map(|b| (b.step(), b.structure.rows))
            .filter(|_| self.bias.as_ref().is_some_and(|b| b.active()));
        let step = match moments {
            Some(((big, small), rows)) if self.eta.is_none() && rows == m => {
                // bias compensation ([`crate::bias`] (3)–(4)), weighted as the sample
                let w = sw * sw;
                let mut th = DVector::zeros(na);
                th.rows_mut(0, n).copy_from(&self.theta);
                let grad = phi.transpose() * &e_used;
                let added = (phi * &pa * phi.transpose()).trace();
                let (pk, step) =
                    crate::bias::apply(&pa, &th, &grad, &(big * w), &(small * w), added)?;
                pa = pk;
                step
            }
            _ => &l * &e_used,
        };
        self.theta += step.rows(0, n);
        for i in 0..n {
            let cap = self.p_ceiling[i].min(P_FULL_MAX);
            if pa[(i, i)] > cap {
                let f = (cap / pa[(i, i)]).sqrt();
                for j in 0..na {
                    pa[(i, j)] *= f;
                    pa[(j, i)] *= f;
                }
            }
        }
        let pn = pa.view((0, 0), (n, n)).into_owned();
        if let Some(t) = self.transient.as_mut() {
            t.advance(step.rows(n, na - n).as_slice());
            if t.decayed() {
                self.transient = None;
                self.p_aug = None;
            } else {
                self.p_aug = Some(pa);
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
