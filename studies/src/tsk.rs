//! TSK training (`cosim tsk train`): evolve one of the thesis's TSK models of the MR damper and
//! write front.csv/png, model.json, validation.csv/png and metrics.txt into the output folder.

use crate::plot::{loops_png, Series};
use std::path::{Path, PathBuf};
use tsk_fuzzy::cases::Case;
use tsk_fuzzy::data::Excitation;
use tsk_fuzzy::train::{train, TrainOptions};

/// What `cosim tsk train` asks for, as given on the command line.
#[derive(Debug, Clone)]
pub struct TrainArgs {
    /// inverse-numerical | forward-accel | inverse-controller | inverse-loop.
    pub case: String,
    /// Output folder.
    pub out: PathBuf,
    /// Seed of the excitations and of the GA.
    pub seed: u64,
    /// Population size.
    pub pop: usize,
    /// Generations.
    pub gens: usize,
    /// Fitness-evaluation threads.
    pub threads: usize,
    /// Excitation family: narrowband | broadband.
    pub excitation: String,
    /// Spacing of the acceleration-lag candidates in lag units of 5 ms.
    pub lag_step: usize,
    /// Clustering space: joint | inputs.
    pub clustering: String,
    /// Reject ratio of the subtractive clustering.
    pub reject: f64,
    /// Folder of the benchmark records for the closed-loop data of `inverse-loop` (None:
    /// the synthetic motion).
    pub records: Option<PathBuf>,
}

/// Parse the options of [`TrainArgs`] and run [`train_cmd`].
pub fn train_from(a: &TrainArgs) -> Result<(), String> {
    if a.case == crate::tsk_loop::CASE {
        let o = crate::tsk_loop::LoopOptions {
            seed: a.seed,
            pop: a.pop,
            gens: a.gens,
            threads: a.threads,
            reject: a.reject,
            records: a.records.clone(),
        };
        return crate::tsk_loop::train(&a.out, &o);
    }
    if a.records.is_some() {
        return Err(format!(
            "--records is read by --case {} only",
            crate::tsk_loop::CASE
        ));
    }
    let joint = match a.clustering.as_str() {
        "joint" => true,
        "inputs" => false,
        c => return Err(format!("unknown clustering {c}; known: joint, inputs")),
    };
    let opt = TrainOptions {
        seed: a.seed,
        pop: a.pop,
        gens: a.gens,
        threads: a.threads,
        excitation: Excitation::parse(&a.excitation)?,
        lag_step: a.lag_step,
        joint,
        reject: a.reject,
        ..TrainOptions::default()
    };
    train_cmd(&a.case, &a.out, &opt)
}

/// Run `cosim tsk train --case CASE`.
pub fn train_cmd(case: &str, out: &Path, opt: &TrainOptions) -> Result<(), String> {
    let case = Case::parse(case)?;
    std::fs::create_dir_all(out).map_err(|e| format!("{}: {e}", out.display()))?;
    let (seed, pop, gens) = (opt.seed, opt.pop, opt.gens);
    let r = train(case, opt, |g, pop| {
        if g % 10 == 0 {
            let best = pop.iter().map(|i| i.f[2]).fold(f64::INFINITY, f64::min);
            eprintln!("generation {g}: best RMSE {best:.4}");
        }
    });
    let w = |name: &str, text: String| {
        let p = out.join(name);
        std::fs::write(&p, text).map_err(|e| format!("{}: {e}", p.display()))
    };
    w("front.csv", r.front_csv())?;
    w("validation.csv", r.series_csv())?;
    w("metrics.txt", r.metrics_text())?;
    r.model.save(&out.join("model.json"))?;
    // Front: RMSE against rules, one curve per number of inputs.
    let mut by_inputs: std::collections::BTreeMap<usize, Vec<(f64, f64)>> = Default::default();
    for i in &r.front {
        by_inputs
            .entry(i.f[0] as usize)
            .or_default()
            .push((i.f[1], i.f[2]));
    }
    let series: Vec<Series> = by_inputs
        .into_iter()
        .map(|(k, mut pts)| {
            pts.sort_by(|a, b| a.0.total_cmp(&b.0));
            Series {
                label: format!("{k} inputs"),
                points: pts,
            }
        })
        .collect();
    let unit = &r.model.output.unit;
    let note = loops_png(
        &out.join("front.png"),
        &format!(
            "Pareto front, {} ({}, seed {seed}, {pop} x {gens})",
            case.name(),
            opt.excitation.name()
        ),
        "rules",
        &format!("training RMSE [{unit}]"),
        &series,
    )?;
    let col = |j: usize| r.series.iter().map(|s| (s[0], s[j])).collect::<Vec<_>>();
    let mut vs = vec![
        Series {
            label: format!("target {}", r.model.output.name),
            points: col(1),
        },
        Series {
            label: "TSK model".into(),
            points: col(2),
        },
    ];
    loops_png(
        &out.join("validation.png"),
        &format!("{}: held-out validation", case.name()),
        "time [s]",
        &format!("{} [{unit}]", r.model.output.name),
        &vs,
    )?;
    if case.inverse() {
        vs = vec![
            Series {
                label: "recorded force".into(),
                points: col(3),
            },
            Series {
                label: "damper driven by TSK voltage".into(),
                points: col(4),
            },
        ];
        loops_png(
            &out.join("validation_force.png"),
            &format!("{}: inverse -> damper chain", case.name()),
            "time [s]",
            "force [kN]",
            &vs,
        )?;
    }
    if let Some(n) = note {
        eprintln!("{n}");
    }
    print!("{}", r.metrics_text());
    println!("wrote {}", out.display());
    Ok(())
}
