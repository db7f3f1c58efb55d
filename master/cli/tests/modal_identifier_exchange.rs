//! The modal identifier FMU gives the same outputs under the Jacobi and the Gauss–Seidel
//! exchange when told (`input_timing`) which instant the master's inputs belong to.
//!
//! Ground motion → modal identifier, no plant in between: `ag` is the synthetic ground
//! motion and the accelerometers of floors 2, 4, …, 20 read it times a factor per floor, with
//! the FMU's own sensor noise (seeded). Without a structure no mode is found (`f_est` stays
//! 0); `rms_a` (every read sample of the last update, noise included) and `updates` carry the
//! check, the modal outputs with a structure are checked in the FMU crate's tests and
//! tests/python/test_modal_identifier_fmpy.py. Under Gauss–Seidel the
//! ground motion is stepped first, so the values set before the identifier's step from t are
//! those at t + h; with `input_timing` = 1 it uses them one step later and its output
//! sequence equals the Jacobi one (`input_timing` = 0) bit for bit; with `input_timing` = 0
//! under Gauss–Seidel it differs (the test can fail).
//!
//! Needs the packed FMUs in dist/ (`target/release/cosim pack --out dist`).

use cosim_master::algorithm::{Algorithm, Execution, RunConfig};
use cosim_master::observer::TimeSeries;
use cosim_master::system::{SystemSpec, Value};

mod common;
use common::dist;

const REC: [&str; 6] = [
    "mi.f_est[1]",
    "mi.zeta_est[1]",
    "mi.f_est[2]",
    "mi.rms_a",
    "mi.updates",
    "mi.identified[1]",
];

fn open_loop(timing: i32) -> SystemSpec {
    let d = dist();
    let mut s = SystemSpec::new("modal_identifier_open_loop");
    s.component("gm", d.join("ground_motion.fmu"));
    s.component("mi", d.join("modal_identifier.fmu"));
    s.param("gm", "seed", Value::Integer(5));
    s.param("mi", "input_timing", Value::Integer(timing));
    s.param("mi", "noise_rms", Value::Real(0.05));
    s.param("mi", "seed", Value::Integer(3));
    s.connect("gm.ag", "mi.ag").unwrap();
    for f in (2..=20).step_by(2) {
        s.connect_linear("gm.ag", &format!("mi.a_meas[{f}]"), 0.1 * f as f64, 0.0)
            .unwrap();
    }
    s.experiment.stop = Some(20.0);
    s.experiment.step = Some(0.005);
    s
}

fn run(spec: &SystemSpec, a: Algorithm) -> TimeSeries {
    let cfg = RunConfig::from_spec(spec).unwrap().algorithm(a);
    let mut ts = TimeSeries::default();
    Execution::new(spec, cfg)
        .unwrap()
        .run(&REC, &mut [&mut ts])
        .unwrap();
    ts
}

#[test]
fn modal_identifier_output_sequence_is_the_same_under_both_exchanges() {
    let j = run(&open_loop(0), Algorithm::Jacobi);
    let g = run(&open_loop(1), Algorithm::GaussSeidel);
    let w = run(&open_loop(0), Algorithm::GaussSeidel);
    let updates = j.get("mi.updates").unwrap();
    assert_eq!(*updates.last().unwrap(), 200.0, "one update per 20 samples");
    let found = j
        .get("mi.identified[1]")
        .unwrap()
        .iter()
        .filter(|x| **x != 0.0)
        .count();
    eprintln!("mode 1 found in {found} of {} rows", updates.len());
    for v in REC {
        let (a, b) = (j.get(v).unwrap(), g.get(v).unwrap());
        assert_eq!(a.len(), b.len());
        for (k, (x, y)) in a.iter().zip(b).enumerate() {
            assert!(
                x.to_bits() == y.to_bits(),
                "{v} at t = {}: Jacobi {x}, Gauss-Seidel (input_timing 1) {y}",
                j.time[k]
            );
        }
    }
    // the Jacobi timing under Gauss-Seidel sees every sample one step early
    let (a, c) = (j.get("mi.rms_a").unwrap(), w.get("mi.rms_a").unwrap());
    let differ = a.iter().zip(c).filter(|(x, y)| x != y).count();
    assert!(
        differ > a.len() / 2,
        "rms_a: the timing makes no difference"
    );
}
