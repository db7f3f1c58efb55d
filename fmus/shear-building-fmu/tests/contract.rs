//! Contract: `model-descriptions/shear_building.xml` against the code's variable table, both
//! ways (checker: `fmi2-contract`), with mutations.

use fmi2_contract::{
    assert_caught, assert_code_mutations_caught, assert_xml_mutations_caught, Code, Naming,
};
use fmi2_export::Start;
use shear_building_fmu::{variables::feedthrough, ShearBuildingFmu};

const XML: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../model-descriptions/shear_building.xml"
);

fn code() -> Code<'static> {
    Code::of::<ShearBuildingFmu>()
        .feedthrough(&feedthrough())
        .naming(Naming::Structured)
}

#[test]
fn xml_matches_the_variable_table() {
    fmi2_contract::assert_matches(XML, &code());
}

#[test]
fn mutations_are_caught() {
    let text = std::fs::read_to_string(XML).expect("model-descriptions/shear_building.xml");
    assert_xml_mutations_caught(
        &text,
        &code(),
        &[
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
        ],
    );
    assert_code_mutations_caught(
        &text,
        &code(),
        &[
            |v| v[300].start = Start::Real(-1.0),
            |v| v.swap(3, 4),
            |v| {
                v[300].start = Start::Real(-1.0);
                v.swap(3, 4);
            },
        ],
    );
    assert_caught(
        &text,
        &code().guid("{00000000-0000-0000-0000-000000000000}"),
        "GUID",
    );
}
