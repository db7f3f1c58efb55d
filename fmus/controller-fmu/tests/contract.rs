//! Contract: `model-descriptions/controller.xml` (hand-written) against the variable table
//! `<ControllerFmu as Fmi2Model>::VARIABLES`, the GUID and the model identifier, both ways
//! (checker: `fmi2-contract`); a mutation of either side makes the check fail.

use controller_fmu::ControllerFmu;
use fmi2_contract::{
    assert_caught, assert_code_mutations_caught, assert_xml_mutations_caught, Code,
};

const XML_PATH: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../model-descriptions/controller.xml"
);

#[test]
fn xml_matches_the_variable_table() {
    fmi2_contract::assert_model_matches::<ControllerFmu>(XML_PATH);
}

#[test]
fn the_check_fails_when_either_side_changes() {
    let text = std::fs::read_to_string(XML_PATH).expect("model-descriptions/controller.xml");
    let code = Code::of::<ControllerFmu>();
    assert_xml_mutations_caught(
        &text,
        &code,
        &[
            ("name=\"a[3]\"", "name=\"a[33]\""),
            ("valueReference=\"1002\"", "valueReference=\"1012\""),
            ("start=\"3000000000\"", "start=\"3100000000\""),
            (
                "<Unknown index=\"82\" dependencies=\"\"/>",
                "<Unknown index=\"82\" dependencies=\"1\"/>",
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
