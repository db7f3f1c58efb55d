//! Property tests of the filters: agreement with the exact Kalman filter on a linear-Gaussian
//! model, exact recovery by RLS from noiseless data, SPD covariances over long runs, IEKF(1)
//! = EKF.

use ground_motion::Rng;
use identifier::linalg::is_spd;
use identifier::models::BoucWenSdof;
use identifier::{Ekf, Mff, Model, Rls, Ukf};
use nalgebra::{DMatrix, DVector};

/// `ẋ = A x + B u`, `y = C x + D u`.
struct Linear {
    a: DMatrix<f64>,
    b: DMatrix<f64>,
    c: DMatrix<f64>,
    d: DMatrix<f64>,
}

impl Model for Linear {
    fn nx(&self) -> usize {
        self.a.nrows()
    }
    fn ny(&self) -> usize {
        self.c.nrows()
    }
    fn f(&self, x: &[f64], u: &[f64], _t: f64, dx: &mut [f64]) {
        let r = &self.a * DVector::from_column_slice(x) + &self.b * DVector::from_column_slice(u);
        dx.copy_from_slice(r.as_slice());
    }
    fn h(&self, x: &[f64], u: &[f64], y: &mut [f64]) {
        let r = &self.c * DVector::from_column_slice(x) + &self.d * DVector::from_column_slice(u);
        y.copy_from_slice(r.as_slice());
    }
}

fn linear() -> Linear {
    // 2-DOF-like: damped oscillator (ω = 3, ζ = 0.05) driven by u, plus a slow first-order state.
    Linear {
        a: DMatrix::from_row_slice(3, 3, &[0., 1., 0., -9., -0.3, 0.5, 0., 0., -0.2]),
        b: DMatrix::from_row_slice(3, 1, &[0., -1., 0.3]),
        c: DMatrix::from_row_slice(2, 3, &[-9., -0.3, 0.5, 1., 0., 1.]),
        d: DMatrix::from_row_slice(2, 1, &[0.0, 0.1]),
    }
}

#[test]
fn ekf_ukf_iekf_equal_the_kalman_filter_on_a_linear_gaussian_model() {
    let m = linear();
    let dt = 0.02;
    let ha = &m.a * dt;
    let i3 = DMatrix::<f64>::identity(3, 3);
    let h2 = &ha * &ha;
    let h3 = &h2 * &ha;
    let phi = &i3 + &ha + &h2 / 2.0 + &h3 / 6.0 + &h3 * &ha / 24.0;
    let gam = (&i3 + &ha / 2.0 + &h2 / 6.0 + &h3 / 24.0) * &m.b * dt;
    let x0 = DVector::from_column_slice(&[0.1, 0.0, -0.2]);
    let p0 = DMatrix::from_diagonal(&DVector::from_column_slice(&[0.5, 1.0, 0.2]));
    let q = DMatrix::from_diagonal(&DVector::from_column_slice(&[1e-6, 1e-4, 1e-5]));
    let r = DMatrix::from_diagonal(&DVector::from_column_slice(&[0.01, 0.02]));
    let mut ekf = Ekf::new(x0.clone(), p0.clone(), q.clone(), r.clone());
    let mut iekf = Ekf::new(x0.clone(), p0.clone(), q.clone(), r.clone()).iterated(5, 0.0);
    let mut ukf = Ukf::new(x0.clone(), p0.clone(), q.clone(), r.clone());
    let (mut xk, mut pk) = (x0, p0);
    let mut rng = Rng::new(7);
    for k in 0..1500 {
        let u = [(0.7 * k as f64 * dt).sin() + 0.3 * rng.normal()];
        let y = DVector::from_column_slice(&[rng.normal(), rng.normal()]);
        // Kalman filter
        let s = &m.c * &pk * m.c.transpose() + &r;
        let kg = &pk * m.c.transpose() * s.try_inverse().unwrap();
        let innov = &y - &m.c * &xk - &m.d * DVector::from_column_slice(&u);
        xk = &xk + &kg * innov;
        let ikh = &i3 - &kg * &m.c;
        pk = &ikh * &pk * ikh.transpose() + &kg * &r * kg.transpose();
        ekf.update(&m, &y, &u).unwrap();
        iekf.update(&m, &y, &u).unwrap();
        ukf.update(&m, &y, &u).unwrap();
        for (name, x, p) in [
            ("EKF", &ekf.x, &ekf.p),
            ("IEKF", &iekf.x, &iekf.p),
            ("UKF", &ukf.x, &ukf.p),
        ] {
            let ex = (x - &xk).amax() / xk.amax().max(1e-3);
            let ep = (p - &pk).amax() / pk.amax();
            assert!(
                ex < 1e-7 && ep < 1e-7,
                "{name} step {k}: ex {ex:e} ep {ep:e}"
            );
        }
        xk = &phi * &xk + &gam * DVector::from_column_slice(&u);
        pk = &phi * &pk * phi.transpose() + &q;
        ekf.predict(&m, &u, k as f64 * dt, dt);
        iekf.predict(&m, &u, k as f64 * dt, dt);
        ukf.predict(&m, &u, k as f64 * dt, dt).unwrap();
    }
}

