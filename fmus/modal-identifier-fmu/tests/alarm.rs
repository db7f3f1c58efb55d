//! The damage alarm through the adapter: its outputs are, bit for bit, those of the physics
//! crate's `FrequencyAlarm` fed the same identifier steps; on a synthetic two-mode structure
//! whose second mode loses stiffness (0.75 → 0.60 Hz at t = 80 s, a modal stiffness loss of
//! 0.36) it latches after the loss and never before `alarm_ready`; the defaults are the
//! crate's chosen settings; the state survives serialisation bit for bit.
//!
//! Measured here: the identifier follows an abrupt permanent frequency drop slowly (f̂2
//! 0.7364 Hz 30 s after the loss, 0.6715 Hz after 115 s), far slower than its nominal 10 s
//! memory, so the alarm comes ≈ 35 s after the loss and its size lags the true loss.

mod common;
use fmi2_export::state_codec::ModelCodec;
use fmi2_export::Fmi2Model;
use modal_identifier::{AlarmConfig, Config, FrequencyAlarm, Identifier};
use modal_identifier_fmu::{variables as vr, ModalIdentifierFmu};
use rng::{NormalPairs, SplitMix64};

const DT: f64 = 0.005;
/// The loss: mode 2 from F2 to F2_DAMAGED at T_LOSS.
const F2: f64 = 0.75;
const F2_DAMAGED: f64 = 0.6;
const T_LOSS: f64 = 80.0;

fn new_fmu(params: &[(&str, f64)]) -> ModalIdentifierFmu {
    let mut m = common::new_fmu(params);
    m.exit_initialization().unwrap();
    m
}

/// (ground, floors 1…20) per 5 ms sample: modal oscillators `q̈ + 2ζω q̇ + ω² q = −ẍ_g`
/// (0.26 Hz ζ 0.02; mode 2 ζ 0.03 at F2, F2_DAMAGED from T_LOSS) by RK4 under white ground
/// acceleration of 0.3 m/s² RMS; floor i reads `Σ_k φ_k(i) (q̈_k + ẍ_g)`,
/// `φ_1 = sin(π i/41)`, `φ_2 = sin(3π i/41)`.
fn samples(n: usize, seed: u64) -> Vec<(f64, [f64; 20])> {
    let mut rng: NormalPairs<SplitMix64> = NormalPairs::new(seed);
    let mut q = [[0.0f64; 2]; 2];
    (0..n)
        .map(|j| {
            let t = j as f64 * DT;
            let modes = [
                (0.26, 0.02),
                (if t < T_LOSS { F2 } else { F2_DAMAGED }, 0.03),
            ];
            let g = 0.3 * rng.normal();
            let mut abs = [0.0; 2];
            for (k, st) in q.iter_mut().enumerate() {
                let w = std::f64::consts::TAU * modes[k].0;
                let acc = |x: f64, v: f64| -g - 2.0 * modes[k].1 * w * v - w * w * x;
                abs[k] = acc(st[0], st[1]) + g;
                let [x, v] = *st;
                let k1 = (v, acc(x, v));
                let k2 = (
                    v + 0.5 * DT * k1.1,
                    acc(x + 0.5 * DT * k1.0, v + 0.5 * DT * k1.1),
                );
                let k3 = (
                    v + 0.5 * DT * k2.1,
                    acc(x + 0.5 * DT * k2.0, v + 0.5 * DT * k2.1),
                );
                let k4 = (v + DT * k3.1, acc(x + DT * k3.0, v + DT * k3.1));
                st[0] = x + DT / 6.0 * (k1.0 + 2.0 * k2.0 + 2.0 * k3.0 + k4.0);
                st[1] = v + DT / 6.0 * (k1.1 + 2.0 * k2.1 + 2.0 * k3.1 + k4.1);
            }
            let a = std::array::from_fn(|i| {
                let s = std::f64::consts::PI * (i + 1) as f64 / 41.0;
                s.sin() * abs[0] + (3.0 * s).sin() * abs[1]
            });
            (g, a)
        })
        .collect()
}

fn step(m: &mut ModalIdentifierFmu, k: usize, s: &(f64, [f64; 20])) {
    m.set_real(vr::AG, s.0).unwrap();
    for (i, a) in s.1.iter().enumerate() {
        m.set_real(vr::A_MEAS + 1 + i as u32, *a).unwrap();
    }
    m.do_step(k as f64 * DT, DT).unwrap();
}

