//! The variable table of the `mr_damper` FMU: value references, and the rows checked
//! against `model-descriptions/mr_damper.xml` by the root test `tests/contract_mr_damper.rs`.
//!
//! Numbering (per type, FMI 2.0 §2.2.7): Real inputs 0–2, Real outputs 10–16, Real
//! parameters 100–122; Integer parameters 0–1.

use fmi2_export::{ValueRef, VariableSpec};

pub const X: ValueRef = 0;
pub const V_IN: ValueRef = 1;
pub const VOLTAGE: ValueRef = 2;

pub const FORCE: ValueRef = 10;
pub const U: ValueRef = 11;
pub const Z: ValueRef = 12;
pub const POWER: ValueRef = 13;
pub const Y: ValueRef = 14;
pub const FORCE_PER_DEVICE: ValueRef = 15;
pub const ENERGY: ValueRef = 16;

pub const V_MAX: ValueRef = 100;
pub const C0A: ValueRef = 101;
pub const C0B: ValueRef = 102;
pub const K0: ValueRef = 103;
pub const C1A: ValueRef = 104;
pub const C1B: ValueRef = 105;
pub const K1: ValueRef = 106;
pub const X0: ValueRef = 107;
pub const ALPHA_A: ValueRef = 108;
pub const ALPHA_B: ValueRef = 109;
pub const ALPHA_C: ValueRef = 110;
pub const GAMMA: ValueRef = 111;
pub const BETA: ValueRef = 112;
pub const A: ValueRef = 113;
pub const N: ValueRef = 114;
pub const ETA: ValueRef = 115;
pub const FC: ValueRef = 116;
pub const C_BINGHAM: ValueRef = 117;
pub const F0: ValueRef = 118;
pub const Y0: ValueRef = 119;
pub const Z0: ValueRef = 120;
pub const U0: ValueRef = 121;
pub const TOLERANCE: ValueRef = 122;

/// Integer value references.
pub const MODEL: ValueRef = 0;
pub const N_DEVICES: ValueRef = 1;

/// Outputs and the Real inputs (value references) each depends on directly at a
/// communication point (the `dependencies` of `<ModelStructure><Outputs>`).
pub const FEEDTHROUGH: &[(ValueRef, &[ValueRef])] = &[
    (FORCE, &[X, V_IN]),
    (U, &[]),
    (Z, &[]),
    (POWER, &[X, V_IN]),
    (Y, &[]),
    (FORCE_PER_DEVICE, &[X, V_IN]),
    (ENERGY, &[]),
];

