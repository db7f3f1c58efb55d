//! Shared helpers of the shear-building tests: the El Centro record from `../shared` (a
//! missing file is a failure, not a skip), running a building with held inputs, peak errors.
#![allow(dead_code)]
#![allow(clippy::needless_range_loop)]

use shear_building::{Config, Inputs, Outputs, ShearBuilding};

/// `../shared/data/ground-motions/<name>` relative to the repository root.
pub fn shared_record(name: &str) -> Vec<(f64, f64)> {
    let path = format!(
        "{}/../../../shared/data/ground-motions/{name}",
        env!("CARGO_MANIFEST_DIR")
    );
    let text = std::fs::read_to_string(&path)
        .unwrap_or_else(|e| panic!("required shared record {path} is missing: {e}"));
    text.lines()
        .filter(|l| !l.trim_start().starts_with('#') && !l.trim().is_empty())
        .map(|l| {
            let mut it = l.split_whitespace().map(|v| v.parse::<f64>().unwrap());
            (it.next().unwrap(), it.next().unwrap())
        })
        .collect()
}

/// Linear interpolation in a uniformly sampled record (0 outside).
pub fn sample(rec: &[(f64, f64)], t: f64) -> f64 {
    let dt = rec[1].0 - rec[0].0;
    let s = (t - rec[0].0) / dt;
    if s < 0.0 || s > (rec.len() - 1) as f64 {
        return 0.0;
    }
    let i = (s.floor() as usize).min(rec.len() - 2);
    let f = s - i as f64;
    rec[i].1 * (1.0 - f) + rec[i + 1].1 * f
}

/// Run `cfg` for `steps` communication steps of `h`, with `ag(t_k)` held over each step;
/// returns the outputs at t_1 … t_steps.
pub fn run(cfg: Config, h: f64, steps: usize, ag: impl Fn(f64) -> f64) -> Vec<Outputs> {
    run_from(ShearBuilding::new(cfg, 0.0).unwrap(), h, steps, ag)
}

pub fn run_from(
    mut b: ShearBuilding,
    h: f64,
    steps: usize,
    ag: impl Fn(f64) -> f64,
) -> Vec<Outputs> {
    let mut out = Vec::with_capacity(steps);
    let mut u = Inputs::default();
    for k in 0..steps {
        let t = k as f64 * h;
        u.ag = ag(t);
        b.advance(&u, t, h).unwrap();
        out.push(b.outputs(&u));
    }
    out
}

/// max |a − b| / max |b|.
pub fn rel_peak_error(a: &[f64], b: &[f64]) -> f64 {
    let peak = b.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let err = a
        .iter()
        .zip(b)
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
    err / peak
}

/// Classic fixed-step RK4 of `ẏ = f(t, y)` (the independent reference).
pub fn rk4(y: &mut [f64], t: f64, h: f64, f: &impl Fn(f64, &[f64], &mut [f64])) {
    let n = y.len();
    let (mut k1, mut k2, mut k3, mut k4) = (vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    let mut s = vec![0.0; n];
    f(t, y, &mut k1);
    for i in 0..n {
        s[i] = y[i] + 0.5 * h * k1[i];
    }
    f(t + 0.5 * h, &s, &mut k2);
    for i in 0..n {
        s[i] = y[i] + 0.5 * h * k2[i];
    }
    f(t + 0.5 * h, &s, &mut k3);
    for i in 0..n {
        s[i] = y[i] + h * k3[i];
    }
    f(t + h, &s, &mut k4);
    for i in 0..n {
        y[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    }
}
