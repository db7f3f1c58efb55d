//! FMU-state checks of [`super::misuse_suite`] (models with `canGetAndSetFMUstate`):
//!
//! - rollback: a state taken at t_k, n steps with varying inputs recorded (every Real
//!   variable, bit for bit, and `fmi2LastSuccessfulTime`), the state set, the same inputs
//!   again → the same bits; the state stays valid (set twice), a state overwritten in
//!   place holds the new point, a state restores the state machine (set after
//!   `fmi2Terminate`, the instance steps again; a state of Instantiated brings back
//!   initialization);
//! - misuse: NULL pointers, garbage, a misaligned pointer, a freed state's header, a state
//!   of another FMU type (a forged header), a state of another instance → fmi2Error with
//!   a log line, and the instance keeps working.

use std::ptr::null_mut;

use super::harness::Value;
use super::misuse::Checker;
use super::oracle::Phase;
use crate::ffi::*;
use crate::fmu_state::{can_get_and_set, forged_header, Forged};
use crate::model::{Causality, Fmi2Model, ScalarType, ValueRef, Variability};

/// Step size of the rollback runs.
pub(super) const H: f64 = 0.009999999999999998;

/// The Real inputs (continuous or discrete) of `M`, to drive the runs.
pub(super) fn real_inputs<M: Fmi2Model>() -> Vec<&'static crate::model::VariableSpec> {
    M::VARIABLES
        .iter()
        .filter(|v| {
            v.causality == Causality::Input
                && v.scalar_type == ScalarType::Real
                && v.variability != Variability::Constant
        })
        .collect()
}

/// Input `v` at step `k`: the start value moved by up to ±10 % of `max(1, |start|)`,
/// clamped to the bounds (deterministic, different for every input and step).
pub(super) fn input_at(v: &crate::model::VariableSpec, k: usize) -> f64 {
    let x0 = match super::harness::start_value(v) {
        Value::Real(x) => x,
        _ => 0.0,
    };
    let phase = f64::from(v.value_reference) * 0.7 + k as f64 * 0.9;
    let x = x0 + 0.1 * x0.abs().max(1.0) * phase.sin();
    let x = v.min.map_or(x, |m| x.max(m));
    v.max.map_or(x, |m| x.min(m))
}

/// Every Real variable's bits after each of `n` steps from step index `k0`, with the
/// inputs of [`input_at`]; plus the last successful time at the end.
pub(super) fn run_steps<M: Fmi2Model>(
    ck: &mut Checker<M>,
    c: fmi2Component,
    k0: usize,
    n: usize,
    ctx: &str,
) -> (Vec<Vec<u64>>, u64) {
    let (h, f) = (ck.h, ck.h.f);
    let inputs = real_inputs::<M>();
    let reals: Vec<ValueRef> = M::VARIABLES
        .iter()
        .filter(|v| v.scalar_type == ScalarType::Real)
        .map(|v| v.value_reference)
        .collect();
    let mut out = Vec::with_capacity(n);
    for k in k0..k0 + n {
        let vrs: Vec<ValueRef> = inputs.iter().map(|v| v.value_reference).collect();
        let vals: Vec<Value> = inputs.iter().map(|v| Value::Real(input_at(v, k))).collect();
        let s = h.set(c, ScalarType::Real, &vrs, &vals);
        ck.ok(&format!("set the inputs of step {k} {ctx}"), s);
        // SAFETY: `c` is live.
        let s = unsafe { (f.do_step)(c, k as f64 * H, H, fmi2False) };
        ck.ok(&format!("fmi2DoStep #{k} {ctx}"), s);
        let mut v = vec![0.0; reals.len()];
        // SAFETY: arrays of equal length.
        let s = unsafe { (f.get_real)(c, reals.as_ptr(), reals.len(), v.as_mut_ptr()) };
        ck.ok(&format!("get every Real after step {k} {ctx}"), s);
        out.push(v.iter().map(|x| x.to_bits()).collect());
    }
    let (s, t) = h.last_successful_time(c);
    ck.ok(&format!("fmi2GetRealStatus {ctx}"), s);
    (out, t.to_bits())
}

/// Expect two recordings to agree bit for bit.
pub(super) fn same<M: Fmi2Model>(
    ck: &mut Checker<M>,
    a: &(Vec<Vec<u64>>, u64),
    b: &(Vec<Vec<u64>>, u64),
    what: &str,
) {
    ck.report.checks += 1;
    if a == b {
        return;
    }
    let reals: Vec<&str> = M::VARIABLES
        .iter()
        .filter(|v| v.scalar_type == ScalarType::Real)
        .map(|v| v.name)
        .collect();
    let first = a.0.iter().zip(&b.0).enumerate().find_map(|(k, (x, y))| {
        x.iter().zip(y).position(|(p, q)| p != q).map(|i| {
            format!(
                "step {k}, '{}': {} vs {}",
                reals[i],
                f64::from_bits(x[i]),
                f64::from_bits(y[i])
            )
        })
    });
    panic!(
        "conformance: {what}: the runs differ ({}); last successful time {} vs {}",
        first.unwrap_or_else(|| "in length".into()),
        f64::from_bits(a.1),
        f64::from_bits(b.1)
    );
}

