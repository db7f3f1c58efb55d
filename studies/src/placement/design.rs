//! The LQG design of a layout, computed once per layout and handed to the controller FMU of
//! every case as its design file.
//!
//! The controller FMU designs its LQG at initialisation: the reduced design model of the
//! default building (static condensation + truncation to `n_modes` modes), then the
//! regulator and Kalman-estimator Riccati equations (eq. 4.25–4.40) for its layout `n_dev`,
//! sensor mask, weights and control period. Every case of a layout is a new co-simulation
//! that unpacks and loads the FMU afresh, so the FMU's own in-process cache never outlives
//! one case: ten cases meant ten identical designs.
//!
//! Here the same code of the `controller` crate (`DesignModel::new` on the default
//! building, `design::compute_gains`) runs once per layout in this process, and the result
//! is written as the controller's versioned design file with its `gains` section. The FMU
//! uses those gains as they are when layout, sensor mask, weights and control period equal
//! its own parameters (`DesignFile::gains_for`), which [`super::evaluate::system`] sets to
//! the values designed for here. The file keeps every f64 exactly (shortest round-trip
//! text, read back with serde_json's `float_roundtrip`), so each co-simulation is bit for
//! bit the one with the FMU's own design.
//!
//! A design file (≈ 200 kB, `cosim-place-design-<pid>-<n>.json`) lives in the temporary
//! folder while a [`LayoutDesign`] refers to it and is removed when it is dropped; the
//! evaluations keep one per layout in flight (about one per thread). A process killed
//! meanwhile leaves those few files behind.

use super::chromosome::Layout;
use controller::design::{compute_gains, DesignFile};
use controller::{DesignModel, Weights, N};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, OnceLock};

/// What the design depends on besides the layout (the controller parameters the placement
/// system sets).
#[derive(Debug)]
pub struct Designer {
    /// Modes of the design model.
    pub n_modes: usize,
    /// Accelerometer mask.
    pub sensors: [bool; N],
    /// LQG weights.
    pub weights: Weights,
    /// Control period \[s\].
    pub dt: f64,
    model: OnceLock<Result<Arc<DesignModel>, String>>,
}

/// A layout's design file (removed on drop).
#[derive(Debug)]
pub struct LayoutDesign {
    path: PathBuf,
}

impl LayoutDesign {
    /// The design file.
    pub fn path(&self) -> &Path {
        &self.path
    }
}

impl Drop for LayoutDesign {
    fn drop(&mut self) {
        let _ = std::fs::remove_file(&self.path);
    }
}

static SEQUENCE: AtomicU64 = AtomicU64::new(0);

impl Designer {
    /// A designer for these controller parameters (the design model is built on first use).
    pub fn new(n_modes: usize, sensors: [bool; N], weights: Weights, dt: f64) -> Designer {
        Designer {
            n_modes,
            sensors,
            weights,
            dt,
            model: OnceLock::new(),
        }
    }

    fn model(&self) -> Result<Arc<DesignModel>, String> {
        self.model
            .get_or_init(|| {
                DesignModel::new(&building::Params::default(), self.n_modes).map(Arc::new)
            })
            .clone()
    }

    /// The design of `layout`, written to a design file of its own.
    pub fn design(&self, layout: &Layout) -> Result<LayoutDesign, String> {
        let dm = self.model()?;
        let gains = compute_gains(&dm, layout, &self.sensors, &self.weights, self.dt)
            .map_err(|e| format!("controller design: {e}"))?;
        let file = DesignFile::new(&dm, &building::Params::default(), Some(&gains));
        let path = std::env::temp_dir().join(format!(
            "cosim-place-design-{}-{}.json",
            std::process::id(),
            SEQUENCE.fetch_add(1, Ordering::SeqCst)
        ));
        let d = LayoutDesign { path };
        file.write(&d.path)
            .map_err(|e| format!("controller design file: {e}"))?;
        Ok(d)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The file's gains are read back exactly and taken as they are for the same parameters
    /// (the model section is spoilt, so a redesign would differ); the file goes with its
    /// design.
    #[test]
    fn design_file_round_trips_the_gains_bit_for_bit() {
        let mut layout = [0u32; N];
        layout[2] = 2;
        layout[17] = 1;
        let sensors = std::array::from_fn(|i| i % 4 == 3);
        let d = Designer::new(4, sensors, Weights::DEFAULT, 0.005);
        let design = d.design(&layout).unwrap();
        let mut file = DesignFile::read(design.path()).unwrap();
        for row in &mut file.model.a {
            row.iter_mut().for_each(|x| *x *= 2.0);
        }
        let back = file
            .gains_for(&layout, &sensors, &Weights::DEFAULT, 0.005)
            .unwrap();
        let direct = compute_gains(
            &d.model().unwrap(),
            &layout,
            &sensors,
            &Weights::DEFAULT,
            0.005,
        )
        .unwrap();
        assert_eq!(back.k.shape(), (2, 8));
        for (a, b) in [
            (&back.k, &direct.k),
            (&back.phi_d, &direct.phi_d),
            (&back.gamma_y, &direct.gamma_y),
            (&back.gamma_f, &direct.gamma_f),
            (&back.lyapunov_pbf, &direct.lyapunov_pbf),
        ] {
            assert_eq!(a.shape(), b.shape());
            assert!(a
                .iter()
                .zip(b.iter())
                .all(|(x, y)| x.to_bits() == y.to_bits()));
        }
        let path = design.path().to_path_buf();
        drop(design);
        assert!(!path.exists());
    }
}
