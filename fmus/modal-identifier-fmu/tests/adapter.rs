//! The adapter through the model trait: its estimates are, bit for bit, those of the physics
//! crate's `Identifier` fed the same samples; `input_timing` 1 with the inputs one step later
//! gives the outputs of `input_timing` 0; the sampling, noise, `rms_a` and the defaults
//! against independent references; and a synthetic two-mode structure is identified.

mod common;
use common::new_fmu;
use fmi2_export::Fmi2Model;
use modal_identifier::{Config, Identifier};
use modal_identifier_fmu::{variables as vr, ModalIdentifierFmu};
use rng::{NormalPairs, SplitMix64};

const DT: f64 = 0.005;

fn set_sample(m: &mut ModalIdentifierFmu, s: &Sample) {
    m.set_real(vr::AG, s.ag).unwrap();
    for (i, a) in s.a.iter().enumerate() {
        m.set_real(vr::A_MEAS + 1 + i as u32, *a).unwrap();
    }
}

/// Every output: f_est, zeta_est, rms_a (Real), identified (as 0/1), updates.
fn outputs(m: &ModalIdentifierFmu) -> Vec<f64> {
    let mut o = Vec::new();
    for k in 1..=3 {
        o.push(m.get_real(vr::F_EST + k).unwrap());
        o.push(m.get_real(vr::ZETA_EST + k).unwrap());
        o.push(f64::from(u8::from(
            m.get_boolean(vr::IDENTIFIED + k).unwrap(),
        )));
    }
    o.push(m.get_real(vr::RMS_A).unwrap());
    o.push(f64::from(m.get_integer(vr::UPDATES).unwrap()));
    o
}

#[derive(Debug, Clone, Copy)]
struct Sample {
    ag: f64,
    a: [f64; 20],
}

/// A two-mode structure (0.26 Hz, ζ 0.02; 0.75 Hz, ζ 0.03) under white ground acceleration
/// (0.3 m/s² RMS per 5 ms sample): modal oscillators `q̈ + 2ζω q̇ + ω² q = −ẍ_g` by RK4 with
/// the ground held over the step; the absolute floor acceleration is
/// `Σ_k φ_k(i) (q̈_k + ẍ_g)` with shapes `φ_1(i) = sin(π i / 41)`, `φ_2(i) = sin(3π i / 41)`.
fn two_mode_samples(n: usize, seed: u64) -> Vec<Sample> {
    let modes = [(0.26, 0.02), (0.75, 0.03)];
    let mut rng: NormalPairs<SplitMix64> = NormalPairs::new(seed);
    let mut q = [[0.0f64; 2]; 2];
    let acc = |k: usize, x: f64, v: f64, g: f64| {
        let (f, z) = modes[k];
        let w = std::f64::consts::TAU * f;
        -g - 2.0 * z * w * v - w * w * x
    };
    (0..n)
        .map(|_| {
            let g = 0.3 * rng.normal();
            let mut abs = [0.0; 2];
            for (k, st) in q.iter_mut().enumerate() {
                abs[k] = acc(k, st[0], st[1], g) + g;
                let [x, v] = *st;
                let k1 = (v, acc(k, x, v, g));
                let k2 = (
                    v + 0.5 * DT * k1.1,
                    acc(k, x + 0.5 * DT * k1.0, v + 0.5 * DT * k1.1, g),
                );
                let k3 = (
                    v + 0.5 * DT * k2.1,
                    acc(k, x + 0.5 * DT * k2.0, v + 0.5 * DT * k2.1, g),
                );
                let k4 = (v + DT * k3.1, acc(k, x + DT * k3.0, v + DT * k3.1, g));
                st[0] = x + DT / 6.0 * (k1.0 + 2.0 * k2.0 + 2.0 * k3.0 + k4.0);
                st[1] = v + DT / 6.0 * (k1.1 + 2.0 * k2.1 + 2.0 * k3.1 + k4.1);
            }
            let a = std::array::from_fn(|i| {
                let s = std::f64::consts::PI * (i + 1) as f64 / 41.0;
                s.sin() * abs[0] + (3.0 * s).sin() * abs[1]
            });
            Sample { ag: g, a }
        })
        .collect()
}

