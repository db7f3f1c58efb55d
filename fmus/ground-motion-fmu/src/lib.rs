//! The `ground_motion` FMU: a thin FMI 2.0 Co-Simulation adapter over `ground-motion`.
//!
//! Parameters are read at `fmi2ExitInitializationMode`, where the record is loaded (or the
//! synthetic one generated); an unreadable file or invalid parameter is an fmi2Error there.
//! The output `ag` at a communication point t is `scale · a(t)` (see the `ground-motion`
//! crate docs: the value at the FMU's current time, i.e. at the end t_{k+1} of the step just
//! taken, which the master then holds over the next step). A relative `record` path is
//! relative to the importer's working directory. With `prelude` = P > 0 the record starts at
//! t = P after P seconds of seeded ambient white noise (`ground_motion::prelude`).

pub mod variables;

use fmi2_export::{
    Experiment, Fmi2Model, InstantiateContext, ModelError, ModelResult, ValueRef, VariableSpec,
};
use ground_motion::{GroundMotion, Synthetic, Units};
use std::cell::OnceCell;
use variables as vr;

/// Parameters as set by the importer, the current time and the loaded motion.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct GroundMotionFmu {
    reals: [f64; 12],
    seed: i32,
    #[serde(default = "one")]
    prelude_seed: i32,
    record: String,
    units: String,
    t: f64,
    motion: Option<GroundMotion>,
    /// The motion of the current parameters, built at the first read during
    /// initialization (a master reads the outputs many times before it exits
    /// initialization) and dropped by every set.
    #[serde(skip)]
    provisional: OnceCell<GroundMotion>,
}

fn one() -> i32 {
    1
}

fn no(kind: &str, r: ValueRef) -> ModelError {
    ModelError::new(format!("no {kind} variable with value reference {r}"))
}

impl GroundMotionFmu {
    fn p(&self, r: ValueRef) -> f64 {
        self.reals[(r - vr::SCALE) as usize]
    }

    fn synthetic(&self) -> Synthetic {
        Synthetic {
            omega_g: self.p(vr::OMEGA_G),
            zeta_g: self.p(vr::ZETA_G),
            duration: self.p(vr::DURATION),
            t1: self.p(vr::ENV_T1),
            t2: self.p(vr::ENV_T2),
            decay: self.p(vr::ENV_DECAY),
            pga: self.p(vr::TARGET_PGA),
            seed: self.seed as u64,
            dt: self.p(vr::SYNTH_DT),
        }
    }

    fn build(&self) -> ModelResult<GroundMotion> {
        let units = Units::parse(&self.units).ok_or_else(|| {
            ModelError::new(format!(
                "units = {:?} is not auto, m/s2, g, cm/s2 or gal",
                self.units
            ))
        })?;
        let prelude = ground_motion::Prelude {
            seconds: self.p(vr::PRELUDE),
            rms: self.p(vr::PRELUDE_RMS),
            dt: self.p(vr::PRELUDE_DT),
            seed: u64::try_from(self.prelude_seed).map_err(|_| {
                ModelError::new(format!("prelude_seed = {} must be >= 0", self.prelude_seed))
            })?,
        };
        GroundMotion::load(&self.record, units, self.p(vr::SCALE), &self.synthetic())
            .and_then(|m| m.with_prelude(&prelude))
            .map_err(ModelError::new)
    }

    /// The built motion, or during initialization a provisional one (built once per
    /// parameter set; a failed build is not kept, so its error is reported at every read).
    fn with_motion<T>(&self, f: impl FnOnce(&GroundMotion) -> T) -> ModelResult<T> {
        if let Some(m) = self.motion.as_ref().or_else(|| self.provisional.get()) {
            return Ok(f(m));
        }
        let m = self.build()?;
        let out = f(&m);
        let _ = self.provisional.set(m);
        Ok(out)
    }

    /// A parameter changed: the provisional motion is out of date.
    fn changed(&mut self) {
        self.provisional = OnceCell::new();
    }

