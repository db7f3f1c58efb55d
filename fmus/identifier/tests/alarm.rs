//! The damage alarm and the sensor checks on the chapter-5 damage cases (two seeds each),
//! through the online identifier the FMU runs. The truth is the simulated structure's own
//! stiffness history (`shear-building` presets 5–7 with and without their damage events).
//! Needs `../shared/data/ground-motions/elcentro_1940_ns.txt` beside the repository (a
//! missing record fails, it does not skip). Bounds: measured over seeds 1–10
//! (`results/identification/alarm/`), with a margin.

use identifier::online::{Algorithm, Online};
use identifier::sensors::Status;
use identifier::studies::alarm::{plant, run, score, settings, Fault, Outcome, Run};
use identifier::studies::robust::Case;
use identifier::study::{measure, EL_CENTRO_FILE};
use std::path::PathBuf;

fn record() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../../shared/data/ground-motions")
        .join(EL_CENTRO_FILE)
}

const THR: f64 = 0.10;

fn any_alarm(r: &Run) -> bool {
    r.online.report().alarm.iter().any(|a| *a)
}

#[test]
fn real_drops_are_detected_within_the_measured_delay_and_undamaged_variants_never_alarm() {
    // (case, estimator, noise levels, largest delay over seeds 1-10 + margin)
    let cases = [
        (Case::TwoDof1, Algorithm::Ukf, vec![0.01, 0.03, 0.05], 3.5),
        (Case::TwoDof2, Algorithm::Ukf, vec![0.01, 0.03, 0.05], 3.5),
        (Case::TwoDof1, Algorithm::Amff, vec![0.01, 0.03], 3.5),
        (Case::ThreeDof, Algorithm::Amff, vec![0.01], 3.5),
    ];
    for (case, alg, noises, bound) in cases {
        let dam = plant(case, true, Some(&record())).expect("plant");
        let und = plant(case, false, Some(&record())).expect("plant");
        for &noise in &noises {
            for seed in [1, 2] {
                let r = run(&dam, case, alg, noise, seed, Fault::None).unwrap();
                for (i, o) in score(&r, THR).iter().enumerate() {
                    match o {
                        Outcome::Detected(d) => assert!(
                            *d <= bound,
                            "{} {alg:?} {noise} seed {seed} storey {}: delay {d}",
                            case.name(),
                            i + 1
                        ),
                        Outcome::Quiet => {}
                        o => panic!("{} {alg:?} {noise} seed {seed}: {o:?}", case.name()),
                    }
                }
                let r = run(&und, case, alg, noise, seed, Fault::None).unwrap();
                assert!(
                    !any_alarm(&r),
                    "{} undamaged {alg:?} {noise} seed {seed}: {:?}",
                    case.name(),
                    r.online.report()
                );
                // the baseline is the undamaged stiffness within 10 %
                for (i, kr) in r.online.k_ref().iter().enumerate() {
                    let k0 = r.h.truth[i][0];
                    let kr = kr.expect("baseline");
                    assert!((kr / k0 - 1.0).abs() < 0.10, "k_ref {kr} vs {k0}");
                }
            }
        }
    }
}

/// First and last time channel `c` is reported `st`.
fn span(r: &Run, c: usize, st: Status) -> Option<(f64, f64)> {
    let s = &r.status[c];
    let a = s.iter().position(|x| *x == st)?;
    let b = s.iter().rposition(|x| *x == st)?;
    Some((r.h.t[a], r.h.t[b]))
}

/// Largest |relative error| of `k{i}` over `t ≥ t0`.
fn worst(r: &Run, i: usize, t0: f64) -> f64 {
    (0..r.h.t.len())
        .filter(|&k| r.h.t[k] >= t0)
        .map(|k| (r.h.est[i][k] / r.h.truth[i][k] - 1.0).abs())
        .fold(0.0, f64::max)
}

