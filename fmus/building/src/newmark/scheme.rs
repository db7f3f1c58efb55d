//! Other members of the Newmark family than average acceleration (an experiment with
//! numerical damping; the default and every study integrate with γ = 1/2, β = 1/4).

use super::{Simulator, StepError};
use crate::banded::BandCholesky;
use std::sync::Arc;

impl Simulator {
    /// Integrate with the Newmark parameters (γ, β) instead of average acceleration
    /// (γ = 1/2, β = 1/4): `v_{n+1} = v_n + h((1−γ) a_n + γ a_{n+1})`,
    /// `u_{n+1} = u_n + h v_n + h²((1/2 − β) a_n + β a_{n+1})`, i.e. in the increment
    ///
    /// ```text
    /// a_{n+1} = Δu/(βh²) − v_n/(βh) − (1/(2β) − 1) a_n,
    /// v_{n+1} = γΔu/(βh) − (γ/β − 1) v_n − h(γ/(2β) − 1) a_n,
    /// K̂ = K_t + M/(βh²) + γC/(βh) + K_G.
    /// ```
    ///
    /// γ > 1/2 with β = (γ + 1/2)²/4 damps high frequencies numerically (first order in h);
    /// (1/2, 1/4) restores the default path (bit for bit). An experiment: the energy terms
    /// keep the trapezoidal rule, exact for average acceleration only. Refuses γ < 1/2,
    /// β < γ/4 (not unconditionally stable) or non-finite values.
    pub fn set_newmark_mut(&mut self, gamma: f64, beta: f64) -> Result<(), StepError> {
        if !(gamma.is_finite() && beta.is_finite()) || gamma < 0.5 || beta < gamma / 4.0 {
            return Err(StepError::NonFinite);
        }
        let scheme = (gamma != 0.5 || beta != 0.25).then_some((gamma, beta));
        self.refactor_mut(self.settings.dt, scheme)
    }

    /// The constant part of K̂ and the initial factor for step `dt` and `scheme`.
    pub(super) fn refactor_mut(
        &mut self,
        dt: f64,
        scheme: Option<(f64, f64)>,
    ) -> Result<(), StepError> {
        let (cm, cc) = match scheme {
            None => (4.0 / (dt * dt), 2.0 / dt),
            Some((g, b)) => (1.0 / (b * dt * dt), g / (b * dt)),
        };
        let m = self.frame.mass_band();
        let mut base = self.frame.k_geometric.clone();
        base.axpy_mut(cm, &m);
        base.axpy_mut(cc, &self.c);
        let mut k0 = base.clone();
        k0.axpy_mut(1.0, &self.frame.k_elastic);
        self.initial_factor =
            Arc::new(BandCholesky::new(k0).map_err(|_| StepError::NotPositiveDefinite)?);
        self.base = Arc::new(base);
        self.tangent_factor = None;
        self.use_tangent = false;
        self.settings.dt = dt;
        self.scheme = scheme;
        Ok(())
    }

    /// The trial velocity, acceleration and displacement of the increment Δu (`s_du`) for
    /// (γ, β) = (`g`, `b`) (the formulas of [`Simulator::set_newmark_mut`]).
    pub(super) fn kinematics_mut(&mut self, n: usize, g: f64, b: f64) {
        let h = self.settings.dt;
        for k in 0..n {
            let (du, v, a) = (self.s_du[k], self.v[k], self.a[k]);
            self.s_a[k] = du / (b * h * h) - v / (b * h) - (0.5 / b - 1.0) * a;
            self.s_v[k] = g * du / (b * h) - (g / b - 1.0) * v - h * (0.5 * g / b - 1.0) * a;
            self.s_u1[k] = self.u[k] + du;
        }
    }
}
