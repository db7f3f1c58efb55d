use super::*;
use crate::identifier::Config;
use rng::{NormalPairs, SplitMix64};

const DT: f64 = 0.1;

/// Frequencies of one mode from `f_of(t)` plus Gaussian scatter of `sd` Hz, measured RMS
/// `rms_of(t)`, every 0.1 s from t = 0 to `t_end`; the state after each step.
fn replay(
    cfg: AlarmConfig,
    baseline: &[f64],
    sd: f64,
    t_end: f64,
    f_of: &dyn Fn(f64) -> f64,
    rms_of: &dyn Fn(f64) -> f64,
) -> (FrequencyAlarm, Vec<(f64, AlarmState)>) {
    let mut a = FrequencyAlarm::new(cfg, baseline).unwrap();
    let mut g: NormalPairs<SplitMix64> = NormalPairs::new(5);
    let mut out = Vec::new();
    let n = (t_end / DT).round() as usize;
    for j in 0..=n {
        let t = j as f64 * DT;
        let f = f_of(t) + sd * g.normal();
        out.push((t, *a.step(t, DT, &[f], rms_of(t))));
    }
    (a, out)
}

fn f2_cfg() -> AlarmConfig {
    AlarmConfig {
        modes: vec![1],
        threshold: 0.10,
        z_min: 3.0,
        hold: 2.0,
        median: 5,
        ..AlarmConfig::default()
    }
}

fn all_finite(s: &AlarmState) -> bool {
    [
        s.time,
        s.size,
        s.confidence,
        s.current_size,
        s.current_confidence,
        s.ready_time,
    ]
    .iter()
    .all(|v| v.is_finite())
}

/// A step to 0.9 f_ref (size 1 − 0.81 = 0.19) at 80 s: the learnt baseline is the intact
/// frequency, its sd the scatter's (2 σ_f / f linearised), and the alarm is raised exactly
/// one hold after the running median (5 steps) has crossed — at the drop's 3rd step, 80.2 s —
/// with the size of the drop.
#[test]
fn a_step_drop_is_latched_after_the_hold_with_its_size() {
    let f0 = 0.75;
    let (a, out) = replay(
        f2_cfg(),
        &[],
        0.002,
        120.0,
        &|t| if t >= 80.0 { 0.9 * f0 } else { f0 },
        &|_| 0.2,
    );
    assert!((a.baseline()[0] - f0).abs() < 1e-3, "{:?}", a.baseline());
    let sd = a.baseline_sd()[0];
    assert!((sd / (2.0 * 0.002 / f0) - 1.0).abs() < 0.2, "sd {sd}");
    let s = a.state();
    assert!(s.alarm && s.ready && s.mode == 2 && s.region == 0);
    // timer ≥ hold at the step 80.2 + hold − Δt (the first step over counts Δt)
    assert!((s.time - (80.2 + 2.0 - DT)).abs() < 1e-9, "time {}", s.time);
    assert!((s.size - 0.19).abs() < 0.02, "size {}", s.size);
    assert!(s.confidence > 3.0 && (s.confidence - s.size / sd).abs() < 1e-9);
    // nothing before
    assert!(out
        .iter()
        .filter(|(t, _)| *t < 82.05)
        .all(|(_, s)| !s.alarm));
    assert!(out.iter().all(|(_, s)| all_finite(s)));
}

/// A single-step spike (or a dip shorter than the hold) is not latched; one just longer
/// than the hold is.
#[test]
fn a_spike_shorter_than_the_hold_is_not_latched() {
    let dip = |len: f64| {
        replay(
            f2_cfg(),
            &[],
            0.002,
            120.0,
            &move |t| {
                if (80.0..80.0 + len - 1e-9).contains(&t) {
                    0.6
                } else {
                    0.75
                }
            },
            &|_| 0.2,
        )
        .0
        .state()
        .alarm
    };
    assert!(!dip(DT), "one-step spike latched");
    assert!(!dip(1.8), "1.8 s dip latched with a 2 s hold");
    assert!(dip(2.2), "2.2 s dip not latched");
}

/// One-step outliers back to the intact value inside the drop (the tracked pole jumping for
/// a step) do not reset the hold with the running median; without it (n_med = 1) each one
/// restarts the hold.
#[test]
fn the_running_median_keeps_the_hold_through_one_step_outliers() {
    let f = |t: f64| {
        let outlier = [81.0, 81.5].iter().any(|o| (t - o).abs() < 1e-9);
        if t >= 80.0 && !outlier {
            0.6
        } else {
            0.75
        }
    };
    let time = |median: usize| {
        let cfg = AlarmConfig { median, ..f2_cfg() };
        let (a, _) = replay(cfg, &[], 0.0, 120.0, &f, &|_| 0.2);
        a.state().time
    };
    assert!((time(5) - 82.1).abs() < 1e-9, "{}", time(5));
    // n_med = 1: the last outlier at 81.5 restarts the hold: 81.6 + 1.9
    assert!((time(1) - 83.5).abs() < 1e-9, "{}", time(1));
}

