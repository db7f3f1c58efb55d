//! One identifier running online, sample by sample: what the `identifier` FMU wraps.
//!
//! [`Online::step`]`(t, h, a_meas, ag, p)` processes the sample at `t` and prepares `[t, t+h]`:
//! Kalman filters update with the accelerations at t and predict to t + h with `ag`, `p` held
//! (the plant's zero-order hold); the RLS family forms the regressors of sample t
//! ([`crate::regress`]) and updates. The estimates are those after the sample at t. The RLS
//! family needs a constant sample period (the integrators are built for the first h).
//!
//! # Which samples are paired: [`InputTiming`]
//! Step k needs the pair (ū_k, y_k): ū_k = (a_g, p) the excitation the structure holds over
//! [t_k, t_k + h], y_k = a_meas(t_k) its response at the step's start:
//!
//! `x̂⁺_k = x̂⁻_k + K_k (y_k − h(x̂⁻_k, ū_k))`,  `x̂⁻_{k+1} = F(x̂⁺_k, ū_k)` (Kalman filters;
//! the RLS family forms its regressors from y_k and y_k − a_g,k the same way).
//!
//! What a master delivers before `fmi2DoStep(t_k, h)` depends on its exchange
//! ([`Online::received`] takes what was delivered):
//! - [`InputTiming::StepStart`] (Jacobi, or any master that sets the values of the
//!   communication point t_k, the FMI 2.0 convention): the inputs are (ū_k, y_k) as they are;
//! - [`InputTiming::StepEnd`] (Gauss–Seidel with the identifier after the structure and after
//!   the source of a_g): the structure has already stepped with the same a_g the identifier
//!   receives, so the received `ag`, `p` are ū_k, but the received `a_meas` is y_{k+1}. The
//!   identifier keeps it for the next step and uses the one received one step earlier (at
//!   the first step the value set during initialisation, y_0 of the initial exchange).
//!
//! Both then run the same recursion on the same pairs, so on the same structure response
//! they give the same estimates to round-off; the price of `StepEnd` is that the freshest
//! response enters one step later than Gauss–Seidel could deliver it.
//!
//! | code | [`Algorithm`] | model | θ / state |
//! |---|---|---|---|
//! | 1–4 | EKF, IEKF, UKF, IUKF | linear storeys ([`crate::models::ShearLinear`]) or SDOF Bouc–Wen (5-21) | `[x, ẋ …, k…, c…]` / `[x, ẋ, r, c, k, β, γ, α]` |
//! | 5 | RLS (one factor λ) | linear storeys, displacement form | `[k…, c…]` |
//! | 6 | AMFF-RLS | linear storeys, or SDOF force form (5-55) | `[k…, c…]` / `[c, k(, β, γ)]` |
//! | 7 | AMFF-RLS-UI | linear storeys | `[k…, c…]` + unknown input |
//!
//! [`Settings::excitation_aware`] (`update` = 1 of the FMU) replaces the thesis's update by the
//! excitation-aware one: [`crate::excite`] for the RLS family, [`crate::excite_kf`] for the
//! Kalman filters. [`Estimates::sd_k`], [`Estimates::sd_c`] are the standard deviations of the
//! estimates (Kalman filters from their covariance; RLS family scaled by σ̂²).
//!
//! Measurement noise may be added here (`noise_ratio` > 0): each channel gets
//! `ratio · RMS_so_far(channel) · N(0,1)` with a seeded generator ([`ground_motion::Rng`]);
//! `RMS_so_far` is the running RMS from the start (the study code uses the whole-record RMS,
//! which an online block cannot know). Or add noise upstream and leave `noise_ratio` = 0.

mod step;

use crate::excite_kf::{self, ParamNoise};
use crate::models::BoucWenSdof;
use crate::monitor::{Monitor, Report, Watch};
use crate::regress::{CorrectorSdof, ShearRegressor};
use crate::studies::rls::{Driver, Est};
use crate::{Ekf, Model, Ukf};
use ground_motion::Rng;
use nalgebra::{DMatrix, DVector};

