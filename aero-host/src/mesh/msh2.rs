//! MSH 2.2 ASCII, the gmsh format that OpenFOAM's `gmshToFoam` (v1912)
//! reads: a [`VolumeMesh`] written with one physical group per patch (the
//! patch names become OpenFOAM patches) plus the volume group `fluid`, and
//! read back, so that a peer code and aero-host solve one identical mesh.

use crate::mesh::checks::tet_volume;
use crate::mesh::gmsh::{checked_patch_kind, orient_boundary_faces};
use crate::mesh::{BoundaryPatch, VolumeMesh};
use std::collections::HashMap;
use std::fmt::Write as _;

/// gmsh element type numbers.
const TRIANGLE: u32 = 2;
const TETRAHEDRON: u32 = 4;

/// Physical group number of patch `p` (gmsh numbers from 1); the volume
/// group follows the patches.
fn patch_group(p: usize) -> usize {
    p + 1
}

/// The mesh as MSH 2.2 ASCII. Nodes and elements are numbered from 1 in
/// mesh order; coordinates keep all digits (`{:e}` prints the shortest
/// representation that reads back exactly).
pub fn write_msh22(mesh: &VolumeMesh) -> String {
    let mut out = String::new();
    let w = &mut out;
    let _ = writeln!(w, "$MeshFormat\n2.2 0 8\n$EndMeshFormat");
    let volume_group = patch_group(mesh.patches.len());
    let _ = writeln!(w, "$PhysicalNames\n{}", mesh.patches.len() + 1);
    for (p, patch) in mesh.patches.iter().enumerate() {
        let _ = writeln!(w, "2 {} \"{}\"", patch_group(p), patch.name);
    }
    let _ = writeln!(w, "3 {volume_group} \"fluid\"\n$EndPhysicalNames");
    let _ = writeln!(w, "$Nodes\n{}", mesh.nodes.len());
    for (i, x) in mesh.nodes.iter().enumerate() {
        let _ = writeln!(w, "{} {:e} {:e} {:e}", i + 1, x[0], x[1], x[2]);
    }
    let _ = writeln!(w, "$EndNodes");
    let count = mesh.boundary_faces.len() + mesh.tetrahedra.len();
    let _ = writeln!(w, "$Elements\n{count}");
    let mut id = 0usize;
    for face in &mesh.boundary_faces {
        id += 1;
        // Tags: physical group, elementary entity (one per patch).
        let g = patch_group(face.patch as usize);
        let [a, b, c] = face.nodes.map(|n| n + 1);
        let _ = writeln!(w, "{id} {TRIANGLE} 2 {g} {g} {a} {b} {c}");
    }
    for tet in &mesh.tetrahedra {
        id += 1;
        let [a, b, c, d] = tet.map(|n| n + 1);
        let _ = writeln!(
            w,
            "{id} {TETRAHEDRON} 2 {volume_group} {volume_group} {a} {b} {c} {d}"
        );
    }
    let _ = writeln!(w, "$EndElements");
    out
}

/// Errors of [`read_msh22`], with the line number (from 1).
#[derive(Debug, thiserror::Error)]
#[error("MSH 2.2 line {line}: {message}")]
pub struct Msh2Error {
    /// Line of the problem.
    pub line: usize,
    /// What is wrong.
    pub message: String,
}

struct Lines<'a> {
    inner: std::iter::Enumerate<std::str::Lines<'a>>,
    line: usize,
}

impl<'a> Lines<'a> {
    fn err(&self, message: impl Into<String>) -> Msh2Error {
        Msh2Error {
            line: self.line,
            message: message.into(),
        }
    }

    fn next_line(&mut self) -> Result<&'a str, Msh2Error> {
        let (i, text) = self
            .inner
            .next()
            .ok_or_else(|| self.err("unexpected end of file"))?;
        self.line = i + 1;
        Ok(text.trim())
    }

    fn count(&mut self) -> Result<usize, Msh2Error> {
        let text = self.next_line()?;
        text.parse()
            .map_err(|_| self.err(format!("expected a count, found '{text}'")))
    }

    fn numbers<T: std::str::FromStr>(&mut self) -> Result<Vec<T>, Msh2Error> {
        let text = self.next_line()?;
        text.split_whitespace()
            .map(|t| t.parse())
            .collect::<Result<_, _>>()
            .map_err(|_| self.err(format!("bad number in '{text}'")))
    }
}

