//! The sampled controller of the reference, built from the same defaults as the `controller`
//! FMU of the benchmark systems: LQG design model of [`STUDY_MODES`] modes, the default
//! weights ([`controller::Weights::default`]), accelerometers on floors 2, 4, …, 20 (0.03 V
//! noise, 12-bit A/D, seed 1: [`controller::Config::default`]), measured forces in the
//! estimator, the MaxMin forward model on the mr-damper defaults and TSKInv's inverse model
//! from the controller FMU's resources (`tskinv-inverse.json`). A [`Design`] other than the
//! default (weights, design order, sensors, the active saturation) is what the LQG weight
//! study varies.

use super::super::benchmark::systems::{Layout, STUDY_MODES};
use controller::design::default_gains;
use controller::tsk::{TskInv, TskMap};
use controller::{Config, Controller, Law, Weights, DEFAULT_SENSORS, N};
use std::path::Path;
use std::sync::Arc;

/// The LQG design of the primary controller: weights, modes of the design model, floors with
/// accelerometers.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Design {
    /// LQG weights.
    pub weights: Weights,
    /// Modes of the design model.
    pub n_modes: usize,
    /// Accelerometers on floor i (index i − 1).
    pub sensors: [bool; N],
    /// The active law's saturation ([`controller::Config::saturation`]: 0 each storey
    /// clipped, 1 one scale for all).
    pub saturation: i32,
}

impl Default for Design {
    /// The benchmark systems' design (the controller FMU's defaults).
    fn default() -> Self {
        Self {
            weights: Weights::default(),
            n_modes: STUDY_MODES as usize,
            sensors: DEFAULT_SENSORS,
            saturation: 0,
        }
    }
}

/// The controller with law `law` (code of [`controller::Law`]) for `layout` and the LQG
/// `design`, sampling every `dt_control` seconds, its sensor noise seeded with `seed`;
/// `tsk_inverse` is read for TSKInv only.
pub fn build(
    law: i32,
    layout: &Layout,
    design: &Design,
    dt_control: f64,
    tsk_inverse: &Path,
    seed: u64,
) -> Result<Controller, String> {
    let law = Law::from_code(law).ok_or_else(|| format!("law {law} is not 0…11"))?;
    let mut n_dev = [0u32; N];
    n_dev.copy_from_slice(layout);
    let gains = default_gains(
        design.n_modes,
        &n_dev,
        &design.sensors,
        &design.weights,
        dt_control,
    )
    .map_err(|e| format!("controller design: {e}"))?;
    let tsk = if law == Law::TskInv {
        let inverse = TskMap::load(tsk_inverse, dt_control, true)
            .map_err(|e| format!("TSKInv model {}: {e}", tsk_inverse.display()))?;
        Some(Arc::new(TskInv {
            inverse,
            forward: None,
        }))
    } else {
        None
    };
    let cfg = Config {
        law,
        tsk,
        seed,
        saturation: design.saturation,
        ..Config::default()
    };
    Controller::new(cfg, gains).map_err(|e| format!("controller: {e}"))
}
