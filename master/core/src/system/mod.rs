//! Systems of co-simulation FMUs (libcosim: "system structure"): a plain, serialisable
//! description ([`SystemSpec`]) that the SSP reader produces, the SSP writer consumes and
//! Rust code can build directly; the [`crate::algorithm::Execution`] loads and runs it.
//!
//! ```no_run
//! use cosim_master::system::{SystemSpec, Value};
//! use cosim_master::algorithm::{Algorithm, Execution, RunConfig};
//! use cosim_master::observer::TimeSeries;
//!
//! let mut s = SystemSpec::new("passive");
//! s.component("gm", "dist/ground_motion.fmu");
//! s.component("bldg", "dist/shear_building.fmu");
//! s.param("gm", "scale", Value::Real(1.0));
//! s.connect("gm.ag", "bldg.ag").unwrap();
//! s.experiment.stop = Some(10.0);
//! s.experiment.step = Some(0.005);
//! let cfg = RunConfig::from_spec(&s).unwrap().algorithm(Algorithm::Jacobi);
//! let mut ex = Execution::new(&s, cfg).unwrap();
//! let mut ts = TimeSeries::default();
//! ex.run(&["bldg.x[1]"], &mut [&mut ts]).unwrap();
//! println!("{} samples", ts.time.len());
//! ```
//!
//! Names: an instance name has no `.`; a variable is addressed as `instance.variable`
//! (split at the first `.`, so structured variable names such as `a.b[2]` work). Names are
//! resolved to value references once, in [`crate::algorithm::Execution::new`].

pub mod cli;
pub mod graph;

use crate::error::{Error, Result};
use std::path::{Path, PathBuf};

/// A start value of a parameter (or of any variable settable before the run).
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    /// fmi2Real.
    Real(f64),
    /// fmi2Integer (also Enumeration).
    Integer(i32),
    /// fmi2Boolean.
    Boolean(bool),
    /// fmi2String.
    String(String),
    /// Text parsed by the variable's declared type when the system is loaded (`--param`).
    Text(String),
}

impl Value {
    /// The value as text, as [`crate::run::set_start_value`] parses it.
    pub fn to_text(&self) -> String {
        match self {
            Value::Real(x) => crate::io::format_repr(*x),
            Value::Integer(i) => i.to_string(),
            Value::Boolean(b) => b.to_string(),
            Value::String(s) | Value::Text(s) => s.clone(),
        }
    }
}

/// One FMU instance of the system (SSD `Component`).
#[derive(Debug, Clone, PartialEq)]
pub struct Component {
    /// Instance name (unique, no `.`).
    pub name: String,
    /// The `.fmu` file.
    pub source: PathBuf,
    /// The instance steps every `step_multiple` base steps, with step `step_multiple·h`.
    pub step_multiple: u32,
    /// Start values `(variable, value)`, applied in order.
    pub params: Vec<(String, Value)>,
    /// Extra variables exposed as SSD connectors (so tools that record connectors, e.g.
    /// fmpy's `simulate_ssp`, see them); connected variables are exposed anyway.
    pub exposed: Vec<String>,
    /// What the instance's connected inputs hold over its step.
    pub input_hold: InputHold,
}

/// What an instance's connected inputs hold over a step [t_k, t_k + H] (an FMU without
/// `canInterpolateInputs` keeps a set input constant over its step). `Average` takes effect
/// under the iterated exchange only, where the end value is the converged one; Jacobi and
/// plain Gauss–Seidel hold the latest value (the mean with a lagged or unconverged value
/// destabilises them: the benchmark's passive-on system with Gauss–Seidel at 5 ms had a
/// peak acceleration 7× too high).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum InputHold {
    /// The value the exchange gives for the step (Jacobi: the source at t_k; Gauss–Seidel
    /// after the source and the iterated exchange: the source at t_k + H).
    #[default]
    Latest,
    /// The mean of the value the input had at the step's start and the one the exchange
    /// gives now, ½(u(t_k) + u(t_k + H)): the midpoint rule for an instance that integrates
    /// its inputs held over the step — second order with the iterated exchange, where
    /// u(t_k + H) is the end value. After the step the inputs are set to u(t_k + H), so the
    /// outputs read at t_k + H see the end values (direct feedthrough). SSD annotation
    /// `<cosim:InputHold mode="average"/>`. Inputs from discrete outputs (piecewise
    /// constant: a sampled command) keep the latest value.
    Average,
}

impl InputHold {
    /// The annotation's `mode`: `latest` or `average`.
    pub fn name(self) -> &'static str {
        match self {
            InputHold::Latest => "latest",
            InputHold::Average => "average",
        }
    }
}

/// `instance.variable`.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub struct VarRef {
    /// Instance name.
    pub instance: String,
    /// Variable name in that instance's FMU.
    pub variable: String,
}

impl VarRef {
    /// Parse `instance.variable` (split at the first `.`).
    pub fn parse(s: &str) -> Result<VarRef> {
        match s.split_once('.') {
            Some((i, v)) if !i.is_empty() && !v.is_empty() => Ok(VarRef {
                instance: i.into(),
                variable: v.into(),
            }),
            _ => Err(Error::config(format!(
                "\"{s}\": expected INSTANCE.VARIABLE"
            ))),
        }
    }
}

