//! The design options beyond the thesis' three weights: per-floor acceleration, per-storey
//! drift and per-storey force weight profiles, and the ground accelerometer of the estimator. Checked
//! against the Riccati equations in their unreduced form (built here floor by floor), a long
//! discrete Kalman recursion, exact power-of-two rescalings and the runtime's first sample.

use controller::design::{compute_gains, default_gains, DesignFile};
use controller::linalg::zoh;
use controller::lqg::{self, Weights};
use controller::{
    Config, Controller, DesignModel, Inputs, Law, DEFAULT_DT, DEFAULT_LAYOUT, DEFAULT_SENSORS, N,
};
use nalgebra::DMatrix;
use std::sync::Arc;

fn model(n: usize) -> DesignModel {
    DesignModel::new(&building::Params::default(), n).unwrap()
}

fn n_sensors(mask: &[bool; N]) -> usize {
    mask.iter().filter(|&&s| s).count()
}

#[test]
fn flat_profiles_reproduce_the_unprofiled_design_bit_for_bit() {
    // A uniform profile c with the weight divided by c, c a power of two, is exactly the flat
    // design (q·c/c is exact): the profiles enter as multipliers of the weights, nothing else.
    let dm = model(8);
    let flat = Weights::default();
    let scaled = Weights {
        q_accel: flat.q_accel / 4.0,
        accel_profile: [4.0; N],
        q_drift: flat.q_drift * 2.0,
        drift_profile: [0.5; N],
        ..flat
    };
    let a = lqg::design(&dm, &DEFAULT_LAYOUT, &DEFAULT_SENSORS, &flat, DEFAULT_DT).unwrap();
    let b = lqg::design(&dm, &DEFAULT_LAYOUT, &DEFAULT_SENSORS, &scaled, DEFAULT_DT).unwrap();
    assert_eq!(a.k, b.k);
    assert_eq!(a.regulator.x, b.regulator.x);
    // The estimator does not see the regulator's weights.
    assert_eq!(a.l, b.l);
    assert_eq!(a.gamma_y, b.gamma_y);
    // ground_noise = 0 is the thesis' estimator: no ground row.
    assert_eq!(a.gamma_y.ncols(), n_sensors(&DEFAULT_SENSORS));
}

#[test]
fn profiles_enter_the_regulator_riccati_equation_floor_by_floor() {
    // Q = diag(q p_a,i) on the absolute accelerations with the force feedthrough, plus
    // Σ_i q_d p_d,i d_i² on the drifts: P must solve the unreduced CARE
    // AᵀP + PA − (PB + Ñ)R̃⁻¹(BᵀP + Ñᵀ) + C_eᵀQC_e + Q_d = 0 and K = R̃⁻¹(BᵀP + Ñᵀ).
    let dm = model(6);
    let r = dm.omega.len();
    let mut pa = [1.0; N];
    let mut pd = [1.0; N];
    for i in 0..N {
        pa[i] = if i < 10 { 0.0 } else { 1.0 + i as f64 / 4.0 };
        pd[i] = if i % 3 == 0 { 3.0 } else { 0.25 };
    }
    let w = Weights {
        accel_profile: pa,
        drift_profile: pd,
        ..Weights::default()
    };
    let l = lqg::design(&dm, &DEFAULT_LAYOUT, &DEFAULT_SENSORS, &w, DEFAULT_DT).unwrap();
    let kf = DesignModel::kf(&DEFAULT_LAYOUT);
    let b = &dm.bf * &kf;
    let de = &dm.def * &kf;
    let m = b.ncols();
    let mut q = DMatrix::zeros(N, N);
    for i in 0..N {
        q[(i, i)] = w.q_accel * pa[i];
    }
    let mut qd = DMatrix::zeros(2 * r, 2 * r);
    for (i, pd_i) in pd.iter().enumerate() {
        // the drift row of storey i: d_i = x_i − x_{i−1}
        let mut row = DMatrix::zeros(1, 2 * r);
        for k in 0..r {
            let below = if i == 0 { 0.0 } else { dm.phi[(i - 1, k)] };
            row[(0, k)] = dm.phi[(i, k)] - below;
        }
        qd += row.transpose() * &row * (w.q_drift * pd_i);
    }
    let nt = dm.ce.transpose() * &q * &de;
    let rt = DMatrix::identity(m, m) * w.r_force + de.transpose() * &q * &de;
    let rti = rt.try_inverse().unwrap();
    let p = &l.regulator.x;
    let pbn = p * &b + &nt;
    let cost = dm.ce.transpose() * &q * &dm.ce + &qd;
    let res = dm.a.transpose() * p + p * &dm.a - &pbn * &rti * pbn.transpose() + &cost;
    let rel = res.norm() / cost.norm();
    println!("profiled CARE residual {rel:.2e}");
    assert!(rel < 1e-8, "{rel}");
    let k = &rti * pbn.transpose();
    assert!((&k - &l.k).norm() <= 1e-9 * k.norm());
    assert!(l.regulator_abscissa < 0.0);
    // A profile changes the design (floors 1–10 unweighted against all floors weighted).
    let flat = lqg::design(
        &dm,
        &DEFAULT_LAYOUT,
        &DEFAULT_SENSORS,
        &Weights::default(),
        DEFAULT_DT,
    )
    .unwrap();
    assert!((&flat.k - &l.k).norm() > 1e-3 * flat.k.norm());
}

