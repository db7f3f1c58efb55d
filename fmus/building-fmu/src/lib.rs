//! The `building` FMU: a thin FMI 2.0 Co-Simulation adapter over the `building` crate.
//!
//! Variables are in [`variables`]; the contract is `model-descriptions/building.xml`.
//! Parameters are read at `fmi2ExitInitializationMode`, where the frame is assembled, its
//! modes give the Rayleigh coefficients, the initial Newmark matrix is factored and the
//! structure starts at rest in equilibrium with the current inputs. `fmi2DoStep(t, h)`
//! splits h into n = ceil(h / step_size) equal Newmark steps with the inputs `ag`, `f[i]`
//! held (zero-order hold) over the communication step; the outputs are the state at
//! t + h. Forces that changed since the last step enter the first sub-step as a ramp from
//! their previous values (the Newmark step takes its start loads from the committed state:
//! right for a continuous device force sampled at the step ends), or, with `force_jumps`,
//! as a jump at t (`Simulator::jump_device_forces_mut`: right for an actuator command held
//! from t on). The right limits after a jump count for the running peaks and RMS values
//! (`building::Tracker::jump`), as the acceleration and the base shear jump with the forces. A changed sub-step length refactors the initial matrix (no cost when the
//! communication step stays the same).
//!
//! The monitoring truth (`building::monitor_truth`: tangent frequencies, tangent storey
//! stiffness, hinge state per storey) is computed lazily: on the first read of one of its
//! outputs after a step, kept for the rest of that step, and reused as long as the set of
//! yielding hinge ends is the same as at the last evaluation (the truth is a function of that
//! set alone). A run that does not read these outputs pays nothing for them.

pub mod variables;

use building::monitor_truth::{self as mt, HingeSummary, Monitor, Truth};
use building::{response, FloorResponse, Frame, Params, Settings, Simulator, Tracker};
use fmi2_export::{
    Fmi2Model, InstantiateContext, ModelError, ModelResult, ScalarType, Start, ValueRef,
    VariableSpec,
};
use std::collections::HashMap;
use std::sync::{Arc, Mutex, OnceLock};
use variables as vr;

const N_REAL_PARAMS: usize = (vr::GRAVITY - vr::DAMPING_RATIO + 1) as usize;

/// The running model after initialization.
#[derive(Debug, serde::Serialize, serde::Deserialize)]
struct Running {
    sim: Simulator,
    tracker: Tracker,
    response: FloorResponse,
    /// Derived from the state on demand: not part of the saved state.
    #[serde(skip)]
    truth: TruthCache,
}

building::clone_by_fields!(Running {
    sim,
    tracker,
    response,
    truth,
});

/// The monitoring truth of the current step (filled on the first read) and of the last
/// evaluation (by its active set).
#[derive(Debug, Clone, Default)]
struct TruthCache {
    now: OnceLock<Arc<(Vec<u8>, Truth)>>,
    hinges: OnceLock<HingeSummary>,
    last: Option<Arc<(Vec<u8>, Truth)>>,
}

impl TruthCache {
    /// Forget the values of the step (called before the state changes).
    fn advance(&mut self) {
        if let Some(v) = self.now.take() {
            self.last = Some(v);
        }
        self.hinges.take();
    }
}

impl Running {
    fn truth(&self) -> Truth {
        self.truth
            .now
            .get_or_init(|| {
                let frame = &self.sim.frame;
                let monitor = monitor_cached(frame);
                let mask = mt::active_masks(&self.sim.elements);
                if mask.iter().all(|&m| m == 0) {
                    return Arc::new((mask, monitor.elastic));
                }
                match &self.truth.last {
                    Some(last) if last.0 == mask => last.clone(),
                    _ => {
                        let t = monitor.evaluate(frame, &mask);
                        Arc::new((mask, t))
                    }
                }
            })
            .1
    }

