//! `cosim accuracy`: the monolithic reference of the 20-storey benchmark and the accuracy
//! studies around it (its convergence in h, J1–J6 against the control step, the
//! co-simulation's coupling error).

use super::number_list;
use clap::Args;
use cosim_studies::benchmark::{self as bm, sources, systems::Variant};
use cosim_studies::reference::study::{self, Inputs};
use std::path::PathBuf;

#[derive(Args)]
pub struct AccuracyArgs {
    /// convergence (the reference at every --steps h, fixed --control-step), rate (J1-J6
    /// against every --control-steps T: reference at --reference-step and Gauss-Seidel
    /// co-simulation at --coupling-step) or coupling (co-simulation at every --steps h and
    /// --algorithms scheme against the reference at --reference-step, same --control-step) or
    /// diagnose (the reference at --reference-step: J2 read every step and every
    /// --output-steps, energy share above 20 Hz of the floor accelerations) or switching
    /// (the reference at --reference-step: the peak floor acceleration split into its
    /// device-force and frame terms, force jumps per control step, force delivered against
    /// the demand, time series and plots around the peak) or modes (the frame's modes and
    /// their Rayleigh damping ratios) or yielding (the reference at --reference-step with the
    /// frame's yield stresses scaled by every --yield-scales factor, each system normalised by
    /// the uncontrolled run of the same frame) or ensemble (J1-J6 over --seeds realisations of the
    /// accelerometers' noise: the reference at every --steps h and, with --coupling-step > 0,
    /// the co-simulation at that step with every --algorithms scheme; median, range and the
    /// median's change against the finest reference h).
    pub study: String,
    /// Systems, comma-separated: passive-off, passive-on, coc, mcoc, maxmin, tskinv, active, ...
    #[arg(long, default_value = "passive-on,coc")]
    pub systems: String,
    /// Folder of the ten benchmark records (default: COSIM_RECORDS).
    #[arg(long)]
    pub records: Option<String>,
    /// all, or ids such as elcentro-1.0,northridge-1.0 (yielding also takes synthetic-0.5,
    /// synthetic-1.0, synthetic-1.5, the demo's synthetic motion; its all includes them).
    #[arg(long, default_value = "elcentro-1.0,northridge-1.0")]
    pub cases: String,
    /// Steps h [s], comma-separated (convergence: the reference's; coupling: the
    /// co-simulation's coupling steps).
    #[arg(long, default_value = "0.005,0.002,0.001,0.0005,0.00025")]
    pub steps: String,
    /// Control step T [s] (convergence, coupling).
    #[arg(long = "control-step", default_value_t = cosim_studies::benchmark::systems::DEFAULT_CONTROL_STEP)]
    pub control_step: f64,
    /// Control steps T [s], comma-separated (rate).
    #[arg(long = "control-steps", default_value = "0.01,0.005,0.0025,0.001")]
    pub control_steps: String,
    /// The reference's integration step [s] (rate, coupling).
    #[arg(long = "reference-step", default_value_t = 0.0005)]
    pub reference_step: f64,
    /// The co-simulation's coupling step [s] (rate; 0: reference only).
    #[arg(long = "coupling-step", default_value_t = 0.0005)]
    pub coupling_step: f64,
    /// Exchange schemes, comma-separated (coupling): jacobi, gauss-seidel,
    /// iterated-gauss-seidel, or iterated-gauss-seidel:RTOL[:MAX[:linear|hold]] (relative
    /// coupling tolerance, most sweeps per step, predictor).
    #[arg(long, default_value = "jacobi,gauss-seidel")]
    pub algorithms: String,
    /// Uncontrolled normalisers (default: COSIM_NORMALISERS, else
    /// results/uncontrolled/normalisers.csv as `cosim benchmark` finds it).
    #[arg(long)]
    pub normalisers: Option<PathBuf>,
    /// Folder of the packed FMUs for the co-simulation runs (default: COSIM_FMUS, else ./dist,
    /// else dist/ of the executable's layout).
    #[arg(long)]
    pub fmus: Option<PathBuf>,
    /// Output steps [s], comma-separated (diagnose: J2 read every such step).
    #[arg(long = "output-steps", default_value = "0.005,0.01")]
    pub output_steps: String,
    /// Newmark gamma of the reference's frame (beta = (gamma + 1/2)^2/4): above 1/2 the
    /// integrator damps high frequencies numerically (an experiment; default 0.5, average
    /// acceleration).
    #[arg(long = "newmark-gamma", default_value_t = 0.5)]
    pub newmark_gamma: f64,
    /// Factors on the frame's yield stresses, comma-separated (yielding; 1: the benchmark
    /// frame, 1e6: a frame that never yields; COLUMNSxBEAMS such as 1x1.4 scales the
    /// columns' and the beams' apart).
    #[arg(long = "yield-scales", default_value = "1,1e6")]
    pub yield_scales: String,
    /// Half width [s] of the time series written around the peak (switching).
    #[arg(long, default_value_t = 0.15)]
    pub window: f64,
    /// Noise realisations of the ensemble: seeds 1..=N of the accelerometers' noise.
    #[arg(long, default_value_t = 10)]
    pub seeds: u64,
    /// Cases run in parallel.
    #[arg(long, default_value_t = 1)]
    pub jobs: usize,
    /// Output folder.
    #[arg(long, default_value = "out/accuracy")]
    pub out: PathBuf,
}

