//! Misuse checks of time: `fmi2SetupExperiment` arguments, `fmi2DoStep` communication
//! points and step sizes, the stop time, and the `fmi2Get*Status` queries.

use std::ptr::{null, null_mut};

use super::misuse::Checker;
use super::oracle::Phase;
use crate::ffi::*;
use crate::model::Fmi2Model;

pub(super) fn setup_args<M: Fmi2Model>(ck: &mut Checker<M>) {
    let (h, f) = (ck.h, ck.h.f);
    let c = h.instantiate();
    let (nan, inf) = (f64::NAN, f64::INFINITY);
    // (toleranceDefined, tolerance, start, stopDefined, stop)
    let bad = [
        (fmi2False, 0.0, nan, fmi2False, 0.0),
        (fmi2False, 0.0, inf, fmi2False, 0.0),
        (fmi2False, 0.0, -inf, fmi2False, 0.0),
        (fmi2True, nan, 0.0, fmi2False, 0.0),
        (fmi2True, 0.0, 0.0, fmi2False, 0.0),
        (fmi2True, -1e-6, 0.0, fmi2False, 0.0),
        (fmi2True, inf, 0.0, fmi2False, 0.0),
        (fmi2False, 0.0, 0.0, fmi2True, nan),
        (fmi2False, 0.0, 0.0, fmi2True, inf),
        (fmi2False, 0.0, 1.0, fmi2True, 0.5),
    ];
    // SAFETY: `c` is live.
    unsafe {
        for (td, tol, t0, sd, t1) in bad {
            let what = format!("fmi2SetupExperiment(tolDefined {td}, tol {tol}, start {t0}, stopDefined {sd}, stop {t1})");
            ck.error(&what, || (f.setup_experiment)(c, td, tol, t0, sd, t1));
        }
        // Undefined tolerance / stop time: their values are ignored.
        let s = (f.setup_experiment)(c, fmi2False, nan, 0.0, fmi2False, nan);
        ck.ok(
            "fmi2SetupExperiment with NaN in undefined tolerance and stop time",
            s,
        );
        // May be called again; the last one counts.
        let s = (f.setup_experiment)(c, fmi2True, 1e-4, 0.25, fmi2True, 1.0);
        ck.ok("fmi2SetupExperiment(start 0.25, stop 1)", s);
        ck.ok(
            "fmi2EnterInitializationMode",
            (f.enter_initialization_mode)(c),
        );
        ck.ok(
            "fmi2ExitInitializationMode",
            (f.exit_initialization_mode)(c),
        );
        let (s, t) = h.last_successful_time(c);
        ck.ok("fmi2GetRealStatus(fmi2LastSuccessfulTime) after init", s);
        ck.report.checks += 1;
        assert_eq!(
            t, 0.25,
            "conformance: fmi2LastSuccessfulTime after init must be the start time"
        );
        ck.error("fmi2DoStep from 0 when the start time is 0.25", || {
            (f.do_step)(c, 0.0, 0.01, fmi2True)
        });
        ck.ok(
            "fmi2DoStep from the start time",
            (f.do_step)(c, 0.25, 0.01, fmi2True),
        );
    }
    h.free(c);
}

pub(super) fn step_args<M: Fmi2Model>(ck: &mut Checker<M>) {
    let (h, f) = (ck.h, ck.h.f);
    let (start, stop, step) = (0.5, 1.0, 0.01);
    let c = ck.instance_in(Phase::StepComplete, start, Some(stop));
    let (nan, inf) = (f64::NAN, f64::INFINITY);
    // SAFETY: `c` is live.
    unsafe {
        ck.ok("fmi2DoStep (first)", (f.do_step)(c, start, step, fmi2True));
        let t = start + step;
        let bad = [
            (t + step / 2.0, step, "a point half a step ahead"),
            (t - step, step, "the previous point"),
            (t + 1.0, step, "a point far ahead"),
            (nan, step, "NaN point"),
            (inf, step, "infinite point"),
            (t, 0.0, "zero step"),
            (t, -step, "negative step"),
            (t, nan, "NaN step"),
            (t, inf, "infinite step"),
            (t, -inf, "-infinite step"),
            (t, stop - t + 0.1, "a step past the stop time"),
        ];
        for (tc, hc, why) in bad {
            ck.error(&format!("fmi2DoStep({tc}, {hc}): {why}"), || {
                (f.do_step)(c, tc, hc, fmi2True)
            });
        }
        let (s, last) = h.last_successful_time(c);
        ck.ok("fmi2GetRealStatus after refused steps", s);
        ck.report.checks += 1;
        assert!(
            (last - t).abs() < 1e-12,
            "conformance: refused steps moved the time to {last}, expected {t}"
        );
        // A master with an accumulated time lands on the stop time within tolerance.
        let mut tm = t;
        while tm + step < stop - 1e-6 {
            ck.ok(
                &format!("fmi2DoStep({tm}, {step})"),
                (f.do_step)(c, tm, step, fmi2True),
            );
            tm += step;
        }
        ck.ok(
            "fmi2DoStep landing on the stop time",
            (f.do_step)(c, tm, stop - tm, fmi2True),
        );
        ck.error("fmi2DoStep after the stop time", || {
            (f.do_step)(c, stop, step, fmi2True)
        });
        ck.ok("fmi2Terminate at the stop time", (f.terminate)(c));
        ck.error("fmi2Terminate twice", || (f.terminate)(c));
    }
    h.free(c);
}

