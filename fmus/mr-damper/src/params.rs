//! Model constants in SI units, with the defaults of the 1000 kN damper of thesis Table 2-1.
//!
//! Table 2-1 is in kN; here every value is in N:
//!
//! | symbol | default | unit |
//! |---|---|---|
//! | c0a, c0b | 110e3, 114.3e3 | N·s/m, N·s/(m·V) |
//! | k0 | 2 | N/m |
//! | c1a, c1b | 8359.2e3, 7481.9e3 | N·s/m, N·s/(m·V) |
//! | k1, x0 | 9.7, 0.18 | N/m, m |
//! | αa, αb, αc | 46.2e3, 41.2e3, 0 | N/m, N/(m·V), N/(m·V²) |
//! | γ, β, A, n | 164, 164, 1107.2, 2 | m⁻ⁿ, m⁻ⁿ, 1, 1 |
//! | η, v_max | 100, 10 | s⁻¹, V |
//!
//! αc is not in Table 2-1 (the modified Bouc–Wen model of eq. 2-4 has no u² term); it
//! defaults to 0 and is used by both Bouc–Wen variants when set.
//!
//! ## Bingham defaults (eq. 2-2), derived from the same device
//! Far from a velocity reversal the Bouc–Wen variable saturates at
//! z_max = (A/(γ+β))^(1/n) = (1107.2/328)^(1/2) = 1.8373 m, so the modified Bouc–Wen force
//! tends to (c1/(c0+c1))·(α·z_max + c0·ẋ) + k1(x − x0), with c1/(c0+c1) ≈ 0.987. Matching
//! the voltage-dependent yield force and the post-yield slope gives
//! - fc = αb·z_max = 41.2e3 · 1.8373 ≈ 75.7e3 N/V (Coulomb force per volt),
//! - c = c0a = 110e3 N·s/m (the 0 V viscous coefficient),
//! - f0 = −k1·x0 = −1.746 N (the accumulator force at x = 0).
//!
//! The 0 V yield force αa·z_max is not representable in eq. 2-2 as written and is dropped.

use crate::error::DamperError;

/// Which force model a damper uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum ModelKind {
    /// Modified Bouc–Wen (Spencer et al. 1997, thesis eq. 2-4). FMU `model = 1`.
    ModifiedBoucWen,
    /// Bouc–Wen (thesis eq. 2-3). FMU `model = 2`.
    BoucWen,
    /// Bingham (thesis eq. 2-2). FMU `model = 3`.
    Bingham,
}

impl ModelKind {
    /// The FMU's integer code (1, 2, 3) to a kind; `None` for any other code.
    pub fn from_code(code: i32) -> Option<Self> {
        match code {
            1 => Some(Self::ModifiedBoucWen),
            2 => Some(Self::BoucWen),
            3 => Some(Self::Bingham),
            _ => None,
        }
    }

    /// The FMU's integer code of this kind.
    pub fn code(self) -> i32 {
        match self {
            Self::ModifiedBoucWen => 1,
            Self::BoucWen => 2,
            Self::Bingham => 3,
        }
    }
}

/// Constants of one device (SI units, see the module docs).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Params {
    /// Saturation voltage: the command is clamped to [0, v_max] \[V\].
    pub v_max: f64,
    /// c0 = c0a + c0b·u [N·s/m], [N·s/(m·V)].
    pub c0a: f64,
    pub c0b: f64,
    /// Stiffness k0 [N/m].
    pub k0: f64,
    /// c1 = c1a + c1b·u [N·s/m], [N·s/(m·V)] (modified Bouc–Wen only).
    pub c1a: f64,
    pub c1b: f64,
    /// Accumulator stiffness k1 [N/m] and its spring's initial displacement x0 \[m\].
    pub k1: f64,
    pub x0: f64,
    /// α = αa + αb·u + αc·u² [N/m], [N/(m·V)], [N/(m·V²)].
    pub alpha_a: f64,
    pub alpha_b: f64,
    pub alpha_c: f64,
    /// Bouc–Wen shape parameters γ, β [m⁻ⁿ], A \[1\], exponent n \[1\].
    pub gamma: f64,
    pub beta: f64,
    pub a: f64,
    pub n: f64,
    /// Filter rate η [1/s].
    pub eta: f64,
    /// Bingham Coulomb force per volt fc [N/V], viscous coefficient c [N·s/m], offset f0 \[N\].
    pub fc: f64,
    pub c_bingham: f64,
    pub f0: f64,
}

impl Default for Params {
    fn default() -> Self {
        Self {
            v_max: 10.0,
            c0a: 110e3,
            c0b: 114.3e3,
            k0: 2.0,
            c1a: 8359.2e3,
            c1b: 7481.9e3,
            k1: 9.7,
            x0: 0.18,
            alpha_a: 46.2e3,
            alpha_b: 41.2e3,
            alpha_c: 0.0,
            gamma: 164.0,
            beta: 164.0,
            a: 1107.2,
            n: 2.0,
            eta: 100.0,
            fc: 75.7e3,
            c_bingham: 110e3,
            f0: -1.746,
        }
    }
}

impl Params {
    /// The bound of the Bouc–Wen variable, z_max = (A/(γ+β))^(1/n) \[m\]
    /// (`f64::INFINITY` when γ+β ≤ 0, where z has no bound).
    pub fn z_max(&self) -> f64 {
        let s = self.gamma + self.beta;
        if s > 0.0 {
            (self.a / s).powf(1.0 / self.n)
        } else {
            f64::INFINITY
        }
    }

    /// Check every constant is finite and inside its admissible range: v_max ≥ 0, η > 0,
    /// n ≥ 1, A ≥ 0, damping and stiffness coefficients ≥ 0, c0a + c1a > 0.
    pub fn validate(&self) -> Result<(), DamperError> {
        let all = [
            ("v_max", self.v_max),
            ("c0a", self.c0a),
            ("c0b", self.c0b),
            ("k0", self.k0),
            ("c1a", self.c1a),
            ("c1b", self.c1b),
            ("k1", self.k1),
            ("x0", self.x0),
            ("alpha_a", self.alpha_a),
            ("alpha_b", self.alpha_b),
            ("alpha_c", self.alpha_c),
            ("gamma", self.gamma),
            ("beta", self.beta),
            ("A", self.a),
            ("n", self.n),
            ("eta", self.eta),
            ("fc", self.fc),
            ("c_bingham", self.c_bingham),
            ("f0", self.f0),
        ];
        for (name, value) in all {
            if !value.is_finite() {
                return Err(DamperError::invalid(name, value, "must be finite"));
            }
        }
        let non_negative = [
            ("v_max", self.v_max),
            ("c0a", self.c0a),
            ("c0b", self.c0b),
            ("k0", self.k0),
            ("c1a", self.c1a),
            ("c1b", self.c1b),
            ("k1", self.k1),
            ("A", self.a),
            ("c_bingham", self.c_bingham),
        ];
        for (name, value) in non_negative {
            if value < 0.0 {
                return Err(DamperError::invalid(name, value, "must be >= 0"));
            }
        }
        if self.n < 1.0 {
            return Err(DamperError::invalid("n", self.n, "must be >= 1"));
        }
        if self.eta <= 0.0 {
            return Err(DamperError::invalid("eta", self.eta, "must be > 0"));
        }
        if self.c0a + self.c1a <= 0.0 {
            return Err(DamperError::invalid(
                "c1a",
                self.c1a,
                "c0a + c1a must be > 0 (the modified Bouc-Wen model divides by c0 + c1)",
            ));
        }
        Ok(())
    }
}
