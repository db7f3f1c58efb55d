//! The variable table of the `mr_damper` FMU: value references, and the rows checked
//! against `model-descriptions/mr_damper.xml` by the root test `tests/contract_mr_damper.rs`.
//!
//! Numbering (per type, FMI 2.0 §2.2.7): Real inputs 0–2, Real outputs 10–16, Real
//! parameters 100–122; Integer parameters 0–1.

use fmi2_export::{
    Causality as C, Initial as I, ScalarType, Start, ValueRef, Variability as V, VariableSpec,
};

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

const fn input(
    name: &'static str,
    vr: ValueRef,
    unit: &'static str,
    d: &'static str,
) -> VariableSpec {
    VariableSpec::real(name, vr, C::Input, V::Continuous, None, Start::Real(0.0), d).with_unit(unit)
}

const fn output(
    name: &'static str,
    vr: ValueRef,
    unit: &'static str,
    d: &'static str,
) -> VariableSpec {
    VariableSpec::real(
        name,
        vr,
        C::Output,
        V::Continuous,
        Some(I::Calculated),
        Start::None,
        d,
    )
    .with_unit(unit)
}

const fn param(name: &'static str, vr: ValueRef, start: f64, d: &'static str) -> VariableSpec {
    VariableSpec::real(
        name,
        vr,
        C::Parameter,
        V::Fixed,
        Some(I::Exact),
        Start::Real(start),
        d,
    )
}

const fn int_param(name: &'static str, vr: ValueRef, start: i32, d: &'static str) -> VariableSpec {
    VariableSpec::real(
        name,
        vr,
        C::Parameter,
        V::Fixed,
        Some(I::Exact),
        Start::Integer(start),
        d,
    )
    .with_type(ScalarType::Integer)
}

/// Every variable of the FMU, in the order of `<ModelVariables>`.
pub const VARIABLES: &[VariableSpec] = &[
    input("x", X, "m", "Stroke (storey drift) seen by the dampers"),
    input("v", V_IN, "m/s", "Stroke velocity (storey drift velocity)"),
    input(
        "voltage",
        VOLTAGE,
        "V",
        "Command voltage, clamped to [0, v_max]",
    ),
    output(
        "force",
        FORCE,
        "N",
        "Total force of the n_devices dampers, positive when resisting positive v",
    ),
    output(
        "u",
        U,
        "V",
        "Filtered (effective) voltage, du/dt = -eta (u - voltage)",
    ),
    output(
        "z",
        Z,
        "m",
        "Bouc-Wen evolutionary variable (0 for the Bingham model)",
    ),
    output(
        "power",
        POWER,
        "W",
        "Mechanical power absorbed by the dampers, force * v",
    ),
    output(
        "y",
        Y,
        "m",
        "Internal displacement of the modified Bouc-Wen model (y0 for the others)",
    ),
    output(
        "force_per_device",
        FORCE_PER_DEVICE,
        "N",
        "Force of one damper",
    ),
    output(
        "energy",
        ENERGY,
        "J",
        "Energy absorbed by the dampers since the start, integral of force * v",
    ),
    int_param(
        "model",
        MODEL,
        1,
        "Force model: 1 modified Bouc-Wen (Spencer 1997), 2 Bouc-Wen, 3 Bingham",
    )
    .with_min(1.0)
    .with_max(3.0),
    int_param(
        "n_devices",
        N_DEVICES,
        1,
        "Number of identical dampers in the storey",
    )
    .with_min(1.0),
    param("v_max", V_MAX, 10.0, "Saturation voltage")
        .with_unit("V")
        .with_min(0.0),
    param(
        "c0a",
        C0A,
        110e3,
        "c0 = c0a + c0b u: viscous damping at large velocity",
    )
    .with_unit("N.s/m")
    .with_min(0.0),
    param("c0b", C0B, 114.3e3, "Voltage slope of c0")
        .with_unit("N.s/(m.V)")
        .with_min(0.0),
    param("k0", K0, 2.0, "Stiffness at large velocity")
        .with_unit("N/m")
        .with_min(0.0),
    param(
        "c1a",
        C1A,
        8359.2e3,
        "c1 = c1a + c1b u: viscous damping at low velocity (model 1)",
    )
    .with_unit("N.s/m")
    .with_min(0.0),
    param("c1b", C1B, 7481.9e3, "Voltage slope of c1 (model 1)")
        .with_unit("N.s/(m.V)")
        .with_min(0.0),
    param("k1", K1, 9.7, "Accumulator stiffness (model 1)")
        .with_unit("N/m")
        .with_min(0.0),
    param(
        "x0",
        X0,
        0.18,
        "Initial displacement of the accumulator spring (k1 in model 1, k0 in model 2)",
    )
    .with_unit("m"),
    param(
        "alpha_a",
        ALPHA_A,
        46.2e3,
        "alpha = alpha_a + alpha_b u + alpha_c u^2: Bouc-Wen force coefficient",
    )
    .with_unit("N/m"),
    param("alpha_b", ALPHA_B, 41.2e3, "Voltage slope of alpha").with_unit("N/(m.V)"),
    param(
        "alpha_c",
        ALPHA_C,
        0.0,
        "Quadratic voltage coefficient of alpha (0 in eq. 2-4)",
    )
    .with_unit("N/(m.V2)"),
    param(
        "gamma",
        GAMMA,
        164.0,
        "Bouc-Wen shape parameter gamma (unit 1/m^n; 1/m2 for n = 2)",
    )
    .with_unit("1/m2"),
    param(
        "beta",
        BETA,
        164.0,
        "Bouc-Wen shape parameter beta (unit 1/m^n; 1/m2 for n = 2)",
    )
    .with_unit("1/m2"),
    param("A", A, 1107.2, "Bouc-Wen shape parameter A").with_min(0.0),
    param("n", N, 2.0, "Bouc-Wen exponent n").with_min(1.0),
    param(
        "eta",
        ETA,
        100.0,
        "Rate of the first-order voltage filter (must be > 0)",
    )
    .with_unit("1/s")
    .with_min(0.0),
    param(
        "fc",
        FC,
        75.7e3,
        "Bingham Coulomb force per volt of u (alpha_b z_max)",
    )
    .with_unit("N/V"),
    param(
        "c_bingham",
        C_BINGHAM,
        110e3,
        "Bingham viscous damping (c0a)",
    )
    .with_unit("N.s/m")
    .with_min(0.0),
    param(
        "f0",
        F0,
        -1.746,
        "Bingham force offset of the accumulator (-k1 x0)",
    )
    .with_unit("N"),
    param("y0", Y0, 0.0, "Initial internal displacement y (model 1)").with_unit("m"),
    param("z0", Z0, 0.0, "Initial Bouc-Wen variable z (models 1, 2)").with_unit("m"),
    param("u0", U0, 0.0, "Initial filtered voltage u")
        .with_unit("V")
        .with_min(0.0),
    param(
        "tolerance",
        TOLERANCE,
        1e-9,
        "Relative tolerance of the internal DP5(4) integrator",
    )
    .with_min(1e-14)
    .with_max(1e-2),
];
