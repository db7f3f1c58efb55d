//! The plain Rust side of the export layer: what a model implements.
//!
//! A model is a struct that implements [`Fmi2Model`]. It sees SI values and returns
//! `Result`s; it never sees a C pointer, an `fmi2Status` or the FMI state machine. The
//! export layer (see [`crate::export_fmi2!`]) owns all of that and only calls a model
//! method when the FMI 2.0 standard allows the call in the current state and the value
//! reference names a variable of the right type whose causality/variability permits it.
//!
//! Value references are per type (FMI 2.0 §2.2.7): a Real and an Integer may share a
//! number. The table [`Fmi2Model::VARIABLES`] is the single source of truth in code; the
//! hand-written `model-descriptions/<id>.xml` is checked against it by tests.

use std::path::PathBuf;

/// An FMI 2.0 value reference.
pub type ValueRef = u32;

/// Scalar type of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ScalarType {
    Real,
    Integer,
    Boolean,
    String,
}

/// FMI 2.0 causality, variability and `initial` (`None` in a [`VariableSpec`] means the
/// attribute is omitted): the one set of FMI 2.0 enumerations of the workspace, from the
/// model-description crate (plain enums with their XML spellings; no XML reading is linked in
/// for them).
pub use fmi2_description::{Causality, Initial, Variability};

/// Start value of a variable, as written in modelDescription.xml.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Start {
    None,
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(&'static str),
}

/// One row of a model's variable table.
#[derive(Debug, Clone, Copy)]
pub struct VariableSpec {
    pub name: &'static str,
    pub value_reference: ValueRef,
    pub scalar_type: ScalarType,
    pub causality: Causality,
    pub variability: Variability,
    pub initial: Option<Initial>,
    pub start: Start,
    /// Unit name declared in `<UnitDefinitions>` (Real variables only).
    pub unit: Option<&'static str>,
    /// Inclusive bounds; the layer rejects a set outside them with fmi2Error.
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub description: &'static str,
}

impl VariableSpec {
    /// A Real variable with no bounds and no unit; refine with the builder methods.
    pub const fn real(
        name: &'static str,
        value_reference: ValueRef,
        causality: Causality,
        variability: Variability,
        initial: Option<Initial>,
        start: Start,
        description: &'static str,
    ) -> Self {
        Self {
            name,
            value_reference,
            scalar_type: ScalarType::Real,
            causality,
            variability,
            initial,
            start,
            unit: None,
            min: None,
            max: None,
            description,
        }
    }

    /// A continuous Real input: causality `input`, variability `continuous`, no `initial`,
    /// start 0. An empty `unit` omits the unit attribute.
    pub const fn real_input(
        name: &'static str,
        value_reference: ValueRef,
        unit: &'static str,
        description: &'static str,
    ) -> Self {
        Self::real(
            name,
            value_reference,
            Causality::Input,
            Variability::Continuous,
            None,
            Start::Real(0.0),
            description,
        )
        .with_unit_if(unit)
    }

    /// A continuous Real output: causality `output`, variability `continuous`, initial
    /// `calculated`, no start. An empty `unit` omits the unit attribute.
    pub const fn real_output(
        name: &'static str,
        value_reference: ValueRef,
        unit: &'static str,
        description: &'static str,
    ) -> Self {
        Self::real(
            name,
            value_reference,
            Causality::Output,
            Variability::Continuous,
            Some(Initial::Calculated),
            Start::None,
            description,
        )
        .with_unit_if(unit)
    }

    /// A discrete Real output (changes only in `fmi2DoStep`): causality `output`,
    /// variability `discrete`, initial `calculated`, no start. An empty `unit` omits the
    /// unit attribute.
    pub const fn real_discrete_output(
        name: &'static str,
        value_reference: ValueRef,
        unit: &'static str,
        description: &'static str,
    ) -> Self {
        Self::real(
            name,
            value_reference,
            Causality::Output,
            Variability::Discrete,
            Some(Initial::Calculated),
            Start::None,
            description,
        )
        .with_unit_if(unit)
    }

