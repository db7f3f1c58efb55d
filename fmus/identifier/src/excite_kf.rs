//! Excitation-aware parameter noise for the joint state–parameter Kalman filters.
//!
//! The thesis's filters model the parameters as a random walk with a tiny, constant
//! process noise (`q_θ = 1e-10·s²`): they hold their estimates when the shaking fades, but
//! after a real stiffness loss their parameter covariance is so small that they follow it
//! only over tens of seconds. Making `q_θ` large would let them track, and also let them
//! wander on noise once the data say nothing. Here the parameter process noise is opened
//! only on evidence of a change while the data excite (the Kalman counterpart of
//! [`crate::excite`]; variable process noise as in covariance resetting, Salgado, Goodwin &
//! Middleton 1988):
//!
//! ```text
//! g_y  = min(1, π_y / (ρ π̄_y))                       excitation of the measurements (y power)
//! c_k  = clamp((z_k − 1)/(z_full − 1), 0, 1)           z_k: short/long innovation power
//! Q_θθ = q_θ + R_θ s_θ² Δt · g_y · c_k                  per parameter, R_θ = [`RATE`]
//! P_θθ ≤ s_θ²                                          (rows and columns scaled down)
//! ```
//!
//! with the innovation `y_k − h(x̂⁻_k, u_k)` and `s_θ` the parameter's scale (the initial
//! uncertainty). Without evidence of a change `Q_θθ = q_θ`, the thesis's filter.

use crate::excite::{Excitation, RHO, T_POWER};
use nalgebra::DMatrix;

/// Relative variance rate of a parameter on full evidence \[1/s\].
pub const RATE: f64 = 0.02;

#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct ParamNoise {
    x: Excitation,
    dt: f64,
    /// State indices of the parameters, their scale² and base noise.
    idx: Vec<usize>,
    s2: Vec<f64>,
    q_base: Vec<f64>,
}

impl ParamNoise {
    pub fn new(dt: f64, idx: Vec<usize>, s2: Vec<f64>, q_base: Vec<f64>) -> Self {
        let mut x = Excitation::with(1, dt, T_POWER, RHO);
        x.c_min = 0.0;
        Self {
            x,
            dt,
            idx,
            s2,
            q_base,
        }
    }

    /// Before the measurement update: set the parameter rows of `q` from the innovation
    /// power `innov2` and the measurement power `y2`, and bound `p`.
    pub fn apply(&mut self, innov2: f64, y2: f64, q: &mut DMatrix<f64>, p: &mut DMatrix<f64>) {
        let c = self.x.change(innov2);
        let g = self.x.gates(&[y2])[0];
        let n = p.nrows();
        for (j, &i) in self.idx.iter().enumerate() {
            q[(i, i)] = self.q_base[j] + RATE * self.s2[j] * self.dt * g * c;
            if p[(i, i)] > self.s2[j] {
                let f = (self.s2[j] / p[(i, i)]).sqrt();
                for k in 0..n {
                    p[(i, k)] *= f;
                    p[(k, i)] *= f;
                }
            }
        }
    }
}
