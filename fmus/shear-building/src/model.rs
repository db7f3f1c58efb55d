//! The shear building: equations of motion, one communication step, outputs.
//!
//! With x_i the displacement of floor i relative to the ground (x_0 = 0), d_i = x_i − x_{i−1},
//! s_i the storey shear of [`crate::config`] and F_i the device force in storey i (docs/interface-contract.md:
//! the structure receives −F_i on floor i and +F_i on floor i−1), the total force carried by
//! storey i is q_i = s_i + F_i and
//!
//! ```text
//! m_i ẍ_i = −m_i a_g + p_i − q_i + q_{i+1},      q_{N+1} = 0,
//! a_i = ẍ_i + a_g = (p_i − q_i + q_{i+1}) / m_i   (absolute acceleration),
//! base_shear = q_1 = Σ (p_i − m_i a_i)            (force into the foundation).
//! ```
//!
//! Energy (relative frame): with E_k = ½ Σ m_i v_i², W_in = ∫ Σ v_i (p_i − m_i a_g) dt,
//! W_damp = ∫ Σ c_i ḋ_i² dt, W_rest = ∫ Σ r_i ḋ_i dt, W_dev = ∫ Σ F_i ḋ_i dt, the balance
//! E_k + W_damp + W_rest + W_dev = W_in holds exactly (sum by parts of the storey forces);
//! the integrals are integrated as extra states so the balance measures the integrator.
//!
//! # Step
//! [`ShearBuilding::advance`] integrates from t to t + h with `a_g`, `f`, `p` held (zero-order
//! hold, the FMI co-simulation convention) and the harmonic load and damage schedule evaluated
//! at every stage time, by adaptive Dormand–Prince 5(4) ([`ode::Dp54`], [`SETTINGS`]) with relative
//! tolerance `rtol` (default 1e-9), split at every damage breakpoint. The sub-step never
//! exceeds 1/ω̄, ω̄² = max_i 2(k_i + k_{i+1})/m_i (a Gershgorin bound of M⁻¹K).

use crate::config::{scheduled, Config, ConfigError, DamageEvent, Law, Side, Target, MAX_STOREYS};
use ode::Dp54;

/// The step control of the building: the error scale is relative to each component's peak
/// with an absolute floor ([`ode::Scale::Peak`]), a sub-step within 1e-12 of the end is the
/// last, a cut last sub-step grows the larger of it and the proposal, a rejected one shrinks
/// by at most 10×, and a non-finite error estimate fails the step. The largest sub-step
/// (1/ω̄) is set per building.
pub const SETTINGS: ode::Settings = ode::Settings {
    min_shrink: 0.1,
    h_max: f64::INFINITY,
    stability_limit: f64::INFINITY,
    max_attempts: 50_000_000,
    end: ode::EndRule::Slack(1e-12),
    cut: ode::CutStep::GrowLarger,
    non_finite: ode::NonFinite::Fail,
};

/// Inputs held over a communication step.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Inputs {
    /// Ground acceleration [m/s²].
    pub ag: f64,
    /// Device force in storey i (index i − 1) \[N\].
    pub f: [f64; MAX_STOREYS],
    /// External load on floor i (index i − 1), positive along x \[N\].
    pub p: [f64; MAX_STOREYS],
}

impl Default for Inputs {
    fn default() -> Self {
        Self {
            ag: 0.0,
            f: [0.0; MAX_STOREYS],
            p: [0.0; MAX_STOREYS],
        }
    }
}

/// Outputs at a communication point; entries beyond `n` are 0.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Outputs {
    pub a: [f64; MAX_STOREYS],
    pub x: [f64; MAX_STOREYS],
    pub v: [f64; MAX_STOREYS],
    pub d: [f64; MAX_STOREYS],
    pub dv: [f64; MAX_STOREYS],
    /// Storey restoring force r_i (for [`Law::BoucWenForce`] it includes the damping).
    pub r: [f64; MAX_STOREYS],
    /// Current (scheduled) stiffness and damping of each storey.
    pub k: [f64; MAX_STOREYS],
    pub c: [f64; MAX_STOREYS],
    pub base_shear: f64,
    pub e_kin: f64,
    pub w_in: f64,
    pub w_damp: f64,
    pub w_rest: f64,
    pub w_dev: f64,
}

