//! The response of the intact elastic structure to measured device forces, to be removed from
//! the measured floor accelerations before they are identified.
//!
//! **Why.** Devices between the floors (MR dampers, actuators) act on the structure with
//! forces that, in ambient motion, are nearly a linear function of its state: the identified
//! poles are then those of the structure *with* the devices, which change with the devices'
//! state (pre-yield stiff, yielding in strong motion), not with damage. Fitting the forces as
//! free ARX inputs ([`crate::Config::forces`]) does not separate them either: their regressors
//! are collinear with the AR part. Here the forces' input path is fixed by a model of the
//! intact structure instead of fitted. The structure being linear while it is intact, its
//! response is the sum of the ground-driven response and the force-driven one; subtracting
//! the model's force-driven absolute accelerations from the measured ones leaves the response
//! to the ground acceleration alone, which the ARX model with `ẍ_g` as its only input
//! identifies as the bare structure's.
//!
//! **Model** (modal form of `M ẍ + C ẋ + K x = G f`, mass-normalised modes φ_r, modal damping):
//!
//! ```text
//! q̈_r + 2ζ_r ω_r q̇_r + ω_r² q_r = g_rᵀ f(t),        g_rᵀ = φ_rᵀ G   (r = 1 … R)
//! a_F = Σ_r φ_r (−ω_r² q_r − 2ζ_r ω_r q̇_r) + D f,     D = M⁻¹ G (the force feedthrough)
//! ```
//!
//! `a_F` is the force-driven part of the absolute floor accelerations at the measured floors
//! (with all R modes of the floor model, `Σ_r φ_r g_rᵀ = M⁻¹G` and the two terms are `Φ q̈`).
//!
//! **Discretisation.** The forces are samples of a continuous signal; between two samples they
//! are taken linear (first-order hold), and each mode is discretised exactly for that input:
//! with `A_r = [[0, 1], [−ω_r², −2ζ_rω_r]]`, `b = [0, 1]ᵀ`, `p = g_rᵀ f`,
//!
//! ```text
//! x_{k+1} = Φ x_k + Γ₁ p_k + Γ₂ (p_{k+1} − p_k),
//! exp([[A_r h, b h, 0], [0, 0, 1], [0, 0, 0]]) = [[Φ, Γ₁, Γ₂], [0, 1, 1], [0, 0, 1]]
//! ```
//!
//! (Franklin, Powell & Workman, *Digital Control of Dynamic Systems*, 3rd ed., §6.3.2, the
//! triangle hold.) The structure starts at rest with the first sample's forces.

use nalgebra::Matrix4;

/// The intact structure's modal model as seen from its device forces (module docs).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ForceModel {
    /// Circular frequencies ω_r \[rad/s\].
    pub omega: Vec<f64>,
    /// Modal damping ratios ζ_r.
    pub zeta: Vec<f64>,
    /// Mass-normalised mode shapes at the floors, `phi[floor][r]`.
    pub phi: Vec<Vec<f64>>,
    /// Modal input rows g_rᵀ = φ_rᵀ G, `input[r][j]` for force j.
    pub input: Vec<Vec<f64>>,
    /// Force feedthrough D = M⁻¹ G at the floors, `feedthrough[floor][j]` \[1/kg\].
    pub feedthrough: Vec<Vec<f64>>,
}

impl ForceModel {
    /// Number of force inputs.
    pub fn forces(&self) -> usize {
        self.input.first().map_or(0, Vec::len)
    }

    /// Number of floors the model describes.
    pub fn floors(&self) -> usize {
        self.phi.len()
    }