#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Algorithm {
    Ekf = 1,
    Iekf = 2,
    Ukf = 3,
    Iukf = 4,
    Rls = 5,
    Amff = 6,
    AmffUi = 7,
}

impl Algorithm {
    pub fn from_code(c: i32) -> Option<Self> {
        use Algorithm::*;
        [Ekf, Iekf, Ukf, Iukf, Rls, Amff, AmffUi]
            .into_iter()
            .find(|a| *a as i32 == c)
    }
    pub fn is_kalman(self) -> bool {
        (self as i32) <= 4
    }
}

/// When the responses set before a step were sampled (module docs).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
pub enum InputTiming {
    /// `a_meas` at the step's start t_k (Jacobi exchange; FMI 2.0's communication point).
    #[default]
    StepStart = 0,
    /// `a_meas` at the step's end t_k + h (Gauss–Seidel, identifier after the structure).
    StepEnd = 1,
}

impl InputTiming {
    /// 0 → `StepStart`, 1 → `StepEnd`.
    pub fn from_code(c: i32) -> Option<Self> {
        match c {
            0 => Some(InputTiming::StepStart),
            1 => Some(InputTiming::StepEnd),
            _ => None,
        }
    }
}

/// Storey law assumed by the identifier.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Structure {
    Linear,
    /// SDOF Bouc–Wen (5-21), Kalman filters.
    BoucWen,
    /// SDOF Bouc–Wen force form (5-55), AMFF-RLS.
    BoucWenForce,
}

#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct Settings {
    pub algorithm: Algorithm,
    /// When the received measured responses were sampled (module docs).
    pub input_timing: InputTiming,
    pub structure: Structure,
    pub m: Vec<f64>,
    /// Initial guesses.
    pub k0: Vec<f64>,
    pub c0: Vec<f64>,
    /// Bouc–Wen initial guesses β, γ, α (exponent).
    pub bw0: [f64; 3],
    /// AMFF-RLS force form: also estimate β, γ.
    pub hysteresis: bool,
    /// AMFF-RLS-UI: 0 = ground motion unknown (a_meas relative to the ground), j = load on floor j.
    pub unknown_floor: usize,
    /// RLS family initial covariance P₀ (per parameter; for the SDOF force form in the
    /// thesis's kN units, i.e. ×1e6 for c, k and ×1e-6 for β, γ in SI).
    pub p0: f64,
    pub lambda_sff: f64,
    pub fc: f64,
    /// KF measurement noise sd of a_meas and of ag [m/s²].
    pub sigma_a: f64,
    pub sigma_ag: f64,
    pub noise_ratio: f64,
    pub seed: u64,
    /// RLS family: forgetting only in excited directions ([`crate::excite`]); Kalman
    /// filters: parameter noise on evidence of a change ([`crate::excite_kf`]); `false`: the
    /// thesis's update.
    pub excitation_aware: bool,
    /// AMFF-RLS on linear storeys with `excitation_aware`: compensate the errors-in-variables
    /// bias of the noise in the integrated regressors ([`crate::bias`]), the channels' noise
    /// sd taken as `sigma_a` (floors) and `sigma_ag` (ground), as the Kalman filters' R is.
    #[serde(default)]
    pub bias_compensation: bool,
    /// Sensor checks and damage alarm ([`crate::monitor`]).
    #[serde(default)]
    pub monitor: Monitor,
}

