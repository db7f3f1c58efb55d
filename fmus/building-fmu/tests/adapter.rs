//! The adapter through the plain `Fmi2Model` trait: a run with communication steps of
//! 0.01 s (two Newmark steps each) equals the physics crate driven directly.

use building::{FloorResponse, Frame, Params, Settings, Simulator};
use building_fmu::{variables as vr, BuildingFmu};
use fmi2_export::{Fmi2Model, InstantiateContext};

#[test]
fn a_run_through_the_trait_matches_the_physics_crate() {
    let ctx = InstantiateContext {
        instance_name: "b".into(),
        resource_dir: None,
        logging_on: false,
    };
    let mut fmu = BuildingFmu::instantiate(&ctx).unwrap();
    fmu.exit_initialization().unwrap();
    let mut sim = Simulator::new(Frame::benchmark(Params::default()), Settings::default()).unwrap();
    sim.initialize_mut(0.0, &[0.0; 20]);
    let h = 0.01;
    for k in 0..200 {
        let t = k as f64 * h;
        let ag = 3.0 * (2.0 * std::f64::consts::PI * 1.1 * t).sin();
        let f5 = 2e5 * (7.0 * t).cos();
        fmu.set_real(vr::AG, ag).unwrap();
        fmu.set_real(vr::F0 + 5, f5).unwrap();
        fmu.do_step(t, h).unwrap();
        let mut f = [0.0; 20];
        f[4] = f5;
        sim.step_mut(ag, &f).unwrap();
        sim.step_mut(ag, &f).unwrap();
    }
    let r = FloorResponse::of(&sim);
    for i in 0..20 {
        let got = fmu.get_real(vr::X0 + 1 + i as u32).unwrap();
        assert!(
            (got - r.x[i]).abs() <= 1e-12 * r.x[19].abs().max(1e-9),
            "x[{}]",
            i + 1
        );
        assert_eq!(fmu.get_real(vr::A0 + 1 + i as u32).unwrap(), r.a[i]);
    }
    assert_eq!(fmu.get_real(vr::BASE_SHEAR).unwrap(), r.base_shear);
    assert!(fmu.get_real(vr::PEAK_DRIFT_RATIO).unwrap() > 0.0);
    assert!(
        fmu.set_real(vr::E, 2e11).is_err(),
        "parameters are fixed after initialization"
    );
}
