//! The `controller` FMU: a thin FMI 2.0 Co-Simulation adapter over the `controller` crate.
//!
//! The variable table is in [`variables`]; the contract is `model-descriptions/controller.xml`.
//! Parameters are read at `fmi2ExitInitializationMode`: the gains come from the `design` file
//! (its own gains when layout, sensors, weights and `dt_control` match the parameters, else
//! recomputed from its design model; the weight profiles and the ground accelerometer's noise,
//! which have no parameter, are the file's) or, with `design` empty, from the default building's
//! design model with `n_modes` modes (computed once per load of the library and parameter set,
//! and freed when the library is unloaded). TSKInv (law 5) reads the
//! inverse TSK model `tsk_inverse` (default `tskinv-inverse.json`, shipped in the resources
//! folder) and the optional forward model `tsk_forward`. An unknown law, a layout without
//! devices, a mask without sensors or an unreadable design or TSK file make that call fail
//! with a log message.
//!
//! Discrete time: the controller samples at `t0 + k·dt_control`; `fmi2DoStep(t, h)` takes the
//! samples in [t, t + h) with the inputs set at t, and the outputs are those of the last
//! sample, held (so an output computed from the measurements at t is visible at t + h).
//! `input_timing` = 1 is for a master that sets, before `fmi2DoStep(t, h)`, the sources'
//! values at t + h (Gauss–Seidel with the controller after them): the step then uses the
//! inputs set one step earlier (at the first step those set during initialisation), which
//! are the measurements at t, so the output sequence is the one of the Jacobi exchange.

pub mod variables;

use controller::design::{default_gains, release_default_cache, DesignFile};
use controller::sensors::SensorSpec;
use controller::tsk::{TskInv, TskMap};
use controller::{Config, Controller, Inputs, Law, Outputs, Weights, N};
use fmi2_export::{
    Experiment, Fmi2Model, InstantiateContext, ModelError, ModelResult, ScalarType, Start,
    ValueRef, VariableSpec,
};
use std::path::PathBuf;
use std::sync::Arc;
use variables as vr;

const N_REAL: usize = (vr::LAST_REAL_PARAM - vr::V_MAX + 1) as usize;
const N_INT: usize = (vr::SATURATION + 1) as usize;

/// The FMU's model.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct ControllerFmu {
    reals: [f64; N_REAL],
    ints: [i32; N_INT],
    n_dev: [i32; N],
    sensor: [bool; N],
    design: String,
    tsk_inverse: String,
    tsk_forward: String,
    resource_dir: Option<PathBuf>,
    start_time: f64,
    inputs: Inputs,
    /// `input_timing` = 1: the inputs set at the previous step (those of this step's start).
    held: Inputs,
    ctrl: Option<Controller>,
}

fn err(m: impl Into<String>) -> ModelError {
    ModelError::new(m)
}

fn floor_index(v: ValueRef, base: ValueRef) -> Option<usize> {
    (base + 1..=base + N as ValueRef)
        .contains(&v)
        .then(|| (v - base - 1) as usize)
}

impl ControllerFmu {
    fn r(&self, v: ValueRef) -> f64 {
        self.reals[(v - vr::V_MAX) as usize]
    }

    fn build(&self) -> ModelResult<Controller> {
        let timing = self.ints[vr::INPUT_TIMING as usize];
        if !(0..=1).contains(&timing) {
            return Err(err(format!(
                "input_timing = {timing} is not 0 (step start) or 1 (step end)"
            )));
        }
        let law_code = self.ints[vr::LAW as usize];
        let law =
            Law::from_code(law_code).ok_or_else(|| err(format!("law = {law_code} is not 0…11")))?;
        let mut n_dev = [0u32; N];
        for (i, (slot, &c)) in n_dev.iter_mut().zip(&self.n_dev).enumerate() {
            *slot = u32::try_from(c)
                .map_err(|_| err(format!("n_dev[{}] = {c} must be >= 0", i + 1)))?;
        }
        let dt = self.r(vr::DT_CONTROL);
        let tsk = if law == Law::TskInv {
            let load = |name: &str, inverse: bool| {
                TskMap::load(&self.resolve(name), dt, inverse)
                    .map_err(|e| err(format!("TSKInv model {name:?}: {e}")))
            };
            if self.tsk_inverse.is_empty() {
                return Err(err("law 5 (TSKInv) needs tsk_inverse"));
            }
            let inverse = load(&self.tsk_inverse, true)?;
            let forward = if self.tsk_forward.is_empty() {
                None
            } else {
                Some(load(&self.tsk_forward, false)?)
            };
            Some(Arc::new(TskInv { inverse, forward }))
        } else {
            None
        };
        let w = Weights {
            q_accel: self.r(vr::Q_WEIGHT),
            r_force: self.r(vr::R_WEIGHT),
            gamma_g: self.r(vr::GAMMA_G),
            q_drift: self.r(vr::Q_DRIFT),
            q_velocity: self.r(vr::Q_VELOCITY),
            ..Weights::DEFAULT
        };
        let n_modes = usize::try_from(self.ints[vr::N_MODES as usize]).unwrap_or(0);
        let gains = if self.design.is_empty() {
            default_gains(n_modes, &n_dev, &self.sensor, &w, dt)
        } else {
            DesignFile::read(&self.resolve(&self.design))
                .and_then(|f| {
                    let w = f.weights_with_file_options(&w);
                    f.gains_for(&n_dev, &self.sensor, &w, dt)
                })
                .map(Arc::new)
        }
        .map_err(|e| err(format!("controller design: {e}")))?;
        let bits = self.ints[vr::ADC_BITS as usize];
        let cfg = Config {
            law,
            v_max: self.r(vr::V_MAX),
            f_capacity: self.r(vr::F_CAPACITY),
            sensor: SensorSpec {
                noise_rms: self.r(vr::NOISE_RMS),
                sensitivity: self.r(vr::SENSITIVITY),
                range: self.r(vr::ADC_RANGE),
                bits: u32::try_from(bits).map_err(|_| err("adc_bits must be >= 0"))?,
            },
            seed: self.ints[vr::SEED as usize] as u32 as u64,
            mhf_gain: self.r(vr::MHF_GAIN),
            signum_n: u32::try_from(self.ints[vr::SIGNUM_N as usize]).unwrap_or(0),
            signum_k: self.r(vr::SIGNUM_K),
            estimator_force: self.ints[vr::ESTIMATOR_FORCE as usize],
            saturation: self.ints[vr::SATURATION as usize],
            damper: mr_damper_params(),
            forward_tolerance: self.r(vr::FORWARD_TOLERANCE),
            tsk,
        };
        Controller::new(cfg, gains).map_err(|e| err(format!("controller: {e}")))
    }