/// Run the study and print the files written.
pub fn run(a: AccuracyArgs) -> Result<(), String> {
    let systems = a
        .systems
        .split(',')
        .map(|s| Variant::parse(s.trim()).ok_or_else(|| format!("--systems: unknown system {s:?}")))
        .collect::<Result<Vec<_>, _>>()?;
    let records = match sources::records(a.records.as_deref())? {
        sources::Records::Folder(d) => d.path,
        sources::Records::Synthetic { .. } => {
            return Err("the accuracy studies need the record folder: --records DIR".into())
        }
    };
    // the yielding study normalises by its own uncontrolled runs, so it also takes the
    // synthetic cases and needs no normalisers file
    let yielding = a.study == "yielding";
    let mut known = bm::ten_cases();
    if yielding {
        known.extend(bm::synthetic_cases());
    }
    let cases = bm::select(known, &a.cases)?;
    let (normalisers, file) = if yielding {
        (Vec::new(), PathBuf::new())
    } else {
        let file = sources::normalisers(a.normalisers.as_deref())?
            .ok_or("no normalisers file found: --normalisers FILE")?
            .path;
        let table = cosim_studies::evaluation::NormaliserTable::read(&file)?;
        let normalisers = cases
            .iter()
            .map(|c| {
                table.get(&c.file, c.scale).copied().ok_or_else(|| {
                    format!("{}: no row for {} x{}", file.display(), c.file, c.scale)
                })
            })
            .collect::<Result<Vec<_>, _>>()?;
        (normalisers, file)
    };
    let needs_fmus = a.study == "coupling"
        || (matches!(a.study.as_str(), "rate" | "ensemble") && a.coupling_step > 0.0);
    let fmus = if needs_fmus {
        let f = cosim_master::io::locate::fmus(a.fmus.as_deref())?;
        eprintln!("fmus: {f}");
        Some(f.path)
    } else {
        None
    };
    let inputs = Inputs {
        records,
        cases,
        normalisers,
        normalisers_file: file,
        jobs: a.jobs.max(1),
        fmus,
        root: bm::repo_root(),
        newmark: (a.newmark_gamma != 0.5)
            .then(|| (a.newmark_gamma, (a.newmark_gamma + 0.5).powi(2) / 4.0)),
    };
    let cmd = super::made_by_command();
    let note = format!(
        "Made by `cosim {cmd}` (cases {}; J normalised by the uncontrolled normalisers file).",
        a.cases
    );
    let files = match a.study.as_str() {
        "convergence" => study::convergence(
            &systems,
            &number_list(&a.steps, "steps")?,
            a.control_step,
            &inputs,
        )?
        .write(
            &a.out,
            "convergence",
            "The monolithic reference's convergence in its step h",
            &note,
        )?,
        "rate" => study::rate(
            &systems,
            &number_list(&a.control_steps, "control-steps")?,
            a.reference_step,
            (a.coupling_step > 0.0).then_some(a.coupling_step),
            &inputs,
        )?
        .write(
            &a.out,
            "control-rate",
            "J1–J6 against the control step",
            &note,
        )?,
        "coupling" => {
            let algorithms = a
                .algorithms
                .split(',')
                .map(|s| scheme(s.trim()))
                .collect::<Result<Vec<_>, _>>()?;
            study::coupling(
                &systems,
                &number_list(&a.steps, "steps")?,
                &algorithms,
                a.control_step,
                a.reference_step,
                &inputs,
            )?
            .write(
                &a.out,
                "coupling-error",
                "Co-simulation against the monolithic reference",
                &note,
            )?
        }
        "diagnose" => {
            let s = study::reference_settings(a.reference_step, a.control_step, &inputs);
            cosim_studies::reference::diagnose::diagnose(
                &systems,
                &inputs.cases,
                &s,
                &number_list(&a.output_steps, "output-steps")?,
            )?
            .write(
                &a.out,
                "peak-acceleration",
                "How the peak floor acceleration is read",
                &note,
            )?
        }
        "switching" => {
            let s = study::reference_settings(a.reference_step, a.control_step, &inputs);
            let (table, mut files) = cosim_studies::reference::switching::switching(
                &systems,
                &inputs.cases,
                &s,
                a.window,
                &a.out,
            )?;
            let mut t = table.write(
                &a.out,
                "switching",
                "Where the semi-active peak floor accelerations come from",
                &note,
            )?;
            t.append(&mut files);
            t
        }
        "ensemble" => {
            use cosim_studies::reference::ensemble::{ensemble, Run};
            let mut runs: Vec<Run> = number_list(&a.steps, "steps")?
                .into_iter()
                .map(Run::Reference)
                .collect();
            if a.coupling_step > 0.0 {
                for s in a.algorithms.split(',') {
                    runs.push(Run::Cosim(a.coupling_step, scheme(s.trim())?));
                }
            }
            ensemble(&systems, &runs, a.control_step, a.seeds, &inputs)?.write(
                &a.out,
                "noise-ensemble",
                "J1–J6 over realisations of the sensor noise",
                &note,
            )?
        }
        "yielding" => {
            let s = study::reference_settings(a.reference_step, a.control_step, &inputs);
            cosim_studies::reference::yielding::yielding(
                &systems,
                &inputs.cases,
                &a.yield_scales
                    .split(',')
                    .map(cosim_studies::reference::yielding::YieldScale::parse)
                    .collect::<Result<Vec<_>, _>>()
                    .map_err(|e| format!("--yield-scales: {e}"))?,
                &s,
                inputs.jobs,
            )?
            .write(
                &a.out,
                "yielding",
                "What the frame's yielding does to the criteria",
                &format!(
                    "Made by `cosim {cmd}` (cases {}; every J normalised by the uncontrolled \
                     run of the frame with the same yield scale; `worst`: the largest over the \
                     cases).",
                    a.cases
                ),
            )?
        }
        "modes" => cosim_studies::reference::diagnose::frame_modes().write(
            &a.out,
            "frame-modes",
            "The frame's modes and their Rayleigh damping ratios",
            &format!("Made by `cosim {cmd}`."),
        )?,
        other => {
            return Err(format!(
                "unknown study {other}; known: convergence, rate, coupling, diagnose, \
                 switching, modes, ensemble, yielding"
            ))
        }
    };
    for f in files {
        println!("wrote {}", f.display());
    }
    Ok(())
}

