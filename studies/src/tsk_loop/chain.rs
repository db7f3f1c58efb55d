//! The candidate inputs of the loop-aware inverse model, its dataset, and the chain
//! inverse → damper as the controller runs it.
//!
//! **Time** (the controller's convention, [`controller::tsk`]): the sample is t_k, T = t_k + Δ
//! is the instant the LQG's desired force refers to; the voltage sent at t_k is held over
//! [t_k, T) and F(T) is the first force it influences (the coil filter, η = 100 s⁻¹, and the
//! Bouc–Wen state make F continuous). A measured signal named `s(T-L)`, L ≥ 1, is the
//! sample t_k − (L − 1)Δ. Row k of the dataset therefore pairs the target v(t_k) with
//!
//! | input | value in row k | in the controller |
//! |---|---|---|
//! | `Fd(T)` | F(t_{k+1}) \[kN\]: the force this voltage produces one period later | the LQG demand for T |
//! | `Fmr(T-1)`, `Fmr(T-2)` | F(t_k), F(t_{k−1}) | measured forces |
//! | `xd(T-1)`, `x(T-1)` | ẋ(t_k), x(t_k) | measured dv_i, d_i |
//! | `xdd(T-L)` | (ẋ(t_{k−L+1}) − ẋ(t_{k−L}))/Δ | backward difference of dv_i |
//!
//! nothing from after t_k except the target force.

use super::data::{DeviceRecord, DT};
use controller::tsk::{TskInv, TskMap, TskState};
use mr_damper::{Inputs, ModelKind, MrDamper, Params};
use tsk_fuzzy::fit::Dataset;
use tsk_fuzzy::model::{OutputSpec, TskModel};

/// Signals of a candidate.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Sig {
    X,
    V,
    A,
    /// The force one period after the sample (`Fd(T)`).
    Next,
    /// The measured force.
    F,
}

/// (name, unit, signal, lag L in periods; `Next` ignores L).
const CANDIDATES: [(&str, &str, Sig, usize); 11] = [
    ("x(T-1)", "m", Sig::X, 1),
    ("xd(T-1)", "m/s", Sig::V, 1),
    ("xdd(T-1)", "m/s2", Sig::A, 1),
    ("xdd(T-9)", "m/s2", Sig::A, 9),
    ("xdd(T-17)", "m/s2", Sig::A, 17),
    ("xdd(T-33)", "m/s2", Sig::A, 33),
    ("xdd(T-49)", "m/s2", Sig::A, 49),
    ("Fd(T)", "kN", Sig::Next, 0),
    ("Fmr(T-1)", "kN", Sig::F, 1),
    ("Fmr(T-2)", "kN", Sig::F, 2),
    ("Fmr(T-3)", "kN", Sig::F, 3),
];

/// Candidate names, in dataset column order.
pub fn candidate_names() -> Vec<String> {
    CANDIDATES.iter().map(|c| c.0.to_string()).collect()
}

/// First usable row (full history).
fn k0() -> usize {
    CANDIDATES.iter().map(|c| c.3).max().unwrap_or(1) - 1
}

/// The output of the model.
pub fn output_spec() -> OutputSpec {
    OutputSpec {
        name: "v(T)".into(),
        unit: "V".into(),
        clamp: Some([0.0, 10.0]),
    }
}

/// Rows of `r` as (features, target voltage), every `stride`-th usable row.
pub fn rows(r: &DeviceRecord, stride: usize) -> (Vec<Vec<f64>>, Vec<f64>) {
    let n = r.x.len();
    let mut cols = vec![Vec::new(); CANDIDATES.len()];
    let mut y = Vec::new();
    let mut k = k0();
    while k + 1 < n {
        for (c, &(_, _, sig, lag)) in cols.iter_mut().zip(&CANDIDATES) {
            let back = lag.saturating_sub(1);
            c.push(match sig {
                Sig::X => r.x[k - back],
                Sig::V => r.v[k - back],
                Sig::A => r.a[k - back],
                Sig::F => r.force[k - back] * 1e-3,
                Sig::Next => r.next.get(k).copied().unwrap_or(r.force[k + 1]) * 1e-3,
            });
        }
        y.push(r.volt[k]);
        k += stride.max(1);
    }
    (cols, y)
}

/// The dataset of several records (each with its stride).
pub fn dataset(parts: &[(&DeviceRecord, usize)]) -> Dataset {
    let mut cols = vec![Vec::new(); CANDIDATES.len()];
    let mut y = Vec::new();
    for (r, s) in parts {
        let (c, t) = rows(r, *s);
        for (a, b) in cols.iter_mut().zip(c) {
            a.extend(b);
        }
        y.extend(t);
    }
    Dataset {
        names: candidate_names(),
        units: CANDIDATES.iter().map(|c| c.1.to_string()).collect(),
        cols,
        y,
        output: output_spec(),
    }
}

/// The chain of the controller: per sample the [`TskState`] of `model` turns the record's
/// desired force, the chain's own force and the measured stroke into a voltage, which one
/// damper (rtol 1e-7) holds over the period along the recorded stroke. Returns
/// (Σ (F(t_{k+1}) − f_des,k)², Σ f_des,k²), the desired force being the LQG's for t_{k+1}.
pub fn chain_sums(model: &TskModel, r: &DeviceRecord) -> Result<(f64, f64), String> {
    let map = TskMap::new(model, DT, true, "inverse model")?;
    let inv = TskInv {
        inverse: map,
        forward: None,
    };
    let mut st = TskState::new(&inv);
    let mut d = MrDamper::new(ModelKind::ModifiedBoucWen, Params::default(), 1)
        .and_then(|d| d.with_tolerance(1e-7))
        .map_err(|e| format!("damper: {e}"))?;
    let (mut e2, mut d2) = (0.0, 0.0);
    let mut pending: Option<f64> = None;
    let mut last_v = 0.0;
    for k in 0..r.fd.len().min(r.x.len()) {
        let mut inp = Inputs {
            x: r.x[k],
            v: r.v[k],
            voltage: last_v,
        };
        let f = d.outputs(&inp).force;
        if let Some(fd) = pending {
            e2 += (f - fd) * (f - fd);
            d2 += fd * fd;
        }
        inp.voltage = st.sample_mut(&inv, r.fd[k], f, r.x[k], r.v[k], DT, 10.0);
        last_v = inp.voltage;
        d.step_mut(&inp, DT)
            .map_err(|e| format!("{}: damper step {k}: {e}", r.label))?;
        pending = Some(r.fd[k]);
    }
    Ok((e2, d2))
}

/// ‖F − f_des‖/‖f_des‖ of the chain over `recs` (pooled).
pub fn chain_tracking(model: &TskModel, recs: &[DeviceRecord]) -> Result<f64, String> {
    let (mut e2, mut d2) = (0.0, 0.0);
    for r in recs {
        let (a, b) = chain_sums(model, r)?;
        e2 += a;
        d2 += b;
    }
    Ok(if d2 > 0.0 { (e2 / d2).sqrt() } else { 0.0 })
}

/// ‖F − f_des‖/‖f_des‖ of the closed loop as recorded (the law that ran).
pub fn recorded_tracking(recs: &[DeviceRecord]) -> f64 {
    let (mut e2, mut d2) = (0.0, 0.0);
    for r in recs {
        for k in 0..r.fd.len().saturating_sub(1) {
            let e = r.force[k + 1] - r.fd[k];
            e2 += e * e;
            d2 += r.fd[k] * r.fd[k];
        }
    }
    if d2 > 0.0 {
        (e2 / d2).sqrt()
    } else {
        0.0
    }
}
