//! Training and held-out data of the loop-aware inverse model: per-device records at the
//! control period Δ = 0.005 s, from the open-loop excitation and from the closed loop of the
//! 20-storey benchmark (monolithic reference, primary LQG, MR dampers).
//!
//! **Closed loop.** The reference ([`crate::reference`]) runs a law (COC, MaxMin) with the
//! primary LQG; at every sample t_k we keep, per storey i with n_i devices, the stroke d_i,
//! the stroke velocity dv_i, the desired force f_des,i/n_i (the LQG's prediction for
//! t_k + Δ), the voltage sent and the device force f_i/n_i. The stroke is then **replayed**
//! through one damper (the `mr-damper` model, rtol 1e-7, inputs held over the period) with
//! a persistently exciting voltage: segments of U(0.1, 1.0) s that take either the law's own
//! voltage (the LQG demand's switching pattern, probability 1/2) or a random hold / ramp
//! over 0–10 V (levels 0 V and 10 V with probability 0.15 each). Replayed force and voltage
//! are consistent by construction; the stroke is that of the controlled building (its modal
//! content, its small strokes at the upper storeys, its velocity reversals) but does not
//! react to the replayed force — the inverse model needs the damper's answer to a voltage
//! along realistic motions, not the building's answer to the damper.
//!
//! **Stroke acceleration** is the backward difference (dv(t_k) − dv(t_{k−1}))/Δ, exactly as
//! the controller forms it ([`controller::tsk`]), in every record (open-loop too).

use crate::benchmark::{systems, Case};
use crate::reference::{run_observed, Settings};
use mr_damper::{Inputs, ModelKind, MrDamper, Params};
use nsga2::Rng;
use std::path::{Path, PathBuf};
use tsk_fuzzy::data::Excitation;

/// The control period the data are sampled at \[s\] (= the lag unit of the model).
pub const DT: f64 = 0.005;

/// One device's samples at [`DT`]: index k = sample t_k.
#[derive(Debug, Clone, Default)]
pub struct DeviceRecord {
    /// Where it comes from (e.g. `coc synthetic-1.0 storey 3`).
    pub label: String,
    /// Stroke x(t_k) \[m\].
    pub x: Vec<f64>,
    /// Stroke velocity ẋ(t_k) [m/s].
    pub v: Vec<f64>,
    /// Backward-difference stroke acceleration [m/s²].
    pub a: Vec<f64>,
    /// Voltage sent at t_k, held over [t_k, t_{k+1}) \[V\].
    pub volt: Vec<f64>,
    /// Device force at t_k \[N\].
    pub force: Vec<f64>,
    /// Desired force per device computed at t_k (for t_{k+1}) \[N\]; empty for open-loop data.
    pub fd: Vec<f64>,
    /// The force input `Fd(T)` of training row k \[N\]: empty = the force produced one
    /// period later, `force[k + 1]`; else the demand the voltage answers ([`demand_replay`]).
    pub next: Vec<f64>,
}

/// Backward differences of `v` at `dt` (0 at the first sample).
pub fn backward_accel(v: &[f64], dt: f64) -> Vec<f64> {
    (0..v.len())
        .map(|k| if k == 0 { 0.0 } else { (v[k] - v[k - 1]) / dt })
        .collect()
}

/// The damper force along the held samples (x, ẋ, voltage): F(t_k) before the step of k.
pub fn replay(x: &[f64], v: &[f64], volt: &[f64], dt: f64) -> Result<Vec<f64>, String> {
    let mut d = MrDamper::new(ModelKind::ModifiedBoucWen, Params::default(), 1)
        .and_then(|d| d.with_tolerance(1e-7))
        .map_err(|e| format!("damper: {e}"))?;
    let mut f = Vec::with_capacity(x.len());
    for k in 0..x.len() {
        let inp = Inputs {
            x: x[k],
            v: v[k],
            voltage: volt[k],
        };
        f.push(d.outputs(&inp).force);
        d.step_mut(&inp, dt)
            .map_err(|e| format!("damper step at t = {:.3} s: {e}", k as f64 * dt))?;
    }
    Ok(f)
}