#[derive(Debug, Clone, Default, serde::Serialize, serde::Deserialize)]
pub struct Estimates {
    pub k: Vec<f64>,
    pub c: Vec<f64>,
    pub lambda_k: Vec<f64>,
    pub lambda_c: Vec<f64>,
    /// β, γ, α.
    pub bw: [f64; 3],
    pub u_hat: f64,
    /// Kalman filters only: estimated relative displacements and velocities.
    pub x: Vec<f64>,
    pub v: Vec<f64>,
    /// Standard deviations of k̂, ĉ: Kalman filters `sqrt(P_θθ)`; RLS family
    /// `sqrt(σ̂² P_θθ)` with σ̂² the running mean squared residual (P is for unit noise).
    pub sd_k: Vec<f64>,
    pub sd_c: Vec<f64>,
}

#[allow(clippy::large_enum_variant)]
#[derive(Clone, serde::Serialize, serde::Deserialize)]
enum Engine {
    E(Ekf),
    U(Ukf),
    Shear(ShearRegressor, Driver),
    Sdof(CorrectorSdof, Driver),
}

#[derive(Clone, serde::Serialize, serde::Deserialize)]
pub struct Online {
    s: Settings,
    eng: Option<Engine>,
    est: Estimates,
    rng: Rng,
    sumsq: Vec<f64>,
    count: f64,
    dt: f64,
    /// `StepEnd`: the response received at the previous step (y_k for the next one).
    held: Vec<f64>,
    /// Kalman filters with `excitation_aware`: the parameter noise ([`crate::excite_kf`]).
    kf_gate: Option<ParamNoise>,
    watch: Watch,
    /// The states before the last samples (see [`step`]).
    snaps: std::collections::VecDeque<step::Snap>,
}

fn diag(v: &[f64]) -> DMatrix<f64> {
    DMatrix::from_diagonal(&DVector::from_column_slice(v))
}

impl Online {
    pub fn new(s: Settings) -> Result<Self, String> {
        let n = s.m.len();
        if n == 0 || s.k0.len() != n || s.c0.len() != n {
            return Err("m, k0, c0 must have n_storeys entries".into());
        }
        if s.structure != Structure::Linear && n != 1 {
            return Err("Bouc-Wen structures are SDOF (n_storeys = 1)".into());
        }
        match (s.structure, s.algorithm.is_kalman()) {
            (Structure::BoucWen, false) => return Err("structure 1 (Bouc-Wen) needs a Kalman filter (1-4)".into()),
            (Structure::BoucWenForce, true) => return Err("structure 2 (force form) needs AMFF-RLS (6)".into()),
            (Structure::BoucWenForce, false) if s.algorithm != Algorithm::Amff => {
                return Err("structure 2 (force form): only AMFF-RLS (6); with unknown ground motion it is not identifiable".into())
            }
            _ => {}
        }
        if s.bias_compensation {
            if !(s.algorithm == Algorithm::Amff
                && s.structure == Structure::Linear
                && s.excitation_aware)
            {
                return Err("bias compensation needs AMFF-RLS (6) on linear storeys with the excitation-aware update (update = 1)".into());
            }
            let (a, g) = (s.sigma_a, s.sigma_ag);
            if !(a.is_finite() && a > 0.0 && g.is_finite() && g >= 0.0) {
                return Err(format!("bias compensation needs the channels' noise sd: sigma_a > 0 and sigma_ag >= 0, got {} and {}", s.sigma_a, s.sigma_ag));
            }
        }
        if s.algorithm == Algorithm::AmffUi && (s.unknown_floor > n || n < 2) {
            return Err("AMFF-RLS-UI needs n_storeys >= 2 (more measurements than unknown inputs) and unknown_floor <= n_storeys".into());
        }
        let est = Estimates {
            k: s.k0.clone(),
            c: s.c0.clone(),
            lambda_k: vec![1.0; n],
            lambda_c: vec![1.0; n],
            bw: s.bw0,
            u_hat: 0.0,
            x: vec![0.0; n],
            v: vec![0.0; n],
            sd_k: vec![0.0; n],
            sd_c: vec![0.0; n],
        };
        Ok(Self {
            rng: Rng::new(s.seed),
            sumsq: vec![0.0; n + 1],
            count: 0.0,
            eng: None,
            est,
            dt: 0.0,
            held: vec![0.0; n],
            kf_gate: None,
            watch: Watch::new(n, &s.monitor, s.algorithm.is_kalman()),
            snaps: Default::default(),
            s,
        })
    }

