//! TSKInv (law 5): the inverse TSK model of thesis §4.4.2.2 (crate `tsk-fuzzy`, JSON format
//! docs/tsk-model-format.md) maps the desired force to a command voltage, per storey.
//!
//! The model is trained for **one device** (forces in kN); storey i with n_i devices feeds
//! it `F_d = f_des,i / n_i` and `F_MR = f_i / n_i` and sends its voltage to the whole group,
//! clamped to [0, V_max].
//!
//! **Features** are built in exactly the order of the file's `inputs[]`, each named
//! `signal(T)` or `signal(T-k)` with the lag k in units of `meta.lag_unit_s` (0.005 s when
//! absent), converted to control periods (k·lag_unit / dt_control must be an integer):
//!
//! | signal | meaning here |
//! |---|---|
//! | `xdd` | stroke acceleration: backward difference of the measured stroke velocity dv_i |
//! | `xd`, `x` | measured stroke velocity dv_i, stroke d_i |
//! | `Fd` | desired force per device (LQG, this sample) |
//! | `Fmr`, `F` | device force: measured f_i / n_i, or the forward TSK model's prediction |
//! | `v` | command voltage sent |
//!
//! **Time.** T is the instant the voltage takes effect, one control period after the
//! sample (the LQG force is the prediction for that instant, [`crate::lqg`]): a signal at
//! T − j, j ≥ 1, is the sample j − 1 periods back (`Fmr(T-1)` = the force measured now);
//! measured signals at T itself are not available and take the latest sample; `Fd(T)` is
//! the desired force just computed. Before the history fills, earlier samples are 0 (at rest).
//!
//! **Forward model** (optional): a TSK model of the device force (output in kN); when given,
//! its prediction for the period that ends at the sample replaces the measured force in
//! `Fmr`/`F` (force feedback without a load cell). Its features use the same signals, with
//! `v(T)` the voltage just sent.

use std::path::Path;
use tsk_fuzzy::model::{Evaluator, TskModel};

/// Signals a feature can read.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Signal {
    Accel,
    Velocity,
    Stroke,
    DesiredForce,
    Force,
    Voltage,
}

/// One model input: signal, lag in control periods, scale from SI to the model's unit.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Feature {
    pub signal: Signal,
    pub lag: usize,
    pub scale: f64,
}

/// A loaded TSK model with its feature map.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct TskMap {
    pub name: String,
    pub features: Vec<Feature>,
    pub eval: Evaluator,
    /// Output scale to SI (kN → N for a force model, 1 for volts).
    pub out_scale: f64,
}

fn unit_scale(unit: &str, what: &str) -> Result<f64, String> {
    Ok(match unit {
        "kN" => 1e-3,
        "N" | "m" | "m/s" | "m/s2" | "m/s^2" | "V" => 1.0,
        _ => return Err(format!("{what}: unit {unit:?} not understood")),
    })
}

/// Parse `name(T)` / `name(T-k)` into the signal and the lag in lag units.
pub fn parse_name(name: &str) -> Result<(Signal, usize), String> {
    let bad = || format!("input {name:?}: expected signal(T) or signal(T-k)");
    let (sig, rest) = name.split_once('(').ok_or_else(bad)?;
    let inner = rest.strip_suffix(')').ok_or_else(bad)?;
    let lag = match inner.strip_prefix('T').ok_or_else(bad)? {
        "" => 0,
        s => s
            .strip_prefix('-')
            .and_then(|k| k.parse::<usize>().ok())
            .ok_or_else(bad)?,
    };
    let signal = match sig {
        "xdd" => Signal::Accel,
        "xd" => Signal::Velocity,
        "x" => Signal::Stroke,
        "Fd" => Signal::DesiredForce,
        "Fmr" | "F" => Signal::Force,
        "v" => Signal::Voltage,
        _ => return Err(format!("input {name:?}: unknown signal {sig:?}")),
    };
    Ok((signal, lag))
}

impl TskMap {
    /// Build the feature map of `model` for the control period `dt`; `inverse`: the output
    /// must be a voltage, else a force.
    pub fn new(model: &TskModel, dt: f64, inverse: bool, name: &str) -> Result<Self, String> {
        let lag_unit = model
            .meta
            .get("lag_unit_s")
            .and_then(|v| v.as_f64())
            .unwrap_or(0.005);
        let mut features = Vec::with_capacity(model.inputs.len());
        for inp in &model.inputs {
            let (signal, k) = parse_name(&inp.name)?;
            let steps = k as f64 * lag_unit / dt;
            let lag = steps.round();
            if (steps - lag).abs() > 1e-6 * steps.max(1.0) {
                return Err(format!(
                    "input {:?}: lag {k} × {lag_unit} s is not a multiple of dt_control = {dt} s",
                    inp.name
                ));
            }
            if inverse && signal == Signal::Voltage {
                return Err(format!(
                    "input {:?}: an inverse model cannot read v",
                    inp.name
                ));
            }
            if !inverse && signal == Signal::DesiredForce {
                return Err(format!(
                    "input {:?}: a forward model cannot read Fd",
                    inp.name
                ));
            }
            features.push(Feature {
                signal,
                lag: lag as usize,
                scale: unit_scale(&inp.unit, &inp.name)?,
            });
        }
        let out_unit = &model.output.unit;
        let out_scale = if inverse {
            if out_unit != "V" {
                return Err(format!(
                    "inverse model output unit {out_unit:?}, want \"V\""
                ));
            }
            1.0
        } else {
            1.0 / unit_scale(out_unit, "output")?
        };
        if !inverse && out_unit == "V" {
            return Err("forward model output must be a force".into());
        }
        Ok(Self {
            name: name.to_owned(),
            features,
            eval: model.evaluator(),
            out_scale,
        })
    }

