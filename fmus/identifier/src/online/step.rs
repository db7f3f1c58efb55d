//! One sample of [`Online`]: the sensor checks ([`crate::monitor`]), the update without the
//! excluded channels ([`crate::masked`]), the estimates, the damage alarm.
//!
//! A run of identical samples (stuck, or a plateau at the clip level) is recognised after
//! its first samples have been processed ([`crate::sensors`]). The states before the last
//! samples are kept ([`Snap`], [`crate::sensors::EXCLUDE_AFTER`] worth); when a channel
//! reports that its run began r samples ago, those samples are processed again from the
//! kept state without the channel. The outputs of those samples were already delivered;
//! the outputs from the current sample on are as if the channel had been excluded from the
//! start of its run.

use super::{Algorithm, Engine, Estimates, Online, Structure};
use crate::excite_kf::ParamNoise;
use crate::masked;
use crate::models::{BoucWenSdof, ShearLinear};
use crate::monitor::{Clean, Watch};
use crate::Model;
use ground_motion::Rng;
use nalgebra::DVector;

/// The state before a sample, and that sample.
#[derive(Clone, serde::Serialize, serde::Deserialize)]
pub(super) struct Snap {
    eng: Option<Engine>,
    est: Estimates,
    kf_gate: Option<ParamNoise>,
    rng: Rng,
    sumsq: Vec<f64>,
    count: f64,
    watch: Watch,
    t: f64,
    h: f64,
    clean: Clean,
}

/// Time `ag` must be healthy again before the Kalman filters' storeys are thawed \[s\]:
/// the states predicted with `ag` = 0 re-converge (measured: 2DOF, a 0.3 s gap).
pub const KF_AG_RECOVER: f64 = 2.0;

impl Online {
    /// Process the sample at `t` (see the module docs).
    pub fn step(
        &mut self,
        t: f64,
        h: f64,
        a_meas: &[f64],
        ag: f64,
        p: &[f64],
    ) -> Result<(), String> {
        let n = self.s.m.len();
        if self.eng.is_none() {
            self.dt = h;
            self.eng = Some(self.build(h));
        }
        if !self.s.algorithm.is_kalman() && (h - self.dt).abs() > 1e-9 * self.dt {
            return Err(format!("RLS needs a constant step: {h} after {}", self.dt));
        }
        let recover = 3.0 / (2.0 * std::f64::consts::PI * self.s.fc.max(1e-9));
        let mut clean = self.watch.inputs(t, h, a_meas, ag, p, recover);
        let redo = self.watch.redo();
        let back = redo
            .iter()
            .copied()
            .max()
            .unwrap_or(0)
            .min(self.snaps.len());
        if back > 0 {
            // process the last `back` samples again without the channels whose run began there
            let old: Vec<Snap> = self.snaps.drain(self.snaps.len() - back..).collect();
            for (j, snap) in old.into_iter().enumerate() {
                let age = back - j; // samples before the current one
                let Snap {
                    eng,
                    est,
                    kf_gate,
                    rng,
                    sumsq,
                    count,
                    mut watch,
                    t: tk,
                    h: hk,
                    clean: mut ck,
                } = snap;
                if j == 0 {
                    (self.eng, self.est, self.kf_gate, self.rng) = (eng, est, kf_gate, rng);
                    (self.sumsq, self.count) = (sumsq, count);
                }
                let chs: Vec<usize> = (0..=n).filter(|&c| redo[c] >= age).collect();
                watch.exclude(&mut ck, &chs, tk);
                self.watch = watch;
                self.push_snap(tk, hk, &ck);
                self.process(tk, hk, &ck)?;
            }
            clean = self.watch.inputs(t, h, a_meas, ag, p, recover);
        }
        if self.s.monitor.sensor_check {
            self.push_snap(t, h, &clean);
        }
        self.process(t, h, &clean)
    }

