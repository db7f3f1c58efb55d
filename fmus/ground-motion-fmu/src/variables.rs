//! The variable table of the `ground_motion` FMU, checked against
//! `model-descriptions/ground_motion.xml` by `tests/contract.rs`.
//!
//! Numbering (per type): Real output 0, calculated parameters 1–2, parameters 100–111;
//! Integer parameters 0–1; String parameters 0–1.

use fmi2_export::{Causality as C, Initial as I, Start, ValueRef, Variability as V, VariableSpec};

pub const AG: ValueRef = 0;
pub const PGA: ValueRef = 1;
pub const END_TIME: ValueRef = 2;

pub const SCALE: ValueRef = 100;
pub const OMEGA_G: ValueRef = 101;
pub const ZETA_G: ValueRef = 102;
pub const DURATION: ValueRef = 103;
pub const ENV_T1: ValueRef = 104;
pub const ENV_T2: ValueRef = 105;
pub const ENV_DECAY: ValueRef = 106;
pub const TARGET_PGA: ValueRef = 107;
pub const SYNTH_DT: ValueRef = 108;
pub const PRELUDE: ValueRef = 109;
pub const PRELUDE_RMS: ValueRef = 110;
pub const PRELUDE_DT: ValueRef = 111;

/// Integers.
pub const SEED: ValueRef = 0;
pub const PRELUDE_SEED: ValueRef = 1;
/// Strings.
pub const RECORD: ValueRef = 0;
pub const UNITS: ValueRef = 1;

/// `ag` depends on no input (the FMU has none).
pub const FEEDTHROUGH: &[(ValueRef, &[ValueRef])] = &[(AG, &[])];

const fn calc(
    name: &'static str,
    vr: ValueRef,
    unit: &'static str,
    d: &'static str,
) -> VariableSpec {
    VariableSpec::real(
        name,
        vr,
        C::CalculatedParameter,
        V::Fixed,
        Some(I::Calculated),
        Start::None,
        d,
    )
    .with_unit(unit)
}

/// Every variable, in the order of `<ModelVariables>`.
pub const VARIABLES: &[VariableSpec] = &[
    VariableSpec::real_output(
        "ag",
        AG,
        "m/s2",
        "Ground acceleration scale*a(t - prelude) at the current communication point (linear between samples, 0 outside the record; the ambient noise before t = prelude)",
    ),
    calc("pga", PGA, "m/s2", "Peak |ag| over the samples of the scaled record"),
    calc("record_end", END_TIME, "s", "Time of the record's last sample (prelude + its end); ag = 0 after it"),
    VariableSpec::string_parameter("record", RECORD, "", "Path of a two-column 'time accel' text file or a PEER NGA .AT2 file; empty: the synthetic record"),
    VariableSpec::string_parameter("units", UNITS, "auto", "Unit of the file's values: auto (m/s2 for text, the header's for .AT2), m/s2, g (9.81 m/s2), cm/s2 or gal"),
    VariableSpec::real_parameter("scale", SCALE, 1.0, "", "Scale factor (intensity) applied to the record"),
    VariableSpec::real_parameter("omega_g", OMEGA_G, 15.6, "rad/s", "Synthetic: Kanai-Tajimi ground frequency")
        .with_min(1e-6),
    VariableSpec::real_parameter("zeta_g", ZETA_G, 0.6, "", "Synthetic: Kanai-Tajimi ground damping ratio").with_min(1e-6),
    VariableSpec::real_parameter("duration", DURATION, 20.0, "s", "Synthetic: length of the record").with_min(1e-6),
    VariableSpec::real_parameter("env_t1", ENV_T1, 2.0, "s", "Synthetic: end of the (t/t1)^2 rise of the Jennings envelope")
        .with_min(0.0),
    VariableSpec::real_parameter("env_t2", ENV_T2, 10.0, "s", "Synthetic: end of the envelope's plateau").with_min(0.0),
    VariableSpec::real_parameter("env_decay", ENV_DECAY, 0.3, "1/s", "Synthetic: decay rate c of exp(-c (t - t2)) after t2")
        .with_min(0.0),
    VariableSpec::real_parameter("target_pga", TARGET_PGA, 0.3 * 9.81, "m/s2", "Synthetic: peak |a| before scale (0.3 g)")
        .with_min(0.0),
    VariableSpec::real_parameter("synth_dt", SYNTH_DT, 0.005, "s", "Synthetic: sample interval").with_min(1e-6),
    VariableSpec::integer_parameter(
        "seed",
        SEED,
        1,
        "Synthetic: seed of the white noise (same seed, same record)",
    )
    .with_min(0.0),
    VariableSpec::real_parameter("prelude", PRELUDE, 0.0, "s", "Seconds of ambient white ground noise before the record (the record starts at t = prelude; 0: none)")
        .with_min(0.0),
    VariableSpec::real_parameter("prelude_rms", PRELUDE_RMS, 0.3, "m/s2", "RMS of the prelude's white ground noise (not scaled by scale)")
        .with_min(0.0),
    VariableSpec::real_parameter("prelude_dt", PRELUDE_DT, 0.005, "s", "Sample interval of the prelude's white noise")
        .with_min(1e-6),
    VariableSpec::integer_parameter("prelude_seed", PRELUDE_SEED, 1, "Seed of the prelude's white noise")
        .with_min(0.0),
];
