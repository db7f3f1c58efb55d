//! The monolithic reference's own convergence in its integration step h at a fixed control
//! rate: halving h changes J1–J3 by less than a bound that shrinks with h (second order:
//! Newmark and the damper's ramp are both second-order accurate, so the change from h to h/2
//! should drop about four times per halving; the bound asks for at least a factor 2 and a
//! small change at the finest pair). Systems: passive-on (dampers at 10 V, the coupling
//! iteration at work in every step) and active (LQG with ideal actuators: sampled controller,
//! sensor noise, zero-order hold). The switching laws (COC, …) are left out here: a voltage
//! decision near its threshold flips with any perturbation of the state, so their J change
//! irregularly with h (measured in docs/benchmark-accuracy.md), not as a power of h.
//!
//! Needs the records in `../shared/data/ground-motions` (fails, never skips, without them).

use cosim_studies::benchmark::{self as bm, systems::Variant, CaseResult};
use cosim_studies::reference::{self, Settings};
use std::path::PathBuf;

fn root() -> PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn settings(h: f64, t: f64) -> Settings {
    let records = root().join("../shared/data/ground-motions");
    assert!(records.is_dir(), "{} is missing", records.display());
    Settings::new(h, t, Some(records), &root())
}

fn j123(r: &CaseResult) -> [f64; 3] {
    let x = &r.responses;
    [x.peak_drift_ratio, x.peak_accel, x.peak_base_shear]
}

fn rel(a: [f64; 3], b: [f64; 3]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs() / y.abs())
        .fold(0.0, f64::max)
}

#[test]
fn halving_the_step_converges() {
    let case = bm::select(bm::ten_cases(), "elcentro-1.0")
        .unwrap()
        .remove(0);
    for v in [Variant::PassiveOn, Variant::Controlled(11)] {
        let hs = [0.005, 0.0025, 0.00125];
        let r: Vec<[f64; 3]> = hs
            .iter()
            .map(|&h| {
                let r = reference::run_case(v, &case, &settings(h, 0.005)).unwrap();
                eprintln!(
                    "{} h = {h}: J1-3 raw {:?}, {:.2} frame steps per step, {:.2} s",
                    v.name(),
                    j123(&r),
                    r.overhead,
                    r.wall
                );
                j123(&r)
            })
            .collect();
        let d1 = rel(r[0], r[1]);
        let d2 = rel(r[1], r[2]);
        eprintln!(
            "{}: change 5→2.5 ms {d1:.2e}, 2.5→1.25 ms {d2:.2e}",
            v.name()
        );
        assert!(d2 < 0.5 * d1 + 1e-4, "{}: {d1} then {d2}", v.name());
        assert!(d2 < 0.01, "{}: {d2}", v.name());
    }
}
