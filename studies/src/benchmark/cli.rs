//! The `cosim benchmark` command: options → runs → files.

use super::sources::{self, Records};
use super::{
    normalisers, run_cases, select, synthetic_cases, systems, ten_cases, write_outputs, Options,
};
use cosim_master::algorithm::Algorithm;
use cosim_master::io::locate;
use cosim_master::system::Value;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// The command line of `cosim benchmark`.
#[derive(Debug, Clone)]
pub struct BenchmarkArgs {
    /// Built-in names or SSP files/folders.
    pub systems: Vec<String>,
    /// `--records DIR` or `synthetic` (None: [`sources::records`]: `COSIM_RECORDS`, else the
    /// synthetic motion).
    pub records: Option<String>,
    /// Output folder.
    pub out: PathBuf,
    /// `all` or ids.
    pub cases: String,
    /// Threads.
    pub jobs: usize,
    /// `--fmus DIR`, the folder of the packed FMUs of the built-in systems (None:
    /// [`locate::fmus`]).
    pub fmus: Option<PathBuf>,
    /// Devices per storey (built-in systems).
    pub layout: Option<String>,
    /// `--sensors 4,8,12,16,20`: the floors of the controller's accelerometers (built-in
    /// systems; None: the benchmark's 2, 4, …, 20).
    pub sensors: Option<String>,
    /// `--normalisers FILE` (None: [`sources::normalisers`]; if none is found the uncontrolled
    /// system is co-simulated on the same cases).
    pub normalisers: Option<PathBuf>,
    /// Exchange algorithm.
    pub algorithm: Algorithm,
    /// Coupling step h \[s\] (built-in systems: the master's base step).
    pub step: f64,
    /// Control step T \[s\] (built-in systems: the controller's `dt_control`, an integer
    /// multiple of `step`).
    pub control_step: f64,
    /// `--design FILE`: the controlled built-in systems use this LQG design file
    /// ([`super::with_design`]).
    pub design: Option<PathBuf>,
    /// `--seeds N`: the systems with a controller run every case with the sensor-noise seeds
    /// 1…N and report the medians ([`super::seeds`]); 1: one run with seed 1.
    pub seeds: u64,
    /// `--yield-scale S`: the built-in systems' frame with its yield stresses × S
    /// ([`systems::set_yield_scale`]); every system is then normalised by the uncontrolled
    /// system of that frame, co-simulated on the same cases. 1: the benchmark frame.
    pub yield_scale: f64,
}

/// The semi-active laws of the study, in the order of thesis Table 4-1 (TSKInv is left out
/// until the controller has the TSK models: law 5 refuses to initialise).
pub const STUDY: [&str; 7] = [
    "active",
    "coc",
    "mcoc",
    "tskinv",
    "maxmin",
    "passive-on",
    "passive-off",
];

/// The system of `cosim demo semi-active`: where its devices and the controller's
/// accelerometers are (None: the benchmark's layout and floors 2, 4, …, 20) and the frame's
/// yield scale.
#[derive(Debug, Clone)]
pub struct DemoSystem {
    /// `--layout`: devices per storey 1…20.
    pub layout: Option<String>,
    /// `--sensors`: accelerometer floors.
    pub sensors: Option<String>,
    /// `--yield-scale`: factor on the frame's yield stresses (1: the benchmark frame).
    pub yield_scale: f64,
}

impl Default for DemoSystem {
    fn default() -> Self {
        Self {
            layout: None,
            sensors: None,
            yield_scale: 1.0,
        }
    }
}

/// `cosim demo semi-active`: the study on the synthetic motion (or `records`), the worst-case
/// table printed; returns the files written.
pub fn semi_active_demo(
    records: Option<String>,
    out: &Path,
    fmus: Option<PathBuf>,
    jobs: usize,
    steps: systems::Steps,
    system: DemoSystem,
) -> Result<Vec<PathBuf>, String> {
    let a = BenchmarkArgs {
        systems: STUDY.iter().map(|s| s.to_string()).collect(),
        records,
        out: out.to_path_buf(),
        cases: "all".into(),
        jobs,
        fmus,
        layout: system.layout,
        sensors: system.sensors,
        normalisers: None,
        algorithm: systems::DEFAULT_EXCHANGE,
        step: steps.coupling,
        control_step: steps.control,
        design: None,
        seeds: 1,
        yield_scale: system.yield_scale,
    };
    benchmark(&a)
}

