//! A restored simulator takes the same steps as a fresh copy of the saved one, bit for bit.
//!
//! `clone_from` (what `fmi2SetFMUstate` and `fmi2GetFMUstate` over a saved state use) copies
//! the state and leaves the step's scratch (trial element states, step vectors) as it was;
//! this holds the claim that every step overwrites that scratch before it reads it. The
//! history between save and restore is made to differ from the one after (other device
//! forces, other ground motion, hinges yielding), so stale scratch of another step is in the
//! restored instance when it steps again.

mod common;

use building::Simulator;

fn ground(t: f64) -> f64 {
    // strong enough to yield hinges within a few seconds
    9.0 * (2.0 * std::f64::consts::PI * 0.9 * t).sin() * (1.0 - (-t).exp())
}

fn forces(k: usize, gain: f64) -> [f64; 20] {
    std::array::from_fn(|i| gain * 4e5 * ((k + 3 * i) as f64 * 0.37).sin())
}

/// Everything a step reads or writes that is state, at the bit level.
fn fingerprint(s: &Simulator) -> String {
    format!(
        "{:?} {:?} {:?} {:?} {:?} {:?} {:?} {:?}",
        s.time, s.u, s.v, s.a, s.elements, s.hinge_work, s.energies, s.forces
    )
}

#[test]
fn a_restored_simulator_steps_as_a_fresh_copy_of_the_saved_one() {
    let h = 0.005;
    let mut sim = common::benchmark_simulator(h);
    let mut k = 0;
    let step = |sim: &mut Simulator, k: usize, gain: f64, scale: f64| {
        sim.step_mut(scale * ground(k as f64 * h), &forces(k, gain))
            .unwrap();
    };
    for _ in 0..800 {
        k += 1;
        step(&mut sim, k, 1.0, 1.0);
    }
    assert!(
        sim.elements.iter().any(|e| e.hinge.theta_p != [0.0; 2]),
        "hinges have yielded"
    );
    for round in 0..3 {
        let saved = sim.clone();
        // another history: other forces and a stronger motion over 40 steps
        for j in 1..=40 {
            step(&mut sim, k + j, -2.0, 1.6);
        }
        sim.clone_from(&saved);
        assert_eq!(
            fingerprint(&sim),
            fingerprint(&saved),
            "round {round}: restored"
        );
        let mut fresh = saved.clone();
        for j in 1..=40 {
            step(&mut sim, k + j, 1.0, 1.0);
            step(&mut fresh, k + j, 1.0, 1.0);
            assert_eq!(
                fingerprint(&sim),
                fingerprint(&fresh),
                "round {round}, step {j} after the restore"
            );
        }
        k += 40;
    }
}
