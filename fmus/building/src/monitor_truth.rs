//! Truth for structural health monitoring: the frame's instantaneous (tangent) lateral
//! frequencies, the tangent storey stiffness of an equivalent shear model, and the hinge
//! state per storey, from the hinge states committed at the end of the last step.
//!
//! **Tangent stiffness.** The bilinear hinges make each member's bending tangent a function
//! of its set of yielding ends only ([`crate::hinge::HingeProps::tangent`]), so
//!
//! ```text
//! K_t(A) = Σ_e T_eᵀ k_t,e(A_e) T_e + K_G,
//! ```
//!
//! with `A_e` the active (plastically loading) ends of member e in the last committed step
//! and `K_G` the P-Δ geometric stiffness (zero when P-Δ is off). With no hinge active,
//! `K_t = K_0`, the initial stiffness of [`crate::modal`]. Everything below is a function of
//! the active set A alone, which is what makes caching by A exact.
//!
//! **Tangent frequencies.** The undamped modes of `K_t φ = ω² M φ`; a mode is lateral when
//! its share of kinetic energy on the horizontal DOFs, `Σ_horiz m_i φ_i²` (φᵀ M φ = 1), is
//! ≥ ½, as in [`crate::modal`]. The outputs are `f_k = ω_k / 2π` of the first [`N_MODES`]
//! lateral modes in ascending frequency. They are computed by subspace iteration
//! ([`subspace`]) with [`SUBSPACE`] vectors started from the elastic modes, on the banded
//! Cholesky factor of `K_t` that also gives the storey stiffness, to a relative change of
//! the eigenvalues ≤ 1e-12. If that does not converge (or `K_t` is not positive definite),
//! the dense method of [`crate::modal`] is the fallback: the massless rotations o condensed
//! statically, `K* = K_mm − K_mo K_oo⁻¹ K_om`, `(M_m^{-1/2} K* M_m^{-1/2}) y = ω² y`,
//! `f = √max(ω², 0) / 2π`.
//!
//! **Tangent storey stiffness.** The equivalent shear model of the 20 floors above ground:
//! with l the 20 floor horizontal DOFs and r every other DOF (B-1 sway, vertical
//! displacements, rotations), the laterally condensed tangent is
//! `K_L = K_ll − K_lr K_rr⁻¹ K_rl`. A fixed load pattern p (the first *elastic* lateral mode
//! times the floor masses, `p_j ∝ m_j φ_1,j`, Σ p_j = 1 N: [`crate::pushover::Pattern::FirstMode`])
//! gives `K_L u = p`, and for storey i (floor 0 = ground, u_0 = 0)
//!
//! ```text
//! V_i = Σ_{j ≥ i} p_j,    δ_i = u_i − u_{i−1},    k_i = V_i / δ_i    [N/m].
//! ```
//!
//! For a shear building (K_L tridiagonal with storey springs k_i) this returns the k_i
//! exactly, for any pattern. `u` is obtained without forming `K_L`: `K_t x = P` with `P_l = p`,
//! `P_r = 0` gives `x_r = −K_rr⁻¹ K_rl x_l` and hence `K_L x_l = p` (one banded Cholesky of
//! `K_t` and one solve). The pattern is fixed so that a change of k_i reflects a change of
//! stiffness, not of the load distribution.
//!
//! **Status rule** (outputs stay finite): bit 1 — `K_t` (or its rotational block `K_oo`) is
//! not positive definite: all `k_i` are reported as 0, and the frequencies as 0 if `K_oo`
//! cannot be condensed (otherwise a non-positive `ω²` gives f = 0, as in [`crate::modal`]);
//! bit 2 — fewer than [`N_MODES`] lateral modes: the missing frequencies are 0; bit 4 — some
//! storey drift δ_i is not positive: that `k_i` is reported as 0.
//!
//! **Hinge state per storey** i = 1…20: the columns of storey i (floor i−1 → floor i) and the
//! beams of floor i. Basement members and the ground-level beams belong to no storey; they
//! count in the totals only.