#[test]
fn the_force_profile_weights_each_device_group() {
    // R = diag(r p_f,s(j)) for device group j in storey s(j): a uniform ×4 with r/4 is the
    // flat design bit for bit; a profile solves the regulator CARE with that R; more weight
    // on a storey's devices asks less force of them.
    let dm = model(6);
    let flat = Weights::default();
    let uniform = Weights {
        r_force: flat.r_force / 4.0,
        force_profile: [4.0; N],
        ..flat
    };
    let a = lqg::design(&dm, &DEFAULT_LAYOUT, &DEFAULT_SENSORS, &flat, DEFAULT_DT).unwrap();
    let b = lqg::design(&dm, &DEFAULT_LAYOUT, &DEFAULT_SENSORS, &uniform, DEFAULT_DT).unwrap();
    assert_eq!(a.k, b.k);
    let mut pf = [1.0; N];
    pf[1] = 8.0; // storey 2
    pf[3] = 0.5; // storey 4
    let w = Weights {
        force_profile: pf,
        ..flat
    };
    let l = lqg::design(&dm, &DEFAULT_LAYOUT, &DEFAULT_SENSORS, &w, DEFAULT_DT).unwrap();
    let kf = DesignModel::kf(&DEFAULT_LAYOUT);
    let storeys: Vec<usize> = (0..N).filter(|&i| DEFAULT_LAYOUT[i] > 0).collect();
    let bm = &dm.bf * &kf;
    let de = &dm.def * &kf;
    let m = bm.ncols();
    let q = DMatrix::identity(N, N) * w.q_accel;
    let mut rr = DMatrix::zeros(m, m);
    for (j, &i) in storeys.iter().enumerate() {
        rr[(j, j)] = w.r_force * pf[i];
    }
    let td = lqg::drift_operator() * &dm.phi;
    let r = dm.omega.len();
    let mut qd = DMatrix::zeros(2 * r, 2 * r);
    qd.view_mut((0, 0), (r, r))
        .copy_from(&(td.transpose() * &td * w.q_drift));
    let nt = dm.ce.transpose() * &q * &de;
    let rti = (rr + de.transpose() * &q * &de).try_inverse().unwrap();
    let p = &l.regulator.x;
    let pbn = p * &bm + &nt;
    let cost = dm.ce.transpose() * &q * &dm.ce + &qd;
    let res = dm.a.transpose() * p + p * &dm.a - &pbn * &rti * pbn.transpose() + &cost;
    let rel = res.norm() / cost.norm();
    assert!(rel < 1e-8, "force-profiled CARE residual {rel}");
    assert!((&rti * pbn.transpose() - &l.k).norm() <= 1e-9 * l.k.norm());
    let row = |k: &DMatrix<f64>, storey: usize| {
        let j = storeys.iter().position(|&i| i == storey).unwrap();
        k.row(j).norm()
    };
    assert!(
        row(&l.k, 1) < 0.7 * row(&a.k, 1),
        "storey 2: {} against {}",
        row(&l.k, 1),
        row(&a.k, 1)
    );
    assert!(row(&l.k, 3) > row(&a.k, 3), "storey 4 asks more");
    for bad in [0.0, -1.0, f64::NAN] {
        let mut p = [1.0; N];
        p[5] = bad;
        let w = Weights {
            force_profile: p,
            ..flat
        };
        assert!(lqg::design(&dm, &DEFAULT_LAYOUT, &DEFAULT_SENSORS, &w, DEFAULT_DT).is_err());
    }
}

