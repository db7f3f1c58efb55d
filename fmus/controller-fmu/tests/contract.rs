//! Contract: `model-descriptions/controller.xml` (hand-written) against the variable table
//! `<ControllerFmu as Fmi2Model>::VARIABLES`, the GUID and the model identifier, both ways;
//! a mutation of either side makes the check fail.

use controller_fmu::ControllerFmu;
use fmi2_export::{Causality, Fmi2Model, Initial, ScalarType, Start, Variability, VariableSpec};
use quick_xml::events::Event;
use quick_xml::{Reader, XmlVersion};
use std::collections::{BTreeMap, BTreeSet};

const XML_PATH: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../model-descriptions/controller.xml"
);

/// An XML element: name, attributes, the attributes of its first child (the type element)
/// and its path of ancestors.
#[derive(Debug, Clone, Default)]
struct El {
    name: String,
    parent: String,
    attrs: BTreeMap<String, String>,
    type_name: String,
    type_attrs: BTreeMap<String, String>,
}

fn parse(text: &str) -> Vec<El> {
    let mut reader = Reader::from_str(text);
    let mut stack: Vec<String> = Vec::new();
    let mut out: Vec<El> = Vec::new();
    loop {
        let ev = reader.read_event().expect("well-formed XML");
        let (e, empty) = match &ev {
            Event::Start(e) => (e.clone(), false),
            Event::Empty(e) => (e.clone(), true),
            Event::End(_) => {
                stack.pop();
                continue;
            }
            Event::Eof => break,
            _ => continue,
        };
        let name = e.name().as_ref().to_owned();
        let attrs: BTreeMap<String, String> = e
            .attributes()
            .map(|a| {
                let a = a.unwrap();
                (
                    a.key.as_ref().to_owned(),
                    a.normalized_value(XmlVersion::Implicit1_0)
                        .unwrap()
                        .into_owned(),
                )
            })
            .collect();
        let parent = stack.last().cloned().unwrap_or_default();
        if parent == "ScalarVariable" {
            let sv = out.last_mut().unwrap();
            sv.type_name = name.clone();
            sv.type_attrs = attrs.clone();
        }
        out.push(El {
            name: name.clone(),
            parent,
            attrs,
            ..El::default()
        });
        if !empty {
            stack.push(name);
        }
    }
    out
}

fn fmt_start(s: &Start) -> Option<String> {
    match s {
        Start::None => None,
        Start::Real(x) => Some(format!("{x}")),
        Start::Integer(i) => Some(i.to_string()),
        Start::Boolean(b) => Some(b.to_string()),
        Start::String(s) => Some((*s).to_string()),
    }
}

