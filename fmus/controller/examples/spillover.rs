//! Spillover check: the sampled LQG designed on r modes in closed loop with the 20-mode
//! linear model of the building (the "truth"), one period of delay as in the co-simulation.
//! Prints the spectral radius of the discrete closed loop (> 1: unstable).
//! `cargo run --release -p controller --example spillover -- study|lower VARIANT MODES...`
//! (VARIANT: `default`, `keptD` = the kept modes' feedthrough ΦΦᵀG only, `gamma=…`, joined by +)

use controller::design::compute_gains;
use controller::design_model::{condensed, storey_location};
use controller::linalg::zoh;
use controller::{DesignModel, Weights, DEFAULT_SENSORS, LOWER_STOREYS_LAYOUT, N};
use nalgebra::DMatrix;

const STUDY: [u32; N] = [2, 3, 0, 2, 0, 2, 1, 0, 3, 2, 1, 1, 2, 1, 1, 0, 1, 1, 1, 1];

fn main() {
    let a: Vec<String> = std::env::args().collect();
    let layout = if a[1] == "study" {
        STUDY
    } else {
        LOWER_STOREYS_LAYOUT
    };
    let variant = a[2].as_str();
    let h = 0.005;
    let truth = DesignModel::new(&building::Params::default(), N).unwrap();
    let (_, m, _, _) = condensed(&building::Params::default());
    let minv_g = DMatrix::from_fn(N, N, |r, c| storey_location()[(r, c)] / m[r]);
    let (phip, gamp) = zoh(&truth.a, &truth.bf, h);
    let mask = DEFAULT_SENSORS;
    let cp = DesignModel::rows(&truth.ce, &mask);
    let dp = DesignModel::rows(&truth.def, &mask);
    let kf = DesignModel::kf(&layout);
    for r in a[3..].iter().map(|s| s.parse::<usize>().unwrap()) {
        let mut dm = DesignModel::new(&building::Params::default(), r).unwrap();
        let mut w = Weights::default();
        for v in variant.split('+') {
            if v == "keptD" {
                // The kept modes' feedthrough ΦΦᵀG only (before the fix).
                dm.def = &dm.phi * dm.phi.transpose() * storey_location();
            } else if v == "fullD" {
                dm.def = minv_g.clone();
            } else if let Some(g) = v.strip_prefix("gamma=") {
                w.gamma_g = g.parse().unwrap();
            }
        }
        let g = compute_gains(&dm, &layout, &mask, &w, h).unwrap();
        let (np, nc) = (truth.order(), dm.order());
        // z = [x_p; x̂; f_prev]: x_p' = Φp x_p + Γp f,  y = Cp x_p + Dp f_prev,
        // x̂' = Φ x̂ + Γy y + Γf f_prev,  f = −K_f K x̂'.
        let kk = &kf * &g.k; // 20 × nc
        let nz = np + nc + N;
        let mut t = DMatrix::zeros(nz, nz);
        // x̂' rows.
        let xh_x = &g.gamma_y * &cp;
        let xh_xh = g.phi_d.clone();
        let xh_f = &g.gamma_y * &dp + &g.gamma_f;
        t.view_mut((np, 0), (nc, np)).copy_from(&xh_x);
        t.view_mut((np, np), (nc, nc)).copy_from(&xh_xh);
        t.view_mut((np, np + nc), (nc, N)).copy_from(&xh_f);
        // f rows: f = −kk x̂'.
        let f_x = -(&kk * &xh_x);
        let f_xh = -(&kk * &xh_xh);
        let f_f = -(&kk * &xh_f);
        t.view_mut((np + nc, 0), (N, np)).copy_from(&f_x);
        t.view_mut((np + nc, np), (N, nc)).copy_from(&f_xh);
        t.view_mut((np + nc, np + nc), (N, N)).copy_from(&f_f);
        // x_p' = Φp x_p + Γp f (the new f).
        let px = &phip + &gamp * &f_x;
        t.view_mut((0, 0), (np, np)).copy_from(&px);
        t.view_mut((0, np), (np, nc)).copy_from(&(&gamp * &f_xh));
        t.view_mut((0, np + nc), (np, N)).copy_from(&(&gamp * &f_f));
        let ev = t.complex_eigenvalues();
        let (mut rho, mut arg) = (0.0f64, 0.0f64);
        for z in ev.iter() {
            if z.norm() > rho {
                rho = z.norm();
                arg = z.im.atan2(z.re);
            }
        }
        let loop_gain = f_f.norm();
        let hf = ev
            .iter()
            .filter(|z| z.im.atan2(z.re).abs() / (2.0 * std::f64::consts::PI * h) > 2.6)
            .map(|z| z.norm())
            .fold(0.0, f64::max);
        println!(
            "{:>7} {variant:>12} modes {r:2}: spectral radius {rho:.5} at {:.2} Hz, above 2.6 Hz {hf:.5}, ‖K_f K (Γ_y D_p + Γ_f)‖ {loop_gain:.3}",
            a[1],
            arg.abs() / (2.0 * std::f64::consts::PI * h)
        );
    }
}
