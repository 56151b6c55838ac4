//! `aero-host solve` on the full (not half) HORUS-2B model, coarse, Mach 2,
//! alpha 10 deg, beta 0 (issue #16): every boundary-layer backtrace reaches
//! an origin, and the friction drag of the left and right halves agrees.
//! Before the stagnation-point search looked beyond the two element rings of
//! the highest-pressure node, 1 764 of 5 079 nodes (41.2 % of the wall, 1 641
//! of them on the left half) circled the nose's critical point until the step
//! limit. Needs gmsh; fails unless STAB_ALLOW_MISSING_GMSH=1.

mod euler_common;

use std::path::Path;
use std::process::Command;

/// Decode standard base64 (the VTU writer's `format="binary"` arrays).
fn base64_decode(text: &str) -> Vec<u8> {
    let value = |c: u8| match c {
        b'A'..=b'Z' => c - b'A',
        b'a'..=b'z' => c - b'a' + 26,
        b'0'..=b'9' => c - b'0' + 52,
        b'+' => 62,
        b'/' => 63,
        _ => panic!("not base64: {c}"),
    };
    let digits: Vec<u8> = text
        .bytes()
        .filter(|c| !c.is_ascii_whitespace() && *c != b'=')
        .map(value)
        .collect();
    let mut out = Vec::with_capacity(digits.len() * 3 / 4);
    for chunk in digits.chunks(4) {
        let mut bits = 0u32;
        for (k, &d) in chunk.iter().enumerate() {
            bits |= u32::from(d) << (18 - 6 * k);
        }
        out.extend(bits.to_be_bytes()[1..chunk.len()].iter());
    }
    out
}

/// A binary VTU data array (8-byte length header, then little-endian
/// values of 8 bytes each) as raw 8-byte words.
fn vtu_words(xml: &roxmltree::Document<'_>, name: &str) -> Vec<[u8; 8]> {
    let node = xml
        .descendants()
        .find(|n| n.has_tag_name("DataArray") && n.attribute("Name") == Some(name))
        .unwrap_or_else(|| panic!("data array {name}"));
    let bytes = base64_decode(node.text().unwrap_or(""));
    let length = u64::from_le_bytes(bytes[..8].try_into().unwrap()) as usize;
    bytes[8..8 + length]
        .chunks(8)
        .map(|w| w.try_into().unwrap())
        .collect()
}

/// Node positions and triangles of `surface.vtu`.
fn surface_mesh(path: &Path) -> (Vec<[f64; 3]>, Vec<[usize; 3]>) {
    let text = std::fs::read_to_string(path).unwrap();
    let xml = roxmltree::Document::parse(&text).unwrap();
    let coordinates: Vec<f64> = vtu_words(&xml, "Points")
        .into_iter()
        .map(f64::from_le_bytes)
        .collect();
    let connectivity: Vec<usize> = vtu_words(&xml, "connectivity")
        .into_iter()
        .map(|w| i64::from_le_bytes(w) as usize)
        .collect();
    (
        coordinates.chunks(3).map(|c| [c[0], c[1], c[2]]).collect(),
        connectivity.chunks(3).map(|c| [c[0], c[1], c[2]]).collect(),
    )
}

/// Columns of a CSV file by header name.
fn csv_columns(path: &Path, names: &[&str]) -> Vec<Vec<f64>> {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let index: Vec<usize> = names
        .iter()
        .map(|n| {
            header
                .iter()
                .position(|h| h == n)
                .unwrap_or_else(|| panic!("column {n}"))
        })
        .collect();
    let mut columns = vec![Vec::new(); names.len()];
    for line in lines {
        let cells: Vec<&str> = line.split(',').collect();
        for (column, &i) in columns.iter_mut().zip(&index) {
            column.push(cells[i].parse().unwrap_or(f64::NAN));
        }
    }
    columns
}

