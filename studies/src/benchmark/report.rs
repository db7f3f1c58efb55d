//! The files `cosim benchmark` writes: `table.csv`, `table.md` (J1–J17, Table 4-1 layout) and
//! `cases.csv` (per system and case: the unnormalised responses, steps, wall time).

use super::Case;
use crate::evaluation::{self as ev, CaseColumn, ControlSystem, Normalisers, Responses};
use cosim_master::io::format_repr;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// One system's run of one case.
#[derive(Debug, Clone)]
pub struct CaseResult {
    /// The case.
    pub case: Case,
    /// Unnormalised responses.
    pub responses: Responses,
    /// J15–J17 counts.
    pub control: ControlSystem,
    /// Base steps.
    pub steps: u64,
    /// Wall time of the run \[s\].
    pub wall: f64,
    /// Master overhead share of the wall time.
    pub overhead: f64,
    /// Per-storey peaks.
    pub envelopes: Envelopes,
    /// Desired / produced force and voltage of one storey (controlled systems).
    pub trace: Option<Trace>,
    /// Force tracking error of a controlled system: ‖f − f_des‖ / ‖f_des‖ over every storey
    /// with devices and every step (f_des as sent, f as applied at the same sample).
    pub tracking: Option<f64>,
    /// What the iterated exchange did (zeros for the other exchanges and the reference).
    pub iteration: cosim_master::algorithm::IterationStats,
}

/// Peak responses per storey / floor 1…20.
#[derive(Debug, Clone, Default)]
pub struct Envelopes {
    /// max |d_i| / h_i.
    pub drift_ratio: Vec<f64>,
    /// max |a_i| [m/s²] (absolute).
    pub accel: Vec<f64>,
}

/// The controller's desired force, the produced force and the command voltage of one storey.
#[derive(Debug, Clone, Default)]
pub struct Trace {
    /// Storey.
    pub storey: usize,
    /// Sample step \[s\].
    pub h: f64,
    /// ctrl.f_des \[N\].
    pub f_des: Vec<f64>,
    /// Damper (or actuator) force \[N\].
    pub force: Vec<f64>,
    /// ctrl.voltage \[V\].
    pub voltage: Vec<f64>,
}

impl CaseResult {
    /// J1–J17 with `n` (the uncontrolled responses of the same case).
    pub fn criteria(&self, n: &Normalisers) -> ev::Criteria {
        ev::criteria(&self.responses, n, ev::SEISMIC_WEIGHT_FRAME, self.control)
    }
}

/// The table's columns for one system.
pub fn columns(results: &[CaseResult], norms: &[Normalisers]) -> Vec<CaseColumn> {
    results
        .iter()
        .zip(norms)
        .map(|(r, n)| CaseColumn {
            earthquake: r.case.earthquake.clone(),
            scale: r.case.scale,
            criteria: r.criteria(n),
        })
        .collect()
}

fn cases_csv(systems: &[(String, Vec<CaseResult>)]) -> String {
    let mut s = String::from(
        "system,case,peak_drift_ratio,peak_accel_m_s2,peak_base_shear_N,rms_drift_ratio,rms_accel_m_s2,rms_base_shear_N,\
         peak_ductility,rms_ductility,energy_norm_m,plastic_connections,peak_disp_m,peak_vel_m_s,peak_device_force_N,\
         peak_stroke_m,peak_power_W,mean_power_W,devices,tracking_error,steps,wall_s,master_overhead\n",
    );
    for (name, rs) in systems {
        for r in rs {
            let p = &r.responses;
            let d = &p.damage;
            let v = [
                p.peak_drift_ratio,
                p.peak_accel,
                p.peak_base_shear,
                p.rms_drift_ratio,
                p.rms_accel,
                p.rms_base_shear,
                d.peak_ductility,
                d.rms_ductility,
                d.energy_norm,
                d.plastic_connections,
                p.peak_disp,
                p.peak_vel,
                p.peak_device_force,
                p.peak_stroke,
                p.peak_power,
                p.mean_power,
            ];
            write!(s, "{name},{}", r.case.id).unwrap();
            for x in v {
                write!(s, ",{}", format_repr(x)).unwrap();
            }
            let tracking = r.tracking.map(format_repr).unwrap_or_default();
            writeln!(
                s,
                ",{},{tracking},{},{:.3},{:.4}",
                r.control.devices, r.steps, r.wall, r.overhead
            )
            .unwrap();
        }
    }
    s
}

