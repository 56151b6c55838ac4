//! Surface-level geometry tests (no gmsh needed).

use aero_host::geometry::agard_b::AgardBDimensions;
use aero_host::geometry::bodies::{self, Symmetry};
use aero_host::geometry::deflection::{apply_deflections, part_nodes};
use aero_host::geometry::surface::{dist, SurfaceMesh};
use aero_host::geometry::{
    build_surface, BodySpec, BuiltBody, Deflections, GeometryKind, GeometrySpec, HorusParams,
    Resolution,
};
use aero_host::mesh::checks::{check_surface, Defect};
use std::f64::consts::PI;

fn assert_clean(name: &str, s: &SurfaceMesh) {
    let check = check_surface(s);
    let fatal: Vec<_> = check
        .defects
        .iter()
        .filter(|d| d.is_fatal())
        .take(5)
        .collect();
    assert!(
        fatal.is_empty(),
        "{name}: {} defects, first: {fatal:?}",
        check.defects.len()
    );
}

fn body(spec: BodySpec, symmetry: Symmetry, r: f64) -> SurfaceMesh {
    build_surface(
        &GeometrySpec {
            kind: GeometryKind::Body(spec),
            symmetry,
        },
        Resolution(r),
    )
    .unwrap()
    .surface
}

#[test]
fn sphere_volume_and_area_converge_to_analytic_values() {
    let radius = 1.5;
    for (symmetry, factor) in [(Symmetry::Full, 1.0), (Symmetry::Half, 0.5)] {
        let mut last_err = f64::INFINITY;
        for r in [1.0, 2.0, 4.0] {
            let s = body(BodySpec::Sphere { radius }, symmetry, r);
            assert_clean("sphere", &s);
            let v_exact = factor * 4.0 / 3.0 * PI * radius.powi(3);
            let a_exact = factor * 4.0 * PI * radius * radius;
            let dv = (s.enclosed_volume() - v_exact) / v_exact;
            let da = (s.area() - a_exact) / a_exact;
            // Reference: an inscribed lat-long polyhedron with cell angles
            // h = pi / n (n = 12 r meridian cells, same azimuthal angle)
            // underestimates area and volume by O(h^2); the leading term is
            // below 2 h^2 / 4 (chord error of both directions). 20 % margin.
            let h = PI / (12.0 * r);
            let bound = 2.0 * h * h / 4.0 * 1.2;
            assert!(
                dv < 0.0 && -dv < bound,
                "{symmetry:?} r={r}: volume error {dv:e} > {bound:e}"
            );
            assert!(
                da < 0.0 && -da < bound,
                "{symmetry:?} r={r}: area error {da:e} > {bound:e}"
            );
            // Second-order convergence: halving h divides the error by ~4 (> 3).
            assert!(-dv < last_err / 3.0, "second-order convergence");
            last_err = -dv;
        }
    }
}

#[test]
fn cone_volume_and_area_match_the_inscribed_pyramid_exactly() {
    let (half_angle_deg, length) = (15.0f64, 2.0);
    let s = body(
        BodySpec::Cone {
            half_angle_deg,
            length,
        },
        Symmetry::Full,
        1.0,
    );
    assert_clean("cone", &s);
    let rb = length * half_angle_deg.to_radians().tan();
    let n = 24.0; // azimuth cells of the full model at resolution 1
                  // Reference: a right pyramid over the regular n-gon inscribed in the base
                  // circle (exact for this discretisation; the meridian is straight), to round-off.
    let base_area = 0.5 * n * rb * rb * (2.0 * PI / n).sin();
    let v_polygon = base_area * length / 3.0;
    let apothem = rb * (PI / n).cos();
    let side = 2.0 * rb * (PI / n).sin();
    let a_polygon = base_area + n * 0.5 * side * (length * length + apothem * apothem).sqrt();
    assert!((s.enclosed_volume() - v_polygon).abs() < 1e-12 * v_polygon);
    assert!((s.area() - a_polygon).abs() < 1e-12 * a_polygon);
    // Analytic cone pi r^2 L / 3: the relative deficit is exactly that of the
    // n-gon, 1 - sin(2 pi / n) / (2 pi / n) = 1.14 % at n = 24.
    let v_exact = PI * rb * rb * length / 3.0;
    let deficit = 1.0 - (2.0 * PI / n).sin() / (2.0 * PI / n);
    assert!(((v_exact - s.enclosed_volume()) / v_exact - deficit).abs() < 1e-12);
}

#[test]
fn verification_bodies_are_watertight_half_and_full() {
    let specs = [
        BodySpec::SphereCone {
            nose_radius: 0.2,
            half_angle_deg: 20.0,
            base_radius: 0.6,
        },
        BodySpec::OgiveCylinder {
            radius: 0.5,
            ogive_length: 2.0,
            tip_radius: 0.05,
            cylinder_length: 3.0,
        },
        BodySpec::FlatPlate {
            chord: 1.0,
            span: 2.0,
            thickness: 0.02,
            span_spacing: Default::default(),
            tip: Default::default(),
            tip_edge_size: None,
        },
        BodySpec::Wedge {
            half_angle_deg: 10.0,
            length: 1.0,
            width: 0.1,
        },
        BodySpec::Ramp {
            plate_length: 1.0,
            ramp_angle_deg: 15.0,
            ramp_length: 0.5,
            thickness: 0.05,
            width: 0.1,
        },
    ];
    for spec in specs {
        for symmetry in [Symmetry::Half, Symmetry::Full] {
            let s = body(spec.clone(), symmetry, 1.0);
            assert_clean(&format!("{spec:?} {symmetry:?}"), &s);
            assert!(s.enclosed_volume() > 0.0);
        }
    }
}

