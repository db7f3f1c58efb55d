//! J1–J17 of many layouts at once: every layout of a finished campaign's front (or a list of
//! layouts) run through the campaign's system on every case, each with its own LQG design
//! ([`Evaluator::criteria`]), reduced to the worst case over the cases,
//!
//! Jₖ,max = max over cases c of Jₖ(c)   (k = 1…17),
//!
//! and checked against a set of criteria that must all stay below 1 (for instance J1, J2, J4
//! and J5: peak drift, peak acceleration and their RMS counterparts, every one lower than
//! without control). The campaign optimised J1–J3 only; this tells which of its layouts also
//! keep the other responses down.
//!
//! With `--seeds N` each case's responses are the medians over the controller's noise seeds
//! 1…N (the switching laws' peak accelerations are random variables of the noise).
//!
//! Files (`--out`): `assess.csv` (one row per layout: the worst-case J1–J17, the devices of
//! storeys 1…20 and whether the chosen criteria are all below 1), `assess.md` (how it was
//! made and the layouts that meet the condition, best first by the largest of the chosen
//! criteria) and `assess.png` (J2 against J1 and J5 against J4, one point per layout, those
//! that meet the condition in green).

use super::chromosome::{key, parse_layout, Layout};
use super::evaluate::{worst, Evaluator};
use super::report::criteria_parallel;
use crate::evaluation::Criteria;
use std::path::{Path, PathBuf};

/// The layouts of a front file (`front.csv` of a campaign: columns J1, J2, J3, status,
/// s1…s20; also a `fronts.csv` with a leading generation column), rows with status `ok`,
/// each layout once, in file order.
pub fn front_layouts(text: &str, origin: &str) -> Result<Vec<Layout>, String> {
    let mut lines = text.lines();
    let header: Vec<&str> = lines
        .next()
        .ok_or_else(|| format!("{origin}: empty file"))?
        .split(',')
        .map(str::trim)
        .collect();
    let col = |name: &str| header.iter().position(|h| *h == name);
    let status = col("status").ok_or_else(|| format!("{origin}: no `status` column"))?;
    let first = col("s1").ok_or_else(|| format!("{origin}: no `s1` column"))?;
    if header.len() < first + 20 || header[first + 19] != "s20" {
        return Err(format!("{origin}: expected columns s1…s20"));
    }
    let mut out: Vec<Layout> = Vec::new();
    for (k, line) in lines.enumerate() {
        if line.trim().is_empty() {
            continue;
        }
        let v: Vec<&str> = line.split(',').map(str::trim).collect();
        if v.get(status) != Some(&"ok") {
            continue;
        }
        let counts = v
            .get(first..first + 20)
            .ok_or_else(|| format!("{origin}, row {}: fewer than 20 storeys", k + 2))?
            .join(",");
        let l = parse_layout(&counts).map_err(|e| format!("{origin}, row {}: {e}", k + 2))?;
        if !out.contains(&l) {
            out.push(l);
        }
    }
    if out.is_empty() {
        return Err(format!("{origin}: no layout with status ok"));
    }
    Ok(out)
}

/// The front of a campaign folder (its `front.csv`) or a front file.
pub fn read_front(path: &Path) -> Result<Vec<Layout>, String> {
    let file = if path.is_dir() {
        path.join("front.csv")
    } else {
        path.to_path_buf()
    };
    let text = std::fs::read_to_string(&file).map_err(|e| {
        format!(
            "{}: {e} (a finished campaign's folder or its front.csv)",
            file.display()
        )
    })?;
    front_layouts(&text, &file.display().to_string())
}

/// The criteria J1…J17 named in `s` (e.g. `J1,J2,J4,J5`), as indices 0…16.
pub fn parse_criteria(s: &str) -> Result<Vec<usize>, String> {
    let mut out = Vec::new();
    for t in s.split(',').map(str::trim).filter(|t| !t.is_empty()) {
        let k = t
            .strip_prefix('J')
            .or_else(|| t.strip_prefix('j'))
            .and_then(|n| n.parse::<usize>().ok())
            .filter(|k| (1..=10).contains(k))
            .ok_or_else(|| format!("--below {t:?}: expected J1…J10 (the normalised responses)"))?;
        if !out.contains(&(k - 1)) {
            out.push(k - 1);
        }
    }
    if out.is_empty() {
        return Err("--below: no criterion given".into());
    }
    Ok(out)
}

/// One assessed layout.
#[derive(Debug, Clone)]
pub struct Assessed {
    /// Devices per storey.
    pub layout: Layout,
    /// Worst case over the cases of J1–J17, or the error of the run.
    pub worst: Result<Criteria, String>,
}