    fn validate(&self) -> Result<(), String> {
        let r = self.omega.len();
        let nf = self.forces();
        let bad = |what: &str| Err(format!("device response model: {what}"));
        if r == 0 || nf == 0 || self.floors() == 0 {
            return bad("needs at least one mode, one force and one floor");
        }
        if self.zeta.len() != r || self.input.len() != r {
            return bad("omega, zeta and input must have one entry per mode");
        }
        if self.phi.iter().any(|row| row.len() != r) {
            return bad("every row of phi must have one entry per mode");
        }
        if self.input.iter().any(|row| row.len() != nf) {
            return bad("every row of input must have one entry per force");
        }
        if self.feedthrough.len() != self.floors()
            || self.feedthrough.iter().any(|row| row.len() != nf)
        {
            return bad("feedthrough must be floors x forces");
        }
        let finite = |v: &[f64]| v.iter().all(|x| x.is_finite());
        if !(self.omega.iter().all(|&w| w.is_finite() && w > 0.0)
            && self.zeta.iter().all(|&z| z.is_finite() && z >= 0.0)
            && self.phi.iter().all(|v| finite(v))
            && self.input.iter().all(|v| finite(v))
            && self.feedthrough.iter().all(|v| finite(v)))
        {
            return bad(
                "frequencies must be finite and > 0, damping ratios >= 0, every entry finite",
            );
        }
        Ok(())
    }
}

/// One mode's triangle-hold recursion.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
struct ModeStep {
    phi: [[f64; 2]; 2],
    g1: [f64; 2],
    g2: [f64; 2],
}

impl ModeStep {
    fn new(omega: f64, zeta: f64, h: f64) -> Self {
        let mut a = Matrix4::zeros();
        a[(0, 1)] = h;
        a[(1, 0)] = -omega * omega * h;
        a[(1, 1)] = -2.0 * zeta * omega * h;
        a[(1, 2)] = h;
        a[(2, 3)] = 1.0;
        let e = a.exp();
        Self {
            phi: [[e[(0, 0)], e[(0, 1)]], [e[(1, 0)], e[(1, 1)]]],
            g1: [e[(0, 2)], e[(1, 2)]],
            g2: [e[(0, 3)], e[(1, 3)]],
        }
    }
}

