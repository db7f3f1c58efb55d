//! The iterated (implicit) Gauss–Seidel exchange with rollback
//! ([`super::Algorithm::IteratedGaussSeidel`]).
//!
//! # The fixed point of one step
//! Take the instances due at base step k, in the Gauss–Seidel order. A connected input of
//! instance s reads either an output of an instance stepped before s in this sweep (a
//! forward edge: it sees the fresh value at t_{k+1}) or an output of s itself or of an
//! instance stepped after s (a backward edge: plain Gauss–Seidel gives it the value at t_k,
//! the coupling's first-order lag). The outputs read across backward edges are the
//! *coupling variables* u (the tear variables of the sweep). One sweep, with u given to the
//! backward edges, steps every instance and ends with new values of the same outputs:
//!
//! ```text
//! u_out = G(u_in)          (one Gauss–Seidel sweep from the states at t_k)
//! ```
//!
//! The monolithic (implicit) coupling is the fixed point u = G(u): every input at t_{k+1}
//! equals the output it is connected to at t_{k+1}. Sweep j solves it by
//!
//! ```text
//! u⁽¹⁾   = u_k + (u_k − u_{k−1})            (linear predictor; Predictor::Hold: u_k)
//! r⁽ʲ⁾   = G(u⁽ʲ⁾) − u⁽ʲ⁾
//! u⁽ʲ⁺¹⁾ = u⁽ʲ⁾ + ω_j r⁽ʲ⁾,  ω_1 = 1,
//! ω_j    = −ω_{j−1} · r⁽ʲ⁻¹⁾·(r⁽ʲ⁾ − r⁽ʲ⁻¹⁾) / |r⁽ʲ⁾ − r⁽ʲ⁻¹⁾|²   (Aitken, clamped to [0.01, 2];
//!                                                               Relaxation::None: ω = 1)
//! ```
//!
//! and before every sweep after the first, each instance whose step depends on u is rolled
//! back to t_k (`fmi2SetFMUstate` of the state saved by `fmi2GetFMUstate` before the first
//! sweep). The step has converged at sweep j when, for every coupling variable,
//! |r_i⁽ʲ⁾| ≤ atol + rtol · s_i, with s_i the largest |u_i| of the run so far (a scale that
//! does not shrink where a force crosses zero). The step then keeps sweep j: states and
//! outputs as the instances computed them from u⁽ʲ⁾. After `max_iterations` sweeps without
//! convergence it keeps the last sweep as well, and the step is counted in
//! [`super::IterationStats`] (`non_converged`, the first such time, the largest residual in
//! tolerances): never silently — `cosim run` and `cosim benchmark` print it as a warning.
//!
//! # What is iterated
//! - Only instances due at step k take part (instance i steps when k mod m_i = 0). An
//!   instance not due holds its outputs, which are then constants of the fixed point; a due
//!   instance with m_i > 1 is repeated over its whole step m_i·h. The linear predictor
//!   extrapolates over the last base step, so for a source with m_i > 1 it is a hold.
//! - An instance whose inputs depend on no coupling variable (directly or through instances
//!   stepped before it: e.g. a ground-motion source) gives the same step in every sweep: it
//!   steps once and is neither saved nor rolled back. Every other due instance must be able
//!   to save and restore its state (`canGetAndSetFMUstate`); otherwise
//!   [`super::Execution::new`] refuses the system, naming the instance.
//! - Only continuous outputs are coupling variables. A discrete output (piecewise constant,
//!   e.g. a sampled controller command) read across a backward edge keeps its value at t_k
//!   in every sweep — what it is over [t_k, t_{k+1}) — as in plain Gauss–Seidel; iterating
//!   it would apply the command of the next sample one step early.
//! - A step without coupling variables (no backward edge from a continuous output among the
//!   due instances) is one plain Gauss–Seidel sweep.
//! - An instance with [`crate::system::InputHold::Average`] holds over its step the mean of
//!   each continuous input's value at t_k and its value in the sweep; with the iterated
//!   exchange that is the trapezoidal (midpoint) hold of the converged end value.
//! - With [`super::InitialExchange::Zero`] the first step (inputs 0) is one plain sweep.
//! - The final partial step is iterated like the others.

use super::build::Bound;
use super::{Execution, Iteration, IterationStats, Predictor, Relaxation};
use crate::error::{Error, Result};

