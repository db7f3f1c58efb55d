//! Newmark average acceleration (γ = 1/2, β = 1/4) with Newton equilibrium iterations.
//!
//! With the increment Δu over a step h:
//!
//! ```text
//! v_{n+1} = (2/h) Δu - v_n,    a_{n+1} = (4/h²)(Δu - h v_n) - a_n,
//! R(Δu) = p_{n+1} - M a_{n+1} - C v_{n+1} - f_int(u_n + Δu) - K_G (u_n + Δu),
//! K̂ δ = R,   K̂ = K_t + (4/h²) M + (2/h) C + K_G.
//! ```
//!
//! `C = α M + β K_0` is constant (initial-stiffness Rayleigh damping). The hinge tangent is
//! piecewise constant, so K̂ only changes when the set of yielding hinge ends changes: the
//! factor of the initial K̂ is kept for the whole run, and a tangent K̂ is assembled and
//! factored (banded Cholesky) only when an iterate's active set differs from the one of
//! the current factor (full Newton, which ends in one more iteration once the active set
//! is right). After [`Settings::newton_iterations`] the iteration falls back to the initial
//! K̂ (modified Newton, convergent for a stiffer matrix). Convergence:
//! `‖R‖∞ ≤ rtol · max(‖p‖∞, ‖M a‖∞, ‖f_int‖∞, 1 N)`.
//!
//! Energies (trapezoidal in Δu, which makes the balance exact at equilibrium for this
//! scheme): input `Σ Δuᵀ(p_n + p_{n+1})/2` split into ground and device parts, kinetic
//! `½ vᵀ M v`, damping `Σ Δuᵀ C (v_n + v_{n+1})/2`, elastic (member strain energy plus
//! `½ uᵀ K_G u`) and hysteretic (hinge plastic work, see [`crate::hinge`]).

use crate::banded::{BandCholesky, BandMatrix, SparseRows};
use crate::frame::{add_element, Frame};
use crate::geometry::N_FLOORS;
use crate::hinge::HingeTrial;
use crate::modal;
use std::sync::Arc;
use std::time::{Duration, Instant};

mod jump;
mod kernel;
mod residual;
mod scheme;
mod snapshot;
pub use snapshot::Snapshot;

/// Integration settings.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Settings {
    /// Time step h \[s\].
    pub dt: f64,
    /// Relative residual tolerance.
    pub rtol: f64,
    /// Full-Newton iterations before falling back to the initial stiffness.
    pub newton_iterations: usize,
    /// Total iteration limit per step.
    pub max_iterations: usize,
}

impl Default for Settings {
    fn default() -> Self {
        Self {
            dt: 0.005,
            rtol: 1e-10,
            newton_iterations: 25,
            max_iterations: 2000,
        }
    }
}

/// A failure of a step (the state is left at the last committed step).
#[derive(Debug, Clone, PartialEq)]
pub enum StepError {
    NotConverged { iterations: usize, residual: f64 },
    NotPositiveDefinite,
    NonFinite,
}

impl std::fmt::Display for StepError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::NotConverged {
                iterations,
                residual,
            } => write!(
                f,
                "no equilibrium after {iterations} iterations (residual {residual:.3e} N)"
            ),
            Self::NotPositiveDefinite => f.write_str("tangent matrix not positive definite"),
            Self::NonFinite => f.write_str("non-finite input or state"),
        }
    }
}

impl std::error::Error for StepError {}

/// Energy terms since the start \[J\].
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub struct Energies {
    pub input_ground: f64,
    pub input_devices: f64,
    pub kinetic: f64,
    pub damping: f64,
    pub elastic: f64,
    pub hysteretic: f64,
}

impl Energies {
    /// (input − stored − dissipated) / input.
    pub fn relative_error(&self) -> f64 {
        let input = self.input_ground + self.input_devices;
        let out = self.kinetic + self.damping + self.elastic + self.hysteretic;
        (input - out) / input.abs().max(f64::MIN_POSITIVE)
    }
}

/// Counters and wall time spent per phase.
#[derive(Debug, Clone, Copy, Default, serde::Serialize, serde::Deserialize)]
pub struct Stats {
    pub steps: u64,
    pub iterations: u64,
    pub factorisations: u64,
    /// State determination, internal forces and residuals.
    pub assembly: Duration,
    /// Tangent assembly and Cholesky factorisations.
    pub factorisation: Duration,
    /// Triangular solves.
    pub solve: Duration,
}

/// Committed state of one element.
#[derive(Debug, Clone, Copy, Default, serde::Serialize, serde::Deserialize)]
pub struct ElementState {
    pub deformation: [f64; 3],
    pub axial: f64,
    pub hinge: HingeTrial,
}

