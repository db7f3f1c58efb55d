//! `cosim`: the command line. It parses the arguments (clap) and wires the master library
//! (`cosim-master`) and the studies (`cosim-studies`); each command is one module of [`cmd`].
// The field docs of the commands' argument structs are clap's help text, shown verbatim: units
// stay in plain brackets and placeholders in angle brackets.
#![allow(rustdoc::broken_intra_doc_links, rustdoc::invalid_html_tags)]

use clap::{Parser, Subcommand};
use cosim_master::import::{preload_from_env, preload_global};
use std::process::ExitCode;

mod cmd;
mod fmus;

const EXPORT_AFTER_HELP: &str =
    "Built-in systems (20-storey benchmark building, default layout of 25 MR dampers, \
seeded synthetic ground motion, h = 0.005 s): uncontrolled, passive-off, passive-on, and the \
controller FMU's laws ctrl-passive-off, ctrl-passive-on, coc, mcoc, maxmin, tskinv, lyapunov, \
bang-bang, med, mhf, signum, active. Monitored variants add the modal_identifier FMU \
(instance modal_id, listening only): NAME-monitored for a controlled system (it reads the \
controller's measured accelerations ctrl.a_meas[2], [4], ..., [20]) and \
NAME-monitored-all-floors for any system (the frame's 20 floor accelerations with the \
identifier's own sensor noise). Instances: gm, bldg, ctrl, damper_01 ... damper_20, modal_id \
(no name is a prefix of another).";

#[derive(Parser)]
#[command(
    name = "cosim",
    version,
    about = "FMI 2.0 Co-Simulation master: validate, run, pack"
)]
struct Cli {
    /// Load these libraries (colon-separated) with RTLD_GLOBAL first, e.g. libpython for
    /// pythonfmu FMUs (also: env COSIM_PRELOAD).
    #[arg(long, global = true)]
    preload: Option<String>,
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// List every problem of FMUs, modelDescription.xml files or systems (.ssp, SSP folder
    /// or .ssd: the SSD/SSV files against the connectors and the FMUs' model descriptions),
    /// each with its file and line; exit 1 if any.
    Validate(cmd::validate::ValidateArgs),
    /// Simulate one FMU with tabulated inputs, or a system (.ssp, SSP folder or .ssd), and
    /// write fmpy-style CSV.
    Run(cmd::run::RunArgs),
    /// Write a system (.ssp, SSP folder or .ssd) or a built-in benchmark system as a
    /// self-contained .ssp (or folder) that cosim, libcosim and fmpy read alike:
    /// SystemStructure.ssd + resources/*.fmu + one resources/<instance>.ssv per component
    /// with start values, bound from the SSD (the only copy of the values). fmpy needs the
    /// bindings passed as parameter_set: see docs/ssp.md.
    #[command(after_help = EXPORT_AFTER_HELP)]
    Export(cmd::export::ExportArgs),
    /// Pack the workspace's FMUs into DIR/<id>.fmu and validate them.
    Pack(cmd::pack::PackArgs),
    /// Demonstrations: `mr-damper` (force-displacement loops at 0, 2.5, 5, 7.5, 10 V);
    /// `semi-active` (the benchmark study: active, COC, MCOC, TSKInv, MaxMin, passive-on, passive-off on
    /// the synthetic motion, or on the ten records with --records; J table printed, plots).
    /// FMUs: --fmu/--fmus, else COSIM_FMUS, else ./dist, else dist/ of the executable's layout.
    Demo(cmd::demo::DemoArgs),
    /// The 20-storey benchmark: the ten earthquakes (or the synthetic motion) through SYSTEMs,
    /// J1-J17 as table.csv/table.md. Prints where its FMUs, records and normalisers come from.
    Benchmark(cmd::benchmark::BenchmarkArgs),
    /// Structural monitoring in the control loop: one case through a monitored benchmark
    /// system (ground motion, frame, MR dampers, controller and the modal identifier FMU,
    /// which only listens) and through the same system without it; monitor.csv (f1-f3
    /// estimates vs the frame's tangent truth), response.csv (peak drift and acceleration per
    /// storey, both runs), summary.md (listen-only check, real-time factors, the damage
    /// alarm scored against the truth), alarm_score.csv and plots. With --cases all --seeds
    /// N: the damage alarm's table over the cases × seeds (runs.csv, table.md).
    Monitor(cmd::monitor::MonitorArgs),
    /// Compute the controller's LQG design (layout, sensors, weights) and write the JSON
    /// design file the controller FMU loads (`design` parameter).
    Design(cmd::design::DesignArgs),
    /// TSK fuzzy models of the MR damper (evolved by NSGA-II): `cosim tsk train --case ...`.
    Tsk(cmd::tsk::TskArgs),
    /// Optimal number and placement of actuators or MR dampers (integer-coded NSGA-II,
    /// objectives J1-J3): resumable campaigns on local threads or a Dask cluster.
    Place(cmd::place::PlaceArgs),
    /// Master overhead per step against bare DoStep calls.
    Bench(cmd::bench::BenchArgs),
    /// The monolithic reference of the 20-storey benchmark (frame, dampers and controller in
    /// one solve, no FMI) and the accuracy studies: `convergence` (in its step h), `rate`
    /// (J1-J6 against the control step), `coupling` (co-simulation error per scheme and step),
    /// `diagnose` (how the peak floor acceleration is read), `switching` (where the
    /// semi-active peak accelerations come from), `modes` (the frame's modes and damping).
    Accuracy(cmd::accuracy::AccuracyArgs),
    /// The LQG primary controller's weight study on the monolithic reference: every
    /// combination of the weights (accelerations, drifts, velocities, forces), the Kalman
    /// filter's ratio, the design model's modes and the sensor sets drives the active system
    /// through the ten records and the synthetic motion; CSV/markdown of J1-J6 per case.
    LqgWeights(cmd::lqg_weights::LqgWeightsArgs),
}

/// Preload the libraries asked for, then run the command.
fn run(cli: Cli) -> Result<ExitCode, String> {
    preload_from_env()?;
    if let Some(p) = &cli.preload {
        preload_global(p)?;
    }
    let done = |r: Result<(), String>| r.map(|()| ExitCode::SUCCESS);
    match cli.command {
        Command::Validate(a) => cmd::validate::run(a),
        Command::Run(a) => done(cmd::run::run(a)),
        Command::Export(a) => done(cmd::export::run(a)),
        Command::Pack(a) => done(cmd::pack::run(a)),
        Command::Demo(a) => done(cmd::demo::run(a)),
        Command::Benchmark(a) => done(cmd::benchmark::run(a)),
        Command::Monitor(a) => done(cmd::monitor::run(a)),
        Command::Design(a) => done(cmd::design::run(a)),
        Command::Tsk(a) => done(cmd::tsk::run(a)),
        Command::Place(a) => done(cmd::place::run(a)),
        Command::Bench(a) => done(cmd::bench::run(a)),
        Command::Accuracy(a) => done(cmd::accuracy::run(a)),
        Command::LqgWeights(a) => done(cmd::lqg_weights::run(a)),
    }
}

fn main() -> ExitCode {
    match run(Cli::parse()) {
        Ok(code) => code,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(2)
        }
    }
}
