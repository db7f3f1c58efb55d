//! The loop's alarm table: `cosim monitor --cases LIST|all --seeds N [--jobs J]` runs the
//! monitored system (no run without the identifier) over the cases × seeds 1…N, each seed
//! setting the ambient prelude's, the controller's and the identifier's noise
//! ([`super::closed_loop::set_case`]), and scores each run's alarm against the frame's
//! truth ([`super::loop_score`]). Files: `runs.csv` (one row per run, the columns of
//! `alarm_score.csv`) and `table.md` (per case: truth class, peak loss, first active hinge,
//! detections, delay median / max from the first active hinge, missed, false alarms,
//! marginal runs alarmed; the layout of the offline table, [`super::campaign::table_of`]).

use super::alarm::Outcome;
use super::campaign::{table_of, Scored};
use super::closed_loop::MonitorCase;
use super::closed_loop::{identifier_every, identifier_names, run_system, set_case, truth_names};
use super::loop_report::rate_rows;
use super::loop_score::{self, HEADER};
use crate::benchmark::monitored::Builtin;
use crate::benchmark::{systems, Case};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;
use std::time::Instant;

/// What to run.
#[derive(Debug, Clone)]
pub struct TableSpec {
    /// The monitored system.
    pub system: Builtin,
    /// The cases.
    pub cases: Vec<Case>,
    /// Records folder (None: the synthetic motion).
    pub records: Option<PathBuf>,
    /// The seeds.
    pub seeds: Vec<u32>,
    /// Ambient prelude \[s\].
    pub prelude: f64,
    /// Stop before the record's end \[s\].
    pub stop_time: Option<f64>,
    /// Worker threads (≥ 1).
    pub jobs: usize,
    /// Progress lines on stderr.
    pub progress: bool,
}

/// One scored run of the table.
#[derive(Debug, Clone)]
pub struct TableRun {
    /// Its row of `runs.csv`.
    pub line: String,
    /// Its score (case index into [`TableSpec::cases`]).
    pub scored: Scored,
    /// Whether the alarm's baseline was complete at the record's start.
    pub ready_at_start: bool,
    /// Wall seconds of the run.
    pub wall: f64,
}

/// Run and score one case with one seed (the monitored system only).
pub fn run_one(mc: &MonitorCase, fmu_dir: &Path, case_index: usize) -> Result<TableRun, String> {
    let steps = systems::Steps::default();
    let mut s = mc.system.build(&systems::DEFAULT_LAYOUT, fmu_dir, steps);
    s.experiment.algorithm = Some(systems::DEFAULT_EXCHANGE);
    set_case(&mut s, mc)?;
    let (mut names, alarms) = identifier_names(&s)?;
    if !alarms {
        return Err(format!(
            "the identifier FMU in {} has no alarm outputs: nothing to score",
            fmu_dir.display()
        ));
    }
    let truth = truth_names();
    names.extend(truth.iter().cloned());
    let every = identifier_every(&s)?;
    let r = run_system(&s, &names, &truth, every, None)?;
    let rows = rate_rows(&r, every);
    let (line, t, a, o, ready) = loop_score::row(&r, &rows, mc.prelude, &mc.case.id, mc.seed)?;
    Ok(TableRun {
        line,
        scored: Scored {
            case: case_index,
            seed: u64::from(mc.seed.unwrap_or(0)),
            truth: t,
            alarm: a,
            outcome: o,
        },
        ready_at_start: ready,
        wall: r.wall,
    })
}

