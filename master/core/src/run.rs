//! `cosim run`: one FMU, tabulated inputs, fixed communication step, CSV out — the same
//! calls in the same order as fmpy's `simulateCS` for FMI 2.0:
//!
//! 1. `fmi2Instantiate`, `fmi2SetupExperiment(tolerance undefined, t0, stop time defined)`;
//! 2. start values settable in *instantiated* (inputs, non-constant with initial exact or
//!    approx: e.g. every parameter);
//! 3. `fmi2EnterInitializationMode`; the remaining start values settable in initialisation
//!    mode; inputs at t0 with `after_event = false`; `fmi2ExitInitializationMode`;
//! 4. a row at t0; then for k = 0, 1, …: inputs at t_k (`after_event = true`),
//!    `fmi2DoStep(t_k, t_{k+1} − t_k)`, a row at t_{k+1}, with t_k = t0 + k·h, while
//!    t_{k+1} ≤ stop (`isclose`), as fmpy's loop;
//! 5. when h does not divide stop − t0 ([`Grid`]): one shorter final step from the last
//!    grid point t_N to the stop time and a row at the stop time, as fmpy does for an FMU
//!    with `canHandleVariableCommunicationStepSize="true"`; an FMU without it is refused
//!    before it is instantiated (fmpy would end at t_N without a word);
//! 6. `fmi2Terminate`, `fmi2FreeInstance`.
//!
//! Names are resolved to value references once ([`Simulation::new`]); the stepping loop
//! only indexes arrays.

use crate::error::{Error, FmuError, Result};
use crate::import::{Fmu, Instance};
use crate::io::{isclose, InputTable};
use crate::model_description::{
    Causality, Initial, ModelDescription, ScalarVariable, VarType, Variability,
};
use crate::slave::Slave;
use std::sync::Arc;

/// What to simulate.
#[derive(Debug, Clone)]
pub struct RunOptions {
    /// t0 \[s\].
    pub start_time: f64,
    /// Stop time \[s\].
    pub stop_time: f64,
    /// Communication step h \[s\].
    pub step: f64,
    /// `name=value` start values / parameters (type from the model description).
    pub params: Vec<(String, String)>,
    /// Variables to record (None: [`default_outputs`]); a String is written quoted.
    pub outputs: Option<Vec<String>>,
    /// Print every FMU log message.
    pub verbose: bool,
}

/// One input column bound to a value reference.
struct Binding {
    column: usize,
    vr: u32,
    var_type: VarType,
    continuous: bool,
}

/// A ready-to-run simulation: instance, resolved inputs and recorded variables.
pub struct Simulation<'a> {
    inst: Instance,
    input: Option<&'a InputTable>,
    bindings: Vec<Binding>,
    real_in_vr: Vec<u32>,
    real_in: Vec<f64>,
    rec_names: Vec<String>,
    rec: Vec<(VarType, u32)>,
    rec_real_vr: Vec<u32>,
    rec_real_pos: Vec<usize>,
    rec_real: Vec<f64>,
    /// The String values of the last row, in column order.
    texts: Vec<String>,
    opts: RunOptions,
    row: Vec<f64>,
}

/// What `cosim run` records without `--outputs`: every output except the Strings (as fmpy
/// does; a String is recorded when named), in ModelVariables order.
pub fn default_outputs(md: &ModelDescription) -> Vec<&ScalarVariable> {
    md.model_variables
        .iter()
        .filter(|v| v.causality == Causality::Output && v.var_type != VarType::String)
        .collect()
}

/// Whether `v` may be set in the *instantiated* state (fmpy's first start-value phase):
/// inputs, and non-constant variables with initial exact or approx. Shared with system runs.
pub fn settable_in_instantiated(v: &ScalarVariable) -> bool {
    v.causality == Causality::Input
        || (v.variability != Variability::Constant
            && matches!(
                v.effective_initial(),
                Some(Initial::Exact | Initial::Approx)
            ))
}

/// Whether `v` may be set in *initialisation mode* (fmpy's second phase).
pub fn settable_in_initialization_mode(v: &ScalarVariable) -> bool {
    v.causality == Causality::Input
        || (v.causality != Causality::Parameter && v.variability == Variability::Tunable)
        || (v.variability != Variability::Constant && v.effective_initial() == Some(Initial::Exact))
}

