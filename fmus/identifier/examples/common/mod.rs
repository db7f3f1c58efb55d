//! Shared by the study examples: output folder, tables (CSV + Markdown), plots.

#![allow(dead_code)]

pub mod plot;

use identifier::studies::Histories;
use std::fmt::Write as _;
use std::path::PathBuf;

/// The El Centro 1940 N-S record of the studies: `DIR/elcentro_1940_ns.txt` with `DIR` from
/// `--records DIR` on the command line (after `--`), else from the environment variable
/// `COSIM_RECORDS`; without either, the example stops with a message saying so.
pub fn el_centro() -> PathBuf {
    let args: Vec<String> = std::env::args().collect();
    let dir = args
        .iter()
        .position(|a| a == "--records")
        .and_then(|i| args.get(i + 1).cloned())
        .or_else(|| {
            std::env::var("COSIM_RECORDS")
                .ok()
                .filter(|v| !v.is_empty())
        });
    match dir {
        Some(d) => PathBuf::from(d).join(identifier::study::EL_CENTRO_FILE),
        None => {
            eprintln!(
                "error: this study is driven by El Centro 1940 N-S: give the folder that holds \
                 {} with `-- --records DIR` (or set COSIM_RECORDS=DIR)",
                identifier::study::EL_CENTRO_FILE
            );
            std::process::exit(2)
        }
    }
}

/// `results/identification/<study>` at the repository root (created).
pub fn out_dir(study: &str) -> PathBuf {
    let d = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../results/identification")
        .join(study);
    std::fs::create_dir_all(&d).expect("create output folder");
    d
}

/// A results table written as `<name>.csv` and `<name>.md`, and printed.
pub struct Table {
    pub header: Vec<String>,
    pub rows: Vec<Vec<String>>,
}

impl Table {
    pub fn new(header: &[&str]) -> Self {
        Self {
            header: header.iter().map(|s| s.to_string()).collect(),
            rows: Vec::new(),
        }
    }
    pub fn row(&mut self, r: Vec<String>) {
        self.rows.push(r);
    }
    pub fn write(&self, dir: &std::path::Path, name: &str, note: &str) {
        let mut csv = self.header.join(",") + "\n";
        for r in &self.rows {
            csv += &(r.join(",") + "\n");
        }
        std::fs::write(dir.join(format!("{name}.csv")), csv).expect("csv");
        let mut md = String::new();
        if !note.is_empty() {
            let _ = writeln!(md, "{note}\n");
        }
        let _ = writeln!(md, "| {} |", self.header.join(" | "));
        let _ = writeln!(md, "|{}", "---|".repeat(self.header.len()));
        for r in &self.rows {
            let _ = writeln!(md, "| {} |", r.join(" | "));
        }
        std::fs::write(dir.join(format!("{name}.md")), &md).expect("md");
        println!("{md}");
    }
}

/// `value (±err %)`.
pub fn ve(v: f64, rel: f64) -> String {
    format!("{v:.4} ({:+.2} %)", 100.0 * rel)
}

pub fn opt_s(t: Option<f64>) -> String {
    t.map_or("never".into(), |t| format!("{t:.2} s"))
}

/// Curves of estimates `names` (solid) and their truths (dashed) from one history.
pub fn curves(h: &Histories, names: &[&str], tag: &str, every: usize) -> Vec<plot::Curve> {
    let mut v = Vec::new();
    for n in names {
        let i = h.index(n);
        v.push(plot::Curve::new(
            &format!("{n} {tag}"),
            &h.t,
            &h.est[i],
            every,
        ));
    }
    for n in names {
        let i = h.index(n);
        v.push(plot::Curve::new(&format!("{n} true"), &h.t, &h.truth[i], every).truth());
    }
    v
}
