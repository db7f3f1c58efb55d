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
//! Beyond the thesis' index the regulated output may also weight the storey drifts
//! `d = C_d x` (`q_drift` I₂₀, [1/m²]) and the storey drift velocities `ḋ = C_v x`
//! (`q_velocity` I₂₀, [s²/m²]), `C_d = [TΦ, 0]`, `C_v = [0, TΦ]` with T the drift operator
//! (`d_i = x_i − x_{i−1}`, `x_0 = 0`); neither has a force feedthrough, so they add
//! `q_d C_dᵀC_d + q_v C_vᵀC_v` to `C_eᵀQC_e` and nothing to `Ñ`, `R̃`. With both 0 (the
//! thesis) the design is the acceleration-only one. Per-floor and per-storey multipliers
//! (`accel_profile`, `drift_profile`, default all 1) turn `q I₂₀`, `q_d I₂₀`, `q_v I₂₀` into
//! `q diag(p_a)`, `q_d Tᵀdiag(p_d)T`, `q_v Tᵀdiag(p_d)T` (in modal form as above), and a
//! per-storey multiplier of r (`force_profile` p_f, default all 1) turns `R = r I_m` into
//! `R = r diag(p_f,s(j))`, s(j) the storey of device group j: a larger p_f asks less force
//! of that storey's devices.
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
//! **Ground measurement** (`ground_noise` ρ_g > 0; 0, the default, is the thesis' filter):
//! the measurement gets one more row, a ground accelerometer `y_g = ẍ_g + v_g` (`C = 0`,
//! `D = 0`, `F = 1`) whose noise intensity is ρ_g times a floor accelerometer's, so the
//! unit measurement-noise intensity above becomes `V = diag(1, …, 1, ρ_g)`: `R̃_e = V +
//! γ_g F_mF_mᵀ`, the rest unchanged. Its cross-correlation with the process noise
//! (`N_e = γ_g E F_mᵀ`) is what lets the filter take the ground pulse into its estimate as
//! it arrives instead of inferring it from the floor accelerations.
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

/// LQG weights in SI units (accelerations in m/s², drifts in m, drift velocities in m/s,
/// forces in N per device). `q_accel`, `r_force`, `gamma_g` are the thesis' three numbers
/// (3e9, 1/16, 25 in the thesis); `q_drift`, `q_velocity` (module docs) default to 0 in files
/// written before they existed.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Weights {
    /// Weight on each floor's absolute acceleration [s⁴/m²].
    pub q_accel: f64,
    /// Weight on each per-device force [1/N²].
    pub r_force: f64,
    /// Ground-acceleration to sensor-noise intensity ratio of the Kalman filter.
    pub gamma_g: f64,
    /// Weight on each storey drift [1/m²].
    #[serde(default)]
    pub q_drift: f64,
    /// Weight on each storey drift velocity [s²/m²].
    #[serde(default)]
    pub q_velocity: f64,
    /// Multiplier of `q_accel` on floor i (index i − 1); all 1: the same weight on every
    /// floor.
    #[serde(default = "ones")]
    pub accel_profile: [f64; N],
    /// Multiplier of `q_drift` and `q_velocity` on storey i (index i − 1); all 1: the same
    /// weight on every storey.
    #[serde(default = "ones")]
    pub drift_profile: [f64; N],
    /// Multiplier of `r_force` on the devices of storey i (index i − 1); all 1: the same
    /// weight on every device.
    #[serde(default = "ones")]
    pub force_profile: [f64; N],
    /// Measurement-noise intensity of a ground accelerometer relative to a floor
    /// accelerometer's; 0: ẍ_g is not measured (the estimator sees it as process noise only),
    /// > 0: the estimator also measures ẍ_g (module docs, "ground measurement").
    #[serde(default)]
    pub ground_noise: f64,
}

fn ones() -> [f64; N] {
    [1.0; N]
}

impl Weights {
    /// The thesis' weights read in SI units: q = 3e9 on the accelerations, r = 1/16, γ_g = 25,
    /// no drift or velocity weight.
    pub const THESIS: Self = Self {
        q_accel: 3e9,
        r_force: 1.0 / 16.0,
        gamma_g: 25.0,
        q_drift: 0.0,
        q_velocity: 0.0,
        accel_profile: [1.0; N],
        drift_profile: [1.0; N],
        force_profile: [1.0; N],
        ground_noise: 0.0,
    };

    /// The default: candidate 24 of the weight study (`cosim lqg-weights`,
    /// docs/controller.md "Weights"), with [`crate::DEFAULT_MODES`] modes: the thesis's q and
    /// γ_g, r doubled, a storey-drift weight.
    pub const DEFAULT: Self = Self {
        q_accel: 3e9,
        r_force: 0.125,
        gamma_g: 25.0,
        q_drift: 2e13,
        q_velocity: 0.0,
        accel_profile: [1.0; N],
        drift_profile: [1.0; N],
        force_profile: [1.0; N],
        ground_noise: 0.0,
    };

