//! Volume meshing through gmsh. These tests fail when gmsh is missing unless
//! STAB_ALLOW_MISSING_GMSH=1 is set (then they print a loud SKIPPED line).

use aero_host::geometry::{BodySpec, Deflections, GeometryKind, GeometrySpec, Symmetry};
use aero_host::mesh::checks::check_volume;
use aero_host::mesh::gmsh::{gmsh_available, Domain};
use aero_host::mesh::job::{build_checked_surface, generate_volume_mesh_in};
use aero_host::mesh::{run_mesh_job, BoundaryKind, MeshLevel, MeshRequest, VolumeMesh};
use std::f64::consts::PI;

fn gmsh_or_skip(test: &str) -> bool {
    if gmsh_available() {
        return true;
    }
    if std::env::var("STAB_ALLOW_MISSING_GMSH").as_deref() == Ok("1") {
        eprintln!("!!!!! SKIPPED {test}: gmsh not installed (STAB_ALLOW_MISSING_GMSH=1) !!!!!");
        return false;
    }
    panic!(
        "{test}: gmsh not found; install it or set STAB_ALLOW_MISSING_GMSH=1 to skip explicitly"
    );
}

fn wall_area(mesh: &VolumeMesh) -> f64 {
    mesh.boundary_faces
        .iter()
        .filter(|f| mesh.patches[f.patch as usize].kind == BoundaryKind::Wall)
        .map(|f| {
            let p = f.nodes.map(|n| mesh.nodes[n as usize]);
            aero_host::geometry::surface::triangle_area(p)
        })
        .sum()
}

