//! The update without the excluded channels ([`crate::sensors`]), and the parameters they
//! made identifiable frozen.
//!
//! # Which storeys a channel identifies
//! Floor j's acceleration is `m_j a_j = −F_j + F_{j+1} + p_j` with the storey force
//! `F_s = k_s (x_s − x_{s−1}) + c_s (ẋ_s − ẋ_{s−1})` (floor 0 the ground): channel j carries
//! storeys j and j + 1, and `ag` enters every relative motion.
//!
//! - Kalman filters: the measurement update uses the healthy rows only (`h` and `R`
//!   restricted to them); storey s is *frozen* when channel s or s − 1 is excluded, every
//!   storey when `ag` is (the prediction then holds `ag` = 0, a wrong input for every floor).
//!   Frozen: after the update `θ̂_s` is restored and P becomes
//!   `blockdiag(P⁺_rest, P⁻_frozen)` (the frozen block before the update, its correlations
//!   dropped: P stays positive semidefinite and the frozen variance does not shrink; the
//!   prediction adds the parameter noise on top).
//! - RLS family: row r of the regression holds storeys r and r + 1 and the kinematics of
//!   floors r − 1, r, r + 1 (integrated from their accelerations) and `ag` (every relative
//!   acceleration is `a_i − ag`). A row is used when those channels are healthy and have
//!   been for the integrators' memory `T_rec = 3/(2π f_c)` (the leak and high-pass time
//!   constant ×3: an excluded sample is replaced by a relative acceleration 0 and its error
//!   decays by e⁻³); storeys in no used row are frozen (θ̂, P_ii, λ restored after the
//!   update, their correlations dropped). With an unknown input every row carries the input:
//!   any excluded row freezes every storey (the update is skipped).
//!
//! With every channel healthy none of this runs: the update is the unmasked one, bit for
//! bit.

use crate::studies::rls::Solver;
use crate::{Ekf, Model, Ukf};
use nalgebra::{DMatrix, DVector};

/// A model restricted to some output rows.
pub struct Rows<'a> {
    pub inner: &'a dyn Model,
    pub rows: &'a [usize],
}

impl Model for Rows<'_> {
    fn nx(&self) -> usize {
        self.inner.nx()
    }
    fn ny(&self) -> usize {
        self.rows.len()
    }
    fn f(&self, x: &[f64], u: &[f64], t: f64, dx: &mut [f64]) {
        self.inner.f(x, u, t, dx)
    }
    fn h(&self, x: &[f64], u: &[f64], y: &mut [f64]) {
        let mut full = vec![0.0; self.inner.ny()];
        self.inner.h(x, u, &mut full);
        for (k, &r) in self.rows.iter().enumerate() {
            y[k] = full[r];
        }
    }
    fn scale(&self, j: usize) -> f64 {
        self.inner.scale(j)
    }
    fn jac_h(&self, x: &[f64], u: &[f64]) -> Option<DMatrix<f64>> {
        self.inner
            .jac_h(x, u)
            .map(|j| j.select_rows(self.rows.iter()))
    }
}

/// A joint state–parameter Kalman filter as the masked update needs it.
pub trait Filter {
    fn parts(&mut self) -> (&mut DVector<f64>, &mut DMatrix<f64>, &mut DMatrix<f64>);
    fn correct(&mut self, m: &dyn Model, y: &DVector<f64>, u: &[f64]) -> Result<(), String>;
}

impl Filter for Ekf {
    fn parts(&mut self) -> (&mut DVector<f64>, &mut DMatrix<f64>, &mut DMatrix<f64>) {
        (&mut self.x, &mut self.p, &mut self.r)
    }
    fn correct(&mut self, m: &dyn Model, y: &DVector<f64>, u: &[f64]) -> Result<(), String> {
        self.update(m, y, u)
    }
}

impl Filter for Ukf {
    fn parts(&mut self) -> (&mut DVector<f64>, &mut DMatrix<f64>, &mut DMatrix<f64>) {
        (&mut self.x, &mut self.p, &mut self.r)
    }
    fn correct(&mut self, m: &dyn Model, y: &DVector<f64>, u: &[f64]) -> Result<(), String> {
        self.update(m, y, u)
    }
}

/// Kalman filters: frozen storeys from the usable channels `ok` (`a_meas`…, `ag` last).
pub fn kf_frozen(ok: &[bool], n: usize) -> Vec<bool> {
    let ag = ok[ok.len() - 1];
    (0..n)
        .map(|s| !ag || !ok[s] || (s >= 1 && !ok[s - 1]))
        .collect()
}

/// RLS family: the usable rows and the frozen storeys from the usable channels `ok`.
pub fn rls_rows(ok: &[bool], n: usize, unknown_input: bool) -> (Vec<usize>, Vec<bool>) {
    let ag = ok[ok.len() - 1];
    let row_ok = |r: usize| ag && ok[r] && (r == 0 || ok[r - 1]) && (r + 1 >= n || ok[r + 1]);
    let mut rows: Vec<usize> = (0..n).filter(|&r| row_ok(r)).collect();
    if unknown_input && rows.len() < n {
        rows.clear();
    }
    let frozen = (0..n)
        .map(|s| !(rows.contains(&s) || (s >= 1 && rows.contains(&(s - 1)))))
        .collect();
    (rows, frozen)
}

