//! `cosim run`: simulate one FMU with tabulated inputs, or a system.

use clap::Args;
use cosim_master::import::Fmu;
use cosim_master::io::{CsvWriter, InputTable, ResultFile};
use cosim_master::run::{RunOptions, Simulation};
use std::path::PathBuf;

#[derive(Args)]
pub struct RunArgs {
    /// The .fmu, or the system.
    pub fmu: PathBuf,
    /// Input CSV: header time,<inputs>; repeated time = step.
    #[arg(long)]
    pub input: Option<PathBuf>,
    /// Start time t0 [s] (default 0, systems: the SSD's).
    #[arg(long)]
    pub start_time: Option<f64>,
    /// Stop time [s] (required for an FMU; systems: default from the SSD).
    #[arg(long)]
    pub stop_time: Option<f64>,
    /// Communication step h [s] (required for an FMU; systems: OSP baseStepSize).
    #[arg(long)]
    pub step: Option<f64>,
    /// Systems: jacobi, gauss-seidel or iterated-gauss-seidel (Gauss–Seidel sweeps repeated
    /// with rollback until the coupling variables agree; needs FMUs that can save their
    /// state) (default: the one the SSD's annotation names, else jacobi).
    #[arg(long)]
    pub algorithm: Option<cosim_master::algorithm::Algorithm>,
    #[command(flatten)]
    pub iteration: super::IterationArgs,
    /// Systems: first-step exchange, propagate (libcosim) or zero (fmpy simulate_ssp).
    #[arg(long, default_value = "propagate")]
    pub initial: String,
    /// Systems: comma-separated INSTANCE.VARIABLE to record (default: every output except
    /// Strings).
    #[arg(long, value_delimiter = ',')]
    pub record: Option<Vec<String>>,
    /// Systems: write every N-th row (and the last).
    #[arg(long, default_value_t = 1)]
    pub decimate: u64,
    /// Systems: comma-separated INSTANCE.VARIABLE recorded as well, but read from their FMU
    /// only every --sparse-every base steps (and at the last row), the value held in between:
    /// for outputs that are costly to evaluate, e.g. bldg.f_tangent[1] (the building computes
    /// its monitoring truth only when read).
    #[arg(long, value_delimiter = ',')]
    pub record_sparse: Vec<String>,
    /// Systems: the read interval of --record-sparse in base steps (e.g. 20: every 0.1 s at
    /// h = 5 ms).
    #[arg(long, default_value_t = 1)]
    pub sparse_every: u64,
    /// Systems: no progress bar.
    #[arg(long)]
    pub quiet: bool,
    /// name=value, or INSTANCE.NAME=VALUE for systems (repeatable).
    #[arg(long = "param", value_name = "NAME=VALUE")]
    pub params: Vec<String>,
    /// Output CSV (default: stdout).
    #[arg(long)]
    pub output: Option<PathBuf>,
    /// Comma-separated variables to record (default: every output except Strings, as fmpy;
    /// a String named here is written in double quotes).
    #[arg(long, value_delimiter = ',')]
    pub outputs: Option<Vec<String>>,
    /// Print every FMU log message.
    #[arg(long)]
    pub verbose: bool,
}

/// Run a system or one FMU; rows go to a temporary file, renamed onto `--output` only when the
/// run succeeds.
pub fn run(a: RunArgs) -> Result<(), String> {
    let result = a.output.as_deref().map(ResultFile::new);
    if cosim_master::system::cli::is_system(&a.fmu) {
        return run_system(a, result);
    }
    let stop_time = a.stop_time.ok_or("--stop-time is required for an FMU")?;
    let step = a.step.ok_or("--step is required for an FMU")?;
    let start_time = a.start_time.unwrap_or(0.0);
    let params = a
        .params
        .iter()
        .map(|p| {
            p.split_once('=')
                .map(|(a, b)| (a.trim().to_string(), b.to_string()))
                .ok_or(format!("--param {p}: expected NAME=VALUE"))
        })
        .collect::<Result<Vec<_>, _>>()?;
    let table = match &a.input {
        Some(p) => Some(InputTable::parse_csv(
            &std::fs::read_to_string(p).map_err(|e| format!("{}: {e}", p.display()))?,
        )?),
        None => None,
    };
    let fmu = Fmu::load(&a.fmu)?;
    let opts = RunOptions {
        start_time,
        stop_time,
        step,
        params,
        outputs: a.outputs,
        verbose: a.verbose,
    };
    let sim = Simulation::new(&fmu, table.as_ref(), opts)?;
    let cols = sim.columns();
    let names: Vec<&str> = cols.iter().map(String::as_str).collect();
    let sink: Box<dyn std::io::Write> = match &result {
        Some(r) => Box::new(std::io::BufWriter::new(r.create()?)),
        None => Box::new(std::io::BufWriter::new(cosim_master::io::StdoutSink::new())),
    };
    let mut w = CsvWriter::with_text_columns(sink, &names, &sim.text_columns())
        .map_err(|e| e.to_string())?;
    let steps = sim.run_with_text(|row, texts| Ok(w.row_with_text(row, texts)?))?;
    w.finish().map_err(|e| e.to_string())?;
    if let Some(r) = result {
        r.commit()?;
    }
    if let Some(p) = a.output {
        eprintln!("{steps} steps; wrote {}", p.display());
    }
    Ok(())
}

/// Run a system (.ssp, SSP folder or .ssd).
fn run_system(a: RunArgs, result: Option<ResultFile>) -> Result<(), String> {
    let s = cosim_master::system::cli::RunArgs {
        system: a.fmu,
        start_time: a.start_time,
        stop_time: a.stop_time,
        step: a.step,
        algorithm: a.algorithm,
        iteration: a.iteration.options(),
        initial: match a.initial.as_str() {
            "propagate" => cosim_master::algorithm::InitialExchange::Propagate,
            "zero" => cosim_master::algorithm::InitialExchange::Zero,
            o => return Err(format!("--initial {o}: propagate or zero")),
        },
        output: result.as_ref().map(|r| r.path().to_path_buf()),
        record: a.record,
        decimate: a.decimate,
        sparse: a.record_sparse,
        sparse_every: a.sparse_every,
        params: a.params,
        verbose: a.verbose,
        progress: !a.quiet,
    };
    let st = cosim_master::system::cli::run(&s)?;
    if let Some(r) = result {
        r.commit()?;
    }
    if let Some(p) = a.output {
        eprintln!(
            "{} steps in {:.3} s (master overhead {:.2} %); wrote {}",
            st.steps,
            st.wall.as_secs_f64(),
            100.0 * st.overhead(),
            p.display()
        );
    }
    Ok(())
}