#[test]
fn invalid_profiles_and_ground_noise_are_refused() {
    let dm = model(4);
    let bad = [-1.0, f64::NAN, f64::INFINITY];
    let mut cases = Vec::new();
    for x in bad {
        let mut p = [1.0; N];
        p[7] = x;
        cases.push(Weights {
            accel_profile: p,
            ..Weights::default()
        });
        cases.push(Weights {
            drift_profile: p,
            ..Weights::default()
        });
        cases.push(Weights {
            ground_noise: x,
            ..Weights::default()
        });
    }
    // No weight at all is refused whatever the profile.
    cases.push(Weights {
        q_accel: 0.0,
        q_drift: 0.0,
        accel_profile: [2.0; N],
        ..Weights::default()
    });
    for w in &cases {
        let r = lqg::design(&dm, &DEFAULT_LAYOUT, &DEFAULT_SENSORS, w, DEFAULT_DT);
        assert!(r.is_err(), "accepted {w:?}");
    }
}

/// Sensors on floors 10 and 20 only (small estimator for the recursion).
fn two_sensors() -> [bool; N] {
    let mut mask = [false; N];
    mask[9] = true;
    mask[19] = true;
    mask
}

#[test]
fn ground_accelerometer_adds_one_measurement_and_solves_the_kalman_equation() {
    // With ρ_g > 0 the estimator has p + 1 inputs; its S solves the unreduced filter CARE
    // AS + SAᵀ − (SC_mᵀ + N_e)R̃_e⁻¹(C_mS + N_eᵀ) + γ_g EEᵀ = 0 with the ground row
    // (C = 0, D = 0, F = 1) and V = diag(1, …, 1, ρ_g), built here.
    let dm = model(6);
    let mask = DEFAULT_SENSORS;
    let p = n_sensors(&mask);
    let rho = 0.1;
    let w = Weights {
        ground_noise: rho,
        ..Weights::default()
    };
    let l = lqg::design(&dm, &DEFAULT_LAYOUT, &mask, &w, DEFAULT_DT).unwrap();
    assert_eq!(l.l.ncols(), p + 1);
    assert_eq!(l.gamma_y.ncols(), p + 1);
    let n = dm.order();
    let mut cm = DMatrix::zeros(p + 1, n);
    let mut fm = DMatrix::zeros(p + 1, 1);
    let floors = (0..N).filter(|&i| mask[i]);
    for (row, i) in floors.enumerate() {
        cm.row_mut(row).copy_from(&dm.ce.row(i));
        fm[(row, 0)] = dm.fe[(i, 0)];
    }
    fm[(p, 0)] = 1.0;
    let g = w.gamma_g;
    let mut v = DMatrix::identity(p + 1, p + 1);
    v[(p, p)] = rho;
    let re = &v + &fm * fm.transpose() * g;
    let rei = re.try_inverse().unwrap();
    let ne = &dm.e * fm.transpose() * g;
    let s = &l.estimator.x;
    let scn = s * cm.transpose() + &ne;
    let qe = &dm.e * dm.e.transpose() * g;
    let res = &dm.a * s + s * dm.a.transpose() - &scn * &rei * scn.transpose() + &qe;
    let rel = res.norm() / qe.norm();
    println!("ground-measured filter CARE residual {rel:.2e}");
    assert!(rel < 1e-8, "{rel}");
    assert!((&scn * &rei - &l.l).norm() <= 1e-9 * l.l.norm());
    assert!(l.estimator_abscissa < 0.0);
    // The regulator does not depend on the estimator's measurements.
    let plain = lqg::design(&dm, &DEFAULT_LAYOUT, &mask, &Weights::default(), DEFAULT_DT).unwrap();
    assert_eq!(plain.k, l.k);
    // Knowing ẍ_g better shrinks the estimation error: S ≤ S without the ground row.
    let diff = &plain.estimator.x - s;
    let eig = diff.symmetric_eigen().eigenvalues;
    let tol = 1e-9 * plain.estimator.x.norm();
    assert!(eig.iter().all(|&e| e > -tol), "{eig}");
    assert!(eig.max() > 1e-3 * plain.estimator.x.norm());
}

