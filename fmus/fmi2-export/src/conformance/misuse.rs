//! [`misuse_suite`]: every bad call we can think of, each with the exact status the
//! standard (and the documented conventions of [`super::oracle`]) requires, then a good run
//! to show the instance and the binary still work.

use std::ffi::{CStr, CString};
use std::ptr::null;

use super::capture::LogSink;
use super::harness::{start_value, Harness, Value};
use super::oracle::{may_set, Op, Phase};
use super::Report;
use crate::ffi::*;
use crate::fmu_state::can_get_and_set;
use crate::model::{Fmi2Model, ScalarType, ValueRef};

const TYPES: [ScalarType; 4] = [
    ScalarType::Real,
    ScalarType::Integer,
    ScalarType::Boolean,
    ScalarType::String,
];

pub(super) struct Checker<'h, 'f, M: Fmi2Model> {
    pub h: &'h Harness<'f, M>,
    pub report: Report,
}

impl<M: Fmi2Model> Checker<'_, '_, M> {
    pub fn status(&mut self, what: &str, got: fmi2Status, want: fmi2Status) {
        self.report.checks += 1;
        if got != want {
            let log: Vec<String> = self
                .h
                .sink
                .records()
                .iter()
                .rev()
                .take(5)
                .map(|r| r.message.clone())
                .collect();
            panic!(
                "conformance: {what}: expected status {want}, got {got} (0 OK, 1 Warning, 2 Discard, \
                 3 Error, 4 Fatal); last log lines (newest first): {log:#?}"
            );
        }
    }

    /// Expect fmi2Error and, where capture works, a log line with status Error.
    pub fn error(&mut self, what: &str, call: impl FnOnce() -> fmi2Status) {
        let from = self.h.sink.len();
        let s = call();
        self.status(what, s, fmi2Error);
        if LogSink::supported() {
            self.report.checks += 1;
            assert!(
                !self.h.errors_since(from).is_empty(),
                "conformance: {what}: fmi2Error without an error log line"
            );
        }
    }

    pub fn ok(&mut self, what: &str, s: fmi2Status) {
        self.status(what, s, fmi2OK);
    }

    fn skip(&mut self, what: &str) {
        self.report.skipped.push(what.to_string());
    }

    /// A fresh instance driven into `phase` (Instantiated … Terminated) with good calls.
    pub fn instance_in(&mut self, phase: Phase, start: f64, stop: Option<f64>) -> fmi2Component {
        let (h, f) = (self.h, self.h.f);
        let c = h.instantiate();
        if phase == Phase::Instantiated {
            return c;
        }
        // SAFETY: `c` is live.
        unsafe {
            let (sd, s) = (stop.is_some() as fmi2Boolean, stop.unwrap_or(0.0));
            self.ok(
                "fmi2SetupExperiment (good)",
                (f.setup_experiment)(c, fmi2False, 0.0, start, sd, s),
            );
            self.ok(
                "fmi2EnterInitializationMode (good)",
                (f.enter_initialization_mode)(c),
            );
            if phase == Phase::Initialization {
                return c;
            }
            self.ok(
                "fmi2ExitInitializationMode (good)",
                (f.exit_initialization_mode)(c),
            );
            if phase == Phase::StepComplete {
                return c;
            }
            self.ok("fmi2Terminate (good)", (f.terminate)(c));
        }
        c
    }
}

