//! §5.3.2.1 and §5.3.2.2: joint state–parameter estimation with EKF, IEKF, UKF, IUKF from
//! noisy absolute accelerations and a noisy ground acceleration.
//!
//! Tuning (documented, the same for all four filters): `R = σ_a²` (the added noise),
//! `Q = diag(q_x, (σ_ag Δt)², q_x, …, q_θ)`: the ground-acceleration noise enters the
//! velocity over a sample; states `q_x = 1e-12`, parameters `q_θ = 1e-10·s_θ²`, `P₀` states
//! 1e-6 and parameters `(s_θ)²` with `s_θ` the parameter's scale (the initial uncertainty is
//! of the order of the parameter). IEKF: up to 5 iterations, weighted threshold 1e-2; IUKF:
//! [`Tuning::default`], η = 0.5.

use super::Histories;
use crate::excite_kf::{displacement_noise, lower_bounds, ParamNoise};
use crate::models::{BoucWenSdof, ShearLinear};
use crate::study::{el_centro, measure, simulate, Sampled};
use crate::{Ekf, Model, Ukf};
use nalgebra::{DMatrix, DVector};
use shear_building::presets::{preset, EL_CENTRO_015G_SCALE};

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kf {
    Ekf,
    Iekf,
    Ukf,
    Iukf,
}

impl Kf {
    pub const ALL: [Kf; 4] = [Kf::Ekf, Kf::Iekf, Kf::Ukf, Kf::Iukf];
    pub fn name(self) -> &'static str {
        match self {
            Kf::Ekf => "EKF",
            Kf::Iekf => "IEKF",
            Kf::Ukf => "UKF",
            Kf::Iukf => "IUKF",
        }
    }
}

#[allow(clippy::large_enum_variant)]
enum Filter {
    E(Ekf),
    U(Ukf),
}

/// IUKF settings (the other filters have none that the studies vary).
#[derive(Debug, Clone, Copy)]
pub struct Tuning {
    /// Measurement updates per sample (1 = UKF).
    pub iukf_updates: usize,
    /// The thesis's literal covariance recursion (see [`crate::ukf`]).
    pub iukf_shrink: bool,
}

impl Default for Tuning {
    /// Two updates (one iteration after the UKF) with the thesis's covariance recursion: the
    /// setting that converged for all 10 seeds in §5.3.2.1 and both §5.3.2.2 cases at 5 %
    /// (`results/identification/kalman_2dof/iukf_sensitivity.md`).
    fn default() -> Self {
        Self {
            iukf_updates: 2,
            iukf_shrink: true,
        }
    }
}

/// Run one filter over measurements `y[k]`, inputs `u[k]`; returns x̂ at every sample.
#[allow(clippy::too_many_arguments)]
pub fn run<M: Model>(
    m: &M,
    kf: Kf,
    tune: Tuning,
    x0: &[f64],
    p0: &[f64],
    q: &[f64],
    r: &[f64],
    y: &[Vec<f64>],
    u: &[Vec<f64>],
    dt: f64,
) -> Result<Vec<Vec<f64>>, String> {
    run_gated(m, kf, tune, x0, p0, q, r, y, u, dt, None)
}

