//! Result CSV in the format of fmpy's `write_csv` (fmpy 0.3.32, `fmpy/util.py`): a header of
//! double-quoted names joined by `,` (`"time","force"`), then one row per sample where every
//! scalar is written as `str(value)` of a numpy float64, `\n` line ends.
//!
//! `str(numpy.float64)` is the shortest decimal string that reads back to the same double
//! (round-trip exact), in positional form when 1e-4 <= |x| < 1e16 (always with a fractional
//! part: `100.0`) and in scientific form otherwise with a signed, at least two-digit exponent
//! (`1e-05`, `1.5e+16`). So a value read back from our CSV is bit-identical to the double the
//! FMU returned, and cross-tool comparisons are not limited by the file format.

use std::io::Write;

/// `str(numpy.float64(x))` / Python `repr(float)`: shortest round-trip digits; `nan`, `inf`,
/// `-inf`.
pub fn format_repr(x: f64) -> String {
    if x.is_nan() {
        return "nan".into();
    }
    if x.is_infinite() {
        return if x > 0.0 { "inf".into() } else { "-inf".into() };
    }
    // Rust's `{:e}` without a precision prints the shortest round-trip digits.
    let e = format!("{:e}", x.abs());
    let (mant, exp) = e.split_once('e').expect("exponent");
    let exp: i32 = exp.parse().expect("exponent");
    let sign = if x.is_sign_negative() { "-" } else { "" };
    if x == 0.0 {
        return format!("{sign}0.0");
    }
    if (-4..16).contains(&exp) {
        let digits: String = mant.chars().filter(|c| *c != '.').collect();
        let point = exp + 1; // digits before the decimal point
        let body = if point <= 0 {
            format!("0.{}{digits}", "0".repeat((-point) as usize))
        } else if point as usize >= digits.len() {
            format!("{digits}{}.0", "0".repeat(point as usize - digits.len()))
        } else {
            let (int, frac) = digits.split_at(point as usize);
            format!("{int}.{frac}")
        };
        format!("{sign}{body}")
    } else {
        let esign = if exp < 0 { '-' } else { '+' };
        format!("{sign}{mant}e{esign}{:02}", exp.abs())
    }
}

/// Writes rows as fmpy's `write_csv` does.
pub struct CsvWriter<W: Write> {
    out: W,
    width: usize,
    line: String,
}

impl<W: Write> CsvWriter<W> {
    /// Write the header `"name1","name2",…` (first name normally `time`).
    pub fn new(mut out: W, names: &[&str]) -> std::io::Result<Self> {
        let header: Vec<String> = names.iter().map(|n| format!("\"{n}\"")).collect();
        writeln!(out, "{}", header.join(","))?;
        Ok(CsvWriter {
            out,
            width: names.len(),
            line: String::new(),
        })
    }

    /// Write one row of `width` values.
    pub fn row(&mut self, values: &[f64]) -> std::io::Result<()> {
        assert_eq!(values.len(), self.width, "row width");
        self.line.clear();
        for (i, v) in values.iter().enumerate() {
            if i > 0 {
                self.line.push(',');
            }
            self.line.push_str(&format_repr(*v));
        }
        self.line.push('\n');
        self.out.write_all(self.line.as_bytes())
    }

    /// Flush and return the writer.
    pub fn finish(mut self) -> std::io::Result<W> {
        self.out.flush()?;
        Ok(self.out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn like_numpy_float64_str() {
        // Expected strings are what Python 3.11 / numpy 2 print for str(np.float64(x)).
        let cases = [
            (0.0, "0.0"),
            (-0.0, "-0.0"),
            (1.0, "1.0"),
            (0.005, "0.005"),
            (0.1 + 0.2, "0.30000000000000004"),
            (123456.0, "123456.0"),
            (1e15, "1000000000000000.0"),
            (1e16, "1e+16"),
            (1.2345678901234568e17, "1.2345678901234568e+17"),
            (1e-5, "1e-05"),
            (0.0001, "0.0001"),
            (0.00012345, "0.00012345"),
            (-2.5, "-2.5"),
            (1e100, "1e+100"),
            (1.5e-7, "1.5e-07"),
            (-1.5e-300, "-1.5e-300"),
            (100.0, "100.0"),
            (f64::NAN, "nan"),
            (f64::INFINITY, "inf"),
            (f64::NEG_INFINITY, "-inf"),
        ];
        for (x, s) in cases {
            assert_eq!(format_repr(x), s, "{x}");
        }
    }

    #[test]
    fn round_trips_bit_exactly() {
        let mut state = 0x9e37_79b9_7f4a_7c15_u64;
        for _ in 0..20_000 {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            let x = f64::from_bits(state);
            if x.is_finite() {
                let back: f64 = format_repr(x).parse().unwrap();
                assert_eq!(back.to_bits(), x.to_bits(), "{x:e}");
            }
        }
    }

    #[test]
    fn header_and_rows() {
        let mut w = CsvWriter::new(Vec::new(), &["time", "force"]).unwrap();
        w.row(&[0.0, 12.5]).unwrap();
        w.row(&[0.005, -1e6]).unwrap();
        let s = String::from_utf8(w.finish().unwrap()).unwrap();
        assert_eq!(s, "\"time\",\"force\"\n0.0,12.5\n0.005,-1000000.0\n");
    }
}
