//! The shear building against an independent fixed-step RK4 of the thesis's own equations
//! (scalar forms (5-21)/(5-22), (5-54)/(5-55), and the matrix form
//! M ẍ + C ẋ + K x = p − M 1 a_g for the linear structures), energy balance, Bouc–Wen bounds and the device-force sign.
#![allow(clippy::needless_range_loop)]

mod common;
use common::*;
use shear_building::{preset, Config, Inputs, ShearBuilding, Storey};

const H: f64 = 0.01;
const SUB: usize = 20;

/// `f(t, t_mid, ag, y, dy)`.
type Rhs<'a> = &'a dyn Fn(f64, f64, f64, &[f64], &mut [f64]);

fn el_centro(scale: f64) -> impl Fn(f64) -> f64 {
    let rec = shared_record("elcentro_1940_ns.txt");
    move |t| scale * sample(&rec, t)
}

/// RK4 with SUB sub-steps per communication step, ag held at ag(t_k); records y[idx].
/// `f(t, t_mid, ag, y, dy)`: `t_mid` is the middle of the current sub-step, used to decide
/// on which side of a damage step the sub-step lies (sub-steps align with the steps).
fn reference(y0: Vec<f64>, steps: usize, ag: &dyn Fn(f64) -> f64, f: Rhs, idx: usize) -> Vec<f64> {
    let mut y = y0;
    let mut out = Vec::new();
    for k in 0..steps {
        let t = k as f64 * H;
        let g = ag(t);
        let hs = H / SUB as f64;
        for j in 0..SUB {
            let ts = t + j as f64 * hs;
            rk4(&mut y, ts, hs, &|tt, s, d| f(tt, ts + 0.5 * hs, g, s, d));
        }
        out.push(y[idx]);
    }
    out
}

#[test]
fn bouc_wen_sdof_5321_against_rk4() {
    let p = preset(1).unwrap();
    let cfg = (p.build)();
    let ag = el_centro(p.el_centro_scale);
    let steps = 3000;
    let out = run(cfg, H, steps, &ag);
    let (m, c, k, beta, gamma, n) = (1.0, 0.3, 9.0, 2.0, 1.0, 2.0f64);
    // (5-21) m ẍ + c ẋ + k r = −m ag, (5-22) ṙ = ẋ − β|ẋ||r|^{n−1} r − γ ẋ |r|^n
    let rhs = |_t: f64, _tm: f64, g: f64, y: &[f64], d: &mut [f64]| {
        d[0] = y[1];
        d[1] = -g - (c * y[1] + k * y[2]) / m;
        d[2] = y[1]
            - beta * y[1].abs() * y[2].abs().powf(n - 1.0) * y[2]
            - gamma * y[1] * y[2].abs().powf(n);
    };
    let xr = reference(vec![0.0; 3], steps, &ag, &rhs, 0);
    let rr = reference(vec![0.0; 3], steps, &ag, &rhs, 2);
    let x: Vec<f64> = out.iter().map(|o| o.x[0]).collect();
    let r: Vec<f64> = out.iter().map(|o| o.r[0] / k).collect();
    let (ex, er) = (rel_peak_error(&x, &xr), rel_peak_error(&r, &rr));
    println!(
        "§5.3.2.1 vs RK4: x {ex:.2e}, r {er:.2e} (peak x {:.4} m)",
        xr.iter().fold(0.0f64, |a, v| a.max(v.abs()))
    );
    assert!(ex < 1e-5 && er < 1e-5, "{ex} {er}");
    // hysteresis is engaged and bounded by (A/(β+γ))^{1/n}
    let zmax = (1.0f64 / (beta + gamma)).sqrt();
    let rpeak = rr.iter().fold(0.0f64, |a, v| a.max(v.abs()));
    assert!(rpeak < zmax && rpeak > 0.1 * zmax, "{rpeak} vs {zmax}");
}

#[test]
fn lin_force_form_sdof_5431_case2_against_rk4() {
    let p = preset(4).unwrap();
    let cfg = (p.build)();
    let ag = el_centro(p.el_centro_scale);
    let steps = 3000;
    let out = run(cfg, H, steps, &ag);
    let m = 125.53;
    // (5-54) m ẍ + r = −m ag, (5-55) ṙ = c ẍ + k ẋ − β|ẋ||r| r − γ ẋ r², in kN (β, γ per kN);
    // the damage: k 24.2 → 15 kN/m, c 0.31 → 0.15 kN·s/m at 15 s.
    let rhs = |_t: f64, tm: f64, g: f64, y: &[f64], d: &mut [f64]| {
        let (k, c) = if tm < 15.0 {
            (24.2, 0.31)
        } else {
            (15.0, 0.15)
        };
        let acc = -g - 1000.0 * y[2] / m;
        d[0] = y[1];
        d[1] = acc;
        d[2] = c * acc + k * y[1] - 2.0 * y[1].abs() * y[2].abs() * y[2] - 1.0 * y[1] * y[2] * y[2];
    };
    let xr = reference(vec![0.0; 3], steps, &ag, &rhs, 0);
    let rr = reference(vec![0.0; 3], steps, &ag, &rhs, 2);
    let x: Vec<f64> = out.iter().map(|o| o.x[0]).collect();
    let r: Vec<f64> = out.iter().map(|o| o.r[0] / 1000.0).collect();
    let (ex, er) = (rel_peak_error(&x, &xr), rel_peak_error(&r, &rr));
    println!("§5.4.3.1 case 2 vs RK4: x {ex:.2e}, r {er:.2e}");
    assert!(ex < 1e-5 && er < 1e-5, "{ex} {er}");
    assert_eq!(out[1499].k[0], 15.0e3); // t = 15.00: the step holds from 15 s on
    assert_eq!(out[1498].k[0], 24.2e3);
}

