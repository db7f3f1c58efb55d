//! Behaviour of the export layer with the lag test model: closed-form results, logging,
//! panics, model errors, the Error and Fatal states, reset, resource locations.

mod lag;

use std::ffi::{CStr, CString};
use std::ptr::null;

use fmi2_export::conformance::capture::{LogRecord, LogSink};
use fmi2_export::conformance::harness::{Harness, Value};
use fmi2_export::conformance::oracle::{Op, Phase};
use fmi2_export::ffi::*;
use fmi2_export::ScalarType as Ty;
use lag::{vr, Lag, MODEL_ERROR_TEXT};

fmi2_export::export_fmi2!(Lag);

const H: f64 = 0.009999999999999998;

struct Fmu {
    h: Harness<'static, Lag>,
}

fn funcs() -> &'static Fmi2Functions {
    Box::leak(Box::new(fmi2_export::fmi2_functions!()))
}

impl Fmu {
    fn new() -> Self {
        Self {
            h: Harness::new(funcs()),
        }
    }

    fn instantiate(&self, name: &str, location: Option<&str>, logging_on: bool) -> fmi2Component {
        let name = CString::new(name).unwrap();
        let loc = location.map(|l| CString::new(l).unwrap());
        // SAFETY: valid strings and callbacks.
        let c = unsafe {
            (self.h.f.instantiate)(
                name.as_ptr(),
                fmi2CoSimulation,
                self.h.guid.as_ptr(),
                loc.as_ref().map_or(null(), |l| l.as_ptr()),
                self.h.callbacks(),
                fmi2False,
                logging_on as fmi2Boolean,
            )
        };
        assert!(!c.is_null());
        c
    }

    fn real(&self, c: fmi2Component, vr: u32) -> f64 {
        let mut v = f64::NAN;
        // SAFETY: one vr, one out slot.
        assert_eq!(unsafe { (self.h.f.get_real)(c, &vr, 1, &mut v) }, fmi2OK);
        v
    }

    fn integer(&self, c: fmi2Component, vr: u32) -> i32 {
        let mut v = -1;
        // SAFETY: one vr, one out slot.
        assert_eq!(unsafe { (self.h.f.get_integer)(c, &vr, 1, &mut v) }, fmi2OK);
        v
    }

    fn string(&self, c: fmi2Component, vr: u32) -> String {
        let mut p = null();
        // SAFETY: one vr, one out slot; the string is copied before the next call.
        unsafe {
            assert_eq!((self.h.f.get_string)(c, &vr, 1, &mut p), fmi2OK);
            CStr::from_ptr(p).to_string_lossy().into_owned()
        }
    }

    fn set_real(&self, c: fmi2Component, vr: u32, x: f64) -> fmi2Status {
        self.h.set(c, Ty::Real, &[vr], &[Value::Real(x)])
    }

    /// Setup (start 0, no stop), enter, exit.
    fn initialize(&self, c: fmi2Component) {
        let f = self.h.f;
        // SAFETY: `c` is live.
        unsafe {
            assert_eq!(
                (f.setup_experiment)(c, fmi2False, 0.0, 0.0, fmi2False, 0.0),
                fmi2OK
            );
            assert_eq!((f.enter_initialization_mode)(c), fmi2OK);
            assert_eq!((f.exit_initialization_mode)(c), fmi2OK);
        }
    }

    fn step(&self, c: fmi2Component, t: f64, h: f64) -> fmi2Status {
        // SAFETY: `c` is live.
        unsafe { (self.h.f.do_step)(c, t, h, fmi2True) }
    }

    fn records_with(&self, status: fmi2Status) -> Vec<LogRecord> {
        self.h
            .sink
            .records()
            .into_iter()
            .filter(|r| r.status == status)
            .collect()
    }
}

/// Exact discrete solution from y(0) = 0 with K, u constant.
fn lag(k: f64, u: f64, tau: f64, t: f64) -> f64 {
    k * u * (1.0 - (-t / tau).exp())
}

#[test]
fn a_correct_run_matches_the_closed_form() {
    let fmu = Fmu::new();
    let c = fmu.instantiate("lag", None, false);
    assert_eq!(fmu.set_real(c, vr::K, 3.0), fmi2OK); // fixed parameter, before init
    fmu.initialize(c);
    assert_eq!(fmu.set_real(c, vr::U, 1.0), fmi2OK);
    assert_eq!(fmu.real(c, vr::GAIN2), 6.0);
    let mut t = 0.0;
    for n in 1..=100 {
        assert_eq!(fmu.step(c, t, H), fmi2OK);
        t += H;
        let exact = lag(3.0, 1.0, 0.5, n as f64 * H);
        assert!((fmu.real(c, vr::Y) - exact).abs() < 1e-12, "step {n}");
    }
    assert_eq!(fmu.integer(c, vr::STEPS), 100);
    assert_eq!(fmu.real(c, vr::TIME), 100.0 * H, "time = t0 + n·h exactly");
    // Tunable parameter while stepping; fixed one refused.
    assert_eq!(fmu.set_real(c, vr::T, 0.25), fmi2OK);
    assert_eq!(fmu.set_real(c, vr::K, 1.0), fmi2Error);
    let y1 = fmu.real(c, vr::Y);
    assert_eq!(fmu.step(c, t, 0.1), fmi2OK);
    let exact = 3.0 + (y1 - 3.0) * (-0.1f64 / 0.25).exp();
    assert!((fmu.real(c, vr::Y) - exact).abs() < 1e-12);
    fmu.h.free(c);
}

