//! §5.4.3: AMFF-RLS (known input), AMFF-RLS-UI (unknown input) and the single-factor RLS on
//! the damage presets, with regressors from [`crate::regress`].
//!
//! Settings (documented; the same in every study):
//! - forgetting-factor bounds as memory times: `λ_min = 1 − Δt/T`, `T = 0.5 s` for
//!   stiffnesses and the hysteresis parameters, `T = 2 s` for dampings (the thesis bounds the
//!   dampings to `[0.97, 1]` "known not to change much"); a factor "known" to be constant
//!   is fixed at 1;
//! - ξ (5-43) = [`XI_REL`]·⟨‖y‖²⟩, the running mean (time constant 1 s) of the squared
//!   left side: the rule then compares the *relative* error to 1. The thesis's "initial
//!   error with the initial guess" (a constant) was tried first: measured over the first
//!   second of a record whose shaking builds up later, it is far too small and every factor
//!   sits on its lower bound throughout (kept in the README as a finding). The factors are
//!   held at 1 over the first second;
//! - leaky integrators / high-pass at f_c = 0.05 Hz;
//! - initial `P_i` as the thesis: 1e8 (SDOF), 1e10 (2DOF), 1e20 (3DOF).

use super::Histories;
use crate::regress::{CorrectorSdof, HighPass, ShearRegressor};
use crate::study::{el_centro, noisy, simulate, Sampled};
use crate::{Mff, Rls};
use ground_motion::Rng;
use nalgebra::{DMatrix, DVector};
use shear_building::presets::preset;

pub const FC: f64 = 0.05;
/// ξ relative to the running signal power (see the module docs).
pub const XI_REL: f64 = 1.0;

/// Which estimator.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Est {
    /// AMFF-RLS, known input.
    Amff,
    /// AMFF-RLS-UI, unknown input.
    AmffUi,
    /// RLS with one constant factor λ.
    Sff(f64),
    /// RLS-UI with one constant factor λ and full P (LSE-UI).
    SffUi(f64),
}

/// Plant of preset `id` with its suggested El Centro scale (none for preset 7), the record
/// read from `record` (the file [`crate::study::EL_CENTRO_FILE`]); a preset driven by El
/// Centro without a record is an error.
pub fn plant(id: i32, dt: f64, record: Option<&std::path::Path>) -> Result<Sampled, String> {
    let p = preset(id).ok_or("preset")?;
    let gm = if p.el_centro_scale > 0.0 {
        let r = record.ok_or_else(|| {
            format!(
                "preset {id} is driven by El Centro 1940 N-S: give the record file \
                 ({}, two columns `time accel` in m/s²)",
                crate::study::EL_CENTRO_FILE
            )
        })?;
        Some(el_centro(r, p.el_centro_scale)?)
    } else {
        None
    };
    simulate((p.build)(), gm.as_ref(), dt, p.duration)
}

#[allow(clippy::large_enum_variant)]
#[derive(Clone, serde::Serialize, serde::Deserialize)]
pub(crate) enum Solver {
    M(Mff),
    S(Rls),
}

impl Solver {
    pub(crate) fn theta(&self) -> &DVector<f64> {
        match self {
            Solver::M(m) => &m.theta,
            Solver::S(s) => &s.theta,
        }
    }
    pub(crate) fn lambda(&self, i: usize) -> f64 {
        match self {
            Solver::M(m) => m.lambda[i],
            Solver::S(s) => s.lambda,
        }
    }
    /// Diagonal of the (unit-noise) covariance P.
    pub(crate) fn p_diag(&self, i: usize) -> f64 {
        match self {
            Solver::M(m) => m.p[i],
            Solver::S(s) => s.p[(i, i)],
        }
    }
    pub(crate) fn f_hat(&self) -> f64 {
        match self {
            Solver::M(m) => m.f_hat.get(0).copied().unwrap_or(0.0),
            Solver::S(s) => s.f_hat.get(0).copied().unwrap_or(0.0),
        }
    }
}

/// Drive a solver with `(Φ, y)` per sample; ξ from the first second.
#[derive(Clone, serde::Serialize, serde::Deserialize)]
pub(crate) struct Driver {
    pub(crate) s: Solver,
    warm: usize,
    k: usize,
    /// Running mean of ‖y‖² (time constant 1 s) and its EMA weight.
    ybar: f64,
    w: f64,
    xi_rel: f64,
    /// Running mean of the squared residual per row, σ̂² (time constant 2 s).
    sig2: f64,
    w_sig: f64,
}

