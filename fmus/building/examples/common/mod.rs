//! Command-line helpers shared by the building crate's examples (`--key value` pairs).
//! Included by each example with `#[path = "../common/mod.rs"] mod common;`.

#![allow(dead_code)] // each example uses what it needs

/// The value after `key`, if `key` is given.
pub fn arg(args: &[String], key: &str) -> Option<String> {
    args.iter()
        .position(|a| a == key)
        .and_then(|i| args.get(i + 1).cloned())
}

/// The number after `key`, else `default`; a value that is not a number is an error.
pub fn num(args: &[String], key: &str, default: f64) -> Result<f64, String> {
    arg(args, key).map_or(Ok(default), |s| {
        s.parse().map_err(|e| format!("{key} {s:?}: {e}"))
    })
}