    pub fn estimates(&self) -> &Estimates {
        &self.est
    }

    /// Sensor status, frozen storeys and damage alarm after the last sample.
    pub fn report(&self) -> &Report {
        &self.watch.report
    }

    /// The alarm baselines `k_ref` (None: not yet estimated).
    pub fn k_ref(&self) -> Vec<Option<f64>> {
        self.watch.k_ref()
    }

    fn build(&mut self, h: f64) -> Engine {
        let s = &self.s;
        let n = s.m.len();
        let sc = |v: f64, d: f64| if v.abs() > 0.0 { 2.0 * v.abs() } else { d };
        if s.algorithm.is_kalman() {
            let (x0, p0, q) = if s.structure == Structure::BoucWen {
                let m = BoucWenSdof { m: s.m[0] };
                let x0 = vec![
                    0.0, 0.0, 0.0, s.c0[0], s.k0[0], s.bw0[0], s.bw0[1], s.bw0[2],
                ];
                let mut p0 = vec![1e-6; 8];
                let mut q = vec![1e-12; 8];
                q[1] = (s.sigma_ag * h).powi(2).max(1e-12);
                for j in 3..8 {
                    let v = sc(x0[j], m.scale(j));
                    p0[j] = v * v;
                    q[j] = 1e-10 * v * v;
                }
                (x0, p0, q)
            } else {
                let mut x0 = vec![1e-4; 2 * n];
                x0.extend(&s.k0);
                x0.extend(&s.c0);
                let mut p0 = vec![1e-6; 4 * n];
                let mut q = vec![1e-12; 4 * n];
                for i in 0..n {
                    q[2 * i + 1] = (s.sigma_ag * h).powi(2).max(1e-12);
                    if s.excitation_aware {
                        q[2 * i] = excite_kf::displacement_noise(q[2 * i + 1], h);
                    }
                }
                for j in 2 * n..4 * n {
                    let v = sc(x0[j], 1.0);
                    p0[j] = v * v;
                    q[j] = 1e-10 * v * v;
                }
                (x0, p0, q)
            };
            let ny = if s.structure == Structure::BoucWen {
                1
            } else {
                n
            };
            let r = vec![s.sigma_a.powi(2).max(1e-12); ny];
            if s.excitation_aware {
                let idx: Vec<usize> = if s.structure == Structure::BoucWen {
                    (3..8).collect()
                } else {
                    (2 * n..4 * n).collect()
                };
                let s2: Vec<f64> = idx.iter().map(|&j| p0[j]).collect();
                let qb: Vec<f64> = idx.iter().map(|&j| q[j]).collect();
                let vel: Vec<(usize, f64)> = if s.structure == Structure::BoucWen {
                    vec![]
                } else {
                    (0..n).map(|i| (2 * i + 1, q[2 * i + 1])).collect()
                };
                self.kf_gate = Some(ParamNoise::new(h, idx, s2, qb).with_velocities(vel));
            }
            let x0 = DVector::from_vec(x0);
            return match s.algorithm {
                Algorithm::Ekf => Engine::E(Ekf::new(x0, diag(&p0), diag(&q), diag(&r))),
                Algorithm::Iekf => {
                    Engine::E(Ekf::new(x0, diag(&p0), diag(&q), diag(&r)).iterated(5, 1e-2))
                }
                Algorithm::Ukf => {
                    Engine::U(self.bounded(Ukf::new(x0, diag(&p0), diag(&q), diag(&r))))
                }
                _ => Engine::U(
                    self.bounded(Ukf::new(x0, diag(&p0), diag(&q), diag(&r)).iterated(2, 0.5)),
                ),
            };
        }
        let est = match s.algorithm {
            Algorithm::Rls => Est::Sff(s.lambda_sff),
            Algorithm::Amff => Est::Amff,
            _ => Est::AmffUi,
        };
        if s.structure == Structure::BoucWenForce {
            let np = if s.hysteresis { 4 } else { 2 };
            let th0 = [s.c0[0], s.k0[0], s.bw0[0], s.bw0[1]];
            let t_mem = [2.0, 0.5, 0.5, 0.5];
            // P₀ in the thesis's kN units: SI P_{i,0} = p0·s_i², s = (1e3, 1e3, 1e-3, 1e-3)
            let p0 = [s.p0 * 1e6, s.p0 * 1e6, s.p0 * 1e-6, s.p0 * 1e-6];
            let mut d = Driver::new(est, &th0[..np], &p0[..np], h, &t_mem[..np], None);
            if s.excitation_aware {
                d = d.excitation_aware(h);
            }
            return Engine::Sdof(CorrectorSdof::new(s.m[0], s.bw0[2], h, s.fc), d);
        }
        let reg = ShearRegressor::new(s.m.clone(), h, s.fc);
        let eta = (est == Est::AmffUi).then(|| match s.unknown_floor {
            0 => reg.eta_ground(),
            j => reg.eta_load(j),
        });
        let mut th0 = s.k0.clone();
        th0.extend(&s.c0);
        let mut t_mem = vec![0.5; n];
        t_mem.extend(vec![2.0; n]);
        let mut d = Driver::new(est, &th0, &vec![s.p0; 2 * n], h, &t_mem, eta);
        if s.excitation_aware {
            d = d.excitation_aware(h).filter_transient(h, s.fc);
            if s.bias_compensation && est == Est::Amff {
                let mut s2 = vec![s.sigma_a * s.sigma_a; n];
                s2.push(s.sigma_ag * s.sigma_ag);
                d = d.bias_compensation(reg.noise_structure(true), s2, h, s.fc);
            }
        }
        Engine::Shear(reg, d)
    }