#[test]
fn the_estimates_are_the_physics_crates_bit_for_bit() {
    let samples = two_mode_samples(6000, 3);
    let mut m = new_fmu(&[]);
    m.exit_initialization().unwrap();
    // the defaults are the chosen settings on the floors 2, 4, …, 20
    let mut id = Identifier::new(Config::chosen(10, &vr::BASELINE_DEFAULT)).unwrap();
    let mut y = [0.0; 10];
    let mut identified = 0;
    for (k, s) in samples.iter().enumerate() {
        set_sample(&mut m, s);
        m.do_step(k as f64 * DT, DT).unwrap();
        for (j, v) in y.iter_mut().enumerate() {
            *v = s.a[2 * j + 1];
        }
        id.push(s.ag, &y);
        let o = outputs(&m);
        for j in 0..3 {
            let (f, z) = (id.frequency(j), id.damping(j));
            let want = if f.is_nan() {
                [0.0, 0.0, 0.0]
            } else {
                [f, z, 1.0]
            };
            assert_eq!(o[3 * j..3 * j + 3], want, "sample {k}, mode {}", j + 1);
            identified += usize::from(!f.is_nan());
        }
        assert_eq!(o[10] as usize, id.rls.updates, "sample {k}");
    }
    assert_eq!(id.rls.updates, 6000 / 20);
    assert!(identified > 100, "the comparison saw few identified modes");
}

#[test]
fn rms_a_is_the_rms_of_the_read_channels_over_the_update() {
    let samples = two_mode_samples(400, 5);
    let mut m = new_fmu(&[]);
    m.exit_initialization().unwrap();
    for (k, s) in samples.iter().enumerate() {
        set_sample(&mut m, s);
        m.do_step(k as f64 * DT, DT).unwrap();
        if (k + 1) % 20 == 0 {
            let w = &samples[k + 1 - 20..=k];
            let ss: f64 = w
                .iter()
                .flat_map(|s| (1..20).step_by(2).map(move |i| s.a[i] * s.a[i]))
                .sum();
            let want = (ss / 200.0).sqrt();
            let got = m.get_real(vr::RMS_A).unwrap();
            assert!((got - want).abs() <= 1e-12 * want, "{got} vs {want}");
        }
    }
}

/// Run `samples` with `input_timing` `timing`: with 1 the inputs set before step k are the
/// samples of step k + 1 (the first sample is set during initialisation).
fn run(samples: &[Sample], timing: i32, extra: &[(&str, f64)]) -> Vec<Vec<f64>> {
    let mut p = vec![("input_timing", f64::from(timing))];
    p.extend_from_slice(extra);
    let mut m = new_fmu(&p);
    set_sample(&mut m, &samples[0]);
    m.exit_initialization().unwrap();
    let mut rows = Vec::new();
    for k in 0..samples.len() - 1 {
        set_sample(&mut m, &samples[k + timing as usize]);
        m.do_step(k as f64 * DT, DT).unwrap();
        rows.push(outputs(&m));
    }
    rows
}

#[test]
fn input_timing_one_with_the_inputs_one_step_later_gives_the_same_outputs() {
    let samples = two_mode_samples(3000, 7);
    let noisy = [("noise_rms", 0.01), ("ag_noise_rms", 0.005), ("seed", 9.0)];
    let a = run(&samples, 0, &noisy);
    let b = run(&samples, 1, &noisy);
    assert_eq!(a, b);
    // and the timing matters: timing 0 fed the later inputs differs
    let mut shifted = samples[1..].to_vec();
    shifted.push(samples[0]);
    let c = run(&shifted, 0, &noisy);
    assert_ne!(a[..c.len() - 1], c[..c.len() - 1]);
}

#[test]
fn noise_is_seeded_and_has_the_set_rms() {
    let zero = [Sample {
        ag: 0.0,
        a: [0.0; 20],
    }; 2001];
    let base = [("noise_rms", 0.05), ("decimation", 2000.0)];
    let a = run(&zero, 0, &[base[0], base[1], ("seed", 4.0)]);
    let b = run(&zero, 0, &[base[0], base[1], ("seed", 4.0)]);
    let c = run(&zero, 0, &[base[0], base[1], ("seed", 5.0)]);
    assert_eq!(a, b);
    assert_ne!(a.last(), c.last());
    // 2000 samples × 10 channels of pure noise: the RMS within 3 % of 0.05
    let rms = a.last().unwrap()[9];
    assert!((rms - 0.05).abs() < 0.03 * 0.05, "rms_a = {rms}");
    // without noise, zero inputs read zero
    let d = run(&zero, 0, &[base[1]]);
    assert_eq!(d.last().unwrap()[9], 0.0);
}

#[test]
fn a_long_step_takes_the_held_inputs_at_every_sample_time() {
    // h = 2 sample periods with inputs held over each pair = h = 1 period, inputs repeated
    let samples = two_mode_samples(1200, 11);
    let mut long = new_fmu(&[]);
    let mut short = new_fmu(&[]);
    long.exit_initialization().unwrap();
    short.exit_initialization().unwrap();
    for (k, s) in samples.iter().enumerate() {
        set_sample(&mut long, s);
        long.do_step(2.0 * k as f64 * DT, 2.0 * DT).unwrap();
        set_sample(&mut short, s);
        short.do_step(2.0 * k as f64 * DT, DT).unwrap();
        short.do_step((2 * k + 1) as f64 * DT, DT).unwrap();
        assert_eq!(outputs(&long), outputs(&short), "step {k}");
    }
    assert_eq!(long.get_integer(vr::UPDATES).unwrap(), 2 * 1200 / 20);
}