/// Sums `drag_of(triangle, area vector)` over the left (y < 0) and right
/// (y > 0) halves by triangle centroid; the area vector is half the cross
/// product of the right-handed triangle's edges (outward normal times area).
/// A `None` leaves the triangle out.
fn per_half(
    nodes: &[[f64; 3]],
    triangles: &[[usize; 3]],
    drag_of: impl Fn(&[usize; 3], [f64; 3]) -> Option<f64>,
) -> (f64, f64) {
    let (mut left, mut right) = (0.0, 0.0);
    for tri in triangles {
        let [a, b, c] = tri.map(|n| nodes[n]);
        let e1 = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
        let e2 = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
        let area_vector = [
            0.5 * (e1[1] * e2[2] - e1[2] * e2[1]),
            0.5 * (e1[2] * e2[0] - e1[0] * e2[2]),
            0.5 * (e1[0] * e2[1] - e1[1] * e2[0]),
        ];
        let Some(drag) = drag_of(tri, area_vector) else {
            continue;
        };
        let y = (a[1] + b[1] + c[1]) / 3.0;
        if y < -1e-9 {
            left += drag;
        } else if y > 1e-9 {
            right += drag;
        }
    }
    (left, right)
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// Drag (along the free stream) of the two halves from per-node force
/// densities, nodal-mean quadrature per triangle (triangles touching a node
/// without a value are left out).
fn drag_per_half(
    nodes: &[[f64; 3]],
    triangles: &[[usize; 3]],
    traction: &[[f64; 3]],
    drag_direction: [f64; 3],
) -> (f64, f64) {
    per_half(nodes, triangles, |tri, area_vector| {
        let area = dot(area_vector, area_vector).sqrt();
        let drag = tri
            .iter()
            .map(|&n| dot(traction[n], drag_direction))
            .sum::<f64>()
            * area
            / 3.0;
        drag.is_finite().then_some(drag)
    })
}

fn relative_difference(left: f64, right: f64) -> f64 {
    (left - right).abs() / (0.5 * (left + right))
}

#[test]
fn full_model_backtraces_reach_an_origin_and_halves_agree() {
    if euler_common::gmsh_missing() {
        return;
    }
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("solve-full-model-bl");
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let case = dir.join("case.toml");
    let alpha_deg: f64 = 10.0;
    std::fs::write(
        &case,
        format!(
            r#"
[geometry]
geometry = "builtin:horus-2b"
level = "coarse"
full = true
[freestream]
mach = 2.0
alpha_deg = {alpha_deg}
altitude = 20000.0
[reference]
s_ref = 110.0
b_ref = 13.0
c_ref = 23.0
moment_point = [14.0, 0.0, 0.0]
[solver.convergence]
residual_drop_orders = 3.0
coefficient_tolerance = 1e-4
max_iterations = 1000
[output]
directory = "out"
"#
        ),
    )
    .unwrap();
    let output = Command::new(env!("CARGO_BIN_EXE_aero-host"))
        .args(["solve", "--quiet", "--case"])
        .arg(&case)
        .output()
        .unwrap();
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let out = dir.join("out");
    let forces: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("forces.json")).unwrap()).unwrap();
    let bl = &forces["boundary_layer"];
    let step_limit_nodes = bl["node_status"]["step_limit"].as_u64().unwrap();
    let step_limit_share = bl["step_limit_area_share"].as_f64().unwrap();
    println!(
        "node status {}, step-limit area share {step_limit_share:.4}",
        bl["node_status"]
    );
    // Before the fix: 1 764 nodes, 41.2 % of the wall. Every walk now ends at
    // the epsilon curve or an attachment line (measured: 0 nodes); the bound
    // leaves 0.5 % of the wall for walks a changed mesh might trap.
    assert!(
        step_limit_share < 0.005,
        "step-limit share {step_limit_share} ({step_limit_nodes} nodes)"
    );

    let (nodes, triangles) = surface_mesh(&out.join("surface.vtu"));
    let flow = csv_columns(&out.join("surface.csv"), &["rho", "u", "v", "w", "p"]);
    let layer = csv_columns(&out.join("boundary_layer.csv"), &["c_f"]);
    assert_eq!(flow[0].len(), nodes.len());
    assert_eq!(layer[0].len(), nodes.len());
    let alpha = alpha_deg.to_radians();
    let drag_direction = [alpha.cos(), 0.0, alpha.sin()];
    let shear: Vec<[f64; 3]> = (0..nodes.len())
        .map(|n| {
            let v = [flow[1][n], flow[2][n], flow[3][n]];
            let speed = v.iter().map(|c| c * c).sum::<f64>().sqrt();
            // tau = c_f q_e along the edge velocity.
            let scale = layer[0][n] * 0.5 * flow[0][n] * speed;
            v.map(|c| c * scale)
        })
        .collect();
    let (friction_left, friction_right) = drag_per_half(&nodes, &triangles, &shear, drag_direction);
    let (pressure_left, pressure_right) =
        pressure_drag_per_half(&nodes, &triangles, &flow[4], drag_direction);
    let friction_asymmetry = relative_difference(friction_left, friction_right);
    let pressure_asymmetry = relative_difference(pressure_left, pressure_right);
    println!(
        "friction drag per half: left {friction_left:.2} N, right {friction_right:.2} N, \
         difference {:.3} %; pressure drag per half: left {pressure_left:.1} N, right \
         {pressure_right:.1} N, difference {:.3} %",
        100.0 * friction_asymmetry,
        100.0 * pressure_asymmetry
    );
    // Reference: exact mirror symmetry at beta = 0 (the wall mesh is the half
    // model mirrored). The Euler solution on the unstructured volume mesh is
    // not mirror-symmetric (pressure drag per half differs by 2.4 %, printed
    // above), so the boundary layer cannot be exact either; it must not add
    // to that asymmetry: measured 0.42 % (0.45 % before the fix, when the
    // step-limit nodes kept the values of their 20 000-step walks, so this
    // bound does not tell the fix apart; the step-limit share does). Bound 1 %.
    assert!(
        friction_asymmetry < 0.01,
        "friction drag halves differ by {:.3} %",
        100.0 * friction_asymmetry
    );
}

/// Pressure drag of the two halves, -p n dA with the outward normal of the
/// right-handed triangles, nodal-mean p per triangle.
fn pressure_drag_per_half(
    nodes: &[[f64; 3]],
    triangles: &[[usize; 3]],
    pressure: &[f64],
    drag_direction: [f64; 3],
) -> (f64, f64) {
    per_half(nodes, triangles, |tri, area_vector| {
        let p = tri.iter().map(|&n| pressure[n]).sum::<f64>() / 3.0;
        Some(-p * dot(area_vector, drag_direction))
    })
}
