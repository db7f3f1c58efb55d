//! Contract check shared by the FMU crates' `tests/contract.rs`: a hand-written
//! `modelDescription.xml` against the code's side of an [`Fmi2Model`] (its `VARIABLES` table,
//! `GUID`, `MODEL_IDENTIFIER` and feedthrough list), compared both ways.
//!
//! What is checked:
//! - the root element, `fmiVersion="2.0"`, the GUID, `modelName` (the model identifier) and
//!   `variableNamingConvention`;
//! - `<CoSimulation>`: `modelIdentifier` and the capability flags the export layer implements
//!   (the FMU-state flags as the model's `FMU_STATE` declares them);
//! - `<DefaultExperiment>` is present and sane (optionally: exact values);
//! - every log category of the export layer is declared;
//! - every `<ScalarVariable>`, in order: name, value reference (unique per type), causality,
//!   variability, initial, description, type element, start, unit (declared in
//!   `<UnitDefinitions>`), min and max (an Integer's as integer literals, as the schema's
//!   xs:int wants); variables missing on either side;
//! - `<ModelStructure>`: `<Outputs>` lists exactly the outputs with the code's dependencies
//!   (no dependencies: `dependencies=""`), the feedthrough list covers exactly the outputs,
//!   and `<InitialUnknowns>` lists exactly the outputs and calculated parameters whose
//!   initial is `calculated` or `approx`.
//!
//! ```ignore
//! let code = fmi2_contract::Code::of::<MyFmu>().feedthrough(FEEDTHROUGH);
//! fmi2_contract::assert_matches(XML_PATH, &code);
//! fmi2_contract::assert_xml_mutations_caught(&text, &code, &[("from", "to")]);
//! ```

use fmi2_description::initial::default_initial;
use fmi2_description::xml::{self, Element};
use fmi2_export::{Causality, Fmi2Model, Initial, ScalarType, Start, ValueRef, VariableSpec};
use std::collections::{BTreeMap, BTreeSet, HashMap};
use std::path::Path;

/// `variableNamingConvention` of a model description.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Naming {
    Flat,
    Structured,
}

impl Naming {
    fn as_str(self) -> &'static str {
        match self {
            Naming::Flat => "flat",
            Naming::Structured => "structured",
        }
    }
}

/// What the code side declares; build it with [`Code::of`] and adjust with the setters.
#[derive(Debug, Clone)]
pub struct Code<'a> {
    /// The variable table, in the XML's order.
    pub vars: &'a [VariableSpec],
    pub guid: &'a str,
    pub model_identifier: &'a str,
    pub naming: Naming,
    /// Each Real output's value reference with the Real value references it depends on.
    pub feedthrough: Vec<(ValueRef, Vec<ValueRef>)>,
    /// `(startTime, stopTime, stepSize)` the XML must declare, if pinned.
    pub default_experiment: Option<(f64, f64, f64)>,
    /// `canGetAndSetFMUstate` and `canSerializeFMUstate`: what the model's
    /// [`Fmi2Model::FMU_STATE`] supports.
    pub fmu_state: (bool, bool),
}

impl<'a> Code<'a> {
    /// The code side of `M`: its variables, GUID and model identifier; naming `structured` if
    /// any variable name has `[` or `.` (else `flat`); no feedthrough (every output is listed
    /// with `dependencies=""`; outputs that are not Real always are).
    pub fn of<M: Fmi2Model>() -> Self {
        let vars = M::VARIABLES;
        let structured = vars.iter().any(|v| v.name.contains(['[', '.']));
        Code {
            vars,
            guid: M::GUID,
            model_identifier: M::MODEL_IDENTIFIER,
            naming: if structured {
                Naming::Structured
            } else {
                Naming::Flat
            },
            feedthrough: vars
                .iter()
                .filter(|v| v.causality == Causality::Output && v.scalar_type == ScalarType::Real)
                .map(|v| (v.value_reference, Vec::new()))
                .collect(),
            default_experiment: None,
            fmu_state: (
                fmi2_export::fmu_state::can_get_and_set::<M>(),
                fmi2_export::fmu_state::can_serialize::<M>(),
            ),
        }
    }
    /// Another variable table (for mutations of the code side).
    pub fn vars(mut self, vars: &'a [VariableSpec]) -> Self {
        self.vars = vars;
        self
    }
    pub fn guid(mut self, guid: &'a str) -> Self {
        self.guid = guid;
        self
    }
    pub fn model_identifier(mut self, id: &'a str) -> Self {
        self.model_identifier = id;
        self
    }
    pub fn naming(mut self, naming: Naming) -> Self {
        self.naming = naming;
        self
    }
    /// The outputs' dependencies, e.g. a crate's `variables::FEEDTHROUGH`.
    pub fn feedthrough<D: AsRef<[ValueRef]>>(mut self, feed: &[(ValueRef, D)]) -> Self {
        self.feedthrough = feed
            .iter()
            .map(|(o, d)| (*o, d.as_ref().to_vec()))
            .collect();
        self
    }
    /// Pin the `<DefaultExperiment>` values.
    pub fn default_experiment(mut self, start: f64, stop: f64, step: f64) -> Self {
        self.default_experiment = Some((start, stop, step));
        self
    }
}

