//! Contract: `model-descriptions/identifier.xml` against the code's variable table, both ways
//! (the checker is shared with the ground_motion FMU's test), with mutations.

#[path = "../../ground-motion-fmu/tests/contract_check/mod.rs"]
mod contract_check;
use contract_check::{check, Code};
use fmi2_export::{Fmi2Model, Start, ValueRef, VariableSpec};
use identifier_fmu::{variables::feedthrough, IdentifierFmu};

const XML: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../model-descriptions/identifier.xml"
);

fn problems(text: &str, vars: &[VariableSpec], guid: &str) -> Vec<String> {
    let feed = feedthrough();
    let feed: Vec<(ValueRef, &[ValueRef])> = feed.iter().map(|(o, d)| (*o, d.as_slice())).collect();
    check(
        text,
        &Code {
            vars,
            guid,
            id: IdentifierFmu::MODEL_IDENTIFIER,
            feed: &feed,
            naming: "structured",
        },
    )
}

fn xml() -> String {
    std::fs::read_to_string(XML).expect("model-descriptions/identifier.xml")
}

#[test]
fn xml_matches_the_variable_table() {
    let p = problems(&xml(), IdentifierFmu::VARIABLES, IdentifierFmu::GUID);
    assert!(p.is_empty(), "identifier.xml vs code:\n{}", p.join("\n"));
}

#[test]
fn mutations_are_caught() {
    let text = xml();
    for (from, to) in [
        (r#"name="k_hat[7]""#, r#"name="k_hat[8]""#),
        (r#"valueReference="1003""#, r#"valueReference="1004""#),
        (
            r#"<Integer start="3" min="1" max="7"/>"#,
            r#"<Integer start="4" min="1" max="7"/>"#,
        ),
        (
            r#"variableNamingConvention="structured""#,
            r#"variableNamingConvention="flat""#,
        ),
        (r#"<Real unit="N/m"/>"#, r#"<Real unit="N"/>"#),
    ] {
        assert!(text.contains(from), "mutation source {from} not found");
        let m = text.replacen(from, to, 1);
        assert!(
            !problems(&m, IdentifierFmu::VARIABLES, IdentifierFmu::GUID).is_empty(),
            "not caught: {from}"
        );
    }
    let mut vars = IdentifierFmu::VARIABLES.to_vec();
    vars[200].start = Start::Real(-1.0);
    assert!(!problems(&text, &vars, IdentifierFmu::GUID).is_empty());
    assert!(!problems(
        &text,
        IdentifierFmu::VARIABLES,
        "{00000000-0000-0000-0000-000000000000}"
    )
    .is_empty());
}