fn horus(symmetry: Symmetry) -> (HorusParams, BuiltBody) {
    let p = HorusParams::default_horus();
    let spec = GeometrySpec {
        kind: GeometryKind::Horus(Box::new(p.clone())),
        symmetry,
    };
    (p, build_surface(&spec, Resolution(1.0)).unwrap())
}

#[test]
fn horus_is_watertight_and_matches_its_length_span_and_planform() {
    for symmetry in [Symmetry::Half, Symmetry::Full] {
        let (p, b) = horus(symmetry);
        assert_clean(&format!("HORUS {symmetry:?}"), &b.surface);
        let (lo, hi) = b.surface.bounding_box();
        // Length and span are exact construction parameters (nodes lie on the
        // nose tip, base and tip edge): round-off tolerance.
        assert!(
            (hi[0] - lo[0] - p.fuselage.length).abs() < 1e-9,
            "length {}",
            hi[0] - lo[0]
        );
        let span = if symmetry == Symmetry::Half {
            2.0 * hi[1]
        } else {
            hi[1] - lo[1]
        };
        assert!((span - 2.0 * p.wing.semi_span).abs() < 1e-9, "span {span}");
        // Planform: projected area of upward faces vs the analytic integral of
        // the edge s(x). Reference: HorusParams::planform_area (Simpson, 2e4
        // panels). The polygonal nose circle between stations is the only
        // difference: allow 0.3 %.
        let factor = if symmetry == Symmetry::Half { 0.5 } else { 1.0 };
        let exact = factor * p.planform_area();
        let measured = b.surface.planform_area();
        assert!(
            (measured - exact).abs() < 3e-3 * exact,
            "planform {measured} vs {exact}"
        );
        for name in [
            "nose",
            "fuselage",
            "wing",
            "base",
            "body_flap",
            "elevon_right",
            "fin_right",
            "rudder_right",
        ] {
            assert!(b.surface.part_area(name) > 0.0, "{name} missing");
        }
    }
}

#[test]
fn deflection_moves_exactly_the_tagged_part_rigidly_and_stays_watertight() {
    let (_, b) = horus(Symmetry::Full);
    let cases = [
        ("body_flap", -20.0),
        ("body_flap", 20.0),
        ("elevon_left", 5.0),
        ("elevon_right", -15.0),
        ("rudder_right", 5.0),
        ("rudder_left", 5.0),
    ];
    for (name, deg) in cases {
        let mut s = b.surface.clone();
        let d = Deflections::none().with_deg(name, deg);
        apply_deflections(&mut s, &b.control_surfaces, &d).unwrap();
        let part = s.find_part(name).unwrap();
        let moved = part_nodes(&s, part);
        let control = b.control_surfaces.iter().find(|c| c.part == name).unwrap();
        for n in 0..s.nodes.len() {
            let before = b.surface.nodes[n];
            let after = s.nodes[n];
            if moved.binary_search(&(n as u32)).is_ok() {
                let expected = control.rotate(before, deg.to_radians());
                // Same formula, same input: round-off only.
                assert!(
                    dist(after, expected) < 1e-12,
                    "{name}: node {n} not rigidly rotated"
                );
            } else {
                assert_eq!(before, after, "{name}: node {n} outside the part moved");
            }
        }
        // Rigid: pairwise distances inside the part are preserved (sampled), round-off.
        for w in moved.windows(7).step_by(5) {
            let (a, c) = (w[0] as usize, w[6] as usize);
            let d0 = dist(b.surface.nodes[a], b.surface.nodes[c]);
            assert!((dist(s.nodes[a], s.nodes[c]) - d0).abs() < 1e-12);
        }
        // The trailing edge really moved: max displacement = chord * 2 sin(delta/2) scale.
        let max_move = moved
            .iter()
            .map(|&n| dist(s.nodes[n as usize], b.surface.nodes[n as usize]))
            .fold(0.0, f64::max);
        assert!(max_move > 0.05, "{name}: nothing moved ({max_move})");
        assert_clean(&format!("{name}={deg}"), &s);
    }
}

#[test]
fn half_model_rejects_asymmetric_and_unknown_deflections() {
    let (_, b) = horus(Symmetry::Half);
    let mut s = b.surface.clone();
    let sym = Deflections::parse_deg("elevon_left=5,elevon_right=5").unwrap();
    apply_deflections(&mut s, &b.control_surfaces, &sym).unwrap();
    let asym = Deflections::parse_deg("elevon_left=5").unwrap();
    assert!(apply_deflections(&mut s, &b.control_surfaces, &asym).is_err());
    let unknown = Deflections::parse_deg("canard=5").unwrap();
    assert!(apply_deflections(&mut s, &b.control_surfaces, &unknown).is_err());
}

