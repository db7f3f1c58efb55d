//! The FMU's parameters as set, and their checks at `fmi2ExitInitializationMode`: the
//! identifier's [`Config`] and the alarm's [`AlarmConfig`] with its baseline; an error names
//! the parameter.

use crate::err;
use crate::variables::{self as vr, N_BASELINE, N_FLOORS, N_MODES};
use fmi2_export::{ModelResult, ValueRef};
use modal_identifier::{AlarmConfig, Config, GuardConfig};

/// Real parameters with value references 1…14 (slot 7, the output `rms_a`, unused).
pub(crate) const N_REAL: usize = vr::LAST_REAL_PARAM as usize;

/// The parameters, as set.
#[derive(Debug, Clone, Copy, serde::Serialize, serde::Deserialize)]
pub(crate) struct Params {
    /// Real parameters with value references 1…14 (slot 7, the output `rms_a`, unused).
    pub reals: [f64; N_REAL],
    /// Integer parameters `decimation`, `order`, `seed`, `input_timing`.
    pub ints: [i32; vr::N_INT_PARAMS],
    pub sensor: [bool; N_FLOORS],
    pub baseline: [f64; N_BASELINE],
    /// The alarm's Real parameters, value references `ALARM_THRESHOLD..=ALARM_LAST_REAL`.
    pub alarm_reals: [f64; vr::N_ALARM_REAL],
    /// `alarm_monitored_mode`, `alarm_median`.
    pub alarm_ints: [i32; 2],
    /// `sensor_check`.
    pub sensor_check: bool,
    /// `force_group[j]`.
    pub force_group: [i32; N_FLOORS],
    /// `remove_device_response`.
    #[serde(default)]
    pub remove_device_response: bool,
}

impl Params {
    pub fn real(&self, v: ValueRef) -> f64 {
        self.reals[(v - vr::SAMPLE_PERIOD) as usize]
    }
    /// The slot of a Boolean parameter: `sensor_check`, `remove_device_response`,
    /// `sensor[i]`.
    pub fn bool_mut(&mut self, v: ValueRef) -> Option<&mut bool> {
        match v {
            vr::SENSOR_CHECK => Some(&mut self.sensor_check),
            vr::REMOVE_DEVICE_RESPONSE => Some(&mut self.remove_device_response),
            _ => crate::index(v, vr::SENSOR, N_FLOORS).map(|i| &mut self.sensor[i]),
        }
    }

    pub fn int(&self, v: ValueRef) -> i32 {
        self.ints[v as usize]
    }

    /// The identifier's settings, validated.
    pub fn config(&self) -> ModelResult<Config> {
        let timing = self.int(vr::INPUT_TIMING);
        if !(0..=1).contains(&timing) {
            return Err(err(format!(
                "input_timing = {timing} is not 0 (step start) or 1 (step end)"
            )));
        }
        let outputs = self.sensor.iter().filter(|&&s| s).count();
        if outputs == 0 {
            return Err(err(
                "no floor has sensor[i] = true: the identifier needs at least one accelerometer",
            ));
        }
        let dt = self.real(vr::SAMPLE_PERIOD);
        if dt <= 0.0 {
            return Err(err(format!("sample_period = {dt} s must be > 0")));
        }
        let cutoff = self.real(vr::CUTOFF);
        if !(cutoff > 0.0 && cutoff < 0.5 / dt) {
            return Err(err(format!(
                "cutoff = {cutoff} Hz must lie in (0, {}) Hz, below the Nyquist frequency of \
                 sample_period = {dt} s",
                0.5 / dt
            )));
        }
        let lambda = self.real(vr::LAMBDA);
        if !(lambda > 0.0 && lambda <= 1.0) {
            return Err(err(format!("lambda = {lambda} must lie in (0, 1]")));
        }
        let delta = self.real(vr::DELTA);
        if delta <= 0.0 {
            return Err(err(format!("delta = {delta} must be > 0")));
        }
        let (ratio, order) = (self.int(vr::DECIMATION), self.int(vr::ORDER));
        if ratio < 1 {
            return Err(err(format!("decimation = {ratio} must be >= 1")));
        }
        if order < 1 {
            return Err(err(format!("order = {order} must be >= 1")));
        }
        let b = &self.baseline;
        if !(b[0] > 0.0 && b.windows(2).all(|w| w[0] < w[1])) {
            return Err(err(format!(
                "baseline_f = {b:?} Hz must be positive and strictly ascending"
            )));
        }
        let (f_min, f_max) = (self.real(vr::F_MIN), self.real(vr::F_MAX));
        if !(f_min < b[0] && b[N_BASELINE - 1] < f_max) {
            return Err(err(format!(
                "the mode filter's band f_min = {f_min} Hz … f_max = {f_max} Hz must hold \
                 baseline_f = {b:?} Hz inside"
            )));
        }
        let zeta_max = self.real(vr::ZETA_MAX);
        if zeta_max <= 0.0 {
            return Err(err(format!("zeta_max = {zeta_max} must be > 0")));
        }
        let groups = self.force_groups()?.len();
        if groups > 0 && self.remove_device_response {
            return Err(err(
                "remove_device_response and force_group > 0 exclude each other: the device \
                 forces are either removed through the intact frame's model or fitted as ARX \
                 inputs"
                    .to_string(),
            ));
        }
        let scale = self.real(vr::FORCE_SCALE);
        if groups > 0 && !(scale.is_finite() && scale > 0.0) {
            return Err(err(format!(
                "force_scale = {scale} N must be finite and > 0"
            )));
        }
        let mut c = Config::chosen(outputs, b).with_forces(groups);
        c.force_scale = scale;
        c.filter.f_min = f_min;
        c.filter.f_max = f_max;
        c.filter.zeta_max = zeta_max;
        c.dt_in = dt;
        c.ratio = ratio as usize;
        c.cutoff = cutoff;
        c.order = order as usize;
        c.lambda = lambda;
        c.delta = delta;
        Ok(c)
    }