/// Every case × seed of `spec` on `spec.jobs` threads; the runs in the order of the cases,
/// then of the seeds. Progress (one line per finished run) on stderr.
pub fn run_all(spec: &TableSpec, fmu_dir: &Path) -> Result<Vec<TableRun>, String> {
    let tasks: Vec<(usize, u32)> = (0..spec.cases.len())
        .flat_map(|c| spec.seeds.iter().map(move |&s| (c, s)))
        .collect();
    let next = AtomicUsize::new(0);
    let done = AtomicUsize::new(0);
    let out: Mutex<Vec<Option<Result<TableRun, String>>>> =
        Mutex::new((0..tasks.len()).map(|_| None).collect());
    let t0 = Instant::now();
    let work = || loop {
        let i = next.fetch_add(1, Ordering::Relaxed);
        let Some(&(c, seed)) = tasks.get(i) else {
            break;
        };
        let mc = MonitorCase {
            system: spec.system,
            case: spec.cases[c].clone(),
            records: spec.records.clone(),
            stop_time: spec.stop_time,
            prelude: spec.prelude,
            seed: Some(seed),
            progress: false,
        };
        let r = run_one(&mc, fmu_dir, c);
        let failed = r.is_err();
        if spec.progress {
            let k = done.fetch_add(1, Ordering::Relaxed) + 1;
            let what = match &r {
                Ok(x) => {
                    let (name, d) = loop_score::outcome_name(x.scored.outcome);
                    let delay = if d.is_nan() {
                        String::new()
                    } else {
                        format!(", delay {d:.1} s")
                    };
                    format!(
                        "{name}{delay} (truth {:.3}, {}; {:.1} s wall)",
                        x.scored.truth.peak,
                        loop_score::class_name(x.scored.truth.class()),
                        x.wall
                    )
                }
                Err(e) => format!("failed: {e}"),
            };
            eprintln!(
                "[{k}/{}] {} seed {seed}: {what} [{:.0} s elapsed]",
                tasks.len(),
                mc.case.id,
                t0.elapsed().as_secs_f64()
            );
        }
        out.lock().expect("no panic")[i] = Some(r);
        if failed {
            // the others stop at their next task
            next.store(tasks.len(), Ordering::Relaxed);
        }
    };
    std::thread::scope(|sc| {
        for _ in 1..spec.jobs.max(1) {
            sc.spawn(work);
        }
        work();
    });
    let mut runs = Vec::new();
    for r in out.into_inner().expect("no panic").into_iter().flatten() {
        runs.push(r?);
    }
    if runs.len() != tasks.len() {
        return Err(format!("{} of {} runs done", runs.len(), tasks.len()));
    }
    Ok(runs)
}

/// `runs.csv`: the header of `alarm_score.csv` and one row per run.
pub fn runs_csv(runs: &[TableRun]) -> String {
    let mut s = format!("{HEADER}\n");
    for r in runs {
        s.push_str(&r.line);
        s.push('\n');
    }
    s
}

/// `table.md`: the table per case and its notes.
pub fn table_md(spec: &TableSpec, runs: &[TableRun], command: &str) -> String {
    let ids: Vec<String> = spec.cases.iter().map(|c| c.id.clone()).collect();
    let scored: Vec<Scored> = runs.iter().map(|r| r.scored).collect();
    let cold = runs.iter().filter(|r| !r.ready_at_start).count();
    let walls: Vec<f64> = runs.iter().map(|r| r.wall).collect();
    let mean = walls.iter().sum::<f64>() / walls.len().max(1) as f64;
    let max = walls.iter().copied().fold(0.0, f64::max);
    let falses_before = runs
        .iter()
        .filter(|r| {
            r.scored.outcome == Outcome::False
                && r.scored
                    .truth
                    .first_hinge
                    .is_none_or(|h| r.scored.alarm.time < h)
        })
        .count();
    format!(
        "# The damage alarm in the control loop: {} over {} cases × seeds {}\n\n\
         Made by `{command}`. Each seed sets the ambient prelude's noise, the controller's \
         accelerometer noise (when there is a controller) and the identifier's own sensor \
         noise; {} s of prelude; the \
         truth is the bare frame's windowed tangent f2 loss (docs/monitoring.md, \"Damage \
         alarm\"), the alarm is the FMU's own (its default settings).\n\n{}\n\
         Alarm baseline not complete at the record's start: {cold} of {} runs. False alarms \
         raised before the first active hinge (or with none): {falses_before}. Wall time per \
         run: mean {mean:.1} s, max {max:.1} s ({} threads).\n",
        spec.system.name(),
        spec.cases.len(),
        seeds_text(&spec.seeds),
        spec.prelude,
        table_of(&ids, &scored),
        runs.len(),
        spec.jobs
    )
}

fn seeds_text(s: &[u32]) -> String {
    match (s.first(), s.last()) {
        (Some(a), Some(b)) if s.len() > 1 && (b - a) as usize + 1 == s.len() => {
            format!("{a}–{b}")
        }
        _ => s.iter().map(u32::to_string).collect::<Vec<_>>().join(", "),
    }
}

/// Run the table and write `runs.csv` and `table.md` into `out`; returns the files and the
/// table text.
pub fn write(
    spec: &TableSpec,
    fmu_dir: &Path,
    out: &Path,
    command: &str,
) -> Result<(Vec<PathBuf>, String), String> {
    std::fs::create_dir_all(out).map_err(|e| format!("{}: {e}", out.display()))?;
    let runs = run_all(spec, fmu_dir)?;
    let mut files = Vec::new();
    let md = table_md(spec, &runs, command);
    for (name, text) in [("runs.csv", runs_csv(&runs)), ("table.md", md.clone())] {
        let f = out.join(name);
        std::fs::write(&f, text).map_err(|e| format!("writing {}: {e}", f.display()))?;
        files.push(f);
    }
    Ok((files, md))
}