    /// Load a model file.
    pub fn load(path: &Path, dt: f64, inverse: bool) -> Result<Self, String> {
        let m = TskModel::load(path)?;
        Self::new(&m, dt, inverse, &path.display().to_string())
    }

    /// Longest history needed [control periods].
    pub fn max_lag(&self) -> usize {
        self.features.iter().map(|f| f.lag).max().unwrap_or(0)
    }
}

/// The TSKInv models (shared by the storeys).
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct TskInv {
    pub inverse: TskMap,
    pub forward: Option<TskMap>,
}

/// History length kept per signal (covers every lag of both models).
fn hist_len(t: &TskInv) -> usize {
    t.inverse
        .max_lag()
        .max(t.forward.as_ref().map_or(0, |f| f.max_lag()))
        + 1
}

/// Per-storey state of TSKInv: ring buffers of the per-device signals (index 0 = latest
/// sample).
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct TskState {
    len: usize,
    head: usize,
    filled: usize,
    /// [accel, velocity, stroke, desired force, force, voltage] × len.
    buf: Vec<[f64; 6]>,
    prev_dv: f64,
    /// Forward prediction of the force at the current sample (per device) [N].
    fwd_force: f64,
    x: Vec<f64>,
}

fn slot(s: Signal) -> usize {
    match s {
        Signal::Accel => 0,
        Signal::Velocity => 1,
        Signal::Stroke => 2,
        Signal::DesiredForce => 3,
        Signal::Force => 4,
        Signal::Voltage => 5,
    }
}

impl TskState {
    pub fn new(t: &TskInv) -> Self {
        let len = hist_len(t);
        let d = t
            .inverse
            .features
            .len()
            .max(t.forward.as_ref().map_or(0, |f| f.features.len()));
        Self {
            len,
            head: 0,
            filled: 0,
            buf: vec![[0.0; 6]; len],
            prev_dv: 0.0,
            fwd_force: 0.0,
            x: vec![0.0; d],
        }
    }

    /// Entry `e` samples back from the latest (0 = this sample); 0 before the start.
    fn entry(&self, s: Signal, e: usize) -> f64 {
        if e >= self.filled {
            return 0.0;
        }
        self.buf[(self.head + self.len - e) % self.len][slot(s)]
    }

    /// Features at T. Entry e holds the measurements at t_k − e·dt (= T − (e + 1)) and the
    /// desired force and voltage computed then, which refer to T − e.
    fn features(&mut self, map: &TskMap, v_now: f64) {
        for (k, f) in map.features.iter().enumerate() {
            let val = match (f.signal, f.lag) {
                (Signal::Voltage, 0) => v_now,
                (Signal::DesiredForce | Signal::Voltage, j) => self.entry(f.signal, j),
                (s, j) => self.entry(s, j.max(1) - 1),
            };
            self.x[k] = val * f.scale;
        }
    }

    /// One sample of storey i: per-device desired force `fd`, measured per-device force
    /// `f`, stroke `d`, stroke velocity `dv`; returns the voltage in [0, v_max].
    #[allow(clippy::too_many_arguments)]
    pub fn sample_mut(
        &mut self,
        t: &TskInv,
        fd: f64,
        f: f64,
        d: f64,
        dv: f64,
        dt: f64,
        v_max: f64,
    ) -> f64 {
        let accel = if self.filled == 0 {
            0.0
        } else {
            (dv - self.prev_dv) / dt
        };
        self.prev_dv = dv;
        let force = if t.forward.is_some() {
            self.fwd_force
        } else {
            f
        };
        // Push the latest sample (the voltage slot is written below).
        self.head = (self.head + 1) % self.len;
        self.buf[self.head] = [accel, dv, d, fd, force, 0.0];
        self.filled = (self.filled + 1).min(self.len);
        self.features(&t.inverse, 0.0);
        let d_in = t.inverse.features.len();
        let raw = t.inverse.eval.eval(&self.x[..d_in]) * t.inverse.out_scale;
        let v = if raw.is_finite() {
            raw.clamp(0.0, v_max)
        } else {
            0.0
        };
        if let Some(fw) = &t.forward {
            self.features(fw, v);
            let n = fw.features.len();
            let p = fw.eval.eval(&self.x[..n]) * fw.out_scale;
            self.fwd_force = if p.is_finite() { p } else { 0.0 };
        }
        // The voltage of this sample acts at T: it is v(T−1) for the next sample.
        self.buf[self.head][5] = v;
        v
    }
}
