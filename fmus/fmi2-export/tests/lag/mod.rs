//! The test model: a first-order lag `T·y' = K·u − y`, stepped with its exact discrete
//! solution `y(t+h) = K·u + (y(t) − K·u)·exp(−h/T)` (input held over the step).
//!
//! It has one variable of every kind the layer distinguishes, and three trap doors in
//! `do_step`: `u = 13` panics, `u = −13` returns a model error (with `%` in the message),
//! `u = 666` returns a fatal model error. Two instance names trap `instantiate`:
//! `"panic-at-instantiate"` panics, `"fail-at-instantiate"` returns an error.

use fmi2_export::{
    Causality as C, Fmi2Model, Initial, InstantiateContext, ModelError, ModelResult,
    ScalarType as Ty, Start, ValueRef, Variability as V, VariableSpec,
};

pub mod vr {
    pub const TIME: u32 = 0;
    pub const U: u32 = 1;
    pub const Y: u32 = 2;
    pub const T: u32 = 3;
    pub const K: u32 = 4;
    pub const Y0: u32 = 5;
    pub const GAIN2: u32 = 6;
    pub const DY: u32 = 7;
    pub const PI: u32 = 8;
    pub const STEPS: u32 = 1; // Integer
    pub const MODE: u32 = 2; // Integer
    pub const HOLD: u32 = 1; // Boolean
    pub const POSITIVE: u32 = 2; // Boolean
    pub const LABEL: u32 = 1; // String
    pub const RESOURCES: u32 = 2; // String
    pub const TAG: u32 = 3; // String
}

pub const MODEL_ERROR_TEXT: &str = "u = -13 is 100% bad: %s %n %d";

const fn real(
    name: &'static str,
    vr: ValueRef,
    c: C,
    v: V,
    i: Option<Initial>,
    s: Start,
) -> VariableSpec {
    VariableSpec::real(name, vr, c, v, i, s, "")
}

static VARIABLES: [VariableSpec; 16] = [
    real(
        "time",
        vr::TIME,
        C::Independent,
        V::Continuous,
        None,
        Start::None,
    ),
    real("u", vr::U, C::Input, V::Continuous, None, Start::Real(0.0))
        .with_min(-1000.0)
        .with_max(1000.0),
    real(
        "y",
        vr::Y,
        C::Output,
        V::Continuous,
        Some(Initial::Calculated),
        Start::None,
    ),
    real(
        "T",
        vr::T,
        C::Parameter,
        V::Tunable,
        Some(Initial::Exact),
        Start::Real(0.5),
    )
    .with_min(1e-6)
    .with_unit("s"),
    real(
        "K",
        vr::K,
        C::Parameter,
        V::Fixed,
        Some(Initial::Exact),
        Start::Real(2.0),
    ),
    real(
        "y0",
        vr::Y0,
        C::Parameter,
        V::Fixed,
        Some(Initial::Exact),
        Start::Real(0.0),
    ),
    real(
        "gain2",
        vr::GAIN2,
        C::CalculatedParameter,
        V::Fixed,
        Some(Initial::Calculated),
        Start::None,
    ),
    real(
        "dy",
        vr::DY,
        C::Local,
        V::Continuous,
        Some(Initial::Calculated),
        Start::None,
    ),
    real(
        "pi",
        vr::PI,
        C::Local,
        V::Constant,
        Some(Initial::Exact),
        Start::Real(std::f64::consts::PI),
    ),
    real(
        "steps",
        vr::STEPS,
        C::Output,
        V::Discrete,
        Some(Initial::Calculated),
        Start::None,
    )
    .with_type(Ty::Integer),
    real(
        "mode",
        vr::MODE,
        C::Parameter,
        V::Fixed,
        Some(Initial::Exact),
        Start::Integer(1),
    )
    .with_type(Ty::Integer)
    .with_min(1.0)
    .with_max(3.0),
    real(
        "hold",
        vr::HOLD,
        C::Input,
        V::Discrete,
        None,
        Start::Boolean(false),
    )
    .with_type(Ty::Boolean),
    real(
        "positive",
        vr::POSITIVE,
        C::Output,
        V::Discrete,
        Some(Initial::Calculated),
        Start::None,
    )
    .with_type(Ty::Boolean),
    real(
        "label",
        vr::LABEL,
        C::Parameter,
        V::Fixed,
        Some(Initial::Exact),
        Start::String("lag"),
    )
    .with_type(Ty::String),
    real(
        "resources",
        vr::RESOURCES,
        C::Output,
        V::Discrete,
        Some(Initial::Calculated),
        Start::None,
    )
    .with_type(Ty::String),
    real(
        "tag",
        vr::TAG,
        C::Input,
        V::Discrete,
        None,
        Start::String(""),
    )
    .with_type(Ty::String),
];

