//! The variable table of the `controller` FMU, checked against
//! `model-descriptions/controller.xml` by `tests/contract.rs`.
//!
//! Value references (per type, FMI 2.0 §2.2.7):
//! - Real inputs: `ag` 0, `a[i]` 100 + i, `f_meas[i]` 200 + i, `d[i]` 300 + i, `dv[i]` 400 + i;
//! - Real outputs: `voltage[i]` 500 + i, `f_des[i]` 600 + i, `f_act[i]` 700 + i,
//!   `a_meas[i]` 800 + i;
//! - Real parameters 1000–1012 (`q_drift` 1011 and `q_velocity` 1012 last in
//!   `<ModelVariables>`);
//! - Integer parameters: `law` 0, `seed` 1, `n_modes` 2, `adc_bits` 3, `signum_n` 4,
//!   `estimator_force` 5, `input_timing` 6, `saturation` 7 (last in `<ModelVariables>`),
//!   `n_dev[i]` 100 + i;
//! - Boolean parameters `sensor[i]` 100 + i; String parameters `design` 0, `tsk_inverse` 1,
//!   `tsk_forward` 2.
//!
//! Outputs change only at samples inside `fmi2DoStep` (no direct feedthrough).

use controller::Weights;
use fmi2_export::{ValueRef, VariableSpec};

/// The controller crate's default weights (the FMU's start values).
const W: Weights = Weights::DEFAULT;

pub const AG: ValueRef = 0;
pub const A0: ValueRef = 100;
pub const F_MEAS0: ValueRef = 200;
pub const D0: ValueRef = 300;
pub const DV0: ValueRef = 400;
pub const VOLTAGE0: ValueRef = 500;
pub const F_DES0: ValueRef = 600;
pub const F_ACT0: ValueRef = 700;
pub const A_MEAS0: ValueRef = 800;

pub const V_MAX: ValueRef = 1000;
pub const F_CAPACITY: ValueRef = 1001;
pub const DT_CONTROL: ValueRef = 1002;
pub const NOISE_RMS: ValueRef = 1003;
pub const SENSITIVITY: ValueRef = 1004;
pub const ADC_RANGE: ValueRef = 1005;
pub const Q_WEIGHT: ValueRef = 1006;
pub const R_WEIGHT: ValueRef = 1007;
pub const GAMMA_G: ValueRef = 1008;
pub const MHF_GAIN: ValueRef = 1009;
pub const SIGNUM_K: ValueRef = 1010;
pub const Q_DRIFT: ValueRef = 1011;
pub const Q_VELOCITY: ValueRef = 1012;
pub const FORWARD_TOLERANCE: ValueRef = 1013;
pub const LAST_REAL_PARAM: ValueRef = FORWARD_TOLERANCE;

/// Integer value references.
pub const LAW: ValueRef = 0;
pub const SEED: ValueRef = 1;
pub const N_MODES: ValueRef = 2;
pub const ADC_BITS: ValueRef = 3;
pub const SIGNUM_N: ValueRef = 4;
pub const ESTIMATOR_FORCE: ValueRef = 5;
pub const INPUT_TIMING: ValueRef = 6;
pub const SATURATION: ValueRef = 7;
pub const N_DEV0: ValueRef = 100;
/// Boolean value references.
pub const SENSOR0: ValueRef = 100;
/// String value references.
pub const DESIGN: ValueRef = 0;
pub const TSK_INVERSE: ValueRef = 1;
pub const TSK_FORWARD: ValueRef = 2;

const fn n_dev(name: &'static str, vr: ValueRef, start: i32, d: &'static str) -> VariableSpec {
    VariableSpec::integer_parameter(name, vr, start, d)
        .with_min(0.0)
        .with_max(100.0)
}

/// 20 rows of a per-floor family: `name[i]`, vr `base + i`.
macro_rules! family {
    ($mk:path, $name:literal, $base:expr, $unit:literal, $desc:literal) => {
        family!(@rows $mk, $name, $base, $unit, $desc;
            1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20)
    };
    (@rows $mk:path, $name:literal, $base:expr, $unit:literal, $desc:literal; $($i:literal)*) => {
        [$($mk(concat!($name, "[", $i, "]"), $base + $i, $unit, concat!($desc, " ", $i)),)*]
    };
}

/// Per-floor family with per-row start values.
macro_rules! family_start {
    ($mk:path, $name:literal, $base:expr, $desc:literal, [$($s:expr),*]) => {
        family_start!(@rows $mk, $name, $base, $desc;
            1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20; $($s),*)
    };
    (@rows $mk:path, $name:literal, $base:expr, $desc:literal; $($i:literal)*; $($s:expr),*) => {
        [$($mk(concat!($name, "[", $i, "]"), $base + $i, $s, concat!($desc, " ", $i)),)*]
    };
}

