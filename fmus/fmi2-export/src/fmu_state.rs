//! FMU states (`fmi2GetFMUstate`, `fmi2SetFMUstate`, `fmi2FreeFMUstate`; serialisation in
//! [`crate::state_codec`]): a copy of everything that defines an instance's future, so that
//! a master can save an instance before a communication step and roll it back to repeat
//! the step (iterative co-simulation schemes, FMI 2.0 §2.1.8).
//!
//! # What a model does
//! A model opts in with the associated constant [`Fmi2Model::FMU_STATE`]:
//!
//! ```ignore
//! impl Fmi2Model for MyModel {
//!     // Clone: canGetAndSetFMUstate = true
//!     const FMU_STATE: Option<FmuStateOps<Self>> = Some(FmuStateOps::CLONE);
//!     // ...
//! }
//! ```
//!
//! The model's `Clone` must be a deep copy of its dynamic state: after
//! `*m = saved.clone()` the model must compute, from the same calls, bit for bit what it
//! computed after the snapshot was taken. Read-only data behind an `Arc` (records,
//! designs) may be shared by the copies. The default, `None`, keeps the six functions
//! refused with fmi2Error ("not supported"); the contract tests read the same constant
//! to check the two capability flags of the model description.
//!
//! # What a state holds
//! The model (cloned), the state-machine state, the experiment set up (start, stop,
//! tolerance) and the clock (communication time, step count, the constant-step or
//! compensated-sum representation of [`crate::clock`]). After `fmi2SetFMUstate(s)` all
//! four are those of the moment `s` was taken, so the instance continues bit-identically
//! to the run from which `s` came, including its state (a state taken in StepComplete
//! and set in Terminated or Error lets the master step again). Not part of a state: the
//! debug-logging settings, the instance name and resource folder, and the strings of the
//! last `fmi2GetString` (they describe the instance, not the simulation).
//!
//! # Rules (FMI 2.0 §2.1.8, and the state table of [`crate::state`])
//! - The three functions are allowed in every state but `Fatal` (and StepInProgress,
//!   which this layer never enters).
//! - `fmi2GetFMUstate(c, s)`: `s` must not be null. `*s == NULL` allocates a new state;
//!   a non-null `*s` must be a live state of this instance and is overwritten in place
//!   (its allocations are reused: [`FmuStateOps::restore`]).
//! - `fmi2SetFMUstate(c, s)`: `s` must be a live state of this instance (after
//!   `fmi2DeSerializeFMUstate` on `c`, a state made from the bytes of any instance of the
//!   same FMU is one). The state stays valid and may be set again.
//! - `fmi2FreeFMUstate(c, s)`: `s` must not be null; `*s == NULL` is a no-op (fmi2OK,
//!   nothing written); otherwise the state is freed and `*s` set to NULL.
//!
//! # Checks on a state pointer
//! A state is a `Box` whose first fields are a header: a magic number (overwritten when
//! the state is freed), a tag of the FMU type (a hash of its GUID and model identifier)
//! and the id of the instance that owns it ([`crate::instance::Instance::id`], unique in
//! the process). A null or misaligned pointer, a wrong magic (garbage, a freed state), a
//! state of another FMU or of another instance is refused with fmi2Error and a log line
//! saying which, and nothing is touched. As for components, a dangling pointer whose
//! memory was reused cannot be detected in general; it is the importer's duty not to pass
//! one.

use crate::clock::Clock;
use crate::ffi::fmi2FMUstate;
use crate::instance::{rejected, Fail, Instance};
use crate::model::{Experiment, Fmi2Model};
use crate::state::State;

const MAGIC_LIVE: u64 = 0x464d_4932_5354_4154; // "FMI2STAT"
const MAGIC_FREED: u64 = 0x464d_4932_5346_5245; // "FMI2SFRE"

/// How a model's FMU state is copied (and, optionally, serialised): see the module docs.
pub struct FmuStateOps<M> {
    /// A deep copy of the model (for a new state, or to set a state).
    pub snapshot: fn(&M) -> M,
    /// Overwrite `dst` with a copy of `src`, reusing `dst`'s allocations where possible
    /// (`Clone::clone_from`).
    pub restore: fn(&mut M, &M),
    /// Serialisation (`canSerializeFMUstate`); `None` refuses the three functions.
    pub codec: Option<crate::state_codec::ModelCodec<M>>,
}

impl<M: Clone> FmuStateOps<M> {
    /// Get/set by `Clone`, no serialisation.
    pub const CLONE: Self = Self {
        snapshot: M::clone,
        restore: M::clone_from,
        codec: None,
    };
}

/// Whether the model supports get/set (`canGetAndSetFMUstate`).
pub const fn can_get_and_set<M: Fmi2Model>() -> bool {
    M::FMU_STATE.is_some()
}

/// Whether the model supports serialisation (`canSerializeFMUstate`).
pub const fn can_serialize<M: Fmi2Model>() -> bool {
    matches!(&M::FMU_STATE, Some(FmuStateOps { codec: Some(_), .. }))
}

/// FNV-1a (64 bit) of `bytes`, continuing from `h`.
const fn fnv1a(mut h: u64, bytes: &[u8]) -> u64 {
    let mut i = 0;
    while i < bytes.len() {
        h ^= bytes[i] as u64;
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
        i += 1;
    }
    h
}

/// The tag of the FMU type `M` in a state's header: FNV-1a of GUID and model identifier.
pub const fn type_tag<M: Fmi2Model>() -> u64 {
    let h = fnv1a(0xcbf2_9ce4_8422_2325, M::GUID.as_bytes());
    fnv1a(fnv1a(h, b"\0"), M::MODEL_IDENTIFIER.as_bytes())
}