/// The running force-driven response at the measured floors (module docs).
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct DeviceResponse {
    steps: Vec<ModeStep>,
    omega: Vec<f64>,
    zeta: Vec<f64>,
    /// g_rᵀ, R rows of one entry per force.
    input: Vec<Vec<f64>>,
    /// φ_r at the measured floors, one row of R per output.
    phi_out: Vec<Vec<f64>>,
    /// D at the measured floors, one row per output.
    d_out: Vec<Vec<f64>>,
    /// Modal states (q_r, q̇_r).
    x: Vec<[f64; 2]>,
    /// The modal forces p_r of this and of the previous sample.
    p: Vec<f64>,
    p_prev: Vec<f64>,
    /// The forces of this sample (missing ones 0).
    f: Vec<f64>,
    /// Modal accelerations q̈_r of this sample.
    qdd: Vec<f64>,
    /// Samples pushed so far.
    samples: u64,
    /// The response of the last sample.
    a: Vec<f64>,
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

impl DeviceResponse {
    /// The response of `model` at the floors `outputs` (0-based rows of the model), for
    /// force samples `h` seconds apart.
    pub fn new(model: &ForceModel, outputs: &[usize], h: f64) -> Result<Self, String> {
        model.validate()?;
        if !(h.is_finite() && h > 0.0) {
            return Err(format!(
                "device response: sample period {h} s must be finite and > 0"
            ));
        }
        if let Some(&i) = outputs.iter().find(|&&i| i >= model.floors()) {
            return Err(format!(
                "device response: floor {} is outside the model's {} floors",
                i + 1,
                model.floors()
            ));
        }
        let r = model.omega.len();
        let steps = (0..r)
            .map(|k| ModeStep::new(model.omega[k], model.zeta[k], h))
            .collect();
        Ok(Self {
            steps,
            omega: model.omega.clone(),
            zeta: model.zeta.clone(),
            input: model.input.clone(),
            phi_out: outputs.iter().map(|&i| model.phi[i].clone()).collect(),
            d_out: outputs
                .iter()
                .map(|&i| model.feedthrough[i].clone())
                .collect(),
            x: vec![[0.0; 2]; r],
            p: vec![0.0; r],
            p_prev: vec![0.0; r],
            f: vec![0.0; model.forces()],
            qdd: vec![0.0; r],
            samples: 0,
            a: vec![0.0; outputs.len()],
        })
    }

    /// Number of force inputs.
    pub fn forces(&self) -> usize {
        self.f.len()
    }

    /// One sample of the forces `f` (one per model force; missing ones count as 0, extra
    /// ones are ignored): advance the modes from the previous sample (the first sample
    /// starts the structure at rest) and return the force-driven absolute accelerations at
    /// the measured floors.
    pub fn push(&mut self, f: &[f64]) -> &[f64] {
        for (j, v) in self.f.iter_mut().enumerate() {
            *v = f.get(j).copied().unwrap_or(0.0);
        }
        std::mem::swap(&mut self.p, &mut self.p_prev);
        for (p, g) in self.p.iter_mut().zip(&self.input) {
            *p = dot(g, &self.f);
        }
        if self.samples > 0 {
            for (k, s) in self.steps.iter().enumerate() {
                let (x, p0, dp) = (self.x[k], self.p_prev[k], self.p[k] - self.p_prev[k]);
                self.x[k] = [
                    s.phi[0][0] * x[0] + s.phi[0][1] * x[1] + s.g1[0] * p0 + s.g2[0] * dp,
                    s.phi[1][0] * x[0] + s.phi[1][1] * x[1] + s.g1[1] * p0 + s.g2[1] * dp,
                ];
            }
        }
        self.samples += 1;
        for (k, q) in self.qdd.iter_mut().enumerate() {
            let (w, z, x) = (self.omega[k], self.zeta[k], self.x[k]);
            *q = -w * w * x[0] - 2.0 * z * w * x[1];
        }
        for (i, a) in self.a.iter_mut().enumerate() {
            *a = dot(&self.phi_out[i], &self.qdd) + dot(&self.d_out[i], &self.f);
        }
        &self.a
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    /// A 2-storey shear frame (masses m1, m2, storey stiffnesses k1, k2, stiffness-
    /// proportional damping) with a device force in each storey, in the frame's convention
    /// (storey j's force acts −f_j on floor j and +f_j on floor j − 1).
    struct Shear2 {
        m: [f64; 2],
        k: [[f64; 2]; 2],
        c: [[f64; 2]; 2],
    }

    fn shear2() -> Shear2 {
        let (m1, m2, k1, k2, beta) = (2.0, 1.0, 400.0, 250.0, 0.004);
        let k = [[k1 + k2, -k2], [-k2, k2]];
        Shear2 {
            m: [m1, m2],
            k,
            c: k.map(|row| row.map(|x| beta * x)),
        }
    }

    /// G: the floors' loads of the storey forces.
    const G: [[f64; 2]; 2] = [[-1.0, 1.0], [0.0, -1.0]];

    /// The modal model of the frame: the eigenproblem K φ = ω² M φ solved in closed form.
    fn modal(s: &Shear2) -> ForceModel {
        let sq = [s.m[0].sqrt(), s.m[1].sqrt()];
        // symmetric M^-1/2 K M^-1/2
        let a = [
            [s.k[0][0] / s.m[0], s.k[0][1] / (sq[0] * sq[1])],
            [s.k[1][0] / (sq[0] * sq[1]), s.k[1][1] / s.m[1]],
        ];
        let (tr, det) = (a[0][0] + a[1][1], a[0][0] * a[1][1] - a[0][1] * a[1][0]);
        let disc = (tr * tr / 4.0 - det).sqrt();
        let lam = [tr / 2.0 - disc, tr / 2.0 + disc];
        let mut phi = vec![vec![0.0; 2]; 2];
        let (mut omega, mut zeta) = (vec![], vec![]);
        for (r, &l) in lam.iter().enumerate() {
            // eigenvector of a: (a01, l − a00), normalised, then M^-1/2
            let v = [a[0][1], l - a[0][0]];
            let n = (v[0] * v[0] + v[1] * v[1]).sqrt();
            phi[0][r] = v[0] / n / sq[0];
            phi[1][r] = v[1] / n / sq[1];
            let w = l.sqrt();
            omega.push(w);
            zeta.push(0.004 * w / 2.0);
        }
        let input = (0..2)
            .map(|r| {
                (0..2)
                    .map(|j| phi[0][r] * G[0][j] + phi[1][r] * G[1][j])
                    .collect()
            })
            .collect();
        let feedthrough = (0..2)
            .map(|i| (0..2).map(|j| G[i][j] / s.m[i]).collect())
            .collect();
        ForceModel {
            omega,
            zeta,
            phi,
            input,
            feedthrough,
        }
    }

    /// Forces of the test: smooth, with a kink at every sample (so the hold matters).
    fn forces(t: f64) -> [f64; 2] {
        [
            30.0 * (2.0 * PI * 1.3 * t).sin() + 10.0 * (2.0 * PI * 7.0 * t).cos(),
            -20.0 * (2.0 * PI * 0.4 * t).cos() + 5.0 * t,
        ]
    }

    /// Against an independent integration of the physical (not modal) equations, RK4 at a
    /// hundredth of the sample period with the forces linear between samples: the modal
    /// triangle hold is exact for that input, so the two agree to the RK4 error.
    #[test]
    fn the_response_matches_an_independent_integration_of_the_frame() {
        let s = shear2();
        let model = modal(&s);
        let h = 0.005;
        let mut resp = DeviceResponse::new(&model, &[0, 1], h).unwrap();
        let sub = 100;
        let dt = h / sub as f64;
        let accel = |x: &[f64; 4], f: [f64; 2]| -> [f64; 2] {
            std::array::from_fn(|i| {
                let load = G[i][0] * f[0] + G[i][1] * f[1];
                let el = (0..2)
                    .map(|j| s.k[i][j] * x[j] + s.c[i][j] * x[2 + j])
                    .sum::<f64>();
                (load - el) / s.m[i]
            })
        };
        let mut x = [0.0; 4];
        let mut worst: f64 = 0.0;
        let mut scale: f64 = 0.0;
        let n = 4000;
        for k in 0..=n {
            let t = k as f64 * h;
            let a_model = resp.push(&forces(t)).to_vec();
            let a_ref = accel(&x, forces(t));
            for i in 0..2 {
                worst = worst.max((a_model[i] - a_ref[i]).abs());
                scale = scale.max(a_ref[i].abs());
            }
            // advance the reference to t + h with the forces linear over the sample
            let (f0, f1) = (forces(t), forces(t + h));
            let f_at = |tau: f64| -> [f64; 2] {
                std::array::from_fn(|j| f0[j] + (f1[j] - f0[j]) * tau / h)
            };
            for m in 0..sub {
                let tau = m as f64 * dt;
                let d = |x: &[f64; 4], tau: f64| {
                    let a = accel(x, f_at(tau));
                    [x[2], x[3], a[0], a[1]]
                };
                let add = |x: &[f64; 4], d: &[f64; 4], c: f64| -> [f64; 4] {
                    std::array::from_fn(|i| x[i] + c * d[i])
                };
                let k1 = d(&x, tau);
                let k2 = d(&add(&x, &k1, dt / 2.0), tau + dt / 2.0);
                let k3 = d(&add(&x, &k2, dt / 2.0), tau + dt / 2.0);
                let k4 = d(&add(&x, &k3, dt), tau + dt);
                x = std::array::from_fn(|i| {
                    x[i] + dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])
                });
            }
        }
        assert!(scale > 10.0, "the test must excite the frame: peak {scale}");
        assert!(
            worst < 1e-9 * scale,
            "modal triangle hold vs RK4: worst {worst:e} against a peak of {scale}"
        );
    }

    #[test]
    fn bad_models_and_periods_are_refused() {
        let model = modal(&shear2());
        assert!(DeviceResponse::new(&model, &[2], 0.005).is_err());
        assert!(DeviceResponse::new(&model, &[0], 0.0).is_err());
        assert!(DeviceResponse::new(&model, &[0], f64::NAN).is_err());
        let mut m = model.clone();
        m.omega[0] = -1.0;
        assert!(DeviceResponse::new(&m, &[0], 0.005).is_err());
        let mut m = model.clone();
        m.input[1].pop();
        assert!(DeviceResponse::new(&m, &[0], 0.005).is_err());
        let mut m = model;
        m.feedthrough[0][0] = f64::INFINITY;
        assert!(DeviceResponse::new(&m, &[0], 0.005).is_err());
    }
}