/// The alarm outputs: alarm, time, size, confidence, mode, region, ready, excited, active,
/// current size, current confidence, baseline, baseline sd, ready time.
fn alarm_outputs(m: &ModalIdentifierFmu) -> [f64; 14] {
    let b = |v| f64::from(u8::from(m.get_boolean(v).unwrap()));
    let i = |v| f64::from(m.get_integer(v).unwrap());
    let r = |v| m.get_real(v).unwrap();
    [
        b(vr::ALARM),
        r(vr::ALARM_TIME),
        r(vr::ALARM_SIZE),
        r(vr::ALARM_CONFIDENCE),
        i(vr::ALARM_MODE),
        i(vr::ALARM_REGION),
        b(vr::ALARM_READY),
        b(vr::ALARM_EXCITED),
        b(vr::ALARM_ACTIVE),
        r(vr::ALARM_CURRENT_SIZE),
        r(vr::ALARM_CURRENT_CONFIDENCE),
        r(vr::ALARM_BASELINE),
        r(vr::ALARM_BASELINE_SD),
        r(vr::ALARM_READY_TIME),
    ]
}

#[test]
fn the_alarm_is_the_physics_crates_bit_for_bit_and_latches_on_a_stiffness_loss() {
    let data = samples(40_000, 21);
    let mut m = new_fmu(&[]);
    let mut id = Identifier::new(Config::chosen(10, &vr::BASELINE_DEFAULT)).unwrap();
    let mut alarm = FrequencyAlarm::new(AlarmConfig::default(), &[]).unwrap();
    let (mut y, mut sumsq) = ([0.0; 10], 0.0);
    let mut ready_at = None;
    for (k, s) in data.iter().enumerate() {
        step(&mut m, k, s);
        for (j, v) in y.iter_mut().enumerate() {
            *v = s.1[2 * j + 1];
            sumsq += *v * *v;
        }
        if id.push(s.0, &y) {
            alarm.update(k as f64 * DT, &id, (sumsq / 200.0).sqrt());
            sumsq = 0.0;
        }
        let a = alarm.state();
        let want = [
            f64::from(u8::from(a.alarm)),
            a.time,
            a.size,
            a.confidence,
            a.mode as f64,
            a.region as f64,
            f64::from(u8::from(a.ready)),
            f64::from(u8::from(a.excited)),
            f64::from(u8::from(a.active)),
            a.current_size,
            a.current_confidence,
            if a.ready { alarm.baseline()[0] } else { 0.0 },
            alarm.window_sd()[0],
            a.ready_time,
        ];
        let got = alarm_outputs(&m);
        assert_eq!(got.map(f64::to_bits), want.map(f64::to_bits), "sample {k}");
        // never an alarm without a baseline
        assert!(
            got[6] == 1.0 || got[0] == 0.0,
            "sample {k}: alarm before ready"
        );
        if got[6] == 1.0 && ready_at.is_none() {
            ready_at = Some(k as f64 * DT);
        }
    }
    // the baseline: 20 s settle + 30 s window of excited, identified steps
    let ready = ready_at.expect("the baseline completes");
    assert!((50.0..60.0).contains(&ready), "ready at {ready} s");
    let learnt = alarm.baseline()[0];
    assert!((learnt - F2).abs() < 0.03 * F2, "learnt f2 {learnt}");
    let o = alarm_outputs(&m);
    // the baseline as outputs: f_ref, its scatter within the bound, the arming time
    assert_eq!((o[11], o[13]), (learnt, ready));
    assert!(
        o[12] > 0.0 && o[12] <= AlarmConfig::default().sd_max,
        "sd {}",
        o[12]
    );
    assert_eq!((o[0], o[4], o[5]), (1.0, 2.0, 0.0), "alarm, mode 2, global");
    // raised after the loss (the identifier's slow tracking of a step: see the module docs)
    assert!(o[1] > T_LOSS && o[1] < T_LOSS + 60.0, "alarm_time {}", o[1]);
    // size: above the threshold, not above the modal stiffness loss 1 − (0.60/0.75)² = 0.36
    let loss = 1.0 - (F2_DAMAGED / F2).powi(2);
    assert!(
        o[2] > 0.1 && o[2] < loss + 0.02,
        "alarm_size {} vs {loss}",
        o[2]
    );
    assert!(o[3] > 3.0, "alarm_confidence {}", o[3]);
}

