//! The sampled controller: sensors → discrete Kalman estimator → LQG desired force → voltage
//! law, once per control period T = `dt_control`.
//!
//! ## Timing
//! Samples are taken at `t_k = t₀ + kT`. [`Controller::advance_mut`] over `[t, t + h)` takes
//! every sample with `t_k ∈ [t, t + h)` using the inputs as held over the step (the values
//! set at t), and the outputs are those of the last sample, held until the next one. With
//! h = T each output computed from the measurements at t_k reaches the plant at t_k + T: one
//! control period of computation delay. The estimator output `u = −K x̂_{k+1}` is the
//! prediction for that instant (see [`crate::lqg`]).
//!
//! ## Per sample
//! 1. measured accelerations `y` on the mask ([`crate::sensors`]), and the measured ground
//!    acceleration `ag` last when the design measures it ([`crate::Weights::ground_noise`]);
//! 2. `x̂ ← Φx̂ + Γ_y y + Γ_f f` with f the storey forces: the measured `f_meas`
//!    (`estimator_force` = 0, default), or the desired forces in effect (= 1, thesis 4.34);
//!    for `active` always the applied `f_act`;
//! 3. `f_des,i = n_i u_j = −n_i (K x̂)_j` for the j-th storey with devices;
//!    `active` applies `f_act,i = clip(f_des,i, ±n_i f_cap)` (`saturation` = 0, default), or
//!    (`saturation` = 1) `f_act,i = s f_des,i` with one `s = min(1, min_i n_i f_cap / |f_des,i|)`
//!    for every storey, so that the most loaded storey is at its capacity and the others keep
//!    the regulator's ratios;
//! 4. the voltage law ([`crate::laws`]) per storey with devices; storeys without devices get
//!    0 V and 0 N.
//!
//! Ground velocity for the decentralised bang-bang law: `ẋ_g ≈ T(s) ẍ_g`,
//! `T(s) = 39.5s/(39.5s² + 8.89s + 1)` (eq. 4.11), discretised with a zero-order hold.
//! MaxMin: one forward model per storey (the `mr-damper` crate's modified Bouc–Wen group of
//! n_i devices, driven by the measured d_i, dv_i and the voltage this controller sent);
//! `f_max`/`f_min` are its force one period ahead under V_max / 0 V from its current state.

use crate::design::Gains;
use crate::design_model::N;
use crate::laws::{self, Law};
use crate::linalg::zoh;
use crate::matvec::mul_by_columns;
use crate::sensors::{Rng, SensorSpec};
use crate::tsk::{TskInv, TskState};
use mr_damper::{Inputs as DamperInputs, ModelKind, MrDamper};
use nalgebra::{DVector, Matrix2, Vector2};
use std::sync::Arc;

/// Parameters of the MaxMin forward damper model.
pub type DamperParams = mr_damper::Params;

/// Relative tolerance of the MaxMin forward model's integrator. The forward model predicts
/// the force one control step ahead from inputs held over that step, an error of order
/// ẍ·T² in the stroke, far above any integrator error; at 1e-6 instead of the damper FMUs'
/// 1e-9 the ten benchmark cases' criteria of MaxMin move by at most 5e-5 (relative) and
/// its run takes about a fifth less time (docs/controller.md).
pub const DEFAULT_FORWARD_TOLERANCE: f64 = 1e-6;

fn default_forward_tolerance() -> f64 {
    DEFAULT_FORWARD_TOLERANCE
}

/// Controller settings (see the FMU variable table for units and defaults).
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct Config {
    pub law: Law,
    pub v_max: f64,
    /// Capacity of one device [N] (MCOC f_max per device, active clipping).
    pub f_capacity: f64,
    pub sensor: SensorSpec,
    pub seed: u64,
    /// Modulated homogeneous friction gain g_n per device [N/m].
    pub mhf_gain: f64,
    pub signum_n: u32,
    pub signum_k: f64,
    /// 0: measured storey forces in the estimator; 1: desired forces (thesis 4.34).
    pub estimator_force: i32,
    /// Active force saturation: 0 each storey clipped to its capacity; 1 every storey's
    /// demand scaled by one factor (module docs, step 3).
    #[serde(default)]
    pub saturation: i32,
    /// Damper model of the MaxMin forward model.
    pub damper: mr_damper::Params,
    /// Relative tolerance of the MaxMin forward model's integrator
    /// ([`DEFAULT_FORWARD_TOLERANCE`]).
    #[serde(default = "default_forward_tolerance")]
    pub forward_tolerance: f64,
    /// TSKInv's inverse (and optional forward) TSK models ([`crate::tsk`]); required by law 5.
    pub tsk: Option<Arc<TskInv>>,
}

