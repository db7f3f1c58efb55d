//! The Newton residual `r = p − M a − C v − f` (`p` the step's total load, `M` diagonal, `f`
//! the internal forces with K_G u), its max norm `‖r‖∞` and the convergence scale
//! `max(‖p‖∞, ‖M a‖∞, ‖f‖∞, 1)`.
//!
//! Each entry is `((p_i − m_i a_i) − (Cv)_i) − f_i`, in this order. The maxima are exact in
//! any order, so they are taken over four lanes (`x > m`, which skips a NaN); a NaN residual
//! is flagged separately (and then reported as the norm). The loops run over fixed chunks
//! of four entries without bounds checks, which lets them vectorise.

/// `r` and (`‖r‖∞` or NaN, scale), all slices of the same length.
pub(super) fn residual(
    r: &mut [f64],
    p: &[f64],
    m: &[f64],
    a: &[f64],
    cv: &[f64],
    f: &[f64],
) -> (f64, f64) {
    let n = r.len();
    let (p, m, a, cv, f) = (&p[..n], &m[..n], &a[..n], &cv[..n], &f[..n]);
    let mut rmax4 = [0.0f64; 4];
    let mut scale4 = [1.0f64; 4];
    let mut nan4 = [false; 4];
    let mut lane = |l: usize, r: &mut f64, p: f64, m: f64, a: f64, cv: f64, f: f64| {
        let ma = m * a;
        let rl = p - ma - cv - f;
        *r = rl;
        nan4[l] |= rl.is_nan();
        let x = rl.abs();
        rmax4[l] = if x > rmax4[l] { x } else { rmax4[l] };
        let y = p.abs();
        let y = if ma.abs() > y { ma.abs() } else { y };
        let y = if f.abs() > y { f.abs() } else { y };
        scale4[l] = if y > scale4[l] { y } else { scale4[l] };
    };
    let k = n - n % 4;
    for ((((r, p), (m, a)), cv), f) in r[..k]
        .chunks_exact_mut(4)
        .zip(p[..k].chunks_exact(4))
        .zip(m[..k].chunks_exact(4).zip(a[..k].chunks_exact(4)))
        .zip(cv[..k].chunks_exact(4))
        .zip(f[..k].chunks_exact(4))
    {
        for l in 0..4 {
            lane(l, &mut r[l], p[l], m[l], a[l], cv[l], f[l]);
        }
    }
    for i in k..n {
        lane(i - k, &mut r[i], p[i], m[i], a[i], cv[i], f[i]);
    }
    let rmax = if nan4.iter().any(|&b| b) {
        f64::NAN
    } else {
        rmax4.iter().fold(0.0f64, |m, &x| m.max(x))
    };
    (rmax, scale4.iter().fold(1.0f64, |m, &x| m.max(x)))
}

#[cfg(test)]
mod tests {
    use super::residual;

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
            let (rmax, scale) = residual(&mut r, &p, &m, &a, &cv, &f);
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
                assert!(residual(&mut r, &p, &m, &a, &cv, &f2).0.is_nan());
            }
        }
    }
}