#[test]
fn a_synthetic_two_mode_structure_is_identified() {
    // two sensors, order 2: four poles, the two modes
    let mut p: Vec<(&str, f64)> = Vec::new();
    let names: Vec<String> = (1..=20).map(|i| format!("sensor[{i}]")).collect();
    for (i, n) in names.iter().enumerate() {
        p.push((n, f64::from(u8::from(i + 1 == 10 || i + 1 == 20))));
    }
    p.push(("noise_rms", 0.002));
    let samples = two_mode_samples(24_000, 13);
    let mut m = new_fmu(&p);
    m.exit_initialization().unwrap();
    for (k, s) in samples.iter().enumerate() {
        set_sample(&mut m, s);
        m.do_step(k as f64 * DT, DT).unwrap();
    }
    for (k, (f, z)) in [(0.26, 0.02), (0.75, 0.03)].into_iter().enumerate() {
        let k = k as u32 + 1;
        assert!(m.get_boolean(vr::IDENTIFIED + k).unwrap(), "mode {k}");
        let fe = m.get_real(vr::F_EST + k).unwrap();
        let ze = m.get_real(vr::ZETA_EST + k).unwrap();
        assert!((fe - f).abs() < 0.03 * f, "f_est[{k}] = {fe}, true {f}");
        assert!((ze - z).abs() < 0.02, "zeta_est[{k}] = {ze}, true {z}");
    }
    // no third mode in a two-mode structure seen by two sensors at order 2
    assert!(!m.get_boolean(vr::IDENTIFIED + 3).unwrap());
    assert_eq!(m.get_real(vr::F_EST + 3).unwrap(), 0.0);
}

#[test]
fn the_default_baseline_is_the_frames_elastic_frequencies() {
    let frame = building::Frame::benchmark(building::Params::default());
    let truth = building::monitor_truth::Monitor::new(&frame)
        .elastic
        .frequencies;
    println!("elastic frequencies {truth:?}");
    for (k, (d, t)) in vr::BASELINE_DEFAULT.iter().zip(truth).enumerate() {
        assert!(
            (d - t).abs() < 1e-5,
            "baseline_f[{}] = {d}, frame {t}",
            k + 1
        );
    }
}

#[test]
fn absurd_inputs_neither_fail_nor_give_non_finite_modes() {
    // ±1e300 m/s² overflows the filters and the RLS (inf − inf = NaN inside): the steps still
    // succeed, and the modal outputs report "not identified" instead of NaN. With the
    // bad-sensor check on, the repeated ±1e300 plateaus are clipping: every channel is
    // excluded and the identification stops (no update after the exclusion); with it off
    // the identifier runs on them.
    for check in [false, true] {
        let mut m = new_fmu(&[("sensor_check", f64::from(u8::from(check)))]);
        m.exit_initialization().unwrap();
        for k in 0..2000 {
            let x = if k % 3 == 0 { 1e300 } else { -1e300 };
            set_sample(
                &mut m,
                &Sample {
                    ag: x,
                    a: std::array::from_fn(|i| x * (i + 1) as f64),
                },
            );
            m.do_step(k as f64 * DT, DT).unwrap();
        }
        for k in 1..=3 {
            assert_eq!(m.get_real(vr::F_EST + k).unwrap(), 0.0);
            assert_eq!(m.get_real(vr::ZETA_EST + k).unwrap(), 0.0);
            assert!(!m.get_boolean(vr::IDENTIFIED + k).unwrap());
        }
        let excluded = m.get_integer(vr::SENSORS_EXCLUDED).unwrap();
        if check {
            // the ten default floors and ag, saturated
            assert_eq!(excluded, 11);
            assert_eq!(m.get_integer(vr::AG_STATUS).unwrap(), 2);
            assert_eq!(m.get_integer(vr::SENSOR_STATUS + 2).unwrap(), 2);
            assert!(m.get_boolean(vr::SENSOR_EXCLUDED + 2).unwrap());
            assert_eq!(m.get_integer(vr::SENSOR_STATUS + 1).unwrap(), 0, "not read");
            assert!(!m.get_boolean(vr::SENSOR_EXCLUDED + 1).unwrap());
            assert_eq!(m.get_integer(vr::UPDATES).unwrap(), 0);
        } else {
            assert_eq!(excluded, 0);
            assert_eq!(m.get_integer(vr::UPDATES).unwrap(), 100);
        }
    }
}

