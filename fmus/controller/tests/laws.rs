//! Each voltage law against its equation on hand-made inputs, and the sensor model.

use controller::laws::{self, Law};
use controller::sensors::{Rng, SensorSpec};

const V: f64 = 10.0;

#[test]
fn coc_4_19() {
    // v = V_max when (f_c − f)·f > 0, else 0.
    assert_eq!(laws::coc(V, 500.0, 200.0), V); // |f_c| > |f|, same sign
    assert_eq!(laws::coc(V, -500.0, -200.0), V);
    assert_eq!(laws::coc(V, 100.0, 200.0), 0.0); // |f_c| < |f|
    assert_eq!(laws::coc(V, -100.0, 200.0), 0.0); // opposite sign
    assert_eq!(laws::coc(V, 100.0, 0.0), 0.0); // H(0) = 0
}

#[test]
fn mcoc_4_20_4_21() {
    let fmax = 1000.0;
    assert_eq!(laws::mcoc(V, fmax, 500.0, 200.0), 5.0); // μ|f_c| = 10/1000 · 500
    assert_eq!(laws::mcoc(V, fmax, -250.0, -100.0), 2.5);
    assert_eq!(laws::mcoc(V, fmax, 1500.0, 200.0), V); // f_c > f_max
    assert_eq!(laws::mcoc(V, fmax, 100.0, 200.0), 0.0);
    assert_eq!(laws::mcoc(V, fmax, -500.0, 200.0), 0.0);
}

#[test]
fn maxmin_4_41() {
    assert_eq!(laws::maxmin(V, 900.0, 100.0, 800.0), V);
    assert_eq!(laws::maxmin(V, -450.0, 100.0, 800.0), 5.0); // (450−100)/(800−100)
    assert_eq!(laws::maxmin(V, 50.0, -100.0, 800.0), 0.0);
}

#[test]
fn lyapunov_4_7_and_dissipative_4_10_4_13() {
    // v = V_max H(s f), s = −x̂ᵀ P B_i.
    assert_eq!(laws::lyapunov(V, 2.0, 3.0), V);
    assert_eq!(laws::lyapunov(V, -2.0, 3.0), 0.0);
    // v = V_max H(w f): dissipating (force with the velocity) → V_max.
    assert_eq!(laws::dissipative(V, 0.1, 1e5), V);
    assert_eq!(laws::dissipative(V, -0.1, 1e5), 0.0);
    assert_eq!(laws::dissipative(V, -0.1, -1e5), V);
}

#[test]
fn mhf_4_17() {
    // f_n = g_n |P[Δ]|; v = V_max H(f_n − |f|).
    assert_eq!(laws::mhf(V, 1e7, -0.02, 1e5), V); // f_n = 2e5 > 1e5
    assert_eq!(laws::mhf(V, 1e7, 0.005, -1e5), 0.0); // f_n = 5e4 < 1e5
}

#[test]
fn signum_4_22_4_23() {
    // N = 6, K = −0.1: thresholds f, 0.9f, …, 0.5f.
    let (n, k) = (6, -0.1);
    assert_eq!(laws::signum1(V, n, k, 1000.0, 100.0), V); // f_c ≫ f
    assert_eq!(laws::signum1(V, n, k, 10.0, 100.0), 0.0); // f_c ≪ f
                                                          // f_c = 0.75 f: j = 0…2 (1, 0.9, 0.8) negative, j = 3…5 (0.7, 0.6, 0.5) positive → 3/6.
    assert!((laws::signum1(V, n, k, 75.0, 100.0) - 5.0).abs() < 1e-12);
    assert!((laws::signum1(V, n, k, -75.0, -100.0) - 5.0).abs() < 1e-12);
    // v_Sign2: at V_max with a decreasing force magnitude → 0.
    assert_eq!(laws::signum(V, n, k, 1000.0, 100.0, -50.0), 0.0);
    assert_eq!(laws::signum(V, n, k, 1000.0, 100.0, 50.0), V);
    assert!((laws::signum(V, n, k, 75.0, 100.0, -50.0) - 5.0).abs() < 1e-12);
}

#[test]
fn active_clips_and_codes_round_trip() {
    assert_eq!(laws::active(3e6, 2e6), 2e6);
    assert_eq!(laws::active(-3e6, 2e6), -2e6);
    assert_eq!(laws::active(1e5, 2e6), 1e5);
    for l in Law::ALL {
        assert_eq!(Law::from_code(l as i32), Some(l));
        assert_eq!(Law::from_name(l.name()), Some(l));
    }
    assert_eq!(Law::from_code(12), None);
}

#[test]
fn active_scale_brings_the_most_loaded_storey_to_capacity() {
    // capacities 2e6 (2 devices), 1e6, none; demands 3e6 (1.5×), 1.2e6 (1.2×), 9e9 (no device)
    let f = [3e6, -1.2e6, 9e9];
    let n = [2, 1, 0];
    let s = laws::active_scale(&f, &n, 1e6);
    assert!((s - 2.0 / 3.0).abs() < 1e-15, "{s}");
    let scaled: Vec<f64> = f[..2]
        .iter()
        .zip(&n)
        .map(|(f, &k)| laws::active(s * f, f64::from(k) * 1e6))
        .collect();
    assert!((scaled[0] - 2e6).abs() < 1e-6, "{scaled:?}");
    assert!((scaled[1] + 0.8e6).abs() < 1e-6, "ratio kept: {scaled:?}");
    // nothing over capacity (or no devices at all): 1
    assert_eq!(laws::active_scale(&[1e6, -5e5], &[1, 1], 1e6), 1.0);
    assert_eq!(laws::active_scale(&[1e9], &[0], 1e6), 1.0);
}

#[test]
fn sensor_noise_rms_and_quantisation() {
    let s = SensorSpec::default();
    let mut rng = Rng::new(7);
    let n = 20_000;
    let e: Vec<f64> = (0..n).map(|_| s.measure(1.0, &mut rng) - 1.0).collect();
    let mean = e.iter().sum::<f64>() / n as f64;
    let rms = (e.iter().map(|x| x * x).sum::<f64>() / n as f64).sqrt();
    let want = 0.03 / s.sensitivity;
    assert!(mean.abs() < 1e-3, "{mean}");
    assert!((rms / want - 1.0).abs() < 0.03, "rms {rms} vs {want}");
    // Noise-free: readings are multiples of the A/D step, within half a step.
    let q = SensorSpec {
        noise_rms: 0.0,
        ..s
    };
    let lsb = q.lsb() / q.sensitivity;
    let r = q.measure(1.234, &mut rng);
    assert!((r - 1.234).abs() <= 0.5 * lsb + 1e-15);
    assert!(((r / lsb) - (r / lsb).round()).abs() < 1e-9);
    // Full scale ±10 V = ±1 g.
    assert!((q.measure(50.0, &mut rng) - 9.80665).abs() <= lsb);
    // Seeded: same seed, same readings.
    let (mut a, mut b) = (Rng::new(3), Rng::new(3));
    assert_eq!(s.measure(0.5, &mut a), s.measure(0.5, &mut b));
}