    /// Excitation-aware update, linear storeys: stiffnesses and dampings bounded below
    /// ([`excite_kf::lower_bounds`]).
    fn bounded(&self, mut f: Ukf) -> Ukf {
        if self.s.excitation_aware && self.s.structure == Structure::Linear {
            let n = self.s.m.len();
            let idx: Vec<usize> = (2 * n..4 * n).collect();
            f.lower = excite_kf::lower_bounds(f.x.as_slice(), &idx);
        }
        f
    }

    /// The responses set during initialisation (y_0 for `StepEnd`; ignored by `StepStart`).
    pub fn initial_response(&mut self, a_meas: &[f64]) {
        let n = self.held.len();
        self.held.copy_from_slice(&a_meas[..n]);
    }

    /// One step with the inputs as the master delivered them before `fmi2DoStep(t, h)`:
    /// pairs them by [`Settings::input_timing`] (module docs), then [`Online::step`].
    pub fn received(
        &mut self,
        t: f64,
        h: f64,
        a_meas: &[f64],
        ag: f64,
        p: &[f64],
    ) -> Result<(), String> {
        match self.s.input_timing {
            InputTiming::StepStart => self.step(t, h, a_meas, ag, p),
            InputTiming::StepEnd => {
                let n = self.held.len();
                let y_k = std::mem::replace(&mut self.held, a_meas[..n].to_vec());
                self.step(t, h, &y_k, ag, p)
            }
        }
    }

    fn noisy(&mut self, ch: usize, v: f64) -> f64 {
        self.sumsq[ch] += v * v;
        if self.s.noise_ratio <= 0.0 {
            return v;
        }
        let rms = (self.sumsq[ch] / self.count).sqrt();
        v + self.s.noise_ratio * rms * self.rng.normal()
    }
}
