//! Continuous algebraic Riccati equation (CARE)
//!
//! ```text
//! AᵀX + XA − X G X + Q = 0,    G = G ᵀ ⪰ 0,  Q = Qᵀ ⪰ 0,
//! ```
//!
//! for the stabilising solution X (A − GX Hurwitz), in two stages:
//!
//! 1. **Matrix sign function** of the Hamiltonian `H = [[A, −G], [−Q, −Aᵀ]]` (after the
//!    balancing `G → sG`, `Q → Q/s`, `s = sqrt(‖Q‖/‖G‖)`, `X = s X̂`): Newton's iteration
//!    `Z ← (Z/c + c Z⁻¹)/2` with determinant scaling `c = |det Z|^{1/2n}`, W = sign(H).
//!    The stable invariant subspace `[I; X]` satisfies `(W + I)[I; X] = 0`, so X is the
//!    least-squares solution of `[W₁₂; W₂₂ + I] X = −[W₁₁ + I; W₂₁]` (Byers 1987).
//! 2. **Newton–Kleinman refinement** from that stabilising start: with `A_k = A − G X_k` and
//!    the residual `R_k = AᵀX_k + X_kA − X_kGX_k + Q`, solve the Lyapunov equation
//!    `A_kᵀΔ + ΔA_k + R_k = 0` and set `X_{k+1} = X_k + Δ`; the new residual is `−ΔGΔ`
//!    (quadratic convergence), stop when it no longer decreases.
//!
//! The relative residual reported is `‖R‖_F / (‖AᵀX‖_F + ‖XA‖_F + ‖XGX‖_F + ‖Q‖_F)`.

use crate::linalg::{lyapunov, spectral_abscissa, sym};
use nalgebra::DMatrix;

/// The stabilising solution and how it was found.
#[derive(Debug, Clone)]
pub struct CareSolution {
    pub x: DMatrix<f64>,
    /// Relative residual (module docs).
    pub residual: f64,
    pub sign_iterations: usize,
    pub newton_iterations: usize,
    /// Largest real part of the eigenvalues of A − GX (negative: stabilising).
    pub closed_loop_abscissa: f64,
}

/// Residual `AᵀX + XA − XGX + Q` and its relative size.
pub fn care_residual(
    a: &DMatrix<f64>,
    g: &DMatrix<f64>,
    q: &DMatrix<f64>,
    x: &DMatrix<f64>,
) -> (DMatrix<f64>, f64) {
    let atx = a.transpose() * x;
    let xa = x * a;
    let xgx = x * g * x;
    let r = &atx + &xa - &xgx + q;
    let scale = atx.norm() + xa.norm() + xgx.norm() + q.norm();
    let rel = if scale > 0.0 { r.norm() / scale } else { 0.0 };
    (r, rel)
}

fn sign_function(h: &DMatrix<f64>) -> Option<(DMatrix<f64>, usize)> {
    let n2 = h.nrows() as f64;
    let mut z = h.clone();
    let mut scaling = true;
    for it in 1..=100 {
        let lu = z.clone().lu();
        let inv = lu.try_inverse()?;
        let c = if scaling {
            let lu = z.clone().lu();
            let logdet: f64 = lu.u().diagonal().iter().map(|d| d.abs().ln()).sum();
            (logdet / n2).exp()
        } else {
            1.0
        };
        let next = (&z / c + &inv * c) * 0.5;
        let change = (&next - &z).norm() / next.norm();
        z = next;
        if change < 1e-2 {
            scaling = false;
        }
        if change < 1e-13 {
            return Some((z, it));
        }
    }
    Some((z, 100))
}

/// Stabilising solution of the CARE (module docs). `None` if the Hamiltonian has
/// eigenvalues on the imaginary axis (no stabilising solution) or a solve fails.
pub fn care(a: &DMatrix<f64>, g: &DMatrix<f64>, q: &DMatrix<f64>) -> Option<CareSolution> {
    let n = a.nrows();
    let (gn, qn) = (g.norm(), q.norm());
    let s = if gn > 0.0 && qn > 0.0 {
        (qn / gn).sqrt()
    } else {
        1.0
    };
    let mut h = DMatrix::zeros(2 * n, 2 * n);
    h.view_mut((0, 0), (n, n)).copy_from(a);
    h.view_mut((0, n), (n, n)).copy_from(&(g * -s));
    h.view_mut((n, 0), (n, n)).copy_from(&(q / -s));
    h.view_mut((n, n), (n, n)).copy_from(&(-a.transpose()));
    let (w, sign_iterations) = sign_function(&h)?;
    let id = DMatrix::<f64>::identity(n, n);
    let mut lhs = DMatrix::zeros(2 * n, n);
    lhs.view_mut((0, 0), (n, n))
        .copy_from(&w.view((0, n), (n, n)));
    lhs.view_mut((n, 0), (n, n))
        .copy_from(&(w.view((n, n), (n, n)) + &id));
    let mut rhs = DMatrix::zeros(2 * n, n);
    rhs.view_mut((0, 0), (n, n))
        .copy_from(&(-(w.view((0, 0), (n, n)) + &id)));
    rhs.view_mut((n, 0), (n, n))
        .copy_from(&(-w.view((n, 0), (n, n))));
    let xh = lhs.svd(true, true).solve(&rhs, 1e-14).ok()?;
    let mut x = sym(&(xh * s));
    let (_, mut rel) = care_residual(a, g, q, &x);
    let mut newton_iterations = 0;
    for _ in 0..30 {
        let ak = a - g * &x;
        if spectral_abscissa(&ak) >= 0.0 {
            break;
        }
        let (r, _) = care_residual(a, g, q, &x);
        let Some(delta) = lyapunov(&ak, &r) else {
            break;
        };
        let trial = sym(&(&x + delta));
        let (_, trial_rel) = care_residual(a, g, q, &trial);
        if trial_rel.is_nan() || trial_rel >= rel {
            break;
        }
        x = trial;
        rel = trial_rel;
        newton_iterations += 1;
        if rel < 1e-15 {
            break;
        }
    }
    let closed_loop_abscissa = spectral_abscissa(&(a - g * &x));
    Some(CareSolution {
        x,
        residual: rel,
        sign_iterations,
        newton_iterations,
        closed_loop_abscissa,
    })
}
