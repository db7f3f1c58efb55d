//! Concentrated plasticity: a rigid-plastic rotational hinge with linear kinematic
//! hardening at each end of an elastic member, in series with the member, condensed
//! into the element's 2×2 bending relation.
//!
//! End moments `M = k_b (θ - θ_p)` with `k_b = (EI/L) [[4, 2], [2, 4]]`. Each hinge has
//! the back moment `α_a = H θ_p,a` and the yield condition `|M_a - α_a| ≤ M_y`.
//! A step is a backward-Euler return map: with the trial `M* = k_b (θ - θ_p,n)` and
//! `ξ_a = M*_a - α_a,n`, the active ends A (those with `|ξ_a| > M_y`) satisfy
//!
//! ```text
//! Σ_{b∈A} (s_a k_ab s_b + H δ_ab) Δλ_b = |ξ_a| - M_y,    Δθ_p,a = s_a Δλ_a,  Δλ_a ≥ 0,
//! ```
//!
//! `s_a = sign ξ_a`, solved exactly (1×1 or 2×2), the active set being refined until both
//! ends are consistent. The consistent tangent is
//! `k_t = k_b - k_b[:,A] (k_b[A,A] + H I)⁻¹ k_b[A,:]`.
//!
//! Hardening: `H = r/(1 - r) · 6EI/L`, so that a member in double curvature with both ends
//! yielding keeps the fraction `r` (the post-yield ratio) of its elastic stiffness 6EI/L.
//!
//! Damage measures at an end: curvature `φ = M/EI + θ_p/L_p` with the plastic hinge length
//! `L_p`, yield curvature `φ_y = M_y/EI`, ductility `|φ|/φ_y`. Plastic work
//! `W = Σ ½(M_n + M_{n+1}) Δθ_p` (trapezoid: it makes the element's work split exactly
//! into the change of elastic energy and W).

/// Constant hinge properties of an element (both ends alike).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct HingeProps {
    /// Elastic bending stiffness entries 4EI/L and 2EI/L.
    pub k_ii: f64,
    pub k_ij: f64,
    /// Yield moment M_y = F_y Z [N·m].
    pub my: f64,
    /// Kinematic hardening modulus H [N·m/rad].
    pub hardening: f64,
    /// Plastic hinge length L_p \[m\].
    pub length: f64,
    /// EI [N·m²].
    pub ei: f64,
    /// Yield curvature φ_y = M_y / EI \[1/m\] (kept: the ductility of every end is read at
    /// every step).
    pub phi_y: f64,
}

/// State of the two hinges after a (trial or committed) step.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub struct HingeTrial {
    pub moment: [f64; 2],
    pub theta_p: [f64; 2],
    /// Bit a set: end a is yielding (plastic loading) in this step.
    pub active: u8,
    pub tangent: [[f64; 2]; 2],
}

impl HingeProps {
    pub fn new(ei: f64, l: f64, my: f64, post_yield_ratio: f64, hinge_length: f64) -> Self {
        let r = post_yield_ratio;
        Self {
            k_ii: 4.0 * ei / l,
            k_ij: 2.0 * ei / l,
            my,
            hardening: r / (1.0 - r) * 6.0 * ei / l,
            length: hinge_length,
            ei,
            phi_y: my / ei,
        }
    }

    pub fn elastic_tangent(&self) -> [[f64; 2]; 2] {
        [[self.k_ii, self.k_ij], [self.k_ij, self.k_ii]]
    }

    /// Return map from the committed plastic rotations `theta_p` for the end rotations
    /// `theta` (relative to the chord).
    ///
    /// Inlined up to the elastic check (the common case, called for every element in every
    /// iteration); the plastic return map is a separate function.
    #[inline]
    pub fn trial(&self, theta: [f64; 2], theta_p: [f64; 2]) -> HingeTrial {
        let k = self.elastic_tangent();
        let h = self.hardening;
        let m_tr = [
            k[0][0] * (theta[0] - theta_p[0]) + k[0][1] * (theta[1] - theta_p[1]),
            k[1][0] * (theta[0] - theta_p[0]) + k[1][1] * (theta[1] - theta_p[1]),
        ];
        let xi = [m_tr[0] - h * theta_p[0], m_tr[1] - h * theta_p[1]];
        if xi[0].abs() <= self.my && xi[1].abs() <= self.my {
            // elastic at both ends (the common case): what the active-set loop of
            // `plastic_trial` returns for an empty set, without it
            return HingeTrial {
                moment: m_tr,
                theta_p,
                active: 0,
                tangent: k,
            };
        }
        self.plastic_trial(theta_p, m_tr, xi)
    }