/// Measurement update of `f` with the rows `rows` of `y` only; afterwards the state
/// entries `frozen` are restored as the module docs say. All rows and nothing frozen: the
/// plain update.
pub fn kf_update<F: Filter>(
    f: &mut F,
    m: &dyn Model,
    y: &DVector<f64>,
    u: &[f64],
    rows: &[usize],
    frozen: &[usize],
) -> Result<(), String> {
    if rows.len() == y.len() && frozen.is_empty() {
        return f.correct(m, y, u);
    }
    let (x, p, _) = f.parts();
    let (x0, p0) = (x.clone(), p.clone());
    if !rows.is_empty() {
        let r_full = f.parts().2.clone();
        *f.parts().2 = r_full.select_rows(rows.iter()).select_columns(rows.iter());
        let ys = DVector::from_iterator(rows.len(), rows.iter().map(|&r| y[r]));
        let res = f.correct(&Rows { inner: m, rows }, &ys, u);
        *f.parts().2 = r_full;
        res?;
    }
    let (x, p, _) = f.parts();
    restore(x.as_mut_slice(), p, frozen, x0.as_slice(), &p0);
    Ok(())
}

/// `x_i = x0_i` for i in `idx`; P = blockdiag(P_rest, P0_idx).
fn restore(x: &mut [f64], p: &mut DMatrix<f64>, idx: &[usize], x0: &[f64], p0: &DMatrix<f64>) {
    let n = p.nrows();
    for &i in idx {
        x[i] = x0[i];
        for j in 0..n {
            let v = if idx.contains(&j) { p0[(i, j)] } else { 0.0 };
            p[(i, j)] = v;
            p[(j, i)] = v;
        }
    }
}

/// Kalman filters, linear storeys: add `q` to the velocity process noise of the `n` floors
/// (the unknown `ag`'s power, `Q_v += ⟨ag²⟩Δt²`, while `ag` is excluded).
pub fn inflate_velocities(q_m: &mut DMatrix<f64>, n: usize, q: f64) {
    if q != 0.0 {
        for i in 0..n {
            q_m[(2 * i + 1, 2 * i + 1)] += q;
        }
    }
}

/// RLS family, no usable row: the excitation-aware update's power trackers see a sample of
/// zero power (no data is no excitation), so that after the gap forgetting restarts from
/// the data's power, not from the power before the gap; the residual-power ratio relaxes
/// to 1 (no evidence of a change during a gap).
pub(crate) fn rls_idle(s: &mut Solver) {
    let x = match s {
        Solver::M(m) => {
            m.idle();
            m.excitation.as_mut()
        }
        Solver::S(r) => r.excitation.as_mut(),
    };
    if let Some(x) = x {
        let z = vec![0.0; x.len()];
        x.gates(&z);
        x.idle();
    }
}

/// RLS family: restore the parameters `idx` of `s` to their values in `before`.
pub(crate) fn rls_restore(s: &mut Solver, before: &Solver, idx: &[usize]) {
    match (s, before) {
        (Solver::M(m), Solver::M(b)) => {
            for &i in idx {
                m.theta[i] = b.theta[i];
                m.p[i] = b.p[i];
                m.lambda[i] = b.lambda[i];
            }
            if let (Some(p), Some(p0)) = (m.p_full.as_mut(), b.p_full.as_ref()) {
                let mut th: Vec<f64> = m.theta.iter().copied().collect();
                let t0: Vec<f64> = b.theta.iter().copied().collect();
                restore(&mut th, p, idx, &t0, p0);
            }
        }
        (Solver::S(m), Solver::S(b)) => {
            let t0: Vec<f64> = b.theta.iter().copied().collect();
            restore(m.theta.as_mut_slice(), &mut m.p, idx, &t0, &b.p);
        }
        _ => {}
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_bad_channel_freezes_the_storeys_it_carries() {
        // 3 storeys, channel 2 (index 1) bad
        let ok = [true, false, true, true];
        assert_eq!(kf_frozen(&ok, 3), vec![false, true, true]);
        let (rows, fr) = rls_rows(&ok, 3, false);
        assert!(rows.is_empty(), "every row touches floor 2: {rows:?}");
        assert_eq!(fr, vec![true; 3]);
        // channel 3 bad: row 1 (floors 1, 2) usable, storeys 1 and 2 updated from it
        let (rows, fr) = rls_rows(&[true, true, false, true], 3, false);
        assert_eq!((rows, fr), (vec![0], vec![false, false, true]));
        // ag bad freezes everything
        assert_eq!(kf_frozen(&[true, true, false], 2), vec![true, true]);
        assert!(rls_rows(&[true, true, false], 2, false).0.is_empty());
        // unknown input: any bad row freezes all
        assert!(rls_rows(&[true, true, false, true], 3, true).0.is_empty());
    }

    #[test]
    fn frozen_entries_keep_their_value_and_variance_and_p_stays_psd() {
        let mut p = DMatrix::from_row_slice(3, 3, &[4.0, 1.0, 0.5, 1.0, 3.0, 0.2, 0.5, 0.2, 2.0]);
        let p0 = DMatrix::from_row_slice(3, 3, &[5.0, 1.0, 0.6, 1.0, 4.0, 0.3, 0.6, 0.3, 9.0]);
        let mut x = [1.0, 2.0, 3.0];
        restore(&mut x, &mut p, &[2], &[0.0, 0.0, 7.0], &p0);
        assert_eq!(x, [1.0, 2.0, 7.0]);
        assert_eq!(p[(2, 2)], 9.0);
        assert_eq!((p[(0, 2)], p[(2, 1)]), (0.0, 0.0));
        assert!(p.symmetric_eigenvalues().iter().all(|e| *e >= 0.0));
    }
}