impl Driver {
    pub(crate) fn new(
        est: Est,
        theta0: &[f64],
        p0: &[f64],
        dt: f64,
        t_mem: &[f64],
        eta: Option<DMatrix<f64>>,
    ) -> Self {
        let th = DVector::from_column_slice(theta0);
        let s = match est {
            Est::Sff(l) | Est::SffUi(l) => {
                let mut r = Rls::new(th, 1.0, l);
                r.p = DMatrix::from_diagonal(&DVector::from_column_slice(p0));
                if let (Est::SffUi(_), Some(e)) = (est, eta) {
                    r = r.unknown_input(e);
                }
                Solver::S(r)
            }
            _ => {
                let mut m = Mff::new(th, 1.0, 1.0).adaptive(1.0, 1.0).with_p0(p0);
                if let (Est::AmffUi, Some(e)) = (est, eta) {
                    m = m.unknown_input(e);
                }
                for (i, &t) in t_mem.iter().enumerate() {
                    m.lambda_min[i] = if t > 0.0 { 1.0 - dt / t } else { 1.0 };
                }
                Solver::M(m)
            }
        };
        Self {
            s,
            warm: (1.0 / dt).round() as usize,
            k: 0,
            ybar: 0.0,
            w: dt,
            xi_rel: XI_REL,
            sig2: 0.0,
            w_sig: (dt / 2.0).min(1.0),
        }
    }
    /// Excitation-aware forgetting ([`crate::excite`]) instead of the thesis's update.
    pub(crate) fn excitation_aware(mut self, dt: f64) -> Self {
        self.s = match self.s {
            Solver::M(m) => Solver::M(m.excitation_aware(dt)),
            Solver::S(s) => Solver::S(s.excitation_aware(dt)),
        };
        self
    }
    /// With the excitation-aware update of AMFF-RLS: model the free response of the
    /// regressors' filter (`HP²` at `fc`, [`crate::regress::ShearRegressor`]) after a detected
    /// change ([`crate::mff::Mff::filter_transient`]).
    pub(crate) fn filter_transient(mut self, dt: f64, fc: f64) -> Self {
        if let Solver::M(m) = self.s {
            let rho = (-2.0 * std::f64::consts::PI * fc * dt).exp();
            self.s = Solver::M(m.filter_transient(rho));
        }
        self
    }
    /// With the excitation-aware update of AMFF-RLS and a known input: compensate the bias of
    /// the noise in the regressors ([`crate::bias`]) of `structure`, channel noise variances
    /// `sigma2`.
    pub(crate) fn bias_compensation(
        mut self,
        structure: crate::bias::Structure,
        sigma2: Vec<f64>,
        dt: f64,
        fc: f64,
    ) -> Self {
        if let Solver::M(m) = self.s {
            let c = crate::bias::Compensation::new(structure, sigma2, dt, fc);
            self.s = Solver::M(m.bias_compensation(c));
        }
        self
    }
    /// Standard deviation of θ̂_i: `sqrt(σ̂² P_ii)`, σ̂² the running mean squared residual
    /// per measurement row (P is the covariance for unit noise).
    pub(crate) fn sd(&self, i: usize) -> f64 {
        (self.sig2 * self.s.p_diag(i)).max(0.0).sqrt()
    }
    pub(crate) fn step(&mut self, phi: &DMatrix<f64>, y: &DVector<f64>) -> Result<(), String> {
        self.ybar += self.w * (y.norm_squared() - self.ybar);
        let e = match &mut self.s {
            Solver::S(s) => s.update(phi, y)?,
            Solver::M(m) => {
                let lmin = m.lambda_min.clone();
                if self.k < self.warm {
                    m.lambda_min.fill(1.0);
                }
                m.xi = (self.xi_rel * self.ybar).max(1e-300);
                let e = m.update(phi, y)?;
                m.lambda_min = lmin;
                e
            }
        };
        let r2 = e.norm_squared() / e.len().max(1) as f64;
        self.sig2 += self.w_sig * (r2 - self.sig2);
        self.k += 1;
        Ok(())
    }
}

