//! Result CSV in the format of fmpy's `write_csv`: a header of double-quoted names joined
//! by `,` (`"time","force"`), then one row per sample written by numpy `savetxt` with
//! `fmt='%g'` and `delimiter=','`, `\n` line ends.

use std::io::Write;

/// C `printf("%g")`: 6 significant digits, trailing zeros removed, exponent form when the
/// decimal exponent is < -4 or ≥ 6 (`1e-05`, `1.23457e+06`); `nan`, `inf`, `-inf`.
pub fn format_g(x: f64) -> String {
    if x.is_nan() {
        return "nan".into();
    }
    if x.is_infinite() {
        return if x > 0.0 { "inf".into() } else { "-inf".into() };
    }
    if x == 0.0 {
        return if x.is_sign_negative() {
            "-0".into()
        } else {
            "0".into()
        };
    }
    // Round to 6 significant digits first; the exponent is the rounded one's.
    let e = format!("{x:.5e}");
    let (mant, exp) = e.split_once('e').expect("exponent");
    let exp: i32 = exp.parse().expect("exponent");
    if !(-4..6).contains(&exp) {
        let mant = strip_zeros(mant);
        let sign = if exp < 0 { '-' } else { '+' };
        format!("{mant}e{sign}{:02}", exp.abs())
    } else {
        let decimals = (5 - exp).max(0) as usize;
        strip_zeros(&format!("{x:.decimals$}"))
    }
}

fn strip_zeros(s: &str) -> String {
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s.to_string()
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
            self.line.push_str(&format_g(*v));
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
    fn percent_g_like_c() {
        let cases = [
            (0.0, "0"),
            (1.0, "1"),
            (0.005, "0.005"),
            (0.1 + 0.2, "0.3"),
            (123456.0, "123456"),
            (1234567.0, "1.23457e+06"),
            (1e-5, "1e-05"),
            (0.0001, "0.0001"),
            (-2.5, "-2.5"),
            (1e100, "1e+100"),
            (999999.5, "1e+06"),
            (1.23456789, "1.23457"),
            (-0.0, "-0"),
            (f64::NAN, "nan"),
            (f64::INFINITY, "inf"),
            (1.5e-7, "1.5e-07"),
            (100.0, "100"),
        ];
        for (x, s) in cases {
            assert_eq!(format_g(x), s, "{x}");
        }
    }

    #[test]
    fn header_and_rows() {
        let mut w = CsvWriter::new(Vec::new(), &["time", "force"]).unwrap();
        w.row(&[0.0, 12.5]).unwrap();
        w.row(&[0.005, -1e6]).unwrap();
        let s = String::from_utf8(w.finish().unwrap()).unwrap();
        assert_eq!(s, "\"time\",\"force\"\n0,12.5\n0.005,-1e+06\n");
    }
}
