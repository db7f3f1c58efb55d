//! FMU states with a model that supports get/set but not serialisation (the lag test model
//! behind `FmuStateOps::CLONE`): the conformance suites on that combination, and what the
//! generic suites cannot reach: a state set after a model error (Error → the saved
//! StepComplete) and after a fatal one (refused: nothing but fmi2FreeInstance is allowed).

mod lag;

use std::ptr::null_mut;

use fmi2_export::conformance::harness::{Harness, Value};
use fmi2_export::conformance::{misuse_suite, random_sequences};
use fmi2_export::ffi::*;
use fmi2_export::{
    Experiment, Fmi2Model, FmuStateOps, InstantiateContext, ModelResult, ScalarType, ValueRef,
    VariableSpec,
};
use lag::{vr, Lag};

/// The lag model with FMU states by `Clone` (and another GUID).
#[derive(Clone)]
struct LagState(Lag);

impl Fmi2Model for LagState {
    const MODEL_IDENTIFIER: &'static str = "lag_state";
    const GUID: &'static str = "{8c4e810f-3df3-4a00-8276-176fa3c9f001}";
    const VARIABLES: &'static [VariableSpec] = Lag::VARIABLES;
    const FMU_STATE: Option<FmuStateOps<Self>> = Some(FmuStateOps::CLONE);

    fn instantiate(ctx: &InstantiateContext) -> ModelResult<Self> {
        Lag::instantiate(ctx).map(Self)
    }
    fn setup_experiment(&mut self, e: &Experiment) -> ModelResult<()> {
        self.0.setup_experiment(e)
    }
    fn enter_initialization(&mut self) -> ModelResult<()> {
        self.0.enter_initialization()
    }
    fn exit_initialization(&mut self) -> ModelResult<()> {
        self.0.exit_initialization()
    }
    fn do_step(&mut self, t: f64, h: f64) -> ModelResult<()> {
        self.0.do_step(t, h)
    }
    fn terminate(&mut self) -> ModelResult<()> {
        self.0.terminate()
    }
    fn get_real(&self, vr: ValueRef) -> ModelResult<f64> {
        self.0.get_real(vr)
    }
    fn set_real(&mut self, vr: ValueRef, value: f64) -> ModelResult<()> {
        self.0.set_real(vr, value)
    }
    fn get_integer(&self, vr: ValueRef) -> ModelResult<i32> {
        self.0.get_integer(vr)
    }
    fn set_integer(&mut self, vr: ValueRef, value: i32) -> ModelResult<()> {
        self.0.set_integer(vr, value)
    }
    fn get_boolean(&self, vr: ValueRef) -> ModelResult<bool> {
        self.0.get_boolean(vr)
    }
    fn set_boolean(&mut self, vr: ValueRef, value: bool) -> ModelResult<()> {
        self.0.set_boolean(vr, value)
    }
    fn get_string(&self, vr: ValueRef) -> ModelResult<&str> {
        self.0.get_string(vr)
    }
    fn set_string(&mut self, vr: ValueRef, value: &str) -> ModelResult<()> {
        self.0.set_string(vr, value)
    }
}

fmi2_export::export_fmi2!(LagState);

const H: f64 = 0.009999999999999998;

fn funcs() -> &'static Fmi2Functions {
    Box::leak(Box::new(fmi2_export::fmi2_functions!()))
}

#[test]
fn the_suites_pass_with_get_set_and_no_serialisation() {
    let f = funcs();
    let r = misuse_suite::<LagState>(f);
    println!("misuse suite: {r}");
    assert!(
        r.skipped
            .iter()
            .any(|s| s.starts_with("serialised FMU states")),
        "{r}"
    );
    let r = random_sequences::<LagState>(f, 3_000, 0x57A7E);
    println!("random sequences: {r}");
    assert!(r.state_calls > 1_000, "{r}");
}

fn setup(h: &Harness<LagState>) -> fmi2Component {
    let c = h.instantiate();
    // SAFETY: `c` is live.
    unsafe {
        assert_eq!(
            (h.f.setup_experiment)(c, fmi2False, 0.0, 0.0, fmi2False, 0.0),
            fmi2OK
        );
        assert_eq!((h.f.enter_initialization_mode)(c), fmi2OK);
        assert_eq!((h.f.exit_initialization_mode)(c), fmi2OK);
    }
    c
}

fn y(h: &Harness<LagState>, c: fmi2Component) -> f64 {
    let mut v = f64::NAN;
    // SAFETY: one vr, one slot.
    assert_eq!(unsafe { (h.f.get_real)(c, &vr::Y, 1, &mut v) }, fmi2OK);
    v
}

#[test]
fn a_state_set_after_a_model_error_continues_as_before_the_error() {
    let h = Harness::<LagState>::new(funcs());
    let c = setup(&h);
    let set_u = |u: f64| h.set(c, ScalarType::Real, &[vr::U], &[Value::Real(u)]);
    // SAFETY: `c` is live; `s` a state of it.
    unsafe {
        assert_eq!(set_u(1.0), fmi2OK);
        assert_eq!((h.f.do_step)(c, 0.0, H, fmi2True), fmi2OK);
        let mut s = null_mut();
        assert_eq!((h.f.get_fmu_state)(c, &mut s), fmi2OK);
        assert_eq!((h.f.do_step)(c, H, H, fmi2True), fmi2OK);
        let good = y(&h, c);

        assert_eq!((h.f.set_fmu_state)(c, s), fmi2OK);
        assert_eq!(set_u(-13.0), fmi2OK);
        assert_eq!(
            (h.f.do_step)(c, H, H, fmi2True),
            fmi2Error,
            "the model error"
        );
        assert_eq!(set_u(1.0), fmi2Error, "no set in Error");
        assert_eq!((h.f.set_fmu_state)(c, s), fmi2OK, "allowed in Error");
        assert_eq!(
            (h.f.do_step)(c, H, H, fmi2True),
            fmi2OK,
            "StepComplete again"
        );
        assert_eq!(y(&h, c).to_bits(), good.to_bits());
        let (st, t) = h.last_successful_time(c);
        assert_eq!((st, t), (fmi2OK, 2.0 * H));

        // Fatal: no state function is allowed any more (but the instance can be freed).
        assert_eq!(set_u(666.0), fmi2OK);
        assert_eq!((h.f.do_step)(c, 2.0 * H, H, fmi2True), fmi2Fatal);
        assert_eq!((h.f.set_fmu_state)(c, s), fmi2Error);
        assert_eq!((h.f.free_fmu_state)(c, &mut s), fmi2Error);
        assert!(!s.is_null());
    }
    // The state is leaked with the fatal instance (no call may free it): the importer's
    // duty ends at fmi2FreeInstance.
    h.free(c);
}

#[test]
fn serialisation_is_refused_without_a_codec() {
    let h = Harness::<LagState>::new(funcs());
    let c = setup(&h);
    // SAFETY: `c` is live, pointers valid.
    unsafe {
        let mut s = null_mut();
        assert_eq!((h.f.get_fmu_state)(c, &mut s), fmi2OK);
        let from = h.sink.len();
        let mut size = 0;
        assert_eq!((h.f.serialized_fmu_state_size)(c, s, &mut size), fmi2Error);
        if fmi2_export::conformance::capture::LogSink::supported() {
            let errors = h.errors_since(from);
            assert!(
                errors[0].message.contains("canSerializeFMUstate is false"),
                "{errors:?}"
            );
        }
        assert_eq!((h.f.free_fmu_state)(c, &mut s), fmi2OK);
    }
    h.free(c);
}
