//! Section properties from the nominal dimensions of the reference sheet.
//!
//! Wide flange (depth d, flange width b_f, flange thickness t_f, web thickness t_w), bending
//! about the strong axis, fillets ignored:
//!
//! ```text
//! A = 2 b_f t_f + (d - 2 t_f) t_w
//! I = [b_f d^3 - (b_f - t_w)(d - 2 t_f)^3] / 12
//! Z = b_f t_f (d - t_f) + t_w (d - 2 t_f)^2 / 4          (plastic modulus)
//! ```
//!
//! Square box b x b with wall t:  A = b^2 - (b-2t)^2,  I = [b^4 - (b-2t)^4]/12,
//! Z = [b^3 - (b-2t)^3]/4.  These thin-plate values are a few percent off the AISC tables
//! (which include fillets and corner radii); the frequency table in `docs/building.md`
//! discusses the effect.

/// Metres per inch.
pub const INCH: f64 = 0.0254;

/// Geometric and plastic properties of a section (SI).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Section {
    /// Name as in the reference sheet, e.g. `W24x335` or `box 2.00`.
    #[serde(with = "static_name")]
    pub name: StaticName,
    /// Depth in the plane of bending \[m\] (used for the plastic hinge length).
    pub depth: f64,
    /// Area \[m²\].
    pub area: f64,
    /// Second moment of area about the bending axis \[m⁴\].
    pub inertia: f64,
    /// Plastic section modulus \[m³\].
    pub plastic_modulus: f64,
}

/// A section name (an alias, so that serde does not borrow it from the input).
pub type StaticName = &'static str;

/// Serde for [`Section::name`]: written as the string, read back as the `&'static str` of
/// the section of the frame's schedule with that name (another name is an error).
mod static_name {
    use serde::{de::Error, Deserialize, Deserializer, Serializer};

    pub fn serialize<S: Serializer>(name: &&'static str, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(name)
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<&'static str, D::Error> {
        use crate::geometry::{beam, exterior_column, interior_column};
        let name = String::deserialize(d)?;
        (0..=22)
            .flat_map(|s| [interior_column(s), exterior_column(s), beam(s)])
            .map(|sec| sec.name)
            .find(|n| *n == name)
            .ok_or_else(|| D::Error::custom(format!("unknown section {name:?}")))
    }
}

impl Section {
    /// A wide flange from its nominal dimensions in inches.
    pub fn wide_flange(name: &'static str, d: f64, bf: f64, tf: f64, tw: f64) -> Self {
        let (d, bf, tf, tw) = (d * INCH, bf * INCH, tf * INCH, tw * INCH);
        let hw = d - 2.0 * tf;
        Self {
            name,
            depth: d,
            area: 2.0 * bf * tf + hw * tw,
            inertia: (bf * d.powi(3) - (bf - tw) * hw.powi(3)) / 12.0,
            plastic_modulus: bf * tf * (d - tf) + tw * hw * hw / 4.0,
        }
    }

    /// A square hollow box `b` x `b` with wall `t`, dimensions in inches.
    pub fn square_box(name: &'static str, b: f64, t: f64) -> Self {
        let (b, t) = (b * INCH, t * INCH);
        let bi = b - 2.0 * t;
        Self {
            name,
            depth: b,
            area: b * b - bi * bi,
            inertia: (b.powi(4) - bi.powi(4)) / 12.0,
            plastic_modulus: (b.powi(3) - bi.powi(3)) / 4.0,
        }
    }

    /// Plastic moment M_p = F_y Z [N·m].
    pub fn plastic_moment(&self, fy: f64) -> f64 {
        fy * self.plastic_modulus
    }
}

/// The sections of the benchmark (reference sheet, "Members").
pub mod catalogue {
    use super::Section;

    pub fn w24x335() -> Section {
        Section::wide_flange("W24x335", 27.5, 13.5, 2.48, 1.38)
    }
    pub fn w24x279() -> Section {
        Section::wide_flange("W24x279", 26.7, 13.3, 2.09, 1.16)
    }
    pub fn w24x229() -> Section {
        Section::wide_flange("W24x229", 26.0, 13.1, 1.73, 0.96)
    }
    pub fn w24x162() -> Section {
        Section::wide_flange("W24x162", 25.0, 13.0, 1.22, 0.705)
    }
    pub fn w24x117() -> Section {
        Section::wide_flange("W24x117", 24.3, 12.8, 0.850, 0.550)
    }
    pub fn w24x94() -> Section {
        Section::wide_flange("W24x94", 24.3, 9.07, 0.875, 0.515)
    }
    pub fn w30x99() -> Section {
        Section::wide_flange("W30x99", 29.7, 10.50, 0.670, 0.520)
    }
    pub fn w30x108() -> Section {
        Section::wide_flange("W30x108", 29.80, 10.50, 0.760, 0.545)
    }
    pub fn w27x84() -> Section {
        Section::wide_flange("W27x84", 26.7, 10.99, 0.640, 0.460)
    }
    pub fn w24x62() -> Section {
        Section::wide_flange("W24x62", 23.7, 7.04, 0.590, 0.430)
    }
    pub fn w21x50() -> Section {
        Section::wide_flange("W21x50", 20.8, 6.53, 0.535, 0.375)
    }
    /// 15 x 15 in box with wall `t` in inches.
    pub fn box15(name: &'static str, t: f64) -> Section {
        Section::square_box(name, 15.0, t)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn w24x335_is_close_to_the_aisc_table() {
        // AISC: A = 98.3 in², Ix = 11 500 in⁴ (with fillets), Zx = 1 020 in³.
        let s = catalogue::w24x335();
        let in2 = INCH * INCH;
        assert!((s.area / in2 / 98.3 - 1.0).abs() < 0.03);
        assert!((s.inertia / (in2 * in2) / 11_500.0 - 1.0).abs() < 0.05);
        assert!((s.plastic_modulus / (in2 * INCH) / 1_020.0 - 1.0).abs() < 0.05);
    }

    #[test]
    fn a_solid_box_matches_the_rectangle_formulas() {
        let s = Section::square_box("solid", 10.0, 5.0);
        let b = 10.0 * INCH;
        assert!((s.area - b * b).abs() < 1e-15);
        assert!((s.inertia - b.powi(4) / 12.0).abs() < 1e-15);
        assert!((s.plastic_modulus - b.powi(3) / 4.0).abs() < 1e-15);
    }
}
