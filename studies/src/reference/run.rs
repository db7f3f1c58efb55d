//! One earthquake case through the monolithic reference (see the module docs of
//! [`super`]).

use super::control;
use super::coupled::Plant;
use crate::benchmark::systems::{self, Layout, Variant};
use crate::benchmark::{Case, CaseResult, Envelopes, Trace, TRACE_STOREY};
use crate::evaluation::{self as ev, CaseSignals, Damage, DeviceGroup};
use building::geometry::N_FLOORS;
use building::{FloorResponse, Frame, Params, Simulator, Tracker};
use ground_motion::{GroundMotion, Synthetic, Units};
use mr_damper::{ModelKind, MrDamper};
use std::path::{Path, PathBuf};
use std::time::Instant;

/// How the reference integrates.
#[derive(Debug, Clone, PartialEq)]
pub struct Settings {
    /// Integration step h \[s\] (Newmark step of the frame = coupling step).
    pub h: f64,
    /// Control period T \[s\], an integer multiple of h.
    pub dt_control: f64,
    /// Coupling tolerance per device \[N\].
    pub tol: f64,
    /// Records folder (None: the synthetic motion of the `ground_motion` FMU's defaults).
    pub records: Option<PathBuf>,
    /// TSKInv's inverse model file.
    pub tsk_inverse: PathBuf,
    /// Devices per storey.
    pub layout: Layout,
    /// Newmark (γ, β) of the frame instead of average acceleration (an experiment with
    /// numerical damping, [`building::Simulator::set_newmark_mut`]); None: (1/2, 1/4).
    pub newmark: Option<(f64, f64)>,
    /// The primary controller's LQG design.
    pub design: control::Design,
    /// Seed of the accelerometers' noise (the controller FMU's `seed`; default 1).
    pub seed: u64,
    /// The frame's parameters (default: the benchmark's; a frame that never yields is an
    /// experiment of [`super::yielding`]).
    pub frame: Params,
}

impl Settings {
    /// h and T with the defaults of everything else (records from `records`, TSK model from
    /// the repository `root`).
    pub fn new(h: f64, dt_control: f64, records: Option<PathBuf>, root: &Path) -> Self {
        Self {
            h,
            dt_control,
            tol: 10.0,
            records,
            tsk_inverse: root.join("fmus/controller-fmu/resources/tskinv-inverse.json"),
            layout: systems::DEFAULT_LAYOUT,
            newmark: None,
            design: control::Design::default(),
            seed: controller::Config::default().seed,
            frame: Params::default(),
        }
    }

    /// T / h as an integer, or an error naming both.
    pub fn control_multiple(&self) -> Result<u64, String> {
        systems::control_multiple(self.h, self.dt_control)
    }
}

fn motion(case: &Case, records: Option<&Path>) -> Result<GroundMotion, String> {
    match records {
        Some(dir) if !case.file.is_empty() => {
            let p = dir.join(&case.file);
            GroundMotion::load(
                &p.display().to_string(),
                Units::Auto,
                case.scale,
                &Synthetic::default(),
            )
        }
        _ => GroundMotion::load("", Units::Auto, case.scale, &Synthetic::default()),
    }
}

/// Run `case` through `variant` (not `uncontrolled` only: every system of
/// [`systems::Variant`]).
pub fn run_case(variant: Variant, case: &Case, s: &Settings) -> Result<CaseResult, String> {
    run_with_accelerations(variant, case, s).map(|r| r.0)
}

/// [`run_case`] and the absolute floor accelerations a_i(t_n) of every step (floor i at
/// index i − 1, sample interval h).
pub fn run_with_accelerations(
    variant: Variant,
    case: &Case,
    s: &Settings,
) -> Result<(CaseResult, Vec<Vec<f64>>), String> {
    run_observed(variant, case, s, &mut |_, _| {})
}

