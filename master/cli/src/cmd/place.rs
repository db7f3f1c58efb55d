//! `cosim place`: optimal number and placement of actuators or MR dampers (integer-coded
//! NSGA-II over the devices' storeys, objectives J1–J3), as resumable campaigns on local
//! threads or a Dask cluster.

use clap::{Args, Subcommand};
use cosim_studies::benchmark::systems;
use cosim_studies::placement::backend::{Backend, Cluster, DaskOptions, Driver};
use cosim_studies::placement::chromosome::{key, parse_layout, Layout};
use cosim_studies::placement::count::{count, Plan};
use cosim_studies::placement::{report, Campaign, Evaluator, Kind, Settings, Sources};
use std::path::{Path, PathBuf};

#[derive(Args)]
pub struct PlaceArgs {
    #[command(subcommand)]
    pub command: PlaceCommand,
}

#[derive(Subcommand)]
pub enum PlaceCommand {
    /// Start a campaign for a given number of devices and write its fronts, picks, plots
    /// and the J1-J17 of the picks into --out.
    Run(RunArgs),
    /// Continue the campaign in --out after a stop (same evaluation options as the run);
    /// ends with the same files, bit for bit, as an uninterrupted run.
    Resume(ResumeArgs),
    /// The number-of-devices loop: a campaign per count, lowered by --by while the
    /// trade-off point meets --reference (raised when the first count does not).
    Count(CountArgs),
    /// Evaluate layouts (the shard a Dask worker runs): one line per layout on stdout,
    /// `<layout> ok <J1> <J2> <J3>` (hex bits of the f64) or `<layout> failed <message>`.
    Eval(EvalArgs),
    /// J1-J17 (worst case over the cases) of every layout of a campaign's front, or of
    /// given layouts, each with its own LQG design, and which keep chosen criteria below 1:
    /// assess.csv and assess.md in --out.
    Assess(AssessArgs),
}

/// Where the evaluation's inputs come from.
#[derive(Args, Clone)]
pub struct SourceArgs {
    /// active (ideal actuators, LQG) or semi-active (MR dampers, LQG + clipped-optimal
    /// control) [default: active; `resume`: the campaign's own].
    #[arg(long)]
    pub kind: Option<String>,
    /// Folder of the benchmark records, or `synthetic` (default: COSIM_RECORDS, else
    /// synthetic).
    #[arg(long, value_name = "DIR|synthetic")]
    pub records: Option<String>,
    /// all, or ids such as elcentro-1.0,kobe-0.5.
    #[arg(long, default_value = "all")]
    pub cases: String,
    /// Folder of the packed FMUs (default: COSIM_FMUS, else ./dist, else dist/ of the
    /// executable's layout).
    #[arg(long)]
    pub fmus: Option<PathBuf>,
    /// Uncontrolled normalisers with records (default: the benchmark's search; else the
    /// uncontrolled system is co-simulated once).
    #[arg(long)]
    pub normalisers: Option<PathBuf>,
    /// Base step h [s] (also the controller's sample period).
    #[arg(long, default_value_t = 0.005)]
    pub step: f64,
    /// The co-simulation exchange: iterated-gauss-seidel (the benchmark's default),
    /// gauss-seidel or jacobi (docs/placement.md, "Exchange").
    #[arg(long, default_value = "iterated-gauss-seidel")]
    pub algorithm: cosim_master::algorithm::Algorithm,
    #[command(flatten)]
    pub iteration: super::IterationArgs,
    /// Factor on the frame's yield stresses (1: the benchmark frame; 1.4: the frame whose
    /// uncontrolled responses match the thesis's uncontrolled table); the J are then
    /// normalised by the uncontrolled system of that frame (no --normalisers). A campaign
    /// records it.
    #[arg(long = "yield-scale", value_name = "S")]
    pub yield_scale: Option<f64>,
}

