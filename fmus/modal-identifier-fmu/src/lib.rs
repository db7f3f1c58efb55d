//! The `modal_identifier` FMU: a thin FMI 2.0 Co-Simulation adapter over
//! [`modal_identifier::Identifier`] (prefilter + decimation, multi-output ARX by RLS, modal
//! frequencies and damping; see that crate's docs).
//!
//! The variable table is in [`variables`]; the contract is
//! `model-descriptions/modal_identifier.xml`. Parameters are read and validated at
//! `fmi2ExitInitializationMode`, where the identifier is built; a bad combination is an
//! fmi2Error there with a message naming the parameter (no floor with `sensor[i]`, `lambda`
//! outside (0, 1], `delta` ≤ 0, `cutoff` at or above the Nyquist frequency 1/(2
//! `sample_period`), `baseline_f` not ascending and positive or not strictly inside
//! (`f_min`, `f_max`), `zeta_max` ≤ 0, `input_timing` not 0/1).
//! `decimation`, `order` and the other bounds of the table are enforced when they are set.
//!
//! Discrete, sampled: the identifier samples at `t0 + n·sample_period` (t0 the experiment's
//! start) and calls [`Identifier::push`] once per sample; `fmi2DoStep(t, h)` takes the
//! samples in [t, t + h) with the inputs held (zero-order hold), so the intended use, `h` =
//! `sample_period`, is one sample per step; a longer step repeats the held inputs (several
//! samples), a shorter one takes a sample only in the steps that contain a sample time. The
//! inputs of a step are, with `input_timing` = 0, those set before it (the measurements at
//! t); with 1, those set one step earlier (at the first step those set during
//! initialisation): a Gauss–Seidel master that sets the structure's values at t + h before
//! stepping the identifier then feeds it the same sequence as the Jacobi exchange. Only the
//! floors with `sensor[i]` are read, ascending; `noise_rms` (`ag_noise_rms`) adds white
//! Gaussian noise of that RMS to each read floor
//! channel (to `ag`), drawn from one Box–Muller stream of `seed`, floors first, then `ag`
//! (no draw for a zero RMS). Inputs are finite: the export layer refuses a non-finite value
//! at `fmi2SetReal` (fmi2Error, the input keeps its previous value). Finite inputs so large
//! that the filters or the RLS overflow (beyond ≈ 1e150 m/s²) are not an error either: the
//! modes are then reported not identified (0, 0, false), never NaN.
//!
//! Outputs change only inside `fmi2DoStep`: after each identifier update (every
//! `decimation` samples) `f_est[k]`, `zeta_est[k]`, `identified[k]` are the tracked modes
//! k = 1…3 (0, 0, false when mode k has no physical pole in its band), `updates` the RLS
//! steps so far, `rms_a` the RMS of the read floor channels over that update's samples.
//!
//! Damage alarm: after each identifier update the adapter calls
//! [`FrequencyAlarm::update`]`(t, identifier, rms_a)` once, with `t = t0 + n·sample_period`
//! the time of the sample that completed the update; the `alarm*` outputs are its
//! [`modal_identifier::AlarmState`] (size `d = 1 − (f̂/f_ref)²`, confidence `z = d / s`,
//! hold, excitation gate and baseline window as documented there). The `alarm_*`
//! parameters are the fields of [`modal_identifier::AlarmConfig`] (one monitored mode, `alarm_monitored_mode`,
//! 1-based) and `alarm_baseline_f` its `f_ref` (0: learnt from the first `alarm_settle` +
//! `alarm_window` seconds of excited data with the mode identified — the structure must be
//! intact then; with devices acting on it learn it, do not give the bare frame's value).
//! `alarm_sd_max` bounds the baseline window's scatter: a window that wandered more slides
//! on and the alarm is not ready until one does not.
//! A bad alarm setting is an fmi2Error at `fmi2ExitInitializationMode` naming it.
//!
//! Bad sensors: each sample's read floor channels and `ag` are checked as received (before
//! the internal noise) by [`modal_identifier::Guarded`]: with `sensor_check` a run of
//! identical samples (stuck, reported after `sensor_stuck_window`) or plateaus at the
//! channel's peak (saturated), and always a non-finite value, excludes the channel; the
//! identifier restarts on the other floors (same decimation phase; `updates` counts on) and
//! reports the modes not identified for `sensor_resettle` s, so the alarm sees no data (its
//! timer resets, its baseline is kept). An excluded `ag` stops the identification. An
//! excluded channel whose samples pass the check without a break for `sensor_readmit` s
//! (doubled at each further readmission of that channel; 0: never) is readmitted, and the
//! identifier restarts with it the same way. Outputs `sensor_status[i]` (0 ok or not read,
//! 1 stuck, 2 saturated, 3 non-finite, now), `sensor_excluded[i]` (now), `ag_status`,
//! `sensors_excluded` (now);
//! `rms_a` is over the floors in use. The noise is drawn for every read floor, excluded or
//! not. Without a bad channel every output is the unguarded identifier's bit for bit.
//!
//! Device forces as inputs: with `force_group[j]` = g > 0 the measured storey force
//! `f_dev[j]` is summed into force channel g (groups 1…G without gaps); the G channels,
//! divided by `force_scale`, are inputs of the ARX model besides `ag`
//! ([`modal_identifier::Identifier::push_forces`]), so devices whose force is measured are
//! known inputs, not part of the identified dynamics (the poles are the bare frame's). The
//! forces are read as given (no noise added, no bad-sensor check). With every
//! `force_group[j]` = 0 (the default) `f_dev` is not read and every output is the
//! force-free identifier's bit for bit. A group outside 0…20 or a gap is an fmi2Error at
//! `fmi2ExitInitializationMode`.
//!
//! Device response removed: with `remove_device_response` every `f_dev[j]` (j = 1…20) is
//! read, drives the intact benchmark frame's floor model ([`device_model`]) and its
//! force-driven absolute accelerations at the read floors are subtracted from the read
//! channels (after the bad-sensor check, which sees the channels as received, and after the
//! internal noise), so the identified model is the bare frame's whatever the devices do
//! ([`modal_identifier::device_response`]; the forces are taken linear between samples). It
//! excludes `force_group` (an fmi2Error at `fmi2ExitInitializationMode`).
//!
//! FMU state: get/set by `Clone` (the model holds its whole state by value), serialisation
//! by serde (`canSerializeFMUstate` true; postcard, every f64 bit for bit).

