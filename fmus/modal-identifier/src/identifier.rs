//! The online identifier: prefilter + decimation ([`crate::filter`]), recursive ARX
//! ([`crate::rls`]) and the modal map ([`crate::modes`]) chained per simulation sample.

use crate::filter::Decimator;
use crate::modes::{companion, physical, poles_to_modes, track, Mode, ModeFilter};
use crate::rls::{History, Rls};

/// Settings of the identifier.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Config {
    /// Number of measured floors m.
    pub outputs: usize,
    /// Step of the incoming samples \[s\] (the simulation's 5 ms).
    pub dt_in: f64,
    /// Decimation ratio r: the identifier's step is Δt = r · dt_in.
    pub ratio: usize,
    /// Anti-alias low-pass cutoff \[Hz\].
    pub cutoff: f64,
    /// AR order p.
    pub order: usize,
    /// Forgetting factor λ per identifier step.
    pub lambda: f64,
    /// Initial covariance δ (P₀ = δ I, also the trace bound δ n).
    pub delta: f64,
    /// The physical-mode filter.
    pub filter: ModeFilter,
    /// Compute the modes every this many identifier steps.
    pub modes_every: usize,
    /// Baseline frequencies for mode tracking \[Hz\] (a reference identification of the
    /// intact structure; here the elastic design model's), ascending.
    pub baseline: Vec<f64>,
    /// Measured device-force input channels (0: none, the ground acceleration is the only
    /// input). Each is an ARX input like the ground's, with the same prefilter and
    /// decimation: `Σ_j Σ_{i=0..p} c_{j,i} F_{j,k−i}` in the model, so a device whose force
    /// is measured becomes a known input instead of a part of the identified dynamics.
    #[serde(default)]
    pub forces: usize,
    /// The force channels are divided by this before the prefilter \[N\] (a scale of the
    /// order of a floor's mass times 1 m/s², so that the regressor's entries are of the
    /// order of the accelerations' and the prior P₀ = δ I is no tighter on them).
    #[serde(default = "force_scale_default")]
    pub force_scale: f64,
}

fn force_scale_default() -> f64 {
    FORCE_SCALE
}

/// The default force scale \[N\]: 10⁶ N (the benchmark frame's floor masses are
/// 0.5–0.6·10⁶ kg).
pub const FORCE_SCALE: f64 = 1e6;

impl Config {
    /// The settings chosen by measurement (docs/monitoring.md): Δt = 100 ms (r = 20 from
    /// 5 ms), cutoff 2 Hz, order 2, λ = 0.99 (memory ≈ 10 s), modes every step.
    pub fn chosen(outputs: usize, baseline: &[f64]) -> Self {
        Self {
            outputs,
            dt_in: 0.005,
            ratio: 20,
            cutoff: 2.0,
            order: 2,
            lambda: 0.99,
            delta: 1e3,
            filter: ModeFilter {
                f_min: 0.05,
                f_max: 2.5,
                zeta_max: 0.25,
            },
            modes_every: 1,
            baseline: baseline.to_vec(),
            forces: 0,
            force_scale: FORCE_SCALE,
        }
    }

    /// The same settings with `forces` device-force input channels.
    pub fn with_forces(self, forces: usize) -> Self {
        Self { forces, ..self }
    }

    /// The identifier's step Δt \[s\].
    pub fn dt(&self) -> f64 {
        self.dt_in * self.ratio as f64
    }

    /// The memory of the exponential window, Δt / (1 − λ) \[s\].
    pub fn memory(&self) -> f64 {
        self.dt() / (1.0 - self.lambda).max(1e-12)
    }
}

/// The identifier's state.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct Identifier {
    /// Its settings.
    pub config: Config,
    dec: Decimator,
    hist: History,
    /// The recursive estimator.
    pub rls: Rls,
    /// The tracked modes of the last modal evaluation (one per baseline frequency).
    pub modes: Vec<Option<Mode>>,
    /// The inputs of a step with forces: filtered ground, filtered scaled forces.
    #[serde(default)]
    u: Vec<f64>,
    /// The scaled forces of a sample (reused buffer).
    #[serde(default)]
    fs: Vec<f64>,
}

