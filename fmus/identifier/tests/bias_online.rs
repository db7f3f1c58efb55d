//! The bias compensation of the online engine (the FMU's `bias_compensation`): on the
//! chapter-5 3DOF case with the regressors' corner at 6 Hz (docs/identifier.md, "The corner
//! sweep") and accelerometers of one noise level σ on every channel (a sensor's noise floor),
//! the compensated excitation-aware AMFF-RLS, told σ through `sigma_a`/`sigma_ag`, has a
//! smaller stiffness bias over the last 10 s than the same update without it. The truth is
//! the simulated structure's stiffness history, independent of the estimator.

use ground_motion::Rng;
use identifier::online::{Algorithm, InputTiming, Online, Settings, Structure};
use identifier::studies::robust::Case;
use identifier::study::Sampled;

fn settings(m: Vec<f64>, sigma: f64, compensated: bool) -> Settings {
    let (th0, p0, _) = Case::ThreeDof.start();
    let n = m.len();
    Settings {
        algorithm: Algorithm::Amff,
        input_timing: InputTiming::StepStart,
        structure: Structure::Linear,
        k0: th0[..n].to_vec(),
        c0: th0[n..].to_vec(),
        m,
        bw0: [0.0, 0.5, 1.0],
        hysteresis: false,
        unknown_floor: 0,
        p0,
        lambda_sff: 0.95,
        fc: 6.0,
        sigma_a: sigma,
        sigma_ag: sigma,
        noise_ratio: 0.0,
        seed: 1,
        excitation_aware: true,
        bias_compensation: compensated,
        monitor: Default::default(),
    }
}

/// Mean signed relative error of every k̂ over the last 10 s, per storey.
fn late_bias(s: &Sampled, sigma: f64, seed: u64, compensated: bool) -> Vec<f64> {
    let n = s.a.len();
    let mut o = Online::new(settings(Case::ThreeDof.masses(), sigma, compensated)).unwrap();
    let mut g = Rng::new(seed);
    let t_end = *s.t.last().unwrap();
    let (mut sum, mut count) = (vec![0.0; n], 0.0);
    for k in 0..s.t.len() {
        let a: Vec<f64> = (0..n).map(|i| s.a[i][k] + sigma * g.normal()).collect();
        let ag = s.ag[k] + sigma * g.normal();
        let p: Vec<f64> = (0..n).map(|i| s.p[i][k]).collect();
        o.step(s.t[k], s.dt, &a, ag, &p).unwrap();
        if s.t[k] >= t_end - 10.0 {
            let e = o.estimates();
            for (i, acc) in sum.iter_mut().enumerate() {
                *acc += e.k[i] / s.k[i][k] - 1.0;
            }
            count += 1.0;
        }
    }
    sum.iter().map(|x| x / count).collect()
}

#[test]
fn the_online_compensation_removes_most_of_the_3dof_stiffness_bias() {
    let s = Case::ThreeDof.plant(None).expect("plant");
    let rms = |v: &[f64]| (v.iter().map(|x| x * x).sum::<f64>() / v.len() as f64).sqrt();
    // 5 % of the smallest floor channel's RMS on every channel
    let sigma = 0.05 * s.a.iter().map(|c| rms(c)).fold(f64::INFINITY, f64::min);
    let mean_abs = |b: &[f64]| b.iter().map(|x| x.abs()).sum::<f64>() / b.len() as f64;
    let (mut plain, mut comp) = (0.0, 0.0);
    for seed in 1..=3 {
        let p = late_bias(&s, sigma, seed, false);
        let c = late_bias(&s, sigma, seed, true);
        eprintln!("seed {seed}: bias without {p:.4?}, with {c:.4?}");
        plain += mean_abs(&p) / 3.0;
        comp += mean_abs(&c) / 3.0;
    }
    eprintln!("mean |bias| over storeys and seeds: {plain:.4} without, {comp:.4} with");
    assert!(comp < 0.5 * plain, "{plain} → {comp}");
}

fn refusal(s: Settings) -> String {
    match Online::new(s) {
        Ok(_) => panic!("accepted"),
        Err(e) => e,
    }
}

#[test]
fn the_compensation_is_refused_where_it_does_not_apply() {
    let m = Case::ThreeDof.masses();
    let mut s = settings(m.clone(), 0.01, true);
    s.algorithm = Algorithm::Ukf;
    assert!(refusal(s).contains("bias compensation"));
    let mut s = settings(m.clone(), 0.01, true);
    s.excitation_aware = false;
    assert!(refusal(s).contains("update = 1"));
    let s = settings(m, 0.0, true);
    assert!(refusal(s).contains("sigma_a > 0"));
}
