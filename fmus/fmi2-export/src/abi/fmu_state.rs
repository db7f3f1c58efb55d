//! `fmi2GetFMUstate`, `fmi2SetFMUstate`, `fmi2FreeFMUstate` (rules and checks in
//! [`crate::fmu_state`]) and `fmi2SerializedFMUstateSize`, `fmi2SerializeFMUstate`,
//! `fmi2DeSerializeFMUstate` (format and checks in [`crate::state_codec`]).
//!
//! Serialisation rules: the state must be a live state of the instance (as for
//! `fmi2SetFMUstate`); `size` of `fmi2SerializeFMUstate` must be exactly the one
//! `fmi2SerializedFMUstateSize` returned (the bytes are computed once per state and kept
//! until the state is overwritten or freed); `fmi2DeSerializeFMUstate` reads exactly `size`
//! bytes and, like `fmi2GetFMUstate`, allocates a new state for `*s == NULL` and overwrites
//! a state of this instance otherwise. A refused call writes nothing.

use crate::ffi::*;
use crate::fmu_state::{self, Saved};
use crate::instance::{call, rejected, Fail, Success};
use crate::model::Fmi2Model;
use crate::state::Func;
use crate::state_codec::{self, ModelCodec, Parts};

/// `fmi2GetFMUstate`.
///
/// # Safety
/// See [`crate::abi`]; a non-null `*s` is null, or a state of this FMU.
pub unsafe fn get_fmu_state<M: Fmi2Model>(c: fmi2Component, s: *mut fmi2FMUstate) -> fmi2Status {
    unsafe {
        call::<M>(c, Func::GetFMUstate, |inst| {
            let ops = fmu_state::ops::<M>()?;
            if s.is_null() {
                return rejected("the FMUstate pointer is NULL");
            }
            let Some(model) = inst.model.as_ref() else {
                return rejected("no model: the last fmi2Reset failed");
            };
            if (*s).is_null() {
                let saved = Saved::new(
                    inst.id,
                    inst.state,
                    inst.experiment,
                    inst.clock.clone(),
                    (ops.snapshot)(model),
                );
                *s = fmu_state::boxed(saved);
            } else {
                let saved = fmu_state::checked::<M>(inst, *s)?;
                (ops.restore)(&mut saved.model, model);
                saved.state = inst.state;
                saved.experiment = inst.experiment;
                saved.clock.clone_from(&inst.clock);
                saved.bytes = None;
            }
            Ok(Success::Ok)
        })
    }
}

/// `fmi2SetFMUstate`.
///
/// # Safety
/// See [`crate::abi`]; `s` is null or a state of this FMU.
pub unsafe fn set_fmu_state<M: Fmi2Model>(c: fmi2Component, s: fmi2FMUstate) -> fmi2Status {
    unsafe {
        call::<M>(c, Func::SetFMUstate, |inst| {
            let ops = fmu_state::ops::<M>()?;
            let saved = fmu_state::checked::<M>(inst, s)?;
            match inst.model.as_mut() {
                Some(model) => (ops.restore)(model, &saved.model),
                None => inst.model = Some((ops.snapshot)(&saved.model)),
            }
            inst.state = saved.state;
            inst.experiment = saved.experiment;
            inst.clock.clone_from(&saved.clock);
            Ok(Success::Ok)
        })
    }
}

/// `fmi2FreeFMUstate`.
///
/// # Safety
/// See [`crate::abi`]; a non-null `*s` is null or a state of this FMU.
pub unsafe fn free_fmu_state<M: Fmi2Model>(c: fmi2Component, s: *mut fmi2FMUstate) -> fmi2Status {
    unsafe {
        call::<M>(c, Func::FreeFMUstate, |inst| {
            fmu_state::ops::<M>()?;
            if s.is_null() {
                return rejected("the FMUstate pointer is NULL");
            }
            if (*s).is_null() {
                return Ok(Success::Ok);
            }
            let saved = fmu_state::checked::<M>(inst, *s)?;
            fmu_state::free(saved);
            *s = std::ptr::null_mut();
            Ok(Success::Ok)
        })
    }
}