/// The open-loop record of the existing training (narrow-band stroke, random voltage) with
/// the acceleration as the controller forms it.
pub fn open_loop(seed: u64, n: usize) -> DeviceRecord {
    let r = Excitation::Narrowband.training(seed, n, DT, None);
    DeviceRecord {
        label: format!("open loop, narrow-band seed {seed}"),
        a: backward_accel(&r.v, DT),
        x: r.x,
        v: r.v,
        volt: r.volt,
        force: r.force,
        fd: Vec::new(),
        next: Vec::new(),
    }
}

/// The closed-loop records of law `law` (controller code) on `case`: one per storey with
/// devices, as run (voltage and force of the closed loop).
pub fn closed_loop(
    law: i32,
    case: &Case,
    records: Option<&Path>,
) -> Result<Vec<DeviceRecord>, String> {
    let s = Settings::new(DT, DT, records.map(Path::to_path_buf), Path::new("."));
    let layout = s.layout;
    let storeys: Vec<usize> = (0..layout.len()).filter(|&i| layout[i] > 0).collect();
    let mut recs: Vec<DeviceRecord> = storeys
        .iter()
        .map(|&i| DeviceRecord {
            label: format!("law {law} {} storey {}", case.id, i + 1),
            ..DeviceRecord::default()
        })
        .collect();
    // observe: t_0 with the outputs of sample 0, then t_{j} with those of sample j − 1
    let mut first = true;
    run_observed(systems::Variant::Controlled(law), case, &s, &mut |p, c| {
        let o = c.map(|c| c.outputs());
        for (r, &i) in recs.iter_mut().zip(&storeys) {
            let n = f64::from(layout[i]);
            r.x.push(p.response.d[i]);
            r.v.push(p.response.dv[i]);
            r.force.push(p.forces[i] / n);
            if !first {
                if let Some(o) = o {
                    r.volt.push(o.voltage[i]);
                    r.fd.push(o.f_des[i] / n);
                }
            }
        }
        first = false;
    })?;
    for r in &mut recs {
        // the last plant sample has no command of its own
        let n = r.volt.len().min(r.x.len());
        r.x.truncate(n);
        r.v.truncate(n);
        r.force.truncate(n);
        r.fd.truncate(n);
        r.a = backward_accel(&r.v, DT);
    }
    Ok(recs)
}

/// The persistently exciting voltage over `law_volt`: segments of U(0.1, 1.0) s, half of
/// them the law's voltage, the others random holds or ramps over 0–10 V.
pub fn exciting_voltage(rng: &mut Rng, law_volt: &[f64], dt: f64) -> Vec<f64> {
    let level = |rng: &mut Rng| {
        let r = rng.uniform();
        if r < 0.15 {
            0.0
        } else if r < 0.30 {
            10.0
        } else {
            rng.range(0.0, 10.0)
        }
    };
    let n = law_volt.len();
    let mut out = Vec::with_capacity(n);
    let mut v0 = level(rng);
    while out.len() < n {
        let len = (rng.range(0.1, 1.0) / dt).round().max(1.0) as usize;
        let from_law = rng.uniform() < 0.5;
        let v1 = level(rng);
        let ramp = rng.uniform() < 0.4;
        for i in 0..len {
            let k = out.len();
            if k >= n {
                break;
            }
            let s = (i + 1) as f64 / len as f64;
            out.push(if from_law {
                law_volt[k]
            } else if ramp {
                v0 + (v1 - v0) * s
            } else {
                v1
            });
        }
        v0 = *out.last().unwrap_or(&v1);
    }
    out
}

