//! Generators for the call kinds of [`super::random`] that need no variable table:
//! steps, experiment setup, status queries, debug logging; and bad values.

use std::ffi::CString;
use std::ptr::{null, null_mut};

use super::harness::Value;
use super::oracle::Op;
use super::oracle::Oracle;
use super::random::{Planned, Run, STEPS};
use super::rng::Rng;
use crate::ffi::*;
use crate::model::{Fmi2Model, ScalarType, VariableSpec};

/// A `fmi2Get*Status` call with a random kind (valid or not) and maybe a null pointer.
pub(super) fn plan_status<M: Fmi2Model>(rng: &mut Rng, op: Op) -> Planned<M> {
    let kind: fmi2StatusKind = *rng.pick(&[0, 1, 2, 3, 0, 1, 2, 3, -1, 4, 77]);
    let null_value = rng.chance(0.1);
    let mut bad = None;
    if !(0..=3).contains(&kind) {
        bad = Some(format!("invalid status kind {kind}"));
    } else if null_value {
        bad = Some("value = NULL".to_string());
    }
    // Implemented: LastSuccessfulTime as Real, Terminated as Boolean; all else Discard.
    let answered = (op == Op::GetRealStatus && kind == fmi2LastSuccessfulTime)
        || (op == Op::GetBooleanStatus && kind == fmi2Terminated);
    let run: Run<M> = Box::new(move |h, c| {
        let f = h.f;
        let (mut st, mut r, mut i, mut b, mut s) = (0, 0.0, 0, 0, null());
        // SAFETY: the out pointers are valid or deliberately null.
        unsafe {
            match op {
                Op::GetStatus => {
                    (f.get_status)(c, kind, if null_value { null_mut() } else { &mut st })
                }
                Op::GetRealStatus => {
                    (f.get_real_status)(c, kind, if null_value { null_mut() } else { &mut r })
                }
                Op::GetIntegerStatus => {
                    (f.get_integer_status)(c, kind, if null_value { null_mut() } else { &mut i })
                }
                Op::GetBooleanStatus => {
                    (f.get_boolean_status)(c, kind, if null_value { null_mut() } else { &mut b })
                }
                _ => (f.get_string_status)(c, kind, if null_value { null_mut() } else { &mut s }),
            }
        }
    });
    Planned {
        desc: format!("{op:?}(kind {kind}, null value {null_value})"),
        op,
        bad,
        success: if answered { fmi2OK } else { fmi2Discard },
        h: 0.0,
        setup: None,
        restore: None,
        invoked: false,
        run,
    }
}

/// A `fmi2SetDebugLogging` call with valid or invalid categories.
pub(super) fn plan_logging<M: Fmi2Model>(rng: &mut Rng) -> Planned<M> {
    let on = rng.below(2) as fmi2Boolean;
    let names: Vec<&str> = crate::logging::LOG_CATEGORIES
        .iter()
        .map(|(n, _)| *n)
        .collect();
    let (desc, bad, run): (String, Option<String>, Run<M>) = match rng.below(5) {
        0 => (
            "all".into(),
            None,
            Box::new(move |h, c| unsafe { (h.f.set_debug_logging)(c, on, 0, null()) }),
        ),
        1 => (
            "categories NULL".into(),
            Some("NULL array".into()),
            Box::new(move |h, c| unsafe { (h.f.set_debug_logging)(c, on, 2, null()) }),
        ),
        2 => (
            "a NULL category".into(),
            Some("NULL element".into()),
            Box::new(move |h, c| unsafe { (h.f.set_debug_logging)(c, on, 1, [null()].as_ptr()) }),
        ),
        3 => (
            "unknown category".into(),
            Some("unknown category".into()),
            Box::new(move |h, c| unsafe {
                let s = CString::new("logNothing%s").unwrap_or_default();
                (h.f.set_debug_logging)(c, on, 1, [s.as_ptr()].as_ptr())
            }),
        ),
        _ => {
            let chosen: Vec<CString> = names
                .iter()
                .filter(|_| rng.chance(0.5))
                .map(|n| CString::new(*n).unwrap_or_default())
                .collect();
            let desc = format!("{chosen:?}");
            (
                desc,
                None,
                Box::new(move |h, c| unsafe {
                    let ptrs: Vec<fmi2String> = chosen.iter().map(|s| s.as_ptr()).collect();
                    (h.f.set_debug_logging)(
                        c,
                        on,
                        ptrs.len(),
                        if ptrs.is_empty() {
                            null()
                        } else {
                            ptrs.as_ptr()
                        },
                    )
                }),
            )
        }
    };
    // SAFETY (the closures above): `c` is live and every array is valid for its length.
    Planned {
        desc: format!("fmi2SetDebugLogging({on}, {desc})"),
        op: Op::SetDebugLogging,
        bad,
        success: fmi2OK,
        h: 0.0,
        setup: None,
        restore: None,
        invoked: false,
        run,
    }
}

