//! The alarm campaign: the ten benchmark cases × noise seeds, uncontrolled frame with the
//! identifier beside it ([`super::run`]), the alarm replayed over each run
//! ([`super::alarm::replay`]) and scored against the truth ([`super::alarm::score`]);
//! per-run CSV, per-case markdown table, and the settings sweep used to choose the
//! thresholds (on seeds apart from the reported ones).

use super::alarm::{replay, score, truth, Class, Outcome, Tally, Truth, D_EVENT};
use super::run::{baseline, run, Run, Sensors};
use crate::benchmark::Case;
use ground_motion::{Record, Units};
use modal_identifier::{AlarmConfig, AlarmState, Config};
use std::fmt::Write as _;
use std::path::Path;

/// The runs of one case, one per seed.
#[derive(Debug, Clone)]
pub struct CaseRuns {
    /// The case.
    pub case: Case,
    /// (seed, run, its truth).
    pub runs: Vec<(u64, Run, Truth)>,
}

/// Simulate every case in `cases` for every seed (records from the folder `records`);
/// `progress` is told each finished run.
pub fn simulate(
    records: &Path,
    cases: &[Case],
    seeds: &[u64],
    sensors: &Sensors,
    progress: &mut dyn FnMut(&Case, u64, &Truth),
) -> Result<Vec<CaseRuns>, String> {
    let f0 = baseline();
    let mut out = Vec::new();
    for case in cases {
        let path = records.join(&case.file);
        let rec = Record::read(&path, Units::Auto)
            .map_err(|e| format!("record {}: {e}", path.display()))?;
        let ag = rec.resample(0.005, case.scale);
        let mut runs = Vec::new();
        for &seed in seeds {
            let s = Sensors {
                seed,
                ..sensors.clone()
            };
            let r = run(&ag, &s, Config::chosen(s.floors.len(), &f0))?;
            let t = truth(&r);
            progress(case, seed, &t);
            runs.push((seed, r, t));
        }
        out.push(CaseRuns {
            case: case.clone(),
            runs,
        });
    }
    Ok(out)
}

/// One scored run.
#[derive(Debug, Clone, Copy)]
pub struct Scored {
    /// Index into the cases.
    pub case: usize,
    /// Noise seed.
    pub seed: u64,
    /// Its truth.
    pub truth: Truth,
    /// The alarm's final state.
    pub alarm: AlarmState,
    /// The score.
    pub outcome: Outcome,
}

/// Replay and score `config` over the runs whose seed is in `seeds`.
pub fn evaluate(
    cases: &[CaseRuns],
    seeds: &[u64],
    config: &AlarmConfig,
) -> Result<Vec<Scored>, String> {
    let mut out = Vec::new();
    for (i, c) in cases.iter().enumerate() {
        for (seed, r, t) in c.runs.iter().filter(|x| seeds.contains(&x.0)) {
            let a = replay(r, config)?;
            out.push(Scored {
                case: i,
                seed: *seed,
                truth: *t,
                alarm: a,
                outcome: score(t, &a),
            });
        }
    }
    Ok(out)
}

fn tally<'a>(s: impl Iterator<Item = &'a Scored>) -> Tally {
    let mut t = Tally::default();
    for x in s {
        t.add(&x.truth, x.outcome);
    }
    t
}

/// CSV, one row per run.
pub fn runs_csv(cases: &[CaseRuns], scored: &[Scored]) -> String {
    let mut s = String::from(
        "case,seed,truth_peak_loss,truth_peak_time_s,truth_event_time_s,first_active_hinge_s,\
         truth_class,alarm,alarm_time_s,alarm_size,alarm_confidence,alarm_mode,alarm_region,\
         outcome,delay_s\n",
    );
    let opt = |v: Option<f64>| v.map_or(String::new(), |x| format!("{x:.1}"));
    for x in scored {
        let (class, outcome, delay) = (
            match x.truth.class() {
                Class::Event => "event",
                Class::Marginal => "marginal",
                Class::Intact => "intact",
            },
            match x.outcome {
                Outcome::Detected(_) => "detected",
                Outcome::Missed => "missed",
                Outcome::False => "false_alarm",
                Outcome::Quiet => "quiet",
                Outcome::Marginal(_) => "marginal",
            },
            match x.outcome {
                Outcome::Detected(d) => format!("{d:.1}"),
                _ => String::new(),
            },
        );
        let a = &x.alarm;
        writeln!(
            s,
            "{},{},{:.4},{:.1},{},{},{class},{},{:.1},{:.4},{:.1},{},{},{outcome},{delay}",
            cases[x.case].case.id,
            x.seed,
            x.truth.peak,
            x.truth.t_peak,
            opt(x.truth.t_event),
            opt(x.truth.first_hinge),
            u8::from(a.alarm),
            a.time,
            a.size,
            a.confidence,
            a.mode,
            a.region,
        )
        .unwrap();
    }
    s
}

fn range(v: impl Iterator<Item = f64>) -> (f64, f64) {
    v.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
        (a.min(x), b.max(x))
    })
}

/// Markdown table per case: truth (class, peak loss over the seeds, first active hinge),
/// detected n/N, delay median / max, missed, false alarms, marginal runs alarmed; and a
/// total row.
pub fn table_md(cases: &[CaseRuns], scored: &[Scored]) -> String {
    let ids: Vec<String> = cases.iter().map(|c| c.case.id.clone()).collect();
    table_of(&ids, scored)
}