/// Write `table.csv`, `table.md`, `cases.csv` into `out`; `header` is prepended to the
/// Markdown (how the table was made). Returns the files written.
pub fn write_outputs(
    out: &Path,
    systems: &[(String, Vec<CaseResult>)],
    norms: &[Normalisers],
    header: &str,
) -> Result<Vec<PathBuf>, String> {
    std::fs::create_dir_all(out).map_err(|e| format!("{}: {e}", out.display()))?;
    let cols: Vec<(String, Vec<CaseColumn>)> = systems
        .iter()
        .map(|(n, rs)| (n.clone(), columns(rs, norms)))
        .collect();
    let mut md = String::from(header);
    md.push_str(&ev::write_markdown(&cols));
    md.push_str(
        "\nJ1–J10 are normalised by the uncontrolled responses of each case; J11, J13, J14 by the \
         frame's seismic weight W (half the building's: the thesis's values compare with ours ÷ 2); \
         definitions: `studies/src/evaluation/mod.rs`.\n",
    );
    let files = [
        ("table.csv", ev::write_csv(&cols)),
        ("table.md", md),
        ("cases.csv", cases_csv(systems)),
        ("max.md", max_table(systems, norms)),
    ];
    let mut written = Vec::new();
    for (name, text) in files {
        let p = out.join(name);
        std::fs::write(&p, text).map_err(|e| format!("{}: {e}", p.display()))?;
        written.push(p);
    }
    Ok(written)
}

/// The worst case (maximum over the cases) of J1–J17 with one column per system, plus the
/// largest force-tracking error and the mean wall time per case (Markdown).
pub fn max_table(systems: &[(String, Vec<CaseResult>)], norms: &[Normalisers]) -> String {
    let mut s = String::from("| J |");
    for (n, _) in systems {
        write!(s, " {n} |").unwrap();
    }
    s.push_str("\n|---|");
    s.push_str(&"---:|".repeat(systems.len()));
    s.push('\n');
    let worst: Vec<ev::Criteria> = systems
        .iter()
        .map(|(_, rs)| {
            let all: Vec<ev::Criteria> = rs.iter().zip(norms).map(|(r, n)| r.criteria(n)).collect();
            ev::worst_case(&all)
        })
        .collect();
    for j in 0..17 {
        write!(s, "| J{} |", j + 1).unwrap();
        for w in &worst {
            let x = w[j];
            match j {
                10 | 12 | 13 => write!(s, " {x:.5} |"),
                14..=16 => write!(s, " {x:.0} |"),
                _ => write!(s, " {x:.3} |"),
            }
            .unwrap();
        }
        s.push('\n');
    }
    s.push_str("| tracking error (max) |");
    for (_, rs) in systems {
        let t = rs
            .iter()
            .filter_map(|r| r.tracking)
            .fold(None, |m: Option<f64>, x| Some(m.map_or(x, |m| m.max(x))));
        match t {
            Some(t) => write!(s, " {t:.3} |").unwrap(),
            None => s.push_str(" – |"),
        }
    }
    s.push_str("\n| wall time per case [s] |");
    for (_, rs) in systems {
        let w = rs.iter().map(|r| r.wall).sum::<f64>() / rs.len().max(1) as f64;
        write!(s, " {w:.2} |").unwrap();
    }
    s.push('\n');
    s
}
