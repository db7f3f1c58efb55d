//! The `shear_building` FMU: a thin FMI 2.0 Co-Simulation adapter over `shear-building`.
//!
//! The variable table is in [`variables`] (all 20 floors always present; those above
//! `n_storeys` output 0 and ignore their inputs). Parameters are read at
//! `fmi2ExitInitializationMode`, where the building is built and validated. With
//! `preset` = 1…7 the thesis structure replaces every structural parameter, the damage
//! slots and the harmonic load; `fmi2GetReal`/`fmi2GetInteger` then return the effective
//! values. Each `fmi2DoStep(t, h)` integrates over [t, t + h] with `ag`, `f`, `p` held
//! (zero-order hold). Outputs are the values at the current communication point for the
//! current inputs (`a[i]` and `base_shear` follow a later `fmi2SetReal` of `f` or `p`).

pub mod variables;

use fmi2_export::{
    Experiment, Fmi2Model, InstantiateContext, ModelError, ModelResult, ScalarType, Start,
    ValueRef, VariableSpec,
};
use shear_building::{
    preset, Config, DamageEvent, Harmonic, Inputs, Law, Outputs, ShearBuilding, Storey, Target,
};
use variables::{self as vr, N_DAMAGE, N_MAX};

/// Per-storey parameter groups, in the order m, k, c, alpha, bw_a, beta, gamma, bw_n.
const GROUPS: [ValueRef; 8] = [
    vr::M,
    vr::K,
    vr::CD,
    vr::ALPHA,
    vr::BW_A,
    vr::BETA,
    vr::GAMMA,
    vr::BW_N,
];

#[derive(Debug, Clone)]
pub struct ShearBuildingFmu {
    storey: [[f64; N_MAX]; 8],
    dmg_real: [[f64; N_DAMAGE]; 3],
    dmg_int: [[i32; N_DAMAGE]; 2],
    globals: [f64; 3],
    ints: [i32; 4],
    t0: f64,
    inputs: Inputs,
    building: Option<ShearBuilding>,
    outputs: Outputs,
}

fn err(s: String) -> ModelError {
    ModelError::new(s)
}

enum Slot {
    Storey(usize, usize),
    DmgReal(usize, usize),
    Global(usize),
}

fn real_slot(r: ValueRef) -> Option<Slot> {
    let idx = |base: ValueRef, n: usize| {
        (r > base && r <= base + n as ValueRef).then(|| (r - base - 1) as usize)
    };
    for (g, base) in GROUPS.iter().enumerate() {
        if let Some(i) = idx(*base, N_MAX) {
            return Some(Slot::Storey(g, i));
        }
    }
    for (g, base) in [vr::DMG_T0, vr::DMG_T1, vr::DMG_VALUE].iter().enumerate() {
        if let Some(j) = idx(*base, N_DAMAGE) {
            return Some(Slot::DmgReal(g, j));
        }
    }
    (vr::HARMONIC_AMP..=vr::TOLERANCE)
        .contains(&r)
        .then(|| Slot::Global((r - vr::HARMONIC_AMP) as usize))
}

impl ShearBuildingFmu {
    fn config(&self) -> ModelResult<Config> {
        let p = self.ints[vr::PRESET as usize];
        if p != 0 {
            let pr = preset(p).ok_or_else(|| err(format!("preset = {p} is not 0…7")))?;
            return Ok((pr.build)());
        }
        let n = self.ints[vr::N_STOREYS as usize];
        if !(1..=N_MAX as i32).contains(&n) {
            return Err(err(format!("n_storeys = {n} must be in 1..=20")));
        }
        let law_code = self.ints[vr::STOREY_LAW as usize];
        let law = Law::from_code(law_code)
            .ok_or_else(|| err(format!("storey_law = {law_code} is not 0, 1 or 2")))?;
        let s = &self.storey;
        let storeys = (0..n as usize)
            .map(|i| Storey {
                m: s[0][i],
                k: s[1][i],
                c: s[2][i],
                law,
                alpha: s[3][i],
                a: s[4][i],
                beta: s[5][i],
                gamma: s[6][i],
                n: s[7][i],
            })
            .collect();
        let mut cfg = Config::new(storeys);
        for j in 0..N_DAMAGE {
            let st = self.dmg_int[0][j];
            if st == 0 {
                continue;
            }
            let target = match self.dmg_int[1][j] {
                1 => Target::Stiffness,
                2 => Target::Damping,
                t => return Err(err(format!("damage[{}].target = {t} is not 1 or 2", j + 1))),
            };
            cfg.damage.push(DamageEvent {
                storey: st as usize,
                target,
                t0: self.dmg_real[0][j],
                t1: self.dmg_real[1][j],
                value: self.dmg_real[2][j],
            });
        }
        let hf = self.ints[vr::HARMONIC_FLOOR as usize];
        if hf != 0 {
            cfg.harmonic = Some(Harmonic {
                floor: hf as usize,
                amp: self.globals[0],
                omega: self.globals[1],
            });
        }
        cfg.rtol = self.globals[2];
        Ok(cfg)
    }