fn sphere() -> SurfaceMesh {
    bodies::revolve(
        &bodies::sphere_meridian(1.0, 10),
        20,
        Symmetry::Full,
        "sphere",
    )
}

#[test]
fn clean_sphere_has_no_defects_at_all() {
    assert!(check_surface(&sphere()).defects.is_empty());
}

#[test]
fn seeded_hole_is_caught() {
    let mut s = sphere();
    s.triangles.remove(37);
    s.triangle_part.remove(37);
    let c = check_surface(&s);
    let open = c
        .defects
        .iter()
        .filter(|d| matches!(d, Defect::NonManifoldEdge { .. }))
        .count();
    assert_eq!(open, 3);
    assert!(c.fatal());
}

#[test]
fn seeded_duplicate_node_is_caught() {
    let mut s = sphere();
    let t = 50;
    let old = s.triangles[t][0];
    let copy = s.push_node(s.nodes[old as usize]);
    s.triangles[t][0] = copy;
    let c = check_surface(&s);
    assert!(c
        .defects
        .iter()
        .any(|d| matches!(d, Defect::DuplicateNode { nodes, .. } if nodes.contains(&copy))));
    assert!(c.fatal());
}

#[test]
fn seeded_flipped_triangle_is_caught() {
    let mut s = sphere();
    s.triangles[80].swap(1, 2);
    let c = check_surface(&s);
    let flips = c
        .defects
        .iter()
        .filter(|d| {
            matches!(d, Defect::InconsistentOrientation { triangles, .. } if triangles.contains(&80))
        })
        .count();
    assert_eq!(flips, 3, "{:?}", c.defects);
}

#[test]
fn seeded_self_intersection_is_caught() {
    let mut s = sphere();
    let far = s.nodes.iter().position(|p| p[0] > 1.9).unwrap();
    // Pull a node near the rear pole through the body and out of the front.
    s.nodes[far] = [-0.5, 0.05, 0.02];
    let c = check_surface(&s);
    assert!(c
        .defects
        .iter()
        .any(|d| matches!(d, Defect::SelfIntersection { .. })));
}

#[test]
fn default_file_parses_and_names_bad_fields() {
    let p = HorusParams::default_horus();
    assert_eq!(p.fuselage.nose_radius, 0.8);
    let text =
        aero_host::geometry::horus::DEFAULT_TOML.replace("nose_radius = 0.8", "nose_radus = 0.8");
    let err = HorusParams::from_toml(&text, "x.toml")
        .unwrap_err()
        .to_string();
    assert!(err.contains("nose_radus"), "{err}");
}

#[test]
fn inconsistent_parameters_are_rejected_with_the_field_name() {
    let base = aero_host::geometry::horus::DEFAULT_TOML;
    for (from, to, field) in [
        ("crank_x = 19.0", "crank_x = 24.0", "crank_x"),
        ("chord = 1.5 ", "chord = 3.0 ", "elevons.chord"),
        ("top_z = 3.5", "top_z = -1.0", "fins"),
        (
            "nose_radius = 0.8",
            "nose_radius = -0.8",
            "fuselage.nose_radius",
        ),
    ] {
        assert!(base.contains(from), "{from}");
        let err = HorusParams::from_toml(&base.replacen(from, to, 1), "h.toml")
            .unwrap_err()
            .to_string();
        assert!(err.contains(field), "{to}: {err}");
    }
}

#[test]
fn span_stations_end_exactly_and_tip_cosine_clusters_at_the_tip() {
    use bodies::SpanSpacing;
    let semispan = 1.3;
    for n in [3usize, 6, 18] {
        let uniform = SpanSpacing::Uniform.stations(semispan, n);
        let cosine = SpanSpacing::TipCosine.stations(semispan, n);
        for st in [&uniform, &cosine] {
            assert_eq!(st.len(), n + 1);
            // Root and tip are construction points: exact (s n / n is s
            // for these n).
            assert_eq!((st[0], st[n]), (0.0, semispan));
            assert!(st.windows(2).all(|w| w[1] > w[0]), "{st:?}");
        }
        // Reference: the definitions, y_i = s i/n and y_i = s sin(pi i/2n);
        // round-off tolerance.
        let h = PI / (2.0 * n as f64);
        let tip_panel = semispan * (1.0 - h.cos());
        assert!((cosine[n] - cosine[n - 1] - tip_panel).abs() < 1e-12);
        assert!((cosine[1] - semispan * h.sin()).abs() < 1e-12);
        assert!(uniform
            .windows(2)
            .all(|w| (w[1] - w[0] - semispan / n as f64).abs() < 1e-12));
    }
}

fn plate(span_spacing: bodies::SpanSpacing, tip: bodies::TipShape) -> BodySpec {
    BodySpec::FlatPlate {
        chord: 1.0,
        span: 2.0,
        thickness: 0.01,
        span_spacing,
        tip,
        tip_edge_size: None,
    }
}