#[test]
fn a_very_noisy_ground_accelerometer_is_ignored() {
    // ρ_g → ∞: the ground row's gain vanishes and the floor gains tend to the thesis' filter.
    let dm = model(6);
    let p = n_sensors(&DEFAULT_SENSORS);
    let plain = lqg::design(
        &dm,
        &DEFAULT_LAYOUT,
        &DEFAULT_SENSORS,
        &Weights::default(),
        DEFAULT_DT,
    )
    .unwrap();
    let mut last = f64::INFINITY;
    for rho in [1e2, 1e4, 1e6] {
        let w = Weights {
            ground_noise: rho,
            ..Weights::default()
        };
        let l = lqg::design(&dm, &DEFAULT_LAYOUT, &DEFAULT_SENSORS, &w, DEFAULT_DT).unwrap();
        let floors = l.l.columns(0, p).into_owned();
        let rel = (&floors - &plain.l).norm() / plain.l.norm();
        let ground = l.l.column(p).norm() / plain.l.norm();
        println!("ρ_g = {rho:e}: floor gains off by {rel:.2e}, ground gain {ground:.2e}");
        assert!(rel < last);
        last = rel;
        if rho == 1e6 {
            assert!(rel < 1e-4 && ground < 1e-4, "{rel} {ground}");
        }
    }
}

#[test]
fn ground_measured_kalman_matches_a_long_discrete_riccati_recursion() {
    // As the recursion test of the thesis' filter (tests/design.rs), with the ground row:
    // x_{k+1} = Φx_k + w_k, y_k = C x_k + ν_k, Q_d = γEEᵀΔ, R_d = R̃_e/Δ, cross N_e.
    let dm = model(2);
    let mask = two_sensors();
    let rho = 0.5;
    let w = Weights {
        ground_noise: rho,
        ..Weights::default()
    };
    let l = lqg::design(&dm, &DEFAULT_LAYOUT, &mask, &w, DEFAULT_DT).unwrap();
    let mut cm = DMatrix::zeros(3, 4);
    let mut fm = DMatrix::zeros(3, 1);
    for (row, i) in [9usize, 19].into_iter().enumerate() {
        cm.row_mut(row).copy_from(&dm.ce.row(i));
        fm[(row, 0)] = dm.fe[(i, 0)];
    }
    fm[(2, 0)] = 1.0;
    let g = w.gamma_g;
    let v = DMatrix::from_diagonal(&nalgebra::DVector::from_vec(vec![1.0, 1.0, rho]));
    let re = v + &fm * fm.transpose() * g;
    let ne = &dm.e * fm.transpose() * g;
    let dt = 2e-4;
    let (phi, _) = zoh(&dm.a, &DMatrix::zeros(4, 1), dt);
    let qd = &dm.e * dm.e.transpose() * (g * dt);
    let rd = &re / dt;
    let mut p = DMatrix::<f64>::zeros(4, 4);
    let mut steps = 0;
    for _ in 0..400_000 {
        steps += 1;
        let s = &cm * &p * cm.transpose() + &rd;
        let kk = (&phi * &p * cm.transpose() + &ne) * s.try_inverse().unwrap();
        let next =
            &phi * &p * phi.transpose() + &qd - &kk * (&cm * &p * phi.transpose() + ne.transpose());
        let next = (&next + next.transpose()) * 0.5;
        let change = (&next - &p).norm() / next.norm().max(1e-300);
        p = next;
        if change < 1e-13 {
            break;
        }
    }
    let rel = (&p - &l.estimator.x).norm() / l.estimator.x.norm();
    println!("ground-measured S vs discrete recursion (Δ = {dt}, {steps} steps): {rel:.2e}");
    assert!(rel < 5e-3, "{rel}");
}

