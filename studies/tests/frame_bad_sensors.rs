//! A bad floor accelerometer in the frame monitor: stuck (silent), saturated (clipped at its
//! range ±L) or delivering NaN on the top floor of the controller's sensor set is reported
//! excluded and never becomes a damage alarm (El Centro 1.0, intact frame: the truth never
//! reaches the event threshold; 60 s ambient prelude, the alarm's default settings); one
//! that recovers is readmitted after the readmission window of sound samples.
//!
//! Needs the records in `../shared/data/ground-motions` (fails, never skips, without them).

use cosim_studies::monitoring::alarm::{replay, score, truth, Class, Outcome};
use cosim_studies::monitoring::run::{baseline, run, Fault, FaultKind, Run, Sensors};
use cosim_studies::monitoring::{AlarmConfig, Config};
use ground_motion::{Record, Units};
use std::path::Path;

fn record_run(file: &str, scale: f64, fault: Option<Fault>, check: bool) -> Run {
    record_run_readmit(file, scale, fault, check, Sensors::controller().readmit)
}

fn record_run_readmit(
    file: &str,
    scale: f64,
    fault: Option<Fault>,
    check: bool,
    readmit: f64,
) -> Run {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../shared/data/ground-motions");
    let rec = Record::read(dir.join(file), Units::Auto)
        .unwrap_or_else(|e| panic!("record {file} in {}: {e}", dir.display()));
    run(
        &rec.resample(0.005, scale),
        &Sensors {
            seed: 2,
            fault,
            check,
            readmit,
            ..Sensors::controller()
        },
        Config::chosen(10, &baseline()),
    )
    .unwrap()
}

fn faulty_run(fault: Option<Fault>) -> Run {
    record_run("elcentro_1940_ns.txt", 1.0, fault, true)
}

/// Without the check a stuck top-floor sensor can raise the alarm by itself (Northridge 0.5,
/// stuck from 5 s, in the strong motion: the truth stays below the event threshold, and
/// the sound run raises nothing); with it the sensor is excluded at once and nothing is
/// raised.
#[test]
fn a_stuck_sensor_that_would_raise_the_alarm_is_excluded_instead() {
    let file = "northridge_1994_sylmar_360.txt";
    let cfg = AlarmConfig::default();
    let fault = Fault {
        floor: 20,
        kind: FaultKind::Stuck,
        from: 5.0,
    };
    let sound = record_run(file, 0.5, None, true);
    assert!(sound.excluded.is_empty() && !replay(&sound, &cfg).unwrap().alarm);
    assert!(truth(&sound).peak < 0.05, "{:?}", truth(&sound));
    let unchecked = record_run(file, 0.5, Some(fault), false);
    let a = replay(&unchecked, &cfg).unwrap();
    assert!(unchecked.excluded.is_empty() && a.alarm, "{a:?}");
    let checked = record_run(file, 0.5, Some(fault), true);
    assert_eq!(checked.excluded.len(), 1);
    let (floor, t) = checked.excluded[0];
    assert!(
        floor == 20 && (5.0..5.2).contains(&t),
        "{:?}",
        checked.excluded
    );
    let a = replay(&checked, &cfg).unwrap();
    assert!(a.ready && !a.alarm, "{a:?}");
}

#[test]
fn a_stuck_clipped_or_nan_floor_sensor_is_excluded_and_raises_no_alarm() {
    let sound = faulty_run(None);
    assert_eq!(sound.excluded, []);
    let t0 = truth(&sound);
    assert_eq!(t0.class(), Class::Intact, "{t0:?}");
    let cfg = AlarmConfig::default();
    assert!(!replay(&sound, &cfg).unwrap().alarm);
    let peak20 = 2.0; // m/s², below the top floor's peak response to El Centro 1.0
    for (kind, onset) in [
        (FaultKind::Stuck, 10.0..10.2),
        (FaultKind::NonFinite, 10.0..10.01),
        // a sensor of range ±2 m/s² saturates in the strong motion (its onset ignored)
        (FaultKind::Clipped(peak20), 0.0..10.0),
    ] {
        let fault = Fault {
            floor: 20,
            kind,
            from: 10.0,
        };
        // a stuck or NaN sensor never recovers: never readmitted; the clipped one is sound
        // between its excursions beyond ±L and would be (the next test): here without
        // readmission, so that every fault is excluded for good
        let readmit = match kind {
            FaultKind::Clipped(_) => 0.0,
            _ => Sensors::controller().readmit,
        };
        let r = record_run_readmit("elcentro_1940_ns.txt", 1.0, Some(fault), true, readmit);
        assert_eq!(r.readmitted, [], "{kind:?}");
        // reported: floor 20 excluded, when the fault could first be recognised
        assert_eq!(r.excluded.len(), 1, "{kind:?}: {:?}", r.excluded);
        let (floor, t) = r.excluded[0];
        assert!(
            floor == 20 && onset.contains(&t),
            "{kind:?}: excluded at {t} s"
        );
        // the frame's truth is the sound run's (the sensor does not act on the frame)
        assert_eq!(truth(&r), t0);
        // no alarm: the baseline was learnt in the prelude, the data excite, nothing raised
        let a = replay(&r, &cfg).unwrap();
        assert!(a.ready && !a.alarm && a.time == -1.0, "{kind:?}: {a:?}");
        assert_eq!(score(&truth(&r), &a), Outcome::Quiet);
        // not identified while the restarted identifier settles (20 s), then again on the
        // nine sound floors: f2 identified, near its elastic value
        resettles_then_identifies_f2(&r, t, t + 25.0, &format!("{kind:?}"));
    }
}