    /// The return map of [`Self::trial`] when an end is over yield: the trial moments `m_tr`
    /// and the distances `xi = m_tr − H θ_p` from the back moments.
    #[inline(never)]
    fn plastic_trial(&self, theta_p: [f64; 2], m_tr: [f64; 2], xi: [f64; 2]) -> HingeTrial {
        let k = self.elastic_tangent();
        let h = self.hardening;
        let mut active: u8 = (0..2)
            .filter(|&a| xi[a].abs() > self.my)
            .fold(0, |m, a| m | (1 << a));
        let s = [xi[0].signum(), xi[1].signum()];
        let mut dl = [0.0; 2];
        for _ in 0..4 {
            dl = [0.0; 2];
            let f = [xi[0].abs() - self.my, xi[1].abs() - self.my];
            match active {
                0 => {}
                1 | 2 => {
                    let a = (active >> 1) as usize;
                    dl[a] = f[a] / (k[a][a] + h);
                }
                _ => {
                    let g = [
                        [k[0][0] + h, s[0] * s[1] * k[0][1]],
                        [s[0] * s[1] * k[1][0], k[1][1] + h],
                    ];
                    let det = g[0][0] * g[1][1] - g[0][1] * g[1][0];
                    dl[0] = (g[1][1] * f[0] - g[0][1] * f[1]) / det;
                    dl[1] = (g[0][0] * f[1] - g[1][0] * f[0]) / det;
                }
            }
            // Drop an end whose multiplier came out negative; add an end pushed over yield.
            let mut next = active;
            for (a, &dla) in dl.iter().enumerate() {
                if active & (1 << a) != 0 && dla < 0.0 {
                    next &= !(1 << a);
                }
            }
            if next == active {
                for a in 0..2 {
                    if active & (1 << a) == 0 {
                        let b = 1 - a;
                        let m = m_tr[a] - k[a][b] * s[b] * dl[b];
                        let x = m - h * theta_p[a];
                        if x.abs() > self.my * (1.0 + 1e-12) {
                            next |= 1 << a;
                        }
                    }
                }
            }
            if next == active {
                break;
            }
            active = next;
        }
        let dtp = [s[0] * dl[0], s[1] * dl[1]];
        let tp = [theta_p[0] + dtp[0], theta_p[1] + dtp[1]];
        let moment = [
            m_tr[0] - k[0][0] * dtp[0] - k[0][1] * dtp[1],
            m_tr[1] - k[1][0] * dtp[0] - k[1][1] * dtp[1],
        ];
        HingeTrial {
            moment,
            theta_p: tp,
            active,
            tangent: self.tangent(active),
        }
    }

    /// Consistent tangent for an active set.
    pub fn tangent(&self, active: u8) -> [[f64; 2]; 2] {
        let k = self.elastic_tangent();
        let h = self.hardening;
        match active {
            0 => k,
            1 | 2 => {
                let a = (active >> 1) as usize;
                let d = k[a][a] + h;
                let mut t = k;
                for (i, row) in t.iter_mut().enumerate() {
                    for (j, tij) in row.iter_mut().enumerate() {
                        *tij -= k[i][a] * k[a][j] / d;
                    }
                }
                t
            }
            _ => {
                // k - k (k + H I)^{-1} k = H k (k + H I)^{-1}, symmetric.
                let g = [[k[0][0] + h, k[0][1]], [k[1][0], k[1][1] + h]];
                let det = g[0][0] * g[1][1] - g[0][1] * g[1][0];
                let gi = [
                    [g[1][1] / det, -g[0][1] / det],
                    [-g[1][0] / det, g[0][0] / det],
                ];
                let mut t = [[0.0; 2]; 2];
                for (i, row) in t.iter_mut().enumerate() {
                    for (j, tij) in row.iter_mut().enumerate() {
                        *tij = h * (k[i][0] * gi[0][j] + k[i][1] * gi[1][j]);
                    }
                }
                t
            }
        }
    }