impl Default for Outputs {
    fn default() -> Self {
        let z = [0.0; MAX_STOREYS];
        Self {
            a: z,
            x: z,
            v: z,
            d: z,
            dv: z,
            r: z,
            k: z,
            c: z,
            base_shear: 0.0,
            e_kin: 0.0,
            w_in: 0.0,
            w_damp: 0.0,
            w_rest: 0.0,
            w_dev: 0.0,
        }
    }
}

/// Per-storey quantities evaluated by the right-hand side.
#[derive(Debug, Clone, Copy, Default)]
struct Eval {
    acc: [f64; MAX_STOREYS],
    r: [f64; MAX_STOREYS],
    q: [f64; MAX_STOREYS],
    k: [f64; MAX_STOREYS],
    c: [f64; MAX_STOREYS],
}

/// `(|z|^{n−1} z, |z|^n)`, exact for n = 1 and 2.
fn powers(z: f64, n: f64) -> (f64, f64) {
    if n == 2.0 {
        (z.abs() * z, z * z)
    } else if n == 1.0 {
        (z, z.abs())
    } else {
        let an = z.abs().powf(n);
        (if z == 0.0 { 0.0 } else { an / z.abs() * z }, an)
    }
}

/// An N-storey shear building and its state.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct ShearBuilding {
    cfg: Config,
    k_events: Vec<Vec<DamageEvent>>,
    c_events: Vec<Vec<DamageEvent>>,
    breakpoints: Vec<f64>,
    /// [x (n), v (n), w (n), W_in, W_damp, W_rest, W_dev]
    y: Vec<f64>,
    t: f64,
    dp: Dp54,
    /// Accepted and rejected sub-steps so far (diagnostics).
    stats: ode::Stats,
    atol: Vec<f64>,
    h_max: f64,
    /// Largest load level seen so far [N] (sets the absolute tolerances).
    f_char: f64,
    /// Smallest storey stiffness in the schedule [N/m].
    k_min: f64,
}

impl ShearBuilding {
    /// Build at rest at time `t0`.
    pub fn new(cfg: Config, t0: f64) -> Result<Self, ConfigError> {
        cfg.validate()?;
        let n = cfg.n();
        let sorted = cfg.sorted_damage();
        let pick = |i: usize, tg: Target| -> Vec<DamageEvent> {
            sorted
                .iter()
                .filter(|e| e.storey == i + 1 && e.target == tg)
                .copied()
                .collect()
        };
        let k_events = (0..n).map(|i| pick(i, Target::Stiffness)).collect();
        let c_events = (0..n).map(|i| pick(i, Target::Damping)).collect();
        let mut breakpoints: Vec<f64> = sorted.iter().flat_map(|e| [e.t0, e.t1]).collect();
        breakpoints.sort_by(f64::total_cmp);
        breakpoints.dedup();
        let mut kmax: f64 = 0.0;
        let mut k_min = f64::INFINITY;
        for e in &sorted {
            if e.target == Target::Stiffness {
                kmax = kmax.max(e.value);
                k_min = k_min.min(e.value);
            }
        }
        for s in &cfg.storeys {
            k_min = k_min.min(s.k);
        }
        let mut w2: f64 = 0.0;
        for i in 0..n {
            let ki = cfg.storeys[i].k.max(kmax);
            let kn = cfg.storeys.get(i + 1).map_or(0.0, |s| s.k.max(kmax));
            w2 = w2.max(2.0 * (ki + kn) / cfg.storeys[i].m);
        }
        let h_max = if w2 > 0.0 { 1.0 / w2.sqrt() } else { 0.1 };
        let len = 3 * n + 4;
        Ok(Self {
            cfg,
            k_events,
            c_events,
            breakpoints,
            y: vec![0.0; len],
            t: t0,
            dp: Dp54::new(len),
            stats: ode::Stats::default(),
            atol: vec![1e-300; len],
            h_max,
            f_char: 0.0,
            k_min,
        })
    }

