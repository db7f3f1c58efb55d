//! The loop-aware inverse TSK model of TSKInv (`cosim tsk train --case inverse-loop`).
//!
//! The `inverse-controller` case learns v(T) against F(T) on an open-loop record, a force
//! the voltage v(T) cannot have produced yet (the coil filter u̇ = −η(u − v), η = 100 s⁻¹,
//! and the Bouc–Wen state delay the force by a control period and more). Here the target is
//! the voltage sent at the sample t_k and the force input is the force it produces one
//! period later, F(t_k + Δ), which in the controller is the LQG's desired force for
//! T = t_k + Δ; every other input is a measurement the controller has at t_k ([`chain`]).
//!
//! **Data** ([`data`]): the open-loop narrow-band record of the other cases (10,000 samples)
//! and the closed loop of the 20-storey benchmark (monolithic reference, primary LQG, COC
//! and MaxMin, the synthetic motion or, with `--records`, El Centro 1.0 and Hachinohe 1.0),
//! its strokes replayed with a persistently exciting voltage, strided to ≤ 15,000 rows (the
//! open-loop record every other row).
//!
//! **Evolution** as the other cases (NSGA-II over inputs, radii and the output radius; joint
//! subtractive clustering, FCM, least squares). **Choice**: among the final front's members
//! with ≤ 7 inputs and ≤ 19 rules (the thesis's controller model), refitted by QR, the one
//! whose chain inverse → damper, run as the controller runs it ([`chain::chain_sums`]), tracks
//! the real LQG demand of the training closed loop best, ‖F − f_des‖/‖f_des‖.
//! **Held-out**: the same chain on the closed loop of COC on the synthetic motion at 1.5
//! (an intensity no training run used).

pub mod chain;
pub mod data;

use nsga2::{Config, Individual, Rng};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::Instant;
use tsk_fuzzy::evolve::{decode, output_radius, pareto_front, RadiusRange, StructureProblem};
use tsk_fuzzy::fit::FitOptions;
use tsk_fuzzy::ls::LsMethod;
use tsk_fuzzy::model::TskModel;
use tsk_fuzzy::subclust::SubclustOptions;

/// The case name on the command line.
pub const CASE: &str = "inverse-loop";

/// Controller codes of the laws whose closed loops give the training data.
const LAWS: [(i32, &str); 2] = [(2, "coc"), (4, "maxmin")];
/// Closed-loop rows kept (strided). With the open-loop record at every other row, two
/// thirds of the rows are closed-loop ones: held-out chain tracking 1.18 against 1.56 with
/// 10,000 rows of each (docs/tsk.md).
const CLOSED_ROWS: usize = 15_000;
/// Stride of the open-loop rows.
const OPEN_STRIDE: usize = 2;
/// Open-loop samples.
const OPEN_ROWS: usize = 10_000;
/// Inputs and rules allowed for the choice (the thesis's controller model: 7, 19).
const MAX_INPUTS: f64 = 7.0;
const MAX_RULES: f64 = 19.0;

/// Options of [`train`].
#[derive(Debug, Clone)]
pub struct LoopOptions {
    /// Seed of the open-loop record, the exciting voltage and the GA.
    pub seed: u64,
    /// Population size.
    pub pop: usize,
    /// Generations.
    pub gens: usize,
    /// Fitness-evaluation threads (results do not depend on it).
    pub threads: usize,
    /// Reject ratio of the subtractive clustering.
    pub reject: f64,
    /// Records folder (None: the synthetic motion).
    pub records: Option<PathBuf>,
}

