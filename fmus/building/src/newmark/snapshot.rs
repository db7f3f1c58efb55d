//! Save and restore the committed state of a [`Simulator`], so that a caller can take the same
//! step again with other loads (an outer iteration over the loads of a step, as the monolithic
//! frame–damper reference does: step, look at the motion, restore, step again).
//!
//! The snapshot holds everything a step reads from the committed state: u, v, a, the
//! committed element states and internal forces, C v, the loads of the committed step (the
//! trapezoidal energy terms use them), the energies and hinge work, the time, the last inputs
//! and which factor the first iteration uses. The factors themselves are not copied: they
//! depend on the step size and the hinge active set only, and the tangent factor is keyed
//! by its active set, so a restored state uses them unchanged (if the undone step replaced the
//! cached tangent factor, the repeated step may take another iteration path and agree with the
//! first one to the Newton tolerance rather than bit for bit). The work counters
//! ([`super::Stats`]) keep counting every step taken, restored or not.

use super::{ElementState, Energies, Simulator};
use crate::geometry::N_FLOORS;

/// A saved committed state (see the module docs). Reuse one with
/// [`Simulator::save_into`] to avoid allocating per step.
#[derive(Debug, Clone, Default)]
pub struct Snapshot {
    time: f64,
    u: Vec<f64>,
    v: Vec<f64>,
    a: Vec<f64>,
    ag: f64,
    forces: [f64; N_FLOORS],
    elements: Vec<ElementState>,
    energies: Energies,
    hinge_work: Vec<[f64; 2]>,
    f_int: Vec<f64>,
    p_ground: Vec<f64>,
    p_dev: Vec<f64>,
    cv: Vec<f64>,
    use_tangent: bool,
}

fn copy<T: Copy>(to: &mut Vec<T>, from: &[T]) {
    to.clear();
    to.extend_from_slice(from);
}

impl Simulator {
    /// The committed state, newly allocated.
    pub fn snapshot(&self) -> Snapshot {
        let mut s = Snapshot::default();
        self.save_into(&mut s);
        s
    }

    /// Save the committed state into `s` (its buffers are reused).
    pub fn save_into(&self, s: &mut Snapshot) {
        s.time = self.time;
        copy(&mut s.u, &self.u);
        copy(&mut s.v, &self.v);
        copy(&mut s.a, &self.a);
        s.ag = self.ag;
        s.forces = self.forces;
        copy(&mut s.elements, &self.elements);
        s.energies = self.energies;
        copy(&mut s.hinge_work, &self.hinge_work);
        copy(&mut s.f_int, &self.f_int);
        copy(&mut s.p_ground, &self.p_ground);
        copy(&mut s.p_dev, &self.p_dev);
        copy(&mut s.cv, &self.cv);
        s.use_tangent = self.use_tangent;
    }

    /// Go back to the state saved in `s` (taken from this simulator; the step size must not
    /// have changed since). Panics if `s` is from a frame with another number of DOFs or
    /// elements (a programming error, not an input error).
    pub fn restore_mut(&mut self, s: &Snapshot) {
        assert_eq!(s.u.len(), self.u.len(), "snapshot of another frame");
        assert_eq!(
            s.elements.len(),
            self.elements.len(),
            "snapshot of another frame"
        );
        self.time = s.time;
        self.u.copy_from_slice(&s.u);
        self.v.copy_from_slice(&s.v);
        self.a.copy_from_slice(&s.a);
        self.ag = s.ag;
        self.forces = s.forces;
        self.elements.copy_from_slice(&s.elements);
        self.energies = s.energies;
        self.hinge_work.copy_from_slice(&s.hinge_work);
        self.f_int.copy_from_slice(&s.f_int);
        self.p_ground.copy_from_slice(&s.p_ground);
        self.p_dev.copy_from_slice(&s.p_dev);
        self.cv.copy_from_slice(&s.cv);
        self.use_tangent = s.use_tangent;
    }
}

#[cfg(test)]
mod tests {
    use crate::{Frame, Params, Settings, Simulator};

    /// A step taken, undone and taken again with the same loads lands on the same state, bit
    /// for bit, as the step taken once; with other loads it lands elsewhere.
    #[test]
    fn restore_then_step_repeats_the_step() {
        let mut sim = Simulator::new(Frame::benchmark(Params::default()), Settings::default())
            .expect("frame");
        let mut f = [0.0; 20];
        for k in 0..40 {
            f[19] = 2e5 * (k as f64 * 0.3).sin();
            sim.step_mut(3.0 * (k as f64 * 0.2).sin(), &f).unwrap();
        }
        let s = sim.snapshot();
        let mut once = sim.clone();
        once.step_mut(2.5, &f).unwrap();
        let mut g = f;
        g[19] += 1e5;
        sim.step_mut(2.5, &g).unwrap();
        assert!(sim.u != once.u);
        sim.restore_mut(&s);
        sim.step_mut(2.5, &f).unwrap();
        assert_eq!(sim.u, once.u);
        assert_eq!(sim.v, once.v);
        assert_eq!(sim.a, once.a);
        assert_eq!(sim.energies, once.energies);
        assert_eq!(sim.time, once.time);
    }
}