/// The model codec of `M`, or the refusal of a model without serialisation.
fn codec<M: Fmi2Model>() -> Result<&'static ModelCodec<M>, Fail> {
    match fmu_state::ops::<M>()?.codec.as_ref() {
        Some(c) => Ok(c),
        None => rejected("not supported (canSerializeFMUstate is false)"),
    }
}

/// The serialised bytes of `saved`, computed on first use.
fn bytes_of<M: Fmi2Model>(saved: &mut Saved<M>) -> Result<&[u8], Fail> {
    if saved.bytes.is_none() {
        let parts = Parts {
            state: saved.state,
            experiment: saved.experiment,
            clock: &saved.clock,
            model: &saved.model,
        };
        saved.bytes = Some(state_codec::encode(&parts, codec::<M>()?).map_err(Fail::Rejected)?);
    }
    Ok(saved.bytes.as_deref().unwrap_or_default())
}

/// `fmi2SerializedFMUstateSize`.
///
/// # Safety
/// See [`crate::abi`]; `s` is null or a state of this FMU.
pub unsafe fn serialized_fmu_state_size<M: Fmi2Model>(
    c: fmi2Component,
    s: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    unsafe {
        call::<M>(c, Func::SerializedFMUstateSize, |inst| {
            codec::<M>()?;
            if size.is_null() {
                return rejected("size is NULL");
            }
            let saved = fmu_state::checked::<M>(inst, s)?;
            *size = bytes_of(saved)?.len();
            Ok(Success::Ok)
        })
    }
}

/// `fmi2SerializeFMUstate`.
///
/// # Safety
/// See [`crate::abi`]; `s` is null or a state of this FMU; a non-null `bytes` has room for
/// `size` bytes.
pub unsafe fn serialize_fmu_state<M: Fmi2Model>(
    c: fmi2Component,
    s: fmi2FMUstate,
    bytes: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    unsafe {
        call::<M>(c, Func::SerializeFMUstate, |inst| {
            codec::<M>()?;
            if bytes.is_null() {
                return rejected("serializedState is NULL");
            }
            let saved = fmu_state::checked::<M>(inst, s)?;
            let data = bytes_of(saved)?;
            if size != data.len() {
                return rejected(format!(
                    "size = {size}, but the serialised state has {} bytes \
                     (fmi2SerializedFMUstateSize)",
                    data.len()
                ));
            }
            std::ptr::copy_nonoverlapping(data.as_ptr(), bytes.cast::<u8>(), size);
            Ok(Success::Ok)
        })
    }
}

/// `fmi2DeSerializeFMUstate`.
///
/// # Safety
/// See [`crate::abi`]; a non-null `bytes` points to `size` readable bytes; a non-null `*s`
/// is null or a state of this FMU.
pub unsafe fn de_serialize_fmu_state<M: Fmi2Model>(
    c: fmi2Component,
    bytes: *const fmi2Byte,
    size: usize,
    s: *mut fmi2FMUstate,
) -> fmi2Status {
    unsafe {
        call::<M>(c, Func::DeSerializeFMUstate, |inst| {
            let codec = codec::<M>()?;
            if bytes.is_null() {
                return rejected("serializedState is NULL");
            }
            if s.is_null() {
                return rejected("the FMUstate pointer is NULL");
            }
            // Check an existing target first: a refused call changes nothing.
            let target = if (*s).is_null() {
                None
            } else {
                Some(fmu_state::checked::<M>(inst, *s)?)
            };
            let data = std::slice::from_raw_parts(bytes.cast::<u8>(), size);
            let d = state_codec::decode::<M>(data, codec).map_err(Fail::Rejected)?;
            match target {
                None => {
                    let saved = Saved::new(inst.id, d.state, d.experiment, d.clock, d.model);
                    *s = fmu_state::boxed(saved);
                }
                Some(saved) => {
                    saved.state = d.state;
                    saved.experiment = d.experiment;
                    saved.clock = d.clock;
                    saved.model = d.model;
                    saved.bytes = None;
                }
            }
            Ok(Success::Ok)
        })
    }
}