/// The reusable buffers and the statistics of the iteration.
#[derive(Default)]
pub(super) struct Coupling {
    /// Sweep position of every slave in this step (None: not due).
    pos: Vec<Option<usize>>,
    /// The coupling variables of this step: (slave, position in its output cache).
    torn: Vec<(usize, usize)>,
    /// Discrete outputs read across backward edges: held at their value at t_k.
    held: Vec<(usize, usize)>,
    /// Per slave: whether its step depends on the coupling variables.
    affected: Vec<bool>,
    u_in: Vec<f64>,
    r: Vec<f64>,
    r_prev: Vec<f64>,
    /// Largest |value| so far, per slave and cache position.
    scale: Vec<Vec<f64>>,
    /// Output caches at the start of this step and at the start of the last one.
    start: Vec<Vec<f64>>,
    last: Vec<Vec<f64>>,
    have_last: bool,
    /// What the iteration did so far.
    pub stats: IterationStats,
}

/// The coupling variables and the affected instances of a sweep (slaves in order).
pub(super) fn coupling_sets(
    slaves: &[Bound],
    sweep: impl Iterator<Item = usize> + Clone,
    pos: &mut Vec<Option<usize>>,
    torn: &mut Vec<(usize, usize)>,
    held: &mut Vec<(usize, usize)>,
    affected: &mut Vec<bool>,
) {
    pos.clear();
    pos.resize(slaves.len(), None);
    for (p, s) in sweep.clone().enumerate() {
        pos[s] = Some(p);
    }
    torn.clear();
    held.clear();
    affected.clear();
    affected.resize(slaves.len(), false);
    for (p, s) in sweep.enumerate() {
        let mut a = false;
        let sl = &slaves[s];
        for (&(src, c, _, _), &continuous) in sl.in_src.iter().zip(&sl.in_continuous) {
            match pos[src] {
                Some(q) if q >= p && continuous => {
                    torn.push((src, c));
                    a = true;
                }
                Some(q) if q >= p => held.push((src, c)),
                Some(_) => a |= affected[src],
                None => {}
            }
        }
        affected[s] = a;
    }
    torn.sort_unstable();
    torn.dedup();
    held.sort_unstable();
    held.dedup();
}

