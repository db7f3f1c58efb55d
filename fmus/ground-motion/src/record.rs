//! Sampled ground-motion records: reading, units, interpolation.
//!
//! # Formats
//! - Two-column text: `time accel` per line, separated by whitespace and/or commas; lines
//!   starting with `#` and empty lines are skipped; a UTF-8 BOM is ignored; lines before the
//!   first numeric line are a header and skipped (e.g. `t,acc`); after it, every line must
//!   hold exactly two numbers (a third column is an error, never ignored). Times must be
//!   strictly increasing (they need not be uniform). Errors name the line (and, through
//!   [`Record::read`], the file).
//! - PEER NGA `.AT2`: four header lines (line 3 names the units, e.g. `ACCELERATION TIME
//!   SERIES IN UNITS OF G`; line 4 `NPTS= 5372, DT= .0100 SEC`, or the older
//!   `5372 .0100 NPTS, DT`), then NPTS values in any number of columns. Sample k is at
//!   t_k = k·DT, k = 0…NPTS−1 (the convention of the benchmark's records).
//!
//! # Units
//! [`Units`]: m/s², g (with [`G`] = 9.81 m/s², the benchmark's and the shared data's
//! convention) and cm/s² (= gal). `Auto` means m/s² for two-column files and the header's
//! unit for `.AT2` (G, or CM/S/S = cm/s²).
//!
//! # Interpolation
//! `a(t)` is linear between samples, zero before the first and after the last sample:
//! `a(t) = a_k + (a_{k+1} − a_k)(t − t_k)/(t_{k+1} − t_k)` for t_k ≤ t ≤ t_{k+1}; at a
//! sample time it is exactly the sample.

use std::fmt;
use std::path::Path;

/// Standard gravity used for records in g [m/s²] (benchmark convention).
pub const G: f64 = 9.81;

/// Unit of the acceleration column of a file.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Units {
    Auto,
    MPerS2,
    G,
    CmPerS2,
}

impl Units {
    /// `auto` (or empty), `m/s2`, `g`, `cm/s2` or `gal` (case-insensitive).
    pub fn parse(s: &str) -> Option<Self> {
        match s.trim().to_ascii_lowercase().as_str() {
            "" | "auto" => Some(Units::Auto),
            "m/s2" | "m/s^2" | "m/s/s" => Some(Units::MPerS2),
            "g" => Some(Units::G),
            "cm/s2" | "cm/s^2" | "gal" | "cm/s/s" => Some(Units::CmPerS2),
            _ => None,
        }
    }

    /// The factor to m/s².
    pub fn factor(self) -> f64 {
        match self {
            Units::Auto | Units::MPerS2 => 1.0,
            Units::G => G,
            Units::CmPerS2 => 0.01,
        }
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct RecordError(pub String);

impl fmt::Display for RecordError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for RecordError {}

/// A record in m/s² at increasing times.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Record {
    pub times: Vec<f64>,
    pub values: Vec<f64>,
}

fn fields(line: &str) -> impl Iterator<Item = &str> {
    line.split(|c: char| c.is_whitespace() || c == ',')
        .filter(|s| !s.is_empty())
}

impl Record {
    /// A uniformly sampled record, t_k = t0 + k·dt.
    pub fn uniform(t0: f64, dt: f64, values: Vec<f64>) -> Self {
        let times = (0..values.len()).map(|k| t0 + k as f64 * dt).collect();
        Self { times, values }
    }

    /// Parse a two-column text file (values in `units`, `Auto` = m/s²).
    pub fn parse_two_column(text: &str, units: Units) -> Result<Self, RecordError> {
        let mut times = Vec::new();
        let mut values = Vec::new();
        for (no, raw) in text.lines().enumerate() {
            let line = raw.trim_start_matches('\u{feff}').trim();
            if line.is_empty() || line.starts_with('#') {
                continue;
            }
            let mut it = fields(line).map(str::parse::<f64>);
            let parsed = match (it.next(), it.next()) {
                (Some(Ok(t)), Some(Ok(a))) => Some((t, a)),
                _ => None,
            };
            let extra = fields(line).count().saturating_sub(2);
            if parsed.is_some() && extra > 0 {
                return Err(RecordError(format!(
                    "line {}: {} columns, expected two `time accel` (got {line:?})",
                    no + 1,
                    extra + 2
                )));
            }
            match parsed {
                Some((t, a)) if t.is_finite() && a.is_finite() => {
                    if let Some(&last) = times.last() {
                        if t <= last {
                            return Err(RecordError(format!(
                                "line {}: time {t} is not after {last}",
                                no + 1
                            )));
                        }
                    }
                    times.push(t);
                    values.push(a * units.factor());
                }
                _ if times.is_empty() => continue, // header
                _ => {
                    return Err(RecordError(format!(
                        "line {}: expected two numbers `time accel`, got {line:?}",
                        no + 1
                    )))
                }
            }
        }
        if times.is_empty() {
            return Err(RecordError("no samples".into()));
        }
        Ok(Self { times, values })
    }

