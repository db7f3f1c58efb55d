//! The benchmark systems: the 20-storey frame (`building` FMU) excited by `ground_motion`,
//! uncontrolled or with MR dampers (`mr_damper`, one instance per storey that has devices)
//! held at a constant command voltage (passive-off 0 V, passive-on 10 V).
//!
//! Instances and connections (storey i with n_i > 0 devices):
//! ```text
//! gm.ag → bldg.ag
//! bldg.d[i] → damper_i.x      bldg.dv[i] → damper_i.v      damper_i.force → bldg.f[i]
//! damper_i (damper_01 … damper_20): n_devices = n_i, voltage (input, start value) = 0 or 10 V
//! ```
//! The damper instances hold their inputs at the step average (`InputHold::Average`): the
//! mr_damper FMU integrates its ODEs with x, ẋ held over the step, so the mean of the
//! stroke's start and end values is the midpoint rule (with the iterated exchange, second
//! order; the end value is exact only when the exchange iterates).
//! Controlled systems ([`Variant::Controlled`], law codes of the `controller` FMU) add `ctrl`
//! (n_dev\[i\] = the layout, dt_control = the control step T ([`Steps`]: an integer multiple
//! of the coupling step h), default sensor mask 2, 4, …, 20):
//! ```text
//! gm.ag → ctrl.ag     bldg.a[j] → ctrl.a[j] (j = 2, 4, …, 20)
//! bldg.d[i] → ctrl.d[i]     bldg.dv[i] → ctrl.dv[i]
//! semi-active: damper_i.force → ctrl.f_meas[i]     ctrl.voltage[i] → damper_i.voltage
//! active (law 11): ctrl.f_act[i] → bldg.f[i], no dampers
//! ```
//!
//! The 25 devices act on the modelled N-S frame (half the building's seismic mass); the
//! evaluation divides by that frame's seismic weight (`evaluation::SEISMIC_WEIGHT_FRAME`).

use crate::evaluation::ControlSystem;
use cosim_master::system::{InputHold, SystemSpec, Value};
use std::path::Path;

/// Devices per storey, the default layout and the parser of `--layout`: the controller's
/// (one definition for the design and the benchmark).
pub use controller::layout::{parse_layout, Layout, DEFAULT_LAYOUT};

/// Which system.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variant {
    /// No devices.
    Uncontrolled,
    /// Dampers at 0 V.
    PassiveOff,
    /// Dampers at v_max = 10 V.
    PassiveOn,
    /// The `controller` FMU with `law` = the code (see [`LAWS`]): semi-active laws drive the
    /// dampers' voltages, `active` (11) drives the frame's storey forces directly.
    Controlled(i32),
}

/// The controller's laws by system name and `law` code (docs/controller.md).
pub const LAWS: [(&str, i32); 12] = [
    ("ctrl-passive-off", 0),
    ("ctrl-passive-on", 1),
    ("coc", 2),
    ("mcoc", 3),
    ("maxmin", 4),
    ("tskinv", 5),
    ("lyapunov", 6),
    ("bang-bang", 7),
    ("med", 8),
    ("mhf", 9),
    ("signum", 10),
    ("active", 11),
];

/// The `law` code of active control.
pub const ACTIVE: i32 = 11;

impl Variant {
    /// Parse `uncontrolled`, `passive-off`, `passive-on` or a name of [`LAWS`].
    pub fn parse(s: &str) -> Option<Variant> {
        match s {
            "uncontrolled" => Some(Variant::Uncontrolled),
            "passive-off" => Some(Variant::PassiveOff),
            "passive-on" => Some(Variant::PassiveOn),
            _ => LAWS
                .iter()
                .find(|(n, _)| *n == s)
                .map(|&(_, c)| Variant::Controlled(c)),
        }
    }

    /// The name used for the system and its folder under `examples/benchmark/`.
    pub fn name(self) -> &'static str {
        match self {
            Variant::Uncontrolled => "uncontrolled",
            Variant::PassiveOff => "passive-off",
            Variant::PassiveOn => "passive-on",
            Variant::Controlled(c) => LAWS
                .iter()
                .find(|(_, k)| *k == c)
                .map_or("controlled", |(n, _)| n),
        }
    }

    /// The constant command voltage (None: no devices or a controller).
    pub fn voltage(self) -> Option<f64> {
        match self {
            Variant::Uncontrolled | Variant::Controlled(_) => None,
            Variant::PassiveOff => Some(0.0),
            Variant::PassiveOn => Some(10.0),
        }
    }
}

