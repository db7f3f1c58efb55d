//! The design file (JSON, versioned) and the gains the runtime uses.
//!
//! ```text
//! { "format": "seismic-cosim/controller-design", "version": 1,
//!   "model": { n_modes, building_e, damping_ratio, frequencies_hz, zeta,
//!              phi, a, bf, e, ce, def, fe },            // the design model, row-major
//!   "gains": { n_dev[20], sensors[20], weights, dt_control,
//!              k, phi_d, gamma_y, gamma_f, lyapunov_pbf, checks } }
//! ```
//!
//! `model` alone is enough: the FMU recomputes the gains at initialisation for its own
//! layout, sensor mask, weights and control period. `gains` (written by `cosim design`) is
//! used as-is when those four match the FMU's parameters, else recomputed from `model`.
//! The weights without an FMU parameter — the per-floor and per-storey profiles and the
//! ground accelerometer's noise — are the file's ([`DesignFile::weights_with_file_options`]):
//! a design made with profiles is used as it is by an FMU whose scalar weights (q, r, γ_g,
//! q_d, q_v) match it, and recomputed with the same profiles when they do not.

use crate::design_model::{DesignModel, N};
use crate::lqg::{self, Weights};
use nalgebra::DMatrix;
use serde::{Deserialize, Serialize};
use std::collections::HashMap;
use std::path::Path;
use std::sync::{Arc, Mutex};

pub const FORMAT: &str = "seismic-cosim/controller-design";
pub const VERSION: u32 = 1;

/// Row-major matrix.
pub type Mat = Vec<Vec<f64>>;

pub fn to_rows(m: &DMatrix<f64>) -> Mat {
    m.row_iter().map(|r| r.iter().copied().collect()).collect()
}

