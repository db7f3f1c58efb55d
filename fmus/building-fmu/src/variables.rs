//! The variable table of the `building` FMU, checked against
//! `model-descriptions/building.xml` by `tests/contract.rs`.
//!
//! Value references (per type, FMI 2.0 §2.2.7):
//! - Real inputs: `ag` 0, `f[i]` 100 + i;
//! - Real outputs: `a[i]` 200 + i, `x[i]` 300 + i, `v[i]` 400 + i, `d[i]` 500 + i,
//!   `dv[i]` 600 + i, `base_shear` 700, running peaks, norms and damage 701–715;
//! - monitoring truth (Real outputs): `f_tangent[k]` 800 + k (k = 1…5), `k_tangent[i]`
//!   820 + i, `storey_peak_ductility[i]` 860 + i;
//! - Real parameters 1000–1008; Integer: output `plastic_connections` 0, parameters
//!   `damping_mode_i` 1, `damping_mode_j` 2, outputs `active_hinges_total` 3,
//!   `tangent_status` 4, `active_hinges[i]` 100 + i, `yielded_hinges[i]` 200 + i;
//!   Boolean parameters `p_delta` 0, `force_jumps` 1 (the last variable of the table).
//!
//! The monitoring truth (`building::monitor_truth`) is computed only when one of its
//! outputs is read, once per step (and per set of yielding hinge ends).
//!
//! Outputs are the state at the end of the last step (computed with the inputs held over
//! that step): no output depends directly on an input (no direct feedthrough), so a
//! controller FMU can close the loop without an algebraic loop.

use fmi2_export::{
    Causality as C, Initial as I, ScalarType, Start, ValueRef, Variability as V, VariableSpec,
};

pub const AG: ValueRef = 0;
pub const F0: ValueRef = 100;
pub const A0: ValueRef = 200;
pub const X0: ValueRef = 300;
pub const V0: ValueRef = 400;
pub const D0: ValueRef = 500;
pub const DV0: ValueRef = 600;
pub const BASE_SHEAR: ValueRef = 700;
pub const PEAK_DRIFT_RATIO: ValueRef = 701;
pub const PEAK_ACCEL: ValueRef = 702;
pub const PEAK_BASE_SHEAR: ValueRef = 703;
pub const PEAK_DISP: ValueRef = 704;
pub const PEAK_VEL: ValueRef = 705;
pub const RMS_DRIFT_RATIO: ValueRef = 706;
pub const RMS_ACCEL: ValueRef = 707;
pub const RMS_BASE_SHEAR: ValueRef = 708;
pub const PEAK_DUCTILITY: ValueRef = 709;
pub const RMS_DUCTILITY: ValueRef = 710;
pub const HYSTERETIC_ENERGY: ValueRef = 711;
pub const ENERGY_NORM: ValueRef = 712;
pub const INPUT_ENERGY: ValueRef = 713;
pub const DAMPING_ENERGY: ValueRef = 714;
pub const DEVICE_ENERGY: ValueRef = 715;
pub const LAST_OUTPUT: ValueRef = DEVICE_ENERGY;
/// Monitoring truth: `f_tangent[k]` = `F_TANGENT0 + k`, k = 1…5.
pub const F_TANGENT0: ValueRef = 800;
/// `k_tangent[i]` = `K_TANGENT0 + i`.
pub const K_TANGENT0: ValueRef = 820;
/// `storey_peak_ductility[i]` = `STOREY_DUCTILITY0 + i`.
pub const STOREY_DUCTILITY0: ValueRef = 860;

pub const DAMPING_RATIO: ValueRef = 1000;
pub const POST_YIELD_RATIO: ValueRef = 1001;
pub const E: ValueRef = 1002;
pub const FY_COLUMN: ValueRef = 1003;
pub const FY_BEAM: ValueRef = 1004;
pub const HINGE_LENGTH_FACTOR: ValueRef = 1005;
pub const STEP_SIZE: ValueRef = 1006;
pub const RTOL: ValueRef = 1007;
pub const GRAVITY: ValueRef = 1008;

