//! The variable table of the `modal_identifier` FMU, checked against
//! `model-descriptions/modal_identifier.xml` by `tests/contract.rs`.
//!
//! Value references (per type, FMI 2.0 §2.2.7), floors i = 1…20, modes k:
//! - Real: input `ag` 0; parameters `sample_period` 1, `cutoff` 2, `lambda` 3, `delta` 4,
//!   `noise_rms` 5, `ag_noise_rms` 6; output `rms_a` 7; parameters `f_min` 8, `f_max` 9,
//!   `zeta_max` 10 (the physical-mode filter); inputs `a_meas[i]` 100+i;
//!   parameters `baseline_f[k]` 200+k (k = 1…5); outputs `f_est[k]` 300+k,
//!   `zeta_est[k]` 400+k (k = 1…3).
//! - Integer: parameters `decimation` 0, `order` 1, `seed` 2, `input_timing` 3; output
//!   `updates` 4.
//! - Boolean: parameters `sensor[i]` 100+i; outputs `identified[k]` 300+k (k = 1…3).
//! - The damage alarm ([`modal_identifier::alarm`]): Real parameters `alarm_threshold` 501,
//!   `alarm_z_min` 502, `alarm_hold` 503, `alarm_a_min` 504, `alarm_gate_time` 505,
//!   `alarm_settle` 506, `alarm_window` 507, `alarm_sd_min` 508, `alarm_baseline_f` 509,
//!   `alarm_sd_max` 510;
//!   Real outputs `alarm_time` 601, `alarm_size` 602, `alarm_confidence` 603,
//!   `alarm_current_size` 604, `alarm_current_confidence` 605, and the baseline's
//!   `alarm_baseline` 606, `alarm_baseline_sd` 607, `alarm_ready_time` 608 (the last
//!   variables of the table); Integer parameters
//!   `alarm_monitored_mode` 10, `alarm_median` 11; Integer outputs `alarm_mode` 20,
//!   `alarm_region` 21; Boolean outputs `alarm` 400, `alarm_ready` 401, `alarm_excited` 402,
//!   `alarm_active` 403.
//! - Bad sensors ([`modal_identifier::guard`]): Boolean parameter `sensor_check` 1; Real
//!   parameters `sensor_stuck_window` 11, `sensor_resettle` 12, `sensor_readmit` 14; Integer outputs
//!   `sensor_status[i]` 100+i, `ag_status` 30, `sensors_excluded` 31; Boolean outputs
//!   `sensor_excluded[i]` 500+i.
//! - Device forces as inputs ([`modal_identifier::identifier`]): Real inputs `f_dev[j]`
//!   700+j (storeys j = 1…20); Integer parameters `force_group[j]` 40+j; Real parameter
//!   `force_scale` 13; Boolean parameter `remove_device_response` 2 (the intact frame's
//!   response to `f_dev[1…20]` removed from the read floors, [`modal_identifier::device_response`]).
//!
//! No output depends directly on an input: the estimates change only in `fmi2DoStep`.

use fmi2_export::{ScalarType, ValueRef, VariableSpec};

/// Floors of the frame (inputs `a_meas[i]`, parameters `sensor[i]`).
pub const N_FLOORS: usize = 20;
/// Baseline frequencies used for mode tracking (`baseline_f[k]`).
pub const N_BASELINE: usize = 5;
/// Modes reported (`f_est[k]`, `zeta_est[k]`, `identified[k]`).
pub const N_MODES: usize = 3;

// Real
pub const AG: ValueRef = 0;
pub const SAMPLE_PERIOD: ValueRef = 1;
pub const CUTOFF: ValueRef = 2;
pub const LAMBDA: ValueRef = 3;
pub const DELTA: ValueRef = 4;
pub const NOISE_RMS: ValueRef = 5;
pub const AG_NOISE_RMS: ValueRef = 6;
pub const RMS_A: ValueRef = 7;
pub const F_MIN: ValueRef = 8;
pub const F_MAX: ValueRef = 9;
pub const ZETA_MAX: ValueRef = 10;
pub const SENSOR_STUCK_WINDOW: ValueRef = 11;
pub const SENSOR_RESETTLE: ValueRef = 12;
pub const FORCE_SCALE: ValueRef = 13;
pub const SENSOR_READMIT: ValueRef = 14;
pub const F_DEV: ValueRef = 700;
pub const A_MEAS: ValueRef = 100;
pub const BASELINE_F: ValueRef = 200;
pub const F_EST: ValueRef = 300;
pub const ZETA_EST: ValueRef = 400;
/// Real parameters with scalar value references `SAMPLE_PERIOD..=LAST_REAL_PARAM` (but the
/// output `RMS_A`).
pub const LAST_REAL_PARAM: ValueRef = SENSOR_READMIT;