/// Set the start value `value` (text, parsed by the variable's type) of `v` on `inst`.
/// Values outside the variable's `min`/`max` are refused before the FMU sees them; errors
/// read `NAME=VALUE: why; allowed: … (description)`, naming the variable (never only the
/// instance). Shared by single-FMU and system runs.
pub fn set_start_value<S: Slave + ?Sized>(
    inst: &mut S,
    v: &ScalarVariable,
    value: &str,
) -> Result<()> {
    let fail = |why: &str| Error::config(format!("{}={value}: {why}{}", v.name, allowed(v)));
    let vr = [v.value_reference];
    let in_range = |x: f64| -> Result<()> {
        match (v.min, v.max) {
            (Some(lo), _) if x < lo => Err(fail(&format!("{x} is below the minimum {lo}"))),
            (_, Some(hi)) if x > hi => Err(fail(&format!("{x} is above the maximum {hi}"))),
            _ => Ok(()),
        }
    };
    let r = match v.var_type {
        VarType::Real => {
            let x: f64 = value
                .trim()
                .parse()
                .map_err(|_| fail("not a real number"))?;
            in_range(x)?;
            inst.set_real(&vr, &[x])
        }
        VarType::Integer | VarType::Enumeration => {
            let i: i32 = value.trim().parse().map_err(|_| fail("not an integer"))?;
            in_range(f64::from(i))?;
            inst.set_integer(&vr, &[i])
        }
        VarType::Boolean => {
            let b = match value.trim().to_ascii_lowercase().as_str() {
                "true" | "1" => 1,
                "false" | "0" => 0,
                _ => return Err(fail("not a boolean")),
            };
            inst.set_boolean(&vr, &[b])
        }
        VarType::String => inst.set_string(v.value_reference, value),
    };
    r.map_err(|e: FmuError| {
        let why = e.reason().map_or_else(|| e.to_string(), str::to_string);
        fail(&format!("refused by the FMU: {why}"))
    })
}

/// `; allowed: 1 to 3 (description)` from the variable's type, `min`, `max` and description.
fn allowed(v: &ScalarVariable) -> String {
    let range = match (v.var_type, v.min, v.max) {
        (VarType::Boolean, ..) => Some("true or false".to_string()),
        (VarType::String, ..) => None,
        (_, Some(lo), Some(hi)) => Some(format!("{lo} to {hi}")),
        (_, Some(lo), None) => Some(format!("≥ {lo}")),
        (_, None, Some(hi)) => Some(format!("≤ {hi}")),
        (VarType::Real, None, None) => Some("a real number".into()),
        (_, None, None) => Some("an integer".into()),
    };
    let desc = v.description.as_deref().map(|d| format!(" ({d})"));
    match (range, desc) {
        (Some(r), d) => format!("; allowed: {r}{}", d.unwrap_or_default()),
        (None, Some(d)) => format!(";{d}"),
        (None, None) => String::new(),
    }
}

/// The number of communication steps of fmpy's loop: the largest N with
/// t0 + N·h ≤ stop (within `isclose`). Shared by single-FMU and system runs.
pub fn step_count(t0: f64, stop: f64, h: f64) -> u64 {
    let mut k: u64 = 0;
    loop {
        let t = t0 + k as f64 * h;
        if t > stop || isclose(t, stop) {
            return k;
        }
        let next = t0 + (k + 1) as f64 * h;
        if next > stop && !isclose(next, stop) {
            return k;
        }
        k += 1;
    }
}

/// The communication points of a run: `full` steps of h from t0, then, when the stop time
/// is not on that grid (not within `isclose` of t0 + full·h), one shorter final step to
/// the stop time (fmpy `simulate_fmu`'s rule for FMUs that can handle a variable step).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Grid {
    /// Steps of the full size h ([`step_count`]).
    pub full: u64,
    /// The size of the final partial step (stop − (t0 + full·h)), if any.
    pub partial: Option<f64>,
}

impl Grid {
    /// The grid of t0, stop, h.
    pub fn new(t0: f64, stop: f64, h: f64) -> Grid {
        let full = step_count(t0, stop, h);
        let last = t0 + full as f64 * h;
        let partial = (stop > last && !isclose(last, stop)).then_some(stop - last);
        Grid { full, partial }
    }

    /// Every step, full and partial.
    pub fn steps(&self) -> u64 {
        self.full + u64::from(self.partial.is_some())
    }

    /// The error for an FMU (`who`) that cannot take the partial step, if there is one.
    pub fn refuse_partial(&self, who: &str, t0: f64, stop: f64, h: f64) -> Result<()> {
        match self.partial {
            Some(p) => Err(Error::config(format!(
                "the step {h} s does not divide stop − start = {} s (a final step of {p:.3e} s                  would be needed) and {who} cannot change its step size                  (canHandleVariableCommunicationStepSize is false): choose a step that divides                  the run, or a stop time on the grid t0 + k·h",
                stop - t0
            ))),
            None => Ok(()),
        }
    }
}