/// The repository the running `cosim` was built in (found at run time from the
/// executable's path, see [`locate::build_repository`]), else the working directory.
pub fn repo_root() -> PathBuf {
    locate::build_repository().unwrap_or_else(|| PathBuf::from("."))
}

/// The FMU files the built-in systems of `systems` need (plus the uncontrolled system's
/// when `uncontrolled`), as file names in the FMU folder.
fn fmu_files(systems: &[String], uncontrolled: bool, layout: &systems::Layout) -> Vec<String> {
    let mut variants: Vec<super::monitored::Builtin> = systems
        .iter()
        .filter_map(|s| super::monitored::Builtin::parse(s))
        .collect();
    if uncontrolled {
        variants.extend(super::monitored::Builtin::parse("uncontrolled"));
    }
    let mut files: Vec<String> = Vec::new();
    for v in variants {
        for c in v
            .build(layout, Path::new(""), systems::Steps::same(0.005))
            .components
        {
            let f = c.source.display().to_string();
            if !files.contains(&f) {
                files.push(f);
            }
        }
    }
    files
}

/// Run the command; returns the files written. Prints where the FMUs, records and
/// normalisers come from ([`locate`]) before anything runs.
pub fn benchmark(a: &BenchmarkArgs) -> Result<Vec<PathBuf>, String> {
    let start = Instant::now();
    if a.seeds == 0 {
        return Err("--seeds: at least one seed".into());
    }
    let seeds = i32::try_from(a.seeds).map_err(|_| format!("--seeds {} beyond i32", a.seeds))?;
    let steps = systems::Steps::new(a.step, a.control_step)?;
    let found = sources::records(a.records.as_deref())?;
    let layout = match &a.layout {
        Some(l) => systems::parse_layout(l)?,
        None => systems::DEFAULT_LAYOUT,
    };
    let sensors = match &a.sensors {
        Some(f) => systems::parse_sensors(f)?,
        None => controller::DEFAULT_SENSORS,
    };
    let (records, cases) = match &found {
        Records::Folder(d) => {
            let cases = select(ten_cases(), &a.cases)?;
            let mut missing: Vec<&str> = cases
                .iter()
                .map(|c| c.file.as_str())
                .filter(|f| !d.path.join(f).is_file())
                .collect();
            missing.dedup();
            if !missing.is_empty() {
                return Err(format!(
                    "records folder {d} has no {}; --records synthetic runs the synthetic \
                     motion instead",
                    missing.join(", ")
                ));
            }
            (Some(d.path.clone()), cases)
        }
        Records::Synthetic { .. } => (None, select(synthetic_cases(), &a.cases)?),
    };
    // another frame than the benchmark's needs the uncontrolled responses of that frame
    let own_frame = systems::yield_scale_option(a.yield_scale, a.normalisers.is_some())?.is_some();
    // where that frame's normalisers come from (printed, and in the table's header)
    let own_normalisers = format!(
        "the uncontrolled system with the frame's yield stresses x {} co-simulated on the \
         same cases",
        a.yield_scale
    );
    let norm_file = match &records {
        Some(_) if !own_frame => sources::normalisers(a.normalisers.as_deref())?,
        _ => None,
    };
    let files = fmu_files(&a.systems, norm_file.is_none(), &layout);
    let fmus = if files.is_empty() {
        None
    } else {
        let f = locate::fmus(a.fmus.as_deref())?;
        let names: Vec<&str> = files.iter().map(String::as_str).collect();
        locate::require(&f, &names)?;
        eprintln!("fmus: {f}");
        Some(f)
    };
    let fmu_dir = fmus.as_ref().map_or_else(PathBuf::new, |f| f.path.clone());
    eprintln!("records: {found}");
    match (&records, &norm_file) {
        _ if own_frame => eprintln!("normalisers: {own_normalisers}"),
        (Some(_), Some(f)) => eprintln!("normalisers: {f}"),
        (Some(_), None) => eprintln!(
            "normalisers: no file (--normalisers FILE, {}, ./results/uncontrolled/normalisers.csv): \
             co-simulating the uncontrolled system on the same cases",
            sources::NORMALISERS_ENV
        ),
        (None, _) => eprintln!(
            "normalisers: the uncontrolled system co-simulated on the same synthetic motion"
        ),
    }
    let opts = Options {
        records: records.clone(),
        cases,
        jobs: a.jobs.max(1),
        normalisers: norm_file.as_ref().map(|f| f.path.clone()),
        algorithm: a.algorithm,
        progress: true,
    };
    let design = match &a.design {
        Some(p) => Some((
            p,
            super::with_design::read_checked(p, &layout, &sensors, steps)?,
        )),
        None => None,
    };
    // every system read before anything runs: a bad file fails at once
    let mut loaded = a
        .systems
        .iter()
        .map(|s| super::load_system(s, &fmu_dir, &layout, steps).map(|l| (s, l)))
        .collect::<Result<Vec<_>, _>>()?;
    if a.sensors.is_some() {
        for (s, (spec, _)) in &mut loaded {
            if super::monitored::Builtin::parse(s).is_none() {
                return Err(format!(
                    "--sensors applies to the built-in systems; {s} is an SSP system (connect \
                     its controller's accelerometers in the system instead)"
                ));
            }
            systems::set_accelerometers(spec, &sensors)?;
        }
    }
    if own_frame {
        for (s, (spec, _)) in &mut loaded {
            if super::monitored::Builtin::parse(s).is_none() {
                return Err(format!(
                    "--yield-scale applies to the built-in systems; {s} is an SSP system (set \
                     its building's fy_column and fy_beam in the system instead)"
                ));
            }
            systems::set_yield_scale(spec, a.yield_scale)?;
        }
    }
    if let Some((path, file)) = &design {
        for (s, (spec, _)) in &mut loaded {
            if super::monitored::Builtin::parse(s).is_none() {
                return Err(format!(
                    "--design applies to the built-in systems; {s} is an SSP system (set its \
                     controller's design parameter in the system instead)"
                ));
            }
            super::with_design::apply(spec, path, file)?;
        }
    }
    if let Some(file) = &opts.normalisers {
        // a frame other than the benchmark's, normalised by the benchmark frame's responses,
        // would give wrong J's without a sign: refused with the file found by the search,
        // told with a file given
        for (s, (spec, _)) in &loaded {
            let changed = systems::frame_changes(spec);
            if changed.is_empty() {
                continue;
            }
            if a.normalisers.is_some() {
                eprintln!(
                    "normalisers: {s} sets its frame away from the benchmark's ({}); its J are \
                     normalised by the given {}",
                    changed.join(", "),
                    file.display()
                );
                continue;
            }
            return Err(format!(
                "{s} sets its frame away from the benchmark's ({}), but the normalisers {} \
                 found are the benchmark frame's uncontrolled responses: give --normalisers a \
                 file of that frame's (`cosim benchmark uncontrolled --records DIR` with that \
                 frame writes one, normalisers.csv), or run the built-in systems with \
                 --yield-scale",
                changed.join(", "),
                file.display()
            ));
        }
    }
    let uncontrolled = if opts.normalisers.is_none() {
        let (mut spec, _) = super::load_system("uncontrolled", &fmu_dir, &layout, steps)?;
        if own_frame {
            systems::set_yield_scale(&mut spec, a.yield_scale)?;
        }
        Some(run_cases(&spec, &opts)?)
    } else {
        None
    };
    let norms = normalisers(&opts, uncontrolled.as_deref())?;
    let mut runs: Vec<(String, super::seeds::SeedRuns)> = Vec::new();
    for (s, (spec, _keep)) in &loaded {
        let name = match super::monitored::Builtin::parse(s) {
            Some(v) => v.name(),
            None => spec.name.clone(),
        };
        let per_seed = if seeds > 1 && spec.find(systems::CONTROLLER).is_some() {
            (1..=seeds)
                .map(|seed| {
                    eprintln!("benchmark: {name}, seed {seed} of {seeds}");
                    let mut spec = spec.clone();
                    spec.param(systems::CONTROLLER, "seed", Value::Integer(seed));
                    run_cases(&spec, &opts)
                })
                .collect::<Result<Vec<_>, _>>()?
        } else {
            if seeds > 1 {
                eprintln!(
                    "benchmark: {name} has no component `{}` (the controller): one run, no \
                     noise seeds",
                    systems::CONTROLLER
                );
            }
            vec![run_cases(spec, &opts)?]
        };
        runs.push((name, per_seed));
    }
    let results = runs
        .iter()
        .map(|(n, r)| Ok((n.clone(), super::seeds::medians(r)?)))
        .collect::<Result<Vec<_>, String>>()?;
    let wall = start.elapsed().as_secs_f64();
    let header = format!(
        "# J1–J17 of the 20-storey benchmark\n\nMade by `cosim benchmark {}{}{} --records {} --cases {} --jobs {} --coupling-step {} --control-step {}{}` \
         ({}{} exchange, coupling step h = {} s, control step T = {} s (built-in systems); records: {}; normalisers: {}; layout {:?}); wall time {wall:.1} s on {} thread(s).\n\n",
        a.systems.join(" "),
        a.layout.as_ref().map(|l| format!(" --layout {l}")).unwrap_or_default()
            + &a.sensors.as_ref().map(|f| format!(" --sensors {f}")).unwrap_or_default()
            + &if own_frame { format!(" --yield-scale {}", a.yield_scale) } else { String::new() },
        a.design
            .as_ref()
            .and_then(|p| p.file_name())
            .map(|n| format!(" --design {}", n.to_string_lossy()))
            .unwrap_or_default(),
        if records.is_some() { "DIR" } else { "synthetic" },
        a.cases,
        opts.jobs,
        a.step,
        a.control_step,
        if seeds > 1 { format!(" --seeds {seeds}") } else { String::new() },
        if seeds > 1 {
            format!(
                "each case's criteria of the systems with a controller: medians over the \
                 sensor-noise seeds 1…{seeds} (seeds.csv: every seed; spread.md: the per-seed \
                 worst case); "
            )
        } else {
            String::new()
        },
        match a.algorithm {
            Algorithm::Jacobi => "Jacobi".to_string(),
            Algorithm::GaussSeidel => "Gauss–Seidel".to_string(),
            Algorithm::IteratedGaussSeidel(it) => format!("iterated Gauss–Seidel, {}", it.describe()),
        },
        a.step,
        a.control_step,
        match &records {
            Some(_) => "the files elcentro_1940_ns.txt, hachinohe_1968_ns.txt, \
                        northridge_1994_sylmar_360.txt, kobe_1995_jma_ns.txt of the folder DIR",
            None => "synthetic (seeded default of ground_motion)",
        },
        match &opts.normalisers {
            Some(f) => f
                .file_name()
                .map_or("a file".into(), |n| n.to_string_lossy().into_owned()),
            None if own_frame => own_normalisers.clone(),
            None => "the uncontrolled system co-simulated on the same cases".to_string(),
        },
        layout,
        opts.jobs,
    );
    let mut files = write_outputs(&a.out, &results, &norms, &header)?;
    if uncontrolled.is_some() && records.is_some() {
        // the co-simulated uncontrolled responses, as a normalisers file for later runs
        let table = crate::evaluation::NormaliserTable {
            rows: opts
                .cases
                .iter()
                .zip(&norms)
                .map(|(c, n)| (c.file.clone(), c.scale, *n))
                .collect(),
        };
        let frame = if own_frame {
            format!(
                "the benchmark frame with its yield stresses x {}",
                a.yield_scale
            )
        } else {
            "the benchmark frame".to_string()
        };
        let text = table.to_csv(&[
            format!(
                "Uncontrolled responses of {frame} (the built-in uncontrolled system \
                 co-simulated by cosim benchmark): the normalisers of J1-J17, for \
                 --normalisers FILE."
            ),
            format!(
                "coupling step {} s; the exchange of the table.md of this folder; cases {}",
                a.step, a.cases
            ),
        ]);
        let p = a.out.join("normalisers.csv");
        std::fs::write(&p, text).map_err(|e| format!("{}: {e}", p.display()))?;
        files.push(p);
    }
    if seeds > 1 {
        for (name, text) in [
            ("seeds.csv", super::seeds::seeds_csv(&runs, &norms)),
            ("spread.md", super::seeds::spread_md(&runs, &norms)),
        ] {
            let p = a.out.join(name);
            std::fs::write(&p, text).map_err(|e| format!("{}: {e}", p.display()))?;
            files.push(p);
        }
    }
    files.extend(super::plots::write_plots(&a.out, &results)?);
    println!(
        "worst case over {} case(s) (J1-J10 normalised by the uncontrolled responses):\n{}",
        opts.cases.len(),
        super::report::max_table(&results, &norms)
    );
    eprintln!(
        "benchmark: {} system(s) x {} case(s) in {wall:.1} s",
        results.len(),
        opts.cases.len()
    );
    Ok(files)
}