/// `alarm_sd_max` is the crate's `sd_max`: with the floor `alarm_sd_min` lowered to 1e-6
/// the synthetic structure's baseline scatter s is measured (the default bound does not
/// bind: the run latches the loss); with a bound of s/10 the FMU's alarm outputs are still
/// the crate's bit for bit with the same settings, and the alarm is never ready and never
/// raised on the same loss; a bound below `alarm_sd_min` is refused at initialisation,
/// naming the parameter.
#[test]
fn a_baseline_scattering_more_than_alarm_sd_max_never_arms() {
    let data = samples(40_000, 21);
    let sd_min = 1e-6;
    let run = |sd_max: f64| {
        let mut m = new_fmu(&[("alarm_sd_min", sd_min), ("alarm_sd_max", sd_max)]);
        let mut id = Identifier::new(Config::chosen(10, &vr::BASELINE_DEFAULT)).unwrap();
        let cfg = AlarmConfig {
            sd_min,
            sd_max,
            ..AlarmConfig::default()
        };
        let mut alarm = FrequencyAlarm::new(cfg, &[]).unwrap();
        let (mut y, mut sumsq) = ([0.0; 10], 0.0);
        let mut ever_ready = false;
        for (k, s) in data.iter().enumerate() {
            step(&mut m, k, s);
            for (j, v) in y.iter_mut().enumerate() {
                *v = s.1[2 * j + 1];
                sumsq += *v * *v;
            }
            if id.push(s.0, &y) {
                alarm.update(k as f64 * DT, &id, (sumsq / 200.0).sqrt());
                sumsq = 0.0;
                let o = alarm_outputs(&m);
                let a = alarm.state();
                assert_eq!(o[0].to_bits(), f64::from(u8::from(a.alarm)).to_bits());
                assert_eq!(o[2].to_bits(), a.size.to_bits(), "sample {k}");
                assert_eq!(o[6].to_bits(), f64::from(u8::from(a.ready)).to_bits());
                assert_eq!(o[9].to_bits(), a.current_size.to_bits(), "sample {k}");
                assert_eq!(o[12].to_bits(), alarm.window_sd()[0].to_bits());
                assert_eq!(o[13].to_bits(), a.ready_time.to_bits());
                ever_ready |= a.ready;
            }
        }
        (alarm, ever_ready)
    };
    let (default, _) = run(AlarmConfig::default().sd_max);
    let s0 = default.baseline_sd()[0];
    eprintln!("synthetic baseline sd {s0}");
    assert!(default.state().alarm && s0 > 10.0 * sd_min, "{s0}");
    let (tight, ever_ready) = run(0.1 * s0);
    assert!(!ever_ready && !tight.state().alarm);
    assert!(tight.baseline()[0].is_nan());
    // why it never armed: the windows it rejected scatter more than the bound
    let rejected = tight.window_sd()[0];
    assert!(
        rejected > 0.1 * s0,
        "rejected window sd {rejected} vs bound {}",
        0.1 * s0
    );
    assert_eq!(tight.state().ready_time, -1.0);
    // below the floor: refused
    let mut m = common::new_fmu(&[("alarm_sd_max", 0.001)]);
    let e = m.exit_initialization().unwrap_err();
    assert!(format!("{e:?}").contains("alarm_sd_max"), "{e:?}");
}

#[test]
fn no_alarm_on_the_intact_structure_and_none_before_ready() {
    // the same structure without the loss (stopped before it): quiet, ready after 50 s
    let data = samples(15_000, 23);
    let mut m = new_fmu(&[]);
    for (k, s) in data.iter().enumerate() {
        step(&mut m, k, s);
        let o = alarm_outputs(&m);
        assert_eq!(o[0], 0.0, "sample {k}: false alarm");
        if (k as f64) * DT < 49.0 {
            assert_eq!(o[6], 0.0, "sample {k}: ready before 50 s of data");
        }
    }
    assert_eq!(alarm_outputs(&m)[6], 1.0);
    // a short baseline and a loose threshold on the intact data still need `ready`: with a
    // given f_ref far above the true f2 the size is large at once, but nothing fires before
    // settle + window
    let p = [
        ("alarm_baseline_f", 0.9),
        ("alarm_settle", 5.0),
        ("alarm_window", 10.0),
    ];
    let mut m = new_fmu(&p);
    let mut first = None;
    for (k, s) in data.iter().enumerate().take(6000) {
        step(&mut m, k, s);
        let o = alarm_outputs(&m);
        if o[0] == 1.0 && first.is_none() {
            first = Some((k as f64 * DT, o[2]));
        }
        if o[6] == 0.0 {
            assert_eq!(o[0], 0.0, "sample {k}");
        }
    }
    // f_ref = 0.9 Hz for a 0.75 Hz mode: size 1 − (0.75/0.9)² = 0.306, raised after ready
    let (t, size) = first.expect("the given baseline makes it alarm");
    assert!((15.0..25.0).contains(&t), "alarm at {t} s");
    assert!((size - 0.306).abs() < 0.05, "size {size}");
}