    /// A file parameter: absolute, else the resources folder first, then the working
    /// directory.
    fn resolve(&self, name: &str) -> PathBuf {
        let p = PathBuf::from(name);
        if p.is_absolute() {
            return p;
        }
        if let Some(dir) = &self.resource_dir {
            let q = dir.join(&p);
            if q.exists() {
                return q;
            }
        }
        p
    }

    fn outputs(&self) -> Outputs {
        self.ctrl.as_ref().map(|c| *c.outputs()).unwrap_or_default()
    }

    fn input_mut(&mut self, v: ValueRef) -> Option<&mut f64> {
        if v == vr::AG {
            return Some(&mut self.inputs.ag);
        }
        let inp = &mut self.inputs;
        for (base, arr) in [
            (vr::A0, &mut inp.a),
            (vr::F_MEAS0, &mut inp.f_meas),
            (vr::D0, &mut inp.d),
            (vr::DV0, &mut inp.dv),
        ] {
            if let Some(i) = floor_index(v, base) {
                return Some(&mut arr[i]);
            }
        }
        None
    }

    fn fixed_after_init(&self) -> ModelResult<()> {
        if self.ctrl.is_some() {
            Err(err("parameters are fixed after initialization"))
        } else {
            Ok(())
        }
    }
}

/// The MaxMin forward model uses the mr-damper crate's defaults (the 1000 kN damper).
fn mr_damper_params() -> controller::runtime::DamperParams {
    controller::runtime::DamperParams::default()
}

impl Fmi2Model for ControllerFmu {
    const MODEL_IDENTIFIER: &'static str = "controller";
    const GUID: &'static str = "{c7a3e1d4-6b2f-4f8e-9d15-3a0b7c2e5f61}";
    const VARIABLES: &'static [VariableSpec] = vr::VARIABLES;
    /// Get/set by `Clone`, serialisation by serde: the model holds its whole dynamic state
    /// by value.
    const FMU_STATE: Option<fmi2_export::FmuStateOps<Self>> = Some(fmi2_export::FmuStateOps::SERDE);

    fn instantiate(ctx: &InstantiateContext) -> ModelResult<Self> {
        let mut m = Self {
            reals: [0.0; N_REAL],
            ints: [0; N_INT],
            n_dev: [0; N],
            sensor: [false; N],
            design: String::new(),
            tsk_inverse: String::new(),
            tsk_forward: String::new(),
            resource_dir: ctx.resource_dir.clone(),
            start_time: 0.0,
            inputs: Inputs::default(),
            held: Inputs::default(),
            ctrl: None,
        };
        for s in vr::VARIABLES {
            let v = s.value_reference;
            match (s.scalar_type, s.start) {
                (ScalarType::Real, Start::Real(x)) if v >= vr::V_MAX => {
                    m.reals[(v - vr::V_MAX) as usize] = x
                }
                (ScalarType::Integer, Start::Integer(x)) => match floor_index(v, vr::N_DEV0) {
                    Some(i) => m.n_dev[i] = x,
                    None => m.ints[v as usize] = x,
                },
                (ScalarType::Boolean, Start::Boolean(b)) => {
                    if let Some(i) = floor_index(v, vr::SENSOR0) {
                        m.sensor[i] = b;
                    }
                }
                (ScalarType::String, Start::String(x)) => match v {
                    vr::TSK_INVERSE => m.tsk_inverse = x.to_owned(),
                    vr::TSK_FORWARD => m.tsk_forward = x.to_owned(),
                    _ => m.design = x.to_owned(),
                },
                _ => {}
            }
        }
        Ok(m)
    }

