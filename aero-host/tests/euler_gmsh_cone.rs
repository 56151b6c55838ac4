//! The M = 2, 10 deg cone on an unstructured gmsh mesh (quarter sector with
//! symmetry planes, planar outflow), the kind of mesh the OpenFOAM peer run
//! of verification-cases.md used. Needs the `gmsh` binary, hence ignored:
//! `cargo test -p aero-host --release --test euler_gmsh_cone -- --ignored --nocapture`.
//! Reference: aero_host::exact::taylor_maccoll (Cp 0.10447).

mod euler_common;
use aero_host::euler::EulerSettings;
use aero_host::exact;
use aero_host::mesh::structured::outward_faces;
use aero_host::mesh::{BoundaryFace, BoundaryKind, BoundaryPatch, VolumeMesh};
use euler_common::*;
use std::collections::HashMap;

const HALF_ANGLE_DEG: f64 = 10.0;
const OUTER_ANGLE_DEG: f64 = 36.0;
const LENGTH: f64 = 1.0;

fn geo_script(size: f64) -> String {
    let r_in = LENGTH * HALF_ANGLE_DEG.to_radians().tan();
    let r_out = LENGTH * OUTER_ANGLE_DEG.to_radians().tan();
    format!(
        "SetFactory(\"OpenCASCADE\");\n\
         Cone(1) = {{0, 0, 0, {LENGTH}, 0, 0, 0, {r_out}}};\n\
         Cone(2) = {{0, 0, 0, {LENGTH}, 0, 0, 0, {r_in}}};\n\
         Box(3) = {{0, 0, 0, {LENGTH}, {r_out}, {r_out}}};\n\
         BooleanDifference(4) = {{ Volume{{1}}; Delete; }}{{ Volume{{2}}; Delete; }};\n\
         BooleanIntersection(5) = {{ Volume{{4}}; Delete; }}{{ Volume{{3}}; Delete; }};\n\
         Mesh.CharacteristicLengthMax = {size};\n\
         Mesh.CharacteristicLengthMin = {min};\n",
        min = 0.2 * size
    )
}

/// Minimal MSH 2.2 ASCII reader: nodes and tetrahedra only.
fn read_msh2(text: &str) -> (Vec<[f64; 3]>, Vec<[u32; 4]>) {
    let mut lines = text.lines();
    let mut nodes = Vec::new();
    let mut index = HashMap::new();
    let mut tets = Vec::new();
    while let Some(line) = lines.next() {
        match line.trim() {
            "$Nodes" => {
                let n: usize = lines.next().unwrap().trim().parse().unwrap();
                for _ in 0..n {
                    let v: Vec<f64> = lines
                        .next()
                        .unwrap()
                        .split_whitespace()
                        .map(|t| t.parse().unwrap())
                        .collect();
                    index.insert(v[0] as u64, nodes.len() as u32);
                    nodes.push([v[1], v[2], v[3]]);
                }
            }
            "$Elements" => {
                let n: usize = lines.next().unwrap().trim().parse().unwrap();
                for _ in 0..n {
                    let v: Vec<u64> = lines
                        .next()
                        .unwrap()
                        .split_whitespace()
                        .map(|t| t.parse().unwrap())
                        .collect();
                    if v[1] == 4 {
                        let tags = v[2] as usize;
                        let t = &v[3 + tags..7 + tags];
                        tets.push([index[&t[0]], index[&t[1]], index[&t[2]], index[&t[3]]]);
                    }
                }
            }
            _ => {}
        }
    }
    (nodes, tets)
}

fn volume(p: [[f64; 3]; 4]) -> f64 {
    let d = |a: usize| [p[a][0] - p[0][0], p[a][1] - p[0][1], p[a][2] - p[0][2]];
    let (a, b, c) = (d(1), d(2), d(3));
    (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0])
        + a[2] * (b[0] * c[1] - b[1] * c[0]))
        / 6.0
}

/// Meshes the sector with gmsh and tags the boundary by geometry.
fn gmsh_cone(size: f64) -> VolumeMesh {
    let dir = std::env::temp_dir().join(format!("euler-gmsh-{}-{size}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let geo = dir.join("cone.geo");
    let msh = dir.join("cone.msh");
    std::fs::write(&geo, geo_script(size)).unwrap();
    let status = std::process::Command::new("gmsh")
        .arg(&geo)
        .args(["-3", "-format", "msh2", "-nt", "1", "-v", "1", "-o"])
        .arg(&msh)
        .status()
        .expect("gmsh binary");
    assert!(status.success());
    let (nodes, mut tets) = read_msh2(&std::fs::read_to_string(&msh).unwrap());
    std::fs::remove_dir_all(&dir).unwrap();
    // gmsh keeps unused geometry nodes: drop them by renumbering.
    let mut used = vec![u32::MAX; nodes.len()];
    let mut kept = Vec::new();
    for t in &mut tets {
        for v in t.iter_mut() {
            if used[*v as usize] == u32::MAX {
                used[*v as usize] = kept.len() as u32;
                kept.push(nodes[*v as usize]);
            }
            *v = used[*v as usize];
        }
        if volume(t.map(|v| kept[v as usize])) < 0.0 {
            t.swap(2, 3);
        }
    }
    let nodes = kept;
    let mut count: HashMap<[u32; 3], ([u32; 3], usize)> = HashMap::new();
    for t in &tets {
        for f in outward_faces(t) {
            let mut key = f;
            key.sort_unstable();
            count.entry(key).or_insert((f, 0)).1 += 1;
        }
    }
    let mut faces: Vec<[u32; 3]> = count
        .into_values()
        .filter(|(_, c)| *c == 1)
        .map(|(f, _)| f)
        .collect();
    faces.sort_unstable();
    let tol = 1e-3 * size;
    let boundary_faces = faces
        .into_iter()
        .map(|f| {
            let c = f.iter().fold([0.0; 3], |acc, v| {
                let x = nodes[*v as usize];
                [
                    acc[0] + x[0] / 3.0,
                    acc[1] + x[1] / 3.0,
                    acc[2] + x[2] / 3.0,
                ]
            });
            let radial = (c[1] * c[1] + c[2] * c[2]).sqrt();
            let polar = radial.atan2(c[0]).to_degrees();
            let patch = if (c[0] - LENGTH).abs() < tol {
                2
            } else if c[1].abs() < tol || c[2].abs() < tol {
                3
            } else if polar < 0.5 * (HALF_ANGLE_DEG + OUTER_ANGLE_DEG) {
                0
            } else {
                1
            };
            BoundaryFace { nodes: f, patch }
        })
        .collect();
    let patch = |name: &str, kind| BoundaryPatch {
        name: name.into(),
        kind,
    };
    VolumeMesh {
        nodes,
        tetrahedra: tets,
        boundary_faces,
        patches: vec![
            patch("cone", BoundaryKind::Wall),
            patch("inflow", BoundaryKind::SupersonicInflow),
            patch("outflow", BoundaryKind::SupersonicOutflow),
            patch("symmetry", BoundaryKind::Symmetry),
        ],
    }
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
