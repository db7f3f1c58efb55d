//! `cosim monitor --law LAW --case ID [--records DIR] --out DIR`: options → runs → files
//! ([`super::closed_loop`], [`super::loop_report`]).

use super::closed_loop::{run_pair, MonitorCase};
use super::loop_table::TableSpec;
use crate::benchmark::monitored::{Builtin, Sensors};
use crate::benchmark::sources::{self, Records};
use crate::benchmark::{select_scaled, synthetic_cases, systems, ten_cases};
use std::path::PathBuf;

/// The default prelude of `cosim monitor` \[s\]: the damage alarm learns its baseline from
/// 20 s settle + 30 s window of excited data, so 60 s of ambient noise give it a baseline
/// (and 10 s to spare) before the record starts (measured: results/monitoring/README.md).
pub const DEFAULT_PRELUDE: f64 = 60.0;

/// The command line of `cosim monitor`.
#[derive(Debug, Clone)]
pub struct MonitorArgs {
    /// A system name of [`systems::Variant::parse`] (a controlled one unless `all_floors`).
    pub law: String,
    /// Case id (None: `elcentro-1.0` with records, `synthetic-1.0` without).
    pub case: Option<String>,
    /// `--records DIR|synthetic` (None: [`sources::records`]).
    pub records: Option<String>,
    /// Output folder.
    pub out: PathBuf,
    /// The packed FMUs (None: [`cosim_master::io::locate::fmus`]).
    pub fmus: Option<PathBuf>,
    /// The identifier reads all 20 floors of the frame instead of the controller's sensors.
    pub all_floors: bool,
    /// Stop before the record's end \[s\] (time of the record).
    pub stop_time: Option<f64>,
    /// Seconds of ambient ground noise before the record (0: none; the command's default
    /// [`DEFAULT_PRELUDE`]).
    pub prelude: f64,
    /// Seed of the prelude, of the controller's and the identifier's sensor noise (None: the
    /// FMUs' defaults).
    pub seed: Option<u32>,
    /// Skip the run without the identifier.
    pub no_baseline: bool,
    /// Run the two systems on two threads.
    pub parallel: bool,
    /// The alarm table over these cases (`all` or a comma list) instead of one case.
    pub cases: Option<String>,
    /// The table's seeds: `first_seed` … `first_seed` + N − 1.
    pub seeds: u32,
    /// The table's first seed (1 by default; 11 with 10 seeds: the held-out seeds 11–20).
    pub first_seed: u32,
    /// The table's worker threads.
    pub jobs: usize,
}

/// The default number of seeds of the alarm table.
pub const DEFAULT_SEEDS: u32 = 10;

/// Run the command; returns the files written (the summary is printed).
pub fn monitor(a: &MonitorArgs) -> Result<Vec<PathBuf>, String> {
    let variant = systems::Variant::parse(&a.law).ok_or(format!(
        "--law {}: unknown; known: uncontrolled, passive-off, passive-on, {}",
        a.law,
        systems::LAWS.map(|l| l.0).join(", ")
    ))?;
    let sensors = if a.all_floors {
        Sensors::AllFloors
    } else {
        Sensors::Controller
    };
    let system =
        Builtin::parse(&format!("{}{}", variant.name(), sensors.suffix())).ok_or(format!(
            "--law {}: without a controller there are no controller accelerometers to read; \
             add --all-floors",
            a.law
        ))?;
    let found = sources::records(a.records.as_deref())?;
    let (records, cases, default) = match &found {
        Records::Folder(d) => (Some(d.path.clone()), ten_cases(), "elcentro-1.0"),
        Records::Synthetic { .. } => (None, synthetic_cases(), "synthetic-1.0"),
    };
    let dist = cosim_master::io::locate::fmus(a.fmus.as_deref())?;
    eprintln!("FMUs: {dist}");
    eprintln!("records: {found}");
    if let Some(which) = &a.cases {
        return table(a, system, select_scaled(cases, which)?, records, &dist.path);
    }
    let id = a.case.as_deref().unwrap_or(default);
    let case = select_scaled(cases, id)?.remove(0);
    let mc = MonitorCase {
        system,
        case,
        records,
        stop_time: a.stop_time,
        prelude: a.prelude,
        seed: a.seed,
        progress: true,
    };
    let pair = run_pair(&mc, &dist.path, !a.no_baseline, a.parallel)?;
    let (files, summary) = super::loop_report::write(&mc, &pair, &a.out)?;
    println!("{summary}");
    Ok(files)
}

/// The alarm table ([`super::loop_table`]): `runs.csv` and `table.md` in `a.out`; the
/// table is printed.
fn table(
    a: &MonitorArgs,
    system: Builtin,
    cases: Vec<crate::benchmark::Case>,
    records: Option<PathBuf>,
    fmus: &std::path::Path,
) -> Result<Vec<PathBuf>, String> {
    if a.seeds == 0 || a.jobs == 0 || a.first_seed == 0 {
        return Err("--seeds, --first-seed and --jobs must be ≥ 1".into());
    }
    let last = a
        .first_seed
        .checked_add(a.seeds - 1)
        .ok_or("--first-seed + --seeds overflows")?;
    let spec = TableSpec {
        system,
        cases,
        records: records.clone(),
        seeds: (a.first_seed..=last).collect(),
        prelude: a.prelude,
        stop_time: a.stop_time,
        jobs: a.jobs,
        progress: true,
    };
    let command = format!(
        "cosim monitor --law {}{} --records {} --cases {} --seeds {}{} --prelude {}{} --jobs {}",
        a.law,
        if a.all_floors { " --all-floors" } else { "" },
        if records.is_some() {
            "DIR"
        } else {
            "synthetic"
        },
        a.cases.as_deref().unwrap_or("all"),
        a.seeds,
        if a.first_seed == 1 {
            String::new()
        } else {
            format!(" --first-seed {}", a.first_seed)
        },
        a.prelude,
        a.stop_time
            .map(|t| format!(" --stop-time {t}"))
            .unwrap_or_default(),
        a.jobs
    );
    let (files, md) = super::loop_table::write(&spec, fmus, &a.out, &command)?;
    println!("{md}");
    Ok(files)
}
