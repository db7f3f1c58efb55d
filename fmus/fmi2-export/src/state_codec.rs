//! Serialised FMU states (`canSerializeFMUstate`): the byte format of
//! `fmi2SerializedFMUstateSize`, `fmi2SerializeFMUstate` and `fmi2DeSerializeFMUstate`.
//!
//! A model opts in with [`FmuStateOps::SERDE`](crate::FmuStateOps::SERDE) (its type is
//! `Clone + serde::Serialize + serde::de::DeserializeOwned`; the model part is encoded with
//! `postcard`, a compact binary serde format: fixed 8-byte little-endian floats, so every
//! f64 round-trips bit for bit, NaN payloads included) or with its own [`ModelCodec`].
//!
//! # Layout (all integers little-endian)
//!
//! | bytes | field |
//! |---|---|
//! | 8 | magic `FMI2FMUS` |
//! | 4 | format version ([`FORMAT_VERSION`]) |
//! | 4 + n | GUID of the FMU (length, UTF-8 bytes) |
//! | 4 + n | model identifier (length, UTF-8 bytes) |
//! | 2 | state-machine state (the bit of [`State`]) |
//! | 1 (+ 8 + 1 (+ 8) + 1 (+ 8)) | experiment: present?; start; stop present?, stop; tolerance present?, tolerance |
//! | … | clock ([`Clock::encode`]) |
//! | 8 + n | model (length, the model codec's bytes) |
//! | 8 | FNV-1a 64 of every byte before it |
//!
//! # Checks when reading
//! In this order, each failure an fmi2Error with a log line naming it: the length is at
//! least that of an empty state; the magic; the format version; the checksum (truncated
//! or corrupted bytes); GUID and model identifier equal to this FMU's (bytes of another
//! FMU); every length field inside the remaining bytes (a bad length is refused before
//! anything is allocated for it); a state-machine state an instance can be in when a
//! state is taken (not StartAndEnd, Fatal or StepInProgress); the model's bytes decode
//! (exactly, nothing left over); nothing after the checksum. A state read from the bytes
//! of any instance of the same FMU continues bit-identically to the instance it was
//! serialised from (the conformance suite checks it in a fresh instance).

use crate::clock::Clock;
use crate::model::{Experiment, Fmi2Model};
use crate::state::State;

/// The first 8 bytes of every serialised state.
pub const MAGIC: [u8; 8] = *b"FMI2FMUS";
/// The version of the layout above; a reader refuses any other.
pub const FORMAT_VERSION: u32 = 1;

/// How a model is written to and read from bytes (the model's part of a serialised state).
pub struct ModelCodec<M> {
    /// Append the model's encoding to `out`.
    pub encode: fn(&M, &mut Vec<u8>) -> Result<(), String>,
    /// Read a model from exactly `bytes`.
    pub decode: fn(&[u8]) -> Result<M, String>,
}

impl<M: serde::Serialize + serde::de::DeserializeOwned> ModelCodec<M> {
    /// The model by serde, encoded with postcard.
    pub const SERDE: Self = Self {
        encode: encode_serde::<M>,
        decode: decode_serde::<M>,
    };
}

fn encode_serde<M: serde::Serialize>(m: &M, out: &mut Vec<u8>) -> Result<(), String> {
    let buf = std::mem::take(out);
    *out = postcard::to_extend(m, buf).map_err(|e| format!("encoding the model: {e}"))?;
    Ok(())
}

fn decode_serde<M: serde::de::DeserializeOwned>(bytes: &[u8]) -> Result<M, String> {
    let (m, rest) =
        postcard::take_from_bytes(bytes).map_err(|e| format!("decoding the model: {e}"))?;
    if !rest.is_empty() {
        return Err(format!(
            "decoding the model: {} bytes left over",
            rest.len()
        ));
    }
    Ok(m)
}

/// The parts of an FMU state that are serialised.
pub struct Parts<'a, M> {
    pub state: State,
    pub experiment: Option<Experiment>,
    pub clock: &'a Clock,
    pub model: &'a M,
}

/// What [`decode`] returns.
pub struct Decoded<M> {
    pub state: State,
    pub experiment: Option<Experiment>,
    pub clock: Clock,
    pub model: M,
}

/// FNV-1a (64 bit).
pub fn checksum(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

/// Little-endian writer helpers.
pub struct Writer<'a>(pub &'a mut Vec<u8>);

