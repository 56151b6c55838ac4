//! # stab-core
//!
//! Flight-software-grade core of the stability toolkit: coefficient tables,
//! atmosphere and planet, the linearised 9-state re-entry model of Annega's
//! thesis (chapter 3 and Appendix A), a bounded real non-symmetric
//! eigen-decomposition, and the translation of eigenpairs into named modes and
//! handling ratings.
//!
//! `no_std`, no allocator, no panics: every fallible operation returns a
//! typed error, every loop has a bound.
//!
//! Units are SI and angles are radians throughout; degrees only appear in
//! fields whose names end in `_deg`.
#![no_std]
#![deny(missing_docs)]
#![cfg_attr(
    not(test),
    deny(
        clippy::unwrap_used,
        clippy::expect_used,
        clippy::panic,
        clippy::indexing_slicing,
        clippy::unreachable,
        clippy::todo,
        clippy::unimplemented
    )
)]

#[cfg(test)]
extern crate std;

pub mod scalar;
pub mod crc32;
pub mod table;
pub mod atmosphere;
pub mod earth;
pub mod model;
pub mod eigen;
pub mod modes;
pub mod stability;
pub mod analysis;

pub use nalgebra::Complex;
pub use scalar::Scalar;