/// A sensor that recovers is readmitted: floor 20 stuck or NaN from 10 s to 15 s is excluded
/// at once, readmitted after 10 s of sound samples (at 25 s), the identifier restarted on
/// all ten floors; not identified while it resettles (20 s), then f2 within 3 % of its
/// elastic value again; no alarm. With readmission off it stays excluded.
#[test]
fn a_recovered_sensor_is_readmitted_after_the_window() {
    let cfg = AlarmConfig::default();
    for kind in [FaultKind::StuckFor(5.0), FaultKind::NonFiniteFor(5.0)] {
        let fault = Fault {
            floor: 20,
            kind,
            from: 10.0,
        };
        let r = faulty_run(Some(fault));
        assert_eq!(r.excluded.len(), 1, "{kind:?}: {:?}", r.excluded);
        let (floor, t) = r.excluded[0];
        assert!(floor == 20 && (10.0..10.2).contains(&t), "{kind:?}: {t}");
        assert_eq!(r.readmitted.len(), 1, "{kind:?}: {:?}", r.readmitted);
        let (floor, t_in) = r.readmitted[0];
        assert!(
            floor == 20 && (24.99..25.06).contains(&t_in),
            "{kind:?}: readmitted at {t_in} s"
        );
        let a = replay(&r, &cfg).unwrap();
        assert!(a.ready && !a.alarm, "{kind:?}: {a:?}");
        resettles_then_identifies_f2(&r, t_in, t_in + 20.2, &format!("{kind:?}"));
        let never = record_run_readmit("elcentro_1940_ns.txt", 1.0, Some(fault), true, 0.0);
        assert_eq!((never.excluded.len(), never.readmitted.len()), (1, 0));
    }
    // the ±2 m/s² sensor: excluded in the strong motion, readmitted once its samples have
    // stayed sound for the window (each readmission after at least the window, doubled
    // after every earlier one), and no alarm
    let r = faulty_run(Some(Fault {
        floor: 20,
        kind: FaultKind::Clipped(2.0),
        from: 10.0,
    }));
    assert_eq!(r.excluded.len(), 1, "{:?}", r.excluded);
    assert!(!r.readmitted.is_empty(), "clipped: never readmitted");
    assert!(r.readmitted.iter().all(|&(f, _)| f == 20));
    assert!(
        r.readmitted[0].1 - r.excluded[0].1 >= 10.0,
        "{:?} {:?}",
        r.excluded,
        r.readmitted
    );
    for w in r.readmitted.windows(2) {
        assert!(w[1].1 - w[0].1 >= 20.0, "{:?}", r.readmitted);
    }
    let a = replay(&r, &cfg).unwrap();
    assert!(a.ready && !a.alarm, "clipped, readmitted: {a:?}");
}

/// After a restart of the identifier at `restart` (an exclusion or a readmission): f2 not
/// identified while it resettles (20 s), then identified in most rows after `late_from`,
/// their mean within 3 % of the elastic value.
fn resettles_then_identifies_f2(r: &Run, restart: f64, late_from: f64, what: &str) {
    let settle: Vec<_> = r
        .rows
        .iter()
        .filter(|x| x.t > restart + 0.2 && x.t < restart + 19.8)
        .collect();
    assert!(
        !settle.is_empty() && settle.iter().all(|x| x.est[1].is_nan()),
        "{what}"
    );
    let late: Vec<f64> = r
        .rows
        .iter()
        .filter(|x| x.t > late_from)
        .map(|x| x.est[1])
        .collect();
    let ok: Vec<f64> = late.iter().copied().filter(|f| f.is_finite()).collect();
    assert!(
        late.len() > 50 && ok.len() as f64 > 0.8 * late.len() as f64,
        "{what}: f2 identified at {} of {} late rows",
        ok.len(),
        late.len()
    );
    let mean = ok.iter().sum::<f64>() / ok.len() as f64;
    assert!(
        (mean / r.elastic[1] - 1.0).abs() < 0.03,
        "{what}: late mean f2 {mean} vs {}",
        r.elastic[1]
    );
}