#[test]
fn rls_recovers_exact_parameters_from_noiseless_data() {
    let theta = DVector::from_column_slice(&[12.0, 10.0, 0.6, 0.5, -3.0, 2e-3]);
    let mut rng = Rng::new(3);
    let mut rls = Rls::new(DVector::zeros(6), 1e8, 1.0);
    let mut rls_ff = Rls::new(DVector::zeros(6), 1e8, 0.95);
    let mut mff = Mff::new(DVector::zeros(6), 1e8, 0.98);
    let mut amff = Mff::new(DVector::zeros(6), 1e8, 1.0).adaptive(1.0, 0.9);
    for i in 0..6 {
        amff = amff.bound(i, 0.9, 0.99);
    }
    for _ in 0..4000 {
        let phi = DMatrix::from_fn(2, 6, |_, _| rng.normal());
        let y = &phi * &theta;
        rls.update(&phi, &y).unwrap();
        rls_ff.update(&phi, &y).unwrap();
        mff.update(&phi, &y).unwrap();
        amff.update(&phi, &y).unwrap();
    }
    for (name, est, tol) in [
        ("RLS", &rls.theta, 1e-6),
        ("RLS-FF", &rls_ff.theta, 1e-6),
        ("RLS-MFF", &mff.theta, 1e-6),
        ("AMFF-RLS", &amff.theta, 1e-6),
    ] {
        let err = (est - &theta).amax();
        assert!(err < tol, "{name}: max error {err:e}: {est}");
    }
    assert!(is_spd(&rls.p) && is_spd(&rls_ff.p));
}

#[test]
fn amff_ui_recovers_parameters_and_unknown_input_noiseless() {
    // y = Φθ + η f, m = 3 > r = 1.
    let theta = DVector::from_column_slice(&[5.0, -2.0, 0.7]);
    let eta = DMatrix::from_column_slice(3, 1, &[-1.0, -1.0, -1.0]);
    let mut ui = Mff::new(DVector::zeros(3), 1e8, 1.0)
        .adaptive(1.0, 0.9)
        .unknown_input(eta.clone());
    let mut full = Rls::new(DVector::zeros(3), 1e8, 0.99).unknown_input(eta.clone());
    let mut rng = Rng::new(11);
    let mut last = (0.0, 0.0);
    for k in 0..3000 {
        let phi = DMatrix::from_fn(3, 3, |_, _| rng.normal());
        let f = (0.05 * k as f64).sin();
        let y = &phi * &theta + &eta * f;
        ui.update(&phi, &y).unwrap();
        full.update(&phi, &y).unwrap();
        last = (ui.f_hat[0], f);
    }
    assert!((&full.theta - &theta).amax() < 1e-6, "{}", full.theta);
    assert!((full.f_hat[0] - last.1).abs() < 1e-6);
    assert!(is_spd(&full.p));
    assert!((&ui.theta - &theta).amax() < 1e-6, "{}", ui.theta);
    assert!((last.0 - last.1).abs() < 1e-6, "{last:?}");
}