impl std::fmt::Display for VarRef {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}.{}", self.instance, self.variable)
    }
}

/// An output → input connection with an optional linear transformation
/// `input = factor · output + offset` (SSP `ssc:LinearTransformation`).
#[derive(Debug, Clone, PartialEq)]
pub struct Connection {
    /// The output.
    pub from: VarRef,
    /// The input.
    pub to: VarRef,
    /// Factor (1 for a plain connection).
    pub factor: f64,
    /// Offset (0 for a plain connection).
    pub offset: f64,
}

/// SSD `DefaultExperiment` plus the base step (OSP `FixedStepAlgorithm baseStepSize`).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Experiment {
    /// t0 \[s\].
    pub start: f64,
    /// Stop time \[s\].
    pub stop: Option<f64>,
    /// Base communication step h \[s\].
    pub step: Option<f64>,
    /// The exchange the system is meant for (our SSD annotation
    /// `<cosim:Exchange algorithm="…"/>`); `None`: not stated (`cosim run` then uses Jacobi).
    pub algorithm: Option<crate::algorithm::Algorithm>,
}

/// A system: components, connections, default experiment.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct SystemSpec {
    /// System name.
    pub name: String,
    /// The instances, in declaration order (the Jacobi stepping order and the tie-break of
    /// the Gauss–Seidel order).
    pub components: Vec<Component>,
    /// The connections.
    pub connections: Vec<Connection>,
    /// The default experiment.
    pub experiment: Experiment,
}

impl SystemSpec {
    /// An empty system.
    pub fn new(name: &str) -> SystemSpec {
        SystemSpec {
            name: name.into(),
            ..Default::default()
        }
    }

    /// Add an instance of `source` called `name` (step multiple 1); returns it for tweaks.
    pub fn component(&mut self, name: &str, source: impl AsRef<Path>) -> &mut Component {
        self.components.push(Component {
            name: name.into(),
            source: source.as_ref().to_path_buf(),
            step_multiple: 1,
            params: Vec::new(),
            exposed: Vec::new(),
            input_hold: InputHold::Latest,
        });
        self.components.last_mut().expect("just pushed")
    }

    /// The instance called `name`.
    pub fn find(&self, name: &str) -> Option<&Component> {
        self.components.iter().find(|c| c.name == name)
    }

    /// The instance called `name`, mutably.
    pub fn find_mut(&mut self, name: &str) -> Option<&mut Component> {
        self.components.iter_mut().find(|c| c.name == name)
    }

    /// Set (or replace) the start value of `instance.variable`.
    pub fn param(&mut self, instance: &str, variable: &str, value: Value) -> &mut Self {
        let c = self
            .find_mut(instance)
            .unwrap_or_else(|| panic!("param: no instance {instance}"));
        match c.params.iter_mut().find(|(n, _)| n == variable) {
            Some(p) => p.1 = value,
            None => c.params.push((variable.into(), value)),
        }
        self
    }

    /// Connect `from` (`inst.output`) to `to` (`inst.input`).
    pub fn connect(&mut self, from: &str, to: &str) -> Result<&mut Connection> {
        self.connect_linear(from, to, 1.0, 0.0)
    }

    /// Connect with `input = factor · output + offset`.
    pub fn connect_linear(
        &mut self,
        from: &str,
        to: &str,
        factor: f64,
        offset: f64,
    ) -> Result<&mut Connection> {
        let (from, to) = (VarRef::parse(from)?, VarRef::parse(to)?);
        for r in [&from, &to] {
            if self.find(&r.instance).is_none() {
                return Err(Error::config(format!(
                    "connection {r}: no instance \"{}\"",
                    r.instance
                )));
            }
        }
        self.connections.push(Connection {
            from,
            to,
            factor,
            offset,
        });
        Ok(self.connections.last_mut().expect("just pushed"))
    }

    /// Structural checks that need no FMU: unique names without `.`, connections between
    /// existing instances, each input driven at most once, step multiples ≥ 1.
    pub fn check(&self) -> Result<()> {
        let mut seen = std::collections::HashSet::new();
        for c in &self.components {
            if c.name.is_empty() || c.name.contains('.') {
                return Err(Error::config(format!(
                    "instance name \"{}\" is empty or has a '.'",
                    c.name
                )));
            }
            if !seen.insert(c.name.as_str()) {
                return Err(Error::config(format!(
                    "two instances are called \"{}\"",
                    c.name
                )));
            }
            if c.step_multiple == 0 {
                return Err(Error::config(format!("{}: step multiple 0", c.name)));
            }
        }
        let mut driven = std::collections::HashSet::new();
        for k in &self.connections {
            for r in [&k.from, &k.to] {
                if self.find(&r.instance).is_none() {
                    return Err(Error::config(format!(
                        "connection {} → {}: no instance \"{}\"",
                        k.from, k.to, r.instance
                    )));
                }
            }
            if !driven.insert(&k.to) {
                return Err(Error::config(format!("input {} is connected twice", k.to)));
            }
        }
        Ok(())
    }
}
