//! The reduced-order design model of the building (thesis eq. 4.24–4.25).
//!
//! From the building crate's linear model (M, C = αM + βK₀, K₀, r, G; 291 DOFs):
//!
//! 1. **Static (Guyan) condensation** to the 20 lateral floor DOFs `l` (floors 1…20); every
//!    other DOF `o` (vertical, rotational, the B-1 level) follows statically:
//!    `K* = K_ll − K_lo K_oo⁻¹ K_ol`, `M* = M_ll` (lumped floor masses of the frame).
//! 2. **Modal truncation** to the first `n_modes` modes of `K* φ = ω² M* φ` (φᵀM*φ = 1,
//!    Φ = [φ₁ … φ_r]); modal damping from the plant's Rayleigh coefficients,
//!    `2ζ_kω_k = α + βω_k²`.
//!
//! With the state `x = [q; q̇]` (modal coordinates, dimension 2r), storey device forces `f`
//! (20, docs/interface-contract.md sign: the frame receives `G_l f`, −f_i on floor i, +f_i on floor i−1) and
//! the per-device control `u` (one entry per storey that has devices, `f = K_f u`, eq. 4.24,
//! `K_f` holding the device counts):
//!
//! ```text
//! ẋ = A x + B_f f + E ẍ_g,   A = [[0, I], [−Ω², −2ZΩ]],  B_f = [0; ΦᵀG_l],  E = [0; −ΦᵀM*1]
//! a = C_e x + D_ef f + F_e ẍ_g   (absolute floor accelerations, all 20 floors)
//! C_e = [−ΦΩ², −Φ2ZΩ],  D_ef = M*⁻¹G_l,  F_e = 1 − ΦΦᵀM*1,   B = B_f K_f,  D_e = D_ef K_f
//! ```
//!
//! and the measured outputs are the rows of the sensor mask (`C_m`, `D_m`, `F_m`).
//!
//! **Force feedthrough with the truncated modes' residual.** Each truncated mode k adds
//! `φ_k q̈_k` to the accelerations; above its resonance (the sampled loop's one-period
//! reaction) `q̈_k → φ_kᵀG_l f`, so the complete feedthrough is `Σ_all φφᵀG_l = M*⁻¹G_l`
//! (mass-normalised modes), not the kept part `ΦΦᵀG_l` (the DC-matched residualisation, in
//! which a truncated mode contributes no acceleration). With `ΦΦᵀG_l` and devices in the
//! upper storeys (Table 3-4 layout) the estimator attributes the instantaneous acceleration
//! of a force step to the kept modes and the loop force → acceleration → estimate → force
//! drives the truncated modes: the 20-mode linear plant with a 5…15-mode LQG has a discrete
//! closed-loop spectral radius of 1.010…1.117 at 15.0–15.7 Hz (modes 19–20); with `M*⁻¹G_l` it is stable
//! at every order (`examples/spillover.rs`, docs/controller.md). At r = 20, `ΦΦᵀ = M*⁻¹`:
//! the two agree. The ground feedthrough keeps the static residual `1 − ΦΦᵀM*1` (ground
//! motion is slow against the truncated modes).

use building::{modal, Frame, Params};
use nalgebra::{DMatrix, DVector};

/// Storeys / floors of the building.
pub const N: usize = 20;

/// The design model (module docs). Matrices are dense nalgebra matrices.
#[derive(Debug, Clone)]
pub struct DesignModel {
    /// Circular frequencies of the kept modes [rad/s].
    pub omega: Vec<f64>,
    /// Modal damping ratios of the kept modes.
    pub zeta: Vec<f64>,
    /// Mass-normalised lateral mode shapes (20 × r).
    pub phi: DMatrix<f64>,
    pub a: DMatrix<f64>,
    /// Input matrix of the 20 storey forces (2r × 20).
    pub bf: DMatrix<f64>,
    /// Ground-acceleration input (2r × 1).
    pub e: DMatrix<f64>,
    /// Absolute floor accelerations (20 × 2r), force feedthrough (20 × 20), ground (20 × 1).
    pub ce: DMatrix<f64>,
    pub def: DMatrix<f64>,
    pub fe: DMatrix<f64>,
    /// Frequencies of the full (uncondensed) building model, lateral modes only \[Hz\].
    pub building_lateral_hz: Vec<f64>,
}

/// Condensed lateral stiffness K* and floor masses of the building (20 × 20, 20), plus the
/// Rayleigh coefficients of the plant and its lateral mode frequencies \[Hz\].
pub fn condensed(params: &Params) -> (DMatrix<f64>, DVector<f64>, (f64, f64), Vec<f64>) {
    let frame = Frame::benchmark(params.clone());
    let modes = modal::modes(&frame);
    let (i, j) = params.damping_modes;
    let rayleigh = modal::rayleigh(params.damping_ratio, modes[i - 1].omega, modes[j - 1].omega);
    let lateral_hz = modes
        .iter()
        .filter(|m| m.kind == modal::ModeKind::Lateral)
        .map(|m| m.frequency_hz())
        .collect();
    let k = frame.k_initial().to_dense();
    let l: Vec<usize> = frame.floor_dofs.to_vec();
    let o: Vec<usize> = (0..frame.n_dofs()).filter(|d| !l.contains(d)).collect();
    let pick =
        |r: &[usize], c: &[usize]| DMatrix::from_fn(r.len(), c.len(), |a, b| k[(r[a], c[b])]);
    let kll = pick(&l, &l);
    let klo = pick(&l, &o);
    let koo = pick(&o, &o);
    let x = koo
        .cholesky()
        .expect("K_oo is positive definite")
        .solve(&klo.transpose());
    let ks = &kll - &klo * x;
    let ks = (&ks + ks.transpose()) * 0.5;
    let m = DVector::from_iterator(N, l.iter().map(|&d| frame.mass[d]));
    (ks, m, rayleigh, lateral_hz)
}