impl Assessed {
    /// The largest of the chosen criteria (∞ for a failed run).
    pub fn largest(&self, chosen: &[usize]) -> f64 {
        match &self.worst {
            Ok(j) => chosen.iter().map(|&k| j[k]).fold(0.0, f64::max),
            Err(_) => f64::INFINITY,
        }
    }

    /// Every chosen criterion below 1.
    pub fn meets(&self, chosen: &[usize]) -> bool {
        self.largest(chosen) < 1.0
    }
}

/// J1–J17 of every layout, layouts one after the other, each one's cases on `jobs` threads;
/// `progress(done, total)` after each layout. With `seeds` > 1 every case runs with the
/// controller's noise seeds 1…`seeds` and each response is the median over them
/// ([`crate::benchmark::seeds::medians`], as `cosim benchmark --seeds`); with 1 it is the
/// campaign's own run (the FMU's default seed), bit for bit.
pub fn assess(
    ev: &Evaluator,
    layouts: &[Layout],
    jobs: usize,
    seeds: u32,
    progress: &dyn Fn(usize, usize),
) -> Vec<Assessed> {
    let mut out = Vec::with_capacity(layouts.len());
    for (k, l) in layouts.iter().enumerate() {
        let results = if seeds <= 1 {
            criteria_parallel(ev, l, jobs)
        } else {
            (1..=seeds)
                .map(|s| {
                    let seed = i32::try_from(s).map_err(|_| format!("seed {s} beyond i32"))?;
                    criteria_parallel(&ev.with_seed(seed), l, jobs)
                })
                .collect::<Result<Vec<_>, _>>()
                .and_then(|runs| crate::benchmark::seeds::medians(&runs))
        };
        let worst = results.map(|r| worst(&r, &ev.normalisers));
        out.push(Assessed { layout: *l, worst });
        progress(k + 1, layouts.len());
    }
    out
}

/// `assess.csv`: J1…J17, s1…s20, `below` (yes/no), `error`.
pub fn csv(rows: &[Assessed], chosen: &[usize]) -> String {
    let js: Vec<String> = (1..=17).map(|k| format!("J{k}")).collect();
    let ss: Vec<String> = (1..=20).map(|k| format!("s{k}")).collect();
    let mut s = format!("{},{},below,error\n", js.join(","), ss.join(","));
    for r in rows {
        let (vals, err) = match &r.worst {
            Ok(j) => (
                j.iter()
                    .map(|v| v.to_string())
                    .collect::<Vec<_>>()
                    .join(","),
                String::new(),
            ),
            Err(e) => (vec!["NaN"; 17].join(","), e.replace([',', '\n'], ";")),
        };
        let yes = if r.meets(chosen) { "yes" } else { "no" };
        s += &format!("{vals},{},{yes},{err}\n", key(&r.layout));
    }
    s
}

fn names(chosen: &[usize]) -> Vec<String> {
    chosen.iter().map(|k| format!("J{}", k + 1)).collect()
}

/// `assess.md`: what was run and the layouts meeting the condition, best first.
pub fn markdown(rows: &[Assessed], chosen: &[usize], what: &str, cases: &str) -> String {
    let n = names(chosen);
    let mut s = format!(
        "# J1–J17 of {} layouts\n\n{what}; cases: {cases}; worst case over the cases.\n\n\
         Condition: {} all below 1 — met by **{} of {}** layouts ({} failed runs).\n\n",
        rows.len(),
        n.join(", "),
        rows.iter().filter(|r| r.meets(chosen)).count(),
        rows.len(),
        rows.iter().filter(|r| r.worst.is_err()).count(),
    );
    let mut order: Vec<&Assessed> = rows.iter().filter(|r| r.worst.is_ok()).collect();
    order.sort_by(|a, b| a.largest(chosen).total_cmp(&b.largest(chosen)));
    s += "Layouts by the largest of the chosen criteria (all layouts that meet the condition, \
          at least the best five):\n\n| devices per storey 1–20 | J1 | J2 | J3 | J4 | J5 | J6 | \
          J7 | J8 | J9 | J10 | largest chosen |\n|---|";
    s += &"---:|".repeat(11);
    s += "\n";
    for r in order
        .iter()
        .enumerate()
        .take_while(|(k, r)| *k < 5 || r.meets(chosen))
        .map(|(_, r)| r)
    {
        let j = r.worst.as_ref().expect("only runs that worked");
        let vals: Vec<String> = j[..10].iter().map(|v| format!("{v:.3}")).collect();
        s += &format!(
            "| {} | {} | {:.3} |\n",
            key(&r.layout),
            vals.join(" | "),
            r.largest(chosen)
        );
    }
    for r in rows {
        if let Err(e) = &r.worst {
            s += &format!("\nFailed: {}: {e}\n", key(&r.layout));
        }
    }
    s
}

