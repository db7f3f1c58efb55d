//! The design model against the building, the LQG against independent references, the
//! discretisation against RK4, and the design file round trip.

use controller::design::{compute_gains, DesignFile};
use controller::linalg::{spectral_abscissa, zoh};
use controller::lqg::{self, Weights};
use controller::{DesignModel, DEFAULT_DT, DEFAULT_LAYOUT, DEFAULT_MODES, DEFAULT_SENSORS};
use nalgebra::{DMatrix, DVector};

fn model(n: usize) -> DesignModel {
    DesignModel::new(&building::Params::default(), n).unwrap()
}

#[test]
fn design_model_frequencies_equal_the_buildings_lateral_modes() {
    let dm = model(10);
    for (k, (f, b)) in dm
        .frequencies_hz()
        .iter()
        .zip(&dm.building_lateral_hz)
        .enumerate()
    {
        let diff = f / b - 1.0;
        println!(
            "mode {}: design {f:.4} Hz, building {b:.4} Hz, {:+.3} %",
            k + 1,
            100.0 * diff
        );
        assert!(diff.abs() < 5e-3, "mode {}", k + 1);
    }
    println!("modal damping {:?}", dm.zeta);
    // Rayleigh damping anchored at 2 % on modes 1 and 5 (as the plant), lower in between.
    for k in [0, 4] {
        assert!(
            (dm.zeta[k] - 0.02).abs() < 1e-4,
            "modal damping {}",
            dm.zeta[k]
        );
    }
    assert!(dm.zeta[1..4].iter().all(|&z| z > 0.01 && z < 0.02));
    // Mass-normalised modes: the static influence is recovered with all 20 modes.
    let full = model(20);
    assert!(
        full.fe.abs().max() < 1e-9,
        "1 − ΦΦᵀM1 vanishes with all modes"
    );
}

#[test]
fn lqg_is_stable_with_small_residuals() {
    let dm = model(DEFAULT_MODES);
    let l = lqg::design(
        &dm,
        &DEFAULT_LAYOUT,
        &DEFAULT_SENSORS,
        &Weights::default(),
        DEFAULT_DT,
    )
    .unwrap();
    println!(
        "regulator residual {:.2e} (sign {}, newton {}), abscissa {:.4}; estimator residual {:.2e} (sign {}, newton {}), abscissa {:.4}",
        l.regulator.residual,
        l.regulator.sign_iterations,
        l.regulator.newton_iterations,
        l.regulator_abscissa,
        l.estimator.residual,
        l.estimator.sign_iterations,
        l.estimator.newton_iterations,
        l.estimator_abscissa
    );
    assert!(l.regulator.residual < 1e-9 && l.estimator.residual < 1e-9);
    assert!(l.regulator_abscissa < 0.0 && l.estimator_abscissa < 0.0);
    for s in [&l.regulator.x, &l.estimator.x] {
        assert!((s - s.transpose()).norm() <= 1e-10 * s.norm());
        assert!(s.clone().cholesky().is_some(), "Riccati solution SPD");
    }
    // Discrete estimator stable: spectral radius of Φ < 1.
    let rho = l
        .phi
        .complex_eigenvalues()
        .iter()
        .map(|z| z.norm())
        .fold(0.0, f64::max);
    assert!(rho < 1.0, "spectral radius {rho}");
    // Closed loop of the design model with the sampled compensator (one-period prediction).
    let kf = DesignModel::kf(&DEFAULT_LAYOUT);
    let b = &dm.bf * &kf;
    assert!(spectral_abscissa(&(&dm.a - &b * &l.k)) < spectral_abscissa(&dm.a));
}

#[test]
fn kalman_steady_state_matches_a_long_discrete_riccati_recursion() {
    // Small model (2 modes, sensors on floors 10 and 20) so the fine recursion is cheap.
    let dm = model(2);
    let mut mask = [false; 20];
    mask[9] = true;
    mask[19] = true;
    let w = Weights::default();
    let l = lqg::design(&dm, &DEFAULT_LAYOUT, &mask, &w, DEFAULT_DT).unwrap();
    let s_cont = &l.estimator.x;
    // x_{k+1} = Φx_k + w_k, y_k = C x_k + ν_k with Q_d = γEEᵀΔ, R_d = R̃/Δ, cross N.
    let cm = DesignModel::rows(&dm.ce, &mask);
    let fm = DesignModel::rows(&dm.fe, &mask);
    let g = w.gamma_g;
    let re = DMatrix::identity(2, 2) + &fm * fm.transpose() * g;
    let ne = &dm.e * fm.transpose() * g;
    let dt = 2e-4;
    let (phi, _) = zoh(&dm.a, &DMatrix::zeros(4, 1), dt);
    let qd = &dm.e * dm.e.transpose() * (g * dt);
    let rd = &re / dt;
    let nd = &ne;
    let mut p = DMatrix::<f64>::zeros(4, 4);
    let mut steps = 0;
    for _ in 0..400_000 {
        steps += 1;
        let s = &cm * &p * cm.transpose() + &rd;
        let kk = (&phi * &p * cm.transpose() + nd) * s.try_inverse().unwrap();
        let next =
            &phi * &p * phi.transpose() + &qd - &kk * (&cm * &p * phi.transpose() + nd.transpose());
        let next = (&next + next.transpose()) * 0.5;
        let change = (&next - &p).norm() / next.norm().max(1e-300);
        p = next;
        if change < 1e-13 {
            break;
        }
    }
    let rel = (&p - s_cont).norm() / s_cont.norm();
    println!("continuous S vs discrete recursion (Δ = {dt}, {steps} steps): relative difference {rel:.2e}");
    assert!(rel < 5e-3, "{rel}");
}

