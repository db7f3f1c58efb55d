//! One uncontrolled frame run with the identifier beside it and the tangent truth read from
//! the same simulator every step ([`building::monitor_truth`], cached by active hinge set).
//!
//! Sensors: absolute floor accelerations `a_i = ü_i + ẍ_g` of the chosen floors and the
//! ground acceleration, each plus Gaussian white noise of RMS σ (seeded [`rng`] normals,
//! one stream for all channels); optionally one floor's sensor faulty ([`Fault`]). The
//! identifier runs behind the bad-sensor check ([`modal_identifier::guard`]): a faulty
//! channel is excluded (the run reports when), and without a fault the estimates are the
//! plain identifier's bit for bit.

use building::monitor_truth::{active_masks, Monitor, Truth};
use building::{response, FloorResponse, Frame, Params, Settings, Simulator};
use modal_identifier::{Config, GuardConfig, Guarded, Identifier};
use rng::{NormalPairs, SplitMix64};
use std::time::Instant;

/// Modes compared.
pub const K: usize = 3;

/// The sensors and noise of a run.
#[derive(Debug, Clone, PartialEq)]
pub struct Sensors {
    /// Measured floors, 1…20.
    pub floors: Vec<usize>,
    /// Noise RMS \[m/s²\] on every channel (floors and ground).
    pub noise_rms: f64,
    /// Seed of the noise.
    pub seed: u64,
    /// Seconds of ambient vibration before the record (the identifier runs continuously, so
    /// at the earthquake's start it has converged on the intact structure).
    pub prelude_s: f64,
    /// RMS of the ambient ground acceleration \[m/s²\] (white, seeded; elastic response).
    pub prelude_rms: f64,
    /// A faulty floor sensor (None: all sound).
    pub fault: Option<Fault>,
    /// The bad-sensor check ([`GuardConfig::check`]; false: only non-finite samples are
    /// caught, a stuck or clipped channel is used as it reads).
    pub check: bool,
    /// An excluded channel that has passed the check this long is readmitted \[s\]
    /// ([`GuardConfig::readmit`]; 0: never).
    pub readmit: f64,
}

/// How a floor accelerometer fails.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum FaultKind {
    /// Silent: holds the value it had at the onset.
    Stuck,
    /// Saturates: the reading (noise included) clipped at ±L \[m/s²\] (its range; applies
    /// over the whole run, the onset is ignored).
    Clipped(f64),
    /// Delivers NaN.
    NonFinite,
    /// Stuck for this long \[s\], then sound again.
    StuckFor(f64),
    /// Delivers NaN for this long \[s\], then sound again.
    NonFiniteFor(f64),
}

/// One faulty floor sensor.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Fault {
    /// The floor, one of the measured ones.
    pub floor: usize,
    /// How.
    pub kind: FaultKind,
    /// Onset, from the record's start \[s\] (negative: in the prelude).
    pub from: f64,
}

impl Sensors {
    /// The controller's accelerometers: floors 2, 4, …, 20; σ = 0.0294 m/s² (the
    /// controller's default 0.03 V at 10 V/g).
    pub fn controller() -> Self {
        Self {
            floors: (1..=10).map(|i| 2 * i).collect(),
            noise_rms: 0.03 * 9.80665 / 10.0,
            seed: 1,
            prelude_s: 60.0,
            prelude_rms: 0.3,
            fault: None,
            check: true,
            readmit: modal_identifier::guard::READMIT,
        }
    }
    /// All 20 floors, same noise.
    pub fn all_floors() -> Self {
        Self {
            floors: (1..=20).collect(),
            ..Self::controller()
        }
    }
}

/// One row per identifier step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Row {
    /// Time from the record's start \[s\] (negative in the ambient prelude).
    pub t: f64,
    /// Tangent truth f_1…f_K \[Hz\].
    pub truth: [f64; K],
    /// The truth smoothed by the identifier's own exponential window, \[Hz\].
    pub truth_window: [f64; K],
    /// Estimates f_1…f_K \[Hz\] (NaN: fewer physical modes).
    pub est: [f64; K],
    /// Estimated damping ratios.
    pub zeta: [f64; K],
    /// Hinge ends plastically loading in the last step.
    pub active: usize,
    /// Hinge ends yielded so far.
    pub yielded: usize,
    /// RMS of the measured floor accelerations over the last identifier step \[m/s²\].
    pub rms_y: f64,
}