fn bw_data(steps: usize, dt: f64) -> (Vec<f64>, Vec<f64>) {
    // a short synthetic excitation through the true model (RK4), for the long-run checks.
    let m = BoucWenSdof { m: 1.0 };
    let mut x = vec![0.0, 0.0, 0.0, 0.3, 9.0, 2.0, 1.0, 2.0];
    let mut rng = Rng::new(5);
    let (mut ys, mut us) = (Vec::new(), Vec::new());
    for k in 0..steps {
        let u = [1.5 * rng.normal() * (1.0 - k as f64 / steps as f64)];
        let mut y = [0.0];
        m.h(&x, &u, &mut y);
        ys.push(y[0] + 0.02 * rng.normal());
        us.push(u[0]);
        x = identifier::model::rk4(&m, &x, &u, 0.0, dt, 1);
    }
    (ys, us)
}

fn bw_filters() -> (DVector<f64>, DMatrix<f64>, DMatrix<f64>, DMatrix<f64>) {
    let x0 = DVector::from_column_slice(&[0., 0., 0., 0.2, 5., 0., 0.5, 1.]);
    let p0 = DMatrix::from_diagonal(&DVector::from_column_slice(&[
        1e-4, 1e-4, 1e-4, 0.1, 10., 4., 1., 1.,
    ]));
    let q = DMatrix::from_diagonal(&DVector::from_column_slice(&[
        1e-10, 1e-8, 1e-8, 1e-10, 1e-8, 1e-8, 1e-8, 1e-8,
    ]));
    let r = DMatrix::from_element(1, 1, 4e-4);
    (x0, p0, q, r)
}

#[test]
fn covariances_stay_symmetric_positive_definite_over_long_runs() {
    let m = BoucWenSdof { m: 1.0 };
    let dt = 0.01;
    let (ys, us) = bw_data(6000, dt);
    let (x0, p0, q, r) = bw_filters();
    let mut ekf = Ekf::new(x0.clone(), p0.clone(), q.clone(), r.clone());
    let mut iekf = Ekf::new(x0.clone(), p0.clone(), q.clone(), r.clone()).iterated(5, 1e-3);
    let mut ukf = Ukf::new(x0.clone(), p0.clone(), q.clone(), r.clone());
    let mut iukf = Ukf::new(x0, p0, q, r).iterated(4, 0.5);
    for k in 0..ys.len() {
        let y = DVector::from_element(1, ys[k]);
        let u = [us[k]];
        ekf.update(&m, &y, &u).unwrap();
        iekf.update(&m, &y, &u).unwrap();
        ukf.update(&m, &y, &u).unwrap();
        iukf.update(&m, &y, &u).unwrap();
        for (name, p) in [
            ("EKF", &ekf.p),
            ("IEKF", &iekf.p),
            ("UKF", &ukf.p),
            ("IUKF", &iukf.p),
        ] {
            assert!(is_spd(p), "{name} P not SPD at step {k}");
        }
        let t = k as f64 * dt;
        ekf.predict(&m, &u, t, dt);
        iekf.predict(&m, &u, t, dt);
        ukf.predict(&m, &u, t, dt).unwrap();
        iukf.predict(&m, &u, t, dt).unwrap();
    }
    let mut mff = Mff::new(DVector::zeros(3), 1e6, 1.0).adaptive(0.1, 0.8);
    let mut rng = Rng::new(1);
    for _ in 0..20000 {
        let phi = DMatrix::from_fn(1, 3, |_, _| rng.normal());
        let y = DVector::from_element(1, rng.normal());
        mff.update(&phi, &y).unwrap();
        assert!(mff.p.iter().all(|p| *p > 0.0 && p.is_finite()));
        assert!(mff.lambda.iter().all(|l| (0.8..=1.0).contains(l)));
    }
}

#[test]
fn iekf_with_one_iteration_is_the_ekf() {
    let m = BoucWenSdof { m: 1.0 };
    let dt = 0.01;
    let (ys, us) = bw_data(800, dt);
    let (x0, p0, q, r) = bw_filters();
    let mut ekf = Ekf::new(x0.clone(), p0.clone(), q.clone(), r.clone());
    let mut iekf1 = Ekf::new(x0, p0, q, r).iterated(1, 0.0);
    for k in 0..ys.len() {
        let y = DVector::from_element(1, ys[k]);
        ekf.update(&m, &y, &[us[k]]).unwrap();
        iekf1.update(&m, &y, &[us[k]]).unwrap();
        assert_eq!(ekf.x, iekf1.x);
        assert_eq!(ekf.p, iekf1.p);
        ekf.predict(&m, &[us[k]], 0.0, dt);
        iekf1.predict(&m, &[us[k]], 0.0, dt);
    }
}
