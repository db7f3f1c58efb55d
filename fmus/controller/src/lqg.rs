//! LQG primary controller (thesis §4.4.1) on the design model, and its discretisation.
//!
//! **Regulator** (eq. 4.26–4.33): minimise `E[(C_e x + D_e u)ᵀQ(C_e x + D_e u) + uᵀRu]` with
//! `Q = q I₂₀` on the absolute floor accelerations and `R = r I_m` on the per-device forces:
//!
//! ```text
//! Ñ = C_eᵀQD_e,  R̃ = R + D_eᵀQD_e,  Ã = A − BR̃⁻¹Ñᵀ,  Q̃ = C_eᵀQC_e − ÑR̃⁻¹Ñᵀ
//! PÃ + ÃᵀP − PBR̃⁻¹BᵀP + Q̃ = 0,      K = R̃⁻¹(Ñᵀ + BᵀP),      u = −K x̂      (4.27–4.29)
//! ```
//!
//! **Kalman estimator** (eq. 4.34–4.40): ẍ_g white with intensity γ_g (relative to a unit
//! measurement-noise intensity), measurement `y = C_m x + D_m f + F_m ẍ_g + v`:
//!
//! ```text
//! R̃_e = I + γ_g F_mF_mᵀ,  N_e = γ_g E F_mᵀ,  Ā = A − N_e R̃_e⁻¹ C_m
//! ĀS + SĀᵀ − S C_mᵀR̃_e⁻¹C_m S + γ_g E Eᵀ − N_e R̃_e⁻¹N_eᵀ = 0,  L = (S C_mᵀ + N_e) R̃_e⁻¹
//! dx̂/dt = A x̂ + B_f f + L (y − C_m x̂ − D_m f)
//! ```
//!
//! **Discretisation** at the control period T (zero-order hold of y and f, [`crate::linalg::zoh`]):
//! `x̂_{k+1} = Φ x̂_k + Γ_y y_k + Γ_f f_k` with `Φ = e^{(A − LC_m)T}` and `[Γ_y, Γ_f]` from
//! `[L, B_f − LD_m]`; the output is `u_{k+1} = −K x̂_{k+1}`, the prediction for the next
//! sample, when that force takes effect. `f` is the 20-vector of storey forces: the
//! measured ones or `K_f u` (the thesis' 4.34), see [`crate::runtime`].
//!
//! The Lyapunov law (4.7) uses `P_L` from `AᵀP_L + P_LA = −Q_p`, `Q_p = blkdiag(Ω², I)`
//! (the modal energy weighting; thesis leaves Q_p open).

use crate::design_model::{DesignModel, N};
use crate::linalg::{lyapunov, spectral_abscissa, zoh};
use crate::riccati::{care, CareSolution};
use nalgebra::DMatrix;

/// LQG weights; defaults are the thesis' values read in SI units (accelerations in m/s²,
/// forces in N per device): q = 3e9, r = 1/16, γ_g = 25.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Weights {
    pub q_accel: f64,
    pub r_force: f64,
    pub gamma_g: f64,
}

impl Default for Weights {
    fn default() -> Self {
        Self {
            q_accel: 3e9,
            r_force: 1.0 / 16.0,
            gamma_g: 25.0,
        }
    }
}

/// The computed LQG: continuous gains, the discrete estimator and the checks.
#[derive(Debug, Clone)]
pub struct Lqg {
    pub k: DMatrix<f64>,
    pub l: DMatrix<f64>,
    pub regulator: CareSolution,
    pub estimator: CareSolution,
    pub phi: DMatrix<f64>,
    pub gamma_y: DMatrix<f64>,
    pub gamma_f: DMatrix<f64>,
    pub p_lyapunov: DMatrix<f64>,
    /// Spectral abscissae of A − BK and A − LC_m (continuous) [1/s].
    pub regulator_abscissa: f64,
    pub estimator_abscissa: f64,
}

/// Design the LQG for a layout (device counts per storey), a sensor mask and weights.
pub fn design(
    dm: &DesignModel,
    n_dev: &[u32; N],
    mask: &[bool; N],
    w: &Weights,
    dt: f64,
) -> Result<Lqg, String> {
    if n_dev.iter().all(|&n| n == 0) {
        return Err("the layout has no device".into());
    }
    if !mask.iter().any(|&m| m) {
        return Err("the sensor mask selects no floor".into());
    }
    if !(w.q_accel > 0.0 && w.r_force > 0.0 && w.gamma_g > 0.0) {
        return Err(format!("weights must be > 0: {w:?}"));
    }
    if !(dt.is_finite() && dt > 0.0) {
        return Err(format!("dt_control = {dt} must be > 0"));
    }
    let kf = DesignModel::kf(n_dev);
    let m = kf.ncols();
    let b = &dm.bf * &kf;
    let de = &dm.def * &kf;
    let q = DMatrix::identity(N, N) * w.q_accel;
    let r = DMatrix::identity(m, m) * w.r_force;
    let nt = dm.ce.transpose() * &q * &de;
    let rt = &r + de.transpose() * &q * &de;
    let rti = rt.clone().try_inverse().ok_or("R̃ is singular")?;
    let at = &dm.a - &b * &rti * nt.transpose();
    let qt = dm.ce.transpose() * &q * &dm.ce - &nt * &rti * nt.transpose();
    let g = &b * &rti * b.transpose();
    let regulator = care(&at, &g, &qt).ok_or("regulator CARE failed")?;
    let k = &rti * (nt.transpose() + b.transpose() * &regulator.x);
    // Estimator.
    let cm = DesignModel::rows(&dm.ce, mask);
    let dmf = DesignModel::rows(&dm.def, mask);
    let fm = DesignModel::rows(&dm.fe, mask);
    let p = cm.nrows();
    let gg = w.gamma_g;
    let re = DMatrix::identity(p, p) + &fm * fm.transpose() * gg;
    let rei = re.clone().try_inverse().ok_or("R̃_e is singular")?;
    let ne = &dm.e * fm.transpose() * gg;
    let abar = &dm.a - &ne * &rei * &cm;
    let ge = cm.transpose() * &rei * &cm;
    let qe = &dm.e * dm.e.transpose() * gg - &ne * &rei * ne.transpose();
    let estimator = care(&abar.transpose(), &ge, &qe).ok_or("estimator CARE failed")?;
    let l = (&estimator.x * cm.transpose() + &ne) * &rei;
    // Discrete estimator.
    let n = dm.order();
    let ao = &dm.a - &l * &cm;
    let mut inputs = DMatrix::zeros(n, p + N);
    inputs.view_mut((0, 0), (n, p)).copy_from(&l);
    inputs
        .view_mut((0, p), (n, N))
        .copy_from(&(&dm.bf - &l * &dmf));
    let (phi, gam) = zoh(&ao, &inputs, dt);
    let gamma_y = gam.columns(0, p).into_owned();
    let gamma_f = gam.columns(p, N).into_owned();
    // Lyapunov law matrix.
    let mut qp = DMatrix::identity(n, n);
    for (i, w) in dm.omega.iter().enumerate() {
        qp[(i, i)] = w * w;
    }
    let p_lyapunov = lyapunov(&dm.a, &qp).ok_or("Lyapunov equation failed")?;
    let regulator_abscissa = spectral_abscissa(&(&dm.a - &b * &k));
    let estimator_abscissa = spectral_abscissa(&ao);
    Ok(Lqg {
        k,
        l,
        regulator,
        estimator,
        phi,
        gamma_y,
        gamma_f,
        p_lyapunov,
        regulator_abscissa,
        estimator_abscissa,
    })
}
