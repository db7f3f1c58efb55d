//! The FMUs of this workspace that `cosim pack` packs (the generic packing is
//! [`cosim_master::pack`]); a new FMU is one line here. The command-line and studies tests
//! include this file to pack the FMUs they need.

use cosim_master::pack::Packable;

/// Every FMU this workspace packs.
pub const FMUS: &[Packable] = &[
    Packable {
        id: "mr_damper",
        cdylib: "libmr_damper_fmu.so",
        crate_dir: "fmus/mr-damper-fmu",
    },
    Packable {
        id: "building",
        cdylib: "libbuilding_fmu.so",
        crate_dir: "fmus/building-fmu",
    },
    Packable {
        id: "shear_building",
        cdylib: "libshear_building_fmu.so",
        crate_dir: "fmus/shear-building-fmu",
    },
    Packable {
        id: "ground_motion",
        cdylib: "libground_motion_fmu.so",
        crate_dir: "fmus/ground-motion-fmu",
    },
    Packable {
        id: "controller",
        cdylib: "libcontroller_fmu.so",
        crate_dir: "fmus/controller-fmu",
    },
    Packable {
        id: "identifier",
        cdylib: "libidentifier_fmu.so",
        crate_dir: "fmus/identifier-fmu",
    },
    Packable {
        id: "modal_identifier",
        cdylib: "libmodal_identifier_fmu.so",
        crate_dir: "fmus/modal-identifier-fmu",
    },
];