/// The same step drop while the floors are quiet (RMS below the gate from 75 s; the running
/// RMS falls below it within 3 s) cannot alarm; when the excitation returns (drop still
/// there) the hold runs again from zero.
#[test]
fn an_unexcited_stretch_cannot_alarm() {
    let drop = |t: f64| if t >= 80.0 { 0.6 } else { 0.75 };
    let (_, out) = replay(f2_cfg(), &[], 0.002, 150.0, &drop, &|t| {
        if (75.0..120.0).contains(&t) {
            0.02
        } else {
            0.2
        }
    });
    assert!(out
        .iter()
        .filter(|(t, _)| *t < 120.0)
        .all(|(_, s)| !s.alarm && !s.active));
    assert!(out.iter().any(|(_, s)| !s.excited));
    let s = out.last().unwrap().1;
    // gate back after the running RMS recovers (T_g = 1 s), then a 2 s hold
    assert!(s.alarm && s.time > 121.9 - 1e-9 && s.time < 125.0, "{s:?}");
    // a never-excited record never gets a baseline
    let (a, _) = replay(f2_cfg(), &[], 0.002, 150.0, &drop, &|_| 0.01);
    assert!(!a.state().ready && !a.state().alarm && a.baseline()[0].is_nan());
}

/// A given baseline replaces the learnt mean: a constant 0.75 Hz against f_ref = 0.8 Hz is a
/// loss of 1 − (0.75/0.8)² = 0.121, raised one hold after the baseline window ends
/// (settle 20 s + window 30 s); against f_ref = 0.77 (0.051) it is not.
#[test]
fn a_given_baseline_is_used() {
    let run = |b: f64| replay(f2_cfg(), &[b], 0.0, 100.0, &|_| 0.75, &|_| 0.2).0;
    let a = run(0.8);
    let s = a.state();
    let d = 1.0 - (0.75f64 / 0.8).powi(2);
    assert!(s.alarm && (s.size - d).abs() < 1e-12);
    // steps at t = 0, 0.1, …: the settle is over after 201 steps (t = 20.0), the window's
    // 300 steps end at t = 49.9; the hold counts from t = 50.0 and is full at 51.9
    assert!((s.time - 51.9).abs() < 1e-9, "time {}", s.time);
    assert_eq!(a.baseline_sd()[0], a.config.sd_min);
    assert!(!run(0.77).state().alarm);
}

/// f̂ wandering as in the COC loop's ambient prelude with the device forces as inputs
/// (0.84 ± 0.04 Hz with a 20 s period: the scatter of the window is
/// s ≈ 2 · 0.04 / 0.84 / √2 ≈ 0.067, three times the bound 0.02), then a drop to 0.70 Hz at
/// 70 s (d = 0.31 against 0.84). Without the bound (s_max = 1) the baseline completes at
/// 50 s on the wander and the drop is latched (z ≈ 4.5 > 3); with it the window never
/// completes on the wander, the drop is not alarmed, and the baseline arms only once the
/// sliding window holds mostly the new level (after 90 s; all of it at 100 s) — on that
/// level.
#[test]
fn a_wandering_baseline_does_not_arm_and_does_not_alarm() {
    let f = |t: f64| {
        if t >= 70.0 {
            0.70
        } else {
            0.84 + 0.04 * (2.0 * std::f64::consts::PI * t / 20.0).sin()
        }
    };
    let run = |sd_max: f64| {
        let cfg = AlarmConfig { sd_max, ..f2_cfg() };
        replay(cfg, &[], 0.002, 160.0, &f, &|_| 0.2)
    };
    let (old, old_out) = run(1.0);
    assert!(old.state().alarm, "the unbounded baseline must alarm here");
    assert!(old_out.iter().any(|(t, s)| s.ready && *t < 50.05));
    assert!(old.baseline_sd()[0] > 0.05, "{:?}", old.baseline_sd());
    let (new, out) = run(0.02);
    assert!(out.iter().all(|(_, s)| !s.alarm && !s.active));
    // not armed on the wander, nor while the window holds more than a few s of it
    let armed = out.iter().find(|(_, s)| s.ready).map(|(t, _)| *t).unwrap();
    eprintln!(
        "wander then 0.70 Hz: armed at {armed}, {:?}",
        new.baseline()
    );
    assert!((90.0..100.15).contains(&armed), "armed at {armed}");
    assert!(
        (new.baseline()[0] - 0.70).abs() < 0.005,
        "{:?}",
        new.baseline()
    );
    assert!(new.baseline_sd()[0] <= 0.02);
    assert!(out.iter().all(|(_, s)| all_finite(s)));
    // the arming time and the accepted window's scatter are outputs
    assert_eq!(new.state().ready_time, armed);
    assert_eq!(new.window_sd()[0], new.baseline_sd()[0]);
    assert!(out.iter().all(|(_, s)| s.ready || s.ready_time == -1.0));
}