/// A value `v` must refuse, with the reason; `None` if there is none (Booleans, unbounded
/// Integers).
pub(super) fn bad_value(v: &VariableSpec, rng: &mut Rng) -> Option<(String, Value)> {
    match v.scalar_type {
        ScalarType::Real => {
            let mut options = vec![f64::NAN, f64::INFINITY, f64::NEG_INFINITY];
            if let Some(min) = v.min {
                let x = min - min.abs().max(1.0);
                if x.is_finite() && x < min {
                    options.push(x);
                }
            }
            if let Some(max) = v.max {
                let x = max + max.abs().max(1.0);
                if x.is_finite() && x > max {
                    options.push(x);
                }
            }
            let x = *rng.pick(&options);
            Some((format!("bad Real {x}"), Value::Real(x)))
        }
        ScalarType::Integer => {
            let below = v
                .min
                .filter(|m| *m > f64::from(i32::MIN))
                .map(|m| m.ceil() as i32 - 1);
            let above = v
                .max
                .filter(|m| *m < f64::from(i32::MAX))
                .map(|m| m.floor() as i32 + 1);
            let options: Vec<i32> = below.into_iter().chain(above).collect();
            (!options.is_empty()).then(|| {
                let x = *rng.pick(&options);
                (format!("Integer {x} out of bounds"), Value::Integer(x))
            })
        }
        ScalarType::String => Some(("NULL string".into(), Value::Str(None))),
        ScalarType::Boolean => None,
    }
}

pub(super) fn plan_step<M: Fmi2Model>(rng: &mut Rng, o: &Oracle) -> Planned<M> {
    let mut h = *rng.pick(&STEPS);
    let mut t = o.time;
    let mut bad = None;
    if let Some(stop) = o.stop {
        // Keep good steps clear of the stop-time tolerance band; land exactly on it instead.
        if o.time + h > stop - 1e-6 {
            h = stop - o.time;
        }
    }
    match rng.below(12) {
        0 => {
            t += h * 0.5;
            bad = Some("wrong communication point");
        }
        1 => {
            t -= 0.1;
            bad = Some("past communication point");
        }
        2 => {
            h = 0.0;
            bad = Some("zero step");
        }
        3 => {
            h = -0.01;
            bad = Some("negative step");
        }
        4 => {
            h = *rng.pick(&[f64::NAN, f64::INFINITY, f64::NEG_INFINITY]);
            bad = Some("non-finite step");
        }
        5 if o.stop.is_some() => {
            h = o.stop.unwrap_or(0.0) - o.time + 0.5;
            bad = Some("step past the stop time");
        }
        _ => {}
    }
    if bad.is_none() && h <= 1e-6 {
        // At the stop time: no good step is left.
        bad = Some("no room before the stop time");
        h = 0.01;
    }
    if bad.is_none() && o.passes_stop(h) {
        bad = Some("step past the stop time");
    }
    Planned {
        desc: format!("fmi2DoStep({t:?}, {h:?})"),
        op: Op::DoStep,
        bad: bad.map(String::from),
        success: fmi2OK,
        h,
        setup: None,
        restore: None,
        invoked: false,
        // SAFETY: `c` is live.
        run: Box::new(move |hs, c| unsafe { (hs.f.do_step)(c, t, h, fmi2True) }),
    }
}

pub(super) fn plan_setup<M: Fmi2Model>(rng: &mut Rng) -> Planned<M> {
    let start = *rng.pick(&[0.0, 0.0, 1.0, -2.5]);
    let stop = *rng.pick(&[
        None,
        None,
        Some(start + 0.05),
        Some(start + 0.5),
        Some(start + 1.0),
    ]);
    let tol = *rng.pick(&[None, Some(1e-6)]);
    let (mut start_arg, mut stop_arg, mut tol_arg) = (start, stop, tol);
    let bad = match rng.below(8) {
        0 => {
            start_arg = f64::NAN;
            Some("NaN start")
        }
        1 => {
            stop_arg = Some(start - 1.0);
            Some("stop before start")
        }
        2 => {
            tol_arg = Some(-1.0);
            Some("negative tolerance")
        }
        _ => None,
    };
    let desc =
        format!("fmi2SetupExperiment(tol {tol_arg:?}, start {start_arg}, stop {stop_arg:?})");
    Planned {
        desc,
        op: Op::SetupExperiment,
        bad: bad.map(String::from),
        success: fmi2OK,
        h: 0.0,
        setup: Some((start_arg, stop_arg)),
        restore: None,
        invoked: false,
        // SAFETY: `c` is live.
        run: Box::new(move |hs, c| unsafe {
            (hs.f.setup_experiment)(
                c,
                tol_arg.is_some() as fmi2Boolean,
                tol_arg.unwrap_or(f64::NAN),
                start_arg,
                stop_arg.is_some() as fmi2Boolean,
                stop_arg.unwrap_or(f64::NAN),
            )
        }),
    }
}
