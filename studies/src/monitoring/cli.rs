//! `cosim monitor --law LAW --case ID [--records DIR] --out DIR`: options → runs → files
//! ([`super::closed_loop`], [`super::loop_report`]).

use super::closed_loop::{run_pair, MonitorCase};
use crate::benchmark::monitored::{Builtin, Sensors};
use crate::benchmark::sources::{self, Records};
use crate::benchmark::{select, synthetic_cases, systems, ten_cases};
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
}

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
    let id = a.case.as_deref().unwrap_or(default);
    let case = select(cases, id)?.remove(0);
    let dist = cosim_master::io::locate::fmus(a.fmus.as_deref())?;
    eprintln!("FMUs: {dist}");
    eprintln!("records: {found}");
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