/// `fmi2GetFMUstate` into `s` (NULL: a new state).
pub(super) fn get_state<M: Fmi2Model>(
    ck: &mut Checker<M>,
    c: fmi2Component,
    s: &mut fmi2FMUstate,
    what: &str,
) {
    // SAFETY: `c` is live, `s` a valid out pointer.
    let st = unsafe { (ck.h.f.get_fmu_state)(c, s) };
    ck.ok(what, st);
    ck.report.checks += 1;
    assert!(
        !s.is_null(),
        "conformance: {what} returned OK and a NULL state"
    );
}

pub(super) fn set_state<M: Fmi2Model>(
    ck: &mut Checker<M>,
    c: fmi2Component,
    s: fmi2FMUstate,
    what: &str,
) {
    // SAFETY: `c` is live, `s` a state of it.
    let st = unsafe { (ck.h.f.set_fmu_state)(c, s) };
    ck.ok(what, st);
}

pub(super) fn free_state<M: Fmi2Model>(
    ck: &mut Checker<M>,
    c: fmi2Component,
    s: &mut fmi2FMUstate,
    what: &str,
) {
    // SAFETY: `c` is live, `s` a state of it or NULL.
    let st = unsafe { (ck.h.f.free_fmu_state)(c, s) };
    ck.ok(what, st);
    ck.report.checks += 1;
    assert!(s.is_null(), "conformance: {what} left *FMUstate non-NULL");
}

/// All FMU-state checks; skipped for a model without `canGetAndSetFMUstate`.
pub(super) fn fmu_states<M: Fmi2Model>(ck: &mut Checker<M>) {
    if !can_get_and_set::<M>() {
        ck.report
            .skipped
            .push("FMU states (the model declares no support)".into());
        return;
    }
    rollback(ck);
    machine_state(ck);
    misuse(ck);
}

fn rollback<M: Fmi2Model>(ck: &mut Checker<M>) {
    let c = ck.instance_in(Phase::StepComplete, 0.0, None);
    run_steps(ck, c, 0, 3, "before the state");
    let mut s = null_mut();
    get_state(ck, c, &mut s, "fmi2GetFMUstate at t_3");
    let first = run_steps(ck, c, 3, 6, "after the state");
    set_state(ck, c, s, "fmi2SetFMUstate to t_3");
    let again = run_steps(ck, c, 3, 6, "after rolling back");
    same(ck, &first, &again, "rollback to t_3");
    set_state(ck, c, s, "fmi2SetFMUstate to t_3, a second time");
    let third = run_steps(ck, c, 3, 6, "after rolling back again");
    same(ck, &first, &third, "second rollback to t_3");
    // Overwrite in place at t_9; continue, roll back, continue again.
    get_state(
        ck,
        c,
        &mut s,
        "fmi2GetFMUstate into the existing state at t_9",
    );
    let on = run_steps(ck, c, 9, 4, "after the overwritten state");
    set_state(ck, c, s, "fmi2SetFMUstate to t_9");
    let back = run_steps(ck, c, 9, 4, "after rolling back to t_9");
    same(ck, &on, &back, "rollback to a state overwritten in place");
    free_state(ck, c, &mut s, "fmi2FreeFMUstate");
    ck.h.free(c);
}

fn machine_state<M: Fmi2Model>(ck: &mut Checker<M>) {
    let f = ck.h.f;
    // A state of StepComplete set in Terminated: stepping works again.
    let c = ck.instance_in(Phase::StepComplete, 0.0, None);
    run_steps(ck, c, 0, 2, "before the state");
    let mut s = null_mut();
    get_state(ck, c, &mut s, "fmi2GetFMUstate at t_2");
    let first = run_steps(ck, c, 2, 3, "after the state");
    // SAFETY: `c` is live.
    ck.ok("fmi2Terminate", unsafe { (f.terminate)(c) });
    ck.error("fmi2DoStep in Terminated", || unsafe {
        (f.do_step)(c, 5.0 * H, H, fmi2False)
    });
    set_state(ck, c, s, "fmi2SetFMUstate (StepComplete) in Terminated");
    let again = run_steps(
        ck,
        c,
        2,
        3,
        "after setting a StepComplete state in Terminated",
    );
    same(ck, &first, &again, "state set after fmi2Terminate");
    free_state(ck, c, &mut s, "fmi2FreeFMUstate");
    ck.h.free(c);

    // A state of Instantiated: initialization again, then the same run.
    let c = ck.h.instantiate();
    let mut s0 = null_mut();
    get_state(ck, c, &mut s0, "fmi2GetFMUstate in Instantiated");
    let init = |ck: &mut Checker<M>, what: &str| {
        // SAFETY: `c` is live.
        unsafe {
            ck.ok(
                &format!("fmi2SetupExperiment {what}"),
                (f.setup_experiment)(c, fmi2False, 0.0, 0.0, fmi2False, 0.0),
            );
            ck.ok(
                &format!("fmi2EnterInitializationMode {what}"),
                (f.enter_initialization_mode)(c),
            );
            ck.ok(
                &format!("fmi2ExitInitializationMode {what}"),
                (f.exit_initialization_mode)(c),
            );
        }
    };
    init(ck, "(first run)");
    let first = run_steps(ck, c, 0, 4, "in the first run");
    set_state(ck, c, s0, "fmi2SetFMUstate (Instantiated) in StepComplete");
    ck.error(
        "fmi2DoStep after setting a state of Instantiated",
        || unsafe { (f.do_step)(c, 0.0, H, fmi2False) },
    );
    init(ck, "(after setting a state of Instantiated)");
    let again = run_steps(ck, c, 0, 4, "in the second run");
    same(ck, &first, &again, "state of Instantiated");
    free_state(ck, c, &mut s0, "fmi2FreeFMUstate");
    ck.h.free(c);
}