pub mod device_model;
mod params;
pub mod variables;

use fmi2_export::{
    Experiment, Fmi2Model, InstantiateContext, ModelError, ModelResult, ScalarType, Start,
    ValueRef, VariableSpec,
};
use modal_identifier::{DeviceResponse, FrequencyAlarm, Guarded, Identifier};
use params::Params;
use params::N_REAL;
use rng::{NormalPairs, SplitMix64};
use variables::{self as vr, N_BASELINE, N_FLOORS, N_MODES};

/// One sample of the inputs.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
struct Sample {
    ag: f64,
    a: [f64; N_FLOORS],
    /// The storeys' device forces `f_dev[j]`.
    f: [f64; N_FLOORS],
}

/// The running identifier and what the adapter adds around it.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
struct Running {
    /// The identifier behind the bad-sensor check.
    guard: Guarded,
    alarm: FrequencyAlarm,
    /// The floors read (0-based), ascending.
    floors: Vec<usize>,
    /// The read floor samples of this step (reused buffer).
    y: Vec<f64>,
    /// The storeys (0-based) summed into each force channel (empty: no force inputs).
    groups: Vec<Vec<usize>>,
    /// The force channels of this step (reused buffer).
    fsum: Vec<f64>,
    /// `remove_device_response`: the intact frame's response to `f_dev` at the read floors.
    #[serde(default)]
    device: Option<DeviceResponse>,
    noise: NormalPairs<SplitMix64>,
    /// Index n of the next sample time t0 + n·sample_period.
    next: u64,
    rms_a: f64,
}

