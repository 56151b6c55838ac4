//! Cross-crate integration tests live in `tests/tests/`; this library holds
//! shared fixtures.

pub mod fixtures;
