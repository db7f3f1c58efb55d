//! Serialised-state checks of [`super::misuse_suite`] (models with `canSerializeFMUstate`):
//!
//! - round trips: serialise a state at t_k (twice: same size, same bytes), deserialise it
//!   on the same instance (into a new state and over an existing one) and set it → the
//!   run from t_k is bit-identical; the same into a *fresh* instance of the FMU (still in
//!   Instantiated: the state brings StepComplete, the clock and the model);
//! - misuse: NULL state, size, buffer and byte pointers; a size one too small or too
//!   large; empty, truncated and corrupted bytes; bytes with another FMU's GUID or another
//!   format version (valid checksum, so the check itself is reached); deserialising over
//!   a state of another instance → fmi2Error with a log line, nothing written.

use std::ptr::null_mut;

use super::misuse::Checker;
use super::misuse_state::{free_state, get_state, run_steps, same, set_state};
use super::oracle::Phase;
use crate::ffi::*;
use crate::fmu_state::can_serialize;
use crate::model::Fmi2Model;

/// The bytes of state `s` of `c`, through both calls.
fn serialize<M: Fmi2Model>(
    ck: &mut Checker<M>,
    c: fmi2Component,
    s: fmi2FMUstate,
    what: &str,
) -> Vec<u8> {
    let f = ck.h.f;
    let mut size = usize::MAX;
    // SAFETY: `c` is live, `s` a state of it, the buffer has `size` bytes.
    unsafe {
        ck.ok(
            &format!("fmi2SerializedFMUstateSize {what}"),
            (f.serialized_fmu_state_size)(c, s, &mut size),
        );
        let mut buf = vec![0u8; size];
        ck.ok(
            &format!("fmi2SerializeFMUstate {what}"),
            (f.serialize_fmu_state)(c, s, buf.as_mut_ptr().cast(), size),
        );
        buf
    }
}

/// Deserialise `bytes` on `c` into `*s` (NULL: a new state).
fn deserialize<M: Fmi2Model>(
    ck: &mut Checker<M>,
    c: fmi2Component,
    bytes: &[u8],
    s: &mut fmi2FMUstate,
    what: &str,
) {
    // SAFETY: `c` is live, `bytes` valid for its length, `s` a valid out pointer.
    let st = unsafe { (ck.h.f.de_serialize_fmu_state)(c, bytes.as_ptr().cast(), bytes.len(), s) };
    ck.ok(&format!("fmi2DeSerializeFMUstate {what}"), st);
    ck.report.checks += 1;
    assert!(
        !s.is_null(),
        "conformance: fmi2DeSerializeFMUstate {what}: NULL state"
    );
}

/// All serialisation checks; skipped for a model without `canSerializeFMUstate`.
pub(super) fn serialized_states<M: Fmi2Model>(ck: &mut Checker<M>) {
    if !can_serialize::<M>() {
        ck.report
            .skipped
            .push("serialised FMU states (the model declares no support)".into());
        return;
    }
    let bytes = round_trips(ck);
    misuse(ck, &bytes);
}

fn round_trips<M: Fmi2Model>(ck: &mut Checker<M>) -> Vec<u8> {
    let c = ck.instance_in(Phase::StepComplete, 0.0, None);
    run_steps(ck, c, 0, 3, "before the state");
    let mut s = null_mut();
    get_state(ck, c, &mut s, "fmi2GetFMUstate at t_3");
    let bytes = serialize(ck, c, s, "of the state at t_3");
    let again = serialize(ck, c, s, "of the state at t_3, again");
    ck.report.checks += 1;
    assert!(
        bytes == again,
        "conformance: two serialisations of one state differ"
    );
    let first = run_steps(ck, c, 3, 6, "after the state");

    // Same instance, a new state from the bytes.
    let mut d = null_mut();
    deserialize(ck, c, &bytes, &mut d, "into a new state");
    set_state(ck, c, d, "fmi2SetFMUstate (deserialised)");
    let back = run_steps(ck, c, 3, 6, "after setting the deserialised state");
    same(ck, &first, &back, "serialise → deserialise → set");
    // Over an existing state (the original one, now moved to t_9 first).
    get_state(ck, c, &mut s, "fmi2GetFMUstate over the state, at t_9");
    deserialize(ck, c, &bytes, &mut s, "over an existing state");
    set_state(
        ck,
        c,
        s,
        "fmi2SetFMUstate (deserialised over an existing state)",
    );
    let over = run_steps(ck, c, 3, 6, "after the state deserialised in place");
    same(
        ck,
        &first,
        &over,
        "deserialise over an existing state → set",
    );
    let re = serialize(ck, c, d, "of the deserialised state");
    ck.report.checks += 1;
    assert!(
        re == bytes,
        "conformance: a deserialised state serialises to other bytes"
    );
    free_state(ck, c, &mut d, "fmi2FreeFMUstate (deserialised)");
    free_state(ck, c, &mut s, "fmi2FreeFMUstate");

    // A fresh instance of the same FMU, still in Instantiated.
    let fresh = ck.h.instantiate();
    let mut e = null_mut();
    deserialize(ck, fresh, &bytes, &mut e, "on a fresh instance");
    set_state(ck, fresh, e, "fmi2SetFMUstate on a fresh instance");
    let moved = run_steps(ck, fresh, 3, 6, "on the fresh instance");
    same(
        ck,
        &first,
        &moved,
        "serialise → deserialise on a fresh instance → set",
    );
    free_state(ck, fresh, &mut e, "fmi2FreeFMUstate on the fresh instance");
    ck.h.free(fresh);
    ck.h.free(c);
    bytes
}

