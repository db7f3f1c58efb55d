//! The `identifier` FMU: a thin FMI 2.0 Co-Simulation adapter over
//! [`identifier::online::Online`].
//!
//! The variable table is in [`variables`]; the contract is `model-descriptions/identifier.xml`.
//! Parameters are read at `fmi2ExitInitializationMode`, where the identifier is built and
//! validated (an invalid combination, e.g. AMFF-RLS-UI on one storey, is an fmi2Error there).
//! Each `fmi2DoStep(t, h)` processes one sample (see the `online` module): with
//! `input_timing` = 0 the inputs set at t, with 1 the excitation set at t and the responses
//! set one step earlier (those set at t are the structure's at t + h under Gauss–Seidel);
//! the outputs then hold the estimates after that sample. `preset` 1–7 replaces
//! the structure parameters (masses, initial guesses, P₀, unknown floor) by those of the
//! thesis study of `shear_building` preset 1–7 (docs/identifier.md). `update` 0 runs the
//! thesis's update, 1 the excitation-aware one; `sd_k[i]`, `sd_c[i]` are the estimates'
//! standard deviations. Monitoring ([`identifier::monitor`]): `sensor_status[i]`,
//! `sensor_status_ag`, `n_bad_sensors`, `frozen[i]` (Integer outputs) report stuck,
//! saturated and non-finite channels, which are excluded from the update (NaN inputs are not
//! an error); `alarm[i]`, `alarm_any` (Integer) and `alarm_time[i]`, `alarm_size[i]`,
//! `alarm_confidence[i]`, `alarm_first_time` (Real) are the damage alarm
//! ([`identifier::alarm`]).

pub mod variables;

use fmi2_export::{
    Fmi2Model, InstantiateContext, ModelError, ModelResult, ScalarType, Start, ValueRef,
    VariableSpec,
};
use identifier::alarm::AlarmSettings;
use identifier::monitor::Monitor;
use identifier::online::{Algorithm, InputTiming, Online, Settings, Structure};
use variables::{self as vr, N_MAX};

#[derive(Debug, Clone, Copy, serde::Serialize, serde::Deserialize)]
struct Params {
    /// Integer parameters by value reference (0…9 and 13; 10…12 are outputs).
    ints: [i32; 14],
    reals: [f64; 13],
    m: [f64; N_MAX],
    k_ref: [f64; N_MAX],
    k0: [f64; N_MAX],
    c0: [f64; N_MAX],
}

#[derive(Clone, serde::Serialize, serde::Deserialize)]
pub struct IdentifierFmu {
    par: Params,
    ag: f64,
    a: [f64; N_MAX],
    p: [f64; N_MAX],
    online: Option<Online>,
}

fn err(m: impl Into<String>) -> ModelError {
    ModelError::new(m)
}

impl IdentifierFmu {
    fn int(&self, v: ValueRef) -> i32 {
        self.par.ints[v as usize]
    }
    fn real(&self, v: ValueRef) -> f64 {
        self.par.reals[(v - vr::NOISE_RATIO) as usize]
    }

    /// The settings from the parameters (after the preset).
    fn settings(&self) -> ModelResult<Settings> {
        let algorithm = Algorithm::from_code(self.int(vr::ALGORITHM)).ok_or_else(|| {
            err(format!(
                "algorithm = {} is not 1..7",
                self.int(vr::ALGORITHM)
            ))
        })?;
        let input_timing = InputTiming::from_code(self.int(vr::INPUT_TIMING)).ok_or_else(|| {
            err(format!(
                "input_timing = {} is not 0 (step start) or 1 (step end)",
                self.int(vr::INPUT_TIMING)
            ))
        })?;
        let mut n = self.int(vr::N_STOREYS) as usize;
        let mut structure = match self.int(vr::STRUCTURE) {
            1 => Structure::BoucWen,
            2 => Structure::BoucWenForce,
            _ => Structure::Linear,
        };
        let mut m = self.par.m[..n].to_vec();
        let mut k0 = self.par.k0[..n].to_vec();
        let mut c0 = self.par.c0[..n].to_vec();
        let mut bw0 = [
            self.real(vr::BETA0),
            self.real(vr::GAMMA0),
            self.real(vr::ALPHA0),
        ];
        let mut p0 = self.real(vr::P0);
        let mut unknown = self.int(vr::UNKNOWN_FLOOR) as usize;
        match self.int(vr::PRESET) {
            0 => {}
            1 => {
                (n, structure, bw0) = (1, Structure::BoucWen, [0.0, 0.5, 1.0]);
                (m, k0, c0) = (vec![1.0], vec![5.0], vec![0.2]);
            }
            2 => (n, m, k0, c0) = (2, vec![1.0; 2], vec![5.0; 2], vec![0.3; 2]),
            3 | 4 => {
                (n, structure, bw0, p0) = (1, Structure::BoucWenForce, [0.0, 0.0, 2.0], 1e8);
                (m, k0, c0) = (vec![125.53], vec![10e3], vec![100.0]);
            }
            5 | 6 => (n, m, k0, c0, p0) = (2, vec![1.0; 2], vec![5.0; 2], vec![0.2; 2], 1e10),
            _ => {
                (n, m, k0, c0, p0) = (3, vec![98.3; 3], vec![120.0; 3], vec![20.0; 3], 1e20);
                unknown = 3;
            }
        }
        let monitor = Monitor {
            sensor_check: match self.int(vr::SENSOR_CHECK) {
                0 => false,
                1 => true,
                c => return Err(err(format!("sensor_check = {c} is not 0 or 1"))),
            },
            stuck_window: self.real(vr::STUCK_WINDOW),
            alarm: AlarmSettings {
                threshold: self.real(vr::ALARM_THRESHOLD),
                z: self.real(vr::ALARM_Z),
                hold: self.real(vr::ALARM_HOLD),
                k_ref: self.par.k_ref[..n].to_vec(),
            },
        };
        Ok(Settings {
            monitor,
            algorithm,
            input_timing,
            structure,
            m,
            k0,
            c0,
            bw0,
            hysteresis: self.int(vr::HYSTERESIS) == 1,
            unknown_floor: unknown,
            p0,
            lambda_sff: self.real(vr::LAMBDA_SFF),
            fc: self.real(vr::FC),
            sigma_a: self.real(vr::SIGMA_A),
            sigma_ag: self.real(vr::SIGMA_AG),
            noise_ratio: self.real(vr::NOISE_RATIO),
            seed: self.int(vr::SEED) as u64,
            bias_compensation: match self.int(vr::BIAS_COMPENSATION) {
                0 => false,
                1 => true,
                b => return Err(err(format!("bias_compensation = {b} is not 0 or 1"))),
            },
            excitation_aware: match self.int(vr::UPDATE) {
                0 => false,
                1 => true,
                u => {
                    return Err(err(format!(
                        "update = {u} is not 0 (thesis) or 1 (excitation-aware)"
                    )))
                }
            },
        })
    }