/// Instance name of storey i's dampers: `damper_01` … `damper_20`, zero-padded so that no
/// instance name is a prefix of another (fmpy's `simulate_ssp` applies a parameter
/// `damper_1.x` to every instance whose name starts with `damper_1`).
pub fn damper_instance(storey: usize) -> String {
    format!("damper_{storey:02}")
}

/// The controller's default sampling step T \[s\]: 5 ms, the sampling of the benchmark's
/// digital controller in the benchmark statement's sources and the step of the data the
/// TSK models are trained on (thesis Fig. 2.8: 0.005 s). The thesis's own chapter-4 runs use
/// 0.01 s; `--control-step 0.01` gives them (docs/benchmark-accuracy.md has J1–J6 of every
/// law against T).
pub const DEFAULT_CONTROL_STEP: f64 = 0.005;

/// The default coupling (communication) step of the built-in systems \[s\].
pub const DEFAULT_COUPLING_STEP: f64 = 0.005;

/// The coupling step h of the co-simulation (the master's base step, the frame's and the
/// dampers' communication step) and the controller's sampling step T (`ctrl.dt_control`):
/// T must be an integer multiple m ≥ 1 of h, so that every sample falls on a communication
/// point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Steps {
    /// Coupling step h \[s\].
    pub coupling: f64,
    /// Control step T \[s\].
    pub control: f64,
}

impl Default for Steps {
    fn default() -> Self {
        Self {
            coupling: DEFAULT_COUPLING_STEP,
            control: DEFAULT_CONTROL_STEP,
        }
    }
}

impl Steps {
    /// Checked steps (see [`control_multiple`]).
    pub fn new(coupling: f64, control: f64) -> Result<Self, String> {
        control_multiple(coupling, control)?;
        Ok(Self { coupling, control })
    }

    /// T = h (the controller sampling at every coupling step).
    pub fn same(h: f64) -> Self {
        Self {
            coupling: h,
            control: h,
        }
    }
}

/// T / h when the control step T is an integer multiple (≥ 1) of the coupling step h (to
/// 1e-9 relative), else an error that names both.
pub fn control_multiple(h: f64, dt_control: f64) -> Result<u64, String> {
    if !(h.is_finite() && h > 0.0) {
        return Err(format!("the coupling step {h} s must be finite and > 0"));
    }
    if !(dt_control.is_finite() && dt_control > 0.0) {
        return Err(format!(
            "the control step {dt_control} s must be finite and > 0"
        ));
    }
    let m = (dt_control / h).round();
    if dt_control < h * (1.0 - 1e-9) {
        return Err(format!(
            "the control step {dt_control} s is smaller than the coupling step {h} s: the \
             controller samples at communication points, so T must be h or a multiple of it \
             (e.g. --coupling-step {dt_control})"
        ));
    }
    if (m * h - dt_control).abs() > 1e-9 * dt_control {
        return Err(format!(
            "the control step {dt_control} s is not an integer multiple of the coupling step \
             {h} s (T/h = {:.4}); choose the coupling step T/m for an integer m, e.g. \
             {dt_control}/{} = {:.6} s",
            dt_control / h,
            (dt_control / h).ceil(),
            dt_control / (dt_control / h).ceil()
        ));
    }
    Ok(m as u64)
}

/// The system `variant` with `layout`, FMUs from `fmu_dir` (`building.fmu`,
/// `mr_damper.fmu`, `ground_motion.fmu`), base step `h` and the controller sampling at the
/// same step (see [`build_steps`] for a control step of its own). The ground motion's
/// `record` and `scale` and the stop time are set per case by the benchmark driver.
pub fn build(variant: Variant, layout: &Layout, fmu_dir: &Path, h: f64) -> SystemSpec {
    build_steps(variant, layout, fmu_dir, Steps::same(h))
}

