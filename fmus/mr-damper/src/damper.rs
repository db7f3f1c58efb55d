//! A group of `n_devices` identical MR dampers in one storey, stepped over communication
//! steps with zero-order-hold inputs.
//!
//! ## Step semantics
//! [`MrDamper::step_mut`] advances the state (y, z, u, E) from t to t + h with the inputs
//! (x, ẋ, v_cmd) held at the values given for t (zero-order hold, what a co-simulation
//! master does between communication points), integrating with [`crate::integrator`].
//! Given the held inputs, the result does not depend on how [t, t + h] is split into
//! communication steps (up to the integrator tolerance).
//!
//! [`MrDamper::step_ramp_mut`] instead follows a stroke that varies over the step ([`Ramp`]:
//! constant stroke acceleration), for a solver that advances the damper inside its own
//! time step.
//!
//! ## Outputs
//! [`MrDamper::outputs`] evaluates the outputs at the current state for given inputs, so the
//! force has direct feedthrough from x and ẋ (not from the voltage, which acts through u):
//! - `force` = n_devices · F \[N\], F positive when it resists positive ẋ;
//! - `force_per_device` = F \[N\];
//! - `u` filtered voltage \[V\]; `z` evolutionary variable \[m\]; `y` internal displacement of
//!   the modified Bouc–Wen model \[m\] (stays at y0 in the other models);
//! - `power` = force · ẋ \[W\], the mechanical power absorbed by the group;
//! - `energy` = n_devices · ∫F·ẋ dt \[J\], integrated with the state under the input hold.

use crate::error::DamperError;
use crate::filter;
use crate::hysteresis::Shape;
use crate::integrator::{self, State, StepStats, Tolerance};
use crate::models::bingham::Bingham;
use crate::models::bouc_wen::BoucWen;
use crate::models::modified_bouc_wen::ModifiedBoucWen;
use crate::models::{Hold, E, U, Y, Z};
use crate::params::{ModelKind, Params};

/// Default relative tolerance of the integrator.
pub const DEFAULT_RTOL: f64 = 1e-9;

/// Inputs at a communication point.
#[derive(Debug, Clone, Copy, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Inputs {
    /// Stroke x \[m\].
    pub x: f64,
    /// Stroke velocity ẋ [m/s].
    pub v: f64,
    /// Command voltage before clamping \[V\].
    pub voltage: f64,
}

/// A stroke prescribed over a step of length h, for [`MrDamper::step_ramp_mut`]: constant
/// stroke acceleration from (x, ẋ) at the step's start,
/// `x(τ) = x + v τ + accel τ²/2`, `ẋ(τ) = v + accel τ`, τ ∈ [0, h] — the motion of a
/// Newmark average-acceleration step between its end points.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Ramp {
    /// Stroke at the step's start \[m\].
    pub x: f64,
    /// Stroke velocity at the step's start [m/s].
    pub v: f64,
    /// Stroke acceleration over the step [m/s²].
    pub accel: f64,
}

impl Ramp {
    /// (x(τ), ẋ(τ)).
    #[inline]
    pub fn at(&self, tau: f64) -> (f64, f64) {
        (
            self.x + tau * (self.v + 0.5 * self.accel * tau),
            self.v + self.accel * tau,
        )
    }
}

/// Outputs at a communication point (see the module docs).
#[derive(Debug, Clone, Copy, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Outputs {
    pub force: f64,
    pub force_per_device: f64,
    pub u: f64,
    pub z: f64,
    pub y: f64,
    pub power: f64,
    pub energy: f64,
}

/// A group of identical dampers and its state.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct MrDamper {
    kind: ModelKind,
    params: Params,
    n_devices: u32,
    tolerance: Tolerance,
    state: State,
    h_sub: f64,
}

impl MrDamper {
    /// A group at rest (y = z = u = E = 0). Fails if a parameter is out of range or
    /// `n_devices` is 0.
    pub fn new(kind: ModelKind, params: Params, n_devices: u32) -> Result<Self, DamperError> {
        params.validate()?;
        if n_devices == 0 {
            return Err(DamperError::invalid("n_devices", 0.0, "must be >= 1"));
        }
        let z_ref = params.z_max();
        let z_ref = if z_ref.is_finite() && z_ref > 0.0 {
            z_ref
        } else {
            1.0
        };
        Ok(Self {
            kind,
            params,
            n_devices,
            tolerance: Tolerance {
                rtol: DEFAULT_RTOL,
                reference: [1e-3, z_ref, params.v_max.max(1.0), f64::INFINITY],
            },
            state: [0.0; 4],
            h_sub: f64::INFINITY,
        })
    }

    /// Set the initial internal displacement y0 \[m\], evolutionary variable z0 \[m\] and
    /// filtered voltage u0 \[V\].
    pub fn with_initial_state(mut self, y0: f64, z0: f64, u0: f64) -> Result<Self, DamperError> {
        for (name, value) in [("y0", y0), ("z0", z0), ("u0", u0)] {
            if !value.is_finite() {
                return Err(DamperError::NonFiniteInput { name, value });
            }
        }
        self.state = [y0, z0, u0, 0.0];
        Ok(self)
    }

