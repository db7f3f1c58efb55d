//! The benchmark systems: the 20-storey frame (`building` FMU) excited by `ground_motion`,
//! uncontrolled or with MR dampers (`mr_damper`, one instance per storey that has devices)
//! held at a constant command voltage (passive-off 0 V, passive-on 10 V).
//!
//! Instances and connections (storey i with n_i > 0 devices):
//! ```text
//! gm.ag → bldg.ag
//! bldg.d[i] → damper_i.x      bldg.dv[i] → damper_i.v      damper_i.force → bldg.f[i]
//! damper_i: n_devices = n_i, voltage (input, start value) = 0 or 10 V
//! ```
//! A controller FMU (issue 7) replaces the constant voltages by connections
//! `ctrl.voltage[i] → damper_i.voltage`; [`with_controller_ports`] lists the names it needs.
//!
//! The 25 devices act on the modelled N-S frame (half the building's seismic mass); the
//! evaluation divides by that frame's seismic weight (`evaluation::SEISMIC_WEIGHT_FRAME`).

use crate::system::{SystemSpec, Value};
use std::path::Path;

/// Devices per storey 1…20.
pub type Layout = [u32; 20];

/// The default layout: 25 devices over 16 storeys, the thesis's Table 3-4 ("Optimal MR
/// damper placements", trade-off scenario, 25 dampers), which chapter 4 uses for Figure 4.6.
/// See `examples/benchmark/README.md` for how the row was read.
pub const DEFAULT_LAYOUT: Layout = [2, 3, 0, 2, 0, 2, 1, 0, 3, 2, 1, 1, 2, 1, 1, 0, 1, 1, 1, 1];

/// Which system.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variant {
    /// No devices.
    Uncontrolled,
    /// Dampers at 0 V.
    PassiveOff,
    /// Dampers at v_max = 10 V.
    PassiveOn,
}

impl Variant {
    /// Parse `uncontrolled`, `passive-off`, `passive-on`.
    pub fn parse(s: &str) -> Option<Variant> {
        match s {
            "uncontrolled" => Some(Variant::Uncontrolled),
            "passive-off" => Some(Variant::PassiveOff),
            "passive-on" => Some(Variant::PassiveOn),
            _ => None,
        }
    }

    /// The name used for the system and its folder under `examples/benchmark/`.
    pub fn name(self) -> &'static str {
        match self {
            Variant::Uncontrolled => "uncontrolled",
            Variant::PassiveOff => "passive-off",
            Variant::PassiveOn => "passive-on",
        }
    }

    /// The constant command voltage (None: no devices).
    pub fn voltage(self) -> Option<f64> {
        match self {
            Variant::Uncontrolled => None,
            Variant::PassiveOff => Some(0.0),
            Variant::PassiveOn => Some(10.0),
        }
    }
}

/// Parse a layout `2,3,0,…` (20 counts, storeys 1…20).
pub fn parse_layout(s: &str) -> Result<Layout, String> {
    let v: Vec<u32> = s
        .split(',')
        .map(|x| x.trim().parse::<u32>())
        .collect::<Result<_, _>>()
        .map_err(|e| format!("--layout {s}: {e}"))?;
    v.try_into()
        .map_err(|v: Vec<u32>| format!("--layout: 20 counts expected, not {}", v.len()))
}

/// Instance name of storey i's dampers.
pub fn damper_instance(storey: usize) -> String {
    format!("damper_{storey}")
}

/// The system `variant` with `layout`, FMUs from `fmu_dir` (`building.fmu`,
/// `mr_damper.fmu`, `ground_motion.fmu`), base step `h`. The ground motion's `record` and
/// `scale` and the stop time are set per case by the benchmark driver.
pub fn build(variant: Variant, layout: &Layout, fmu_dir: &Path, h: f64) -> SystemSpec {
    let mut s = SystemSpec::new(variant.name());
    s.component("gm", fmu_dir.join("ground_motion.fmu"));
    s.component("bldg", fmu_dir.join("building.fmu"));
    s.connect("gm.ag", "bldg.ag").expect("instances exist");
    if let Some(v) = variant.voltage() {
        for (k, &n) in layout.iter().enumerate().filter(|(_, &n)| n > 0) {
            let i = k + 1;
            let d = damper_instance(i);
            s.component(&d, fmu_dir.join("mr_damper.fmu"));
            s.param(&d, "n_devices", Value::Integer(n as i32));
            s.param(&d, "voltage", Value::Real(v));
            s.connect(&format!("bldg.d[{i}]"), &format!("{d}.x"))
                .expect("instances exist");
            s.connect(&format!("bldg.dv[{i}]"), &format!("{d}.v"))
                .expect("instances exist");
            s.connect(&format!("{d}.force"), &format!("bldg.f[{i}]"))
                .expect("instances exist");
        }
    }
    s.experiment.step = Some(h);
    s
}

/// The damper instances of a system: (storey, instance, n_devices) for every instance named
/// `damper_<i>` (the convention of [`build`]; SSD files under `examples/benchmark/` keep it).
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
