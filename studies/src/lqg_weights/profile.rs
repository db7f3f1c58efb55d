//! Per-floor / per-storey weight multipliers of the LQG design
//! ([`controller::Weights::accel_profile`], [`controller::Weights::drift_profile`]) as the
//! study's command line gives them: `flat`, or segments `A-BxF` joined by `/`.

use controller::profile::parse_profile;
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
    /// F, the others 1; `A` alone for one floor): `1-3x4/20x0.5` ([`parse_profile`]).
    pub fn parse(s: &str) -> Result<Self, String> {
        Ok(Self {
            name: s.to_string(),
            values: parse_profile(s)?,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_name_is_the_text_and_the_values_its_profile() {
        let p = Profile::parse("1-3x4/20x0.5").unwrap();
        assert_eq!(p.name, "1-3x4/20x0.5");
        assert_eq!(p.values[0], 4.0);
        assert_eq!(p.values[3], 1.0);
        assert_eq!(p.values[19], 0.5);
        assert!(Profile::parse("1-21x2").is_err());
    }
}