#[test]
fn sphere_volume_mesh_is_valid_and_keeps_the_wall() {
    if !gmsh_or_skip("sphere_volume_mesh_is_valid_and_keeps_the_wall") {
        return;
    }
    let radius = 1.0;
    for symmetry in [Symmetry::Half, Symmetry::Full] {
        let spec = GeometrySpec {
            kind: GeometryKind::Body(BodySpec::Sphere { radius }),
            symmetry,
        };
        let none = Deflections::none();
        let surface = build_checked_surface(&spec, &none, MeshLevel::Coarse).unwrap();
        let domain = Domain::Supersonic { mach: 2.0 };
        let mesh = generate_volume_mesh_in(&spec, &none, MeshLevel::Coarse, domain).unwrap();
        let check = check_volume(&mesh);
        assert!(
            !check.fatal(),
            "{:?}",
            &check.defects[..check.defects.len().min(3)]
        );
        // The wall passes through gmsh unchanged: same area to round-off.
        let a = wall_area(&mesh);
        assert!(
            (a - surface.area()).abs() < 1e-9 * a,
            "wall area {a} vs {}",
            surface.area()
        );
        // Fluid volume = box - body (body from the wall's divergence theorem), round-off.
        let (lo, hi) = aero_host::geometry::surface::bounding_box(&mesh.nodes);
        let box_volume = (hi[0] - lo[0]) * (hi[1] - lo[1]) * (hi[2] - lo[2]);
        let fluid = check.quality.volume;
        let body = box_volume - fluid;
        assert!(
            (body - surface.enclosed_volume()).abs() < 1e-8 * box_volume,
            "body {body}"
        );
        // And the analytic sphere within the stated lat-long discretisation error (see
        // geometry_surface.rs): h = pi/12, bound 2 h^2/4 * 1.2 = 4.1 %.
        let factor = if symmetry == Symmetry::Half { 0.5 } else { 1.0 };
        let exact = factor * 4.0 / 3.0 * PI * radius.powi(3);
        assert!((body - exact).abs() < 0.041 * exact, "{body} vs {exact}");
        assert!(
            check.quality.min_dihedral_deg > 1.0,
            "min dihedral {}",
            check.quality.min_dihedral_deg
        );
        // Boundary faces point out of the fluid: into the sphere (centre (R, 0, 0))
        // on the wall, away from the box centre on the outer faces.
        let box_centre = [0, 1, 2].map(|k| 0.5 * (lo[k] + hi[k]));
        for f in &mesh.boundary_faces {
            let p = f.nodes.map(|n| mesh.nodes[n as usize]);
            let n = aero_host::geometry::surface::normal_scaled(p);
            let c = [0, 1, 2].map(|k| (p[0][k] + p[1][k] + p[2][k]) / 3.0);
            let dot = |a: [f64; 3], b: [f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
            let outward = match mesh.patches[f.patch as usize].kind {
                BoundaryKind::Wall => dot(n, [radius - c[0], -c[1], -c[2]]),
                _ => dot(
                    n,
                    [
                        c[0] - box_centre[0],
                        c[1] - box_centre[1],
                        c[2] - box_centre[2],
                    ],
                ),
            };
            assert!(
                outward > 0.0,
                "face {:?} of {} points into the fluid",
                f.nodes,
                mesh.patches[f.patch as usize].name
            );
        }
        let kinds: Vec<_> = mesh.patches.iter().map(|p| p.kind).collect();
        assert!(
            kinds.contains(&BoundaryKind::SupersonicInflow) && kinds.contains(&BoundaryKind::Wall)
        );
        assert_eq!(
            kinds.contains(&BoundaryKind::Symmetry),
            symmetry == Symmetry::Half
        );
    }
}

#[test]
fn horus_half_model_coarse_job_writes_mesh_vtu_and_stats() {
    if !gmsh_or_skip("horus_half_model_coarse_job_writes_mesh_vtu_and_stats") {
        return;
    }
    let request = MeshRequest {
        geometry: GeometrySpec::default_horus(Symmetry::Half),
        deflections: Deflections::parse_deg("body_flap=-20,elevon_right=5,elevon_left=5").unwrap(),
        level: MeshLevel::Coarse,
        domain: Domain::Subsonic,
    };
    let out = std::env::temp_dir().join(format!("horus-job-{}", std::process::id()));
    let report = run_mesh_job(&request, &out).unwrap();
    for f in &report.files {
        assert!(f.exists(), "{f:?} missing");
    }
    assert!(
        report.tetrahedra > 1000 && report.tetrahedra < 100_000,
        "{} tets",
        report.tetrahedra
    );
    let names: Vec<_> = report.patches.iter().map(|p| p.name.as_str()).collect();
    for n in [
        "fuselage",
        "wing",
        "body_flap",
        "elevon_right",
        "fin_right",
        "rudder_right",
        "symmetry",
        "farfield",
    ] {
        assert!(names.contains(&n), "{n} missing from {names:?}");
    }
    eprintln!(
        "HORUS half coarse: {} nodes, {} tets, {:.1} s total ({:.1} s gmsh), min dihedral {:.2} deg",
        report.nodes, report.tetrahedra, report.total_seconds, report.gmsh_seconds, report.quality.min_dihedral_deg
    );
    let json = std::fs::read_to_string(out.join("mesh_stats.json")).unwrap();
    eprintln!("{json}");
    let _ = std::fs::remove_dir_all(&out);
}

/// Production-size measurement for docs/geometry.md: HORUS half model at all
/// three levels. Run with
/// `cargo test -p aero-host --release --test geometry_volume -- --ignored --nocapture`.
#[test]
#[ignore = "minutes of gmsh time; run by hand for docs/geometry.md"]
fn horus_half_model_all_levels_timing() {
    if !gmsh_or_skip("horus_half_model_all_levels_timing") {
        return;
    }
    let cases = [
        (MeshLevel::Coarse, Domain::Subsonic),
        (MeshLevel::Medium, Domain::Subsonic),
        (MeshLevel::Fine, Domain::Subsonic),
        (MeshLevel::Coarse, Domain::Supersonic { mach: 2.5 }),
        (MeshLevel::Medium, Domain::Supersonic { mach: 2.5 }),
    ];
    for (level, domain) in cases {
        let request = MeshRequest {
            geometry: GeometrySpec::default_horus(Symmetry::Half),
            deflections: Deflections::none(),
            level,
            domain,
        };
        let out =
            std::env::temp_dir().join(format!("horus-level-{level:?}-{}", std::process::id()));
        let r = run_mesh_job(&request, &out).unwrap();
        eprintln!(
            "LEVEL {level:?} {domain:?}: wall triangles {}, nodes {}, tets {}, surface {:.2} s, gmsh {:.1} s, total {:.1} s, \
             min dihedral {:.2} deg, max aspect {:.1}, mean aspect {:.2}, histogram {:?}, wall area {:.2} m2, planform {:.2} m2",
            r.wall_triangles, r.nodes, r.tetrahedra, r.surface_seconds, r.gmsh_seconds, r.total_seconds,
            r.quality.min_dihedral_deg, r.quality.max_aspect_ratio, r.quality.mean_aspect_ratio,
            r.quality.min_dihedral_histogram, r.wall_area, r.planform_area
        );
        let _ = std::fs::remove_dir_all(&out);
    }
}

/// Writes a small sphere job to $STAB_VTU_CHECK_DIR for an external reader
/// check (meshio / ParaView); does nothing unless that variable is set.
#[test]
fn sphere_job_for_external_vtu_check() {
    let Ok(dir) = std::env::var("STAB_VTU_CHECK_DIR") else {
        return;
    };
    if !gmsh_or_skip("sphere_job_for_external_vtu_check") {
        return;
    }
    let request = MeshRequest {
        geometry: GeometrySpec {
            kind: GeometryKind::Body(BodySpec::Sphere { radius: 1.0 }),
            symmetry: Symmetry::Half,
        },
        deflections: Deflections::none(),
        level: MeshLevel::Coarse,
        domain: Domain::Supersonic { mach: 2.0 },
    };
    run_mesh_job(&request, std::path::Path::new(&dir)).unwrap();
}

#[test]
fn horus_full_model_with_asymmetric_deflections_meshes_cleanly() {
    if !gmsh_or_skip("horus_full_model_with_asymmetric_deflections_meshes_cleanly") {
        return;
    }
    let spec = GeometrySpec::default_horus(Symmetry::Full);
    let deflections =
        Deflections::parse_deg("elevon_left=5,elevon_right=-5,rudder_left=5").unwrap();
    let surface = build_checked_surface(&spec, &deflections, MeshLevel::Coarse).unwrap();
    let mesh =
        generate_volume_mesh_in(&spec, &deflections, MeshLevel::Coarse, Domain::Subsonic).unwrap();
    let check = check_volume(&mesh);
    assert!(!check.fatal());
    // No symmetry plane in a full model; both sides' parts are tagged.
    assert!(mesh
        .patches
        .iter()
        .all(|p| p.kind != BoundaryKind::Symmetry));
    for name in [
        "elevon_left",
        "elevon_right",
        "rudder_left",
        "rudder_right",
        "fin_left",
        "fin_right",
    ] {
        assert!(
            mesh.patches.iter().any(|p| p.name == name),
            "{name} missing"
        );
    }
    // The wall passes through gmsh unchanged (round-off).
    let a = wall_area(&mesh);
    assert!((a - surface.area()).abs() < 1e-9 * a);
}

#[test]
fn wedge_slab_between_two_symmetry_planes_meshes_with_exact_volume() {
    if !gmsh_or_skip("wedge_slab_between_two_symmetry_planes_meshes_with_exact_volume") {
        return;
    }
    let (half_angle_deg, length, width) = (10.0f64, 1.0, 0.1);
    let spec = GeometrySpec {
        kind: GeometryKind::Body(BodySpec::Wedge {
            half_angle_deg,
            length,
            width,
        }),
        symmetry: Symmetry::Half,
    };
    let mesh = generate_volume_mesh_in(
        &spec,
        &Deflections::none(),
        MeshLevel::Coarse,
        Domain::Supersonic { mach: 2.5 },
    )
    .unwrap();
    let check = check_volume(&mesh);
    assert!(!check.fatal());
    let (lo, hi) = aero_host::geometry::surface::bounding_box(&mesh.nodes);
    // The slab spans exactly the body's two planes.
    assert_eq!((lo[1], hi[1]), (0.0, width));
    // Reference: box volume minus the wedge prism (triangle L x L tan(theta), times width), exact
    // for the polygonal profile: round-off tolerance.
    let wedge = length * length * half_angle_deg.to_radians().tan() * width;
    let box_volume = (hi[0] - lo[0]) * width * (hi[2] - lo[2]);
    assert!((check.quality.volume - (box_volume - wedge)).abs() < 1e-9 * box_volume);
    let symmetry_faces = mesh
        .boundary_faces
        .iter()
        .filter(|f| mesh.patches[f.patch as usize].kind == BoundaryKind::Symmetry)
        .count();
    assert!(symmetry_faces > 0);
}

/// Median edge length of the tetrahedra whose centroid lies within `radius`
/// of the right tip edge (y = 1, z = 0) between 10 % and 90 % of the chord.
fn median_edge_near_the_tip(mesh: &VolumeMesh, radius: f64) -> (f64, usize) {
    let mut edges = Vec::new();
    for t in &mesh.tetrahedra {
        let p = t.map(|n| mesh.nodes[n as usize]);
        let c: Vec<f64> = (0..3)
            .map(|k| p.iter().map(|q| q[k]).sum::<f64>() / 4.0)
            .collect();
        if !(0.1..=0.9).contains(&c[0]) || (c[1] - 1.0).hypot(c[2]) > radius {
            continue;
        }
        for a in 0..4 {
            for b in a + 1..4 {
                edges.push(aero_host::geometry::surface::dist(p[a], p[b]));
            }
        }
    }
    edges.sort_by(f64::total_cmp);
    (
        edges.get(edges.len() / 2).copied().unwrap_or(f64::NAN),
        edges.len(),
    )
}

#[test]
fn flat_plate_tip_edge_size_refines_the_volume_round_the_tip() {
    if !gmsh_or_skip("flat_plate_tip_edge_size_refines_the_volume_round_the_tip") {
        return;
    }
    let plate = |tip_edge_size| GeometrySpec {
        kind: GeometryKind::Body(BodySpec::FlatPlate {
            chord: 1.0,
            span: 2.0,
            thickness: 0.01,
            span_spacing: aero_host::geometry::bodies::SpanSpacing::TipCosine,
            tip: Default::default(),
            tip_edge_size,
        }),
        symmetry: Symmetry::Full,
    };
    let mesh = |spec: &GeometrySpec| {
        let m = generate_volume_mesh_in(
            spec,
            &Deflections::none(),
            MeshLevel::Coarse,
            Domain::Supersonic { mach: 2.0 },
        )
        .unwrap();
        assert!(!check_volume(&m).fatal());
        m
    };
    let (plain, refined) = (mesh(&plate(None)), mesh(&plate(Some(0.01))));
    // Reference: the size field asked for, 0.01 m at the edge growing at the
    // coarse rate 0.3 per metre, so at most 0.01 + 0.3 x 0.03 = 0.019 m
    // within 3 cm of the edge. Tolerance: a factor 2, because the wall
    // triangles stay as they are (1/16 m chordwise) and the tetrahedra on
    // them keep those edges (measured 0.027 m). Without the field the cells
    // there follow the wall spacing (measured 0.080 m).
    let radius = 0.03;
    let (h_plain, n_plain) = median_edge_near_the_tip(&plain, radius);
    let (h_refined, n_refined) = median_edge_near_the_tip(&refined, radius);
    println!(
        "median edge within {radius} m of the tip edge: {h_plain:.4} m ({n_plain} edges) \
         without, {h_refined:.4} m ({n_refined} edges) with tip_edge_size = 0.01; nodes {} -> {}",
        plain.nodes.len(),
        refined.nodes.len()
    );
    assert!(h_refined < 2.0 * 0.019, "{h_refined}");
    assert!(h_plain > 2.0 * 0.019, "{h_plain}");
    // The wall itself is untouched: same wall area to round-off.
    assert!((wall_area(&plain) - wall_area(&refined)).abs() < 1e-9 * wall_area(&plain));
}