use crate::banded::{BandCholesky, BandMatrix};
use crate::element::Member;
use crate::frame::{add_element, Frame};
use crate::geometry::{GROUND, N_FLOORS};
use crate::newmark::ElementState;
use crate::pushover::Pattern;
use nalgebra::DMatrix;

pub mod subspace;

/// Number of lateral tangent frequencies reported.
pub const N_MODES: usize = 5;
/// Vectors of the subspace iteration.
pub const SUBSPACE: usize = 12;
/// Relative change of the eigenvalues at which the subspace iteration stops.
const SUBSPACE_TOL: f64 = 1e-12;
const SUBSPACE_ITERATIONS: usize = 60;

/// Status bit: the tangent stiffness is not positive definite.
pub const STATUS_NOT_POSITIVE_DEFINITE: i32 = 1;
/// Status bit: fewer than [`N_MODES`] lateral modes were found.
pub const STATUS_FEW_LATERAL_MODES: i32 = 2;
/// Status bit: some storey drift under the load pattern is not positive.
pub const STATUS_DRIFT_NOT_POSITIVE: i32 = 4;

/// The tangent truth of one active set.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Truth {
    /// Lateral tangent frequencies \[Hz\], ascending.
    pub frequencies: [f64; N_MODES],
    /// Tangent storey stiffness k_i \[N/m\] at index i − 1.
    pub storey_stiffness: [f64; N_FLOORS],
    /// 0, or the sum of the `STATUS_*` bits.
    pub status: i32,
}

/// The storey (1…20) a member belongs to, `None` for the basement and the ground beams.
pub fn storey_of(member: Member) -> Option<usize> {
    match member {
        Member::Column { storey, .. } => (storey >= GROUND).then(|| storey - GROUND + 1),
        Member::Beam { level, .. } => (level > GROUND).then(|| level - GROUND),
    }
}

/// The active-set mask of each member (bit a: end a yielding in the last step).
pub fn active_masks(elements: &[ElementState]) -> Vec<u8> {
    elements.iter().map(|s| s.hinge.active).collect()
}

/// `K_t(A) = Σ_e T_eᵀ k_t,e(A_e) T_e + K_G` for the masks `active` (one per element).
pub fn tangent_stiffness(frame: &Frame, active: &[u8]) -> BandMatrix {
    let mut k = frame.k_geometric.clone();
    for (e, &a) in frame.elements.iter().zip(active) {
        add_element(&mut k, e, &e.global_stiffness(&e.hinge.tangent(a)));
    }
    k
}

/// Storey stiffness `k_i = V_i / δ_i` from a floor load pattern `p` and the floor
/// displacements `u` it causes; the second value is the status (0 or
/// [`STATUS_DRIFT_NOT_POSITIVE`], the storeys concerned then 0).
pub fn storey_stiffness(p: &[f64; N_FLOORS], u: &[f64; N_FLOORS]) -> ([f64; N_FLOORS], i32) {
    let mut k = [0.0; N_FLOORS];
    let mut status = 0;
    let mut shear = 0.0;
    for i in (0..N_FLOORS).rev() {
        shear += p[i];
        let drift = u[i] - if i == 0 { 0.0 } else { u[i - 1] };
        let ki = shear / drift;
        if drift > 0.0 && ki.is_finite() {
            k[i] = ki;
        } else {
            status = STATUS_DRIFT_NOT_POSITIVE;
        }
    }
    (k, status)
}

/// The fixed parts of the evaluation: DOF partitions, the load pattern, the elastic truth.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct Monitor {
    massive: Vec<usize>,
    massless: Vec<usize>,
    /// Positions in `massive` of the horizontal DOFs.
    horizontal: Vec<usize>,
    /// Horizontal DOFs (all of them).
    horizontal_dofs: Vec<usize>,
    /// Start of the subspace iteration: the lowest elastic modes.
    start: Vec<Vec<f64>>,
    /// The load pattern p (Σ p = 1 N) at index i − 1 = floor i.
    pub pattern: [f64; N_FLOORS],
    /// The truth with no hinge active.
    pub elastic: Truth,
}