#[test]
fn flat_plate_tip_options_are_watertight_with_the_exact_planform() {
    use bodies::{SpanSpacing, TipShape};
    // Coarse flat_plate: 16 chordwise cells, 6 spanwise panels per semispan,
    // 5 % bevels (geometry::build_surface).
    let section = bodies::Profile2d::flat_plate(1.0, 0.01, 0.05, 16).area();
    for spacing in [SpanSpacing::Uniform, SpanSpacing::TipCosine] {
        let last_panel = 1.0 - spacing.stations(1.0, 6)[5];
        for tip in [TipShape::Flat, TipShape::Sharp] {
            for (symmetry, share) in [(Symmetry::Half, 0.5), (Symmetry::Full, 1.0)] {
                let name = format!("{spacing:?} {tip:?} {symmetry:?}");
                let s = body(plate(spacing, tip), symmetry, 1.0);
                assert_clean(&name, &s);
                // Planform c b: every node lies on the rectangle's edges or
                // inside it, the knife edge included; round-off tolerance.
                let planform = s.planform_area();
                assert!((planform - 2.0 * share).abs() < 1e-12, "{name}: {planform}");
                let (lo, hi) = s.bounding_box();
                assert_eq!(hi[1], 1.0, "{name}");
                let volume = s.enclosed_volume() / share;
                match tip {
                    // Prism of the section over the span: exact.
                    TipShape::Flat => {
                        assert!((volume - 2.0 * section).abs() < 1e-12, "{name}: {volume}")
                    }
                    // The last panel tapers to a knife edge: the volume lies
                    // strictly between the prisms without and with that
                    // panel (a linear taper gives half of it on the flat part).
                    TipShape::Sharp => {
                        let (without, with) = (2.0 * section * (1.0 - last_panel), 2.0 * section);
                        assert!(volume > without && volume < with, "{name}: {volume}");
                        assert!(lo[2] < 0.0 && hi[2] > 0.0);
                    }
                }
            }
        }
    }
}

