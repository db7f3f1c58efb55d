//! The damage alarm on the chapter-5 damage cases (2DOF cases 1 and 2, 3DOF) and on their
//! undamaged variants: UKF and AMFF-RLS, both with the excitation-aware update, seeds 1–N
//! (default 10), noise 1, 3, 5 %, through the online identifier the FMU runs.
//! Writes `results/identification/alarm/` (`runs.csv`: one row per run and storey;
//! `summary.csv`/`.md`). `SEEDS=n` runs seeds 1–n.
//!
//! `cargo run --release -p identifier --example damage_alarm -- --records DIR`

mod common;

use identifier::online::Algorithm;
use identifier::studies::alarm::{early_alarms, plant, run, score, Fault, Outcome};
use identifier::studies::robust::Case;

fn main() {
    let rec = common::el_centro();
    let n_seeds: u64 = std::env::var("SEEDS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(10);
    let dir = common::out_dir("alarm");
    let thr = identifier::alarm::AlarmSettings::default().threshold;
    let mut runs = common::Table::new(&[
        "case",
        "variant",
        "estimator",
        "noise",
        "seed",
        "storey",
        "outcome",
        "delay_s",
        "false_alarm_time_s",
        "k_ref",
        "k_true_initial",
    ]);
    let mut sum = common::Table::new(&[
        "case",
        "variant",
        "estimator",
        "noise",
        "drops detected",
        "median / max delay",
        "missed",
        "false alarms (storeys)",
        "runs with a false alarm",
    ]);
    for case in Case::ALL {
        for damaged in [true, false] {
            let s = plant(case, damaged, Some(&rec)).expect("plant");
            let variant = if damaged { "damaged" } else { "undamaged" };
            for (alg, name) in [
                (Algorithm::Ukf, "UKF excitation-aware"),
                (Algorithm::Amff, "AMFF-RLS excitation-aware"),
            ] {
                for noise in [0.01, 0.03, 0.05] {
                    let (mut det, mut delays, mut missed, mut fa, mut fa_runs, mut drops) =
                        (0, Vec::new(), 0, 0, 0, 0);
                    for seed in 1..=n_seeds {
                        let r = run(&s, case, alg, noise, seed, Fault::None).expect("run");
                        let sc = score(&r, thr);
                        let early = early_alarms(&r, thr);
                        let kr = r.online.k_ref();
                        let mut run_fa = early;
                        for (i, o) in sc.iter().enumerate() {
                            let (out, delay, fat) = match o {
                                Outcome::Detected(d) => {
                                    det += 1;
                                    drops += 1;
                                    delays.push(*d);
                                    ("detected", format!("{d:.2}"), String::new())
                                }
                                Outcome::Missed => {
                                    missed += 1;
                                    drops += 1;
                                    ("missed", String::new(), String::new())
                                }
                                Outcome::Quiet => ("quiet", String::new(), String::new()),
                                Outcome::FalseAlarm(t) => {
                                    run_fa += 1;
                                    ("false alarm", String::new(), format!("{t:.2}"))
                                }
                            };
                            runs.row(vec![
                                case.name().into(),
                                variant.into(),
                                name.into(),
                                format!("{noise}"),
                                seed.to_string(),
                                (i + 1).to_string(),
                                out.into(),
                                delay,
                                fat,
                                kr.get(i)
                                    .copied()
                                    .flatten()
                                    .map_or("none".into(), |v| format!("{v:.6e}")),
                                format!("{:.6e}", r.h.truth[i][0]),
                            ]);
                        }
                        fa += run_fa;
                        fa_runs += usize::from(run_fa > 0);
                    }
                    delays.sort_by(f64::total_cmp);
                    let dl = if delays.is_empty() {
                        "–".into()
                    } else {
                        format!(
                            "{:.2} / {:.2} s",
                            delays[delays.len() / 2],
                            delays[delays.len() - 1]
                        )
                    };
                    sum.row(vec![
                        case.name().into(),
                        variant.into(),
                        name.into(),
                        format!("{:.0} %", 100.0 * noise),
                        if damaged {
                            format!("{det}/{drops}")
                        } else {
                            "–".into()
                        },
                        dl,
                        missed.to_string(),
                        fa.to_string(),
                        format!("{fa_runs}/{n_seeds}"),
                    ]);
                }
            }
        }
    }
    runs.write(&dir, "runs", "");
    sum.write(
        &dir,
        "summary",
        &format!(
            "Seeds 1–{n_seeds} per row, alarm defaults (drop > 10 %, > 3 sd, held 1 s while the \
             data excite; baseline estimated). A storey is damaged when its true stiffness is \
             more than 10 % below its initial value; delay = alarm time − that time. False \
             alarms: alarms on storeys that are not damaged and alarms before the damage."
        ),
    );
}
