//! Dense linear-algebra helpers: matrix exponential, zero-order-hold discretisation and the
//! continuous Lyapunov equation.
//!
//! - `expm(A)`: scaling and squaring with the diagonal Padé approximant of degree 8,
//!   `e^A = (r₈(A/2^s))^(2^s)`, `r₈ = D(X)⁻¹N(X)`, `N(X) = Σ c_k X^k`, `D(X) = Σ (−1)^k c_k X^k`,
//!   `c_0 = 1`, `c_k = c_{k−1}(q − k + 1)/(k(2q − k + 1))`, with s chosen so ‖A/2^s‖₁ ≤ 1/2
//!   (truncation error far below f64 round-off).
//! - `zoh(A, B, T)`: for ẋ = Ax + Bu with u held over [kT, (k+1)T),
//!   `x_{k+1} = Φ x_k + Γ u_k`, from one exponential of the augmented matrix
//!   `exp([[A, B], [0, 0]] T) = [[Φ, Γ], [0, I]]`.
//! - `lyapunov(A, Q)`: X with `AᵀX + XA + Q = 0`: for a stable A the matrix sign function
//!   iteration (O(n³) per iteration, residual-corrected), otherwise the Kronecker system
//!   `(I ⊗ Aᵀ + Aᵀ ⊗ I) vec X = −vec Q` (LU, O(n⁶): n ≤ 24 only). At the 40 states of a
//!   20-mode design the Kronecker solve took 2 s per call (the whole design now ≈ 30 ms).

use nalgebra::DMatrix;

/// Matrix exponential e^A.
pub fn expm(a: &DMatrix<f64>) -> DMatrix<f64> {
    let n = a.nrows();
    assert_eq!(n, a.ncols(), "expm needs a square matrix");
    let norm = a.column_iter().map(|c| c.abs().sum()).fold(0.0, f64::max);
    let s = if norm > 0.5 {
        (norm / 0.5).log2().ceil() as i32
    } else {
        0
    };
    let x = a / 2f64.powi(s);
    let q = 8usize;
    let mut c = 1.0;
    let mut num = DMatrix::identity(n, n);
    let mut den = DMatrix::identity(n, n);
    let mut xk = DMatrix::identity(n, n);
    for k in 1..=q {
        c *= (q - k + 1) as f64 / (k * (2 * q - k + 1)) as f64;
        xk = &xk * &x;
        num += &xk * c;
        den += &xk * (if k % 2 == 0 { c } else { -c });
    }
    let mut r = den.lu().solve(&num).expect("Padé denominator is regular");
    for _ in 0..s {
        r = &r * &r;
    }
    r
}

/// Zero-order-hold discretisation (Φ, Γ) of (A, B) at sample time `t`.
pub fn zoh(a: &DMatrix<f64>, b: &DMatrix<f64>, t: f64) -> (DMatrix<f64>, DMatrix<f64>) {
    let (n, m) = (a.nrows(), b.ncols());
    let mut aug = DMatrix::zeros(n + m, n + m);
    aug.view_mut((0, 0), (n, n)).copy_from(&(a * t));
    aug.view_mut((0, n), (n, m)).copy_from(&(b * t));
    let e = expm(&aug);
    (
        e.view((0, 0), (n, n)).into_owned(),
        e.view((0, n), (n, m)).into_owned(),
    )
}

/// Solution X of AᵀX + XA + Q = 0 (unique when no two eigenvalues of A sum to zero).
///
/// For a stable A (every use here: the design model, the Newton–Kleinman closed loops) the
/// matrix sign function iteration with determinant scaling, O(n³) per iteration,
/// `A_{k+1} = (c A_k + A_k⁻¹/c)/2`, `Q_{k+1} = (c Q_k + A_k⁻ᵀ Q_k A_k⁻¹/c)/2`,
/// `c = |det A_k|^{−1/n}`, `X = Q_∞/2`, followed by residual correction (the same iteration on
/// `AᵀΔ + ΔA + R = 0`) while the residual falls. Otherwise, or when that does not reach
/// a relative residual of 1e-10, the Kronecker system (O(n⁶), small n only).
pub fn lyapunov(a: &DMatrix<f64>, q: &DMatrix<f64>) -> Option<DMatrix<f64>> {
    let n = a.nrows();
    let resid = |x: &DMatrix<f64>| a.transpose() * x + x * a + q;
    if let Some(mut x) = lyapunov_sign(a, q) {
        let mut r = resid(&x);
        let qn = q.norm().max(f64::MIN_POSITIVE);
        let rel = |r: &DMatrix<f64>, x: &DMatrix<f64>| r.norm() / (qn + 2.0 * a.norm() * x.norm());
        let mut best = rel(&r, &x);
        for _ in 0..3 {
            let Some(d) = lyapunov_sign(a, &r) else {
                break;
            };
            let trial = sym(&(&x + d));
            let tr = resid(&trial);
            let trel = rel(&tr, &trial);
            if trel.is_nan() || trel >= best {
                break;
            }
            (x, r, best) = (trial, tr, trel);
        }
        if best < 1e-10 {
            return Some(x);
        }
    }
    if n > 24 {
        return None;
    }
    lyapunov_kronecker(a, q)
}