pub fn from_rows(m: &Mat, cols: usize) -> Result<DMatrix<f64>, String> {
    if m.iter().any(|r| r.len() != cols) {
        return Err(format!("matrix rows must have {cols} entries"));
    }
    Ok(DMatrix::from_fn(m.len(), cols, |i, j| m[i][j]))
}

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct ModelSection {
    pub n_modes: usize,
    pub building_e: f64,
    pub damping_ratio: f64,
    pub frequencies_hz: Vec<f64>,
    pub zeta: Vec<f64>,
    pub phi: Mat,
    pub a: Mat,
    pub bf: Mat,
    pub e: Mat,
    pub ce: Mat,
    pub def: Mat,
    pub fe: Mat,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Checks {
    pub regulator_residual: f64,
    pub estimator_residual: f64,
    pub regulator_abscissa: f64,
    pub estimator_abscissa: f64,
}

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct GainsSection {
    pub n_dev: [u32; N],
    pub sensors: [bool; N],
    pub weights: Weights,
    pub dt_control: f64,
    pub k: Mat,
    pub phi_d: Mat,
    pub gamma_y: Mat,
    pub gamma_f: Mat,
    pub lyapunov_pbf: Mat,
    pub checks: Checks,
}

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct DesignFile {
    pub format: String,
    pub version: u32,
    pub model: ModelSection,
    pub gains: Option<GainsSection>,
}

/// What the runtime needs (module docs).
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct Gains {
    pub n_dev: [u32; N],
    pub sensors: [bool; N],
    pub weights: Weights,
    pub dt_control: f64,
    /// m × n, m = storeys with devices.
    pub k: DMatrix<f64>,
    pub phi_d: DMatrix<f64>,
    pub gamma_y: DMatrix<f64>,
    pub gamma_f: DMatrix<f64>,
    /// P_L B_f (n × 20) for the Lyapunov law.
    pub lyapunov_pbf: DMatrix<f64>,
    pub checks: Checks,
}

impl Gains {
    pub fn order(&self) -> usize {
        self.phi_d.nrows()
    }

    /// Storeys (0-based) with devices, in the order of u.
    pub fn storeys(&self) -> Vec<usize> {
        DesignModel::device_storeys(&self.n_dev)
    }

    fn matches(&self, n_dev: &[u32; N], sensors: &[bool; N], w: &Weights, dt: f64) -> bool {
        self.n_dev == *n_dev
            && self.sensors == *sensors
            && self.weights == *w
            && self.dt_control == dt
    }
}

/// Compute the gains on a design model.
pub fn compute_gains(
    dm: &DesignModel,
    n_dev: &[u32; N],
    sensors: &[bool; N],
    w: &Weights,
    dt: f64,
) -> Result<Gains, String> {
    let l = lqg::design(dm, n_dev, sensors, w, dt)?;
    Ok(Gains {
        n_dev: *n_dev,
        sensors: *sensors,
        weights: *w,
        dt_control: dt,
        lyapunov_pbf: &l.p_lyapunov * &dm.bf,
        k: l.k,
        phi_d: l.phi,
        gamma_y: l.gamma_y,
        gamma_f: l.gamma_f,
        checks: Checks {
            regulator_residual: l.regulator.residual,
            estimator_residual: l.estimator.residual,
            regulator_abscissa: l.regulator_abscissa,
            estimator_abscissa: l.estimator_abscissa,
        },
    })
}

impl DesignFile {
    pub fn new(dm: &DesignModel, params: &building::Params, gains: Option<&Gains>) -> Self {
        let model = ModelSection {
            n_modes: dm.omega.len(),
            building_e: params.e,
            damping_ratio: params.damping_ratio,
            frequencies_hz: dm.frequencies_hz(),
            zeta: dm.zeta.clone(),
            phi: to_rows(&dm.phi),
            a: to_rows(&dm.a),
            bf: to_rows(&dm.bf),
            e: to_rows(&dm.e),
            ce: to_rows(&dm.ce),
            def: to_rows(&dm.def),
            fe: to_rows(&dm.fe),
        };
        let gains = gains.map(|g| GainsSection {
            n_dev: g.n_dev,
            sensors: g.sensors,
            weights: g.weights,
            dt_control: g.dt_control,
            k: to_rows(&g.k),
            phi_d: to_rows(&g.phi_d),
            gamma_y: to_rows(&g.gamma_y),
            gamma_f: to_rows(&g.gamma_f),
            lyapunov_pbf: to_rows(&g.lyapunov_pbf),
            checks: g.checks,
        });
        Self {
            format: FORMAT.into(),
            version: VERSION,
            model,
            gains,
        }
    }

    pub fn read(path: &Path) -> Result<Self, String> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| format!("design file {}: {e}", path.display()))?;
        let f: Self = serde_json::from_str(&text)
            .map_err(|e| format!("design file {}: {e}", path.display()))?;
        if f.format != FORMAT || f.version != VERSION {
            return Err(format!(
                "design file {}: format {:?} version {} (want {FORMAT:?} version {VERSION})",
                path.display(),
                f.format,
                f.version
            ));
        }
        Ok(f)
    }

    pub fn write(&self, path: &Path) -> Result<(), String> {
        let text = serde_json::to_string_pretty(self).map_err(|e| e.to_string())?;
        std::fs::write(path, text).map_err(|e| format!("{}: {e}", path.display()))
    }

    /// The design model back from the file.
    pub fn design_model(&self) -> Result<DesignModel, String> {
        let m = &self.model;
        let n = 2 * m.n_modes;
        if m.n_modes == 0 || m.frequencies_hz.len() != m.n_modes || m.zeta.len() != m.n_modes {
            return Err("design file: n_modes, frequencies_hz and zeta disagree".into());
        }
        let check = |x: DMatrix<f64>, r: usize, what: &str| {
            if x.nrows() == r {
                Ok(x)
            } else {
                Err(format!(
                    "design file: {what} has {} rows, want {r}",
                    x.nrows()
                ))
            }
        };
        Ok(DesignModel {
            omega: m
                .frequencies_hz
                .iter()
                .map(|f| f * 2.0 * std::f64::consts::PI)
                .collect(),
            zeta: m.zeta.clone(),
            phi: check(from_rows(&m.phi, m.n_modes)?, N, "phi")?,
            a: check(from_rows(&m.a, n)?, n, "a")?,
            bf: check(from_rows(&m.bf, N)?, n, "bf")?,
            e: check(from_rows(&m.e, 1)?, n, "e")?,
            ce: check(from_rows(&m.ce, n)?, N, "ce")?,
            def: check(from_rows(&m.def, N)?, N, "def")?,
            fe: check(from_rows(&m.fe, 1)?, N, "fe")?,
            building_lateral_hz: Vec::new(),
        })
    }

    /// `w` with the weights that have no FMU parameter taken from the file's gains: the
    /// acceleration, drift and force profiles and the ground accelerometer's noise (`w` unchanged
    /// for a file without gains).
    pub fn weights_with_file_options(&self, w: &Weights) -> Weights {
        match &self.gains {
            Some(g) => Weights {
                accel_profile: g.weights.accel_profile,
                drift_profile: g.weights.drift_profile,
                force_profile: g.weights.force_profile,
                ground_noise: g.weights.ground_noise,
                ..*w
            },
            None => *w,
        }
    }

    /// Gains for these parameters: the file's own when they match, else recomputed.
    pub fn gains_for(
        &self,
        n_dev: &[u32; N],
        sensors: &[bool; N],
        w: &Weights,
        dt: f64,
    ) -> Result<Gains, String> {
        if let Some(g) = &self.gains {
            let n = 2 * self.model.n_modes;
            let m = n_dev.iter().filter(|&&c| c > 0).count();
            // Γ_y's columns: the file's sensors, and its ground accelerometer if any.
            let p =
                g.sensors.iter().filter(|&&s| s).count() + usize::from(g.weights.ground_measured());
            let gains = Gains {
                n_dev: g.n_dev,
                sensors: g.sensors,
                weights: g.weights,
                dt_control: g.dt_control,
                k: from_rows(&g.k, n)?,
                phi_d: from_rows(&g.phi_d, n)?,
                gamma_y: from_rows(&g.gamma_y, p)?,
                gamma_f: from_rows(&g.gamma_f, N)?,
                lyapunov_pbf: from_rows(&g.lyapunov_pbf, N)?,
                checks: g.checks,
            };
            if gains.matches(n_dev, sensors, w, dt) && gains.k.nrows() == m {
                return Ok(gains);
            }
        }
        compute_gains(&self.design_model()?, n_dev, sensors, w, dt)
    }
}