impl Writer<'_> {
    pub fn u8(&mut self, x: u8) {
        self.0.push(x);
    }
    pub fn u16(&mut self, x: u16) {
        self.0.extend_from_slice(&x.to_le_bytes());
    }
    pub fn u32(&mut self, x: u32) {
        self.0.extend_from_slice(&x.to_le_bytes());
    }
    pub fn u64(&mut self, x: u64) {
        self.0.extend_from_slice(&x.to_le_bytes());
    }
    pub fn f64(&mut self, x: f64) {
        self.u64(x.to_bits());
    }
    pub fn opt_f64(&mut self, x: Option<f64>) {
        self.u8(x.is_some() as u8);
        if let Some(x) = x {
            self.f64(x);
        }
    }
    fn str(&mut self, s: &str) {
        self.u32(s.len() as u32);
        self.0.extend_from_slice(s.as_bytes());
    }
}

/// A length-checked little-endian reader: every read fails cleanly past the end.
pub struct Reader<'a> {
    bytes: &'a [u8],
    pos: usize,
}

impl<'a> Reader<'a> {
    pub fn new(bytes: &'a [u8]) -> Self {
        Self { bytes, pos: 0 }
    }
    pub fn remaining(&self) -> usize {
        self.bytes.len() - self.pos
    }
    pub fn take(&mut self, n: usize, what: &str) -> Result<&'a [u8], String> {
        if n > self.remaining() {
            return Err(format!(
                "truncated: {what} needs {n} bytes at offset {}, {} left",
                self.pos,
                self.remaining()
            ));
        }
        let s = &self.bytes[self.pos..self.pos + n];
        self.pos += n;
        Ok(s)
    }
    fn array<const N: usize>(&mut self, what: &str) -> Result<[u8; N], String> {
        let mut a = [0u8; N];
        a.copy_from_slice(self.take(N, what)?);
        Ok(a)
    }
    pub fn u8(&mut self, what: &str) -> Result<u8, String> {
        Ok(self.array::<1>(what)?[0])
    }
    pub fn u16(&mut self, what: &str) -> Result<u16, String> {
        self.array(what).map(u16::from_le_bytes)
    }
    pub fn u32(&mut self, what: &str) -> Result<u32, String> {
        self.array(what).map(u32::from_le_bytes)
    }
    pub fn u64(&mut self, what: &str) -> Result<u64, String> {
        self.array(what).map(u64::from_le_bytes)
    }
    pub fn f64(&mut self, what: &str) -> Result<f64, String> {
        self.u64(what).map(f64::from_bits)
    }
    pub fn opt_f64(&mut self, what: &str) -> Result<Option<f64>, String> {
        match self.u8(what)? {
            0 => Ok(None),
            1 => self.f64(what).map(Some),
            b => Err(format!("{what}: presence flag {b} is neither 0 nor 1")),
        }
    }
    /// A length (u32 or u64 as stored) that must fit into the remaining bytes.
    fn len(&mut self, wide: bool, what: &str) -> Result<usize, String> {
        let n = if wide {
            self.u64(what)?
        } else {
            u64::from(self.u32(what)?)
        };
        match usize::try_from(n) {
            Ok(n) if n <= self.remaining() => Ok(n),
            _ => Err(format!(
                "{what}: length {n} exceeds the {} bytes left",
                self.remaining()
            )),
        }
    }
    fn str(&mut self, what: &str) -> Result<&'a str, String> {
        let n = self.len(false, what)?;
        std::str::from_utf8(self.take(n, what)?).map_err(|_| format!("{what} is not UTF-8"))
    }
}

/// The states an FMU state can record (those in which `fmi2GetFMUstate` is allowed).
const RECORDABLE: [State; 7] = [
    State::Instantiated,
    State::InitializationMode,
    State::StepComplete,
    State::StepFailed,
    State::StepCanceled,
    State::Terminated,
    State::Error,
];

/// Serialise `parts` of a state of `M` with the model codec `codec`.
pub fn encode<M: Fmi2Model>(
    parts: &Parts<'_, M>,
    codec: &ModelCodec<M>,
) -> Result<Vec<u8>, String> {
    let mut out = Vec::with_capacity(256);
    let mut w = Writer(&mut out);
    w.0.extend_from_slice(&MAGIC);
    w.u32(FORMAT_VERSION);
    w.str(M::GUID);
    w.str(M::MODEL_IDENTIFIER);
    w.u16(parts.state as u16);
    w.u8(parts.experiment.is_some() as u8);
    if let Some(e) = parts.experiment {
        w.f64(e.start_time);
        w.opt_f64(e.stop_time);
        w.opt_f64(e.tolerance);
    }
    parts.clock.encode(&mut w);
    let mut model = Vec::new();
    (codec.encode)(parts.model, &mut model)?;
    w.u64(model.len() as u64);
    w.0.extend_from_slice(&model);
    let sum = checksum(&out);
    Writer(&mut out).u64(sum);
    Ok(out)
}

