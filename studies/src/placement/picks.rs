//! The picks of a final front: minimum J1, minimum J2, minimum J3, and the trade-off point.
//!
//! Trade-off rule: each objective is scaled over the front to [0, 1],
//! Ĵₖ = (Jₖ − min Jₖ) / (max Jₖ − min Jₖ) (0 when the front has one value), and the pick is
//! the layout closest to the utopia point (0, 0, 0) in that space (Euclidean distance).
//! Ties go to the smaller total, then to the smaller layout text, so the pick is unique.

use super::chromosome::{key, Layout};

/// Which pick.
pub const NAMES: [&str; 4] = ["trade-off", "min-J1", "min-J2", "min-J3"];

/// The four picks of `front` (failed layouts excluded), in the order of [`NAMES`]; None for
/// an empty front.
pub fn picks(front: &[(Layout, [f64; 3])]) -> Option<[(Layout, [f64; 3]); 4]> {
    let ok: Vec<&(Layout, [f64; 3])> = front
        .iter()
        .filter(|(_, f)| f.iter().all(|v| *v < super::evaluate::PENALTY))
        .collect();
    if ok.is_empty() {
        return None;
    }
    let lo: Vec<f64> = (0..3)
        .map(|k| ok.iter().map(|p| p.1[k]).fold(f64::INFINITY, f64::min))
        .collect();
    let hi: Vec<f64> = (0..3)
        .map(|k| ok.iter().map(|p| p.1[k]).fold(f64::NEG_INFINITY, f64::max))
        .collect();
    let dist = |f: &[f64; 3]| -> f64 {
        (0..3)
            .map(|k| {
                let s = if hi[k] > lo[k] {
                    (f[k] - lo[k]) / (hi[k] - lo[k])
                } else {
                    0.0
                };
                s * s
            })
            .sum::<f64>()
            .sqrt()
    };
    let best = |score: &dyn Fn(&[f64; 3]) -> f64| -> (Layout, [f64; 3]) {
        let mut v = ok.clone();
        v.sort_by(|a, b| {
            score(&a.1)
                .total_cmp(&score(&b.1))
                .then((a.1[0] + a.1[1] + a.1[2]).total_cmp(&(b.1[0] + b.1[1] + b.1[2])))
                .then(key(&a.0).cmp(&key(&b.0)))
        });
        *v[0]
    };
    Some([
        best(&dist),
        best(&|f| f[0]),
        best(&|f| f[1]),
        best(&|f| f[2]),
    ])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn trade_off_is_closest_to_utopia_in_scaled_space() {
        let l = |k: usize| {
            let mut x: Layout = [0; 20];
            x[k] = 1;
            x
        };
        // scaled: A (0, 1, 0.5), B (1, 0, 1), C (0.5, 0.5, 0) -> C is at 0.707, A at 1.118
        let front = vec![
            (l(0), [0.90, 1.00, 1.05]),
            (l(1), [1.00, 0.80, 1.10]),
            (l(2), [0.95, 0.90, 1.00]),
        ];
        let p = picks(&front).unwrap();
        assert_eq!(p[0].0, l(2));
        assert_eq!(p[1].0, l(0));
        assert_eq!(p[2].0, l(1));
        assert_eq!(p[3].0, l(2));
        assert!(picks(&[(l(0), [1e3; 3])]).is_none());
    }
}