impl Monitor {
    pub fn new(frame: &Frame) -> Self {
        let n = frame.n_dofs();
        let massive: Vec<usize> = (0..n).filter(|&i| frame.mass[i] > 0.0).collect();
        let massless = (0..n).filter(|&i| frame.mass[i] == 0.0).collect();
        let horizontal = massive
            .iter()
            .enumerate()
            .filter(|(_, &i)| frame.influence[i] > 0.0)
            .map(|(p, _)| p)
            .collect();
        let start = crate::modal::modes(frame)
            .into_iter()
            .take(SUBSPACE)
            .map(|m| m.shape.as_slice().to_vec())
            .collect();
        let mut m = Self {
            massive,
            massless,
            horizontal,
            horizontal_dofs: (0..n).filter(|&i| frame.influence[i] > 0.0).collect(),
            start,
            pattern: Pattern::FirstMode.forces(frame),
            elastic: Truth {
                frequencies: [0.0; N_MODES],
                storey_stiffness: [0.0; N_FLOORS],
                status: 0,
            },
        };
        m.elastic = m.evaluate(frame, &vec![0; frame.elements.len()]);
        m
    }

    /// The truth for the active masks `active` (one per element of `frame`).
    pub fn evaluate(&self, frame: &Frame, active: &[u8]) -> Truth {
        let k = tangent_stiffness(frame, active);
        let Ok(chol) = BandCholesky::new(k.clone()) else {
            let (frequencies, status) = self.frequencies_dense(frame, &k);
            return Truth {
                frequencies,
                storey_stiffness: [0.0; N_FLOORS],
                status: status | STATUS_NOT_POSITIVE_DEFINITE,
            };
        };
        let (storey_stiffness, s2) = self.storey_stiffness(frame, &chol);
        let (frequencies, s1) = match self.frequencies_subspace(frame, &chol) {
            Some(f) => (f, 0),
            None => self.frequencies_dense(frame, &k),
        };
        Truth {
            frequencies,
            storey_stiffness,
            status: s1 | s2,
        }
    }

    /// The lateral frequencies by subspace iteration; `None` if it does not converge or
    /// finds fewer than [`N_MODES`] lateral modes among the converged ones.
    pub fn frequencies_subspace(
        &self,
        frame: &Frame,
        chol: &BandCholesky,
    ) -> Option<[f64; N_MODES]> {
        let lateral = |phi: &[f64]| {
            self.horizontal_dofs
                .iter()
                .map(|&i| frame.mass[i] * phi[i] * phi[i])
                .sum::<f64>()
                >= 0.5
        };
        let wanted = |r: &subspace::Ritz| {
            r.vectors
                .iter()
                .enumerate()
                .filter(|(_, v)| lateral(v))
                .nth(N_MODES - 1)
                .map_or(usize::MAX - 2, |(j, _)| j + 1)
        };
        let ritz = subspace::lowest(
            chol,
            &frame.mass,
            &self.start,
            SUBSPACE_TOL,
            SUBSPACE_ITERATIONS,
            wanted,
        )?;
        let mut f = [0.0; N_MODES];
        let omega2 = ritz
            .values
            .iter()
            .zip(&ritz.vectors)
            .filter(|(_, v)| lateral(v))
            .map(|(l, _)| *l);
        for (fk, l) in f.iter_mut().zip(omega2) {
            *fk = l.max(0.0).sqrt() / (2.0 * std::f64::consts::PI);
        }
        f.iter().all(|x| x.is_finite()).then_some(f)
    }

    /// The truth of the committed element states, `elastic` when no hinge is active.
    pub fn evaluate_states(&self, frame: &Frame, elements: &[ElementState]) -> Truth {
        if elements.iter().all(|s| s.hinge.active == 0) {
            return self.elastic;
        }
        self.evaluate(frame, &active_masks(elements))
    }