/// The FMU's model.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct ModalIdentifierFmu {
    par: Params,
    inputs: Sample,
    /// `input_timing` = 1: the inputs set one step earlier.
    held: Sample,
    /// The experiment's start t0 (`fmi2SetupExperiment`).
    start_time: f64,
    run: Option<Running>,
}

pub(crate) fn err(m: impl Into<String>) -> ModelError {
    ModelError::new(m)
}

/// The 0-based index of `v` in the family `base + 1 ..= base + n`.
fn index(v: ValueRef, base: ValueRef, n: usize) -> Option<usize> {
    (base + 1..=base + n as ValueRef)
        .contains(&v)
        .then(|| (v - base - 1) as usize)
}

impl ModalIdentifierFmu {
    fn fixed_after_init(&self, v: ValueRef) -> ModelResult<()> {
        if self.run.is_some() {
            Err(err(format!(
                "value reference {v} is a parameter fixed after initialisation"
            )))
        } else {
            Ok(())
        }
    }

    /// The tracked mode k (0-based) of the last update, if identified with finite values.
    fn mode(&self, k: usize) -> Option<(f64, f64)> {
        let r = self.run.as_ref()?;
        let (f, z) = (r.guard.frequency(k), r.guard.damping(k));
        (f.is_finite() && z.is_finite()).then_some((f, z))
    }

    fn real_param_mut(&mut self, v: ValueRef) -> Option<&mut f64> {
        if (vr::SAMPLE_PERIOD..=vr::LAST_REAL_PARAM).contains(&v) && v != vr::RMS_A {
            return Some(&mut self.par.reals[(v - vr::SAMPLE_PERIOD) as usize]);
        }
        if (vr::ALARM_THRESHOLD..=vr::ALARM_LAST_REAL).contains(&v) {
            return Some(&mut self.par.alarm_reals[(v - vr::ALARM_THRESHOLD) as usize]);
        }
        index(v, vr::BASELINE_F, N_BASELINE).map(|k| &mut self.par.baseline[k])
    }

    fn int_param_mut(&mut self, v: ValueRef) -> Option<&mut i32> {
        if (vr::ALARM_MONITORED_MODE..=vr::ALARM_MEDIAN).contains(&v) {
            return Some(&mut self.par.alarm_ints[(v - vr::ALARM_MONITORED_MODE) as usize]);
        }
        if let Some(j) = index(v, vr::FORCE_GROUP, N_FLOORS) {
            return Some(&mut self.par.force_group[j]);
        }
        self.par.ints.get_mut(v as usize)
    }

    /// The alarm's outputs of the last update.
    fn alarm_state(&self) -> Option<&modal_identifier::AlarmState> {
        self.run.as_ref().map(|r| r.alarm.state())
    }

    fn input_mut(&mut self, v: ValueRef) -> Option<&mut f64> {
        if v == vr::AG {
            return Some(&mut self.inputs.ag);
        }
        if let Some(j) = index(v, vr::F_DEV, N_FLOORS) {
            return Some(&mut self.inputs.f[j]);
        }
        index(v, vr::A_MEAS, N_FLOORS).map(|i| &mut self.inputs.a[i])
    }
}

