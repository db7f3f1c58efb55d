//! The sensor-noise ensemble (`cosim accuracy ensemble`): J1–J6 over the realisations of the
//! accelerometers' noise.
//!
//! The benchmark defines the measurement noise as a random process (RMS 0.03 V per
//! accelerometer, [`controller::sensors::SensorSpec`]); a run draws one realisation of it, set by the
//! controller's `seed`. For the smooth systems (passive, active, MaxMin) the criteria hardly
//! depend on the realisation. COC switches every storey between 0 and V_max on the sign of
//! (f_des − f)·f, and a decision near that threshold flips with any perturbation — another
//! noise draw, another step size, another coupling — and moves a force jump, i.e. a spike
//! of the floor accelerations: its peak-acceleration criteria scatter from run to run. A
//! single run's J2 is then one draw of a random variable, and what is a number of the
//! physics is its distribution. For each run kind (the monolithic reference at every step h
//! of `steps`, the co-simulation at the coupling step of every scheme), each seed s = 1…N
//! gives the worst case over the cases, `W_j(s) = max_case J_j(case, s)`; the study reports
//! per run kind the median, minimum and maximum of `W_j` over the seeds and the change of the
//! median (%) against the reference at the finest h. With N seeds the median's own sampling
//! scatter is about 1.25 σ/√N (σ the seeds' standard deviation), reported as `J_j_median_se_pct`.

use super::run_cases;
use super::study::{
    cosim_spec, criteria, f4, pct, reference_settings, rel, run_spec, scheme_label, worst, Inputs,
    Table,
};
use crate::benchmark::systems::{self, Steps, Variant};
use crate::benchmark::CaseResult;
use crate::evaluation::Criteria;
use cosim_master::algorithm::Algorithm;
use cosim_master::system::Value;

/// One run kind of the ensemble: the reference at step h, or the co-simulation at coupling
/// step h with `scheme`.
#[derive(Debug, Clone, Copy)]
pub enum Run {
    /// The monolithic reference at this step h.
    Reference(f64),
    /// The co-simulation at this coupling step h with this exchange.
    Cosim(f64, Algorithm),
}

impl Run {
    fn name(&self) -> String {
        match self {
            Run::Reference(_) => "reference".into(),
            Run::Cosim(_, a) => format!("co-simulation {}", scheme_label(*a)),
        }
    }

    fn h(&self) -> f64 {
        match self {
            Run::Reference(h) | Run::Cosim(h, _) => *h,
        }
    }
}

/// Median, minimum, maximum and the median's standard error (relative to the median) of `x`.
pub fn summary(x: &[f64]) -> (f64, f64, f64, f64) {
    let mut v = x.to_vec();
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n == 0 {
        return (f64::NAN, f64::NAN, f64::NAN, f64::NAN);
    }
    let median = if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    };
    let mean = v.iter().sum::<f64>() / n as f64;
    let sd = if n > 1 {
        (v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1) as f64).sqrt()
    } else {
        0.0
    };
    // the median of n normal draws has a standard error of ≈ 1.2533 σ / √n
    let se = 1.2533 * sd / (n as f64).sqrt() / median.abs();
    (median, v[0], v[n - 1], se)
}

fn one_seed(
    v: Variant,
    run: &Run,
    t: f64,
    seed: u64,
    i: &Inputs,
) -> Result<Vec<CaseResult>, String> {
    match *run {
        Run::Reference(h) => {
            let mut s = reference_settings(h, t, i);
            s.seed = seed;
            run_cases(v, &i.cases, &s, i.jobs)
        }
        Run::Cosim(h, algorithm) => {
            let steps = Steps {
                coupling: h,
                control: t,
            };
            let mut spec = cosim_spec(v, steps, i)?;
            if spec.find(systems::CONTROLLER).is_some() {
                let seed = i32::try_from(seed).map_err(|_| format!("seed {seed} beyond i32"))?;
                spec.param(systems::CONTROLLER, "seed", Value::Integer(seed));
            }
            run_spec(&spec, algorithm, i)
        }
    }
}

