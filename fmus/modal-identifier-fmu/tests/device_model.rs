//! `remove_device_response`: the intact frame's model that the FMU subtracts, against the
//! frame itself (the building crate's nonlinear 291-DOF frame, elastic here, Newmark at a
//! fifth of the sample period, no ground motion) driven by the same storey forces; the
//! adapter against the physics crate (bit for bit) and its refusals.

mod common;
use building::{Frame, Params, Settings, Simulator};
use common::new_fmu;
use fmi2_export::Fmi2Model;
use modal_identifier::{Config, DeviceResponse, Identifier};
use modal_identifier_fmu::device_model::benchmark_force_model;
use modal_identifier_fmu::variables as vr;
use std::f64::consts::TAU;

const DT: f64 = 0.005;

/// Storey forces of a few hundred kN, different per storey: a slow part sweeping the first
/// two modes (0.25–1.7 Hz) and, with `fast`, a part at 3–8 Hz.
fn force(t: f64, j: usize, fast: bool) -> f64 {
    let j = j as f64;
    let slow =
        2e5 * (TAU * (0.2 + 0.05 * j) * t + j).sin() + 1e5 * (TAU * (0.7 + 0.05 * j) * t).cos();
    let hf = 4e4 * (TAU * (3.0 + 0.25 * j) * t + 0.3 * j).sin();
    if fast {
        slow + hf
    } else {
        slow
    }
}

/// Relative RMS difference (over floors and 20 s) between the model's force-driven floor
/// accelerations and the frame's, and the frame's RMS.
fn model_against_frame(fast: bool) -> (f64, f64) {
    let forces = |t: f64| -> [f64; 20] { std::array::from_fn(|j| force(t, j + 1, fast)) };
    let floors: Vec<usize> = (0..20).collect();
    let model = benchmark_force_model().unwrap();
    let mut resp = DeviceResponse::new(model, &floors, DT).unwrap();
    let sub = 5;
    let frame = Frame::benchmark(Params::default());
    let dofs = frame.floor_dofs;
    let settings = Settings {
        dt: DT / sub as f64,
        ..Settings::default()
    };
    let mut sim = Simulator::new(frame, settings).unwrap();
    sim.initialize_mut(0.0, &forces(0.0));
    let (mut err2, mut ref2) = (0.0, 0.0);
    let n = 4000;
    for k in 0..=n {
        let t = k as f64 * DT;
        let a = resp.push(&forces(t)).to_vec();
        for (i, &d) in dofs.iter().enumerate() {
            err2 += (a[i] - sim.a[d]).powi(2);
            ref2 += sim.a[d].powi(2);
        }
        // to t + DT with the forces linear over the sample, as the model takes them
        let (f0, f1) = (forces(t), forces(t + DT));
        for m in 1..=sub {
            let w = m as f64 / sub as f64;
            let f: [f64; 20] = std::array::from_fn(|j| f0[j] + w * (f1[j] - f0[j]));
            sim.step_mut(0.0, &f).unwrap();
        }
    }
    assert_eq!(sim.stats.factorisations, 0, "the frame yielded");
    (
        (err2 / ref2).sqrt(),
        (ref2 / (20.0 * (n + 1) as f64)).sqrt(),
    )
}

/// Within 1.5 % (RMS over the floors and time, relative) for forces in the band of the
/// first two modes, within 3 % with a 3–8 Hz part (measured 0.72 % and 2.0 %: the static
/// condensation's higher mode shapes; the identifier low-passes at 2 Hz). With the
/// condensed model's own frequencies, 0.3 % high, the first figure was 5.4 %.
#[test]
fn the_intact_frame_model_matches_the_frame_driven_by_the_same_forces() {
    let (slow, rms) = model_against_frame(false);
    assert!(
        rms > 0.05,
        "the forces must shake the frame: RMS {rms} m/s²"
    );
    assert!(slow < 0.015, "model vs frame, 0.25–1.7 Hz: {slow}");
    let (all, _) = model_against_frame(true);
    assert!(all < 0.03, "model vs frame, with 3–8 Hz: {all}");
}