/// The fixed prefix of every state of every model type.
#[repr(C)]
#[derive(Debug, Clone, Copy)]
struct Header {
    magic: u64,
    type_tag: u64,
    owner: u64,
}

/// One saved FMU state (behind an `fmi2FMUstate`).
#[repr(C)]
pub struct Saved<M> {
    header: Header,
    pub state: State,
    pub experiment: Option<Experiment>,
    pub clock: Clock,
    pub model: M,
}

impl<M: Fmi2Model> Saved<M> {
    /// A state with these parts, owned by instance `owner`.
    pub fn new(
        owner: u64,
        state: State,
        experiment: Option<Experiment>,
        clock: Clock,
        model: M,
    ) -> Self {
        Self {
            header: Header {
                magic: MAGIC_LIVE,
                type_tag: type_tag::<M>(),
                owner,
            },
            state,
            experiment,
            clock,
            model,
        }
    }

    /// Mark as freed (just before the box is dropped).
    fn retire(&mut self) {
        self.header.magic = MAGIC_FREED;
    }
}

/// The ops of `M`, or the refusal of a model that has none.
pub fn ops<M: Fmi2Model>() -> Result<&'static FmuStateOps<M>, Fail> {
    // A promoted constant: `M::FMU_STATE` is a const, so the reference is 'static.
    match const { &M::FMU_STATE } {
        Some(ops) => Ok(ops),
        None => rejected("not supported (canGetAndSetFMUstate is false)"),
    }
}

/// The state behind `s`, after the checks of the module docs against `inst`.
///
/// # Safety
/// `s` is null, garbage that is readable for a state header (24 bytes) when it is aligned, or a state
/// made by this layer (live or freed, of any model type) whose memory was not reused.
pub unsafe fn checked<'a, M: Fmi2Model>(
    inst: &Instance<M>,
    s: fmi2FMUstate,
) -> Result<&'a mut Saved<M>, Fail> {
    let h = s as *mut Header;
    if h.is_null() {
        return rejected("the FMU state is NULL");
    }
    if !h.is_aligned() {
        return rejected(format!("{s:p} is not an FMU state (misaligned)"));
    }
    // SAFETY: per the contract above.
    let header = unsafe { *h };
    match header.magic {
        MAGIC_LIVE => {}
        MAGIC_FREED => return rejected(format!("the FMU state {s:p} was freed")),
        _ => return rejected(format!("{s:p} is not an FMU state (wrong magic number)")),
    }
    if header.type_tag != type_tag::<M>() {
        return rejected(format!(
            "the FMU state {s:p} belongs to another FMU, not to {} {}",
            M::MODEL_IDENTIFIER,
            M::GUID
        ));
    }
    if header.owner != inst.id {
        return rejected(format!(
            "the FMU state {s:p} belongs to another instance (states are per instance; \
             serialise it and deserialise it on this one to move it)"
        ));
    }
    // SAFETY: magic and type tag say this is a live `Saved<M>`.
    Ok(unsafe { &mut *(s as *mut Saved<M>) })
}

/// A new boxed state of `inst` as an `fmi2FMUstate`.
pub fn boxed<M: Fmi2Model>(saved: Saved<M>) -> fmi2FMUstate {
    Box::into_raw(Box::new(saved)) as fmi2FMUstate
}

/// Free a state that passed [`checked`].
///
/// # Safety
/// `saved` came from [`boxed`] and is not used afterwards.
pub unsafe fn free<M: Fmi2Model>(saved: &mut Saved<M>) {
    saved.retire();
    // SAFETY: per the contract, the pointer came from Box::into_raw in `boxed`.
    drop(unsafe { Box::from_raw(saved as *mut Saved<M>) });
}

/// What [`forged_header`] imitates.
#[doc(hidden)]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Forged {
    /// The header of a freed state of `M`.
    Freed,
    /// The header of a live state of another FMU type.
    OtherFmu,
}

/// An aligned buffer that starts like a state header (for the conformance suite's
/// misuse checks: a real freed state cannot be read without undefined behaviour, and a
/// state of another FMU type needs a second model in the process).
#[doc(hidden)]
pub fn forged_header<M: Fmi2Model>(kind: Forged) -> [u64; 16] {
    let mut buf = [0u64; 16];
    let (magic, tag) = match kind {
        Forged::Freed => (MAGIC_FREED, type_tag::<M>()),
        Forged::OtherFmu => (MAGIC_LIVE, type_tag::<M>() ^ 1),
    };
    buf[0] = magic;
    buf[1] = tag;
    buf
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_header_is_the_first_field_of_every_state() {
        assert_eq!(std::mem::offset_of!(Saved<u64>, header), 0);
        assert_eq!(std::mem::offset_of!(Header, magic), 0);
        assert_eq!(std::mem::offset_of!(Header, type_tag), 8);
        assert!(std::mem::size_of::<[u64; 16]>() >= std::mem::size_of::<Header>());
    }

    #[test]
    fn fnv1a_matches_the_published_test_vectors() {
        // FNV-1a 64: "" → cbf29ce484222325, "a" → af63dc4c8601ec8c.
        assert_eq!(fnv1a(0xcbf2_9ce4_8422_2325, b""), 0xcbf2_9ce4_8422_2325);
        assert_eq!(fnv1a(0xcbf2_9ce4_8422_2325, b"a"), 0xaf63_dc4c_8601_ec8c);
    }
}