/// Run every misuse check against the model `M` exported as `funcs`; panics with a clear
/// message on the first mismatch.
pub fn misuse_suite<M: Fmi2Model>(funcs: &Fmi2Functions) -> Report {
    let h = Harness::<M>::new(funcs);
    let mut ck = Checker {
        h: &h,
        report: Report::default(),
    };
    static_queries(&mut ck);
    super::misuse_instantiate::instantiate_args(&mut ck);
    super::misuse_instantiate::null_component(&mut ck);
    wrong_states(&mut ck);
    super::misuse_state::fmu_states(&mut ck);
    for phase in [
        Phase::Instantiated,
        Phase::Initialization,
        Phase::StepComplete,
    ] {
        super::misuse_values::values_in(&mut ck, phase);
    }
    super::misuse_values::gets_in_terminated(&mut ck);
    super::misuse_time::setup_args(&mut ck);
    super::misuse_time::step_args(&mut ck);
    super::misuse_time::status_queries(&mut ck);
    logging_args(&mut ck);
    resets(&mut ck);
    good_run(&mut ck);
    for r in h.sink.records() {
        ck.report.checks += 1;
        assert_eq!(
            r.format, "%s",
            "conformance: a log call used {:?} as format, not \"%s\"",
            r.format
        );
    }
    ck.report
}

fn static_queries<M: Fmi2Model>(ck: &mut Checker<M>) {
    // SAFETY: static C strings.
    let (p, v) = unsafe {
        (
            CStr::from_ptr((ck.h.f.get_types_platform)()),
            CStr::from_ptr((ck.h.f.get_version)()),
        )
    };
    ck.report.checks += 2;
    assert_eq!(
        p.to_bytes(),
        b"default",
        "conformance: fmi2GetTypesPlatform"
    );
    assert_eq!(v.to_bytes(), b"2.0", "conformance: fmi2GetVersion");
}

fn wrong_states<M: Fmi2Model>(ck: &mut Checker<M>) {
    let phases = [
        Phase::Instantiated,
        Phase::Initialization,
        Phase::StepComplete,
        Phase::Terminated,
    ];
    for phase in phases {
        let c = ck.instance_in(phase, 0.0, None);
        for op in Op::ALL {
            if !op.allowed_in(phase) || op.never_succeeds(can_get_and_set::<M>()) {
                ck.error(&format!("{op:?} in {phase:?}"), || ck.h.invoke(c, op, 0.0));
            }
        }
        // The refusals changed nothing: the next good call of the phase still works.
        let (what, op) = match phase {
            Phase::Instantiated => (
                "fmi2EnterInitializationMode after refusals",
                Op::EnterInitializationMode,
            ),
            Phase::Initialization => (
                "fmi2ExitInitializationMode after refusals",
                Op::ExitInitializationMode,
            ),
            Phase::StepComplete => ("fmi2DoStep after refusals", Op::DoStep),
            _ => ("fmi2Reset after refusals", Op::Reset),
        };
        let s = ck.h.invoke(c, op, 0.0);
        ck.ok(what, s);
        ck.h.free(c);
    }
}

fn logging_args<M: Fmi2Model>(ck: &mut Checker<M>) {
    let (h, f) = (ck.h, ck.h.f);
    let c = h.instantiate();
    let cats: Vec<CString> = crate::logging::LOG_CATEGORIES
        .iter()
        .map(|(n, _)| CString::new(*n).unwrap_or_default())
        .collect();
    let ptrs: Vec<fmi2String> = cats.iter().map(|c| c.as_ptr()).collect();
    let weird = CString::new("no%such%s%n%category").unwrap_or_default();
    // SAFETY: `c` is live; arrays valid for their lengths.
    unsafe {
        ck.error("fmi2SetDebugLogging(categories = NULL, n = 1)", || {
            (f.set_debug_logging)(c, fmi2True, 1, null())
        });
        ck.error("fmi2SetDebugLogging(categories[0] = NULL)", || {
            (f.set_debug_logging)(c, fmi2True, 1, [null()].as_ptr())
        });
        let from = h.sink.len();
        ck.error("fmi2SetDebugLogging(unknown category)", || {
            (f.set_debug_logging)(c, fmi2True, 1, [weird.as_ptr()].as_ptr())
        });
        if LogSink::supported() {
            ck.report.checks += 1;
            let text = weird.to_str().unwrap_or_default();
            assert!(
                h.errors_since(from)
                    .iter()
                    .any(|r| r.message.contains(text)),
                "conformance: a log message containing '%' did not arrive intact"
            );
        }
        ck.ok(
            "fmi2SetDebugLogging(all categories)",
            (f.set_debug_logging)(c, fmi2True, ptrs.len(), ptrs.as_ptr()),
        );
        ck.ok(
            "fmi2SetDebugLogging(on, 0, NULL)",
            (f.set_debug_logging)(c, fmi2True, 0, null()),
        );
        ck.ok(
            "fmi2SetDebugLogging(off, 0, NULL)",
            (f.set_debug_logging)(c, fmi2False, 0, null()),
        );
    }
    h.free(c);
}

