//! How the peak floor acceleration J2 is read, from the reference's accelerations
//! (`cosim accuracy diagnose`):
//!
//! - J2 read every integration step against J2 read at a fixed output rate (every m-th
//!   sample, for each of the m offsets: the spread is what the choice of sampling instants
//!   alone does to the criterion);
//! - the RMS floor acceleration (J5's numerator, the largest over the floors of
//!   `sqrt(mean_k a_k²)`) read every step and every m-th sample in the same way: whether a
//!   coarse step's J5 error is in the signal's sampling or in the solution itself (also
//!   read at offset 0 alone, the instants t0 + k·r where a run at step r reads);
//! - the share of the signal energy above 20 Hz, `Σ_{f > 20 Hz} |A(f)|² / Σ_f |A(f)|²`
//!   (one-sided periodogram of the zero-padded record, radix-2 FFT), for the roof and for
//!   the floor where the peak occurs.

use super::study::Table;
use super::{run_with_accelerations, Settings};
use crate::benchmark::systems::Variant;
use crate::benchmark::Case;

/// In-place radix-2 complex FFT of (re, im), length a power of two.
fn fft(re: &mut [f64], im: &mut [f64]) {
    let n = re.len();
    let mut j = 0;
    for i in 1..n {
        let mut bit = n >> 1;
        while j & bit != 0 {
            j ^= bit;
            bit >>= 1;
        }
        j |= bit;
        if i < j {
            re.swap(i, j);
            im.swap(i, j);
        }
    }
    let mut len = 2;
    while len <= n {
        let ang = -2.0 * std::f64::consts::PI / len as f64;
        for start in (0..n).step_by(len) {
            for k in 0..len / 2 {
                let (c, s) = ((ang * k as f64).cos(), (ang * k as f64).sin());
                let (a, b) = (start + k, start + k + len / 2);
                let (xr, xi) = (re[b] * c - im[b] * s, re[b] * s + im[b] * c);
                re[b] = re[a] - xr;
                im[b] = im[a] - xi;
                re[a] += xr;
                im[a] += xi;
            }
        }
        len <<= 1;
    }
}

/// Share of the energy of `x` (sample interval h) above `f_cut` Hz.
pub fn energy_above(x: &[f64], h: f64, f_cut: f64) -> f64 {
    let n = x.len().next_power_of_two();
    let mut re = x.to_vec();
    re.resize(n, 0.0);
    let mut im = vec![0.0; n];
    fft(&mut re, &mut im);
    let (mut hi, mut all) = (0.0, 0.0);
    for k in 0..=n / 2 {
        let p = re[k] * re[k] + im[k] * im[k];
        all += p;
        if k as f64 / (n as f64 * h) > f_cut {
            hi += p;
        }
    }
    if all > 0.0 {
        hi / all
    } else {
        0.0
    }
}

fn peak_every(a: &[Vec<f64>], m: usize, offset: usize) -> f64 {
    a.iter()
        .flat_map(|f| f.iter().skip(offset).step_by(m))
        .fold(0.0f64, |p, x| p.max(x.abs()))
}

/// max over the floors of the RMS of every m-th sample from `offset`.
fn rms_every(a: &[Vec<f64>], m: usize, offset: usize) -> f64 {
    a.iter()
        .map(|f| {
            let (sum, n) = f
                .iter()
                .skip(offset)
                .step_by(m)
                .fold((0.0, 0usize), |(s, n), x| (s + x * x, n + 1));
            if n == 0 {
                0.0
            } else {
                (sum / n as f64).sqrt()
            }
        })
        .fold(0.0f64, f64::max)
}

/// Minimum and maximum of `f(offset)` over the offsets 0…m − 1.
fn over_offsets(m: usize, f: impl Fn(usize) -> f64) -> (f64, f64) {
    (0..m)
        .map(f)
        .fold((f64::INFINITY, 0.0f64), |(l, u), x| (l.min(x), u.max(x)))
}

