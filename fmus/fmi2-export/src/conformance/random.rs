//! [`random_sequences`]: random call sequences checked call by call against the
//! [`Oracle`].
//!
//! Each sequence instantiates (sometimes first with bad arguments, which must give NULL),
//! makes up to 60 random calls, and frees the instance. A call is a random function with
//! random valid or invalid arguments: value references known, unknown or of another type;
//! values at the start value, perturbed inputs inside the bounds, NaN, ±inf or out of
//! bounds; communication points right or wrong; step sizes good, zero, negative, NaN, or
//! past the stop time; status kinds valid or not; null pointers. The oracle predicts the
//! status and the next phase; the first difference panics with the seed, the sequence
//! number and the call history, so a failure can be replayed.

use super::capture::LogSink;
use super::harness::{start_value, Harness, Value};
use super::oracle::{may_set, time_close, Op, Oracle};
use super::rng::Rng;
use super::Report;
use crate::ffi::*;
use crate::model::{Causality, Fmi2Model, ScalarType, ValueRef, VariableSpec};

const TYPES: [ScalarType; 4] = [
    ScalarType::Real,
    ScalarType::Integer,
    ScalarType::Boolean,
    ScalarType::String,
];
pub(super) const STEPS: [f64; 4] = [0.01, 0.009999999999999998, 1e-3, 0.05];

/// How a planned call is executed.
pub(super) type Run<M> = Box<dyn FnOnce(&Harness<M>, fmi2Component) -> fmi2Status>;

/// One generated call with what the oracle predicts for it.
pub(super) struct Planned<M: Fmi2Model> {
    pub desc: String,
    pub op: Op,
    /// `None`: the arguments are fine; `Some(why)`: they are bad (→ fmi2Error).
    pub bad: Option<String>,
    /// Status when allowed and the arguments are fine (fmi2OK or fmi2Discard).
    pub success: fmi2Status,
    /// Step size, for DoStep.
    pub h: f64,
    /// (start, stop), for SetupExperiment.
    pub setup: Option<(f64, Option<f64>)>,
    pub run: Run<M>,
}

/// Run `n` random sequences from `seed` against model `M` exported as `funcs`.
pub fn random_sequences<M: Fmi2Model>(funcs: &Fmi2Functions, n: usize, seed: u64) -> Report {
    let h = Harness::<M>::new(funcs);
    let mut rng = Rng::new(seed);
    let mut report = Report::default();
    for seq in 0..n {
        h.sink.clear();
        let mut history: Vec<String> = Vec::new();
        if rng.chance(0.1) {
            bad_instantiate(&h, &mut rng, &mut report, seed, seq);
        }
        let c = h.instantiate();
        let mut oracle = Oracle::new();
        let len = 1 + rng.below(60);
        for _ in 0..len {
            let plan = plan_call(&h, &mut rng, &oracle);
            let allowed = plan.op.allowed_in(oracle.phase);
            let want = if !allowed
                || plan.bad.is_some()
                || plan
                    .op
                    .never_succeeds(crate::fmu_state::can_get_and_set::<M>())
            {
                fmi2Error
            } else {
                plan.success
            };
            history.push(format!(
                "{} [phase {:?}, expect {want}]",
                plan.desc, oracle.phase
            ));
            let from = h.sink.len();
            let got = (plan.run)(&h, c);
            report.calls += 1;
            report.statuses[got.clamp(0, 5) as usize] += 1;
            if got != want {
                let tail: Vec<&String> = history.iter().rev().take(12).collect();
                let log: Vec<String> = h.sink.since(from).into_iter().map(|r| r.message).collect();
                panic!(
                    "conformance (random, seed {seed}, sequence {seq}): {} returned {got}, the \
                     oracle expects {want} (bad arguments: {:?}); log of the call: {log:#?}; \
                     last calls, newest first: {tail:#?}",
                    plan.desc, plan.bad
                );
            }
            if got == fmi2Error && LogSink::supported() {
                report.checks += 1;
                assert!(
                    !h.errors_since(from).is_empty(),
                    "conformance (random, seed {seed}, sequence {seq}): {} returned fmi2Error without a log line",
                    plan.desc
                );
            }
            if got == fmi2OK || got == fmi2Discard {
                if let Some(exp) = plan.setup {
                    oracle.pending = Some(exp);
                }
                oracle.on_success(plan.op, plan.h);
            }
            if plan.op == Op::GetRealStatus && got == fmi2OK {
                check_time(&h, c, &oracle, seed, seq);
            }
            report.checks += 1;
        }
        h.free(c);
        report.sequences += 1;
    }
    report
}