#[allow(non_snake_case)]
#[derive(Clone)]
pub struct Lag {
    t: f64,
    u: f64,
    y: f64,
    T: f64,
    K: f64,
    y0: f64,
    dy: f64,
    steps: i32,
    mode: i32,
    hold: bool,
    label: String,
    resources: String,
    tag: String,
}

fn unknown(what: &str, vr: ValueRef) -> ModelError {
    ModelError::new(format!("lag: no {what} variable {vr}"))
}

impl Fmi2Model for Lag {
    const MODEL_IDENTIFIER: &'static str = "lag";
    const GUID: &'static str = "{8c4e810f-3df3-4a00-8276-176fa3c9f000}";
    const VARIABLES: &'static [VariableSpec] = &VARIABLES;

    fn instantiate(ctx: &InstantiateContext) -> ModelResult<Self> {
        match ctx.instance_name.as_str() {
            "panic-at-instantiate" => panic!("lag: asked to panic in instantiate"),
            "fail-at-instantiate" => return Err(ModelError::new("lag: asked to fail")),
            _ => {}
        }
        Ok(Self {
            t: 0.0,
            u: 0.0,
            y: 0.0,
            T: 0.5,
            K: 2.0,
            y0: 0.0,
            dy: 0.0,
            steps: 0,
            mode: 1,
            hold: false,
            label: "lag".into(),
            resources: ctx
                .resource_dir
                .as_ref()
                .map(|p| p.display().to_string())
                .unwrap_or_default(),
            tag: String::new(),
        })
    }

    fn setup_experiment(&mut self, e: &fmi2_export::Experiment) -> ModelResult<()> {
        self.t = e.start_time;
        Ok(())
    }

    fn exit_initialization(&mut self) -> ModelResult<()> {
        self.y = self.y0;
        self.dy = (self.K * self.u - self.y) / self.T;
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64) -> ModelResult<()> {
        if self.u == 13.0 {
            panic!("lag: u = 13 is unlucky");
        }
        if self.u == -13.0 {
            return Err(ModelError::new(MODEL_ERROR_TEXT));
        }
        if self.u == 666.0 {
            return Err(ModelError::fatal("lag: u = 666, giving up"));
        }
        if !self.hold {
            let target = self.K * self.u;
            self.y = target + (self.y - target) * (-h / self.T).exp();
        }
        self.dy = (self.K * self.u - self.y) / self.T;
        self.t = t + h;
        self.steps += 1;
        Ok(())
    }

    fn get_real(&self, vr: ValueRef) -> ModelResult<f64> {
        Ok(match vr {
            vr::TIME => self.t,
            vr::U => self.u,
            vr::Y => self.y,
            vr::T => self.T,
            vr::K => self.K,
            vr::Y0 => self.y0,
            vr::GAIN2 => 2.0 * self.K,
            vr::DY => self.dy,
            vr::PI => std::f64::consts::PI,
            _ => return Err(unknown("Real", vr)),
        })
    }

    fn set_real(&mut self, vr: ValueRef, value: f64) -> ModelResult<()> {
        match vr {
            vr::U => self.u = value,
            vr::T => self.T = value,
            vr::K => self.K = value,
            vr::Y0 => self.y0 = value,
            _ => return Err(unknown("settable Real", vr)),
        }
        Ok(())
    }

    fn get_integer(&self, vr: ValueRef) -> ModelResult<i32> {
        match vr {
            vr::STEPS => Ok(self.steps),
            vr::MODE => Ok(self.mode),
            _ => Err(unknown("Integer", vr)),
        }
    }

    fn set_integer(&mut self, vr: ValueRef, value: i32) -> ModelResult<()> {
        match vr {
            vr::MODE => self.mode = value,
            _ => return Err(unknown("settable Integer", vr)),
        }
        Ok(())
    }

    fn get_boolean(&self, vr: ValueRef) -> ModelResult<bool> {
        match vr {
            vr::HOLD => Ok(self.hold),
            vr::POSITIVE => Ok(self.y > 0.0),
            _ => Err(unknown("Boolean", vr)),
        }
    }

    fn set_boolean(&mut self, vr: ValueRef, value: bool) -> ModelResult<()> {
        match vr {
            vr::HOLD => self.hold = value,
            _ => return Err(unknown("settable Boolean", vr)),
        }
        Ok(())
    }

    fn get_string(&self, vr: ValueRef) -> ModelResult<&str> {
        match vr {
            vr::LABEL => Ok(&self.label),
            vr::RESOURCES => Ok(&self.resources),
            vr::TAG => Ok(&self.tag),
            _ => Err(unknown("String", vr)),
        }
    }

    fn set_string(&mut self, vr: ValueRef, value: &str) -> ModelResult<()> {
        match vr {
            vr::LABEL => self.label = value.into(),
            vr::TAG => self.tag = value.into(),
            _ => return Err(unknown("settable String", vr)),
        }
        Ok(())
    }
}
