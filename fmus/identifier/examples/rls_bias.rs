//! The errors-in-variables bias of the AMFF-RLS regressors, measured (module `bias`):
//! 1. off-line least squares over 10–25 s (after the damage) on the regressors of the robust
//!    study (seed 1): noisy Φ, noiseless Φ (y still noisy), and bias-compensated with the
//!    expected noise moments; and the expected noise energy of the stiffness columns against
//!    the realised one (`Σ‖Φ − Φ⁰‖²`, k columns);
//! 2. the recursive excitation-aware update from 10 s to the end, seeds 1–5: mean and sd of
//!    every stiffness error, without and with the compensation, at the case's corner and at
//!    three times it;
//! 3. the robust study's targets (seeds 1–20, damage at the chapter-5 times, 5 s and 10 s
//!    later) for corners 1, 2, 3, 5, 8 and 12 times the case's, without and with the
//!    compensation.
//!
//! `cargo run --release -p identifier --example rls_bias -- --records DIR` → `rls_diagnostics/bias.*`

mod common;

use common::{out_dir, Table};
use identifier::bias::Compensation;
use identifier::regress::ShearRegressor;
use identifier::studies::alarm::plant_shifted;
use identifier::studies::rls::{shear_data, shear_data_clean_phi};
use identifier::studies::robust::{amff_variant, score, Case, Variant};
use identifier::study::rms;
use nalgebra::{DMatrix, DVector};