fn check(text: &str, vars: &[VariableSpec], guid: &str, id: &str) -> Vec<String> {
    let els = parse(text);
    let mut p = Vec::new();
    let root = els
        .iter()
        .find(|e| e.name == "fmiModelDescription")
        .unwrap();
    let want = |p: &mut Vec<String>, what: &str, got: Option<&String>, want: &str| {
        if got.map(String::as_str) != Some(want) {
            p.push(format!("{what}: xml {got:?}, code {want:?}"));
        }
    };
    want(&mut p, "fmiVersion", root.attrs.get("fmiVersion"), "2.0");
    want(&mut p, "guid", root.attrs.get("guid"), guid);
    want(
        &mut p,
        "naming",
        root.attrs.get("variableNamingConvention"),
        "structured",
    );
    let cs = els.iter().find(|e| e.name == "CoSimulation").unwrap();
    want(
        &mut p,
        "modelIdentifier",
        cs.attrs.get("modelIdentifier"),
        id,
    );
    want(
        &mut p,
        "needsExecutionTool",
        cs.attrs.get("needsExecutionTool"),
        "false",
    );
    let units: BTreeSet<&str> = els
        .iter()
        .filter(|e| e.name == "Unit")
        .filter_map(|e| e.attrs.get("name").map(String::as_str))
        .collect();
    let cats: BTreeSet<&str> = els
        .iter()
        .filter(|e| e.name == "Category")
        .filter_map(|e| e.attrs.get("name").map(String::as_str))
        .collect();
    for (c, _) in fmi2_export::logging::LOG_CATEGORIES {
        if !cats.contains(c) {
            p.push(format!("log category {c} not declared"));
        }
    }
    let svs: Vec<&El> = els.iter().filter(|e| e.name == "ScalarVariable").collect();
    if svs.len() != vars.len() {
        p.push(format!(
            "{} variables in the XML, {} in the code",
            svs.len(),
            vars.len()
        ));
    }
    let mut outputs = BTreeSet::new();
    for (i, (x, s)) in svs.iter().zip(vars).enumerate() {
        let at = |w: &str| format!("variable {} ({}): {w}", i + 1, s.name);
        let a = |k: &str| x.attrs.get(k).cloned();
        if a("name").as_deref() != Some(s.name) {
            p.push(at(&format!("name {:?}", a("name"))));
        }
        if a("valueReference") != Some(s.value_reference.to_string()) {
            p.push(at("valueReference"));
        }
        let caus = match s.causality {
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculatedParameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Local => "local",
            Causality::Independent => "independent",
        };
        if a("causality").as_deref().unwrap_or("local") != caus {
            p.push(at("causality"));
        }
        let var = match s.variability {
            Variability::Constant => "constant",
            Variability::Fixed => "fixed",
            Variability::Tunable => "tunable",
            Variability::Discrete => "discrete",
            Variability::Continuous => "continuous",
        };
        if a("variability").as_deref().unwrap_or("continuous") != var {
            p.push(at("variability"));
        }
        let init = s.initial.map(|i| match i {
            Initial::Exact => "exact",
            Initial::Approx => "approx",
            Initial::Calculated => "calculated",
        });
        if a("initial").as_deref() != init {
            p.push(at("initial"));
        }
        if a("description").as_deref() != Some(s.description) {
            p.push(at("description"));
        }
        let ty = match s.scalar_type {
            ScalarType::Real => "Real",
            ScalarType::Integer => "Integer",
            ScalarType::Boolean => "Boolean",
            ScalarType::String => "String",
        };
        if x.type_name != ty {
            p.push(at(&format!("type {}", x.type_name)));
        }
        let t = |k: &str| x.type_attrs.get(k).cloned();
        let num = |v: Option<String>| v.map(|v| v.parse::<f64>().unwrap_or(f64::NAN));
        let start_ok = match s.start {
            Start::Real(v) => num(t("start")) == Some(v),
            _ => t("start") == fmt_start(&s.start),
        };
        if !start_ok {
            p.push(at(&format!("start {:?} vs {:?}", t("start"), s.start)));
        }
        if t("unit").as_deref() != s.unit {
            p.push(at("unit"));
        }
        if let Some(u) = t("unit") {
            if !units.contains(u.as_str()) {
                p.push(at(&format!("unit {u} not in UnitDefinitions")));
            }
        }
        if num(t("min")) != s.min || num(t("max")) != s.max {
            p.push(at("bounds"));
        }
        if s.causality == Causality::Output {
            outputs.insert((i + 1).to_string());
        }
    }
    let listed = |section: &str| -> BTreeSet<String> {
        let mut in_section = false;
        let mut set = BTreeSet::new();
        for e in &els {
            if e.name == section {
                in_section = true;
            } else if e.name == "Unknown" && e.parent == section && in_section {
                set.insert(e.attrs.get("index").cloned().unwrap_or_default());
                if section == "Outputs"
                    && e.attrs.get("dependencies").map(String::as_str) != Some("")
                {
                    p_push_dep(&mut set, e);
                }
            }
        }
        set
    };
    fn p_push_dep(set: &mut BTreeSet<String>, e: &El) {
        // A declared dependency is a contract change (no direct feedthrough): flag it.
        set.insert(format!("dependency of {:?}", e.attrs.get("index")));
    }
    if listed("Outputs") != outputs {
        p.push("<Outputs> do not list exactly the outputs with dependencies=\"\"".into());
    }
    if listed("InitialUnknowns") != outputs {
        p.push("<InitialUnknowns> do not list exactly the outputs".into());
    }
    p
}

fn xml() -> String {
    std::fs::read_to_string(XML_PATH).expect("model-descriptions/controller.xml")
}

#[test]
fn xml_matches_the_variable_table() {
    let problems = check(
        &xml(),
        ControllerFmu::VARIABLES,
        ControllerFmu::GUID,
        ControllerFmu::MODEL_IDENTIFIER,
    );
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

#[test]
fn the_check_fails_when_either_side_changes() {
    let text = xml();
    let vars = ControllerFmu::VARIABLES;
    for (from, to) in [
        ("name=\"a[3]\"", "name=\"a[33]\""),
        ("valueReference=\"1002\"", "valueReference=\"1012\""),
        ("start=\"3000000000\"", "start=\"3100000000\""),
        (
            "<Unknown index=\"82\" dependencies=\"\"/>",
            "<Unknown index=\"82\" dependencies=\"1\"/>",
        ),
        ("unit=\"m/s2\" start", "unit=\"m/s\" start"),
    ] {
        assert!(text.contains(from), "{from}");
        let bad = text.replacen(from, to, 1);
        assert!(
            !check(&bad, vars, ControllerFmu::GUID, "controller").is_empty(),
            "{from} -> {to} went unnoticed"
        );
    }
    let mut changed = vars.to_vec();
    changed[5].description = "changed";
    assert!(!check(&text, &changed, ControllerFmu::GUID, "controller").is_empty());
    changed = vars.to_vec();
    changed.pop();
    assert!(!check(&text, &changed, ControllerFmu::GUID, "controller").is_empty());
    assert!(!check(
        &text,
        vars,
        "{00000000-0000-0000-0000-000000000000}",
        "controller"
    )
    .is_empty());
}
