//! Ground-motion records: two-column text files `time accel` (s, m/s²), `#` comments.
//!
//! The record is linearly interpolated to the analysis times t_k = k h
//! (`a(t) = a_j + (a_{j+1} − a_j)(t − t_j)/(t_{j+1} − t_j)`), and is zero after its end.

use std::path::Path;

/// A record as read from a file.
#[derive(Debug, Clone, PartialEq)]
pub struct Record {
    pub time: Vec<f64>,
    pub accel: Vec<f64>,
}

impl Record {
    /// Read a two-column file; `Err` names the file and the bad line.
    pub fn read(path: &Path) -> Result<Self, String> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
        let (mut time, mut accel) = (Vec::new(), Vec::new());
        for (k, line) in text.lines().enumerate() {
            let line = line.trim();
            if line.is_empty() || line.starts_with('#') {
                continue;
            }
            let mut it = line.split_whitespace().map(str::parse::<f64>);
            match (it.next(), it.next()) {
                (Some(Ok(t)), Some(Ok(a))) if t.is_finite() && a.is_finite() => {
                    if time.last().is_some_and(|&p| t <= p) {
                        return Err(format!("{}:{}: time not increasing", path.display(), k + 1));
                    }
                    time.push(t);
                    accel.push(a);
                }
                _ => {
                    return Err(format!(
                        "{}:{}: expected `time accel`",
                        path.display(),
                        k + 1
                    ))
                }
            }
        }
        if time.len() < 2 {
            return Err(format!("{}: fewer than two samples", path.display()));
        }
        Ok(Self { time, accel })
    }

    pub fn duration(&self) -> f64 {
        *self.time.last().unwrap()
    }

    /// Linearly interpolated acceleration at `t` (0 outside the record).
    pub fn at(&self, t: f64) -> f64 {
        let (ts, a) = (&self.time, &self.accel);
        if t < ts[0] || t > ts[ts.len() - 1] {
            return 0.0;
        }
        let j = ts.partition_point(|&x| x <= t).clamp(1, ts.len() - 1);
        let (t0, t1) = (ts[j - 1], ts[j]);
        a[j - 1] + (a[j] - a[j - 1]) * (t - t0) / (t1 - t0)
    }

    /// Samples at t_k = k h, k = 0…floor(duration/h), scaled by `scale`.
    pub fn resample(&self, h: f64, scale: f64) -> Vec<f64> {
        let n = (self.duration() / h + 1e-9).floor() as usize;
        (0..=n).map(|k| scale * self.at(k as f64 * h)).collect()
    }

    pub fn peak(&self) -> f64 {
        self.accel.iter().fold(0.0, |m, &x| m.max(x.abs()))
    }
}
