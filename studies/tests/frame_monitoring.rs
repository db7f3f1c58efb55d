//! The online modal identifier on the uncontrolled frame, against the tangent truth.
//!
//! Needs the records in `../shared/data/ground-motions` (fails, never skips, without them).
//! Bounds from the measurements in docs/monitoring.md (controller accelerometers, floors
//! 2, 4, …, 20, noise 0.0294 m/s² RMS, seed 1, 60 s ambient prelude):
//! El Centro 0.5 (elastic throughout): f1 within ±3.3 %, f2 within ±1.4 % of elastic,
//! identified at every step; Northridge 1.0: f1 down to −33.6 % at 5.7 s while hinges yield
//! (3.6–10.8 s); the last 30 s of the ambient prelude: f1 within ±5.7 %, f2 within ±0.6 %.

use cosim_studies::monitoring::alarm::{replay, score, truth, Class, Outcome};
use cosim_studies::monitoring::run::{baseline, run, Run, Sensors};
use cosim_studies::monitoring::{AlarmConfig, Config};
use ground_motion::{Record, Units};
use std::path::Path;

fn seeded_run(file: &str, scale: f64, seed: u64) -> Run {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../shared/data/ground-motions");
    let rec = Record::read(dir.join(file), Units::Auto)
        .unwrap_or_else(|e| panic!("record {file} in {}: {e}", dir.display()));
    let f0 = baseline();
    let r = run(
        &rec.resample(0.005, scale),
        &Sensors {
            seed,
            ..Sensors::controller()
        },
        Config::chosen(10, &f0),
    )
    .unwrap();
    // sound sensors: the bad-sensor check excludes none (the estimates are then the plain
    // identifier's bit for bit)
    assert_eq!(r.excluded, [], "{file} × {scale}, seed {seed}");
    r
}

fn record_run(file: &str, scale: f64) -> Run {
    seeded_run(file, scale, 1)
}

/// Elastic record: every estimate of f1, f2 from the record's start on stays in a band
/// around the elastic frequencies (nothing is flagged), and f1, f2 are identified at most
/// steps. The truth is elastic throughout (an independent check that no hinge yields).
#[test]
fn elcentro_half_stays_in_the_elastic_band() {
    let r = record_run("elcentro_1940_ns.txt", 0.5);
    let rows: Vec<_> = r.rows.iter().filter(|x| x.t >= 0.0).collect();
    assert!(rows.len() > 500);
    assert!(rows.iter().all(|x| x.active == 0 && x.truth == r.elastic));
    for (k, band) in [(0, 0.05), (1, 0.03)] {
        let ok: Vec<f64> = rows
            .iter()
            .map(|x| x.est[k])
            .filter(|f| f.is_finite())
            .collect();
        assert!(
            ok.len() as f64 > 0.95 * rows.len() as f64,
            "f{} identified at {} of {} steps",
            k + 1,
            ok.len(),
            rows.len()
        );
        for f in ok {
            assert!(
                (f / r.elastic[k] - 1.0).abs() < band,
                "f{} = {f} outside ±{band} of {}",
                k + 1,
                r.elastic[k]
            );
        }
    }
}

/// Strong yielding: the f1 estimate drops below 0.9 × elastic while hinges are active
/// (not before the first active hinge, not later than 5 s after the last), and the f2
/// estimate drops below 0.95 × elastic; the ambient prelude before stays in the band.
#[test]
fn northridge_full_shows_the_softening() {
    let r = record_run("northridge_1994_sylmar_360.txt", 1.0);
    let first = r.rows.iter().find(|x| x.active > 0).unwrap().t;
    let last = r.rows.iter().rev().find(|x| x.active > 0).unwrap().t;
    let low = |k: usize, q: f64| {
        r.rows
            .iter()
            .filter(|x| x.est[k] < q * r.elastic[k])
            .map(|x| x.t)
            .collect::<Vec<_>>()
    };
    let f1_low = low(0, 0.9);
    assert!(!f1_low.is_empty(), "f1 never below 0.9 × elastic");
    assert!(
        f1_low.iter().all(|&t| t >= first && t <= last + 5.0),
        "f1 flagged at {f1_low:?}, hinges active {first}–{last} s"
    );
    assert!(!low(1, 0.95).is_empty(), "f2 never below 0.95 × elastic");
    // the last 30 s of the ambient prelude: elastic truth, f1 and f2 identified at most
    // steps and in the elastic band
    let pre: Vec<_> = r.rows.iter().filter(|x| x.t > -30.0 && x.t < 0.0).collect();
    assert!(pre.iter().all(|x| x.active == 0));
    for (k, band) in [(0, 0.08), (1, 0.03)] {
        let ok: Vec<f64> = pre
            .iter()
            .map(|x| x.est[k])
            .filter(|f| f.is_finite())
            .collect();
        assert!(
            ok.len() as f64 > 0.9 * pre.len() as f64,
            "f{} in prelude",
            k + 1
        );
        assert!(
            ok.iter().all(|f| (f / r.elastic[k] - 1.0).abs() < band),
            "f{} in prelude",
            k + 1
        );
    }
}

/// The damage alarm (default settings) on the elastic record, two noise seeds: the truth
/// never loses stiffness, the alarm has learnt its baseline in the ambient prelude, the
/// data excite during the record, and nothing is flagged.
#[test]
fn elcentro_half_raises_no_damage_alarm() {
    for seed in [3, 4] {
        let r = seeded_run("elcentro_1940_ns.txt", 0.5, seed);
        let t = truth(&r);
        assert_eq!(
            (t.peak, t.first_hinge, t.class()),
            (0.0, None, Class::Intact)
        );
        let a = replay(&r, &AlarmConfig::default()).unwrap();
        assert!(a.ready && a.excited, "seed {seed}: {a:?}");
        assert!(!a.alarm && a.time == -1.0, "seed {seed}: {a:?}");
        assert_eq!(score(&t, &a), Outcome::Quiet);
    }
}

/// Northridge 1.0 (the largest windowed-truth loss with Kobe 1.0, ≈ 0.095): detected on two
/// seeds, after the first active hinge and within DELAY_MAX s of it, by mode 2, global,
/// with a size above the threshold and a confidence above z_min.
#[test]
fn northridge_full_raises_the_damage_alarm_in_time() {
    const DELAY_MAX: f64 = 6.0;
    let cfg = AlarmConfig::default();
    for seed in [3, 4] {
        let r = seeded_run("northridge_1994_sylmar_360.txt", 1.0, seed);
        let t = truth(&r);
        assert_eq!(t.class(), Class::Event, "seed {seed}: {t:?}");
        let a = replay(&r, &cfg).unwrap();
        let Outcome::Detected(delay) = score(&t, &a) else {
            panic!("seed {seed}: not detected, {a:?}, truth {t:?}");
        };
        assert!(
            (0.0..DELAY_MAX).contains(&delay),
            "seed {seed}: delay {delay}"
        );
        assert!(a.mode == 2 && a.region == 0, "{a:?}");
        assert!(a.size > cfg.threshold && a.confidence > cfg.z_min, "{a:?}");
    }
}
