//! TSKInv (law 5): feature vector in the order the model file declares, against the model's
//! own evaluator, on hand-made inputs; errors for unusable files.

use controller::tsk::{parse_name, Signal, TskInv, TskMap, TskState};
use std::path::PathBuf;
use tsk_fuzzy::model::TskModel;

const DT: f64 = 0.005;

fn model_path() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../controller-fmu/resources/tskinv-inverse.json")
}

#[test]
fn names_parse() {
    assert_eq!(parse_name("xdd(T-64)").unwrap(), (Signal::Accel, 64));
    assert_eq!(parse_name("Fd(T)").unwrap(), (Signal::DesiredForce, 0));
    assert_eq!(parse_name("Fmr(T-1)").unwrap(), (Signal::Force, 1));
    assert_eq!(parse_name("xd(T-2)").unwrap(), (Signal::Velocity, 2));
    assert_eq!(parse_name("v(T)").unwrap(), (Signal::Voltage, 0));
    assert!(parse_name("y(T-1)").is_err());
    assert!(parse_name("xdd(T+1)").is_err());
    assert!(parse_name("xdd").is_err());
}

/// The shipped inverse model on a hand-made history: the voltage equals the model's own
/// evaluator at the features built here from the declared input names.
#[test]
fn inverse_model_features_follow_the_declared_order() {
    let model = TskModel::load(&model_path()).unwrap();
    let names: Vec<&str> = model.inputs.iter().map(|i| i.name.as_str()).collect();
    println!("inputs {names:?}, {} rules", model.rules.len());
    let map = TskMap::new(&model, DT, true, "inverse").unwrap();
    let tsk = TskInv {
        inverse: map,
        forward: None,
    };
    let mut st = TskState::new(&tsk);
    let n = 150;
    let (mut fd, mut f, mut d, mut dv) = (vec![], vec![], vec![], vec![]);
    let ev = model.evaluator();
    let mut checked = 0;
    for k in 0..n {
        let t = k as f64 * DT;
        fd.push(4e5 * (3.1 * t).sin() + 1e5);
        f.push(3e5 * (3.1 * t - 0.4).sin());
        d.push(0.01 * (3.1 * t).sin());
        dv.push(0.031 * (3.1 * t).cos() + 0.002 * (41.0 * t).sin());
        let v = st.sample_mut(&tsk, fd[k], f[k], d[k], dv[k], DT, 10.0);
        // Expected features, T = t_{k+1}: a measured signal at T − j is sample k + 1 − j.
        let acc = |s: usize| {
            if s == 0 {
                0.0
            } else {
                (dv[s] - dv[s - 1]) / DT
            }
        };
        let mut x = Vec::new();
        let mut full = true;
        for inp in &model.inputs {
            let (sig, rest) = inp.name.split_once('(').unwrap();
            let lag: usize = rest
                .trim_end_matches(')')
                .trim_start_matches('T')
                .trim_start_matches('-')
                .parse()
                .unwrap_or(0);
            let s = (k + 1).checked_sub(lag.max(1));
            full &= s.is_some();
            let s = s.unwrap_or(0);
            x.push(match sig {
                "xdd" => acc(s),
                "xd" => dv[s],
                "x" => d[s],
                "Fd" => {
                    assert_eq!(lag, 0);
                    fd[k] * 1e-3
                }
                "Fmr" | "F" => f[s] * 1e-3,
                other => panic!("unexpected input {other}"),
            });
        }
        if full {
            let want = ev.eval(&x).clamp(0.0, 10.0);
            assert_eq!(v, want, "sample {k}");
            checked += 1;
        }
        assert!((0.0..=10.0).contains(&v));
    }
    assert!(checked > 50, "{checked}");
}

#[test]
fn unusable_models_are_refused() {
    let mut model = TskModel::load(&model_path()).unwrap();
    // A lag of 0.005 s units at dt_control = 0.003 s is not a whole number of periods.
    assert!(TskMap::new(&model, 0.003, true, "m").is_err());
    // A voltage output is not a forward model.
    assert!(TskMap::new(&model, DT, false, "m").is_err());
    model.inputs[0].name = "q(T-1)".into();
    assert!(TskMap::new(&model, DT, true, "m").is_err());
    assert!(TskMap::load(&PathBuf::from("/nonexistent.json"), DT, true).is_err());
}

/// With a forward model, `Fmr(T-1)` is the forward model's force for the period ending at
/// the sample (predicted one sample earlier), not the measured force.
#[test]
fn forward_model_replaces_the_measured_force() {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../controller-fmu/resources");
    let inv = TskModel::load(&dir.join("tskinv-inverse.json")).unwrap();
    let fwd = TskModel::load(&dir.join("tskinv-forward.json")).unwrap();
    let tsk = TskInv {
        inverse: TskMap::new(&inv, DT, true, "inverse").unwrap(),
        forward: Some(TskMap::new(&fwd, DT, false, "forward").unwrap()),
    };
    let lag = |name: &str| -> usize {
        name.split_once('(')
            .unwrap()
            .1
            .trim_end_matches(')')
            .trim_start_matches('T')
            .trim_start_matches('-')
            .parse()
            .unwrap_or(0)
    };
    let (ei, ef) = (inv.evaluator(), fwd.evaluator());
    let mut st = TskState::new(&tsk);
    let (mut dv, mut fd, mut pred) = (vec![], vec![], vec![0.0f64]);
    let mut voltages = vec![];
    let mut checked = 0;
    for k in 0..120 {
        let t = k as f64 * DT;
        dv.push(0.05 * (2.3 * t).cos());
        fd.push(2e5 * (2.3 * t + 0.5).sin());
        // Measured force deliberately absurd: it must not reach the model.
        let v = st.sample_mut(&tsk, fd[k], 1e12, 0.0, dv[k], DT, 10.0);
        let acc = |s: usize| {
            if s == 0 {
                0.0
            } else {
                (dv[s] - dv[s - 1]) / DT
            }
        };
        let back = |j: usize| (k + 1).checked_sub(j.max(1));
        let mut full = true;
        let x: Vec<f64> = inv
            .inputs
            .iter()
            .map(|i| {
                let j = lag(&i.name);
                match i.name.split_once('(').unwrap().0 {
                    "xdd" => back(j).map(acc).unwrap_or_else(|| {
                        full = false;
                        0.0
                    }),
                    "xd" => back(j).map(|s| dv[s]).unwrap_or_else(|| {
                        full = false;
                        0.0
                    }),
                    "x" => 0.0,
                    "Fd" => fd[k] * 1e-3,
                    // Fmr(T-j): the forward prediction for the sample j - 1 periods back
                    "Fmr" => back(j).map(|s| pred[s] * 1e-3).unwrap_or_else(|| {
                        full = false;
                        0.0
                    }),
                    s => panic!("{s}"),
                }
            })
            .collect();
        // The forward prediction for T (used at the next sample), features from this history.
        let xf: Vec<f64> = fwd
            .inputs
            .iter()
            .map(|i| {
                let j = lag(&i.name);
                match i.name.split_once('(').unwrap().0 {
                    "xdd" => back(j).map(acc).unwrap_or(0.0),
                    "v" => v,
                    s => panic!("{s}"),
                }
            })
            .collect();
        full &= k >= 70;
        pred.push(ef.eval(&xf) * 1e3);
        if full {
            assert_eq!(v, ei.eval(&x).clamp(0.0, 10.0), "sample {k}");
            checked += 1;
        }
        voltages.push(v);
    }
    assert!(checked > 40);
    assert!(voltages.iter().all(|v| (0.0..=10.0).contains(v)));
}
