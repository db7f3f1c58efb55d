//! Damage tracking when the excitation fades: the thesis's update against the
//! excitation-aware one ([`crate::excite`]) on the chapter-5 2DOF and 3DOF damage cases,
//! scored by what a monitoring system must get right.
//!
//! # Scores ([`score`])
//! A *real drop* is a step of a true stiffness (a change of more than 1 % between two
//! samples); its segment lasts until the next step of the same stiffness or the end.
//! - tracking time: from the step to the first sample after which the estimate stays within
//!   10 % of the (possibly still ramping) truth to the end of the segment (`None`: never);
//! - worst error after tracking: the largest |relative error| of *every* stiffness estimate
//!   from the moment the last real drop is tracked to the end of the record;
//! - false drops: episodes in which a stiffness estimate falls more than 10 % below its
//!   truth, counted once it has first stayed within 10 % for 1 s (initial convergence is not
//!   monitoring) and outside the 3 s after each real step of that stiffness.

use super::rls::{plant, Driver, Est};
use super::Histories;
use crate::study::Sampled;

/// The damage cases with a known input (AMFF-RLS as in the thesis's studies).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Case {
    /// 2DOF, k₂ 10 → 5 at 5 s (El Centro × 0.5).
    TwoDof1,
    /// 2DOF, k₂ 10 → 9 at 5 s, ramp to 7 at 10 s, then 6; k₁ 12 → 10 at 10 s.
    TwoDof2,
    /// 3DOF, k₁ 5.16e5 → 2.16e5 and c₁ 125 → 40 at 5 s, harmonic roof load.
    ThreeDof,
}

impl Case {
    pub const ALL: [Case; 3] = [Case::TwoDof1, Case::TwoDof2, Case::ThreeDof];
    pub fn name(self) -> &'static str {
        match self {
            Case::TwoDof1 => "2DOF case 1",
            Case::TwoDof2 => "2DOF case 2",
            Case::ThreeDof => "3DOF",
        }
    }
    pub fn preset(self) -> i32 {
        match self {
            Case::TwoDof1 => 5,
            Case::TwoDof2 => 6,
            Case::ThreeDof => 7,
        }
    }
    pub fn dt(self) -> f64 {
        if self == Case::ThreeDof {
            0.001
        } else {
            0.01
        }
    }
    pub fn masses(self) -> Vec<f64> {
        match self {
            Case::ThreeDof => vec![98.3; 3],
            _ => vec![1.0; 2],
        }
    }
    /// Initial guess, P₀ and high-pass corner of the thesis's studies.
    pub fn start(self) -> (Vec<f64>, f64, f64) {
        match self {
            Case::ThreeDof => (vec![120.0, 120.0, 120.0, 20.0, 20.0, 20.0], 1e20, 0.5),
            _ => (vec![5.0, 5.0, 0.2, 0.2], 1e10, super::rls::FC),
        }
    }
    /// The simulated plant (El Centro record for the 2DOF cases).
    pub fn plant(self, record: Option<&std::path::Path>) -> Result<Sampled, String> {
        plant(self.preset(), self.dt(), record)
    }
}

/// AMFF-RLS (known input) on `case`: histories `k_i`, `c_i` and their standard deviations
/// `sd_k_i`, `sd_c_i` (truth of an sd: 0). `robust`: the excitation-aware update.
pub fn amff(
    s: &Sampled,
    case: Case,
    robust: bool,
    noise: f64,
    seed: u64,
) -> Result<Histories, String> {
    let v = robust.then_some(Variant::default());
    amff_with(s, case, v, noise, seed)
}

/// Variants of the excitation-aware update ([`amff_variant`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Variant {
    /// Bias compensation for the noise in the regressors ([`crate::bias`]), given the noise
    /// variance of every channel as the Kalman filters' measurement noise R is:
    /// `(noise · RMS)²`.
    pub compensated: bool,
    /// Corner of the regressors' filter relative to the case's ([`Case::start`]).
    pub corner: f64,
}

impl Default for Variant {
    fn default() -> Self {
        Self {
            compensated: false,
            corner: 1.0,
        }
    }
}

/// [`amff`] with the excitation-aware update in variant `v`.
pub fn amff_variant(
    s: &Sampled,
    case: Case,
    v: Variant,
    noise: f64,
    seed: u64,
) -> Result<Histories, String> {
    amff_with(s, case, Some(v), noise, seed)
}

