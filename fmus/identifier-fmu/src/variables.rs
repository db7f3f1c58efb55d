//! The variable table of the `identifier` FMU, checked against
//! `model-descriptions/identifier.xml` by `tests/contract.rs`.
//!
//! All 20 floors are always present; entries above `n_storeys` are ignored (inputs) or 0
//! (outputs). Real value references (i = 1…20): input `ag` 0; outputs `u_hat` 1, `beta_hat`
//! 2, `gamma_hat` 3, `alpha_hat` 4; parameters `noise_ratio` 10, `p0` 11, `lambda_sff` 12,
//! `fc` 13, `sigma_a` 14, `sigma_ag` 15, `beta0` 16, `gamma0` 17, `alpha0` 18; inputs
//! `a_meas[i]` 100+i, `p[i]` 200+i; outputs `k_hat[i]` 300+i, `c_hat[i]` 400+i,
//! `lambda_k[i]` 500+i, `lambda_c[i]` 600+i, `x_hat[i]` 700+i, `v_hat[i]` 800+i;
//! parameters `m[i]` 900+i, `k0[i]` 1000+i, `c0[i]` 1100+i. Integer: `algorithm` 0,
//! `n_storeys` 1, `preset` 2, `structure` 3, `unknown_floor` 4, `seed` 5, `hysteresis` 6,
//! `input_timing` 7, `update` 8; then outputs `sd_k[i]` 1200+i, `sd_c[i]` 1300+i.
//! Monitoring (after those in `<ModelVariables>`): Integer parameter `sensor_check` 9; Real
//! parameters `stuck_window` 22, `alarm_threshold` 19, `alarm_z` 20, `alarm_hold` 21,
//! `k_ref[i]` 1400+i; Real outputs `alarm_first_time` 5, `alarm_time[i]` 1500+i,
//! `alarm_size[i]` 1600+i, `alarm_confidence[i]` 1700+i; Integer outputs `n_bad_sensors` 10,
//! `sensor_status_ag` 11, `alarm_any` 12, `sensor_status[i]` 100+i, `alarm[i]` 200+i,
//! `frozen[i]` 300+i. Last: Integer parameter `bias_compensation` 13.
//! No output depends directly on an input: estimates change only in `fmi2DoStep`.

use fmi2_export::{ScalarType, ValueRef, VariableSpec};

pub const N_MAX: usize = 20;

pub const AG: ValueRef = 0;
pub const U_HAT: ValueRef = 1;
pub const BETA_HAT: ValueRef = 2;
pub const GAMMA_HAT: ValueRef = 3;
pub const ALPHA_HAT: ValueRef = 4;
pub const NOISE_RATIO: ValueRef = 10;
pub const P0: ValueRef = 11;
pub const LAMBDA_SFF: ValueRef = 12;
pub const FC: ValueRef = 13;
pub const SIGMA_A: ValueRef = 14;
pub const SIGMA_AG: ValueRef = 15;
pub const BETA0: ValueRef = 16;
pub const GAMMA0: ValueRef = 17;
pub const ALPHA0: ValueRef = 18;
pub const A_MEAS: ValueRef = 100;
pub const P: ValueRef = 200;
pub const K_HAT: ValueRef = 300;
pub const C_HAT: ValueRef = 400;
pub const LAMBDA_K: ValueRef = 500;
pub const LAMBDA_C: ValueRef = 600;
pub const X_HAT: ValueRef = 700;
pub const V_HAT: ValueRef = 800;
pub const M: ValueRef = 900;
pub const K0: ValueRef = 1000;
pub const C0: ValueRef = 1100;
pub const SD_K: ValueRef = 1200;
pub const SD_C: ValueRef = 1300;
pub const ALARM_FIRST_TIME: ValueRef = 5;
pub const ALARM_THRESHOLD: ValueRef = 19;
pub const ALARM_Z: ValueRef = 20;
pub const ALARM_HOLD: ValueRef = 21;
pub const STUCK_WINDOW: ValueRef = 22;
pub const K_REF: ValueRef = 1400;
pub const ALARM_TIME: ValueRef = 1500;
pub const ALARM_SIZE: ValueRef = 1600;
pub const ALARM_CONFIDENCE: ValueRef = 1700;