impl Running {
    /// One sample (at time `t`) into the identifier: read the sensor floors, check the
    /// channels as received, add the noise, push; after an identifier update, one alarm
    /// step with the guarded frequencies (not identified while the identifier resettles
    /// after a sensor was excluded).
    fn push(&mut self, t: f64, s: &Sample, noise_rms: f64, ag_noise_rms: f64) {
        for (y, &f) in self.y.iter_mut().zip(&self.floors) {
            *y = s.a[f];
        }
        self.guard.check(s.ag, &self.y);
        if noise_rms > 0.0 {
            // one draw per read floor, excluded or not: the stream does not depend on them
            for y in self.y.iter_mut() {
                *y += noise_rms * self.noise.normal();
            }
        }
        let mut ag = s.ag;
        if ag_noise_rms > 0.0 {
            ag += ag_noise_rms * self.noise.normal();
        }
        if let Some(d) = self.device.as_mut() {
            for (y, a) in self.y.iter_mut().zip(d.push(&s.f)) {
                *y -= a;
            }
        }
        let stepped = if self.groups.is_empty() {
            self.guard.push(ag, &self.y)
        } else {
            for (x, g) in self.fsum.iter_mut().zip(&self.groups) {
                *x = g.iter().map(|&j| s.f[j]).sum();
            }
            self.guard.push_forces(ag, &self.fsum, &self.y)
        };
        if stepped {
            self.rms_a = self.guard.rms();
            let f: Vec<f64> = (self.alarm.config.modes.iter())
                .map(|&k| self.guard.frequency(k))
                .collect();
            let dt = self.guard.identifier().map_or(1.0, |id| id.config.dt());
            self.alarm.step(t, dt, &f, self.rms_a);
        }
    }

    /// The guard's channel of floor `i` (0-based), if read.
    fn channel(&self, i: usize) -> Option<usize> {
        self.floors.iter().position(|&f| f == i)
    }
}

impl Fmi2Model for ModalIdentifierFmu {
    const MODEL_IDENTIFIER: &'static str = "modal_identifier";
    const GUID: &'static str = "{8e4b2c71-3d9a-4f05-b6e8-1a7c5d20f934}";
    const VARIABLES: &'static [VariableSpec] = vr::VARIABLES;
    /// Get/set by `Clone`, serialisation by serde: the model holds its whole dynamic state
    /// by value.
    const FMU_STATE: Option<fmi2_export::FmuStateOps<Self>> = Some(fmi2_export::FmuStateOps::SERDE);

    fn instantiate(_ctx: &InstantiateContext) -> ModelResult<Self> {
        let zero = Sample {
            ag: 0.0,
            a: [0.0; N_FLOORS],
            f: [0.0; N_FLOORS],
        };
        let mut m = Self {
            par: Params {
                reals: [0.0; N_REAL],
                ints: [0; vr::N_INT_PARAMS],
                sensor: [false; N_FLOORS],
                baseline: [0.0; N_BASELINE],
                alarm_reals: [0.0; vr::N_ALARM_REAL],
                alarm_ints: [0; 2],
                sensor_check: true,
                force_group: [0; N_FLOORS],
                remove_device_response: false,
            },
            inputs: zero,
            held: zero,
            start_time: 0.0,
            run: None,
        };
        for s in vr::VARIABLES {
            let v = s.value_reference;
            match (s.scalar_type, s.start) {
                (ScalarType::Real, Start::Real(x)) => {
                    if let Some(slot) = m.real_param_mut(v) {
                        *slot = x;
                    }
                }
                (ScalarType::Integer, Start::Integer(x)) => {
                    if let Some(slot) = m.int_param_mut(v) {
                        *slot = x;
                    }
                }
                (ScalarType::Boolean, Start::Boolean(b)) => {
                    if let Some(slot) = m.par.bool_mut(v) {
                        *slot = b;
                    }
                }
                _ => {}
            }
        }
        Ok(m)
    }

    fn exit_initialization(&mut self) -> ModelResult<()> {
        let config = self.par.config()?;
        let (alarm, baseline) = self.par.alarm()?;
        let guard = self.par.guard()?;
        let id = Identifier::new(config).map_err(|e| err(format!("modal identifier: {e}")))?;
        let guard = Guarded::new(id, guard).map_err(err)?;
        let alarm = FrequencyAlarm::new(alarm, &[baseline]).map_err(err)?;
        let floors: Vec<usize> = (0..N_FLOORS).filter(|&i| self.par.sensor[i]).collect();
        let groups = self.par.force_groups()?;
        let device = if self.par.remove_device_response {
            let model = device_model::benchmark_force_model().map_err(err)?;
            let h = self.par.real(vr::SAMPLE_PERIOD);
            Some(DeviceResponse::new(model, &floors, h).map_err(err)?)
        } else {
            None
        };
        self.run = Some(Running {
            device,
            guard,
            alarm,
            y: vec![0.0; floors.len()],
            fsum: vec![0.0; groups.len()],
            groups,
            floors,
            noise: NormalPairs::new(self.par.int(vr::SEED) as u32 as u64),
            next: 0,
            rms_a: 0.0,
        });
        self.held = self.inputs;
        Ok(())
    }

