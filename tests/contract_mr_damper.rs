//! Contract: `model-descriptions/mr_damper.xml` (hand-written) against the code's variable
//! table `<MrDamperFmu as Fmi2Model>::VARIABLES`, GUID, model identifier and feedthrough
//! list. Every attribute is compared both ways; mutation tests show the check fails when
//! either side changes.

use fmi2_export::{
    Causality, Fmi2Model, Initial, ScalarType, Start, ValueRef, Variability, VariableSpec,
};
use mr_damper_fmu::{variables::FEEDTHROUGH, MrDamperFmu};
use quick_xml::events::{BytesStart, Event};
use quick_xml::{Reader, XmlVersion};
use std::collections::{BTreeMap, BTreeSet, HashMap};

const XML_PATH: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/model-descriptions/mr_damper.xml"
);

/// A minimal element tree: name, attributes, children.
#[derive(Debug, Clone)]
struct El {
    name: String,
    attrs: BTreeMap<String, String>,
    children: Vec<El>,
}

impl El {
    fn child(&self, name: &str) -> Option<&El> {
        self.children.iter().find(|c| c.name == name)
    }
    fn attr(&self, key: &str) -> Option<&str> {
        self.attrs.get(key).map(String::as_str)
    }
}

fn element(e: &BytesStart) -> El {
    let attrs = e
        .attributes()
        .map(|a| {
            let a = a.expect("attribute");
            let key = a.key.as_ref().to_owned();
            (
                key,
                a.normalized_value(XmlVersion::Implicit1_0)
                    .unwrap()
                    .into_owned(),
            )
        })
        .collect();
    El {
        name: e.name().as_ref().to_owned(),
        attrs,
        children: Vec::new(),
    }
}