/// Before it arms, the alarm says why: the scatter of the last baseline window it tested
/// and rejected. Wander f = 0.84 + 0.04 sin(2πt/20) Hz: the size's scatter over a window is
/// about 2 · (0.04/√2) / 0.84 ≈ 0.067 (d linearised, a sine's RMS), above the bound 0.02.
#[test]
fn a_rejected_window_reports_its_scatter() {
    let f = |t: f64| 0.84 + 0.04 * (2.0 * std::f64::consts::PI * t / 20.0).sin();
    let (a, out) = replay(f2_cfg(), &[], 0.002, 49.0, &f, &|_| 0.2);
    assert_eq!(a.window_sd()[0], 0.0, "no complete window before 50 s");
    let (a, out2) = replay(f2_cfg(), &[], 0.002, 65.0, &f, &|_| 0.2);
    let sd = a.window_sd()[0];
    assert!((0.045..0.09).contains(&sd), "window scatter {sd}");
    assert!(a.baseline_sd()[0].is_nan() && !a.state().ready);
    assert!(out.iter().chain(&out2).all(|(_, s)| s.ready_time == -1.0));
}

/// A wander that settles: 60 s of the wander above, then a steady 0.84 Hz (scatter
/// 0.002 Hz) with a step to 0.9 × 0.84 at 130 s. The baseline arms once the sliding window
/// holds mostly steady steps (after 80 s; only steady ones at 90 s), on the steady level;
/// the genuine drop after it is
/// latched one hold after the running median (5 steps) crosses, at 132.1 s, with its size
/// 0.19.
#[test]
fn a_genuine_drop_after_a_stable_baseline_still_alarms() {
    let f0 = 0.84;
    let f = |t: f64| {
        if t >= 130.0 {
            0.9 * f0
        } else if t >= 60.0 {
            f0
        } else {
            f0 + 0.04 * (2.0 * std::f64::consts::PI * t / 20.0).sin()
        }
    };
    let (a, out) = replay(f2_cfg(), &[], 0.002, 170.0, &f, &|_| 0.2);
    let armed = out.iter().find(|(_, s)| s.ready).map(|(t, _)| *t).unwrap();
    eprintln!("wander then steady: armed at {armed}, {:?}", a.baseline());
    assert!((80.0..90.15).contains(&armed), "armed at {armed}");
    assert!((a.baseline()[0] - f0).abs() < 0.005, "{:?}", a.baseline());
    let s = a.state();
    assert!(
        s.alarm && (s.time - (130.2 + 2.0 - DT)).abs() < 1e-9,
        "{s:?}"
    );
    assert!((s.size - 0.19).abs() < 0.02, "size {}", s.size);
    assert!(out
        .iter()
        .filter(|(t, _)| *t < 132.05)
        .all(|(_, s)| !s.alarm));
}

/// A baseline within the bound is learnt exactly as without it: every output of every step
/// equal, bit for bit, with s_max = 0.02 and with s_max = 1 (the window's sums are formed in
/// the same order), for the step drop of the first test.
#[test]
fn a_stable_baseline_is_learnt_as_without_the_bound() {
    let f = |t: f64| if t >= 80.0 { 0.9 * 0.75 } else { 0.75 };
    let run = |sd_max: f64| {
        let cfg = AlarmConfig { sd_max, ..f2_cfg() };
        replay(cfg, &[], 0.002, 120.0, &f, &|_| 0.2)
    };
    let ((a, x), (b, y)) = (run(0.02), run(1.0));
    assert_eq!(x, y);
    assert!(a.state().alarm);
    assert_eq!(a.baseline()[0].to_bits(), b.baseline()[0].to_bits());
    assert_eq!(a.baseline_sd()[0].to_bits(), b.baseline_sd()[0].to_bits());
}

