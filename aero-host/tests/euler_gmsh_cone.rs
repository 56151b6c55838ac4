//! The M = 2, 10 deg cone on an unstructured gmsh mesh (quarter sector with
//! symmetry planes, planar outflow), the kind of mesh the OpenFOAM peer run
//! of verification-cases.md used. Needs the `gmsh` binary, hence ignored:
//! `cargo test -p aero-host --release --test euler_gmsh_cone -- --ignored --nocapture`.
//! Reference: aero_host::exact::taylor_maccoll (Cp 0.10447).

mod euler_common;
use aero_host::euler::EulerSettings;
use aero_host::exact;
use aero_host::mesh::cone_sector::ConeSectorDomain;
use aero_host::mesh::job::generate_cone_sector_mesh;
use aero_host::mesh::VolumeMesh;
use euler_common::*;

const HALF_ANGLE_DEG: f64 = 10.0;
const OUTER_ANGLE_DEG: f64 = 36.0;
const LENGTH: f64 = 1.0;

fn gmsh_cone(max_size: f64) -> VolumeMesh {
    generate_cone_sector_mesh(&ConeSectorDomain {
        half_angle: HALF_ANGLE_DEG.to_radians(),
        outer_angle: OUTER_ANGLE_DEG.to_radians(),
        length: LENGTH,
        max_size,
    })
    .expect("gmsh cone sector")
}

#[test]
#[ignore]
fn gmsh_cone_mach2_10deg() {
    let size: f64 = std::env::var("CONE_MESH_SIZE")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(0.0195);
    let mesh = gmsh_cone(size);
    let fs = freestream(2.0);
    let solution = run(&mesh, &fs, &EulerSettings::default());
    let cp_exact = exact::taylor_maccoll(2.0, HALF_ANGLE_DEG.to_radians(), GAMMA)
        .unwrap()
        .surface_pressure_coefficient;
    let s = solution.surface_flow();
    let state = fs.state();
    let q = 0.5 * state.density * state.velocity.iter().map(|v| v * v).sum::<f64>();
    let aft: Vec<f64> = s
        .nodes
        .iter()
        .zip(&s.pressure)
        .filter(|(x, _)| x[0] >= 0.5 * LENGTH && x[0] < LENGTH - 1e-6)
        .map(|(_, p)| (p - fs.pressure) / q)
        .collect();
    let mean = aft.iter().sum::<f64>() / aft.len() as f64;
    let worst = aft
        .iter()
        .map(|c| (c - cp_exact).abs() / cp_exact)
        .fold(0.0, f64::max);
    let last = solution.history.reports.last().unwrap();
    eprintln!(
        "gmsh cone: {} tets, {} nodes; aft Cp mean {mean:.5} ({:+.2} % vs {cp_exact:.5}), worst node {:.2} %, p/p_inf {:.4}; {} iterations, {:.1} s",
        mesh.tetrahedra.len(),
        mesh.nodes.len(),
        100.0 * (mean / cp_exact - 1.0),
        100.0 * worst,
        1.0 + mean * 0.5 * GAMMA * 4.0,
        last.iteration,
        last.elapsed_seconds
    );
    // Tolerance: 2 % on the mean aft-half Cp (issue 4).
    assert!((mean / cp_exact - 1.0).abs() < 0.02);
}

/// Polar angle of a point from the cone axis (+x), deg.
fn polar_deg(x: [f64; 3]) -> f64 {
    (x[1] * x[1] + x[2] * x[2]).sqrt().atan2(x[0]).to_degrees()
}

#[test]
fn cone_sector_patches_follow_the_geometry() {
    if !aero_host::mesh::gmsh::gmsh_available() {
        if std::env::var("STAB_ALLOW_MISSING_GMSH").as_deref() == Ok("1") {
            eprintln!(
                "!!!!! SKIPPED cone_sector_patches_follow_the_geometry: gmsh not installed !!!!!"
            );
            return;
        }
        panic!("gmsh not found; install it or set STAB_ALLOW_MISSING_GMSH=1 to skip explicitly");
    }
    let mesh = gmsh_cone(0.1);
    let names: Vec<&str> = mesh.patches.iter().map(|p| p.name.as_str()).collect();
    let mut sorted = names.clone();
    sorted.sort_unstable();
    assert_eq!(sorted, ["cone", "inflow", "outflow", "symmetry"]);
    // Reference: the geometry. gmsh places every node of a patch on its CAD
    // surface; tolerance 1e-9 m on the planes, 1e-6 deg of polar angle on
    // the cones (rounding of the OpenCASCADE parametrisation).
    for face in &mesh.boundary_faces {
        let patch = &mesh.patches[face.patch as usize];
        for x in face.nodes.map(|n| mesh.nodes[n as usize]) {
            let on = match patch.name.as_str() {
                "cone" => x[0] < 1e-9 || (polar_deg(x) - HALF_ANGLE_DEG).abs() < 1e-6,
                "inflow" => x[0] < 1e-9 || (polar_deg(x) - OUTER_ANGLE_DEG).abs() < 1e-6,
                "outflow" => (x[0] - LENGTH).abs() < 1e-9,
                _ => x[1].abs() < 1e-9 || x[2].abs() < 1e-9,
            };
            assert!(on, "{} node {x:?} off its surface", patch.name);
        }
    }
}
