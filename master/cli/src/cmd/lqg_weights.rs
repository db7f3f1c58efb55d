//! `cosim lqg-weights`: the weight study of the LQG primary controller on the monolithic
//! reference (active system through the ten records and the synthetic motion; see
//! `cosim_studies::lqg_weights`). The defaults are the grid of results/benchmark/lqg-weights.

use super::number_list;
use clap::Args;
use cosim_studies::benchmark::{self as bm, sources, systems};
use cosim_studies::lqg_weights::{self as lw, Grid, Inputs, Profile, SensorSet};
use cosim_studies::reference::Settings;
use std::path::PathBuf;

#[derive(Args)]
pub struct LqgWeightsArgs {
    /// Folder of the ten benchmark records (default: COSIM_RECORDS).
    #[arg(long)]
    pub records: Option<String>,
    /// all, or record case ids such as elcentro-1.0,northridge-1.0.
    #[arg(long, default_value = "all")]
    pub cases: String,
    /// Synthetic cases (the motion of `cosim demo semi-active`), comma-separated intensities;
    /// empty: none.
    #[arg(long, default_value = "0.5,1.0,1.5")]
    pub synthetic: String,
    /// Weights on the floor absolute accelerations [s^4/m^2], comma-separated.
    #[arg(long, default_value = "3e9")]
    pub q: String,
    /// Weights on the storey drifts [1/m^2], comma-separated.
    #[arg(long = "q-drift", default_value = "0,1e13,2e13")]
    pub q_drift: String,
    /// Weights on the storey drift velocities [s^2/m^2], comma-separated.
    #[arg(long = "q-velocity", default_value = "0")]
    pub q_velocity: String,
    /// Weights on the per-device forces [1/N^2], comma-separated.
    #[arg(long, default_value = "0.0625,0.125")]
    pub r: String,
    /// Kalman filter ground-acceleration to sensor-noise intensity ratios, comma-separated.
    #[arg(long, default_value = "25,5,0.2")]
    pub gamma: String,
    /// Modes of the design model, comma-separated.
    #[arg(long, default_value = "10,20")]
    pub modes: String,
    /// Accelerometer floor sets, comma-separated: even (2,4,…,20), all, quarters (4,8,…,20),
    /// or floors joined by '-'.
    #[arg(long, default_value = "even")]
    pub sensors: String,
    /// Multipliers of q over the floors, comma-separated profiles: flat, or segments A-BxF
    /// joined by '/' (floors A…B times F, the others 1), e.g. 1-3x4/20x0.5.
    #[arg(long = "accel-profile", default_value = "flat")]
    pub accel_profile: String,
    /// Multipliers of q-drift and q-velocity over the storeys, profiles as --accel-profile.
    #[arg(long = "drift-profile", default_value = "flat")]
    pub drift_profile: String,
    /// Multipliers of r over the storeys' devices, profiles as --accel-profile (factors > 0);
    /// a larger factor asks less force of that storey's devices.
    #[arg(long = "force-profile", default_value = "flat")]
    pub force_profile: String,
    /// Active saturations, comma-separated: clip (each storey clipped to its capacity, the
    /// default) or scale (every storey's demand scaled by one factor, so that the most
    /// loaded storey is at its capacity and the LQG's force pattern is kept).
    #[arg(long, default_value = "clip")]
    pub saturation: String,
    /// Ground accelerometer noise intensities relative to a floor accelerometer's,
    /// comma-separated; 0: the estimator does not measure the ground acceleration.
    #[arg(long = "ground-noise", default_value = "0")]
    pub ground_noise: String,
    /// Devices per storey 1..20, e.g. a layout of a `cosim place` front (default: the
    /// benchmark's layout of 25 devices).
    #[arg(long)]
    pub layout: Option<String>,
    /// Semi-active laws run with the first and the chosen design, comma-separated
    /// (coc, mcoc, maxmin, …); empty: none.
    #[arg(long, default_value = "")]
    pub laws: String,
    /// The reference's integration step h [s].
    #[arg(long, default_value_t = 0.005)]
    pub step: f64,
    /// Control step T [s].
    #[arg(long = "control-step", default_value_t = systems::DEFAULT_CONTROL_STEP)]
    pub control_step: f64,
    /// Uncontrolled normalisers of the records (default: COSIM_NORMALISERS, else
    /// results/uncontrolled/normalisers.csv as `cosim benchmark` finds it).
    #[arg(long)]
    pub normalisers: Option<PathBuf>,
    /// Output folder.
    #[arg(long, default_value = "out/lqg-weights")]
    pub out: PathBuf,
}

/// A comma-separated list of weight profiles ([`Profile::parse`]).
fn profiles(list: &str) -> Result<Vec<Profile>, String> {
    list.split(',').map(|s| Profile::parse(s.trim())).collect()
}