    /// Set initial displacements and velocities relative to the ground (before stepping).
    pub fn with_initial(mut self, x0: &[f64], v0: &[f64]) -> Self {
        let n = self.n();
        self.y[..n].copy_from_slice(&x0[..n]);
        self.y[n..2 * n].copy_from_slice(&v0[..n]);
        self
    }

    pub fn n(&self) -> usize {
        self.cfg.n()
    }
    pub fn config(&self) -> &Config {
        &self.cfg
    }
    pub fn time(&self) -> f64 {
        self.t
    }
    /// Accepted and rejected internal sub-steps so far.
    pub fn substeps(&self) -> (u64, u64) {
        (self.stats.accepted, self.stats.rejected)
    }

    /// Derivative of the state at τ; also the per-storey values used for outputs.
    fn eval(&self, tau: f64, side: Side, y: &[f64], u: &Inputs, dy: Option<&mut [f64]>) -> Eval {
        let n = self.n();
        let (x, rest) = y.split_at(n);
        let (v, rest) = rest.split_at(n);
        let w = &rest[..n];
        let mut e = Eval::default();
        let mut ddot = [0.0; MAX_STOREYS];
        for i in 0..n {
            let st = &self.cfg.storeys[i];
            let k = scheduled(st.k, &self.k_events[i], tau, side);
            let c = scheduled(st.c, &self.c_events[i], tau, side);
            let d = x[i] - if i > 0 { x[i - 1] } else { 0.0 };
            let dv = v[i] - if i > 0 { v[i - 1] } else { 0.0 };
            ddot[i] = dv;
            let (r, s) = match st.law {
                Law::Linear => (k * d, c * dv + k * d),
                Law::BoucWen => {
                    let r = st.alpha * k * d + (1.0 - st.alpha) * k * w[i];
                    (r, c * dv + r)
                }
                Law::BoucWenForce => (w[i], w[i]),
            };
            e.k[i] = k;
            e.c[i] = c;
            e.r[i] = r;
            e.q[i] = s + u.f[i];
        }
        let harm = self.cfg.harmonic;
        let load = |i: usize| -> f64 {
            let mut p = u.p[i];
            if let Some(h) = harm {
                if h.floor == i + 1 {
                    p += h.amp * (h.omega * tau).sin();
                }
            }
            p
        };
        for i in 0..n {
            let above = if i + 1 < n { e.q[i + 1] } else { 0.0 };
            e.acc[i] = (load(i) - e.q[i] + above) / self.cfg.storeys[i].m;
        }
        if let Some(dy) = dy {
            let mut w_in = 0.0;
            let (mut w_damp, mut w_rest, mut w_dev) = (0.0, 0.0, 0.0);
            for i in 0..n {
                let st = &self.cfg.storeys[i];
                let m = st.m;
                let rel_acc = e.acc[i] - u.ag;
                dy[i] = v[i];
                dy[n + i] = rel_acc;
                let dv = ddot[i];
                dy[2 * n + i] = match st.law {
                    Law::Linear => 0.0,
                    Law::BoucWen => {
                        let (p1, p2) = powers(w[i], st.n);
                        st.a * dv - st.beta * dv.abs() * p1 - st.gamma * dv * p2
                    }
                    Law::BoucWenForce => {
                        let dd = e.acc[i] - if i > 0 { e.acc[i - 1] } else { u.ag };
                        let (p1, p2) = powers(w[i], st.n);
                        e.c[i] * dd + e.k[i] * dv - st.beta * dv.abs() * p1 - st.gamma * dv * p2
                    }
                };
                w_in += v[i] * (load(i) - m * u.ag);
                if st.law != Law::BoucWenForce {
                    w_damp += e.c[i] * dv * dv;
                }
                w_rest += e.r[i] * dv;
                w_dev += u.f[i] * dv;
            }
            dy[3 * n] = w_in;
            dy[3 * n + 1] = w_damp;
            dy[3 * n + 2] = w_rest;
            dy[3 * n + 3] = w_dev;
        }
        e
    }

