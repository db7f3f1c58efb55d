//! The slave interface (libcosim: "slave"): what the co-simulation algorithms
//! ([`crate::algorithm`]) call on one instance. The FMU-backed [`Instance`] implements it by
//! the fmi2 functions of the same names; a test or another master can implement it in-process
//! (a mock slave, a model written in Rust) and run it in the same [`crate::algorithm::Execution`]
//! as FMUs ([`crate::algorithm::Execution::with_slaves`]).
//!
//! A slave describes itself by an FMI 2.0 [`ModelDescription`]: its variables (names, value
//! references, causality, variability, `min`/`max`), the direct feedthrough of its outputs
//! (ModelStructure `<Outputs>`, for the Gauss–Seidel order and the algebraic-loop check) and
//! its co-simulation capabilities ([`Capabilities`]). Values are read and written by value
//! reference, in batches; the call order is that of FMI 2.0 Co-Simulation (see
//! [`crate::import`]). A failed call is an [`FmuError`] (instance, function, status, the
//! slave's last message).
//!
//! # State
//! The iterated exchange ([`crate::algorithm::Algorithm::IteratedGaussSeidel`]) repeats a
//! step from the same communication point: it saves a slave's state before the step
//! ([`Slave::save_state`], `fmi2GetFMUstate` into one slot per slave, reused from step to
//! step), rolls it back before a repetition ([`Slave::restore_state`], `fmi2SetFMUstate`)
//! and frees the slot at the end ([`Slave::free_state`], `fmi2FreeFMUstate`). A slave that
//! does not declare `canGetAndSetFMUstate` ([`Slave::can_save_state`]) cannot be rolled
//! back: the default methods return an error saying so.

use crate::error::FmuError;
use crate::import::Instance;
use crate::model_description::ModelDescription;

/// What an algorithm must respect when it steps a slave.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Capabilities {
    /// `canHandleVariableCommunicationStepSize`: whether a step shorter than the others (the
    /// final partial step) is allowed.
    pub can_handle_variable_step_size: bool,
    /// The largest communication step the slave accepts \[s\] (None: any; FMI 2.0 FMUs
    /// declare none).
    pub max_step: Option<f64>,
}

impl Capabilities {
    /// The capabilities an FMI 2.0 model description declares (`<CoSimulation>`).
    pub fn of(md: &ModelDescription) -> Capabilities {
        Capabilities {
            can_handle_variable_step_size: md
                .co_simulation
                .as_ref()
                .is_some_and(|c| c.can_handle_variable_communication_step_size),
            max_step: None,
        }
    }
}

