//! User surfaces: STL (ASCII with one `solid <part>` block per part, or
//! binary as one part `wall`) and gmsh MSH 4.1 surface meshes whose physical
//! surface groups name the parts. Coincident STL vertices are merged. A
//! surface whose only open edges lie on y = 0 is treated as a half model; an
//! inward-oriented surface is flipped outward.

use super::surface::SurfaceMesh;
use super::GeometryError;
use std::collections::HashMap;
use std::path::Path;

/// Reads a user surface by extension (`.stl` or `.msh`).
pub fn read_user_surface(path: &Path) -> Result<SurfaceMesh, GeometryError> {
    let bytes = crate::input_file::read_bounded(path, crate::input_file::MAX_BINARY_INPUT_BYTES)
        .map_err(|source| GeometryError::Io {
            path: path.to_owned(),
            source,
        })?;
    let origin = path.display().to_string();
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .unwrap_or("")
        .to_ascii_lowercase();
    let mut mesh = match ext.as_str() {
        "stl" => read_stl(&bytes, &origin)?,
        "msh" => read_msh_surface(&bytes, &origin)?,
        _ => {
            return Err(GeometryError::Parse {
                origin,
                message: "user geometry must be .stl or .msh".into(),
            })
        }
    };
    if let Some(name) = mesh
        .part_names
        .iter()
        .find(|n| crate::mesh::gmsh::looks_like_outer_boundary(n))
    {
        return Err(GeometryError::Parse {
            origin,
            message: format!(
                "part '{name}' looks like an outer boundary; a user surface is the wall \
                 only (aero-host builds the outer domain itself)"
            ),
        });
    }
    if open_edges_only_on_y0(&mesh) {
        mesh.symmetry_planes_y.push(0.0);
    }
    // Exporters disagree on the normal direction: a consistently but inward
    // oriented surface is turned outward (inconsistent ones are left for the checks).
    if mesh.enclosed_volume() < 0.0 {
        mesh.triangles.iter_mut().for_each(|t| t.swap(1, 2));
    }
    Ok(mesh)
}

fn open_edges_only_on_y0(mesh: &SurfaceMesh) -> bool {
    let mut count: HashMap<(u32, u32), u32> = HashMap::new();
    for t in &mesh.triangles {
        for k in 0..3 {
            let (a, b) = (t[k], t[(k + 1) % 3]);
            *count.entry((a.min(b), a.max(b))).or_default() += 1;
        }
    }
    let open: Vec<_> = count
        .iter()
        .filter(|(_, &c)| c == 1)
        .map(|(e, _)| *e)
        .collect();
    !open.is_empty()
        && open
            .iter()
            .all(|&(a, b)| mesh.nodes[a as usize][1] == 0.0 && mesh.nodes[b as usize][1] == 0.0)
}

/// Merges vertices by exact coordinates (STL repeats shared vertices verbatim).
struct VertexPool {
    index: HashMap<[u64; 3], u32>,
}

impl VertexPool {
    fn get(&mut self, mesh: &mut SurfaceMesh, p: [f64; 3]) -> u32 {
        let key = p.map(|c| if c == 0.0 { 0u64 } else { c.to_bits() });
        *self.index.entry(key).or_insert_with(|| mesh.push_node(p))
    }
}

/// Most triangles a user surface may have: 50x the medium HORUS-2B wall,
/// and about 1 GB of merged surface before any volume meshing.
pub const MAX_USER_TRIANGLES: usize = 5_000_000;

fn check_triangle_count(count: usize, origin: &str) -> Result<(), GeometryError> {
    if count > MAX_USER_TRIANGLES {
        return Err(GeometryError::Parse {
            origin: origin.to_owned(),
            message: format!("more than {MAX_USER_TRIANGLES} triangles"),
        });
    }
    Ok(())
}

/// A NaN or infinite vertex would poison the bounding box, the domain and
/// every size field downstream (a NaN vertex made `mesh` grow without bound).
fn finite_vertex(p: [f64; 3], origin: impl FnOnce() -> String) -> Result<[f64; 3], GeometryError> {
    if p.iter().all(|c| c.is_finite()) {
        Ok(p)
    } else {
        Err(GeometryError::Parse {
            origin: origin(),
            message: format!("vertex {p:?} is not finite"),
        })
    }
}