impl Default for Config {
    fn default() -> Self {
        Self {
            law: Law::Coc,
            v_max: 10.0,
            f_capacity: 1e6,
            sensor: SensorSpec::default(),
            seed: 1,
            mhf_gain: 5e7,
            signum_n: 6,
            signum_k: -0.1,
            estimator_force: 0,
            saturation: 0,
            damper: mr_damper::Params::default(),
            forward_tolerance: DEFAULT_FORWARD_TOLERANCE,
            tsk: None,
        }
    }
}

/// Inputs at a sample (storey/floor i at index i − 1).
#[derive(Debug, Clone, Copy, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Inputs {
    pub a: [f64; N],
    pub ag: f64,
    pub f_meas: [f64; N],
    pub d: [f64; N],
    pub dv: [f64; N],
}

/// Outputs held between samples.
#[derive(Debug, Clone, Copy, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Outputs {
    pub voltage: [f64; N],
    pub f_des: [f64; N],
    pub f_act: [f64; N],
    /// Measured acceleration on the mask (0 elsewhere) [m/s²].
    pub a_meas: [f64; N],
}

/// Preallocated buffers of [`Controller::sample_mut`] (no allocation per sample).
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
struct Work {
    px: DVector<f64>,
    gy: DVector<f64>,
    gf: DVector<f64>,
    y: DVector<f64>,
    f: DVector<f64>,
    kx: DVector<f64>,
}

impl Work {
    fn new(g: &Gains) -> Self {
        let n = g.order();
        Self {
            px: DVector::zeros(n),
            gy: DVector::zeros(n),
            gf: DVector::zeros(n),
            y: DVector::zeros(g.gamma_y.ncols()),
            f: DVector::zeros(N),
            kx: DVector::zeros(g.k.nrows()),
        }
    }
}

/// The running controller.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct Controller {
    cfg: Config,
    gains: Arc<Gains>,
    storeys: Vec<usize>,
    xhat: DVector<f64>,
    /// Per-sample work buffers (allocated once): Φx̂, Γ_y y, Γ_f f, y, f, K x̂.
    work: Work,
    rng: Rng,
    vg_phi: Matrix2<f64>,
    vg_gamma: Vector2<f64>,
    vg_state: Vector2<f64>,
    prev_dv: [f64; N],
    prev_f: [f64; N],
    peak: [f64; N],
    forward: Vec<Option<MrDamper>>,
    tsk: Vec<Option<TskState>>,
    next_sample: u64,
    samples: u64,
    out: Outputs,
}

impl Controller {
    pub fn new(cfg: Config, gains: Arc<Gains>) -> Result<Self, String> {
        if cfg.law == Law::TskInv && cfg.tsk.is_none() {
            return Err("law 5 (TSKInv) needs an inverse TSK model (tsk_inverse)".into());
        }
        if !(cfg.v_max > 0.0 && cfg.f_capacity > 0.0 && cfg.mhf_gain >= 0.0) {
            return Err("v_max and f_capacity must be > 0, mhf_gain >= 0".into());
        }
        if cfg.signum_n == 0 {
            return Err("signum_n must be >= 1".into());
        }
        if !(0..=1).contains(&cfg.estimator_force) {
            return Err(format!(
                "estimator_force = {} must be 0 or 1",
                cfg.estimator_force
            ));
        }
        if !(0..=1).contains(&cfg.saturation) {
            return Err(format!("saturation = {} must be 0 or 1", cfg.saturation));
        }
        cfg.sensor.validate()?;
        let dt = gains.dt_control;
        let a = nalgebra::DMatrix::from_row_slice(2, 2, &[0.0, 1.0, -1.0 / 39.5, -8.89 / 39.5]);
        let b = nalgebra::DMatrix::from_row_slice(2, 1, &[0.0, 1.0]);
        let (vg_phi, vg_gamma) = zoh(&a, &b, dt);
        let vg_phi = Matrix2::from_fn(|r, c| vg_phi[(r, c)]);
        let vg_gamma = Vector2::new(vg_gamma[(0, 0)], vg_gamma[(1, 0)]);
        let mut forward = vec![None; N];
        if cfg.law == Law::MaxMin {
            for i in gains.storeys() {
                let mut p = cfg.damper;
                p.v_max = cfg.v_max;
                let d = MrDamper::new(ModelKind::ModifiedBoucWen, p, gains.n_dev[i])
                    .and_then(|d| d.with_tolerance(cfg.forward_tolerance))
                    .map_err(|e| format!("MaxMin forward model: {e}"))?;
                forward[i] = Some(d);
            }
        }
        let mut tsk = vec![None; N];
        if let (Law::TskInv, Some(t)) = (cfg.law, &cfg.tsk) {
            for i in gains.storeys() {
                tsk[i] = Some(TskState::new(t));
            }
        }
        Ok(Self {
            tsk,
            rng: Rng::new(cfg.seed),
            storeys: gains.storeys(),
            xhat: DVector::zeros(gains.order()),
            work: Work::new(&gains),
            vg_phi,
            vg_gamma,
            vg_state: Vector2::zeros(),
            prev_dv: [0.0; N],
            prev_f: [0.0; N],
            peak: [0.0; N],
            forward,
            next_sample: 0,
            samples: 0,
            out: Outputs::default(),
            cfg,
            gains,
        })
    }

