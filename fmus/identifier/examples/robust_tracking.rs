//! Damage tracking when the excitation fades: the thesis's AMFF-RLS against the
//! excitation-aware update on the 2DOF and 3DOF damage cases, seeds 1–N (default 20), noise
//! 1, 3, 5 %; the four Kalman filters (thesis tuning) and their excitation-aware parameter
//! noise on the 2DOF cases; the UKF with the excitation-aware update through the online
//! identifier the FMU runs (its tuning, `studies::alarm::settings`) on all three cases, also
//! with every damage event moved 5 s and 10 s later (the update must not depend on when the
//! damage falls).
//! Writes `results/identification/robust/` (`runs.csv` per run, `summary.csv`/`.md`).
//! `SEEDS=n` runs seeds 1–n. `--rls`: only the AMFF-RLS rows (both updates, the
//! excitation-aware one also with the damages 5 s and 10 s later), written to
//! `results/identification/robust/rls_summary.*` and `rls_runs.csv`, with variants of the
//! excitation-aware update: the bias compensation of module `bias`, the regressors' filter
//! corner three times the case's, and both.

mod common;

use identifier::online::Algorithm;
use identifier::studies::alarm;
use identifier::studies::kalman::{self, Kf, TWODOF_X0_NEAR};
use identifier::studies::robust::{amff, amff_variant, coverage, score, Case, Score, Variant};