const IN_AG: [VariableSpec; 1] = [VariableSpec::real_input(
    "ag",
    AG,
    "m/s2",
    "Ground acceleration (used by the decentralised bang-bang law)",
)];
const IN_A: [VariableSpec; 20] = family!(VariableSpec::real_input, "a", A0, "m/s2", "True absolute acceleration (the sensor model adds noise; only floors with sensor[i] are read) of floor");
const IN_F: [VariableSpec; 20] = family!(
    VariableSpec::real_input,
    "f_meas",
    F_MEAS0,
    "N",
    "Measured total device force (positive resists positive dv) of storey"
);
const IN_D: [VariableSpec; 20] = family!(
    VariableSpec::real_input,
    "d",
    D0,
    "m",
    "Measured drift (device stroke) of storey"
);
const IN_DV: [VariableSpec; 20] = family!(
    VariableSpec::real_input,
    "dv",
    DV0,
    "m/s",
    "Measured drift velocity of storey"
);
const OUT_V: [VariableSpec; 20] = family!(
    VariableSpec::real_discrete_output,
    "voltage",
    VOLTAGE0,
    "V",
    "Command voltage in [0, v_max] to the dampers of storey"
);
const OUT_FD: [VariableSpec; 20] = family!(
    VariableSpec::real_discrete_output,
    "f_des",
    F_DES0,
    "N",
    "Desired total force of the LQG primary controller of storey"
);
const OUT_FA: [VariableSpec; 20] = family!(
    VariableSpec::real_discrete_output,
    "f_act",
    F_ACT0,
    "N",
    "Active law only: ideal actuator force f_des clipped to n_dev*f_capacity (else 0) of storey"
);
const OUT_AM: [VariableSpec; 20] = family!(
    VariableSpec::real_discrete_output,
    "a_meas",
    A_MEAS0,
    "m/s2",
    "Measured acceleration after noise and A/D (0 without a sensor) of floor"
);

const REAL_PARAMS: [VariableSpec; 11] = [
    VariableSpec::real_parameter("v_max", V_MAX, 10.0, "V", "Maximum command voltage")
        .with_min(0.0),
    VariableSpec::real_parameter(
        "f_capacity",
        F_CAPACITY,
        1e6,
        "N",
        "Capacity of one device (MCOC f_max per device, active clipping)",
    )
    .with_min(0.0),
    VariableSpec::real_parameter(
        "dt_control",
        DT_CONTROL,
        0.005,
        "s",
        "Control period: samples at t0 + k*dt_control, outputs held in between",
    )
    .with_min(1e-6),
    VariableSpec::real_parameter("noise_rms", NOISE_RMS, 0.03, "V", "Accelerometer noise RMS")
        .with_min(0.0),
    VariableSpec::real_parameter(
        "sensitivity",
        SENSITIVITY,
        1.0197162129779282,
        "V.s2/m",
        "Accelerometer sensitivity (10 V/g)",
    )
    .with_min(1e-9),
    VariableSpec::real_parameter(
        "adc_range",
        ADC_RANGE,
        10.0,
        "V",
        "A/D full-scale range +-adc_range",
    )
    .with_min(1e-9),
    VariableSpec::real_parameter(
        "q_weight",
        Q_WEIGHT,
        W.q_accel,
        "",
        "LQG weight on each floor absolute acceleration (SI)",
    )
    .with_min(0.0),
    VariableSpec::real_parameter(
        "r_weight",
        R_WEIGHT,
        W.r_force,
        "",
        "LQG weight on each per-device force (SI)",
    )
    .with_min(0.0),
    VariableSpec::real_parameter(
        "gamma_g",
        GAMMA_G,
        W.gamma_g,
        "",
        "Ratio of ground-acceleration to sensor-noise intensity for the Kalman filter",
    )
    .with_min(0.0),
    VariableSpec::real_parameter(
        "mhf_gain",
        MHF_GAIN,
        5e7,
        "N/m",
        "Modulated homogeneous friction gain g_n per device",
    )
    .with_min(0.0),
    VariableSpec::real_parameter(
        "signum_k",
        SIGNUM_K,
        -0.1,
        "",
        "Signum law constant K (eq. 4.23)",
    ),
];

const INT_PARAMS: [VariableSpec; 6] = [
    VariableSpec::integer_parameter("law", LAW, 2, "Voltage law: 0 passive-off, 1 passive-on, 2 COC, 3 MCOC, 4 MaxMin, 5 TSKInv, 6 Lyapunov, 7 decentralised bang-bang, 8 maximum energy dissipation, 9 modulated homogeneous friction, 10 signum, 11 active").with_min(0.0).with_max(11.0),
    VariableSpec::integer_parameter("seed", SEED, 1, "Seed of the sensor noise"),
    VariableSpec::integer_parameter("n_modes", N_MODES, controller::DEFAULT_MODES as i32, "Modes of the design model (state dimension 2*n_modes) when the design is computed at initialisation").with_min(1.0).with_max(20.0),
    VariableSpec::integer_parameter("adc_bits", ADC_BITS, 12, "A/D resolution in bits; 0 = no quantisation").with_min(0.0).with_max(24.0),
    VariableSpec::integer_parameter("signum_n", SIGNUM_N, 6, "Signum law N (eq. 4.23)").with_min(1.0).with_max(1000.0),
    VariableSpec::integer_parameter("estimator_force", ESTIMATOR_FORCE, 0, "Forces fed to the Kalman estimator: 0 measured f_meas, 1 desired f_des (thesis 4.34)").with_min(0.0).with_max(1.0),
];