    /// Whether the estimator measures the ground acceleration (one more measurement, after
    /// the floor accelerometers).
    pub fn ground_measured(&self) -> bool {
        self.ground_noise > 0.0
    }
}

impl Default for Weights {
    fn default() -> Self {
        Self::DEFAULT
    }
}

/// The drift operator T (20 × 20): `d_i = x_i − x_{i−1}` of the floor displacements, `x_0 = 0`.
pub fn drift_operator() -> DMatrix<f64> {
    DMatrix::from_fn(N, N, |r, c| {
        if r == c {
            1.0
        } else if c + 1 == r {
            -1.0
        } else {
            0.0
        }
    })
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

/// The measured outputs `(C_m, D_m, F_m)`: the floor accelerations on the mask and, with
/// `ground`, the ground acceleration as the last row (`C = 0`, `D = 0`, `F = 1`).
pub fn measurement(
    dm: &DesignModel,
    mask: &[bool; N],
    ground: bool,
) -> (DMatrix<f64>, DMatrix<f64>, DMatrix<f64>) {
    let mut cm = DesignModel::rows(&dm.ce, mask);
    let mut dmf = DesignModel::rows(&dm.def, mask);
    let mut fm = DesignModel::rows(&dm.fe, mask);
    if ground {
        let p = cm.nrows();
        cm = cm.insert_row(p, 0.0);
        dmf = dmf.insert_row(p, 0.0);
        fm = fm.insert_row(p, 1.0);
    }
    (cm, dmf, fm)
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
    let q = [w.q_accel, w.q_drift, w.q_velocity];
    let profile_ok = |p: &[f64; N]| p.iter().all(|x| x.is_finite() && *x >= 0.0);
    let valid = w.r_force > 0.0
        && w.gamma_g > 0.0
        && q.iter().all(|q| q.is_finite() && *q >= 0.0)
        && q.iter().any(|&q| q > 0.0)
        && profile_ok(&w.accel_profile)
        && profile_ok(&w.drift_profile)
        && w.force_profile.iter().all(|x| x.is_finite() && *x > 0.0)
        && w.ground_noise.is_finite()
        && w.ground_noise >= 0.0;
    if !valid {
        return Err(format!(
            "weights: r, gamma and the force profile must be > 0, the q's, the other profiles and ground noise >= 0 and one q > 0: {w:?}"
        ));
    }
    if !(dt.is_finite() && dt > 0.0) {
        return Err(format!("dt_control = {dt} must be > 0"));
    }
    let kf = DesignModel::kf(n_dev);
    let m = kf.ncols();
    let b = &dm.bf * &kf;
    let de = &dm.def * &kf;
    let q = DMatrix::from_diagonal(&nalgebra::DVector::from_iterator(
        N,
        w.accel_profile.iter().map(|p| p * w.q_accel),
    ));
    let mut r = DMatrix::identity(m, m) * w.r_force;
    for (j, i) in DesignModel::device_storeys(n_dev).into_iter().enumerate() {
        // × 1.0 keeps the flat profile's numbers bit for bit
        r[(j, j)] *= w.force_profile[i];
    }
    let nt = dm.ce.transpose() * &q * &de;
    let rt = &r + de.transpose() * &q * &de;
    let rti = rt.clone().try_inverse().ok_or("R̃ is singular")?;
    let at = &dm.a - &b * &rti * nt.transpose();
    let mut qt = dm.ce.transpose() * &q * &dm.ce - &nt * &rti * nt.transpose();
    if w.q_drift > 0.0 || w.q_velocity > 0.0 {
        let r = dm.omega.len();
        let td = drift_operator() * &dm.phi;
        let prof = DMatrix::from_diagonal(&nalgebra::DVector::from_column_slice(&w.drift_profile));
        let tdt = td.transpose() * prof * &td;
        let mut add = DMatrix::zeros(2 * r, 2 * r);
        add.view_mut((0, 0), (r, r)).copy_from(&(&tdt * w.q_drift));
        add.view_mut((r, r), (r, r))
            .copy_from(&(&tdt * w.q_velocity));
        qt += add;
    }
    let g = &b * &rti * b.transpose();
    let regulator = care(&at, &g, &qt).ok_or("regulator CARE failed")?;
    let k = &rti * (nt.transpose() + b.transpose() * &regulator.x);
    // Estimator.
    let (cm, dmf, fm) = measurement(dm, mask, w.ground_measured());
    let p = cm.nrows();
    let gg = w.gamma_g;
    let mut noise = DMatrix::identity(p, p);
    if w.ground_measured() {
        noise[(p - 1, p - 1)] = w.ground_noise;
    }
    let re = noise + &fm * fm.transpose() * gg;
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