#[test]
fn the_defaults_are_the_crates_chosen_settings() {
    let start = |n: &str| {
        let s = vr::VARIABLES.iter().find(|s| s.name == n).unwrap();
        match s.start {
            fmi2_export::Start::Real(x) => x,
            fmi2_export::Start::Integer(i) => f64::from(i),
            _ => panic!("{n}"),
        }
    };
    let c = AlarmConfig::default();
    assert_eq!(
        c.modes,
        vec![(start("alarm_monitored_mode") - 1.0) as usize]
    );
    for (n, v) in [
        ("alarm_threshold", c.threshold),
        ("alarm_z_min", c.z_min),
        ("alarm_hold", c.hold),
        ("alarm_a_min", c.a_min),
        ("alarm_gate_time", c.gate_time),
        ("alarm_settle", c.settle),
        ("alarm_window", c.window),
        ("alarm_sd_min", c.sd_min),
        ("alarm_median", c.median as f64),
        ("alarm_baseline_f", 0.0),
        ("alarm_sd_max", c.sd_max),
    ] {
        assert_eq!(start(n), v, "{n}");
    }
}

#[test]
fn the_state_survives_serialisation_bit_for_bit() {
    let data = samples(40_000, 29);
    let mut m = new_fmu(&[]);
    for (k, s) in data.iter().enumerate().take(17_000) {
        step(&mut m, k, s);
    }
    let codec = ModelCodec::<ModalIdentifierFmu>::SERDE;
    let mut bytes = Vec::new();
    (codec.encode)(&m, &mut bytes).unwrap();
    let mut copy = (codec.decode)(&bytes).unwrap();
    for (k, s) in data.iter().enumerate().skip(17_000) {
        step(&mut m, k, s);
        step(&mut copy, k, s);
        assert_eq!(
            alarm_outputs(&m).map(f64::to_bits),
            alarm_outputs(&copy).map(f64::to_bits),
            "sample {k}"
        );
        assert_eq!(m.get_real(vr::F_EST + 2), copy.get_real(vr::F_EST + 2));
    }
    // the run alarmed after the loss, so the comparison covered a latched alarm
    assert!(m.get_boolean(vr::ALARM).unwrap());
}

/// A bad accelerometer on floor 4 (one of the default floors) of the intact structure:
/// stuck at its value from 55 s on (after the alarm's baseline is complete), or saturating
/// at a range ±L of 70 % of the channel's peak (clipped from the first excursion beyond it).
/// Reported (`sensor_status`, `sensor_excluded`, `sensors_excluded`), excluded, no alarm;
/// the identifier goes on stepping and, after resettling on the nine others, identifies f2
/// again (stuck: excluded to the end). The clipped sensor is sound between its excursions
/// beyond ±L: it is readmitted after `sensor_readmit` (10 s) of sound samples, excluded at
/// its next clip, readmitted after twice the window, and so on; with `sensor_readmit` 0 it
/// is excluded once, to the end, and f2 identified again on the nine others.
#[test]
fn a_stuck_or_saturated_floor_sensor_is_reported_excluded_and_raises_no_alarm() {
    let data = samples(16_000, 23);
    let peak = data.iter().map(|s| s.1[3].abs()).fold(0.0, f64::max);
    let l = 0.7 * peak;
    for (stuck, readmit) in [(true, 10.0), (false, 10.0), (false, 0.0)] {
        let mut m = new_fmu(&[("sensor_readmit", readmit)]);
        let (mut held, mut status_seen, mut excluded_at) = (None, 0, None);
        let (mut was, mut changes) = (false, Vec::new());
        for (k, s) in data.iter().enumerate() {
            let t = k as f64 * DT;
            let mut s = *s;
            if stuck && t >= 55.0 {
                s.1[3] = *held.get_or_insert(s.1[3]);
            }
            if !stuck {
                s.1[3] = s.1[3].clamp(-l, l);
            }
            step(&mut m, k, &s);
            let o = alarm_outputs(&m);
            assert_eq!(o[0], 0.0, "stuck {stuck}, sample {k}: false alarm");
            status_seen = status_seen.max(m.get_integer(vr::SENSOR_STATUS + 4).unwrap());
            let ex = m.get_boolean(vr::SENSOR_EXCLUDED + 4).unwrap();
            if ex != was {
                changes.push(t);
                was = ex;
            }
            if excluded_at.is_none() && ex {
                excluded_at = Some(t);
            }
            // one update per 20 samples throughout
            assert_eq!(m.get_integer(vr::UPDATES).unwrap() as usize, (k + 1) / 20);
        }
        let t = excluded_at.expect("floor 4 excluded");
        if stuck {
            assert!((55.0..55.15).contains(&t), "excluded at {t} s");
            assert_eq!(status_seen, 1, "reported stuck");
            assert_eq!(changes.len(), 1, "stuck: never readmitted");
        } else if readmit > 0.0 {
            assert_eq!(status_seen, 2, "reported saturated");
            // excluded, readmitted, excluded, readmitted, excluded (measured: 9.9, 23.3,
            // 33.9, 58.2, 73.6 s): each readmission after at least the doubled window
            assert!(changes.len() >= 4, "saturated: {changes:?}");
            for (n, w) in changes.chunks(2).filter(|c| c.len() == 2).enumerate() {
                let need = 10.0 * 2f64.powi(n as i32);
                assert!(w[1] - w[0] >= need, "saturated: {changes:?}");
            }
        } else {
            assert_eq!(status_seen, 2, "reported saturated");
            assert_eq!(changes.len(), 1, "saturated, no readmission: {changes:?}");
        }
        assert_eq!(m.get_integer(vr::SENSORS_EXCLUDED).unwrap(), 1);
        for i in (2..=20).step_by(2).filter(|&i| i != 4) {
            assert!(
                !m.get_boolean(vr::SENSOR_EXCLUDED + i).unwrap(),
                "floor {i}"
            );
        }
        if !stuck && readmit > 0.0 {
            // excluded again at the end, resettling
            continue;
        }
        assert!(
            m.get_boolean(vr::IDENTIFIED + 2).unwrap(),
            "stuck {stuck}: f2 identified at the end (excluded at {t} s)"
        );
        let f2 = m.get_real(vr::F_EST + 2).unwrap();
        assert!((f2 / F2 - 1.0).abs() < 0.05, "stuck {stuck}: f2 {f2}");
    }
}

