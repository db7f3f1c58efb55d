//! Where and when the active system's peak floor acceleration (J2) occurs, against the
//! uncontrolled building's, and what the actuators and the estimator do then.
//!
//! For each case: the uncontrolled peak (floor, time, value); the active system's peak read
//! at the step ends and just after the force jumps at the samples (reconstructed from the
//! lumped floor masses: `a_i(t_k⁺) = a_i(t_k⁻) + (Δf_{i+1} − Δf_i)/m_i`, checked against the
//! reference's own envelope); the force jump's share of the peak; the storeys whose
//! actuators sit at their capacity then; the peak of the accelerations low-passed at 10 Hz
//! (a second-order Butterworth, forward only) against the raw peak.
//!
//!     cargo run --release -p cosim-studies --example lqg_peak -- RECORDS CASES \
//!         [q qd r gamma modes [accel_profile drift_profile]]
use building::{Frame, Params};
use controller::Weights;
use cosim_studies::benchmark::systems::{Variant, ACTIVE};
use cosim_studies::benchmark::{select, ten_cases};
use cosim_studies::evaluation::NormaliserTable;
use cosim_studies::lqg_weights::Profile;
use cosim_studies::reference::{run_observed, Settings};
use std::path::{Path, PathBuf};

fn peak_of(a: &[Vec<f64>]) -> (usize, usize, f64) {
    let mut best = (0, 0, 0.0f64);
    for (i, f) in a.iter().enumerate() {
        for (n, x) in f.iter().enumerate() {
            if x.abs() > best.2 {
                best = (i, n, x.abs());
            }
        }
    }
    best
}

/// Second-order Butterworth low-pass (bilinear), forward only.
fn lowpass(x: &[f64], h: f64, fc: f64) -> Vec<f64> {
    let k = (std::f64::consts::PI * fc * h).tan();
    let q = std::f64::consts::SQRT_2;
    let norm = 1.0 / (1.0 + q * k + k * k);
    let (b0, b1, b2) = (k * k * norm, 2.0 * k * k * norm, k * k * norm);
    let (a1, a2) = (2.0 * (k * k - 1.0) * norm, (1.0 - q * k + k * k) * norm);
    let (mut x1, mut x2, mut y1, mut y2) = (0.0, 0.0, 0.0, 0.0);
    x.iter()
        .map(|&x0| {
            let y0 = b0 * x0 + b1 * x1 + b2 * x2 - a1 * y1 - a2 * y2;
            (x2, x1, y2, y1) = (x1, x0, y1, y0);
            y0
        })
        .collect()
}

