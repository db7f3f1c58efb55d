//! The synthetic generator: reproducible by seed, exact PGA, envelope, and the Kanai–Tajimi
//! spectral shape (peak location and ratio to the theoretical PSD, Welch estimate).

use ground_motion::Synthetic;
use std::f64::consts::PI;

#[test]
fn seeded_and_scaled_to_the_pga() {
    let s = Synthetic::default();
    let a = s.generate().unwrap();
    let b = s.generate().unwrap();
    assert_eq!(a, b);
    let c = Synthetic { seed: 2, ..s }.generate().unwrap();
    assert_ne!(a.values, c.values);
    let diff = a
        .values
        .iter()
        .zip(&c.values)
        .filter(|(x, y)| x != y)
        .count();
    assert!(diff > a.values.len() / 2);
    assert!((a.pga() - s.pga).abs() < 1e-12 * s.pga);
    assert_eq!(a.times.len(), 4001);
    assert_eq!(a.at(s.duration + 1e-6), 0.0);
    let p2 = Synthetic { pga: 1.0, ..s }.generate().unwrap();
    assert!((p2.pga() - 1.0).abs() < 1e-12);
}

#[test]
fn envelope_is_respected() {
    let s = Synthetic::default();
    let a = s.generate().unwrap();
    let raw = s.filtered_noise(a.values.len());
    // a_k = f · e(t_k) · s_k with one factor f for the whole record
    let k_ref = 1000; // t = 5 s, in the plateau (e = 1)
    let fac = a.values[k_ref] / raw[k_ref];
    for (k, (v, r)) in a.values.iter().zip(&raw).enumerate() {
        let t = k as f64 * s.dt;
        assert!((v - fac * s.envelope(t) * r).abs() < 1e-12 * s.pga, "k {k}");
    }
    assert_eq!(a.values[0], 0.0);
    // RMS in windows follows the envelope: rise, plateau, decay
    let rms = |t0: f64, t1: f64| {
        let (i0, i1) = ((t0 / s.dt) as usize, (t1 / s.dt) as usize);
        (a.values[i0..i1].iter().map(|v| v * v).sum::<f64>() / (i1 - i0) as f64).sqrt()
    };
    let plateau = rms(s.t1, s.t2);
    assert!(rms(0.0, 0.5) < 0.15 * plateau);
    assert!(rms(17.0, 20.0) < 0.3 * plateau);
    assert!(rms(2.0, 6.0) / rms(6.0, 10.0) > 0.7 && rms(2.0, 6.0) / rms(6.0, 10.0) < 1.4);
    // all of it lies under the envelope times the peak of the stationary part
    let smax = raw.iter().fold(0.0f64, |m, v| m.max(v.abs())) * fac.abs();
    for (k, v) in a.values.iter().enumerate() {
        assert!(v.abs() <= s.envelope(k as f64 * s.dt) * smax * (1.0 + 1e-12));
    }
}

#[test]
fn power_spectrum_has_the_kanai_tajimi_shape() {
    // stationary: a long record, envelope = 1 throughout
    let s = Synthetic {
        zeta_g: 0.3,
        duration: 600.0,
        t1: 0.0,
        t2: 600.0,
        dt: 0.01,
        seed: 11,
        ..Synthetic::default()
    };
    let a = s.generate().unwrap().values;
    let seg = 1024;
    let nseg = a.len() / seg;
    let dw = 2.0 * PI / (seg as f64 * s.dt);
    let bins: Vec<usize> = (1..(3.0 * s.omega_g / dw) as usize).collect();
    let mut psd = vec![0.0; bins.len()];
    for j in 0..nseg {
        let x = &a[j * seg..(j + 1) * seg];
        for (b, &m) in bins.iter().enumerate() {
            let (mut re, mut im) = (0.0, 0.0);
            for (n, v) in x.iter().enumerate() {
                // Hann window
                let w = 0.5 - 0.5 * (2.0 * PI * n as f64 / seg as f64).cos();
                let ph = 2.0 * PI * (m * n) as f64 / seg as f64;
                re += w * v * ph.cos();
                im -= w * v * ph.sin();
            }
            psd[b] += (re * re + im * im) / nseg as f64;
        }
    }
    // 5-bin smoothing, then compare the normalised shapes
    let sm: Vec<f64> = (0..psd.len())
        .map(|i| {
            let lo = i.saturating_sub(2);
            let hi = (i + 2).min(psd.len() - 1);
            psd[lo..=hi].iter().sum::<f64>() / (hi - lo + 1) as f64
        })
        .collect();
    let w_of = |b: usize| bins[b] as f64 * dw;
    let i_peak = (0..sm.len())
        .max_by(|&i, &j| sm[i].total_cmp(&sm[j]))
        .unwrap();
    let theory_peak = (1..3000)
        .map(|k| k as f64 * 0.01)
        .max_by(|x, y| s.psd_shape(*x).total_cmp(&s.psd_shape(*y)))
        .unwrap();
    println!(
        "spectral peak {:.2} rad/s, theory {theory_peak:.2} (ω_g = {})",
        w_of(i_peak),
        s.omega_g
    );
    assert!((w_of(i_peak) / theory_peak - 1.0).abs() < 0.1);
    // shape: ratio to the theory, normalised over the band, within ±30 %
    let band: Vec<usize> = (0..sm.len())
        .filter(|&b| w_of(b) > 0.3 * s.omega_g && w_of(b) < 2.5 * s.omega_g)
        .collect();
    let norm = band.iter().map(|&b| sm[b]).sum::<f64>()
        / band.iter().map(|&b| s.psd_shape(w_of(b))).sum::<f64>();
    let mut worst: f64 = 0.0;
    for &b in &band {
        let r = sm[b] / (norm * s.psd_shape(w_of(b)));
        worst = worst.max((r - 1.0).abs());
    }
    println!(
        "worst PSD shape deviation in [0.3, 2.5] ω_g: {:.1} %",
        100.0 * worst
    );
    assert!(worst < 0.3, "{worst}");
}