    fn setup_experiment(&mut self, e: &Experiment) -> ModelResult<()> {
        self.start_time = e.start_time;
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64) -> ModelResult<()> {
        let sample = if self.par.int(vr::INPUT_TIMING) == 1 {
            std::mem::replace(&mut self.held, self.inputs)
        } else {
            self.inputs
        };
        let dt = self.par.real(vr::SAMPLE_PERIOD);
        let (n, na) = (
            self.par.real(vr::NOISE_RMS),
            self.par.real(vr::AG_NOISE_RMS),
        );
        let end = t - self.start_time + h - 1e-9 * dt;
        let r = self
            .run
            .as_mut()
            .ok_or_else(|| err("fmi2DoStep before fmi2ExitInitializationMode"))?;
        while (r.next as f64) * dt < end {
            let ts = self.start_time + r.next as f64 * dt;
            r.push(ts, &sample, n, na);
            r.next += 1;
        }
        Ok(())
    }

    fn get_real(&self, v: ValueRef) -> ModelResult<f64> {
        if let Some(k) = index(v, vr::F_EST, N_MODES) {
            return Ok(self.mode(k).map_or(0.0, |m| m.0));
        }
        if let Some(k) = index(v, vr::ZETA_EST, N_MODES) {
            return Ok(self.mode(k).map_or(0.0, |m| m.1));
        }
        if v == vr::RMS_A {
            return Ok(self.run.as_ref().map_or(0.0, |r| r.rms_a));
        }
        if (vr::ALARM_TIME..=vr::ALARM_CURRENT_CONFIDENCE).contains(&v) {
            let Some(a) = self.alarm_state() else {
                return Ok(if v == vr::ALARM_TIME { -1.0 } else { 0.0 });
            };
            return Ok(match v {
                vr::ALARM_TIME => a.time,
                vr::ALARM_SIZE => a.size,
                vr::ALARM_CONFIDENCE => a.confidence,
                vr::ALARM_CURRENT_SIZE => a.current_size,
                _ => a.current_confidence,
            });
        }
        if (vr::ALARM_BASELINE..=vr::ALARM_READY_TIME).contains(&v) {
            let Some(r) = self.run.as_ref() else {
                return Ok(if v == vr::ALARM_READY_TIME { -1.0 } else { 0.0 });
            };
            let x = match v {
                vr::ALARM_BASELINE => r.alarm.baseline()[0],
                vr::ALARM_BASELINE_SD => r.alarm.window_sd()[0],
                _ => r.alarm.state().ready_time,
            };
            return Ok(if x.is_nan() { 0.0 } else { x });
        }
        if (vr::ALARM_THRESHOLD..=vr::ALARM_LAST_REAL).contains(&v) {
            return Ok(self.par.alarm_reals[(v - vr::ALARM_THRESHOLD) as usize]);
        }
        if v == vr::AG {
            return Ok(self.inputs.ag);
        }
        if let Some(i) = index(v, vr::A_MEAS, N_FLOORS) {
            return Ok(self.inputs.a[i]);
        }
        if let Some(j) = index(v, vr::F_DEV, N_FLOORS) {
            return Ok(self.inputs.f[j]);
        }
        if (vr::SAMPLE_PERIOD..=vr::LAST_REAL_PARAM).contains(&v) {
            return Ok(self.par.real(v));
        }
        if let Some(k) = index(v, vr::BASELINE_F, N_BASELINE) {
            return Ok(self.par.baseline[k]);
        }
        Err(err(format!("no Real variable with value reference {v}")))
    }