    /// The force channels: the storeys (0-based) summed into channel g = 1…G, validated
    /// (groups in 0…20, those used 1…G without gaps); empty without force inputs.
    pub fn force_groups(&self) -> ModelResult<Vec<Vec<usize>>> {
        let g = &self.force_group;
        if let Some(j) = g.iter().position(|&x| !(0..=N_FLOORS as i32).contains(&x)) {
            return Err(err(format!(
                "force_group[{}] = {} must lie in 0…{N_FLOORS}",
                j + 1,
                g[j]
            )));
        }
        let n = g.iter().copied().max().unwrap_or(0) as usize;
        let groups: Vec<Vec<usize>> = (1..=n)
            .map(|k| (0..N_FLOORS).filter(|&j| g[j] as usize == k).collect())
            .collect();
        if let Some(k) = groups.iter().position(|s| s.is_empty()) {
            return Err(err(format!(
                "force_group: group {} is empty but group {n} is used (the groups must be \
                 1…G without gaps)",
                k + 1
            )));
        }
        Ok(groups)
    }

    /// The bad-sensor check's settings, validated.
    pub fn guard(&self) -> ModelResult<GuardConfig> {
        let g = GuardConfig {
            check: self.sensor_check,
            stuck_window: self.real(vr::SENSOR_STUCK_WINDOW),
            resettle: self.real(vr::SENSOR_RESETTLE),
            readmit: self.real(vr::SENSOR_READMIT),
        };
        g.validate().map_err(|e| {
            err(format!(
                "{e} (parameters sensor_stuck_window, sensor_resettle, sensor_readmit)"
            ))
        })?;
        Ok(g)
    }

    /// The alarm's settings and baseline, validated.
    pub fn alarm(&self) -> ModelResult<(AlarmConfig, f64)> {
        let a = |v: ValueRef| self.alarm_reals[(v - vr::ALARM_THRESHOLD) as usize];
        let mode = self.alarm_ints[0];
        if !(1..=N_MODES as i32).contains(&mode) {
            return Err(err(format!(
                "alarm_monitored_mode = {mode} must lie in 1…{N_MODES}"
            )));
        }
        let c = AlarmConfig {
            modes: vec![(mode - 1) as usize],
            threshold: a(vr::ALARM_THRESHOLD),
            z_min: a(vr::ALARM_Z_MIN),
            hold: a(vr::ALARM_HOLD),
            a_min: a(vr::ALARM_A_MIN),
            gate_time: a(vr::ALARM_GATE_TIME),
            settle: a(vr::ALARM_SETTLE),
            window: a(vr::ALARM_WINDOW),
            sd_min: a(vr::ALARM_SD_MIN),
            median: usize::try_from(self.alarm_ints[1]).unwrap_or(0),
            sd_max: a(vr::ALARM_SD_MAX),
        };
        // the crate's messages name the setting; add the parameter names
        c.validate().map_err(|e| {
            err(format!(
                "{e} (parameters alarm_threshold, alarm_z_min, alarm_hold, alarm_a_min, \
                 alarm_gate_time, alarm_settle, alarm_window, alarm_sd_min, alarm_median, alarm_sd_max)"
            ))
        })?;
        let f = a(vr::ALARM_BASELINE_F);
        if !(f.is_finite() && f >= 0.0) {
            return Err(err(format!(
                "alarm_baseline_f = {f} Hz must be finite and >= 0 (0 = learn it)"
            )));
        }
        Ok((c, f))
    }
}