fn resets<M: Fmi2Model>(ck: &mut Checker<M>) {
    for phase in [
        Phase::Instantiated,
        Phase::Initialization,
        Phase::StepComplete,
        Phase::Terminated,
    ] {
        let c = ck.instance_in(phase, 0.0, None);
        let s = ck.h.invoke(c, Op::Reset, 0.0);
        ck.ok(&format!("fmi2Reset in {phase:?}"), s);
        run_to_end(ck, c, &format!("after fmi2Reset in {phase:?}"));
        ck.h.free(c);
    }
}

/// Set all settable variables to their start values, initialize, step, terminate.
fn run_to_end<M: Fmi2Model>(ck: &mut Checker<M>, c: fmi2Component, ctx: &str) {
    let (h, f) = (ck.h, ck.h.f);
    for v in h.vars() {
        if may_set(v, Phase::Instantiated) {
            let s = h.set(c, v.scalar_type, &[v.value_reference], &[start_value(v)]);
            ck.ok(&format!("set start value of '{}' {ctx}", v.name), s);
        }
    }
    let step = 0.009999999999999998;
    // SAFETY: `c` is live.
    unsafe {
        ck.ok(
            &format!("fmi2SetupExperiment {ctx}"),
            (f.setup_experiment)(c, fmi2True, 1e-6, 0.0, fmi2True, 1.0),
        );
        ck.ok(
            &format!("fmi2EnterInitializationMode {ctx}"),
            (f.enter_initialization_mode)(c),
        );
        get_all(ck, c, ctx);
        ck.ok(
            &format!("fmi2ExitInitializationMode {ctx}"),
            (f.exit_initialization_mode)(c),
        );
        let mut t = 0.0;
        for k in 0..10 {
            ck.ok(
                &format!("fmi2DoStep #{k} {ctx}"),
                (f.do_step)(c, t, step, fmi2True),
            );
            t += step;
            get_all(ck, c, ctx);
        }
        let (s, last) = h.last_successful_time(c);
        ck.ok(&format!("fmi2GetRealStatus {ctx}"), s);
        ck.report.checks += 1;
        assert!(
            (last - 10.0 * step).abs() < 1e-12,
            "conformance: fmi2LastSuccessfulTime = {last} {ctx}, expected {}",
            10.0 * step
        );
        ck.ok(&format!("fmi2Terminate {ctx}"), (f.terminate)(c));
        get_all(ck, c, ctx);
    }
}

pub(super) fn get_all<M: Fmi2Model>(ck: &mut Checker<M>, c: fmi2Component, ctx: &str) {
    for ty in TYPES {
        let vrs: Vec<ValueRef> =
            ck.h.vars()
                .iter()
                .filter(|v| v.scalar_type == ty)
                .map(|v| v.value_reference)
                .collect();
        let s = ck.h.get(c, ty, &vrs);
        ck.ok(&format!("get all {ty:?} variables {ctx}"), s);
    }
}

fn good_run<M: Fmi2Model>(ck: &mut Checker<M>) {
    let c = ck.h.instantiate();
    run_to_end(ck, c, "in the final good run");
    ck.h.free(c);
    if !ck
        .h
        .vars()
        .iter()
        .any(|v| matches!(start_value(v), Value::Str(_)))
    {
        ck.skip("String variables (the model has none)");
    }
}
