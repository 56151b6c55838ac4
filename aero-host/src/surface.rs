//! The wall solution handed from the Euler solver to the boundary layer and
//! the force integration: plain, dimensional (SI) data.

use serde::{Deserialize, Serialize};

/// Calorically perfect gas.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct GasModel {
    /// Ratio of specific heats (1.4 for air).
    pub gamma: f64,
    /// Specific gas constant, J/(kg K) (287.05287 for air, US76).
    pub gas_constant: f64,
}

impl Default for GasModel {
    fn default() -> Self {
        Self {
            gamma: 1.4,
            gas_constant: 287.052_87,
        }
    }
}

/// Free-stream state, dimensional, in the mesh frame (x aft, z up).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct FreestreamState {
    /// Density, kg/m^3.
    pub density: f64,
    /// Velocity vector, m/s, mesh frame.
    pub velocity: [f64; 3],
    /// Static pressure, Pa.
    pub pressure: f64,
    /// Static temperature, K.
    pub temperature: f64,
    /// Mach number.
    pub mach: f64,
}

/// Inviscid flow on the wall: one value per wall node.
#[derive(Debug, Clone, Default, Serialize, Deserialize)]
pub struct SurfaceFlow {
    /// Wall node coordinates, m, mesh frame.
    pub nodes: Vec<[f64; 3]>,
    /// Wall triangles (indices into `nodes`), ordered so that the right-hand
    /// normal points out of the body into the fluid.
    pub triangles: Vec<[u32; 3]>,
    /// Part index of each triangle, into `part_names`.
    pub triangle_part: Vec<u32>,
    /// Wall part names (`fuselage`, `wing`, `body_flap`, `elevon_left`, ...).
    pub part_names: Vec<String>,
    /// Density per node, kg/m^3.
    pub density: Vec<f64>,
    /// Velocity per node, m/s (tangential for a converged slip wall).
    pub velocity: Vec<[f64; 3]>,
    /// Pressure per node, Pa.
    pub pressure: Vec<f64>,
    /// Gas model used by the solver.
    pub gas: GasModel,
    /// Free stream the solution was computed for.
    pub freestream: FreestreamState,
}