const N_DEV: [VariableSpec; 20] = family_start!(
    n_dev,
    "n_dev",
    N_DEV0,
    "Number of devices in storey",
    [2, 3, 0, 2, 0, 2, 1, 0, 3, 2, 1, 1, 2, 1, 1, 0, 1, 1, 1, 1]
);
const SENSOR: [VariableSpec; 20] = family_start!(
    VariableSpec::boolean_parameter,
    "sensor",
    SENSOR0,
    "Accelerometer on floor",
    [
        false, true, false, true, false, true, false, true, false, true, false, true, false, true,
        false, true, false, true, false, true
    ]
);

const DESIGN_PARAM: [VariableSpec; 3] = [
    VariableSpec::string_parameter("design", DESIGN, "", "Design file (JSON from cosim design: gains, weights, weight profiles, ground-accelerometer noise); its gains are used when the weight parameters match the file, otherwise the design is recomputed with the profiles of the file; relative paths resolve in the resources folder, then the working directory; empty = computed at initialisation"),
    VariableSpec::string_parameter("tsk_inverse", TSK_INVERSE, "tskinv-inverse.json", "Inverse TSK model of law 5 (TSKInv, JSON of tsk-fuzzy, one device, docs/tsk-model-format.md); relative paths resolve in the resources folder, then the working directory; read only when law = 5"),
    VariableSpec::string_parameter("tsk_forward", TSK_FORWARD, "", "Optional forward TSK model of the device force for law 5: when set its prediction replaces f_meas in the inverse model's force feedback; empty = measured force"),
];

const TIMING_PARAM: [VariableSpec; 1] = [VariableSpec::integer_parameter(
    "input_timing",
    INPUT_TIMING,
    0,
    "When the inputs set before fmi2DoStep(t, h) were sampled: 0 at t (Jacobi exchange), 1 at t + h (Gauss-Seidel with the controller after its sensors' sources): they are then used one step later, the first being those set during initialisation (docs/controller.md)",
)
.with_min(0.0)
.with_max(1.0)];

const WEIGHT_PARAMS: [VariableSpec; 2] = [
    VariableSpec::real_parameter(
        "q_drift",
        Q_DRIFT,
        W.q_drift,
        "",
        "LQG weight on each storey drift (SI, 1/m2)",
    )
    .with_min(0.0),
    VariableSpec::real_parameter(
        "q_velocity",
        Q_VELOCITY,
        W.q_velocity,
        "",
        "LQG weight on each storey drift velocity (SI, s2/m2)",
    )
    .with_min(0.0),
];

const FORWARD_PARAMS: [VariableSpec; 1] = [VariableSpec::real_parameter(
    "forward_tolerance",
    FORWARD_TOLERANCE,
    controller::runtime::DEFAULT_FORWARD_TOLERANCE,
    "",
    "MaxMin: relative tolerance of the forward damper model's integrator, in (0, 0.01] (the damper FMUs keep their own tolerance)",
)
.with_min(0.0)
.with_max(0.01)];

const fn concat<const N: usize>(parts: &[&[VariableSpec]]) -> [VariableSpec; N] {
    let mut out = [IN_AG[0]; N];
    let (mut k, mut p) = (0, 0);
    while p < parts.len() {
        let mut i = 0;
        while i < parts[p].len() {
            out[k] = parts[p][i];
            k += 1;
            i += 1;
        }
        p += 1;
    }
    assert!(k == N, "table length");
    out
}

const SATURATION_PARAM: [VariableSpec; 1] = [VariableSpec::integer_parameter(
    "saturation",
    SATURATION,
    0,
    "Active law: 0 each storey's demand clipped to its capacity n_dev*f_capacity; 1 every storey's demand scaled by one factor, so that the most loaded storey is at its capacity and the LQG's force pattern is kept",
)
.with_min(0.0)
.with_max(1.0)];

const COUNT: usize = 1 + 20 * 8 + 11 + 6 + 20 + 20 + 3 + 1 + 2 + 1 + 1;

/// All variables, in the order of the XML.
pub static VARIABLES: &[VariableSpec] = &concat::<COUNT>(&[
    &IN_AG,
    &IN_A,
    &IN_F,
    &IN_D,
    &IN_DV,
    &OUT_V,
    &OUT_FD,
    &OUT_FA,
    &OUT_AM,
    &REAL_PARAMS,
    &INT_PARAMS,
    &N_DEV,
    &SENSOR,
    &DESIGN_PARAM,
    &TIMING_PARAM,
    &WEIGHT_PARAMS,
    &FORWARD_PARAMS,
    &SATURATION_PARAM,
]);