impl Identifier {
    /// A fresh identifier.
    pub fn new(config: Config) -> Result<Self, String> {
        let m = config.outputs;
        let q = 1 + config.forces;
        if config.forces > 0 && !(config.force_scale.is_finite() && config.force_scale > 0.0) {
            return Err(format!(
                "force scale {} N must be finite and > 0",
                config.force_scale
            ));
        }
        Ok(Self {
            dec: Decimator::new(m, config.ratio, config.cutoff, config.dt_in)?
                .with_extra(config.forces),
            hist: History::with_inputs(m, config.order, q),
            rls: Rls::with_inputs(m, config.order, q, config.lambda, config.delta)?,
            modes: vec![None; config.baseline.len()],
            u: vec![0.0; if config.forces > 0 { q } else { 0 }],
            fs: vec![0.0; config.forces],
            config,
        })
    }

    /// A fresh identifier with the settings `config` but `outputs` floor channels, at the
    /// decimation phase of one that started with the first sample and has been pushed
    /// `samples` samples (its next step comes when that one's would): the restart of the
    /// bad-sensor check when a channel is excluded or readmitted ([`crate::guard`]).
    pub fn restarted_at(config: &Config, outputs: usize, samples: usize) -> Result<Self, String> {
        let mut id = Self::new(Config {
            outputs,
            ..config.clone()
        })?;
        id.dec.count = samples % config.ratio.max(1);
        Ok(id)
    }

    /// One incoming sample: measured ground acceleration `ag` and floor accelerations `y`.
    /// Returns true when an identifier step (RLS update) was made. With force channels
    /// configured their inputs are held at zero (see [`Self::push_forces`]).
    pub fn push(&mut self, ag: f64, y: &[f64]) -> bool {
        if self.config.forces > 0 {
            let zero = vec![0.0; self.config.forces];
            return self.push_forces(ag, &zero, y);
        }
        let Some(u) = self.dec.push(ag, y) else {
            return false;
        };
        self.rls.update(&self.hist, u, &self.dec.y);
        self.hist.push(u, &self.dec.y);
        self.after_update();
        true
    }

    /// One incoming sample with the measured device forces `f` (\[N\], one per configured
    /// force channel, in the frame's sign convention; missing channels count as 0, extra
    /// ones are ignored). Without force channels this is [`Self::push`].
    pub fn push_forces(&mut self, ag: f64, f: &[f64], y: &[f64]) -> bool {
        if self.config.forces == 0 {
            return self.push(ag, y);
        }
        let s = self.config.force_scale;
        for (i, v) in self.fs.iter_mut().enumerate() {
            *v = f.get(i).map_or(0.0, |x| x / s);
        }
        let Some(u) = self.dec.push_extra(ag, &self.fs, y) else {
            return false;
        };
        self.u[0] = u;
        self.u[1..].copy_from_slice(&self.dec.extra_u);
        self.rls.update_inputs(&self.hist, &self.u, &self.dec.y);
        self.hist.push_inputs(&self.u, &self.dec.y);
        self.after_update();
        true
    }

    fn after_update(&mut self) {
        if self.rls.updates.is_multiple_of(self.config.modes_every) {
            self.modes = self.evaluate_modes();
        }
    }

    /// The tracked physical modes of the current model.
    pub fn evaluate_modes(&self) -> Vec<Option<Mode>> {
        let ar: Vec<Vec<f64>> = (1..=self.config.order).map(|i| self.rls.ar(i)).collect();
        let all = poles_to_modes(companion(&ar, self.config.outputs), self.config.dt());
        let flt = &self.config.filter;
        track(&physical(&all, flt), &self.config.baseline, flt)
    }