/// Where the evaluations run.
#[derive(Args, Clone)]
pub struct BackendArgs {
    /// Local threads (the default backend; also the threads of the J1-J17 reruns).
    #[arg(long, default_value_t = 2)]
    pub jobs: usize,
    /// Evaluate on the Dask cluster of this scheduler (e.g. tcp://10.0.0.5:8786); the
    /// workers need this binary, the FMUs and the records at the same paths.
    #[arg(long, conflicts_with = "dask_local")]
    pub dask_scheduler: Option<String>,
    /// Evaluate on a Dask LocalCluster of N single-threaded workers started for the run.
    #[arg(long, value_name = "N")]
    pub dask_local: Option<usize>,
    /// Python with the `dask` and `distributed` packages (default: COSIM_PYTHON, else
    /// python3).
    #[arg(long)]
    pub python: Option<String>,
    /// The cosim the Dask workers run (default: this executable).
    #[arg(long)]
    pub worker_cosim: Option<PathBuf>,
    /// Layouts per Dask task.
    #[arg(long, default_value_t = 1)]
    pub shard_size: usize,
    /// Retries of a Dask task that fails.
    #[arg(long, default_value_t = 2)]
    pub retries: usize,
}

/// The optimiser's settings (defaults: actuators population 60, 100 generations; MR dampers
/// 30, 50).
#[derive(Args, Clone)]
pub struct GaArgs {
    /// Population size.
    #[arg(long)]
    pub population: Option<usize>,
    /// Generations after the initial population.
    #[arg(long)]
    pub generations: Option<usize>,
    /// Crossover probability.
    #[arg(long, default_value_t = 0.8)]
    pub pc: f64,
    /// Mutation probability per gene.
    #[arg(long, default_value_t = 0.1)]
    pub pm: f64,
    /// Laplace crossover location a.
    #[arg(long, default_value_t = 0.0)]
    pub a: f64,
    /// Laplace crossover scale b (integer genes).
    #[arg(long, default_value_t = 0.35)]
    pub b: f64,
    /// Power mutation index p (integer genes).
    #[arg(long, default_value_t = 4.0)]
    pub p: f64,
    /// Seed of the campaign.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
}

/// What is written at the end.
#[derive(Args, Clone)]
pub struct ReportArgs {
    /// Skip the J1-J17 reruns of the picks (and their cross-check in the other system).
    #[arg(long)]
    pub no_criteria: bool,
    /// Reference J1-J3 drawn in the plots: J1,J2,J3, or a layout of 20 counts evaluated
    /// like the candidates, or `default` (the benchmark's default 25-device layout).
    #[arg(long)]
    pub reference: Option<String>,
}

#[derive(Args)]
pub struct RunArgs {
    /// Number of devices (chromosome length).
    #[arg(long)]
    pub devices: usize,
    /// Campaign folder.
    #[arg(long)]
    pub out: PathBuf,
    /// Start again in a folder that already holds a campaign.
    #[arg(long)]
    pub overwrite: bool,
    #[command(flatten)]
    pub src: SourceArgs,
    #[command(flatten)]
    pub ga: GaArgs,
    #[command(flatten)]
    pub backend: BackendArgs,
    #[command(flatten)]
    pub report: ReportArgs,
}

#[derive(Args)]
pub struct ResumeArgs {
    /// Campaign folder.
    #[arg(long)]
    pub out: PathBuf,
    /// A new total number of generations (default: the planned one).
    #[arg(long)]
    pub generations: Option<usize>,
    #[command(flatten)]
    pub src: SourceArgs,
    #[command(flatten)]
    pub backend: BackendArgs,
    #[command(flatten)]
    pub report: ReportArgs,
}