fn main() {
    let rec = common::el_centro();
    let n_seeds: u64 = std::env::var("SEEDS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(20);
    let rls_only = std::env::args().any(|a| a == "--rls");
    let dir = common::out_dir("robust");
    let mut runs = common::Table::new(&[
        "case",
        "estimator",
        "noise",
        "seed",
        "track_s",
        "worst_after",
        "false_drops",
        "cover_2sd",
    ]);
    let mut sum = common::Table::new(&[
        "case",
        "estimator",
        "noise",
        "drops tracked ≤ 3 s",
        "median / max tracking time",
        "median / max worst error after tracking",
        "runs with no false drop",
        "false drops (total)",
        "runs meeting all three targets",
        "median share of samples within 2 sd",
    ]);
    for case in Case::ALL {
        let s = case.plant(Some(&rec)).expect("plant");
        let nk = case.masses().len();
        let s_online = alarm::plant(case, true, Some(&rec)).expect("plant");
        let shifted: Vec<_> = SHIFTS
            .iter()
            .map(|&d| alarm::plant_shifted(case, d, Some(&rec)).expect("plant"))
            .collect();
        let mut ests: Vec<(&str, Est)> = vec![
            ("AMFF-RLS", Est::Amff(false, 0)),
            ("AMFF-RLS excitation-aware", Est::Amff(true, 0)),
            (
                "AMFF-RLS excitation-aware, damage 5 s later",
                Est::Amff(true, 1),
            ),
            (
                "AMFF-RLS excitation-aware, damage 10 s later",
                Est::Amff(true, 2),
            ),
        ];
        let bc = |corner: f64| Variant {
            compensated: true,
            corner,
        };
        let wide = Variant {
            compensated: false,
            corner: 3.0,
        };
        let variants = [
            (
                "AMFF-RLS excitation-aware, bias-compensated",
                Est::Variant(bc(1.0), 0),
            ),
            (
                "AMFF-RLS excitation-aware, corner ×3",
                Est::Variant(wide, 0),
            ),
            (
                "AMFF-RLS excitation-aware, bias-compensated, corner ×3",
                Est::Variant(bc(3.0), 0),
            ),
            (
                "AMFF-RLS excitation-aware, bias-compensated, corner ×3, damage 5 s later",
                Est::Variant(bc(3.0), 1),
            ),
            (
                "AMFF-RLS excitation-aware, bias-compensated, corner ×3, damage 10 s later",
                Est::Variant(bc(3.0), 2),
            ),
        ];
        if rls_only {
            ests.extend(variants);
        }
        if rls_only {
        } else if case != Case::ThreeDof {
            for kf in Kf::ALL {
                ests.push((kf.name(), Est::Kalman(kf, false)));
                ests.push((kf_robust_name(kf), Est::Kalman(kf, true)));
            }
        }
        if !rls_only {
            ests.push(("UKF excitation-aware, online", Est::Online(0)));
            ests.push((
                "UKF excitation-aware, online, damage 5 s later",
                Est::Online(1),
            ));
            ests.push((
                "UKF excitation-aware, online, damage 10 s later",
                Est::Online(2),
            ));
        }
        for noise in [0.01, 0.03, 0.05] {
            for (name, est) in &ests {
                let mut sc: Vec<Score> = Vec::new();
                let mut cov: Vec<f64> = Vec::new();
                for seed in 1..=n_seeds {
                    let h = match *est {
                        Est::Amff(robust, j) => {
                            let pl = if j == 0 { &s } else { &shifted[j - 1] };
                            amff(pl, case, robust, noise, seed).expect("amff")
                        }
                        Est::Variant(v, j) => {
                            let pl = if j == 0 { &s } else { &shifted[j - 1] };
                            amff_variant(pl, case, v, noise, seed).expect("amff")
                        }
                        Est::Kalman(k, robust) => {
                            kalman::twodof_robust(&s, k, noise, &TWODOF_X0_NEAR, seed, robust)
                                .expect("kf")
                        }
                        Est::Online(j) => {
                            let f = alarm::Fault::None;
                            let pl = if j == 0 { &s_online } else { &shifted[j - 1] };
                            alarm::run(pl, case, Algorithm::Ukf, noise, seed, f)
                                .expect("online")
                                .h
                        }
                    };
                    let r = score(&h, nk);
                    let c = if matches!(est, Est::Amff(..) | Est::Variant(..)) {
                        coverage(&h, nk, 2.0, 2.0)
                    } else {
                        f64::NAN
                    };
                    runs.row(vec![
                        case.name().into(),
                        name.to_string(),
                        format!("{noise}"),
                        seed.to_string(),
                        r.track.map_or("never".into(), |t| format!("{t:.2}")),
                        format!("{:.4}", r.worst_after),
                        r.false_drops.to_string(),
                        format!("{c:.3}"),
                    ]);
                    sc.push(r);
                    cov.push(c);
                }
                let n = sc.len();
                let tracked = sc
                    .iter()
                    .filter(|r| r.track.is_some_and(|t| t <= 3.0))
                    .count();
                let tt: Vec<f64> = sc
                    .iter()
                    .map(|r| r.track.unwrap_or(f64::INFINITY))
                    .collect();
                let wa: Vec<f64> = sc
                    .iter()
                    .map(|r| {
                        if r.worst_after.is_nan() {
                            f64::INFINITY
                        } else {
                            r.worst_after
                        }
                    })
                    .collect();
                let nofalse = sc.iter().filter(|r| r.false_drops == 0).count();
                let total: usize = sc.iter().map(|r| r.false_drops).sum();
                let all = sc
                    .iter()
                    .filter(|r| {
                        r.track.is_some_and(|t| t <= 3.0)
                            && r.worst_after <= 0.10
                            && r.false_drops == 0
                    })
                    .count();
                let fmt_t = |v: f64| {
                    if v.is_finite() {
                        format!("{v:.2} s")
                    } else {
                        "never".into()
                    }
                };
                let fmt_e = |v: f64| {
                    if v.is_finite() {
                        format!("{:.1} %", 100.0 * v)
                    } else {
                        "–".into()
                    }
                };
                sum.row(vec![
                    case.name().into(),
                    name.to_string(),
                    format!("{:.0} %", 100.0 * noise),
                    format!("{tracked}/{n}"),
                    format!("{} / {}", fmt_t(median(&tt)), fmt_t(max(&tt))),
                    format!("{} / {}", fmt_e(median(&wa)), fmt_e(max(&wa))),
                    format!("{nofalse}/{n}"),
                    total.to_string(),
                    format!("{all}/{n}"),
                    if matches!(est, Est::Amff(..) | Est::Variant(..)) {
                        format!("{:.2}", median(&cov))
                    } else {
                        "–".into()
                    },
                ]);
            }
        }
    }
    let prefix = if rls_only { "rls_" } else { "" };
    runs.write(&dir, &format!("{prefix}runs"), "");
    sum.write(
        &dir,
        &format!("{prefix}summary"),
        &format!(
            "Seeds 1–{n_seeds} per row. Targets: a real stiffness drop tracked within 10 % in ≤ 3 s; \
             after that every stiffness within 10 % of the truth to the end; no false drop \
             larger than 10 %. Scores as defined in the `robust` study module."
        ),
    );
}

/// Which estimator a row runs.
#[derive(Clone, Copy)]
enum Est {
    /// AMFF-RLS, excitation-aware or not, with the chapter-5 damage times (0) or all damage
    /// events moved by `SHIFTS[j − 1]`.
    Amff(bool, usize),
    /// The excitation-aware AMFF-RLS in a variant (bias compensation, filter corner), damage
    /// times as [`Est::Amff`].
    Variant(Variant, usize),
    /// A Kalman filter of the 2DOF study (thesis tuning), excitation-aware or not.
    Kalman(Kf, bool),
    /// The UKF with the excitation-aware update through the online identifier: the
    /// chapter-5 damage times (0) or all damage events moved by `SHIFTS[j − 1]`.
    Online(usize),
}

/// Damage-time shifts of the extra rows \[s\].
const SHIFTS: [f64; 2] = [5.0, 10.0];

fn kf_robust_name(kf: Kf) -> &'static str {
    match kf {
        Kf::Ekf => "EKF excitation-aware",
        Kf::Iekf => "IEKF excitation-aware",
        Kf::Ukf => "UKF excitation-aware",
        Kf::Iukf => "IUKF excitation-aware",
    }
}

fn median(v: &[f64]) -> f64 {
    let mut s = v.to_vec();
    s.sort_by(f64::total_cmp);
    s[s.len() / 2]
}

fn max(v: &[f64]) -> f64 {
    v.iter().copied().fold(f64::NEG_INFINITY, f64::max)
}
