//! The damage alarm and the sensor checks measured on the chapter-5 damage cases, through
//! [`crate::online::Online`] (what the FMU runs): UKF and AMFF-RLS with the
//! excitation-aware update, noise added upstream ([`crate::study::measure`]: whole-record
//! RMS, seeded), optionally a sensor fault injected into the measured channels.
//!
//! # Scores ([`score`])
//! Storey s is *damaged* at `t_d,s`, the first time its true stiffness is more than the
//! alarm threshold (10 %) below its initial value. An alarm on a damaged storey at
//! `t ≥ t_d,s` is a detection with delay `t − t_d,s` (the hold included); an alarm before
//! `t_d,s`, or on a storey that is not damaged (every storey of an undamaged variant) is a
//! false alarm; a damaged storey with no alarm at the end, or alarmed early, is a miss.

use super::robust::Case;
use super::Histories;
use crate::online::{Algorithm, InputTiming, Online, Settings, Structure};
use crate::sensors::Status;
use crate::study::{el_centro, measure, simulate, Sampled};
use shear_building::presets::preset;

/// A sensor fault injected into the measured channels (`ch` = floor index from 0; `n` = ag).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Fault {
    None,
    /// The channel holds `value` from `t0` on.
    Stuck {
        ch: usize,
        t0: f64,
        value: f64,
    },
    /// The channel is clipped at `frac` × its peak magnitude (whole record).
    Clip {
        ch: usize,
        frac: f64,
    },
    /// NaN on `[t0, t1)`.
    NanBurst {
        ch: usize,
        t0: f64,
        t1: f64,
    },
}

/// The case's plant, damaged as the thesis's or (`damaged` = false) with its damage
/// events removed.
pub fn plant(
    case: Case,
    damaged: bool,
    record: Option<&std::path::Path>,
) -> Result<Sampled, String> {
    if damaged {
        plant_shifted(case, 0.0, record)
    } else {
        plant_with(case, record, |cfg| cfg.damage.clear())
    }
}

/// The case's plant with every damage event moved `shift` seconds later (the chapter-5
/// damages start at 5 s; a shift tests that a tracking result does not depend on that time).
pub fn plant_shifted(
    case: Case,
    shift: f64,
    record: Option<&std::path::Path>,
) -> Result<Sampled, String> {
    plant_with(case, record, |cfg| {
        for e in cfg.damage.iter_mut() {
            e.t0 += shift;
            e.t1 += shift;
        }
    })
}

fn plant_with(
    case: Case,
    record: Option<&std::path::Path>,
    edit: impl FnOnce(&mut shear_building::config::Config),
) -> Result<Sampled, String> {
    let p = preset(case.preset()).ok_or("preset")?;
    let mut cfg = (p.build)();
    edit(&mut cfg);
    let gm = if p.el_centro_scale > 0.0 {
        let r = record.ok_or("this case is driven by El Centro: give the record file")?;
        Some(el_centro(r, p.el_centro_scale)?)
    } else {
        None
    };
    simulate(cfg, gm.as_ref(), case.dt(), p.duration)
}

/// Settings of `alg` (UKF or AMFF-RLS, excitation-aware) on `case` with the measurement
/// noise standard deviations `sd_a` (mean over the floors) and `sd_ag`.
pub fn settings(case: Case, alg: Algorithm, sd_a: f64, sd_ag: f64) -> Settings {
    let m = case.masses();
    let n = m.len();
    let (th0, p0, fc) = case.start();
    let (k0, c0) = if alg.is_kalman() {
        match case {
            Case::ThreeDof => (vec![3.0e5, 4.0e5, 4.0e5], vec![80.0, 30.0, 30.0]),
            _ => (vec![5.0; 2], vec![0.3; 2]),
        }
    } else {
        (th0[..n].to_vec(), th0[n..].to_vec())
    };
    Settings {
        algorithm: alg,
        input_timing: InputTiming::StepStart,
        structure: Structure::Linear,
        m,
        k0,
        c0,
        bw0: [0.0, 0.5, 1.0],
        hysteresis: false,
        unknown_floor: 0,
        p0,
        lambda_sff: 0.95,
        fc,
        sigma_a: sd_a.max(1e-6),
        sigma_ag: sd_ag,
        noise_ratio: 0.0,
        seed: 1,
        excitation_aware: true,
        bias_compensation: false,
        monitor: Default::default(),
    }
}

/// One run: estimate histories (`k_i`, `sd_k_i` against the truth), per-sample channel
/// status and frozen storeys, and the identifier at the end.
pub struct Run {
    pub h: Histories,
    pub status: Vec<Vec<Status>>,
    pub frozen: Vec<Vec<bool>>,
    pub online: Online,
}