/// Every variable of the FMU, in the order of `<ModelVariables>`.
pub const VARIABLES: &[VariableSpec] = &[
    VariableSpec::real_input("x", X, "m", "Stroke (storey drift) seen by the dampers"),
    VariableSpec::real_input("v", V_IN, "m/s", "Stroke velocity (storey drift velocity)"),
    VariableSpec::real_input(
        "voltage",
        VOLTAGE,
        "V",
        "Command voltage, clamped to [0, v_max]",
    ),
    VariableSpec::real_output(
        "force",
        FORCE,
        "N",
        "Total force of the n_devices dampers, positive when resisting positive v",
    ),
    VariableSpec::real_output(
        "u",
        U,
        "V",
        "Filtered (effective) voltage, du/dt = -eta (u - voltage)",
    ),
    VariableSpec::real_output(
        "z",
        Z,
        "m",
        "Bouc-Wen evolutionary variable (0 for the Bingham model)",
    ),
    VariableSpec::real_output(
        "power",
        POWER,
        "W",
        "Mechanical power absorbed by the dampers, force * v",
    ),
    VariableSpec::real_output(
        "y",
        Y,
        "m",
        "Internal displacement of the modified Bouc-Wen model (y0 for the others)",
    ),
    VariableSpec::real_output(
        "force_per_device",
        FORCE_PER_DEVICE,
        "N",
        "Force of one damper",
    ),
    VariableSpec::real_output(
        "energy",
        ENERGY,
        "J",
        "Energy absorbed by the dampers since the start, integral of force * v",
    ),
    VariableSpec::integer_parameter(
        "model",
        MODEL,
        1,
        "Force model: 1 modified Bouc-Wen (Spencer 1997), 2 Bouc-Wen, 3 Bingham",
    )
    .with_min(1.0)
    .with_max(3.0),
    VariableSpec::integer_parameter(
        "n_devices",
        N_DEVICES,
        1,
        "Number of identical dampers in the storey",
    )
    .with_min(1.0),
    VariableSpec::real_parameter("v_max", V_MAX, 10.0, "V", "Saturation voltage").with_min(0.0),
    VariableSpec::real_parameter(
        "c0a",
        C0A,
        110e3,
        "N.s/m",
        "c0 = c0a + c0b u: viscous damping at large velocity",
    )
    .with_min(0.0),
    VariableSpec::real_parameter("c0b", C0B, 114.3e3, "N.s/(m.V)", "Voltage slope of c0")
        .with_min(0.0),
    VariableSpec::real_parameter("k0", K0, 2.0, "N/m", "Stiffness at large velocity").with_min(0.0),
    VariableSpec::real_parameter(
        "c1a",
        C1A,
        8359.2e3,
        "N.s/m",
        "c1 = c1a + c1b u: viscous damping at low velocity (model 1)",
    )
    .with_min(0.0),
    VariableSpec::real_parameter(
        "c1b",
        C1B,
        7481.9e3,
        "N.s/(m.V)",
        "Voltage slope of c1 (model 1)",
    )
    .with_min(0.0),
    VariableSpec::real_parameter("k1", K1, 9.7, "N/m", "Accumulator stiffness (model 1)")
        .with_min(0.0),
    VariableSpec::real_parameter(
        "x0",
        X0,
        0.18,
        "m",
        "Initial displacement of the accumulator spring (k1 in model 1, k0 in model 2)",
    ),
    VariableSpec::real_parameter(
        "alpha_a",
        ALPHA_A,
        46.2e3,
        "N/m",
        "alpha = alpha_a + alpha_b u + alpha_c u^2: Bouc-Wen force coefficient",
    ),
    VariableSpec::real_parameter(
        "alpha_b",
        ALPHA_B,
        41.2e3,
        "N/(m.V)",
        "Voltage slope of alpha",
    ),
    VariableSpec::real_parameter(
        "alpha_c",
        ALPHA_C,
        0.0,
        "N/(m.V2)",
        "Quadratic voltage coefficient of alpha (0 in eq. 2-4)",
    ),
    VariableSpec::real_parameter(
        "gamma",
        GAMMA,
        164.0,
        "1/m2",
        "Bouc-Wen shape parameter gamma (unit 1/m^n; 1/m2 for n = 2)",
    ),
    VariableSpec::real_parameter(
        "beta",
        BETA,
        164.0,
        "1/m2",
        "Bouc-Wen shape parameter beta (unit 1/m^n; 1/m2 for n = 2)",
    ),
    VariableSpec::real_parameter("A", A, 1107.2, "", "Bouc-Wen shape parameter A").with_min(0.0),
    VariableSpec::real_parameter("n", N, 2.0, "", "Bouc-Wen exponent n").with_min(1.0),
    VariableSpec::real_parameter(
        "eta",
        ETA,
        100.0,
        "1/s",
        "Rate of the first-order voltage filter (must be > 0)",
    )
    .with_min(0.0),
    VariableSpec::real_parameter(
        "fc",
        FC,
        75.7e3,
        "N/V",
        "Bingham Coulomb force per volt of u (alpha_b z_max)",
    ),
    VariableSpec::real_parameter(
        "c_bingham",
        C_BINGHAM,
        110e3,
        "N.s/m",
        "Bingham viscous damping (c0a)",
    )
    .with_min(0.0),
    VariableSpec::real_parameter(
        "f0",
        F0,
        -1.746,
        "N",
        "Bingham force offset of the accumulator (-k1 x0)",
    ),
    VariableSpec::real_parameter(
        "y0",
        Y0,
        0.0,
        "m",
        "Initial internal displacement y (model 1)",
    ),
    VariableSpec::real_parameter(
        "z0",
        Z0,
        0.0,
        "m",
        "Initial Bouc-Wen variable z (models 1, 2)",
    ),
    VariableSpec::real_parameter("u0", U0, 0.0, "V", "Initial filtered voltage u").with_min(0.0),
    VariableSpec::real_parameter(
        "tolerance",
        TOLERANCE,
        1e-9,
        "",
        "Relative tolerance of the internal DP5(4) integrator",
    )
    .with_min(1e-14)
    .with_max(1e-2),
];