/// With `remove_device_response` the FMU's estimates are, bit for bit, the physics crate's
/// identifier fed the read floors (2, 4, …, 20) minus the crate's device response to
/// `f_dev[1…20]`; they differ from the FMU's without it; the parameter reads back, is fixed
/// after initialisation, and excludes `force_group`.
#[test]
fn the_fmu_removes_the_crates_device_response_from_the_read_floors() {
    let mut on = new_fmu(&[("remove_device_response", 1.0)]);
    assert!(on.get_boolean(vr::REMOVE_DEVICE_RESPONSE).unwrap());
    on.exit_initialization().unwrap();
    assert!(on.set_boolean(vr::REMOVE_DEVICE_RESPONSE, false).is_err());
    let mut off = new_fmu(&[]);
    off.exit_initialization().unwrap();
    let floors: Vec<usize> = (1..20).step_by(2).collect();
    let mut resp = DeviceResponse::new(benchmark_force_model().unwrap(), &floors, DT).unwrap();
    let mut id = Identifier::new(Config::chosen(10, &vr::BASELINE_DEFAULT)).unwrap();
    let mut differs = false;
    let mut identified = 0;
    let mut x = 0.3_f64;
    for k in 0..6000 {
        let t = k as f64 * DT;
        // a deterministic, broadband ground signal and floor channels
        x = (x * 3.99 * (1.0 - x)).clamp(1e-9, 1.0 - 1e-9);
        let ag = 0.3 * (x - 0.5);
        let a: [f64; 20] =
            std::array::from_fn(|i| (TAU * 0.755 * t + i as f64).sin() * (1.0 + ag) + ag);
        let f: [f64; 20] = std::array::from_fn(|j| force(t, j + 1, true));
        for m in [&mut on, &mut off] {
            m.set_real(vr::AG, ag).unwrap();
            for i in 0..20 {
                m.set_real(vr::A_MEAS + 1 + i as u32, a[i]).unwrap();
                m.set_real(vr::F_DEV + 1 + i as u32, f[i]).unwrap();
            }
            m.do_step(t, DT).unwrap();
        }
        let af = resp.push(&f).to_vec();
        let y: Vec<f64> = floors.iter().zip(&af).map(|(&i, r)| a[i] - r).collect();
        id.push(ag, &y);
        for j in 0..3 {
            let want = id.frequency(j);
            let want = if want.is_nan() { 0.0 } else { want };
            let got = on.get_real(vr::F_EST + 1 + j as u32).unwrap();
            assert_eq!(got.to_bits(), want.to_bits(), "sample {k}, mode {}", j + 1);
            identified += usize::from(got > 0.0);
            differs |= got != off.get_real(vr::F_EST + 1 + j as u32).unwrap();
        }
    }
    assert!(
        identified > 0,
        "nothing identified: the comparison is empty"
    );
    assert!(differs, "the device response changed nothing");
    let mut both = new_fmu(&[("remove_device_response", 1.0), ("force_group[1]", 1.0)]);
    let e = format!("{:?}", both.exit_initialization().unwrap_err());
    assert!(
        e.contains("remove_device_response") && e.contains("force_group"),
        "{e}"
    );
}

/// The model's damping is the frame's Rayleigh damping at the model's frequencies:
/// `2ζω = α + βω²` with the coefficients of the frame (`controller::design_model::condensed`).
#[test]
fn the_models_damping_is_the_frames_rayleigh_damping() {
    let (_, _, (alpha, beta), _) = controller::design_model::condensed(&Params::default());
    let m = benchmark_force_model().unwrap();
    for (w, z) in m.omega.iter().zip(&m.zeta) {
        let want = (alpha + beta * w * w) / (2.0 * w);
        assert!((z / want - 1.0).abs() < 1e-9, "ω {w}: ζ {z} against {want}");
    }
    // and its frequencies are the frame's own where they pair (mode 2: 0.75543 Hz)
    assert!((m.omega[1] / TAU / vr::BASELINE_DEFAULT[1] - 1.0).abs() < 1e-4);
}