/// A floor sensor that recovers is readmitted: floor 4 of the intact structure stuck from
/// 20 s to 25 s is excluded at 20.1 s and readmitted 10 s (`sensor_readmit`) after its first
/// sound sample; every output then counts it in again (`sensor_excluded`, `sensors_excluded`,
/// `sensor_status`), the modes resettle for `sensor_resettle` and f2 is identified again
/// within 5 % on all ten floors; no alarm, one update per 20 samples throughout. With
/// `sensor_readmit` 0 it stays excluded; a negative window is refused.
#[test]
fn a_recovered_floor_sensor_is_readmitted_after_the_window() {
    let data = samples(16_000, 23);
    let (from, to) = (20.0, 25.0);
    for readmit in [10.0, 0.0] {
        let mut m = new_fmu(&[("sensor_readmit", readmit)]);
        let mut held = None;
        let (mut was, mut changes) = (false, Vec::new());
        for (k, s) in data.iter().enumerate() {
            let t = k as f64 * DT;
            let mut s = *s;
            if (from..to).contains(&t) {
                s.1[3] = *held.get_or_insert(s.1[3]);
            }
            step(&mut m, k, &s);
            assert_eq!(alarm_outputs(&m)[0], 0.0, "sample {k}: false alarm");
            let ex = m.get_boolean(vr::SENSOR_EXCLUDED + 4).unwrap();
            assert_eq!(
                m.get_integer(vr::SENSORS_EXCLUDED).unwrap(),
                i32::from(ex),
                "sample {k}"
            );
            if ex != was {
                changes.push(t);
                was = ex;
            }
            assert_eq!(m.get_integer(vr::UPDATES).unwrap() as usize, (k + 1) / 20);
        }
        assert!(
            (from..from + 0.15).contains(&changes[0]),
            "excluded at {changes:?}"
        );
        if readmit == 0.0 {
            assert_eq!(changes.len(), 1, "never readmitted: {changes:?}");
            continue;
        }
        assert_eq!(changes.len(), 2, "readmitted once: {changes:?}");
        let back = changes[1] - to;
        assert!(
            (readmit - DT..readmit + 2.0 * DT).contains(&back),
            "readmitted {back} s after the recovery"
        );
        assert_eq!(m.get_integer(vr::SENSOR_STATUS + 4).unwrap(), 0);
        assert!(m.get_boolean(vr::IDENTIFIED + 2).unwrap(), "f2 identified");
        let f2 = m.get_real(vr::F_EST + 2).unwrap();
        assert!((f2 / F2 - 1.0).abs() < 0.05, "f2 {f2}");
    }
    let mut m = common::new_fmu(&[("sensor_readmit", -1.0)]);
    let e = m.exit_initialization().unwrap_err();
    assert!(format!("{e:?}").contains("sensor_readmit"), "{e:?}");
}