/// The time-stepping simulator of a [`Frame`].
#[derive(Debug, serde::Serialize, serde::Deserialize)]
pub struct Simulator {
    /// The frame (read-only; shared by copies of the simulator).
    pub frame: Arc<Frame>,
    pub settings: Settings,
    /// Rayleigh coefficients (α, β).
    pub rayleigh: (f64, f64),
    // The matrices below are read-only between changes of the step size or of the hinge
    // active set, and then replaced whole: shared (`Arc`), so that a copy of the simulator
    // (an FMU state saved before a step, to roll back to) copies the state, not them.
    c: Arc<BandMatrix>,
    /// C and K_G by nonzeros, for the products of every iteration (the same bits as the
    /// band products, see [`SparseRows`]).
    c_rows: Arc<SparseRows>,
    kg_rows: Arc<SparseRows>,
    base: Arc<BandMatrix>,
    initial_factor: Arc<BandCholesky>,
    tangent_factor: Option<(Vec<u8>, Arc<BandCholesky>)>,
    use_tangent: bool,
    /// Newmark (γ, β) other than average acceleration, see [`Simulator::set_newmark_mut`].
    scheme: Option<(f64, f64)>,
    /// Time \[s\] and the state at it.
    pub time: f64,
    pub u: Vec<f64>,
    pub v: Vec<f64>,
    pub a: Vec<f64>,
    /// Ground acceleration and device forces of the last step.
    pub ag: f64,
    pub forces: [f64; N_FLOORS],
    pub elements: Vec<ElementState>,
    pub energies: Energies,
    /// Plastic work of each hinge end \[J\].
    pub hinge_work: Vec<[f64; 2]>,
    pub stats: Stats,
    /// The elements' state-determination kernels, on the element DOFs padded to the dummy
    /// index n (where displacement vectors hold 0 and force vectors collect nothing used).
    kernels: Arc<kernel::Kernels>,
    /// Internal forces at the committed state (length n + 1, see `pad_dofs`).
    f_int: Vec<f64>,
    p_ground: Vec<f64>,
    p_dev: Vec<f64>,
    /// Scratch for the loads of the step being taken (swapped with the committed ones).
    p_ground_next: Vec<f64>,
    p_dev_next: Vec<f64>,
    trial: Vec<ElementState>,
    s_du: Vec<f64>,
    s_r: Vec<f64>,
    s_v: Vec<f64>,
    s_a: Vec<f64>,
    s_f: Vec<f64>,
    s_tmp: Vec<f64>,
    s_cv: Vec<f64>,
    s_u1: Vec<f64>,
    /// The total load of the step being taken, p_ground + p_dev.
    s_p: Vec<f64>,
    cv: Vec<f64>,
}

crate::clone_by_fields!(Simulator {
    frame,
    settings,
    rayleigh,
    c,
    c_rows,
    kg_rows,
    base,
    initial_factor,
    tangent_factor,
    use_tangent,
    scheme,
    time,
    u,
    v,
    a,
    ag,
    forces,
    elements,
    energies,
    hinge_work,
    stats,
    kernels,
    f_int,
    p_ground,
    p_dev,
    cv,
};
// Overwritten by every step before they are read: the next loads, the trial element
// states and the step's vectors (`s_u1[n]` stays 0: no step writes it).
scratch {
    p_ground_next,
    p_dev_next,
    trial,
    s_du,
    s_r,
    s_v,
    s_a,
    s_f,
    s_tmp,
    s_cv,
    s_u1,
    s_p,
});

impl Simulator {
    /// A simulator at rest; the Rayleigh coefficients come from the frame's modes.
    pub fn new(frame: Frame, settings: Settings) -> Result<Self, StepError> {
        let modes = modal::modes(&frame);
        let (i, j) = frame.params.damping_modes;
        let rayleigh = modal::rayleigh(
            frame.params.damping_ratio,
            modes[i - 1].omega,
            modes[j - 1].omega,
        );
        Self::with_rayleigh(frame, settings, rayleigh)
    }

