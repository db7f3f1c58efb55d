//! The weight study of the LQG primary controller (`cosim lqg-weights`): every candidate
//! design — a point of the grid over the weights (q on the floor accelerations, q_d on the
//! storey drifts, q_v on the storey drift velocities, r on the per-device forces), the Kalman
//! filter's γ_g, the design model's modes and the accelerometer floors — drives the active
//! system (ideal 1000 kN actuators, [`crate::benchmark::systems::ACTIVE`]) of the monolithic
//! reference ([`crate::reference`]) through the ten benchmark cases and the synthetic motion
//! of `cosim demo semi-active` (intensities 0.5, 1.0, 1.5).
//!
//! For each candidate and case: J1–J6 (normalised by the uncontrolled responses: the
//! normalisers file for the records, the uncontrolled reference on the same synthetic
//! motion), the worst case over all cases, and whether it is **admissible**: J1, J2, J4 and
//! J5 below 1 in every case. The chosen design is the candidate with the smallest **excess**
//! `Σ_cases Σ_{J1,J2,J4,J5} max(0, J − 1)` (0 exactly for the admissible ones), then the
//! smallest **margin** `max(J1, J2, J4, J5)` over the cases, ties to the earlier candidate;
//! the tables say whether it is admissible. Optionally the semi-active
//! laws (COC, MCOC, MaxMin, …: the same primary controller) run with the first candidate
//! (put the old design first) and the chosen one.

mod profile;
mod report;

pub use report::{write, Files};

use crate::benchmark::systems::{Variant, ACTIVE};
use crate::benchmark::{Case, CaseResult};
use crate::evaluation::{self as ev, Criteria, Normalisers};
use crate::reference::control::Design;
use crate::reference::{run_case, Settings};
use controller::{Weights, N};
use std::path::PathBuf;

pub use profile::Profile;

/// A named set of accelerometer floors.
#[derive(Debug, Clone, PartialEq)]
pub struct SensorSet {
    /// Name in the tables (`even`, `all`, `quarters` or the floors joined by `-`).
    pub name: String,
    /// Accelerometer on floor i (index i − 1).
    pub mask: [bool; N],
}

impl SensorSet {
    /// `even` (2, 4, …, 20: the benchmark's ten), `all` (1…20), `quarters` (4, 8, 12, 16, 20:
    /// the placement study's five), or floors joined by `-` (`5-10-15-20`).
    pub fn parse(s: &str) -> Result<Self, String> {
        let floors: Vec<usize> = match s {
            "even" => (2..=N).step_by(2).collect(),
            "all" => (1..=N).collect(),
            "quarters" => (4..=N).step_by(4).collect(),
            other => other
                .split('-')
                .map(|f| match f.trim().parse::<usize>() {
                    Ok(k) if (1..=N).contains(&k) => Ok(k),
                    _ => Err(format!(
                        "sensor set {other:?}: {f:?} is not a floor 1…20 (or use even, all, quarters)"
                    )),
                })
                .collect::<Result<_, _>>()?,
        };
        let mut mask = [false; N];
        for f in floors {
            mask[f - 1] = true;
        }
        Ok(Self {
            name: s.to_string(),
            mask,
        })
    }
}

/// The grid: every combination of the lists is a candidate.
#[derive(Debug, Clone, PartialEq)]
pub struct Grid {
    /// Weights on the floor accelerations.
    pub q_accel: Vec<f64>,
    /// Weights on the storey drifts.
    pub q_drift: Vec<f64>,
    /// Weights on the storey drift velocities.
    pub q_velocity: Vec<f64>,
    /// Weights on the per-device forces.
    pub r_force: Vec<f64>,
    /// Kalman filter intensity ratios.
    pub gamma_g: Vec<f64>,
    /// Modes of the design model.
    pub modes: Vec<usize>,
    /// Accelerometer floors.
    pub sensors: Vec<SensorSet>,
    /// Multipliers of q on the floors.
    pub accel_profile: Vec<Profile>,
    /// Multipliers of q_d (and q_v) on the storeys.
    pub drift_profile: Vec<Profile>,
    /// Ground accelerometer noise intensities relative to a floor accelerometer's (0: ẍ_g not
    /// measured).
    pub ground_noise: Vec<f64>,
    /// Multipliers of r on the storeys' devices.
    pub force_profile: Vec<Profile>,
    /// Active saturations (the controller's `saturation`: 0 clip per storey, 1 one scale).
    pub saturation: Vec<i32>,
}

/// One candidate design.
#[derive(Debug, Clone, PartialEq)]
pub struct Candidate {
    /// Position in the grid (0-based).
    pub index: usize,
    /// The design.
    pub design: Design,
    /// Name of its sensor set.
    pub sensors: String,
    /// Name of its acceleration profile.
    pub accel_profile: String,
    /// Name of its drift profile.
    pub drift_profile: String,
    /// Name of its force profile.
    pub force_profile: String,
}

