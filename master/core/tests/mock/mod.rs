//! In-process mock slaves for the algorithm tests: Real variables by value reference, a
//! step function written in Rust, and a shared log of every call, so that a test can check
//! what each slave saw and in which order — no FMU, no `dist/`. Shared by several test crates, each using a part of it.
#![allow(dead_code)]

use cosim_master::model_description::{
    Causality, CoSimulation, ModelDescription, ModelStructure, ScalarVariable, Unknown, VarType,
    Variability,
};
use cosim_master::slave::{Capabilities, Slave};
use cosim_master::FmuError;
use fmi2_export::ffi::fmi2Status;
use std::cell::RefCell;
use std::rc::Rc;

/// One call a mock received: `(instance, function, t, h, the Real values at the call)`.
#[derive(Debug, Clone, PartialEq)]
pub struct Call {
    pub instance: String,
    pub function: &'static str,
    pub t: f64,
    pub h: f64,
    pub values: Vec<f64>,
}

/// The calls of every mock of a test, in order.
pub type Log = Rc<RefCell<Vec<Call>>>;

/// A step: `(values by value reference, t, h)`; an Err is the status and the message the
/// mock logs before it returns the status.
pub type StepFn = Box<dyn FnMut(&mut [f64], f64, f64) -> Result<(), (fmi2Status, String)>>;

/// A mock slave; its variables are Reals with value references 0, 1, 2, … in declaration
/// order.
pub struct Mock {
    name: String,
    md: ModelDescription,
    values: Vec<f64>,
    step: StepFn,
    log: Log,
    caps: Capabilities,
    last: Option<String>,
    /// The saved state (`fmi2GetFMUstate`): every value, when state support is on.
    saved: Option<Vec<f64>>,
}

