//! # aero-host
//!
//! The host half of the toolkit: it produces the coefficient tables that
//! `stab-core` consumes by running the chain of Annega's thesis (geometry and
//! mesh, Euler solver, boundary layer, forces, finite-difference derivatives,
//! Monte Carlo) and hosts the command line.
//!
//! Data flows as plain structs from stage to stage:
//! geometry -> mesh -> euler -> boundary_layer -> forces -> derivatives -> tables.
//! The CLI (`main.rs`, `cli`) is a thin layer over these modules.

pub mod analysis;
pub mod boundary_layer;
pub mod case;
pub mod chain;
pub mod cli;
pub mod derivatives;
pub mod euler;
pub mod exact;
pub mod exports;
pub mod forces;
pub mod geometry;
pub mod input_file;
pub mod interfaces;
pub mod mesh;
pub mod montecarlo;
pub mod peer;
pub mod pipeline;
pub mod plan;
pub mod plots;
pub mod point;
pub mod production;
pub mod report;
pub mod settings_check;
pub mod surface;
pub mod sweep;
pub mod tables;
pub mod trajectory;
pub mod vtu;
