//! The monitored benchmark systems: a built-in system ([`super::systems`]) plus the
//! `modal_identifier` FMU (instance [`IDENTIFIER`]), which estimates the frame's first modal
//! frequencies online from floor and ground accelerations. The identifier only listens: its
//! outputs feed nothing, so the control response is the one of the same system without it
//! (`master/cli/tests/monitoring_listen_only.rs` checks it bit for bit).
//!
//! Names: `<system>-monitored` and `<system>-monitored-all-floors` ([`Builtin::parse`]).
//!
//! ```text
//! -monitored (a controlled system: the controller's accelerometers and force sensors)
//!   ctrl.a_meas[j] → modal_id.a_meas[j]   (j = 2, 4, …, 20: the identifier's default sensor mask)
//!   gm.ag → modal_id.ag                   ag_noise_rms = σ_ctrl, noise_rms = 0
//!   damper_i.force → modal_id.f_dev[i]    (i: every storey with devices; the active law:
//!   ctrl.f_act[i])                        remove_device_response = true
//! -monitored-all-floors (any system: the frame's 20 floors, the identifier's own sensors)
//!   bldg.a[i] → modal_id.a_meas[i]        (i = 1…20, sensor[i] = true)
//!   gm.ag → modal_id.ag                   noise_rms = ag_noise_rms = σ_ctrl
//!   the device forces as in -monitored    (every system with devices: passive, semi-active,
//!                                          active; not the uncontrolled frame)
//! ```
//!
//! σ_ctrl = `noise_rms` / `sensitivity` of the controller's default accelerometers
//! (0.03 V at 10 V/g = 0.02942 m/s², [`sensor_noise`]): the controller's `a_meas` already
//! carries that noise (and its A/D quantisation), the ground channel, which the controller
//! does not measure, gets a sensor of the same grade inside the identifier, and the
//! all-floors variant gives every channel that grade.
//!
//! The device forces are the ones the controller measures (`f_meas`, the dampers' `force`):
//! the identifier removes their response through the intact frame's model from the
//! accelerations it reads (`remove_device_response`), so that the identified frequencies are
//! the bare frame's and the dampers' stiffness, large pre-yield in ambient motion and lost as
//! they yield in strong motion, is not read as a change of the frame (docs/monitoring.md,
//! "The device response removed"; fitting the forces as ARX inputs, the earlier wiring, left
//! the baseline wandering and the alarm unarmed).
//!
//! Timing: under the systems' (iterated) Gauss–Seidel exchange the identifier is stepped
//! after the ground motion, the frame and the controller (it reads them all), so before its
//! `fmi2DoStep(t_k, h)` both `ag` and `a_meas` hold their values at t_{k+1}: a pair of the
//! same instant, which is `input_timing` = 0 (used as set). Jacobi (fmpy, libcosim) gives the
//! all-floors variant the pair at t_k; the controller's `a_meas`, itself one step late
//! under Jacobi, then lags `ag` by one step (5 ms, 2° of phase at 1.3 Hz).

use super::systems::{self, Layout, Steps, Variant};
use cosim_master::system::{SystemSpec, Value};
use std::path::Path;

/// The identifier's instance name.
pub const IDENTIFIER: &str = "modal_id";

/// The identifier FMU's file in the FMU folder.
pub const FMU_FILE: &str = "modal_identifier.fmu";

/// Which accelerations the identifier reads.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Sensors {
    /// The controller's measured accelerations `ctrl.a_meas[j]`, j = 2, 4, …, 20.
    Controller,
    /// The frame's `bldg.a[i]` of all 20 floors, with the identifier's own noise.
    AllFloors,
}

impl Sensors {
    /// The suffix of the system name.
    pub fn suffix(self) -> &'static str {
        match self {
            Sensors::Controller => "-monitored",
            Sensors::AllFloors => "-monitored-all-floors",
        }
    }
}

/// The accelerometer noise RMS of the controller's default sensors \[m/s²\]:
/// `noise_rms` / `sensitivity` = 0.03 V / (10 V/g).
pub fn sensor_noise() -> f64 {
    let s = controller::sensors::SensorSpec::default();
    s.noise_rms / s.sensitivity
}

/// A built-in system: a [`Variant`], monitored or not.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Builtin {
    /// The control system.
    pub variant: Variant,
    /// The identifier's sensors (None: no identifier).
    pub monitor: Option<Sensors>,
}

