//! The export layer's conformance suites on `modal_identifier` (every misuse of the call
//! sequence, null pointers, a wrong GUID, FMU-state rollback, and seeded random call
//! sequences), and this FMU's own failures through the C ABI: a non-finite input is refused
//! at `fmi2SetReal`, bad parameters make `fmi2ExitInitializationMode` fail with a log line
//! naming them.

use fmi2_export::conformance::harness::{Harness, Value};
use fmi2_export::ffi::{fmi2Error, fmi2OK};
use fmi2_export::ScalarType;
use modal_identifier_fmu::{variables as vr, ModalIdentifierFmu};

#[test]
fn misuse_suite() {
    let funcs = fmi2_export::fmi2_functions!(modal_identifier_fmu);
    let report = fmi2_export::conformance::misuse_suite::<ModalIdentifierFmu>(&funcs);
    println!("{report}");
    assert!(report.checks > 100, "{report}");
}

#[test]
fn random_sequences() {
    let funcs = fmi2_export::fmi2_functions!(modal_identifier_fmu);
    let report =
        fmi2_export::conformance::random_sequences::<ModalIdentifierFmu>(&funcs, 1_000, 0x6d6f);
    println!("{report}");
    assert!(report.sequences >= 1_000);
}

/// A parameter to set: type, value reference, value.
type Param = (ScalarType, u32, Value);

/// Instantiate, set `params` (in instantiated mode), enter initialisation and exit it:
/// the status of the exit and the error log lines since the start.
fn init_with(params: &[Param]) -> (i32, Vec<String>) {
    let funcs = fmi2_export::fmi2_functions!(modal_identifier_fmu);
    let h = Harness::<ModalIdentifierFmu>::new(&funcs);
    let c = h.instantiate();
    assert!(!c.is_null());
    let from = h.sink.len();
    for (ty, v, x) in params {
        assert_eq!(
            h.set(c, *ty, &[*v], std::slice::from_ref(x)),
            fmi2OK,
            "set {v}"
        );
    }
    let s = unsafe { (funcs.setup_experiment)(c, 0, 0.0, 0.0, 0, 1.0) };
    assert_eq!(s, fmi2OK);
    assert_eq!(unsafe { (funcs.enter_initialization_mode)(c) }, fmi2OK);
    let s = unsafe { (funcs.exit_initialization_mode)(c) };
    let log = h
        .errors_since(from)
        .into_iter()
        .map(|r| r.message)
        .collect();
    h.free(c);
    (s, log)
}

#[test]
fn bad_parameters_fail_at_initialisation_with_a_message() {
    use ScalarType::*;
    let off: Vec<_> = (1..=20)
        .map(|i| (Boolean, vr::SENSOR + i, Value::Boolean(0)))
        .collect();
    let cases: Vec<(Vec<Param>, &str)> = vec![
        (off, "no floor has sensor[i] = true"),
        (vec![(Real, vr::LAMBDA, Value::Real(0.0))], "lambda = 0"),
        (vec![(Real, vr::DELTA, Value::Real(0.0))], "delta = 0"),
        (vec![(Real, vr::CUTOFF, Value::Real(100.0))], "cutoff = 100"),
        (
            vec![(Real, vr::BASELINE_F + 3, Value::Real(0.5))],
            "strictly ascending",
        ),
        (vec![(Real, vr::F_MAX, Value::Real(2.0))], "must hold"),
        (vec![(Real, vr::F_MIN, Value::Real(0.3))], "must hold"),
        (vec![(Real, vr::ZETA_MAX, Value::Real(0.0))], "zeta_max = 0"),
        (
            vec![
                (Integer, vr::INPUT_TIMING, Value::Integer(1)),
                (Real, vr::BASELINE_F + 1, Value::Real(0.0)),
            ],
            "must be positive",
        ),
        (
            vec![(Real, vr::ALARM_THRESHOLD, Value::Real(0.0))],
            "alarm threshold must lie in (0, 1)",
        ),
        (
            vec![(Real, vr::ALARM_GATE_TIME, Value::Real(0.0))],
            "alarm_gate_time",
        ),
        (
            vec![(Real, vr::ALARM_WINDOW, Value::Real(0.0))],
            "baseline window",
        ),
    ];
    for (params, want) in cases {
        let (s, log) = init_with(&params);
        assert_eq!(s, fmi2Error, "{want}: exit initialisation returned {s}");
        assert!(log.iter().any(|m| m.contains(want)), "{want}: log {log:?}");
    }
    // the defaults initialise
    let (s, log) = init_with(&[]);
    assert_eq!(s, fmi2OK, "{log:?}");
}

#[test]
fn out_of_range_and_non_finite_values_are_refused_when_set() {
    let funcs = fmi2_export::fmi2_functions!(modal_identifier_fmu);
    let h = Harness::<ModalIdentifierFmu>::new(&funcs);
    let c = h.instantiate();
    for (ty, v, x) in [
        (ScalarType::Integer, vr::DECIMATION, Value::Integer(0)),
        (ScalarType::Integer, vr::ORDER, Value::Integer(0)),
        (ScalarType::Integer, vr::INPUT_TIMING, Value::Integer(2)),
        (ScalarType::Real, vr::LAMBDA, Value::Real(1.5)),
        (ScalarType::Real, vr::NOISE_RMS, Value::Real(-1.0)),
        (ScalarType::Real, vr::AG, Value::Real(f64::NAN)),
        (ScalarType::Real, vr::A_MEAS + 2, Value::Real(f64::INFINITY)),
    ] {
        assert_eq!(
            h.set(c, ty, &[v], std::slice::from_ref(&x)),
            fmi2Error,
            "{ty:?} {v} {x:?}"
        );
    }
    // initialised and stepping: a NaN input is refused, the instance stays usable
    unsafe {
        assert_eq!((funcs.setup_experiment)(c, 0, 0.0, 0.0, 0, 1.0), fmi2OK);
        assert_eq!((funcs.enter_initialization_mode)(c), fmi2OK);
        assert_eq!((funcs.exit_initialization_mode)(c), fmi2OK);
    }
    let nan = Value::Real(f64::NAN);
    assert_eq!(
        h.set(c, ScalarType::Real, &[vr::A_MEAS + 4], &[nan]),
        fmi2Error
    );
    assert_eq!(unsafe { (funcs.do_step)(c, 0.0, 0.005, 1) }, fmi2OK);
    // parameters are fixed after initialisation
    let v = Value::Real(0.9);
    assert_eq!(h.set(c, ScalarType::Real, &[vr::LAMBDA], &[v]), fmi2Error);
    h.free(c);
}