fn misuse<M: Fmi2Model>(ck: &mut Checker<M>) {
    let f = ck.h.f;
    let c = ck.instance_in(Phase::StepComplete, 0.0, None);
    let other = ck.instance_in(Phase::StepComplete, 0.0, None);
    // SAFETY (every call below): `c` and `other` are live; the state pointers are NULL,
    // states of `c`/`other`, or aligned buffers at least as long as a state header.
    unsafe {
        ck.error("fmi2GetFMUstate(c, NULL)", || {
            (f.get_fmu_state)(c, null_mut())
        });
        ck.error("fmi2SetFMUstate(c, NULL)", || {
            (f.set_fmu_state)(c, null_mut())
        });
        ck.error("fmi2FreeFMUstate(c, NULL)", || {
            (f.free_fmu_state)(c, null_mut())
        });
        let mut none: fmi2FMUstate = null_mut();
        ck.ok(
            "fmi2FreeFMUstate(c, &NULL)",
            (f.free_fmu_state)(c, &mut none),
        );
        ck.report.checks += 1;
        assert!(none.is_null(), "fmi2FreeFMUstate(&NULL) wrote a pointer");
        // No instance, so no logger to tell.
        let st = (f.get_fmu_state)(null_mut(), &mut none);
        ck.status("fmi2GetFMUstate(NULL component)", st, fmi2Error);
        let mut garbage = [0x5a5a_5a5a_5a5a_5a5a_u64; 16];
        let g = garbage.as_mut_ptr().cast::<std::ffi::c_void>();
        let mut gp = g;
        ck.error("fmi2SetFMUstate(garbage)", || (f.set_fmu_state)(c, g));
        ck.error("fmi2GetFMUstate(into garbage)", || {
            (f.get_fmu_state)(c, &mut gp)
        });
        ck.error("fmi2FreeFMUstate(garbage)", || {
            (f.free_fmu_state)(c, &mut gp)
        });
        let misaligned = garbage.as_mut_ptr().cast::<u8>().add(1).cast();
        ck.error("fmi2SetFMUstate(misaligned)", || {
            (f.set_fmu_state)(c, misaligned)
        });
        for (kind, what) in [
            (Forged::Freed, "a freed state"),
            (Forged::OtherFmu, "a state of another FMU"),
        ] {
            let mut buf = forged_header::<M>(kind);
            let p = buf.as_mut_ptr().cast::<std::ffi::c_void>();
            let mut pp = p;
            ck.error(&format!("fmi2SetFMUstate({what})"), || {
                (f.set_fmu_state)(c, p)
            });
            ck.error(&format!("fmi2FreeFMUstate({what})"), || {
                (f.free_fmu_state)(c, &mut pp)
            });
            ck.report.checks += 1;
            assert_eq!(pp, p, "a refused fmi2FreeFMUstate changed *FMUstate");
        }
        // A state of another instance of the same FMU.
        let mut s_other = null_mut();
        get_state(
            ck,
            other,
            &mut s_other,
            "fmi2GetFMUstate of the other instance",
        );
        let mut pp = s_other;
        ck.error("fmi2SetFMUstate(a state of another instance)", || {
            (f.set_fmu_state)(c, s_other)
        });
        ck.error("fmi2GetFMUstate(into a state of another instance)", || {
            (f.get_fmu_state)(c, &mut pp)
        });
        ck.error("fmi2FreeFMUstate(a state of another instance)", || {
            (f.free_fmu_state)(c, &mut pp)
        });
        free_state(ck, other, &mut s_other, "fmi2FreeFMUstate by its owner");
    }
    // After the refusals both instances still step.
    run_steps(ck, c, 0, 2, "after refused FMU-state calls");
    run_steps(ck, other, 0, 2, "of the other instance");
    ck.h.free(other);
    ck.h.free(c);
}