    fn hinges(&self) -> &HingeSummary {
        self.truth.hinges.get_or_init(|| {
            HingeSummary::of(
                &self.sim.frame,
                &self.sim.elements,
                Some(self.tracker.hinge_peaks()),
            )
        })
    }
}

/// The fixed parts of the monitoring truth by the parameters (load pattern, elastic truth).
fn monitor_cached(frame: &Frame) -> Arc<Monitor> {
    static CACHE: Memo<String, Arc<Monitor>> = OnceLock::new();
    // every parameter, exactly (Debug of f64 round-trips)
    memoised(&CACHE, format!("{:?}", frame.params), || {
        Arc::new(Monitor::new(frame))
    })
}

/// A process-wide table of values derived from the parameters alone.
type Memo<K, V> = OnceLock<Mutex<HashMap<K, V>>>;

/// `cache[key]`, made by `make` on the first request (a poisoned lock only costs the reuse).
fn memoised<K: std::hash::Hash + Eq, V: Clone>(
    cache: &'static Memo<K, V>,
    key: K,
    make: impl FnOnce() -> V,
) -> V {
    let cache = cache.get_or_init(|| Mutex::new(HashMap::new()));
    if let Some(v) = cache.lock().ok().and_then(|c| c.get(&key).cloned()) {
        return v;
    }
    let v = make();
    if let Ok(mut c) = cache.lock() {
        c.insert(key, v.clone());
    }
    v
}

/// The FMU's model.
#[derive(Debug, serde::Serialize, serde::Deserialize)]
pub struct BuildingFmu {
    reals: [f64; N_REAL_PARAMS],
    damping_modes: (i32, i32),
    p_delta: bool,
    /// Changed device forces act as a jump at the step's start (module docs).
    #[serde(default)]
    force_jumps: bool,
    ag: f64,
    forces: [f64; 20],
    running: Option<Box<Running>>,
}

building::clone_by_fields!(BuildingFmu {
    reals,
    damping_modes,
    p_delta,
    force_jumps,
    ag,
    forces,
    running,
});

/// Rayleigh coefficients by the parameters that determine them (modes are the costly part
/// of initialization; instances with the same parameters share them).
fn rayleigh_cached(frame: &Frame) -> (f64, f64) {
    static CACHE: Memo<[u64; 6], (f64, f64)> = OnceLock::new();
    let p = &frame.params;
    let key = [
        p.e.to_bits(),
        p.damping_ratio.to_bits(),
        p.damping_modes.0 as u64,
        p.damping_modes.1 as u64,
        p.p_delta as u64,
        p.gravity.to_bits(),
    ];
    memoised(&CACHE, key, || {
        let modes = building::modal::modes(frame);
        let (i, j) = p.damping_modes;
        building::modal::rayleigh(p.damping_ratio, modes[i - 1].omega, modes[j - 1].omega)
    })
}

impl BuildingFmu {
    fn real(&self, v: ValueRef) -> f64 {
        self.reals[(v - vr::DAMPING_RATIO) as usize]
    }

    fn params(&self) -> ModelResult<Params> {
        let (i, j) = self.damping_modes;
        if i < 1 || j <= i {
            return Err(ModelError::new(format!(
                "damping modes ({i}, {j}) must satisfy 1 <= damping_mode_i < damping_mode_j"
            )));
        }
        let p = Params {
            e: self.real(vr::E),
            fy_column: self.real(vr::FY_COLUMN),
            fy_beam: self.real(vr::FY_BEAM),
            post_yield_ratio: self.real(vr::POST_YIELD_RATIO),
            hinge_length_factor: self.real(vr::HINGE_LENGTH_FACTOR),
            damping_ratio: self.real(vr::DAMPING_RATIO),
            damping_modes: (i as usize, j as usize),
            p_delta: self.p_delta,
            gravity: self.real(vr::GRAVITY),
        };
        p.validate()
            .map_err(|e| ModelError::new(format!("building: {e}")))?;
        Ok(p)
    }