#[test]
fn the_mode_filter_parameters_reach_the_identifier() {
    let samples = two_mode_samples(4000, 19);
    let mut m = new_fmu(&[("f_min", 0.1), ("f_max", 3.0), ("zeta_max", 0.1)]);
    m.exit_initialization().unwrap();
    let mut c = Config::chosen(10, &vr::BASELINE_DEFAULT);
    (c.filter.f_min, c.filter.f_max, c.filter.zeta_max) = (0.1, 3.0, 0.1);
    let mut id = Identifier::new(c).unwrap();
    let mut y = [0.0; 10];
    let mut found = 0;
    for (k, s) in samples.iter().enumerate() {
        set_sample(&mut m, s);
        m.do_step(k as f64 * DT, DT).unwrap();
        for (j, v) in y.iter_mut().enumerate() {
            *v = s.a[2 * j + 1];
        }
        id.push(s.ag, &y);
        for j in 0..3u32 {
            let f = id.frequency(j as usize);
            let want = if f.is_nan() { 0.0 } else { f };
            assert_eq!(m.get_real(vr::F_EST + j + 1).unwrap(), want, "sample {k}");
            found += usize::from(!f.is_nan());
        }
    }
    assert!(found > 100);
    // a damping bound below the structure's ζ leaves nothing identified
    let mut m = new_fmu(&[("zeta_max", 0.001)]);
    m.exit_initialization().unwrap();
    for (k, s) in samples.iter().enumerate() {
        set_sample(&mut m, s);
        m.do_step(k as f64 * DT, DT).unwrap();
        assert!(
            !m.get_boolean(vr::IDENTIFIED + 1).unwrap()
                && !m.get_boolean(vr::IDENTIFIED + 2).unwrap()
        );
    }
}

/// Device forces: `f_dev[j]` summed per `force_group[j]`, divided by `force_scale`, are the
/// physics crate's force channels bit for bit; without groups `f_dev` is not read; a gap in
/// the groups or a group out of range is refused at initialisation.
#[test]
fn the_force_groups_are_summed_into_the_identifiers_force_channels() {
    let samples = two_mode_samples(4000, 23);
    let force = |k: usize, j: usize| 1e5 * ((0.013 * (k * (j + 3)) as f64).sin() + 0.1 * j as f64);
    let set_forces = |m: &mut ModalIdentifierFmu, k: usize| {
        for j in 1..=20 {
            m.set_real(vr::F_DEV + j as u32, force(k, j)).unwrap();
        }
    };
    // storeys 3 and 5 into channel 1, storey 9 into channel 2
    let mut m = new_fmu(&[
        ("force_group[3]", 1.0),
        ("force_group[5]", 1.0),
        ("force_group[9]", 2.0),
        ("force_scale", 2e5),
    ]);
    m.exit_initialization().unwrap();
    let mut plain = new_fmu(&[]);
    plain.exit_initialization().unwrap();
    let cfg = Config {
        force_scale: 2e5,
        ..Config::chosen(10, &vr::BASELINE_DEFAULT).with_forces(2)
    };
    let mut id = Identifier::new(cfg).unwrap();
    let mut y = [0.0; 10];
    let mut differs = false;
    for (k, s) in samples.iter().enumerate() {
        for mm in [&mut m, &mut plain] {
            set_sample(mm, s);
            set_forces(mm, k);
            mm.do_step(k as f64 * DT, DT).unwrap();
        }
        for (j, v) in y.iter_mut().enumerate() {
            *v = s.a[2 * j + 1];
        }
        id.push_forces(s.ag, &[force(k, 3) + force(k, 5), force(k, 9)], &y);
        let o = outputs(&m);
        for j in 0..3 {
            let f = id.frequency(j);
            let want = if f.is_nan() { 0.0 } else { f };
            assert_eq!(o[3 * j], want, "sample {k}, mode {}", j + 1);
        }
        differs |= o != outputs(&plain);
    }
    assert!(differs, "the forces changed nothing");
    // the plain FMU with forces set is the force-free identifier (as in the test above)
    let mut id0 = Identifier::new(Config::chosen(10, &vr::BASELINE_DEFAULT)).unwrap();
    for s in &samples {
        for (j, v) in y.iter_mut().enumerate() {
            *v = s.a[2 * j + 1];
        }
        id0.push(s.ag, &y);
    }
    assert_eq!(
        plain.get_real(vr::F_EST + 2).unwrap(),
        if id0.frequency(1).is_nan() {
            0.0
        } else {
            id0.frequency(1)
        }
    );
    for bad in [
        vec![("force_group[2]", 2.0)],
        vec![("force_group[2]", 21.0)],
        vec![("force_group[1]", 1.0), ("force_scale", 0.0)],
    ] {
        let mut m = new_fmu(&bad);
        let e = m.exit_initialization().unwrap_err();
        assert!(format!("{e:?}").contains("force_"), "{bad:?}: {e:?}");
    }
}
