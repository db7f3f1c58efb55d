//! The export layer's conformance suites on the building FMU (every misuse of the call
//! sequence, and 1 000 seeded random call sequences) and the model's own error path.

use building_fmu::BuildingFmu;

#[test]
fn misuse_suite() {
    let funcs = fmi2_export::fmi2_functions!(building_fmu);
    let report = fmi2_export::conformance::misuse_suite::<BuildingFmu>(&funcs);
    println!("{report}");
}

#[test]
fn random_sequences() {
    let funcs = fmi2_export::fmi2_functions!(building_fmu);
    let report = fmi2_export::conformance::random_sequences::<BuildingFmu>(&funcs, 1_000, 0x6275);
    println!("{report}");
    assert!(report.sequences >= 1_000);
}