/// Run the study and print the files written.
pub fn run(a: LqgWeightsArgs) -> Result<(), String> {
    let layout = a
        .layout
        .as_deref()
        .map(|l| systems::parse_layout(l).map_err(|e| format!("--layout: {e}")))
        .transpose()?;
    let grid = Grid {
        q_accel: number_list(&a.q, "q")?,
        q_drift: number_list(&a.q_drift, "q-drift")?,
        q_velocity: number_list(&a.q_velocity, "q-velocity")?,
        r_force: number_list(&a.r, "r")?,
        gamma_g: number_list(&a.gamma, "gamma")?,
        modes: number_list(&a.modes, "modes")?,
        sensors: a
            .sensors
            .split(',')
            .map(|s| SensorSet::parse(s.trim()))
            .collect::<Result<_, _>>()?,
        accel_profile: profiles(&a.accel_profile)?,
        drift_profile: profiles(&a.drift_profile)?,
        ground_noise: number_list(&a.ground_noise, "ground-noise")?,
        force_profile: {
            let p = profiles(&a.force_profile)?;
            if let Some(z) = p.iter().find(|p| p.values.iter().any(|&x| x <= 0.0)) {
                return Err(format!(
                    "--force-profile {}: the factors of r must be > 0",
                    z.name
                ));
            }
            p
        },
        saturation: a
            .saturation
            .split(',')
            .map(|s| match s.trim() {
                "clip" => Ok(0),
                "scale" => Ok(1),
                other => Err(format!("--saturation: {other:?} is not clip or scale")),
            })
            .collect::<Result<_, _>>()?,
    };
    let laws = a
        .laws
        .split(',')
        .filter(|s| !s.trim().is_empty())
        .map(|s| match systems::Variant::parse(s.trim()) {
            Some(systems::Variant::Controlled(c)) => Ok(c),
            _ => Err(format!("--laws: {s:?} is not a controlled system")),
        })
        .collect::<Result<Vec<_>, _>>()?;
    let records = match sources::records(a.records.as_deref())? {
        sources::Records::Folder(d) => d.path,
        sources::Records::Synthetic { .. } => {
            return Err("the study needs the record folder: --records DIR".into())
        }
    };
    let mut cases = if a.cases.is_empty() {
        Vec::new()
    } else {
        bm::select(bm::ten_cases(), &a.cases)?
    };
    let file = sources::normalisers(a.normalisers.as_deref())?
        .ok_or("no normalisers file found: --normalisers FILE")?
        .path;
    let table = cosim_studies::evaluation::NormaliserTable::read(&file)?;
    let mut normalisers = cases
        .iter()
        .map(|c| {
            table
                .get(&c.file, c.scale)
                .copied()
                .ok_or_else(|| format!("{}: no row for {} x{}", file.display(), c.file, c.scale))
        })
        .collect::<Result<Vec<_>, _>>()?;
    let root = bm::repo_root();
    let mut settings = Settings::new(a.step, a.control_step, Some(records), &root);
    settings.control_multiple()?;
    if let Some(l) = layout {
        settings.layout = l;
    }
    let synthetic: Vec<f64> = number_list(&a.synthetic, "synthetic")?;
    if let Some(x) = synthetic.iter().find(|&&x| {
        !bm::synthetic_cases()
            .iter()
            .any(|c| (c.scale - x).abs() < 1e-9)
    }) {
        return Err(format!(
            "--synthetic: {x} is not an intensity of the synthetic cases (0.5, 1.0, 1.5)"
        ));
    }
    let synthetic: Vec<bm::Case> = bm::synthetic_cases()
        .into_iter()
        .filter(|c| synthetic.iter().any(|&s| (s - c.scale).abs() < 1e-9))
        .collect();
    if !synthetic.is_empty() {
        eprintln!(
            "normalisers of the synthetic cases: the uncontrolled reference ({} case(s))",
            synthetic.len()
        );
        normalisers.extend(lw::uncontrolled_normalisers(&synthetic, &settings)?);
        cases.extend(synthetic);
    }
    eprintln!(
        "{} candidate(s) x {} case(s), layout {}, reference h = {} s, T = {} s; normalisers: {}",
        grid.candidates().len(),
        cases.len(),
        cosim_studies::placement::chromosome::key(&settings.layout),
        a.step,
        a.control_step,
        file.display()
    );
    let inputs = Inputs {
        settings,
        cases,
        normalisers,
        laws,
    };
    let outcome = lw::run(&grid, &inputs, |line| eprintln!("{line}"))?;
    let cmd = super::made_by_command();
    let note = format!(
        "Made by `cosim {cmd}` (monolithic reference, h = {} s, T = {} s; J normalised by the \
         uncontrolled normalisers file for the records, by the uncontrolled reference for the \
         synthetic motion).",
        a.step, a.control_step
    );
    for f in lw::write(&outcome, &a.out, &note)? {
        println!("wrote {}", f.display());
    }
    if let Some(k) = outcome.chosen {
        let (c, e) = &outcome.candidates[k];
        println!(
            "chosen: candidate {} ({}), excess {:.4}, max(J1, J2, J4, J5) = {:.4}{}",
            k + 1,
            lw::label(c),
            e.excess(),
            e.margin(),
            if e.admissible() {
                ""
            } else {
                ": no candidate keeps J1, J2, J4, J5 < 1 in every case"
            }
        );
    }
    Ok(())
}