    fn set_real(&mut self, v: ValueRef, value: f64) -> ModelResult<()> {
        if let Some(x) = self.input_mut(v) {
            *x = value;
            return Ok(());
        }
        self.fixed_after_init(v)?;
        let slot = self
            .real_param_mut(v)
            .ok_or_else(|| err(format!("value reference {v} is not a settable Real")))?;
        *slot = value;
        Ok(())
    }

    fn get_integer(&self, v: ValueRef) -> ModelResult<i32> {
        if v == vr::UPDATES {
            let n = self.run.as_ref().map_or(0, |r| r.guard.steps());
            return Ok(i32::try_from(n).unwrap_or(i32::MAX));
        }
        if let Some(i) = index(v, vr::SENSOR_STATUS, N_FLOORS) {
            let r = self.run.as_ref();
            let s = r.and_then(|r| r.channel(i).map(|j| r.guard.status(j)));
            return Ok(s.map_or(0, |s| s as i32));
        }
        if v == vr::AG_STATUS {
            return Ok(self.run.as_ref().map_or(0, |r| r.guard.ag_status() as i32));
        }
        if v == vr::SENSORS_EXCLUDED {
            let n = self.run.as_ref().map_or(0, |r| r.guard.n_excluded());
            return Ok(i32::try_from(n).unwrap_or(i32::MAX));
        }
        if v == vr::ALARM_MODE || v == vr::ALARM_REGION {
            let a = self.alarm_state();
            let x = a.map_or(0, |a| {
                if v == vr::ALARM_MODE {
                    a.mode
                } else {
                    a.region
                }
            });
            return Ok(i32::try_from(x).unwrap_or(i32::MAX));
        }
        if (vr::ALARM_MONITORED_MODE..=vr::ALARM_MEDIAN).contains(&v) {
            return Ok(self.par.alarm_ints[(v - vr::ALARM_MONITORED_MODE) as usize]);
        }
        if let Some(j) = index(v, vr::FORCE_GROUP, N_FLOORS) {
            return Ok(self.par.force_group[j]);
        }
        self.par
            .ints
            .get(v as usize)
            .copied()
            .ok_or_else(|| err(format!("no Integer variable with value reference {v}")))
    }

    fn set_integer(&mut self, v: ValueRef, value: i32) -> ModelResult<()> {
        self.fixed_after_init(v)?;
        let slot = self
            .int_param_mut(v)
            .ok_or_else(|| err(format!("value reference {v} is not a settable Integer")))?;
        *slot = value;
        Ok(())
    }

    fn get_boolean(&self, v: ValueRef) -> ModelResult<bool> {
        if let Some(k) = index(v, vr::IDENTIFIED, N_MODES) {
            return Ok(self.mode(k).is_some());
        }
        if (vr::ALARM..=vr::ALARM_ACTIVE).contains(&v) {
            let a = self.alarm_state();
            return Ok(a.is_some_and(|a| match v {
                vr::ALARM => a.alarm,
                vr::ALARM_READY => a.ready,
                vr::ALARM_EXCITED => a.excited,
                _ => a.active,
            }));
        }
        if let Some(i) = index(v, vr::SENSOR_EXCLUDED, N_FLOORS) {
            let r = self.run.as_ref();
            return Ok(
                r.is_some_and(|r| r.channel(i).is_some_and(|j| r.guard.excluded(j).is_some()))
            );
        }
        let mut par = self.par; // a copy: the slot is read, not written
        par.bool_mut(v)
            .map(|b| *b)
            .ok_or_else(|| err(format!("no Boolean variable with value reference {v}")))
    }

    fn set_boolean(&mut self, v: ValueRef, value: bool) -> ModelResult<()> {
        self.fixed_after_init(v)?;
        let slot = (self.par.bool_mut(v))
            .ok_or_else(|| err(format!("value reference {v} is not a settable Boolean")))?;
        *slot = value;
        Ok(())
    }
}

fmi2_export::export_fmi2!(ModalIdentifierFmu);