    fn param_index(r: ValueRef) -> Option<usize> {
        (vr::SCALE..=vr::PRELUDE_DT)
            .contains(&r)
            .then(|| (r - vr::SCALE) as usize)
    }

    fn fixed(&self) -> ModelResult<()> {
        if self.motion.is_some() {
            Err(ModelError::new("parameters are fixed after initialization"))
        } else {
            Ok(())
        }
    }
}

impl Fmi2Model for GroundMotionFmu {
    const MODEL_IDENTIFIER: &'static str = "ground_motion";
    const GUID: &'static str = "{6f1d2a4e-3b7c-4e0a-9a52-0c4d8e7b91f3}";
    const VARIABLES: &'static [VariableSpec] = vr::VARIABLES;
    /// Get/set by `Clone`, serialisation by serde: the model holds its whole dynamic state
    /// by value.
    const FMU_STATE: Option<fmi2_export::FmuStateOps<Self>> = Some(fmi2_export::FmuStateOps::SERDE);

    fn instantiate(_ctx: &InstantiateContext) -> ModelResult<Self> {
        let mut reals = [0.0; 12];
        for s in vr::VARIABLES {
            if let (Some(i), fmi2_export::Start::Real(v), fmi2_export::ScalarType::Real) =
                (Self::param_index(s.value_reference), s.start, s.scalar_type)
            {
                reals[i] = v;
            }
        }
        Ok(Self {
            reals,
            seed: 1,
            prelude_seed: 1,
            record: String::new(),
            units: "auto".into(),
            t: 0.0,
            motion: None,
            provisional: OnceCell::new(),
        })
    }

    fn setup_experiment(&mut self, e: &Experiment) -> ModelResult<()> {
        self.t = e.start_time;
        Ok(())
    }

    fn exit_initialization(&mut self) -> ModelResult<()> {
        self.motion = Some(match self.provisional.take() {
            Some(m) => m,
            None => self.build()?,
        });
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64) -> ModelResult<()> {
        self.t = t + h;
        Ok(())
    }

    fn get_real(&self, r: ValueRef) -> ModelResult<f64> {
        match r {
            vr::AG => self.with_motion(|m| m.at(self.t)),
            vr::PGA => self.with_motion(GroundMotion::pga),
            vr::END_TIME => self.with_motion(GroundMotion::end_time),
            _ => Self::param_index(r)
                .map(|i| self.reals[i])
                .ok_or_else(|| no("Real", r)),
        }
    }

    fn set_real(&mut self, r: ValueRef, value: f64) -> ModelResult<()> {
        let i = Self::param_index(r).ok_or_else(|| no("settable Real", r))?;
        self.fixed()?;
        self.changed();
        self.reals[i] = value;
        Ok(())
    }

    fn get_integer(&self, r: ValueRef) -> ModelResult<i32> {
        match r {
            vr::SEED => Ok(self.seed),
            vr::PRELUDE_SEED => Ok(self.prelude_seed),
            _ => Err(no("Integer", r)),
        }
    }

    fn set_integer(&mut self, r: ValueRef, value: i32) -> ModelResult<()> {
        if r != vr::SEED && r != vr::PRELUDE_SEED {
            return Err(no("Integer", r));
        }
        self.fixed()?;
        self.changed();
        if r == vr::SEED {
            self.seed = value;
        } else {
            self.prelude_seed = value;
        }
        Ok(())
    }

    fn get_string(&self, r: ValueRef) -> ModelResult<&str> {
        match r {
            vr::RECORD => Ok(&self.record),
            vr::UNITS => Ok(&self.units),
            _ => Err(no("String", r)),
        }
    }

    fn set_string(&mut self, r: ValueRef, value: &str) -> ModelResult<()> {
        self.fixed()?;
        self.changed();
        match r {
            vr::RECORD => self.record = value.to_owned(),
            vr::UNITS => self.units = value.to_owned(),
            _ => return Err(no("String", r)),
        }
        Ok(())
    }
}

fmi2_export::export_fmi2!(GroundMotionFmu);
