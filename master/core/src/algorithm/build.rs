//! Loading a [`SystemSpec`]: FMUs unpacked and loaded once per source file, instances
//! created ([`load`]); then, for FMU-backed and in-process slaves alike ([`bind`]), every name
//! resolved to a value reference, connections checked (output → input, Real), the
//! Gauss–Seidel order derived and algebraic loops refused.

use super::{Algorithm, RunConfig};
use crate::error::{Error, Result};
use crate::import::{Fmu, Instance};
use crate::model_description::{Causality, ModelDescription, ScalarVariable, VarType};
use crate::run::{settable_in_initialization_mode, settable_in_instantiated};
use crate::slave::Slave;
use crate::system::{graph, SystemSpec, Value, VarRef};
use std::collections::HashMap;
use std::path::PathBuf;
use std::sync::Arc;

/// One slave with its resolved exchange lists.
pub(super) struct Bound {
    pub name: String,
    pub inst: Box<dyn Slave>,
    pub multiple: u64,
    /// Start values (variable, text) in application order.
    pub params: Vec<(ScalarVariable, String)>,
    /// Connected Real inputs: value references, staging values, sources.
    pub in_vr: Vec<u32>,
    pub in_val: Vec<f64>,
    /// (source slave, position in its cache, factor, offset) per input.
    pub in_src: Vec<(usize, usize, f64, f64)>,
    /// Per input: whether its source is a continuous output (else discrete: piecewise
    /// constant, never averaged or iterated).
    pub in_continuous: Vec<bool>,
    /// Inputs held at the step average ([`crate::system::InputHold::Average`]).
    pub average: bool,
    /// The inputs' values at the start of the current step and the latest exchanged ones.
    pub in_start: Vec<f64>,
    pub in_end: Vec<f64>,
    /// Real variables read after every step of this slave (connected outputs + recorded).
    pub out_vr: Vec<u32>,
}

impl Bound {
    /// Position of Real `vr` in the output cache, adding it if new.
    pub fn cache_pos(&mut self, vr: u32) -> usize {
        match self.out_vr.iter().position(|&x| x == vr) {
            Some(p) => p,
            None => {
                self.out_vr.push(vr);
                self.out_vr.len() - 1
            }
        }
    }

    pub fn md(&self) -> &ModelDescription {
        self.inst.model_description()
    }

    pub fn variable(&self, name: &str) -> Result<ScalarVariable> {
        self.md().variable(name).cloned().ok_or_else(|| {
            Error::config(format!(
                "instance {} ({}) has no variable \"{name}\"",
                self.name,
                self.md().model_name
            ))
        })
    }
}

/// The text a start value is set from, converted to the variable's type where lossless.
fn value_text(v: &ScalarVariable, val: &Value) -> String {
    match (v.var_type, val) {
        (VarType::Integer | VarType::Enumeration, Value::Real(x)) if x.fract() == 0.0 => {
            format!("{}", *x as i64)
        }
        (VarType::Real, Value::Integer(i)) => format!("{i}"),
        _ => val.to_text(),
    }
}

/// Everything an execution needs, resolved.
pub(super) struct Built {
    pub slaves: Vec<Bound>,
    pub order: Vec<usize>,
}

/// Load every component's FMU (once per source file, but a copy per component for an FMU
/// with `canBeInstantiatedOnlyOncePerProcess`) and instantiate it.
pub(super) fn load(spec: &SystemSpec, cfg: &RunConfig) -> Result<Vec<Box<dyn Slave>>> {
    spec.check()?;
    let mut fmus: HashMap<PathBuf, Arc<Fmu>> = HashMap::new();
    let mut slaves: Vec<Box<dyn Slave>> = Vec::new();
    for c in &spec.components {
        let key = std::path::absolute(&c.source).unwrap_or(c.source.clone());
        let fmu = match fmus.get(&key).filter(|f| !f.once_per_process()) {
            Some(f) => f.clone(),
            None => {
                let f = Fmu::load(&c.source).map_err(|e| {
                    e.context(format!("instance {}: {}: ", c.name, c.source.display()))
                })?;
                fmus.insert(key, f.clone());
                f
            }
        };
        slaves.push(Box::new(Instance::new(&fmu, &c.name, cfg.verbose)?));
    }
    Ok(slaves)
}