fn amff_with(
    s: &Sampled,
    case: Case,
    robust: Option<Variant>,
    noise: f64,
    seed: u64,
) -> Result<Histories, String> {
    let m = case.masses();
    let nf = m.len();
    let (th0, p0, fc) = case.start();
    let fc = fc * robust.map_or(1.0, |v| v.corner);
    let data = super::rls::shear_data(s, &m, None, noise, seed, fc);
    let mut t_mem = vec![0.5; nf];
    t_mem.extend(vec![2.0; nf]);
    let mut d = Driver::new(Est::Amff, &th0, &vec![p0; 2 * nf], s.dt, &t_mem, None);
    if let Some(v) = robust {
        d = d.excitation_aware(s.dt);
        d = d.filter_transient(s.dt, fc);
        if v.compensated {
            let reg = crate::regress::ShearRegressor::new(m.clone(), s.dt, fc);
            let rms = crate::study::rms;
            let mut s2: Vec<f64> = s.a.iter().map(|c| (noise * rms(c)).powi(2)).collect();
            s2.push((noise * rms(&s.ag)).powi(2));
            d = d.bias_compensation(reg.noise_structure(true), s2, s.dt, fc);
        }
    }
    let mut names: Vec<String> = (1..=nf).map(|i| format!("k{i}")).collect();
    names.extend((1..=nf).map(|i| format!("c{i}")));
    names.extend((1..=nf).map(|i| format!("sd_k{i}")));
    names.extend((1..=nf).map(|i| format!("sd_c{i}")));
    let nref: Vec<&str> = names.iter().map(String::as_str).collect();
    let mut h = Histories::new(&nref);
    for k in 0..s.t.len() {
        d.step(&data.phi[k], &data.y[k])?;
        let mut e: Vec<f64> = d.s.theta().iter().copied().collect();
        e.extend((0..2 * nf).map(|i| d.sd(i)));
        let mut tr: Vec<f64> = (0..nf).map(|i| s.k[i][k]).collect();
        tr.extend((0..nf).map(|i| s.c[i][k]));
        tr.extend(vec![0.0; 2 * nf]);
        h.push(s.t[k], &e, &tr);
    }
    Ok(h)
}

/// Scores of one run (module docs).
#[derive(Debug, Clone, PartialEq)]
pub struct Score {
    /// Longest tracking time over the real drops (`None`: one was never tracked).
    pub track: Option<f64>,
    /// Worst |relative error| of any stiffness after the last drop is tracked (NaN if never).
    pub worst_after: f64,
    pub false_drops: usize,
}

/// Score the stiffness histories `k1…k_nk` of `h` (module docs).
pub fn score(h: &Histories, nk: usize) -> Score {
    let t = &h.t;
    let n = t.len();
    let mut track: Option<f64> = Some(0.0);
    let mut t_done: f64 = 0.0;
    let mut false_drops = 0;
    let mut idx = Vec::new();
    for j in 0..nk {
        let i = h.index(&format!("k{}", j + 1));
        idx.push(i);
        let (est, tr) = (&h.est[i], &h.truth[i]);
        let steps: Vec<usize> = (1..n)
            .filter(|&k| ((tr[k] - tr[k - 1]) / tr[k - 1]).abs() > 0.01)
            .collect();
        let bad = |k: usize| ((est[k] - tr[k]) / tr[k]).abs() > 0.10;
        for (q, &k0) in steps.iter().enumerate() {
            let k1 = steps.get(q + 1).copied().unwrap_or(n);
            match (k0..k1).rev().find(|&k| bad(k)) {
                Some(kb) if kb + 1 >= k1 => track = None,
                Some(kb) => {
                    let tt = t[kb + 1] - t[k0];
                    track = track.map(|x| x.max(tt));
                    t_done = t_done.max(t[kb + 1]);
                }
                None => t_done = t_done.max(t[k0]),
            }
        }
        let excluded = |k: usize| steps.iter().any(|&s| t[k] >= t[s] && t[k] < t[s] + 3.0);
        let mut converged = false;
        let mut since: Option<f64> = None;
        let mut low = false;
        for k in 0..n {
            let rel = (est[k] - tr[k]) / tr[k];
            since = if rel.abs() <= 0.10 {
                since.or(Some(t[k]))
            } else {
                None
            };
            if since.is_some_and(|s| t[k] - s >= 1.0) {
                converged = true;
            }
            let now_low = converged && rel < -0.10 && !excluded(k);
            if now_low && !low {
                false_drops += 1;
            }
            low = now_low;
        }
    }
    let worst_after = if track.is_some() {
        (0..n)
            .filter(|&k| t[k] >= t_done)
            .flat_map(|k| {
                idx.iter()
                    .map(move |&i| ((h.est[i][k] - h.truth[i][k]) / h.truth[i][k]).abs())
            })
            .fold(0.0, f64::max)
    } else {
        f64::NAN
    };
    Score {
        track,
        worst_after,
        false_drops,
    }
}

/// Fraction of the samples with `t ≥ t0` at which every stiffness error is within `z`
/// standard deviations (`sd_k_i` of [`amff`]): how often the confidence output is honest.
pub fn coverage(h: &Histories, nk: usize, t0: f64, z: f64) -> f64 {
    let (mut ok, mut all) = (0usize, 0usize);
    for k in 0..h.t.len() {
        if h.t[k] < t0 {
            continue;
        }
        all += 1;
        let inside = (1..=nk).all(|j| {
            let (i, s) = (h.index(&format!("k{j}")), h.index(&format!("sd_k{j}")));
            (h.est[i][k] - h.truth[i][k]).abs() <= z * h.est[s][k]
        });
        ok += usize::from(inside);
    }
    ok as f64 / all.max(1) as f64
}
