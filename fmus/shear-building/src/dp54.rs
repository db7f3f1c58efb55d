//! Adaptive Dormand–Prince 5(4) integration of `ẏ = f(τ, y)` over one interval.
//!
//! The fifth-order solution is propagated (local extrapolation); the embedded fourth-order
//! one gives the error estimate `e = h Σ (b_i − b̂_i) k_i`. A step is accepted when
//! `‖e‖ = max_i |e_i| / s_i ≤ 1` with the scale
//! `s_i = rtol · max(|y_i|, |y_i,new|, peak_i) + atol_i`, where `peak_i` is the largest `|y_i|` seen so far (so quantities near zero are
//! controlled relative to their own peak, not to zero) and `atol_i` a tiny floor. The next
//! step is `h · clamp(0.9 ‖e‖^{-1/5}, 0.2, 5)`, never more than `h_max`. The last accepted
//! step size is kept between calls so that the integrator does not restart from scratch at
//! every communication point. Everything is deterministic: the same sequence of calls gives
//! bit-identical results.

/// Butcher tableau of Dormand & Prince (1980).
const C: [f64; 7] = [0.0, 0.2, 0.3, 0.8, 8.0 / 9.0, 1.0, 1.0];
const A: [[f64; 6]; 7] = [
    [0.0; 6],
    [0.2, 0.0, 0.0, 0.0, 0.0, 0.0],
    [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0],
    [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0],
    [
        19372.0 / 6561.0,
        -25360.0 / 2187.0,
        64448.0 / 6561.0,
        -212.0 / 729.0,
        0.0,
        0.0,
    ],
    [
        9017.0 / 3168.0,
        -355.0 / 33.0,
        46732.0 / 5247.0,
        49.0 / 176.0,
        -5103.0 / 18656.0,
        0.0,
    ],
    [
        35.0 / 384.0,
        0.0,
        500.0 / 1113.0,
        125.0 / 192.0,
        -2187.0 / 6784.0,
        11.0 / 84.0,
    ],
];
/// 5th-order weights (= last row of A: FSAL).
#[cfg_attr(not(test), allow(dead_code))]
const B: [f64; 7] = [
    35.0 / 384.0,
    0.0,
    500.0 / 1113.0,
    125.0 / 192.0,
    -2187.0 / 6784.0,
    11.0 / 84.0,
    0.0,
];
/// b − b̂ (5th minus embedded 4th order weights).
const E: [f64; 7] = [
    71.0 / 57600.0,
    0.0,
    -71.0 / 16695.0,
    71.0 / 1920.0,
    -17253.0 / 339200.0,
    22.0 / 525.0,
    -1.0 / 40.0,
];

/// Workspace and step-size memory of the integrator.
#[derive(Debug, Clone)]
pub struct Dp54 {
    k: [Vec<f64>; 7],
    stage: Vec<f64>,
    y_new: Vec<f64>,
    peak: Vec<f64>,
    /// Suggested next step (0 = not yet known).
    h_next: f64,
    /// Accepted and rejected sub-steps so far (diagnostics).
    pub accepted: u64,
    pub rejected: u64,
}

impl Dp54 {
    pub fn new(n: usize) -> Self {
        Self {
            k: std::array::from_fn(|_| vec![0.0; n]),
            stage: vec![0.0; n],
            y_new: vec![0.0; n],
            peak: vec![0.0; n],
            h_next: 0.0,
            accepted: 0,
            rejected: 0,
        }
    }

