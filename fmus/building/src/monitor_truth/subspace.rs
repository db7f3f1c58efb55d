//! The lowest eigenpairs of `K φ = λ M φ` (K banded positive definite, M diagonal ≥ 0, the
//! massless DOFs allowed) by subspace iteration with Rayleigh–Ritz (Bathe):
//!
//! ```text
//! K Y = M X,   K_r = Yᵀ M X (= Yᵀ K Y),   M_r = Yᵀ M Y,   K_r Q = M_r Q Λ,   X ← Y Q.
//! ```
//!
//! The Ritz vectors stay M-orthonormal (Qᵀ M_r Q = I). Ritz value k converges from above
//! like `(λ_k / λ_{p+1})^{2i}` for p vectors; the iteration stops when the wanted values
//! change by at most `tol` (relative) from one iteration to the next. Massless DOFs need
//! no condensation: `K⁻¹ M` maps onto the finite eigenvectors only.

use crate::banded::BandCholesky;
use nalgebra::DMatrix;

/// Ritz pairs in ascending order: `(λ, φ)` with `φᵀ M φ = 1`.
pub struct Ritz {
    pub values: Vec<f64>,
    pub vectors: Vec<Vec<f64>>,
}

/// Iterate from `start` (p vectors, not necessarily orthonormal, linearly independent after
/// `K⁻¹ M`) until the Ritz values `0..wanted(ritz)` have converged to `tol`. `None` if
/// `wanted` asks for more than `p − 2` values, a projected mass matrix is not positive
/// definite, or `max_iter` iterations do not converge: the caller then falls back.
pub fn lowest(
    chol: &BandCholesky,
    mass: &[f64],
    start: &[Vec<f64>],
    tol: f64,
    max_iter: usize,
    wanted: impl Fn(&Ritz) -> usize,
) -> Option<Ritz> {
    let (n, p) = (mass.len(), start.len());
    // columns: X (M-orthonormal Ritz vectors), M X, Y = K⁻¹ M X, M Y
    let mut x = DMatrix::from_fn(n, p, |i, j| start[j][i]);
    let mut mx = DMatrix::zeros(n, p);
    let mut y = DMatrix::zeros(n, p);
    let mut my = DMatrix::zeros(n, p);
    let mut previous: Option<Vec<f64>> = None;
    for _ in 0..max_iter {
        for j in 0..p {
            for i in 0..n {
                mx[(i, j)] = mass[i] * x[(i, j)];
            }
            // column-major storage: column j is the slice j n .. (j + 1) n
            let col = &mut y.as_mut_slice()[j * n..(j + 1) * n];
            col.copy_from_slice(&mx.as_slice()[j * n..(j + 1) * n]);
            chol.solve_mut(col);
            for i in 0..n {
                my[(i, j)] = mass[i] * y[(i, j)];
            }
        }
        let kr = y.tr_mul(&mx);
        let kr = (&kr + kr.transpose()) * 0.5;
        let mr = y.tr_mul(&my);
        let mr = (&mr + mr.transpose()) * 0.5;
        let l = mr.cholesky()?.unpack();
        let linv = l.try_inverse()?;
        let c = &linv * kr * linv.transpose();
        let eig = ((&c + c.transpose()) * 0.5).symmetric_eigen();
        let mut order: Vec<usize> = (0..p).collect();
        order.sort_by(|&a, &b| eig.eigenvalues[a].total_cmp(&eig.eigenvalues[b]));
        let q = linv.tr_mul(&eig.eigenvectors);
        let q = DMatrix::from_fn(p, p, |a, b| q[(a, order[b])]);
        x = &y * q;
        let ritz = Ritz {
            values: order.iter().map(|&j| eig.eigenvalues[j]).collect(),
            vectors: x.as_slice().chunks(n).map(<[f64]>::to_vec).collect(),
        };
        let wanted_n = wanted(&ritz);
        if wanted_n + 2 > p {
            return None;
        }
        if let Some(prev) = &previous {
            let done = (0..wanted_n)
                .all(|k| (ritz.values[k] - prev[k]).abs() <= tol * ritz.values[k].abs());
            if done {
                return Some(ritz);
            }
        }
        previous = Some(ritz.values);
    }
    None
}