    /// Curvature ductility |φ|/φ_y at an end with moment `m` and plastic rotation `tp`,
    /// φ = M/EI + θ_p/L_p (φ_y kept: the same bits as dividing by M_y/EI each time).
    #[inline]
    pub fn ductility(&self, m: f64, tp: f64) -> f64 {
        (m / self.ei + tp / self.length).abs() / self.phi_y
    }

    /// [`HingeProps::ductility`] of both ends at once (one straight-line expression for the
    /// two ends, so that they share the vector divisions: the tracker reads every end at
    /// every step).
    #[inline]
    pub fn ductilities(&self, m: [f64; 2], tp: [f64; 2]) -> [f64; 2] {
        [0, 1].map(|a| self.ductility(m[a], tp[a]))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn props() -> HingeProps {
        HingeProps::new(2e8, 6.0, 1e6, 0.02, 0.4)
    }

    #[test]
    fn ductility_is_the_curvature_over_the_yield_curvature_bit_for_bit_at_every_end() {
        let p = props();
        let full = |m: f64, tp: f64| (m / p.ei + tp / p.length).abs() / (p.my / p.ei);
        for &m in &[0.0, -0.0, 3.7e5, -1.2e6, 1e-300, f64::MIN_POSITIVE] {
            for &tp in &[0.0, -0.0, 1e-4, -3e-3] {
                assert_eq!(
                    p.ductility(m, tp).to_bits(),
                    full(m, tp).to_bits(),
                    "{m} {tp}"
                );
            }
        }
        for (m, tp) in [([3.7e5, -1.2e6], [0.0, 1e-4]), ([-0.0, 2e5], [-3e-3, -0.0])] {
            let both = p.ductilities(m, tp);
            for a in 0..2 {
                assert_eq!(both[a].to_bits(), full(m[a], tp[a]).to_bits());
            }
        }
        assert!(p.ductility(f64::NAN, 0.0).is_nan());
        assert_eq!(p.ductility(p.my, 0.0), 1.0);
    }

    #[test]
    fn double_curvature_keeps_the_post_yield_ratio() {
        let p = props();
        let ky = 6.0 * 2e8 / 6.0;
        let th_y = p.my / ky;
        let t1 = p.trial([2.0 * th_y, 2.0 * th_y], [0.0; 2]);
        let t2 = p.trial([3.0 * th_y, 3.0 * th_y], [0.0; 2]);
        assert_eq!(t1.active, 3);
        let slope = (t2.moment[0] - t1.moment[0]) / th_y;
        assert!((slope / ky - 0.02).abs() < 1e-9, "{}", slope / ky);
        assert!((t1.moment[0] / (p.my * 1.02) - 1.0).abs() < 1e-9);
    }

    #[test]
    fn tangent_matches_finite_differences() {
        let p = props();
        for (th, tp) in [
            ([0.02, -0.001], [0.0, 0.0]),
            ([0.02, 0.018], [0.001, 0.0]),
            ([-0.03, 0.01], [-0.002, 0.001]),
        ] {
            let t = p.trial(th, tp);
            for j in 0..2 {
                let mut th2 = th;
                th2[j] += 1e-9;
                let t2 = p.trial(th2, tp);
                for i in 0..2 {
                    let fd = (t2.moment[i] - t.moment[i]) / 1e-9;
                    let scale = p.k_ii;
                    assert!(
                        (fd - t.tangent[i][j]).abs() < 1e-5 * scale,
                        "{i}{j} {fd} {}",
                        t.tangent[i][j]
                    );
                }
            }
            for a in 0..2 {
                let x = t.moment[a] - p.hardening * t.theta_p[a];
                assert!(x.abs() <= p.my * (1.0 + 1e-9));
            }
        }
    }
}