/// §5.4.3.1: SDOF Bouc–Wen force form (preset 3 or 4); θ = [c, k, β, γ] (`hyst`) or
/// [c, k] (β = γ = 0 assumed). β, γ in SI (1/(N·m)): 2e-3, 1e-3.
///
/// AMFF-RLS-UI is refused here: with one acceleration and the ground motion unknown there
/// is one measurement for one unknown input (m = r, condition (i) of §5.4.2), and the
/// regressors (relative ẍ, ẋ) themselves need the ground motion — not identifiable.
pub fn sdof(
    s: &Sampled,
    case: i32,
    est: Est,
    hyst: bool,
    noise: f64,
    seed: u64,
) -> Result<Histories, String> {
    if est == Est::AmffUi {
        return Err(
            "SDOF with unknown ground motion: m = r = 1 and the relative kinematics \
                    need ag; not identifiable (§5.4.2 condition (i))"
                .into(),
        );
    }
    let (m, n) = (125.53, 2.0);
    let np = if hyst { 4 } else { 2 };
    let mut rng = Rng::new(seed);
    let a = noisy(&s.a[0], noise, &mut rng);
    let ag = noisy(&s.ag, noise, &mut rng);
    let mut reg = CorrectorSdof::new(m, n, s.dt, FC);
    // case 1: damping known not to change (λ_c = 1)
    let t_c = if case == 1 { 0.0 } else { 2.0 };
    // the thesis's P₀ = 1e8 in its units (kN, kN·s/m, 1/(kN·m)): P_{i,0} = 1e8·s_i² in SI
    let p0 = [1e8 * 1e6, 1e8 * 1e6, 1e8 * 1e-6, 1e8 * 1e-6];
    let th0 = [100.0, 10e3, 0.0, 0.0];
    let mut d = Driver::new(
        est,
        &th0[..np],
        &p0[..np],
        s.dt,
        &[t_c, 0.5, 0.5, 0.5][..np],
        None,
    );
    let mut h = Histories::new(&["c", "k", "beta", "gamma", "lambda_c", "lambda_k"]);
    for k in 0..s.t.len() {
        if let Some((phi, y)) = reg.step(a[k], a[k] - ag[k], 0.0) {
            let phi = phi.columns(0, np).into_owned();
            d.step(&phi, &y)?;
        }
        let th = d.s.theta();
        let b = |i: usize| if hyst { th[i] } else { 0.0 };
        h.push(
            s.t[k],
            &[th[0], th[1], b(2), b(3), d.s.lambda(0), d.s.lambda(1)],
            &[s.c[0][k], s.k[0][k], 2e-3, 1e-3, 1.0, 1.0],
        );
    }
    Ok(h)
}

/// The regression of an N-storey shear building, sample by sample (what [`shear`] feeds the
/// estimator): `Φ_k`, `y_k`, the influence matrix η of the unknown input (if any) and the
/// true input through the same `HP²` as the regressors.
#[derive(Debug, Clone)]
pub struct ShearData {
    pub phi: Vec<DMatrix<f64>>,
    pub y: Vec<DVector<f64>>,
    pub eta: Option<DMatrix<f64>>,
    pub u_true: Vec<f64>,
}

/// Regressors of [`shear`] (same noise draws for the same seed).
pub fn shear_data(
    s: &Sampled,
    masses: &[f64],
    unknown: Option<usize>,
    noise: f64,
    seed: u64,
    fc: f64,
) -> ShearData {
    let nf = masses.len();
    let mut rng = Rng::new(seed);
    let rel: Vec<Vec<f64>> = (0..nf)
        .map(|i| s.a[i].iter().zip(&s.ag).map(|(a, g)| a - g).collect())
        .collect();
    let a_abs: Vec<Vec<f64>> = s.a.iter().map(|c| noisy(c, noise, &mut rng)).collect();
    let a_rel: Vec<Vec<f64>> = rel.iter().map(|c| noisy(c, noise, &mut rng)).collect();
    let ag = noisy(&s.ag, noise, &mut rng);
    let mut reg = ShearRegressor::new(masses.to_vec(), s.dt, fc);
    let eta = match unknown {
        Some(0) => Some(reg.eta_ground()),
        Some(j) => Some(reg.eta_load(j)),
        None => None,
    };
    let mut d = ShearData {
        phi: Vec::with_capacity(s.t.len()),
        y: Vec::with_capacity(s.t.len()),
        eta,
        u_true: Vec::with_capacity(s.t.len()),
    };
    let mut hp = [HighPass::new(s.dt, fc), HighPass::new(s.dt, fc)];
    let (mut ar, mut lhs) = (vec![0.0; nf], vec![0.0; nf]);
    for k in 0..s.t.len() {
        for i in 0..nf {
            let known_p = if unknown == Some(i + 1) {
                0.0
            } else {
                s.p[i][k]
            };
            match unknown {
                Some(0) => {
                    ar[i] = a_rel[i][k];
                    lhs[i] = masses[i] * a_rel[i][k] - known_p;
                }
                _ => {
                    ar[i] = a_abs[i][k] - ag[k];
                    lhs[i] = masses[i] * a_abs[i][k] - known_p;
                }
            }
        }
        let (phi, y) = reg.step(&ar, &lhs);
        d.phi.push(phi);
        d.y.push(y);
        let true_u = match unknown {
            Some(j) if j > 0 => s.p[j - 1][k],
            _ => s.ag[k],
        };
        let h0 = hp[0].step(true_u);
        d.u_true.push(hp[1].step(h0));
    }
    d
}