/// [`run`] with the excitation-aware process noise of [`crate::excite_kf`] (`None`: [`run`]);
/// the UKF and IUKF then also bound the parameters below ([`crate::excite_kf::lower_bounds`]).
#[allow(clippy::too_many_arguments)]
pub fn run_gated<M: Model>(
    m: &M,
    kf: Kf,
    tune: Tuning,
    x0: &[f64],
    p0: &[f64],
    q: &[f64],
    r: &[f64],
    y: &[Vec<f64>],
    u: &[Vec<f64>],
    dt: f64,
    mut gate: Option<ParamNoise>,
) -> Result<Vec<Vec<f64>>, String> {
    let d = |v: &[f64]| DMatrix::from_diagonal(&DVector::from_column_slice(v));
    let x0 = DVector::from_column_slice(x0);
    let mut f = match kf {
        Kf::Ekf => Filter::E(Ekf::new(x0, d(p0), d(q), d(r))),
        Kf::Iekf => Filter::E(Ekf::new(x0, d(p0), d(q), d(r)).iterated(5, 1e-2)),
        Kf::Ukf => Filter::U(Ukf::new(x0, d(p0), d(q), d(r))),
        Kf::Iukf => {
            let mut u = Ukf::new(x0, d(p0), d(q), d(r)).iterated(tune.iukf_updates, 0.5);
            u.iukf_shrink = tune.iukf_shrink;
            Filter::U(u)
        }
    };
    if let (Some(g), Filter::U(u)) = (gate.as_ref(), &mut f) {
        u.lower = lower_bounds(u.x.as_slice(), g.parameters());
    }
    let mut out = Vec::with_capacity(y.len());
    for k in 0..y.len() {
        let yk = DVector::from_column_slice(&y[k]);
        let t = k as f64 * dt;
        if let Some(g) = gate.as_mut() {
            let (x, q, p) = match &mut f {
                Filter::E(e) => (&e.x, &mut e.q, &mut e.p),
                Filter::U(e) => (&e.x, &mut e.q, &mut e.p),
            };
            let mut yh = vec![0.0; y[k].len()];
            m.h(x.as_slice(), &u[k], &mut yh);
            let innov2: f64 = y[k].iter().zip(&yh).map(|(a, b)| (a - b).powi(2)).sum();
            g.apply(innov2, y[k].len(), yk.norm_squared(), x, q, p);
        }
        match &mut f {
            Filter::E(e) => {
                e.update(m, &yk, &u[k])?;
                out.push(e.x.as_slice().to_vec());
                e.predict(m, &u[k], t, dt);
            }
            Filter::U(e) => {
                e.update(m, &yk, &u[k])?;
                out.push(e.x.as_slice().to_vec());
                e.predict(m, &u[k], t, dt)?;
            }
        }
    }
    Ok(out)
}

/// The §5.3.2.1 initial guess `X₀ = [0, 0, 0, 0.2, 5, 0, 0.5, 1]`.
pub const SDOF_X0: [f64; 8] = [0.0, 0.0, 0.0, 0.2, 5.0, 0.0, 0.5, 1.0];
/// §5.3.2.2 initial guesses (near, far).
pub const TWODOF_X0_NEAR: [f64; 8] = [1e-4, 1e-4, 1e-4, 1e-4, 5.0, 5.0, 0.3, 0.3];
pub const TWODOF_X0_FAR: [f64; 8] = [1e-4, 1e-4, 1e-4, 1e-4, 2.8, 2.8, 0.15, 0.15];

/// Sampled plant response of preset `id` under El Centro at 0.15 g, the record read from
/// `record` (the file [`crate::study::EL_CENTRO_FILE`]).
pub fn plant(id: i32, dt: f64, duration: f64, record: &std::path::Path) -> Result<Sampled, String> {
    let p = preset(id).ok_or("preset")?;
    let gm = el_centro(record, EL_CENTRO_015G_SCALE)?;
    simulate((p.build)(), Some(&gm), dt, duration)
}

/// §5.3.2.1: SDOF Bouc–Wen, `X = [x, ẋ, r, c, k, β, γ, α]`.
pub fn sdof(s: &Sampled, kf: Kf, noise: f64, seed: u64) -> Result<Histories, String> {
    sdof_with(s, kf, Tuning::default(), noise, seed)
}

/// [`sdof`] with IUKF settings.
pub fn sdof_with(
    s: &Sampled,
    kf: Kf,
    tune: Tuning,
    noise: f64,
    seed: u64,
) -> Result<Histories, String> {
    let me = measure(s, noise, seed);
    let m = BoucWenSdof { m: 1.0 };
    let sc: Vec<f64> = (0..8).map(|j| m.scale(j)).collect();
    let mut p0 = vec![1e-6; 8];
    let mut q = vec![1e-12; 8];
    q[1] = (me.sd_ag * s.dt).powi(2).max(1e-12);
    for j in 3..8 {
        p0[j] = sc[j] * sc[j];
        q[j] = 1e-10 * sc[j] * sc[j];
    }
    let r = [me.sd_a[0].powi(2).max(1e-12)];
    let y: Vec<Vec<f64>> = me.a[0].iter().map(|v| vec![*v]).collect();
    let u: Vec<Vec<f64>> = me.ag.iter().map(|v| vec![*v]).collect();
    let xs = run(&m, kf, tune, &SDOF_X0, &p0, &q, &r, &y, &u, s.dt)?;
    let mut h = Histories::new(&["x", "v", "r", "c", "k", "beta", "gamma", "alpha"]);
    let truth_p = [0.3, 9.0, 2.0, 1.0, 2.0];
    for (k, x) in xs.iter().enumerate() {
        let z = s.r[0][k] / 9.0; // shear_building r = k z; the thesis's r is z
        let tr = [
            s.x[0][k], s.v[0][k], z, truth_p[0], truth_p[1], truth_p[2], truth_p[3], truth_p[4],
        ];
        h.push(s.t[k], x, &tr);
    }
    Ok(h)
}