    pub fn outputs(&self) -> &Outputs {
        &self.out
    }

    pub fn gains(&self) -> &Gains {
        &self.gains
    }

    pub fn samples(&self) -> u64 {
        self.samples
    }

    /// Estimated design-model state.
    pub fn state(&self) -> &DVector<f64> {
        &self.xhat
    }

    /// Take every sample in [t_rel, t_rel + h) (t_rel = time since the start).
    pub fn advance_mut(&mut self, t_rel: f64, h: f64, inp: &Inputs) {
        let dt = self.gains.dt_control;
        let end = t_rel + h - 1e-9 * dt;
        while (self.next_sample as f64) * dt < end {
            self.sample_mut(inp);
            self.next_sample += 1;
        }
    }

    /// One sample (module docs). Allocation-free: the products (`matvec`, the bits of
    /// nalgebra's `gemv`) go into preallocated buffers and are summed in the order
    /// `(Φx̂ + Γ_y y) + Γ_f f`.
    pub fn sample_mut(&mut self, inp: &Inputs) {
        let g = &*self.gains;
        let dt = g.dt_control;
        let mut out = self.out;
        let w = &mut self.work;
        out.a_meas = [0.0; N];
        let mut p = 0;
        for i in 0..N {
            if g.sensors[i] {
                let m = self.cfg.sensor.measure(inp.a[i], &mut self.rng);
                out.a_meas[i] = m;
                w.y[p] = m;
                p += 1;
            }
        }
        if g.weights.ground_measured() {
            // the ground accelerometer: the same sensor model, after the floors' draws
            w.y[p] = self.cfg.sensor.measure(inp.ag, &mut self.rng);
        }
        let f_used = if self.cfg.law == Law::Active {
            &self.out.f_act
        } else if self.cfg.estimator_force == 1 {
            &self.out.f_des
        } else {
            &inp.f_meas
        };
        w.f.as_mut_slice().copy_from_slice(f_used);
        mul_by_columns(w.px.as_mut_slice(), &g.phi_d, self.xhat.as_slice());
        mul_by_columns(w.gy.as_mut_slice(), &g.gamma_y, w.y.as_slice());
        mul_by_columns(w.gf.as_mut_slice(), &g.gamma_f, w.f.as_slice());
        for (((x, a), b), c) in self
            .xhat
            .iter_mut()
            .zip(w.px.iter())
            .zip(w.gy.iter())
            .zip(w.gf.iter())
        {
            *x = (a + b) + c;
        }
        mul_by_columns(w.kx.as_mut_slice(), &g.k, self.xhat.as_slice());
        out.f_des = [0.0; N];
        for (j, &i) in self.storeys.iter().enumerate() {
            out.f_des[i] = f64::from(g.n_dev[i]) * -w.kx[j];
        }
        let scale = if self.cfg.law == Law::Active && self.cfg.saturation == 1 {
            laws::active_scale(&out.f_des, &g.n_dev, self.cfg.f_capacity)
        } else {
            1.0
        };
        let vg = self.vg_state[1];
        self.vg_state = self.vg_phi * self.vg_state + self.vg_gamma * inp.ag;
        let v_max = self.cfg.v_max;
        out.voltage = [0.0; N];
        out.f_act = [0.0; N];
        for &i in self.storeys.iter() {
            let (f, fc) = (inp.f_meas[i], out.f_des[i]);
            let cap = f64::from(g.n_dev[i]) * self.cfg.f_capacity;
            if self.prev_dv[i] * inp.dv[i] < 0.0 {
                self.peak[i] = inp.d[i];
            }
            let mut predicted = None;
            let v = match self.cfg.law {
                Law::PassiveOff => 0.0,
                Law::TskInv => match (self.cfg.tsk.as_deref(), self.tsk[i].as_mut()) {
                    (Some(t), Some(st)) => {
                        let n = f64::from(g.n_dev[i]);
                        st.sample_mut(t, fc / n, f / n, inp.d[i], inp.dv[i], dt, v_max)
                    }
                    _ => 0.0,
                },
                Law::PassiveOn => v_max,
                Law::Coc => laws::coc(v_max, fc, f),
                Law::Mcoc => laws::mcoc(v_max, cap, fc, f),
                Law::MaxMin => {
                    let (v, next) = self.maxmin(i, fc, &inp.d, &inp.dv, dt);
                    // The prediction under the voltage actually sent is the model's next state.
                    predicted = next;
                    v
                }
                Law::Lyapunov => {
                    let s = -(g.lyapunov_pbf.column(i).dot(&self.xhat));
                    laws::lyapunov(v_max, s, f)
                }
                Law::BangBang => {
                    let w = if i == 0 { inp.dv[0] + vg } else { inp.dv[i] };
                    laws::dissipative(v_max, w, f)
                }
                Law::MaxEnergy => laws::dissipative(v_max, inp.dv[i], f),
                Law::Mhf => {
                    let gn = f64::from(g.n_dev[i]) * self.cfg.mhf_gain;
                    laws::mhf(v_max, gn, self.peak[i], f)
                }
                Law::Signum => {
                    let f_dot = (f - self.prev_f[i]) / dt;
                    laws::signum(v_max, self.cfg.signum_n, self.cfg.signum_k, fc, f, f_dot)
                }
                Law::Active => {
                    // scale = 1.0 (saturation 0) keeps the clipped demand bit for bit
                    out.f_act[i] = laws::active(scale * fc, cap);
                    0.0
                }
            };
            out.voltage[i] = v;
            if let Some(next) = predicted {
                self.forward[i] = Some(next);
            } else if let Some(d) = self.forward[i].as_mut() {
                let di = DamperInputs {
                    x: inp.d[i],
                    v: inp.dv[i],
                    voltage: v,
                };
                // A failed forward step keeps the model's state (bounded inputs never fail).
                let _ = d.step_mut(&di, dt);
            }
        }
        self.prev_dv = inp.dv;
        self.prev_f = inp.f_meas;
        self.samples += 1;
        self.out = out;
    }