fn parse(text: &str) -> El {
    let mut reader = Reader::from_str(text);
    let mut stack: Vec<El> = vec![El {
        name: String::new(),
        attrs: BTreeMap::new(),
        children: vec![],
    }];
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

/// Every difference between the XML text and the code's side, as readable lines.
fn check(
    text: &str,
    vars: &[VariableSpec],
    guid: &str,
    id: &str,
    feed: &[(ValueRef, &[ValueRef])],
) -> Vec<String> {
    let mut p = Vec::new();
    let root = parse(text);
    let mut expect = |what: &str, got: Option<&str>, want: &str| {
        if got != Some(want) {
            p.push(format!("{what}: xml {got:?}, code {want:?}"));
        }
    };
    expect("root", Some(root.name.as_str()), "fmiModelDescription");
    expect("fmiVersion", root.attr("fmiVersion"), "2.0");
    expect("guid", root.attr("guid"), guid);
    let cs = root.child("CoSimulation").cloned().unwrap_or(El {
        name: String::new(),
        attrs: BTreeMap::new(),
        children: vec![],
    });
    expect("modelIdentifier", cs.attr("modelIdentifier"), id);
    for (k, v) in [
        ("needsExecutionTool", "false"),
        ("canHandleVariableCommunicationStepSize", "true"),
        ("canGetAndSetFMUstate", "false"),
        ("canSerializeFMUstate", "false"),
        ("canNotUseMemoryManagementFunctions", "true"),
    ] {
        expect(k, cs.attr(k), v);
    }
    let de = root.child("DefaultExperiment");
    for (k, v) in [("startTime", 0.0), ("stopTime", 10.0), ("stepSize", 0.005)] {
        if num(de.and_then(|d| d.attr(k))) != Some(v) {
            p.push(format!("DefaultExperiment {k} is not {v}"));
        }
    }
    let units: BTreeSet<&str> = root
        .child("UnitDefinitions")
        .map(|u| u.children.iter().filter_map(|c| c.attr("name")).collect())
        .unwrap_or_default();
    let cats: BTreeSet<&str> = root
        .child("LogCategories")
        .map(|u| u.children.iter().filter_map(|c| c.attr("name")).collect())
        .unwrap_or_default();
    for (name, _) in fmi2_export::logging::LOG_CATEGORIES {
        if !cats.contains(name) {
            p.push(format!(
                "log category {name} of the export layer is not declared"
            ));
        }
    }
    let xml_vars: Vec<&El> = root
        .child("ModelVariables")
        .map(|m| m.children.iter().collect())
        .unwrap_or_default();
    if xml_vars.len() != vars.len() {
        p.push(format!(
            "{} variables in the XML, {} in the code",
            xml_vars.len(),
            vars.len()
        ));
    }
    let xml_names: BTreeSet<&str> = xml_vars.iter().filter_map(|v| v.attr("name")).collect();
    for s in vars {
        if !xml_names.contains(s.name) {
            p.push(format!("{} is in the code but not in the XML", s.name));
        }
    }
    let mut index_of = HashMap::new(); // (type, vr) -> 1-based index
    for (i, x) in xml_vars.iter().enumerate() {
        let name = x.attr("name").unwrap_or("?");
        let Some(s) = vars.get(i) else {
            p.push(format!("{name} is in the XML but not in the code"));
            continue;
        };
        let at = |what: &str| format!("variable {} ({name}) {what}", i + 1);
        if name != s.name {
            p.push(at(&format!("name: code has {} at this position", s.name)));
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
            p.push(at(&format!(
                "initial: xml {:?}, code {initial:?}",
                x.attr("initial")
            )));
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
            p.push(at(&format!(
                "bounds: xml {:?}..{:?}, code {:?}..{:?}",
                t.attr("min"),
                t.attr("max"),
                s.min,
                s.max
            )));
        }
        if index_of
            .insert((s.scalar_type, s.value_reference), i + 1)
            .is_some()
        {
            p.push(at("duplicates a value reference of its type"));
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
    let real_index = |vr: ValueRef| index_of.get(&(ScalarType::Real, vr)).copied().unwrap_or(0);
    let outputs = unknowns("Outputs");
    let want_outputs: BTreeSet<usize> = vars
        .iter()
        .filter(|s| s.causality == Causality::Output)
        .map(|s| {
            index_of
                .get(&(s.scalar_type, s.value_reference))
                .copied()
                .unwrap_or(0)
        })
        .collect();
    if outputs.keys().copied().collect::<BTreeSet<_>>() != want_outputs {
        p.push(format!(
            "<Outputs> {:?} vs outputs {want_outputs:?}",
            outputs.keys()
        ));
    }
    for (out_vr, deps) in feed {
        let idx = real_index(*out_vr);
        let want: Vec<String> = deps.iter().map(|d| real_index(*d).to_string()).collect();
        let got = outputs.get(&idx).cloned().flatten();
        if got
            .as_deref()
            .map(|g| g.split_whitespace().collect::<Vec<_>>().join(" "))
            != Some(want.join(" "))
        {
            p.push(format!(
                "dependencies of output {idx}: xml {got:?}, code {want:?}"
            ));
        }
    }
    let want_initial: BTreeSet<usize> = vars
        .iter()
        .filter(|s| {
            matches!(
                s.causality,
                Causality::Output | Causality::CalculatedParameter
            ) && matches!(s.initial, Some(Initial::Calculated | Initial::Approx))
        })
        .map(|s| {
            index_of
                .get(&(s.scalar_type, s.value_reference))
                .copied()
                .unwrap_or(0)
        })
        .collect();
    let got_initial: BTreeSet<usize> = unknowns("InitialUnknowns").keys().copied().collect();
    if got_initial != want_initial {
        p.push(format!(
            "<InitialUnknowns> {got_initial:?} vs {want_initial:?}"
        ));
    }
    p
}

fn xml() -> String {
    std::fs::read_to_string(XML_PATH).expect("model-descriptions/mr_damper.xml")
}

fn check_code(text: &str, vars: &[VariableSpec]) -> Vec<String> {
    check(
        text,
        vars,
        MrDamperFmu::GUID,
        MrDamperFmu::MODEL_IDENTIFIER,
        FEEDTHROUGH,
    )
}

#[test]
fn xml_matches_the_variable_table() {
    let problems = check_code(&xml(), MrDamperFmu::VARIABLES);
    assert!(
        problems.is_empty(),
        "mr_damper.xml vs code:\n{}",
        problems.join("\n")
    );
}

#[test]
fn the_check_fails_when_the_xml_changes() {
    let text = xml();
    for (from, to) in [
        (r#"name="voltage""#, r#"name="volts""#),
        (r#"valueReference="10""#, r#"valueReference="17""#),
        (r#"start="110000""#, r#"start="110001""#),
        (
            r#"<Real unit="N/m" start="2" min="0"/>"#,
            r#"<Real unit="N/m" start="2"/>"#,
        ),
        (
            r#"<Integer start="1" min="1" max="3"/>"#,
            r#"<Integer start="1" min="1" max="4"/>"#,
        ),
        ("1389c5ca", "1389c5cb"),
        (
            r#"<Unknown index="7" dependencies="1 2""#,
            r#"<Unknown index="7" dependencies="2""#,
        ),
        ("<Unknown index=\"10\"/>", ""),
        (
            r#"causality="input" variability="continuous" description="Stroke velocity"#,
            r#"causality="parameter" variability="fixed" description="Stroke velocity"#,
        ),
        (
            r#"<Real unit="N"/></ScalarVariable>"#,
            r#"<Real unit="kN"/></ScalarVariable>"#,
        ),
    ] {
        assert!(text.contains(from), "mutation source {from} not found");
        let mutated = text.replacen(from, to, 1);
        assert!(
            !check_code(&mutated, MrDamperFmu::VARIABLES).is_empty(),
            "not caught: {from} -> {to}"
        );
    }
}

#[test]
fn the_check_fails_when_the_code_changes() {
    let text = xml();
    let base: Vec<VariableSpec> = MrDamperFmu::VARIABLES.to_vec();
    let mutations: [fn(&mut Vec<VariableSpec>); 6] = [
        |v| v[0].value_reference = 7,
        |v| v[12].start = Start::Real(11.0),
        |v| v[12].min = None,
        |v| v[3].unit = Some("kN"),
        |v| {
            v.pop();
        },
        |v| v.swap(4, 5),
    ];
    for (i, m) in mutations.iter().enumerate() {
        let mut vars = base.clone();
        m(&mut vars);
        assert!(
            !check_code(&text, &vars).is_empty(),
            "code mutation {i} not caught"
        );
    }
    assert!(!check(
        &text,
        &base,
        "{00000000-0000-0000-0000-000000000000}",
        "mr_damper",
        FEEDTHROUGH
    )
    .is_empty());
    assert!(!check(&text, &base, MrDamperFmu::GUID, "mrdamper", FEEDTHROUGH).is_empty());
    let feed: &[(ValueRef, &[ValueRef])] = &[(10, &[0, 1, 2])];
    assert!(!check(&text, &base, MrDamperFmu::GUID, "mr_damper", feed).is_empty());
}