    /// A simulator at rest with given Rayleigh coefficients (α, β).
    pub fn with_rayleigh(
        frame: Frame,
        settings: Settings,
        rayleigh: (f64, f64),
    ) -> Result<Self, StepError> {
        let n = frame.n_dofs();
        let h = settings.dt;
        let m = frame.mass_band();
        let mut c = BandMatrix::zeros(n, m.half_bandwidth());
        c.axpy_mut(rayleigh.0, &m);
        c.axpy_mut(rayleigh.1, &frame.k_initial());
        let mut base = frame.k_geometric.clone();
        base.axpy_mut(4.0 / (h * h), &m);
        base.axpy_mut(2.0 / h, &c);
        let mut k0 = base.clone();
        k0.axpy_mut(1.0, &frame.k_elastic);
        let initial_factor = BandCholesky::new(k0).map_err(|_| StepError::NotPositiveDefinite)?;
        let ne = frame.elements.len();
        let kernels = Arc::new(kernel::Kernels::new(&frame.elements, n));
        Ok(Self {
            settings,
            rayleigh,
            c_rows: Arc::new(c.to_sparse()),
            kg_rows: Arc::new(frame.k_geometric.to_sparse()),
            c: Arc::new(c),
            base: Arc::new(base),
            initial_factor: Arc::new(initial_factor),
            tangent_factor: None,
            use_tangent: false,
            scheme: None,
            time: 0.0,
            u: vec![0.0; n],
            v: vec![0.0; n],
            a: vec![0.0; n],
            ag: 0.0,
            forces: [0.0; N_FLOORS],
            elements: vec![ElementState::default(); ne],
            energies: Energies::default(),
            hinge_work: vec![[0.0; 2]; ne],
            stats: Stats::default(),
            kernels,
            f_int: vec![0.0; n + 1],
            p_ground: vec![0.0; n],
            p_dev: vec![0.0; n],
            p_ground_next: vec![0.0; n],
            p_dev_next: vec![0.0; n],
            trial: vec![ElementState::default(); ne],
            s_du: vec![0.0; n],
            s_r: vec![0.0; n],
            s_v: vec![0.0; n],
            s_a: vec![0.0; n],
            s_f: vec![0.0; n + 1],
            s_tmp: vec![0.0; n],
            s_cv: vec![0.0; n],
            s_u1: vec![0.0; n + 1],
            s_p: vec![0.0; n],
            cv: vec![0.0; n],
            frame: Arc::new(frame),
        })
    }

    /// Change the step to `dt`: rebuilds the constant part of K̂ and refactors the initial
    /// K̂ (the tangent factor is dropped). No cost when `dt` is unchanged.
    pub fn set_dt_mut(&mut self, dt: f64) -> Result<(), StepError> {
        if !(dt.is_finite() && dt > 0.0) {
            return Err(StepError::NonFinite);
        }
        if dt == self.settings.dt {
            return Ok(());
        }
        self.refactor_mut(dt, self.scheme)
    }

    /// Set the loads at t = 0 (the structure at rest): the accelerations follow from
    /// equilibrium, `M a_0 = p_0` (device forces act on the massive floor DOFs only).
    /// Call before the first step; without it the loads at t = 0 are taken as zero.
    pub fn initialize_mut(&mut self, ag: f64, forces: &[f64; N_FLOORS]) {
        let n = self.frame.n_dofs();
        for i in 0..n {
            self.p_ground[i] = -self.frame.mass[i] * self.frame.influence[i] * ag;
            self.p_dev[i] = 0.0;
        }
        self.frame.add_device_forces(forces, &mut self.p_dev);
        for i in 0..n {
            let m = self.frame.mass[i];
            self.a[i] = if m > 0.0 {
                (self.p_ground[i] + self.p_dev[i] - self.f_int[i]) / m
            } else {
                0.0
            };
        }
        self.ag = ag;
        self.forces = *forces;
    }

    /// State determination at `u` (length n + 1, `u[n] = 0`): trial element states and
    /// internal forces (incl. K_G u) into `s_f` (see [`kernel`]).
    fn state_determination(&mut self, u: &[f64]) {
        let Self {
            frame,
            kg_rows,
            kernels,
            elements,
            trial,
            s_f,
            ..
        } = self;
        s_f.iter_mut().for_each(|x| *x = 0.0);
        kernels.determine(&frame.elements, elements, trial, u, s_f);
        if frame.params.p_delta {
            kg_rows.mul_vec(u, &mut self.s_tmp);
            for (f, g) in self.s_f.iter_mut().zip(&self.s_tmp) {
                *f += g;
            }
        }
    }

