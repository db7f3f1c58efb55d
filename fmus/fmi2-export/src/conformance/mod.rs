//! Reusable conformance tests for any exported [`Fmi2Model`](crate::Fmi2Model).
//!
//! Use them from a test of the crate that exports the model:
//!
//! ```ignore
//! fmi2_export::export_fmi2!(MyModel);
//!
//! #[test]
//! fn conformance() {
//!     let funcs = fmi2_export::fmi2_functions!();
//!     let r = fmi2_export::conformance::misuse_suite::<MyModel>(&funcs);
//!     println!("{r}");
//!     let r = fmi2_export::conformance::random_sequences::<MyModel>(&funcs, 10_000, 42);
//!     println!("{r}");
//! }
//! ```
//!
//! Both suites panic with a descriptive message on the first mismatch and return a
//! [`Report`] otherwise. Expected statuses come from [`oracle`], a model of the standard
//! written independently of the implementation. What the suites assume of a model: it
//! instantiates with any instance name and a resource folder that may not be its own; it
//! initializes and steps from its start values (steps of 1 ms to 50 ms, up to a second);
//! it accepts inputs moved by up to ±10 % of `max(1, |start|)` inside their bounds. Log
//! lines are checked where the capturing logger works (see [`capture`]).
//!
//! Error and Fatal states need a model that can be made to fail; the suites cannot reach
//! them generically. A model's own tests can use [`harness::Harness`] and
//! [`oracle::Op::allowed_in`] to check those states (see this crate's tests for an
//! example).

pub mod capture;
pub mod harness;
mod misuse;
mod misuse_instantiate;
mod misuse_state;
mod misuse_time;
mod misuse_values;
pub mod oracle;
mod random;
mod random_calls;
pub mod rng;

pub use misuse::misuse_suite;
pub use random::random_sequences;

use std::fmt;

/// What a suite did.
#[derive(Debug, Default, Clone)]
pub struct Report {
    /// Individual assertions made.
    pub checks: usize,
    /// Random sequences run.
    pub sequences: usize,
    /// fmi2 calls made by the random suite.
    pub calls: usize,
    /// Count of returned statuses by value (OK, Warning, Discard, Error, Fatal, Pending).
    pub statuses: [usize; 6],
    /// Checks that did not apply to this model.
    pub skipped: Vec<String>,
}

impl fmt::Display for Report {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} checks", self.checks)?;
        if self.sequences > 0 {
            let [ok, warn, discard, error, fatal, _] = self.statuses;
            write!(
                f,
                ", {} sequences, {} calls (OK {ok}, Warning {warn}, Discard {discard}, Error {error}, Fatal {fatal})",
                self.sequences, self.calls
            )?;
        }
        if !self.skipped.is_empty() {
            write!(f, "; skipped: {}", self.skipped.join("; "))?;
        }
        Ok(())
    }
}
