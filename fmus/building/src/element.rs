//! The 2-node plane beam-column element (axial + Euler–Bernoulli bending), small
//! displacements, written in the basic (natural) system.
//!
//! Global end displacements `[u_i, v_i, θ_i, u_j, v_j, θ_j]`, direction cosines
//! `c = Δx/L`, `s = Δy/L`. Basic deformations (rigid-body modes removed):
//!
//! ```text
//! e   = c (u_j - u_i) + s (v_j - v_i)                 axial elongation
//! ψ   = [-s (u_j - u_i) + c (v_j - v_i)] / L          chord rotation
//! θ_a = θ_i - ψ,  θ_b = θ_j - ψ                       end rotations from the chord
//! ```
//!
//! i.e. `q_b = T_b u`, basic forces `[N, M_a, M_b]`, global end forces `T_bᵀ [N, M_a, M_b]`
//! and stiffness `T_bᵀ k_b T_b`. The elastic basic stiffness is
//! `diag(EA/L) ⊕ (EI/L) [[4, 2], [2, 4]]`. The bending part is in series with the plastic
//! hinges of [`crate::hinge`]. Axial force does not interact with the yield moment
//! (axial–moment interaction is left out; see `docs/building.md`).

use crate::hinge::{HingeProps, HingeTrial};
use crate::sections::Section;

/// Member type and position.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Member {
    /// Column of storey `storey` (0 = B-2→B-1, 1 = B-1→ground, 1 + i = storey i) on `line`.
    Column { storey: usize, line: usize },
    /// Beam at `level` in `bay` (0…4).
    Beam { level: usize, bay: usize },
}

/// Material and hinge data of a member.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Material {
    /// Young's modulus \[Pa\].
    pub e: f64,
    /// Yield stress \[Pa\].
    pub fy: f64,
    /// Post-yield stiffness ratio of the hinges.
    pub post_yield_ratio: f64,
    /// Plastic hinge length \[m\].
    pub hinge_length: f64,
}

/// An element with its global DOFs and its constant properties.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct Element {
    pub member: Member,
    pub section: Section,
    /// Global DOF of each end displacement; `None` = restrained.
    pub dofs: [Option<usize>; 6],
    pub length: f64,
    /// Rows of T_b: axial, end a, end b.
    pub t: [[f64; 6]; 3],
    /// EA/L [N/m].
    pub axial_stiffness: f64,
    /// EI [N·m²].
    pub ei: f64,
    pub hinge: HingeProps,
}

impl Element {
    /// Build from end coordinates (x, y) \[m\], DOFs, section and material.
    pub fn new(
        member: Member,
        section: Section,
        ends: [(f64, f64); 2],
        dofs: [Option<usize>; 6],
        mat: Material,
    ) -> Self {
        let Material {
            e,
            fy,
            post_yield_ratio,
            hinge_length,
        } = mat;
        let (dx, dy) = (ends[1].0 - ends[0].0, ends[1].1 - ends[0].1);
        let l = dx.hypot(dy);
        let (c, s) = (dx / l, dy / l);
        let t = [
            [-c, -s, 0.0, c, s, 0.0],
            [-s / l, c / l, 1.0, s / l, -c / l, 0.0],
            [-s / l, c / l, 0.0, s / l, -c / l, 1.0],
        ];
        let ei = e * section.inertia;
        Self {
            member,
            section,
            dofs,
            length: l,
            t,
            axial_stiffness: e * section.area / l,
            ei,
            hinge: HingeProps::new(
                ei,
                l,
                section.plastic_moment(fy),
                post_yield_ratio,
                hinge_length,
            ),
        }
    }

    /// Basic deformations `[e, θ_a, θ_b]` from the global displacement vector.
    pub fn basic_deformations(&self, u: &[f64]) -> [f64; 3] {
        let mut q = [0.0; 3];
        for (k, d) in self.dofs.iter().enumerate() {
            if let Some(d) = d {
                for (r, qr) in q.iter_mut().enumerate() {
                    *qr += self.t[r][k] * u[*d];
                }
            }
        }
        q
    }

    /// Add `T_bᵀ p` (basic forces `p = [N, M_a, M_b]`) into the global vector `f`.
    pub fn scatter_forces(&self, p: &[f64; 3], f: &mut [f64]) {
        for (k, d) in self.dofs.iter().enumerate() {
            if let Some(d) = d {
                f[*d] += (0..3).map(|r| self.t[r][k] * p[r]).sum::<f64>();
            }
        }
    }

    /// Global 6×6 stiffness `T_bᵀ k_b T_b` for the bending tangent `kt` (2×2).
    pub fn global_stiffness(&self, kt: &[[f64; 2]; 2]) -> [[f64; 6]; 6] {
        let kb = [
            [self.axial_stiffness, 0.0, 0.0],
            [0.0, kt[0][0], kt[0][1]],
            [0.0, kt[1][0], kt[1][1]],
        ];
        let mut kg = [[0.0; 6]; 6];
        for (p, row) in kg.iter_mut().enumerate() {
            for (q, kpq) in row.iter_mut().enumerate() {
                let mut s = 0.0;
                for (r, kr) in kb.iter().enumerate() {
                    for (c, krc) in kr.iter().enumerate() {
                        s += self.t[r][p] * krc * self.t[c][q];
                    }
                }
                *kpq = s;
            }
        }
        kg
    }

    /// Basic forces and bending tangent for the deformations `qb` given the hinge trial.
    pub fn basic_forces(&self, qb: &[f64; 3], trial: &HingeTrial) -> [f64; 3] {
        [
            self.axial_stiffness * qb[0],
            trial.moment[0],
            trial.moment[1],
        ]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sections::catalogue;

    #[test]
    fn rigid_body_motions_give_no_deformation() {
        let e = Element::new(
            Member::Beam { level: 3, bay: 0 },
            catalogue::w30x99(),
            [(1.0, 2.0), (4.0, 6.0)],
            [Some(0), Some(1), Some(2), Some(3), Some(4), Some(5)],
            Material {
                e: 2e11,
                fy: 248e6,
                post_yield_ratio: 0.02,
                hinge_length: 0.4,
            },
        );
        // translation (1, 2) and a rotation ω about the origin: u = -ω y, v = ω x, θ = ω.
        let w = 1e-3;
        let u = [
            1.0 - w * 2.0,
            2.0 + w * 1.0,
            w,
            1.0 - w * 6.0,
            2.0 + w * 4.0,
            w,
        ];
        for q in e.basic_deformations(&u) {
            assert!(q.abs() < 1e-12, "{q}");
        }
    }
}