// Integer
pub const DECIMATION: ValueRef = 0;
pub const ORDER: ValueRef = 1;
pub const SEED: ValueRef = 2;
pub const INPUT_TIMING: ValueRef = 3;
pub const UPDATES: ValueRef = 4;
/// Integer parameters have value references `0..N_INT_PARAMS`.
pub const N_INT_PARAMS: usize = 4;

// The alarm's Real parameters, value references `ALARM_THRESHOLD..=ALARM_LAST_REAL`.
pub const ALARM_THRESHOLD: ValueRef = 501;
pub const ALARM_Z_MIN: ValueRef = 502;
pub const ALARM_HOLD: ValueRef = 503;
pub const ALARM_A_MIN: ValueRef = 504;
pub const ALARM_GATE_TIME: ValueRef = 505;
pub const ALARM_SETTLE: ValueRef = 506;
pub const ALARM_WINDOW: ValueRef = 507;
pub const ALARM_SD_MIN: ValueRef = 508;
pub const ALARM_BASELINE_F: ValueRef = 509;
pub const ALARM_SD_MAX: ValueRef = 510;
/// The last of the alarm's Real parameters.
pub const ALARM_LAST_REAL: ValueRef = ALARM_SD_MAX;
/// Number of the alarm's Real parameters.
pub const N_ALARM_REAL: usize = (ALARM_LAST_REAL - ALARM_THRESHOLD + 1) as usize;
// The alarm's Real outputs
pub const ALARM_TIME: ValueRef = 601;
pub const ALARM_SIZE: ValueRef = 602;
pub const ALARM_CONFIDENCE: ValueRef = 603;
pub const ALARM_CURRENT_SIZE: ValueRef = 604;
pub const ALARM_CURRENT_CONFIDENCE: ValueRef = 605;
pub const ALARM_BASELINE: ValueRef = 606;
pub const ALARM_BASELINE_SD: ValueRef = 607;
pub const ALARM_READY_TIME: ValueRef = 608;
// The alarm's Integer parameters (`ALARM_MONITORED_MODE..=ALARM_MEDIAN`) and outputs
pub const ALARM_MONITORED_MODE: ValueRef = 10;
pub const ALARM_MEDIAN: ValueRef = 11;
pub const ALARM_MODE: ValueRef = 20;
pub const ALARM_REGION: ValueRef = 21;
// The alarm's Boolean outputs
pub const ALARM: ValueRef = 400;
pub const ALARM_READY: ValueRef = 401;
pub const ALARM_EXCITED: ValueRef = 402;
pub const ALARM_ACTIVE: ValueRef = 403;

// Boolean
pub const SENSOR: ValueRef = 100;
pub const IDENTIFIED: ValueRef = 300;

// Bad sensors
pub const SENSOR_CHECK: ValueRef = 1;
pub const SENSOR_EXCLUDED: ValueRef = 500;
pub const SENSOR_STATUS: ValueRef = 100;
pub const AG_STATUS: ValueRef = 30;
pub const SENSORS_EXCLUDED: ValueRef = 31;

// Device forces: Integer parameters `force_group[j]` 40+j, Boolean parameter
// `remove_device_response` 2
pub const FORCE_GROUP: ValueRef = 40;
pub const REMOVE_DEVICE_RESPONSE: ValueRef = 2;

/// The default accelerometer floors: 2, 4, …, 20 (the controller's).
pub const fn default_sensor(floor: usize) -> bool {
    floor.is_multiple_of(2)
}

/// The benchmark frame's elastic lateral frequencies f_1…f_5 \[Hz\] (the building crate's
/// `monitor_truth` elastic modes; `tests/adapter.rs` checks that they agree).
pub const BASELINE_DEFAULT: [f64; N_BASELINE] = [0.26173, 0.75543, 1.30581, 1.83849, 2.42011];

