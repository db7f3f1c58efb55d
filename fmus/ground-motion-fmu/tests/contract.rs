//! Contract: `model-descriptions/ground_motion.xml` against the code's variable table, both
//! ways, with mutations that must be caught.

mod contract_check;
use contract_check::{check, Code};
use fmi2_export::{Fmi2Model, Start, VariableSpec};
use ground_motion_fmu::{variables::FEEDTHROUGH, GroundMotionFmu};

const XML: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../model-descriptions/ground_motion.xml"
);

fn code(vars: &[VariableSpec]) -> Code<'_> {
    Code {
        vars,
        guid: GroundMotionFmu::GUID,
        id: GroundMotionFmu::MODEL_IDENTIFIER,
        feed: FEEDTHROUGH,
        naming: "flat",
    }
}

fn xml() -> String {
    std::fs::read_to_string(XML).expect("model-descriptions/ground_motion.xml")
}

#[test]
fn xml_matches_the_variable_table() {
    let p = check(&xml(), &code(GroundMotionFmu::VARIABLES));
    assert!(p.is_empty(), "ground_motion.xml vs code:\n{}", p.join("\n"));
}

#[test]
fn mutations_are_caught() {
    let text = xml();
    for (from, to) in [
        (r#"name="scale""#, r#"name="scaling""#),
        (r#"valueReference="108""#, r#"valueReference="109""#),
        (r#"<String start="auto"/>"#, r#"<String start="g"/>"#),
        (
            r#"<Real unit="rad/s" start="15.6" min="1e-6"/>"#,
            r#"<Real unit="rad/s" start="15.6"/>"#,
        ),
        ("6f1d2a4e", "6f1d2a4f"),
        ("<Unknown index=\"3\"/>", ""),
        (
            r#"<Integer start="1" min="0"/>"#,
            r#"<Integer start="2" min="0"/>"#,
        ),
    ] {
        assert!(text.contains(from), "mutation source {from} not found");
        let m = text.replacen(from, to, 1);
        assert!(
            !check(&m, &code(GroundMotionFmu::VARIABLES)).is_empty(),
            "not caught: {from}"
        );
    }
    let mut vars = GroundMotionFmu::VARIABLES.to_vec();
    vars[5].start = Start::Real(2.0);
    assert!(!check(&text, &code(&vars)).is_empty());
    vars.pop();
    assert!(!check(&text, &code(&vars)).is_empty());
}
