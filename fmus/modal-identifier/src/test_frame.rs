//! For the tests: a 2-storey shear frame (unit masses, storey stiffness k, stiffness-
//! proportional damping c·k) with a spring device k_d in storey 1 whose force is
//! `F = k_d d₁ + w` (w an independent command part, 0 for a passive spring), driven by the
//! ground acceleration, RK4 with the inputs held over the step.

use std::f64::consts::PI;

/// Frequencies \[Hz\] of the undamped 2-storey shear frame (unit masses) with storey
/// stiffnesses `k1`, `k2`: the eigenvalues of `[[k1 + k2, −k2], [−k2, k2]]`.
pub fn shear2_hz(k1: f64, k2: f64) -> [f64; 2] {
    let (tr, det) = (k1 + 2.0 * k2, k1 * k2);
    let s = (tr * tr - 4.0 * det).sqrt();
    [(tr - s) / 2.0, (tr + s) / 2.0].map(|l| l.sqrt() / (2.0 * PI))
}

/// The frame's state (x1, x2, v1, v2), relative to the ground.
pub struct ShearWithDevice {
    pub k: f64,
    pub kd: f64,
    pub c: f64,
    pub dt: f64,
    s: [f64; 4],
}

impl ShearWithDevice {
    pub fn new(k: f64, kd: f64, c: f64, dt: f64) -> Self {
        Self {
            k,
            kd,
            c,
            dt,
            s: [0.0; 4],
        }
    }

    fn accel(&self, s: &[f64; 4], ag: f64, w: f64) -> [f64; 2] {
        let (k, c) = (self.k, self.c);
        let (d1, d2) = (s[0], s[1] - s[0]);
        let (dv1, dv2) = (s[2], s[3] - s[2]);
        let f = self.kd * d1 + w;
        let q1 = k * d1 + c * k * dv1 + f;
        let q2 = k * d2 + c * k * dv2;
        [-ag - q1 + q2, -ag - q2]
    }

    /// One step with ground acceleration `ag` and command part `w`; returns what is
    /// measured after it: the absolute floor accelerations and the device force.
    pub fn step(&mut self, ag: f64, w: f64) -> ([f64; 2], f64) {
        let dt = self.dt;
        let deriv = |s: &[f64; 4]| {
            let a = self.accel(s, ag, w);
            [s[2], s[3], a[0], a[1]]
        };
        let add = |s: &[f64; 4], d: &[f64; 4], h: f64| -> [f64; 4] {
            std::array::from_fn(|i| s[i] + h * d[i])
        };
        let s = self.s;
        let k1 = deriv(&s);
        let k2 = deriv(&add(&s, &k1, dt / 2.0));
        let k3 = deriv(&add(&s, &k2, dt / 2.0));
        let k4 = deriv(&add(&s, &k3, dt));
        self.s =
            std::array::from_fn(|i| s[i] + dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]));
        let a = self.accel(&self.s, ag, w);
        ([a[0] + ag, a[1] + ag], self.kd * self.s[0] + w)
    }
}
