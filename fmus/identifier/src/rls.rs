//! Recursive least squares with a single forgetting factor (thesis (5-26) – (5-33)).
//!
//! Model `y_k = Φ_k θ + v_k`, `y_k ∈ ℝᵐ`, `Φ_k` m × n (the thesis's `φ'_k`). With forgetting
//! factor `λ ∈ (0, 1]` (λ = 1: plain RLS (5-28) – (5-30)):
//!
//! ```text
//! L_k = P_{k−1} Φ_kᵀ (λ I_m + Φ_k P_{k−1} Φ_kᵀ)⁻¹        (5-32)
//! θ̂_k = θ̂_{k−1} + L_k (y_k − Φ_k θ̂_{k−1})              (5-28)
//! P_k = (I_n − L_k Φ_k) P_{k−1} / λ, symmetrised          (5-33)
//!     evaluated in Joseph form (I − LΦ)(P/λ)(I − LΦ)ᵀ + LLᵀ (equal in exact arithmetic)
//! ```

use crate::excite::Excitation;
use crate::linalg::{inv_spd, symmetrise};
use crate::unknown_input;
use nalgebra::{DMatrix, DVector};

#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct Rls {
    pub theta: DVector<f64>,
    pub p: DMatrix<f64>,
    pub lambda: f64,
    /// Unknown-input influence matrix η (m × r): Yang, Pan & Lin's LSE-UI with full P.
    pub eta: Option<DMatrix<f64>>,
    pub f_hat: DVector<f64>,
    /// Excitation-aware forgetting on `‖Φ‖²_F` ([`crate::excite`]); `None` = constant λ.
    pub excitation: Option<Excitation>,
}

impl Rls {
    /// `P₀ = p0·I`.
    pub fn new(theta0: DVector<f64>, p0: f64, lambda: f64) -> Self {
        let n = theta0.len();
        Self {
            theta: theta0,
            p: DMatrix::identity(n, n) * p0,
            lambda,
            eta: None,
            f_hat: DVector::zeros(0),
            excitation: None,
        }
    }

    /// With an unknown input `y = Φθ + η f + v` (full-P counterpart of
    /// [`crate::mff::Mff::unknown_input`]): `S = [ηᵀ(I − ΦL)η]⁻¹`, `f̂ = Sηᵀ(I − ΦL)e`,
    /// `θ += L(e − ηf̂)`, `P = (I − LΦ)P/λ + LηSηᵀLᵀ`.
    pub fn unknown_input(mut self, eta: DMatrix<f64>) -> Self {
        self.f_hat = DVector::zeros(eta.ncols());
        self.eta = Some(eta);
        self
    }

    /// Forget only while the data excite ([`crate::excite`]), sample period `dt`.
    pub fn excitation_aware(mut self, dt: f64) -> Self {
        self.excitation = Some(Excitation::new(2, dt));
        self
    }

    /// One update; returns the prior residual `y − Φθ̂_{k−1}`.
    pub fn update(&mut self, phi: &DMatrix<f64>, y: &DVector<f64>) -> Result<DVector<f64>, String> {
        let m = y.len();
        let e = y - phi * &self.theta;
        // excitation-aware ([`crate::excite`]): factor (3) and sample weight (4)
        let (lam, sw) = match &mut self.excitation {
            None => (self.lambda, 1.0),
            Some(x) => {
                let c = x.change(e.norm_squared());
                let g = x.gates(&[phi.norm_squared(), y.norm_squared()]);
                (1.0 - (1.0 - self.lambda) * g[0].min(g[1]) * c, g[1].sqrt())
            }
        };
        let (phi, e) = (&(phi * sw), &e * sw);
        let s = DMatrix::identity(m, m) * lam + phi * &self.p * phi.transpose();
        let l = &self.p * phi.transpose() * inv_spd(&s)?;
        let n = self.theta.len();
        let mut extra = DMatrix::zeros(n, n);
        let e_used = match &self.eta {
            None => e,
            Some(eta) => {
                let ui = unknown_input::step(eta, phi, &l, &e, "RLS-UI: ηᵀ(I − ΦL)η is singular")?;
                self.f_hat = ui.f_hat;
                extra = ui.cov_term;
                ui.e_used
            }
        };
        self.theta += &l * &e_used;
        // Joseph form of (I − LΦ)P/λ (unit noise): stays symmetric PSD under round-off
        let ilp = DMatrix::identity(n, n) - &l * phi;
        self.p = &ilp * &self.p * ilp.transpose() / lam + &l * l.transpose() + extra;
        symmetrise(&mut self.p);
        // back to the unweighted sample: residual and unknown input
        if sw > 0.0 {
            self.f_hat /= sw;
            Ok(e_used / sw)
        } else {
            Ok(e_used)
        }
    }
}