fn type_name(t: ScalarType) -> &'static str {
    match t {
        ScalarType::Real => "Real",
        ScalarType::Integer => "Integer",
        ScalarType::Boolean => "Boolean",
        ScalarType::String => "String",
    }
}

fn num(s: Option<&str>) -> Option<f64> {
    s.map(|v| v.trim().parse::<f64>().unwrap_or(f64::NAN))
}

/// The `initial` a variable has when the attribute is left out: the default of the FMI 2.0
/// causality × variability table.
fn effective_initial(s: &VariableSpec) -> Option<Initial> {
    s.initial
        .or_else(|| default_initial(s.causality, s.variability))
}

/// Every difference between the XML text and the code side of `M` with [`Code::of`]'s
/// defaults, as readable lines (empty: they agree).
pub fn check_model<M: Fmi2Model>(xml: &str) -> Vec<String> {
    check(xml, &Code::of::<M>())
}

/// Every difference between the XML text and `code`, as readable lines (empty: they agree).
pub fn check(xml: &str, code: &Code) -> Vec<String> {
    let root = match xml::parse(xml) {
        Ok(r) => r,
        Err(e) => return vec![e.to_string()],
    };
    let mut p = Vec::new();
    let mut expect = |what: &str, got: Option<&str>, want: &str| {
        if got != Some(want) {
            p.push(format!("{what}: xml {got:?}, code {want:?}"));
        }
    };
    expect("root", Some(root.name.as_str()), "fmiModelDescription");
    expect("fmiVersion", root.attr("fmiVersion"), "2.0");
    expect("guid", root.attr("guid"), code.guid);
    expect("modelName", root.attr("modelName"), code.model_identifier);
    expect(
        "variableNamingConvention",
        root.attr("variableNamingConvention"),
        code.naming.as_str(),
    );
    let cs = root.child("CoSimulation");
    let cs_attr = |k: &str| cs.and_then(|c| c.attr(k));
    expect(
        "modelIdentifier",
        cs_attr("modelIdentifier"),
        code.model_identifier,
    );
    let flag = |b: bool| if b { "true" } else { "false" };
    for (k, v) in [
        ("needsExecutionTool", "false"),
        ("canHandleVariableCommunicationStepSize", "true"),
        ("canGetAndSetFMUstate", flag(code.fmu_state.0)),
        ("canSerializeFMUstate", flag(code.fmu_state.1)),
        ("canNotUseMemoryManagementFunctions", "true"),
    ] {
        expect(k, cs_attr(k), v);
    }
    let de = root.child("DefaultExperiment");
    let de_attr = |k: &str| num(de.and_then(|d| d.attr(k)));
    let (start, stop, step) = (
        de_attr("startTime"),
        de_attr("stopTime"),
        de_attr("stepSize"),
    );
    match code.default_experiment {
        Some((t0, t1, h)) => {
            for (k, got, want) in [
                ("startTime", start, t0),
                ("stopTime", stop, t1),
                ("stepSize", step, h),
            ] {
                if got != Some(want) {
                    p.push(format!("DefaultExperiment {k} is {got:?}, not {want}"));
                }
            }
        }
        None => {
            let sane = matches!((start, stop, step),
                (Some(t0), Some(t1), Some(h)) if t0.is_finite() && t1 > t0 && h > 0.0);
            if !sane {
                p.push(format!(
                    "DefaultExperiment: startTime {start:?}, stopTime {stop:?}, stepSize {step:?}"
                ));
            }
        }
    }
    let names_of = |section: &str| -> BTreeSet<&str> {
        root.child(section)
            .map(|u| u.children.iter().filter_map(|c| c.attr("name")).collect())
            .unwrap_or_default()
    };
    let units = names_of("UnitDefinitions");
    let cats = names_of("LogCategories");
    for (name, _) in fmi2_export::logging::LOG_CATEGORIES {
        if !cats.contains(name) {
            p.push(format!(
                "log category {name} of the export layer is not declared"
            ));
        }
    }
    let xml_vars: Vec<&Element> = root
        .child("ModelVariables")
        .map(|m| m.children.iter().collect())
        .unwrap_or_default();
    if xml_vars.len() != code.vars.len() {
        p.push(format!(
            "{} variables in the XML, {} in the code",
            xml_vars.len(),
            code.vars.len()
        ));
    }
    let xml_names: BTreeSet<&str> = xml_vars.iter().filter_map(|v| v.attr("name")).collect();
    for s in code.vars {
        if !xml_names.contains(s.name) {
            p.push(format!("{} is in the code but not in the XML", s.name));
        }
    }
    let mut index_of = HashMap::new(); // (type, vr) -> 1-based index
    for (i, x) in xml_vars.iter().enumerate() {
        let name = x.attr("name").unwrap_or("?");
        if x.name != "ScalarVariable" {
            p.push(format!("element {} in ModelVariables", x.name));
        }
        let Some(s) = code.vars.get(i) else {
            p.push(format!("{name} is in the XML but not in the code"));
            continue;
        };
        let at = |what: &str| format!("variable {} ({name}) {what}", i + 1);
        if name != s.name {
            p.push(at(&format!("name: code has {} at this position", s.name)));
        }
        if x.attr("valueReference") != Some(s.value_reference.to_string().as_str()) {
            p.push(at(&format!(
                "valueReference: xml {:?}, code {}",
                x.attr("valueReference"),
                s.value_reference
            )));
        }
        if x.attr("causality").unwrap_or("local") != s.causality.as_str() {
            p.push(at(&format!(
                "causality: xml {:?}, code {:?}",
                x.attr("causality"),
                s.causality
            )));
        }
        if x.attr("variability").unwrap_or("continuous") != s.variability.as_str() {
            p.push(at(&format!(
                "variability: xml {:?}, code {:?}",
                x.attr("variability"),
                s.variability
            )));
        }
        let init = s.initial.map(Initial::as_str);
        if x.attr("initial") != init {
            p.push(at(&format!(
                "initial: xml {:?}, code {init:?}",
                x.attr("initial")
            )));
        }
        if x.attr("description") != Some(s.description) {
            p.push(at(&format!(
                "description: xml {:?}, code {:?}",
                x.attr("description"),
                s.description
            )));
        }
        if index_of
            .insert((s.scalar_type, s.value_reference), i + 1)
            .is_some()
        {
            p.push(at("duplicates a value reference of its type"));
        }
        let Some(t) = x.children.first() else {
            p.push(at("has no type element"));
            continue;
        };
        if t.name != type_name(s.scalar_type) {
            p.push(at(&format!("type {} vs {:?}", t.name, s.scalar_type)));
        }
        let start_ok = match s.start {
            Start::None => t.attr("start").is_none(),
            Start::Real(v) => num(t.attr("start")) == Some(v),
            Start::Integer(v) => t.attr("start").and_then(|s| s.parse::<i32>().ok()) == Some(v),
            Start::Boolean(v) => t.attr("start") == Some(if v { "true" } else { "false" }),
            Start::String(v) => t.attr("start") == Some(v),
        };
        if !start_ok {
            p.push(at(&format!(
                "start: xml {:?}, code {:?}",
                t.attr("start"),
                s.start
            )));
        }
        if t.attr("unit") != s.unit {
            p.push(at(&format!(
                "unit: xml {:?}, code {:?}",
                t.attr("unit"),
                s.unit
            )));
        }
        if let Some(u) = t.attr("unit") {
            if !units.contains(u) {
                p.push(at(&format!("unit {u} is not in UnitDefinitions")));
            }
        }
        if num(t.attr("min")) != s.min || num(t.attr("max")) != s.max {
            p.push(at(&format!(
                "bounds: xml {:?}..{:?}, code {:?}..{:?}",
                t.attr("min"),
                t.attr("max"),
                s.min,
                s.max
            )));
        }
        if s.scalar_type == ScalarType::Integer {
            for a in ["min", "max"] {
                if let Some(v) = t.attr(a).filter(|v| v.trim().parse::<i32>().is_err()) {
                    p.push(at(&format!("{a}={v:?} is not an integer (xs:int)")));
                }
            }
        }
    }
    // ModelStructure: Outputs (with dependencies) and InitialUnknowns.
    let ms = root.child("ModelStructure");
    let unknowns = |section: &str| -> BTreeMap<usize, Option<String>> {
        ms.and_then(|m| m.child(section))
            .map(|o| {
                o.children
                    .iter()
                    .map(|u| {
                        (
                            num(u.attr("index")).unwrap_or(0.0) as usize,
                            u.attr("dependencies").map(str::to_owned),
                        )
                    })
                    .collect()
            })
            .unwrap_or_default()
    };
    let idx = |s: &VariableSpec| {
        index_of
            .get(&(s.scalar_type, s.value_reference))
            .copied()
            .unwrap_or(0)
    };
    let real_index = |r: ValueRef| index_of.get(&(ScalarType::Real, r)).copied().unwrap_or(0);
    let outputs = unknowns("Outputs");
    let want: BTreeSet<usize> = code
        .vars
        .iter()
        .filter(|s| s.causality == Causality::Output)
        .map(idx)
        .collect();
    if outputs.keys().copied().collect::<BTreeSet<_>>() != want {
        p.push(format!(
            "<Outputs> {:?} vs outputs {want:?}",
            outputs.keys()
        ));
    }
    let listed: BTreeSet<usize> = code
        .feedthrough
        .iter()
        .map(|(o, _)| real_index(*o))
        .collect();
    let want_real: BTreeSet<usize> = code
        .vars
        .iter()
        .filter(|s| s.causality == Causality::Output && s.scalar_type == ScalarType::Real)
        .map(idx)
        .collect();
    if listed != want_real {
        p.push(format!(
            "feedthrough list {listed:?} does not cover exactly the Real outputs {want_real:?}"
        ));
    }
    // Outputs of the other types are discrete functions of the state: no dependencies.
    for s in code
        .vars
        .iter()
        .filter(|s| s.causality == Causality::Output && s.scalar_type != ScalarType::Real)
    {
        let i = idx(s);
        let got = outputs.get(&i).cloned().flatten();
        if got.as_deref() != Some("") {
            p.push(format!(
                "dependencies of output {i}: xml {got:?}, code \"\""
            ));
        }
    }
    for (out_vr, deps) in &code.feedthrough {
        let i = real_index(*out_vr);
        let mut d: Vec<usize> = deps.iter().map(|d| real_index(*d)).collect();
        d.sort_unstable();
        let want = d.iter().map(usize::to_string).collect::<Vec<_>>().join(" ");
        let got = outputs.get(&i).cloned().flatten();
        if got
            .as_deref()
            .map(|g| g.split_whitespace().collect::<Vec<_>>().join(" "))
            != Some(want.clone())
        {
            p.push(format!(
                "dependencies of output {i}: xml {got:?}, code {want:?}"
            ));
        }
    }
    let want_init: BTreeSet<usize> = code
        .vars
        .iter()
        .filter(|s| {
            matches!(
                s.causality,
                Causality::Output | Causality::CalculatedParameter
            ) && matches!(
                effective_initial(s),
                Some(Initial::Calculated | Initial::Approx)
            )
        })
        .map(idx)
        .collect();
    let got_init: BTreeSet<usize> = unknowns("InitialUnknowns").keys().copied().collect();
    if got_init != want_init {
        p.push(format!("<InitialUnknowns> {got_init:?} vs {want_init:?}"));
    }
    p
}

