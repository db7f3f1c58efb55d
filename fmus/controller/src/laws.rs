//! Voltage laws (thesis §4.2, §4.4.3) as pure functions of one storey's signals.
//!
//! Notation: `f` measured force of the storey's device group (docs/interface-contract.md sign), `f_c` the
//! desired force of the primary controller, `H` the Heaviside step (H(0) = 0), `V_max` the
//! maximum command voltage. Every law returns a voltage in [0, V_max].
//!
//! | code | law | equation |
//! |---|---|---|
//! | 0 | passive-off | v = 0 |
//! | 1 | passive-on | v = V_max |
//! | 2 | clipped-optimal (COC) | v = V_max H((f_c − f) f) (4.19) |
//! | 3 | modified clipped-optimal (MCOC) | v = V_c H((f_c − f) f), V_c = min(μ\|f_c\|, V_max), μ = V_max/f_max (4.20, 4.21) |
//! | 4 | MaxMin | (4.41) with f_min, f_max from a forward damper model |
//! | 5 | TSKInv | inverse TSK model of the desired force ([`crate::tsk`]) |
//! | 6 | Lyapunov | v = V_max H(−x̂ᵀ P B_i f) (4.7) |
//! | 7 | decentralised bang-bang | v = V_max H(−(ẋ + Γẋ_g)ᵀΛ_i f) (4.10) |
//! | 8 | maximum energy dissipation | v = V_max H(−ẋᵀΛ_i f) (4.13) |
//! | 9 | modulated homogeneous friction | v = V_max H(g_n\|P\[Δ\]\| − \|f\|) (4.16, 4.17) |
//! | 10 | signum | v = v_Sign1 · v_Sign2 (4.22, 4.23) |
//! | 11 | active | ideal actuators: f_act = clip(f_c, ±f_cap), v = 0 |
//!
//! With Λ_i the storey-i force location (−1 on floor i, +1 on floor i−1):
//! `−(ẋ + Γẋ_g)ᵀΛ_i = dv_i` for i ≥ 2 and `ẋ_1 + ẋ_g` (absolute floor-1 velocity) for i = 1;
//! `−ẋᵀΛ_i = dv_i` for every i. So 4.10 and 4.13 differ only in storey 1 ([`dissipative`]
//! takes that velocity `w`).

/// Law codes of the `law` parameter.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Law {
    PassiveOff = 0,
    PassiveOn = 1,
    Coc = 2,
    Mcoc = 3,
    MaxMin = 4,
    TskInv = 5,
    Lyapunov = 6,
    BangBang = 7,
    MaxEnergy = 8,
    Mhf = 9,
    Signum = 10,
    Active = 11,
}

impl Law {
    pub const ALL: [Law; 12] = [
        Law::PassiveOff,
        Law::PassiveOn,
        Law::Coc,
        Law::Mcoc,
        Law::MaxMin,
        Law::TskInv,
        Law::Lyapunov,
        Law::BangBang,
        Law::MaxEnergy,
        Law::Mhf,
        Law::Signum,
        Law::Active,
    ];

    pub fn from_code(code: i32) -> Option<Law> {
        Law::ALL.iter().copied().find(|l| *l as i32 == code)
    }

    pub fn name(self) -> &'static str {
        match self {
            Law::PassiveOff => "passive-off",
            Law::PassiveOn => "passive-on",
            Law::Coc => "coc",
            Law::Mcoc => "mcoc",
            Law::MaxMin => "maxmin",
            Law::TskInv => "tskinv",
            Law::Lyapunov => "lyapunov",
            Law::BangBang => "bang-bang",
            Law::MaxEnergy => "max-energy",
            Law::Mhf => "mhf",
            Law::Signum => "signum",
            Law::Active => "active",
        }
    }

    pub fn from_name(name: &str) -> Option<Law> {
        Law::ALL.iter().copied().find(|l| l.name() == name)
    }
}

