//! The assembled frame: elements, lumped masses, the initial (elastic) stiffness, the
//! optional P-Δ geometric stiffness, and the linear model for controller design.
//!
//! Equations of motion in displacements relative to the ground (horizontal DOFs):
//!
//! ```text
//! M ü + C u̇ + f_int(u) + K_G u = -M r a_g + G F
//! ```
//!
//! `r` is 1 on every horizontal DOF (B-1 and floors 1…20) and 0 elsewhere. `G` (n × 20)
//! places the device force of storey i: `-F_i` on floor i and `+F_i` on floor i−1 (floor 0,
//! the ground, is restrained). With P-Δ on, `K_G` is the linearised geometric stiffness of
//! the gravity load: a column of storey height h carrying the compression P (the weight of
//! the vertical masses above it, P = g Σ m_v) adds `-(P/h) [[1, -1], [-1, 1]]` on the
//! horizontal DOFs of its two ends. Gravity itself is not applied as a load (the hinges
//! start from zero moment); see `docs/building.md`.

use crate::banded::BandMatrix;
use crate::element::{Element, Material, Member};
use crate::geometry::{self as geo, DofMap, N_FLOORS, N_LEVELS, N_LINES};
use nalgebra::{DMatrix, DVector};

/// Model parameters (SI). `Default` is the documented benchmark set.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Params {
    /// Young's modulus \[Pa\]; default 199 GPa (see the frequency table in the docs).
    pub e: f64,
    /// Yield stress of the columns \[Pa\].
    pub fy_column: f64,
    /// Yield stress of the beams \[Pa\].
    pub fy_beam: f64,
    /// Post-yield (hardening) stiffness ratio of the hinges, 0 ≤ r < 1.
    pub post_yield_ratio: f64,
    /// Plastic hinge length as a fraction of the section depth (for the curvature).
    pub hinge_length_factor: f64,
    /// Rayleigh damping ratio at the two anchor modes.
    pub damping_ratio: f64,
    /// The two anchor modes (1-based, in ascending frequency order).
    pub damping_modes: (usize, usize),
    /// Include the P-Δ geometric stiffness of the gravity loads.
    pub p_delta: bool,
    /// Gravity acceleration [m/s²] (used by P-Δ only).
    pub gravity: f64,
}

impl Default for Params {
    fn default() -> Self {
        Self {
            e: 199e9,
            fy_column: 345e6,
            fy_beam: 248e6,
            post_yield_ratio: 0.02,
            hinge_length_factor: 0.5,
            damping_ratio: 0.02,
            damping_modes: (1, 5),
            p_delta: false,
            gravity: 9.80665,
        }
    }
}

impl Params {
    /// Check ranges; `Err` names the first bad parameter.
    pub fn validate(&self) -> Result<(), String> {
        let pos = |x: f64| x.is_finite() && x > 0.0;
        if !pos(self.e) || !pos(self.fy_column) || !pos(self.fy_beam) {
            return Err("E and Fy must be positive".into());
        }
        if !(0.0..1.0).contains(&self.post_yield_ratio) {
            return Err(format!(
                "post_yield_ratio = {} not in [0, 1)",
                self.post_yield_ratio
            ));
        }
        if !pos(self.hinge_length_factor) {
            return Err("hinge_length_factor must be positive".into());
        }
        if !(0.0..1.0).contains(&self.damping_ratio) {
            return Err(format!(
                "damping_ratio = {} not in [0, 1)",
                self.damping_ratio
            ));
        }
        let (i, j) = self.damping_modes;
        if i == 0 || j <= i || j > 50 {
            return Err(format!(
                "damping modes ({i}, {j}) must satisfy 1 <= i < j <= 50"
            ));
        }
        if !(self.gravity.is_finite() && self.gravity >= 0.0) {
            return Err("gravity must be >= 0".into());
        }
        Ok(())
    }
}