    fn param_index(v: ValueRef) -> Option<usize> {
        (vr::DAMPING_RATIO..=vr::GRAVITY)
            .contains(&v)
            .then(|| (v - vr::DAMPING_RATIO) as usize)
    }

    /// A monitoring-truth Real output: `Ok(None)` if `v` is not one.
    fn truth_output(&self, v: ValueRef) -> ModelResult<Option<f64>> {
        let in_range = |base: ValueRef, n: ValueRef| {
            (base + 1..=base + n)
                .contains(&v)
                .then(|| (v - base - 1) as usize)
        };
        let (f, k, mu) = (
            in_range(vr::F_TANGENT0, mt::N_MODES as ValueRef),
            in_range(vr::K_TANGENT0, 20),
            in_range(vr::STOREY_DUCTILITY0, 20),
        );
        if f.is_none() && k.is_none() && mu.is_none() {
            return Ok(None);
        }
        let truth = match &self.running {
            Some(run) if mu.is_some() => return Ok(mu.map(|i| run.hinges().peak_ductility[i])),
            Some(run) => run.truth(),
            // before initialization: at rest, no hinge has yielded
            None if mu.is_some() => return Ok(Some(0.0)),
            None => monitor_cached(&Frame::benchmark(self.params()?)).elastic,
        };
        Ok(f.map(|i| truth.frequencies[i])
            .or_else(|| k.map(|i| truth.storey_stiffness[i])))
    }

    /// A monitoring-truth Integer output: `Ok(None)` if `v` is not one.
    fn truth_integer(&self, v: ValueRef) -> ModelResult<Option<i32>> {
        let family = |base: ValueRef| {
            (base + 1..=base + 20)
                .contains(&v)
                .then(|| (v - base - 1) as usize)
        };
        let (a, y) = (family(vr::ACTIVE_HINGES0), family(vr::YIELDED_HINGES0));
        if a.is_none() && y.is_none() && !matches!(v, vr::ACTIVE_HINGES_TOTAL | vr::TANGENT_STATUS)
        {
            return Ok(None);
        }
        let Some(run) = &self.running else {
            return Ok(Some(if v == vr::TANGENT_STATUS {
                monitor_cached(&Frame::benchmark(self.params()?))
                    .elastic
                    .status
            } else {
                0
            }));
        };
        if v == vr::TANGENT_STATUS {
            return Ok(Some(run.truth().status));
        }
        let h = run.hinges();
        Ok(Some(match (a, y) {
            (Some(i), _) => h.active[i],
            (_, Some(i)) => h.yielded[i],
            _ => h.active_total,
        }))
    }

    fn output(&self, v: ValueRef) -> Option<f64> {
        let Some(run) = &self.running else {
            // Before initialization the frame is at rest: every output is zero.
            return (vr::A0..=vr::LAST_OUTPUT).contains(&v).then_some(0.0);
        };
        let r = &run.response;
        let t = &run.tracker;
        let s = &run.sim;
        let floor = |base: ValueRef| -> Option<usize> {
            (base + 1..=base + 20)
                .contains(&v)
                .then(|| (v - base - 1) as usize)
        };
        if let Some(i) = floor(vr::A0) {
            return Some(r.a[i]);
        }
        if let Some(i) = floor(vr::X0) {
            return Some(r.x[i]);
        }
        if let Some(i) = floor(vr::V0) {
            return Some(r.v[i]);
        }
        if let Some(i) = floor(vr::D0) {
            return Some(r.d[i]);
        }
        if let Some(i) = floor(vr::DV0) {
            return Some(r.dv[i]);
        }
        Some(match v {
            vr::BASE_SHEAR => r.base_shear,
            vr::PEAK_DRIFT_RATIO => t.peak_drift_ratio,
            vr::PEAK_ACCEL => t.peak_accel,
            vr::PEAK_BASE_SHEAR => t.peak_base_shear,
            vr::PEAK_DISP => t.peak_disp,
            vr::PEAK_VEL => t.peak_vel,
            vr::RMS_DRIFT_RATIO => t.rms_drift_ratio(),
            vr::RMS_ACCEL => t.rms_accel(),
            vr::RMS_BASE_SHEAR => t.rms_base_shear(),
            vr::PEAK_DUCTILITY => t.peak_ductility(),
            vr::RMS_DUCTILITY => t.rms_ductility(),
            vr::HYSTERETIC_ENERGY => response::hysteretic_energy(s),
            vr::ENERGY_NORM => response::energy_norm(s),
            vr::INPUT_ENERGY => s.energies.input_ground,
            vr::DAMPING_ENERGY => s.energies.damping,
            vr::DEVICE_ENERGY => s.energies.input_devices,
            _ => return None,
        })
    }
}

