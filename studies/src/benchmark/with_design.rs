//! `cosim benchmark --design FILE`: the controlled built-in systems run with an LQG design
//! file (from `cosim design`) instead of the design the controller FMU computes at
//! initialisation.
//!
//! The controller FMU uses a file's gains as they are when its layout, sensor mask, control
//! period and scalar weights (q, r, γ_g, q_d, q_v) are those of the FMU's parameters (the
//! weight profiles and the ground accelerometer come from the file, `controller::design`).
//! So the file's scalar weights and its number of modes are set as the controller's
//! parameters, and a file made for another layout, sensor set or control step is an error
//! (the FMU would otherwise recompute the gains for its own, silently).

use super::systems::{Layout, Steps, CONTROLLER};
use controller::DesignFile;
use cosim_master::system::{SystemSpec, Value};
use std::path::Path;

/// The design file `path`, checked against the built-in systems' layout, their controller's
/// accelerometers `sensors` (floor i at index i − 1; `controller::DEFAULT_SENSORS` unless
/// `--sensors`) and the control step.
pub fn read_checked(
    path: &Path,
    layout: &Layout,
    sensors: &[bool; controller::N],
    steps: Steps,
) -> Result<DesignFile, String> {
    let file = DesignFile::read(path).map_err(|e| format!("--design {}: {e}", path.display()))?;
    let Some(g) = &file.gains else {
        return Err(format!(
            "--design {}: the file has no gains (write it with `cosim design`)",
            path.display()
        ));
    };
    let floors = |m: &[bool; controller::N]| {
        (1..=controller::N)
            .filter(|&i| m[i - 1])
            .map(|i| i.to_string())
            .collect::<Vec<_>>()
            .join(",")
    };
    let counts = |l: &[u32; controller::N]| {
        l.iter()
            .map(|n| n.to_string())
            .collect::<Vec<_>>()
            .join(",")
    };
    if g.n_dev != *layout {
        return Err(format!(
            "--design {}: designed for the layout {}, the systems run {} (pass that layout \
             with --layout, or design for this one: cosim design --layout {})",
            path.display(),
            counts(&g.n_dev),
            counts(layout),
            counts(layout)
        ));
    }
    if g.sensors != *sensors {
        return Err(format!(
            "--design {}: designed for accelerometers on floors {}, the systems measure \
             floors {} (--sensors, or cosim design --sensors)",
            path.display(),
            floors(&g.sensors),
            floors(sensors)
        ));
    }
    if g.dt_control != steps.control {
        return Err(format!(
            "--design {}: designed for the control step {} s, the systems sample at {} s \
             (--control-step, or cosim design --dt)",
            path.display(),
            g.dt_control,
            steps.control
        ));
    }
    Ok(file)
}

/// Point the controller of `spec` (if it has one) at the design file `path` (read as `file`)
/// and set its weight and model-order parameters to the file's.
pub fn apply(spec: &mut SystemSpec, path: &Path, file: &DesignFile) -> Result<(), String> {
    if spec.find(CONTROLLER).is_none() {
        return Ok(());
    }
    let g = file
        .gains
        .as_ref()
        .ok_or("a design file without gains (checked before)")?;
    let abs = std::path::absolute(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let text = abs
        .to_str()
        .ok_or_else(|| format!("{}: not a UTF-8 path", abs.display()))?;
    let w = &g.weights;
    spec.param(CONTROLLER, "design", Value::String(text.to_string()))
        .param(CONTROLLER, "q_weight", Value::Real(w.q_accel))
        .param(CONTROLLER, "r_weight", Value::Real(w.r_force))
        .param(CONTROLLER, "gamma_g", Value::Real(w.gamma_g))
        .param(CONTROLLER, "q_drift", Value::Real(w.q_drift))
        .param(CONTROLLER, "q_velocity", Value::Real(w.q_velocity))
        .param(
            CONTROLLER,
            "n_modes",
            Value::Integer(i32::try_from(file.model.n_modes).map_err(|e| e.to_string())?),
        );
    Ok(())
}