type Key = (usize, [u32; N], [bool; N], Vec<u64>);

/// The default building's design models (by `n_modes`) and gains (by parameter set).
struct DefaultCache {
    models: HashMap<usize, Arc<DesignModel>>,
    gains: HashMap<Key, Arc<Gains>>,
}

/// Filled on first use, emptied by [`release_default_cache`]. Statics of a shared library are
/// never dropped, so an FMU must release the cache when its library is unloaded: otherwise a
/// host that loads the library again and again keeps one abandoned cache per load.
static DEFAULT_CACHE: Mutex<Option<DefaultCache>> = Mutex::new(None);

fn with_cache<R>(f: impl FnOnce(&mut DefaultCache) -> R) -> Result<R, String> {
    let mut guard = DEFAULT_CACHE.lock().map_err(|e| e.to_string())?;
    let cache = guard.get_or_insert_with(|| DefaultCache {
        models: HashMap::new(),
        gains: HashMap::new(),
    });
    Ok(f(cache))
}

/// Gains on the default building's design model with `n_modes` modes, computed once per
/// parameter set while the cache lives (the building model assembly costs tens of
/// milliseconds); see [`release_default_cache`].
pub fn default_gains(
    n_modes: usize,
    n_dev: &[u32; N],
    sensors: &[bool; N],
    w: &Weights,
    dt: f64,
) -> Result<Arc<Gains>, String> {
    let key: Key = (
        n_modes,
        *n_dev,
        *sensors,
        [
            w.q_accel,
            w.r_force,
            w.gamma_g,
            w.q_drift,
            w.q_velocity,
            w.ground_noise,
            dt,
        ]
        .iter()
        .chain(&w.accel_profile)
        .chain(&w.drift_profile)
        .chain(&w.force_profile)
        .map(|x| x.to_bits())
        .collect(),
    );
    if let Some(g) = with_cache(|c| c.gains.get(&key).cloned())? {
        return Ok(g);
    }
    // Computed without holding the lock, so that other threads are not held up meanwhile.
    let dm = default_model(n_modes)?;
    let g = Arc::new(compute_gains(&dm, n_dev, sensors, w, dt)?);
    with_cache(|c| c.gains.insert(key, g.clone()))?;
    Ok(g)
}

fn default_model(n_modes: usize) -> Result<Arc<DesignModel>, String> {
    if let Some(m) = with_cache(|c| c.models.get(&n_modes).cloned())? {
        return Ok(m);
    }
    let m = Arc::new(DesignModel::new(&building::Params::default(), n_modes)?);
    with_cache(|c| c.models.insert(n_modes, m.clone()))?;
    Ok(m)
}

/// Drop the cache of [`default_gains`] and free its memory (gains already handed out stay
/// valid: they are shared). The controller FMU calls this when its library is unloaded.
pub fn release_default_cache() {
    let mut guard = DEFAULT_CACHE.lock().unwrap_or_else(|e| e.into_inner());
    *guard = None;
}