#[derive(Args)]
pub struct CountArgs {
    /// First number of devices.
    #[arg(long, default_value_t = 20)]
    pub start: usize,
    /// Change of the count per campaign.
    #[arg(long, default_value_t = 5)]
    pub by: usize,
    /// Smallest count.
    #[arg(long, default_value_t = 1)]
    pub min: usize,
    /// Largest count.
    #[arg(long, default_value_t = 40)]
    pub max: usize,
    /// Output folder (one campaign per count in devices-NN/).
    #[arg(long)]
    pub out: PathBuf,
    #[command(flatten)]
    pub src: SourceArgs,
    #[command(flatten)]
    pub ga: GaArgs,
    #[command(flatten)]
    pub backend: BackendArgs,
    #[command(flatten)]
    pub report: ReportArgs,
}

#[derive(Args)]
pub struct EvalArgs {
    /// Layouts separated by `;`, each 20 counts separated by commas.
    #[arg(long)]
    pub layouts: String,
    #[command(flatten)]
    pub src: SourceArgs,
    /// Threads.
    #[arg(long, default_value_t = 1)]
    pub jobs: usize,
    /// Refuse to run unless the normalisers found have this fingerprint (`fnv64:…`, the
    /// campaign's `normalisers` setting; the Dask driver passes it to its workers).
    #[arg(long, value_name = "KEY")]
    pub expect_normalisers: Option<String>,
}

#[derive(Args)]
pub struct AssessArgs {
    /// A finished campaign's folder (its front.csv) or a front file (columns status,
    /// s1…s20); the kind defaults to the campaign's.
    #[arg(long, required_unless_present = "layouts", conflicts_with = "layouts")]
    pub front: Option<PathBuf>,
    /// Layouts separated by `;`, each 20 counts separated by commas, instead of a front.
    #[arg(long)]
    pub layouts: Option<String>,
    /// Criteria J1…J10 that must all stay below 1 (worst case over the cases).
    #[arg(long, default_value = "J1,J2,J4,J5")]
    pub below: String,
    /// Output folder.
    #[arg(long)]
    pub out: PathBuf,
    #[command(flatten)]
    pub src: SourceArgs,
    /// Threads (the cases of one layout).
    #[arg(long, default_value_t = 2)]
    pub jobs: usize,
    /// Sensor-noise realisations: each case's responses the median over the controller's
    /// seeds 1…N (1: the campaign's own run).
    #[arg(long, default_value_t = 1, value_name = "N")]
    pub seeds: u32,
}

/// The evaluator of the sources; `default_kind` when no `--kind` is given.
fn evaluator(s: &SourceArgs, default_kind: Kind) -> Result<Evaluator, String> {
    let kind = match &s.kind {
        Some(k) => Kind::parse(k)?,
        None => default_kind,
    };
    Evaluator::new(
        kind,
        &Sources {
            records: s.records.clone(),
            cases: s.cases.clone(),
            fmus: s.fmus.clone(),
            normalisers: s.normalisers.clone(),
            step: s.step,
            algorithm: s
                .algorithm
                .with_options(&s.iteration.options())
                .map_err(|e| e.to_string())?,
            yield_scale: s.yield_scale,
        },
    )
}

fn backend(b: &BackendArgs, out: &Path) -> Result<Backend, String> {
    let cluster = match (&b.dask_scheduler, b.dask_local) {
        (Some(a), _) => Cluster::Scheduler(a.clone()),
        (None, Some(n)) => Cluster::Local(n.max(1)),
        (None, None) => return Ok(Backend::Threads(b.jobs.max(1))),
    };
    let python = b
        .python
        .clone()
        .or_else(|| std::env::var("COSIM_PYTHON").ok())
        .unwrap_or_else(|| "python3".into());
    let worker_cosim = match &b.worker_cosim {
        Some(p) => p.clone(),
        None => std::env::current_exe().map_err(|e| format!("this executable: {e}"))?,
    };
    let d = Driver::start(
        DaskOptions {
            cluster,
            python,
            worker_cosim,
            shard_size: b.shard_size,
            retries: b.retries,
        },
        &out.join("dask"),
    )?;
    Ok(Backend::Dask(Box::new(d)))
}

