//! Monitoring around an identifier: the sensor checks ([`crate::sensors`]) before the
//! update, the values it may use, and the damage alarm ([`crate::alarm`]) after it.
//!
//! Per sample: each channel is checked on the value as received; an excluded `a_meas[i]` is
//! replaced by `ag` (relative acceleration 0) and an excluded `ag` by 0 — values only the
//! integrators of the RLS family and the Kalman prediction see, never as data of a row
//! that is used ([`crate::masked`]). Known loads `p[i]` that are not finite are taken as 0.

use crate::alarm::{AlarmSettings, Alarms};
use crate::sensors::{Sensors, Status, STUCK_WINDOW};

/// Monitoring settings.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct Monitor {
    /// Check stuck and saturated channels (non-finite values are always excluded).
    pub sensor_check: bool,
    /// Stuck window \[s\].
    pub stuck_window: f64,
    pub alarm: AlarmSettings,
}

impl Default for Monitor {
    fn default() -> Self {
        Self {
            sensor_check: true,
            stuck_window: STUCK_WINDOW,
            alarm: AlarmSettings::default(),
        }
    }
}

/// What the monitor reports after a sample.
#[derive(Debug, Clone, Default, serde::Serialize, serde::Deserialize)]
pub struct Report {
    /// Per channel `a_meas[0..n]`, then `ag`.
    pub status: Vec<Status>,
    pub n_bad: usize,
    /// Storeys whose k̂, ĉ were held at this sample.
    pub frozen: Vec<bool>,
    pub alarm: Vec<bool>,
    pub alarm_time: Vec<f64>,
    pub alarm_size: Vec<f64>,
    pub alarm_confidence: Vec<f64>,
    pub alarm_any: bool,
    pub alarm_first_time: f64,
}

/// The values an identifier may use at one sample.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct Clean {
    pub a: Vec<f64>,
    pub ag: f64,
    pub p: Vec<f64>,
    /// Usable now (`a_meas`…, `ag`).
    pub ok: Vec<bool>,
    /// Usable and healthy for the recovery time (RLS family).
    pub ok_settled: Vec<bool>,
    /// Time since `ag` was last excluded \[s\].
    pub ag_quiet: f64,
}

#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct Watch {
    sensors: Sensors,
    last_bad: Vec<f64>,
    alarms: Option<Alarms>,
    settings: AlarmSettings,
    kalman: bool,
    pub report: Report,
}

impl Watch {
    /// `kalman`: the identifier is a Kalman filter.
    pub fn new(n: usize, m: &Monitor, kalman: bool) -> Self {
        Self {
            sensors: Sensors::new(n, m.stuck_window, m.sensor_check),
            last_bad: vec![f64::NEG_INFINITY; n + 1],
            alarms: None,
            settings: m.alarm.clone(),
            kalman,
            report: Report {
                status: vec![Status::Ok; n + 1],
                frozen: vec![false; n],
                alarm: vec![false; n],
                alarm_time: vec![-1.0; n],
                alarm_size: vec![0.0; n],
                alarm_confidence: vec![0.0; n],
                alarm_first_time: -1.0,
                ..Default::default()
            },
        }
    }

    /// Check the sample at `t`; `recover` is the time a channel must be healthy again before
    /// the RLS family uses it.
    pub fn inputs(
        &mut self,
        t: f64,
        dt: f64,
        a: &[f64],
        ag: f64,
        p: &[f64],
        recover: f64,
    ) -> Clean {
        let n = self.last_bad.len() - 1;
        let ok = self.sensors.check(t, dt, a, ag);
        for (i, &o) in ok.iter().enumerate() {
            if !o {
                self.last_bad[i] = t;
            }
        }
        let ok_settled = (0..=n)
            .map(|i| ok[i] && t - self.last_bad[i] > recover)
            .collect();
        let ag_c = if ok[n] { ag } else { 0.0 };
        self.report.status = self.sensors.ch.iter().map(|c| c.status).collect();
        self.report.n_bad = self.sensors.n_bad();
        Clean {
            a: (0..n).map(|i| if ok[i] { a[i] } else { ag_c }).collect(),
            ag: ag_c,
            p: p[..n]
                .iter()
                .map(|v| if v.is_finite() { *v } else { 0.0 })
                .collect(),
            ag_quiet: t - self.last_bad[n],
            ok,
            ok_settled,
        }
    }

    /// Per channel, the samples before the last one to process again without it.
    pub fn redo(&self) -> Vec<usize> {
        self.sensors.ch.iter().map(|c| c.redo).collect()
    }

    /// Mark channels `chs` excluded in `c` (the sample at `t`), as [`Watch::inputs`] would.
    pub fn exclude(&mut self, c: &mut Clean, chs: &[usize], t: f64) {
        let n = self.last_bad.len() - 1;
        for &i in chs {
            self.last_bad[i] = t;
            c.ok[i] = false;
            c.ok_settled[i] = false;
        }
        if chs.contains(&n) {
            c.ag = 0.0;
            c.ag_quiet = 0.0;
        }
        for i in 0..n {
            if !c.ok[i] {
                c.a[i] = c.ag;
            }
        }
    }

    /// After the update: the alarm from the estimates, with `frozen` storeys and the
    /// power `y2` of the used accelerations.
    pub fn after(&mut self, t: f64, dt: f64, k: &[f64], sd: &[f64], frozen: Vec<bool>, y2: f64) {
        let n = k.len();
        let (s, kf) = (self.settings.clone(), self.kalman);
        let al = self.alarms.get_or_insert_with(|| Alarms::new(n, dt, s, kf));
        al.step(t, dt, k, sd, &frozen, y2);
        let r = &mut self.report;
        r.frozen = frozen;
        for (i, st) in al.storeys.iter().enumerate() {
            r.alarm[i] = st.alarm;
            r.alarm_time[i] = st.time;
            r.alarm_size[i] = st.size;
            r.alarm_confidence[i] = st.confidence;
        }
        (r.alarm_any, r.alarm_first_time) = al.overall();
    }

    /// The baselines (None: not yet).
    pub fn k_ref(&self) -> Vec<Option<f64>> {
        self.alarms
            .as_ref()
            .map(|a| a.storeys.iter().map(|s| s.k_ref).collect())
            .unwrap_or_default()
    }
}