/// A scheme of `--algorithms`: a name, or `iterated-gauss-seidel:RTOL[:MAX]`.
fn scheme(s: &str) -> Result<cosim_master::algorithm::Algorithm, String> {
    let mut parts = s.split(':');
    let a: cosim_master::algorithm::Algorithm = parts
        .next()
        .unwrap_or_default()
        .parse()
        .map_err(|e: cosim_master::Error| e.to_string())?;
    let num = |p: Option<&str>| {
        p.map(|x| {
            x.parse::<f64>()
                .map_err(|_| format!("--algorithms {s}: {x} is not a number"))
        })
        .transpose()
    };
    let o = cosim_master::algorithm::IterationOptions {
        rel_tol: num(parts.next())?,
        max_iterations: num(parts.next())?.map(|m| m as u32),
        abs_tol: None,
    };
    let a = a.with_options(&o).map_err(|e| e.to_string())?;
    match (a, parts.next()) {
        (cosim_master::algorithm::Algorithm::IteratedGaussSeidel(mut it), Some(p)) => {
            it.predictor = match p {
                "linear" => cosim_master::algorithm::Predictor::Linear,
                "hold" => cosim_master::algorithm::Predictor::Hold,
                _ => {
                    return Err(format!(
                        "--algorithms {s}: predictor {p} is not linear or hold"
                    ))
                }
            };
            Ok(cosim_master::algorithm::Algorithm::IteratedGaussSeidel(it))
        }
        (_, Some(_)) => Err(format!("--algorithms {s}: too many fields")),
        (a, None) => Ok(a),
    }
}
