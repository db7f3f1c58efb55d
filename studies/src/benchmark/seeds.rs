//! `cosim benchmark --seeds N`: the criteria as medians over the realisations of the sensor
//! noise.
//!
//! The benchmark's accelerometers carry a random noise (RMS 0.03 V); one run draws one
//! realisation, set by the controller's `seed`. The switching laws (COC above all) turn a
//! different draw into a different switching sequence and so into different spikes of the
//! floor accelerations: one run's J2 is one draw of a random variable (±8 % for COC over ten
//! seeds, docs/benchmark-accuracy.md). With `--seeds N` every system with a controller runs
//! each case with the seeds s = 1…N, and the table reports per case and criterion the median
//! over the seeds,
//!
//! `J̃_j(case) = median_s J_j(case, s)`.
//!
//! Every J1–J14 is one response divided by a normaliser of the same case (or by the seismic
//! weight), so the median of J_j is the median response over the normaliser: the median
//! [`CaseResult`] takes the median of each response on its own. Systems without a controller
//! (uncontrolled, passive) have no noise and run once. `seeds.csv` keeps every seed's J1–J14;
//! `spread.md` gives, for J1–J6, the worst case of the medians next to the range of the
//! per-seed worst case `W_j(s) = max_case J_j(case, s)` and the median's standard error.

use super::report::CaseResult;
use crate::evaluation::{Damage, Normalisers, Responses};
use crate::reference::ensemble::summary;
use cosim_master::io::format_repr;
use std::fmt::Write as _;

/// The runs of one system: `runs[s][c]` is seed s + 1 on case c (one seed for a system
/// without a controller).
pub type SeedRuns = Vec<Vec<CaseResult>>;

fn median(x: impl Iterator<Item = f64>) -> f64 {
    let v: Vec<f64> = x.collect();
    summary(&v).0
}

/// The case result whose every response is the median over `runs` (the runs of one case
/// with different seeds; at least one). Steps, the force trace and the iteration counts are
/// those of the first run; wall time and master overhead are the means.
pub fn median_result(runs: &[CaseResult]) -> Result<CaseResult, String> {
    let first = runs.first().ok_or("no run to take the median of")?;
    let m = |f: fn(&Responses) -> f64| median(runs.iter().map(|r| f(&r.responses)));
    let d = |f: fn(&Damage) -> f64| median(runs.iter().map(|r| f(&r.responses.damage)));
    let responses = Responses {
        peak_drift_ratio: m(|r| r.peak_drift_ratio),
        peak_accel: m(|r| r.peak_accel),
        peak_base_shear: m(|r| r.peak_base_shear),
        rms_drift_ratio: m(|r| r.rms_drift_ratio),
        rms_accel: m(|r| r.rms_accel),
        rms_base_shear: m(|r| r.rms_base_shear),
        damage: Damage {
            peak_ductility: d(|x| x.peak_ductility),
            rms_ductility: d(|x| x.rms_ductility),
            energy_norm: d(|x| x.energy_norm),
            plastic_connections: d(|x| x.plastic_connections),
            run_time: first.responses.damage.run_time,
        },
        peak_disp: m(|r| r.peak_disp),
        peak_vel: m(|r| r.peak_vel),
        peak_device_force: m(|r| r.peak_device_force),
        peak_stroke: m(|r| r.peak_stroke),
        peak_power: m(|r| r.peak_power),
        mean_power: m(|r| r.mean_power),
    };
    let envelope = |f: fn(&CaseResult) -> &Vec<f64>| -> Vec<f64> {
        (0..f(first).len())
            .map(|i| {
                median(
                    runs.iter()
                        .map(|r| f(r).get(i).copied().unwrap_or(f64::NAN)),
                )
            })
            .collect()
    };
    let n = runs.len() as f64;
    Ok(CaseResult {
        case: first.case.clone(),
        responses,
        control: first.control,
        steps: first.steps,
        wall: runs.iter().map(|r| r.wall).sum::<f64>() / n,
        overhead: runs.iter().map(|r| r.overhead).sum::<f64>() / n,
        envelopes: super::report::Envelopes {
            drift_ratio: envelope(|r| &r.envelopes.drift_ratio),
            accel: envelope(|r| &r.envelopes.accel),
        },
        trace: first.trace.clone(),
        tracking: if runs.iter().all(|r| r.tracking.is_some()) {
            Some(median(runs.iter().filter_map(|r| r.tracking)))
        } else {
            None
        },
        iteration: first.iteration,
    })
}

/// The median over the seeds of every case of one system.
pub fn medians(runs: &SeedRuns) -> Result<Vec<CaseResult>, String> {
    let cases = runs.first().map_or(0, Vec::len);
    if runs.iter().any(|r| r.len() != cases) {
        return Err("seeds: every seed must run the same cases".into());
    }
    (0..cases)
        .map(|c| {
            let per_seed: Vec<CaseResult> = runs.iter().map(|r| r[c].clone()).collect();
            median_result(&per_seed)
        })
        .collect()
}

/// `seeds.csv`: system, case, seed, J1–J14 and the tracking error of every run.
pub fn seeds_csv(systems: &[(String, SeedRuns)], norms: &[Normalisers]) -> String {
    let mut s = String::from("system,case,seed");
    for j in 1..=14 {
        write!(s, ",J{j}").unwrap();
    }
    s.push_str(",tracking_error\n");
    for (name, runs) in systems {
        for (k, seed_runs) in runs.iter().enumerate() {
            for (r, n) in seed_runs.iter().zip(norms) {
                write!(s, "{name},{},{}", r.case.id, k + 1).unwrap();
                for x in &r.criteria(n)[..14] {
                    write!(s, ",{}", format_repr(*x)).unwrap();
                }
                let t = r.tracking.map(format_repr).unwrap_or_default();
                writeln!(s, ",{t}").unwrap();
            }
        }
    }
    s
}

/// `spread.md`: per system and J1–J6, the worst case over the cases of the per-case medians
/// (the table's "Max"), and the median, minimum, maximum and the median's standard error of
/// the per-seed worst case.
pub fn spread_md(systems: &[(String, SeedRuns)], norms: &[Normalisers]) -> String {
    let mut s = String::from(
        "| system | seeds | J | worst case of the medians | per-seed worst case: median | min | max | median's standard error [%] |\n\
         |---|---:|---|---:|---:|---:|---:|---:|\n",
    );
    for (name, runs) in systems {
        let Ok(med) = medians(runs) else { continue };
        for j in 0..6 {
            let worst_of_medians = med
                .iter()
                .zip(norms)
                .map(|(r, n)| r.criteria(n)[j])
                .fold(0.0_f64, f64::max);
            let per_seed: Vec<f64> = runs
                .iter()
                .map(|cases| {
                    cases
                        .iter()
                        .zip(norms)
                        .map(|(r, n)| r.criteria(n)[j])
                        .fold(0.0_f64, f64::max)
                })
                .collect();
            let (m, lo, hi, se) = summary(&per_seed);
            writeln!(
                s,
                "| {name} | {} | J{} | {worst_of_medians:.3} | {m:.3} | {lo:.3} | {hi:.3} | {:.1} |",
                runs.len(),
                j + 1,
                100.0 * se
            )
            .unwrap();
        }
    }
    s
}
