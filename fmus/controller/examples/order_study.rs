//! Design-order study: active LQG (ideal actuators) on the building crate through El Centro
//! 1.0, Gauss–Seidel-like exchange at h = T = 0.005 s, for design variants.
//! `cargo run --release -p controller --example order_study -- MODES VARIANT study|lower [SECONDS]`
//! (VARIANT as in `spillover`; env COSIM_RECORDS = the folder holding `elcentro_1940_ns.txt`
//! (required), FCAP = device capacity [N], TRACE = print every 2 s)

use building::{FloorResponse, Frame, Params, Settings, Simulator};
use controller::design::compute_gains;
use controller::design_model::{condensed, storey_location};
use controller::{
    Config, Controller, DesignModel, Inputs, Law, Weights, DEFAULT_SENSORS, LOWER_STOREYS_LAYOUT, N,
};
use nalgebra::DMatrix;
use std::path::PathBuf;
use std::sync::Arc;

const STUDY: [u32; N] = [2, 3, 0, 2, 0, 2, 1, 0, 3, 2, 1, 1, 2, 1, 1, 0, 1, 1, 1, 1];

fn main() {
    let a: Vec<String> = std::env::args().collect();
    let modes: usize = a[1].parse().unwrap();
    let variant = a[2].as_str();
    let layout = if a[3] == "study" {
        STUDY
    } else {
        LOWER_STOREYS_LAYOUT
    };
    let secs: f64 = a.get(4).map(|s| s.parse().unwrap()).unwrap_or(60.0);
    let h = 0.005;
    let Some(dir) = std::env::var_os("COSIM_RECORDS") else {
        eprintln!("error: set COSIM_RECORDS=DIR, the folder holding elcentro_1940_ns.txt");
        std::process::exit(2);
    };
    let path = PathBuf::from(dir).join("elcentro_1940_ns.txt");
    let rec = ground_motion::Record::read(&path, ground_motion::Units::Auto).unwrap_or_else(|e| {
        eprintln!("error: {e}");
        std::process::exit(2);
    });
    let mut ag = rec.resample(h, 1.0);
    ag.truncate(((secs / h) as usize + 1).min(ag.len()));
    let mut dm = DesignModel::new(&Params::default(), modes).unwrap();
    let (_, m, _, _) = condensed(&Params::default());
    let minv_g = DMatrix::from_fn(N, N, |r, c| storey_location()[(r, c)] / m[r]);
    let mut w = Weights::default();
    let mut dm_e = None;
    let mut dm_r = None;
    for v in variant.split('+') {
        if v == "fullDe" {
            let mut d = dm.clone();
            d.def = minv_g.clone();
            dm_e = Some(d);
        } else if v == "fullDr" {
            let mut d = dm.clone();
            d.def = minv_g.clone();
            dm_r = Some(d);
        } else if v == "keptD" {
            // The kept modes' feedthrough ΦΦᵀG only (before the fix).
            dm.def = &dm.phi * dm.phi.transpose() * storey_location();
        } else if v == "fullD" {
            dm.def = minv_g.clone();
        } else if let Some(g) = v.strip_prefix("gamma=") {
            w.gamma_g = g.parse().unwrap();
        } else if let Some(g) = v.strip_prefix("q=") {
            w.q_accel = g.parse().unwrap();
        }
    }
    let mut g = compute_gains(&dm, &layout, &DEFAULT_SENSORS, &w, h).unwrap();
    if let Some(d) = &dm_e {
        let ge = compute_gains(d, &layout, &DEFAULT_SENSORS, &w, h).unwrap();
        g.phi_d = ge.phi_d;
        g.gamma_y = ge.gamma_y;
        g.gamma_f = ge.gamma_f;
    }
    if let Some(d) = &dm_r {
        g.k = compute_gains(d, &layout, &DEFAULT_SENSORS, &w, h)
            .unwrap()
            .k;
    }
    let gains = Arc::new(g);
    let mut sim = Simulator::new(Frame::benchmark(Params::default()), Settings::default()).unwrap();
    sim.initialize_mut(ag[0], &[0.0; N]);
    let mut c = Controller::new(
        Config {
            law: Law::Active,
            f_capacity: std::env::var("FCAP")
                .map(|v| v.parse().unwrap())
                .unwrap_or(1e6),
            ..Config::default()
        },
        gains.clone(),
    )
    .unwrap();
    let (mut pa, mut pd, mut pf) = (0.0f64, 0.0f64, 0.0f64);
    for k in 0..ag.len() - 1 {
        let r = FloorResponse::of(&sim);
        if k % 400 == 0 && std::env::var("TRACE").is_ok() {
            let (im, am) =
                (0..N)
                    .map(|i| (i, r.a[i].abs()))
                    .fold((0, 0.0), |a, b| if b.1 > a.1 { b } else { a });
            let fm = c.outputs().f_act.iter().fold(0.0f64, |a, b| a.max(b.abs()));
            eprintln!(
                "t {:5.1} max|a| {am:7.3} at floor {}, max|f| {:.0} kN",
                k as f64 * h,
                im + 1,
                fm / 1e3
            );
        }
        for i in 0..N {
            pa = pa.max(r.a[i].abs());
            pd = pd.max(r.d[i].abs());
        }
        let f = c.outputs().f_act;
        for fi in f {
            pf = pf.max(fi.abs());
        }
        let inp = Inputs {
            a: r.a,
            ag: ag[k],
            f_meas: f,
            d: r.d,
            dv: r.dv,
        };
        c.sample_mut(&inp);
        sim.step_mut(ag[k + 1], &f).unwrap();
    }
    println!(
        "modes {modes:2} {variant:>20} {:>7}: peak accel {pa:7.3} m/s², peak drift {:.4} m, peak force {:.0} kN, abscissae {:.4} / {:.4}",
        a[3], pd, pf / 1e3, gains.checks.regulator_abscissa, gains.checks.estimator_abscissa
    );
}