/// The result of a run.
#[derive(Debug, Clone)]
pub struct Run {
    /// The rows.
    pub rows: Vec<Row>,
    /// Elastic frequencies (truth, no hinge active) \[Hz\].
    pub elastic: [f64; K],
    /// Wall seconds spent in [`Identifier::push`] (all samples).
    pub id_seconds: f64,
    /// Identifier steps.
    pub id_steps: usize,
    /// Floors whose sensor the check excluded, with the time of its first exclusion \[s
    /// from the record's start\], in the order excluded.
    pub excluded: Vec<(usize, f64)>,
    /// Floors readmitted after an exclusion, with the time \[s from the record's start\],
    /// in the order readmitted.
    pub readmitted: Vec<(usize, f64)>,
}

/// The elastic frequencies f_1…f_K of the benchmark frame \[Hz\] (the design model).
pub fn elastic_frequencies() -> [f64; K] {
    let frame = Frame::benchmark(Params::default());
    let mon = Monitor::new(&frame);
    std::array::from_fn(|k| mon.elastic.frequencies[k])
}

/// All elastic lateral frequencies of the truth (5) \[Hz\]: the baseline for mode tracking
/// (the bands of f_1…f_K need their upper neighbours).
pub fn baseline() -> Vec<f64> {
    let frame = Frame::benchmark(Params::default());
    Monitor::new(&frame).elastic.frequencies.to_vec()
}

