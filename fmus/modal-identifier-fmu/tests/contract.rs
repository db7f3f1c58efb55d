//! Contract: `model-descriptions/modal_identifier.xml` against the code's variable table, both
//! ways (checker: `fmi2-contract`), with mutations.

use fmi2_contract::{
    assert_caught, assert_code_mutations_caught, assert_xml_mutations_caught, Code, Naming,
};
use fmi2_export::Start;
use modal_identifier_fmu::ModalIdentifierFmu;

const XML: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../model-descriptions/modal_identifier.xml"
);

fn code() -> Code<'static> {
    Code::of::<ModalIdentifierFmu>().naming(Naming::Structured)
}

#[test]
fn xml_matches_the_variable_table() {
    fmi2_contract::assert_matches(XML, &code());
}

#[test]
fn mutations_are_caught() {
    let text = std::fs::read_to_string(XML).expect("model-descriptions/modal_identifier.xml");
    assert_xml_mutations_caught(
        &text,
        &code(),
        &[
            (r#"name="f_est[2]""#, r#"name="f_est[4]""#),
            (r#"valueReference="302""#, r#"valueReference="305""#),
            (
                r#"<Integer start="20" min="1""#,
                r#"<Integer start="10" min="1""#,
            ),
            (
                r#"<Integer start="20" min="1""#,
                r#"<Integer start="20" min="1.0""#,
            ),
            (r#"<Boolean start="true"/>"#, r#"<Boolean start="false"/>"#),
            (
                r#"canSerializeFMUstate="true""#,
                r#"canSerializeFMUstate="false""#,
            ),
            (r#"<Real unit="Hz"/>"#, r#"<Real unit="s"/>"#),
            (r#"name="alarm_size""#, r#"name="alarm_loss""#),
            (r#"valueReference="601""#, r#"valueReference="606""#),
            (r#"<Real start="0.06""#, r#"<Real start="0.05""#),
        ],
    );
    assert_code_mutations_caught(&text, &code(), &[|v| v[45].start = Start::Real(0.01)]);
    assert_caught(
        &text,
        &code().guid("{00000000-0000-0000-0000-000000000000}"),
        "GUID",
    );
}