impl<'a> Simulation<'a> {
    /// Instantiate `fmu` and resolve every name; errors name the unknown variable.
    pub fn new(fmu: &Arc<Fmu>, input: Option<&'a InputTable>, opts: RunOptions) -> Result<Self> {
        if opts.step.is_nan() || opts.step <= 0.0 || !opts.step.is_finite() {
            return Err(Error::config(format!(
                "the step size must be > 0, not {}",
                opts.step
            )));
        }
        if opts.stop_time < opts.start_time {
            return Err(Error::config("the stop time is before the start time"));
        }
        let md = &fmu.model_description;
        let variable_step = md
            .co_simulation
            .as_ref()
            .is_some_and(|c| c.can_handle_variable_communication_step_size);
        if !variable_step {
            Grid::new(opts.start_time, opts.stop_time, opts.step).refuse_partial(
                "the FMU",
                opts.start_time,
                opts.stop_time,
                opts.step,
            )?;
        }
        for (name, _) in &opts.params {
            let v = md.variable(name).ok_or_else(|| {
                Error::config(format!(
                    "--param {name}: the FMU has no variable \"{name}\""
                ))
            })?;
            if !settable_in_instantiated(v) && !settable_in_initialization_mode(v) {
                return Err(Error::config(format!(
                    "--param {name}: variable \"{name}\" ({}, {}) cannot be set",
                    v.causality, v.variability
                )));
            }
        }
        let mut bindings = Vec::new();
        if let Some(t) = input {
            for (column, name) in t.names.iter().enumerate() {
                let v = md.variable(name).ok_or_else(|| {
                    Error::config(format!(
                        "input column \"{name}\": the FMU has no such variable"
                    ))
                })?;
                if v.causality != Causality::Input && v.variability != Variability::Tunable {
                    return Err(Error::config(format!(
                        "input column \"{name}\": the variable is neither an input nor tunable"
                    )));
                }
                let continuous = v.var_type == VarType::Real
                    && !matches!(v.variability, Variability::Discrete | Variability::Tunable);
                bindings.push(Binding {
                    column,
                    vr: v.value_reference,
                    var_type: v.var_type,
                    continuous,
                });
            }
            for v in md
                .model_variables
                .iter()
                .filter(|v| v.causality == Causality::Input)
            {
                if !t.names.contains(&v.name) {
                    eprintln!(
                        "warning: no input column for \"{}\" (it keeps its start value)",
                        v.name
                    );
                }
            }
        }
        let real_in_vr: Vec<u32> = bindings
            .iter()
            .filter(|b| b.var_type == VarType::Real)
            .map(|b| b.vr)
            .collect();
        let rec_vars: Vec<&ScalarVariable> = match &opts.outputs {
            Some(names) => names
                .iter()
                .map(|n| {
                    md.variable(n).ok_or_else(|| {
                        Error::config(format!("--outputs: the FMU has no variable \"{n}\""))
                    })
                })
                .collect::<Result<_, _>>()?,
            None => default_outputs(md),
        };
        let n_texts = rec_vars
            .iter()
            .filter(|v| v.var_type == VarType::String)
            .count();
        let rec_names = rec_vars.iter().map(|v| v.name.clone()).collect();
        let rec: Vec<(VarType, u32)> = rec_vars
            .iter()
            .map(|v| (v.var_type.vr_space(), v.value_reference))
            .collect();
        let rec_real_pos: Vec<usize> = (0..rec.len())
            .filter(|&i| rec[i].0 == VarType::Real)
            .collect();
        let rec_real_vr: Vec<u32> = rec_real_pos.iter().map(|&i| rec[i].1).collect();
        let inst = Instance::new(fmu, md.model_identifier().unwrap_or("fmu"), opts.verbose)?;
        Ok(Simulation {
            inst,
            input,
            real_in: vec![0.0; real_in_vr.len()],
            real_in_vr,
            bindings,
            row: vec![0.0; rec.len() + 1],
            rec_real: vec![0.0; rec_real_vr.len()],
            texts: vec![String::new(); n_texts],
            rec_real_vr,
            rec_real_pos,
            rec,
            rec_names,
            opts,
        })
    }

    /// Column names of each row: `time` then the recorded variables.
    pub fn columns(&self) -> Vec<String> {
        std::iter::once("time".to_string())
            .chain(self.rec_names.iter().cloned())
            .collect()
    }