/// The instances the iterated exchange must roll back when all step (the most there can
/// be): an error naming the first that cannot save its state.
pub(super) fn check_state_support(slaves: &[Bound], order: &[usize]) -> Result<()> {
    let (mut pos, mut torn, mut held, mut affected) =
        (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    coupling_sets(
        slaves,
        order.iter().copied(),
        &mut pos,
        &mut torn,
        &mut held,
        &mut affected,
    );
    for &s in order {
        let sl = &slaves[s];
        if affected[s] && !sl.inst.can_save_state() {
            return Err(Error::config(format!(
                "instance {} ({}): the iterated Gauss–Seidel exchange repeats its steps, but it \
                 cannot save and restore its state (its model description does not declare \
                 canGetAndSetFMUstate=\"true\"); use --algorithm gauss-seidel",
                sl.name,
                sl.md().model_name
            )));
        }
    }
    Ok(())
}

impl Execution {
    /// One iterated step over `sweep` = (slave, t, h) in the Gauss–Seidel order, `ratio` =
    /// this step's length over the last one (for the predictor); see the module docs.
    pub(super) fn iterated_step(
        &mut self,
        sweep: &[(usize, f64, f64)],
        it: Iteration,
        ratio: f64,
    ) -> Result<()> {
        let mut cp = std::mem::take(&mut self.coupling);
        let r = self.iterate(&mut cp, sweep, it, ratio);
        self.coupling = cp;
        r
    }

    fn iterate(
        &mut self,
        cp: &mut Coupling,
        sweep: &[(usize, f64, f64)],
        it: Iteration,
        ratio: f64,
    ) -> Result<()> {
        coupling_sets(
            &self.slaves,
            sweep.iter().map(|x| x.0),
            &mut cp.pos,
            &mut cp.torn,
            &mut cp.held,
            &mut cp.affected,
        );
        if cp.scale.len() != self.caches.len() {
            cp.scale = self.caches.iter().map(|c| vec![0.0; c.len()]).collect();
        }
        cp.start.clone_from(&self.caches);
        if cp.torn.is_empty() {
            for &(s, t, h) in sweep {
                self.step_one(s, t, h, false, true)?;
                self.commit_inputs(s);
            }
            cp.stats.steps += 1;
            cp.stats.sweeps += 1;
            cp.stats.max_sweeps = cp.stats.max_sweeps.max(1);
            std::mem::swap(&mut cp.last, &mut cp.start);
            cp.have_last = true;
            return Ok(());
        }
        for &(s, t, _) in sweep {
            if cp.affected[s] {
                self.slaves[s]
                    .inst
                    .save_state()
                    .map_err(|e| super::step_err(e, t))?;
            }
        }
        // first iterate
        let n = cp.torn.len();
        cp.u_in.clear();
        for &(s, c) in &cp.torn {
            let u = cp.start[s][c];
            let sc = &mut cp.scale[s][c];
            *sc = sc.max(u.abs());
            let guess = match it.predictor {
                Predictor::Linear if cp.have_last => u + ratio * (u - cp.last[s][c]),
                _ => u,
            };
            cp.u_in.push(guess);
        }
        cp.r.resize(n, 0.0);
        cp.r_prev.resize(n, 0.0);
        let mut omega = 1.0;
        let mut sweeps = 0;
        loop {
            sweeps += 1;
            if sweeps > 1 {
                for &(s, t, _) in sweep {
                    if cp.affected[s] {
                        self.slaves[s]
                            .inst
                            .restore_state()
                            .map_err(|e| super::step_err(e, t))?;
                    }
                }
            }
            for (&(s, c), &u) in cp.torn.iter().zip(&cp.u_in) {
                self.caches[s][c] = u;
            }
            for &(s, c) in &cp.held {
                self.caches[s][c] = cp.start[s][c];
            }
            for &(s, t, h) in sweep {
                if sweeps == 1 || cp.affected[s] {
                    self.step_one(s, t, h, false, true)?;
                }
            }
            // residual in tolerances
            let mut worst: f64 = 0.0;
            for (i, &(s, c)) in cp.torn.iter().enumerate() {
                let out = self.caches[s][c];
                let sc = &mut cp.scale[s][c];
                *sc = sc.max(out.abs());
                let tol = it.abs_tol + it.rel_tol * *sc;
                cp.r[i] = out - cp.u_in[i];
                let e = cp.r[i].abs() / tol;
                worst = worst.max(if e.is_nan() { f64::INFINITY } else { e });
            }
            if worst <= 1.0 {
                break;
            }
            if sweeps >= it.max_iterations {
                let st = &mut cp.stats;
                st.non_converged += 1;
                st.first_non_converged.get_or_insert(sweep[0].1);
                st.worst_residual = st.worst_residual.max(worst);
                break;
            }
            if it.relaxation == Relaxation::Aitken && sweeps > 1 {
                let (mut num, mut den) = (0.0, 0.0);
                for (r, rp) in cp.r.iter().zip(&cp.r_prev) {
                    let d = r - rp;
                    num += rp * d;
                    den += d * d;
                }
                if den > 0.0 {
                    omega = (-omega * num / den).clamp(0.01, 2.0);
                }
            }
            // a source that does not depend on u stepped once: its output is exact now
            let parts = cp.u_in.iter_mut().zip(&cp.r).zip(cp.r_prev.iter_mut());
            for (((u, r), rp), &(s, _)) in parts.zip(&cp.torn) {
                *u += if cp.affected[s] { omega * r } else { *r };
                *rp = *r;
            }
        }
        for &(s, _, _) in sweep {
            self.commit_inputs(s);
        }
        let st = &mut cp.stats;
        st.steps += 1;
        st.sweeps += u64::from(sweeps);
        st.max_sweeps = st.max_sweeps.max(sweeps);
        std::mem::swap(&mut cp.last, &mut cp.start);
        cp.have_last = true;
        Ok(())
    }

    /// `fmi2FreeFMUstate` for every slave (those that saved none do nothing).
    pub(super) fn free_states(&mut self) -> Result<()> {
        let mut first = None;
        for sl in &mut self.slaves {
            if let Err(e) = sl.inst.free_state() {
                first.get_or_insert(e);
            }
        }
        match first {
            Some(e) => Err(e.into()),
            None => Ok(()),
        }
    }
}
