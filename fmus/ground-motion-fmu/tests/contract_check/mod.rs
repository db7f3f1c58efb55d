//! XML-vs-code contract check shared by the `ground_motion` and `shear_building` FMU tests
//! (the latter includes this file by path): every attribute of every `<ScalarVariable>`, the
//! GUID, the model identifier, the capability flags, units, log categories, `<Outputs>` with
//! their dependencies and `<InitialUnknowns>`, compared both ways.
#![allow(dead_code)]

use fmi2_export::{Causality, Initial, ScalarType, Start, ValueRef, Variability, VariableSpec};
use quick_xml::events::{BytesStart, Event};
use quick_xml::{Reader, XmlVersion};
use std::collections::{BTreeMap, BTreeSet, HashMap};

#[derive(Debug, Clone, Default)]
pub struct El {
    pub name: String,
    pub attrs: BTreeMap<String, String>,
    pub children: Vec<El>,
}

impl El {
    pub fn child(&self, name: &str) -> Option<&El> {
        self.children.iter().find(|c| c.name == name)
    }
    pub fn attr(&self, key: &str) -> Option<&str> {
        self.attrs.get(key).map(String::as_str)
    }
}

fn element(e: &BytesStart) -> El {
    let attrs = e
        .attributes()
        .map(|a| {
            let a = a.expect("attribute");
            let v = a
                .normalized_value(XmlVersion::Implicit1_0)
                .unwrap()
                .into_owned();
            (a.key.as_ref().to_owned(), v)
        })
        .collect();
    El {
        name: e.name().as_ref().to_owned(),
        attrs,
        children: Vec::new(),
    }
}

pub fn parse(text: &str) -> El {
    let mut reader = Reader::from_str(text);
    let mut stack = vec![El::default()];
    loop {
        match reader.read_event().expect("well-formed XML") {
            Event::Start(e) => stack.push(element(&e)),
            Event::Empty(e) => {
                let el = element(&e);
                stack.last_mut().unwrap().children.push(el);
            }
            Event::End(_) => {
                let el = stack.pop().unwrap();
                stack.last_mut().unwrap().children.push(el);
            }
            Event::Eof => break,
            _ => {}
        }
    }
    stack
        .pop()
        .unwrap()
        .children
        .into_iter()
        .next()
        .expect("root element")
}

fn causality(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::CalculatedParameter => "calculatedParameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Local => "local",
        Causality::Independent => "independent",
    }
}

fn variability(v: Variability) -> &'static str {
    match v {
        Variability::Constant => "constant",
        Variability::Fixed => "fixed",
        Variability::Tunable => "tunable",
        Variability::Discrete => "discrete",
        Variability::Continuous => "continuous",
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

/// What the code side declares.
pub struct Code<'a> {
    pub vars: &'a [VariableSpec],
    pub guid: &'a str,
    pub id: &'a str,
    pub feed: &'a [(ValueRef, &'a [ValueRef])],
    pub naming: &'a str,
}

/// Every difference, as readable lines (empty: the XML and the code agree).
pub fn check(text: &str, code: &Code) -> Vec<String> {
    let mut p = Vec::new();
    let root = parse(text);
    let mut expect = |what: &str, got: Option<&str>, want: &str| {
        if got != Some(want) {
            p.push(format!("{what}: xml {got:?}, code {want:?}"));
        }
    };
    expect("root", Some(root.name.as_str()), "fmiModelDescription");
    expect("fmiVersion", root.attr("fmiVersion"), "2.0");
    expect("guid", root.attr("guid"), code.guid);
    expect("modelName", root.attr("modelName"), code.id);
    expect(
        "variableNamingConvention",
        root.attr("variableNamingConvention"),
        code.naming,
    );
    let cs = root.child("CoSimulation").cloned().unwrap_or_default();
    expect("modelIdentifier", cs.attr("modelIdentifier"), code.id);
    for (k, v) in [
        ("needsExecutionTool", "false"),
        ("canHandleVariableCommunicationStepSize", "true"),
        ("canGetAndSetFMUstate", "false"),
        ("canSerializeFMUstate", "false"),
        ("canNotUseMemoryManagementFunctions", "true"),
    ] {
        expect(k, cs.attr(k), v);
    }
    let names_of = |section: &str| -> BTreeSet<String> {
        root.child(section)
            .map(|u| {
                u.children
                    .iter()
                    .filter_map(|c| c.attr("name").map(str::to_owned))
                    .collect()
            })
            .unwrap_or_default()
    };
    let units = names_of("UnitDefinitions");
    let cats: BTreeSet<String> = names_of("LogCategories");
    let cats: BTreeSet<&str> = cats.iter().map(String::as_str).collect();
    for (name, _) in fmi2_export::logging::LOG_CATEGORIES {
        if !cats.contains(name) {
            p.push(format!("log category {name} is not declared"));
        }
    }
    let xml_vars: Vec<&El> = root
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
    let mut index_of = HashMap::new();
    for (i, x) in xml_vars.iter().enumerate() {
        let name = x.attr("name").unwrap_or("?");
        let Some(s) = code.vars.get(i) else {
            p.push(format!("{name} is in the XML but not in the code"));
            continue;
        };
        let at = |what: &str| format!("variable {} ({name}) {what}", i + 1);
        if name != s.name {
            p.push(at(&format!("name: code has {}", s.name)));
        }
        if num(x.attr("valueReference")) != Some(f64::from(s.value_reference)) {
            p.push(at(&format!("valueReference: code {}", s.value_reference)));
        }
        if x.attr("causality").unwrap_or("local") != causality(s.causality) {
            p.push(at("causality"));
        }
        if x.attr("variability").unwrap_or("continuous") != variability(s.variability) {
            p.push(at("variability"));
        }
        let initial = s.initial.map(|i| match i {
            Initial::Exact => "exact",
            Initial::Approx => "approx",
            Initial::Calculated => "calculated",
        });
        if x.attr("initial") != initial {
            p.push(at("initial"));
        }
        if x.attr("description") != Some(s.description) {
            p.push(at("description"));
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
            p.push(at("bounds"));
        }
        if index_of
            .insert((s.scalar_type, s.value_reference), i + 1)
            .is_some()
        {
            p.push(at("duplicates a value reference of its type"));
        }
    }
    for s in code.vars.iter().skip(xml_vars.len()) {
        p.push(format!("{} is in the code but not in the XML", s.name));
    }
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
    let listed: BTreeSet<usize> = code.feed.iter().map(|(o, _)| real_index(*o)).collect();
    if listed != want {
        p.push("feedthrough list does not cover exactly the outputs".into());
    }
    for (out_vr, deps) in code.feed {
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
            ) && matches!(s.initial, Some(Initial::Calculated | Initial::Approx))
        })
        .map(idx)
        .collect();
    let got_init: BTreeSet<usize> = unknowns("InitialUnknowns").keys().copied().collect();
    if got_init != want_init {
        p.push(format!("<InitialUnknowns> {got_init:?} vs {want_init:?}"));
    }
    p
}
