//! The semi-active study's systems on El Centro 1.0 (release FMUs packed into a temporary
//! folder; `cargo build --release` first; the records in `../shared/data/ground-motions`):
//! COC and active LQG through the controller FMU with the Table 3-4 layout. Checks the
//! wiring (J15–J17, the storey-20 trace, force tracking of the ideal actuators) and that both
//! reduce the peak drift ratio.

use cosim_master::algorithm::Algorithm;
use cosim_master::archive::TempDir;
use cosim_master::pack::{pack_one, PackOptions};
use cosim_studies::benchmark::{self as bm, systems};

// The workspace's FMU list, which the `cosim` binary owns.
#[path = "../../master/cli/src/fmus.rs"]
mod fmus;
use fmus::FMUS as REGISTRY;

#[test]
fn coc_and_active_on_el_centro() {
    let dir = TempDir::new("study").unwrap();
    let o = PackOptions::new(dir.path().to_path_buf(), "release", None);
    for id in ["building", "mr_damper", "ground_motion", "controller"] {
        let p = REGISTRY.iter().find(|p| p.id == id).expect("registered");
        assert!(
            o.cdylib_path(p).is_file(),
            "run `cargo build --release` first"
        );
        pack_one(p, &o).expect("pack + validate");
    }
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let opts = bm::Options {
        records: Some(root.join("../shared/data/ground-motions")),
        cases: bm::select(bm::ten_cases(), "elcentro-1.0").unwrap(),
        jobs: 2,
        normalisers: Some(root.join("results/uncontrolled/normalisers.csv")),
        algorithm: Algorithm::GaussSeidel,
        progress: false,
    };
    let norms = bm::normalisers(&opts, None).unwrap();
    for (name, sensors) in [("coc", 26), ("active", 10)] {
        let v = systems::Variant::parse(name).unwrap();
        let spec = systems::build(v, &systems::DEFAULT_LAYOUT, dir.path(), 0.005);
        let r = &bm::run_cases(&spec, &opts).unwrap()[0];
        let j = r.criteria(&norms[0]);
        println!(
            "{name}: J1 {:.3} J2 {:.3} J11 {:.5} tracking {:?}",
            j[0], j[1], j[10], r.tracking
        );
        assert_eq!(
            (j[14], j[15], j[16]),
            (25.0, sensors as f64, 2.0 * systems::STUDY_MODES as f64)
        );
        assert!(j[0] < 0.95, "{name}: J1 = {}", j[0]);
        let t = r.trace.as_ref().expect("storey-20 trace");
        assert_eq!(t.force.len() as u64, r.steps + 1);
        assert!(t.voltage.iter().all(|v| (0.0..=10.0).contains(v)));
        let e = r.tracking.unwrap();
        if name == "active" {
            assert!(e < 0.1 && j[1] < 1.0, "active: tracking {e}, J2 {}", j[1]);
        } else {
            assert!(t.voltage.iter().all(|&v| v == 0.0 || v == 10.0));
        }
    }
}
