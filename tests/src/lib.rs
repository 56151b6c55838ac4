//! Cross-crate integration tests live in `tests/tests/`; this library holds
//! shared fixtures and the nonlinear simulator used to check the modes.

pub mod fixtures;
pub mod nonlinear;