    /// MaxMin voltage and, when it is V_max or 0, the forward model advanced under it (the
    /// same step the model takes after the law, so it is reused, bit for bit).
    fn maxmin(
        &self,
        i: usize,
        fc: f64,
        d: &[f64; N],
        dv: &[f64; N],
        dt: f64,
    ) -> (f64, Option<MrDamper>) {
        let Some(model) = &self.forward[i] else {
            return (0.0, None);
        };
        let ahead = |v: f64| {
            let mut m = model.clone();
            let inp = DamperInputs {
                x: d[i],
                v: dv[i],
                voltage: v,
            };
            let _ = m.step_mut(&inp, dt);
            let f = m
                .outputs(&DamperInputs {
                    x: d[i] + dv[i] * dt,
                    ..inp
                })
                .force;
            (f, m)
        };
        // Lazy: f_min is needed only below |f_max| (eq. 4.41 as in `laws::maxmin`).
        let v_max = self.cfg.v_max;
        let (f_max, m_max) = ahead(v_max);
        if f_d_saturates(fc, f_max) {
            return (v_max, Some(m_max));
        }
        let (f_min, m_min) = ahead(0.0);
        let v = laws::maxmin(v_max, fc, f_min, f_max);
        let next = if v == v_max {
            Some(m_max)
        } else if v == 0.0 {
            Some(m_min)
        } else {
            None
        };
        (v, next)
    }
}

/// `|f_d| ≥ |f_max|`: eq. 4.41 gives V_max whatever f_min is.
fn f_d_saturates(f_d: f64, f_max: f64) -> bool {
    f_d.abs() >= f_max.abs()
}