    /// Parse a PEER NGA `.AT2` file; `Auto` takes the unit from header line 3.
    pub fn parse_at2(text: &str, units: Units) -> Result<Self, RecordError> {
        let lines: Vec<&str> = text.lines().collect();
        if lines.len() < 4 {
            return Err(RecordError("AT2: fewer than 4 header lines".into()));
        }
        let (npts, dt) = at2_npts_dt(lines[3])?;
        let units = match units {
            Units::Auto => {
                let h = lines[2].to_ascii_uppercase();
                if h.contains("CM/S") || h.contains("CM/SEC") || h.contains("GAL") {
                    Units::CmPerS2
                } else if h.contains("UNITS OF G") || h.contains(" G") {
                    Units::G
                } else {
                    return Err(RecordError(format!(
                        "AT2: cannot tell the unit from {:?}; set units",
                        lines[2]
                    )));
                }
            }
            u => u,
        };
        let mut values = Vec::with_capacity(npts);
        for (no, line) in lines.iter().enumerate().skip(4) {
            for f in fields(line) {
                let v: f64 = f
                    .parse()
                    .map_err(|_| RecordError(format!("AT2 line {}: bad value {f:?}", no + 1)))?;
                if values.len() < npts {
                    values.push(v * units.factor());
                }
            }
        }
        if values.len() < npts {
            return Err(RecordError(format!(
                "AT2: NPTS = {npts} but only {} values",
                values.len()
            )));
        }
        Ok(Self::uniform(0.0, dt, values))
    }

    /// Read a file: `.AT2` (by extension, any case) or two-column text. Every error names
    /// the file (and, for a bad line, its number).
    pub fn read(path: impl AsRef<Path>, units: Units) -> Result<Self, RecordError> {
        let path = path.as_ref();
        let shown = path.display().to_string();
        let text = std::fs::read_to_string(path)
            .map_err(|e| RecordError(format!("cannot read record {shown:?}: {e}")))?;
        let at2 = path
            .extension()
            .is_some_and(|x| x.eq_ignore_ascii_case("at2"));
        if at2 {
            Self::parse_at2(&text, units)
        } else {
            Self::parse_two_column(&text, units)
        }
        .map_err(|e| RecordError(format!("record {shown:?}: {e}")))
    }

    /// Multiply every sample by `s`.
    pub fn scaled(mut self, s: f64) -> Self {
        for v in &mut self.values {
            *v *= s;
        }
        self
    }

    /// max |a_k|.
    pub fn pga(&self) -> f64 {
        self.values.iter().fold(0.0, |m, v| m.max(v.abs()))
    }

    /// Time of the last sample.
    pub fn end_time(&self) -> f64 {
        *self.times.last().unwrap_or(&0.0)
    }

    /// `scale · a(t_k)` at the analysis times t_k = k·h, k = 0 … ⌊t_end/h⌋ (t_end the last
    /// sample's time; a 1e-9 tolerance keeps a last point that h divides), for integrators
    /// that take the load at fixed steps.
    pub fn resample(&self, h: f64, scale: f64) -> Vec<f64> {
        let n = (self.end_time() / h + 1e-9).floor() as usize;
        (0..=n).map(|k| scale * self.at(k as f64 * h)).collect()
    }

    /// The interpolated acceleration at `t` (see the module docs).
    pub fn at(&self, t: f64) -> f64 {
        let n = self.times.len();
        if n == 0 || t.is_nan() || t < self.times[0] || t > self.times[n - 1] {
            return 0.0;
        }
        // index of the last sample with t_k <= t
        let k = self.times.partition_point(|&tk| tk <= t) - 1;
        if k + 1 >= n {
            return self.values[n - 1];
        }
        let (t0, t1) = (self.times[k], self.times[k + 1]);
        let (a0, a1) = (self.values[k], self.values[k + 1]);
        if t == t0 {
            return a0;
        }
        a0 + (a1 - a0) * (t - t0) / (t1 - t0)
    }
}

/// NPTS and DT from the fourth line of an AT2 file.
fn at2_npts_dt(line: &str) -> Result<(usize, f64), RecordError> {
    let up = line.to_ascii_uppercase();
    let number_after = |key: &str| -> Option<f64> {
        let i = up.find(key)? + key.len();
        let rest = up[i..].trim_start_matches(|c: char| c == '=' || c.is_whitespace());
        let end = rest
            .find(|c: char| !(c.is_ascii_digit() || c == '.' || c == '-' || c == '+' || c == 'E'))
            .unwrap_or(rest.len());
        rest[..end].parse().ok()
    };
    let (npts, dt) = match (number_after("NPTS"), number_after("DT")) {
        (Some(n), Some(d)) => (n, d),
        _ => {
            // older layout: "5372   0.0100   NPTS, DT"
            let nums: Vec<f64> = fields(&up).filter_map(|f| f.parse().ok()).collect();
            match nums.as_slice() {
                [n, d, ..] => (*n, *d),
                _ => return Err(RecordError(format!("AT2: no NPTS/DT in {line:?}"))),
            }
        }
    };
    if !(npts >= 1.0 && npts.fract() == 0.0 && dt > 0.0 && dt.is_finite()) {
        return Err(RecordError(format!("AT2: bad NPTS/DT in {line:?}")));
    }
    Ok((npts as usize, dt))
}