/// [`build`] with the coupling step `steps.coupling` as base step and
/// `ctrl.dt_control = steps.control` (checked by the caller: [`Steps::new`]).
pub fn build_steps(variant: Variant, layout: &Layout, fmu_dir: &Path, steps: Steps) -> SystemSpec {
    let h = steps.coupling;
    let mut s = SystemSpec::new(variant.name());
    s.component("gm", fmu_dir.join("ground_motion.fmu"));
    s.component("bldg", fmu_dir.join("building.fmu"));
    s.connect("gm.ag", "bldg.ag").expect("instances exist");
    let law = match variant {
        Variant::Controlled(c) => Some(c),
        _ => None,
    };
    if let Some(c) = law {
        s.component(CONTROLLER, fmu_dir.join("controller.fmu"));
        s.param(CONTROLLER, "law", Value::Integer(c));
        s.param(CONTROLLER, "dt_control", Value::Real(steps.control));
        s.param(CONTROLLER, "n_modes", Value::Integer(STUDY_MODES));
        for (k, &n) in layout.iter().enumerate() {
            s.param(
                CONTROLLER,
                &format!("n_dev[{}]", k + 1),
                Value::Integer(n as i32),
            );
        }
        s.connect("gm.ag", "ctrl.ag").expect("instances exist");
        for j in SENSOR_FLOORS {
            s.connect(&format!("bldg.a[{j}]"), &format!("ctrl.a[{j}]"))
                .expect("instances exist");
        }
    }
    let voltage = variant.voltage();
    for (k, &n) in layout.iter().enumerate().filter(|(_, &n)| n > 0) {
        let i = k + 1;
        let c = |a: &mut SystemSpec, from: String, to: String| {
            a.connect(&from, &to).expect("instances exist");
        };
        if law.is_some() {
            c(&mut s, format!("bldg.d[{i}]"), format!("ctrl.d[{i}]"));
            c(&mut s, format!("bldg.dv[{i}]"), format!("ctrl.dv[{i}]"));
        }
        if law == Some(ACTIVE) {
            c(&mut s, format!("ctrl.f_act[{i}]"), format!("bldg.f[{i}]"));
            continue;
        }
        if voltage.is_none() && law.is_none() {
            continue;
        }
        let d = damper_instance(i);
        // the damper integrates its stroke held over the step: hold the step's mean
        s.component(&d, fmu_dir.join("mr_damper.fmu")).input_hold = InputHold::Average;
        s.param(&d, "n_devices", Value::Integer(n as i32));
        c(&mut s, format!("bldg.d[{i}]"), format!("{d}.x"));
        c(&mut s, format!("bldg.dv[{i}]"), format!("{d}.v"));
        c(&mut s, format!("{d}.force"), format!("bldg.f[{i}]"));
        match voltage {
            Some(v) => {
                s.param(&d, "voltage", Value::Real(v));
            }
            None => {
                c(&mut s, format!("{d}.force"), format!("ctrl.f_meas[{i}]"));
                c(&mut s, format!("ctrl.voltage[{i}]"), format!("{d}.voltage"));
            }
        }
    }
    if law == Some(ACTIVE) {
        // the actuators hold each command from its sample instant on: a jump of the forces
        s.param("bldg", "force_jumps", Value::Boolean(true));
    }
    s.experiment.step = Some(h);
    s
}

/// Scale the yield stresses of the system's building (`bldg`: `fy_column`, `fy_beam`) by
/// `scale` against the benchmark's (345 and 248 MPa): the hinges' moment capacities
/// M_y = f_y Z scale with them, the elastic frame (modes, damping, the LQG's design model)
/// does not. 1.4 is the frame whose uncontrolled responses match the thesis's Table C.1
/// (docs/benchmark-accuracy.md, "The frame's yield strength").
pub fn set_yield_scale(spec: &mut SystemSpec, scale: f64) -> Result<(), String> {
    if !(scale.is_finite() && scale > 0.0) {
        return Err(format!("yield scale {scale}: must be a number > 0"));
    }
    if spec.find("bldg").is_none() {
        return Err(format!(
            "system {} has no building `bldg` whose yield stresses could be scaled",
            spec.name
        ));
    }
    let p = building::Params::default();
    spec.param("bldg", "fy_column", Value::Real(scale * p.fy_column));
    spec.param("bldg", "fy_beam", Value::Real(scale * p.fy_beam));
    Ok(())
}