#[test]
fn bad_sensors_are_reported_excluded_frozen_and_never_alarm() {
    let case = Case::TwoDof1;
    let dt = case.dt();
    let und = plant(case, false, Some(&record())).expect("plant");
    let dam = plant(case, true, Some(&record())).expect("plant");
    for alg in [Algorithm::Ukf, Algorithm::Amff] {
        for seed in [1, 2] {
            let clean = run(&und, case, alg, 0.03, seed, Fault::None).unwrap();
            // channel 2 stuck at 0 from 8 s: status 1 once the 0.5 s window has passed
            let f = Fault::Stuck {
                ch: 1,
                t0: 8.0,
                value: 0.0,
            };
            for (s, damaged) in [(&und, false), (&dam, true)] {
                let r = run(s, case, alg, 0.03, seed, f).unwrap();
                let (a, b) = span(&r, 1, Status::Stuck).expect("reported stuck");
                assert!((a - 8.5).abs() <= 1.5 * dt && b >= 29.99, "stuck {a}..{b}");
                assert!(r.status[0].iter().all(|s| *s == Status::Ok));
                // excluded once the run is longer than 0.1 s (8.10 s), its earlier samples
                // processed again without it: from then on storey 2 is frozen, k2 and its sd
                // held at their values before 8 s
                let k8 = (8.1 / dt).round() as usize;
                assert!(r.frozen[1][k8..].iter().all(|f| *f), "{alg:?}: not frozen");
                let (k2, sd2) = (&r.h.est[1], &r.h.est[3]);
                // (held to round-off: the UKF's predicted mean of an unchanged parameter)
                let moved = k2[k8..].iter().map(|v| (v / k2[k8] - 1.0).abs());
                let moved = moved.fold(0.0, f64::max);
                assert!(moved < 1e-9, "{alg:?}: k2 moved by {moved:e}");
                assert!(sd2[k8..].windows(2).all(|w| w[1] >= w[0] * (1.0 - 1e-9)));
                let rep = r.online.report();
                assert!(!rep.alarm[0], "{alg:?} damaged {damaged}: storey 1 alarmed");
                if !damaged {
                    assert!(!any_alarm(&r), "{alg:?} seed {seed}: {rep:?}");
                    // the Kalman filter keeps identifying storey 1 from channel 1 alone
                    if alg == Algorithm::Ukf {
                        assert!(
                            worst(&r, 0, 10.0) <= worst(&clean, 0, 10.0) + 0.02,
                            "k1 off by {} (clean {})",
                            worst(&r, 0, 10.0),
                            worst(&clean, 0, 10.0)
                        );
                    }
                }
            }
            // channel 1 clipped at 60 % of its peak: saturated from its second plateau on
            let r = run(
                &und,
                case,
                alg,
                0.03,
                seed,
                Fault::Clip { ch: 0, frac: 0.6 },
            )
            .unwrap();
            let (a, _) = span(&r, 0, Status::Saturated).expect("reported saturated");
            assert!(a < 3.0, "saturation reported at {a}");
            assert!(!any_alarm(&r), "{alg:?} clipped: {:?}", r.online.report());
            assert!(r.h.est.iter().all(|c| c.iter().all(|v| v.is_finite())));
            // NaN bursts on channel 2 and on ag: status 3 exactly while they last
            for ch in [1, 2] {
                let f = Fault::NanBurst {
                    ch,
                    t0: 8.0,
                    t1: 8.3,
                };
                let r = run(&und, case, alg, 0.03, seed, f).unwrap();
                let (a, b) = span(&r, ch, Status::NonFinite).expect("reported");
                assert!((a - 8.0).abs() < 0.5 * dt && (b - 8.29).abs() < 0.5 * dt);
                assert!(r.h.est.iter().all(|c| c.iter().all(|v| v.is_finite())));
                assert!(
                    !any_alarm(&r),
                    "{alg:?} NaN on {ch}: {:?}",
                    r.online.report()
                );
                if alg == Algorithm::Ukf {
                    for i in 0..2 {
                        assert!(worst(&r, i, 10.0) <= worst(&clean, i, 10.0) + 0.02);
                    }
                }
            }
        }
    }
}

#[test]
fn with_healthy_sensors_the_checks_change_nothing() {
    let case = Case::TwoDof1;
    let s = plant(case, true, Some(&record())).expect("plant");
    for alg in [Algorithm::Ukf, Algorithm::Amff] {
        let me = measure(&s, 0.03, 1);
        let mut on = settings(case, alg, 0.03, me.sd_ag);
        let mut off = on.clone();
        on.monitor.sensor_check = true;
        off.monitor.sensor_check = false;
        let (mut a, mut b) = (Online::new(on).unwrap(), Online::new(off).unwrap());
        for k in 0..s.t.len() {
            let y = [me.a[0][k], me.a[1][k]];
            a.step(s.t[k], s.dt, &y, me.ag[k], &[0.0, 0.0]).unwrap();
            b.step(s.t[k], s.dt, &y, me.ag[k], &[0.0, 0.0]).unwrap();
            assert_eq!(a.estimates().k, b.estimates().k, "{alg:?} at {}", s.t[k]);
            assert_eq!(a.estimates().sd_k, b.estimates().sd_k);
        }
        assert_eq!(a.report().n_bad, 0);
    }
}