fn settings(kind: Kind, devices: usize, g: &GaArgs) -> Settings {
    let d = Settings::defaults(kind, devices);
    Settings {
        pop: g.population.unwrap_or(d.pop),
        generations: g.generations.unwrap_or(d.generations),
        pc: g.pc,
        pm: g.pm,
        a: g.a,
        b: g.b,
        p: g.p,
        seed: g.seed,
        ..d
    }
}

fn reference(r: Option<&str>, ev: &Evaluator, jobs: usize) -> Result<Option<[f64; 3]>, String> {
    let Some(r) = r else { return Ok(None) };
    let layout: Layout = if r == "default" {
        systems::DEFAULT_LAYOUT
    } else {
        let v: Vec<&str> = r.split(',').collect();
        if v.len() == 3 {
            let n = v
                .iter()
                .map(|t| {
                    t.trim()
                        .parse::<f64>()
                        .map_err(|e| format!("--reference {t:?}: {e}"))
                })
                .collect::<Result<Vec<_>, _>>()?;
            return Ok(Some([n[0], n[1], n[2]]));
        }
        parse_layout(r).map_err(|e| format!("--reference: {e}"))?
    };
    eprintln!(
        "place: reference layout {} ({})",
        key(&layout),
        ev.kind.name()
    );
    let out = cosim_studies::placement::backend::evaluate_threads(ev, &[layout], jobs, &|_, _| {});
    match &out[0] {
        cosim_studies::placement::Outcome::Ok(j) => {
            eprintln!(
                "place: reference J1-J3 = {:.4} {:.4} {:.4}",
                j[0], j[1], j[2]
            );
            Ok(Some(*j))
        }
        cosim_studies::placement::Outcome::Failed(e) => Err(format!("--reference layout: {e}")),
    }
}

fn finish(
    c: &Campaign,
    r: &ReportArgs,
    reference: Option<[f64; 3]>,
    jobs: usize,
) -> Result<(), String> {
    let mut files = report::write_front_files(c, reference)?;
    if !r.no_criteria {
        files.extend(report::write_criteria(c, jobs)?);
    }
    let s = c.state.counters;
    println!(
        "{}: {} generations, {} layouts evaluated ({} failed), cache hits {}/{} ({:.1} %)",
        c.files.dir.display(),
        c.state.generation,
        s.evaluated,
        s.failed,
        s.hits,
        s.requested,
        100.0 * s.hit_rate()
    );
    for f in files {
        println!("wrote {}", f.display());
    }
    Ok(())
}