    /// The lateral frequencies by the dense method of [`crate::modal`] (the fallback).
    pub fn frequencies_dense(&self, frame: &Frame, k: &BandMatrix) -> ([f64; N_MODES], i32) {
        let mut f = [0.0; N_MODES];
        let k = k.to_dense();
        let pick = |rows: &[usize], cols: &[usize]| {
            DMatrix::from_fn(rows.len(), cols.len(), |a, b| k[(rows[a], cols[b])])
        };
        let (mm, oo) = (&self.massive, &self.massless);
        let Some(chol) = pick(oo, oo).cholesky() else {
            return (f, STATUS_NOT_POSITIVE_DEFINITE);
        };
        let kmo = pick(mm, oo);
        let kstar = pick(mm, mm) - &kmo * chol.solve(&kmo.transpose());
        let s: Vec<f64> = mm.iter().map(|&i| 1.0 / frame.mass[i].sqrt()).collect();
        let a = DMatrix::from_fn(mm.len(), mm.len(), |p, q| {
            0.5 * (s[p] * kstar[(p, q)] * s[q] + s[q] * kstar[(q, p)] * s[p])
        });
        let eig = a.symmetric_eigen();
        let mut order: Vec<usize> = (0..mm.len()).collect();
        order.sort_by(|&p, &q| eig.eigenvalues[p].total_cmp(&eig.eigenvalues[q]));
        let lateral = order.into_iter().filter(|&p| {
            let y = eig.eigenvectors.column(p);
            self.horizontal.iter().map(|&h| y[h] * y[h]).sum::<f64>() >= 0.5
        });
        let mut found = 0;
        for (fk, p) in f.iter_mut().zip(lateral) {
            *fk = eig.eigenvalues[p].max(0.0).sqrt() / (2.0 * std::f64::consts::PI);
            found += 1;
        }
        let mut status = if found < N_MODES {
            STATUS_FEW_LATERAL_MODES
        } else {
            0
        };
        if f.iter().any(|x| !x.is_finite()) {
            f = [0.0; N_MODES];
            status |= STATUS_NOT_POSITIVE_DEFINITE;
        }
        (f, status)
    }

    fn storey_stiffness(&self, frame: &Frame, chol: &BandCholesky) -> ([f64; N_FLOORS], i32) {
        let mut x = vec![0.0; frame.n_dofs()];
        for (i, &d) in frame.floor_dofs.iter().enumerate() {
            x[d] = self.pattern[i];
        }
        chol.solve_mut(&mut x);
        let u = std::array::from_fn(|i| x[frame.floor_dofs[i]]);
        storey_stiffness(&self.pattern, &u)
    }
}

/// Hinge state per storey.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub struct HingeSummary {
    /// Member ends yielding (plastic loading) in the last step, storey i at index i − 1.
    pub active: [i32; N_FLOORS],
    /// Member ends that have yielded so far (θ_p ≠ 0).
    pub yielded: [i32; N_FLOORS],
    /// Peak so far of the curvature ductility over the storey's member ends (0 without peaks).
    pub peak_ductility: [f64; N_FLOORS],
    /// Member ends yielding in the last step, all members (basement included).
    pub active_total: i32,
}

impl HingeSummary {
    /// From the committed states and, optionally, each member end's peak ductility so far
    /// ([`crate::Tracker::hinge_peaks`]).
    pub fn of(frame: &Frame, elements: &[ElementState], peaks: Option<&[[f64; 2]]>) -> Self {
        let mut h = Self::default();
        for (j, (e, s)) in frame.elements.iter().zip(elements).enumerate() {
            let active = s.hinge.active.count_ones() as i32;
            h.active_total += active;
            let Some(i) = storey_of(e.member) else {
                continue;
            };
            h.active[i - 1] += active;
            h.yielded[i - 1] += s.hinge.theta_p.iter().filter(|&&t| t != 0.0).count() as i32;
            if let Some(pk) = peaks.and_then(|p| p.get(j)) {
                let m = &mut h.peak_ductility[i - 1];
                *m = m.max(pk[0]).max(pk[1]);
            }
        }
        h
    }
}