/// Integer value references.
pub const PLASTIC_CONNECTIONS: ValueRef = 0;
pub const DAMPING_MODE_I: ValueRef = 1;
pub const DAMPING_MODE_J: ValueRef = 2;
pub const ACTIVE_HINGES_TOTAL: ValueRef = 3;
pub const TANGENT_STATUS: ValueRef = 4;
/// `active_hinges[i]` = `ACTIVE_HINGES0 + i`.
pub const ACTIVE_HINGES0: ValueRef = 100;
/// `yielded_hinges[i]` = `YIELDED_HINGES0 + i`.
pub const YIELDED_HINGES0: ValueRef = 200;
/// Boolean value references.
pub const P_DELTA: ValueRef = 0;
pub const FORCE_JUMPS: ValueRef = 1;

/// 20 rows of a per-floor family: `name[i]`, vr `base + i`.
macro_rules! family {
    ($mk:ident, $name:literal, $base:expr, $unit:literal, $desc:literal) => {
        family!(@rows VariableSpec::$mk, $name, $base, $unit, $desc;
            1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20)
    };
    (fn $mk:path, $name:literal, $base:expr, $unit:literal, $desc:literal) => {
        family!(@rows $mk, $name, $base, $unit, $desc;
            1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20)
    };
    (@rows $mk:path, $name:literal, $base:expr, $unit:literal, $desc:literal; $($i:literal)*) => {
        [$($mk(concat!($name, "[", $i, "]"), $base + $i, $unit, concat!($desc, " ", $i)),)*]
    };
}

/// A discrete Integer output (the unit argument is unused: Integers carry none).
const fn integer_output(
    name: &'static str,
    value_reference: ValueRef,
    _unit: &'static str,
    description: &'static str,
) -> VariableSpec {
    VariableSpec::real(
        name,
        value_reference,
        C::Output,
        V::Discrete,
        Some(I::Calculated),
        Start::None,
        description,
    )
    .with_type(ScalarType::Integer)
}

const SCALAR_IN: [VariableSpec; 1] = [VariableSpec::real_input(
    "ag",
    AG,
    "m/s2",
    "Ground acceleration",
)];
const F: [VariableSpec; 20] = family!(
    real_input,
    "f",
    F0,
    "N",
    "Total device force (positive resists positive drift velocity; the frame receives -f on floor i and +f on floor i-1) of storey"
);
const A: [VariableSpec; 20] = family!(
    real_output,
    "a",
    A0,
    "m/s2",
    "Absolute acceleration of floor"
);
const X: [VariableSpec; 20] = family!(
    real_output,
    "x",
    X0,
    "m",
    "Displacement relative to the ground of floor"
);
const VEL: [VariableSpec; 20] = family!(
    real_output,
    "v",
    V0,
    "m/s",
    "Velocity relative to the ground of floor"
);
const D: [VariableSpec; 20] = family!(real_output, "d", D0, "m", "Drift x[i] - x[i-1] of storey");
const DV: [VariableSpec; 20] = family!(
    real_output,
    "dv",
    DV0,
    "m/s",
    "Drift velocity v[i] - v[i-1] of storey"
);