pub const ALGORITHM: ValueRef = 0;
pub const N_STOREYS: ValueRef = 1;
pub const PRESET: ValueRef = 2;
pub const STRUCTURE: ValueRef = 3;
pub const UNKNOWN_FLOOR: ValueRef = 4;
pub const SEED: ValueRef = 5;
pub const HYSTERESIS: ValueRef = 6;
pub const INPUT_TIMING: ValueRef = 7;
pub const UPDATE: ValueRef = 8;
pub const SENSOR_CHECK: ValueRef = 9;
pub const BIAS_COMPENSATION: ValueRef = 13;

/// Index of an Integer parameter in the FMU's array (its value reference: 0…9 and 13;
/// 10…12 are Integer outputs).
pub const fn int_param_index(v: ValueRef) -> Option<usize> {
    match v {
        0..=9 | BIAS_COMPENSATION => Some(v as usize),
        _ => None,
    }
}
/// Integer outputs.
pub const N_BAD_SENSORS: ValueRef = 10;
pub const SENSOR_STATUS_AG: ValueRef = 11;
pub const ALARM_ANY: ValueRef = 12;
pub const SENSOR_STATUS: ValueRef = 100;
pub const ALARM: ValueRef = 200;
pub const FROZEN: ValueRef = 300;

/// Every output, with no direct dependencies.
pub fn feedthrough() -> Vec<(ValueRef, Vec<ValueRef>)> {
    let mut v: Vec<_> = [U_HAT, BETA_HAT, GAMMA_HAT, ALPHA_HAT, ALARM_FIRST_TIME]
        .iter()
        .map(|o| (*o, vec![]))
        .collect();
    for base in [
        K_HAT,
        C_HAT,
        LAMBDA_K,
        LAMBDA_C,
        X_HAT,
        V_HAT,
        SD_K,
        SD_C,
        ALARM_TIME,
        ALARM_SIZE,
        ALARM_CONFIDENCE,
    ] {
        for i in 1..=N_MAX as ValueRef {
            v.push((base + i, vec![]));
        }
    }
    v
}