/// One co-simulation slave, driven by value reference (see the module docs).
pub trait Slave {
    /// The instance name.
    fn name(&self) -> &str;
    /// The variables, their dependencies and the declared capabilities.
    fn model_description(&self) -> &ModelDescription;
    /// What an algorithm must respect; by default what the model description declares.
    fn capabilities(&self) -> Capabilities {
        Capabilities::of(self.model_description())
    }
    /// `fmi2SetupExperiment(tolerance, start, stop)`.
    fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Result<(), FmuError>;
    /// `fmi2EnterInitializationMode`.
    fn enter_initialization_mode(&mut self) -> Result<(), FmuError>;
    /// `fmi2ExitInitializationMode`.
    fn exit_initialization_mode(&mut self) -> Result<(), FmuError>;
    /// `fmi2SetReal`; `vrs` and `values` have the same length.
    fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), FmuError>;
    /// `fmi2GetReal` into `out` (same length as `vrs`).
    fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<(), FmuError>;
    /// `fmi2SetInteger` (also Enumeration).
    fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), FmuError>;
    /// `fmi2GetInteger`.
    fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> Result<(), FmuError>;
    /// `fmi2SetBoolean` (values 0/1).
    fn set_boolean(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), FmuError>;
    /// `fmi2GetBoolean`.
    fn get_boolean(&mut self, vrs: &[u32], out: &mut [i32]) -> Result<(), FmuError>;
    /// `fmi2SetString` for one variable.
    fn set_string(&mut self, vr: u32, value: &str) -> Result<(), FmuError>;
    /// `fmi2GetString` for one variable.
    fn get_string(&mut self, vr: u32) -> Result<String, FmuError>;
    /// `fmi2DoStep(t, h)`: advance from the communication point `t` by `h`.
    fn do_step(&mut self, t: f64, h: f64) -> Result<(), FmuError>;
    /// `fmi2Terminate`.
    fn terminate(&mut self) -> Result<(), FmuError>;
    /// The slave's last logged Warning-or-worse message, if any.
    fn last_message(&self) -> Option<String>;
    /// Whether the slave's state can be saved and restored: by default what the model
    /// description declares (`canGetAndSetFMUstate`).
    fn can_save_state(&self) -> bool {
        self.model_description()
            .co_simulation
            .as_ref()
            .is_some_and(|c| c.can_get_and_set_fmu_state)
    }
    /// `fmi2GetFMUstate` into the slave's one state slot (overwriting the last saved state).
    fn save_state(&mut self) -> Result<(), FmuError> {
        Err(no_state(self.name(), "fmi2GetFMUstate"))
    }
    /// `fmi2SetFMUstate` from the slot: the slave is where [`Slave::save_state`] left it.
    fn restore_state(&mut self) -> Result<(), FmuError> {
        Err(no_state(self.name(), "fmi2SetFMUstate"))
    }
    /// `fmi2FreeFMUstate` of the slot (nothing if none is saved).
    fn free_state(&mut self) -> Result<(), FmuError> {
        Ok(())
    }
}

/// The error of a state function on a slave without state support.
pub fn no_state(instance: &str, function: &'static str) -> FmuError {
    FmuError {
        instance: instance.to_string(),
        function,
        status: fmi2_export::ffi::fmi2Error,
        last_message: Some("this slave cannot save and restore its state".into()),
        time: None,
    }
}

impl Slave for Instance {
    fn name(&self) -> &str {
        Instance::name(self)
    }
    fn model_description(&self) -> &ModelDescription {
        &self.fmu().model_description
    }
    fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Result<(), FmuError> {
        Instance::setup_experiment(self, tolerance, start, stop)
    }
    fn enter_initialization_mode(&mut self) -> Result<(), FmuError> {
        Instance::enter_initialization_mode(self)
    }
    fn exit_initialization_mode(&mut self) -> Result<(), FmuError> {
        Instance::exit_initialization_mode(self)
    }
    #[inline]
    fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), FmuError> {
        Instance::set_real(self, vrs, values)
    }
    #[inline]
    fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<(), FmuError> {
        Instance::get_real(self, vrs, out)
    }
    fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), FmuError> {
        Instance::set_integer(self, vrs, values)
    }
    fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> Result<(), FmuError> {
        Instance::get_integer(self, vrs, out)
    }
    fn set_boolean(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), FmuError> {
        Instance::set_boolean(self, vrs, values)
    }
    fn get_boolean(&mut self, vrs: &[u32], out: &mut [i32]) -> Result<(), FmuError> {
        Instance::get_boolean(self, vrs, out)
    }
    fn set_string(&mut self, vr: u32, value: &str) -> Result<(), FmuError> {
        Instance::set_string(self, vr, value)
    }
    fn get_string(&mut self, vr: u32) -> Result<String, FmuError> {
        Instance::get_string(self, vr)
    }
    #[inline]
    fn do_step(&mut self, t: f64, h: f64) -> Result<(), FmuError> {
        Instance::do_step(self, t, h)
    }
    fn terminate(&mut self) -> Result<(), FmuError> {
        Instance::terminate(self)
    }
    fn last_message(&self) -> Option<String> {
        Instance::last_message(self)
    }
    fn save_state(&mut self) -> Result<(), FmuError> {
        Instance::save_state(self)
    }
    fn restore_state(&mut self) -> Result<(), FmuError> {
        Instance::restore_state(self)
    }
    fn free_state(&mut self) -> Result<(), FmuError> {
        Instance::free_state(self)
    }
}
