//! The export layer's conformance suites on the controller FMU (every misuse of the call
//! sequence, and 1 000 seeded random call sequences).

use controller_fmu::ControllerFmu;

#[test]
fn misuse_suite() {
    let funcs = fmi2_export::fmi2_functions!(controller_fmu);
    let report = fmi2_export::conformance::misuse_suite::<ControllerFmu>(&funcs);
    println!("{report}");
}

#[test]
fn random_sequences() {
    let funcs = fmi2_export::fmi2_functions!(controller_fmu);
    let report = fmi2_export::conformance::random_sequences::<ControllerFmu>(&funcs, 1_000, 0x6374);
    println!("{report}");
    assert!(report.sequences >= 1_000);
}
