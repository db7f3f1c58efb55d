//! The shear building against closed forms: damped free vibration of an SDOF, harmonic
//! steady state (amplitude and phase), 2DOF modes from the closed-form eigenproblem, a
//! stiffness step (frequency drop), and the independence from the communication step.
#![allow(clippy::needless_range_loop)]

mod common;
use common::*;
use shear_building::{Config, DamageEvent, Harmonic, Inputs, ShearBuilding, Storey, Target};
use std::f64::consts::PI;

#[test]
fn damped_sdof_free_vibration() {
    let (m, k, c): (f64, f64, f64) = (2.0, 800.0, 4.0);
    let w = (k / m).sqrt();
    let zeta = c / (2.0 * (k * m).sqrt());
    let wd = w * (1.0 - zeta * zeta).sqrt();
    let (x0, v0) = (0.05, -0.3);
    let b = ShearBuilding::new(Config::new(vec![Storey::linear(m, k, c)]), 0.0)
        .unwrap()
        .with_initial(&[x0], &[v0]);
    let h = 0.01;
    let out = run_from(b, h, 1000, |_| 0.0);
    let exact: Vec<f64> = (1..=1000)
        .map(|j| {
            let t = j as f64 * h;
            (-zeta * w * t).exp()
                * (x0 * (wd * t).cos() + (v0 + zeta * w * x0) / wd * (wd * t).sin())
        })
        .collect();
    let got: Vec<f64> = out.iter().map(|o| o.x[0]).collect();
    let e = rel_peak_error(&got, &exact);
    println!("free vibration: max error / peak = {e:.3e}");
    assert!(e < 1e-7, "{e}");
    // a = ẍ + ag = −(c ẋ + k x)/m
    for o in &out {
        assert!((o.a[0] + (c * o.v[0] + k * o.x[0]) / m).abs() < 1e-9);
    }
}

#[test]
fn harmonic_steady_state_amplitude_and_phase() {
    let (m, k, c): (f64, f64, f64) = (1.0, 4.0 * PI * PI, 0.2 * PI); // ω = 2π, ζ = 0.05
    let w = (k / m).sqrt();
    let zeta = c / (2.0 * (k * m).sqrt());
    for ratio in [0.5, 1.0, 1.7] {
        let om = ratio * w;
        let p0 = 3.0;
        let mut cfg = Config::new(vec![Storey::linear(m, k, c)]);
        cfg.harmonic = Some(Harmonic {
            floor: 1,
            amp: p0,
            omega: om,
        });
        let amp = p0 / k / ((1.0 - ratio * ratio).powi(2) + (2.0 * zeta * ratio).powi(2)).sqrt();
        let phase = (2.0 * zeta * ratio).atan2(1.0 - ratio * ratio);
        let h = 0.01;
        let out = run(cfg, h, 8000, |_| 0.0); // 80 s: e^{−ζω t} ≈ 1e-11
        let tail = &out[7000..];
        let exact: Vec<f64> = (7001..=8000)
            .map(|j| amp * (om * j as f64 * h - phase).sin())
            .collect();
        let got: Vec<f64> = tail.iter().map(|o| o.x[0]).collect();
        let e = rel_peak_error(&got, &exact);
        println!("harmonic r = {ratio}: amplitude {amp:.6e}, phase {phase:.4}, error/peak {e:.2e}");
        assert!(e < 1e-6, "ratio {ratio}: {e}");
    }
}

/// Closed-form eigenvalues of the undamped 2DOF shear building.
fn twodof_modes(m1: f64, m2: f64, k1: f64, k2: f64) -> [(f64, [f64; 2]); 2] {
    // det([k1+k2−λm1, −k2; −k2, k2−λm2]) = 0
    let a = m1 * m2;
    let b = -((k1 + k2) * m2 + k2 * m1);
    let cc = k1 * k2;
    let disc = (b * b - 4.0 * a * cc).sqrt();
    let l = [(-b - disc) / (2.0 * a), (-b + disc) / (2.0 * a)];
    l.map(|lam| (lam.sqrt(), [1.0, (k1 + k2 - lam * m1) / k2]))
}

