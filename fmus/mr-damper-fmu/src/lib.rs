//! The `mr_damper` FMU: a thin FMI 2.0 Co-Simulation adapter over the `mr-damper` crate.
//!
//! The variable table is in [`variables`]; the contract is `model-descriptions/mr_damper.xml`.
//! The 34 `fmi2*` C functions come from one `fmi2_export::export_fmi2!` line at the end.
//! Parameters are read at `fmi2ExitInitializationMode`, where the damper is built and
//! validated (an invalid combination, e.g. eta = 0, is an fmi2Error there). Each
//! `fmi2DoStep(t, h)` integrates the damper over [t, t + h] with the inputs held at their last
//! set values (zero-order hold), so variable communication steps are exact given the hold.
//! Outputs are the values at the current communication point for the current inputs: after a
//! step, with the inputs of that step; after a later `fmi2SetReal` of `x` or `v`, the force
//! and power follow the new inputs (direct feedthrough, declared in `<Outputs>`).
//!
//! The importer's `fmi2SetupExperiment` tolerance is ignored: the `tolerance` parameter sets
//! the internal integrator's accuracy.

pub mod variables;

use fmi2_export::{
    Fmi2Model, InstantiateContext, ModelError, ModelResult, ScalarType, Start, ValueRef,
    VariableSpec,
};
use mr_damper::{Inputs, ModelKind, MrDamper, Outputs, Params};
use std::cell::Cell;
use variables as vr;

const N_REAL_PARAMS: usize = (vr::TOLERANCE - vr::V_MAX + 1) as usize;

/// The FMU's model: parameters as set by the importer, inputs, and the damper built at the
/// end of initialization.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct MrDamperFmu {
    /// Real parameters by value reference − 100 (`v_max` … `tolerance`).
    reals: [f64; N_REAL_PARAMS],
    model: i32,
    n_devices: i32,
    inputs: Inputs,
    damper: Option<MrDamper>,
    /// The outputs at the current state and inputs, computed at the first read after a
    /// change (a master sets the three inputs one by one and reads the force once): not
    /// part of the state, since it is a function of it.
    #[serde(skip)]
    outputs: Cell<Option<Outputs>>,
}

impl MrDamperFmu {
    /// Build the damper from the current parameters and initial state.
    fn build(&self) -> ModelResult<MrDamper> {
        let kind = ModelKind::from_code(self.model)
            .ok_or_else(|| ModelError::new(format!("model = {} is not 1, 2 or 3", self.model)))?;
        let n = u32::try_from(self.n_devices)
            .map_err(|_| ModelError::new(format!("n_devices = {} must be >= 1", self.n_devices)))?;
        let r = |v: ValueRef| self.reals[(v - vr::V_MAX) as usize];
        let params = Params {
            v_max: r(vr::V_MAX),
            c0a: r(vr::C0A),
            c0b: r(vr::C0B),
            k0: r(vr::K0),
            c1a: r(vr::C1A),
            c1b: r(vr::C1B),
            k1: r(vr::K1),
            x0: r(vr::X0),
            alpha_a: r(vr::ALPHA_A),
            alpha_b: r(vr::ALPHA_B),
            alpha_c: r(vr::ALPHA_C),
            gamma: r(vr::GAMMA),
            beta: r(vr::BETA),
            a: r(vr::A),
            n: r(vr::N),
            eta: r(vr::ETA),
            fc: r(vr::FC),
            c_bingham: r(vr::C_BINGHAM),
            f0: r(vr::F0),
        };
        MrDamper::new(kind, params, n)
            .and_then(|d| d.with_initial_state(r(vr::Y0), r(vr::Z0), r(vr::U0)))
            .and_then(|d| d.with_tolerance(r(vr::TOLERANCE)))
            .map_err(|e| ModelError::new(format!("mr_damper: {e}")))
    }

    /// The outputs at the current point: from the built damper, or during initialization
    /// from a provisional one built from the parameters set so far.
    fn current_outputs(&self) -> ModelResult<Outputs> {
        match &self.damper {
            Some(d) => Ok(d.outputs(&self.inputs)),
            None => Ok(self.build()?.outputs(&self.inputs)),
        }
    }

    /// Forget the cached outputs (the state or an input changed).
    fn refresh(&mut self) {
        self.outputs.set(None);
    }

    /// The outputs of the built damper at the current state and inputs, cached.
    fn built_outputs(&self, d: &MrDamper) -> Outputs {
        match self.outputs.get() {
            Some(o) => o,
            None => {
                let o = d.outputs(&self.inputs);
                self.outputs.set(Some(o));
                o
            }
        }
    }

    fn param_index(vr: ValueRef) -> Option<usize> {
        (vr::V_MAX..=vr::TOLERANCE)
            .contains(&vr)
            .then(|| (vr - vr::V_MAX) as usize)
    }

