//! Volume meshes: the plain data passed from the mesher to the solvers, plus
//! generation (gmsh), reading (MSH 4.1), checks and ParaView output.

pub mod types;
pub use types::*;
pub mod structured;