impl Builtin {
    /// `NAME`, `NAME-monitored` (NAME a controlled system) or `NAME-monitored-all-floors`,
    /// NAME one of [`Variant::parse`].
    pub fn parse(s: &str) -> Option<Builtin> {
        for m in [Sensors::AllFloors, Sensors::Controller] {
            if let Some(base) = s.strip_suffix(m.suffix()) {
                let variant = Variant::parse(base)?;
                let ok = m == Sensors::AllFloors || matches!(variant, Variant::Controlled(_));
                return ok.then_some(Builtin {
                    variant,
                    monitor: Some(m),
                });
            }
        }
        Variant::parse(s).map(|variant| Builtin {
            variant,
            monitor: None,
        })
    }

    /// The system name (what [`Builtin::parse`] reads).
    pub fn name(self) -> String {
        let base = self.variant.name();
        match self.monitor {
            Some(m) => format!("{base}{}", m.suffix()),
            None => base.to_string(),
        }
    }

    /// The system ([`systems::build_steps`], plus the identifier when monitored).
    pub fn build(self, layout: &Layout, fmu_dir: &Path, steps: Steps) -> SystemSpec {
        let mut s = systems::build_steps(self.variant, layout, fmu_dir, steps);
        if let Some(m) = self.monitor {
            add_identifier(&mut s, m, fmu_dir, steps.coupling);
            add_forces(&mut s, self.variant, layout);
            s.name = self.name();
        }
        s
    }

    /// The same system without the identifier.
    pub fn unmonitored(self) -> Builtin {
        Builtin {
            monitor: None,
            ..self
        }
    }
}

/// The identifier's outputs an exported system declares as connectors (what fmpy's
/// `simulate_ssp` records): `f_est[k]`, `zeta_est[k]`, `identified[k]` (k = 1…3), `updates`,
/// `rms_a`.
pub fn exposed_outputs() -> Vec<String> {
    let mut v = Vec::new();
    for q in ["f_est", "zeta_est", "identified"] {
        v.extend((1..=3).map(|k| format!("{q}[{k}]")));
    }
    v.extend(["updates".to_string(), "rms_a".to_string()]);
    v
}

/// The names the built-in systems accept, for error messages.
pub fn known_names() -> String {
    let mut known = vec!["uncontrolled", "passive-off", "passive-on"];
    known.extend(systems::LAWS.iter().map(|(n, _)| *n));
    format!(
        "{}; each also as NAME-monitored-all-floors, the controlled ones (not uncontrolled, \
         passive-off, passive-on) as NAME-monitored",
        known.join(", ")
    )
}

/// Add the identifier to `s` (see the module docs); `h` is its `sample_period`, the
/// communication step.
pub fn add_identifier(s: &mut SystemSpec, sensors: Sensors, fmu_dir: &Path, h: f64) {
    s.component(IDENTIFIER, fmu_dir.join(FMU_FILE));
    s.param(IDENTIFIER, "sample_period", Value::Real(h));
    let sigma = sensor_noise();
    s.connect("gm.ag", &format!("{IDENTIFIER}.ag"))
        .expect("instances exist");
    s.param(IDENTIFIER, "ag_noise_rms", Value::Real(sigma));
    match sensors {
        Sensors::Controller => {
            for j in systems::SENSOR_FLOORS {
                s.connect(
                    &format!("{}.a_meas[{j}]", systems::CONTROLLER),
                    &format!("{IDENTIFIER}.a_meas[{j}]"),
                )
                .expect("instances exist");
            }
        }
        Sensors::AllFloors => {
            s.param(IDENTIFIER, "noise_rms", Value::Real(sigma));
            for i in 1..=20 {
                s.param(IDENTIFIER, &format!("sensor[{i}]"), Value::Boolean(true));
                s.connect(
                    &format!("bldg.a[{i}]"),
                    &format!("{IDENTIFIER}.a_meas[{i}]"),
                )
                .expect("instances exist");
            }
        }
    }
}

