//! The `mr_damper` FMU.
