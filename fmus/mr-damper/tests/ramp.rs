//! `step_ramp_mut` (the stroke varying along the step) against an independent route: the same
//! ramp cut into many short zero-order-hold steps (`step_mut`) with the inputs at each short
//! step's midpoint, which converges to the ramp at second order in the short step.

use mr_damper::{Inputs, ModelKind, MrDamper, Params, Ramp};

fn held(d: &mut MrDamper, r: &Ramp, voltage: f64, h: f64, m: usize) {
    let dt = h / m as f64;
    for k in 0..m {
        let (x, v) = r.at((k as f64 + 0.5) * dt);
        d.step_mut(&Inputs { x, v, voltage }, dt).unwrap();
    }
}

#[test]
fn ramp_matches_fine_held_steps() {
    for kind in [
        ModelKind::ModifiedBoucWen,
        ModelKind::BoucWen,
        ModelKind::Bingham,
    ] {
        for voltage in [0.0, 4.0, 10.0] {
            let h = 0.005;
            let mut a = MrDamper::new(kind, Params::default(), 2).unwrap();
            let mut b = a.clone();
            // a 1.5 Hz, 40 mm stroke sampled at step starts; the ramp of each step joins
            // the start and end velocities (a velocity reversal inside some steps)
            let w = 2.0 * std::f64::consts::PI * 1.5;
            let (mut peak, mut err) = (0.0f64, 0.0f64);
            for n in 0..120 {
                let t = n as f64 * h;
                let (x0, v0) = (0.04 * (w * t).sin(), 0.04 * w * (w * t).cos());
                let v1 = 0.04 * w * (w * (t + h)).cos();
                let r = Ramp {
                    x: x0,
                    v: v0,
                    accel: (v1 - v0) / h,
                };
                a.step_ramp_mut(&r, voltage, h).unwrap();
                held(&mut b, &r, voltage, h, 400);
                let (x1, xd1) = r.at(h);
                let inp = Inputs {
                    x: x1,
                    v: xd1,
                    voltage,
                };
                let (fa, fb) = (a.outputs(&inp).force, b.outputs(&inp).force);
                peak = peak.max(fa.abs());
                err = err.max((fa - fb).abs());
            }
            assert!(peak > 1e4, "{kind:?} {voltage} V: peak {peak}");
            assert!(
                err <= 2e-5 * peak,
                "{kind:?} {voltage} V: max |ramp - held| = {err} N of peak {peak} N"
            );
        }
    }
}

#[test]
fn ramp_refuses_non_finite_input() {
    let mut d = MrDamper::new(ModelKind::ModifiedBoucWen, Params::default(), 1).unwrap();
    let before = d.state();
    let r = Ramp {
        x: 0.0,
        v: 0.1,
        accel: f64::NAN,
    };
    assert!(d.step_ramp_mut(&r, 5.0, 0.005).is_err());
    assert!(d.step_ramp_mut(&Ramp::default(), 5.0, 0.0).is_err());
    assert_eq!(d.state(), before);
}