    /// The columns of each row (indices into [`Simulation::columns`]) that hold a String:
    /// their place in the `f64` row is unused (NaN), their values come in the text slice.
    pub fn text_columns(&self) -> Vec<usize> {
        (0..self.rec.len())
            .filter(|&i| self.rec[i].0 == VarType::String)
            .map(|i| i + 1)
            .collect()
    }

    fn set_params(&mut self, phase: fn(&ScalarVariable) -> bool, done: &mut [bool]) -> Result<()> {
        let fmu = self.inst.fmu().clone();
        for (i, (name, value)) in self.opts.params.iter().enumerate() {
            let v = fmu
                .model_description
                .variable(name)
                .expect("checked in new");
            if done[i] || !phase(v) {
                continue;
            }
            set_start_value(&mut self.inst, v, value).map_err(|e| e.context("--param "))?;
            done[i] = true;
        }
        Ok(())
    }

    /// Set every bound input at `t`.
    #[inline]
    fn apply_inputs(&mut self, t: f64, after_event: bool) -> Result<()> {
        let Some(table) = self.input else {
            return Ok(());
        };
        let mut r = 0;
        for b in &self.bindings {
            let x = table.value(b.column, t, !b.continuous, after_event);
            match b.var_type {
                VarType::Real => {
                    self.real_in[r] = x;
                    r += 1;
                }
                VarType::Boolean => self.inst.set_boolean(&[b.vr], &[(x != 0.0) as i32])?,
                _ => self.inst.set_integer(&[b.vr], &[x as i32])?,
            }
        }
        if !self.real_in_vr.is_empty() {
            self.inst.set_real(&self.real_in_vr, &self.real_in)?;
        }
        Ok(())
    }

    /// Read the recorded variables at `t` into `row` and `texts`.
    fn sample(&mut self, t: f64) -> Result<()> {
        self.row[0] = t;
        if !self.rec_real_vr.is_empty() {
            self.inst.get_real(&self.rec_real_vr, &mut self.rec_real)?;
            for (&i, &x) in self.rec_real_pos.iter().zip(&self.rec_real) {
                self.row[i + 1] = x;
            }
        }
        let mut text = 0;
        for (i, &(ty, vr)) in self.rec.iter().enumerate() {
            let x = match ty {
                VarType::Real => continue,
                VarType::String => {
                    self.texts[text] = self.inst.get_string(vr)?;
                    text += 1;
                    Ok(f64::NAN)
                }
                VarType::Boolean => {
                    let mut o = [0];
                    self.inst
                        .get_boolean(&[vr], &mut o)
                        .map(|_| f64::from(o[0] != 0))
                }
                _ => {
                    let mut o = [0];
                    self.inst
                        .get_integer(&[vr], &mut o)
                        .map(|_| f64::from(o[0]))
                }
            };
            self.row[i + 1] = x?;
        }
        Ok(())
    }

    /// Initialise, step to the stop time and terminate; `observe` gets every row (a String
    /// column as NaN: see [`Simulation::run_with_text`]). Returns the number of steps (the
    /// final partial one included, see [`Grid`]).
    pub fn run(self, mut observe: impl FnMut(&[f64]) -> Result<()>) -> Result<u64> {
        self.run_with_text(|row, _| observe(row))
    }

    /// As [`Simulation::run`]; `observe` also gets the values of the String columns
    /// ([`Simulation::text_columns`]) in column order.
    pub fn run_with_text(
        mut self,
        mut observe: impl FnMut(&[f64], &[String]) -> Result<()>,
    ) -> Result<u64> {
        let (t0, stop, h) = (self.opts.start_time, self.opts.stop_time, self.opts.step);
        self.inst.setup_experiment(None, t0, Some(stop))?;
        let mut done = vec![false; self.opts.params.len()];
        self.set_params(settable_in_instantiated, &mut done)?;
        self.inst.enter_initialization_mode()?;
        self.set_params(settable_in_initialization_mode, &mut done)?;
        self.apply_inputs(t0, false)?;
        self.inst.exit_initialization_mode()?;
        self.sample(t0)?;
        observe(&self.row, &self.texts)?;
        let grid = Grid::new(t0, stop, h);
        let mut t = t0;
        for k in 0..grid.full {
            let next = t0 + (k + 1) as f64 * h;
            self.apply_inputs(t, true)?;
            self.inst.do_step(t, next - t)?;
            t = next;
            self.sample(t)?;
            observe(&self.row, &self.texts)?;
        }
        if let Some(p) = grid.partial {
            self.apply_inputs(t, true)?;
            self.inst.do_step(t, p)?;
            self.sample(stop)?;
            observe(&self.row, &self.texts)?;
        }
        self.inst.terminate()?;
        Ok(grid.steps())
    }
}
