//! One layout through the benchmark: the controlled 20-storey system of [`system`] run on
//! every case of the campaign by [`crate::benchmark::run_case_peaks`] (our packed FMUs
//! through the master, in process; it records only what the peaks below need, and gives the
//! bits of the full [`crate::benchmark::run_case`], which the picks' J1–J17 use), and the
//! three objectives
//!
//! J₁ = max over cases of  max_{i,t} |dᵢ(t)|/hᵢ  / δ^max  (peak inter-storey drift ratio),
//! J₂ = max over cases of  max_{i,t} |ẍ_ai(t)|  / ẍ_a^max (peak floor acceleration),
//! J₃ = max over cases of  max_t |Σᵢ mᵢ ẍ_ai(t)| / F_b^max (peak base shear),
//!
//! each normalised by the uncontrolled response of the same case (the normalisers file, or
//! the uncontrolled system co-simulated on the same cases).
//!
//! The LQG is designed for every layout (`n_dev[i]` = the layout, accelerometers on floors
//! 4, 8, 12, 16 and 20 only), once per layout by [`super::design`] and handed to the
//! controller FMU of each case as its design file: active control drives ideal 1000 kN
//! actuators (`law` = active, forces clipped at nᵢ·1000 kN), semi-active control the same
//! LQG through clipped-optimal control (COC) of 1000 kN MR dampers.
//!
//! The co-simulations use the exchange of [`Evaluator::algorithm`] (`cosim place
//! --algorithm`; docs/placement.md has the measured choice).
//!
//! A run that fails (diverging, bad layout) is an [`Outcome::Failed`] with its message: the
//! campaign records it and gives it the objectives [`PENALTY`].

use super::chromosome::{key, Layout};
use super::design::{Designer, LayoutDesign};
use crate::benchmark::{self as bm, sources, systems, Case, CaseResult, Options};
use crate::evaluation::{self as ev, Normalisers};
use controller::Weights;
use cosim_master::algorithm::Algorithm;
use cosim_master::io::locate;
use cosim_master::system::{SystemSpec, Value};
use std::path::PathBuf;
use std::sync::Arc;

/// The accelerometer floors of the placement study.
pub const SENSORS: [usize; 5] = [4, 8, 12, 16, 20];
/// The capacity of one device \[N\].
pub const CAPACITY: f64 = 1e6;
/// The objectives given to a failed evaluation (every normalised J of a working layout is
/// far below it, so a failed layout is dominated by every other one).
pub const PENALTY: f64 = 1e3;

/// Which devices.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// Ideal actuators driven by the LQG.
    Active,
    /// MR dampers driven by LQG + COC.
    SemiActive,
}

impl Kind {
    /// `active` or `semi-active`.
    pub fn parse(s: &str) -> Result<Kind, String> {
        match s {
            "active" => Ok(Kind::Active),
            "semi-active" => Ok(Kind::SemiActive),
            _ => Err(format!("--kind {s:?}: expected active or semi-active")),
        }
    }

    /// The name `parse` reads.
    pub fn name(self) -> &'static str {
        match self {
            Kind::Active => "active",
            Kind::SemiActive => "semi-active",
        }
    }

    /// The other kind (for the cross-check).
    pub fn other(self) -> Kind {
        match self {
            Kind::Active => Kind::SemiActive,
            Kind::SemiActive => Kind::Active,
        }
    }

    fn law(self) -> i32 {
        match self {
            Kind::Active => systems::ACTIVE,
            Kind::SemiActive => 2, // COC
        }
    }
}

/// The LQG weights of the placement study (the controller's default, set explicitly so that
/// the design of [`super::design`] and the FMU's parameters agree by construction).
pub const WEIGHTS: Weights = Weights::DEFAULT;

/// The accelerometer mask of [`SENSORS`].
pub fn sensor_mask() -> [bool; controller::N] {
    std::array::from_fn(|i| SENSORS.contains(&(i + 1)))
}