    /// Write an effective configuration back into the parameter variables.
    fn adopt(&mut self, cfg: &Config) {
        self.ints[vr::N_STOREYS as usize] = cfg.n() as i32;
        if let Some(s) = cfg.storeys.first() {
            self.ints[vr::STOREY_LAW as usize] = s.law.code();
        }
        for (i, s) in cfg.storeys.iter().enumerate() {
            for (g, v) in [s.m, s.k, s.c, s.alpha, s.a, s.beta, s.gamma, s.n]
                .into_iter()
                .enumerate()
            {
                self.storey[g][i] = v;
            }
        }
        self.dmg_int[0] = [0; N_DAMAGE];
        for (j, e) in cfg.damage.iter().take(N_DAMAGE).enumerate() {
            self.dmg_int[0][j] = e.storey as i32;
            self.dmg_int[1][j] = if e.target == Target::Stiffness { 1 } else { 2 };
            self.dmg_real[0][j] = e.t0;
            self.dmg_real[1][j] = e.t1;
            self.dmg_real[2][j] = e.value;
        }
        let h = cfg.harmonic;
        self.ints[vr::HARMONIC_FLOOR as usize] = h.map_or(0, |h| h.floor as i32);
        self.globals[0] = h.map_or(0.0, |h| h.amp);
        self.globals[1] = h.map_or(0.0, |h| h.omega);
    }

    fn build(&self) -> ModelResult<ShearBuilding> {
        ShearBuilding::new(self.config()?, self.t0).map_err(|e| err(format!("shear_building: {e}")))
    }

    fn refresh(&mut self) {
        if let Some(b) = &self.building {
            self.outputs = b.outputs(&self.inputs);
        }
    }

    fn current(&self) -> ModelResult<Outputs> {
        match &self.building {
            Some(_) => Ok(self.outputs),
            None => Ok(self.build()?.outputs(&self.inputs)),
        }
    }

    fn input_mut(&mut self, r: ValueRef) -> Option<&mut f64> {
        let n = N_MAX as ValueRef;
        match r {
            vr::AG => Some(&mut self.inputs.ag),
            _ if r > vr::F && r <= vr::F + n => Some(&mut self.inputs.f[(r - vr::F - 1) as usize]),
            _ if r > vr::P && r <= vr::P + n => Some(&mut self.inputs.p[(r - vr::P - 1) as usize]),
            _ => None,
        }
    }

    fn fixed(&self) -> ModelResult<()> {
        match self.building {
            Some(_) => Err(err("parameters are fixed after initialization".into())),
            None => Ok(()),
        }
    }
}

fn output_of(o: &Outputs, r: ValueRef) -> Option<f64> {
    let groups: [(ValueRef, &[f64; N_MAX]); 8] = [
        (vr::A, &o.a),
        (vr::X, &o.x),
        (vr::VEL, &o.v),
        (vr::D, &o.d),
        (vr::DV, &o.dv),
        (vr::R, &o.r),
        (vr::K_NOW, &o.k),
        (vr::C_NOW, &o.c),
    ];
    for (base, arr) in groups {
        if r > base && r <= base + N_MAX as ValueRef {
            return Some(arr[(r - base - 1) as usize]);
        }
    }
    match r {
        vr::BASE_SHEAR => Some(o.base_shear),
        vr::E_KIN => Some(o.e_kin),
        vr::W_IN => Some(o.w_in),
        vr::W_DAMP => Some(o.w_damp),
        vr::W_REST => Some(o.w_rest),
        vr::W_DEV => Some(o.w_dev),
        _ => None,
    }
}

impl Fmi2Model for ShearBuildingFmu {
    const MODEL_IDENTIFIER: &'static str = "shear_building";
    const GUID: &'static str = "{b7e0c3a1-5d2f-4c86-9e1a-7f3b2d6c4e58}";
    const VARIABLES: &'static [VariableSpec] = vr::VARIABLES;
    /// Get/set by `Clone`: the model holds its whole dynamic state by value.
    const FMU_STATE: Option<fmi2_export::FmuStateOps<Self>> = Some(fmi2_export::FmuStateOps::CLONE);