#[test]
fn a_million_constant_steps_do_not_drift() {
    let fmu = Fmu::new();
    let c = fmu.instantiate("lag", None, false);
    fmu.initialize(c);
    for k in 0..1_000_000u32 {
        assert_eq!(fmu.step(c, f64::from(k) * H, H), fmi2OK);
    }
    assert_eq!(fmu.h.last_successful_time(c), (fmi2OK, 1_000_000.0 * H));
    fmu.h.free(c);
}

#[test]
fn messages_with_percent_arrive_intact_through_a_percent_s_format() {
    if !LogSink::supported() {
        return;
    }
    let fmu = Fmu::new();
    let c = fmu.instantiate("inst%s%n", None, false);
    fmu.initialize(c);
    assert_eq!(fmu.set_real(c, vr::U, -13.0), fmi2OK);
    assert_eq!(fmu.step(c, 0.0, H), fmi2Error);
    let errors = fmu.records_with(fmi2Error);
    let r = errors.last().expect("an error line");
    assert_eq!(r.format, "%s");
    assert_eq!(r.instance_name, "inst%s%n");
    assert_eq!(r.category, "logStatusError");
    assert_eq!(r.message, format!("fmi2DoStep: {MODEL_ERROR_TEXT}"));
    fmu.h.free(c);
}

#[test]
fn a_model_error_leads_to_the_error_state_and_reset_recovers() {
    let fmu = Fmu::new();
    let c = fmu.instantiate("lag", None, false);
    fmu.initialize(c);
    assert_eq!(fmu.set_real(c, vr::U, 1.0), fmi2OK);
    assert_eq!(fmu.step(c, 0.0, H), fmi2OK);
    assert_eq!(fmu.set_real(c, vr::U, -13.0), fmi2OK);
    assert_eq!(fmu.step(c, H, H), fmi2Error);
    // In Error: exactly what the oracle allows works (Get, SetDebugLogging, Reset); the
    // rest is refused. Unsupported functions fail anyway.
    for op in Op::ALL {
        if op == Op::Reset {
            continue;
        }
        let want = if op.allowed_in(Phase::Error)
            && !op.never_succeeds(fmi2_export::fmu_state::can_get_and_set::<Lag>())
        {
            fmi2OK
        } else {
            fmi2Error
        };
        assert_eq!(fmu.h.invoke(c, op, H), want, "{op:?} in Error");
    }
    assert_eq!(fmu.real(c, vr::U), -13.0);
    assert_eq!(
        fmu.h.last_successful_time(c).0,
        fmi2Error,
        "status queries are not allowed in Error"
    );
    // SAFETY: `c` is live.
    assert_eq!(unsafe { (fmu.h.f.reset)(c) }, fmi2OK);
    assert_eq!(fmu.real(c, vr::U), 0.0, "reset restores start values");
    assert_eq!(fmu.integer(c, vr::STEPS), 0);
    fmu.initialize(c);
    assert_eq!(fmu.set_real(c, vr::U, 1.0), fmi2OK);
    assert_eq!(fmu.step(c, 0.0, H), fmi2OK);
    assert!((fmu.real(c, vr::Y) - lag(2.0, 1.0, 0.5, H)).abs() < 1e-12);
    fmu.h.free(c);
}

fn assert_dead(fmu: &Fmu, c: fmi2Component) {
    for op in Op::ALL {
        assert!(!op.allowed_in(Phase::Fatal));
        assert_eq!(fmu.h.invoke(c, op, 0.0), fmi2Error, "{op:?} in Fatal");
    }
}

#[test]
fn a_panic_in_the_model_gives_fatal_and_the_host_lives() {
    let fmu = Fmu::new();
    let c = fmu.instantiate("lag", None, false);
    fmu.initialize(c);
    assert_eq!(fmu.set_real(c, vr::U, 13.0), fmi2OK);
    assert_eq!(fmu.step(c, 0.0, H), fmi2Fatal);
    if LogSink::supported() {
        let fatal = fmu.records_with(fmi2Fatal);
        assert_eq!(fatal.len(), 1, "{fatal:#?}");
        let msg = &fatal[0].message;
        assert!(msg.contains("u = 13 is unlucky"), "{msg}");
        assert!(
            msg.contains("lag/mod.rs"),
            "the panic location is reported: {msg}"
        );
        assert_eq!(fatal[0].category, "logStatusFatal");
    }
    assert_dead(&fmu, c);
    fmu.h.free(c);
    // The binary is still usable.
    let c = fmu.instantiate("again", None, false);
    fmu.initialize(c);
    assert_eq!(fmu.step(c, 0.0, H), fmi2OK);
    fmu.h.free(c);
}

