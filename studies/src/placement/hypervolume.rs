//! The hypervolume of a front in (J1, J2, J3): the convergence measure of a campaign
//! (`hypervolume.csv`).
//!
//! ```text
//! HV(P, r) = λ( ∪_{p ∈ P} [p₁, r₁] × [p₂, r₂] × [p₃, r₃] )
//! ```
//!
//! the volume dominated by the points P and bounded by the reference point r; a point not
//! below r in every objective adds nothing. Computed exactly by slicing along J3: with
//! z₁ < … < z_m the distinct J3 values of the points inside the box and z_{m+1} = r₃,
//! `HV = Σ_k A(P_k) (z_{k+1} − z_k)`, P_k the points with J3 ≤ z_k and A the dominated area
//! in (J1, J2), a sweep in J1 (O(m · n log n), exact to round-off).
//!
//! **The campaign's reference point** is the nadir of the union of every generation's first
//! front (the largest J1, J2, J3 over them) moved out by 10 % of the union's range per
//! objective (by 10 % of the value's magnitude where the range is 0), so every front point
//! counts and the value is comparable across the generations of one campaign (not across
//! campaigns).

/// Hypervolume of `points` up to `r` (module docs).
pub fn hypervolume(points: &[[f64; 3]], r: [f64; 3]) -> f64 {
    let inside: Vec<[f64; 3]> = points
        .iter()
        .copied()
        .filter(|p| (0..3).all(|k| p[k] < r[k]))
        .collect();
    let mut zs: Vec<f64> = inside.iter().map(|p| p[2]).collect();
    zs.sort_by(f64::total_cmp);
    zs.dedup();
    let mut hv = 0.0;
    for (k, &z) in zs.iter().enumerate() {
        let next = zs.get(k + 1).copied().unwrap_or(r[2]);
        let slice: Vec<[f64; 2]> = inside
            .iter()
            .filter(|p| p[2] <= z)
            .map(|p| [p[0], p[1]])
            .collect();
        hv += area(slice, [r[0], r[1]]) * (next - z);
    }
    hv
}

/// The area dominated by `points` in two objectives up to `r` (all points inside).
fn area(mut points: Vec<[f64; 2]>, r: [f64; 2]) -> f64 {
    points.sort_by(|a, b| a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1])));
    let (mut a, mut best) = (0.0, r[1]);
    for p in points {
        if p[1] < best {
            a += (r[0] - p[0]) * (best - p[1]);
            best = p[1];
        }
    }
    a
}

/// The campaign's reference point for `fronts`, every generation's first front (module
/// docs); None without any point.
pub fn reference_point(fronts: &[Vec<[f64; 3]>]) -> Option<[f64; 3]> {
    let all: Vec<&[f64; 3]> = fronts.iter().flatten().collect();
    if all.is_empty() {
        return None;
    }
    let mut r = [0.0; 3];
    for (k, rk) in r.iter_mut().enumerate() {
        let hi = all.iter().map(|p| p[k]).fold(f64::NEG_INFINITY, f64::max);
        let lo = all.iter().map(|p| p[k]).fold(f64::INFINITY, f64::min);
        let span = if hi > lo {
            hi - lo
        } else {
            hi.abs().max(1e-12)
        };
        *rk = hi + 0.1 * span;
    }
    Some(r)
}

/// The campaign's reference point and the hypervolume of every front up to it (None without
/// any front point).
pub fn series(fronts: &[Vec<[f64; 3]>]) -> Option<([f64; 3], Vec<f64>)> {
    let r = reference_point(fronts)?;
    Some((r, fronts.iter().map(|f| hypervolume(f, r)).collect()))
}

/// `hypervolume.csv` of `series` over `fronts`: generation, front size, hypervolume, its
/// relative change against the previous generation; the reference point in a header
/// comment line.
pub fn table(fronts: &[Vec<[f64; 3]>], series: Option<&([f64; 3], Vec<f64>)>) -> String {
    let header = "generation,front_points,hypervolume,relative_change\n";
    let Some((r, hvs)) = series else {
        return header.into();
    };
    let mut s = format!(
        "# reference point (J1, J2, J3) = ({}, {}, {}): the nadir of all first fronts moved out by 10 % of their range\n{header}",
        r[0], r[1], r[2]
    );
    for (g, (f, hv)) in fronts.iter().zip(hvs).enumerate() {
        let change = match g.checked_sub(1).map(|p| hvs[p]) {
            Some(p) if p > 0.0 => format!("{}", hv / p - 1.0),
            _ => String::new(),
        };
        s += &format!("{g},{},{hv},{change}\n", f.len());
    }
    s
}