    fn input_mut(&mut self, vr: ValueRef) -> Option<&mut f64> {
        match vr {
            vr::X => Some(&mut self.inputs.x),
            vr::V_IN => Some(&mut self.inputs.v),
            vr::VOLTAGE => Some(&mut self.inputs.voltage),
            _ => None,
        }
    }
}

fn no_real(vr: ValueRef) -> ModelError {
    ModelError::new(format!("no Real variable with value reference {vr}"))
}

impl Fmi2Model for MrDamperFmu {
    const MODEL_IDENTIFIER: &'static str = "mr_damper";
    const GUID: &'static str = "{1389c5ca-ba7e-43d9-be64-cdbccd16bd1b}";
    const VARIABLES: &'static [VariableSpec] = vr::VARIABLES;
    /// Get/set by `Clone`, serialisation by serde: the model holds its whole dynamic state
    /// by value.
    const FMU_STATE: Option<fmi2_export::FmuStateOps<Self>> = Some(fmi2_export::FmuStateOps::SERDE);

    fn instantiate(_ctx: &InstantiateContext) -> ModelResult<Self> {
        // Every variable starts at its start value in the table (the XML's start values).
        let mut reals = [f64::NAN; N_REAL_PARAMS];
        let (mut model, mut n_devices) = (0, 0);
        for spec in vr::VARIABLES {
            match (spec.scalar_type, spec.start) {
                (ScalarType::Real, Start::Real(s)) => {
                    if let Some(i) = Self::param_index(spec.value_reference) {
                        reals[i] = s;
                    }
                }
                (ScalarType::Integer, Start::Integer(s)) => match spec.value_reference {
                    vr::MODEL => model = s,
                    vr::N_DEVICES => n_devices = s,
                    _ => {}
                },
                _ => {}
            }
        }
        Ok(Self {
            reals,
            model,
            n_devices,
            inputs: Inputs::default(),
            damper: None,
            outputs: Cell::new(None),
        })
    }

    fn exit_initialization(&mut self) -> ModelResult<()> {
        self.damper = Some(self.build()?);
        self.refresh();
        Ok(())
    }

    fn do_step(&mut self, _t: f64, h: f64) -> ModelResult<()> {
        let d = self
            .damper
            .as_mut()
            .ok_or_else(|| ModelError::new("fmi2DoStep before fmi2ExitInitializationMode"))?;
        d.step_mut(&self.inputs, h)
            .map_err(|e| ModelError::new(format!("mr_damper: {e}")))?;
        self.refresh();
        Ok(())
    }

    fn get_real(&self, vr: ValueRef) -> ModelResult<f64> {
        let out = |f: fn(&Outputs) -> f64| -> ModelResult<f64> {
            match &self.damper {
                Some(d) => Ok(f(&self.built_outputs(d))),
                None => Ok(f(&self.current_outputs()?)),
            }
        };
        match vr {
            vr::X => Ok(self.inputs.x),
            vr::V_IN => Ok(self.inputs.v),
            vr::VOLTAGE => Ok(self.inputs.voltage),
            vr::FORCE => out(|o| o.force),
            vr::U => out(|o| o.u),
            vr::Z => out(|o| o.z),
            vr::POWER => out(|o| o.power),
            vr::Y => out(|o| o.y),
            vr::FORCE_PER_DEVICE => out(|o| o.force_per_device),
            vr::ENERGY => out(|o| o.energy),
            _ => Self::param_index(vr)
                .map(|i| self.reals[i])
                .ok_or_else(|| no_real(vr)),
        }
    }

    fn set_real(&mut self, vr: ValueRef, value: f64) -> ModelResult<()> {
        if let Some(slot) = self.input_mut(vr) {
            *slot = value;
            self.refresh();
            return Ok(());
        }
        if self.damper.is_some() {
            return Err(ModelError::new(format!(
                "value reference {vr} is a fixed parameter or an output: not settable after initialization"
            )));
        }
        let i = Self::param_index(vr).ok_or_else(|| no_real(vr))?;
        self.reals[i] = value;
        Ok(())
    }

    fn get_integer(&self, vr: ValueRef) -> ModelResult<i32> {
        match vr {
            vr::MODEL => Ok(self.model),
            vr::N_DEVICES => Ok(self.n_devices),
            _ => Err(ModelError::new(format!(
                "no Integer variable with value reference {vr}"
            ))),
        }
    }

    fn set_integer(&mut self, vr: ValueRef, value: i32) -> ModelResult<()> {
        if self.damper.is_some() {
            return Err(ModelError::new(
                "Integer parameters are fixed after initialization",
            ));
        }
        match vr {
            vr::MODEL => self.model = value,
            vr::N_DEVICES => self.n_devices = value,
            _ => {
                return Err(ModelError::new(format!(
                    "no Integer variable with value reference {vr}"
                )))
            }
        }
        Ok(())
    }
}

fmi2_export::export_fmi2!(MrDamperFmu);
