//! Contract: `model-descriptions/ground_motion.xml` against the code's variable table, both
//! ways (checker: `fmi2-contract`), with mutations that must be caught.

use fmi2_contract::{assert_code_mutations_caught, assert_xml_mutations_caught, Code, Naming};
use fmi2_export::Start;
use ground_motion_fmu::{variables::FEEDTHROUGH, GroundMotionFmu};

const XML: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../model-descriptions/ground_motion.xml"
);

fn code() -> Code<'static> {
    Code::of::<GroundMotionFmu>()
        .feedthrough(FEEDTHROUGH)
        .naming(Naming::Flat)
}

#[test]
fn xml_matches_the_variable_table() {
    fmi2_contract::assert_matches(XML, &code());
}

#[test]
fn mutations_are_caught() {
    let text = std::fs::read_to_string(XML).expect("model-descriptions/ground_motion.xml");
    assert_xml_mutations_caught(
        &text,
        &code(),
        &[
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
        ],
    );
    assert_code_mutations_caught(
        &text,
        &code(),
        &[
            |v| v[5].start = Start::Real(2.0),
            |v| {
                v[5].start = Start::Real(2.0);
                v.pop();
            },
        ],
    );
}
