//! Contract: `model-descriptions/identifier.xml` against the code's variable table, both ways
//! (checker: `fmi2-contract`), with mutations.

use fmi2_contract::{
    assert_caught, assert_code_mutations_caught, assert_xml_mutations_caught, Code, Naming,
};
use fmi2_export::Start;
use identifier_fmu::{variables::feedthrough, IdentifierFmu};

const XML: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../model-descriptions/identifier.xml"
);

fn code() -> Code<'static> {
    Code::of::<IdentifierFmu>()
        .feedthrough(&feedthrough())
        .naming(Naming::Structured)
}

#[test]
fn xml_matches_the_variable_table() {
    fmi2_contract::assert_matches(XML, &code());
}

#[test]
fn mutations_are_caught() {
    let text = std::fs::read_to_string(XML).expect("model-descriptions/identifier.xml");
    assert_xml_mutations_caught(
        &text,
        &code(),
        &[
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
        ],
    );
    assert_code_mutations_caught(&text, &code(), &[|v| v[200].start = Start::Real(-1.0)]);
    assert_caught(
        &text,
        &code().guid("{00000000-0000-0000-0000-000000000000}"),
        "GUID",
    );
}
