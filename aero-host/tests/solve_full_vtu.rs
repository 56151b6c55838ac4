//! `aero-host solve` on the HORUS-2B half model writes `surface_full.vtu`
//! beside `surface.vtu`: the vehicle mirrored in y = 0 with the nodes on the
//! symmetry plane shared, so it has exactly 2 n - n_plane points (n and
//! n_plane counted from the half model's surface.csv) and twice the cells;
//! both files carry part names and units as field data.
//! A 5-iteration inviscid run keeps it short (it exits unconverged but
//! writes every output). Needs gmsh; fails unless STAB_ALLOW_MISSING_GMSH=1.

mod euler_common;

use std::path::Path;
use std::process::Command;

fn attribute_number(xml: &roxmltree::Document<'_>, attribute: &str) -> usize {
    xml.descendants()
        .find(|n| n.has_tag_name("Piece"))
        .and_then(|n| n.attribute(attribute))
        .and_then(|v| v.parse().ok())
        .unwrap_or_else(|| panic!("Piece {attribute}"))
}

/// A VTK `FieldData` string array: byte codes, 0 after each string.
fn field_strings(xml: &roxmltree::Document<'_>, name: &str) -> Vec<String> {
    let node = xml
        .descendants()
        .filter(|n| n.has_tag_name("DataArray") && n.attribute("type") == Some("String"))
        .find(|n| n.attribute("Name") == Some(name))
        .unwrap_or_else(|| panic!("field data {name} missing"));
    let bytes: Vec<u8> = node
        .text()
        .unwrap_or("")
        .split_whitespace()
        .map(|t| t.parse().unwrap())
        .collect();
    bytes
        .split(|&b| b == 0)
        .filter(|s| !s.is_empty())
        .map(|s| String::from_utf8(s.to_vec()).unwrap())
        .collect()
}

#[test]
fn half_model_solve_writes_a_mirrored_full_vehicle() {
    if euler_common::gmsh_missing() {
        return;
    }
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("solve-full-vtu");
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let case = dir.join("case.toml");
    std::fs::write(
        &case,
        r#"
[geometry]
geometry = "builtin:horus-2b"
level = "coarse"
[freestream]
mach = 2.0
alpha_deg = 10.0
altitude = 20000.0
[solver.convergence]
max_iterations = 5
[output]
directory = "out"
"#,
    )
    .unwrap();
    let output = Command::new(env!("CARGO_BIN_EXE_aero-host"))
        .args(["solve", "--inviscid-only", "--quiet", "--case"])
        .arg(&case)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(
        stderr.contains("not converged after 5 iterations"),
        "{stderr}"
    );
    let out = dir.join("out");
    let csv = std::fs::read_to_string(out.join("surface.csv")).unwrap();
    let ys: Vec<f64> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').nth(1).unwrap().parse().unwrap())
        .collect();
    let n = ys.len();
    let n_plane = ys.iter().filter(|y| y.abs() <= 1e-6).count();
    assert!(
        n_plane > 0,
        "the half model has nodes on its symmetry plane"
    );
    assert!(ys.iter().all(|&y| y >= -1e-6), "the half model is y >= 0");

    let half_text = std::fs::read_to_string(out.join("surface.vtu")).unwrap();
    let full_text = std::fs::read_to_string(out.join("surface_full.vtu")).unwrap();
    let half = roxmltree::Document::parse(&half_text).unwrap();
    let full = roxmltree::Document::parse(&full_text).unwrap();
    assert_eq!(attribute_number(&half, "NumberOfPoints"), n);
    assert_eq!(attribute_number(&full, "NumberOfPoints"), 2 * n - n_plane);
    assert_eq!(
        attribute_number(&full, "NumberOfCells"),
        2 * attribute_number(&half, "NumberOfCells")
    );

    let half_parts = field_strings(&half, "part_names");
    let full_parts = field_strings(&full, "part_names");
    assert!(half_parts.iter().any(|p| p == "fuselage"), "{half_parts:?}");
    for side in ["elevon_left", "elevon_right"] {
        assert!(full_parts.iter().any(|p| p == side), "{full_parts:?}");
    }
    for doc in [&half, &full] {
        let units = field_strings(doc, "units");
        for expected in ["pressure: Pa", "velocity: m/s", "density: kg/m^3"] {
            assert!(units.iter().any(|u| u == expected), "{units:?}");
        }
    }
    assert!(full_text.contains("Name=\"mirror_image\""));
}