/// [`table_md`] over the case ids `ids` (`Scored::case` indexes them); cases without runs
/// are left out, the first active hinge is the one of the case's first run.
pub fn table_of(ids: &[String], scored: &[Scored]) -> String {
    let mut s = format!(
        "| case | truth: loss event (D_peak ≥ {D_EVENT}) | D_peak (range over seeds) | first active hinge [s] | \
         detected | delay median / max [s] | missed | false alarms | marginal runs alarmed | alarm size (range) | confidence z (range) |\n\
         |---|---|---|---|---|---|---|---|---|---|---|\n"
    );
    for (i, id) in ids.iter().enumerate() {
        let rows: Vec<&Scored> = scored.iter().filter(|x| x.case == i).collect();
        if rows.is_empty() {
            continue;
        }
        let t = tally(rows.iter().copied());
        let (lo, hi) = range(rows.iter().map(|x| x.truth.peak));
        let classes: Vec<Class> = rows.iter().map(|x| x.truth.class()).collect();
        let class = if classes.iter().all(|&c| c == Class::Event) {
            "yes"
        } else if classes.iter().all(|&c| c == Class::Intact) {
            "no"
        } else if classes.iter().all(|&c| c == Class::Marginal) {
            "marginal"
        } else {
            "mixed"
        };
        let hinge = rows[0]
            .truth
            .first_hinge
            .map_or("never".to_string(), |h| format!("{h:.1}"));
        let (med, max) = t.delay_median_max();
        let delay = if t.delays.is_empty() {
            "—".into()
        } else {
            format!("{med:.1} / {max:.1}")
        };
        let (slo, shi) = range(rows.iter().filter(|x| x.alarm.alarm).map(|x| x.alarm.size));
        let (zlo, zhi) = range(
            rows.iter()
                .filter(|x| x.alarm.alarm)
                .map(|x| x.alarm.confidence),
        );
        let size = if slo.is_finite() {
            format!("{slo:.3}–{shi:.3} | {zlo:.0}–{zhi:.0}")
        } else {
            "— | —".into()
        };
        let n = t.runs;
        let marg = if t.marginal > 0 {
            format!("{}/{}", t.marginal_alarmed, t.marginal)
        } else {
            "—".into()
        };
        let ev = |x: usize| {
            if t.events > 0 {
                format!("{x}/{}", t.events)
            } else {
                "—".into()
            }
        };
        writeln!(
            s,
            "| {} | {class} | {lo:.3}–{hi:.3} | {hinge} | {} | {delay} | {} | {}/{n} | {marg} | {size} |",
            id,
            ev(t.delays.len()),
            ev(t.missed),
            t.false_alarms
        )
        .unwrap();
    }
    let t = tally(scored.iter());
    let (med, max) = t.delay_median_max();
    let delay = if t.delays.is_empty() {
        "—".into()
    } else {
        format!("{med:.1} / {max:.1}")
    };
    writeln!(
        s,
        "| **all** | {} event runs | | | {}/{} | {delay} | {}/{} | {}/{} | {}/{} | | |",
        t.events,
        t.delays.len(),
        t.events,
        t.missed,
        t.events,
        t.false_alarms,
        t.runs,
        t.marginal_alarmed,
        t.marginal
    )
    .unwrap();
    s
}

/// The settings compared (modes, running median, threshold, hold, z_min).
pub fn sweep_configs() -> Vec<AlarmConfig> {
    let mut v = Vec::new();
    for modes in [vec![1], vec![0, 1]] {
        for median in [1, 3, 5, 9] {
            for threshold in [0.04, 0.05, 0.06, 0.08, 0.10, 0.12, 0.15] {
                for hold in [0.0, 0.5, 1.0, 1.5, 2.0, 3.0] {
                    for z_min in [3.0, 10.0] {
                        v.push(AlarmConfig {
                            modes: modes.clone(),
                            median,
                            threshold,
                            hold,
                            z_min,
                            ..AlarmConfig::default()
                        });
                    }
                }
            }
        }
    }
    v
}

/// One sweep row: the settings and the totals over the runs of `seeds`.
pub fn sweep(
    cases: &[CaseRuns],
    seeds: &[u64],
    configs: &[AlarmConfig],
) -> Result<Vec<(AlarmConfig, Tally)>, String> {
    configs
        .iter()
        .map(|c| Ok((c.clone(), tally(evaluate(cases, seeds, c)?.iter()))))
        .collect()
}

/// Markdown of a sweep.
pub fn sweep_md(rows: &[(AlarmConfig, Tally)]) -> String {
    let mut s = String::from(
        "| modes | median [steps] | threshold | hold [s] | z_min | detected | missed | false | marginal alarmed | delay median / max [s] |\n\
         |---|---|---|---|---|---|---|---|---|---|\n",
    );
    for (c, t) in rows {
        let modes: Vec<String> = c.modes.iter().map(|m| format!("f{}", m + 1)).collect();
        let (med, max) = t.delay_median_max();
        writeln!(
            s,
            "| {} | {} | {} | {} | {} | {}/{} | {} | {}/{} | {}/{} | {med:.1} / {max:.1} |",
            modes.join("+"),
            c.median,
            c.threshold,
            c.hold,
            c.z_min,
            t.delays.len(),
            t.events,
            t.missed,
            t.false_alarms,
            t.runs,
            t.marginal_alarmed,
            t.marginal
        )
        .unwrap();
    }
    s
}
