//! The thesis studies as functions (the examples print and plot them; the tests hold them
//! to tolerances). Each returns the time histories of the estimates and the truth.
//!
//! - [`kalman`]: §5.3.2.1 (SDOF Bouc–Wen) and §5.3.2.2 (2DOF) with EKF, IEKF, UKF, IUKF;
//! - [`rls`]: §5.4.3.1 (SDOF damage), §5.4.3.2 (2DOF damage cases, known/unknown input, and
//!   single-factor RLS), §5.4.3.3 (3DOF, unknown roof load).

pub mod alarm;
pub mod kalman;
pub mod rls;
pub mod robust;

/// Time histories of named estimates against the truth.
#[derive(Debug, Clone, Default)]
pub struct Histories {
    pub t: Vec<f64>,
    pub names: Vec<String>,
    pub est: Vec<Vec<f64>>,
    pub truth: Vec<Vec<f64>>,
}

impl Histories {
    pub fn new(names: &[&str]) -> Self {
        Self {
            names: names.iter().map(|s| s.to_string()).collect(),
            est: vec![Vec::new(); names.len()],
            truth: vec![Vec::new(); names.len()],
            t: Vec::new(),
        }
    }
    pub fn push(&mut self, t: f64, est: &[f64], truth: &[f64]) {
        self.t.push(t);
        for i in 0..self.names.len() {
            self.est[i].push(est[i]);
            self.truth[i].push(truth[i]);
        }
    }
    pub fn index(&self, name: &str) -> usize {
        self.names.iter().position(|n| n == name).expect("name")
    }
    /// Final estimate and its relative error against the final truth.
    pub fn final_err(&self, name: &str) -> (f64, f64) {
        let i = self.index(name);
        let e = *self.est[i].last().unwrap_or(&f64::NAN);
        let tr = *self.truth[i].last().unwrap_or(&f64::NAN);
        (e, (e - tr) / tr)
    }
    /// Mean of the estimate over `[t0, t1]` and its relative error.
    pub fn mean_err(&self, name: &str, t0: f64, t1: f64) -> (f64, f64) {
        let i = self.index(name);
        let (mut s, mut st, mut n) = (0.0, 0.0, 0.0);
        for (k, t) in self.t.iter().enumerate() {
            if *t >= t0 && *t <= t1 {
                s += self.est[i][k];
                st += self.truth[i][k];
                n += 1.0;
            }
        }
        (s / n, (s - st) / st)
    }
}
