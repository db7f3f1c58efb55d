//! Contract: `model-descriptions/mr_damper.xml` (hand-written) against the code's variable
//! table `<MrDamperFmu as Fmi2Model>::VARIABLES`, GUID, model identifier and feedthrough
//! list (checker: `fmi2-contract`). Every attribute is compared both ways; mutation tests
//! show the check fails when either side changes.

use fmi2_contract::{
    assert_caught, assert_code_mutations_caught, assert_xml_mutations_caught, Code,
};
use fmi2_export::{Start, ValueRef};
use mr_damper_fmu::{variables::FEEDTHROUGH, MrDamperFmu};

const XML_PATH: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/model-descriptions/mr_damper.xml"
);

fn code() -> Code<'static> {
    Code::of::<MrDamperFmu>()
        .feedthrough(FEEDTHROUGH)
        .default_experiment(0.0, 10.0, 0.005)
}

fn xml() -> String {
    std::fs::read_to_string(XML_PATH).expect("model-descriptions/mr_damper.xml")
}

#[test]
fn xml_matches_the_variable_table() {
    fmi2_contract::assert_matches(XML_PATH, &code());
}

#[test]
fn the_check_fails_when_the_xml_changes() {
    assert_xml_mutations_caught(
        &xml(),
        &code(),
        &[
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
        ],
    );
}

#[test]
fn the_check_fails_when_the_code_changes() {
    let text = xml();
    assert_code_mutations_caught(
        &text,
        &code(),
        &[
            |v| v[0].value_reference = 7,
            |v| v[12].start = Start::Real(11.0),
            |v| v[12].min = None,
            |v| v[3].unit = Some("kN"),
            |v| {
                v.pop();
            },
            |v| v.swap(4, 5),
        ],
    );
    assert_caught(
        &text,
        &code().guid("{00000000-0000-0000-0000-000000000000}"),
        "GUID",
    );
    assert_caught(
        &text,
        &code().model_identifier("mrdamper"),
        "model identifier",
    );
    let feed: &[(ValueRef, &[ValueRef])] = &[(10, &[0, 1, 2])];
    assert_caught(&text, &code().feedthrough(feed), "feedthrough");
}