const SCALAR_OUT: [VariableSpec; 16] = [
    VariableSpec::real_output(
        "base_shear",
        BASE_SHEAR,
        "N",
        "Base shear sum of m_i a[i] (frame masses)",
    ),
    VariableSpec::real_output(
        "peak_drift_ratio",
        PEAK_DRIFT_RATIO,
        "",
        "Peak so far of max_i |d[i]|/h_i (J1)",
    ),
    VariableSpec::real_output(
        "peak_accel",
        PEAK_ACCEL,
        "m/s2",
        "Peak so far of max_i |a[i]| (J2)",
    ),
    VariableSpec::real_output(
        "peak_base_shear",
        PEAK_BASE_SHEAR,
        "N",
        "Peak so far of |base_shear| (J3)",
    ),
    VariableSpec::real_output(
        "peak_disp",
        PEAK_DISP,
        "m",
        "Peak so far of max_i |x[i]| (J12)",
    ),
    VariableSpec::real_output(
        "peak_vel",
        PEAK_VEL,
        "m/s",
        "Peak so far of max_i |v[i]| (J13, J14)",
    ),
    VariableSpec::real_output(
        "rms_drift_ratio",
        RMS_DRIFT_RATIO,
        "",
        "max_i of the running RMS of d[i]/h_i (J4)",
    ),
    VariableSpec::real_output(
        "rms_accel",
        RMS_ACCEL,
        "m/s2",
        "max_i of the running RMS of a[i] (J5)",
    ),
    VariableSpec::real_output(
        "rms_base_shear",
        RMS_BASE_SHEAR,
        "N",
        "Running RMS of base_shear (J6)",
    ),
    VariableSpec::real_output(
        "peak_ductility",
        PEAK_DUCTILITY,
        "",
        "Peak so far of the member-end curvature ductility |phi|/phi_y (J7)",
    ),
    VariableSpec::real_output(
        "rms_ductility",
        RMS_DUCTILITY,
        "",
        "max over member ends of the running RMS of the curvature ductility (J10)",
    ),
    VariableSpec::real_output(
        "hysteretic_energy",
        HYSTERETIC_ENERGY,
        "J",
        "Plastic work of all hinges so far",
    ),
    VariableSpec::real_output(
        "energy_norm",
        ENERGY_NORM,
        "m",
        "max over member ends of the plastic work / (M_y phi_y) (J8)",
    ),
    VariableSpec::real_output(
        "input_energy",
        INPUT_ENERGY,
        "J",
        "Energy input by the ground motion so far",
    ),
    VariableSpec::real_output(
        "damping_energy",
        DAMPING_ENERGY,
        "J",
        "Energy dissipated by the Rayleigh damping so far",
    ),
    VariableSpec::real_output(
        "device_energy",
        DEVICE_ENERGY,
        "J",
        "Work of the device forces on the frame so far (negative when devices dissipate)",
    ),
];

const INT_OUT: [VariableSpec; 1] = [VariableSpec::real(
    "plastic_connections",
    PLASTIC_CONNECTIONS,
    C::Output,
    V::Discrete,
    Some(I::Calculated),
    Start::None,
    "Member ends that have yielded so far (J9)",
)
.with_type(ScalarType::Integer)];

const PARAMS: [VariableSpec; 12] = [
    VariableSpec::real_parameter("damping_ratio", DAMPING_RATIO, 0.02, "", "Rayleigh damping ratio at the two anchor modes")
        .with_min(0.0)
        .with_max(0.5),
    VariableSpec::real_parameter("post_yield_ratio", POST_YIELD_RATIO, 0.02, "", "Post-yield stiffness ratio of the plastic hinges (kinematic hardening)")
        .with_min(0.0)
        .with_max(0.5),
    VariableSpec::real_parameter("E", E, 199e9, "Pa", "Young's modulus of the steel")
        .with_min(1e9),
    VariableSpec::real_parameter("fy_column", FY_COLUMN, 345e6, "Pa", "Yield stress of the columns")
        .with_min(1e6),
    VariableSpec::real_parameter("fy_beam", FY_BEAM, 248e6, "Pa", "Yield stress of the beams")
        .with_min(1e6),
    VariableSpec::real_parameter("hinge_length_factor", HINGE_LENGTH_FACTOR, 0.5, "", "Plastic hinge length / section depth (curvature from the hinge rotation)")
        .with_min(0.01)
        .with_max(10.0),
    VariableSpec::real_parameter("step_size", STEP_SIZE, 0.005, "s", "Largest internal Newmark step; a communication step is split into equal sub-steps no longer than this")
        .with_min(1e-5)
        .with_max(0.1),
    VariableSpec::real_parameter("rtol", RTOL, 1e-10, "", "Relative residual tolerance of the equilibrium iterations")
        .with_min(1e-14)
        .with_max(1e-3),
    VariableSpec::real_parameter("gravity", GRAVITY, 9.80665, "m/s2", "Gravity acceleration for the P-Delta loads")
        .with_min(0.0)
        .with_max(100.0),
    VariableSpec::integer_parameter("damping_mode_i", DAMPING_MODE_I, 1, "First anchor mode of the Rayleigh damping (1-based)")
        .with_min(1.0)
        .with_max(49.0),
    VariableSpec::integer_parameter("damping_mode_j", DAMPING_MODE_J, 5, "Second anchor mode of the Rayleigh damping (1-based, > damping_mode_i)")
        .with_min(2.0)
        .with_max(50.0),
    VariableSpec::boolean_parameter("p_delta", P_DELTA, false, "Include the P-Delta geometric stiffness of the gravity loads"),
];

