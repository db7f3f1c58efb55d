//! The number-of-devices loop: run a campaign for n devices, take its trade-off point, and
//! compare it with the reference J1–J3 (the allowable limits). While the trade-off point
//! meets the reference (every Jₖ ≤ Jₖ,max) the count is lowered by `step`; if the first count
//! does not meet it, the count is raised instead. The answer is the smallest count tried whose
//! trade-off point meets the reference. Each count is its own resumable campaign in
//! `devices-NN/`, so a killed loop resumes where it stopped.

use super::backend::Backend;
use super::campaign::{first_front, Campaign, Settings};
use super::evaluate::Evaluator;
use super::plots::{fronts_png, FrontSet};
use std::path::{Path, PathBuf};

/// The loop's plan.
#[derive(Debug, Clone)]
pub struct Plan {
    /// First count.
    pub start: usize,
    /// Change per step.
    pub step: usize,
    /// Smallest count tried.
    pub min: usize,
    /// Largest count tried.
    pub max: usize,
    /// J1,max, J2,max, J3,max.
    pub reference: [f64; 3],
}

/// One count's result.
#[derive(Debug, Clone)]
pub struct Step {
    /// Devices.
    pub devices: usize,
    /// Trade-off point.
    pub trade_off: Option<[f64; 3]>,
    /// It meets the reference.
    pub meets: bool,
}

/// The loop's result: every count tried, the answer, the files written.
pub type Outcome = (Vec<Step>, Option<usize>, Vec<PathBuf>);

/// Run the loop; `each(campaign)` writes a campaign's outputs once it is finished.
pub fn count(
    plan: &Plan,
    template: &Settings,
    ev: &Evaluator,
    backend: &mut Backend,
    out: &Path,
    each: &dyn Fn(&Campaign) -> Result<(), String>,
) -> Result<Outcome, String> {
    let mut steps: Vec<Step> = Vec::new();
    let mut fronts = Vec::new();
    let mut n = plan.start;
    let mut answer: Option<usize> = None;
    loop {
        let dir = out.join(format!("devices-{n:02}"));
        let mut c = if dir.join("state.txt").is_file() {
            Campaign::resume(ev, &dir, Some(template.generations))?
        } else {
            let s = Settings {
                devices: n,
                ..template.clone()
            };
            Campaign::create(s, ev, &dir, false)?
        };
        if !c.finished() {
            c.run(backend)?;
        }
        each(&c)?;
        let front = first_front(&c.state.population);
        let trade_off = super::picks::picks(&front).map(|p| p[0].1);
        let meets = trade_off.is_some_and(|t| t.iter().zip(&plan.reference).all(|(a, b)| a <= b));
        eprintln!(
            "place count: {n} devices: trade-off {} -> {}",
            trade_off.map_or("none".into(), |t| format!(
                "{:.4} {:.4} {:.4}",
                t[0], t[1], t[2]
            )),
            if meets {
                "meets the reference"
            } else {
                "does not meet the reference"
            }
        );
        steps.push(Step {
            devices: n,
            trade_off,
            meets,
        });
        fronts.push(FrontSet {
            label: format!("{n} devices"),
            points: front,
        });
        let tried = |k: usize| steps.iter().any(|s| s.devices == k);
        if meets {
            answer = Some(answer.map_or(n, |a: usize| a.min(n)));
            if n < plan.min + plan.step || tried(n - plan.step) {
                break;
            }
            n -= plan.step;
        } else {
            if answer.is_some() || n + plan.step > plan.max || tried(n + plan.step) {
                break;
            }
            n += plan.step;
        }
    }
    let mut csv = String::from("devices,J1,J2,J3,meets_reference\n");
    for s in &steps {
        let t = s.trade_off.unwrap_or([f64::NAN; 3]);
        csv += &format!("{},{},{},{},{}\n", s.devices, t[0], t[1], t[2], s.meets);
    }
    let p = out.join("count.csv");
    std::fs::write(&p, csv).map_err(|e| format!("{}: {e}", p.display()))?;
    let png = out.join("fronts.png");
    fronts_png(
        &png,
        "final fronts by number of devices (trade-off points as squares)",
        &fronts,
        &steps
            .iter()
            .filter_map(|s| s.trade_off.map(|t| (String::new(), [0; 20], t)))
            .collect::<Vec<_>>(),
        Some(plan.reference),
    )?;
    Ok((steps, answer, vec![p, png]))
}
