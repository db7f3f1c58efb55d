//! Contract: `model-descriptions/building.xml` (hand-written) against the variable table
//! `<BuildingFmu as Fmi2Model>::VARIABLES`, the GUID and the model identifier, both ways
//! (checker: `fmi2-contract`); a mutation of either side makes the check fail.

use building_fmu::BuildingFmu;
use fmi2_contract::{
    assert_caught, assert_code_mutations_caught, assert_xml_mutations_caught, Code,
};

const XML_PATH: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../model-descriptions/building.xml"
);

#[test]
fn xml_matches_the_variable_table() {
    fmi2_contract::assert_model_matches::<BuildingFmu>(XML_PATH);
}

#[test]
fn the_check_fails_when_either_side_changes() {
    let text = std::fs::read_to_string(XML_PATH).expect("model-descriptions/building.xml");
    let code = Code::of::<BuildingFmu>();
    assert_xml_mutations_caught(
        &text,
        &code,
        &[
            ("name=\"a[3]\"", "name=\"a[33]\""),
            ("valueReference=\"1002\"", "valueReference=\"1012\""),
            ("start=\"1.99e11\"", "start=\"2.04e11\""),
            (
                "<Unknown index=\"30\" dependencies=\"\"/>",
                "<Unknown index=\"30\" dependencies=\"1\"/>",
            ),
            ("unit=\"m/s2\" start", "unit=\"m/s\" start"),
        ],
    );
    assert_code_mutations_caught(
        &text,
        &code,
        &[
            |v| v[5].description = "changed",
            |v| {
                v.pop();
            },
        ],
    );
    assert_caught(
        &text,
        &code.clone().guid("{00000000-0000-0000-0000-000000000000}"),
        "GUID",
    );
}
