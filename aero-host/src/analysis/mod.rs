//! Analysis stage: studies built on top of the case chain and the sweep
//! (what the tables' numbers depend on, rather than the tables themselves).

pub mod geometry_sensitivity;
pub mod measured_comparison;
