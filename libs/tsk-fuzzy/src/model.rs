//! The TSK model (thesis §2.3.1.1) and its versioned JSON file (docs/tsk-model-format.md).
//!
//! Inputs are first normalised, uⱼ = (xⱼ − loⱼ)/spanⱼ. Rule r has Gaussian membership
//! functions μ_rj(u) = exp(−(uⱼ − c_rj)²/(2σ_rj²)), firing strength w_r = Πⱼ μ_rj (product
//! t-norm) and a linear consequent y_r = p_r0 + Σⱼ p_rj·uⱼ. The output is the weighted mean
//!
//! y = Σ_r w_r y_r / Σ_r w_r,
//!
//! computed in one pass with a running maximum of the log firing strengths (so inputs far
//! from every rule still give the output of the nearest rule instead of 0/0), then clamped
//! to `output.clamp` when set.

use serde::{Deserialize, Serialize};
use std::path::Path;

/// File format tag.
pub const FORMAT: &str = "tsk-fuzzy-model";
/// Current schema version.
pub const VERSION: u32 = 1;

/// One input: its name and normalisation.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct InputSpec {
    /// E.g. "x(T-1)".
    pub name: String,
    /// Unit of the raw input.
    pub unit: String,
    /// Normalisation offset (training minimum).
    pub lo: f64,
    /// Normalisation span (training max − min; 1 when constant).
    pub span: f64,
}

/// The output.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct OutputSpec {
    /// E.g. "v(T)".
    pub name: String,
    /// Unit.
    pub unit: String,
    /// Optional [min, max] clamp of the model output (e.g. [0, 10] V).
    pub clamp: Option<[f64; 2]>,
}

/// One rule: centres and widths per input (normalised units) and the consequent
/// coefficients [p0, p1, …, pd] on normalised inputs.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Rule {
    /// Gaussian centres c_rj.
    pub centre: Vec<f64>,
    /// Gaussian standard deviations σ_rj.
    pub sigma: Vec<f64>,
    /// Consequent [p0, p1, …, pd].
    pub coeffs: Vec<f64>,
}

/// A TSK model as stored on disk.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TskModel {
    /// Always [`FORMAT`].
    pub format: String,
    /// Schema version ([`VERSION`]).
    pub version: u32,
    /// Inputs in evaluation order.
    pub inputs: Vec<InputSpec>,
    /// Output.
    pub output: OutputSpec,
    /// Rules.
    pub rules: Vec<Rule>,
    /// Free-form provenance (case, seed, training errors, lag definition, …).
    #[serde(default)]
    pub meta: serde_json::Value,
}

/// A model prepared for fast evaluation (flat arrays, precomputed 1/(2σ²)).
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct Evaluator {
    d: usize,
    lo: Vec<f64>,
    inv_span: Vec<f64>,
    centre: Vec<f64>,
    inv2s2: Vec<f64>,
    coeffs: Vec<f64>,
    clamp: Option<[f64; 2]>,
}

impl TskModel {
    /// Check the format tag, version and array sizes.
    pub fn validate(&self) -> Result<(), String> {
        if self.format != FORMAT {
            return Err(format!("format is {:?}, expected {FORMAT:?}", self.format));
        }
        if self.version != VERSION {
            return Err(format!(
                "unsupported version {} (reader: {VERSION})",
                self.version
            ));
        }
        let d = self.inputs.len();
        if d > 64 {
            return Err(format!("{d} inputs; at most 64 are supported"));
        }
        if self.rules.is_empty() {
            return Err("no rules".into());
        }
        for (i, r) in self.rules.iter().enumerate() {
            if r.centre.len() != d || r.sigma.len() != d || r.coeffs.len() != d + 1 {
                return Err(format!("rule {i}: sizes do not match {d} inputs"));
            }
            if r.sigma.iter().any(|s| s.is_nan() || *s <= 0.0) {
                return Err(format!("rule {i}: sigma must be > 0"));
            }
        }
        if self.inputs.iter().any(|s| s.span.is_nan() || s.span <= 0.0) {
            return Err("input span must be > 0".into());
        }
        Ok(())
    }

    /// Read and validate a JSON model file.
    pub fn load(path: &Path) -> Result<Self, String> {
        let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
        Self::from_json(&text).map_err(|e| format!("{}: {e}", path.display()))
    }

    /// Parse and validate JSON text.
    pub fn from_json(text: &str) -> Result<Self, String> {
        let m: Self = serde_json::from_str(text).map_err(|e| e.to_string())?;
        m.validate()?;
        Ok(m)
    }

    /// Pretty JSON text.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).expect("model serialises")
    }

    /// Write the JSON file.
    pub fn save(&self, path: &Path) -> Result<(), String> {
        std::fs::write(path, self.to_json()).map_err(|e| format!("{}: {e}", path.display()))
    }

    /// A fast evaluator of this model.
    pub fn evaluator(&self) -> Evaluator {
        let d = self.inputs.len();
        let mut e = Evaluator {
            d,
            lo: self.inputs.iter().map(|s| s.lo).collect(),
            inv_span: self.inputs.iter().map(|s| 1.0 / s.span).collect(),
            centre: Vec::with_capacity(d * self.rules.len()),
            inv2s2: Vec::with_capacity(d * self.rules.len()),
            coeffs: Vec::with_capacity((d + 1) * self.rules.len()),
            clamp: self.output.clamp,
        };
        for r in &self.rules {
            e.centre.extend(&r.centre);
            e.inv2s2.extend(r.sigma.iter().map(|s| 0.5 / (s * s)));
            e.coeffs.extend(&r.coeffs);
        }
        e
    }

    /// Evaluate at raw inputs `x` (slow path; use [`Evaluator`] in loops).
    pub fn eval(&self, x: &[f64]) -> f64 {
        self.evaluator().eval(x)
    }
}

impl Evaluator {
    /// Number of inputs.
    pub fn n_inputs(&self) -> usize {
        self.d
    }

    /// Number of rules.
    pub fn n_rules(&self) -> usize {
        self.centre.len() / self.d.max(1)
    }

    /// The output at raw inputs `x` (length `n_inputs`; at most 64 inputs).
    #[inline]
    pub fn eval(&self, x: &[f64]) -> f64 {
        let d = self.d;
        let mut u = [0.0f64; 64];
        for j in 0..d {
            u[j] = (x[j] - self.lo[j]) * self.inv_span[j];
        }
        let u = &u[..d];
        let (mut emax, mut num, mut den) = (f64::NEG_INFINITY, 0.0, 0.0);
        let rules = self.n_rules();
        for r in 0..rules {
            let c = &self.centre[r * d..r * d + d];
            let s = &self.inv2s2[r * d..r * d + d];
            let mut e = 0.0;
            for j in 0..d {
                let t = u[j] - c[j];
                e -= t * t * s[j];
            }
            let p = &self.coeffs[r * (d + 1)..(r + 1) * (d + 1)];
            let mut y = p[0];
            for j in 0..d {
                y += p[j + 1] * u[j];
            }
            if e > emax {
                let k = (emax - e).exp();
                num *= k;
                den *= k;
                emax = e;
            }
            let w = (e - emax).exp();
            num += w * y;
            den += w;
        }
        let y = num / den;
        match self.clamp {
            Some([a, b]) => y.clamp(a, b),
            None => y,
        }
    }
}
