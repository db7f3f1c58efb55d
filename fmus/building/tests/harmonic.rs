//! Linear response to a harmonic storey load against modal superposition computed
//! independently here (own static condensation and eigen-solution of the dense M, K of
//! the linear model, exact damped SDOF responses from rest).

mod common;

use building::FloorResponse;
use nalgebra::{DMatrix, DVector};

/// Exact response from rest of x'' + 2ζω x' + ω² x = p sin(Ωt).
fn sdof(p: f64, w: f64, zeta: f64, big_w: f64, t: f64) -> f64 {
    let r = big_w / w;
    let dd = (1.0 - r * r).powi(2) + (2.0 * zeta * r).powi(2);
    let st = p / (w * w) / dd;
    let xp = st * ((1.0 - r * r) * (big_w * t).sin() - 2.0 * zeta * r * (big_w * t).cos());
    let xp0 = -st * 2.0 * zeta * r;
    let vp0 = st * (1.0 - r * r) * big_w;
    let wd = w * (1.0 - zeta * zeta).sqrt();
    let a = -xp0;
    let b = (-vp0 + zeta * w * a) / wd;
    xp + (-zeta * w * t).exp() * (a * (wd * t).cos() + b * (wd * t).sin())
}

#[test]
fn harmonic_roof_storey_load_matches_modal_superposition() {
    let h = 0.0025;
    let mut sim = common::benchmark_simulator(h);
    let (alpha, beta) = sim.rayleigh;
    let lin = sim.frame.linear_model(sim.rayleigh);
    let n = lin.m.nrows();
    // Own modal analysis: condense the massless DOFs, then M^{-1/2} K* M^{-1/2}.
    let ms: Vec<usize> = (0..n).filter(|&i| lin.m[(i, i)] > 0.0).collect();
    let os: Vec<usize> = (0..n).filter(|&i| lin.m[(i, i)] == 0.0).collect();
    let sub =
        |a: &[usize], b: &[usize]| DMatrix::from_fn(a.len(), b.len(), |i, j| lin.k[(a[i], b[j])]);
    let koo_inv = sub(&os, &os).try_inverse().unwrap();
    let kmo = sub(&ms, &os);
    let kstar = sub(&ms, &ms) - &kmo * &koo_inv * kmo.transpose();
    let s = DVector::from_iterator(ms.len(), ms.iter().map(|&i| lin.m[(i, i)].powf(-0.5)));
    let a = DMatrix::from_diagonal(&s) * kstar * DMatrix::from_diagonal(&s);
    let eig = ((&a + a.transpose()) * 0.5).symmetric_eigen();
    // Load: a device force F(t) = F0 sin(Ωt) in storey 20 (−F on the roof, +F on floor 19);
    // its reduced form on the massive DOFs after condensation equals G restricted (no
    // moment loads).
    let f0 = 1e5;
    let big_w = 2.0 * std::f64::consts::PI * 0.6;
    let g20: DVector<f64> = lin.g.column(19).into_owned();
    let gm = DVector::from_iterator(ms.len(), ms.iter().map(|&i| g20[i]));
    let roof = ms.iter().position(|&i| i == lin.floor_dofs[19]).unwrap();
    let modal: Vec<(f64, f64, f64)> = (0..ms.len())
        .map(|k| {
            let y = eig.eigenvectors.column(k);
            let phi = y.component_mul(&s);
            let w = eig.eigenvalues[k].sqrt();
            let zeta = alpha / (2.0 * w) + beta * w / 2.0;
            (w, zeta, phi[roof] * phi.dot(&gm))
        })
        .collect();
    let mut worst: f64 = 0.0;
    let mut peak: f64 = 0.0;
    let steps = (20.0 / h) as usize;
    for k in 1..=steps {
        let t = k as f64 * h;
        let mut f = [0.0; 20];
        f[19] = f0 * (big_w * t).sin();
        sim.step_mut(0.0, &f).unwrap();
        let x = FloorResponse::of(&sim).x[19];
        let xm: f64 = modal
            .iter()
            .map(|&(w, z, c)| c * sdof(f0, w, z, big_w, t))
            .sum();
        worst = worst.max((x - xm).abs());
        peak = peak.max(xm.abs());
    }
    println!(
        "peak roof {peak:.4e} m, worst difference {:.3e} of the peak",
        worst / peak
    );
    assert!(peak > 1e-4);
    assert!(worst <= 0.01 * peak, "{}", worst / peak);
    // Linear: nothing yielded.
    assert!(sim.energies.hysteretic == 0.0);
}