fn no_var(ty: &str, v: ValueRef) -> ModelError {
    ModelError::new(format!("no {ty} variable with value reference {v}"))
}

fn fixed_after_init(v: ValueRef) -> ModelError {
    ModelError::new(format!(
        "value reference {v} is a fixed parameter or an output: not settable after initialization"
    ))
}

impl Fmi2Model for BuildingFmu {
    const MODEL_IDENTIFIER: &'static str = "building";
    const GUID: &'static str = "{5b0e7d8a-20f1-4c3e-9a6b-0d4e2c1f7a93}";
    const VARIABLES: &'static [VariableSpec] = vr::VARIABLES;
    /// Get/set by `Clone`, serialisation by serde: the model holds its whole dynamic state
    /// by value.
    const FMU_STATE: Option<fmi2_export::FmuStateOps<Self>> = Some(fmi2_export::FmuStateOps::SERDE);

    fn instantiate(_ctx: &InstantiateContext) -> ModelResult<Self> {
        let mut reals = [f64::NAN; N_REAL_PARAMS];
        let (mut mi, mut mj, mut p_delta, mut force_jumps) = (0, 0, false, false);
        for spec in vr::VARIABLES {
            match (spec.scalar_type, spec.start) {
                (ScalarType::Real, Start::Real(s)) => {
                    if let Some(i) = Self::param_index(spec.value_reference) {
                        reals[i] = s;
                    }
                }
                (ScalarType::Integer, Start::Integer(s)) => match spec.value_reference {
                    vr::DAMPING_MODE_I => mi = s,
                    vr::DAMPING_MODE_J => mj = s,
                    _ => {}
                },
                (ScalarType::Boolean, Start::Boolean(b)) => match spec.value_reference {
                    vr::P_DELTA => p_delta = b,
                    vr::FORCE_JUMPS => force_jumps = b,
                    _ => {}
                },
                _ => {}
            }
        }
        Ok(Self {
            reals,
            damping_modes: (mi, mj),
            p_delta,
            force_jumps,
            ag: 0.0,
            forces: [0.0; 20],
            running: None,
        })
    }

    fn exit_initialization(&mut self) -> ModelResult<()> {
        let frame = Frame::benchmark(self.params()?);
        let rayleigh = rayleigh_cached(&frame);
        let settings = Settings {
            dt: self.real(vr::STEP_SIZE),
            rtol: self.real(vr::RTOL),
            ..Settings::default()
        };
        let n_el = frame.elements.len();
        let mut sim = Simulator::with_rayleigh(frame, settings, rayleigh)
            .map_err(|e| ModelError::new(format!("building: {e}")))?;
        sim.initialize_mut(self.ag, &self.forces);
        let response = FloorResponse::of(&sim);
        self.running = Some(Box::new(Running {
            sim,
            tracker: Tracker::new(n_el),
            response,
            truth: TruthCache::default(),
        }));
        Ok(())
    }

