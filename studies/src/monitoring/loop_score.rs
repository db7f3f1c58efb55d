//! The damage alarm of a `cosim monitor` run scored against the frame's truth, with the
//! definitions of [`super::alarm`] (docs/monitoring.md, "Damage alarm"):
//!
//! ```text
//! f2_win ← f2_win + (1 − λ)(f2_tangent − f2_win)     once per identifier step (λ = 0.99)
//! D(t) = 1 − (f2_win(t) / f2_elastic)²,  event: max D ≥ D_EVENT, intact: max D < D_EVENT/2
//! ```
//!
//! `f2_tangent` is the frame's (`bldg.f_tangent[2]`) tangent frequency: the bare frame's
//! stiffness with its hinges as they are in the controlled run, without the devices' own
//! stiffness; `f2_elastic` its value at the first row (no hinge active before the record).
//! Times are from the record's start (the prelude's rows have t < 0); the alarm's time
//! likewise.

use super::alarm::{score, Class, Outcome, Truth};
use super::closed_loop::RunResult;
use crate::benchmark::monitored::IDENTIFIER;
use modal_identifier::AlarmState;

/// The exponential window's weight per identifier step, 1 − λ (the identifier's λ).
pub const WINDOW_WEIGHT: f64 = 0.01;

fn col<'a>(r: &'a RunResult, n: &str) -> Result<&'a [f64], String> {
    r.series.get(n).ok_or(format!("not recorded: {n}"))
}

/// The truth over the identifier-rate rows `rows` of `m`, times shifted by `prelude`.
pub fn truth(m: &RunResult, rows: &[usize], prelude: f64) -> Result<Truth, String> {
    let f1 = col(m, "bldg.f_tangent[1]")?;
    let f2 = col(m, "bldg.f_tangent[2]")?;
    let active = col(m, "bldg.active_hinges_total")?;
    let plastic = col(m, "bldg.plastic_connections")?;
    let first = *rows.first().ok_or("no rows")?;
    let (e1, e2) = (f1[first], f2[first]);
    let (mut w1, mut w2) = (e1, e2);
    let mut t = Truth {
        peak: 0.0,
        t_peak: 0.0,
        t_event: None,
        first_hinge: None,
        peak_f1: 0.0,
    };
    for &r in rows {
        let time = m.series.time[r] - prelude;
        w1 += WINDOW_WEIGHT * (f1[r] - w1);
        w2 += WINDOW_WEIGHT * (f2[r] - w2);
        let d = 1.0 - (w2 / e2).powi(2);
        if d > t.peak {
            (t.peak, t.t_peak) = (d, time);
        }
        if t.t_event.is_none() && d >= super::alarm::D_EVENT {
            t.t_event = Some(time);
        }
        if t.first_hinge.is_none() && (active[r] > 0.0 || plastic[r] > 0.0) {
            t.first_hinge = Some(time);
        }
        t.peak_f1 = t.peak_f1.max(1.0 - (w1 / e1).powi(2));
    }
    Ok(t)
}

/// The alarm's outputs at row `r` (time shifted by `prelude` when raised).
pub fn alarm_at(m: &RunResult, r: usize, prelude: f64) -> Result<AlarmState, String> {
    let g = |n: &str| col(m, &format!("{IDENTIFIER}.{n}")).map(|v| v[r]);
    let alarm = g("alarm")? != 0.0;
    Ok(AlarmState {
        alarm,
        time: if alarm {
            g("alarm_time")? - prelude
        } else {
            -1.0
        },
        size: g("alarm_size")?,
        confidence: g("alarm_confidence")?,
        mode: g("alarm_mode")? as usize,
        region: 0,
        current_size: g("alarm_current_size")?,
        current_confidence: 0.0,
        active: false,
        excited: g("alarm_excited")? != 0.0,
        ready: g("alarm_ready")? != 0.0,
        // recorded when the identifier declares it (older FMUs do not)
        ready_time: match g("alarm_ready_time") {
            Ok(t) if t >= 0.0 => t - prelude,
            _ => -1.0,
        },
    })
}

