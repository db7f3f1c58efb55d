//! `Online::received` with the two input timings: the same structure response delivered as a
//! Jacobi master delivers it (excitation and response of t_k before the step at t_k) and as a
//! Gauss–Seidel master does (excitation of the step, response of t_{k+1}) gives the same
//! estimates when `input_timing` matches, and other estimates when it does not.
//!
//! The response is the `shear-building` crate's (preset 1, the SDOF Bouc–Wen structure, and
//! preset 5, the 2DOF with a stiffness drop) under the seeded synthetic ground motion, sampled
//! as plant-step data: `ag[k]` held over [t_k, t_{k+1}], `a[k]` at t_k.

use ground_motion::{GroundMotion, Synthetic};
use identifier::online::{Algorithm, InputTiming, Online, Settings, Structure};
use identifier::study::{simulate, Sampled};
use shear_building::presets::preset;

const DT: f64 = 0.01;

fn response(id: i32, scale: f64) -> Sampled {
    let record = Synthetic::default().generate().unwrap();
    let gm = GroundMotion {
        record,
        scale,
        prelude: None,
    };
    simulate((preset(id).unwrap().build)(), Some(&gm), DT, 15.0).unwrap()
}

fn settings(algorithm: Algorithm, n: usize, timing: InputTiming) -> Settings {
    let bw = n == 1 && algorithm as i32 <= 4;
    Settings {
        algorithm,
        input_timing: timing,
        structure: if bw {
            Structure::BoucWen
        } else {
            Structure::Linear
        },
        m: vec![1.0; n],
        k0: vec![5.0; n],
        c0: vec![0.2; n],
        bw0: [0.0, 0.5, 1.0],
        hysteresis: false,
        unknown_floor: 0,
        p0: 1e10,
        lambda_sff: 0.95,
        fc: 0.05,
        sigma_a: 0.01,
        sigma_ag: 0.005,
        noise_ratio: 0.02,
        seed: 3,
        excitation_aware: false,
        bias_compensation: false,
        monitor: Default::default(),
    }
}

/// (k̂, ĉ) after every step, the inputs delivered by the exchange `gauss_seidel` or not.
fn run(s: &Sampled, set: Settings, gauss_seidel: bool) -> Vec<(Vec<f64>, Vec<f64>)> {
    let n = s.a.len();
    let mut o = Online::new(set).unwrap();
    let at = |k: usize| (0..n).map(|i| s.a[i][k]).collect::<Vec<_>>();
    let p = vec![0.0; n];
    o.initial_response(&at(0));
    let mut out = Vec::new();
    for k in 0..s.t.len() - 1 {
        // Gauss–Seidel: the structure has stepped with ag[k] and shows its response at t_{k+1}
        let a = if gauss_seidel { at(k + 1) } else { at(k) };
        o.received(s.t[k], DT, &a, s.ag[k], &p).unwrap();
        let e = o.estimates();
        out.push((e.k.clone(), e.c.clone()));
    }
    out
}

#[test]
fn matching_timing_gives_the_same_estimates_under_both_exchanges() {
    let cases = [
        (response(1, 0.5), Algorithm::Ukf),
        (response(1, 0.5), Algorithm::Ekf),
        (response(5, 0.5), Algorithm::Amff),
        (response(5, 0.5), Algorithm::Ukf),
    ];
    for (s, alg) in cases {
        let n = s.a.len();
        let jacobi = run(&s, settings(alg, n, InputTiming::StepStart), false);
        let gs = run(&s, settings(alg, n, InputTiming::StepEnd), true);
        assert_eq!(jacobi, gs, "{alg:?}, {n} storeys: the estimates differ");
        // the wrong timing pairs the response of t_{k+1} with the excitation of step k
        let wrong = run(&s, settings(alg, n, InputTiming::StepStart), true);
        let (kj, kw) = (&jacobi.last().unwrap().0, &wrong.last().unwrap().0);
        let d = kj
            .iter()
            .zip(kw)
            .fold(0.0_f64, |m, (a, b)| m.max((a - b).abs() / a.abs()));
        assert!(d > 1e-3, "{alg:?}: the timing makes no difference ({d:e})");
    }
}

/// Largest relative error of k̂ and ĉ at the end against the structure's own parameters.
fn final_error(s: &Sampled, e: &(Vec<f64>, Vec<f64>)) -> (f64, f64) {
    let last = s.t.len() - 1;
    let rel = |v: &[f64], tr: &[Vec<f64>]| {
        v.iter()
            .zip(tr)
            .fold(0.0_f64, |m, (a, t)| m.max((a / t[last] - 1.0).abs()))
    };
    (rel(&e.0, &s.k), rel(&e.1, &s.c))
}

#[test]
fn under_gauss_seidel_the_excitation_is_the_one_held_over_the_step_not_a_sample_to_delay() {
    // `input_timing` = 1 delays a_meas only. The other reading — every input set before
    // the step is a sample of t_k + h, so delay ag and p as well — pairs the prediction over
    // [t_k, t_k + h] with the excitation the structure held over the step before. On the
    // noise-free linear 2DOF (preset 2, no damage) the Kalman filters with a_meas delayed
    // find k and c exactly; with ag delayed too, ĉ₁ is ~10 % off.
    let s = response(2, 0.5);
    let n = s.a.len();
    for alg in [Algorithm::Ekf, Algorithm::Ukf] {
        let mut set = settings(alg, n, InputTiming::StepEnd);
        set.noise_ratio = 0.0;
        let gs = run(&s, set.clone(), true);
        let (ek, ec) = final_error(&s, gs.last().unwrap());
        assert!(
            ek < 1e-3 && ec < 1e-2,
            "{alg:?} a_meas delayed: k {ek:.2e}, c {ec:.2e}"
        );
        // every input delayed by one step: step k processes (a(t_k), ag of the step before)
        set.input_timing = InputTiming::StepStart;
        let mut o = Online::new(set).unwrap();
        let p = vec![0.0; n];
        for k in 1..s.t.len() - 1 {
            let a: Vec<f64> = (0..n).map(|i| s.a[i][k]).collect();
            o.step(s.t[k], DT, &a, s.ag[k - 1], &p).unwrap();
        }
        let e = o.estimates();
        let (_, ec_all) = final_error(&s, &(e.k.clone(), e.c.clone()));
        assert!(
            ec_all > 0.05,
            "{alg:?} all delayed: c off by only {ec_all:.2e}"
        );
    }
}
