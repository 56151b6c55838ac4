//! User geometry input (STL, gmsh surface MSH) and geometry-file parsing.

use aero_host::geometry::user::{read_stl, read_user_surface};
use aero_host::geometry::{BodySpec, GeometryKind, GeometrySpec, Symmetry};
use aero_host::mesh::checks::check_surface;
use aero_host::mesh::gmsh::gmsh_available;
use aero_host::mesh::{MeshError, MeshRequest};
use std::path::Path;

/// Unit cube as 12 outward facets; the two +z facets form the part `lid`.
fn cube_facets() -> Vec<(&'static str, [[f64; 3]; 3])> {
    let v = |i: usize| [(i & 1) as f64, ((i >> 1) & 1) as f64, ((i >> 2) & 1) as f64];
    // Quads counter-clockwise seen from outside.
    let quads = [
        ("body", [0, 2, 3, 1]), // -z
        ("lid", [4, 5, 7, 6]),  // +z
        ("body", [0, 1, 5, 4]), // -y
        ("body", [2, 6, 7, 3]), // +y
        ("body", [0, 4, 6, 2]), // -x
        ("body", [1, 3, 7, 5]), // +x
    ];
    quads
        .iter()
        .flat_map(|(part, q)| {
            [
                (*part, [v(q[0]), v(q[1]), v(q[2])]),
                (*part, [v(q[0]), v(q[2]), v(q[3])]),
            ]
        })
        .collect()
}

fn ascii_stl() -> String {
    let mut text = String::new();
    for part in ["body", "lid"] {
        text += &format!("solid {part}\n");
        for (_, f) in cube_facets().iter().filter(|(p, _)| *p == part) {
            text += "facet normal 0 0 0\nouter loop\n";
            for p in f {
                text += &format!("vertex {} {} {}\n", p[0], p[1], p[2]);
            }
            text += "endloop\nendfacet\n";
        }
        text += &format!("endsolid {part}\n");
    }
    text
}

#[test]
fn ascii_stl_parts_are_named_and_the_cube_is_closed() {
    let s = read_stl(ascii_stl().as_bytes(), "cube.stl").unwrap();
    assert_eq!(s.part_names, vec!["body".to_owned(), "lid".to_owned()]);
    assert_eq!(s.nodes.len(), 8, "shared STL vertices are merged");
    let c = check_surface(&s);
    assert!(c.defects.is_empty(), "{:?}", c.defects);
    // Unit cube: volume 1 and area 6, exact to round-off.
    assert!((c.enclosed_volume - 1.0).abs() < 1e-12 && (c.area - 6.0).abs() < 1e-12);
}

#[test]
fn binary_stl_reads_as_one_wall_part() {
    let facets = cube_facets();
    let mut bytes = vec![0u8; 80];
    bytes.extend((facets.len() as u32).to_le_bytes());
    for (_, f) in &facets {
        bytes.extend([0u8; 12]);
        for p in f {
            for c in p {
                bytes.extend((*c as f32).to_le_bytes());
            }
        }
        bytes.extend([0u8; 2]);
    }
    let s = read_stl(&bytes, "cube.stl").unwrap();
    assert_eq!(s.part_names, vec!["wall".to_owned()]);
    assert!((s.enclosed_volume() - 1.0).abs() < 1e-6);
}

#[test]
fn malformed_stl_names_the_line() {
    let text = "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0\n";
    let err = read_stl(text.as_bytes(), "bad.stl")
        .unwrap_err()
        .to_string();
    assert!(err.contains("bad.stl:4"), "{err}");
}

#[test]
fn body_files_parse_and_bad_ones_name_the_field() {
    let spec = GeometrySpec::from_toml(
        "body = \"sphere\"\nradius = 0.5\nsymmetry = \"full\"\n",
        Path::new("s.toml"),
        Symmetry::Half,
    )
    .unwrap();
    assert_eq!(spec.symmetry, Symmetry::Full);
    assert_eq!(
        spec.kind,
        GeometryKind::Body(BodySpec::Sphere { radius: 0.5 })
    );
    let err = GeometrySpec::from_toml(
        "body = \"sphere\"\nradus = 0.5\n",
        Path::new("s.toml"),
        Symmetry::Half,
    )
    .unwrap_err()
    .to_string();
    assert!(err.contains("s.toml") && err.contains("radus"), "{err}");
    match MeshRequest::from_args(None, "body_flap=-20,elevon_left", "coarse", false, None) {
        Err(MeshError::Geometry(e)) => assert!(e.to_string().contains("elevon_left"), "{e}"),
        other => panic!("expected a deflection error, got {other:?}"),
    }
    assert!(matches!(
        MeshRequest::from_args(None, "", "huge", false, None),
        Err(MeshError::BadLevel(_))
    ));
}

#[test]
fn gmsh_surface_mesh_with_physical_groups_is_read_with_part_names() {
    if !gmsh_available() {
        if std::env::var("STAB_ALLOW_MISSING_GMSH").as_deref() == Ok("1") {
            eprintln!(
                "!!!!! SKIPPED gmsh_surface_mesh_with_physical_groups: gmsh not installed !!!!!"
            );
            return;
        }
        panic!("gmsh not found; install it or set STAB_ALLOW_MISSING_GMSH=1 to skip explicitly");
    }
    let dir = std::env::temp_dir().join(format!("user-msh-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let geo = dir.join("ball.geo");
    std::fs::write(
        &geo,
        "SetFactory(\"OpenCASCADE\");\nSphere(1) = {0, 0, 0, 1};\nPhysical Surface(\"ball\") = {1};\nMesh.MeshSizeMax = 0.3;\n",
    )
    .unwrap();
    let msh = dir.join("ball.msh");
    let status = std::process::Command::new("gmsh")
        .arg(&geo)
        .args(["-2", "-format", "msh41", "-v", "1", "-o"])
        .arg(&msh)
        .status()
        .unwrap();
    assert!(status.success());
    let s = read_user_surface(&msh).unwrap();
    assert_eq!(s.part_names, vec!["ball".to_owned()]);
    let c = check_surface(&s);
    assert!(!c.fatal(), "{:?}", &c.defects[..c.defects.len().min(3)]);
    // gmsh's own triangulation of the unit sphere (h = 0.3): inscribed, so the
    // volume is below 4/3 pi by the chord error, well under 5 %.
    let exact = 4.0 / 3.0 * std::f64::consts::PI;
    assert!(
        (c.enclosed_volume.abs() - exact).abs() < 0.05 * exact,
        "{}",
        c.enclosed_volume
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn bundled_body_files_parse_and_build_watertight() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("data/bodies");
    let mut count = 0;
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        let spec = GeometrySpec::from_file(&path, Symmetry::Half).unwrap();
        let body = aero_host::geometry::build_surface(&spec, aero_host::geometry::Resolution(1.0))
            .unwrap();
        let c = check_surface(&body.surface);
        assert!(
            !c.fatal(),
            "{}: {:?}",
            path.display(),
            &c.defects[..c.defects.len().min(3)]
        );
        count += 1;
    }
    assert_eq!(count, 7);
}
