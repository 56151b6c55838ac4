//! Volume meshes: the plain data passed from the mesher to the solvers, plus
//! generation (gmsh), reading (MSH 4.1), checks and ParaView output.

pub mod checks;
pub mod cone_sector;
mod geo_text;
pub mod gmsh;
pub mod job;
pub mod msh2;
pub mod ordering;
pub mod sphere_shell;
pub mod types;
pub use job::{generate_volume_mesh, run_mesh_job, MeshError, MeshLevel, MeshReport, MeshRequest};
pub use ordering::NodeOrder;
pub use types::*;
pub mod structured;