    /// Frequency of the k-th physical mode (0-based) or NaN.
    pub fn frequency(&self, k: usize) -> f64 {
        self.modes
            .get(k)
            .copied()
            .flatten()
            .map_or(f64::NAN, |m| m.f)
    }

    /// Damping ratio of the k-th physical mode (0-based) or NaN.
    pub fn damping(&self, k: usize) -> f64 {
        self.modes
            .get(k)
            .copied()
            .flatten()
            .map_or(f64::NAN, |m| m.zeta)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_frame::{shear2_hz as shear2, ShearWithDevice};
    use rng::{NormalPairs, SplitMix64};
    use std::f64::consts::PI;

    /// A 2-storey shear frame (unit masses, storey stiffness k, 1 % stiffness-proportional
    /// damping at the first mode) with a spring device k_d = 0.6 k in storey 1, whose
    /// measured force F = k_d d₁ + w also carries an independent command part w (the
    /// semi-active device's): driven by white ground acceleration, RK4 at 5 ms. The ARX model
    /// with F as an input identifies the bare frame's poles; the one without identifies the
    /// frame stiffened by the device.
    #[test]
    fn the_device_force_as_input_gives_the_bare_frames_poles() {
        let k = (2.0 * PI * 0.6_f64).powi(2);
        let kd = 0.6 * k;
        let bare = shear2(k, k);
        let stiff = shear2(k + kd, k);
        let c = 2.0 * 0.01 / (2.0 * PI * bare[0]);
        let dt = 0.005;
        let mut rng: NormalPairs<SplitMix64> = NormalPairs::new(11);
        // the force channel in N-like units: scale 1 (the frame's masses are 1); a long
        // memory (100 s), so that the end estimate is an average over many periods
        let cfg = Config {
            force_scale: 1.0,
            lambda: 0.999,
            ..Config::chosen(2, &bare)
        };
        let mut plain = Identifier::new(cfg.clone()).unwrap();
        let mut with = Identifier::new(cfg.with_forces(1)).unwrap();
        let mut frame = ShearWithDevice::new(k, kd, c, dt);
        for _ in 0..120_000 {
            let ag = rng.normal();
            let w = 0.3 * k * 0.05 * rng.normal();
            let (y, f) = frame.step(ag, w);
            plain.push(ag, &y);
            with.push_forces(ag, &[f], &y);
        }
        assert_eq!(with.rls.n(), plain.rls.n() + 3);
        for j in 0..2 {
            let (fw, fp) = (with.frequency(j), plain.frequency(j));
            assert!(
                (fw / bare[j] - 1.0).abs() < 0.02,
                "mode {j}: with the force {fw} Hz, bare {} Hz",
                bare[j]
            );
            assert!(
                (fp / stiff[j] - 1.0).abs() < 0.02,
                "mode {j}: without the force {fp} Hz, stiffened {} Hz",
                stiff[j]
            );
            assert!(fp > 1.05 * bare[j]);
        }
    }

    /// Without force channels, `push_forces` is `push` bit for bit (whatever forces are
    /// passed), and a model with force channels fed zero forces has the plain model's poles.
    #[test]
    fn without_force_channels_the_forces_are_ignored() {
        let base = [0.26, 0.76, 1.31];
        let mut a = Identifier::new(Config::chosen(3, &base)).unwrap();
        let mut b = a.clone();
        let mut rng: NormalPairs<SplitMix64> = NormalPairs::new(4);
        for _ in 0..4000 {
            let y = [rng.normal(), rng.normal(), rng.normal()];
            let ag = rng.normal();
            assert_eq!(a.push(ag, &y), b.push_forces(ag, &[1e5, -3e5], &y));
        }
        assert_eq!(a.rls.theta, b.rls.theta);
        assert!(Identifier::new(Config {
            force_scale: 0.0,
            ..Config::chosen(3, &base).with_forces(2)
        })
        .is_err());
    }
}