const F_TANGENT: [VariableSpec; 5] = family!(@rows VariableSpec::real_discrete_output,
    "f_tangent", F_TANGENT0, "Hz",
    "Tangent frequency (hinge states of the last step) of lateral mode"; 1 2 3 4 5);
const K_TANGENT: [VariableSpec; 20] = family!(
    real_discrete_output,
    "k_tangent",
    K_TANGENT0,
    "N/m",
    "Tangent stiffness of the equivalent shear model (first-mode load pattern, hinge states of the last step) of storey"
);
const STOREY_DUCTILITY: [VariableSpec; 20] = family!(
    real_output,
    "storey_peak_ductility",
    STOREY_DUCTILITY0,
    "",
    "Peak so far of the curvature ductility over the columns of storey i and the beams of floor i, i ="
);
const ACTIVE_HINGES: [VariableSpec; 20] = family!(
    fn integer_output,
    "active_hinges",
    ACTIVE_HINGES0,
    "",
    "Member ends yielding in the last step among the columns of storey i and the beams of floor i, i ="
);
const YIELDED_HINGES: [VariableSpec; 20] = family!(
    fn integer_output,
    "yielded_hinges",
    YIELDED_HINGES0,
    "",
    "Member ends that have yielded so far among the columns of storey i and the beams of floor i, i ="
);
const INT_TRUTH: [VariableSpec; 2] = [
    integer_output(
        "active_hinges_total",
        ACTIVE_HINGES_TOTAL,
        "",
        "Member ends yielding in the last step (all members)",
    ),
    integer_output(
        "tangent_status",
        TANGENT_STATUS,
        "",
        "0, or the sum of: 1 tangent not positive definite (k_tangent 0), 2 fewer than 5 lateral modes (missing f_tangent 0), 4 a storey drift not positive (its k_tangent 0)",
    ),
];

/// Appended after every other variable so that the indices of the older ones stay.
const LATE_PARAMS: [VariableSpec; 1] = [VariableSpec::boolean_parameter(
    "force_jumps",
    FORCE_JUMPS,
    false,
    "Device forces changed between steps act as a jump at the step's start (held actuator commands); false: they enter the first sub-step as a ramp from the previous values (continuous device forces)",
)];

const N_VARS: usize = 1 + 20 * 6 + 16 + 1 + 12 + 5 + 20 * 4 + 2 + 1;

const fn concat(parts: &[&[VariableSpec]]) -> [VariableSpec; N_VARS] {
    let mut out = [SCALAR_IN[0]; N_VARS];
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
    assert!(k == N_VARS);
    out
}

static ALL: [VariableSpec; N_VARS] = concat(&[
    &SCALAR_IN,
    &F,
    &A,
    &X,
    &VEL,
    &D,
    &DV,
    &SCALAR_OUT,
    &INT_OUT,
    &PARAMS,
    &F_TANGENT,
    &K_TANGENT,
    &STOREY_DUCTILITY,
    &ACTIVE_HINGES,
    &YIELDED_HINGES,
    &INT_TRUTH,
    &LATE_PARAMS,
]);

/// Every variable of the FMU, in the order of `<ModelVariables>`.
pub const VARIABLES: &[VariableSpec] = &ALL;