    /// Integrate from `t` to `t + h` with the inputs held; the building's clock is set to
    /// `t` first (the importer's communication point is authoritative).
    pub fn advance(&mut self, u: &Inputs, t: f64, h: f64) -> Result<(), String> {
        if !(h > 0.0 && h.is_finite()) {
            return Err(format!("step size {h} must be positive and finite"));
        }
        self.t = t;
        self.update_atol(u);
        let t1 = t + h;
        let mut pieces = vec![t];
        pieces.extend(
            self.breakpoints
                .iter()
                .copied()
                .filter(|&b| b > t && b < t1),
        );
        pieces.push(t1);
        let mut y = std::mem::take(&mut self.y);
        let mut dp = std::mem::replace(&mut self.dp, Dp54::new(0));
        let mut stats = self.stats;
        let mut result = Ok(());
        let settings = ode::Settings {
            h_max: self.h_max,
            ..SETTINGS
        };
        for w in pieces.windows(2) {
            let (a, b) = (w[0], w[1]);
            let this = &*self;
            let scale = ode::Scale::Peak {
                rtol: this.cfg.rtol,
                atol: &this.atol,
            };
            let mut rhs = |tau: f64, s: &[f64], d: &mut [f64]| {
                let side = if tau >= b { Side::Left } else { Side::Right };
                this.eval(tau, side, s, u, Some(d));
            };
            result = dp
                .integrate(&mut rhs, &mut y, a, b, scale, &settings, &mut stats)
                .map_err(|e| e.to_string());
            if result.is_err() {
                break;
            }
        }
        self.stats = stats;
        self.y = y;
        self.dp = dp;
        self.t = t1;
        result
    }

    /// Absolute error floors from the load level: with S = rtol·F/k_min (F the largest total
    /// load seen so far, ×1e-3), displacements get S, velocities S·ω̄, hysteretic states
    /// S (z) or k·S (force form), energies F·S. Without them a response that starts from rest
    /// (y ∝ t³) could never meet a purely relative test.
    fn update_atol(&mut self, u: &Inputs) {
        let n = self.n();
        let mut f = self.cfg.harmonic.map_or(0.0, |h| h.amp.abs());
        for i in 0..n {
            f += (self.cfg.storeys[i].m * u.ag).abs() + u.p[i].abs() + u.f[i].abs();
        }
        if f <= self.f_char {
            return;
        }
        self.f_char = f;
        let k = if self.k_min > 0.0 { self.k_min } else { 1.0 };
        let s = 1e-3 * self.cfg.rtol * f / k;
        for i in 0..n {
            self.atol[i] = s;
            self.atol[n + i] = s / self.h_max;
            let st = &self.cfg.storeys[i];
            self.atol[2 * n + i] = match st.law {
                crate::config::Law::BoucWenForce => s * st.k.max(k),
                _ => s,
            };
        }
        for a in &mut self.atol[3 * n..] {
            *a = s * f;
        }
    }

    /// Outputs at the current time for the inputs `u` (direct feedthrough of f and p into
    /// a and base_shear).
    pub fn outputs(&self, u: &Inputs) -> Outputs {
        let n = self.n();
        let e = self.eval(self.t, Side::Right, &self.y, u, None);
        let mut o = Outputs::default();
        for i in 0..n {
            o.x[i] = self.y[i];
            o.v[i] = self.y[n + i];
            let (xb, vb) = if i > 0 {
                (self.y[i - 1], self.y[n + i - 1])
            } else {
                (0.0, 0.0)
            };
            o.d[i] = o.x[i] - xb;
            o.dv[i] = o.v[i] - vb;
            o.a[i] = e.acc[i];
            o.r[i] = e.r[i];
            o.k[i] = e.k[i];
            o.c[i] = e.c[i];
            o.e_kin += 0.5 * self.cfg.storeys[i].m * o.v[i] * o.v[i];
        }
        o.base_shear = e.q[0];
        o.w_in = self.y[3 * n];
        o.w_damp = self.y[3 * n + 1];
        o.w_rest = self.y[3 * n + 2];
        o.w_dev = self.y[3 * n + 3];
        o
    }

    /// Hysteretic states z_i (or r_i for the force form), for tests and diagnostics.
    pub fn hysteretic_state(&self) -> &[f64] {
        let n = self.n();
        &self.y[2 * n..3 * n]
    }
}