/// Evolve, choose and validate; write front.csv, model.json, metrics.txt, tracking.csv.
pub fn train(out: &Path, opt: &LoopOptions) -> Result<(), String> {
    std::fs::create_dir_all(out).map_err(|e| format!("{}: {e}", out.display()))?;
    let (train_cases, held_out) = data::cases(opt.records.as_ref());
    let recs = opt.records.as_deref();
    let mut rng = Rng::new(opt.seed ^ 0x6c6f_6f70);
    let open = data::open_loop(opt.seed, OPEN_ROWS);
    let (mut as_run, mut excited) = (Vec::new(), Vec::new());
    for case in &train_cases {
        for &(law, name) in &LAWS {
            eprintln!("closed loop: {name} on {}", case.id);
            for r in data::closed_loop(law, case, recs)? {
                excited.push(data::excited(&r, &mut rng)?);
                as_run.push(r);
            }
        }
    }
    let n_closed: usize = excited.iter().map(|r| r.x.len()).sum();
    let stride = n_closed.div_ceil(CLOSED_ROWS).max(1);
    let mut parts = vec![(&open, OPEN_STRIDE)];
    parts.extend(excited.iter().map(|r| (r, stride)));
    let ds = chain::dataset(&parts);
    eprintln!(
        "{} rows (open loop every {OPEN_STRIDE}nd of {OPEN_ROWS}, closed loop every {stride}th of {n_closed})",
        ds.len()
    );
    let fit_opt = FitOptions {
        joint: true,
        subclust: SubclustOptions {
            reject: opt.reject,
            ..SubclustOptions::default()
        },
        ..FitOptions::default()
    };
    let problem = StructureProblem::new(&ds, fit_opt, RadiusRange::default());
    let cfg = Config {
        pop_size: opt.pop,
        generations: opt.gens,
        seed: opt.seed,
        threads: opt.threads,
        ..Config::default()
    };
    let t0 = Instant::now();
    let outcome = nsga2::run(&problem, &cfg, |g, pop: &[Individual]| {
        if g % 10 == 0 {
            let best = pop.iter().map(|i| i.f[2]).fold(f64::INFINITY, f64::min);
            eprintln!("generation {g}: best RMSE {best:.4}");
        }
    });
    let ga_seconds = t0.elapsed().as_secs_f64();
    let front = pareto_front(&outcome);
    let qr = FitOptions {
        ls: LsMethod::Qr,
        ..fit_opt
    };
    // the selection: chain tracking on the as-run training closed loops
    let mut best: Option<(f64, TskModel, f64, &Individual)> = None;
    let mut front_rows =
        String::from("inputs,rules,rmse,chain_tracking_train,selected,radii,output_radius\n");
    for ind in &front {
        let (sel, radii) = decode(&ind.x);
        let names: Vec<&str> = sel.iter().map(|&j| ds.names[j].as_str()).collect();
        let r: Vec<String> = radii.iter().map(|v| format!("{v:.4}")).collect();
        let ry = output_radius(&ind.x).map_or(String::new(), |v| format!("{v:.4}"));
        let eligible = ind.f[0] >= 1.0 && ind.f[0] <= MAX_INPUTS && ind.f[1] <= MAX_RULES;
        let mut track = f64::NAN;
        if eligible {
            if let Some(f) = problem.fit_chromosome(&ind.x, &qr) {
                track = chain::chain_tracking(&f.model, &as_run)?;
                if best.as_ref().is_none_or(|b| track < b.0) {
                    best = Some((track, f.model, f.rmse, ind));
                }
            }
        }
        let _ = writeln!(
            front_rows,
            "{},{},{},{},{},{},{}",
            ind.f[0],
            ind.f[1],
            ind.f[2],
            track,
            names.join(" "),
            r.join(" "),
            ry
        );
    }
    let (track_train, mut model, rmse, pick) =
        best.ok_or("no front member with 1-7 inputs and <= 19 rules fits")?;
    eprintln!("held-out closed loop: coc on {}", held_out.id);
    let held = data::closed_loop(2, &held_out, recs)?;
    let track_held = chain::chain_tracking(&model, &held)?;
    let ideal = held
        .iter()
        .map(data::demand_replay)
        .collect::<Result<Vec<_>, _>>()?;
    let mut metrics: Vec<(String, f64)> = vec![
        ("inputs".into(), model.inputs.len() as f64),
        ("rules".into(), model.rules.len() as f64),
        ("train_rmse".into(), rmse),
        ("ga_seconds".into(), ga_seconds),
        ("evaluations".into(), outcome.evaluations as f64),
        ("rows".into(), ds.len() as f64),
        ("closed_loop_stride".into(), stride as f64),
        ("train_chain_tracking".into(), track_train),
        (
            "train_law_tracking".into(),
            chain::recorded_tracking(&as_run),
        ),
        ("heldout_chain_tracking".into(), track_held),
        (
            "heldout_coc_tracking".into(),
            chain::recorded_tracking(&held),
        ),
        (
            "heldout_one_period_ideal_tracking".into(),
            chain::recorded_tracking(&ideal),
        ),
    ];
    let (sel, radii) = decode(&pick.x);
    model.meta = serde_json::json!({
        "case": CASE,
        "seed": opt.seed, "population": opt.pop, "generations": opt.gens,
        "lag_unit_s": data::DT,
        "lag_definition": "lag k = k * lag_unit_s seconds before T; T = the sample + one control period (the instant the desired force refers to); Fd(T) was trained as the force one period after the voltage is sent",
        "training": {
            "open_loop": format!("narrow-band excitation, seed {}, {OPEN_ROWS} samples at {} s, every {OPEN_STRIDE}nd row", opt.seed, data::DT),
            "closed_loop": format!("monolithic reference, primary LQG, laws coc and maxmin, cases {}, strokes replayed with the exciting voltage, every {stride}th row",
                train_cases.iter().map(|c| c.id.as_str()).collect::<Vec<_>>().join(", ")),
            "rows": ds.len(),
        },
        "held_out": format!("coc closed loop on {}", held_out.id),
        "subclust_reject": opt.reject,
        "clustering": "joint input-output",
        "output_radius": output_radius(&pick.x),
        "radii": radii,
        "selected_candidates": sel.iter().map(|&j| ds.names[j].clone()).collect::<Vec<_>>(),
        "choice": "lowest chain tracking error on the training closed loops among front members with <= 7 inputs, <= 19 rules",
        "metrics": metrics.iter().map(|(k, v)| (k.clone(), serde_json::json!(v))).collect::<serde_json::Map<_, _>>(),
    });
    metrics.sort_by(|a, b| a.0.cmp(&b.0));
    let text: String = metrics
        .iter()
        .map(|(k, v)| format!("{k} = {v:.6}\n"))
        .collect();
    let w = |name: &str, t: &str| {
        let p = out.join(name);
        std::fs::write(&p, t).map_err(|e| format!("{}: {e}", p.display()))
    };
    w("front.csv", &front_rows)?;
    w("metrics.txt", &text)?;
    model.save(&out.join("model.json"))?;
    print!("{text}");
    println!("wrote {}", out.display());
    Ok(())
}