/// The `--yield-scale` option of the commands that build the systems: None for the
/// benchmark frame (1), else the scale; refused when it is not a number > 0, or together with
/// a normalisers file (those are the benchmark frame's responses; another frame is normalised
/// by its own uncontrolled system).
pub fn yield_scale_option(scale: f64, normalisers_file: bool) -> Result<Option<f64>, String> {
    if scale == 1.0 {
        return Ok(None);
    }
    if !(scale.is_finite() && scale > 0.0) {
        return Err(format!("--yield-scale {scale}: must be a number > 0"));
    }
    if normalisers_file {
        return Err(format!(
            "--yield-scale {scale} normalises by the uncontrolled system of the same frame, \
             co-simulated on the same cases; --normalisers FILE holds the benchmark frame's \
             responses: leave it out"
        ));
    }
    Ok(Some(scale))
}

/// The frame parameters that the building instances of `spec` (components whose source is
/// `building.fmu`) set away from the benchmark frame's defaults, as `instance.name = value`
/// (the uncontrolled normalisers of the benchmark frame do not hold for such a system).
pub fn frame_changes(spec: &SystemSpec) -> Vec<String> {
    let p = building::Params::default();
    let defaults = [
        ("E", p.e),
        ("fy_column", p.fy_column),
        ("fy_beam", p.fy_beam),
        ("post_yield_ratio", p.post_yield_ratio),
        ("hinge_length_factor", p.hinge_length_factor),
        ("damping_ratio", p.damping_ratio),
        ("damping_mode_i", p.damping_modes.0 as f64),
        ("damping_mode_j", p.damping_modes.1 as f64),
    ];
    let mut out = Vec::new();
    for c in spec
        .components
        .iter()
        .filter(|c| c.source.file_name().is_some_and(|f| f == "building.fmu"))
    {
        for (name, v) in &c.params {
            let text = v.to_text();
            let changed = match defaults.iter().find(|(n, _)| n == name) {
                Some((_, d)) => !text.trim().parse::<f64>().is_ok_and(|x| x == *d),
                None => name == "p_delta" && !matches!(text.trim(), "false" | "0"),
            };
            if changed {
                out.push(format!("{}.{name} = {text}", c.name));
            }
        }
    }
    out
}

/// Whether the system's building (`bldg`) applies changed device forces as a jump
/// (`force_jumps` true, as [`build`] sets it for the active system).
pub fn building_force_jumps(s: &SystemSpec) -> bool {
    s.find("bldg").is_some_and(|c| {
        c.params.iter().any(|(n, v)| {
            // read as the master sets a Boolean start value from text
            n == "force_jumps"
                && matches!(
                    v.to_text().trim().to_ascii_lowercase().as_str(),
                    "true" | "1"
                )
        })
    })
}

/// The exchange the benchmark systems are run with (`cosim benchmark`, `cosim demo`, the
/// exported systems' SSD annotation): the iterated Gauss–Seidel with its default settings —
/// at the default 5 ms the coupling error of plain Gauss–Seidel (passive-on peak
/// acceleration 12.6 % off the monolithic reference) drops to that of the monolithic
/// solution at the same step (0.34 %), docs/benchmark-accuracy.md.
pub const DEFAULT_EXCHANGE: cosim_master::algorithm::Algorithm =
    cosim_master::algorithm::Algorithm::IteratedGaussSeidel(
        cosim_master::algorithm::Iteration::DEFAULT,
    );

/// Modes of the LQG design model in the study: the controller's default
/// ([`controller::DEFAULT_MODES`], all 20: 40 states, J17), which its default weights (with
/// the storey-drift weight) need; docs/controller.md, "Weights".
pub const STUDY_MODES: i32 = controller::DEFAULT_MODES as i32;

/// The controller's instance name.
pub const CONTROLLER: &str = "ctrl";

/// The accelerometer floors (the controller's default `sensor[i]` mask, thesis ch. 4).
pub const SENSOR_FLOORS: [usize; 10] = [2, 4, 6, 8, 10, 12, 14, 16, 18, 20];

/// The `--sensors` option of the built-in systems: accelerometer floors, comma separated, as
/// a mask (floor i at index i − 1).
pub fn parse_sensors(floors: &str) -> Result<[bool; 20], String> {
    controller::design_cmd::parse_sensors(floors).map_err(|e| format!("--sensors: {e}"))
}

