//! The monitoring-truth outputs through the adapter: before initialization they are the
//! elastic modal values; over a strong record they equal the physics crate's evaluation of
//! a simulator driven directly, read at every communication step (so the per-step and
//! per-active-set caches are checked against fresh evaluations).

use building::modal::{self, ModeKind};
use building::monitor_truth::{HingeSummary, Monitor, N_MODES};
use building::{response, FloorResponse, Frame, Params, Settings, Simulator, Tracker};
use building_fmu::{variables as vr, BuildingFmu};
use fmi2_export::{Fmi2Model, InstantiateContext};
use ground_motion::{Record, Units};
use std::path::PathBuf;

fn fmu() -> BuildingFmu {
    let ctx = InstantiateContext {
        instance_name: "b".into(),
        resource_dir: None,
        logging_on: false,
    };
    BuildingFmu::instantiate(&ctx).unwrap()
}

/// Every truth output: (f_tangent, k_tangent, storey_peak_ductility, active, yielded,
/// active_total, status).
type Outputs = (Vec<f64>, Vec<f64>, Vec<f64>, Vec<i32>, Vec<i32>, i32, i32);

fn read(m: &BuildingFmu) -> Outputs {
    let r = |base: u32, n: u32| -> Vec<f64> {
        (1..=n).map(|i| m.get_real(base + i).unwrap()).collect()
    };
    let i =
        |base: u32| -> Vec<i32> { (1..=20).map(|k| m.get_integer(base + k).unwrap()).collect() };
    (
        r(vr::F_TANGENT0, N_MODES as u32),
        r(vr::K_TANGENT0, 20),
        r(vr::STOREY_DUCTILITY0, 20),
        i(vr::ACTIVE_HINGES0),
        i(vr::YIELDED_HINGES0),
        m.get_integer(vr::ACTIVE_HINGES_TOTAL).unwrap(),
        m.get_integer(vr::TANGENT_STATUS).unwrap(),
    )
}

#[test]
fn before_initialization_the_truth_is_the_elastic_modal_one() {
    let m = fmu();
    let frame = Frame::benchmark(Params::default());
    let want: Vec<f64> = modal::modes(&frame)
        .iter()
        .filter(|m| m.kind == ModeKind::Lateral)
        .take(N_MODES)
        .map(|m| m.frequency_hz())
        .collect();
    let (f, k, mu, a, y, total, status) = read(&m);
    for (g, w) in f.iter().zip(&want) {
        assert!((g / w - 1.0).abs() < 1e-9, "{g} vs {w}");
    }
    assert!(k.iter().all(|&x| x > 1e6 && x.is_finite()));
    assert!(mu.iter().all(|&x| x == 0.0));
    assert!(a.iter().chain(&y).all(|&x| x == 0));
    assert_eq!((total, status), (0, 0));
    assert!(m.get_real(vr::F_TANGENT0 + 6).is_err());
    assert!(m.get_real(vr::K_TANGENT0).is_err());
    assert!(m.get_integer(vr::ACTIVE_HINGES0 + 21).is_err());
}

#[test]
fn the_outputs_follow_the_physics_crate_over_kobe() {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../../shared/data/ground-motions/kobe_1995_jma_ns.txt");
    let rec = Record::read(&path, Units::Auto)
        .unwrap_or_else(|e| panic!("ground motion record required: {e}"));
    let h = 0.01;
    let ag = rec.resample(h, 1.0);
    let mut m = fmu();
    m.set_real(vr::AG, ag[0]).unwrap();
    m.exit_initialization().unwrap();
    let frame = Frame::benchmark(Params::default());
    let mon = Monitor::new(&frame);
    let mut sim = Simulator::new(frame, Settings::default()).unwrap();
    let mut tracker = Tracker::new(sim.frame.elements.len());
    sim.initialize_mut(ag[0], &[0.0; 20]);
    let (mut yielding_steps, mut min_f1) = (0, f64::INFINITY);
    // the strong part of the record (the first 12 s)
    for k in 1..=1200.min(ag.len() - 1) {
        m.set_real(vr::AG, ag[k - 1]).unwrap();
        m.do_step((k - 1) as f64 * h, h).unwrap();
        for _ in 0..2 {
            sim.step_mut(ag[k - 1], &[0.0; 20]).unwrap();
            tracker.update(&sim, &FloorResponse::of(&sim), 0.005);
        }
        let got = read(&m);
        let t = mon.evaluate_states(&sim.frame, &sim.elements);
        let hs = HingeSummary::of(&sim.frame, &sim.elements, Some(tracker.hinge_peaks()));
        assert_eq!(got.0, t.frequencies.to_vec(), "step {k}");
        assert_eq!(got.1, t.storey_stiffness.to_vec(), "step {k}");
        assert_eq!(got.2, hs.peak_ductility.to_vec(), "step {k}");
        assert_eq!(got.3, hs.active.to_vec(), "step {k}");
        assert_eq!(got.4, hs.yielded.to_vec(), "step {k}");
        assert_eq!((got.5, got.6), (hs.active_total, t.status), "step {k}");
        // a second read of the same step gives the same values (the cache)
        assert_eq!(read(&m), got);
        assert!(got.4.iter().sum::<i32>() <= m.get_integer(vr::PLASTIC_CONNECTIONS).unwrap());
        assert_eq!(
            m.get_integer(vr::PLASTIC_CONNECTIONS).unwrap(),
            response::plastic_connections(&sim) as i32
        );
        if got.5 > 0 {
            yielding_steps += 1;
        }
        min_f1 = min_f1.min(got.0[0]);
    }
    println!("yielding steps {yielding_steps}, min f1 {min_f1} Hz");
    assert!(yielding_steps > 10);
    assert!(min_f1 < 0.9 * mon.elastic.frequencies[0]);
    // a copy of the model (as an FMU state) reads the same
    let copy = m.clone();
    assert_eq!(read(&copy), read(&m));
}
