//! `cosim benchmark --design FILE` (module `benchmark::with_design`) end to end on El Centro
//! 1.0, active system: a design file with the controller's default weights gives the run of
//! the FMU's own design bit for bit (its gains pass through the file exactly); a design with
//! weight profiles changes the run; a file for another layout, control step, accelerometer set
//! or without gains is refused with what differs. With the accelerometers moved
//! (`cosim benchmark --sensors`, `systems::set_accelerometers`), a file designed for them gives
//! the FMU's own design of the moved sensors bit for bit, and another run than the default's.
//!
//! Needs the records in `../shared/data/ground-motions` (fails, never skips, without them).

mod common;

use controller::design_cmd::{self, DesignArgs};
use cosim_master::archive::TempDir;
use cosim_studies::benchmark::{self as bm, systems, with_design, Options};
use std::path::{Path, PathBuf};

fn options() -> Options {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let records = root.join("../shared/data/ground-motions");
    assert!(records.is_dir(), "{} is missing", records.display());
    Options {
        records: Some(records),
        cases: bm::select(bm::ten_cases(), "elcentro-1.0").unwrap(),
        jobs: 1,
        normalisers: Some(root.join("results/uncontrolled/normalisers.csv")),
        algorithm: systems::DEFAULT_EXCHANGE,
        progress: false,
    }
}

fn design(out: PathBuf, layout: Option<&str>, accel: Option<&str>, dt: f64) -> PathBuf {
    design_with(out, layout, None, accel, dt)
}

fn design_with(
    out: PathBuf,
    layout: Option<&str>,
    sensors: Option<&str>,
    accel: Option<&str>,
    dt: f64,
) -> PathBuf {
    design_cmd::run(&DesignArgs {
        out: out.clone(),
        layout: layout.map(str::to_string),
        sensors: sensors.map(str::to_string),
        weights: None,
        accel_profile: accel.map(str::to_string),
        drift_profile: None,
        force_profile: None,
        modes: controller::DEFAULT_MODES,
        dt,
    })
    .unwrap();
    out
}

/// J1–J10 of the active system on El Centro 1.0, with the design file `file` if given.
fn criteria(fmus: &Path, file: Option<&Path>) -> Vec<u64> {
    criteria_with(fmus, file, &controller::DEFAULT_SENSORS)
}

/// [`criteria`] with the controller's accelerometers on the floors of `sensors`.
fn criteria_with(fmus: &Path, file: Option<&Path>, sensors: &[bool; 20]) -> Vec<u64> {
    let steps = systems::Steps::default();
    let layout = systems::DEFAULT_LAYOUT;
    let mut spec = systems::build_steps(
        systems::Variant::parse("active").unwrap(),
        &layout,
        fmus,
        steps,
    );
    if *sensors != controller::DEFAULT_SENSORS {
        systems::set_accelerometers(&mut spec, sensors).unwrap();
    }
    if let Some(f) = file {
        let d = with_design::read_checked(f, &layout, sensors, steps).unwrap();
        with_design::apply(&mut spec, f, &d).unwrap();
    }
    let o = options();
    let norms = bm::normalisers(&o, None).unwrap();
    let r = bm::run_cases(&spec, &o).unwrap();
    r[0].criteria(&norms[0])[..10]
        .iter()
        .map(|x| x.to_bits())
        .collect()
}

#[test]
fn a_design_file_drives_the_controller_and_a_foreign_one_is_refused() {
    let dir = TempDir::new("design-option").unwrap();
    let fmus = common::pack_fmus(&dir, &["building", "controller", "ground_motion"]);
    let own = criteria(&fmus, None);
    let default_file = design(dir.path().join("default.json"), None, None, 0.005);
    assert_eq!(
        criteria(&fmus, Some(&default_file)),
        own,
        "the default design through its file"
    );
    let profiled = design(dir.path().join("profiled.json"), None, Some("1-3x4"), 0.005);
    assert_ne!(
        criteria(&fmus, Some(&profiled)),
        own,
        "a profiled design changes the run"
    );

    let steps = systems::Steps::default();
    let layout = systems::DEFAULT_LAYOUT;
    let other = design(
        dir.path().join("other-layout.json"),
        Some("1,1,1,1,1,1,1,1,1,1,1,1,1,1,1,1,1,1,1,1"),
        None,
        0.005,
    );
    let e = with_design::read_checked(&other, &layout, &DEFAULT, steps).unwrap_err();
    assert!(e.contains("layout") && e.contains("--layout"), "{e}");
    let slow = design(dir.path().join("slow.json"), None, None, 0.01);
    let e = with_design::read_checked(&slow, &layout, &DEFAULT, steps).unwrap_err();
    assert!(e.contains("control step") && e.contains("0.01"), "{e}");
    let mut no_gains = controller::DesignFile::read(&default_file).unwrap();
    no_gains.gains = None;
    let bare = dir.path().join("model-only.json");
    no_gains.write(&bare).unwrap();
    let e = with_design::read_checked(&bare, &layout, &DEFAULT, steps).unwrap_err();
    assert!(e.contains("no gains"), "{e}");
    let e = with_design::read_checked(&dir.path().join("missing.json"), &layout, &DEFAULT, steps)
        .unwrap_err();
    assert!(e.contains("missing.json"), "{e}");

    // the placement study's accelerometers, floors 4, 8, 12, 16, 20
    let quarters = controller::design_cmd::parse_sensors("4,8,12,16,20").unwrap();
    let moved = design_with(
        dir.path().join("quarters.json"),
        None,
        Some("4,8,12,16,20"),
        None,
        0.005,
    );
    let e = with_design::read_checked(&moved, &layout, &DEFAULT, steps).unwrap_err();
    assert!(
        e.contains("floors 4,8,12,16,20") && e.contains("--sensors"),
        "{e}"
    );
    let own_moved = criteria_with(&fmus, None, &quarters);
    assert_ne!(
        own_moved, own,
        "five accelerometers instead of ten change the run"
    );
    assert_eq!(
        criteria_with(&fmus, Some(&moved), &quarters),
        own_moved,
        "the design of the moved accelerometers through its file"
    );
}

const DEFAULT: [bool; 20] = controller::DEFAULT_SENSORS;