#[test]
fn design_file_and_cache_keep_the_new_options() {
    let dm = model(6);
    let w = Weights {
        ground_noise: 0.1,
        accel_profile: {
            let mut p = [1.0; N];
            p[19] = 3.0;
            p
        },
        force_profile: {
            let mut p = [1.0; N];
            p[1] = 4.0;
            p
        },
        ..Weights::default()
    };
    let g = compute_gains(&dm, &DEFAULT_LAYOUT, &DEFAULT_SENSORS, &w, DEFAULT_DT).unwrap();
    let dir = std::env::temp_dir().join(format!("controller-options-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("design.json");
    DesignFile::new(&dm, &building::Params::default(), Some(&g))
        .write(&path)
        .unwrap();
    let f = DesignFile::read(&path).unwrap();
    std::fs::remove_dir_all(&dir).ok();
    // The file's gains are used as they are (p + 1 columns of Γ_y), equal to the written ones.
    let same = f
        .gains_for(&DEFAULT_LAYOUT, &DEFAULT_SENSORS, &w, DEFAULT_DT)
        .unwrap();
    assert_eq!(same.weights, w);
    assert_eq!(same.gamma_y, g.gamma_y);
    assert_eq!(same.gamma_y.ncols(), n_sensors(&DEFAULT_SENSORS) + 1);
    // Other weights (no ground row): recomputed, p columns.
    let other = f
        .gains_for(
            &DEFAULT_LAYOUT,
            &DEFAULT_SENSORS,
            &Weights::default(),
            DEFAULT_DT,
        )
        .unwrap();
    assert_eq!(other.gamma_y.ncols(), n_sensors(&DEFAULT_SENSORS));
    // The cache tells designs apart by profile and ground noise.
    let base = default_gains(
        6,
        &DEFAULT_LAYOUT,
        &DEFAULT_SENSORS,
        &Weights::default(),
        DEFAULT_DT,
    )
    .unwrap();
    let prof = Weights {
        drift_profile: {
            let mut p = [1.0; N];
            p[0] = 2.0;
            p
        },
        ..Weights::default()
    };
    let with_prof = default_gains(6, &DEFAULT_LAYOUT, &DEFAULT_SENSORS, &prof, DEFAULT_DT).unwrap();
    let with_ground = default_gains(6, &DEFAULT_LAYOUT, &DEFAULT_SENSORS, &w, DEFAULT_DT).unwrap();
    assert_ne!(base.k, with_prof.k);
    assert_eq!(with_prof.weights, prof);
    let force = Weights {
        force_profile: {
            let mut p = [1.0; N];
            p[1] = 4.0;
            p
        },
        ..Weights::default()
    };
    let with_force =
        default_gains(6, &DEFAULT_LAYOUT, &DEFAULT_SENSORS, &force, DEFAULT_DT).unwrap();
    assert_ne!(base.k, with_force.k);
    assert_eq!(with_force.weights, force);
    assert_eq!(with_ground.weights, w);
    assert_eq!(with_ground.gamma_y.ncols(), n_sensors(&DEFAULT_SENSORS) + 1);
}

#[test]
fn the_runtime_feeds_the_ground_acceleration_to_a_ground_measuring_estimator() {
    // From x̂ = 0 with still floors (a = 0, no force) and a noise-free, unquantised sensor, one
    // sample gives x̂ = Γ_y[:, p] ẍ_g and f_des,i = −n_i (K x̂)_j; without the ground row ẍ_g
    // does not reach the estimate.
    let sensor = controller::sensors::SensorSpec {
        noise_rms: 0.0,
        bits: 0,
        ..Default::default()
    };
    let cfg = Config {
        law: Law::Active,
        sensor,
        ..Config::default()
    };
    let p = n_sensors(&DEFAULT_SENSORS);
    let ag = 1.5;
    let inp = Inputs {
        a: [0.0; N],
        ag,
        f_meas: [0.0; N],
        d: [0.0; N],
        dv: [0.0; N],
    };
    let dm = model(6);
    for (rho, moves) in [(0.1, true), (0.0, false)] {
        let w = Weights {
            ground_noise: rho,
            ..Weights::default()
        };
        let g = Arc::new(
            compute_gains(&dm, &DEFAULT_LAYOUT, &DEFAULT_SENSORS, &w, DEFAULT_DT).unwrap(),
        );
        let mut c = Controller::new(cfg.clone(), g.clone()).unwrap();
        c.sample_mut(&inp);
        let f = c.outputs().f_des;
        if moves {
            let xhat = g.gamma_y.column(p) * ag;
            let u = &g.k * xhat;
            for (j, &i) in g.storeys().iter().enumerate() {
                let want = -f64::from(g.n_dev[i]) * u[j];
                assert!(
                    (f[i] - want).abs() <= 1e-9 * want.abs().max(1.0),
                    "storey {}: {} vs {want}",
                    i + 1,
                    f[i]
                );
            }
            assert!(f.iter().any(|x| x.abs() > 1.0));
        } else {
            assert!(f.iter().all(|&x| x == 0.0), "{f:?}");
        }
    }
}