fn check_time<M: Fmi2Model>(h: &Harness<M>, c: fmi2Component, o: &Oracle, seed: u64, seq: usize) {
    let (_, t) = h.last_successful_time(c);
    assert!(
        time_close(t, o.time),
        "conformance (random, seed {seed}, sequence {seq}): fmi2LastSuccessfulTime = {t}, oracle {}",
        o.time
    );
}

fn bad_instantiate<M: Fmi2Model>(
    h: &Harness<M>,
    rng: &mut Rng,
    report: &mut Report,
    seed: u64,
    seq: usize,
) {
    let wrong_guid = std::ffi::CString::new(format!("{}x", M::GUID)).unwrap_or_default();
    let (what, c) = match rng.below(4) {
        0 => (
            "wrong GUID",
            h.instantiate_with(
                Some(&h.name),
                fmi2CoSimulation,
                Some(&wrong_guid),
                None,
                h.callbacks(),
            ),
        ),
        1 => (
            "fmuType ModelExchange",
            h.instantiate_with(
                Some(&h.name),
                fmi2ModelExchange,
                Some(&h.guid),
                None,
                h.callbacks(),
            ),
        ),
        2 => (
            "null name",
            h.instantiate_with(None, fmi2CoSimulation, Some(&h.guid), None, h.callbacks()),
        ),
        _ => (
            "null callbacks",
            h.instantiate_with(
                Some(&h.name),
                fmi2CoSimulation,
                Some(&h.guid),
                None,
                std::ptr::null(),
            ),
        ),
    };
    report.calls += 1;
    report.checks += 1;
    assert!(c.is_null(), "conformance (random, seed {seed}, sequence {seq}): fmi2Instantiate with {what} returned an instance");
}

fn plan_call<M: Fmi2Model>(h: &Harness<M>, rng: &mut Rng, o: &Oracle) -> Planned<M> {
    // Bias towards the calls that move a simulation forward.
    let op = match rng.below(10) {
        0 | 1 => Op::DoStep,
        2 => *rng.pick(&[
            Op::SetupExperiment,
            Op::EnterInitializationMode,
            Op::ExitInitializationMode,
        ]),
        3 => *rng.pick(&[Op::SetReal, Op::SetInteger, Op::SetBoolean, Op::SetString]),
        4 => *rng.pick(&[Op::GetReal, Op::GetInteger, Op::GetBoolean, Op::GetString]),
        5 if rng.chance(0.3) => *rng.pick(&[Op::Terminate, Op::Reset]),
        _ => *rng.pick(&Op::ALL),
    };
    match op {
        Op::DoStep => super::random_calls::plan_step(rng, o),
        Op::SetupExperiment => super::random_calls::plan_setup(rng),
        Op::SetReal | Op::SetInteger | Op::SetBoolean | Op::SetString => plan_set(h, rng, o, op),
        Op::GetReal | Op::GetInteger | Op::GetBoolean | Op::GetString => plan_get(h, rng, op),
        Op::GetStatus
        | Op::GetRealStatus
        | Op::GetIntegerStatus
        | Op::GetBooleanStatus
        | Op::GetStringStatus => super::random_calls::plan_status(rng, op),
        Op::SetDebugLogging => super::random_calls::plan_logging(rng),
        _ => {
            let time = o.time;
            let run: Run<M> = Box::new(move |h, c| h.invoke(c, op, time));
            Planned {
                desc: format!("{op:?}"),
                op,
                bad: None,
                success: fmi2OK,
                h: 0.0,
                setup: None,
                run,
            }
        }
    }
}