    fn slot(&mut self, v: ValueRef) -> Option<&mut f64> {
        let i = (v % 100) as usize;
        let arr = (1..=N_MAX).contains(&i);
        match v {
            vr::AG => Some(&mut self.ag),
            vr::NOISE_RATIO..=vr::STUCK_WINDOW => {
                Some(&mut self.par.reals[(v - vr::NOISE_RATIO) as usize])
            }
            _ if arr && v / 100 == vr::A_MEAS / 100 => Some(&mut self.a[i - 1]),
            _ if arr && v / 100 == vr::P / 100 => Some(&mut self.p[i - 1]),
            _ if arr && v / 100 == vr::M / 100 => Some(&mut self.par.m[i - 1]),
            _ if arr && v / 100 == vr::K0 / 100 => Some(&mut self.par.k0[i - 1]),
            _ if arr && v / 100 == vr::C0 / 100 => Some(&mut self.par.c0[i - 1]),
            _ if arr && v / 100 == vr::K_REF / 100 => Some(&mut self.par.k_ref[i - 1]),
            _ => None,
        }
    }

    fn output(&self, v: ValueRef) -> Option<f64> {
        let Some(o) = &self.online else {
            return Some(match v {
                vr::U_HAT => 0.0,
                vr::ALARM_FIRST_TIME => -1.0,
                vr::BETA_HAT => self.real(vr::BETA0),
                vr::GAMMA_HAT => self.real(vr::GAMMA0),
                vr::ALPHA_HAT => self.real(vr::ALPHA0),
                _ => {
                    let i = (v % 100) as usize;
                    match v / 100 {
                        3 => self.par.k0[i - 1],
                        4 => self.par.c0[i - 1],
                        5 | 6 => 1.0,
                        15 => -1.0,
                        _ => 0.0,
                    }
                }
            });
        };
        let e = o.estimates();
        let r = o.report();
        let n = e.k.len();
        let i = (v % 100) as usize;
        let get = |s: &[f64]| if i <= n { s[i - 1] } else { 0.0 };
        Some(match v {
            vr::U_HAT => e.u_hat,
            vr::ALARM_FIRST_TIME => r.alarm_first_time,
            vr::BETA_HAT => e.bw[0],
            vr::GAMMA_HAT => e.bw[1],
            vr::ALPHA_HAT => e.bw[2],
            _ => match v / 100 {
                3 => get(&e.k),
                4 => get(&e.c),
                5 => get(&e.lambda_k),
                6 => get(&e.lambda_c),
                7 => get(&e.x),
                8 => get(&e.v),
                12 => get(&e.sd_k),
                13 => get(&e.sd_c),
                15 if i > n => -1.0,
                15 => get(&r.alarm_time),
                16 => get(&r.alarm_size),
                17 => get(&r.alarm_confidence),
                _ => return None,
            },
        })
    }
}

