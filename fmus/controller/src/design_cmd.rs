//! The design command (`cosim design`): compute the LQG design for a layout, sensor mask and weights and write the
//! design file ([`crate::design`]).
//!
//! ```text
//! cosim design --out design.json [--layout 2,2,2,2,2,2,2,2,2,1,1,1,1,1,1,1,0,0,0,0]
//!              [--sensors 2,4,6,8,10,12,14,16,18,20] [--weights q=3e9,r=0.125,gamma=25,drift=2e13]
//!              [--accel-profile 1-3x4] [--drift-profile 1-5x2] [--modes 20] [--dt 0.005]
//! ```
//!
//! `--weights` also takes `ground=ρ_g` (a ground accelerometer in the estimator, its noise
//! intensity relative to a floor accelerometer's); the profiles are those of
//! [`crate::profile`]. The profiles and ρ_g have no FMU parameter: the FMU takes them from the
//! design file ([`crate::design`]).

use crate::design::{compute_gains, DesignFile};
use crate::design_model::{DesignModel, N};
use crate::layout::parse_layout;
use crate::lqg::Weights;
use crate::profile::{parse_profile, profile_text};
use std::path::PathBuf;

/// Arguments of `cosim design` (the command line parses them into this).
#[derive(Debug, Clone)]
pub struct DesignArgs {
    /// Output design file (JSON).
    pub out: PathBuf,
    /// Devices per storey 1…20, comma separated (20 numbers); default: the 25-device layout.
    pub layout: Option<String>,
    /// Floors with accelerometers, comma separated; default 2,4,…,20.
    pub sensors: Option<String>,
    /// LQG weights `q=…,r=…,gamma=…,drift=…,velocity=…,ground=…` (any subset; defaults
    /// [`Weights::default`]).
    pub weights: Option<String>,
    /// Multipliers of q over the floors ([`crate::profile`]); default flat.
    pub accel_profile: Option<String>,
    /// Multipliers of q_drift and q_velocity over the storeys; default flat.
    pub drift_profile: Option<String>,
    /// Multipliers of r over the storeys' devices; default flat.
    pub force_profile: Option<String>,
    /// Modes of the design model.
    pub modes: usize,
    /// Control period \[s\].
    pub dt: f64,
}

pub fn parse_sensors(s: &str) -> Result<[bool; N], String> {
    let mut m = [false; N];
    for t in s.split(',') {
        let f: usize = t
            .trim()
            .parse()
            .map_err(|e| format!("sensors {t:?}: {e}"))?;
        if !(1..=N).contains(&f) {
            return Err(format!("sensor floor {f} not in 1…20"));
        }
        m[f - 1] = true;
    }
    Ok(m)
}

pub fn parse_weights(s: &str) -> Result<Weights, String> {
    let mut w = Weights::default();
    for kv in s.split(',') {
        let (k, v) = kv
            .split_once('=')
            .ok_or_else(|| format!("weights: {kv:?} is not key=value"))?;
        let v: f64 = v
            .trim()
            .parse()
            .map_err(|e| format!("weights {kv:?}: {e}"))?;
        match k.trim() {
            "q" => w.q_accel = v,
            "r" => w.r_force = v,
            "gamma" => w.gamma_g = v,
            "drift" => w.q_drift = v,
            "velocity" => w.q_velocity = v,
            "ground" => w.ground_noise = v,
            other => {
                return Err(format!(
                    "weights: unknown key {other:?} (q, r, gamma, drift, velocity, ground)"
                ))
            }
        }
    }
    Ok(w)
}

/// Run the command; returns the summary printed.
pub fn run(args: &DesignArgs) -> Result<String, String> {
    let layout = match &args.layout {
        Some(s) => parse_layout(s)?,
        None => crate::DEFAULT_LAYOUT,
    };
    let sensors = match &args.sensors {
        Some(s) => parse_sensors(s)?,
        None => crate::DEFAULT_SENSORS,
    };
    let mut w = match &args.weights {
        Some(s) => parse_weights(s)?,
        None => Weights::default(),
    };
    if let Some(p) = &args.accel_profile {
        w.accel_profile = parse_profile(p).map_err(|e| format!("--accel-profile: {e}"))?;
    }
    if let Some(p) = &args.drift_profile {
        w.drift_profile = parse_profile(p).map_err(|e| format!("--drift-profile: {e}"))?;
    }
    if let Some(p) = &args.force_profile {
        w.force_profile = parse_profile(p).map_err(|e| format!("--force-profile: {e}"))?;
    }
    let params = building::Params::default();
    let dm = DesignModel::new(&params, args.modes)?;
    let g = compute_gains(&dm, &layout, &sensors, &w, args.dt)?;
    DesignFile::new(&dm, &params, Some(&g)).write(&args.out)?;
    let hz: Vec<String> = dm
        .frequencies_hz()
        .iter()
        .map(|f| format!("{f:.4}"))
        .collect();
    Ok(format!(
        "design model: {} modes (state dimension {}), frequencies [Hz] {}\n\
         devices {} in {} storeys, {} sensors, weights q={} r={} gamma={} drift={} velocity={} ground={}, \
         accel profile {}, drift profile {}, force profile {}, dt={} s\n\
         regulator CARE residual {:.2e}, closed-loop abscissa {:.4} 1/s\n\
         estimator CARE residual {:.2e}, observer abscissa {:.4} 1/s\n\
         wrote {}",
        args.modes,
        dm.order(),
        hz.join(", "),
        layout.iter().sum::<u32>(),
        layout.iter().filter(|&&n| n > 0).count(),
        sensors.iter().filter(|&&s| s).count(),
        w.q_accel,
        w.r_force,
        w.gamma_g,
        w.q_drift,
        w.q_velocity,
        w.ground_noise,
        profile_text(&w.accel_profile),
        profile_text(&w.drift_profile),
        profile_text(&w.force_profile),
        args.dt,
        g.checks.regulator_residual,
        g.checks.regulator_abscissa,
        g.checks.estimator_residual,
        g.checks.estimator_abscissa,
        args.out.display()
    ))
}