#[test]
fn twodof_modal_frequencies() {
    let (m1, m2, k1, k2) = (1.0, 1.0, 12.0, 10.0); // thesis §5.3.2.2 without damping
    let modes = twodof_modes(m1, m2, k1, k2);
    println!(
        "2DOF closed form: f1 = {:.6} Hz, f2 = {:.6} Hz",
        modes[0].0 / (2.0 * PI),
        modes[1].0 / (2.0 * PI)
    );
    for (w, phi) in modes {
        let cfg = Config::new(vec![
            Storey::linear(m1, k1, 0.0),
            Storey::linear(m2, k2, 0.0),
        ]);
        let amp = 0.01;
        let b = ShearBuilding::new(cfg, 0.0)
            .unwrap()
            .with_initial(&[amp * phi[0], amp * phi[1]], &[0.0, 0.0]);
        let h = 0.01;
        let out = run_from(b, h, 2000, |_| 0.0);
        for i in 0..2 {
            let exact: Vec<f64> = (1..=2000)
                .map(|j| amp * phi[i] * (w * j as f64 * h).cos())
                .collect();
            let got: Vec<f64> = out.iter().map(|o| o.x[i]).collect();
            let e = rel_peak_error(&got, &exact);
            assert!(e < 1e-6, "mode ω = {w}, floor {}: {e}", i + 1);
        }
    }
}

/// Period from twice the mean spacing of the zero crossings of `x` in [t_a, t_b].
fn period(x: &[f64], h: f64, t_a: f64, t_b: f64) -> f64 {
    let mut ups = Vec::new();
    for j in 1..x.len() {
        let t = (j + 1) as f64 * h;
        if t > t_a && t < t_b && (x[j - 1] < 0.0) != (x[j] < 0.0) {
            ups.push(t - h * x[j] / (x[j] - x[j - 1]));
        }
    }
    2.0 * (ups[ups.len() - 1] - ups[0]) / (ups.len() - 1) as f64
}