impl IdentifierFmu {
    /// Sensor status, alarms and frozen flags (0 before initialisation and above n_storeys).
    fn integer_output(&self, v: ValueRef) -> Option<i32> {
        let i = (v % 100) as usize;
        let known = matches!(v, vr::N_BAD_SENSORS | vr::SENSOR_STATUS_AG | vr::ALARM_ANY)
            || ((1..=N_MAX).contains(&i) && (1..=3).contains(&(v / 100)));
        if !known {
            return None;
        }
        let Some(o) = &self.online else {
            return Some(0);
        };
        let r = o.report();
        let n = r.frozen.len();
        let flag = |s: &[bool]| i32::from(i <= n && s[i - 1]);
        Some(match v {
            vr::N_BAD_SENSORS => r.n_bad as i32,
            vr::SENSOR_STATUS_AG => r.status[n] as i32,
            vr::ALARM_ANY => i32::from(r.alarm_any),
            _ => match v / 100 {
                1 if i <= n => r.status[i - 1] as i32,
                1 => 0,
                2 => flag(&r.alarm),
                _ => flag(&r.frozen),
            },
        })
    }
}

fn is_output(v: ValueRef) -> bool {
    vr::VARIABLES.iter().any(|s| {
        s.value_reference == v
            && s.scalar_type == ScalarType::Real
            && s.causality == fmi2_export::Causality::Output
    })
}

impl Fmi2Model for IdentifierFmu {
    const MODEL_IDENTIFIER: &'static str = "identifier";
    const GUID: &'static str = "{5c1d7e2a-9b43-4f60-8a2e-3d6b1f9c0e47}";
    const VARIABLES: &'static [VariableSpec] = vr::VARIABLES;
    /// Get/set by `Clone`, serialisation by serde: the model holds its whole dynamic state
    /// by value.
    const FMU_STATE: Option<fmi2_export::FmuStateOps<Self>> = Some(fmi2_export::FmuStateOps::SERDE);

    fn instantiate(_ctx: &InstantiateContext) -> ModelResult<Self> {
        let mut s = Self {
            par: Params {
                ints: [0; 14],
                reals: [0.0; 13],
                m: [0.0; N_MAX],
                k_ref: [0.0; N_MAX],
                k0: [0.0; N_MAX],
                c0: [0.0; N_MAX],
            },
            ag: 0.0,
            a: [0.0; N_MAX],
            p: [0.0; N_MAX],
            online: None,
        };
        for spec in vr::VARIABLES {
            match spec.start {
                Start::Integer(v) => s.par.ints[spec.value_reference as usize] = v,
                Start::Real(v) => {
                    if let Some(x) = s.slot(spec.value_reference) {
                        *x = v;
                    }
                }
                _ => {}
            }
        }
        Ok(s)
    }

    fn exit_initialization(&mut self) -> ModelResult<()> {
        let s = self.settings()?;
        let mut o = Online::new(s).map_err(|e| err(format!("identifier: {e}")))?;
        o.initial_response(&self.a);
        self.online = Some(o);
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64) -> ModelResult<()> {
        let (a, ag, p) = (self.a, self.ag, self.p);
        let o = self.online.as_mut().ok_or_else(|| err("not initialised"))?;
        o.received(t, h, &a, ag, &p)
            .map_err(|e| err(format!("identifier at t = {t}: {e}")))
    }

    fn get_real(&self, v: ValueRef) -> ModelResult<f64> {
        if is_output(v) {
            return self
                .output(v)
                .ok_or_else(|| err(format!("no Real variable {v}")));
        }
        let i = (v % 100) as usize;
        match v {
            vr::AG => Ok(self.ag),
            vr::NOISE_RATIO..=vr::STUCK_WINDOW => Ok(self.real(v)),
            _ if (1..=N_MAX).contains(&i) => match v / 100 {
                1 => Ok(self.a[i - 1]),
                2 => Ok(self.p[i - 1]),
                9 => Ok(self.par.m[i - 1]),
                10 => Ok(self.par.k0[i - 1]),
                11 => Ok(self.par.c0[i - 1]),
                14 => Ok(self.par.k_ref[i - 1]),
                _ => Err(err(format!("no Real variable {v}"))),
            },
            _ => Err(err(format!("no Real variable {v}"))),
        }
    }

    fn set_real(&mut self, v: ValueRef, value: f64) -> ModelResult<()> {
        let frozen = self.online.is_some() && !(v == vr::AG || (v / 100 == 1 || v / 100 == 2));
        if frozen {
            return Err(err(format!(
                "value reference {v} is a parameter fixed after initialisation"
            )));
        }
        *self
            .slot(v)
            .ok_or_else(|| err(format!("no settable Real variable {v}")))? = value;
        Ok(())
    }

    fn get_integer(&self, v: ValueRef) -> ModelResult<i32> {
        if let Some(i) = vr::int_param_index(v) {
            return Ok(self.par.ints[i]);
        }
        self.integer_output(v)
            .ok_or_else(|| err(format!("no Integer variable {v}")))
    }

    fn set_integer(&mut self, v: ValueRef, value: i32) -> ModelResult<()> {
        if self.online.is_some() {
            return Err(err("Integer parameters are fixed after initialisation"));
        }
        let i = vr::int_param_index(v).ok_or_else(|| err(format!("no Integer parameter {v}")))?;
        self.par.ints[i] = value;
        Ok(())
    }
}

fmi2_export::export_fmi2!(IdentifierFmu);