/// `rec` replayed with [`exciting_voltage`] (seeded), its force recomputed.
pub fn excited(rec: &DeviceRecord, rng: &mut Rng) -> Result<DeviceRecord, String> {
    let volt = exciting_voltage(rng, &rec.volt, DT);
    let force = replay(&rec.x, &rec.v, &volt, DT)?;
    Ok(DeviceRecord {
        label: format!("{}, replayed with exciting voltage", rec.label),
        volt,
        force,
        ..rec.clone()
    })
}

/// The demand rows: one damper driven along the closed loop's stroke by the voltage whose
/// force one period later is nearest the recorded LQG demand f_des,k: from copies of the
/// damper's state stepped over the period with 0 V and with 10 V (forces F₀, F₁₀ at t_{k+1}),
/// v* = 10 V · clamp((f_des,k − F₀)/(F₁₀ − F₀), 0, 1) (the coil voltage after one period is
/// linear in v, the force nearly so). A demand the damper cannot reach one period later
/// (the wrong sign, beyond 10 V) gets the nearest end: the answer the controller needs and
/// the replay with feasible forces never shows. Its tracking is the bound of a perfect
/// one-period inverse (metric `heldout_one_period_ideal_tracking`); as training rows these
/// made the chosen model worse (docs/tsk.md), so they are not used for training.
pub fn demand_replay(rec: &DeviceRecord) -> Result<DeviceRecord, String> {
    let mut d = MrDamper::new(ModelKind::ModifiedBoucWen, Params::default(), 1)
        .and_then(|d| d.with_tolerance(1e-7))
        .map_err(|e| format!("damper: {e}"))?;
    let n = rec.fd.len().min(rec.x.len());
    let (mut volt, mut force) = (Vec::with_capacity(n), Vec::with_capacity(n));
    let mut last = 0.0;
    for k in 0..n {
        let inp = |voltage| Inputs {
            x: rec.x[k],
            v: rec.v[k],
            voltage,
        };
        force.push(d.outputs(&inp(last)).force);
        let next = Inputs {
            x: rec.x[(k + 1).min(n - 1)],
            v: rec.v[(k + 1).min(n - 1)],
            voltage: 0.0,
        };
        let ahead = |v: f64| -> Result<f64, String> {
            let mut c = d.clone();
            c.step_mut(&inp(v), DT)
                .map_err(|e| format!("damper: {e}"))?;
            Ok(c.outputs(&next).force)
        };
        let (f0, f10) = (ahead(0.0)?, ahead(10.0)?);
        let v = if (f10 - f0).abs() > 1.0 {
            10.0 * ((rec.fd[k] - f0) / (f10 - f0)).clamp(0.0, 1.0)
        } else {
            0.0
        };
        d.step_mut(&inp(v), DT)
            .map_err(|e| format!("{}: damper step {k}: {e}", rec.label))?;
        volt.push(v);
        last = v;
    }
    Ok(DeviceRecord {
        label: format!("{}, one-period demand replay", rec.label),
        x: rec.x[..n].to_vec(),
        v: rec.v[..n].to_vec(),
        a: rec.a[..n].to_vec(),
        volt,
        force,
        fd: rec.fd[..n].to_vec(),
        next: rec.fd[..n].to_vec(),
    })
}

/// The records folder, if any, else the synthetic motion.
pub fn cases(records: Option<&PathBuf>) -> (Vec<Case>, Case) {
    let syn = crate::benchmark::synthetic_cases();
    let held_out = syn[2].clone(); // synthetic-1.5
    match records {
        Some(_) => {
            let ten = crate::benchmark::ten_cases();
            let pick = |id: &str| ten.iter().find(|c| c.id == id).cloned();
            (
                ["elcentro-1.0", "hachinohe-1.0"]
                    .iter()
                    .filter_map(|id| pick(id))
                    .collect(),
                held_out,
            )
        }
        None => (vec![syn[1].clone()], held_out),
    }
}