impl Grid {
    /// The candidates in grid order (saturations, force profiles, ground noise, drift
    /// profiles, acceleration profiles, sensor sets outermost, q_accel innermost).
    pub fn candidates(&self) -> Vec<Candidate> {
        // lengths of the dimensions, outermost first; the index of each in a candidate is
        // the mixed-radix digit of its position
        let dims = [
            self.saturation.len(),
            self.force_profile.len(),
            self.ground_noise.len(),
            self.drift_profile.len(),
            self.accel_profile.len(),
            self.sensors.len(),
            self.modes.len(),
            self.gamma_g.len(),
            self.r_force.len(),
            self.q_velocity.len(),
            self.q_drift.len(),
            self.q_accel.len(),
        ];
        let total: usize = dims.iter().product();
        (0..total)
            .map(|index| {
                let mut d = [0usize; 12];
                let mut rest = index;
                for (k, &n) in dims.iter().enumerate().rev() {
                    d[k] = rest % n;
                    rest /= n;
                }
                let (fp, dp, ap, s) = (
                    &self.force_profile[d[1]],
                    &self.drift_profile[d[3]],
                    &self.accel_profile[d[4]],
                    &self.sensors[d[5]],
                );
                Candidate {
                    index,
                    design: Design {
                        weights: Weights {
                            q_accel: self.q_accel[d[11]],
                            r_force: self.r_force[d[8]],
                            gamma_g: self.gamma_g[d[7]],
                            q_drift: self.q_drift[d[10]],
                            q_velocity: self.q_velocity[d[9]],
                            accel_profile: ap.values,
                            drift_profile: dp.values,
                            force_profile: fp.values,
                            ground_noise: self.ground_noise[d[2]],
                        },
                        n_modes: self.modes[d[6]],
                        sensors: s.mask,
                        saturation: self.saturation[d[0]],
                    },
                    sensors: s.name.clone(),
                    accel_profile: ap.name.clone(),
                    drift_profile: dp.name.clone(),
                    force_profile: fp.name.clone(),
                }
            })
            .collect()
    }
}

/// What the study runs on.
#[derive(Debug, Clone)]
pub struct Inputs {
    /// The reference's settings (step, control step, records, TSKInv model, layout); the
    /// design is replaced by each candidate's.
    pub settings: Settings,
    /// The cases (records and synthetic ones: [`Case::file`] empty).
    pub cases: Vec<Case>,
    /// The uncontrolled normalisers of each case.
    pub normalisers: Vec<Normalisers>,
    /// Semi-active laws run with the reference and the chosen design (codes of
    /// [`controller::Law`]).
    pub laws: Vec<i32>,
}

/// One system with one design through every case.
#[derive(Debug, Clone)]
pub struct Evaluated {
    /// The system.
    pub variant: Variant,
    /// J1–J17 per case (in the order of [`Inputs::cases`]).
    pub criteria: Vec<Criteria>,
    /// Wall time of the runs \[s\].
    pub wall: f64,
}

/// The J indices (0-based) that must stay below 1: J1, J2, J4, J5.
pub const BOUNDED: [usize; 4] = [0, 1, 3, 4];

impl Evaluated {
    /// The worst case over the cases of J1–J17.
    pub fn worst(&self) -> Criteria {
        ev::worst_case(&self.criteria)
    }

    /// `max(J1, J2, J4, J5)` over the cases.
    pub fn margin(&self) -> f64 {
        let w = self.worst();
        BOUNDED
            .iter()
            .map(|&j| w[j])
            .fold(f64::NEG_INFINITY, f64::max)
    }

    /// `Σ max(0, J − 1)` of J1, J2, J4, J5 over the cases.
    pub fn excess(&self) -> f64 {
        self.criteria
            .iter()
            .flat_map(|c| BOUNDED.iter().map(move |&j| (c[j] - 1.0).max(0.0)))
            .sum()
    }

    /// J1, J2, J4 and J5 below 1 in every case.
    pub fn admissible(&self) -> bool {
        self.margin() < 1.0
    }
}

/// The study's outcome.
#[derive(Debug, Clone)]
pub struct Outcome {
    /// Every candidate with its active system's criteria.
    pub candidates: Vec<(Candidate, Evaluated)>,
    /// Index of the chosen candidate (the smallest excess, then margin; see
    /// [`Evaluated::admissible`]).
    pub chosen: Option<usize>,
    /// The semi-active laws with the first candidate's design and with the chosen one (when
    /// there is one): (law, first, chosen).
    pub laws: Vec<(Variant, Evaluated, Option<Evaluated>)>,
    /// The cases.
    pub cases: Vec<Case>,
}