/// One row per system and case: J2's and J5's numerators (raw, m/s²) read every step and at
/// the output steps `rates` (min–max over the offsets), and the energy shares above 20 Hz.
pub fn diagnose(
    systems: &[Variant],
    cases: &[Case],
    s: &Settings,
    rates: &[f64],
) -> Result<Table, String> {
    let mut header: Vec<String> = ["system", "case", "h_s", "peak_accel_every_step"]
        .iter()
        .map(|x| x.to_string())
        .collect();
    for r in rates {
        header.push(format!("peak_accel_every_{r}s_min"));
        header.push(format!("peak_accel_every_{r}s_max"));
    }
    header.push("rms_accel_every_step".into());
    for r in rates {
        header.push(format!("rms_accel_every_{r}s_min"));
        header.push(format!("rms_accel_every_{r}s_max"));
        header.push(format!("rms_accel_every_{r}s_at_t0"));
    }
    header.extend([
        "roof_energy_above_20Hz_pct".into(),
        "peak_floor".into(),
        "peak_floor_energy_above_20Hz_pct".into(),
    ]);
    let mut tab = Table {
        header,
        rows: Vec::new(),
    };
    for &v in systems {
        for case in cases {
            let (_, a) = run_with_accelerations(v, case, s)?;
            let full = peak_every(&a, 1, 0);
            let mut row = vec![
                v.name().to_string(),
                case.id.clone(),
                s.h.to_string(),
                format!("{full:.3}"),
            ];
            let every = |r: f64| ((r / s.h).round() as usize).max(1);
            for &r in rates {
                let (lo, hi) = over_offsets(every(r), |o| peak_every(&a, every(r), o));
                row.push(format!("{lo:.3}"));
                row.push(format!("{hi:.3}"));
            }
            row.push(format!("{:.4}", rms_every(&a, 1, 0)));
            for &r in rates {
                let (lo, hi) = over_offsets(every(r), |o| rms_every(&a, every(r), o));
                row.push(format!("{lo:.4}"));
                row.push(format!("{hi:.4}"));
                // the instants t0 + k r: where a run at step r (and the controller, sampling
                // at its control step) reads
                row.push(format!("{:.4}", rms_every(&a, every(r), 0)));
            }
            let floor = (0..a.len())
                .max_by(|&i, &j| {
                    peak_every(&a[i..=i], 1, 0).total_cmp(&peak_every(&a[j..=j], 1, 0))
                })
                .unwrap_or(19);
            row.push(format!("{:.2}", 100.0 * energy_above(&a[19], s.h, 20.0)));
            row.push((floor + 1).to_string());
            row.push(format!("{:.2}", 100.0 * energy_above(&a[floor], s.h, 20.0)));
            tab.rows.push(row);
        }
    }
    Ok(tab)
}

/// The frame's undamped modes (the reference's frame, default parameters): one row per mode
/// of the massive DOFs (the rotational DOFs carry no mass and are condensed statically), with
/// its kind, lateral share of the kinetic energy and the Rayleigh damping ratio
/// ζ(ω) = α/(2ω) + βω/2 of the frame's C = αM + βK₀.
pub fn frame_modes() -> Table {
    let frame = building::Frame::benchmark(building::Params::default());
    let modes = building::modal::modes(&frame);
    let (i, j) = frame.params.damping_modes;
    let (alpha, beta) = building::modal::rayleigh(
        frame.params.damping_ratio,
        modes[i - 1].omega,
        modes[j - 1].omega,
    );
    let mut tab = Table {
        header: ["mode", "f_Hz", "kind", "lateral_share", "rayleigh_zeta"]
            .iter()
            .map(|x| x.to_string())
            .collect(),
        rows: Vec::new(),
    };
    for (k, m) in modes.iter().enumerate() {
        let w = m.omega;
        tab.rows.push(vec![
            (k + 1).to_string(),
            format!("{:.3}", m.frequency_hz()),
            match m.kind {
                building::modal::ModeKind::Lateral => "lateral".into(),
                building::modal::ModeKind::Vertical => "vertical".into(),
            },
            format!("{:.3}", m.lateral_share),
            format!("{:.4}", alpha / (2.0 * w) + beta * w / 2.0),
        ]);
    }
    tab
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A sine sampled at 64 points per period has RMS 1/√2 read every sample and every 4th
    /// sample at any offset; a spike on one sample is seen by the offset that holds it.
    #[test]
    fn rms_and_peak_read_every_m_th_sample() {
        let x: Vec<f64> = (0..6400)
            .map(|k| (2.0 * std::f64::consts::PI * k as f64 / 64.0).sin())
            .collect();
        let a = vec![x.clone(), x.iter().map(|v| 0.5 * v).collect()];
        let r = std::f64::consts::FRAC_1_SQRT_2;
        assert!((rms_every(&a, 1, 0) - r).abs() < 1e-12);
        let (lo, hi) = over_offsets(4, |o| rms_every(&a, 4, o));
        assert!(
            (lo - r).abs() < 1e-12 && (hi - r).abs() < 1e-12,
            "{lo} {hi}"
        );
        let mut spiky = a.clone();
        spiky[1][401] = 9.0;
        let (lo, hi) = over_offsets(4, |o| peak_every(&spiky, 4, o));
        assert_eq!(hi, 9.0);
        assert!(
            lo <= 1.0,
            "the offsets without the spike see the sine: {lo}"
        );
    }

    /// A 5 Hz plus a 40 Hz sine of equal amplitude: half the energy above 20 Hz.
    #[test]
    fn energy_share_of_two_sines() {
        let h = 0.001;
        let x: Vec<f64> = (0..4096)
            .map(|k| {
                let t = k as f64 * h;
                (2.0 * std::f64::consts::PI * 5.0 * t).sin()
                    + (2.0 * std::f64::consts::PI * 40.0 * t).sin()
            })
            .collect();
        let e = energy_above(&x, h, 20.0);
        assert!((e - 0.5).abs() < 0.02, "{e}");
        assert!(energy_above(&x[..2048], h, 60.0) < 0.01);
    }
}