    fn instantiate(_ctx: &InstantiateContext) -> ModelResult<Self> {
        let mut m = Self {
            storey: [[0.0; N_MAX]; 8],
            dmg_real: [[0.0; N_DAMAGE]; 3],
            dmg_int: [[0; N_DAMAGE]; 2],
            globals: [0.0; 3],
            ints: [0; 4],
            t0: 0.0,
            inputs: Inputs::default(),
            building: None,
            outputs: Outputs::default(),
        };
        for s in vr::VARIABLES {
            match (s.scalar_type, s.start) {
                (ScalarType::Real, Start::Real(v)) if m.input_mut(s.value_reference).is_none() => {
                    m.set_real(s.value_reference, v)?
                }
                (ScalarType::Integer, Start::Integer(v)) => m.set_integer(s.value_reference, v)?,
                _ => {}
            }
        }
        Ok(m)
    }

    fn setup_experiment(&mut self, e: &Experiment) -> ModelResult<()> {
        self.t0 = e.start_time;
        Ok(())
    }

    fn exit_initialization(&mut self) -> ModelResult<()> {
        let b = self.build()?;
        let cfg = b.config().clone();
        self.adopt(&cfg);
        self.building = Some(b);
        self.refresh();
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64) -> ModelResult<()> {
        let b = self
            .building
            .as_mut()
            .ok_or_else(|| err("fmi2DoStep before fmi2ExitInitializationMode".into()))?;
        b.advance(&self.inputs, t, h)
            .map_err(|e| err(format!("shear_building: {e}")))?;
        self.refresh();
        Ok(())
    }

    fn get_real(&self, r: ValueRef) -> ModelResult<f64> {
        if let Some(v) = self.clone_input(r) {
            return Ok(v);
        }
        match real_slot(r) {
            Some(Slot::Storey(g, i)) => Ok(self.storey[g][i]),
            Some(Slot::DmgReal(g, j)) => Ok(self.dmg_real[g][j]),
            Some(Slot::Global(g)) => Ok(self.globals[g]),
            None => {
                let o = self.current()?;
                output_of(&o, r)
                    .ok_or_else(|| err(format!("no Real variable with value reference {r}")))
            }
        }
    }

    fn set_real(&mut self, r: ValueRef, value: f64) -> ModelResult<()> {
        if let Some(slot) = self.input_mut(r) {
            *slot = value;
            self.refresh();
            return Ok(());
        }
        self.fixed()?;
        match real_slot(r) {
            Some(Slot::Storey(g, i)) => self.storey[g][i] = value,
            Some(Slot::DmgReal(g, j)) => self.dmg_real[g][j] = value,
            Some(Slot::Global(g)) => self.globals[g] = value,
            None => return Err(err(format!("value reference {r} is not a settable Real"))),
        }
        Ok(())
    }

    fn get_integer(&self, r: ValueRef) -> ModelResult<i32> {
        self.int_slot(r)
            .map(|(a, b)| {
                if a == 2 {
                    self.ints[b]
                } else {
                    self.dmg_int[a][b]
                }
            })
            .ok_or_else(|| err(format!("no Integer variable with value reference {r}")))
    }

    fn set_integer(&mut self, r: ValueRef, value: i32) -> ModelResult<()> {
        let (a, b) = self
            .int_slot(r)
            .ok_or_else(|| err(format!("no Integer variable with value reference {r}")))?;
        self.fixed()?;
        if a == 2 {
            self.ints[b] = value;
        } else {
            self.dmg_int[a][b] = value;
        }
        Ok(())
    }
}

impl ShearBuildingFmu {
    fn clone_input(&self, r: ValueRef) -> Option<f64> {
        let n = N_MAX as ValueRef;
        match r {
            vr::AG => Some(self.inputs.ag),
            _ if r > vr::F && r <= vr::F + n => Some(self.inputs.f[(r - vr::F - 1) as usize]),
            _ if r > vr::P && r <= vr::P + n => Some(self.inputs.p[(r - vr::P - 1) as usize]),
            _ => None,
        }
    }

    /// (0 damage storey | 1 damage target | 2 global, index).
    fn int_slot(&self, r: ValueRef) -> Option<(usize, usize)> {
        let d = N_DAMAGE as ValueRef;
        match r {
            0..=3 => Some((2, r as usize)),
            _ if r > vr::DMG_STOREY && r <= vr::DMG_STOREY + d => {
                Some((0, (r - vr::DMG_STOREY - 1) as usize))
            }
            _ if r > vr::DMG_TARGET && r <= vr::DMG_TARGET + d => {
                Some((1, (r - vr::DMG_TARGET - 1) as usize))
            }
            _ => None,
        }
    }
}

fmi2_export::export_fmi2!(ShearBuildingFmu);