pub(super) fn status_queries<M: Fmi2Model>(ck: &mut Checker<M>) {
    let (h, f) = (ck.h, ck.h.f);
    let kinds = [
        fmi2DoStepStatus,
        fmi2PendingStatus,
        fmi2LastSuccessfulTime,
        fmi2Terminated,
    ];
    for phase in [Phase::StepComplete, Phase::Terminated] {
        let c = ck.instance_in(phase, 0.0, None);
        // SAFETY: `c` is live, out pointers valid or deliberately null.
        unsafe {
            for k in kinds {
                let (mut st, mut r, mut i, mut b, mut s) = (0, 0.0, 0, 7, null());
                let want = |ok: bool| if ok { fmi2OK } else { fmi2Discard };
                ck.status(
                    &format!("fmi2GetStatus({k}) in {phase:?}"),
                    (f.get_status)(c, k, &mut st),
                    fmi2Discard,
                );
                let got = (f.get_real_status)(c, k, &mut r);
                ck.status(
                    &format!("fmi2GetRealStatus({k}) in {phase:?}"),
                    got,
                    want(k == fmi2LastSuccessfulTime),
                );
                ck.status(
                    &format!("fmi2GetIntegerStatus({k}) in {phase:?}"),
                    (f.get_integer_status)(c, k, &mut i),
                    fmi2Discard,
                );
                let got = (f.get_boolean_status)(c, k, &mut b);
                ck.status(
                    &format!("fmi2GetBooleanStatus({k}) in {phase:?}"),
                    got,
                    want(k == fmi2Terminated),
                );
                if k == fmi2Terminated {
                    ck.report.checks += 1;
                    assert_eq!(
                        b, fmi2False,
                        "conformance: fmi2GetBooleanStatus(fmi2Terminated) must be fmi2False"
                    );
                }
                ck.status(
                    &format!("fmi2GetStringStatus({k}) in {phase:?}"),
                    (f.get_string_status)(c, k, &mut s),
                    fmi2Discard,
                );
            }
            for k in [-1, 4, 1000] {
                ck.error(&format!("fmi2GetStatus(kind {k})"), || {
                    (f.get_status)(c, k, &mut 0)
                });
                ck.error(&format!("fmi2GetRealStatus(kind {k})"), || {
                    (f.get_real_status)(c, k, &mut 0.0)
                });
                ck.error(&format!("fmi2GetIntegerStatus(kind {k})"), || {
                    (f.get_integer_status)(c, k, &mut 0)
                });
                ck.error(&format!("fmi2GetBooleanStatus(kind {k})"), || {
                    (f.get_boolean_status)(c, k, &mut 0)
                });
                ck.error(&format!("fmi2GetStringStatus(kind {k})"), || {
                    (f.get_string_status)(c, k, &mut null())
                });
            }
            ck.error("fmi2GetStatus(value = NULL)", || {
                (f.get_status)(c, fmi2DoStepStatus, null_mut())
            });
            ck.error("fmi2GetRealStatus(value = NULL)", || {
                (f.get_real_status)(c, fmi2LastSuccessfulTime, null_mut())
            });
            ck.error("fmi2GetIntegerStatus(value = NULL)", || {
                (f.get_integer_status)(c, fmi2DoStepStatus, null_mut())
            });
            ck.error("fmi2GetBooleanStatus(value = NULL)", || {
                (f.get_boolean_status)(c, fmi2Terminated, null_mut())
            });
            ck.error("fmi2GetStringStatus(value = NULL)", || {
                (f.get_string_status)(c, fmi2PendingStatus, null_mut())
            });
        }
        h.free(c);
    }
}
