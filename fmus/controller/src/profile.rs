//! Per-floor / per-storey multipliers of the LQG weights ([`crate::Weights::accel_profile`],
//! [`crate::Weights::drift_profile`]) as text: `flat`, or segments `A-BxF` joined by `/`.
//!
//! ```text
//! flat            every floor (storey) 1
//! 1-3x4/20x0.5    floors 1…3 times 4, floor 20 times 0.5, the others 1
//! ```
//!
//! A later segment overrides an earlier one on the floors they share; a factor is finite
//! and ≥ 0.

use crate::design_model::N;

/// The multipliers of floors (storeys) 1…20 (index i − 1) described by `s` (module docs).
pub fn parse_profile(s: &str) -> Result<[f64; N], String> {
    let mut values = [1.0; N];
    if s.trim() == "flat" {
        return Ok(values);
    }
    for seg in s.split('/') {
        let err = || format!("profile {s:?}: segment {seg:?} is not A-BxF or AxF (floors 1…20)");
        let (range, f) = seg.split_once('x').ok_or_else(err)?;
        let f: f64 = f.trim().parse().map_err(|_| err())?;
        let (a, b) = match range.split_once('-') {
            Some((a, b)) => (a, b),
            None => (range, range),
        };
        let a: usize = a.trim().parse().map_err(|_| err())?;
        let b: usize = b.trim().parse().map_err(|_| err())?;
        if !(1 <= a && a <= b && b <= N && f.is_finite() && f >= 0.0) {
            return Err(err());
        }
        for v in &mut values[a - 1..b] {
            *v = f;
        }
    }
    Ok(values)
}

/// The text of `values` in the form [`parse_profile`] reads (`flat` when all are 1; runs of
/// equal factors other than 1 as `A-BxF`).
pub fn profile_text(values: &[f64; N]) -> String {
    let mut segs = Vec::new();
    let mut i = 0;
    while i < N {
        let f = values[i];
        let mut j = i;
        while j + 1 < N && values[j + 1].to_bits() == f.to_bits() {
            j += 1;
        }
        if f != 1.0 {
            segs.push(if i == j {
                format!("{}x{f}", i + 1)
            } else {
                format!("{}-{}x{f}", i + 1, j + 1)
            });
        }
        i = j + 1;
    }
    if segs.is_empty() {
        "flat".into()
    } else {
        segs.join("/")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn segments_set_their_floors_and_leave_the_others_at_1() {
        assert_eq!(parse_profile("flat").unwrap(), [1.0; N]);
        let p = parse_profile("1-3x4/20x0.5").unwrap();
        for (i, v) in p.iter().enumerate() {
            let want = match i + 1 {
                1..=3 => 4.0,
                20 => 0.5,
                _ => 1.0,
            };
            assert_eq!(*v, want, "floor {}", i + 1);
        }
        // a later segment overrides an earlier one on the floors they share
        let q = parse_profile("1-10x2/5-6x0").unwrap();
        assert_eq!(&q[..7], &[2.0, 2.0, 2.0, 2.0, 0.0, 0.0, 2.0]);
    }

    #[test]
    fn malformed_profiles_are_refused() {
        for s in [
            "", "1-3", "0-3x2", "3-1x2", "1-21x2", "1-3x-1", "1-3xnan", "axb", "1-3x2/",
        ] {
            assert!(parse_profile(s).is_err(), "accepted {s:?}");
        }
    }

    #[test]
    fn the_text_reads_back_to_the_same_profile() {
        for s in [
            "flat",
            "1-3x4",
            "1-3x4/20x0.5",
            "1-10x2/5-6x0",
            "2x0.25/4-5x3",
        ] {
            let p = parse_profile(s).unwrap();
            assert_eq!(parse_profile(&profile_text(&p)).unwrap(), p, "{s}");
        }
        assert_eq!(profile_text(&[1.0; N]), "flat");
        assert_eq!(
            profile_text(&parse_profile("1-3x4/20x0.5").unwrap()),
            "1-3x4/20x0.5"
        );
    }
}