#[test]
fn stiffness_step_drops_the_frequency() {
    // SDOF: k → k/4 at t = 5 s (inside a communication step): ω halves; afterwards the
    // motion is the closed-form free vibration from the state at 5 s.
    let (m, k): (f64, f64) = (1.0, 100.0);
    let cfg = Config::new(vec![Storey::linear(m, k, 0.0)]).with_damage(DamageEvent {
        storey: 1,
        target: Target::Stiffness,
        t0: 5.004,
        t1: 5.004,
        value: k / 4.0,
    });
    let b = ShearBuilding::new(cfg, 0.0)
        .unwrap()
        .with_initial(&[0.01], &[0.0]);
    let h = 0.01;
    let out = run_from(b, h, 1000, |_| 0.0);
    let (w0, w1) = ((k / m).sqrt(), (k / 4.0 / m).sqrt());
    let ts = 5.004;
    let (xs, vs) = (0.01 * (w0 * ts).cos(), -0.01 * w0 * (w0 * ts).sin());
    let mut err: f64 = 0.0;
    for (j, o) in out.iter().enumerate() {
        let t = (j + 1) as f64 * h;
        let exact = if t < ts {
            0.01 * (w0 * t).cos()
        } else {
            xs * (w1 * (t - ts)).cos() + vs / w1 * (w1 * (t - ts)).sin()
        };
        err = err.max((o.x[0] - exact).abs());
        let k_now = if t < ts { k } else { k / 4.0 };
        assert_eq!(o.k[0], k_now);
    }
    assert!(err / 0.01 < 1e-6, "{err}");

    // 2DOF §5.4.3.2 case 1 (k2: 10 → 5 at 5 s) in free vibration from mode 1: the measured
    // first-mode period before and after equals the closed-form ones within 1 %.
    let cfg = (shear_building::preset(5).unwrap().build)();
    let cfg = Config {
        storeys: cfg
            .storeys
            .iter()
            .map(|s| Storey { c: 0.0, ..*s })
            .collect(),
        ..cfg
    };
    let phi = twodof_modes(1.0, 1.0, 12.0, 10.0)[0].1;
    let b = ShearBuilding::new(cfg, 0.0)
        .unwrap()
        .with_initial(&[0.01 * phi[0], 0.01 * phi[1]], &[0.0, 0.0]);
    let out = run_from(b, 0.005, 8000, |_| 0.0);
    let x2: Vec<f64> = out.iter().map(|o| o.x[1]).collect();
    let t_before = period(&x2, 0.005, 0.0, 5.0);
    let t_after_exact = 2.0 * PI / twodof_modes(1.0, 1.0, 12.0, 5.0)[0].0;
    let t_before_exact = 2.0 * PI / twodof_modes(1.0, 1.0, 12.0, 10.0)[0].0;
    // after the step the motion mixes both modes; project on mode 1 of the damaged system
    let phi_d = twodof_modes(1.0, 1.0, 12.0, 5.0)[0].1;
    let phi_d2 = twodof_modes(1.0, 1.0, 12.0, 5.0)[1].1;
    // the first-mode coordinate of the damaged system: x = a φ_d + b φ_d2, solve for a
    let q1: Vec<f64> = out
        .iter()
        .map(|o| {
            let det = phi_d[0] * phi_d2[1] - phi_d[1] * phi_d2[0];
            (o.x[0] * phi_d2[1] - o.x[1] * phi_d2[0]) / det
        })
        .collect();
    let t_after = period(&q1, 0.005, 5.5, 40.0);
    println!("2DOF T1 before {t_before:.5} (exact {t_before_exact:.5}), after {t_after:.5} (exact {t_after_exact:.5})");
    assert!((t_before / t_before_exact - 1.0).abs() < 0.01);
    assert!((t_after / t_after_exact - 1.0).abs() < 0.01);
    assert!(t_after > 1.1 * t_before);
}

#[test]
fn result_does_not_depend_on_the_communication_step() {
    // Built-in harmonic load (not held) and a ramp: h = 0.01 and h = 0.0025 agree to ~tol.
    let mut cfg = (shear_building::preset(7).unwrap().build)();
    cfg.damage.push(DamageEvent {
        storey: 2,
        target: Target::Stiffness,
        t0: 1.0,
        t1: 2.0,
        value: 3e5,
    });
    let a = run(cfg.clone(), 0.01, 300, |_| 0.0);
    let b = run(cfg, 0.0025, 1200, |_| 0.0);
    for i in 0..3 {
        let xa: Vec<f64> = a.iter().map(|o| o.x[i]).collect();
        let xb: Vec<f64> = b.iter().skip(3).step_by(4).map(|o| o.x[i]).collect();
        let e = rel_peak_error(&xa, &xb);
        assert!(e < 1e-6, "floor {}: {e}", i + 1);
    }
    // the ramp is visible in the scheduled stiffness output
    assert!((a[149].k[1] - (6.84e5 + (3e5 - 6.84e5) * 0.5)).abs() < 1e-6);
}

#[test]
fn direct_feedthrough_of_device_forces_and_loads() {
    let cfg = Config::new(vec![
        Storey::linear(2.0, 100.0, 1.0),
        Storey::linear(3.0, 100.0, 1.0),
    ]);
    let b = ShearBuilding::new(cfg, 0.0).unwrap();
    let mut u = Inputs::default();
    u.f[1] = 6.0; // storey 2 device: −6 on floor 2, +6 on floor 1
    u.p[0] = 4.0;
    u.ag = 1.0;
    let o = b.outputs(&u);
    assert_eq!(o.a[0], (4.0 + 6.0) / 2.0);
    assert_eq!(o.a[1], -6.0 / 3.0);
    assert_eq!(o.base_shear, 0.0);
    u.f[0] = 5.0;
    assert_eq!(b.outputs(&u).base_shear, 5.0);
}