/// Run `variant` with `design` through every case of `inputs` (one thread).
pub fn evaluate(variant: Variant, design: &Design, inputs: &Inputs) -> Result<Evaluated, String> {
    let mut s = inputs.settings.clone();
    s.design = *design;
    let mut criteria = Vec::with_capacity(inputs.cases.len());
    let mut wall = 0.0;
    for (case, n) in inputs.cases.iter().zip(&inputs.normalisers) {
        let r: CaseResult = run_case(variant, case, &s)
            .map_err(|e| format!("{} {}: {e}", variant.name(), case.id))?;
        wall += r.wall;
        criteria.push(r.criteria(n));
    }
    Ok(Evaluated {
        variant,
        criteria,
        wall,
    })
}

/// The candidate with the smallest excess, then margin (module docs); None only without
/// candidates.
pub fn choose(candidates: &[(Candidate, Evaluated)]) -> Option<usize> {
    let key = |e: &Evaluated| (e.excess(), e.margin());
    candidates
        .iter()
        .enumerate()
        .min_by(|a, b| {
            let (ka, kb) = (key(&a.1 .1), key(&b.1 .1));
            ka.0.total_cmp(&kb.0).then(ka.1.total_cmp(&kb.1))
        })
        .map(|(k, _)| k)
}

/// Uncontrolled normalisers of `cases` from the reference (used for the synthetic cases).
pub fn uncontrolled_normalisers(cases: &[Case], s: &Settings) -> Result<Vec<Normalisers>, String> {
    cases
        .iter()
        .map(|c| {
            run_case(Variant::Uncontrolled, c, s)
                .map(|r| ev::normalisers_from(&r.responses))
                .map_err(|e| format!("uncontrolled {}: {e}", c.id))
        })
        .collect()
}

/// Run the study: every candidate of `grid` (active system), then the semi-active laws with
/// the first and the chosen design. `progress` gets one line per evaluation.
pub fn run(
    grid: &Grid,
    inputs: &Inputs,
    mut progress: impl FnMut(&str),
) -> Result<Outcome, String> {
    let cands = grid.candidates();
    if cands.is_empty() {
        return Err("the grid has no candidate (an empty list)".into());
    }
    let active = Variant::Controlled(ACTIVE);
    let total = cands.len();
    let mut done = Vec::with_capacity(cands.len());
    for c in cands {
        let e = evaluate(active, &c.design, inputs)?;
        let w = e.worst();
        progress(&format!(
            "[{}/{}] {}: worst J1 {:.3} J2 {:.3} J4 {:.3} J5 {:.3}{} ({:.1} s)",
            c.index + 1,
            total,
            label(&c),
            w[0],
            w[1],
            w[3],
            w[4],
            if e.admissible() { " admissible" } else { "" },
            e.wall
        ));
        done.push((c, e));
    }
    let chosen = choose(&done);
    let mut laws = Vec::new();
    for &law in &inputs.laws {
        let v = Variant::Controlled(law);
        let first = evaluate(v, &done[0].0.design, inputs)?;
        let new = match chosen {
            Some(k) => Some(evaluate(v, &done[k].0.design, inputs)?),
            None => None,
        };
        progress(&format!(
            "{}: worst J2 {:.3} with candidate 1, {} with the chosen one",
            v.name(),
            first.worst()[1],
            new.as_ref()
                .map_or("-".into(), |e| format!("{:.3}", e.worst()[1]))
        ));
        laws.push((v, first, new));
    }
    Ok(Outcome {
        candidates: done,
        chosen,
        laws,
        cases: inputs.cases.clone(),
    })
}

/// `q=… qd=… qv=… r=… γ=… modes=… sensors=…`, then the profiles and the ground noise
/// when not the defaults.
pub fn label(c: &Candidate) -> String {
    let w = &c.design.weights;
    let mut s = format!(
        "q={:e} qd={:e} qv={:e} r={} gamma={} modes={} sensors={}",
        w.q_accel, w.q_drift, w.q_velocity, w.r_force, w.gamma_g, c.design.n_modes, c.sensors
    );
    if c.accel_profile != "flat" {
        s += &format!(" accel-profile={}", c.accel_profile);
    }
    if c.drift_profile != "flat" {
        s += &format!(" drift-profile={}", c.drift_profile);
    }
    if c.force_profile != "flat" {
        s += &format!(" force-profile={}", c.force_profile);
    }
    if w.ground_noise > 0.0 {
        s += &format!(" ground-noise={}", w.ground_noise);
    }
    if c.design.saturation != 0 {
        s += " saturation=scale";
    }
    s
}

/// The default output folder of the study.
pub fn default_out() -> PathBuf {
    PathBuf::from("out/lqg-weights")
}
