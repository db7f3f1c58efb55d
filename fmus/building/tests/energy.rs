//! Energy balance through El Centro × 1.5, recomputed in the test from the public state:
//! input `-Σ Δuᵀ M r (a_g,n + a_g,n+1)/2`, kinetic `½ vᵀ M v`, damping
//! `Σ Δuᵀ C (v_n + v_{n+1})/2` with the dense C of the linear model, elastic strain energy
//! of the members from their end moments and deformations, and hysteretic work of the
//! hinges `Σ ½(M_n + M_{n+1}) Δθ_p`.

mod common;

use building::{response, FloorResponse, Tracker};
use nalgebra::DVector;

#[test]
fn energy_balances_through_el_centro_1_5() {
    let rec = common::record("elcentro_1940_ns.txt");
    let h = 0.005;
    let ag = rec.resample(h, 1.5);
    let mut sim = common::benchmark_simulator(h);
    sim.initialize_mut(ag[0], &[0.0; 20]);
    let lin = sim.frame.linear_model(sim.rayleigh);
    let mr = &lin.m * &lin.r;
    let mut tracker = Tracker::new(sim.frame.elements.len());
    let (mut e_in, mut e_d, mut e_h) = (0.0, 0.0, 0.0);
    let mut worst: f64 = 0.0;
    for k in 1..ag.len() {
        let u0 = DVector::from_column_slice(&sim.u);
        let v0 = DVector::from_column_slice(&sim.v);
        let old = sim.elements.clone();
        sim.step_mut(ag[k], &[0.0; 20]).unwrap();
        let u1 = DVector::from_column_slice(&sim.u);
        let v1 = DVector::from_column_slice(&sim.v);
        let du = &u1 - &u0;
        e_in -= du.dot(&mr) * 0.5 * (ag[k - 1] + ag[k]);
        e_d += du.dot(&(&lin.c * (&v0 + &v1))) * 0.5;
        for (o, n) in old.iter().zip(&sim.elements) {
            for a in 0..2 {
                e_h += 0.5
                    * (o.hinge.moment[a] + n.hinge.moment[a])
                    * (n.hinge.theta_p[a] - o.hinge.theta_p[a]);
            }
        }
        let e_k = 0.5 * v1.dot(&(&lin.m * &v1));
        let mut e_el = 0.0;
        for (e, s) in sim.frame.elements.iter().zip(&sim.elements) {
            let q = e.basic_deformations(&sim.u);
            let th = [q[1] - s.hinge.theta_p[0], q[2] - s.hinge.theta_p[1]];
            let k = e.hinge.elastic_tangent();
            let m = [
                k[0][0] * th[0] + k[0][1] * th[1],
                k[1][0] * th[0] + k[1][1] * th[1],
            ];
            e_el += 0.5 * (e.axial_stiffness * q[0] * q[0] + m[0] * th[0] + m[1] * th[1]);
        }
        if k % 200 == 0 || k == ag.len() - 1 {
            let err = (e_in - (e_k + e_d + e_el + e_h)).abs() / e_in.abs().max(1.0);
            worst = worst.max(if e_in > 1e3 { err } else { 0.0 });
        }
        let r = FloorResponse::of(&sim);
        tracker.update(&sim, &r, h);
    }
    let final_err = (e_in - sim.energies.kinetic - e_d - sim.energies.elastic - e_h) / e_in;
    println!(
        "input {e_in:.4e} J, hysteretic {e_h:.4e} J, worst balance error {worst:.2e}, final {final_err:.2e}"
    );
    // The building yields substantially at this intensity.
    assert!(e_h > 0.2 * e_in, "hysteretic {e_h} vs input {e_in}");
    assert!(response::plastic_connections(&sim) > 50);
    assert!(worst < 0.01, "energy balance error {worst}");
    // The simulator's own bookkeeping agrees with the recomputation.
    assert!((sim.energies.input_ground / e_in - 1.0).abs() < 1e-9);
    assert!((sim.energies.hysteretic / e_h - 1.0).abs() < 1e-9);
    assert!((sim.energies.damping / e_d - 1.0).abs() < 1e-6);
}