/// Read a state of `M` from `bytes` (the checks of the module docs).
pub fn decode<M: Fmi2Model>(bytes: &[u8], codec: &ModelCodec<M>) -> Result<Decoded<M>, String> {
    // magic, version, two empty strings, state, experiment flag, model length, checksum
    const MIN: usize = 8 + 4 + 4 + 4 + 2 + 1 + 8 + 8;
    if bytes.len() < MIN {
        return Err(format!(
            "{} bytes are too few for a serialised FMU state (at least {MIN})",
            bytes.len()
        ));
    }
    if bytes[..8] != MAGIC {
        return Err("not a serialised FMU state of this export layer (wrong magic)".into());
    }
    let mut r = Reader::new(&bytes[8..]);
    let version = r.u32("format version")?;
    if version != FORMAT_VERSION {
        return Err(format!(
            "format version {version}, this FMU reads version {FORMAT_VERSION}"
        ));
    }
    let (body, sum) = bytes.split_at(bytes.len() - 8);
    let stored = u64::from_le_bytes(sum.try_into().unwrap_or_default());
    if checksum(body) != stored {
        return Err("the checksum does not match: the bytes are truncated or corrupted".into());
    }
    let mut r = Reader::new(&body[12..]);
    let guid = r.str("GUID")?;
    let id = r.str("model identifier")?;
    if guid != M::GUID || id != M::MODEL_IDENTIFIER {
        return Err(format!(
            "the bytes are a state of FMU {id} {guid}, not of {} {}",
            M::MODEL_IDENTIFIER,
            M::GUID
        ));
    }
    let bits = r.u16("state")?;
    let state = RECORDABLE
        .into_iter()
        .find(|s| *s as u16 == bits)
        .ok_or_else(|| format!("state bits {bits:#x} are not a state an FMU state records"))?;
    let experiment = match r.u8("experiment flag")? {
        0 => None,
        1 => Some(Experiment {
            start_time: r.f64("start time")?,
            stop_time: r.opt_f64("stop time")?,
            tolerance: r.opt_f64("tolerance")?,
        }),
        b => return Err(format!("experiment flag {b} is neither 0 nor 1")),
    };
    let clock = Clock::decode(&mut r)?;
    let n = r.len(true, "model")?;
    let model_bytes = r.take(n, "model")?;
    if r.remaining() != 0 {
        return Err(format!(
            "{} bytes between the model and the checksum",
            r.remaining()
        ));
    }
    let model = (codec.decode)(model_bytes)?;
    Ok(Decoded {
        state,
        experiment,
        clock,
        model,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_length_beyond_the_bytes_is_refused_before_any_allocation() {
        let mut bytes = u64::MAX.to_le_bytes().to_vec();
        bytes.extend_from_slice(&[0; 16]);
        let e = Reader::new(&bytes).len(true, "model").unwrap_err();
        assert!(e.contains("exceeds the 16 bytes left"), "{e}");
        let mut r = Reader::new(&[1, 2, 3]);
        assert!(r.u32("x").unwrap_err().starts_with("truncated"));
        assert_eq!(r.u8("y").unwrap(), 1, "a failed read consumes nothing");
    }

    #[test]
    fn floats_and_flags_round_trip_bit_for_bit() {
        let mut out = Vec::new();
        let mut w = Writer(&mut out);
        let nan = f64::from_bits(0x7ff8_0000_dead_beef);
        w.f64(nan);
        w.opt_f64(Some(-0.0));
        w.opt_f64(None);
        let mut r = Reader::new(&out);
        assert_eq!(r.f64("a").unwrap().to_bits(), nan.to_bits());
        assert_eq!(
            r.opt_f64("b").unwrap().map(f64::to_bits),
            Some((-0.0f64).to_bits())
        );
        assert_eq!(r.opt_f64("c").unwrap(), None);
        assert_eq!(r.remaining(), 0);
        let e = Reader::new(&[2]).opt_f64("flag").unwrap_err();
        assert!(e.contains("neither 0 nor 1"), "{e}");
    }

    #[test]
    fn the_checksum_is_fnv1a_64() {
        assert_eq!(checksum(b""), 0xcbf2_9ce4_8422_2325);
        assert_eq!(checksum(b"a"), 0xaf63_dc4c_8601_ec8c);
    }
}
