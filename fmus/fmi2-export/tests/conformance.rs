//! The reusable conformance suites against the test model.

mod lag;

use fmi2_export::conformance::{misuse_suite, random_sequences};
use lag::Lag;

fmi2_export::export_fmi2!(Lag);

#[test]
fn misuse_suite_passes() {
    let funcs = fmi2_export::fmi2_functions!();
    let report = misuse_suite::<Lag>(&funcs);
    println!("misuse suite: {report}");
    assert!(report.checks > 500, "{report}");
}

#[test]
fn ten_thousand_random_sequences_agree_with_the_oracle() {
    let funcs = fmi2_export::fmi2_functions!();
    let report = random_sequences::<Lag>(&funcs, 10_000, 0x5EED_2024);
    println!("random sequences: {report}");
    assert_eq!(report.sequences, 10_000);
    let [ok, _, discard, error, fatal, _] = report.statuses;
    assert!(ok > 10_000 && error > 10_000 && discard > 100, "{report}");
    assert_eq!(fatal, 0, "{report}");
}

#[test]
fn other_seeds_agree_too() {
    let funcs = fmi2_export::fmi2_functions!(crate);
    for seed in 1..=5 {
        random_sequences::<Lag>(&funcs, 1_000, seed);
    }
}