/// Wire the controller of `spec` to the accelerometers of `mask` (floor i at index i − 1):
/// `bldg.a[j]` → `ctrl.a[j]` for exactly the floors of the mask (other accelerometer
/// connections removed, missing ones added in floor order) and the controller's `sensor[j]`
/// parameters set to the mask. A spec without the controller is left as it is.
pub fn set_accelerometers(spec: &mut SystemSpec, mask: &[bool; 20]) -> Result<(), String> {
    if spec.find(CONTROLLER).is_none() {
        return Ok(());
    }
    let on = |j: usize| (1..=20).contains(&j) && mask[j - 1];
    let sensor_of =
        |v: &str| -> Option<usize> { v.strip_prefix("a[")?.strip_suffix(']')?.parse().ok() };
    spec.connections
        .retain(|c| c.to.instance != CONTROLLER || sensor_of(&c.to.variable).is_none_or(on));
    for j in (1..=20).filter(|&j| on(j)) {
        if !spec
            .connections
            .iter()
            .any(|c| c.to.instance == CONTROLLER && sensor_of(&c.to.variable) == Some(j))
        {
            spec.connect(&format!("bldg.a[{j}]"), &format!("{CONTROLLER}.a[{j}]"))
                .map_err(|e| format!("accelerometer on floor {j}: {e}"))?;
        }
    }
    for j in 1..=20 {
        spec.param(CONTROLLER, &format!("sensor[{j}]"), Value::Boolean(on(j)));
    }
    Ok(())
}

/// The damper instances of a system: (storey, instance, n_devices) for every instance named
/// `damper_<i>` (`damper_01`, or unpadded `damper_1` in older SSD files) (the convention of [`build`]; SSD files under `examples/benchmark/` keep it).
pub fn dampers(s: &SystemSpec) -> Vec<(usize, String, u32)> {
    s.components
        .iter()
        .filter_map(|c| {
            let i: usize = c.name.strip_prefix("damper_")?.parse().ok()?;
            let n = c
                .params
                .iter()
                .find(|(p, _)| p == "n_devices")
                .map_or(Some(1), |(_, v)| match v {
                    Value::Integer(n) => u32::try_from(*n).ok(),
                    Value::Real(x) => Some(*x as u32),
                    Value::Text(t) | Value::String(t) => t.trim().parse().ok(),
                    Value::Boolean(_) => None,
                })?;
            Some((i, c.name.clone(), n))
        })
        .collect()
}

/// The variables a controller FMU drives (`damper_i.voltage`) and the sensors it reads
/// (`bldg.a[j]`), for the controller issue: 10 accelerometers on floors 2, 4, …, 20
/// (thesis ch. 4).
pub fn with_controller_ports(layout: &Layout) -> (Vec<String>, Vec<String>) {
    let inputs = layout
        .iter()
        .enumerate()
        .filter(|(_, &n)| n > 0)
        .map(|(k, _)| format!("{}.voltage", damper_instance(k + 1)))
        .collect();
    let sensors = (1..=10).map(|j| format!("bldg.a[{}]", 2 * j)).collect();
    (inputs, sensors)
}

/// The device forces of a system for J11–J14: (storey, force variable, devices) — the
/// dampers' `force`, or `ctrl.f_act[i]` of an active controller (law 11, `n_dev[i]` > 0).
pub fn device_forces(s: &SystemSpec) -> Vec<(usize, String, u32)> {
    let d = dampers(s);
    if !d.is_empty() {
        return d
            .into_iter()
            .map(|(i, n, k)| (i, format!("{n}.force"), k))
            .collect();
    }
    let Some(c) = s.find(CONTROLLER) else {
        return Vec::new();
    };
    if int_param(c, "law") != Some(ACTIVE) {
        return Vec::new();
    }
    (1..=20)
        .filter_map(|i| {
            let n = int_param(c, &format!("n_dev[{i}]"))?;
            (n > 0).then(|| (i, format!("{CONTROLLER}.f_act[{i}]"), n as u32))
        })
        .collect()
}

fn int_param(c: &cosim_master::system::Component, name: &str) -> Option<i32> {
    c.params
        .iter()
        .find(|(p, _)| p == name)
        .and_then(|(_, v)| match v {
            Value::Integer(n) => Some(*n),
            Value::Real(x) => Some(*x as i32),
            Value::Text(t) | Value::String(t) => t.trim().parse().ok(),
            Value::Boolean(_) => None,
        })
}

