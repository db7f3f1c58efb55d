//! The active law's two saturations on the default design, with a capacity small enough that
//! the demand exceeds it: `saturation` 0 clips each storey to ±n_i f_cap; 1 scales every
//! storey's demand by one factor, so that the most loaded storey is at its capacity and the
//! applied forces keep the regulator's ratios. A value other than 0 or 1 is refused.

use controller::design::default_gains;
use controller::{
    Config, Controller, Inputs, Law, Weights, DEFAULT_DT, DEFAULT_LAYOUT, DEFAULT_MODES,
    DEFAULT_SENSORS, N,
};

const CAP: f64 = 2e4;

fn controller(saturation: i32) -> Result<Controller, String> {
    let gains = default_gains(
        DEFAULT_MODES,
        &DEFAULT_LAYOUT,
        &DEFAULT_SENSORS,
        &Weights::default(),
        DEFAULT_DT,
    )?;
    Controller::new(
        Config {
            law: Law::Active,
            f_capacity: CAP,
            saturation,
            ..Config::default()
        },
        gains,
    )
}

/// Ten samples of a storey-dependent acceleration pattern; every sample's (f_des, f_act).
fn samples(c: &mut Controller) -> Vec<([f64; N], [f64; N])> {
    let mut out = Vec::new();
    for k in 0..10 {
        let mut a = [0.0; N];
        for (i, x) in a.iter_mut().enumerate() {
            *x = 3.0 * ((i as f64 + 1.0) * 0.7 + k as f64).sin();
        }
        let inp = Inputs {
            a,
            ag: 2.0,
            ..Inputs::default()
        };
        c.sample_mut(&inp);
        let o = c.outputs();
        out.push((o.f_des, o.f_act));
    }
    out
}

#[test]
fn clipping_per_storey_and_scaling_by_one_factor() {
    let mut over = 0;
    for (f_des, f_act) in samples(&mut controller(0).unwrap()) {
        for i in 0..N {
            let cap = f64::from(DEFAULT_LAYOUT[i]) * CAP;
            assert_eq!(f_act[i], f_des[i].clamp(-cap, cap), "storey {}", i + 1);
        }
    }
    for (f_des, f_act) in samples(&mut controller(1).unwrap()) {
        let storeys: Vec<usize> = (0..N).filter(|&i| DEFAULT_LAYOUT[i] > 0).collect();
        let load = |i: usize| f_des[i].abs() / (f64::from(DEFAULT_LAYOUT[i]) * CAP);
        let worst = storeys.iter().map(|&i| load(i)).fold(0.0, f64::max);
        let s = if worst > 1.0 { 1.0 / worst } else { 1.0 };
        if worst > 1.0 {
            over += 1;
        }
        for &i in &storeys {
            let expect = s * f_des[i];
            assert!(
                (f_act[i] - expect).abs() <= 1e-9 * f_des[i].abs().max(1.0),
                "storey {}: f_act {} against {expect} (s = {s})",
                i + 1,
                f_act[i]
            );
        }
        // the most loaded storey is exactly at its capacity
        let applied = storeys
            .iter()
            .map(|&i| f_act[i].abs() / (f64::from(DEFAULT_LAYOUT[i]) * CAP))
            .fold(0.0, f64::max);
        if worst > 1.0 {
            assert!((applied - 1.0).abs() < 1e-12, "{applied}");
        }
    }
    assert!(
        over >= 3,
        "the demand must exceed the capacity in some samples: {over}"
    );
    let Err(e) = controller(2) else {
        panic!("saturation 2 must be refused")
    };
    assert!(e.contains("saturation"), "{e}");
}