fn main() -> Result<(), String> {
    let a: Vec<String> = std::env::args().collect();
    if a.len() < 3 {
        return Err(
            "usage: lqg_peak RECORDS CASES [q qd r gamma modes [accel_profile drift_profile]]"
                .into(),
        );
    }
    let records = PathBuf::from(&a[1]);
    let root = Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/.."));
    let mut s = Settings::new(0.005, 0.005, Some(records), root);
    if a.len() >= 8 {
        let p = |k: usize| a[k].parse::<f64>().map_err(|e| format!("{}: {e}", a[k]));
        s.design.weights = Weights {
            q_accel: p(3)?,
            q_drift: p(4)?,
            r_force: p(5)?,
            gamma_g: p(6)?,
            ..Weights::DEFAULT
        };
        s.design.n_modes = p(7)? as usize;
    }
    if a.len() >= 10 {
        s.design.weights.accel_profile = Profile::parse(&a[8])?.values;
        s.design.weights.drift_profile = Profile::parse(&a[9])?.values;
    }
    let table = NormaliserTable::read(&root.join("results/uncontrolled/normalisers.csv"))?;
    let frame = Frame::benchmark(Params::default());
    let m: Vec<f64> = frame.floor_dofs.iter().map(|&d| frame.mass[d]).collect();
    let cap: Vec<f64> = s.layout.iter().map(|&n| f64::from(n) * 1e6).collect();
    let h = s.h;
    for c in select(ten_cases(), &a[2])? {
        let n = table.get(&c.file, c.scale).ok_or("normaliser row")?;
        let (ru, au) = run_observed(Variant::Uncontrolled, &c, &s, &mut |_, _| {})?;
        let (fu, nu, pu) = peak_of(&au);
        // Per step end: forces, desired forces, estimated and true drifts.
        let (mut forces, mut fdes) = (Vec::new(), Vec::new());
        let (ra, aa) = run_observed(Variant::Controlled(ACTIVE), &c, &s, &mut |p, ctl| {
            forces.push(p.forces);
            if let Some(ctl) = ctl {
                fdes.push(ctl.outputs().f_des);
            }
        })?;
        // post-jump accelerations at the samples (h = T: every step end is a sample)
        let mut post = aa.clone();
        for k in 1..forces.len() {
            for i in 0..20 {
                let df = |j: usize| forces[k][j] - forces[k - 1][j];
                let up = if i + 1 < 20 { df(i + 1) } else { 0.0 };
                // forces[k] is in effect over step k (sampled at its start t_{k-1})
                post[i][k - 1] = aa[i][k - 1] + (up - df(i)) / m[i];
            }
        }
        let (fa, na, pa) = peak_of(&aa);
        let (fp, np, pp) = peak_of(&post);
        let env = ra.envelopes.accel.iter().fold(0.0f64, |x, &y| x.max(y));
        println!(
            "== {} (uncontrolled peak {:.3} m/s², normaliser {:.3})",
            c.id, pu, n.peak_accel
        );
        println!(
            "uncontrolled: floor {} t {:.3} s {:.3} m/s²; J2 check {:.3}",
            fu + 1,
            nu as f64 * h,
            pu,
            ru.responses.peak_accel / n.peak_accel
        );
        println!(
            "active, step ends: floor {} t {:.3} s {:.3} m/s² (J2 {:.3}); after jumps: floor {} t {:.3} s {:.3} m/s² (J2 {:.3}); reference envelope {:.3}",
            fa + 1,
            na as f64 * h,
            pa,
            pa / n.peak_accel,
            fp + 1,
            np as f64 * h,
            pp,
            pp / n.peak_accel,
            env
        );
        // the jump's share at the peak
        let jump = post[fp][np] - aa[fp][np];
        println!(
            "  at the peak: a(t-) {:.3}, jump {:+.3} m/s², accel of uncontrolled at same floor/time {:.3}",
            aa[fp][np], jump, au[fp][np]
        );
        // actuators at capacity around the peak (±50 ms)
        let lo = np.saturating_sub(10);
        let hi = (np + 10).min(forces.len() - 1);
        let mut sat = Vec::new();
        for i in 0..20 {
            if cap[i] > 0.0 {
                let fmax = (lo..=hi)
                    .map(|k| fdes[k][i].abs() / cap[i])
                    .fold(0.0, f64::max);
                if fmax >= 1.0 {
                    sat.push(format!("{}:{:.2}", i + 1, fmax));
                }
            }
        }
        println!("  storeys with |f_des|/capacity ≥ 1 within ±50 ms: {sat:?}");
        let mut over = 0usize;
        let mut tot = 0usize;
        for f in &fdes {
            for (fi, ci) in f.iter().zip(&cap) {
                if *ci > 0.0 {
                    tot += 1;
                    if fi.abs() > *ci {
                        over += 1;
                    }
                }
            }
        }
        println!(
            "  samples × storeys clipped over the record: {:.2} %",
            100.0 * over as f64 / tot as f64
        );
        // forces on the storeys at / below the peak floor at the peak time
        let fl = |k: usize| {
            (0..20)
                .filter(|&i| cap[i] > 0.0)
                .map(|i| format!("{}:{:+.0}", i + 1, forces[k][i] / 1e3))
                .collect::<Vec<_>>()
                .join(" ")
        };
        println!("  forces [kN] before the peak sample: {}", fl(np));
        println!(
            "  forces [kN] after the peak sample:  {}",
            fl((np + 1).min(forces.len() - 1))
        );
        // low-pass
        let lp: Vec<Vec<f64>> = post.iter().map(|x| lowpass(x, h, 10.0)).collect();
        let lpu: Vec<Vec<f64>> = au.iter().map(|x| lowpass(x, h, 10.0)).collect();
        let (fl_, nl, pl) = peak_of(&lp);
        let (_, _, plu) = peak_of(&lpu);
        println!(
            "  10 Hz low-passed: active peak floor {} t {:.3} s {:.3}; uncontrolled {:.3}; ratio {:.3}",
            fl_ + 1,
            nl as f64 * h,
            pl,
            plu,
            pl / plu
        );
        // peak per floor: active / uncontrolled
        let row: Vec<String> = (0..20)
            .map(|i| {
                let pa = post[i].iter().fold(0.0f64, |x, y| x.max(y.abs()));
                format!("{:.2}", pa / n.peak_accel)
            })
            .collect();
        println!("  per-floor peak / normaliser: {}", row.join(" "));
    }
    Ok(())
}