/// The controlled system of `layout`: the benchmark builder's, with the placement study's
/// accelerometers, LQG weights and device capacity.
pub fn system(kind: Kind, layout: &Layout, fmu_dir: &std::path::Path, h: f64) -> SystemSpec {
    let mut s = systems::build(systems::Variant::Controlled(kind.law()), layout, fmu_dir, h);
    systems::set_accelerometers(&mut s, &sensor_mask()).expect("the controlled system has a frame");
    s.param(systems::CONTROLLER, "f_capacity", Value::Real(CAPACITY));
    for (name, v) in [
        ("q_weight", WEIGHTS.q_accel),
        ("r_weight", WEIGHTS.r_force),
        ("gamma_g", WEIGHTS.gamma_g),
        ("q_drift", WEIGHTS.q_drift),
        ("q_velocity", WEIGHTS.q_velocity),
    ] {
        s.param(systems::CONTROLLER, name, Value::Real(v));
    }
    s.name = format!("{}-{}", kind.name(), key(layout));
    s
}

/// Where the evaluation's inputs come from (the options of `cosim place`).
#[derive(Debug, Clone, Default)]
pub struct Sources {
    /// `--records DIR|synthetic` (None: `COSIM_RECORDS`, else synthetic).
    pub records: Option<String>,
    /// `all` or case ids.
    pub cases: String,
    /// `--fmus DIR`.
    pub fmus: Option<PathBuf>,
    /// `--normalisers FILE`.
    pub normalisers: Option<PathBuf>,
    /// Base step h \[s\].
    pub step: f64,
    /// The co-simulation exchange.
    pub algorithm: Algorithm,
    /// `--yield-scale S`: the frame's yield stresses × S ([`systems::set_yield_scale`]),
    /// normalised by the uncontrolled system of that frame (None: the benchmark frame).
    pub yield_scale: Option<f64>,
}

/// The result of one layout.
#[derive(Debug, Clone, PartialEq)]
pub enum Outcome {
    /// J1, J2, J3.
    Ok([f64; 3]),
    /// The error of the first failing case.
    Failed(String),
}

impl Outcome {
    /// The objectives the optimiser sees.
    pub fn objectives(&self) -> [f64; 3] {
        match self {
            Outcome::Ok(j) => *j,
            Outcome::Failed(_) => [PENALTY; 3],
        }
    }
}

/// Everything needed to evaluate layouts, resolved once.
#[derive(Debug, Clone)]
pub struct Evaluator {
    /// Actuators or MR dampers.
    pub kind: Kind,
    /// Folder of the packed FMUs.
    pub fmu_dir: PathBuf,
    /// Records folder (None: synthetic).
    pub records: Option<PathBuf>,
    /// The cases.
    pub cases: Vec<Case>,
    /// Normalisers file used (None: uncontrolled runs).
    pub normaliser_file: Option<PathBuf>,
    /// Uncontrolled normalisers per case.
    pub normalisers: Vec<Normalisers>,
    /// Base step \[s\].
    pub step: f64,
    /// The co-simulation exchange.
    pub algorithm: Algorithm,
    /// The LQG design of a layout (shared by clones).
    pub designer: Arc<Designer>,
    /// The controller's sensor-noise seed (None: the FMU's default, seed 1; the campaigns
    /// never set it).
    pub seed: Option<i32>,
    /// The frame's yield scale (None: the benchmark frame).
    pub yield_scale: Option<f64>,
}