/// The linear model (initial stiffness) as dense nalgebra matrices.
#[derive(Debug, Clone)]
pub struct LinearModel {
    pub m: DMatrix<f64>,
    pub c: DMatrix<f64>,
    /// Elastic stiffness plus the geometric stiffness when P-Δ is on.
    pub k: DMatrix<f64>,
    /// Influence vector of the ground acceleration: load = -M r a_g.
    pub r: DVector<f64>,
    /// Horizontal DOF of floors 1…20.
    pub floor_dofs: Vec<usize>,
    /// Device location matrix (n × 20): load = G F.
    pub g: DMatrix<f64>,
}

/// The assembled frame.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct Frame {
    pub params: Params,
    pub dofs: DofMap,
    pub elements: Vec<Element>,
    /// Diagonal of the lumped mass matrix \[kg\].
    pub mass: Vec<f64>,
    /// Ground-acceleration influence vector r.
    pub influence: Vec<f64>,
    /// Horizontal DOF of floor i at index i − 1.
    pub floor_dofs: [usize; N_FLOORS],
    /// Horizontal frame mass of floor i at index i − 1 \[kg\].
    pub floor_mass: [f64; N_FLOORS],
    /// Elastic stiffness (no P-Δ).
    pub k_elastic: BandMatrix,
    /// Geometric stiffness (all zero when P-Δ is off).
    pub k_geometric: BandMatrix,
}

impl Frame {
    /// Build the benchmark frame. Panics only on an internal inconsistency; call
    /// [`Params::validate`] first for user input.
    pub fn benchmark(params: Params) -> Self {
        let dofs = DofMap::benchmark();
        let n = dofs.n;
        let p = &params;
        let mut elements = Vec::new();
        let xy = |level: usize, line: usize| (line as f64 * geo::BAY, geo::elevation(level));
        let node = |level: usize, line: usize| {
            let d = dofs.node(level, line);
            [d.u, d.v, d.theta]
        };
        let cat =
            |a: [Option<usize>; 3], b: [Option<usize>; 3]| [a[0], a[1], a[2], b[0], b[1], b[2]];
        for s in 0..N_LEVELS - 1 {
            for line in 0..N_LINES {
                let sec = if line == 0 || line == N_LINES - 1 {
                    geo::exterior_column(s)
                } else {
                    geo::interior_column(s)
                };
                elements.push(Element::new(
                    Member::Column { storey: s, line },
                    sec,
                    [xy(s, line), xy(s + 1, line)],
                    cat(node(s, line), node(s + 1, line)),
                    Material {
                        e: p.e,
                        fy: p.fy_column,
                        post_yield_ratio: p.post_yield_ratio,
                        hinge_length: p.hinge_length_factor * sec.depth,
                    },
                ));
            }
        }
        for level in geo::GROUND..N_LEVELS {
            for bay in 0..N_LINES - 1 {
                let sec = geo::beam(level);
                elements.push(Element::new(
                    Member::Beam { level, bay },
                    sec,
                    [xy(level, bay), xy(level, bay + 1)],
                    cat(node(level, bay), node(level, bay + 1)),
                    Material {
                        e: p.e,
                        fy: p.fy_beam,
                        post_yield_ratio: p.post_yield_ratio,
                        hinge_length: p.hinge_length_factor * sec.depth,
                    },
                ));
            }
        }

        let mut mass = vec![0.0; n];
        let mut influence = vec![0.0; n];
        for level in 1..N_LEVELS {
            let m = geo::level_mass(level) / 2.0;
            if let Some(u) = dofs.level_u[level] {
                mass[u] += m;
                influence[u] = 1.0;
            }
            for line in 0..N_LINES {
                if let Some(v) = dofs.node(level, line).v {
                    mass[v] += m * geo::tributary_share(line);
                }
            }
        }
        let floor_dofs: [usize; N_FLOORS] = std::array::from_fn(|i| dofs.floor(i + 1));
        let floor_mass = std::array::from_fn(|i| mass[floor_dofs[i]]);

        let b = elements
            .iter()
            .map(|e| {
                let d: Vec<usize> = e.dofs.iter().flatten().copied().collect();
                d.iter().max().unwrap() - d.iter().min().unwrap()
            })
            .max()
            .unwrap();
        let mut k_elastic = BandMatrix::zeros(n, b);
        for e in &elements {
            add_element(
                &mut k_elastic,
                e,
                &e.global_stiffness(&e.hinge.elastic_tangent()),
            );
        }
        let mut k_geometric = BandMatrix::zeros(n, b);
        if p.p_delta {
            for e in &elements {
                if let Member::Column { storey, line } = e.member {
                    let load: f64 = (storey + 1..N_LEVELS)
                        .map(|l| geo::level_mass(l) / 2.0 * geo::tributary_share(line))
                        .sum::<f64>()
                        * p.gravity;
                    let kg = load / e.length;
                    let (ui, uj) = (e.dofs[0], e.dofs[3]);
                    if let Some(i) = ui {
                        k_geometric.add(i, i, -kg);
                    }
                    if let Some(j) = uj {
                        k_geometric.add(j, j, -kg);
                    }
                    if let (Some(i), Some(j)) = (ui, uj) {
                        k_geometric.add(i.max(j), i.min(j), kg);
                    }
                }
            }
        }
        Self {
            params,
            dofs,
            elements,
            mass,
            influence,
            floor_dofs,
            floor_mass,
            k_elastic,
            k_geometric,
        }
    }

