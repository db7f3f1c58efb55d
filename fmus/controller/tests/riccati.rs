//! The CARE solver on cases with known solutions, and residual checks.

use controller::linalg::spectral_abscissa;
use controller::riccati::{care, care_residual};
use nalgebra::DMatrix;

#[test]
fn scalar_case_has_the_closed_form() {
    // 2ax − gx² + q = 0  →  x = (a + sqrt(a² + gq))/g.
    for (a, g, q) in [(1.0, 2.0, 3.0), (-0.5, 1e-6, 1e8), (0.0, 4.0, 1.0)] {
        let s = care(
            &DMatrix::from_element(1, 1, a),
            &DMatrix::from_element(1, 1, g),
            &DMatrix::from_element(1, 1, q),
        )
        .unwrap();
        let want = (a + (a * a + g * q).sqrt()) / g;
        assert!(
            (s.x[(0, 0)] - want).abs() <= 1e-12 * want,
            "{a} {g} {q}: {} vs {want}",
            s.x[(0, 0)]
        );
    }
}

#[test]
fn double_integrator_lqr() {
    // A = [[0,1],[0,0]], B = [0;1], Q = I, R = 1: P = [[√3, 1], [1, √3]].
    let a = DMatrix::from_row_slice(2, 2, &[0.0, 1.0, 0.0, 0.0]);
    let g = DMatrix::from_row_slice(2, 2, &[0.0, 0.0, 0.0, 1.0]);
    let q = DMatrix::identity(2, 2);
    let s = care(&a, &g, &q).unwrap();
    let r3 = 3f64.sqrt();
    let want = DMatrix::from_row_slice(2, 2, &[r3, 1.0, 1.0, r3]);
    assert!((&s.x - want).norm() < 1e-13, "{}", s.x);
    assert!(s.closed_loop_abscissa < 0.0);
}

#[test]
fn lightly_damped_oscillators_badly_scaled() {
    // Five modes like the building's, forces in N: residual small, P SPD, closed loop stable.
    let n = 5;
    let mut a = DMatrix::zeros(2 * n, 2 * n);
    let mut b = DMatrix::zeros(2 * n, 2);
    for k in 0..n {
        let w = 1.6 * (2 * k + 1) as f64;
        a[(k, n + k)] = 1.0;
        a[(n + k, k)] = -w * w;
        a[(n + k, n + k)] = -0.04 * w;
        b[(n + k, 0)] = 1e-3 * (k as f64 + 1.0);
        b[(n + k, 1)] = -7e-4 * ((k * k) as f64 - 2.0);
    }
    let g = &b * (DMatrix::identity(2, 2) * 16.0) * b.transpose();
    let c = DMatrix::from_fn(3, 2 * n, |i, j| ((i + 2 * j) as f64).sin() * 40.0);
    let q = c.transpose() * c * 3e9;
    let s = care(&a, &g, &q).unwrap();
    let (_, rel) = care_residual(&a, &g, &q, &s.x);
    println!(
        "residual {rel:.2e}, sign its {}, newton its {}",
        s.sign_iterations, s.newton_iterations
    );
    assert!(rel < 1e-8);
    assert!((&s.x - s.x.transpose()).norm() <= 1e-12 * s.x.norm());
    assert!(s.x.clone().cholesky().is_some(), "P is positive definite");
    assert!(spectral_abscissa(&(&a - &g * &s.x)) < 0.0);
}
