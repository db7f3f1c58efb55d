//! The export layer's conformance suites against the real `mr_damper` model: every misuse of
//! the FMI 2.0 call sequence and 10 000 seeded random call sequences, checked against the
//! layer's independent oracle of the standard. Plus the model's own error path: invalid
//! parameters make fmi2ExitInitializationMode return fmi2Error.

use fmi2_export::ffi::*;
use fmi2_export::Fmi2Model;
use mr_damper_fmu::{variables as vr, MrDamperFmu};
use std::ffi::CString;

#[test]
fn misuse_suite() {
    let funcs = fmi2_export::fmi2_functions!(mr_damper_fmu);
    let report = fmi2_export::conformance::misuse_suite::<MrDamperFmu>(&funcs);
    println!("{report}");
}

#[test]
fn random_sequences() {
    let funcs = fmi2_export::fmi2_functions!(mr_damper_fmu);
    let report = fmi2_export::conformance::random_sequences::<MrDamperFmu>(&funcs, 10_000, 0x6d72);
    println!("{report}");
}

#[test]
fn invalid_parameters_are_an_error_at_exit_initialization() {
    let f = fmi2_export::fmi2_functions!(mr_damper_fmu);
    let name = CString::new("bad").unwrap();
    let guid = CString::new(MrDamperFmu::GUID).unwrap();
    let callbacks = fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    };
    unsafe {
        let c = (f.instantiate)(
            name.as_ptr(),
            fmi2CoSimulation,
            guid.as_ptr(),
            std::ptr::null(),
            &callbacks,
            fmi2False,
            fmi2False,
        );
        assert!(!c.is_null());
        let eta = [0.0];
        assert_eq!((f.set_real)(c, [vr::ETA].as_ptr(), 1, eta.as_ptr()), fmi2OK);
        assert_eq!(
            (f.setup_experiment)(c, fmi2False, 0.0, 0.0, fmi2False, 0.0),
            fmi2OK
        );
        assert_eq!((f.enter_initialization_mode)(c), fmi2OK);
        assert_eq!((f.exit_initialization_mode)(c), fmi2Error);
        (f.free_instance)(c);
    }
}