/// As [`shear_data`], but the regressors Φ from the noiseless accelerations and y from the
/// noisy ones: isolates the errors-in-variables bias (noise integrated into Φ).
pub fn shear_data_clean_phi(
    s: &Sampled,
    masses: &[f64],
    unknown: Option<usize>,
    noise: f64,
    seed: u64,
    fc: f64,
) -> ShearData {
    let clean = shear_data(s, masses, unknown, 0.0, seed, fc);
    let noisy = shear_data(s, masses, unknown, noise, seed, fc);
    ShearData {
        y: noisy.y,
        ..clean
    }
}

/// How much of the left side carries the overall scale of θ: with `y = Φθ` a change
/// θ → (1 + s)θ changes the (input-eliminated) prediction by `s·Πy`, so the scale is fixed
/// by `‖Πy‖` (the inertia) against the individual storey-force terms `Πφ_jθ_j` it is the
/// small difference of. Returns `sqrt(Σ‖Πy‖² / Σ_j Σ‖Πφ_jθ_j‖²)` over `[t0, t1]`, j over the
/// first `nk` (stiffness) columns.
pub fn scale_information(
    d: &ShearData,
    t: &[f64],
    t0: f64,
    t1: f64,
    theta: &DVector<f64>,
    nk: usize,
) -> f64 {
    let u = d.eta.as_ref().map(complement);
    let (mut num, mut den) = (0.0, 0.0);
    for k in 0..t.len() {
        if t[k] < t0 || t[k] > t1 {
            continue;
        }
        let y = match &u {
            Some(u) => u.transpose() * &d.y[k],
            None => d.y[k].clone(),
        };
        num += y.norm_squared();
        for j in 0..nk {
            let fj = d.phi[k].column(j) * theta[j];
            den += match &u {
                Some(u) => (u.transpose() * fj).norm_squared(),
                None => fj.norm_squared(),
            };
        }
    }
    (num / den).sqrt()
}

/// Off-line (batch) least squares on the samples of `d` with `t ∈ [t0, t1]`: with an
/// unknown input the rows are first projected on the complement of range η (the input
/// eliminated sample by sample, as the two-stage estimators do). Returns `θ` and the
/// singular values of the (column-scaled) stacked regressor, largest first — the best any
/// recursive estimator can do on these regressors, and how well they fix θ.
pub fn batch_ls(d: &ShearData, t: &[f64], t0: f64, t1: f64) -> (DVector<f64>, Vec<f64>) {
    let n = d.phi[0].ncols();
    let u = d.eta.as_ref().map(complement);
    let mut a = DMatrix::zeros(n, n);
    let mut b = DVector::zeros(n);
    for k in 0..t.len() {
        if t[k] < t0 || t[k] > t1 {
            continue;
        }
        let (phi, y) = match &u {
            Some(u) => (u.transpose() * &d.phi[k], u.transpose() * &d.y[k]),
            None => (d.phi[k].clone(), d.y[k].clone()),
        };
        a += phi.transpose() * &phi;
        b += phi.transpose() * y;
    }
    let sc = DVector::from_fn(n, |i, _| 1.0 / a[(i, i)].sqrt().max(1e-300));
    let an = DMatrix::from_fn(n, n, |i, j| a[(i, j)] * sc[i] * sc[j]);
    let bn = DVector::from_fn(n, |i, _| b[i] * sc[i]);
    let th = an
        .clone()
        .lu()
        .solve(&bn)
        .map(|x| x.component_mul(&sc))
        .unwrap_or_else(|| DVector::from_element(n, f64::NAN));
    let mut sv: Vec<f64> = an
        .symmetric_eigenvalues()
        .iter()
        .map(|e| e.max(0.0).sqrt())
        .collect();
    sv.sort_by(|x, y| y.total_cmp(x));
    (th, sv)
}