/// `bytes` with the checksum (last 8 bytes) recomputed.
fn resealed(mut bytes: Vec<u8>) -> Vec<u8> {
    let n = bytes.len() - 8;
    let sum = crate::state_codec::checksum(&bytes[..n]);
    bytes[n..].copy_from_slice(&sum.to_le_bytes());
    bytes
}

fn misuse<M: Fmi2Model>(ck: &mut Checker<M>, good: &[u8]) {
    let f = ck.h.f;
    let c = ck.instance_in(Phase::StepComplete, 0.0, None);
    let other = ck.instance_in(Phase::StepComplete, 0.0, None);
    let mut s = null_mut();
    get_state(ck, c, &mut s, "fmi2GetFMUstate");
    let mut size = 0usize;
    // SAFETY (every call): `c`, `other` live; pointers NULL or valid for the lengths given.
    unsafe {
        ck.ok(
            "fmi2SerializedFMUstateSize",
            (f.serialized_fmu_state_size)(c, s, &mut size),
        );
        ck.error("fmi2SerializedFMUstateSize(NULL state)", || {
            (f.serialized_fmu_state_size)(c, null_mut(), &mut size)
        });
        ck.error("fmi2SerializedFMUstateSize(size NULL)", || {
            (f.serialized_fmu_state_size)(c, s, null_mut())
        });
        let mut buf = vec![0u8; size + 1];
        ck.error("fmi2SerializeFMUstate(NULL state)", || {
            (f.serialize_fmu_state)(c, null_mut(), buf.as_mut_ptr().cast(), size)
        });
        ck.error("fmi2SerializeFMUstate(NULL buffer)", || {
            (f.serialize_fmu_state)(c, s, null_mut(), size)
        });
        for (n, what) in [
            (size - 1, "one byte too small"),
            (size + 1, "one byte too large"),
        ] {
            ck.error(&format!("fmi2SerializeFMUstate(size {what})"), || {
                (f.serialize_fmu_state)(c, s, buf.as_mut_ptr().cast(), n)
            });
        }
        ck.report.checks += 1;
        assert!(
            buf.iter().all(|&b| b == 0),
            "conformance: a refused fmi2SerializeFMUstate wrote bytes"
        );

        let mut d: fmi2FMUstate = null_mut();
        ck.error("fmi2DeSerializeFMUstate(NULL bytes)", || {
            (f.de_serialize_fmu_state)(c, std::ptr::null(), good.len(), &mut d)
        });
        ck.error("fmi2DeSerializeFMUstate(NULL state pointer)", || {
            (f.de_serialize_fmu_state)(c, good.as_ptr().cast(), good.len(), null_mut())
        });
        let mut corrupted = good.to_vec();
        let mid = corrupted.len() / 2;
        corrupted[mid] ^= 0x10;
        let mut other_guid = good.to_vec();
        other_guid[16] ^= 0x01; // first GUID byte (after magic, version, length)
        let mut version = good.to_vec();
        version[8] = version[8].wrapping_add(1);
        let mut bad_magic = good.to_vec();
        bad_magic[0] ^= 0xff;
        let cases: Vec<(&str, Vec<u8>)> = vec![
            ("no bytes", Vec::new()),
            ("8 garbage bytes", vec![0x5a; 8]),
            (
                "the bytes truncated by one",
                good[..good.len() - 1].to_vec(),
            ),
            (
                "the first half of the bytes",
                good[..good.len() / 2].to_vec(),
            ),
            ("the bytes with one more", [good, &[0]].concat()),
            ("one corrupted byte", corrupted),
            ("another FMU's GUID", resealed(other_guid)),
            ("another format version", resealed(version)),
            ("a wrong magic", resealed(bad_magic)),
            (
                "random bytes of the right length",
                (0..good.len()).map(|i| (i * 131 % 251) as u8).collect(),
            ),
        ];
        for (what, bytes) in &cases {
            ck.error(&format!("fmi2DeSerializeFMUstate({what})"), || {
                (f.de_serialize_fmu_state)(c, bytes.as_ptr().cast(), bytes.len(), &mut d)
            });
            ck.report.checks += 1;
            assert!(
                d.is_null(),
                "conformance: a refused fmi2DeSerializeFMUstate({what}) wrote a state"
            );
        }
        // Over a state of another instance: refused, that state untouched.
        let mut theirs = null_mut();
        get_state(
            ck,
            other,
            &mut theirs,
            "fmi2GetFMUstate of the other instance",
        );
        let before = theirs;
        ck.error(
            "fmi2DeSerializeFMUstate(over a state of another instance)",
            || (f.de_serialize_fmu_state)(c, good.as_ptr().cast(), good.len(), &mut theirs),
        );
        ck.report.checks += 1;
        assert_eq!(
            theirs, before,
            "a refused fmi2DeSerializeFMUstate changed *FMUstate"
        );
        ck.error(
            "fmi2SerializedFMUstateSize(a state of another instance)",
            || (f.serialized_fmu_state_size)(c, theirs, &mut size),
        );
        free_state(ck, other, &mut theirs, "fmi2FreeFMUstate by its owner");
    }
    free_state(ck, c, &mut s, "fmi2FreeFMUstate");
    run_steps(ck, c, 0, 2, "after refused serialisation calls");
    ck.h.free(other);
    ck.h.free(c);
}
