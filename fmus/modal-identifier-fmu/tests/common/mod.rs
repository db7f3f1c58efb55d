//! Shared by the adapter tests.

use fmi2_export::{Experiment, Fmi2Model, InstantiateContext, ScalarType};
use modal_identifier_fmu::{variables as vr, ModalIdentifierFmu};

/// An instance in initialisation mode with the named parameters set (a Boolean from a
/// non-zero number).
pub fn new_fmu(params: &[(&str, f64)]) -> ModalIdentifierFmu {
    let ctx = InstantiateContext {
        instance_name: "mi".into(),
        resource_dir: None,
        logging_on: false,
    };
    let mut m = ModalIdentifierFmu::instantiate(&ctx).unwrap();
    for (name, x) in params {
        let s = vr::VARIABLES
            .iter()
            .find(|s| s.name == *name)
            .unwrap_or_else(|| panic!("{name}"));
        let v = s.value_reference;
        match s.scalar_type {
            ScalarType::Real => m.set_real(v, *x).unwrap(),
            ScalarType::Integer => m.set_integer(v, *x as i32).unwrap(),
            _ => m.set_boolean(v, *x != 0.0).unwrap(),
        }
    }
    m.setup_experiment(&Experiment {
        start_time: 0.0,
        stop_time: None,
        tolerance: None,
    })
    .unwrap();
    m.enter_initialization().unwrap();
    m
}