macro_rules! table {
    ([$($i:literal)*], [$($k:literal)*], [$($b:literal)*]) => {
        &[
            VariableSpec::real_input("ag", AG, "m/s2", "Measured ground acceleration (the identifier's input)"),
            $(VariableSpec::real_input(concat!("a_meas[", $i, "]"), A_MEAS + $i, "m/s2", concat!("Measured absolute acceleration of floor ", $i, " (read only when sensor[", $i, "] is true)")),)*
            $(VariableSpec::boolean_parameter(concat!("sensor[", $i, "]"), SENSOR + $i, default_sensor($i), concat!("Accelerometer on floor ", $i, ": a_meas[", $i, "] is an output channel of the identified model")),)*
            VariableSpec::real_parameter("sample_period", SAMPLE_PERIOD, 0.005, "s", "Period of the identifier's samples, taken at t0 + n*sample_period; fmi2DoStep(t, h) takes those in [t, t + h) with the inputs held (intended: h = sample_period, one sample per step)").with_min(1e-9),
            VariableSpec::integer_parameter("decimation", DECIMATION, 20, "Decimation ratio r: one identifier update every r samples (identifier step r * sample_period)").with_min(1.0).with_max(100000.0),
            VariableSpec::real_parameter("cutoff", CUTOFF, 2.0, "Hz", "Cutoff of the 2nd-order Butterworth anti-alias low-pass on every channel; must lie below 1/(2 sample_period)").with_min(1e-9),
            VariableSpec::integer_parameter("order", ORDER, 2, "AR order p of the multi-output ARX model").with_min(1.0).with_max(10.0),
            VariableSpec::real_parameter("lambda", LAMBDA, 0.99, "", "RLS forgetting factor per identifier update, in (0, 1] (memory r * sample_period / (1 - lambda))").with_min(0.0).with_max(1.0),
            VariableSpec::real_parameter("delta", DELTA, 1e3, "", "RLS initial covariance P0 = delta I (also the trace bound delta n)").with_min(0.0),
            $(VariableSpec::real_parameter(concat!("baseline_f[", $b, "]"), BASELINE_F + $b, BASELINE_DEFAULT[$b - 1], "Hz", concat!("Intact lateral frequency ", $b, " for mode tracking (ascending; default the benchmark frame's elastic f", $b, ")")).with_min(0.0),)*
            VariableSpec::real_parameter("f_min", F_MIN, 0.05, "Hz", "Physical-mode filter: lowest frequency kept (also the lower edge of mode 1's tracking band)").with_min(0.0),
            VariableSpec::real_parameter("f_max", F_MAX, 2.5, "Hz", "Physical-mode filter: highest frequency kept (also the upper edge of the last baseline_f's band); above baseline_f[5]").with_min(0.0),
            VariableSpec::real_parameter("zeta_max", ZETA_MAX, 0.25, "", "Physical-mode filter: poles with damping ratio at or above this are not modes").with_min(0.0).with_max(1.0),
            VariableSpec::real_parameter("noise_rms", NOISE_RMS, 0.0, "m/s2", "RMS of white Gaussian noise added inside to every read a_meas channel (0: none)").with_min(0.0),
            VariableSpec::real_parameter("ag_noise_rms", AG_NOISE_RMS, 0.0, "m/s2", "RMS of white Gaussian noise added inside to ag (0: none)").with_min(0.0),
            VariableSpec::integer_parameter("seed", SEED, 1, "Seed of the internal noise").with_min(0.0).with_max(2147483647.0),
            VariableSpec::integer_parameter("input_timing", INPUT_TIMING, 0, "When the inputs set before fmi2DoStep(t, h) were sampled: 0 at t (Jacobi exchange), 1 at t + h (Gauss-Seidel with the identifier after the structure; used one step later)").with_min(0.0).with_max(1.0),
            $(VariableSpec::real_discrete_output(concat!("f_est[", $k, "]"), F_EST + $k, "Hz", concat!("Identified frequency of lateral mode ", $k, " (0 while not identified)")),)*
            $(VariableSpec::real_discrete_output(concat!("zeta_est[", $k, "]"), ZETA_EST + $k, "", concat!("Identified damping ratio of lateral mode ", $k, " (0 while not identified)")),)*
            $(VariableSpec::real_discrete_output(concat!("identified[", $k, "]"), IDENTIFIED + $k, "", concat!("True when the last identifier update found a physical pole in the tracking band of mode ", $k)).with_type(ScalarType::Boolean),)*
            VariableSpec::real_discrete_output("updates", UPDATES, "", "Identifier updates (RLS steps) so far").with_type(ScalarType::Integer),
            VariableSpec::real_discrete_output("rms_a", RMS_A, "m/s2", "RMS of the read floor channels (noise included) over the samples of the last identifier update (0 before the first)"),
            VariableSpec::integer_parameter("alarm_monitored_mode", ALARM_MONITORED_MODE, 2, "Damage alarm: the tracked mode k whose frequency it watches (default f2)").with_min(1.0).with_max(3.0),
            VariableSpec::real_parameter("alarm_baseline_f", ALARM_BASELINE_F, 0.0, "Hz", "Damage alarm: intact frequency f_ref of the monitored mode; 0 = learn it from the baseline window (use 0 when devices act on the structure)").with_min(0.0),
            VariableSpec::real_parameter("alarm_threshold", ALARM_THRESHOLD, 0.06, "", "Damage alarm: size threshold d_min on the equivalent stiffness loss 1 - (f/f_ref)^2, in (0, 1)").with_min(0.0).with_max(1.0),
            VariableSpec::real_parameter("alarm_z_min", ALARM_Z_MIN, 3.0, "", "Damage alarm: significance z_min, the size over its baseline standard deviation").with_min(0.0),
            VariableSpec::real_parameter("alarm_hold", ALARM_HOLD, 1.5, "s", "Damage alarm: hold time the condition size > alarm_threshold and z > alarm_z_min must last (excited) before the alarm latches").with_min(0.0),
            VariableSpec::real_parameter("alarm_a_min", ALARM_A_MIN, 0.05, "m/s2", "Damage alarm: excitation gate on the running RMS of the read floor accelerations (below it the timer is held and the baseline does not accumulate)").with_min(0.0),
            VariableSpec::real_parameter("alarm_gate_time", ALARM_GATE_TIME, 1.0, "s", "Damage alarm: time constant of the running RMS of the excitation gate").with_min(0.0),
            VariableSpec::real_parameter("alarm_settle", ALARM_SETTLE, 20.0, "s", "Damage alarm: excited time with the mode identified before the baseline window (identifier convergence)").with_min(0.0),
            VariableSpec::real_parameter("alarm_window", ALARM_WINDOW, 30.0, "s", "Damage alarm: length of the baseline window of excited, identified, intact data (f_ref when learnt, and the scatter of the size)").with_min(0.0),
            VariableSpec::real_parameter("alarm_sd_min", ALARM_SD_MIN, 0.002, "", "Damage alarm: floor on the baseline standard deviation of the size").with_min(0.0),
            VariableSpec::integer_parameter("alarm_median", ALARM_MEDIAN, 9, "Damage alarm: length of the running median of the size, in identifier steps (1 = none)").with_min(1.0).with_max(1000.0),
            VariableSpec::real_discrete_output("alarm", ALARM, "", "Damage alarm: latched stiffness-loss alarm").with_type(ScalarType::Boolean),
            VariableSpec::real_discrete_output("alarm_time", ALARM_TIME, "s", "Damage alarm: time it was raised (-1 before)"),
            VariableSpec::real_discrete_output("alarm_size", ALARM_SIZE, "", "Damage alarm: peak equivalent stiffness loss 1 - (f/f_ref)^2 of the monitored mode while its condition held since the alarm (0 before)"),
            VariableSpec::real_discrete_output("alarm_confidence", ALARM_CONFIDENCE, "", "Damage alarm: z (size over its baseline standard deviation) at that peak (0 before)"),
            VariableSpec::real_discrete_output("alarm_mode", ALARM_MODE, "", "Damage alarm: the mode k that raised it (0 before)").with_type(ScalarType::Integer),
            VariableSpec::real_discrete_output("alarm_region", ALARM_REGION, "", "Damage alarm: region of the loss, 0 = global (always: a frequency alarm does not localise)").with_type(ScalarType::Integer),
            VariableSpec::real_discrete_output("alarm_ready", ALARM_READY, "", "Damage alarm: the baseline is complete (before, the alarm cannot be raised)").with_type(ScalarType::Boolean),
            VariableSpec::real_discrete_output("alarm_excited", ALARM_EXCITED, "", "Damage alarm: the running RMS of the read floor accelerations is at least alarm_a_min").with_type(ScalarType::Boolean),
            VariableSpec::real_discrete_output("alarm_active", ALARM_ACTIVE, "", "Damage alarm: its condition holds now, with the data exciting (the hold timer runs)").with_type(ScalarType::Boolean),
            VariableSpec::real_discrete_output("alarm_current_size", ALARM_CURRENT_SIZE, "", "Damage alarm: current running-median size of the monitored mode (0 until the baseline is complete)"),
            VariableSpec::real_discrete_output("alarm_current_confidence", ALARM_CURRENT_CONFIDENCE, "", "Damage alarm: z of the current size (0 until the baseline is complete)"),
            VariableSpec::boolean_parameter("sensor_check", SENSOR_CHECK, true, "Bad sensors: check every read channel for stuck (silent) and saturated (clipped) values; non-finite values are caught either way. A bad floor channel is excluded and the identifier restarted on the others, until it has passed the check for sensor_readmit"),
            VariableSpec::real_parameter("sensor_stuck_window", SENSOR_STUCK_WINDOW, 0.5, "s", "Bad sensors: a channel holding one value this long is reported stuck (sensor_status 1); it is excluded already after 0.1 s").with_min(0.0),
            VariableSpec::real_parameter("sensor_resettle", SENSOR_RESETTLE, 20.0, "s", "Bad sensors: after a channel is excluded and the identifier restarted, the modes are reported not identified for this long (the fresh fit converges; the damage alarm sees no data)").with_min(0.0),
            $(VariableSpec::real_discrete_output(concat!("sensor_status[", $i, "]"), SENSOR_STATUS + $i, "", concat!("Bad sensors: status of a_meas[", $i, "] now: 0 ok (or not read), 1 stuck, 2 saturated, 3 non-finite")).with_type(ScalarType::Integer),)*
            $(VariableSpec::real_discrete_output(concat!("sensor_excluded[", $i, "]"), SENSOR_EXCLUDED + $i, "", concat!("Bad sensors: a_meas[", $i, "] is excluded from the identification now (until readmitted, see sensor_readmit)")).with_type(ScalarType::Boolean),)*
            VariableSpec::real_discrete_output("ag_status", AG_STATUS, "", "Bad sensors: status of ag now (0 ok, 1 stuck, 2 saturated, 3 non-finite); while ag is excluded the identification stops").with_type(ScalarType::Integer),
            VariableSpec::real_discrete_output("sensors_excluded", SENSORS_EXCLUDED, "", "Bad sensors: channels excluded now (floors and ag; a readmitted channel no longer counts)").with_type(ScalarType::Integer),
            $(VariableSpec::real_input(concat!("f_dev[", $i, "]"), F_DEV + $i, "N", concat!("Device forces: measured total device force of storey ", $i, " (positive resisting positive drift velocity; read only when force_group[", $i, "] > 0 or remove_device_response)")),)*
            $(VariableSpec::integer_parameter(concat!("force_group[", $i, "]"), FORCE_GROUP + $i, 0, concat!("Device forces: the ARX input channel g = 1, 2, ... that f_dev[", $i, "] is summed into (0: not read). The groups used must be 1...G without gaps; with G > 0 the model has the G force sums as inputs besides ag, with the same prefilter and decimation")).with_min(0.0).with_max(20.0),)*
            VariableSpec::real_parameter("force_scale", FORCE_SCALE, 1e6, "N", "Device forces: every force channel is divided by this before the prefilter (keeps the regressor's entries of the order of the accelerations)").with_min(0.0),
            VariableSpec::real_parameter("sensor_readmit", SENSOR_READMIT, 10.0, "s", "Bad sensors: an excluded channel whose samples have all passed the check for this long (doubled at each further readmission of that channel) is readmitted and the identifier restarted with it (the modes then resettle for sensor_resettle); 0: an excluded channel is never readmitted").with_min(0.0),
            VariableSpec::real_parameter("alarm_sd_max", ALARM_SD_MAX, 0.02, "", "Damage alarm: bound on the baseline's scatter (the standard deviation of the size over the baseline window): the baseline completes only when it is at most this, else the window slides on until it is (0.02 = alarm_threshold / alarm_z_min at the defaults: a wandering baseline cannot resolve the threshold); at least alarm_sd_min").with_min(0.0),
            VariableSpec::real_discrete_output("alarm_baseline", ALARM_BASELINE, "Hz", "Damage alarm: the baseline f_ref of the monitored mode in use (given or learnt; 0 until the baseline is complete)"),
            VariableSpec::real_discrete_output("alarm_baseline_sd", ALARM_BASELINE_SD, "", "Damage alarm: scatter s_k (standard deviation of the size) of the last complete baseline window tested: the accepted one once alarm_ready, before that the last one rejected for exceeding alarm_sd_max (0 before the first complete window)"),
            VariableSpec::real_discrete_output("alarm_ready_time", ALARM_READY_TIME, "s", "Damage alarm: time the baseline completed and the alarm armed (-1 before)"),
            VariableSpec::boolean_parameter("remove_device_response", REMOVE_DEVICE_RESPONSE, false, "Device forces: subtract from every read floor acceleration the response of the intact elastic benchmark frame (its 20-mode floor model, as in the controller design model) to the measured storey forces f_dev[1...20], all read; the identified model is then that of the bare frame, not of the frame stiffened by its devices. Not with force_group"),
        ]
    };
}

/// Every variable, in the order of `<ModelVariables>`.
pub const VARIABLES: &[VariableSpec] = table!(
    [1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20],
    [1 2 3],
    [1 2 3 4 5]
);