/// A variable of a mock: name, causality, start value.
pub struct Var(pub &'static str, pub Causality, pub f64);

impl Mock {
    /// A mock called `name` with `vars`; `feeds[i]` lists the inputs that output `i` (in the
    /// order the outputs are declared) depends on directly.
    pub fn new(name: &str, vars: &[Var], feeds: &[&[&str]], step: StepFn, log: &Log) -> Mock {
        let model_variables: Vec<ScalarVariable> = vars
            .iter()
            .enumerate()
            .map(|(i, Var(n, c, start))| ScalarVariable {
                name: n.to_string(),
                value_reference: i as u32,
                description: None,
                causality: *c,
                variability: if *c == Causality::Parameter {
                    Variability::Fixed
                } else {
                    Variability::Continuous
                },
                variability_given: true,
                initial: None,
                var_type: VarType::Real,
                declared_type: None,
                start: (*c != Causality::Output).then(|| start.to_string()),
                unit: None,
                display_unit: None,
                min: None,
                max: None,
                derivative: None,
                line: 0,
            })
            .collect();
        let index = |n: &str| {
            model_variables
                .iter()
                .position(|v| v.name == n)
                .expect("declared")
                + 1
        };
        let outputs = model_variables
            .iter()
            .enumerate()
            .filter(|(_, v)| v.causality == Causality::Output)
            .zip(feeds)
            .map(|((i, _), deps)| Unknown {
                index: i + 1,
                dependencies: Some(deps.iter().map(|d| index(d)).collect()),
                line: 0,
            })
            .collect();
        let md = ModelDescription {
            fmi_version: "2.0".into(),
            model_name: format!("mock {name}"),
            co_simulation: Some(CoSimulation {
                model_identifier: "mock".into(),
                can_handle_variable_communication_step_size: true,
                ..CoSimulation::default()
            }),
            model_variables,
            model_structure: ModelStructure {
                outputs,
                ..ModelStructure::default()
            },
            ..ModelDescription::default()
        };
        Mock {
            name: name.into(),
            values: vars.iter().map(|v| v.2).collect(),
            md,
            step,
            log: log.clone(),
            caps: Capabilities {
                can_handle_variable_step_size: true,
                max_step: None,
            },
            last: None,
            saved: None,
        }
    }

    /// With the variable `name` declared discrete (piecewise constant).
    pub fn discrete(mut self, name: &str) -> Mock {
        let v = self
            .md
            .model_variables
            .iter_mut()
            .find(|v| v.name == name)
            .expect("declared");
        v.variability = Variability::Discrete;
        self
    }

    /// With state support: `canGetAndSetFMUstate` declared, the state = every value.
    pub fn with_state(mut self) -> Mock {
        if let Some(c) = self.md.co_simulation.as_mut() {
            c.can_get_and_set_fmu_state = true;
        }
        self
    }

    /// With other capabilities.
    pub fn capabilities(mut self, caps: Capabilities) -> Mock {
        self.caps = caps;
        self
    }

    fn reals_only(&self, function: &'static str) -> FmuError {
        FmuError {
            instance: self.name.clone(),
            function,
            status: fmi2_export::ffi::fmi2Error,
            last_message: Some("a mock has Real variables only".into()),
            time: None,
        }
    }

    fn record(&self, function: &'static str, t: f64, h: f64) {
        self.log.borrow_mut().push(Call {
            instance: self.name.clone(),
            function,
            t,
            h,
            values: self.values.clone(),
        });
    }
}

impl Slave for Mock {
    fn name(&self) -> &str {
        &self.name
    }
    fn model_description(&self) -> &ModelDescription {
        &self.md
    }
    fn capabilities(&self) -> Capabilities {
        self.caps
    }
    fn setup_experiment(
        &mut self,
        _: Option<f64>,
        start: f64,
        _: Option<f64>,
    ) -> Result<(), FmuError> {
        self.record("fmi2SetupExperiment", start, 0.0);
        Ok(())
    }
    fn enter_initialization_mode(&mut self) -> Result<(), FmuError> {
        self.record("fmi2EnterInitializationMode", f64::NAN, 0.0);
        Ok(())
    }
    fn exit_initialization_mode(&mut self) -> Result<(), FmuError> {
        self.record("fmi2ExitInitializationMode", f64::NAN, 0.0);
        Ok(())
    }
    fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), FmuError> {
        for (&r, &x) in vrs.iter().zip(values) {
            self.values[r as usize] = x;
        }
        Ok(())
    }
    fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<(), FmuError> {
        for (&r, x) in vrs.iter().zip(out) {
            *x = self.values[r as usize];
        }
        Ok(())
    }
    fn set_integer(&mut self, _: &[u32], _: &[i32]) -> Result<(), FmuError> {
        Err(self.reals_only("fmi2SetInteger"))
    }
    fn get_integer(&mut self, _: &[u32], _: &mut [i32]) -> Result<(), FmuError> {
        Err(self.reals_only("fmi2GetInteger"))
    }
    fn set_boolean(&mut self, _: &[u32], _: &[i32]) -> Result<(), FmuError> {
        Err(self.reals_only("fmi2SetBoolean"))
    }
    fn get_boolean(&mut self, _: &[u32], _: &mut [i32]) -> Result<(), FmuError> {
        Err(self.reals_only("fmi2GetBoolean"))
    }
    fn set_string(&mut self, _: u32, _: &str) -> Result<(), FmuError> {
        Err(self.reals_only("fmi2SetString"))
    }
    fn get_string(&mut self, _: u32) -> Result<String, FmuError> {
        Err(self.reals_only("fmi2GetString"))
    }
    fn do_step(&mut self, t: f64, h: f64) -> Result<(), FmuError> {
        self.record("fmi2DoStep", t, h);
        match (self.step)(&mut self.values, t, h) {
            Ok(()) => Ok(()),
            Err((status, message)) => {
                self.last = Some(message);
                Err(FmuError {
                    instance: self.name.clone(),
                    function: "fmi2DoStep",
                    status,
                    last_message: self.last.clone(),
                    time: None,
                })
            }
        }
    }
    fn terminate(&mut self) -> Result<(), FmuError> {
        self.record("fmi2Terminate", f64::NAN, 0.0);
        Ok(())
    }
    fn last_message(&self) -> Option<String> {
        self.last.clone()
    }
    fn save_state(&mut self) -> Result<(), FmuError> {
        if !self.can_save_state() {
            return Err(cosim_master::slave::no_state(&self.name, "fmi2GetFMUstate"));
        }
        self.record("fmi2GetFMUstate", f64::NAN, 0.0);
        self.saved = Some(self.values.clone());
        Ok(())
    }
    fn restore_state(&mut self) -> Result<(), FmuError> {
        self.record("fmi2SetFMUstate", f64::NAN, 0.0);
        match &self.saved {
            Some(v) => {
                self.values.clone_from(v);
                Ok(())
            }
            None => Err(cosim_master::slave::no_state(&self.name, "fmi2SetFMUstate")),
        }
    }
    fn free_state(&mut self) -> Result<(), FmuError> {
        if self.saved.take().is_some() {
            self.record("fmi2FreeFMUstate", f64::NAN, 0.0);
        }
        Ok(())
    }
}
