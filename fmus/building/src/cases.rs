//! The benchmark's ten earthquake cases (Ohtori et al. 2004; thesis Table 4-1): El Centro
//! 1940 N-S and Hachinohe 1968 N-S at 0.5, 1.0 and 1.5 of their recorded intensity,
//! Northridge 1994 (Sylmar 360°) and Kobe 1995 (JMA N-S) at 0.5 and 1.0. The record files are
//! the user's (a records folder holding these file names); the list is the one place that
//! names them.

/// One benchmark record and the scales it is run at.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BenchmarkRecord {
    /// Short id, as in the case ids `elcentro-1.0`.
    pub id: &'static str,
    /// Name for tables, `El Centro`.
    pub name: &'static str,
    /// File name in the records folder.
    pub file: &'static str,
    /// Intensities (multiples of the recorded ground acceleration).
    pub scales: &'static [f64],
}

/// The four records, in the column order of Table 4-1.
pub const BENCHMARK_RECORDS: [BenchmarkRecord; 4] = [
    BenchmarkRecord {
        id: "elcentro",
        name: "El Centro",
        file: "elcentro_1940_ns.txt",
        scales: &[0.5, 1.0, 1.5],
    },
    BenchmarkRecord {
        id: "hachinohe",
        name: "Hachinohe",
        file: "hachinohe_1968_ns.txt",
        scales: &[0.5, 1.0, 1.5],
    },
    BenchmarkRecord {
        id: "northridge",
        name: "Northridge",
        file: "northridge_1994_sylmar_360.txt",
        scales: &[0.5, 1.0],
    },
    BenchmarkRecord {
        id: "kobe",
        name: "Kobe",
        file: "kobe_1995_jma_ns.txt",
        scales: &[0.5, 1.0],
    },
];

/// The ten cases as (name, file, scale), in the column order of Table 4-1.
pub fn ten_cases() -> Vec<(&'static str, &'static str, f64)> {
    BENCHMARK_RECORDS
        .iter()
        .flat_map(|r| r.scales.iter().map(move |&s| (r.name, r.file, s)))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ten_cases_in_table_order() {
        let c = ten_cases();
        assert_eq!(c.len(), 10);
        assert_eq!(c[0], ("El Centro", "elcentro_1940_ns.txt", 0.5));
        assert_eq!(c[5], ("Hachinohe", "hachinohe_1968_ns.txt", 1.5));
        assert_eq!(c[9], ("Kobe", "kobe_1995_jma_ns.txt", 1.0));
    }
}