/// The class's name.
pub fn class_name(c: Class) -> &'static str {
    match c {
        Class::Event => "event",
        Class::Marginal => "marginal",
        Class::Intact => "intact",
    }
}

/// The outcome's name and the delay (NaN unless detected).
pub fn outcome_name(o: Outcome) -> (&'static str, f64) {
    match o {
        Outcome::Detected(d) => ("detected", d),
        Outcome::Missed => ("missed", f64::NAN),
        Outcome::False => ("false_alarm", f64::NAN),
        Outcome::Quiet => ("quiet", f64::NAN),
        Outcome::Marginal(true) => ("marginal_alarmed", f64::NAN),
        Outcome::Marginal(false) => ("marginal_quiet", f64::NAN),
    }
}

/// The header of `alarm_score.csv`.
pub const HEADER: &str = "case,seed,prelude_s,truth_peak_loss,truth_t_peak_s,first_hinge_s,truth_class,\
alarm_ready_at_record_start,alarm,alarm_time_s,alarm_size,alarm_confidence,alarm_mode,outcome,delay_s,\
sensors_excluded";

/// The most channels the identifier's bad-sensor check had excluded at once up to row `r`
/// (None: not recorded). The output counts the channels excluded *now*; a channel
/// readmitted before `r` still shows here.
pub fn sensors_excluded(m: &RunResult, r: usize) -> Option<f64> {
    let v = m.series.get(&format!("{IDENTIFIER}.sensors_excluded"))?;
    v.get(..=r)
        .filter(|w| !w.is_empty())
        .map(|w| w.iter().copied().fold(0.0, f64::max))
}

/// One row of `alarm_score.csv` and the outcome: the truth of the run, the alarm at the
/// record's start (`start` row) and at the end (`end` row).
pub fn row(
    m: &RunResult,
    rows: &[usize],
    prelude: f64,
    case: &str,
    seed: Option<u32>,
) -> Result<(String, Truth, AlarmState, Outcome, bool), String> {
    let t = truth(m, rows, prelude)?;
    let start = rows
        .iter()
        .copied()
        .find(|&r| m.series.time[r] - prelude >= -1e-9)
        .unwrap_or(0);
    let ready0 = alarm_at(m, start, prelude)?.ready;
    let last = *rows.last().ok_or("no rows")?;
    let a = alarm_at(m, last, prelude)?;
    let o = score(&t, &a);
    let (name, delay) = outcome_name(o);
    let opt = |x: Option<f64>| x.map_or(String::new(), |v| format!("{v:.2}"));
    let line = format!(
        "{case},{},{prelude},{:.4},{:.2},{},{},{},{},{:.2},{:.4},{:.2},{},{name},{},{}",
        seed.map_or("default".into(), |s| s.to_string()),
        t.peak,
        t.t_peak,
        opt(t.first_hinge),
        class_name(t.class()),
        u8::from(ready0),
        u8::from(a.alarm),
        a.time,
        a.size,
        a.confidence,
        a.mode,
        if delay.is_nan() {
            String::new()
        } else {
            format!("{delay:.2}")
        },
        sensors_excluded(m, last).map_or(String::new(), |n| n.to_string())
    );
    Ok((line, t, a, o, ready0))
}

#[cfg(test)]
mod tests {
    use super::*;
    use cosim_master::observer::TimeSeries;