/// Read `path` and panic with every difference from `code`, if any.
pub fn assert_matches(path: impl AsRef<Path>, code: &Code) {
    let path = path.as_ref();
    let text =
        std::fs::read_to_string(path).unwrap_or_else(|e| panic!("reading {}: {e}", path.display()));
    let p = check(&text, code);
    assert!(
        p.is_empty(),
        "{} vs code:\n{}",
        path.display(),
        p.join("\n")
    );
}

/// [`assert_matches`] with [`Code::of`]'s defaults.
pub fn assert_model_matches<M: Fmi2Model>(path: impl AsRef<Path>) {
    assert_matches(path, &Code::of::<M>());
}

/// Panic unless `check(xml, code)` reports something (`what` names the mutation).
pub fn assert_caught(xml: &str, code: &Code, what: &str) {
    assert!(!check(xml, code).is_empty(), "not caught: {what}");
}

/// Each `(from, to)`: `from` occurs in `xml`, and replacing its first occurrence by `to`
/// makes the check against `code` fail.
pub fn assert_xml_mutations_caught(xml: &str, code: &Code, mutations: &[(&str, &str)]) {
    for (from, to) in mutations {
        assert!(xml.contains(from), "mutation source {from} not found");
        assert_caught(&xml.replacen(from, to, 1), code, &format!("{from} -> {to}"));
    }
}

/// Each mutation of a copy of `code.vars` makes the check of `xml` fail.
pub fn assert_code_mutations_caught(
    xml: &str,
    code: &Code,
    mutations: &[fn(&mut Vec<VariableSpec>)],
) {
    for (i, m) in mutations.iter().enumerate() {
        let mut vars = code.vars.to_vec();
        m(&mut vars);
        assert_caught(
            xml,
            &code.clone().vars(&vars),
            &format!("code mutation {i}"),
        );
    }
}