/// The ensemble over seeds 1…`seeds` of every system for every run kind of `runs` (control
/// step `t`); see the module docs. The change of the median is taken against the reference
/// with the smallest h among `runs` (there must be one).
pub fn ensemble(
    systems: &[Variant],
    runs: &[Run],
    t: f64,
    seeds: u64,
    i: &Inputs,
) -> Result<Table, String> {
    if seeds == 0 {
        return Err("--seeds: at least one seed".into());
    }
    let finest = runs
        .iter()
        .enumerate()
        .filter(|(_, r)| matches!(r, Run::Reference(_)))
        .min_by(|a, b| a.1.h().total_cmp(&b.1.h()))
        .map(|(k, _)| k)
        .ok_or("the ensemble needs a reference run (--steps) to compare the medians with")?;
    let j6 = ["J1", "J2", "J3", "J4", "J5", "J6"];
    let mut header: Vec<String> = ["system", "run", "h_s", "seeds"]
        .iter()
        .map(|s| s.to_string())
        .collect();
    for j in j6 {
        header.extend([
            format!("{j}_median"),
            format!("{j}_min"),
            format!("{j}_max"),
            format!("{j}_median_se_pct"),
            format!("{j}_median_change_pct"),
        ]);
    }
    header.push("wall_s_per_case".into());
    let mut tab = Table {
        header,
        rows: Vec::new(),
    };
    for &v in systems {
        // W[run][seed][j]: the worst case over the cases
        let mut w: Vec<Vec<[f64; 6]>> = Vec::new();
        let mut walls = Vec::new();
        for run in runs {
            let mut per_seed = Vec::new();
            let mut wall = 0.0;
            for seed in 1..=seeds {
                let r = one_seed(v, run, t, seed, i)?;
                wall += r.iter().map(|c| c.wall).sum::<f64>() / r.len().max(1) as f64;
                let c: Vec<Criteria> = criteria(&r, &i.normalisers);
                per_seed.push(std::array::from_fn(|j| worst(&c, j)));
            }
            eprintln!(
                "ensemble {} {} h = {} s, T = {t} s: {seeds} seed(s), {:.1} s per case",
                v.name(),
                run.name(),
                run.h(),
                wall / seeds as f64
            );
            w.push(per_seed);
            walls.push(wall / seeds as f64);
        }
        let col = |k: usize, j: usize| w[k].iter().map(|x| x[j]).collect::<Vec<_>>();
        let fine: Vec<f64> = (0..6).map(|j| summary(&col(finest, j)).0).collect();
        for (k, run) in runs.iter().enumerate() {
            let mut row = vec![
                v.name().to_string(),
                run.name(),
                run.h().to_string(),
                seeds.to_string(),
            ];
            for (j, fine_j) in fine.iter().enumerate() {
                let (med, lo, hi, se) = summary(&col(k, j));
                row.extend([f4(med), f4(lo), f4(hi), pct(se), pct(rel(med, *fine_j))]);
            }
            row.push(format!("{:.1}", walls[k]));
            tab.rows.push(row);
        }
    }
    Ok(tab)
}

#[cfg(test)]
mod tests {
    use super::summary;

    #[test]
    fn summary_of_odd_and_even_samples() {
        let (m, lo, hi, _) = summary(&[3.0, 1.0, 2.0]);
        assert_eq!((m, lo, hi), (2.0, 1.0, 3.0));
        let (m, lo, hi, se) = summary(&[4.0, 1.0, 2.0, 3.0]);
        assert_eq!((m, lo, hi), (2.5, 1.0, 4.0));
        // sd of 1..4 is 1.2910; se = 1.2533 · 1.2910 / 2 / 2.5
        assert!((se - 1.2533 * 1.290_994_4 / 2.0 / 2.5).abs() < 1e-6);
        let (m, _, _, se) = summary(&[5.0]);
        assert_eq!((m, se), (5.0, 0.0));
        assert!(summary(&[]).0.is_nan());
    }
}
