//! Tabulated inputs, read from CSV and applied exactly as fmpy's `Input` does.
//!
//! CSV: a header row of column names (first = time, others = variable names; quoted or not),
//! then rows of numbers; times non-decreasing. A repeated time is a step.
//!
//! Semantics (fmpy `simulation.Input.interpolate`, `isclose` = relative 1e-9):
//! - before the first or after the last sample the first / last value is held;
//! - continuous (Real, not discrete/tunable): linear interpolation between the samples
//!   around `t`; at a repeated time `t_i = t_{i+1} ≈ t`, `after_event = false` gives the value
//!   at the first of the repeated rows, `after_event = true` the last (fmpy applies inputs at
//!   t0 during initialisation with `after_event = false`, and before every `DoStep(t_k, h)`
//!   with `after_event = true`);
//! - discrete (Integer, Boolean, Enumeration, discrete or tunable Real): held; the value of
//!   the last row with time < t (`after_event = false`) or ≤ t (`after_event = true`).

use crate::error::{Error, Result};

/// Relative closeness as Python's `math.isclose` with its defaults.
pub fn isclose(a: f64, b: f64) -> bool {
    a == b || (a - b).abs() <= 1e-9 * a.abs().max(b.abs())
}

/// A parsed input table: `names[j]` has the values `columns[j][i]` at `time[i]`.
#[derive(Debug, Clone, PartialEq)]
pub struct InputTable {
    /// Sample times \[s\], non-decreasing.
    pub time: Vec<f64>,
    /// Column names after the time column.
    pub names: Vec<String>,
    /// One value vector per name.
    pub columns: Vec<Vec<f64>>,
}

fn unquote(s: &str) -> String {
    let s = s.trim();
    if s.len() >= 2
        && ((s.starts_with('"') && s.ends_with('"')) || (s.starts_with('\'') && s.ends_with('\'')))
    {
        s[1..s.len() - 1].replace("\"\"", "\"")
    } else {
        s.to_string()
    }
}

impl InputTable {
    /// Parse CSV text (comma separated; blank lines ignored).
    pub fn parse_csv(text: &str) -> Result<InputTable> {
        let bad = |line: Option<usize>, message: String| Error::InputTable { line, message };
        let mut lines = text
            .lines()
            .enumerate()
            .filter(|(_, l)| !l.trim().is_empty());
        let (_, header) = lines
            .next()
            .ok_or_else(|| bad(None, "the input CSV is empty".into()))?;
        let header: Vec<String> = header.split(',').map(unquote).collect();
        if header.len() < 2 {
            return Err(bad(
                None,
                "the input CSV needs a time column and at least one input column".into(),
            ));
        }
        let mut t = InputTable {
            time: Vec::new(),
            names: header[1..].to_vec(),
            columns: vec![Vec::new(); header.len() - 1],
        };
        for (i, line) in lines {
            let cells: Vec<&str> = line.split(',').collect();
            if cells.len() != header.len() {
                return Err(bad(
                    Some(i + 1),
                    format!("{} values, the header has {}", cells.len(), header.len()),
                ));
            }
            let mut row = Vec::with_capacity(cells.len());
            for c in cells {
                let c = unquote(c);
                let v = match c.to_ascii_lowercase().as_str() {
                    "true" => 1.0,
                    "false" => 0.0,
                    _ => c
                        .parse::<f64>()
                        .map_err(|_| bad(Some(i + 1), format!("\"{c}\" is not a number")))?,
                };
                row.push(v);
            }
            if let Some(&last) = t.time.last() {
                if row[0] < last {
                    return Err(bad(
                        Some(i + 1),
                        format!("time {} is before the previous time {last}", row[0]),
                    ));
                }
            }
            t.time.push(row[0]);
            for (col, v) in t.columns.iter_mut().zip(&row[1..]) {
                col.push(*v);
            }
        }
        if t.time.is_empty() {
            return Err(bad(None, "the input CSV has a header but no rows".into()));
        }
        Ok(t)
    }

    /// Value of column `j` at `time`, continuous (linear) or discrete (held).
    pub fn value(&self, j: usize, time: f64, discrete: bool, after_event: bool) -> f64 {
        let t = &self.time;
        let y = &self.columns[j];
        if t.len() < 2 {
            return y[0];
        }
        // numpy searchsorted(side="left"): first index with t[i] >= time
        let i0 = t.partition_point(|&ti| ti < time);
        if i0 == 0 {
            return y[0];
        }
        if i0 == t.len() {
            return y[t.len() - 1];
        }
        if discrete {
            let mut i = i0 - 1;
            if after_event {
                while i + 1 < t.len() && (t[i + 1] < time || isclose(time, t[i + 1])) {
                    i += 1;
                }
            }
            return y[i];
        }
        if isclose(time, t[i0]) && i0 < t.len() - 1 && isclose(t[i0], t[i0 + 1]) {
            let mut i = i0;
            if after_event {
                while i < t.len() - 1 && isclose(t[i], t[i + 1]) {
                    i += 1;
                }
            }
            return y[i];
        }
        let (a, b) = (i0 - 1, i0);
        let w0 = (t[b] - time) / (t[b] - t[a]);
        let w1 = 1.0 - w0;
        w0 * y[a] + w1 * y[b]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn table() -> InputTable {
        InputTable::parse_csv("\"time\",\"u\"\n0,0\n1,0\n1,1\n3,5\n").unwrap()
    }

    #[test]
    fn linear_between_samples_and_held_outside() {
        let t = table();
        assert_eq!(t.value(0, -1.0, false, true), 0.0);
        assert_eq!(t.value(0, 0.5, false, true), 0.0);
        assert!((t.value(0, 2.0, false, true) - 3.0).abs() < 1e-12);
        assert_eq!(t.value(0, 3.0, false, true), 5.0);
        assert_eq!(t.value(0, 10.0, false, true), 5.0);
    }

    #[test]
    fn repeated_time_is_a_step() {
        let t = table();
        assert_eq!(t.value(0, 1.0, false, false), 0.0, "before the event");
        assert_eq!(t.value(0, 1.0, false, true), 1.0, "after the event");
        assert!((t.value(0, 1.0 + 1e-12, false, true) - 1.0).abs() < 1e-9);
    }

    #[test]
    fn discrete_is_held() {
        let t = InputTable::parse_csv("time,n\n0,1\n2,4\n4,9\n").unwrap();
        assert_eq!(t.value(0, 1.9, true, true), 1.0);
        assert_eq!(t.value(0, 2.0, true, false), 1.0);
        assert_eq!(t.value(0, 2.0, true, true), 4.0);
        assert_eq!(t.value(0, 3.0, true, true), 4.0);
    }

    #[test]
    fn bad_csv_is_reported_with_line() {
        let e = InputTable::parse_csv("time,u\n0,1\n1,x\n").unwrap_err();
        assert_eq!(e.line(), Some(3));
        assert_eq!(e.to_string(), "input CSV line 3: \"x\" is not a number");
        assert!(InputTable::parse_csv("time,u\n1,1\n0,1\n")
            .unwrap_err()
            .to_string()
            .contains("before"));
        assert!(InputTable::parse_csv("time,u\n0,1,2\n")
            .unwrap_err()
            .to_string()
            .contains("3 values"));
    }
}