impl Evaluator {
    /// Resolve `src` (the benchmark's search order for FMUs, records and normalisers); with
    /// synthetic motion or without a normalisers file the uncontrolled system is run once.
    pub fn new(kind: Kind, src: &Sources) -> Result<Evaluator, String> {
        let fmus = locate::fmus(src.fmus.as_deref())?;
        locate::require(
            &fmus,
            &[
                "building.fmu",
                "ground_motion.fmu",
                "controller.fmu",
                "mr_damper.fmu",
            ],
        )?;
        let fmu_dir = std::path::absolute(&fmus.path).map_err(|e| e.to_string())?;
        let (records, cases) = match sources::records(src.records.as_deref())? {
            sources::Records::Folder(d) => {
                let cases = bm::select(bm::ten_cases(), &src.cases)?;
                for c in &cases {
                    if !d.path.join(&c.file).is_file() {
                        return Err(format!("records folder {d} has no {}", c.file));
                    }
                }
                let p = std::path::absolute(&d.path).map_err(|e| e.to_string())?;
                (Some(p), cases)
            }
            sources::Records::Synthetic { .. } => {
                (None, bm::select(bm::synthetic_cases(), &src.cases)?)
            }
        };
        // another frame than the benchmark's is normalised by its own uncontrolled runs
        let yield_scale = match src.yield_scale {
            Some(x) => systems::yield_scale_option(x, src.normalisers.is_some())?,
            None => None,
        };
        let normaliser_file = match &records {
            Some(_) if yield_scale.is_none() => sources::normalisers(src.normalisers.as_deref())?
                .map(|f| std::path::absolute(f.path).map_err(|e| e.to_string()))
                .transpose()?,
            _ => None,
        };
        let mut e = Evaluator {
            kind,
            fmu_dir,
            records,
            cases,
            normaliser_file,
            normalisers: Vec::new(),
            step: src.step,
            algorithm: src.algorithm,
            designer: Arc::new(Designer::new(
                systems::STUDY_MODES as usize,
                sensor_mask(),
                WEIGHTS,
                src.step,
            )),
            seed: None,
            yield_scale,
        };
        let opts = e.options();
        let uncontrolled = match &e.normaliser_file {
            Some(_) => None,
            None => {
                let mut spec = systems::build(
                    systems::Variant::Uncontrolled,
                    &systems::DEFAULT_LAYOUT,
                    &e.fmu_dir,
                    e.step,
                );
                if let Some(x) = e.yield_scale {
                    systems::set_yield_scale(&mut spec, x)?;
                }
                Some(bm::run_cases(&spec, &opts)?)
            }
        };
        e.normalisers = bm::normalisers(&opts, uncontrolled.as_deref())?;
        Ok(e)
    }

    /// The same inputs for the other kind of device.
    pub fn with_kind(&self, kind: Kind) -> Evaluator {
        Evaluator {
            kind,
            ..self.clone()
        }
    }

    /// The same inputs with the controller's noise seed `seed`.
    pub fn with_seed(&self, seed: i32) -> Evaluator {
        Evaluator {
            seed: Some(seed),
            ..self.clone()
        }
    }

    fn options(&self) -> Options {
        Options {
            records: self.records.clone(),
            cases: self.cases.clone(),
            jobs: 1,
            normalisers: self.normaliser_file.clone(),
            algorithm: self.algorithm,
            progress: false,
        }
    }

    /// A fingerprint of the normalisers (FNV-1a 64 of their exact values, the `Debug` text
    /// of the f64s, which round-trips): a campaign's state records it, so that a resume with
    /// other normalisers (a normalisers file found from another working directory, or none
    /// and the uncontrolled runs instead) is refused instead of mixing objectives.
    pub fn normalisers_key(&self) -> String {
        let text = format!("{:?}", self.normalisers);
        let mut h: u64 = 0xcbf2_9ce4_8422_2325;
        for b in text.bytes() {
            h ^= u64::from(b);
            h = h.wrapping_mul(0x0000_0100_0000_01b3);
        }
        format!("fnv64:{h:016x}")
    }

    /// The arguments of `cosim place eval` that reproduce this evaluator in another process.
    pub fn eval_args(&self) -> Vec<String> {
        let mut a = vec![
            "--kind".to_string(),
            self.kind.name().into(),
            "--fmus".into(),
            self.fmu_dir.display().to_string(),
            "--records".into(),
            self.records
                .as_ref()
                .map_or("synthetic".into(), |p| p.display().to_string()),
            "--cases".into(),
            self.cases
                .iter()
                .map(|c| c.id.clone())
                .collect::<Vec<_>>()
                .join(","),
            "--step".into(),
            format!("{}", self.step),
            "--algorithm".into(),
            self.algorithm.name().into(),
        ];
        if let Some(it) = self.algorithm.iteration() {
            a.extend([
                "--coupling-tolerance".into(),
                format!("{:e}", it.rel_tol),
                "--coupling-abs-tolerance".into(),
                format!("{:e}", it.abs_tol),
                "--max-iterations".into(),
                it.max_iterations.to_string(),
            ]);
        }
        if let Some(f) = &self.normaliser_file {
            a.push("--normalisers".into());
            a.push(f.display().to_string());
        }
        if let Some(x) = self.yield_scale {
            a.push("--yield-scale".into());
            a.push(format!("{x}"));
        }
        // a worker that finds other normalisers (none given: its own search) refuses to run
        a.push("--expect-normalisers".into());
        a.push(self.normalisers_key());
        a
    }

