//! `cosim design`: the controller's LQG design, written as the JSON design file.

use clap::Args;
use controller::design_cmd::DesignArgs as Design;
use std::path::PathBuf;

#[derive(Args)]
pub struct DesignArgs {
    /// Output design file (JSON).
    #[arg(long)]
    pub out: PathBuf,
    /// Devices per storey 1…20, comma separated (20 numbers); default: the 25-device layout.
    #[arg(long)]
    pub layout: Option<String>,
    /// Floors with accelerometers, comma separated; default 2,4,…,20.
    #[arg(long)]
    pub sensors: Option<String>,
    /// LQG weights `q=…,r=…,gamma=…,drift=…,velocity=…,ground=…` (any subset; defaults:
    /// the controller's, docs/controller.md "Weights"; ground > 0: the estimator also
    /// measures the ground acceleration, with that noise intensity relative to a floor
    /// accelerometer's).
    #[arg(long)]
    pub weights: Option<String>,
    /// Multipliers of q over the floors: flat, or segments A-BxF joined by '/' (floors A…B
    /// times F, the others 1), e.g. 1-3x4/20x0.5.
    #[arg(long = "accel-profile")]
    pub accel_profile: Option<String>,
    /// Multipliers of q-drift and q-velocity over the storeys, as --accel-profile.
    #[arg(long = "drift-profile")]
    pub drift_profile: Option<String>,
    /// Multipliers of r over the storeys' devices, as --accel-profile (factors > 0): a
    /// larger factor asks less force of that storey's devices.
    #[arg(long = "force-profile")]
    pub force_profile: Option<String>,
    /// Modes of the design model.
    #[arg(long, default_value_t = controller::DEFAULT_MODES)]
    pub modes: usize,
    /// Control period [s].
    #[arg(long, default_value_t = controller::DEFAULT_DT)]
    pub dt: f64,
}

/// Compute the design, write the file and print the summary.
pub fn run(a: DesignArgs) -> Result<(), String> {
    let s = controller::design_cmd::run(&Design {
        out: a.out,
        layout: a.layout,
        sensors: a.sensors,
        weights: a.weights,
        accel_profile: a.accel_profile,
        drift_profile: a.drift_profile,
        force_profile: a.force_profile,
        modes: a.modes,
        dt: a.dt,
    })?;
    super::say(format_args!("{s}"))?;
    Ok(())
}
