//! `cosim benchmark`: the 20-storey benchmark through the given systems.

use clap::Args;
use std::path::PathBuf;

#[derive(Args)]
pub struct BenchmarkArgs {
    /// uncontrolled, passive-off, passive-on, active, coc, mcoc, tskinv, maxmin, or SSP
    /// files/folders.
    #[arg(required = true)]
    pub systems: Vec<String>,
    /// Folder of the ten benchmark records (elcentro_1940_ns.txt, hachinohe_1968_ns.txt,
    /// northridge_1994_sylmar_360.txt, kobe_1995_jma_ns.txt), or `synthetic` for the
    /// ground_motion FMU's seeded synthetic motion at 0.5, 1.0, 1.5 (default: the folder
    /// in COSIM_RECORDS, else synthetic).
    #[arg(long, value_name = "DIR|synthetic")]
    pub records: Option<String>,
    /// Output folder.
    #[arg(long, default_value = "out/benchmark")]
    pub out: PathBuf,
    /// all, or ids such as elcentro-1.0,kobe-0.5.
    #[arg(long, default_value = "all")]
    pub cases: String,
    /// Cases run in parallel.
    #[arg(long, default_value_t = 2)]
    pub jobs: usize,
    /// Folder of the packed FMUs of the built-in systems (default: COSIM_FMUS, else
    /// ./dist, else dist/ beside the executable or of the repository it was built in).
    #[arg(long)]
    pub fmus: Option<PathBuf>,
    /// Devices per storey 1..20 (built-in systems), e.g. 2,3,0,...
    #[arg(long)]
    pub layout: Option<String>,
    /// Floors of the controller's accelerometers (built-in systems), comma separated, e.g.
    /// 4,8,12,16,20 (default: 2,4,…,20, the benchmark's).
    #[arg(long)]
    pub sensors: Option<String>,
    /// Uncontrolled normalisers with records (default: COSIM_NORMALISERS, else
    /// results/uncontrolled/normalisers.csv of the working directory or of the
    /// repository the executable was built in, else the uncontrolled system is
    /// co-simulated).
    #[arg(long)]
    pub normalisers: Option<PathBuf>,
    /// jacobi, gauss-seidel or iterated-gauss-seidel (default: the benchmark systems'
    /// exchange).
    #[arg(long)]
    pub algorithm: Option<cosim_master::algorithm::Algorithm>,
    #[command(flatten)]
    pub iteration: super::IterationArgs,
    /// Coupling step h [s] of the built-in systems: the master's communication step between
    /// frame, dampers and controller (alias --step).
    #[arg(long = "coupling-step", visible_alias = "step", default_value_t = cosim_studies::benchmark::systems::DEFAULT_COUPLING_STEP)]
    pub step: f64,
    /// Control step T [s] of the built-in systems: the controller's sampling period
    /// (dt_control), an integer multiple of the coupling step (default 0.005, the
    /// benchmark controller's sampling).
    #[arg(long = "control-step", default_value_t = cosim_studies::benchmark::systems::DEFAULT_CONTROL_STEP)]
    pub control_step: f64,
    /// LQG design file (from `cosim design`) for the controlled built-in systems, instead of
    /// the controller's default design; it must be made for the systems' layout, their
    /// accelerometers (--sensors) and the control step. Its weights (profiles and
    /// ground accelerometer included) are the controller's.
    #[arg(long)]
    pub design: Option<PathBuf>,
    /// Sensor-noise realisations: the systems with a controller run every case with the
    /// controller seeds 1…N, and the tables give each criterion's median over them
    /// (seeds.csv: every run; spread.md: the per-seed worst case of J1–J6).
    #[arg(long, default_value_t = 1, value_name = "N")]
    pub seeds: u64,
    /// Factor on the frame's yield stresses (built-in systems; the building's fy_column and
    /// fy_beam): 1 is the benchmark frame, 1.4 the frame whose uncontrolled responses match
    /// the thesis's uncontrolled table. Every system is then normalised by the uncontrolled
    /// system of that frame, co-simulated on the same cases (no --normalisers).
    #[arg(long = "yield-scale", default_value_t = 1.0, value_name = "S")]
    pub yield_scale: f64,
}

/// Run the benchmark and print the files written.
pub fn run(a: BenchmarkArgs) -> Result<(), String> {
    let b = cosim_studies::benchmark::BenchmarkArgs {
        step: a.step,
        control_step: a.control_step,
        design: a.design,
        seeds: a.seeds,
        yield_scale: a.yield_scale,
        systems: a.systems,
        records: a.records,
        out: a.out,
        cases: a.cases,
        jobs: a.jobs,
        fmus: a.fmus,
        layout: a.layout,
        sensors: a.sensors,
        normalisers: a.normalisers,
        algorithm: a
            .algorithm
            .unwrap_or(cosim_studies::benchmark::systems::DEFAULT_EXCHANGE)
            .with_options(&a.iteration.options())
            .map_err(|e| e.to_string())?,
    };
    for f in cosim_studies::benchmark::benchmark(&b)? {
        super::say(format_args!("wrote {}", f.display()))?;
    }
    Ok(())
}
