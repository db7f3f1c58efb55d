//! Per-floor / per-storey weight multipliers of the LQG design
//! ([`controller::Weights::accel_profile`], [`controller::Weights::drift_profile`]) as the
//! study's command line gives them: `flat`, or segments `A-BxF` joined by `/`.

use controller::N;

/// A named per-floor (or per-storey) weight multiplier.
#[derive(Debug, Clone, PartialEq)]
pub struct Profile {
    /// Name in the tables (`flat` or the segments as given).
    pub name: String,
    /// Multiplier of floor / storey i (index i − 1).
    pub values: [f64; N],
}

impl Profile {
    /// `flat` (all 1) or segments `A-BxF` joined by `/` (floors or storeys A…B get the factor
    /// F, the others 1; `A` alone for one floor): `1-3x4/20x0.5`.
    pub fn parse(s: &str) -> Result<Self, String> {
        let mut values = [1.0; N];
        if s != "flat" {
            for seg in s.split('/') {
                let err =
                    || format!("profile {s:?}: segment {seg:?} is not A-BxF or AxF (floors 1…20)");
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
        }
        Ok(Self {
            name: s.to_string(),
            values,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn segments_set_their_floors_and_leave_the_others_at_1() {
        assert_eq!(Profile::parse("flat").unwrap().values, [1.0; N]);
        let p = Profile::parse("1-3x4/20x0.5").unwrap();
        assert_eq!(p.name, "1-3x4/20x0.5");
        for (i, v) in p.values.iter().enumerate() {
            let want = match i + 1 {
                1..=3 => 4.0,
                20 => 0.5,
                _ => 1.0,
            };
            assert_eq!(*v, want, "floor {}", i + 1);
        }
        // a later segment overrides an earlier one on the floors they share
        let q = Profile::parse("1-10x2/5-6x0").unwrap();
        assert_eq!(&q.values[..7], &[2.0, 2.0, 2.0, 2.0, 0.0, 0.0, 2.0]);
    }

    #[test]
    fn malformed_profiles_are_refused() {
        for s in [
            "", "1-3", "0-3x2", "3-1x2", "1-21x2", "1-3x-1", "1-3xnan", "axb", "1-3x2/",
        ] {
            assert!(Profile::parse(s).is_err(), "accepted {s:?}");
        }
    }
}
