//! Newmark (γ, β) other than average acceleration (`Simulator::set_newmark_mut`):
//! - undamped linear free vibration: average acceleration keeps the energy ½vᵀMv + strain
//!   energy exactly (a property of the trapezoidal rule on a linear system), γ = 0.6,
//!   β = (γ + ½)²/4 dissipates it (numerical damping);
//! - under a smooth ground motion the γ = 0.6 solution converges to the average-acceleration
//!   one at first order in h (halving h halves the error);
//! - setting (½, ¼) back gives the default path bit for bit.

use building::{FloorResponse, Frame, Params, Settings, Simulator};

fn sim(h: f64, rayleigh: Option<(f64, f64)>, scheme: Option<(f64, f64)>) -> Simulator {
    let frame = Frame::benchmark(Params::default());
    let s = Settings {
        dt: h,
        ..Settings::default()
    };
    let mut sim = match rayleigh {
        Some(r) => Simulator::with_rayleigh(frame, s, r).unwrap(),
        None => Simulator::new(frame, s).unwrap(),
    };
    if let Some((g, b)) = scheme {
        sim.set_newmark_mut(g, b).unwrap();
    }
    sim
}

const G6: (f64, f64) = (0.6, 0.3025);

/// Energy of the undamped frame after a 0.1 s ground pulse, at the end of the pulse and 2 s
/// later (linear range).
fn free_vibration_energy(scheme: Option<(f64, f64)>) -> (f64, f64) {
    let h = 0.005;
    let mut s = sim(h, Some((0.0, 0.0)), scheme);
    let f = [0.0; 20];
    s.initialize_mut(0.0, &f);
    let energy = |s: &Simulator| s.energies.kinetic + s.energies.elastic;
    for k in 1..=20 {
        let t = k as f64 * h;
        s.step_mut((std::f64::consts::PI * t / 0.1).sin(), &f)
            .unwrap();
    }
    let e0 = energy(&s);
    for _ in 0..400 {
        s.step_mut(0.0, &f).unwrap();
    }
    (e0, energy(&s))
}

#[test]
fn average_acceleration_keeps_the_energy_gamma_above_half_dissipates_it() {
    let (e0, e1) = free_vibration_energy(None);
    assert!(e0 > 0.0);
    assert!(
        (e1 / e0 - 1.0).abs() < 1e-6,
        "average acceleration: {}",
        e1 / e0
    );
    let (g0, g1) = free_vibration_energy(Some(G6));
    assert!(g1 / g0 < 0.99, "γ = 0.6 should dissipate: {}", g1 / g0);
}

fn roof(h: f64, scheme: Option<(f64, f64)>, dt_out: f64, t_end: f64) -> Vec<f64> {
    let mut s = sim(h, None, scheme);
    let f = [0.0; 20];
    s.initialize_mut(0.0, &f);
    let every = (dt_out / h).round() as usize;
    let n = (t_end / h).round() as usize;
    let mut out = Vec::new();
    for k in 1..=n {
        let t = k as f64 * h;
        let ag = 0.5 * (2.0 * std::f64::consts::PI * 1.5 * t).sin();
        s.step_mut(ag, &f).unwrap();
        if k % every == 0 {
            out.push(FloorResponse::of(&s).x[19]);
        }
    }
    out
}

fn max_diff(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).fold(0.0, |m, (x, y)| m.max((x - y).abs()))
}

#[test]
fn gamma_above_half_converges_at_first_order_to_average_acceleration() {
    let (dt_out, t_end) = (0.01, 2.0);
    let fine = roof(0.000625, None, dt_out, t_end);
    let peak = fine.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let errs: Vec<f64> = [0.005, 0.0025, 0.00125]
        .iter()
        .map(|&h| max_diff(&roof(h, Some(G6), dt_out, t_end), &fine) / peak)
        .collect();
    for w in errs.windows(2) {
        let ratio = w[0] / w[1];
        assert!(
            (1.6..2.6).contains(&ratio),
            "errors {errs:?}: ratio {ratio}"
        );
    }
    // the default scheme at the coarsest step is far closer (second order)
    let avg = max_diff(&roof(0.005, None, dt_out, t_end), &fine) / peak;
    assert!(
        avg < errs[0] / 4.0,
        "average acceleration {avg} vs γ = 0.6 {}",
        errs[0]
    );
}

#[test]
fn half_quarter_is_the_default_path_and_bad_parameters_are_refused() {
    let a = roof(0.005, None, 0.005, 0.5);
    let b = roof(0.005, Some((0.5, 0.25)), 0.005, 0.5);
    assert_eq!(a, b);
    let mut s = sim(0.005, None, None);
    assert!(s.set_newmark_mut(0.4, 0.25).is_err());
    assert!(s.set_newmark_mut(0.6, 0.1).is_err());
    assert!(s.set_newmark_mut(f64::NAN, 0.25).is_err());
}