/// Reads an MSH 2.2 ASCII volume mesh: tetrahedra (positively oriented on
/// reading) and boundary triangles (oriented out of the fluid), patches from
/// the physical surface groups in group-number order, kinds from the names
/// as for MSH 4.1 (`inflow`, `outflow`, `symmetry`, `farfield`, else wall).
/// Nodes keep their file order; those on no tetrahedron are dropped.
pub fn read_msh22(text: &str) -> Result<VolumeMesh, Msh2Error> {
    let mut lines = Lines {
        inner: text.lines().enumerate(),
        line: 0,
    };
    let mut names: HashMap<usize, String> = HashMap::new();
    let mut coordinates: HashMap<u64, [f64; 3]> = HashMap::new();
    let mut node_order: Vec<u64> = Vec::new();
    let mut tets_by_tag: Vec<[u64; 4]> = Vec::new();
    let mut faces_by_tag: Vec<([u64; 3], usize)> = Vec::new();
    let mut format_seen = false;
    while let Ok(section) = lines.next_line() {
        match section {
            "$MeshFormat" => {
                let text = lines.next_line()?;
                if !text.starts_with("2.2 0") {
                    return Err(lines.err(format!("not MSH 2.2 ASCII: '{text}'")));
                }
                format_seen = true;
            }
            "$PhysicalNames" => {
                for _ in 0..lines.count()? {
                    let text = lines.next_line()?;
                    let mut parts = text.splitn(3, ' ');
                    let (Some(dim), Some(tag), Some(name)) =
                        (parts.next(), parts.next(), parts.next())
                    else {
                        return Err(lines.err(format!("bad physical name '{text}'")));
                    };
                    let tag = tag
                        .parse()
                        .map_err(|_| lines.err(format!("bad physical tag '{tag}'")))?;
                    if dim == "2" {
                        names.insert(tag, name.trim_matches('"').to_owned());
                    }
                }
            }
            "$Nodes" => {
                for _ in 0..lines.count()? {
                    let v: Vec<f64> = lines.numbers()?;
                    let [tag, x, y, z] = v[..] else {
                        return Err(lines.err("a node needs a tag and three coordinates"));
                    };
                    coordinates.insert(tag as u64, [x, y, z]);
                    node_order.push(tag as u64);
                }
            }
            "$Elements" => {
                for _ in 0..lines.count()? {
                    let v: Vec<u64> = lines.numbers()?;
                    let (Some(&kind), Some(&tags)) = (v.get(1), v.get(2)) else {
                        return Err(lines.err("an element needs a type and a tag count"));
                    };
                    let first_node = 3 + tags as usize;
                    let group = v.get(3).copied().unwrap_or(0) as usize;
                    match (kind as u32, &v[first_node.min(v.len())..]) {
                        (TETRAHEDRON, &[a, b, c, d]) => tets_by_tag.push([a, b, c, d]),
                        (TRIANGLE, &[a, b, c]) => faces_by_tag.push(([a, b, c], group)),
                        (TETRAHEDRON | TRIANGLE, _) => {
                            return Err(lines.err("wrong node count for the element type"))
                        }
                        // Points and lines of lower-dimensional groups.
                        _ => {}
                    }
                }
            }
            _ => {}
        }
    }
    if !format_seen {
        return Err(lines.err("no $MeshFormat section"));
    }
    let mut mesh = VolumeMesh::default();
    // Nodes keep their file order; unused ones (gmsh's geometry points) are dropped.
    let mut used: HashMap<u64, u32> = tets_by_tag
        .iter()
        .flatten()
        .map(|&tag| (tag, u32::MAX))
        .collect();
    node_order.retain(|tag| used.contains_key(tag));
    for &tag in &node_order {
        used.insert(tag, mesh.nodes.len() as u32);
        mesh.nodes.push(coordinates[&tag]);
    }
    let node_of = |tag: u64| -> Result<u32, Msh2Error> {
        match used.get(&tag) {
            Some(&i) if i != u32::MAX => Ok(i),
            Some(_) => Err(Msh2Error {
                line: 0,
                message: format!("element uses node {tag}, which $Nodes does not define"),
            }),
            None => Err(Msh2Error {
                line: 0,
                message: format!("boundary triangle node {tag} is on no tetrahedron"),
            }),
        }
    };
    for tags in tets_by_tag {
        let mut t = [0u32; 4];
        for (slot, tag) in t.iter_mut().zip(tags) {
            *slot = node_of(tag)?;
        }
        if tet_volume(t.map(|n| mesh.nodes[n as usize])) < 0.0 {
            t.swap(2, 3);
        }
        mesh.tetrahedra.push(t);
    }
    // Patches in physical-group order: named groups first, then unnamed
    // groups that carry triangles.
    let mut groups: Vec<usize> = names.keys().copied().collect();
    groups.extend(faces_by_tag.iter().map(|(_, g)| *g));
    groups.sort_unstable();
    groups.dedup();
    let mut patch_of_group: HashMap<usize, u32> = HashMap::new();
    for group in groups {
        let name = names
            .get(&group)
            .cloned()
            .unwrap_or_else(|| format!("group_{group}"));
        patch_of_group.insert(group, mesh.patches.len() as u32);
        let kind = checked_patch_kind(&name).map_err(|message| Msh2Error { line: 0, message })?;
        mesh.patches.push(BoundaryPatch { kind, name });
    }
    let mut faces = Vec::with_capacity(faces_by_tag.len());
    for (tags, group) in faces_by_tag {
        let mut f = [0u32; 3];
        for (slot, tag) in f.iter_mut().zip(tags) {
            *slot = node_of(tag)?;
        }
        faces.push((f, patch_of_group[&group]));
    }
    orient_boundary_faces(&mut mesh, faces);
    Ok(mesh)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::structured::ConeSector;

    #[test]
    fn round_trip_is_exact() {
        // Reference: identity. A mesh written and read back must be the same
        // mesh bit for bit (coordinates, connectivity, orientation, patches).
        let mesh = ConeSector {
            half_angle: 10f64.to_radians(),
            outer_angle: 36f64.to_radians(),
            length: 1.0,
            n_radial: 5,
            n_polar: 4,
            n_azimuth: 3,
        }
        .mesh()
        .unwrap();
        let back = read_msh22(&write_msh22(&mesh)).unwrap();
        assert_eq!(back.nodes, mesh.nodes);
        assert_eq!(back.tetrahedra, mesh.tetrahedra);
        assert_eq!(back.boundary_faces, mesh.boundary_faces);
        assert_eq!(back.patches, mesh.patches);
    }

    #[test]
    fn rejects_other_versions_and_truncation() {
        let four = "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";
        assert!(read_msh22(four)
            .unwrap_err()
            .message
            .contains("not MSH 2.2"));
        let cut = "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n2\n1 0 0 0\n";
        assert_eq!(read_msh22(cut).unwrap_err().line, 6);
    }
}