/// Wire the storey device forces of a `variant` with devices into the identifier (`f_dev[i]`
/// of every storey with devices, `remove_device_response`, see the module docs); the
/// uncontrolled frame has none.
pub fn add_forces(s: &mut SystemSpec, variant: Variant, layout: &Layout) {
    if variant == Variant::Uncontrolled {
        return;
    }
    for i in (1..=20).filter(|&i| layout[i - 1] > 0) {
        let from = if variant == Variant::Controlled(systems::ACTIVE) {
            format!("{}.f_act[{i}]", systems::CONTROLLER)
        } else {
            format!("{}.force", systems::damper_instance(i))
        };
        s.connect(&from, &format!("{IDENTIFIER}.f_dev[{i}]"))
            .expect("instances exist");
    }
    s.param(IDENTIFIER, "remove_device_response", Value::Boolean(true));
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_and_controller_sensors_need_a_controller() {
        for n in [
            "coc",
            "coc-monitored",
            "maxmin-monitored-all-floors",
            "uncontrolled-monitored-all-floors",
            "passive-on",
        ] {
            assert_eq!(Builtin::parse(n).unwrap().name(), n);
        }
        assert_eq!(Builtin::parse("uncontrolled-monitored"), None);
        assert_eq!(Builtin::parse("passive-on-monitored"), None);
        assert_eq!(Builtin::parse("nothing-monitored"), None);
        let b = Builtin::parse("coc-monitored").unwrap();
        assert_eq!(b.monitor, Some(Sensors::Controller));
        assert_eq!(b.unmonitored(), Builtin::parse("coc").unwrap());
    }

    #[test]
    fn the_identifier_reads_the_controllers_accelerometers_and_feeds_nothing() {
        let b = Builtin::parse("coc-monitored").unwrap();
        let s = b.build(&systems::DEFAULT_LAYOUT, Path::new(""), Steps::default());
        let into: Vec<_> = s
            .connections
            .iter()
            .filter(|c| c.to.instance == IDENTIFIER)
            .map(|c| format!("{}.{}", c.from.instance, c.from.variable))
            .collect();
        // ag, 10 accelerometers, the forces of the 16 storeys with devices
        let storeys = systems::DEFAULT_LAYOUT.iter().filter(|&&n| n > 0).count();
        assert_eq!(storeys, 16);
        assert_eq!(into.len(), 11 + storeys);
        let id = s.components.iter().find(|c| c.name == IDENTIFIER).unwrap();
        assert!(id
            .params
            .iter()
            .any(|(n, v)| n == "remove_device_response" && *v == Value::Boolean(true)));
        assert!(!id.params.iter().any(|(n, _)| n.starts_with("force_group")));
        assert!(into.contains(&"gm.ag".to_string()));
        assert!(into.contains(&"ctrl.a_meas[20]".to_string()));
        assert!(into.contains(&"damper_04.force".to_string()));
        assert!(!into.contains(&"damper_03.force".to_string()));
        assert!(s.connections.iter().all(|c| c.from.instance != IDENTIFIER));
        // the rest of the system is the unmonitored one
        let plain =
            b.unmonitored()
                .build(&systems::DEFAULT_LAYOUT, Path::new(""), Steps::default());
        assert_eq!(s.connections.len(), plain.connections.len() + 11 + storeys);
        assert_eq!(s.components.len(), plain.components.len() + 1);
        let all = Builtin::parse("coc-monitored-all-floors").unwrap().build(
            &systems::DEFAULT_LAYOUT,
            Path::new(""),
            Steps::default(),
        );
        let n = all
            .connections
            .iter()
            .filter(|c| c.to.instance == IDENTIFIER && c.from.instance == "bldg")
            .count();
        assert_eq!(n, 20);
        // the device forces of every system with devices, none for the bare frame
        let forces = |name: &str| {
            let s = Builtin::parse(name).unwrap().build(
                &systems::DEFAULT_LAYOUT,
                Path::new(""),
                Steps::default(),
            );
            let n = (s.connections.iter())
                .filter(|c| c.to.instance == IDENTIFIER && c.to.variable.starts_with("f_dev"))
                .count();
            let id = s.components.iter().find(|c| c.name == IDENTIFIER).unwrap();
            let on = (id.params.iter()).any(|(n, _)| n == "remove_device_response");
            (n, on)
        };
        assert_eq!(forces("coc-monitored-all-floors"), (16, true));
        assert_eq!(forces("passive-on-monitored-all-floors"), (16, true));
        assert_eq!(forces("active-monitored-all-floors"), (16, true));
        assert_eq!(forces("uncontrolled-monitored-all-floors"), (0, false));
    }

    #[test]
    fn ground_noise_is_the_controllers_accelerometer_grade() {
        // 0.03 V at 10 V/g
        assert!((sensor_noise() - 0.03 * 9.80665 / 10.0).abs() < 1e-12);
    }
}