/// Write `assess.csv`, `assess.md` and `assess.png` ([`super::plots::assess_png`]) into
/// `out`.
pub fn write(
    out: &Path,
    rows: &[Assessed],
    chosen: &[usize],
    what: &str,
    cases: &str,
) -> Result<Vec<PathBuf>, String> {
    std::fs::create_dir_all(out).map_err(|e| format!("{}: {e}", out.display()))?;
    let mut files = Vec::new();
    for (name, text) in [
        ("assess.csv", csv(rows, chosen)),
        ("assess.md", markdown(rows, chosen, what, cases)),
    ] {
        let p = out.join(name);
        std::fs::write(&p, text).map_err(|e| format!("{}: {e}", p.display()))?;
        files.push(p);
    }
    let points: Vec<([f64; 17], bool)> = rows
        .iter()
        .filter_map(|r| r.worst.as_ref().ok().map(|j| (*j, r.meets(chosen))))
        .collect();
    let png = out.join("assess.png");
    let title = format!(
        "{} layouts, worst case over the cases: green = {} below 1",
        rows.len(),
        names(chosen).join(", ")
    );
    super::plots::assess_png(&png, &title, &points)?;
    files.push(png);
    Ok(files)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn front_rows_with_status_ok_are_read_once_each() {
        let ss: Vec<String> = (1..=20).map(|k| format!("s{k}")).collect();
        let a = "1,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,1";
        let b = "0,0,2,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0";
        let text = format!(
            "J1,J2,J3,status,{}\n0.9,0.9,1,ok,{a}\n1000,1000,1000,failed,{b}\n0.8,1,1,ok,{b}\n\
             0.9,0.9,1,ok,{a}\n",
            ss.join(",")
        );
        let l = front_layouts(&text, "f").unwrap();
        assert_eq!(l.len(), 2);
        assert_eq!(key(&l[0]), a);
        assert_eq!(key(&l[1]), b);
        let with_gen = format!("generation,{}", text.replace('\n', "\n7,"));
        let with_gen = with_gen.trim_end_matches("7,");
        assert_eq!(front_layouts(with_gen, "f").unwrap(), l);
        assert!(front_layouts("J1,J2\n", "f")
            .unwrap_err()
            .contains("status"));
        let short = format!("J1,J2,J3,status,{}\n", ss[..19].join(","));
        assert!(front_layouts(&short, "f").unwrap_err().contains("s1…s20"));
        let none = format!("J1,J2,J3,status,{}\n1000,1,1,failed,{a}\n", ss.join(","));
        assert!(front_layouts(&none, "f").unwrap_err().contains("no layout"));
    }

    #[test]
    fn criteria_are_named_j1_to_j10() {
        assert_eq!(parse_criteria("J1,J2,J4,J5").unwrap(), vec![0, 1, 3, 4]);
        assert_eq!(parse_criteria("j10, J1,J1").unwrap(), vec![9, 0]);
        for bad in ["", "J0", "J11", "K1", "J1,x"] {
            assert!(parse_criteria(bad).is_err(), "{bad:?}");
        }
    }

    #[test]
    fn the_condition_is_strictly_below_one_and_failed_runs_never_meet_it() {
        let mut j = [0.5; 17];
        j[3] = 1.0;
        let l = [0u32; 20];
        let r = Assessed {
            layout: l,
            worst: Ok(j),
        };
        assert!(r.meets(&[0, 1, 4]));
        assert!(!r.meets(&[0, 3]));
        assert_eq!(r.largest(&[0, 3]), 1.0);
        let f = Assessed {
            layout: l,
            worst: Err("diverged, at t = 3".into()),
        };
        assert!(!f.meets(&[0]));
        let c = csv(&[r, f], &[0, 1]);
        let lines: Vec<&str> = c.lines().collect();
        assert_eq!(lines.len(), 3);
        assert!(lines[1].ends_with(",yes,"), "{}", lines[1]);
        assert!(lines[2].ends_with(",no,diverged; at t = 3"), "{}", lines[2]);
        assert_eq!(lines[0].split(',').count(), lines[2].split(',').count());
    }
}