#[test]
fn zero_order_hold_matches_fine_rk4() {
    let dm = model(3);
    let b = dm.bf.columns(0, 2).into_owned() * 1e5;
    let t = 0.01;
    let (phi, gam) = zoh(&dm.a, &b, t);
    let x0 = DVector::from_fn(6, |i, _| (i as f64 + 1.0) * 0.3);
    let u = DVector::from_vec(vec![1.0, -0.5]);
    let f = |x: &DVector<f64>| &dm.a * x + &b * &u;
    let mut x = x0.clone();
    let n = 1000;
    let h = t / n as f64;
    for _ in 0..n {
        let k1 = f(&x);
        let k2 = f(&(&x + &k1 * (h / 2.0)));
        let k3 = f(&(&x + &k2 * (h / 2.0)));
        let k4 = f(&(&x + &k3 * h));
        x += (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0);
    }
    let z = &phi * &x0 + &gam * &u;
    let rel = (&z - &x).norm() / x.norm();
    println!("ZOH vs RK4: {rel:.2e}");
    assert!(rel < 1e-12);
}

#[test]
fn design_file_round_trip_and_recompute() {
    let dm = model(DEFAULT_MODES);
    let w = Weights::default();
    let g = compute_gains(&dm, &DEFAULT_LAYOUT, &DEFAULT_SENSORS, &w, DEFAULT_DT).unwrap();
    let dir = std::env::temp_dir().join(format!("controller-design-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("design.json");
    DesignFile::new(&dm, &building::Params::default(), Some(&g))
        .write(&path)
        .unwrap();
    let f = DesignFile::read(&path).unwrap();
    let same = f
        .gains_for(&DEFAULT_LAYOUT, &DEFAULT_SENSORS, &w, DEFAULT_DT)
        .unwrap();
    assert_eq!(same.k, g.k);
    // Another layout: recomputed from the file's design model, equal to a fresh design.
    let mut layout = [0u32; 20];
    layout[0] = 3;
    layout[4] = 1;
    let from_file = f
        .gains_for(&layout, &DEFAULT_SENSORS, &w, DEFAULT_DT)
        .unwrap();
    let fresh = compute_gains(&dm, &layout, &DEFAULT_SENSORS, &w, DEFAULT_DT).unwrap();
    assert_eq!(from_file.k.shape(), (2, 2 * DEFAULT_MODES));
    let rel = (&from_file.k - &fresh.k).norm() / fresh.k.norm();
    println!("recomputed from file vs fresh: {rel:.2e}");
    assert!(rel <= 1e-9);
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn drift_and_velocity_weights_enter_the_regulator_riccati_equation() {
    // Only drift and drift-velocity weights (no acceleration term: Ñ = 0, R̃ = R): the
    // regulator's P must solve AᵀP + PA − PBR⁻¹BᵀP + q_d C_dᵀC_d + q_v C_vᵀC_v = 0 with the
    // drifts built here floor by floor from the mode shapes (d_i = x_i − x_{i−1}, x_0 = 0).
    let dm = model(6);
    let r = dm.omega.len();
    let w = Weights {
        q_accel: 0.0,
        q_drift: 2e13,
        q_velocity: 3e11,
        ..Weights::default()
    };
    let l = lqg::design(&dm, &DEFAULT_LAYOUT, &DEFAULT_SENSORS, &w, DEFAULT_DT).unwrap();
    let mut cd = DMatrix::zeros(20, 2 * r);
    let mut cv = DMatrix::zeros(20, 2 * r);
    for i in 0..20 {
        for k in 0..r {
            let below = if i == 0 { 0.0 } else { dm.phi[(i - 1, k)] };
            cd[(i, k)] = dm.phi[(i, k)] - below;
            cv[(i, r + k)] = dm.phi[(i, k)] - below;
        }
    }
    let q = cd.transpose() * &cd * w.q_drift + cv.transpose() * &cv * w.q_velocity;
    let b = &dm.bf * DesignModel::kf(&DEFAULT_LAYOUT);
    let m = b.ncols();
    let p = &l.regulator.x;
    let res = dm.a.transpose() * p + p * &dm.a - p * &b * b.transpose() * p / w.r_force + &q;
    let rel = res.norm() / q.norm();
    println!("drift/velocity-weighted CARE residual {rel:.2e} ({m} inputs)");
    assert!(rel < 1e-8, "{rel}");
    assert!(l.regulator_abscissa < 0.0);
    // K = R⁻¹BᵀP (no cross term).
    let k = b.transpose() * p / w.r_force;
    assert!((&k - &l.k).norm() <= 1e-9 * k.norm());
    // A design with no q at all is refused.
    let none = Weights {
        q_accel: 0.0,
        q_drift: 0.0,
        q_velocity: 0.0,
        ..Weights::default()
    };
    assert!(lqg::design(&dm, &DEFAULT_LAYOUT, &DEFAULT_SENSORS, &none, DEFAULT_DT).is_err());
}

#[test]
fn weights_of_older_design_files_read_without_drift_terms() {
    let w: Weights =
        serde_json::from_str(r#"{"q_accel": 3e9, "r_force": 0.0625, "gamma_g": 25.0}"#).unwrap();
    assert_eq!(w, Weights::THESIS);
}