#[cfg(test)]
mod identification {
    use super::*;
    use crate::test_frame::{shear2_hz, ShearWithDevice};
    use crate::{Config, Identifier};
    use rng::{NormalPairs, SplitMix64};
    use std::f64::consts::PI;

    /// A 2-storey shear frame (unit masses, storey stiffness k, stiffness-proportional
    /// damping) with a linear spring device k_d = 0.6 k in storey 1 whose force is exactly
    /// `k_d d₁`, a fixed linear function of the state (an MR damper in its pre-yield range):
    /// with the force as a fitted ARX input the poles are not the bare frame's (the force
    /// regressors are collinear with the AR part), with the intact frame's response to the
    /// measured force removed they are, within 2 %.
    #[test]
    fn a_state_proportional_device_is_removed_where_fitting_its_force_fails() {
        let k = (2.0 * PI * 0.6_f64).powi(2);
        let kd = 0.6 * k;
        let beta = 2.0 * 0.01 / (2.0 * PI * 0.37);
        let bare = shear2_hz(k, k);
        let stiff = shear2_hz(k + kd, k);
        // the intact (bare) frame's modal model, unit masses: K = k [[2, -1], [-1, 1]]
        let lam = [(3.0 - 5f64.sqrt()) / 2.0, (3.0 + 5f64.sqrt()) / 2.0];
        let mut phi = vec![vec![0.0; 2]; 2];
        for (r, l) in lam.iter().enumerate() {
            let v = [1.0, 2.0 - l];
            let n = (v[0] * v[0] + v[1] * v[1]).sqrt();
            phi[0][r] = v[0] / n;
            phi[1][r] = v[1] / n;
        }
        let omega: Vec<f64> = lam.iter().map(|l| (l * k).sqrt()).collect();
        let model = ForceModel {
            zeta: omega.iter().map(|w| beta * w / 2.0).collect(),
            omega,
            // one force, storey 1: −f on floor 1
            input: (0..2).map(|r| vec![-phi[0][r]]).collect(),
            feedthrough: vec![vec![-1.0], vec![0.0]],
            phi,
        };
        let dt = 0.005;
        let mut removed = DeviceResponse::new(&model, &[0, 1], dt).unwrap();
        let cfg = Config {
            force_scale: 1.0,
            lambda: 0.999,
            ..Config::chosen(2, &bare)
        };
        let mut fitted = Identifier::new(cfg.clone().with_forces(1)).unwrap();
        let mut plain = Identifier::new(cfg).unwrap();
        let mut rng: NormalPairs<SplitMix64> = NormalPairs::new(5);
        let mut frame = ShearWithDevice::new(k, kd, beta, dt);
        let mut y_clean = [0.0; 2];
        for _ in 0..120_000 {
            let ag = rng.normal();
            let (y, f) = frame.step(ag, 0.0);
            let af = removed.push(&[f]);
            y_clean = [y[0] - af[0], y[1] - af[1]];
            plain.push(ag, &y_clean);
            fitted.push_forces(ag, &[f], &y);
        }
        assert!(y_clean.iter().all(|v| v.is_finite()));
        for j in 0..2 {
            let (fr, ff) = (plain.frequency(j), fitted.frequency(j));
            assert!(
                (fr / bare[j] - 1.0).abs() < 0.02,
                "mode {j}: response removed {fr} Hz, bare {} Hz",
                bare[j]
            );
            assert!(
                (ff / bare[j] - 1.0).abs() >= 0.02 || ff.is_nan(),
                "mode {j}: the fitted force already gives the bare frame ({ff} Hz; stiffened {} Hz): the test does not discriminate",
                stiff[j]
            );
        }
    }
}