/// J15–J17 of a system: devices; sensors = the accelerometers connected to `ctrl.a[j]` plus,
/// for laws that read them, one force sensor per storey with devices (`f_meas`: COC, MCOC,
/// Lyapunov, bang-bang, max. energy dissipation, MHF, signum) or one stroke sensor per storey
/// (MaxMin's forward damper model is driven by the measured d_i, dv_i), or both (TSKInv: the
/// stroke velocity gives the stroke acceleration, f_meas the force feedback); controller
/// states = 2 × `n_modes` (default 10) of the LQG design model. Passive systems: 0 sensors, 0 states.
pub fn control_counts(s: &SystemSpec, devices: &[(usize, String, u32)]) -> ControlSystem {
    let n: u32 = devices.iter().map(|d| d.2).sum();
    let Some(c) = s.find(CONTROLLER) else {
        return ControlSystem {
            devices: n,
            sensors: 0,
            controller_states: 0,
        };
    };
    let law = int_param(c, "law").unwrap_or(2);
    let accel = s
        .connections
        .iter()
        .filter(|k| k.to.instance == CONTROLLER && k.to.variable.starts_with("a["))
        .count() as u32;
    let storeys = devices.len() as u32;
    let extra = match law {
        2 | 3 | 4 | 6..=10 => storeys,
        5 => 2 * storeys,
        _ => 0,
    };
    ControlSystem {
        devices: n,
        sensors: if law <= 1 { 0 } else { accel + extra },
        controller_states: if law <= 1 {
            0
        } else {
            2 * int_param(c, "n_modes").unwrap_or(10) as u32
        },
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The built-in systems set no frame parameter; a yield scale sets both yield stresses
    /// (and nothing else) and is what `frame_changes` reports; a building without `bldg`
    /// or a scale <= 0 is refused.
    #[test]
    fn a_yield_scale_sets_both_yield_stresses() {
        let dir = std::path::Path::new("dist");
        let mut spec = build(Variant::Controlled(ACTIVE), &DEFAULT_LAYOUT, dir, 0.005);
        assert!(frame_changes(&spec).is_empty());
        set_yield_scale(&mut spec, 1.4).unwrap();
        let changes = frame_changes(&spec);
        assert_eq!(changes.len(), 2, "{changes:?}");
        let value = |name: &str| {
            spec.find("bldg")
                .unwrap()
                .params
                .iter()
                .rev()
                .find(|(n, _)| n == name)
                .map(|(_, v)| v.to_text())
        };
        let p = building::Params::default();
        assert_eq!(
            value("fy_column"),
            Some(cosim_master::io::format_repr(1.4 * p.fy_column))
        );
        assert_eq!(
            value("fy_beam"),
            Some(cosim_master::io::format_repr(1.4 * p.fy_beam))
        );
        spec.param("bldg", "p_delta", Value::Boolean(true));
        assert_eq!(frame_changes(&spec).len(), 3);
        for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            assert!(set_yield_scale(&mut spec, bad).is_err(), "{bad}");
        }
        let mut none = SystemSpec::new("no-building");
        assert!(set_yield_scale(&mut none, 1.4)
            .unwrap_err()
            .contains("bldg"));
    }

    #[test]
    fn control_step_must_be_a_multiple_of_the_coupling_step() {
        assert_eq!(control_multiple(0.005, 0.005), Ok(1));
        assert_eq!(control_multiple(0.0005, 0.005), Ok(10));
        assert_eq!(control_multiple(0.001, 0.01), Ok(10));
        assert_eq!(control_multiple(0.00025, 0.0025), Ok(10));
        let e = control_multiple(0.01, 0.005).unwrap_err();
        assert!(e.contains("smaller than the coupling step"), "{e}");
        let e = control_multiple(0.002, 0.005).unwrap_err();
        assert!(
            e.contains("not an integer multiple") && e.contains("0.005/3"),
            "{e}"
        );
        assert!(control_multiple(0.0, 0.005).is_err());
        assert!(control_multiple(0.001, f64::NAN).is_err());
        assert!(Steps::new(0.001, 0.005).is_ok());
    }

    #[test]
    fn the_control_step_reaches_the_controller_and_the_coupling_step_the_experiment() {
        let v = Variant::parse("coc").unwrap();
        let s = build_steps(
            v,
            &DEFAULT_LAYOUT,
            Path::new(""),
            Steps::new(0.001, 0.005).unwrap(),
        );
        assert_eq!(s.experiment.step, Some(0.001));
        let c = s.find(CONTROLLER).unwrap();
        let dt = c
            .params
            .iter()
            .find(|(p, _)| p == "dt_control")
            .map(|(_, v)| v.clone());
        assert_eq!(dt, Some(Value::Real(0.005)));
    }
}