    /// A fixed Real parameter: causality `parameter`, variability `fixed`, initial `exact`,
    /// start `start`. An empty `unit` omits the unit attribute.
    pub const fn real_parameter(
        name: &'static str,
        value_reference: ValueRef,
        start: f64,
        unit: &'static str,
        description: &'static str,
    ) -> Self {
        Self::real(
            name,
            value_reference,
            Causality::Parameter,
            Variability::Fixed,
            Some(Initial::Exact),
            Start::Real(start),
            description,
        )
        .with_unit_if(unit)
    }

    /// A fixed Integer parameter: causality `parameter`, variability `fixed`, initial
    /// `exact`, start `start`, no bounds.
    pub const fn integer_parameter(
        name: &'static str,
        value_reference: ValueRef,
        start: i32,
        description: &'static str,
    ) -> Self {
        Self::real(
            name,
            value_reference,
            Causality::Parameter,
            Variability::Fixed,
            Some(Initial::Exact),
            Start::Integer(start),
            description,
        )
        .with_type(ScalarType::Integer)
    }

    /// A fixed Boolean parameter: causality `parameter`, variability `fixed`, initial
    /// `exact`, start `start`.
    pub const fn boolean_parameter(
        name: &'static str,
        value_reference: ValueRef,
        start: bool,
        description: &'static str,
    ) -> Self {
        Self::real(
            name,
            value_reference,
            Causality::Parameter,
            Variability::Fixed,
            Some(Initial::Exact),
            Start::Boolean(start),
            description,
        )
        .with_type(ScalarType::Boolean)
    }

    /// A fixed String parameter: causality `parameter`, variability `fixed`, initial
    /// `exact`, start `start`.
    pub const fn string_parameter(
        name: &'static str,
        value_reference: ValueRef,
        start: &'static str,
        description: &'static str,
    ) -> Self {
        Self::real(
            name,
            value_reference,
            Causality::Parameter,
            Variability::Fixed,
            Some(Initial::Exact),
            Start::String(start),
            description,
        )
        .with_type(ScalarType::String)
    }

    /// `with_unit(unit)` unless `unit` is empty.
    const fn with_unit_if(self, unit: &'static str) -> Self {
        if unit.is_empty() {
            self
        } else {
            self.with_unit(unit)
        }
    }

    pub const fn with_type(mut self, scalar_type: ScalarType) -> Self {
        self.scalar_type = scalar_type;
        self
    }

    pub const fn with_unit(mut self, unit: &'static str) -> Self {
        self.unit = Some(unit);
        self
    }

    pub const fn with_min(mut self, min: f64) -> Self {
        self.min = Some(min);
        self
    }

    pub const fn with_max(mut self, max: f64) -> Self {
        self.max = Some(max);
        self
    }
}

/// An error from a model: the layer logs `message` through the importer's logger and
/// returns fmi2Error (or fmi2Fatal when `fatal` is set, after which the instance refuses
/// every call but `fmi2FreeInstance`).
#[derive(Debug, Clone, PartialEq)]
pub struct ModelError {
    pub message: String,
    pub fatal: bool,
}

impl ModelError {
    pub fn new(message: impl Into<String>) -> Self {
        Self {
            message: message.into(),
            fatal: false,
        }
    }

    pub fn fatal(message: impl Into<String>) -> Self {
        Self {
            message: message.into(),
            fatal: true,
        }
    }
}

impl std::fmt::Display for ModelError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for ModelError {}

pub type ModelResult<T> = Result<T, ModelError>;

/// What the layer knows at `fmi2Instantiate`, handed to [`Fmi2Model::instantiate`].
#[derive(Debug, Clone)]
pub struct InstantiateContext {
    pub instance_name: String,
    /// The decoded resource folder, when the importer passed a `file:` URI.
    pub resource_dir: Option<PathBuf>,
    pub logging_on: bool,
}

/// Experiment settings from `fmi2SetupExperiment`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Experiment {
    pub start_time: f64,
    pub stop_time: Option<f64>,
    pub tolerance: Option<f64>,
}

