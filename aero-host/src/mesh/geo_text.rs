//! Pieces of gmsh `.geo` text shared by the scripted verification meshes
//! (`cone_sector`, `sphere_shell`): face selection by bounding box and the
//! four patch groups of a supersonic body-in-a-box domain.

use std::fmt::Write as _;

/// Volume meshing options of the scripted meshes (Delaunay, optimised,
/// only the physical groups saved, one thread for reproducible meshes).
pub(crate) const VOLUME_OPTIONS: &str =
    "Mesh.Algorithm3D = 1;\nMesh.Optimize = 1;\nMesh.SaveAll = 0;\nGeneral.NumThreads = 1;";

/// `Surface In BoundingBox` of the box `lo`..`hi` widened by `eps`.
pub(crate) fn surface_in_box(lo: [f64; 3], hi: [f64; 3], eps: f64) -> String {
    format!(
        "Surface In BoundingBox {{{:e}, {:e}, {:e}, {:e}, {:e}, {:e}}}",
        lo[0] - eps,
        lo[1] - eps,
        lo[2] - eps,
        hi[0] + eps,
        hi[1] + eps,
        hi[2] + eps
    )
}

/// Physical groups from the face lists `wall()`, `outflow()` and `sym()`
/// defined before: the wall patch named `wall_name`, `inflow` (every other
/// face), `outflow`, `symmetry`, and the fluid volume `volume`.
pub(crate) fn write_patch_groups(w: &mut String, wall_name: &str, volume: usize) {
    let _ = writeln!(
        w,
        "inflow() = Surface{{:}};\ninflow() -= {{wall(), outflow(), sym()}};"
    );
    let _ = writeln!(w, "Physical Surface(\"{wall_name}\", 1) = {{wall()}};");
    let _ = writeln!(w, "Physical Surface(\"inflow\", 2) = {{inflow()}};");
    let _ = writeln!(w, "Physical Surface(\"outflow\", 3) = {{outflow()}};");
    let _ = writeln!(w, "Physical Surface(\"symmetry\", 4) = {{sym()}};");
    let _ = writeln!(w, "Physical Volume(\"fluid\", 5) = {{{volume}}};");
}
