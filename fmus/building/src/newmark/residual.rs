//! The Newton residual `r = p − M a − C v − f` (`p` the step's total load, `M` diagonal, `f`
//! the internal forces with K_G u), its max norm `‖r‖∞` and the convergence scale
//! `max(‖p‖∞, ‖M a‖∞, ‖f‖∞, 1)`.
//!
//! Each entry is `((p_i − m_i a_i) − (Cv)_i) − f_i`, in this order. The maxima are exact in
//! any order, so they are taken over four lanes (`x > m`, which skips a NaN), and `‖p‖∞` once
//! per step; a NaN residual is flagged separately (`Σ r_i · 0` is NaN exactly when some r_i
//! is NaN or infinite) and then reported as the norm. The loops run over fixed chunks
//! of four entries without bounds checks, which lets them vectorise.

/// `max(‖p‖∞, 1)`, the part of the scale that is constant over a step.
pub(super) fn load_scale(p: &[f64]) -> f64 {
    let mut m4 = [1.0f64; 4];
    let k = p.len() - p.len() % 4;
    for c in p[..k].chunks_exact(4) {
        for l in 0..4 {
            let y = c[l].abs();
            m4[l] = if y > m4[l] { y } else { m4[l] };
        }
    }
    for (l, y) in p[k..].iter().enumerate() {
        let y = y.abs();
        m4[l] = if y > m4[l] { y } else { m4[l] };
    }
    m4.iter().fold(1.0f64, |m, &x| m.max(x))
}

/// `r` and (`‖r‖∞` or NaN, scale), all slices of the same length; `p_scale` is
/// [`load_scale`] of `p`.
pub(super) fn residual(
    r: &mut [f64],
    p: &[f64],
    p_scale: f64,
    m: &[f64],
    a: &[f64],
    cv: &[f64],
    f: &[f64],
) -> (f64, f64) {
    let n = r.len();
    let (p, m, a, cv, f) = (&p[..n], &m[..n], &a[..n], &cv[..n], &f[..n]);
    let mut rmax4 = [0.0f64; 4];
    let mut scale4 = [p_scale; 4];
    // Σ r_i · 0 per lane: ±0 unless some r_i is NaN or infinite (exact in any order)
    let mut nan4 = [0.0f64; 4];
    let k = n - n % 4;
    for ((((r, p), (m, a)), cv), f) in r[..k]
        .chunks_exact_mut(4)
        .zip(p[..k].chunks_exact(4))
        .zip(m[..k].chunks_exact(4).zip(a[..k].chunks_exact(4)))
        .zip(cv[..k].chunks_exact(4))
        .zip(f[..k].chunks_exact(4))
    {
        for l in 0..4 {
            let ma = m[l] * a[l];
            let rl = p[l] - ma - cv[l] - f[l];
            r[l] = rl;
            nan4[l] += rl * 0.0;
            let x = rl.abs();
            rmax4[l] = if x > rmax4[l] { x } else { rmax4[l] };
            let y = if ma.abs() > f[l].abs() {
                ma.abs()
            } else {
                f[l].abs()
            };
            scale4[l] = if y > scale4[l] { y } else { scale4[l] };
        }
    }
    for i in k..n {
        let l = i - k;
        let ma = m[i] * a[i];
        let rl = p[i] - ma - cv[i] - f[i];
        r[i] = rl;
        nan4[l] += rl * 0.0;
        let x = rl.abs();
        rmax4[l] = if x > rmax4[l] { x } else { rmax4[l] };
        let y = if ma.abs() > f[i].abs() {
            ma.abs()
        } else {
            f[i].abs()
        };
        scale4[l] = if y > scale4[l] { y } else { scale4[l] };
    }
    let rmax = if nan4.iter().any(|x| x.is_nan()) {
        f64::NAN
    } else {
        rmax4.iter().fold(0.0f64, |m, &x| m.max(x))
    };
    (rmax, scale4.iter().fold(p_scale, |m, &x| m.max(x)))
}

#[cfg(test)]
mod tests {
    use super::{load_scale, residual};

    /// Against the plain definitions (a sequential max over all entries), for lengths with
    /// and without a remainder, and a NaN anywhere is reported.
    #[test]
    fn residual_and_norms_match_the_definitions() {
        for n in [1usize, 3, 4, 7, 291] {
            let v = |s: f64| {
                (0..n)
                    .map(|i| s * ((i as f64 * 0.37 + s).sin()))
                    .collect::<Vec<_>>()
            };
            let (p, m, a, cv, f) = (v(3.0), v(2.0), v(5.0), v(0.7), v(4.0));
            let mut r = vec![0.0; n];
            let (rmax, scale) = residual(&mut r, &p, load_scale(&p), &m, &a, &cv, &f);
            let mut want_r = 0.0f64;
            let mut want_s = 1.0f64;
            for i in 0..n {
                let want = p[i] - m[i] * a[i] - cv[i] - f[i];
                assert_eq!(r[i].to_bits(), want.to_bits());
                want_r = want_r.max(want.abs());
                want_s = want_s
                    .max(p[i].abs())
                    .max((m[i] * a[i]).abs())
                    .max(f[i].abs());
            }
            assert_eq!((rmax, scale), (want_r, want_s), "n = {n}");
            for bad in [0, n / 2, n - 1] {
                let mut f2 = f.clone();
                f2[bad] = f64::NAN;
                assert!(residual(&mut r, &p, 1.0, &m, &a, &cv, &f2).0.is_nan());
                // an infinite residual is not finite either way
                f2[bad] = f64::INFINITY;
                assert!(!residual(&mut r, &p, 1.0, &m, &a, &cv, &f2).0.is_finite());
            }
        }
    }
}
