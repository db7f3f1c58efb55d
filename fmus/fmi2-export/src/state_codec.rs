//! Serialised FMU states (`canSerializeFMUstate`): `fmi2SerializedFMUstateSize`,
//! `fmi2SerializeFMUstate`, `fmi2DeSerializeFMUstate`.

/// How a model is written to and read from bytes (the model's part of a serialised state).
pub struct ModelCodec<M> {
    /// Append the model's encoding to `out`.
    pub encode: fn(&M, &mut Vec<u8>) -> Result<(), String>,
    /// Read a model from exactly `bytes`.
    pub decode: fn(&[u8]) -> Result<M, String>,
}