fn main() {
    let rec = common::el_centro();
    let dir = out_dir("rls_diagnostics");
    let (t0, t1) = (10.0, 25.0);
    let mut batch = Table::new(&[
        "case",
        "noise",
        "k errors, LS noisy Φ",
        "k errors, LS noiseless Φ",
        "k errors, bias-compensated LS",
        "noise energy expected / realised (k columns)",
    ]);
    let mut rec_t = Table::new(&[
        "case",
        "noise",
        "corner",
        "k errors after 10 s, not compensated (mean ± sd)",
        "k errors after 10 s, compensated (mean ± sd)",
    ]);
    for case in Case::ALL {
        let s = case.plant(Some(&rec)).expect("plant");
        let m = case.masses();
        let nk = m.len();
        let n = 2 * nk;
        let (_, _, fc) = case.start();
        let truth: Vec<f64> = (0..nk).map(|i| *s.k[i].last().expect("k")).collect();
        let pct = |v: &DVector<f64>| {
            (0..nk)
                .map(|i| format!("{:+.1} %", 100.0 * (v[i] - truth[i]) / truth[i]))
                .collect::<Vec<_>>()
                .join(", ")
        };
        for noise in [0.01, 0.03, 0.05] {
            let d = shear_data(&s, &m, None, noise, 1, fc);
            let dc = shear_data_clean_phi(&s, &m, None, noise, 1, fc);
            let reg = ShearRegressor::new(m.clone(), s.dt, fc);
            let mut s2: Vec<f64> = s.a.iter().map(|c| (noise * rms(c)).powi(2)).collect();
            s2.push((noise * rms(&s.ag)).powi(2));
            let mut comp = Compensation::new(reg.noise_structure(true), s2, s.dt, fc);
            let z = || (DMatrix::<f64>::zeros(n, n), DVector::<f64>::zeros(n));
            let ((mut a, mut b), (mut ac, mut bc), (mut g, mut h)) = (z(), z(), z());
            let (mut expected, mut realised) = (0.0, 0.0);
            for k in 0..s.t.len() {
                let (gk, hk) = comp.step();
                if s.t[k] < t0 || s.t[k] > t1 {
                    continue;
                }
                a += d.phi[k].transpose() * &d.phi[k];
                b += d.phi[k].transpose() * &d.y[k];
                ac += dc.phi[k].transpose() * &dc.phi[k];
                bc += dc.phi[k].transpose() * &dc.y[k];
                let nn = (&d.phi[k] - &dc.phi[k]).columns(0, nk).into_owned();
                realised += nn.norm_squared();
                expected += (0..nk).map(|i| gk[(i, i)]).sum::<f64>();
                g += gk;
                h += hk;
            }
            let solve = |a: DMatrix<f64>, b: DVector<f64>| a.lu().solve(&b).expect("regular");
            batch.row(vec![
                case.name().into(),
                format!("{:.0} %", 100.0 * noise),
                pct(&solve(a.clone(), b.clone())),
                pct(&solve(ac, bc)),
                pct(&solve(&a - &g, &b - &h)),
                format!("{:.2}", expected / realised),
            ]);
            for corner in [1.0, 3.0] {
                let stats = |compensated: bool| {
                    let (mut sum, mut sq, mut cnt) = (vec![0.0; nk], vec![0.0; nk], 0.0);
                    for seed in 1..=5 {
                        let v = Variant {
                            compensated,
                            corner,
                        };
                        let hs = amff_variant(&s, case, v, noise, seed).expect("amff");
                        for k in 0..hs.t.len() {
                            if hs.t[k] < 10.0 {
                                continue;
                            }
                            for j in 0..nk {
                                let i = hs.index(&format!("k{}", j + 1));
                                let e = (hs.est[i][k] - hs.truth[i][k]) / hs.truth[i][k];
                                sum[j] += e;
                                sq[j] += e * e;
                            }
                            cnt += 1.0;
                        }
                    }
                    (0..nk)
                        .map(|j| {
                            let mu = sum[j] / cnt;
                            let sd = (sq[j] / cnt - mu * mu).max(0.0).sqrt();
                            if mu.abs() > 1.0 || !mu.is_finite() {
                                "diverges (mean beyond ±100 %)".to_string()
                            } else {
                                format!("{:+.1} ± {:.1} %", 100.0 * mu, 100.0 * sd)
                            }
                        })
                        .collect::<Vec<_>>()
                        .join(", ")
                };
                rec_t.row(vec![
                    case.name().into(),
                    format!("{:.0} %", 100.0 * noise),
                    format!("{:.2} Hz", corner * fc),
                    stats(false),
                    stats(true),
                ]);
            }
        }
    }
    let corners = [1.0, 2.0, 3.0, 5.0, 8.0, 12.0];
    let mut head = vec!["case".to_string(), "damage".into(), "noise".into()];
    head.extend(corners.iter().map(|c| format!("corner ×{c}")));
    let head: Vec<&str> = head.iter().map(String::as_str).collect();
    let mut sweep = Table::new(&head);
    for case in Case::ALL {
        let nk = case.masses().len();
        for shift in [0.0, 5.0, 10.0] {
            let s = plant_shifted(case, shift, Some(&rec)).expect("plant");
            for noise in [0.01, 0.03, 0.05] {
                let mut row = vec![
                    case.name().to_string(),
                    if shift == 0.0 {
                        "chapter 5".into()
                    } else {
                        format!("{shift} s later")
                    },
                    format!("{:.0} %", 100.0 * noise),
                ];
                for &corner in &corners {
                    let mut cell = Vec::new();
                    for compensated in [false, true] {
                        let v = Variant {
                            compensated,
                            corner,
                        };
                        let (mut all, mut fd) = (0, 0);
                        for seed in 1..=20 {
                            let h = amff_variant(&s, case, v, noise, seed).expect("amff");
                            let r = score(&h, nk);
                            let ok = r.track.is_some_and(|t| t <= 3.0)
                                && r.worst_after <= 0.10
                                && r.false_drops == 0;
                            all += usize::from(ok);
                            fd += r.false_drops;
                        }
                        cell.push(format!("{all} ({fd})"));
                    }
                    row.push(format!("{} / {}", cell[0], cell[1]));
                }
                sweep.row(row);
            }
        }
    }
    sweep.write(
        &dir,
        "bias_corner_sweep",
        "The excitation-aware AMFF-RLS (robust study settings and targets), seeds 1–20: runs \
         meeting all three targets (false drops in 20 runs), without / with the bias \
         compensation, for the regressors' filter corner at 1–12 times the case's (2DOF: \
         0.05 Hz, 3DOF: 0.5 Hz).",
    );
    batch.write(
        &dir,
        "bias",
        "Off-line least squares over 10–25 s (after the damage) on the regressors of the robust \
         study, seed 1; errors of the stiffnesses against the truth after the damage. \
         'bias-compensated': the expected noise moments of module `bias` subtracted from both \
         sides of the normal equations. Last column: the expected noise energy of the stiffness \
         columns over the realised one.",
    );
    rec_t.write(
        &dir,
        "bias_recursive",
        "The excitation-aware AMFF-RLS (robust study settings), seeds 1–5: stiffness errors \
         from 10 s to the end (mean ± sd over samples and seeds), without and with the bias \
         compensation, at the case's corner of the regressors' filter and at three times it.",
    );
}