/// §5.3.2.2: 2DOF linear, `X = [x₁, ẋ₁, x₂, ẋ₂, k₁, k₂, c₁, c₂]`.
pub fn twodof(s: &Sampled, kf: Kf, noise: f64, x0: &[f64], seed: u64) -> Result<Histories, String> {
    twodof_with(s, kf, Tuning::default(), noise, x0, seed)
}

/// [`twodof`] with the excitation-aware parameter noise ([`crate::excite_kf`]) if `robust`.
pub fn twodof_robust(
    s: &Sampled,
    kf: Kf,
    noise: f64,
    x0: &[f64],
    seed: u64,
    robust: bool,
) -> Result<Histories, String> {
    twodof_impl(s, kf, Tuning::default(), noise, x0, seed, robust)
}

/// [`twodof`] with IUKF settings.
pub fn twodof_with(
    s: &Sampled,
    kf: Kf,
    tune: Tuning,
    noise: f64,
    x0: &[f64],
    seed: u64,
) -> Result<Histories, String> {
    twodof_impl(s, kf, tune, noise, x0, seed, false)
}

fn twodof_impl(
    s: &Sampled,
    kf: Kf,
    tune: Tuning,
    noise: f64,
    x0: &[f64],
    seed: u64,
    robust: bool,
) -> Result<Histories, String> {
    let me = measure(s, noise, seed);
    let m = ShearLinear { m: vec![1.0, 1.0] };
    let sc = [0.1, 0.3, 0.1, 0.3, 10.0, 10.0, 0.5, 0.5];
    let mut p0 = vec![1e-6; 8];
    let mut q = vec![1e-12; 8];
    q[1] = (me.sd_ag * s.dt).powi(2).max(1e-12);
    q[3] = q[1];
    for j in 4..8 {
        p0[j] = sc[j] * sc[j];
        q[j] = 1e-10 * sc[j] * sc[j];
    }
    let r: Vec<f64> = me.sd_a.iter().map(|v| v.powi(2).max(1e-12)).collect();
    let y: Vec<Vec<f64>> = (0..s.t.len())
        .map(|k| vec![me.a[0][k], me.a[1][k]])
        .collect();
    let u: Vec<Vec<f64>> = me.ag.iter().map(|v| vec![*v, 0.0, 0.0]).collect();
    if robust {
        q[0] = displacement_noise(q[1], s.dt);
        q[2] = displacement_noise(q[3], s.dt);
    }
    let gate = robust.then(|| {
        let idx: Vec<usize> = (4..8).collect();
        let s2: Vec<f64> = idx.iter().map(|&j| sc[j] * sc[j]).collect();
        ParamNoise::new(
            s.dt,
            idx,
            s2.clone(),
            s2.iter().map(|v| 1e-10 * v).collect(),
        )
        .with_velocities(vec![(1, q[1]), (3, q[3])])
    });
    let xs = run_gated(&m, kf, tune, x0, &p0, &q, &r, &y, &u, s.dt, gate)?;
    let mut h = Histories::new(&["x1", "v1", "x2", "v2", "k1", "k2", "c1", "c2"]);
    for (k, x) in xs.iter().enumerate() {
        let tr = [
            s.x[0][k], s.v[0][k], s.x[1][k], s.v[1][k], s.k[0][k], s.k[1][k], s.c[0][k], s.c[1][k],
        ];
        h.push(s.t[k], x, &tr);
    }
    Ok(h)
}