    fn masks(states: &[ElementState]) -> impl Iterator<Item = u8> + '_ {
        states.iter().map(|s| s.hinge.active)
    }

    fn factor_tangent(&mut self) -> Result<(), StepError> {
        let t0 = Instant::now();
        let mut k = BandMatrix::clone(&self.base);
        for (e, s) in self.frame.elements.iter().zip(&self.trial) {
            add_element(&mut k, e, &e.global_stiffness(&s.hinge.tangent));
        }
        let f = BandCholesky::new(k).map_err(|_| StepError::NotPositiveDefinite)?;
        self.tangent_factor = Some((Self::masks(&self.trial).collect(), Arc::new(f)));
        self.use_tangent = true;
        self.stats.factorisations += 1;
        self.stats.factorisation += t0.elapsed();
        Ok(())
    }

    /// Advance one step h with the ground acceleration `ag` [m/s²] and the storey device
    /// forces `forces` \[N\] at the end of the step.
    pub fn step_mut(&mut self, ag: f64, forces: &[f64; N_FLOORS]) -> Result<(), StepError> {
        if !ag.is_finite() || forces.iter().any(|f| !f.is_finite()) {
            return Err(StepError::NonFinite);
        }
        let n = self.frame.n_dofs();
        let h = self.settings.dt;
        let (c1, c2) = (2.0 / h, 4.0 / (h * h));
        let scheme = self.scheme;
        let mut p_ground = std::mem::take(&mut self.p_ground_next);
        let mut p_dev = std::mem::take(&mut self.p_dev_next);
        let (p_ground_old, p_dev_old) = (
            std::mem::take(&mut self.p_ground),
            std::mem::take(&mut self.p_dev),
        );
        for ((pg, pd), (m, r)) in p_ground[..n]
            .iter_mut()
            .zip(&mut p_dev[..n])
            .zip(self.frame.mass[..n].iter().zip(&self.frame.influence[..n]))
        {
            *pg = -m * r * ag;
            *pd = 0.0;
        }
        self.frame.add_device_forces(forces, &mut p_dev);
        for (p, (pg, pd)) in self.s_p[..n]
            .iter_mut()
            .zip(p_ground[..n].iter().zip(&p_dev[..n]))
        {
            *p = pg + pd;
        }
        let p_scale = residual::load_scale(&self.s_p[..n]);

        self.s_du.iter_mut().for_each(|x| *x = 0.0);
        let mut trial_is_committed = true;
        let mut it = 0;
        loop {
            let t0 = Instant::now();
            if let Some((g, b)) = scheme {
                self.kinematics_mut(n, g, b);
            } else {
                for (((sv, sa), su1), ((du, v), (a, u))) in self.s_v[..n]
                    .iter_mut()
                    .zip(&mut self.s_a[..n])
                    .zip(&mut self.s_u1[..n])
                    .zip(
                        self.s_du[..n]
                            .iter()
                            .zip(&self.v[..n])
                            .zip(self.a[..n].iter().zip(&self.u[..n])),
                    )
                {
                    *sv = c1 * du - v;
                    *sa = c2 * (du - h * v) - a;
                    *su1 = u + du;
                }
            }
            if trial_is_committed && scheme.is_some() {
                // the committed internal forces, but the velocity of Δu = 0 is not −v_n
                self.c_rows.mul_vec(&self.s_v, &mut self.s_cv);
            } else if trial_is_committed {
                // the first iterate is the committed state: its internal forces are f_int
                // and its velocity is -v_n, so C v = -(C v_n) exactly (negation is exact)
                for (cv, c0) in self.s_cv.iter_mut().zip(&self.cv) {
                    *cv = -c0;
                }
            } else {
                let u1 = std::mem::take(&mut self.s_u1);
                self.state_determination(&u1);
                self.s_u1 = u1;
                self.c_rows.mul_vec(&self.s_v, &mut self.s_cv);
            }
            let f_int = if trial_is_committed {
                &self.f_int
            } else {
                &self.s_f
            };
            let (rmax, scale) = residual::residual(
                &mut self.s_r[..n],
                &self.s_p,
                p_scale,
                &self.frame.mass,
                &self.s_a,
                &self.s_cv,
                f_int,
            );
            self.stats.assembly += t0.elapsed();
            if !rmax.is_finite() {
                self.p_ground = p_ground_old;
                self.p_dev = p_dev_old;
                self.p_ground_next = p_ground;
                self.p_dev_next = p_dev;
                return Err(StepError::NonFinite);
            }
            if rmax <= self.settings.rtol * scale {
                if trial_is_committed {
                    // converged without moving: the trial state is the committed one
                    self.s_f.copy_from_slice(&self.f_int);
                    self.trial.copy_from_slice(&self.elements);
                }
                break;
            }
            if it >= self.settings.max_iterations {
                self.p_ground = p_ground_old;
                self.p_dev = p_dev_old;
                self.p_ground_next = p_ground;
                self.p_dev_next = p_dev;
                return Err(StepError::NotConverged {
                    iterations: it,
                    residual: rmax,
                });
            }
            // Choose the matrix: initial when no hinge yields, else the tangent of the
            // current active set (refactored only if that set changed).
            if it == 0 {
                // keep the factor of the previous step
            } else if it < self.settings.newton_iterations {
                if Self::masks(&self.trial).all(|m| m == 0) {
                    self.use_tangent = false;
                } else {
                    let same = self
                        .tangent_factor
                        .as_ref()
                        .is_some_and(|(m, _)| m.iter().copied().eq(Self::masks(&self.trial)));
                    if same {
                        self.use_tangent = true;
                    } else if let Err(e) = self.factor_tangent() {
                        self.p_ground = p_ground_old;
                        self.p_dev = p_dev_old;
                        self.p_ground_next = p_ground;
                        self.p_dev_next = p_dev;
                        return Err(e);
                    }
                }
            } else {
                self.use_tangent = false;
            }
            let t1 = Instant::now();
            let factor = match (&self.tangent_factor, self.use_tangent) {
                (Some((_, f)), true) => f,
                _ => &self.initial_factor,
            };
            factor.solve_mut(&mut self.s_r);
            for (du, r) in self.s_du[..n].iter_mut().zip(&self.s_r[..n]) {
                *du += r;
            }
            self.stats.solve += t1.elapsed();
            trial_is_committed = false;
            it += 1;
        }
        self.stats.iterations += it as u64;
        self.stats.steps += 1;
        self.commit(&p_ground_old, &p_dev_old, &p_ground, &p_dev);
        self.p_ground = p_ground;
        self.p_dev = p_dev;
        self.p_ground_next = p_ground_old;
        self.p_dev_next = p_dev_old;
        self.ag = ag;
        self.forces = *forces;
        self.time += h;
        Ok(())
    }

    fn commit(&mut self, pg0: &[f64], pd0: &[f64], pg1: &[f64], pd1: &[f64]) {
        let n = self.frame.n_dofs();
        let e = &mut self.energies;
        let mut kinetic = 0.0;
        let loads = pg0[..n]
            .iter()
            .zip(&pg1[..n])
            .zip(pd0[..n].iter().zip(&pd1[..n]));
        let rest = self.s_du[..n]
            .iter()
            .zip(self.cv[..n].iter().zip(&self.s_cv[..n]))
            .zip(self.frame.mass[..n].iter().zip(&self.s_v[..n]));
        for (((g0, g1), (d0, d1)), ((&du, (cv0, cv1)), (m, sv))) in loads.zip(rest) {
            e.input_ground += du * 0.5 * (g0 + g1);
            e.input_devices += du * 0.5 * (d0 + d1);
            e.damping += du * 0.5 * (cv0 + cv1);
            kinetic += 0.5 * m * sv * sv;
        }
        e.kinetic = kinetic;
        let mut elastic = 0.0;
        for (k, (old, new)) in self.elements.iter().zip(&self.trial).enumerate() {
            for a in 0..2 {
                let dtp = new.hinge.theta_p[a] - old.hinge.theta_p[a];
                // an elastic end adds ±0 (finite moments), which leaves the work (a sum
                // from +0, never −0) unchanged: skipped
                if dtp != 0.0 {
                    self.hinge_work[k][a] +=
                        0.5 * (old.hinge.moment[a] + new.hinge.moment[a]) * dtp;
                }
            }
            let q = new.deformation;
            let th = new.hinge.theta_p;
            elastic += 0.5
                * (new.axial * q[0]
                    + new.hinge.moment[0] * (q[1] - th[0])
                    + new.hinge.moment[1] * (q[2] - th[1]));
        }
        for (u, du) in self.u[..n].iter_mut().zip(&self.s_du[..n]) {
            *u += du;
        }
        if self.frame.params.p_delta {
            self.kg_rows.mul_vec(&self.u, &mut self.s_tmp);
            elastic += 0.5
                * self
                    .u
                    .iter()
                    .zip(&self.s_tmp)
                    .map(|(a, b)| a * b)
                    .sum::<f64>();
        }
        e.elastic = elastic;
        e.hysteretic = self.hinge_work.iter().flatten().sum();
        // the scratch vectors are overwritten before they are read again: swap, not copy
        std::mem::swap(&mut self.v, &mut self.s_v);
        std::mem::swap(&mut self.a, &mut self.s_a);
        std::mem::swap(&mut self.f_int, &mut self.s_f);
        std::mem::swap(&mut self.cv, &mut self.s_cv);
        std::mem::swap(&mut self.elements, &mut self.trial);
    }
}