/// Sign-function iteration of [`lyapunov`]; None when A is not stable (no convergence).
fn lyapunov_sign(a: &DMatrix<f64>, q: &DMatrix<f64>) -> Option<DMatrix<f64>> {
    let n = a.nrows();
    let mut ak = a.clone();
    let mut qk = q.clone();
    for _ in 0..100 {
        let lu = ak.clone().lu();
        let det = lu.determinant();
        let inv = lu.try_inverse()?;
        let c = if det.is_finite() && det != 0.0 {
            det.abs().powf(-1.0 / n as f64)
        } else {
            1.0
        };
        let c = if c.is_finite() && c > 0.0 { c } else { 1.0 };
        let next = (&ak * c + &inv / c) * 0.5;
        qk = sym(&((&qk * c + inv.transpose() * &qk * &inv / c) * 0.5));
        let change = (&next - &ak).norm() / next.norm();
        ak = next;
        if !change.is_finite() {
            return None;
        }
        if change < 1e-13 {
            // A_k → −I for a stable A.
            let id = DMatrix::<f64>::identity(n, n);
            if (&ak + &id).norm() > 1e-8 * (n as f64).sqrt() {
                return None;
            }
            return Some(qk * 0.5);
        }
    }
    None
}

/// Kronecker form `(I ⊗ Aᵀ + Aᵀ ⊗ I) vec X = −vec Q` (LU).
fn lyapunov_kronecker(a: &DMatrix<f64>, q: &DMatrix<f64>) -> Option<DMatrix<f64>> {
    let n = a.nrows();
    let at = a.transpose();
    let mut big = DMatrix::zeros(n * n, n * n);
    // Column-major vec: vec(AᵀX) = (I ⊗ Aᵀ) vec X, vec(XA) = (Aᵀ ⊗ I) vec X.
    for j in 0..n {
        for i in 0..n {
            let row = j * n + i;
            for k in 0..n {
                big[(row, j * n + k)] += at[(i, k)];
                big[(row, k * n + i)] += at[(j, k)];
            }
        }
    }
    let rhs = nalgebra::DVector::from_iterator(n * n, q.iter().map(|v| -v));
    let x = big.lu().solve(&rhs)?;
    let x = DMatrix::from_column_slice(n, n, x.as_slice());
    Some((&x + x.transpose()) * 0.5)
}

/// Symmetric part (X + Xᵀ)/2.
pub fn sym(x: &DMatrix<f64>) -> DMatrix<f64> {
    (x + x.transpose()) * 0.5
}

/// Largest real part of the eigenvalues of a real square matrix.
pub fn spectral_abscissa(a: &DMatrix<f64>) -> f64 {
    a.complex_eigenvalues()
        .iter()
        .map(|z| z.re)
        .fold(f64::NEG_INFINITY, f64::max)
}

/// Frobenius norm.
pub fn fro(a: &DMatrix<f64>) -> f64 {
    a.norm()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn expm_of_a_rotation_generator() {
        let w = 3.7;
        let a = DMatrix::from_row_slice(2, 2, &[0.0, w, -w, 0.0]);
        let e = expm(&a);
        let want = DMatrix::from_row_slice(2, 2, &[w.cos(), w.sin(), -w.sin(), w.cos()]);
        assert!((e - want).norm() < 1e-13);
    }

    #[test]
    fn lyapunov_residual() {
        let a = DMatrix::from_row_slice(3, 3, &[-1.0, 2.0, 0.0, -3.0, -0.5, 1.0, 0.0, 0.2, -2.0]);
        let q = DMatrix::identity(3, 3);
        let x = lyapunov(&a, &q).unwrap();
        let r = a.transpose() * &x + &x * &a + &q;
        assert!(r.norm() < 1e-12);
        assert!(x.clone().cholesky().is_some());
    }

    #[test]
    fn lyapunov_sign_iteration_equals_kronecker_on_light_damping() {
        // Six oscillators, 1–2 % damping, coupled: stable, lightly damped like the design model.
        let n = 12;
        let mut a = DMatrix::zeros(n, n);
        for k in 0..6 {
            let w = 1.5 + 4.0 * k as f64;
            a[(k, 6 + k)] = 1.0;
            a[(6 + k, k)] = -w * w;
            a[(6 + k, 6 + k)] = -2.0 * (0.01 + 0.002 * k as f64) * w;
            if k > 0 {
                a[(6 + k, k - 1)] = 0.3 * w;
            }
        }
        let q = DMatrix::from_fn(n, n, |i, j| if i == j { 1.0 + i as f64 } else { 0.0 });
        let x = lyapunov(&a, &q).unwrap();
        let y = lyapunov_kronecker(&a, &q).unwrap();
        let rel = (&x - &y).norm() / y.norm();
        assert!(rel < 1e-9, "{rel:e}");
        assert!(lyapunov_sign(&a, &q).is_some());
        // Unstable A: the sign iteration declines, the Kronecker form answers.
        let u = -a.clone();
        assert!(lyapunov_sign(&u, &q).is_none());
        assert!(lyapunov(&u, &q).is_some());
    }
}