#[test]
fn bad_settings_are_refused() {
    let bad = |c: AlarmConfig| FrequencyAlarm::new(c, &[]).is_err();
    let d = AlarmConfig::default();
    assert!(d.validate().is_ok());
    assert!(bad(AlarmConfig {
        threshold: 0.0,
        ..d.clone()
    }));
    assert!(bad(AlarmConfig {
        threshold: f64::NAN,
        ..d.clone()
    }));
    assert!(bad(AlarmConfig {
        modes: vec![],
        ..d.clone()
    }));
    assert!(bad(AlarmConfig {
        modes: vec![1, 1],
        ..d.clone()
    }));
    assert!(bad(AlarmConfig {
        window: 0.0,
        ..d.clone()
    }));
    assert!(bad(AlarmConfig {
        hold: -1.0,
        ..d.clone()
    }));
    for sd_max in [0.0, -0.01, f64::NAN, f64::INFINITY, 0.5 * d.sd_min] {
        assert!(bad(AlarmConfig {
            sd_max,
            ..d.clone()
        }));
    }
    assert!(FrequencyAlarm::new(d.clone(), &[0.7, 0.8]).is_err());
    assert!(FrequencyAlarm::new(d.clone(), &[f64::NAN]).is_err());
    assert!(FrequencyAlarm::new(d, &[-1.0]).is_err());
}

/// NaN estimates and a NaN RMS keep every output finite and never alarm; a NaN time or a
/// zero step change nothing.
#[test]
fn missing_estimates_keep_the_outputs_finite() {
    let (mut a, out) = replay(f2_cfg(), &[], 0.0, 100.0, &|_| f64::NAN, &|_| f64::NAN);
    assert!(!a.state().alarm && out.iter().all(|(_, s)| all_finite(s)));
    // a bad time or step is ignored
    let before = *a.state();
    assert_eq!(*a.step(f64::NAN, DT, &[0.5], 1.0), before);
    assert_eq!(*a.step(101.0, 0.0, &[0.5], 1.0), before);
}

/// End to end through [`FrequencyAlarm::update`]: a damped oscillator (0.75 Hz, ζ 2 %) under
/// white ground acceleration, absolute acceleration measured with noise, identified by the
/// one-output identifier; its stiffness drops 19 % (f × 0.9) at 100 s. The alarm on the
/// identified mode is silent before and raised within 15 s after, with about that size.
#[test]
fn an_identified_oscillator_losing_stiffness_alarms() {
    let dt = 0.005;
    let mut id = Identifier::new(Config::chosen(1, &[0.75])).unwrap();
    let cfg = AlarmConfig {
        modes: vec![0],
        ..f2_cfg()
    };
    let mut a = FrequencyAlarm::new(cfg, &[]).unwrap();
    let mut g: NormalPairs<SplitMix64> = NormalPairs::new(3);
    let (mut x, mut v) = (0.0f64, 0.0f64);
    let (mut sumsq, mut n) = (0.0, 0);
    let mut before = false;
    for step in 0..(160.0 / dt) as usize {
        let t = step as f64 * dt;
        let w = 2.0 * std::f64::consts::PI * if t >= 100.0 { 0.675 } else { 0.75 };
        let ag = 0.3 * g.normal();
        // RK4 in 10 substeps, ground acceleration held over the step
        let h = dt / 10.0;
        let acc = |x: f64, v: f64| -2.0 * 0.02 * w * v - w * w * x - ag;
        for _ in 0..10 {
            let (k1x, k1v) = (v, acc(x, v));
            let (k2x, k2v) = (v + 0.5 * h * k1v, acc(x + 0.5 * h * k1x, v + 0.5 * h * k1v));
            let (k3x, k3v) = (v + 0.5 * h * k2v, acc(x + 0.5 * h * k2x, v + 0.5 * h * k2v));
            let (k4x, k4v) = (v + h * k3v, acc(x + h * k3x, v + h * k3v));
            x += h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
            v += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
        }
        let y = -2.0 * 0.02 * w * v - w * w * x + 0.0294 * g.normal();
        sumsq += y * y;
        n += 1;
        if id.push(ag + 0.0294 * g.normal(), &[y]) {
            let s = a.update(t, &id, (sumsq / n as f64).sqrt());
            (sumsq, n) = (0.0, 0);
            before |= s.alarm && t < 100.0;
        }
    }
    assert!(!before, "alarm before the loss");
    assert!(
        (a.baseline()[0] / 0.75 - 1.0).abs() < 0.03,
        "{:?}",
        a.baseline()
    );
    let s = a.state();
    assert!(s.alarm && s.time > 100.0 && s.time < 115.0, "{s:?}");
    eprintln!("oscillator: {s:?}");
    assert!((s.size - 0.19).abs() < 0.06, "{s:?}");
}