/// Heaviside step, H(x) = 1 for x > 0, else 0.
pub fn heaviside(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else {
        0.0
    }
}

/// COC, eq. 4.19.
pub fn coc(v_max: f64, f_c: f64, f: f64) -> f64 {
    v_max * heaviside((f_c - f) * f)
}

/// MCOC, eq. 4.20–4.21; `f_max` is the capacity of the storey's device group.
pub fn mcoc(v_max: f64, f_max: f64, f_c: f64, f: f64) -> f64 {
    let vc = if f_c.abs() <= f_max {
        v_max / f_max * f_c.abs()
    } else {
        v_max
    };
    vc * heaviside((f_c - f) * f)
}

/// MaxMin, eq. 4.41 (verbatim: magnitudes only).
pub fn maxmin(v_max: f64, f_d: f64, f_min: f64, f_max: f64) -> f64 {
    let (fd, lo, hi) = (f_d.abs(), f_min.abs(), f_max.abs());
    if fd >= hi {
        v_max
    } else if fd > lo && hi > lo {
        v_max * (fd - lo) / (hi - lo)
    } else {
        0.0
    }
}

/// Lyapunov, eq. 4.7, with `s = −x̂ᵀ P B_i` (B_i the storey-i force column).
pub fn lyapunov(v_max: f64, s: f64, f: f64) -> f64 {
    v_max * heaviside(s * f)
}

/// Decentralised bang-bang (4.10) and maximum energy dissipation (4.13):
/// `v = V_max H(w f)` with `w` the velocity of the module docs.
pub fn dissipative(v_max: f64, w: f64, f: f64) -> f64 {
    v_max * heaviside(w * f)
}

/// Modulated homogeneous friction, eq. 4.16–4.17: `f_n = g_n |peak|`.
pub fn mhf(v_max: f64, g_n: f64, peak: f64, f: f64) -> f64 {
    v_max * heaviside(g_n * peak.abs() - f.abs())
}

fn sgn(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        0.0
    }
}

/// v_Sign1 of eq. 4.23: `(V_max/2N) Σ_{j=0}^{N−1} (sgn([f_c − (1 + Kj) f] f) + 1)`.
pub fn signum1(v_max: f64, n: u32, k: f64, f_c: f64, f: f64) -> f64 {
    let s: f64 = (0..n)
        .map(|j| sgn((f_c - (1.0 + k * f64::from(j)) * f) * f) + 1.0)
        .sum();
    v_max / (2.0 * f64::from(n)) * s
}

/// Signum controller, eq. 4.22–4.23: `v = v_Sign1 · v_Sign2`, where v_Sign2 = 0 when
/// v_Sign1 has reached V_max while the force magnitude decreases (f ḟ < 0, Fig. 4.5), else 1.
pub fn signum(v_max: f64, n: u32, k: f64, f_c: f64, f: f64, f_dot: f64) -> f64 {
    let v1 = signum1(v_max, n, k, f_c, f);
    let v2 = if v1 >= v_max && f * f_dot < 0.0 {
        0.0
    } else {
        1.0
    };
    v1 * v2
}

/// Active: the ideal actuator force, clipped to ±`f_cap`.
pub fn active(f_c: f64, f_cap: f64) -> f64 {
    f_c.clamp(-f_cap, f_cap)
}

/// The one factor `s = min(1, min_i n_i f_cap / |f_c,i|)` over the storeys with devices that
/// brings the most loaded storey's demand `f_c,i` to its capacity `n_i f_cap` and keeps the
/// ratios of the others (1 when no storey is over its capacity).
pub fn active_scale(f_c: &[f64], n_dev: &[u32], f_cap: f64) -> f64 {
    f_c.iter()
        .zip(n_dev)
        .filter(|(_, &n)| n > 0)
        .map(|(f, &n)| {
            let cap = f64::from(n) * f_cap;
            if f.abs() > cap {
                cap / f.abs()
            } else {
                1.0
            }
        })
        .fold(1.0, f64::min)
}