/// RK4 of M ẍ + C(t) ẋ + K(t) x = −M 1 ag + p(t) with the matrices assembled here.
fn linear_reference(
    m: &[f64],
    kc: &dyn Fn(f64, f64) -> (Vec<f64>, Vec<f64>),
    p: &dyn Fn(f64) -> Vec<f64>,
    ag: &dyn Fn(f64) -> f64,
    steps: usize,
) -> Vec<Vec<f64>> {
    let n = m.len();
    let asm = |s: &[f64]| {
        let mut a = vec![vec![0.0; n]; n];
        for i in 0..n {
            a[i][i] += s[i];
            if i + 1 < n {
                a[i][i] += s[i + 1];
                a[i][i + 1] -= s[i + 1];
                a[i + 1][i] -= s[i + 1];
            }
        }
        a
    };
    let rhs = |t: f64, tm: f64, g: f64, y: &[f64], d: &mut [f64]| {
        let (k, c) = kc(t, tm);
        let (kk, cc) = (asm(&k), asm(&c));
        let load = p(t);
        for i in 0..n {
            let mut f = load[i] - m[i] * g;
            for j in 0..n {
                f -= kk[i][j] * y[j] + cc[i][j] * y[n + j];
            }
            d[i] = y[n + i];
            d[n + i] = f / m[i];
        }
    };
    (0..n)
        .map(|i| reference(vec![0.0; 2 * n], steps, ag, &rhs, i))
        .collect()
}

#[test]
fn threedof_5433_against_rk4() {
    let cfg = (preset(7).unwrap().build)();
    let steps = 2500;
    let out = run(cfg, H, steps, |_| 0.0);
    let m = [98.3; 3];
    let kc = |_t: f64, tm: f64| {
        let before = tm < 5.0;
        (
            vec![if before { 5.16e5 } else { 2.16e5 }, 6.84e5, 6.84e5],
            vec![if before { 125.0 } else { 40.0 }, 50.0, 50.0],
        )
    };
    let p = |t: f64| vec![0.0, 0.0, 98.3 * 3.0 * (6.0 * t).sin()];
    let refs = linear_reference(&m, &kc, &p, &|_| 0.0, steps);
    for (i, xr) in refs.iter().enumerate() {
        let x: Vec<f64> = out.iter().map(|o| o.x[i]).collect();
        let e = rel_peak_error(&x, xr);
        println!("§5.4.3.3 floor {} vs RK4: {e:.2e}", i + 1);
        assert!(e < 1e-5, "{e}");
    }
}

#[test]
fn twodof_5432_case2_ramp_against_rk4() {
    let p = preset(6).unwrap();
    let ag = el_centro(p.el_centro_scale);
    let steps = 3000;
    let out = run((p.build)(), H, steps, &ag);
    let kc = |t: f64, tm: f64| {
        let k1 = if tm < 10.0 { 12.0 } else { 10.0 };
        let k2 = if tm < 5.0 {
            10.0
        } else if tm < 10.0 {
            9.0 - 2.0 * (t - 5.0) / 5.0
        } else {
            6.0
        };
        (vec![k1, k2], vec![0.6, 0.5])
    };
    let refs = linear_reference(&[1.0, 1.0], &kc, &|_| vec![0.0, 0.0], &ag, steps);
    for (i, xr) in refs.iter().enumerate() {
        let x: Vec<f64> = out.iter().map(|o| o.x[i]).collect();
        let e = rel_peak_error(&x, xr);
        println!("§5.4.3.2 case 2 floor {} vs RK4: {e:.2e}", i + 1);
        assert!(e < 1e-5, "{e}");
    }
    assert!((out[749].k[1] - 8.0).abs() < 1e-12); // t = 7.5 s on the ramp 9 → 7
}

#[test]
fn energy_balance() {
    for id in [1, 2, 4] {
        let p = preset(id).unwrap();
        let out = run((p.build)(), H, 3000, el_centro(p.el_centro_scale));
        let w_peak = out.iter().fold(0.0f64, |a, o| a.max(o.w_in.abs()));
        let mut worst: f64 = 0.0;
        for o in &out {
            let bal = o.e_kin + o.w_damp + o.w_rest + o.w_dev - o.w_in;
            worst = worst.max(bal.abs() / w_peak);
        }
        println!("preset {id}: energy balance error / peak input {worst:.2e}");
        assert!(worst < 1e-6, "preset {id}: {worst}");
        if id == 2 {
            // linear, undamaged: the restoring work is the elastic energy ½ Σ k d²
            for o in &out {
                let el = 0.5 * (12.0 * o.d[0] * o.d[0] + 10.0 * o.d[1] * o.d[1]);
                assert!((o.w_rest - el).abs() < 1e-6 * w_peak);
            }
        }
    }
}

#[test]
fn device_force_and_load_signs_at_static_equilibrium() {
    // A constant device force F in storey 1: the floor receives −F, so k x = −F.
    // A constant load p on floor 1: k x = p.
    let cfg = Config::new(vec![Storey::linear(1.0, 100.0, 20.0)]);
    let mut b = ShearBuilding::new(cfg, 0.0).unwrap();
    let mut u = Inputs::default();
    u.f[0] = 3.0;
    u.p[0] = 1.0;
    for k in 0..2000 {
        b.advance(&u, k as f64 * H, H).unwrap();
    }
    let o = b.outputs(&u);
    assert!((o.x[0] - (1.0 - 3.0) / 100.0).abs() < 1e-9, "{}", o.x[0]);
    assert!((o.base_shear - (o.r[0] + 3.0)).abs() < 1e-6);
}