/// Storey force location on the floor DOFs: column i has −1 on floor i and +1 on floor i−1.
pub fn storey_location() -> DMatrix<f64> {
    DMatrix::from_fn(N, N, |r, c| {
        if r == c {
            -1.0
        } else if r + 1 == c {
            1.0
        } else {
            0.0
        }
    })
}

impl DesignModel {
    /// Build the design model with `n_modes` modes (1…20) of the building with `params`.
    pub fn new(params: &Params, n_modes: usize) -> Result<Self, String> {
        if !(1..=N).contains(&n_modes) {
            return Err(format!("n_modes = {n_modes} must be in 1..=20"));
        }
        let (ks, m, (alpha, beta), building_lateral_hz) = condensed(params);
        let s = m.map(|v| 1.0 / v.sqrt());
        let a = DMatrix::from_fn(N, N, |p, q| s[p] * ks[(p, q)] * s[q]);
        let eig = ((&a + a.transpose()) * 0.5).symmetric_eigen();
        let mut order: Vec<usize> = (0..N).collect();
        order.sort_by(|&p, &q| eig.eigenvalues[p].total_cmp(&eig.eigenvalues[q]));
        let r = n_modes;
        let mut phi = DMatrix::zeros(N, r);
        let mut omega = Vec::with_capacity(r);
        for (k, &p) in order.iter().take(r).enumerate() {
            let mut col = eig.eigenvectors.column(p).component_mul(&s);
            // Sign convention: positive roof component.
            if col[N - 1] < 0.0 {
                col = -col;
            }
            phi.set_column(k, &col);
            omega.push(eig.eigenvalues[p].max(0.0).sqrt());
        }
        let zeta: Vec<f64> = omega
            .iter()
            .map(|w| (alpha + beta * w * w) / (2.0 * w))
            .collect();
        let w2 = DMatrix::from_diagonal(&DVector::from_iterator(r, omega.iter().map(|w| w * w)));
        let d = DMatrix::from_diagonal(&DVector::from_iterator(
            r,
            omega.iter().zip(&zeta).map(|(w, z)| 2.0 * z * w),
        ));
        let mut am = DMatrix::zeros(2 * r, 2 * r);
        am.view_mut((0, r), (r, r)).fill_with_identity();
        am.view_mut((r, 0), (r, r)).copy_from(&(-&w2));
        am.view_mut((r, r), (r, r)).copy_from(&(-&d));
        let gl = storey_location();
        let mut bf = DMatrix::zeros(2 * r, N);
        bf.view_mut((r, 0), (r, N))
            .copy_from(&(phi.transpose() * &gl));
        let m1 = m.clone(); // M* 1
        let pm1: DMatrix<f64> = phi.transpose() * DMatrix::from_column_slice(N, 1, m1.as_slice());
        let mut e = DMatrix::zeros(2 * r, 1);
        e.view_mut((r, 0), (r, 1)).copy_from(&(-&pm1));
        let mut ce = DMatrix::zeros(N, 2 * r);
        ce.view_mut((0, 0), (N, r)).copy_from(&(-(&phi * &w2)));
        ce.view_mut((0, r), (N, r)).copy_from(&(-(&phi * &d)));
        // M*⁻¹G_l: the kept modes' ΦΦᵀG_l plus the truncated modes' residual (module docs).
        let def = DMatrix::from_fn(N, N, |p, q| gl[(p, q)] / m[p]);
        let fe: DMatrix<f64> = DMatrix::from_element(N, 1, 1.0) - &phi * &pm1;
        Ok(Self {
            omega,
            zeta,
            phi,
            a: am,
            bf,
            e,
            ce,
            def,
            fe,
            building_lateral_hz,
        })
    }

    /// State dimension 2r.
    pub fn order(&self) -> usize {
        self.a.nrows()
    }

    /// Frequencies of the kept modes \[Hz\].
    pub fn frequencies_hz(&self) -> Vec<f64> {
        self.omega
            .iter()
            .map(|w| w / (2.0 * std::f64::consts::PI))
            .collect()
    }

    /// The storeys (0-based) with devices, in the order of the device groups: the columns of
    /// [`Self::kf`], the entries of u.
    pub fn device_storeys(n_dev: &[u32; N]) -> Vec<usize> {
        (0..N).filter(|&i| n_dev[i] > 0).collect()
    }

    /// K_f (20 × m): column j carries the device count of the j-th storey with devices.
    pub fn kf(n_dev: &[u32; N]) -> DMatrix<f64> {
        let storeys = Self::device_storeys(n_dev);
        let mut kf = DMatrix::zeros(N, storeys.len());
        for (j, &i) in storeys.iter().enumerate() {
            kf[(i, j)] = f64::from(n_dev[i]);
        }
        kf
    }

    /// Rows of a 20-row matrix selected by a floor mask.
    pub fn rows(m: &DMatrix<f64>, mask: &[bool; N]) -> DMatrix<f64> {
        let idx: Vec<usize> = (0..N).filter(|&i| mask[i]).collect();
        DMatrix::from_fn(idx.len(), m.ncols(), |a, b| m[(idx[a], b)])
    }
}