#[test]
fn a_fatal_model_error_gives_fatal() {
    let fmu = Fmu::new();
    let c = fmu.instantiate("lag", None, false);
    fmu.initialize(c);
    assert_eq!(fmu.set_real(c, vr::U, 666.0), fmi2OK);
    assert_eq!(fmu.step(c, 0.0, H), fmi2Fatal);
    assert_dead(&fmu, c);
    fmu.h.free(c);
}

#[test]
fn reset_after_steps_replays_the_same_run() {
    let fmu = Fmu::new();
    let c = fmu.instantiate("lag", None, false);
    let run = || {
        fmu.initialize(c);
        assert_eq!(fmu.set_real(c, vr::U, 0.7), fmi2OK);
        for k in 0..50 {
            assert_eq!(fmu.step(c, f64::from(k) * H, H), fmi2OK);
        }
        fmu.real(c, vr::Y)
    };
    let first = run();
    // SAFETY: `c` is live.
    assert_eq!(unsafe { (fmu.h.f.reset)(c) }, fmi2OK);
    assert_eq!(
        fmu.h.invoke(c, Op::DoStep, 0.0),
        fmi2Error,
        "Instantiated after reset"
    );
    assert_eq!(run(), first);
    fmu.h.free(c);
}

#[test]
fn resource_locations_reach_the_model_decoded() {
    let fmu = Fmu::new();
    for (loc, want) in [
        (Some("file:///tmp/a%20b/resources/"), "/tmp/a b/resources"),
        (Some("file:////tmp/x"), "/tmp/x"),
        (Some("file:/tmp/x"), "/tmp/x"),
        (Some("file://localhost/tmp/x"), "/tmp/x"),
        (Some(""), ""),
        (None, ""),
        (Some("garbage"), ""),
    ] {
        let c = fmu.instantiate("lag", loc, true);
        assert_eq!(fmu.string(c, vr::RESOURCES), want, "{loc:?}");
        fmu.h.free(c);
    }
    if LogSink::supported() {
        let warnings = fmu.records_with(fmi2Warning);
        assert_eq!(warnings.len(), 1, "{warnings:#?}");
        assert!(
            warnings[0].message.contains("'garbage'"),
            "{}",
            warnings[0].message
        );
    }
}

#[test]
fn debug_logging_controls_the_trace_but_never_errors() {
    if !LogSink::supported() {
        return;
    }
    let fmu = Fmu::new();
    let c = fmu.instantiate("lag", None, false);
    fmu.initialize(c);
    assert!(
        fmu.records_with(fmi2OK).is_empty(),
        "no trace with logging off"
    );
    assert_eq!(fmu.step(c, 1.0, H), fmi2Error);
    assert_eq!(
        fmu.records_with(fmi2Error).len(),
        1,
        "errors are logged with logging off"
    );
    let all = CString::new("logAll").unwrap();
    // SAFETY: `c` is live; one category.
    assert_eq!(
        unsafe { (fmu.h.f.set_debug_logging)(c, fmi2True, 1, &all.as_ptr()) },
        fmi2OK
    );
    assert_eq!(fmu.step(c, 0.0, H), fmi2OK);
    let trace = fmu.records_with(fmi2OK);
    assert!(
        trace
            .iter()
            .any(|r| r.message.contains("fmi2DoStep") && r.category == "logAll"),
        "{trace:#?}"
    );
    fmu.h.free(c);
}

#[test]
fn strings_are_owned_copies() {
    let fmu = Fmu::new();
    let c = fmu.instantiate("lag", None, false);
    let tag = CString::new("first").unwrap();
    assert_eq!(
        fmu.h
            .set(c, Ty::String, &[vr::TAG], &[Value::Str(Some(tag.clone()))]),
        fmi2OK
    );
    drop(tag); // the FMU must have copied it
    assert_eq!(fmu.string(c, vr::TAG), "first");
    assert_eq!(fmu.string(c, vr::LABEL), "lag");
    fmu.h.free(c);
}

#[test]
fn a_failing_or_panicking_instantiate_returns_null_with_a_log_line() {
    let fmu = Fmu::new();
    for (name, status, text) in [
        (
            "panic-at-instantiate",
            fmi2Fatal,
            "asked to panic in instantiate",
        ),
        ("fail-at-instantiate", fmi2Error, "asked to fail"),
    ] {
        let n = CString::new(name).unwrap();
        let c = fmu.h.instantiate_with(
            Some(&n),
            fmi2CoSimulation,
            Some(&fmu.h.guid),
            None,
            fmu.h.callbacks(),
        );
        assert!(c.is_null(), "{name}");
        if LogSink::supported() {
            let r = fmu.h.sink.records();
            let last = r.last().expect("a log line");
            assert_eq!((last.status, last.instance_name.as_str()), (status, name));
            assert!(last.message.contains(text), "{}", last.message);
        }
    }
    // The binary is still usable.
    let c = fmu.instantiate("lag", None, false);
    fmu.initialize(c);
    fmu.h.free(c);
}