    /// Keep the state before the sample at `t` (at most [`crate::sensors::EXCLUDE_AFTER`]
    /// worth of samples).
    fn push_snap(&mut self, t: f64, h: f64, clean: &Clean) {
        let depth = (crate::sensors::EXCLUDE_AFTER / h.max(1e-12)).ceil() as usize + 2;
        while self.snaps.len() >= depth {
            self.snaps.pop_front();
        }
        self.snaps.push_back(Snap {
            eng: self.eng.clone(),
            est: self.est.clone(),
            kf_gate: self.kf_gate.clone(),
            rng: self.rng.clone(),
            sumsq: self.sumsq.clone(),
            count: self.count,
            watch: self.watch.clone(),
            t,
            h,
            clean: clean.clone(),
        });
    }

    /// The update with the checked inputs `clean`.
    fn process(&mut self, t: f64, h: f64, clean: &Clean) -> Result<(), String> {
        let n = self.s.m.len();
        let p = &clean.p;
        self.count += 1.0;
        let a: Vec<f64> = (0..n).map(|i| self.noisy(i, clean.a[i])).collect();
        let ag = self.noisy(n, clean.ag);
        let s = &self.s;
        let e = &mut self.est;
        let frozen: Vec<bool>;
        match self.eng.as_mut().expect("built") {
            Engine::E(_) | Engine::U(_) => {
                let mut u = vec![ag];
                u.extend_from_slice(&p[..n]);
                let (m_bw, m_lin) = (BoucWenSdof { m: s.m[0] }, ShearLinear { m: s.m.clone() });
                let bw = s.structure == Structure::BoucWen;
                let model: &dyn Model = if bw { &m_bw } else { &m_lin };
                let ny = model.ny();
                let y = DVector::from_column_slice(&a[..ny]);
                let rows: Vec<usize> = (0..ny).filter(|&i| clean.ok[i]).collect();
                let mut ok = clean.ok.clone();
                ok[n] = ok[n] && clean.ag_quiet > KF_AG_RECOVER;
                frozen = masked::kf_frozen(&ok, n);
                // ag unknown: its power enters the velocities as process noise
                let q_add = if clean.ok[n] {
                    0.0
                } else {
                    self.sumsq[n] / self.count.max(1.0) * h * h
                };
                let pidx: Vec<usize> = if bw {
                    if frozen[0] {
                        (3..8).collect()
                    } else {
                        vec![]
                    }
                } else {
                    (0..n)
                        .filter(|&i| frozen[i])
                        .flat_map(|i| [2 * n + i, 3 * n + i])
                        .collect()
                };
                if let Some(g) = self.kf_gate.as_mut() {
                    let (x, q, pm) = match self.eng.as_mut().expect("built") {
                        Engine::E(f) => (&f.x, &mut f.q, &mut f.p),
                        Engine::U(f) => (&f.x, &mut f.q, &mut f.p),
                        _ => unreachable!(),
                    };
                    let mut yh = vec![0.0; ny];
                    model.h(x.as_slice(), &u, &mut yh);
                    let innov2: f64 = rows.iter().map(|&r| (y[r] - yh[r]).powi(2)).sum();
                    let y2: f64 = rows.iter().map(|&r| y[r] * y[r]).sum();
                    g.apply(innov2, rows.len(), y2, x, q, pm);
                }
                let (x, pd) = match self.eng.as_mut().expect("built") {
                    Engine::E(f) => {
                        masked::kf_update(f, model, &y, &u, &rows, &pidx)?;
                        let x = f.x.as_slice().to_vec();
                        let pd: Vec<f64> = f.p.diagonal().iter().copied().collect();
                        masked::inflate_velocities(&mut f.q, ny, q_add);
                        f.predict(model, &u, t, h);
                        masked::inflate_velocities(&mut f.q, ny, -q_add);
                        (x, pd)
                    }
                    Engine::U(f) => {
                        masked::kf_update(f, model, &y, &u, &rows, &pidx)?;
                        let x = f.x.as_slice().to_vec();
                        let pd: Vec<f64> = f.p.diagonal().iter().copied().collect();
                        masked::inflate_velocities(&mut f.q, ny, q_add);
                        let r = f.predict(model, &u, t, h);
                        masked::inflate_velocities(&mut f.q, ny, -q_add);
                        r?;
                        (x, pd)
                    }
                    _ => unreachable!(),
                };
                let sd = |j: usize| pd[j].max(0.0).sqrt();
                if bw {
                    (e.x[0], e.v[0], e.c[0], e.k[0]) = (x[0], x[1], x[3], x[4]);
                    (e.sd_c[0], e.sd_k[0]) = (sd(3), sd(4));
                    e.bw = [x[5], x[6], x[7]];
                } else {
                    for i in 0..n {
                        (e.x[i], e.v[i]) = (x[2 * i], x[2 * i + 1]);
                        (e.k[i], e.c[i]) = (x[2 * n + i], x[3 * n + i]);
                        (e.sd_k[i], e.sd_c[i]) = (sd(2 * n + i), sd(3 * n + i));
                    }
                }
            }
            Engine::Sdof(reg, d) => {
                let use_it = clean.ok_settled.iter().all(|v| *v);
                frozen = vec![!use_it];
                if let Some((phi, y)) = reg.step(a[0], a[0] - ag, p[0]) {
                    if use_it {
                        let np = d.s.theta().len();
                        d.step(&phi.columns(0, np).into_owned(), &y)?;
                    } else {
                        masked::rls_idle(&mut d.s);
                    }
                }
                let th = d.s.theta();
                (e.c[0], e.k[0]) = (th[0], th[1]);
                if th.len() == 4 {
                    (e.bw[0], e.bw[1]) = (th[2], th[3]);
                }
                (e.lambda_c[0], e.lambda_k[0]) = (d.s.lambda(0), d.s.lambda(1));
                (e.sd_c[0], e.sd_k[0]) = (d.sd(0), d.sd(1));
            }
            Engine::Shear(reg, d) => {
                let ui = s.algorithm == Algorithm::AmffUi;
                let mut ar = vec![0.0; n];
                let mut lhs = vec![0.0; n];
                for i in 0..n {
                    let pk = if ui && s.unknown_floor == i + 1 {
                        0.0
                    } else {
                        p[i]
                    };
                    ar[i] = if ui && s.unknown_floor == 0 {
                        a[i]
                    } else {
                        a[i] - ag
                    };
                    lhs[i] = s.m[i] * a[i] - pk;
                }
                let (phi, y) = reg.step(&ar, &lhs);
                let mut ok = clean.ok_settled.clone();
                if ui && s.unknown_floor == 0 {
                    ok[n] = true; // the ground motion is not used
                }
                let (rows, fr) = masked::rls_rows(&ok, n, ui);
                frozen = fr;
                if rows.len() == n {
                    d.step(&phi, &y)?;
                } else if rows.is_empty() {
                    masked::rls_idle(&mut d.s);
                } else {
                    let before = d.s.clone();
                    let phi_r = phi.select_rows(rows.iter());
                    let y_r = DVector::from_iterator(rows.len(), rows.iter().map(|&r| y[r]));
                    d.step(&phi_r, &y_r)?;
                    let idx: Vec<usize> = (0..n)
                        .filter(|&i| frozen[i])
                        .flat_map(|i| [i, n + i])
                        .collect();
                    masked::rls_restore(&mut d.s, &before, &idx);
                }
                let th = d.s.theta();
                for i in 0..n {
                    (e.k[i], e.c[i]) = (th[i], th[n + i]);
                    (e.lambda_k[i], e.lambda_c[i]) = (d.s.lambda(i), d.s.lambda(n + i));
                    (e.sd_k[i], e.sd_c[i]) = (d.sd(i), d.sd(n + i));
                }
                e.u_hat = d.s.f_hat();
            }
        }
        let y2: f64 = (0..n).filter(|&i| clean.ok[i]).map(|i| a[i] * a[i]).sum();
        let (k, sd) = (self.est.k.clone(), self.est.sd_k.clone());
        self.watch.after(t, h, &k, &sd, frozen, y2);
        Ok(())
    }
}
