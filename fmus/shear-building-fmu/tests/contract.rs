//! Contract: `model-descriptions/shear_building.xml` against the code's variable table, both
//! ways (the checker is shared with the ground_motion FMU's test), with mutations.

#[path = "../../ground-motion-fmu/tests/contract_check/mod.rs"]
mod contract_check;
use contract_check::{check, Code};
use fmi2_export::{Fmi2Model, Start, ValueRef, VariableSpec};
use shear_building_fmu::{variables::feedthrough, ShearBuildingFmu};

const XML: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../model-descriptions/shear_building.xml"
);

fn problems(text: &str, vars: &[VariableSpec], guid: &str) -> Vec<String> {
    let feed = feedthrough();
    let feed: Vec<(ValueRef, &[ValueRef])> = feed.iter().map(|(o, d)| (*o, d.as_slice())).collect();
    check(
        text,
        &Code {
            vars,
            guid,
            id: ShearBuildingFmu::MODEL_IDENTIFIER,
            feed: &feed,
            naming: "structured",
        },
    )
}

fn xml() -> String {
    std::fs::read_to_string(XML).expect("model-descriptions/shear_building.xml")
}

#[test]
fn xml_matches_the_variable_table() {
    let p = problems(&xml(), ShearBuildingFmu::VARIABLES, ShearBuildingFmu::GUID);
    assert!(
        p.is_empty(),
        "shear_building.xml vs code:\n{}",
        p.join("\n")
    );
}

#[test]
fn mutations_are_caught() {
    let text = xml();
    for (from, to) in [
        (r#"name="a[7]""#, r#"name="a[8]""#),
        (r#"valueReference="1213""#, r#"valueReference="1214""#),
        (r#"dependencies="2 3 22""#, r#"dependencies="2 22""#),
        (
            r#"<Integer start="2" min="1" max="20"/>"#,
            r#"<Integer start="3" min="1" max="20"/>"#,
        ),
        (
            r#"variableNamingConvention="structured""#,
            r#"variableNamingConvention="flat""#,
        ),
        (
            r#"<Real unit="kg" start="1" min="1e-300"/>"#,
            r#"<Real unit="kg" start="1"/>"#,
        ),
    ] {
        assert!(text.contains(from), "mutation source {from} not found");
        let m = text.replacen(from, to, 1);
        assert!(
            !problems(&m, ShearBuildingFmu::VARIABLES, ShearBuildingFmu::GUID).is_empty(),
            "not caught: {from}"
        );
    }
    let mut vars = ShearBuildingFmu::VARIABLES.to_vec();
    vars[300].start = Start::Real(-1.0);
    assert!(!problems(&text, &vars, ShearBuildingFmu::GUID).is_empty());
    vars.swap(3, 4);
    assert!(!problems(&text, &vars, ShearBuildingFmu::GUID).is_empty());
    assert!(!problems(
        &text,
        ShearBuildingFmu::VARIABLES,
        "{00000000-0000-0000-0000-000000000000}"
    )
    .is_empty());
}
