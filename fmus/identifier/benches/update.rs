//! Cost per update (one sample: measurement update + prediction for the Kalman filters,
//! regressor + update for the RLS family) on the study models, and the margin against real
//! time at 1 kHz sampling (1 ms per sample). Seeded data; `cargo bench -p identifier --bench update`.

use identifier::models::{BoucWenSdof, ShearLinear};
use identifier::regress::{CorrectorSdof, ShearRegressor};
use identifier::{Ekf, Mff, Model, Rls, Ukf};
use nalgebra::{DMatrix, DVector};
use std::hint::black_box;
use std::time::Instant;

fn report(name: &str, samples: usize, f: impl FnOnce()) {
    let t0 = Instant::now();
    f();
    let ns = t0.elapsed().as_nanos() as f64 / samples as f64;
    println!("| {name} | {:.2} µs | {:.0}× |", ns / 1e3, 1e6 / ns);
}

fn data(n: usize, ch: usize) -> Vec<Vec<f64>> {
    let mut rng = ground_motion::Rng::new(42);
    (0..n)
        .map(|_| (0..ch).map(|_| rng.normal()).collect())
        .collect()
}

fn kalman<M: Model>(name: &str, m: &M, x0: &[f64], kind: usize, n: usize) {
    let nx = x0.len();
    let ny = m.ny();
    let d = |v: f64, k: usize| DMatrix::from_diagonal(&DVector::from_element(k, v));
    let x0 = DVector::from_column_slice(x0);
    let ys = data(n, ny + 1);
    let (p0, q, r) = (d(1e-2, nx), d(1e-10, nx), d(1e-2, ny));
    let dt = 0.001;
    let label = format!(
        "{} ({name}, {nx} states)",
        ["EKF", "IEKF", "UKF", "IUKF"][kind]
    );
    report(&label, n, || match kind {
        0 | 1 => {
            let mut f = Ekf::new(x0, p0, q, r);
            if kind == 1 {
                f = f.iterated(5, 1e-2);
            }
            for (k, y) in ys.iter().enumerate() {
                let u = vec![y[ny]; 1 + nx / 4];
                f.update(m, &DVector::from_column_slice(&y[..ny]), &u)
                    .unwrap();
                f.predict(m, &u, k as f64 * dt, dt);
            }
            black_box(&f.x);
        }
        _ => {
            let mut f = Ukf::new(x0, p0, q, r);
            if kind == 3 {
                f = f.iterated(2, 0.5);
            }
            for (k, y) in ys.iter().enumerate() {
                let u = vec![y[ny]; 1 + nx / 4];
                f.update(m, &DVector::from_column_slice(&y[..ny]), &u)
                    .unwrap();
                f.predict(m, &u, k as f64 * dt, dt).unwrap();
            }
            black_box(&f.x);
        }
    });
}

fn main() {
    println!("| algorithm (model) | cost per update | margin at 1 kHz |");
    println!("|---|---|---|");
    let n = 20_000;
    let bw = BoucWenSdof { m: 1.0 };
    let x_bw = [0.01, 0.0, 0.01, 0.3, 9.0, 2.0, 1.0, 2.0];
    let sl = ShearLinear { m: vec![1.0, 1.0] };
    let x_sl = [0.01, 0.0, 0.01, 0.0, 12.0, 10.0, 0.6, 0.5];
    for kind in 0..4 {
        kalman("SDOF Bouc–Wen", &bw, &x_bw, kind, n);
        kalman("2DOF linear", &sl, &x_sl, kind, n);
    }
    // the 20-storey size (the benchmark building's storeys as a shear model): 2n states + n
    // stiffnesses + n dampings = 80
    let big = ShearLinear { m: vec![1.0; 20] };
    let mut x_big = Vec::new();
    for _ in 0..20 {
        x_big.extend([0.01, 0.0]);
    }
    x_big.extend([10.0; 20]);
    x_big.extend([0.5; 20]);
    for kind in [0, 2] {
        kalman("20-storey linear", &big, &x_big, kind, 1_000);
    }
    // RLS family: regressors from the accelerations + update
    for (nf, label) in [
        (2usize, "2DOF, 4 parameters"),
        (3, "3DOF, 6 parameters"),
        (20, "20 storeys, 40 parameters"),
    ] {
        let d = data(n, nf + 1);
        let m = vec![1.0; nf];
        let th = DVector::from_element(2 * nf, 1.0);
        report(&format!("RLS one factor ({label})"), n, || {
            let mut reg = ShearRegressor::new(m.clone(), 0.001, 0.05);
            let mut r = Rls::new(th.clone(), 1e6, 0.99);
            for s in &d {
                let (phi, y) = reg.step(&s[..nf], &s[..nf]);
                r.update(&phi, &y).unwrap();
            }
            black_box(&r.theta);
        });
        report(&format!("AMFF-RLS ({label})"), n, || {
            let mut reg = ShearRegressor::new(m.clone(), 0.001, 0.05);
            let mut r = Mff::new(th.clone(), 1e6, 1.0).adaptive(1.0, 0.98);
            for s in &d {
                let (phi, y) = reg.step(&s[..nf], &s[..nf]);
                r.update(&phi, &y).unwrap();
            }
            black_box(&r.theta);
        });
        report(&format!("AMFF-RLS-UI ({label} + 1 input)"), n, || {
            let mut reg = ShearRegressor::new(m.clone(), 0.001, 0.05);
            let eta = reg.eta_ground();
            let mut r = Mff::new(th.clone(), 1e6, 1.0)
                .adaptive(1.0, 0.98)
                .unknown_input(eta);
            for s in &d {
                let (phi, y) = reg.step(&s[..nf], &s[..nf]);
                r.update(&phi, &y).unwrap();
            }
            black_box(&r.theta);
        });
    }
    let d = data(n, 2);
    report("AMFF-RLS (SDOF force form, 4 parameters)", n, || {
        let mut reg = CorrectorSdof::new(125.53, 2.0, 0.001, 0.05);
        let mut r = Mff::new(DVector::from_element(4, 1.0), 1e6, 1.0).adaptive(1.0, 0.98);
        for s in &d {
            if let Some((phi, y)) = reg.step(s[0], s[1], 0.0) {
                r.update(&phi, &y).unwrap();
            }
        }
        black_box(&r.theta);
    });
}