/// The relative change of the hypervolumes `hvs` over their last `n` generations (None with
/// fewer than n + 1 generations or a zero start).
pub fn change_over_last(hvs: &[f64], n: usize) -> Option<f64> {
    let a = *hvs.len().checked_sub(n + 1).and_then(|i| hvs.get(i))?;
    let b = *hvs.last()?;
    (a > 0.0).then(|| b / a - 1.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Inclusion–exclusion over every non-empty subset: an independent closed form.
    fn by_inclusion_exclusion(p: &[[f64; 3]], r: [f64; 3]) -> f64 {
        let n = p.len();
        let mut hv = 0.0;
        for mask in 1u32..(1 << n) {
            let mut corner = [f64::NEG_INFINITY; 3];
            for (i, q) in p.iter().enumerate() {
                if mask & (1 << i) != 0 {
                    for k in 0..3 {
                        corner[k] = corner[k].max(q[k]);
                    }
                }
            }
            let vol: f64 = (0..3).map(|k| (r[k] - corner[k]).max(0.0)).product();
            let sign = if mask.count_ones() % 2 == 1 {
                1.0
            } else {
                -1.0
            };
            hv += sign * vol;
        }
        hv
    }

    #[test]
    fn one_and_two_boxes() {
        let r = [1.0, 1.0, 1.0];
        assert!((hypervolume(&[[0.5, 0.25, 0.0]], r) - 0.5 * 0.75).abs() < 1e-15);
        let two = [[0.0, 0.5, 0.0], [0.5, 0.0, 0.0]];
        assert!((hypervolume(&two, r) - 0.75).abs() < 1e-15);
        // a dominated point and a point outside the box add nothing
        let more = [
            [0.0, 0.5, 0.0],
            [0.5, 0.0, 0.0],
            [0.6, 0.6, 0.5],
            [0.1, 0.1, 1.2],
        ];
        assert!((hypervolume(&more, r) - 0.75).abs() < 1e-15);
        assert_eq!(hypervolume(&[], r), 0.0);
    }

    #[test]
    fn matches_inclusion_exclusion_on_random_fronts() {
        let mut st: u64 = 0x2545_f491_4f6c_dd1d;
        let mut u = || {
            st ^= st << 13;
            st ^= st >> 7;
            st ^= st << 17;
            (st >> 11) as f64 / (1u64 << 53) as f64
        };
        for n in 1..=9 {
            let p: Vec<[f64; 3]> = (0..n).map(|_| [u(), u(), u()]).collect();
            let r = [1.05, 1.1, 1.2];
            let (a, b) = (hypervolume(&p, r), by_inclusion_exclusion(&p, r));
            assert!((a - b).abs() < 1e-12, "n = {n}: {a} vs {b}");
        }
    }

    #[test]
    fn the_table_grows_with_a_better_front_and_names_its_reference() {
        let fronts = vec![
            vec![[0.9, 1.0, 1.1]],
            vec![[0.9, 1.0, 1.1], [0.95, 0.9, 1.05]],
            vec![[0.85, 1.0, 1.1], [0.95, 0.9, 1.05]],
        ];
        let r = reference_point(&fronts).unwrap();
        // nadir (0.95, 1.0, 1.1) + 10 % of the ranges (0.1, 0.1, 0.05)
        for (x, y) in r.iter().zip([0.96, 1.01, 1.105]) {
            assert!((x - y).abs() < 1e-12, "{r:?}");
        }
        let sr = series(&fronts).unwrap();
        let t = table(&fronts, Some(&sr));
        let hv: Vec<f64> = t
            .lines()
            .skip(2)
            .map(|l| l.split(',').nth(2).unwrap().parse().unwrap())
            .collect();
        assert!(hv[0] > 0.0 && hv[1] > hv[0] && hv[2] > hv[1], "{hv:?}");
        assert!(t.starts_with("# reference point"));
        let c = change_over_last(&sr.1, 2).unwrap();
        assert!((c - (hv[2] / hv[0] - 1.0)).abs() < 1e-12);
    }
}