    fn do_step(&mut self, _t: f64, h: f64) -> ModelResult<()> {
        let step_size = self.real(vr::STEP_SIZE);
        let run = self
            .running
            .as_mut()
            .ok_or_else(|| ModelError::new("fmi2DoStep before fmi2ExitInitializationMode"))?;
        run.truth.advance();
        let n = ((h / step_size) * (1.0 - 1e-12)).ceil().max(1.0);
        let dt = h / n;
        if self.force_jumps && run.sim.forces != self.forces {
            run.sim
                .jump_device_forces_mut(&self.forces)
                .map_err(|e| ModelError::new(format!("building: device forces: {e}")))?;
            // the right limits at t: the peaks, and the trapezoidal weight in the RMS sums
            let after = FloorResponse::of(&run.sim);
            run.tracker.jump(&run.response, &after, dt);
            run.response = after;
        }
        run.sim
            .set_dt_mut(dt)
            .map_err(|e| ModelError::new(format!("building: {e}")))?;
        for _ in 0..n as u64 {
            run.sim
                .step_mut(self.ag, &self.forces)
                .map_err(|e| ModelError::new(format!("building: step failed: {e}")))?;
            run.response = FloorResponse::of(&run.sim);
            run.tracker.update(&run.sim, &run.response, dt);
        }
        Ok(())
    }

    fn get_real(&self, v: ValueRef) -> ModelResult<f64> {
        match v {
            vr::AG => Ok(self.ag),
            _ if (vr::F0 + 1..=vr::F0 + 20).contains(&v) => {
                Ok(self.forces[(v - vr::F0 - 1) as usize])
            }
            _ => match Self::param_index(v)
                .map(|i| self.reals[i])
                .or_else(|| self.output(v))
            {
                Some(x) => Ok(x),
                None => self.truth_output(v)?.ok_or_else(|| no_var("Real", v)),
            },
        }
    }

    fn set_real(&mut self, v: ValueRef, value: f64) -> ModelResult<()> {
        if v == vr::AG {
            self.ag = value;
            return Ok(());
        }
        if (vr::F0 + 1..=vr::F0 + 20).contains(&v) {
            self.forces[(v - vr::F0 - 1) as usize] = value;
            return Ok(());
        }
        let i = Self::param_index(v).ok_or_else(|| no_var("Real", v))?;
        if self.running.is_some() {
            return Err(fixed_after_init(v));
        }
        self.reals[i] = value;
        Ok(())
    }

    fn get_integer(&self, v: ValueRef) -> ModelResult<i32> {
        match v {
            vr::PLASTIC_CONNECTIONS => Ok(self
                .running
                .as_ref()
                .map_or(0, |r| response::plastic_connections(&r.sim) as i32)),
            vr::DAMPING_MODE_I => Ok(self.damping_modes.0),
            vr::DAMPING_MODE_J => Ok(self.damping_modes.1),
            _ => self.truth_integer(v)?.ok_or_else(|| no_var("Integer", v)),
        }
    }

    fn set_integer(&mut self, v: ValueRef, value: i32) -> ModelResult<()> {
        if !matches!(v, vr::DAMPING_MODE_I | vr::DAMPING_MODE_J) {
            return Err(no_var("Integer", v));
        }
        if self.running.is_some() {
            return Err(fixed_after_init(v));
        }
        if v == vr::DAMPING_MODE_I {
            self.damping_modes.0 = value;
        } else {
            self.damping_modes.1 = value;
        }
        Ok(())
    }

    fn get_boolean(&self, v: ValueRef) -> ModelResult<bool> {
        match v {
            vr::P_DELTA => Ok(self.p_delta),
            vr::FORCE_JUMPS => Ok(self.force_jumps),
            _ => Err(no_var("Boolean", v)),
        }
    }

    fn set_boolean(&mut self, v: ValueRef, value: bool) -> ModelResult<()> {
        if !matches!(v, vr::P_DELTA | vr::FORCE_JUMPS) {
            return Err(no_var("Boolean", v));
        }
        if self.running.is_some() {
            return Err(fixed_after_init(v));
        }
        if v == vr::P_DELTA {
            self.p_delta = value;
        } else {
            self.force_jumps = value;
        }
        Ok(())
    }
}

fmi2_export::export_fmi2!(BuildingFmu);
