//! `cosim monitor`: one earthquake case through a monitored benchmark system (the modal
//! identifier FMU listening to the control loop), estimates against the frame's truth, the
//! control response with and without the identifier, plots.

use clap::Args;
use std::path::PathBuf;

#[derive(Args)]
pub struct MonitorArgs {
    /// The control system: coc, mcoc, maxmin, tskinv, active, … (any controlled built-in
    /// system; uncontrolled, passive-off, passive-on with --all-floors).
    #[arg(long, default_value = "coc")]
    pub law: String,
    /// The case, e.g. northridge-1.0, or a record at another intensity, e.g. northridge-1.5
    /// (default: elcentro-1.0 with records, synthetic-1.0 without).
    #[arg(long, conflicts_with = "cases")]
    pub case: Option<String>,
    /// The loop's alarm table instead of one case: these cases (`all`: the ten benchmark
    /// cases with records, or a comma list, which may hold records at other intensities,
    /// e.g. kobe-1.5) × seeds 1…N (--seeds), the monitored system only;
    /// writes runs.csv (the columns of alarm_score.csv, one row per run) and table.md
    /// (detections, delay median / max from the first active hinge, missed and false
    /// alarms per case); progress on stderr.
    #[arg(long, value_name = "all|ID,ID,...")]
    pub cases: Option<String>,
    /// The number of seeds of the table: seeds 1…N, or from --first-seed (with --cases).
    #[arg(long, requires = "cases", default_value_t = cosim_studies::monitoring::cli::DEFAULT_SEEDS)]
    pub seeds: u32,
    /// The table's first seed: seeds first…first+N−1 (with --cases; e.g. 11 with --seeds 10
    /// for seeds 11–20).
    #[arg(long, requires = "cases", default_value_t = 1)]
    pub first_seed: u32,
    /// The table's runs on this many threads (with --cases).
    #[arg(long, requires = "cases", default_value_t = 2)]
    pub jobs: usize,
    /// Folder of the benchmark records, or `synthetic` for the ground_motion FMU's seeded
    /// synthetic motion (default: the folder in COSIM_RECORDS, else synthetic).
    #[arg(long, value_name = "DIR|synthetic")]
    pub records: Option<String>,
    /// Output folder.
    #[arg(long, default_value = "out/monitor")]
    pub out: PathBuf,
    /// Folder of the packed FMUs (default: COSIM_FMUS, else ./dist, else dist/ beside the
    /// executable or of the repository it was built in).
    #[arg(long)]
    pub fmus: Option<PathBuf>,
    /// The identifier reads the frame's 20 floor accelerations (with its own sensor noise)
    /// instead of the controller's measured accelerations of floors 2, 4, …, 20.
    #[arg(long)]
    pub all_floors: bool,
    /// Stop before the record's end [s] (time of the record, after the prelude).
    #[arg(long)]
    pub stop_time: Option<f64>,
    /// Seconds of ambient white ground noise before the record (the ground motion's
    /// prelude, RMS 0.3 m/s2), so that the identifier has settled on the intact structure
    /// when the record starts; times in the files are then from the record's start
    /// (negative in the prelude). The default 60 s lets the damage alarm learn its baseline
    /// (20 s settle + 30 s window) on the intact, controlled structure first; 0: the
    /// identifier starts cold with the record (the alarm then learns during the record, or
    /// never: not a valid alarm run).
    #[arg(long, default_value_t = cosim_studies::monitoring::cli::DEFAULT_PRELUDE)]
    pub prelude: f64,
    /// Seed of the ambient prelude (the ground motion's prelude_seed), of the controller's
    /// accelerometer noise and of the identifier's own sensor noise (their seed); default:
    /// the FMUs' defaults.
    #[arg(long, conflicts_with = "cases")]
    pub seed: Option<u32>,
    /// Do not run the system without the identifier (no listen-only check, no comparison).
    #[arg(long, conflicts_with = "cases")]
    pub no_baseline: bool,
    /// Run the monitored system and the one without the identifier on two threads.
    #[arg(long, conflicts_with = "cases")]
    pub parallel: bool,
}

/// Run the case and print the files written.
pub fn run(a: MonitorArgs) -> Result<(), String> {
    let m = cosim_studies::monitoring::cli::MonitorArgs {
        law: a.law,
        case: a.case,
        records: a.records,
        out: a.out,
        fmus: a.fmus,
        all_floors: a.all_floors,
        stop_time: a.stop_time,
        prelude: a.prelude,
        seed: a.seed,
        no_baseline: a.no_baseline,
        parallel: a.parallel,
        cases: a.cases,
        seeds: a.seeds,
        first_seed: a.first_seed,
        jobs: a.jobs,
    };
    for f in cosim_studies::monitoring::cli::monitor(&m)? {
        super::say(format_args!("wrote {}", f.display()))?;
    }
    Ok(())
}