/// Run the uncontrolled frame over `ag` (sampled at the simulator's 5 ms).
pub fn run(ag: &[f64], sensors: &Sensors, config: Config) -> Result<Run, String> {
    let frame = Frame::benchmark(Params::default());
    let mon = Monitor::new(&frame);
    let mut sim = Simulator::new(frame, Settings::default()).map_err(|e| e.to_string())?;
    if (sim.settings.dt - config.dt_in).abs() > 1e-12 {
        return Err(format!(
            "identifier expects samples every {} s, the simulator steps {} s",
            config.dt_in, sim.settings.dt
        ));
    }
    if sensors.floors.iter().any(|&f| !(1..=20).contains(&f)) || sensors.floors.is_empty() {
        return Err("sensor floors must lie in 1…20".into());
    }
    let id = Identifier::new(Config {
        outputs: sensors.floors.len(),
        ..config
    })?;
    let (a, ratio) = (1.0 - id.config.lambda, id.config.ratio);
    let guard = GuardConfig {
        check: sensors.check,
        readmit: sensors.readmit,
        ..GuardConfig::default()
    };
    let mut id = Guarded::new(id, guard)?;
    let fault = match sensors.fault {
        Some(f) => Some((
            sensors
                .floors
                .iter()
                .position(|&x| x == f.floor)
                .ok_or(format!("faulty floor {} is not measured", f.floor))?,
            f,
        )),
        None => None,
    };
    let mut held = f64::NAN;
    let mut rng: NormalPairs<SplitMix64> = NormalPairs::new(sensors.seed);
    let elastic: [f64; K] = std::array::from_fn(|k| mon.elastic.frequencies[k]);
    let mut win = elastic;
    let mut last: Option<(Vec<u8>, Truth)> = None;
    let mut rows = Vec::new();
    let mut id_seconds = 0.0;
    let mut y = vec![0.0; sensors.floors.len()];
    let mut was_out = vec![false; sensors.floors.len()];
    let (mut excluded, mut readmitted) = (Vec::new(), Vec::new());
    let n0 = (sensors.prelude_s / config.dt_in).round() as usize;
    let mut amb: NormalPairs<SplitMix64> = NormalPairs::new(sensors.seed ^ 0xA3B1_E7D5);
    let ag: Vec<f64> = (0..n0)
        .map(|_| sensors.prelude_rms * amb.normal())
        .chain(ag.iter().copied())
        .collect();
    sim.initialize_mut(ag[0], &[0.0; 20]);
    for (n, &g) in ag.iter().enumerate().skip(1) {
        sim.step_mut(g, &[0.0; 20])
            .map_err(|e| format!("step {n}: {e}"))?;
        let mask = active_masks(&sim.elements);
        let active = mask.iter().map(|m| m.count_ones() as usize).sum();
        let truth = if active == 0 {
            mon.elastic
        } else if let Some((_, t)) = last.as_ref().filter(|(m, _)| *m == mask) {
            *t
        } else {
            let t = mon.evaluate(&sim.frame, &mask);
            last = Some((mask, t));
            t
        };
        let r = FloorResponse::of(&sim);
        for (v, &f) in y.iter_mut().zip(&sensors.floors) {
            *v = r.a[f - 1] + sensors.noise_rms * rng.normal();
        }
        let t = (n as f64 - n0 as f64) * sim.settings.dt;
        if let Some((j, f)) = fault {
            let on = t >= f.from - 1e-9;
            let within = |d: f64| on && t < f.from + d - 1e-9;
            y[j] = match f.kind {
                FaultKind::StuckFor(d) if within(d) => {
                    if held.is_nan() {
                        held = y[j];
                    }
                    held
                }
                FaultKind::NonFiniteFor(d) if within(d) => f64::NAN,
                FaultKind::Stuck if on => {
                    if held.is_nan() {
                        held = y[j];
                    }
                    held
                }
                FaultKind::NonFinite if on => f64::NAN,
                FaultKind::Clipped(l) => y[j].clamp(-l, l),
                _ => y[j],
            };
        }
        let g_meas = g + sensors.noise_rms * rng.normal();
        let t0 = Instant::now();
        let stepped = id.step(g_meas, &y);
        id_seconds += t0.elapsed().as_secs_f64();
        for (j, out) in was_out.iter_mut().enumerate() {
            let now = id.excluded(j).is_some();
            if now != *out {
                let floor = sensors.floors[j];
                if !now {
                    readmitted.push((floor, t));
                } else if !excluded.iter().any(|&(f, _)| f == floor) {
                    excluded.push((floor, t));
                }
                *out = now;
            }
        }
        for (w, f) in win.iter_mut().zip(truth.frequencies) {
            *w += a * (f - *w) / ratio as f64;
        }
        if stepped {
            rows.push(Row {
                t,
                truth: std::array::from_fn(|k| truth.frequencies[k]),
                truth_window: win,
                est: std::array::from_fn(|k| id.frequency(k)),
                zeta: std::array::from_fn(|k| id.damping(k)),
                active,
                yielded: response::plastic_connections(&sim),
                rms_y: id.rms(),
            });
        }
    }
    Ok(Run {
        readmitted,
        id_steps: rows.len(),
        rows,
        elastic,
        id_seconds,
        excluded,
    })
}

/// CSV of a run: time, truth, windowed truth, estimates, damping, hinges.
pub fn csv(run: &Run) -> String {
    use std::fmt::Write as _;
    let mut s = String::from("time_s");
    for k in 1..=K {
        write!(s, ",f{k}_tangent_Hz").unwrap();
    }
    for k in 1..=K {
        write!(s, ",f{k}_tangent_windowed_Hz").unwrap();
    }
    for k in 1..=K {
        write!(s, ",f{k}_estimate_Hz").unwrap();
    }
    for k in 1..=K {
        write!(s, ",zeta{k}_estimate").unwrap();
    }
    s.push_str(",active_hinge_ends,yielded_hinge_ends,rms_measured_accel_m_s2\n");
    for r in &run.rows {
        write!(s, "{:.3}", r.t).unwrap();
        for v in r.truth.iter().chain(&r.truth_window).chain(&r.est) {
            write!(s, ",{v:.5}").unwrap();
        }
        for v in &r.zeta {
            write!(s, ",{v:.4}").unwrap();
        }
        writeln!(s, ",{},{},{:.4}", r.active, r.yielded, r.rms_y).unwrap();
    }
    s
}