/// A valid value for `v`: the start value, or for inputs a perturbation inside the bounds.
fn good_value(v: &VariableSpec, rng: &mut Rng) -> Value {
    let base = start_value(v);
    if v.causality != Causality::Input || rng.chance(0.4) {
        return base;
    }
    let clamp = |x: f64| {
        v.max.map_or(v.min.map_or(x, |m| x.max(m)), |m| {
            v.min.map_or(x, |n| x.max(n)).min(m)
        })
    };
    match base {
        Value::Real(x) => Value::Real(clamp(x + (rng.unit() - 0.5) * 0.2 * x.abs().max(1.0))),
        Value::Integer(i) => Value::Integer(clamp(f64::from(i) + rng.below(3) as f64 - 1.0) as i32),
        Value::Boolean(_) => Value::Boolean(rng.below(2) as fmi2Boolean),
        s => s,
    }
}

fn plan_set<M: Fmi2Model>(h: &Harness<M>, rng: &mut Rng, o: &Oracle, op: Op) -> Planned<M> {
    let ty = TYPES[[Op::SetReal, Op::SetInteger, Op::SetBoolean, Op::SetString]
        .iter()
        .position(|x| *x == op)
        .unwrap_or(0)];
    let rows: Vec<&VariableSpec> = h.vars().iter().filter(|v| v.scalar_type == ty).collect();
    let n = rng.below(4);
    let (mut vrs, mut vals, mut bad): (Vec<ValueRef>, Vec<Value>, Option<String>) =
        (vec![], vec![], None);
    for _ in 0..n {
        if rows.is_empty() || rng.chance(0.1) {
            vrs.push(if rng.chance(0.5) {
                h.unknown_vr()
            } else {
                h.wrong_type_vr(ty).unwrap_or(u32::MAX)
            });
            vals.push(start_value_of(ty));
            bad = Some("unknown vr".into());
            continue;
        }
        let v = *rng.pick(&rows);
        vrs.push(v.value_reference);
        if !may_set(v, o.phase) {
            bad = Some(format!("'{}' not settable in {:?}", v.name, o.phase));
        }
        let value = match super::random_calls::bad_value(v, rng) {
            Some((why, x)) if rng.chance(0.15) => {
                bad = Some(why);
                x
            }
            _ => good_value(v, rng),
        };
        vals.push(value);
    }
    let desc = format!("fmi2Set{ty:?}({vrs:?}, {vals:?})");
    let run: Run<M> = Box::new(move |h, c| h.set(c, ty, &vrs, &vals));
    Planned {
        desc,
        op,
        bad,
        success: fmi2OK,
        h: 0.0,
        setup: None,
        run,
    }
}

fn start_value_of(ty: ScalarType) -> Value {
    match ty {
        ScalarType::Real => Value::Real(0.0),
        ScalarType::Integer => Value::Integer(0),
        ScalarType::Boolean => Value::Boolean(0),
        ScalarType::String => Value::Str(Some(Default::default())),
    }
}

fn plan_get<M: Fmi2Model>(h: &Harness<M>, rng: &mut Rng, op: Op) -> Planned<M> {
    let ty = TYPES[[Op::GetReal, Op::GetInteger, Op::GetBoolean, Op::GetString]
        .iter()
        .position(|x| *x == op)
        .unwrap_or(0)];
    let rows: Vec<ValueRef> = h
        .vars()
        .iter()
        .filter(|v| v.scalar_type == ty)
        .map(|v| v.value_reference)
        .collect();
    let mut vrs: Vec<ValueRef> = (0..rng.below(5))
        .filter(|_| !rows.is_empty())
        .map(|_| *rng.pick(&rows))
        .collect();
    let mut bad = None;
    if rng.chance(0.1) {
        vrs.push(h.unknown_vr());
        bad = Some("unknown vr".to_string());
    }
    let desc = format!("fmi2Get{ty:?}({vrs:?})");
    Planned {
        desc,
        op,
        bad,
        success: fmi2OK,
        h: 0.0,
        setup: None,
        run: Box::new(move |h, c| h.get(c, ty, &vrs)),
    }
}