macro_rules! table {
    ([$($i:literal)*]) => {
        &[
            VariableSpec::real_input("ag", AG, "m/s2", "Measured ground acceleration (ignored by AMFF-RLS-UI with unknown_floor = 0)"),
            $(VariableSpec::real_input(concat!("a_meas[", $i, "]"), A_MEAS + $i, "m/s2", concat!("Measured absolute acceleration of floor ", $i, " (relative to the ground for AMFF-RLS-UI with unknown_floor = 0)")),)*
            $(VariableSpec::real_input(concat!("p[", $i, "]"), P + $i, "N", concat!("Known external load on floor ", $i)),)*
            VariableSpec::real_discrete_output("u_hat", U_HAT, "", "AMFF-RLS-UI: estimated unknown input, high-passed (m/s2 for the ground motion, N for a floor load)"),
            VariableSpec::real_discrete_output("beta_hat", BETA_HAT, "", "Estimated Bouc-Wen beta (SDOF structures)"),
            VariableSpec::real_discrete_output("gamma_hat", GAMMA_HAT, "", "Estimated Bouc-Wen gamma (SDOF structures)"),
            VariableSpec::real_discrete_output("alpha_hat", ALPHA_HAT, "", "Estimated Bouc-Wen exponent alpha (structure 1, Kalman filters)"),
            $(VariableSpec::real_discrete_output(concat!("k_hat[", $i, "]"), K_HAT + $i, "N/m", concat!("Estimated stiffness of storey ", $i)),)*
            $(VariableSpec::real_discrete_output(concat!("c_hat[", $i, "]"), C_HAT + $i, "N.s/m", concat!("Estimated damping of storey ", $i)),)*
            $(VariableSpec::real_discrete_output(concat!("lambda_k[", $i, "]"), LAMBDA_K + $i, "", concat!("Forgetting factor of k_hat[", $i, "] (RLS family; 1 otherwise)")),)*
            $(VariableSpec::real_discrete_output(concat!("lambda_c[", $i, "]"), LAMBDA_C + $i, "", concat!("Forgetting factor of c_hat[", $i, "] (RLS family; 1 otherwise)")),)*
            $(VariableSpec::real_discrete_output(concat!("x_hat[", $i, "]"), X_HAT + $i, "m", concat!("Kalman filters: estimated displacement of floor ", $i, " relative to the ground")),)*
            $(VariableSpec::real_discrete_output(concat!("v_hat[", $i, "]"), V_HAT + $i, "m/s", concat!("Kalman filters: estimated velocity of floor ", $i, " relative to the ground")),)*
            VariableSpec::integer_parameter("algorithm", ALGORITHM, 3, "1 EKF, 2 IEKF, 3 UKF, 4 IUKF, 5 RLS (one factor), 6 AMFF-RLS, 7 AMFF-RLS-UI").with_min(1.0).with_max(7.0),
            VariableSpec::integer_parameter("n_storeys", N_STOREYS, 2, "Number of storeys N").with_min(1.0).with_max(20.0),
            VariableSpec::integer_parameter("preset", PRESET, 0, "0: use the parameters; 1-7: the thesis chapter 5 structure and initial guess of shear_building preset 1-7 (docs/identifier.md)").with_min(0.0).with_max(7.0),
            VariableSpec::integer_parameter("structure", STRUCTURE, 0, "0 linear storeys, 1 SDOF Bouc-Wen (5-21, Kalman filters), 2 SDOF Bouc-Wen force form (5-55, AMFF-RLS)").with_min(0.0).with_max(2.0),
            VariableSpec::integer_parameter("unknown_floor", UNKNOWN_FLOOR, 0, "AMFF-RLS-UI: 0 ground motion unknown, j: load on floor j unknown").with_min(0.0).with_max(20.0),
            VariableSpec::integer_parameter("seed", SEED, 1, "Seed of the internal measurement noise").with_min(0.0).with_max(2147483647.0),
            VariableSpec::integer_parameter("hysteresis", HYSTERESIS, 0, "Structure 2: 1 also estimates beta and gamma").with_min(0.0).with_max(1.0),
            VariableSpec::real_parameter("noise_ratio", NOISE_RATIO, 0.0, "", "RMS noise-to-signal ratio of noise added inside to a_meas and ag (0: none)").with_min(0.0),
            VariableSpec::real_parameter("p0", P0, 1e10, "", "RLS family: initial covariance of each parameter").with_min(1e-300),
            VariableSpec::real_parameter("lambda_sff", LAMBDA_SFF, 0.95, "", "RLS (algorithm 5): the forgetting factor").with_min(0.5).with_max(1.0),
            VariableSpec::real_parameter("fc", FC, 0.05, "Hz", "RLS family: corner of the leaky integrators and high-pass filters").with_min(1e-6),
            VariableSpec::real_parameter("sigma_a", SIGMA_A, 0.01, "m/s2", "Kalman filters: measurement noise standard deviation of a_meas").with_min(1e-12),
            VariableSpec::real_parameter("sigma_ag", SIGMA_AG, 0.005, "m/s2", "Kalman filters: noise standard deviation of ag (process noise)").with_min(0.0),
            VariableSpec::real_parameter("beta0", BETA0, 0.0, "", "Initial guess of Bouc-Wen beta"),
            VariableSpec::real_parameter("gamma0", GAMMA0, 0.5, "", "Initial guess of Bouc-Wen gamma"),
            VariableSpec::real_parameter("alpha0", ALPHA0, 1.0, "", "Initial guess of the Bouc-Wen exponent (structure 2: the known exponent n)").with_min(0.1),
            $(VariableSpec::real_parameter(concat!("m[", $i, "]"), M + $i, 1.0, "kg", concat!("Mass of floor ", $i, " (known)")).with_min(1e-300),)*
            $(VariableSpec::real_parameter(concat!("k0[", $i, "]"), K0 + $i, 5.0, "N/m", concat!("Initial guess of the stiffness of storey ", $i)),)*
            $(VariableSpec::real_parameter(concat!("c0[", $i, "]"), C0 + $i, 0.3, "N.s/m", concat!("Initial guess of the damping of storey ", $i)),)*
            VariableSpec::integer_parameter("input_timing", INPUT_TIMING, 0, "When a_meas set before fmi2DoStep(t, h) was sampled: 0 at t (Jacobi exchange), 1 at t + h (Gauss-Seidel with the identifier after the structure; used one step later, docs/identifier.md)").with_min(0.0).with_max(1.0),
            VariableSpec::integer_parameter("update", UPDATE, 0, "0 the thesis's update, 1 excitation-aware: RLS family forgets, Kalman filters open the parameter noise, only while the data excite and show a change (docs/identifier.md)").with_min(0.0).with_max(1.0),
            $(VariableSpec::real_discrete_output(concat!("sd_k[", $i, "]"), SD_K + $i, "N/m", concat!("Standard deviation of k_hat[", $i, "] (Kalman filters: from the covariance; RLS family: scaled by the estimated residual variance)")),)*
            $(VariableSpec::real_discrete_output(concat!("sd_c[", $i, "]"), SD_C + $i, "N.s/m", concat!("Standard deviation of c_hat[", $i, "] (Kalman filters: from the covariance; RLS family: scaled by the estimated residual variance)")),)*
            VariableSpec::integer_parameter("sensor_check", SENSOR_CHECK, 1, "1: stuck (constant longer than stuck_window) and saturated (clipped) channels are detected and excluded; 0: only non-finite values are (always excluded)").with_min(0.0).with_max(1.0),
            VariableSpec::real_parameter("stuck_window", STUCK_WINDOW, 0.5, "s", "A channel repeating the identical value for longer than this is reported stuck (a run longer than 0.1 s is excluded from its first sample on)").with_min(0.0),
            VariableSpec::real_parameter("alarm_threshold", ALARM_THRESHOLD, 0.1, "", "Damage alarm: relative stiffness loss 1 - k_hat/k_ref above which a storey may alarm").with_min(0.0).with_max(1.0),
            VariableSpec::real_parameter("alarm_z", ALARM_Z, 3.0, "", "Damage alarm: the loss must exceed this many standard deviations sd_k").with_min(0.0),
            VariableSpec::real_parameter("alarm_hold", ALARM_HOLD, 0.0, "s", "Damage alarm: the loss must persist this long while the data excite (0: 1 s for the Kalman filters, 2 s for the RLS family)").with_min(0.0),
            $(VariableSpec::real_parameter(concat!("k_ref[", $i, "]"), K_REF + $i, 0.0, "N/m", concat!("Undamaged stiffness of storey ", $i, " for the alarm (0: estimated in the first well-excited window)")).with_min(0.0),)*
            VariableSpec::real_discrete_output("alarm_first_time", ALARM_FIRST_TIME, "s", "Time of the first damage alarm of any storey (-1: none)"),
            $(VariableSpec::real_discrete_output(concat!("alarm_time[", $i, "]"), ALARM_TIME + $i, "s", concat!("Time the damage alarm of storey ", $i, " was raised (-1: not raised)")),)*
            $(VariableSpec::real_discrete_output(concat!("alarm_size[", $i, "]"), ALARM_SIZE + $i, "", concat!("Estimated relative stiffness loss of storey ", $i, ": 1 - k_hat/k_ref (0 until k_ref is known)")),)*
            $(VariableSpec::real_discrete_output(concat!("alarm_confidence[", $i, "]"), ALARM_CONFIDENCE + $i, "", concat!("Loss of storey ", $i, " in standard deviations: (k_ref - k_hat)/sd_k (0 until k_ref is known)")),)*
            VariableSpec::real_discrete_output("n_bad_sensors", N_BAD_SENSORS, "", "Number of measured channels (a_meas and ag) reported bad").with_type(ScalarType::Integer),
            VariableSpec::real_discrete_output("sensor_status_ag", SENSOR_STATUS_AG, "", "Status of ag: 0 ok, 1 stuck or silent, 2 saturated, 3 not finite").with_type(ScalarType::Integer),
            VariableSpec::real_discrete_output("alarm_any", ALARM_ANY, "", "1 when any storey has raised its damage alarm (latched)").with_type(ScalarType::Integer),
            $(VariableSpec::real_discrete_output(concat!("sensor_status[", $i, "]"), SENSOR_STATUS + $i, "", concat!("Status of a_meas[", $i, "]: 0 ok, 1 stuck or silent, 2 saturated, 3 not finite")).with_type(ScalarType::Integer),)*
            $(VariableSpec::real_discrete_output(concat!("alarm[", $i, "]"), ALARM + $i, "", concat!("Damage alarm of storey ", $i, ": 1 once the loss exceeded alarm_threshold and alarm_z for alarm_hold while the data excite (latched)")).with_type(ScalarType::Integer),)*
            $(VariableSpec::real_discrete_output(concat!("frozen[", $i, "]"), FROZEN + $i, "", concat!("1 while k_hat[", $i, "] and c_hat[", $i, "] are held because a channel they need is excluded")).with_type(ScalarType::Integer),)*
            VariableSpec::integer_parameter("bias_compensation", BIAS_COMPENSATION, 0, "AMFF-RLS (6) on linear storeys with update = 1: 1 compensates the errors-in-variables bias of the measurement noise in the integrated regressors (bias-compensated least squares), the noise sd of a_meas and ag taken as sigma_a and sigma_ag; 0: none (docs/identifier.md)").with_min(0.0).with_max(1.0),
        ]
    };
}

/// Every variable, in the order of `<ModelVariables>`.
pub const VARIABLES: &[VariableSpec] = table!([1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20]);
