//! The files of a finished campaign:
//!
//! - `fronts.csv`: the first front of every generation (also `fronts/gen-NNNN.csv`);
//! - `front.csv`: the final front, one row per layout (J1–J3, devices of storeys 1…20);
//! - `picks.csv`: the picks of [`super::picks`] with their layouts;
//! - `failures.csv`: every layout whose evaluation failed, with its error;
//! - `hypervolume.csv`: the hypervolume of every generation's first front and its change
//!   ([`super::hypervolume`]; the convergence of the campaign);
//! - `fronts.png`: J1 vs J3 and J2 vs J3 of the final front (one colour per layout, the
//!   same in both panels; picks as squares, the reference as a star);
//! - `picks-layout.png`: devices per storey of the four picks;
//! - `criteria/`: J1–J17 of the picks (`table.md`, `table.csv` of the benchmark's report),
//!   in the campaign's system and, as the cross-check, in the other one (actuator-optimal
//!   layouts with MR dampers and vice versa).

use super::campaign::{first_front, front_header, Campaign};
use super::chromosome::{key, Layout};
use super::evaluate::{Evaluator, Outcome};
use super::plots;
use crate::benchmark::write_outputs;
use std::path::PathBuf;

/// J1–J3 of the evaluated rows of a `fronts/gen-NNNN.csv` (columns generation, J1, J2, J3,
/// status, …).
fn front_points(text: &str) -> Vec<[f64; 3]> {
    text.lines()
        .skip(1)
        .filter_map(|l| {
            let v: Vec<&str> = l.split(',').collect();
            let j = |k: usize| v.get(k).and_then(|x| x.parse::<f64>().ok());
            (v.get(4) == Some(&"ok")).then_some(())?;
            Some([j(1)?, j(2)?, j(3)?])
        })
        .collect()
}

/// Write everything but the criteria; returns the files.
pub fn write_front_files(
    c: &Campaign,
    reference: Option<[f64; 3]>,
) -> Result<Vec<PathBuf>, String> {
    let dir = &c.files.dir;
    let mut files = Vec::new();
    let mut all = front_header();
    let mut gens: Vec<Vec<[f64; 3]>> = Vec::new();
    for g in 0..=c.state.generation {
        let path = c.files.front(g);
        let text = std::fs::read_to_string(&path).map_err(|e| {
            format!(
                "{}: {e} (every generation's front is kept in fronts/ for fronts.csv)",
                path.display()
            )
        })?;
        all.extend(text.lines().skip(1).map(|l| format!("{l}\n")));
        gens.push(front_points(&text));
    }
    let front = first_front(&c.state.population);
    let mut fr = front_header().replacen("generation,", "", 1);
    for (l, f) in &front {
        fr += &format!("{},{},{},ok,{}\n", f[0], f[1], f[2], key(l));
    }
    let mut fails = String::from("layout,error\n");
    for (l, o) in &c.state.memo {
        if let Outcome::Failed(e) = o {
            fails += &format!("\"{}\",\"{}\"\n", key(l), e.replace('"', "'"));
        }
    }
    let mut pk = String::from("pick,devices,J1,J2,J3,genes,layout\n");
    let picked = super::picks::picks(&front);
    if let Some(p) = &picked {
        for (name, (l, f)) in super::picks::NAMES.iter().zip(p) {
            let genes: Vec<String> = super::chromosome::genes_of(l)
                .iter()
                .map(u32::to_string)
                .collect();
            pk += &format!(
                "{name},{},{},{},{},{},\"{}\"\n",
                l.iter().sum::<u32>(),
                f[0],
                f[1],
                f[2],
                genes.join(" "),
                key(l)
            );
        }
    }
    let hv = super::hypervolume::series(&gens);
    if let Some(ch) = hv
        .as_ref()
        .and_then(|(_, h)| super::hypervolume::change_over_last(h, 10))
    {
        eprintln!(
            "place: hypervolume of the first front changed by {:+.2} % over the last 10 generations (hypervolume.csv)",
            100.0 * ch
        );
    }
    for (name, text) in [
        ("fronts.csv", all),
        ("front.csv", fr),
        ("failures.csv", fails),
        ("picks.csv", pk),
        (
            "hypervolume.csv",
            super::hypervolume::table(&gens, hv.as_ref()),
        ),
    ] {
        let p = dir.join(name);
        std::fs::write(&p, text).map_err(|e| format!("{}: {e}", p.display()))?;
        files.push(p);
    }
    let title = format!(
        "{} {} ({}), final front",
        c.settings.devices,
        match c.settings.kind {
            super::evaluate::Kind::Active => "actuators",
            super::evaluate::Kind::SemiActive => "MR dampers",
        },
        c.settings.kind.name()
    );
    let pick_layouts: Vec<(String, Layout, [f64; 3])> = picked
        .iter()
        .flat_map(|p| {
            super::picks::NAMES
                .iter()
                .zip(p)
                .map(|(n, (l, f))| (n.to_string(), *l, *f))
        })
        .collect();
    let fronts = vec![plots::FrontSet {
        label: format!("{} devices", c.settings.devices),
        points: front.clone(),
    }];
    let p = dir.join("fronts.png");
    plots::fronts_png(&p, &title, &fronts, &pick_layouts, reference)?;
    files.push(p);
    if !pick_layouts.is_empty() {
        let p = dir.join("picks-layout.png");
        plots::layouts_png(
            &p,
            &format!("{title}: devices per storey of the picks"),
            &pick_layouts,
        )?;
        files.push(p);
    }
    Ok(files)
}

