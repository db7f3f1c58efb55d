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
//!   steps once, in the first sweep, and is neither saved nor rolled back. An instance whose
//!   step no coupling variable depends on (its outputs feed only instances after it that
//!   are of the same kind, or discrete backward edges: e.g. a controller whose commands are
//!   sampled) steps once after the last sweep, with the converged inputs, and is not saved
//!   either. Every other due instance is iterated and must be able to save and restore its
//!   state (`canGetAndSetFMUstate`); otherwise [`super::Execution::new`] refuses the
//!   system, naming the instance.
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

/// How an instance takes part in an iterated step.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub(super) enum Role {
    /// Not due.
    #[default]
    Idle,
    /// Its step depends on no coupling variable: stepped once, in the first sweep.
    Once,
    /// Its step depends on the coupling variables and a coupling variable depends on it:
    /// saved, rolled back and stepped in every sweep.
    Iterated,
    /// Its step depends on the coupling variables but no coupling variable depends on it
    /// (an instance at the end of the chain, e.g. a controller whose outputs are discrete):
    /// stepped once after the sweeps, with the converged inputs.
    After,
}

/// The reusable buffers and the statistics of the iteration.
#[derive(Default)]
pub(super) struct Coupling {
    /// Sweep position of every slave in this step (None: not due).
    pos: Vec<Option<usize>>,
    /// The coupling variables of this step: (slave, position in its output cache).
    torn: Vec<(usize, usize)>,
    /// Per slave: its part in the step.
    role: Vec<Role>,
    /// The sweep (slaves) the sets above were derived for.
    sweep_of: Vec<usize>,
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

/// The coupling variables and the role of every instance in a sweep (slaves in order; see [`Role`]).
pub(super) fn coupling_sets(
    slaves: &[Bound],
    sweep: impl Iterator<Item = usize> + Clone,
    pos: &mut Vec<Option<usize>>,
    torn: &mut Vec<(usize, usize)>,
    role: &mut Vec<Role>,
) {
    pos.clear();
    pos.resize(slaves.len(), None);
    let mut order = Vec::new();
    for (p, s) in sweep.enumerate() {
        pos[s] = Some(p);
        order.push(s);
    }
    torn.clear();
    let mut affected = vec![false; slaves.len()];
    for (p, &s) in order.iter().enumerate() {
        let mut a = false;
        let sl = &slaves[s];
        for (&(src, c, _, _), &continuous) in sl.in_src.iter().zip(&sl.in_continuous) {
            match pos[src] {
                Some(q) if q >= p && continuous => {
                    torn.push((src, c));
                    a = true;
                }
                Some(q) if q >= p => {} // discrete: its value at t_k, constant
                Some(_) => a |= affected[src],
                None => {}
            }
        }
        affected[s] = a;
    }
    torn.sort_unstable();
    torn.dedup();
    // needed: a coupling variable depends on its step (through forward edges)
    let mut needed = vec![false; slaves.len()];
    for &(s, _) in torn.iter() {
        needed[s] = true;
    }
    for &t in order.iter().rev() {
        if needed[t] {
            for &(src, _, _, _) in &slaves[t].in_src {
                if pos[src].is_some_and(|q| Some(q) < pos[t]) {
                    needed[src] = true;
                }
            }
        }
    }
    role.clear();
    role.resize(slaves.len(), Role::Idle);
    for &s in &order {
        role[s] = match (affected[s], needed[s]) {
            (false, _) => Role::Once,
            (true, true) => Role::Iterated,
            (true, false) => Role::After,
        };
    }
}

/// The instances the iterated exchange must roll back when all step (the most there can
/// be): an error naming the first that cannot save its state.
pub(super) fn check_state_support(slaves: &[Bound], order: &[usize]) -> Result<()> {
    let (mut pos, mut torn, mut role) = (Vec::new(), Vec::new(), Vec::new());
    coupling_sets(
        slaves,
        order.iter().copied(),
        &mut pos,
        &mut torn,
        &mut role,
    );
    for &s in order {
        let sl = &slaves[s];
        if role[s] == Role::Iterated && !sl.inst.can_save_state() {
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
        if !cp.sweep_of.iter().copied().eq(sweep.iter().map(|x| x.0)) {
            coupling_sets(
                &self.slaves,
                sweep.iter().map(|x| x.0),
                &mut cp.pos,
                &mut cp.torn,
                &mut cp.role,
            );
            cp.sweep_of.clear();
            cp.sweep_of.extend(sweep.iter().map(|x| x.0));
        }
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
            if cp.role[s] == Role::Iterated {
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
                    if cp.role[s] == Role::Iterated {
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
            for &(s, t, h) in sweep {
                let r = cp.role[s];
                if r == Role::Iterated || (sweeps == 1 && r == Role::Once) {
                    self.gather_in_sweep(cp, s);
                    self.step_gathered(s, t, h, true)?;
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
                *u += if cp.role[s] == Role::Iterated {
                    omega * r
                } else {
                    *r
                };
                *rp = *r;
            }
        }
        for &(s, t, h) in sweep {
            if cp.role[s] == Role::After {
                self.gather_in_sweep(cp, s);
                self.step_gathered(s, t, h, true)?;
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

    /// The inputs of `s` in a sweep: the latest values, except that a discrete output of an
    /// instance stepped after `s` is read at its value at t_k (plain Gauss–Seidel's value,
    /// whatever the sweeps before stored).
    fn gather_in_sweep(&mut self, cp: &Coupling, s: usize) {
        let caches = &self.caches;
        let sl = &mut self.slaves[s];
        let me = cp.pos[s];
        let ins = sl.in_src.iter().zip(&sl.in_continuous);
        for (x, (&(src, c, f, o), &continuous)) in sl.in_end.iter_mut().zip(ins) {
            let y = if !continuous && cp.pos[src] >= me {
                cp.start[src][c]
            } else {
                caches[src][c]
            };
            *x = f * y + o;
        }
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
