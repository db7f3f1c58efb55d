//! Root package of the workspace: it exists so that the contract and end-to-end tests in `tests/` compile.