/// Run the command.
pub fn run(a: PlaceArgs) -> Result<(), String> {
    match a.command {
        PlaceCommand::Run(a) => {
            let ev = evaluator(&a.src, Kind::Active)?;
            let s = settings(ev.kind, a.devices, &a.ga);
            let reference = reference(a.report.reference.as_deref(), &ev, a.backend.jobs)?;
            let mut c = Campaign::create(s, &ev, &a.out, a.overwrite)?;
            let mut b = backend(&a.backend, &a.out)?;
            c.run(&mut b)?;
            drop(b);
            finish(&c, &a.report, reference, a.backend.jobs)
        }
        PlaceCommand::Resume(a) => {
            let ev = evaluator(&a.src, Campaign::kind_of(&a.out)?)?;
            let reference = reference(a.report.reference.as_deref(), &ev, a.backend.jobs)?;
            let mut c = Campaign::resume(&ev, &a.out, a.generations)?;
            let mut b = backend(&a.backend, &a.out)?;
            c.run(&mut b)?;
            drop(b);
            finish(&c, &a.report, reference, a.backend.jobs)
        }
        PlaceCommand::Count(a) => {
            let ev = evaluator(&a.src, Kind::Active)?;
            let template = settings(ev.kind, a.start, &a.ga);
            let reference = reference(
                Some(a.report.reference.as_deref().unwrap_or("default")),
                &ev,
                a.backend.jobs,
            )?
            .expect("a reference was given");
            let plan = Plan {
                start: a.start,
                step: a.by.max(1),
                min: a.min.max(1),
                max: a.max,
                reference,
            };
            std::fs::create_dir_all(&a.out).map_err(|e| format!("{}: {e}", a.out.display()))?;
            let mut b = backend(&a.backend, &a.out)?;
            let jobs = a.backend.jobs;
            let each = |c: &Campaign| finish(c, &a.report, Some(reference), jobs);
            let (_, answer, files) = count(&plan, &template, &ev, &mut b, &a.out, &each)?;
            match answer {
                Some(n) => println!(
                    "smallest count whose trade-off point meets the reference {:.4} {:.4} {:.4}: {n}",
                    reference[0], reference[1], reference[2]
                ),
                None => println!("no count tried meets the reference"),
            }
            for f in files {
                println!("wrote {}", f.display());
            }
            Ok(())
        }
        PlaceCommand::Assess(a) => assess(a),
        PlaceCommand::Eval(a) => {
            let ev = evaluator(&a.src, Kind::Active)?;
            if let Some(k) = &a.expect_normalisers {
                if *k != ev.normalisers_key() {
                    return Err(format!(
                        "--expect-normalisers {k}: the normalisers found here are {} (pass \
                         the campaign's file with --normalisers)",
                        ev.normalisers_key()
                    ));
                }
            }
            let layouts = parse_layouts(&a.layouts)?;
            let out = cosim_studies::placement::backend::evaluate_threads(
                &ev,
                &layouts,
                a.jobs,
                &|_, _| {},
            );
            print!(
                "{}",
                cosim_studies::placement::backend::eval_lines(&layouts, &out)
            );
            Ok(())
        }
    }
}

fn assess(a: AssessArgs) -> Result<(), String> {
    use cosim_studies::placement::assess as pa;
    let chosen = pa::parse_criteria(&a.below)?;
    if a.seeds == 0 {
        return Err("--seeds: at least one seed".into());
    }
    let (layouts, default_kind, what) = match (&a.front, &a.layouts) {
        (Some(f), _) => {
            let kind = if f.is_dir() && f.join("state.txt").is_file() {
                Campaign::kind_of(f)?
            } else {
                Kind::Active
            };
            (pa::read_front(f)?, kind, format!("front `{}`", f.display()))
        }
        (None, Some(l)) => (
            parse_layouts(l)?,
            Kind::Active,
            "the layouts of --layouts".to_string(),
        ),
        (None, None) => return Err("give --front or --layouts".into()),
    };
    let ev = evaluator(&a.src, default_kind)?;
    let cases: Vec<&str> = ev.cases.iter().map(|c| c.id.as_str()).collect();
    let motion = if ev.records.is_some() {
        "records"
    } else {
        "synthetic motion"
    };
    eprintln!(
        "place assess: {} layouts, {} system, {} cases ({motion}), condition {} below 1",
        layouts.len(),
        ev.kind.name(),
        cases.len(),
        a.below
    );
    let rows = pa::assess(&ev, &layouts, a.jobs, a.seeds, &|k, n| {
        eprintln!("place assess: layout {k}/{n}")
    });
    let mut what = format!("{what}, {} system ({motion})", ev.kind.name());
    if a.seeds > 1 {
        what += &format!(
            "; each case's responses the medians over the noise seeds 1…{}",
            a.seeds
        );
    }
    let met = rows.iter().filter(|r| r.meets(&chosen)).count();
    for f in pa::write(&a.out, &rows, &chosen, &what, &cases.join(", "))? {
        println!("wrote {}", f.display());
    }
    println!("{met} of {} layouts keep {} below 1", rows.len(), a.below);
    Ok(())
}

/// Layouts separated by `;`, each 20 counts.
fn parse_layouts(s: &str) -> Result<Vec<Layout>, String> {
    s.split(';')
        .filter(|s| !s.trim().is_empty())
        .enumerate()
        .map(|(k, l)| parse_layout(l).map_err(|e| format!("--layouts, layout {}: {e}", k + 1)))
        .collect()
}
