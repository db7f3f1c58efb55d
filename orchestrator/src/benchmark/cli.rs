//! The `cosim benchmark` command: options → runs → files.

use super::{
    normalisers, run_cases, select, synthetic_cases, systems, ten_cases, write_outputs, Options,
};
use crate::algorithm::Algorithm;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// The command line of `cosim benchmark`.
#[derive(Debug, Clone)]
pub struct BenchmarkArgs {
    /// Built-in names or SSP files/folders.
    pub systems: Vec<String>,
    /// Records folder (None: `../shared/data/ground-motions` next to the repository if it
    /// exists, else the synthetic motion).
    pub records: Option<PathBuf>,
    /// Output folder.
    pub out: PathBuf,
    /// `all` or ids.
    pub cases: String,
    /// Threads.
    pub jobs: usize,
    /// Folder of the packed FMUs (built-in systems).
    pub fmus: PathBuf,
    /// Devices per storey (built-in systems).
    pub layout: Option<String>,
    /// Normalisers file (default `examples/uncontrolled/normalisers.csv` of the repository).
    pub normalisers: Option<PathBuf>,
    /// Exchange algorithm.
    pub algorithm: Algorithm,
    /// Base step h [s] (built-in systems; also the controller's dt_control).
    pub step: f64,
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

/// `cosim demo semi-active`: the study on the synthetic motion (or `records`), the worst-case
/// table printed; returns the files written.
pub fn semi_active_demo(
    records: Option<PathBuf>,
    out: &Path,
    fmus: &Path,
    jobs: usize,
) -> Result<Vec<PathBuf>, String> {
    let synthetic = records.is_none();
    let a = BenchmarkArgs {
        systems: STUDY.iter().map(|s| s.to_string()).collect(),
        records,
        out: out.to_path_buf(),
        cases: "all".into(),
        jobs,
        fmus: fmus.to_path_buf(),
        layout: None,
        normalisers: None,
        algorithm: Algorithm::GaussSeidel,
        step: 0.005,
    };
    run(&a, synthetic)
}

/// The repository root (where `cosim` was built).
pub fn repo_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// Run the command; returns the files written.
pub fn benchmark(a: &BenchmarkArgs) -> Result<Vec<PathBuf>, String> {
    run(a, false)
}

fn run(a: &BenchmarkArgs, force_synthetic: bool) -> Result<Vec<PathBuf>, String> {
    let start = Instant::now();
    let default_records = repo_root().join("../shared/data/ground-motions");
    let records = match &a.records {
        Some(r) if !r.is_dir() => return Err(format!("--records {}: not a folder", r.display())),
        Some(r) => Some(r.clone()),
        None if default_records.is_dir() && !force_synthetic => Some(default_records),
        None => None,
    };
    let cases = match &records {
        Some(_) => select(ten_cases(), &a.cases)?,
        None => {
            eprintln!(
                "no records folder (--records DIR): running the ground_motion FMU's seeded synthetic \
                 default at intensities 0.5, 1.0, 1.5, normalised by the co-simulated uncontrolled system"
            );
            select(synthetic_cases(), &a.cases)?
        }
    };
    let opts = Options {
        records: records.clone(),
        cases,
        jobs: a.jobs.max(1),
        normalisers: a
            .normalisers
            .clone()
            .unwrap_or_else(|| repo_root().join("examples/uncontrolled/normalisers.csv")),
        algorithm: a.algorithm,
        progress: true,
    };
    let layout = match &a.layout {
        Some(l) => systems::parse_layout(l)?,
        None => systems::DEFAULT_LAYOUT,
    };
    let uncontrolled = if records.is_none() {
        let (spec, _) = super::load_system("uncontrolled", &a.fmus, &layout, a.step)?;
        Some(run_cases(&spec, &opts)?)
    } else {
        None
    };
    let norms = normalisers(&opts, uncontrolled.as_deref())?;
    let mut results = Vec::new();
    for s in &a.systems {
        let (spec, _keep) = super::load_system(s, &a.fmus, &layout, a.step)?;
        let name = match systems::Variant::parse(s) {
            Some(v) => v.name().to_string(),
            None => spec.name.clone(),
        };
        results.push((name, run_cases(&spec, &opts)?));
    }
    let wall = start.elapsed().as_secs_f64();
    let header = format!(
        "# J1–J17 of the 20-storey benchmark\n\nMade by `cosim benchmark {}{} --cases {} --jobs {}` \
         ({} exchange, h = {} s; records: {}; layout {:?}); wall time {wall:.1} s on {} thread(s).\n\n",
        a.systems.join(" "),
        a.layout.as_ref().map(|l| format!(" --layout {l}")).unwrap_or_default(),
        a.cases,
        opts.jobs,
        match a.algorithm {
            Algorithm::Jacobi => "Jacobi",
            Algorithm::GaussSeidel => "Gauss–Seidel",
        },
        a.step,
        records
            .as_ref()
            .map_or("synthetic (seeded default of ground_motion)".to_string(), |r| r.display().to_string()),
        layout,
        opts.jobs,
    );
    let mut files = write_outputs(&a.out, &results, &norms, &header)?;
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
