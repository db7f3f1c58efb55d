//! The study's files: `candidates.csv` (every candidate's J1–J6 per case and its worst case),
//! `candidates.md` (the worst cases, admissibility, the choice) and, with semi-active laws,
//! `laws.csv` / `laws.md` (their worst-case J1–J6 with the first and the chosen design).

use super::{label, Evaluated, Outcome};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// The files written.
pub type Files = Vec<PathBuf>;

const J: [&str; 6] = ["J1", "J2", "J3", "J4", "J5", "J6"];

fn j6(c: &[f64]) -> Vec<String> {
    c.iter().take(6).map(|x| format!("{x:.4}")).collect()
}

fn per_case_rows(prefix: &[String], e: &Evaluated, o: &Outcome, csv: &mut String) {
    for (case, c) in o.cases.iter().zip(&e.criteria) {
        let mut row = prefix.to_vec();
        row.push(case.id.clone());
        row.extend(j6(c));
        let _ = writeln!(csv, "{}", row.join(","));
    }
    let mut row = prefix.to_vec();
    row.push("worst".into());
    row.extend(j6(&e.worst()));
    let _ = writeln!(csv, "{}", row.join(","));
}

fn write_file(path: PathBuf, text: &str, files: &mut Files) -> Result<(), String> {
    std::fs::write(&path, text).map_err(|e| format!("{}: {e}", path.display()))?;
    files.push(path);
    Ok(())
}

/// Write the study into `out`; `note` (the command, the settings) heads the markdown files.
pub fn write(o: &Outcome, out: &Path, note: &str) -> Result<Files, String> {
    std::fs::create_dir_all(out).map_err(|e| format!("{}: {e}", out.display()))?;
    let mut files = Vec::new();
    let mut csv = String::from(
        "candidate,q_accel,q_drift,q_velocity,r_force,gamma_g,modes,sensors,accel_profile,drift_profile,ground_noise,force_profile,saturation,case,J1,J2,J3,J4,J5,J6\n",
    );
    let mut md = format!(
        "# LQG weight study: the active system's worst case over {} cases\n\n{note}\n\n\
         Admissible: J1, J2, J4 and J5 below 1 in every case. Excess: the sum over the cases \
         of max(0, J − 1) for J1, J2, J4, J5 (0 when admissible); margin: their largest value \
         over the cases. The chosen candidate has the smallest excess, then margin.\n\n\
         | # | q | q_drift | q_velocity | r | γ_g | modes | sensors | accel profile | drift profile | ground noise | force profile | saturation | {} | excess | margin | admissible |\n\
         |---|---|---|---|---|---|---|---|---|---|---|---|---|{}---|---|---|\n",
        o.cases.len(),
        J.join(" | "),
        "---|".repeat(6)
    );
    for (k, (c, e)) in o.candidates.iter().enumerate() {
        let w = &c.design.weights;
        let prefix = vec![
            (c.index + 1).to_string(),
            format!("{:e}", w.q_accel),
            format!("{:e}", w.q_drift),
            format!("{:e}", w.q_velocity),
            w.r_force.to_string(),
            w.gamma_g.to_string(),
            c.design.n_modes.to_string(),
            c.sensors.clone(),
            c.accel_profile.clone(),
            c.drift_profile.clone(),
            w.ground_noise.to_string(),
            c.force_profile.clone(),
            if c.design.saturation == 1 {
                "scale"
            } else {
                "clip"
            }
            .to_string(),
        ];
        per_case_rows(&prefix, e, o, &mut csv);
        let chosen = o.chosen == Some(k);
        let mut cells = prefix.clone();
        cells.extend(j6(&e.worst()));
        cells.push(format!("{:.4}", e.excess()));
        cells.push(format!("{:.4}", e.margin()));
        cells.push(
            match (e.admissible(), chosen) {
                (_, true) => "**chosen**",
                (true, false) => "yes",
                _ => "no",
            }
            .into(),
        );
        let _ = writeln!(md, "| {} |", cells.join(" | "));
    }
    if let Some(k) = o.chosen {
        let e = &o.candidates[k].1;
        let _ = writeln!(
            md,
            "\nChosen: candidate {} ({}), excess {:.4}, max(J1, J2, J4, J5) = {:.4}: {}.",
            k + 1,
            label(&o.candidates[k].0),
            e.excess(),
            e.margin(),
            if e.admissible() {
                "admissible"
            } else {
                "NOT admissible (no candidate of the grid is)"
            }
        );
    }
    write_file(out.join("candidates.csv"), &csv, &mut files)?;
    write_file(out.join("candidates.md"), &md, &mut files)?;
    if !o.laws.is_empty() {
        let mut csv = String::from("system,design,case,J1,J2,J3,J4,J5,J6\n");
        let mut md = format!(
            "# Semi-active laws with the first candidate's and the chosen primary controller\n\n\
             {note}\n\nWorst case over {} cases.\n\n| system | design | {} |\n|---|---|{}\n",
            o.cases.len(),
            J.join(" | "),
            "---|".repeat(6)
        );
        for (v, first, new) in &o.laws {
            for (name, e) in [("candidate 1", Some(first)), ("chosen", new.as_ref())] {
                let Some(e) = e else { continue };
                per_case_rows(&[v.name().into(), name.into()], e, o, &mut csv);
                let _ = writeln!(
                    md,
                    "| {} | {name} | {} |",
                    v.name(),
                    j6(&e.worst()).join(" | ")
                );
            }
        }
        write_file(out.join("laws.csv"), &csv, &mut files)?;
        write_file(out.join("laws.md"), &md, &mut files)?;
    }
    Ok(files)
}