    /// Set the integrator's relative tolerance (0 < rtol ≤ 1e-2).
    pub fn with_tolerance(mut self, rtol: f64) -> Result<Self, DamperError> {
        if !(rtol > 0.0 && rtol <= 1e-2) {
            return Err(DamperError::invalid(
                "tolerance",
                rtol,
                "must be in (0, 1e-2]",
            ));
        }
        self.tolerance.rtol = rtol;
        Ok(self)
    }

    pub fn kind(&self) -> ModelKind {
        self.kind
    }

    pub fn params(&self) -> &Params {
        &self.params
    }

    pub fn n_devices(&self) -> u32 {
        self.n_devices
    }

    /// The state (y \[m\], z \[m\], u \[V\], E \[J\] per device).
    pub fn state(&self) -> State {
        self.state
    }

    fn hold(&self, inputs: &Inputs) -> Hold {
        Hold {
            x: inputs.x,
            xdot: inputs.v,
            v: filter::clamp_command(inputs.voltage, self.params.v_max),
        }
    }

    fn shape(&self) -> Shape {
        let p = &self.params;
        Shape {
            gamma: p.gamma,
            beta: p.beta,
            a: p.a,
            n: p.n,
        }
    }

    /// Advance from t to t + h with `inputs` held. Fails without changing the state if an
    /// input is NaN or infinite, `h` is not finite and > 0, or the integrator fails.
    pub fn step_mut(&mut self, inputs: &Inputs, h: f64) -> Result<StepStats, DamperError> {
        for (name, value) in [
            ("x", inputs.x),
            ("v", inputs.v),
            ("voltage", inputs.voltage),
        ] {
            if !value.is_finite() {
                return Err(DamperError::NonFiniteInput { name, value });
            }
        }
        if !(h.is_finite() && h > 0.0) {
            return Err(DamperError::InvalidStepSize(h));
        }
        let hold = self.hold(inputs);
        let shape = self.shape();
        let p = &self.params;
        let (s, hs, tol) = (&mut self.state, &mut self.h_sub, &self.tolerance);
        match self.kind {
            ModelKind::ModifiedBoucWen => {
                let sys = ModifiedBoucWen {
                    params: p,
                    shape,
                    hold,
                };
                integrator::integrate_mut(&sys, s, h, hs, tol)
            }
            ModelKind::BoucWen => {
                let sys = BoucWen {
                    params: p,
                    shape,
                    hold,
                };
                integrator::integrate_mut(&sys, s, h, hs, tol)
            }
            ModelKind::Bingham => {
                let sys = Bingham { params: p, hold };
                integrator::integrate_mut(&sys, s, h, hs, tol)
            }
        }
    }

    /// Advance from t to t + h along the stroke `ramp` (x and ẋ varying over the step, see
    /// [`Ramp`]) with the command `voltage` held. The same checks and failure rules as
    /// [`MrDamper::step_mut`]; with `ramp.accel = 0` and `ramp.v = 0` it is that step.
    pub fn step_ramp_mut(
        &mut self,
        ramp: &Ramp,
        voltage: f64,
        h: f64,
    ) -> Result<StepStats, DamperError> {
        for (name, value) in [
            ("x", ramp.x),
            ("v", ramp.v),
            ("accel", ramp.accel),
            ("voltage", voltage),
        ] {
            if !value.is_finite() {
                return Err(DamperError::NonFiniteInput { name, value });
            }
        }
        if !(h.is_finite() && h > 0.0) {
            return Err(DamperError::InvalidStepSize(h));
        }
        let v = filter::clamp_command(voltage, self.params.v_max);
        let hold = move |t: f64| {
            let (x, xdot) = ramp.at(t);
            Hold { x, xdot, v }
        };
        let shape = self.shape();
        let p = &self.params;
        let (s, hs, tol) = (&mut self.state, &mut self.h_sub, &self.tolerance);
        match self.kind {
            ModelKind::ModifiedBoucWen => integrator::integrate_varying_mut(
                |t| ModifiedBoucWen {
                    params: p,
                    shape,
                    hold: hold(t),
                },
                s,
                h,
                hs,
                tol,
            ),
            ModelKind::BoucWen => integrator::integrate_varying_mut(
                |t| BoucWen {
                    params: p,
                    shape,
                    hold: hold(t),
                },
                s,
                h,
                hs,
                tol,
            ),
            ModelKind::Bingham => integrator::integrate_varying_mut(
                |t| Bingham {
                    params: p,
                    hold: hold(t),
                },
                s,
                h,
                hs,
                tol,
            ),
        }
    }

    /// The outputs at the current state with the inputs `inputs` (NaN in, NaN out).
    pub fn outputs(&self, inputs: &Inputs) -> Outputs {
        let hold = self.hold(inputs);
        let p = &self.params;
        let s = &self.state;
        let f = match self.kind {
            ModelKind::ModifiedBoucWen => ModifiedBoucWen {
                params: p,
                shape: self.shape(),
                hold,
            }
            .force(s),
            ModelKind::BoucWen => BoucWen {
                params: p,
                shape: self.shape(),
                hold,
            }
            .force(s),
            ModelKind::Bingham => Bingham { params: p, hold }.force(s),
        };
        let n = f64::from(self.n_devices);
        Outputs {
            force: n * f,
            force_per_device: f,
            u: s[U],
            z: s[Z],
            y: s[Y],
            power: n * f * inputs.v,
            energy: n * s[E],
        }
    }
}