/// Bind `slaves` (one per component of `spec`, in its order, named as the components) to the
/// system: start values, connections, exchange lists and the stepping order.
pub(super) fn bind(
    spec: &SystemSpec,
    cfg: &RunConfig,
    insts: Vec<Box<dyn Slave>>,
) -> Result<Built> {
    spec.check()?;
    if insts.len() != spec.components.len() {
        return Err(Error::config(format!(
            "{} slaves for the {} components of system {}",
            insts.len(),
            spec.components.len(),
            spec.name
        )));
    }
    let mut slaves = Vec::new();
    for (c, inst) in spec.components.iter().zip(insts) {
        if inst.name() != c.name {
            return Err(Error::config(format!(
                "the slave for component {} is called {}",
                c.name,
                inst.name()
            )));
        }
        slaves.push(Bound {
            name: c.name.clone(),
            inst,
            multiple: u64::from(c.step_multiple),
            params: Vec::new(),
            in_vr: Vec::new(),
            in_val: Vec::new(),
            in_src: Vec::new(),
            in_continuous: Vec::new(),
            // the step average needs the converged end value: iterated exchange only
            average: c.input_hold == crate::system::InputHold::Average
                && cfg.algorithm.iteration().is_some(),
            in_start: Vec::new(),
            in_end: Vec::new(),
            out_vr: Vec::new(),
        });
    }
    let index: HashMap<&str, usize> = spec
        .components
        .iter()
        .enumerate()
        .map(|(i, c)| (c.name.as_str(), i))
        .collect();
    let slave_of = |r: &VarRef| {
        index
            .get(r.instance.as_str())
            .copied()
            .ok_or_else(|| Error::config(format!("{r}: no instance \"{}\"", r.instance)))
    };
    // start values: the spec's, then the run's overrides
    let overrides = cfg.params.iter().map(|(r, v)| (r.clone(), v.clone()));
    let own = spec.components.iter().flat_map(|c| {
        c.params.iter().map(|(n, v)| {
            let r = VarRef {
                instance: c.name.clone(),
                variable: n.clone(),
            };
            (r, v.clone())
        })
    });
    for (r, val) in own.chain(overrides) {
        let s = &mut slaves[slave_of(&r)?];
        let v = s.variable(&r.variable)?;
        if !settable_in_instantiated(&v) && !settable_in_initialization_mode(&v) {
            return Err(Error::config(format!(
                "{r}: the variable ({}, {}) cannot be set",
                v.causality, v.variability
            )));
        }
        let text = value_text(&v, &val);
        match s.params.iter_mut().find(|(p, _)| p.name == v.name) {
            Some(p) => p.1 = text,
            None => s.params.push((v, text)),
        }
    }
    // connections
    let mut edges = Vec::new(); // (from slave, from var, to slave, to var)
    for k in &spec.connections {
        let (a, b) = (slave_of(&k.from)?, slave_of(&k.to)?);
        let vo = slaves[a].variable(&k.from.variable)?;
        let vi = slaves[b].variable(&k.to.variable)?;
        let what = format!("connection {} → {}", k.from, k.to);
        if vo.causality != Causality::Output {
            return Err(Error::config(format!(
                "{what}: {} is not an output ({})",
                k.from, vo.causality
            )));
        }
        if vi.causality != Causality::Input {
            return Err(Error::config(format!(
                "{what}: {} is not an input ({})",
                k.to, vi.causality
            )));
        }
        if vo.var_type != VarType::Real || vi.var_type != VarType::Real {
            return Err(Error::config(format!(
                "{what}: only Real connections are supported ({} and {})",
                vo.var_type.as_str(),
                vi.var_type.as_str()
            )));
        }
        let pos = slaves[a].cache_pos(vo.value_reference);
        let s = &mut slaves[b];
        s.in_vr.push(vi.value_reference);
        s.in_val.push(0.0);
        s.in_start.push(0.0);
        s.in_end.push(0.0);
        s.in_src.push((a, pos, k.factor, k.offset));
        s.in_continuous
            .push(vo.variability == crate::model_description::Variability::Continuous);
        edges.push((a, vo.name.clone(), b, vi.name.clone()));
    }
    let order = match cfg.algorithm {
        Algorithm::Jacobi => (0..slaves.len()).collect(),
        Algorithm::GaussSeidel | Algorithm::IteratedGaussSeidel(_) => {
            gauss_seidel_order(&slaves, &edges)?
        }
    };
    Ok(Built { slaves, order })
}