/// A model exported as an FMI 2.0 Co-Simulation FMU.
///
/// Call order guaranteed by the layer: `instantiate` → (`set_*` of parameters and inputs)
/// → `setup_experiment` → `enter_initialization` → (`set_*`, `get_*`) →
/// `exit_initialization` → loop { `set_*` inputs and tunable parameters; `do_step`;
/// `get_*` } → `terminate`. `fmi2Reset` drops the model and calls `instantiate` again.
/// Every `set_*` value is finite and inside the table's bounds; every value reference is in
/// the table with the matching type.
///
/// Details a model may rely on (see `fmi2_export::abi` and the modules it names):
/// - `setup_experiment` is called exactly once per instantiation, just before
///   `enter_initialization` (with start 0 and no stop time if the master never called
///   `fmi2SetupExperiment`);
/// - `get_*` may be called from `instantiate` on (the layer allows `fmi2Get*` in the
///   Instantiated state), so the model must hold meaningful start values from the start;
/// - `do_step(t, h)`: `t` is the layer's own time (`t0 + n·h` for constant steps), `h > 0`
///   finite, and `t + h` does not pass the stop time;
/// - an `Err` from `set_*`/`get_*` refuses the value (fmi2Error, state unchanged), except
///   a fatal one; an `Err` from any other method puts the instance in the Error state
///   (fmi2Error) or, if fatal, the Fatal state (fmi2Fatal); a panic is caught and treated
///   as fatal.
pub trait Fmi2Model: Sized + 'static {
    const MODEL_IDENTIFIER: &'static str;
    /// The GUID exactly as in modelDescription.xml, braces included.
    const GUID: &'static str;
    const VARIABLES: &'static [VariableSpec];

    /// Create the model with every variable at its start value.
    fn instantiate(ctx: &InstantiateContext) -> ModelResult<Self>;

    fn setup_experiment(&mut self, _experiment: &Experiment) -> ModelResult<()> {
        Ok(())
    }

    fn enter_initialization(&mut self) -> ModelResult<()> {
        Ok(())
    }

    /// Validate the parameters and compute the initial state and outputs.
    fn exit_initialization(&mut self) -> ModelResult<()>;

    /// Advance from `t` to `t + h` (h > 0, finite) with the inputs held at their set values.
    fn do_step(&mut self, t: f64, h: f64) -> ModelResult<()>;

    fn terminate(&mut self) -> ModelResult<()> {
        Ok(())
    }

    /// FMU-state support (`canGetAndSetFMUstate`, `canSerializeFMUstate`): `None` (the
    /// default) refuses the FMU-state functions; `Some(FmuStateOps::CLONE)` copies the
    /// model by `Clone` (see [`crate::fmu_state`]).
    const FMU_STATE: Option<crate::fmu_state::FmuStateOps<Self>> = None;

    fn get_real(&self, vr: ValueRef) -> ModelResult<f64>;
    fn set_real(&mut self, vr: ValueRef, value: f64) -> ModelResult<()>;

    fn get_integer(&self, vr: ValueRef) -> ModelResult<i32> {
        Err(ModelError::new(format!(
            "no Integer variable with value reference {vr}"
        )))
    }
    fn set_integer(&mut self, vr: ValueRef, _value: i32) -> ModelResult<()> {
        Err(ModelError::new(format!(
            "no Integer variable with value reference {vr}"
        )))
    }

    fn get_boolean(&self, vr: ValueRef) -> ModelResult<bool> {
        Err(ModelError::new(format!(
            "no Boolean variable with value reference {vr}"
        )))
    }
    fn set_boolean(&mut self, vr: ValueRef, _value: bool) -> ModelResult<()> {
        Err(ModelError::new(format!(
            "no Boolean variable with value reference {vr}"
        )))
    }

    fn get_string(&self, vr: ValueRef) -> ModelResult<&str> {
        Err(ModelError::new(format!(
            "no String variable with value reference {vr}"
        )))
    }
    fn set_string(&mut self, vr: ValueRef, _value: &str) -> ModelResult<()> {
        Err(ModelError::new(format!(
            "no String variable with value reference {vr}"
        )))
    }

    /// Free what the model keeps in statics for all its instances (e.g. a cache shared by
    /// them). Called once when the host unloads the FMU's shared library, and at process
    /// exit, after every instance has been freed (see [`crate::abi::unload`]). Statics of a
    /// shared library are never dropped: without this, a host that loads the FMU again and
    /// again would keep one copy of that memory per load. The default keeps nothing.
    fn unload() {}
}