/// Orthonormal basis (m × (m − r)) of the complement of range η: the eigenvectors of the
/// projector `I − η(ηᵀη)⁻¹ηᵀ` with eigenvalue 1.
pub fn complement(eta: &DMatrix<f64>) -> DMatrix<f64> {
    let m = eta.nrows();
    let g = (eta.transpose() * eta).try_inverse().expect("ηᵀη regular");
    let pr = DMatrix::identity(m, m) - eta * g * eta.transpose();
    let ev = pr.symmetric_eigen();
    let cols: Vec<DVector<f64>> = (0..m)
        .filter(|&j| ev.eigenvalues[j] > 0.5)
        .map(|j| ev.eigenvectors.column(j).into_owned())
        .collect();
    DMatrix::from_columns(&cols)
}

/// §5.4.3.2 / §5.4.3.3: N-storey linear shear building; θ = [k₁…k_N, c₁…c_N].
/// `unknown`: `None` known input; `Some(0)` unknown ground motion (relative accelerations
/// measured); `Some(j)` unknown load on floor j.
#[allow(clippy::too_many_arguments)]
pub fn shear(
    s: &Sampled,
    masses: &[f64],
    est: Est,
    theta0: &[f64],
    p0: f64,
    unknown: Option<usize>,
    noise: f64,
    seed: u64,
    fc: f64,
) -> Result<Histories, String> {
    let nf = masses.len();
    let data = shear_data(s, masses, unknown, noise, seed, fc);
    let mut t_mem = vec![0.5; nf];
    t_mem.extend(vec![2.0; nf]);
    let mut d = Driver::new(
        est,
        theta0,
        &vec![p0; 2 * nf],
        s.dt,
        &t_mem,
        data.eta.clone(),
    );
    let mut names: Vec<String> = (1..=nf).map(|i| format!("k{i}")).collect();
    names.extend((1..=nf).map(|i| format!("c{i}")));
    names.extend((1..=nf).map(|i| format!("lambda_k{i}")));
    names.push("u_hat".into());
    let nref: Vec<&str> = names.iter().map(String::as_str).collect();
    let mut h = Histories::new(&nref);
    for k in 0..s.t.len() {
        d.step(&data.phi[k], &data.y[k])?;
        let th = d.s.theta();
        let mut e: Vec<f64> = th.iter().copied().collect();
        let mut tr: Vec<f64> = (0..nf).map(|i| s.k[i][k]).collect();
        tr.extend((0..nf).map(|i| s.c[i][k]));
        for i in 0..nf {
            e.push(d.s.lambda(i));
            tr.push(1.0);
        }
        e.push(d.s.f_hat());
        tr.push(data.u_true[k]);
        h.push(s.t[k], &e, &tr);
    }
    Ok(h)
}

/// Largest relative deviation of estimate `name` from the truth over `[t0, t1]`.
pub fn overshoot(h: &Histories, name: &str, t0: f64, t1: f64) -> f64 {
    let i = h.index(name);
    h.t.iter()
        .enumerate()
        .filter(|(_, t)| **t >= t0 && **t <= t1)
        .map(|(k, _)| ((h.est[i][k] - h.truth[i][k]) / h.truth[i][k]).abs())
        .fold(0.0, f64::max)
}

/// RMS of (estimate − truth) over RMS of truth for `name` on `[t0, t1]`.
pub fn rms_rel(h: &Histories, name: &str, t0: f64, t1: f64) -> f64 {
    let i = h.index(name);
    let (mut e, mut s) = (0.0, 0.0);
    for (k, t) in h.t.iter().enumerate() {
        if *t >= t0 && *t <= t1 {
            e += (h.est[i][k] - h.truth[i][k]).powi(2);
            s += h.truth[i][k].powi(2);
        }
    }
    (e / s).sqrt()
}