    fn setup_experiment(&mut self, e: &Experiment) -> ModelResult<()> {
        self.start_time = e.start_time;
        Ok(())
    }

    fn exit_initialization(&mut self) -> ModelResult<()> {
        self.ctrl = Some(self.build()?);
        self.held = self.inputs;
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64) -> ModelResult<()> {
        let inputs = if self.ints[vr::INPUT_TIMING as usize] == 1 {
            std::mem::replace(&mut self.held, self.inputs)
        } else {
            self.inputs
        };
        let t_rel = t - self.start_time;
        let c = self
            .ctrl
            .as_mut()
            .ok_or_else(|| err("fmi2DoStep before fmi2ExitInitializationMode"))?;
        c.advance_mut(t_rel, h, &inputs);
        Ok(())
    }

    fn get_real(&self, v: ValueRef) -> ModelResult<f64> {
        let o = self.outputs();
        for (base, arr) in [
            (vr::VOLTAGE0, &o.voltage),
            (vr::F_DES0, &o.f_des),
            (vr::F_ACT0, &o.f_act),
            (vr::A_MEAS0, &o.a_meas),
        ] {
            if let Some(i) = floor_index(v, base) {
                return Ok(arr[i]);
            }
        }
        if (vr::V_MAX..=vr::LAST_REAL_PARAM).contains(&v) {
            return Ok(self.r(v));
        }
        let inp = &self.inputs;
        if v == vr::AG {
            return Ok(inp.ag);
        }
        for (base, arr) in [
            (vr::A0, &inp.a),
            (vr::F_MEAS0, &inp.f_meas),
            (vr::D0, &inp.d),
            (vr::DV0, &inp.dv),
        ] {
            if let Some(i) = floor_index(v, base) {
                return Ok(arr[i]);
            }
        }
        Err(err(format!("no Real variable with value reference {v}")))
    }

    fn set_real(&mut self, v: ValueRef, value: f64) -> ModelResult<()> {
        if let Some(x) = self.input_mut(v) {
            *x = value;
            return Ok(());
        }
        if (vr::V_MAX..=vr::LAST_REAL_PARAM).contains(&v) {
            self.fixed_after_init()?;
            self.reals[(v - vr::V_MAX) as usize] = value;
            return Ok(());
        }
        Err(err(format!("value reference {v} is not a settable Real")))
    }

    fn get_integer(&self, v: ValueRef) -> ModelResult<i32> {
        if let Some(i) = floor_index(v, vr::N_DEV0) {
            return Ok(self.n_dev[i]);
        }
        self.ints
            .get(v as usize)
            .copied()
            .ok_or_else(|| err(format!("no Integer variable with value reference {v}")))
    }

    fn set_integer(&mut self, v: ValueRef, value: i32) -> ModelResult<()> {
        self.fixed_after_init()?;
        if let Some(i) = floor_index(v, vr::N_DEV0) {
            self.n_dev[i] = value;
            return Ok(());
        }
        let slot = self
            .ints
            .get_mut(v as usize)
            .ok_or_else(|| err(format!("no Integer variable with value reference {v}")))?;
        *slot = value;
        Ok(())
    }

    fn get_boolean(&self, v: ValueRef) -> ModelResult<bool> {
        floor_index(v, vr::SENSOR0)
            .map(|i| self.sensor[i])
            .ok_or_else(|| err(format!("no Boolean variable with value reference {v}")))
    }

    fn set_boolean(&mut self, v: ValueRef, value: bool) -> ModelResult<()> {
        self.fixed_after_init()?;
        let i = floor_index(v, vr::SENSOR0)
            .ok_or_else(|| err(format!("no Boolean variable with value reference {v}")))?;
        self.sensor[i] = value;
        Ok(())
    }

    fn get_string(&self, v: ValueRef) -> ModelResult<&str> {
        match v {
            vr::DESIGN => Ok(&self.design),
            vr::TSK_INVERSE => Ok(&self.tsk_inverse),
            vr::TSK_FORWARD => Ok(&self.tsk_forward),
            _ => Err(err(format!("no String variable with value reference {v}"))),
        }
    }

    fn set_string(&mut self, v: ValueRef, value: &str) -> ModelResult<()> {
        self.fixed_after_init()?;
        let slot = match v {
            vr::DESIGN => &mut self.design,
            vr::TSK_INVERSE => &mut self.tsk_inverse,
            vr::TSK_FORWARD => &mut self.tsk_forward,
            _ => return Err(err(format!("no String variable with value reference {v}"))),
        };
        *slot = value.to_owned();
        Ok(())
    }

    /// The default gains are cached for the instances of one load of the library; free
    /// them when the library is unloaded, so that loading it again does not leak them.
    fn unload() {
        release_default_cache();
    }
}

fmi2_export::export_fmi2!(ControllerFmu);