    /// The LQG design of `layout` (an error for a layout without devices).
    pub fn design(&self, layout: &Layout) -> Result<LayoutDesign, String> {
        if layout.iter().sum::<u32>() == 0 {
            return Err("the layout has no device".into());
        }
        self.designer.design(layout)
    }

    /// One case of `layout` with its design: the full result (J1–J17 through
    /// [`CaseResult::criteria`]).
    pub fn run_case_with(
        &self,
        layout: &Layout,
        case: usize,
        design: &LayoutDesign,
    ) -> Result<CaseResult, String> {
        bm::run_case(
            &self.case_spec(layout, design),
            &self.cases[case],
            &self.options(),
        )
        .map_err(|e| format!("{}: {e}", self.cases[case].id))
    }

    /// The system of `layout` with its design file.
    fn case_spec(&self, layout: &Layout, design: &LayoutDesign) -> SystemSpec {
        let mut spec = system(self.kind, layout, &self.fmu_dir, self.step);
        spec.param(
            systems::CONTROLLER,
            "design",
            Value::String(design.path().display().to_string()),
        );
        if let Some(seed) = self.seed {
            spec.param(systems::CONTROLLER, "seed", Value::Integer(seed));
        }
        if let Some(x) = self.yield_scale {
            // checked > 0 when the evaluator was made
            let _ = systems::set_yield_scale(&mut spec, x);
        }
        spec
    }

    /// One case of `layout`, designed for this case alone.
    pub fn run_case(&self, layout: &Layout, case: usize) -> Result<CaseResult, String> {
        let d = self
            .design(layout)
            .map_err(|e| format!("{}: {e}", self.cases[case].id))?;
        self.run_case_with(layout, case, &d)
    }

    /// J1–J3 of one case with its design (errors for non-finite values): the co-simulation
    /// of [`Self::run_case_with`] recording only the peaks J1–J3 need
    /// ([`bm::run_case_peaks`]; the same bits as the first three of
    /// [`CaseResult::criteria`]).
    pub fn case_objectives_with(
        &self,
        layout: &Layout,
        case: usize,
        design: &LayoutDesign,
    ) -> Result<[f64; 3], String> {
        let p = bm::run_case_peaks(
            &self.case_spec(layout, design),
            &self.cases[case],
            &self.options(),
        )
        .map_err(|e| format!("{}: {e}", self.cases[case].id))?;
        let o = p.objectives(&self.normalisers[case]);
        if o.iter().any(|v| !v.is_finite()) {
            return Err(format!("{}: non-finite J1-J3 {o:?}", self.cases[case].id));
        }
        Ok(o)
    }

    /// The worst case over every case of `layout`, cases run one after the other on one
    /// design.
    pub fn evaluate(&self, layout: &Layout) -> Outcome {
        let per_case = self.design(layout).and_then(|d| {
            (0..self.cases.len())
                .map(|c| self.case_objectives_with(layout, c, &d))
                .collect()
        });
        combine(per_case)
    }

    /// Full J1–J17 per case (one design), for a reported layout.
    pub fn criteria(&self, layout: &Layout) -> Result<Vec<CaseResult>, String> {
        let d = self.design(layout)?;
        (0..self.cases.len())
            .map(|c| self.run_case_with(layout, c, &d))
            .collect()
    }
}

/// The worst case of per-case objectives (the maximum is exact and order-free, so the
/// result does not depend on which thread ran which case).
pub fn combine(per_case: Result<Vec<[f64; 3]>, String>) -> Outcome {
    match per_case {
        Err(e) => Outcome::Failed(e),
        Ok(v) => {
            let mut m = [0.0f64; 3];
            for o in &v {
                for (a, b) in m.iter_mut().zip(o) {
                    *a = a.max(*b);
                }
            }
            Outcome::Ok(m)
        }
    }
}

/// J1–J17 worst case of a layout's case results.
pub fn worst(results: &[CaseResult], norms: &[Normalisers]) -> ev::Criteria {
    let per: Vec<ev::Criteria> = results
        .iter()
        .zip(norms)
        .map(|(r, n)| r.criteria(n))
        .collect();
    ev::worst_case(&per)
}
