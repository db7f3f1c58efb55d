//! Closed loop in plain Rust (no FMI): the building crate, the mr-damper crate and the
//! controller, coupled like a Jacobi co-simulation master at h = T = 0.005 s (each reads the
//! others' outputs at t_k, then all step over [t_k, t_k + h)), on the first 10 s of
//! El Centro 1940 N-S (×1.0). The record is read from `../shared/data/ground-motions/`
//! relative to the repository root; the test fails if it is missing.

use building::response::storey_i_height;
use building::{FloorResponse, Frame, Params, Settings, Simulator};
use controller::design::default_gains;
use controller::tsk::{TskInv, TskMap};
use controller::{
    Config, Controller, Inputs, Law, Weights, DEFAULT_DT, DEFAULT_LAYOUT, DEFAULT_MODES,
    DEFAULT_SENSORS, N,
};
use mr_damper::{Inputs as DInputs, ModelKind, MrDamper};
use std::path::PathBuf;
use std::sync::Arc;

const SECONDS: f64 = 10.0;

fn record() -> Vec<f64> {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../../shared/data/ground-motions/elcentro_1940_ns.txt");
    let rec = ground_motion::Record::read(&path, ground_motion::Units::Auto)
        .unwrap_or_else(|e| panic!("El Centro record required at {}: {e}", path.display()));
    let mut ag = rec.resample(DEFAULT_DT, 1.0);
    ag.truncate((SECONDS / DEFAULT_DT) as usize + 1);
    ag
}

#[derive(Debug, Clone, Copy)]
struct Run {
    peak_drift: f64,
    peak_accel: f64,
    peak_force: f64,
}

/// `None`: uncontrolled (no devices).
fn run(law: Option<Law>, ag: &[f64]) -> Run {
    let mut sim = Simulator::new(Frame::benchmark(Params::default()), Settings::default()).unwrap();
    sim.initialize_mut(ag[0], &[0.0; N]);
    let gains = default_gains(
        DEFAULT_MODES,
        &DEFAULT_LAYOUT,
        &DEFAULT_SENSORS,
        &Weights::default(),
        DEFAULT_DT,
    )
    .unwrap();
    let tsk = law.filter(|&l| l == Law::TskInv).map(|_| {
        let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
            .join("../controller-fmu/resources/tskinv-inverse.json");
        Arc::new(TskInv {
            inverse: TskMap::load(&path, DEFAULT_DT, true).unwrap(),
            forward: None,
        })
    });
    let mut ctrl = law.map(|l| {
        Controller::new(
            Config {
                law: l,
                tsk: tsk.clone(),
                ..Config::default()
            },
            gains.clone(),
        )
        .unwrap()
    });
    let semi = law.is_some_and(|l| l != Law::Active);
    let mut dampers: Vec<Option<MrDamper>> = (0..N)
        .map(|i| {
            (semi && DEFAULT_LAYOUT[i] > 0).then(|| {
                MrDamper::new(
                    ModelKind::ModifiedBoucWen,
                    mr_damper::Params::default(),
                    DEFAULT_LAYOUT[i],
                )
                .unwrap()
            })
        })
        .collect();
    let h = DEFAULT_DT;
    let mut out = Run {
        peak_drift: 0.0,
        peak_accel: 0.0,
        peak_force: 0.0,
    };
    for k in 0..ag.len() - 1 {
        let r = FloorResponse::of(&sim);
        for i in 0..N {
            out.peak_drift = out.peak_drift.max(r.d[i].abs() / storey_i_height(i + 1));
            out.peak_accel = out.peak_accel.max(r.a[i].abs());
        }
        let held = ctrl.as_ref().map(|c| *c.outputs()).unwrap_or_default();
        let mut f = [0.0; N];
        for i in 0..N {
            if let Some(d) = &dampers[i] {
                let inp = DInputs {
                    x: r.d[i],
                    v: r.dv[i],
                    voltage: held.voltage[i],
                };
                f[i] = d.outputs(&inp).force;
            }
        }
        if law == Some(Law::Active) {
            f = held.f_act;
        }
        for fi in f {
            out.peak_force = out.peak_force.max(fi.abs());
        }
        if let Some(c) = ctrl.as_mut() {
            let inp = Inputs {
                a: r.a,
                ag: ag[k],
                f_meas: f,
                d: r.d,
                dv: r.dv,
            };
            c.advance_mut(k as f64 * h, h, &inp);
        }
        for (i, slot) in dampers.iter_mut().enumerate() {
            if let Some(d) = slot.as_mut() {
                let inp = DInputs {
                    x: r.d[i],
                    v: r.dv[i],
                    voltage: held.voltage[i],
                };
                d.step_mut(&inp, h).unwrap();
            }
        }
        sim.step_mut(ag[k + 1], &f).unwrap();
    }
    out
}

#[test]
fn passive_on_coc_and_active_reduce_peak_drift() {
    let ag = record();
    let unc = run(None, &ag);
    let mut table = vec![("uncontrolled", unc)];
    for (name, law) in [
        ("passive-off", Law::PassiveOff),
        ("passive-on", Law::PassiveOn),
        ("COC", Law::Coc),
        ("TSKInv", Law::TskInv),
        ("active LQG", Law::Active),
    ] {
        table.push((name, run(Some(law), &ag)));
    }
    println!("El Centro 1.0, first {SECONDS} s, h = T = {DEFAULT_DT} s");
    println!("| case | peak drift ratio | vs uncontrolled | peak accel [m/s²] | peak storey force [kN] |");
    for (name, r) in &table {
        println!(
            "| {name} | {:.4} % | {:.3} | {:.2} | {:.0} |",
            100.0 * r.peak_drift,
            r.peak_drift / unc.peak_drift,
            r.peak_accel,
            r.peak_force / 1e3
        );
    }
    let get = |n: &str| table.iter().find(|(m, _)| *m == n).unwrap().1.peak_drift;
    assert!(get("passive-on") < unc.peak_drift);
    assert!(get("COC") < unc.peak_drift);
    assert!(get("TSKInv") < unc.peak_drift);
    assert!(get("active LQG") < get("passive-off"));
}