/// [`run_with_accelerations`], calling `observe` with the plant and the controller (None
/// for passive and uncontrolled systems) at t = 0 and after every step (the samples of the
/// evaluation): the diagnosis reads device forces, commands and coil voltages there.
pub fn run_observed(
    variant: Variant,
    case: &Case,
    s: &Settings,
    observe: &mut dyn FnMut(&Plant, Option<&controller::Controller>),
) -> Result<(CaseResult, Vec<Vec<f64>>), String> {
    let m = s.control_multiple()?;
    let gm = motion(case, s.records.as_deref())?;
    let stop = gm.record.end_time();
    let frame = Frame::benchmark(s.frame.clone());
    let settings = building::Settings {
        dt: s.h,
        ..building::Settings::default()
    };
    let n_el = frame.elements.len();
    let mut sim = Simulator::new(frame, settings).map_err(|e| format!("frame: {e}"))?;
    if let Some((g, b)) = s.newmark {
        sim.set_newmark_mut(g, b).map_err(|_| {
            format!("Newmark gamma = {g}, beta = {b}: need gamma >= 1/2, beta >= gamma/4")
        })?;
    }
    let law = match variant {
        Variant::Controlled(c) => Some(c),
        _ => None,
    };
    let active = law == Some(systems::ACTIVE);
    let with_dampers = !active && variant != Variant::Uncontrolled;
    let mut dampers = vec![None; N_FLOORS];
    if with_dampers {
        for (i, &n) in s.layout.iter().enumerate().filter(|(_, &n)| n > 0) {
            dampers[i] = Some(
                MrDamper::new(ModelKind::ModifiedBoucWen, mr_damper::Params::default(), n)
                    .map_err(|e| format!("dampers of storey {}: {e}", i + 1))?,
            );
        }
    }
    let mut plant = Plant::new(sim, dampers, gm.at(0.0), s.tol);
    if let Some(v) = variant.voltage() {
        plant.voltage = [v; N_FLOORS];
    }
    let mut ctrl = match law {
        Some(c) => Some(control::build(
            c,
            &s.layout,
            &s.design,
            s.dt_control,
            &s.tsk_inverse,
            s.seed,
        )?),
        None => None,
    };
    // the step grid: N full steps and, if h does not divide the record, a shorter last one
    let full = ((stop / s.h) * (1.0 + 1e-12)).floor() as u64;
    let rest = stop - full as f64 * s.h;
    let last = (rest > 1e-9 * s.h).then_some(rest);
    let n_steps = full + u64::from(last.is_some());
    let cap = n_steps as usize + 1;
    let mut drift = (0..N_FLOORS)
        .map(|_| Vec::with_capacity(cap))
        .collect::<Vec<Vec<f64>>>();
    let mut dv = (0..N_FLOORS)
        .map(|_| Vec::with_capacity(cap))
        .collect::<Vec<Vec<f64>>>();
    let mut accel = (0..N_FLOORS)
        .map(|_| Vec::with_capacity(cap))
        .collect::<Vec<Vec<f64>>>();
    let mut base_shear = Vec::with_capacity(cap);
    let storeys: Vec<usize> = (0..N_FLOORS).filter(|&i| s.layout[i] > 0).collect();
    let mut force = (0..storeys.len())
        .map(|_| Vec::with_capacity(cap))
        .collect::<Vec<Vec<f64>>>();
    let traced = storeys.iter().position(|&i| i + 1 == TRACE_STOREY);
    let (mut f_des, mut volt) = (Vec::new(), Vec::new());
    let mut tracker = Tracker::new(n_el);
    let mut record = |p: &Plant, fd: Option<(f64, f64)>, f_des: &mut Vec<f64>, v: &mut Vec<f64>| {
        let r = &p.response;
        for i in 0..N_FLOORS {
            drift[i].push(r.d[i]);
            dv[i].push(r.dv[i]);
            accel[i].push(r.a[i]);
        }
        base_shear.push(r.base_shear);
        for (k, &i) in storeys.iter().enumerate() {
            force[k].push(p.forces[i]);
        }
        if let Some((a, b)) = fd {
            f_des.push(a);
            v.push(b);
        }
    };
    let t0 = Instant::now();
    let mut applied = [0.0; N_FLOORS];
    let trace_now = |c: &Option<controller::Controller>| {
        c.as_ref().map(|c| {
            let o = c.outputs();
            (o.f_des[TRACE_STOREY - 1], o.voltage[TRACE_STOREY - 1])
        })
    };
    for n in 0..n_steps {
        if let (Some(c), true) = (ctrl.as_mut(), n % m == 0) {
            let r = &plant.response;
            let inp = controller::Inputs {
                a: r.a,
                ag: gm.at(plant.sim.time),
                f_meas: plant.forces,
                d: r.d,
                dv: r.dv,
            };
            c.sample_mut(&inp);
            let o = c.outputs();
            plant.voltage = o.voltage;
            applied = o.f_act;
            if active {
                // the actuators' new forces act from t_k on (a jump, not a ramp over the step)
                plant
                    .sim
                    .jump_device_forces_mut(&applied)
                    .map_err(|e| format!("actuator forces at t = {:.4} s: {e}", plant.sim.time))?;
                plant.forces = applied;
                // the right limits at t_k count for the peaks (J2, J3) and, with the
                // trapezoidal weight, for the RMS (J5, J6), as in the building FMU
                tracker.jump(&plant.response, &FloorResponse::of(&plant.sim), s.h);
            }
        }
        if n == 0 {
            record(&plant, trace_now(&ctrl), &mut f_des, &mut volt);
            observe(&plant, ctrl.as_ref());
        }
        let h = match (n + 1 == n_steps, last) {
            (true, Some(r)) => r,
            _ => s.h,
        };
        if h != plant.h() {
            plant.sim.set_dt_mut(h).map_err(|e| format!("frame: {e}"))?;
        }
        let t1 = if n + 1 == n_steps {
            stop
        } else {
            (n + 1) as f64 * s.h
        };
        plant.step_mut(gm.at(t1), active.then_some(&applied))?;
        tracker.update(&plant.sim, &plant.response, h);
        record(&plant, trace_now(&ctrl), &mut f_des, &mut volt);
        observe(&plant, ctrl.as_ref());
    }
    let wall = t0.elapsed().as_secs_f64();
    let sim = &plant.sim;
    let damage = Damage {
        peak_ductility: tracker.peak_ductility(),
        rms_ductility: tracker.rms_ductility(),
        energy_norm: building::response::energy_norm(sim),
        plastic_connections: building::response::plastic_connections(sim) as f64,
        run_time: tracker.duration,
    };
    let devices: Vec<DeviceGroup> = storeys
        .iter()
        .zip(force)
        .map(|(&i, f)| DeviceGroup {
            storey: i + 1,
            n_devices: s.layout[i],
            force: f,
            stroke: drift[i].clone(),
            velocity: dv[i].clone(),
        })
        .collect();
    let trace = match (traced, &ctrl) {
        (Some(k), Some(_)) => Some(Trace {
            storey: TRACE_STOREY,
            h: s.h,
            f_des,
            force: devices[k].force.clone(),
            voltage: volt,
        }),
        _ => None,
    };
    let signals = CaseSignals {
        h: s.h,
        duration: stop,
        accel,
        base_shear,
        damage,
        peak_disp: tracker.peak_disp,
        peak_vel: tracker.peak_vel,
        devices: if variant == Variant::Uncontrolled {
            Vec::new()
        } else {
            devices
        },
        control: control_counts(variant, &s.layout),
        drift,
    };
    let envelopes = Envelopes {
        drift_ratio: (0..N_FLOORS)
            .map(|i| ev::peak(&signals.drift[i]) / ev::STOREY_HEIGHTS[i])
            .collect(),
        accel: signals
            .accel
            .iter()
            .zip(&tracker.accel_envelope)
            .map(|(a, j)| ev::peak(a).max(*j))
            .collect(),
    };
    let mut responses = signals.responses(&ev::STOREY_HEIGHTS)?;
    // the tracker's peaks hold the step ends (the samples) and the right limits at jumps
    responses.peak_accel = responses.peak_accel.max(tracker.peak_accel);
    responses.peak_base_shear = responses.peak_base_shear.max(tracker.peak_base_shear);
    if active {
        // the samples are left limits at the jumps: the tracker's sums weigh the right ones
        responses.rms_accel = tracker.rms_accel();
        responses.rms_base_shear = tracker.rms_base_shear();
    }
    let accel = signals.accel;
    let result = CaseResult {
        case: case.clone(),
        responses,
        control: signals.control,
        steps: plant.steps,
        wall,
        overhead: plant.frame_steps as f64 / plant.steps.max(1) as f64,
        envelopes,
        trace,
        tracking: None,
        iteration: Default::default(),
    };
    Ok((result, accel))
}