    pub fn n_dofs(&self) -> usize {
        self.dofs.n
    }

    /// Initial stiffness K_0 = K_elastic + K_G.
    pub fn k_initial(&self) -> BandMatrix {
        let mut k = self.k_elastic.clone();
        k.axpy_mut(1.0, &self.k_geometric);
        k
    }

    /// Mass matrix as a band (diagonal).
    pub fn mass_band(&self) -> BandMatrix {
        let mut m = BandMatrix::zeros(self.n_dofs(), self.k_elastic.half_bandwidth());
        for (i, &mi) in self.mass.iter().enumerate() {
            m.add(i, i, mi);
        }
        m
    }

    /// Add `G F` into the load vector `p` (F_i = `forces[i - 1]`).
    pub fn add_device_forces(&self, forces: &[f64; N_FLOORS], p: &mut [f64]) {
        for (i, &f) in forces.iter().enumerate() {
            p[self.floor_dofs[i]] -= f;
            if i > 0 {
                p[self.floor_dofs[i - 1]] += f;
            }
        }
    }

    /// Total seismic weight carried by the frame, Σ (horizontal mass) · g \[N\].
    pub fn seismic_weight(&self, g: f64) -> f64 {
        self.floor_mass.iter().sum::<f64>() * g
    }

    /// The linear model with the Rayleigh coefficients `(alpha, beta)`: C = αM + βK_0.
    pub fn linear_model(&self, rayleigh: (f64, f64)) -> LinearModel {
        let n = self.n_dofs();
        let m = DMatrix::from_diagonal(&DVector::from_column_slice(&self.mass));
        let k = self.k_initial().to_dense();
        let c = &m * rayleigh.0 + &k * rayleigh.1;
        let mut g = DMatrix::zeros(n, N_FLOORS);
        for i in 0..N_FLOORS {
            let mut f = [0.0; N_FLOORS];
            f[i] = 1.0;
            let mut col = vec![0.0; n];
            self.add_device_forces(&f, &mut col);
            g.set_column(i, &DVector::from_vec(col));
        }
        LinearModel {
            m,
            c,
            k,
            r: DVector::from_column_slice(&self.influence),
            floor_dofs: self.floor_dofs.to_vec(),
            g,
        }
    }
}

/// Add an element's global 6×6 matrix into a band matrix.
pub fn add_element(k: &mut BandMatrix, e: &Element, ke: &[[f64; 6]; 6]) {
    for (p, dp) in e.dofs.iter().enumerate() {
        let Some(i) = *dp else { continue };
        for (q, dq) in e.dofs.iter().enumerate() {
            let Some(j) = *dq else { continue };
            if j <= i {
                k.add(i, j, ke[p][q]);
            }
        }
    }
}