#[test]
fn flat_plate_default_options_stay_out_of_the_serialized_body() {
    use bodies::{SpanSpacing, TipShape};
    // Case cache keys hash the serialized body: a plain plate must serialize
    // as before the options existed.
    let plain = serde_json::to_string(&plate(SpanSpacing::Uniform, TipShape::Flat)).unwrap();
    assert_eq!(
        plain,
        r#"{"body":"flat_plate","chord":1.0,"span":2.0,"thickness":0.01}"#
    );
    let set = serde_json::to_string(&plate(SpanSpacing::TipCosine, TipShape::Sharp)).unwrap();
    assert!(set.contains(r#""span_spacing":"tip_cosine""#) && set.contains(r#""tip":"sharp""#));
    // Without tip_edge_size the surface carries no refinement either, so
    // the gmsh input of existing plate cases is unchanged.
    let s = body(
        plate(SpanSpacing::TipCosine, TipShape::Flat),
        Symmetry::Full,
        1.0,
    );
    assert!(s.edge_refinements.is_empty());
}

fn refined_plate(tip: bodies::TipShape, size: f64) -> BodySpec {
    BodySpec::FlatPlate {
        chord: 1.0,
        span: 2.0,
        thickness: 0.01,
        span_spacing: bodies::SpanSpacing::TipCosine,
        tip,
        tip_edge_size: Some(size),
    }
}

#[test]
fn flat_plate_tip_edge_size_marks_the_tip_outline_at_every_level() {
    use bodies::TipShape;
    // Coarse plate: 16 chordwise cells plus the two bevel stations, so 19
    // stations per surface line. Flat tip: the closed outline (upper and
    // lower lines, 2 x 18 edges) plus the cap's rungs and diagonals, all on
    // y = +-s; sharp tip: the knife edge alone (18 edges).
    for (tip, per_tip) in [(TipShape::Flat, None), (TipShape::Sharp, Some(18))] {
        for (symmetry, tips) in [(Symmetry::Half, 1), (Symmetry::Full, 2)] {
            for (r, level) in [(1.0, "coarse"), (2.0, "medium"), (3.0, "fine")] {
                let name = format!("{tip:?} {symmetry:?} {level}");
                let s = body(refined_plate(tip, 0.01), symmetry, r);
                assert_clean(&name, &s);
                assert_eq!(s.edge_refinements.len(), 1, "{name}");
                let refinement = &s.edge_refinements[0];
                // The size is the coarse size over the level's resolution factor.
                assert!((refinement.size - 0.01 / r).abs() < 1e-15, "{name}");
                for &[a, b] in &refinement.edges {
                    let (pa, pb) = (s.nodes[a as usize], s.nodes[b as usize]);
                    assert!(
                        pa[1].abs() == 1.0 && pb[1] == pa[1],
                        "{name}: {pa:?} {pb:?}"
                    );
                    let joined = s.triangles.iter().any(|t| t.contains(&a) && t.contains(&b));
                    assert!(joined, "{name}: {a}-{b} is not a wall edge");
                }
                let n = refinement.edges.len();
                if r == 1.0 {
                    match per_tip {
                        Some(k) => assert_eq!(n, k * tips, "{name}"),
                        None => assert!(n >= 2 * 18 * tips, "{name}: {n}"),
                    }
                }
                // Both tips of a full model, equally.
                let right = refinement
                    .edges
                    .iter()
                    .filter(|e| s.nodes[e[0] as usize][1] > 0.0)
                    .count();
                assert_eq!(right * tips, n, "{name}");
            }
        }
    }
    // The option does not move a single wall node: the refinement is a
    // volume-mesh matter.
    let plain = body(
        plate(bodies::SpanSpacing::TipCosine, TipShape::Flat),
        Symmetry::Full,
        1.0,
    );
    let refined = body(refined_plate(TipShape::Flat, 0.01), Symmetry::Full, 1.0);
    assert_eq!(plain.nodes, refined.nodes);
    assert_eq!(plain.triangles, refined.triangles);
}

#[test]
fn flat_plate_bad_tip_edge_size_names_the_key_and_the_range() {
    let base = "body = \"flat_plate\"\nchord = 2.0\nspan = 2.0\nthickness = 0.01\n";
    for value in ["0.0", "-0.01", "2.5", "0.0001", "nan", "inf"] {
        let err = GeometrySpec::from_toml(
            &format!("{base}tip_edge_size = {value}\n"),
            std::path::Path::new("w.toml"),
            Symmetry::Full,
        )
        .unwrap_err()
        .to_string();
        assert!(
            err.contains("w.toml") && err.contains("tip_edge_size") && err.contains("0.002 m"),
            "{value}: {err}"
        );
    }
    let err = GeometrySpec::from_toml(
        &format!("{base}tip_edge_size = \"fine\"\n"),
        std::path::Path::new("w.toml"),
        Symmetry::Full,
    )
    .unwrap_err()
    .to_string();
    assert!(err.contains("tip_edge_size"), "{err}");
    // The smallest and the largest allowed sizes are accepted.
    for value in ["0.002", "2.0"] {
        GeometrySpec::from_toml(
            &format!("{base}tip_edge_size = {value}\n"),
            std::path::Path::new("w.toml"),
            Symmetry::Full,
        )
        .unwrap();
    }
}

#[test]
fn flat_plate_bad_choices_name_the_key_and_the_choices() {
    let base = "body = \"flat_plate\"\nchord = 1.0\nspan = 2.0\nthickness = 0.01\n";
    for (extra, key, expected) in [
        ("span_spacing = \"tip_cosin\"", "span_spacing", "tip_cosine"),
        ("tip = 3", "tip", "quoted name"),
        ("tip = \"round\"", "tip", "sharp"),
    ] {
        let err = GeometrySpec::from_toml(
            &format!("{base}{extra}\n"),
            std::path::Path::new("w.toml"),
            Symmetry::Full,
        )
        .unwrap_err()
        .to_string();
        assert!(
            err.contains("w.toml") && err.contains(key) && err.contains(expected),
            "{extra}: {err}"
        );
    }
}

#[test]
fn uniform_flat_tip_plate_is_the_plain_extrusion_to_the_bit() {
    use bodies::{SpanSpacing, TipShape};
    // The plate before the options existed: the profile extruded over equal
    // panels with a flat cap (coarse: 16 chord cells, 6 panels). Results and
    // meshes of existing plate cases must not move.
    let profile = bodies::Profile2d::flat_plate(1.0, 0.01, 0.05, 16);
    let plain = bodies::extrude(&profile, 0.0, 1.0, 6, false, "plate");
    let built = body(
        plate(SpanSpacing::Uniform, TipShape::Flat),
        Symmetry::Half,
        1.0,
    );
    assert_eq!(built.nodes, plain.nodes);
    assert_eq!(built.triangles, plain.triangles);
}

fn finner(diameter: f64) -> BodySpec {
    BodySpec::BasicFinner {
        diameter,
        fin_chord: None,
        fin_span: None,
        trailing_edge_thickness: None,
    }
}

/// The Basic Finner wall is watertight where the fins meet the cylinder, at
/// every resolution, half and full. References: the definition's
/// dimensions (docs/validation.md): length 10 d, tip-to-tip span 3 d; the
/// volume of the fins' wedges (4 x chord x span x TE / 2 = 0.16 d^3 for the
/// standard fins, exact: plane faces) plus the inscribed polyhedron of the
/// cone-cylinder, which is below the analytic pi d^2/4 (L - 2/3 L_cone) by
/// the inscribed-polygon deficit 1 - sin(2 pi/n)/(2 pi/n) of its smallest
/// azimuth count n (12 cells over 180 deg at coarse) and above it with the
/// deficit of the fin root strips (segments under the fins, < 0.1 %).
#[test]
fn basic_finner_is_watertight_with_the_definition_s_dimensions() {
    let d = 0.02;
    let cone_cal = 0.5 / 10f64.to_radians().tan();
    let body_volume = PI * d * d / 4.0 * (10.0 - 2.0 * cone_cal / 3.0) * d;
    // Fin volume outside the cylinder: the wedge over the exposed span.
    let fin_volume = 4.0 * 0.5 * d * d * 0.08 * d;
    for r in [1.0, 2.0] {
        for (symmetry, factor) in [(Symmetry::Half, 0.5), (Symmetry::Full, 1.0)] {
            let s = body(finner(d), symmetry, r);
            assert_clean(&format!("finner {symmetry:?} r={r}"), &s);
            let (lo, hi) = s.bounding_box();
            assert!((hi[0] - lo[0] - 10.0 * d).abs() < 1e-12 * d);
            // Tip plane 1.5 d from the axis (3 d tip to tip); its farthest
            // corner is the trailing edge's, 0.04 d off the fin plane.
            let reach = s.nodes.iter().map(|p| p[1].hypot(p[2])).fold(0.0, f64::max);
            assert!((reach - 1.5f64.hypot(0.04) * d).abs() < 1e-9 * d, "{reach}");
            let n = 12.0 * r * 2.0;
            let deficit = 1.0 - (2.0 * PI / n).sin() / (2.0 * PI / n);
            let expected = factor * (body_volume + fin_volume);
            let v = s.enclosed_volume();
            let rel = (v - expected) / expected;
            assert!(
                rel < 1e-3 && rel > -deficit,
                "{symmetry:?} r={r}: volume {v:e} vs {expected:e} ({rel:e}, deficit {deficit:e})"
            );
            for part in ["cone", "cylinder", "fins", "base"] {
                assert!(s.part_area(part) > 0.0, "{part}");
            }
        }
    }
}

#[test]
fn basic_finner_rejects_bad_dimensions_naming_the_field() {
    let bad = [
        (finner(-1.0), "diameter"),
        (
            BodySpec::BasicFinner {
                diameter: 0.02,
                fin_chord: Some(0.2),
                fin_span: None,
                trailing_edge_thickness: None,
            },
            "fin_chord",
        ),
        (
            BodySpec::BasicFinner {
                diameter: 0.02,
                fin_chord: None,
                fin_span: Some(0.0),
                trailing_edge_thickness: None,
            },
            "fin_span",
        ),
        (
            BodySpec::BasicFinner {
                diameter: 0.02,
                fin_chord: None,
                fin_span: None,
                trailing_edge_thickness: Some(0.01),
            },
            "trailing_edge_thickness",
        ),
    ];
    for (spec, field) in bad {
        let built = build_surface(
            &GeometrySpec {
                kind: GeometryKind::Body(spec),
                symmetry: Symmetry::Half,
            },
            Resolution(1.0),
        );
        let Err(err) = built else {
            panic!("{field}: accepted")
        };
        assert!(err.to_string().contains(field), "{err}");
    }
    let text = "body = \"basic_finner\"\ndiameter = 0.02\nfin_cord = 0.02\n";
    let err = GeometrySpec::from_toml(text, std::path::Path::new("f.toml"), Symmetry::Half)
        .expect_err("unknown key")
        .to_string();
    assert!(err.contains("fin_cord"), "{err}");
}

fn agard_b(diameter: f64, thickness_ratio: Option<f64>) -> BodySpec {
    BodySpec::AgardB {
        diameter,
        body_length: None,
        wing_span: None,
        trailing_edge_x: None,
        thickness_ratio,
    }
}

fn agard_b_standard(d: f64) -> AgardBDimensions {
    AgardBDimensions::resolve(d, None, None, None, None).unwrap()
}

/// Exact volume of the AGARD-B body of revolution: the nose integral
/// pi R^2 3D int_0^1 (2s - 2s^3 + s^4)^2 ds (the square is
/// 4s^2 - 8s^4 + 4s^5 + 4s^6 - 4s^7 + s^8, integrated term by term), then
/// the cylinder to 8.5 D.
fn agard_b_body_volume(dims: &AgardBDimensions) -> f64 {
    let nose_integral = 4.0 / 3.0 - 8.0 / 5.0 + 4.0 / 6.0 + 4.0 / 7.0 - 4.0 / 8.0 + 1.0 / 9.0;
    let nose = 3.0 * dims.diameter;
    PI * dims.radius().powi(2) * (nose * nose_integral + dims.body_length - nose)
}

/// Exact area of the biconvex circular-arc section of chord `c`: two
/// circular segments of radius rho and half angle theta.
fn agard_b_section_area(thickness_ratio: f64, c: f64) -> f64 {
    if c <= 0.0 {
        return 0.0;
    }
    let h = 0.5 * thickness_ratio * c;
    let rho = (0.25 * c * c + h * h) / (2.0 * h);
    let theta = (0.5 * c / rho).asin();
    rho * rho * (2.0 * theta - (2.0 * theta).sin())
}

/// Exact volume of one exposed wing panel from y = R to the tip: the
/// section scales with c^2 and c is linear in y, so Simpson's rule is exact.
fn agard_b_panel_volume(dims: &AgardBDimensions, thickness_ratio: f64) -> f64 {
    let (a, b) = (dims.radius(), 0.5 * dims.wing_span);
    let f = |y: f64| agard_b_section_area(thickness_ratio, dims.chord(y));
    (b - a) / 6.0 * (f(a) + 4.0 * f(0.5 * (a + b)) + f(b))
}

#[test]
fn agard_b_reference_quantities_match_the_definition() {
    let dims = agard_b_standard(1.0);
    // docs/validation.md, AGARD-B definition table (lengths in D).
    assert!((dims.reference_area() - 4.0 * 3f64.sqrt()).abs() < 1e-12);
    assert!((dims.mean_aerodynamic_chord() - 2.309).abs() < 5e-4);
    assert!((dims.moment_reference_x() - 5.943).abs() < 5e-4);
    assert!((dims.root_leading_edge_x() - 4.5).abs() < 5e-4);
    assert!((dims.chord(dims.radius()) - 2.598).abs() < 5e-4);
    assert!((dims.apex_x() - 3.634).abs() < 5e-4);
    let spec = GeometrySpec {
        kind: GeometryKind::Body(agard_b(1.0, None)),
        symmetry: Symmetry::Half,
    };
    let reference = spec.reference();
    assert_eq!(reference.area, dims.reference_area());
    assert_eq!(reference.length, dims.mean_aerodynamic_chord());
    assert_eq!(reference.moment_x, dims.moment_reference_x());
}

/// The AGARD-B wall is watertight, half and full, at the coarse and medium
/// resolutions, with the definition's planform area and volume.
///
/// Planform (z-projection of the upward faces): int_0^L r dx of the body
/// plus the exposed wing panel (R to the tip, a triangle) per half. The
/// wing's planform is exact (straight edges through nodes); the body's
/// outline runs through the root-strip columns, which the wing's root
/// continues, so the only difference is that of the nose profile's chords
/// (12 r equal steps over 3 D), which lie below the concave profile by the
/// trapezoid rule's deficit (about h^2 / 12 int |r''| dx = h^2 / 36):
/// the wall's planform must be that of the exact outline with the nose's
/// chords, to 1e-9.
///
/// Volume: below the exact body-plus-panels value by at most the
/// inscribed-polygon deficit 1 - sin(2 pi/n)/(2 pi/n) of the body's
/// azimuth cells (n = 24 r over 360 deg) plus the nose meridian's chords
/// (the exact nose volume less that of the frustums on its 12 r steps;
/// the wing's own volume is tested below); above it by at most the sliver
/// of wing between the root curve and y = R, which the exact panel leaves
/// out (< 1e-4 of the whole).
#[test]
fn agard_b_is_watertight_with_the_exact_planform_and_volume() {
    let d = 0.05;
    let dims = agard_b_standard(d);
    let nose = 3.0 * d;
    // int_0^3D R (2s - 2s^3 + s^4) dx = R 3D (1 - 1/2 + 1/5).
    let body_planform = dims.radius() * nose * 0.7 + dims.radius() * (dims.body_length - nose);
    let panel_planform = 0.5 * dims.chord(dims.radius()) * (0.5 * dims.wing_span - dims.radius());
    for r in [1.0, 2.0] {
        for (symmetry, factor) in [(Symmetry::Half, 1.0), (Symmetry::Full, 2.0)] {
            let s = body(agard_b(d, None), symmetry, r);
            assert_clean(&format!("agard-b {symmetry:?} r={r}"), &s);
            let (lo, hi) = s.bounding_box();
            assert!((hi[0] - lo[0] - 8.5 * d).abs() < 1e-12 * d);
            assert!((hi[1] - 2.0 * d).abs() < 1e-12 * d);
            let cells = (12.0 * r) as usize;
            let profile = |k: usize| {
                let s = k as f64 / cells as f64;
                dims.radius() * s * (2.0 - 2.0 * s * s + s * s * s)
            };
            let trapezoid = (0..cells)
                .map(|k| 0.5 * (profile(k) + profile(k + 1)) * nose / cells as f64)
                .sum::<f64>();
            let chords = dims.radius() * nose * 0.7 - trapezoid;
            let planform = factor * (body_planform + panel_planform - chords);
            let a = s.planform_area();
            assert!(
                ((a - planform) / planform).abs() < 1e-9,
                "{symmetry:?} r={r}: planform {a:e} vs {planform:e} (nose chords {chords:e})"
            );
            let n = 24.0 * r;
            let exact = 0.5 * factor * agard_b_body_volume(&dims)
                + factor * agard_b_panel_volume(&dims, dims.thickness_ratio);
            let frustums = (0..cells)
                .map(|k| {
                    let (a, b) = (profile(k), profile(k + 1));
                    PI * nose / cells as f64 * (a * a + a * b + b * b) / 3.0
                })
                .sum::<f64>();
            let nose_integral =
                4.0 / 3.0 - 8.0 / 5.0 + 4.0 / 6.0 + 4.0 / 7.0 - 4.0 / 8.0 + 1.0 / 9.0;
            let meridian =
                0.5 * factor * (PI * dims.radius().powi(2) * nose * nose_integral - frustums);
            let deficit = 1.0 - (2.0 * PI / n).sin() / (2.0 * PI / n) + meridian / exact;
            let v = s.enclosed_volume();
            let rel = (v - exact) / exact;
            println!("{symmetry:?} r={r}: planform {a:e} vs {planform:e}, volume {rel:e} (deficit bound {deficit:e})");
            assert!(
                rel < 1e-4 && rel > -deficit,
                "{symmetry:?} r={r}: volume {v:e} vs {exact:e} ({rel:e}, deficit {deficit:e})"
            );
            for part in ["nose", "cylinder", "wing", "base"] {
                assert!(s.part_area(part) > 0.0, "{part}");
            }
            assert_eq!(s.edge_refinements.len(), 1);
        }
    }
}

/// The wing's own volume: the half wall's volume less that of the same
/// model with a wing a thousand times thinner (same grid), against the
/// exact panel volume from y = R. Two effects: the triangulated sections
/// are inscribed polygons of the arcs (below, falling as the square of the
/// chordwise cell), and the exact panel leaves out the sliver of wing
/// between the root curve y = sqrt(R^2 - z^2) and y = R (above:
/// int h^3 / (3 R) dx over the root chord, about 1.2e-3 of the panel).
/// Measured -1.6e-3 (coarse), +2.1e-4 (medium), +9.4e-4 (r = 4, tending to
/// the sliver): asserted within 5e-3.
#[test]
fn agard_b_wing_volume_matches_the_circular_arc_sections() {
    let d = 0.05;
    let dims = agard_b_standard(d);
    let thin = 0.04e-3;
    let exact =
        agard_b_panel_volume(&dims, dims.thickness_ratio) - agard_b_panel_volume(&dims, thin);
    for r in [1.0, 2.0, 4.0] {
        let v = body(agard_b(d, None), Symmetry::Half, r).enclosed_volume()
            - body(agard_b(d, Some(thin)), Symmetry::Half, r).enclosed_volume();
        let rel = (v - exact) / exact;
        println!("r={r}: wing volume {v:e} vs {exact:e} ({rel:e})");
        assert!(rel.abs() < 5e-3, "r={r}: {rel:e}");
    }
}

#[test]
fn agard_b_rejects_bad_dimensions_naming_the_field() {
    let d = 0.05;
    let resolve = AgardBDimensions::resolve;
    let cases = [
        (resolve(-d, None, None, None, None), "diameter"),
        (resolve(d, Some(2.0 * d), None, None, None), "body_length"),
        (resolve(d, None, Some(0.5 * d), None, None), "wing_span"),
        (resolve(d, None, None, None, Some(0.0)), "thickness_ratio"),
        (
            resolve(d, None, None, Some(9.0 * d), None),
            "trailing_edge_x",
        ),
        // A wider wing's root would start on the nose.
        (
            resolve(d, None, Some(8.0 * d), None, None),
            "trailing_edge_x",
        ),
    ];
    for (result, field) in cases {
        let Err(err) = result else {
            panic!("{field}: accepted")
        };
        assert!(err.to_string().contains(field), "{field}: {err}");
    }
    let text = "body = \"agard_b\"\ndiameter = 0.05\nwing_spn = 0.2\n";
    let err = GeometrySpec::from_toml(text, std::path::Path::new("a.toml"), Symmetry::Half)
        .expect_err("unknown key")
        .to_string();
    assert!(err.contains("wing_spn"), "{err}");
}

/// Exact construction (geometry/horus.rs, `fins.cant_deg`): the fin is
/// sheared outboard, every fin node moving by (z - root z) tan(cant) in y
/// and nowhere else; the fin top at z = top_z moves by (top_z - root) tan(cant).
#[test]
fn fin_cant_leans_the_fin_outboard_by_its_height_times_tan_cant_and_stays_watertight() {
    let (p, vertical) = horus(Symmetry::Full);
    let mut canted = p.clone();
    canted.fins.cant_deg = 10.0;
    let spec = GeometrySpec {
        kind: GeometryKind::Horus(Box::new(canted)),
        symmetry: Symmetry::Full,
    };
    let leaned = build_surface(&spec, Resolution(1.0)).unwrap();
    let (a, b) = (&vertical.surface, &leaned.surface);
    assert_eq!(a.nodes.len(), b.nodes.len());
    // Quads are split along their shorter diagonal, so only the count is kept.
    assert_eq!(a.triangles.len(), b.triangles.len());
    let fin = a.find_part("fin_right").unwrap();
    let fin_nodes = part_nodes(a, fin);
    let root_z = fin_nodes
        .iter()
        .map(|&n| a.nodes[n as usize][2])
        .fold(f64::INFINITY, f64::min);
    let tan = 10f64.to_radians().tan();
    let mut top_shift: f64 = 0.0;
    for (n, (before, after)) in a.nodes.iter().zip(&b.nodes).enumerate() {
        let dy = after[1] - before[1];
        assert_eq!(
            (before[0], before[2]),
            (after[0], after[2]),
            "node {n}: only y moves"
        );
        if dy != 0.0 {
            // Outboard: +y on the right fin, -y on its mirror image.
            assert!(
                before[2] > root_z - 1e-9,
                "node {n} below the fin root moved"
            );
            // Each ring sits at a fraction of the height above its own root
            // node, which lies at or above the lowest root.
            let most = (before[2] - root_z) * tan;
            assert!(
                dy.abs() <= most + 1e-9,
                "node {n}: moved {dy}, at most {most}"
            );
            assert_eq!(dy.signum(), before[1].signum(), "node {n} leans inboard");
            if (before[2] - p.fins.top_z).abs() < 1e-9 {
                top_shift = top_shift.max(dy.abs());
            }
        }
    }
    assert!(
        top_shift >= 0.5 * (p.fins.top_z - root_z) * tan,
        "the fin top moved only {top_shift}"
    );
    assert!(top_shift <= (p.fins.top_z - root_z) * tan + 1e-9);
    assert_clean("fins canted 10 deg", b);
    assert_eq!(
        vertical.control_surfaces.len(),
        leaned.control_surfaces.len()
    );
}
