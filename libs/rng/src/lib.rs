//! Seeded pseudo-random numbers for simulations and tests, reproducible from one `u64` and
//! without dependencies. Not cryptographic.
//!
//! Two generators, because the workspace's committed results were produced with both:
//! - [`SplitMix64`] (Steele, Lea & Flood 2014): one 64-bit state advanced by a fixed odd
//!   increment, output through a bit mixer;
//! - [`Xoshiro256StarStar`] (Blackman & Vigna 2018): 256 bits of state, filled from the seed
//!   with four SplitMix64 outputs.
//!
//! On top of either ([`Bits64`]): the two uniform maps from 53 random bits,
//! [`Bits64::unit`] onto `[0, 1)` and [`Bits64::unit_open0`] onto `(0, 1]` (safe for `ln`),
//! and [`NormalPairs`], Box–Muller normals that use both values of each pair.

/// A source of 64 random bits at a time.
pub trait Bits64 {
    /// The next 64 random bits.
    fn next_u64(&mut self) -> u64;

    /// Uniform in `[0, 1)`: the top 53 bits `k`, as `k / 2^53`.
    fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / TWO_POW_53
    }

    /// Uniform in `(0, 1]`: the top 53 bits `k`, as `(k + 1) / 2^53`.
    fn unit_open0(&mut self) -> f64 {
        ((self.next_u64() >> 11) as f64 + 1.0) / TWO_POW_53
    }
}

/// A generator whose whole sequence is fixed by a seed.
pub trait FromSeed {
    /// The generator for `seed`.
    fn from_seed(seed: u64) -> Self;
}

const TWO_POW_53: f64 = (1u64 << 53) as f64;

/// SplitMix64: the state is the seed; each output adds [`SplitMix64::GAMMA`] to the state
/// and mixes it.
#[derive(Debug, Clone, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct SplitMix64 {
    state: u64,
}

impl SplitMix64 {
    /// The increment of the state (2^64 / φ, odd).
    pub const GAMMA: u64 = 0x9E37_79B9_7F4A_7C15;

    /// The generator whose state starts at `seed`.
    pub const fn new(seed: u64) -> Self {
        Self { state: seed }
    }
}

impl Bits64 for SplitMix64 {
    fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(Self::GAMMA);
        let mut z = self.state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
}

impl FromSeed for SplitMix64 {
    fn from_seed(seed: u64) -> Self {
        Self::new(seed)
    }
}

/// xoshiro256**: state from four SplitMix64 outputs of the seed.
#[derive(Debug, Clone, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct Xoshiro256StarStar {
    s: [u64; 4],
}

impl Xoshiro256StarStar {
    /// The generator seeded through `SplitMix64::new(seed)`.
    pub fn new(seed: u64) -> Self {
        let mut sm = SplitMix64::new(seed);
        Self {
            s: [sm.next_u64(), sm.next_u64(), sm.next_u64(), sm.next_u64()],
        }
    }
}

impl Bits64 for Xoshiro256StarStar {
    fn next_u64(&mut self) -> u64 {
        let s = &mut self.s;
        let result = s[1].wrapping_mul(5).rotate_left(7).wrapping_mul(9);
        let t = s[1] << 17;
        s[2] ^= s[0];
        s[3] ^= s[1];
        s[1] ^= s[2];
        s[0] ^= s[3];
        s[2] ^= t;
        s[3] = s[3].rotate_left(45);
        result
    }
}

impl FromSeed for Xoshiro256StarStar {
    fn from_seed(seed: u64) -> Self {
        Self::new(seed)
    }
}

/// Standard normals by Box–Muller from two [`Bits64::unit_open0`] draws `u1`, `u2`:
/// `r = √(−2 ln u1)`, `θ = 2π u2`; returns `r cos θ` and keeps `r sin θ` for the next call.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct NormalPairs<R> {
    bits: R,
    spare: Option<f64>,
}

impl<R: FromSeed + Bits64> NormalPairs<R> {
    /// Normals from the generator of `seed`.
    pub fn new(seed: u64) -> Self {
        Self::from_bits(R::from_seed(seed))
    }
}

impl<R: Bits64> NormalPairs<R> {
    /// Normals from `bits`.
    pub fn from_bits(bits: R) -> Self {
        Self { bits, spare: None }
    }

    /// The next 64 bits of the generator underneath (a kept normal stays kept).
    pub fn next_u64(&mut self) -> u64 {
        self.bits.next_u64()
    }

    /// Uniform in `(0, 1]` ([`Bits64::unit_open0`]).
    pub fn uniform(&mut self) -> f64 {
        self.bits.unit_open0()
    }

    /// A standard normal.
    pub fn normal(&mut self) -> f64 {
        if let Some(z) = self.spare.take() {
            return z;
        }
        let (u1, u2) = (self.uniform(), self.uniform());
        let r = (-2.0 * u1.ln()).sqrt();
        let theta = 2.0 * std::f64::consts::PI * u2;
        self.spare = Some(r * theta.sin());
        r * theta.cos()
    }
}