    /// Identifier-rate rows at 0.1 s (simulation time, from the prelude's start): f2 steps
    /// from 0.8 to 0.6 Hz at row `drop`, a hinge is active from row `drop` on; the alarm
    /// raised from row `alarm.0` on with `alarm_time` = `alarm.1`.
    fn result(n: usize, drop: usize, alarm: Option<(usize, f64)>) -> RunResult {
        let mut names: Vec<String> = (1..=3).map(|k| format!("bldg.f_tangent[{k}]")).collect();
        names.extend([
            "bldg.active_hinges_total".to_string(),
            "bldg.plastic_connections".to_string(),
        ]);
        let outputs = [
            "alarm",
            "alarm_time",
            "alarm_size",
            "alarm_confidence",
            "alarm_mode",
            "alarm_current_size",
            "alarm_excited",
            "alarm_ready",
        ];
        names.extend(outputs.iter().map(|o| format!("{IDENTIFIER}.{o}")));
        let value = |c: &str, r: usize| -> f64 {
            let on = alarm.is_some_and(|(a, _)| r >= a);
            match c {
                "bldg.f_tangent[2]" => {
                    if r >= drop {
                        0.6
                    } else {
                        0.8
                    }
                }
                "bldg.active_hinges_total" => f64::from(u8::from(r >= drop)),
                "bldg.plastic_connections" => 0.0,
                "modal_id.alarm" => f64::from(u8::from(on)),
                "modal_id.alarm_time" if on => alarm.unwrap().1,
                "modal_id.alarm_time" => -1.0,
                "modal_id.alarm_mode" => 2.0,
                "modal_id.alarm_ready" => f64::from(u8::from(r >= 5)),
                _ => 0.25,
            }
        };
        RunResult {
            series: TimeSeries {
                names: names.clone(),
                time: (0..n).map(|r| 0.1 * r as f64).collect(),
                values: names
                    .iter()
                    .map(|c| (0..n).map(|r| value(c, r)).collect())
                    .collect(),
            },
            simulated: 0.1 * (n - 1) as f64,
            wall: 1.0,
            cpu: 1.0,
            steps: n as u64,
        }
    }

    #[test]
    fn the_truth_is_the_windowed_f2_loss_and_the_alarm_is_scored_from_the_first_hinge() {
        // 3 s of prelude (rows 0…29), the drop at row 40 (1 s into the record)
        let (n, prelude, drop) = (200, 3.0, 40);
        let rows: Vec<usize> = (0..n).collect();
        let m = result(n, drop, Some((60, 3.0 + 2.5)));
        let t = truth(&m, &rows, prelude).unwrap();
        // independent: w_j = 0.6 + 0.2·0.99^(j+1) after j rows past the drop, D = 1 − (w/0.8)²
        let w = |j: i32| 0.6 + 0.2 * 0.99f64.powi(j + 1);
        let last = (n - 1 - drop) as i32;
        assert!(
            (t.peak - (1.0 - (w(last) / 0.8).powi(2))).abs() < 1e-12,
            "{t:?}"
        );
        assert!((t.t_peak - (0.1 * (n - 1) as f64 - prelude)).abs() < 1e-9);
        let first = (0..).find(|&j| 1.0 - (w(j) / 0.8).powi(2) >= super::super::alarm::D_EVENT);
        let want = 0.1 * (drop as f64 + f64::from(first.unwrap())) - prelude;
        assert!((t.t_event.unwrap() - want).abs() < 1e-9, "{t:?} {want}");
        assert!((t.first_hinge.unwrap() - 1.0).abs() < 1e-9, "{t:?}");
        assert_eq!(t.class(), Class::Event);
        // the alarm's time (FMU time) shifted to the record's: 2.5 s, 1.5 s after the hinge
        let (line, _, a, o, ready0) = row(&m, &rows, prelude, "x-1.0", Some(7)).unwrap();
        assert!((a.time - 2.5).abs() < 1e-12 && a.alarm && a.mode == 2);
        assert!(
            matches!(o, Outcome::Detected(d) if (d - 1.5).abs() < 1e-9),
            "{o:?}"
        );
        assert!(ready0, "ready from row 5, the record starts at row 30");
        assert!(line.starts_with("x-1.0,7,3,"), "{line}");
        assert!(
            line.ends_with(",event,1,1,2.50,0.2500,0.25,2,detected,1.50,"),
            "{line}"
        );
        assert_eq!(line.split(',').count(), HEADER.split(',').count());
        // no alarm: missed; an alarm before the first hinge: false
        let (_, _, _, o, _) = row(&result(n, drop, None), &rows, prelude, "x", None).unwrap();
        assert_eq!(o, Outcome::Missed);
        let early = result(n, drop, Some((35, 3.5)));
        let (line, _, _, o, _) = row(&early, &rows, prelude, "x", None).unwrap();
        assert_eq!(o, Outcome::False);
        assert!(line.ends_with(",false_alarm,,"), "{line}");
    }
}