/// Parses STL text or binary.
pub fn read_stl(bytes: &[u8], origin: &str) -> Result<SurfaceMesh, GeometryError> {
    let is_binary = bytes.len() >= 84 && {
        let n = u32::from_le_bytes([bytes[80], bytes[81], bytes[82], bytes[83]]) as usize;
        bytes.len() == 84 + 50 * n
    };
    let mut mesh = SurfaceMesh::default();
    let mut pool = VertexPool {
        index: HashMap::new(),
    };
    if is_binary {
        let part = mesh.part("wall");
        let facets = (bytes.len() - 84) / 50;
        check_triangle_count(facets, origin)?;
        for (index, rec) in bytes[84..].chunks_exact(50).enumerate() {
            let f =
                |o: usize| f32::from_le_bytes([rec[o], rec[o + 1], rec[o + 2], rec[o + 3]]) as f64;
            let mut v = [0u32; 3];
            for (k, slot) in v.iter_mut().enumerate() {
                let o = 12 + 12 * k;
                let p = finite_vertex([f(o), f(o + 4), f(o + 8)], || {
                    format!("{origin}: facet {}", index + 1)
                })?;
                *slot = pool.get(&mut mesh, p);
            }
            mesh.push_triangle(v, part);
        }
        return Ok(mesh);
    }
    let text = std::str::from_utf8(bytes).map_err(|_| GeometryError::Parse {
        origin: origin.to_owned(),
        message: "STL is neither binary nor UTF-8 text".into(),
    })?;
    let mut part = mesh.part("wall");
    let mut corners: Vec<u32> = Vec::new();
    for (line_no, line) in text.lines().enumerate() {
        let mut words = line.split_whitespace();
        match words.next() {
            Some("solid") => {
                let name = words.next().unwrap_or("wall");
                part = mesh.part(name);
            }
            Some("vertex") => {
                let coords: Result<Vec<f64>, _> = words.take(3).map(str::parse).collect();
                let c =
                    coords
                        .ok()
                        .filter(|c| c.len() == 3)
                        .ok_or_else(|| GeometryError::Parse {
                            origin: format!("{origin}:{}", line_no + 1),
                            message: "vertex needs three numbers".into(),
                        })?;
                let p = finite_vertex([c[0], c[1], c[2]], || format!("{origin}:{}", line_no + 1))?;
                corners.push(pool.get(&mut mesh, p));
            }
            Some("endloop") => {
                if corners.len() != 3 {
                    return Err(GeometryError::Parse {
                        origin: format!("{origin}:{}", line_no + 1),
                        message: format!("facet has {} vertices, expected 3", corners.len()),
                    });
                }
                mesh.push_triangle([corners[0], corners[1], corners[2]], part);
                corners.clear();
                check_triangle_count(mesh.triangles.len(), origin)?;
            }
            _ => {}
        }
    }
    // Drop the default part if no triangle used it.
    if mesh.triangle_part.iter().all(|&p| p != 0) && mesh.part_names.len() > 1 {
        mesh.part_names.remove(0);
        mesh.triangle_part.iter_mut().for_each(|p| *p -= 1);
    }
    Ok(mesh)
}

/// `$PhysicalNames` of an ASCII MSH file: (dimension, tag) -> name.
pub fn physical_names(text: &str) -> HashMap<(i32, i32), String> {
    let mut names = HashMap::new();
    let Some(start) = text.find("$PhysicalNames") else {
        return names;
    };
    for line in text[start..].lines().skip(2) {
        if line.starts_with("$End") {
            break;
        }
        let mut parts = line.splitn(3, ' ');
        let (Some(d), Some(t), Some(n)) = (parts.next(), parts.next(), parts.next()) else {
            continue;
        };
        if let (Ok(d), Ok(t)) = (d.parse(), t.parse()) {
            names.insert((d, t), n.trim().trim_matches('"').to_owned());
        }
    }
    names
}

/// Global node tag -> (block, index) resolution for mshio node blocks.
pub fn node_table(nodes: &mshio::mshfile::Nodes<u64, i32, f64>) -> HashMap<u64, [f64; 3]> {
    let mut table = HashMap::new();
    let mut next_tag = nodes.min_node_tag;
    for block in &nodes.node_blocks {
        match &block.node_tags {
            Some(tags) => {
                for (&tag, &i) in tags {
                    let n = &block.nodes[i];
                    table.insert(tag, [n.x, n.y, n.z]);
                }
            }
            None => {
                for n in &block.nodes {
                    table.insert(next_tag, [n.x, n.y, n.z]);
                    next_tag += 1;
                }
            }
        }
    }
    table
}

/// Reads the triangles of an MSH 4.1 surface mesh; parts from physical groups.
pub fn read_msh_surface(bytes: &[u8], origin: &str) -> Result<SurfaceMesh, GeometryError> {
    let perr = |message: String| GeometryError::Parse {
        origin: origin.to_owned(),
        message,
    };
    let msh = mshio::parse_msh_bytes(bytes)
        .map_err(|e| perr(format!("not a readable MSH 4.1 file: {e}")))?;
    let names = physical_names(&String::from_utf8_lossy(bytes));
    let nodes = msh
        .data
        .nodes
        .as_ref()
        .ok_or_else(|| perr("no $Nodes section".into()))?;
    let table = node_table(nodes);
    let entity_part: HashMap<i32, String> = msh
        .data
        .entities
        .as_ref()
        .map(|e| {
            e.surfaces
                .iter()
                .map(|s| {
                    let name = s
                        .physical_tags
                        .first()
                        .map(|t| {
                            names
                                .get(&(2, *t))
                                .cloned()
                                .unwrap_or_else(|| format!("group_{t}"))
                        })
                        .unwrap_or_else(|| format!("surface_{}", s.tag));
                    (s.tag, name)
                })
                .collect()
        })
        .unwrap_or_default();
    let mut mesh = SurfaceMesh::default();
    let mut index: HashMap<u64, u32> = HashMap::new();
    let elements = msh
        .data
        .elements
        .as_ref()
        .ok_or_else(|| perr("no $Elements section".into()))?;
    for block in elements.element_blocks.iter().filter(|b| b.entity_dim == 2) {
        if block.element_type != mshio::ElementType::Tri3 {
            return Err(perr(format!(
                "surface {} has {:?} elements; only 3-node triangles are supported",
                block.entity_tag, block.element_type
            )));
        }
        let name = entity_part
            .get(&block.entity_tag)
            .cloned()
            .unwrap_or_else(|| format!("surface_{}", block.entity_tag));
        let part = mesh.part(&name);
        for el in &block.elements {
            let mut tri = [0u32; 3];
            for (k, tag) in el.nodes.iter().take(3).enumerate() {
                let p = table.get(tag).ok_or_else(|| {
                    perr(format!(
                        "element {} uses unknown node {tag}",
                        el.element_tag
                    ))
                })?;
                let p = finite_vertex(*p, || format!("{origin}: node {tag}"))?;
                tri[k] = *index.entry(*tag).or_insert_with(|| mesh.push_node(p));
            }
            mesh.push_triangle(tri, part);
        }
        check_triangle_count(mesh.triangles.len(), origin)?;
    }
    Ok(mesh)
}
