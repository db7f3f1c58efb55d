//! The intact benchmark frame as seen from its storey device forces, for
//! `remove_device_response` ([`modal_identifier::device_response`]): the controller's
//! design model with all 20 modes (`controller::design_model`: the frame's linear model,
//! statically condensed to the 20 lateral floor DOFs, mass-normalised mode shapes and the
//! modal input path and feedthrough of the storey forces), built from the default frame
//! parameters, the building FMU's, with the frame's own lateral frequencies where they pair
//! with the condensed model's within 1 % (modes 1–13; those of the uncondensed model: the
//! condensation leaves out the vertical and rotational inertia and puts the frequencies up
//! to 0.3 % high, which near a resonance changes the response by several %: measured in
//! `tests/device_model.rs`, 5.4 % against 0.7 % RMS for forces of 0.2–1.2 Hz) and Rayleigh
//! damping `2ζω = α + βω²` at them. From mode 14 on the frame's list has modes the
//! condensed model has not (its 14th lateral mode, 9.63 Hz, lies between the condensed
//! 9.20 and 10.18 Hz), so the condensed frequencies are kept there. Its storey forces follow the interface contract's sign (storey j's force
//! acts −f_j on floor j and +f_j on floor j − 1), its feedthrough is the complete `M*⁻¹G`.

use controller::design_model::{DesignModel, N};
use modal_identifier::ForceModel;
use std::f64::consts::TAU;
use std::sync::OnceLock;

/// The model (built once per process: the condensation takes milliseconds).
pub fn benchmark_force_model() -> Result<&'static ForceModel, String> {
    static MODEL: OnceLock<Result<ForceModel, String>> = OnceLock::new();
    MODEL
        .get_or_init(|| {
            let params = building::Params::default();
            let dm = DesignModel::new(&params, N)?;
            // the Rayleigh coefficients back from the model's modal damping, 2ζω = α + βω²
            // at its first and last mode (recomputing them would repeat the condensation)
            let (w0, wn) = (dm.omega[0], dm.omega[N - 1]);
            let (c0, cn) = (2.0 * dm.zeta[0] * w0, 2.0 * dm.zeta[N - 1] * wn);
            let beta = (cn - c0) / (wn * wn - w0 * w0);
            let alpha = c0 - beta * w0 * w0;
            // the frame's own lateral frequencies where they pair with the condensed
            // model's (within 1 %: modes 1–13; the condensed model's are up to 0.3 % high,
            // the vertical and rotational inertia left out), Rayleigh damping at them
            let omega: Vec<f64> = (dm.omega.iter().enumerate())
                .map(|(k, &w)| {
                    let wb = dm.building_lateral_hz.get(k).map_or(0.0, |f| TAU * f);
                    if (wb / w - 1.0).abs() < 0.01 {
                        wb
                    } else {
                        w
                    }
                })
                .collect();
            let r = omega.len();
            let zeta = omega
                .iter()
                .map(|w| (alpha + beta * w * w) / (2.0 * w))
                .collect();
            Ok(ForceModel {
                omega,
                zeta,
                phi: (0..N)
                    .map(|i| (0..r).map(|k| dm.phi[(i, k)]).collect())
                    .collect(),
                input: (0..r)
                    .map(|k| (0..N).map(|j| dm.bf[(r + k, j)]).collect())
                    .collect(),
                feedthrough: (0..N)
                    .map(|i| (0..N).map(|j| dm.def[(i, j)]).collect())
                    .collect(),
            })
        })
        .as_ref()
        .map_err(|e| format!("the intact frame's model: {e}"))
}