/// Whether `output` of `md` depends directly on `input` (ModelStructure `<Outputs>`).
fn feeds(md: &ModelDescription, output: &str, input: &str) -> bool {
    let idx = |n: &str| {
        md.model_variables
            .iter()
            .position(|v| v.name == n)
            .map(|i| i + 1)
    };
    let (Some(o), Some(i)) = (idx(output), idx(input)) else {
        return true;
    };
    match md.model_structure.outputs.iter().find(|u| u.index == o) {
        Some(u) => u.dependencies.as_ref().is_none_or(|d| d.contains(&i)),
        None => true,
    }
}

fn gauss_seidel_order(
    slaves: &[Bound],
    edges: &[(usize, String, usize, String)],
) -> Result<Vec<usize>> {
    // variable graph over connected variables
    let mut names: Vec<(usize, String)> = Vec::new();
    let node = |s: usize, v: &str, names: &mut Vec<(usize, String)>| match names
        .iter()
        .position(|(a, b)| *a == s && b == v)
    {
        Some(p) => p,
        None => {
            names.push((s, v.to_string()));
            names.len() - 1
        }
    };
    let mut pairs = Vec::new();
    for (a, o, b, i) in edges {
        let (x, y) = (node(*a, o, &mut names), node(*b, i, &mut names));
        pairs.push((x, y));
    }
    let mut adj = vec![Vec::new(); names.len()];
    for &(x, y) in &pairs {
        adj[x].push(y);
    }
    // inside each instance: input → output when the output depends on it directly
    let (mut strong, mut weak) = (Vec::new(), Vec::new());
    for (a, _, b, i) in edges {
        let md = slaves[*b].md();
        let outs: Vec<usize> = (0..names.len())
            .filter(|&n| names[n].0 == *b && edges.iter().any(|e| e.0 == *b && e.1 == names[n].1))
            .collect();
        let ni = names
            .iter()
            .position(|(s, v)| s == b && v == i)
            .expect("node");
        let mut direct = false;
        for n in outs {
            if feeds(md, &names[n].1, i) {
                adj[ni].push(n);
                direct = true;
            }
        }
        // any output at all fed directly makes the edge strong (also unconnected outputs)
        let any = md
            .model_variables
            .iter()
            .filter(|v| v.causality == Causality::Output)
            .any(|v| feeds(md, &v.name, i));
        if direct || any {
            strong.push((*a, *b));
        } else {
            weak.push((*a, *b));
        }
    }
    if let Some(cyc) = graph::find_cycle(&adj) {
        let mut path: Vec<String> = cyc
            .iter()
            .map(|&n| format!("{}.{}", slaves[names[n].0].name, names[n].1))
            .collect();
        path.push(path[0].clone());
        return Err(Error::AlgebraicLoop { cycle: path });
    }
    Ok(graph::instance_order(slaves.len(), &strong, &weak))
}