/// J1–J17 of the picks in the campaign's system and the other one (`criteria/`), cases on
/// `jobs` threads.
pub fn write_criteria(c: &Campaign, jobs: usize) -> Result<Vec<PathBuf>, String> {
    let front = first_front(&c.state.population);
    let Some(p) = super::picks::picks(&front) else {
        return Ok(Vec::new());
    };
    let mut systems = Vec::new();
    for ev in [c.ev.clone(), c.ev.with_kind(c.ev.kind.other())] {
        for (name, (l, _)) in super::picks::NAMES.iter().zip(&p) {
            let r = criteria_parallel(&ev, l, jobs)?;
            systems.push((format!("{name} ({})", ev.kind.name()), r));
        }
    }
    let header = format!(
        "# J1–J17 of the picks\n\nCampaign `{}`: {} devices, {}; each pick run in the campaign's \
         system and, as the cross-check, in the other one.\n\n",
        c.files.dir.display(),
        c.settings.devices,
        c.settings.kind.name()
    );
    let mut body = String::from("| pick | layout (storeys 1-20) |\n|---|---|\n");
    for (name, (l, _)) in super::picks::NAMES.iter().zip(&p) {
        body += &format!("| {name} | {} |\n", key(l));
    }
    write_outputs(
        &c.files.dir.join("criteria"),
        &systems,
        &c.ev.normalisers,
        &(header + &body + "\n"),
    )
}

/// The case results of one layout (one design), cases on `jobs` threads, in case order.
pub fn criteria_parallel(
    ev: &Evaluator,
    l: &Layout,
    jobs: usize,
) -> Result<Vec<crate::benchmark::CaseResult>, String> {
    use std::sync::atomic::{AtomicUsize, Ordering};
    let n = ev.cases.len();
    let design = ev.design(l)?;
    let next = AtomicUsize::new(0);
    let slots = std::sync::Mutex::new((0..n).map(|_| None).collect::<Vec<_>>());
    std::thread::scope(|s| {
        for _ in 0..jobs.clamp(1, n.max(1)) {
            s.spawn(|| loop {
                let k = next.fetch_add(1, Ordering::SeqCst);
                if k >= n {
                    break;
                }
                let r = ev.run_case_with(l, k, &design);
                slots.lock().expect("no panic while holding")[k] = Some(r);
            });
        }
    });
    slots
        .into_inner()
        .expect("no panic while holding")
        .into_iter()
        .map(|r| r.expect("every case ran"))
        .collect()
}