fn inject(f: Fault, ch: usize, t: f64, v: f64, peak: f64) -> f64 {
    match f {
        Fault::Stuck { ch: c, t0, value } if c == ch && t >= t0 => value,
        Fault::Clip { ch: c, frac } if c == ch => v.clamp(-frac * peak, frac * peak),
        Fault::NanBurst { ch: c, t0, t1 } if c == ch && t >= t0 && t < t1 => f64::NAN,
        _ => v,
    }
}

/// Run `alg` on the sampled plant `s` of `case` at `noise` (RMS ratio), `seed`, `fault`.
pub fn run(
    s: &Sampled,
    case: Case,
    alg: Algorithm,
    noise: f64,
    seed: u64,
    fault: Fault,
) -> Result<Run, String> {
    let me = measure(s, noise, seed);
    let n = me.a.len();
    let sd_a = me.sd_a.iter().sum::<f64>() / n as f64;
    let mut o = Online::new(settings(case, alg, sd_a, me.sd_ag))?;
    let peak = |c: &[f64]| c.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let peaks: Vec<f64> = me.a.iter().map(|c| peak(c)).chain([peak(&me.ag)]).collect();
    let mut names: Vec<String> = (1..=n).map(|i| format!("k{i}")).collect();
    names.extend((1..=n).map(|i| format!("sd_k{i}")));
    let nref: Vec<&str> = names.iter().map(String::as_str).collect();
    let mut r = Run {
        h: Histories::new(&nref),
        status: vec![Vec::with_capacity(s.t.len()); n + 1],
        frozen: vec![Vec::with_capacity(s.t.len()); n],
        online: o.clone(),
    };
    for k in 0..s.t.len() {
        let t = s.t[k];
        let a: Vec<f64> = (0..n)
            .map(|i| inject(fault, i, t, me.a[i][k], peaks[i]))
            .collect();
        let ag = inject(fault, n, t, me.ag[k], peaks[n]);
        let p: Vec<f64> = (0..n).map(|i| s.p[i][k]).collect();
        o.step(t, s.dt, &a, ag, &p)?;
        let e = o.estimates();
        let mut est = e.k.clone();
        est.extend(&e.sd_k);
        let mut tr: Vec<f64> = (0..n).map(|i| s.k[i][k]).collect();
        tr.extend(vec![0.0; n]);
        r.h.push(t, &est, &tr);
        let rep = o.report();
        for i in 0..=n {
            r.status[i].push(rep.status[i]);
        }
        for i in 0..n {
            r.frozen[i].push(rep.frozen[i]);
        }
    }
    r.online = o;
    Ok(r)
}

/// Outcome per storey.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Outcome {
    /// Damaged and alarmed after the damage: the delay \[s\].
    Detected(f64),
    /// Damaged, not alarmed (or alarmed before the damage: also a false alarm).
    Missed,
    /// Not damaged, not alarmed.
    Quiet,
    /// Not damaged, alarmed at this time.
    FalseAlarm(f64),
}

/// Score every storey of a run (module docs); `threshold` the alarm's relative drop.
pub fn score(r: &Run, threshold: f64) -> Vec<Outcome> {
    let n = r.frozen.len();
    let rep = r.online.report();
    (0..n)
        .map(|i| {
            let tr = &r.h.truth[r.h.index(&format!("k{}", i + 1))];
            let td = (0..tr.len())
                .find(|&k| tr[k] < (1.0 - threshold) * tr[0])
                .map(|k| r.h.t[k]);
            let at = rep.alarm[i].then_some(rep.alarm_time[i]);
            match (td, at) {
                (Some(td), Some(a)) if a >= td => Outcome::Detected(a - td),
                (Some(_), _) => Outcome::Missed,
                (None, None) => Outcome::Quiet,
                (None, Some(a)) => Outcome::FalseAlarm(a),
            }
        })
        .collect()
}

/// Alarms raised before the damage on damaged storeys (false alarms not in [`score`]).
pub fn early_alarms(r: &Run, threshold: f64) -> usize {
    let rep = r.online.report();
    (0..r.frozen.len())
        .filter(|&i| {
            let tr = &r.h.truth[r.h.index(&format!("k{}", i + 1))];
            let td = (0..tr.len())
                .find(|&k| tr[k] < (1.0 - threshold) * tr[0])
                .map(|k| r.h.t[k]);
            matches!(td, Some(td) if rep.alarm[i] && rep.alarm_time[i] < td)
        })
        .count()
}
