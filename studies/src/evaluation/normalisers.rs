//! The uncontrolled responses that normalise J1–J14: `results/uncontrolled/normalisers.csv`
//! (written by `cargo run --release -p building --example uncontrolled`), one row per case.

use std::path::Path;

/// The uncontrolled responses of one case (same definitions as [`super::Responses`]).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Normalisers {
    /// δ^max.
    pub peak_drift_ratio: f64,
    /// a^max [m/s²].
    pub peak_accel: f64,
    /// V^max \[N\].
    pub peak_base_shear: f64,
    /// x^max \[m\].
    pub peak_disp: f64,
    /// ẋ^max [m/s].
    pub peak_vel: f64,
    /// ‖δ‖^max.
    pub rms_drift_ratio: f64,
    /// ‖a‖^max [m/s²].
    pub rms_accel: f64,
    /// ‖V_b‖ \[N\].
    pub rms_base_shear: f64,
    /// μ^max.
    pub peak_ductility: f64,
    /// ‖μ‖^max.
    pub rms_ductility: f64,
    /// max_j E_j/(M_yj φ_yj) \[m\].
    pub energy_norm: f64,
    /// N_d.
    pub plastic_connections: f64,
}

/// Every row of a normalisers file, keyed by record file name and scale.
#[derive(Debug, Clone, Default)]
pub struct NormaliserTable {
    /// (record file, scale, normalisers).
    pub rows: Vec<(String, f64, Normalisers)>,
}

const COLUMNS: [&str; 12] = [
    "peak_drift_ratio",
    "peak_accel_m_s2",
    "peak_base_shear_N",
    "peak_disp_m",
    "peak_vel_m_s",
    "rms_drift_ratio",
    "rms_accel_m_s2",
    "rms_base_shear_N",
    "peak_ductility",
    "rms_ductility",
    "energy_norm_m",
    "plastic_connections",
];

impl NormaliserTable {
    /// Parse the CSV text (`#` comment lines, a header naming the columns); `origin` names the
    /// file in errors.
    pub fn parse(text: &str, origin: &str) -> Result<Self, String> {
        let mut lines = text
            .lines()
            .enumerate()
            .filter(|(_, l)| !l.trim().is_empty() && !l.starts_with('#'));
        let (_, header) = lines
            .next()
            .ok_or_else(|| format!("{origin}: no header line"))?;
        let names: Vec<&str> = header.split(',').map(str::trim).collect();
        let col = |n: &str| {
            names
                .iter()
                .position(|&x| x == n)
                .ok_or_else(|| format!("{origin}: no column \"{n}\""))
        };
        let record = col("record")?;
        let scale = col("scale")?;
        let idx: Vec<usize> = COLUMNS.iter().map(|c| col(c)).collect::<Result<_, _>>()?;
        let mut rows = Vec::new();
        for (k, line) in lines {
            let f: Vec<&str> = line.split(',').map(str::trim).collect();
            let num = |j: usize| -> Result<f64, String> {
                f.get(j)
                    .and_then(|s| s.parse::<f64>().ok())
                    .ok_or_else(|| format!("{origin}:{}: column {} is not a number", k + 1, j + 1))
            };
            let v: Vec<f64> = idx.iter().map(|&j| num(j)).collect::<Result<_, _>>()?;
            let n = Normalisers {
                peak_drift_ratio: v[0],
                peak_accel: v[1],
                peak_base_shear: v[2],
                peak_disp: v[3],
                peak_vel: v[4],
                rms_drift_ratio: v[5],
                rms_accel: v[6],
                rms_base_shear: v[7],
                peak_ductility: v[8],
                rms_ductility: v[9],
                energy_norm: v[10],
                plastic_connections: v[11],
            };
            let rec = f.get(record).copied().unwrap_or_default().to_string();
            rows.push((rec, num(scale)?, n));
        }
        Ok(Self { rows })
    }

    /// Read and parse a file.
    pub fn read(path: &Path) -> Result<Self, String> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
        Self::parse(&text, &path.display().to_string())
    }

    /// The CSV text that [`Self::parse`] reads back to the same values (`comment` lines
    /// first, each prefixed with `# `; columns case, record, scale and the normalisers, every
    /// number in Rust's shortest round-trip form).
    pub fn to_csv(&self, comment: &[String]) -> String {
        let mut s: String = comment.iter().map(|c| format!("# {c}\n")).collect();
        s += &format!("case,record,scale,{}\n", COLUMNS.join(","));
        for (record, scale, n) in &self.rows {
            let v = [
                n.peak_drift_ratio,
                n.peak_accel,
                n.peak_base_shear,
                n.peak_disp,
                n.peak_vel,
                n.rms_drift_ratio,
                n.rms_accel,
                n.rms_base_shear,
                n.peak_ductility,
                n.rms_ductility,
                n.energy_norm,
                n.plastic_connections,
            ];
            let case = record.split(['_', '.']).next().unwrap_or_default();
            s += &format!(
                "{case},{record},{scale},{}\n",
                v.iter()
                    .map(|x| format!("{x:?}"))
                    .collect::<Vec<_>>()
                    .join(",")
            );
        }
        s
    }

    /// The row of `record` (file name) at `scale`.
    pub fn get(&self, record: &str, scale: f64) -> Option<&Normalisers> {
        self.rows
            .iter()
            .find(|(r, s, _)| r == record && (s - scale).abs() < 1e-9)
            .map(|(_, _, n)| n)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// to_csv and parse round-trip every value exactly (and the comment lines are skipped).
    #[test]
    fn a_written_table_reads_back_bit_for_bit() {
        let n = Normalisers {
            peak_drift_ratio: 6.921184e-3,
            peak_accel: 5.228204123456789,
            peak_base_shear: 3.338875e6,
            peak_disp: 0.1 + 0.2,
            peak_vel: 1.0 / 3.0,
            rms_drift_ratio: 1.85e-3,
            rms_accel: 1.032052,
            rms_base_shear: 1.025198e6,
            peak_ductility: 1.861029,
            rms_ductility: 0.739923,
            energy_norm: 0.0,
            plastic_connections: 52.0,
        };
        let t = NormaliserTable {
            rows: vec![
                ("elcentro_1940_ns.txt".into(), 1.0, n),
                ("kobe_1995_jma_ns.txt".into(), 0.5, Normalisers::default()),
            ],
        };
        let text = t.to_csv(&["made by a test".into()]);
        assert!(text.starts_with("# made by a test\n"), "{text}");
        let back = NormaliserTable::parse(&text, "test").unwrap();
        assert_eq!(back.rows.len(), 2);
        assert_eq!(back.get("elcentro_1940_ns.txt", 1.0), Some(&n));
        assert_eq!(
            back.get("kobe_1995_jma_ns.txt", 0.5),
            Some(&Normalisers::default())
        );
    }
}