/// J15–J17 as [`systems::control_counts`] counts them for the co-simulated system.
fn control_counts(variant: Variant, layout: &Layout) -> ev::ControlSystem {
    let spec = systems::build(variant, layout, Path::new(""), 0.005);
    let devices = systems::device_forces(&spec);
    systems::control_counts(&spec, &devices)
}

/// Every case of `cases` on `jobs` threads, in case order; the first error stops the run.
pub fn run_cases(
    variant: Variant,
    cases: &[Case],
    s: &Settings,
    jobs: usize,
) -> Result<Vec<CaseResult>, String> {
    use std::sync::atomic::{AtomicUsize, Ordering};
    use std::sync::Mutex;
    let next = AtomicUsize::new(0);
    let out: Mutex<Vec<Option<Result<CaseResult, String>>>> =
        Mutex::new((0..cases.len()).map(|_| None).collect());
    std::thread::scope(|sc| {
        for _ in 0..jobs.clamp(1, cases.len().max(1)) {
            sc.spawn(|| loop {
                let k = next.fetch_add(1, Ordering::SeqCst);
                if k >= cases.len() {
                    break;
                }
                let r = run_case(variant, &cases[k], s)
                    .map_err(|e| format!("[reference {}] {}: {e}", variant.name(), cases[k].id));
                out.lock().unwrap_or_else(|e| e.into_inner())[k] = Some(r);
            });
        }
    });
    out.into_inner()
        .unwrap_or_else(|e| e.into_inner())
        .into_iter()
        .map(|r| r.unwrap_or_else(|| Err("case not run".into())))
        .collect()
}
