//! PNG rendering of the wall surface.

use aero_host::geometry::deflection::apply_deflections;
use aero_host::geometry::render::{render_surface_png, STANDARD_VIEWS};
use aero_host::geometry::{build_surface, Deflections, GeometrySpec, Resolution, Symmetry};

fn deflected_horus(deflect: &str, r: f64) -> aero_host::geometry::SurfaceMesh {
    let b = build_surface(&GeometrySpec::default_horus(Symmetry::Full), Resolution(r)).unwrap();
    let mut s = b.surface;
    apply_deflections(
        &mut s,
        &b.control_surfaces,
        &Deflections::parse_deg(deflect).unwrap(),
    )
    .unwrap();
    s
}

#[test]
fn render_writes_a_png() {
    let s = deflected_horus("body_flap=-20", 1.0);
    let path = std::env::temp_dir().join(format!("horus-render-{}.png", std::process::id()));
    render_surface_png(&s, &path, &STANDARD_VIEWS, "HORUS-2B").unwrap();
    let bytes = std::fs::read(&path).unwrap();
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n");
    std::fs::remove_file(&path).unwrap();
}

/// Regenerates the picture in docs/: `cargo test -p aero-host --release
/// --test geometry_render -- --ignored`.
#[test]
#[ignore = "writes docs/horus-2b-surface.png"]
fn render_docs_picture() {
    let deflect = "body_flap=-20,elevon_left=10,elevon_right=-10,rudder_left=15";
    let s = deflected_horus(deflect, 1.0);
    let path =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../docs/horus-2b-surface.png");
    let title = format!(
        "HORUS-2B coarse wall, {} triangles; deg: {deflect}",
        s.triangles.len()
    );
    render_surface_png(&s, &path, &STANDARD_VIEWS, &title).unwrap();
}
