//! Geometry, member schedule, masses and DOF numbering of the N-S frame.
//!
//! Levels are numbered from the bottom: 0 = B-2 (base), 1 = B-1, 2 = ground, and
//! `2 + i` = floor i (i = 1…20, 20 = roof). Column lines 0…5 are 6.096 m apart (lines 0
//! and 5 are the exterior box columns). Storey heights: 12 ft (B-2→B-1), 12 ft (B-1→ground),
//! 18 ft (ground→floor 1) and 13 ft for every other storey (the sheet's 3.658 / 5.486 /
//! 3.962 m, to rounding).
//!
//! Degrees of freedom, numbered level by level so that the stiffness band stays narrow
//! (half-bandwidth ≈ 2 levels):
//! - one horizontal DOF per level (rigid floor), except B-2 (pinned bases) and ground
//!   (restrained by the foundation walls);
//! - per node: vertical displacement (not at B-2) and rotation.
//!
//! Masses (one N-S frame carries half the seismic mass of a level, M_L/2): the whole M_L/2
//! on the level's horizontal DOF, and the same M_L/2 also on the vertical DOFs, split by
//! tributary width (1/10 to each exterior node, 1/5 to each interior node). Rotational
//! inertia is neglected (those DOFs are massless and are condensed out for the modal
//! analysis). B-1 beams are pinned at both ends in the benchmark: with a rigid floor they
//! carry no force, so they are left out of the mesh.

use crate::sections::{catalogue as cat, Section};

/// Metres per foot.
pub const FOOT: f64 = 0.3048;
/// Number of levels including the base (B-2 … roof).
pub const N_LEVELS: usize = 23;
/// Number of column lines.
pub const N_LINES: usize = 6;
/// Floors above ground.
pub const N_FLOORS: usize = 20;
/// Bay width \[m\].
pub const BAY: f64 = 20.0 * FOOT;
/// Level of the ground floor.
pub const GROUND: usize = 2;

/// Height of storey `s` below level `s + 1` \[m\] (s = 0 is B-2→B-1).
pub fn storey_height(s: usize) -> f64 {
    match s {
        0 | 1 => 12.0 * FOOT,
        2 => 18.0 * FOOT,
        _ => 13.0 * FOOT,
    }
}

/// Elevation of a level above B-2 \[m\].
pub fn elevation(level: usize) -> f64 {
    (0..level).map(storey_height).sum()
}

/// Seismic mass of a whole level of the building \[kg\] (reference sheet); 0 for B-2.
pub fn level_mass(level: usize) -> f64 {
    match level {
        0 => 0.0,
        1 | 2 => 5.3122e5,
        3 => 5.6332e5,
        22 => 5.8376e5,
        _ => 5.5164e5,
    }
}

/// Share of a level's frame mass carried by the vertical DOF of a column line.
pub fn tributary_share(line: usize) -> f64 {
    if line == 0 || line == N_LINES - 1 {
        0.1
    } else {
        0.2
    }
}

/// Interior column section of storey `s` (s = 0 B-2→B-1, s = 1 B-1→ground, s = 1 + i storey i).
pub fn interior_column(s: usize) -> Section {
    match s {
        0..=5 => cat::w24x335(),
        6..=11 => cat::w24x279(),
        12..=14 => cat::w24x229(),
        15..=17 => cat::w24x162(),
        18..=19 => cat::w24x117(),
        _ => cat::w24x94(),
    }
}

/// Exterior (box) column section of storey `s`.
pub fn exterior_column(s: usize) -> Section {
    match s {
        0..=2 => cat::box15("box 2.00", 2.00),
        3..=5 => cat::box15("box 1.25", 1.25),
        6..=14 => cat::box15("box 1.00", 1.00),
        15..=19 => cat::box15("box 0.75", 0.75),
        _ => cat::box15("box 0.50", 0.50),
    }
}

/// Beam section at `level` (ground = 2 … roof = 22).
pub fn beam(level: usize) -> Section {
    match level {
        0..=6 => cat::w30x99(),
        7..=12 => cat::w30x108(),
        13..=18 => cat::w30x99(),
        19..=20 => cat::w27x84(),
        21 => cat::w24x62(),
        _ => cat::w21x50(),
    }
}

/// Global DOF indices of one node; `None` = restrained.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct NodeDofs {
    pub u: Option<usize>,
    pub v: Option<usize>,
    pub theta: Option<usize>,
}

/// The DOF map: node (level, line) → global DOFs.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct DofMap {
    nodes: Vec<NodeDofs>,
    /// Horizontal DOF of each level (None at B-2 and ground).
    pub level_u: Vec<Option<usize>>,
    /// Number of free DOFs.
    pub n: usize,
}

impl DofMap {
    /// Number the DOFs level by level: [u_L, (v, θ) of lines 0…5].
    pub fn benchmark() -> Self {
        let mut next = 0;
        let mut take = |free: bool| {
            free.then(|| {
                next += 1;
                next - 1
            })
        };
        let mut nodes = Vec::with_capacity(N_LEVELS * N_LINES);
        let mut level_u = Vec::with_capacity(N_LEVELS);
        for level in 0..N_LEVELS {
            let u = take(level != 0 && level != GROUND);
            level_u.push(u);
            for _ in 0..N_LINES {
                let v = take(level != 0);
                let theta = take(true);
                nodes.push(NodeDofs { u, v, theta });
            }
        }
        Self {
            nodes,
            level_u,
            n: next,
        }
    }

    pub fn node(&self, level: usize, line: usize) -> NodeDofs {
        self.nodes[level * N_LINES + line]
    }

    /// Horizontal DOF of floor `i` (1…20).
    pub fn floor(&self, i: usize) -> usize {
        self.level_u[GROUND + i].expect("floors above ground have a horizontal DOF")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn heights_and_dof_count() {
        assert!((elevation(N_LEVELS - 1) - elevation(GROUND) - 80.77).abs() < 0.01);
        let d = DofMap::benchmark();
        // base: 6 θ; B-1: 1 + 12; ground: 12; floors: 20 × 13.
        assert_eq!(d.n, 6 + 13 + 12 + 20 * 13);
        assert_eq!(d.floor(20), d.n - 13);
    }
}