    /// Integrate `y` from `t0` to `t1` in place. `f(τ, y, dy)` writes the derivative;
    /// `end` is passed so the right-hand side can tell the interval's end point (for
    /// one-sided evaluation of schedules at breakpoints). Returns an error message if the
    /// step size underflows or the state stops being finite.
    #[allow(clippy::too_many_arguments)]
    pub fn integrate<F>(
        &mut self,
        y: &mut [f64],
        t0: f64,
        t1: f64,
        rtol: f64,
        atol: &[f64],
        h_max: f64,
        mut f: F,
    ) -> Result<(), String>
    where
        F: FnMut(f64, &[f64], &mut [f64]),
    {
        let n = y.len();
        let span = t1 - t0;
        if span <= 0.0 {
            return Ok(());
        }
        for (p, v) in self.peak.iter_mut().zip(y.iter()) {
            *p = p.max(v.abs());
        }
        let mut t = t0;
        let mut h = if self.h_next > 0.0 {
            self.h_next
        } else {
            (0.01 * h_max).min(span)
        };
        h = h.min(h_max);
        f(t, y, &mut self.k[0]);
        let mut guard = 0u64;
        while t < t1 {
            guard += 1;
            if guard > 50_000_000 {
                return Err("too many sub-steps".into());
            }
            let last = t + h >= t1 - 1e-12 * span.max(1.0);
            let hh = if last { t1 - t } else { h };
            for s in 1..7 {
                for i in 0..n {
                    let mut acc = 0.0;
                    for (j, a) in A[s][..s].iter().enumerate() {
                        acc += a * self.k[j][i];
                    }
                    self.stage[i] = y[i] + hh * acc;
                }
                let tau = if s >= 5 && last { t1 } else { t + C[s] * hh };
                f(tau, &self.stage, &mut self.k[s]);
            }
            // Stage 6 is the 5th-order solution (FSAL): y_new = stage after s = 6.
            self.y_new.copy_from_slice(&self.stage);
            let mut err: f64 = 0.0;
            for i in 0..n {
                let mut e = 0.0;
                for (s, w) in E.iter().enumerate() {
                    e += w * self.k[s][i];
                }
                e *= hh;
                let sc = rtol * y[i].abs().max(self.y_new[i].abs()).max(self.peak[i]) + atol[i];
                err = err.max(e.abs() / sc);
            }
            if !err.is_finite() {
                return Err("state is not finite".into());
            }
            if err <= 1.0 {
                t = if last { t1 } else { t + hh };
                y.copy_from_slice(&self.y_new);
                for (p, v) in self.peak.iter_mut().zip(y.iter()) {
                    *p = p.max(v.abs());
                }
                let (k0, rest) = self.k.split_at_mut(1);
                k0[0].copy_from_slice(&rest[5]);
                self.accepted += 1;
                let fac = if err == 0.0 {
                    5.0
                } else {
                    (0.9 * err.powf(-0.2)).clamp(0.2, 5.0)
                };
                // Keep the full-step suggestion when the last piece was a short remainder.
                let base = if last { h.max(hh) } else { hh };
                h = (base * fac).min(h_max);
            } else {
                self.rejected += 1;
                h = hh * (0.9 * err.powf(-0.2)).clamp(0.1, 1.0);
                if h < 1e-14 * span.max(1e-300) || h < 1e-300 {
                    return Err("step size underflow".into());
                }
            }
        }
        self.h_next = h;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn weights_are_consistent() {
        let sb: f64 = B.iter().sum();
        assert!((sb - 1.0).abs() < 1e-15);
        let se: f64 = E.iter().sum();
        assert!(se.abs() < 1e-15);
        for (s, row) in A.iter().enumerate() {
            let rs: f64 = row.iter().sum();
            assert!((rs - C[s]).abs() < 1e-14, "row {s}");
        }
        for (a, b) in A[6].iter().zip(B.iter()) {
            assert_eq!(a, b);
        }
    }

    #[test]
    fn exponential_and_oscillator_to_tolerance() {
        let mut dp = Dp54::new(2);
        let mut y = [1.0, 0.0];
        dp.integrate(&mut y, 0.0, 10.0, 1e-10, &[1e-14; 2], 1.0, |_, y, d| {
            d[0] = y[1];
            d[1] = -4.0 * y[0];
        })
        .unwrap();
        assert!((y[0] - (20.0f64).cos()).abs() < 1e-8, "{}", y[0]);
        assert!((y[1] + 2.0 * (20.0f64).sin()).abs() < 2e-8);
    }
}
