//! Mesh checks of thesis section 5.2: orphan nodes, duplicate nodes, edges not
//! shared by exactly two wall triangles (except on symmetry planes),
//! inconsistently oriented (flipped) triangles, degenerate or inverted
//! elements, watertightness, surface self-intersections, and volume quality
//! (minimum dihedral angle, aspect ratio).
//!
//! Every defect carries the element or node ids and a coordinate so it can be
//! found in ParaView. [`SurfaceCheck::fatal`] / [`VolumeCheck::fatal`] say
//! whether the mesh must not be used.

use crate::geometry::surface::{
    bounding_box, cross, dist, dot, norm, normal_scaled, sub, SurfaceMesh,
};
use crate::mesh::VolumeMesh;
use serde::Serialize;
use std::collections::HashMap;

/// One defect found by a check.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Defect {
    /// A node no element uses.
    OrphanNode {
        /// Node id.
        node: u32,
        /// Its position.
        at: [f64; 3],
    },
    /// Two distinct nodes at the same place (the surface is not connected there).
    DuplicateNode {
        /// The two node ids.
        nodes: [u32; 2],
        /// Their position.
        at: [f64; 3],
    },
    /// An edge used by a number of triangles other than two (one on a symmetry plane).
    NonManifoldEdge {
        /// Edge end nodes.
        nodes: [u32; 2],
        /// Triangles using it.
        triangles: Vec<u32>,
        /// Edge midpoint.
        at: [f64; 3],
    },
    /// Two triangles sharing an edge traverse it in the same direction: one is flipped.
    InconsistentOrientation {
        /// The two triangles.
        triangles: [u32; 2],
        /// Shared edge midpoint.
        at: [f64; 3],
    },
    /// A triangle or tetrahedron with (near) zero size.
    DegenerateElement {
        /// Element id (triangle or tetrahedron index).
        element: u32,
        /// Its centroid.
        at: [f64; 3],
    },
    /// A tetrahedron with negative volume.
    InvertedElement {
        /// Tetrahedron id.
        element: u32,
        /// Its centroid.
        at: [f64; 3],
    },
    /// Two non-adjacent triangles cross each other.
    SelfIntersection {
        /// The two triangles.
        triangles: [u32; 2],
        /// A point on the crossing.
        at: [f64; 3],
    },
    /// The closed surface encloses a negative volume: all normals point inward.
    InwardOrientation {
        /// Signed enclosed volume, m^3.
        volume: f64,
    },
    /// A tetrahedron face on the domain boundary without a boundary triangle, or
    /// a boundary triangle that is no tetrahedron face.
    UntaggedBoundaryFace {
        /// Face nodes.
        nodes: [u32; 3],
        /// Face centroid.
        at: [f64; 3],
    },
}

impl Defect {
    /// Whether the defect makes the mesh unusable for the solvers.
    pub fn is_fatal(&self) -> bool {
        !matches!(self, Defect::OrphanNode { .. })
    }
}

/// Result of the surface checks.
#[derive(Debug, Clone, Default, Serialize)]
pub struct SurfaceCheck {
    /// All defects, in check order.
    pub defects: Vec<Defect>,
    /// Enclosed volume (divergence theorem), m^3.
    pub enclosed_volume: f64,
    /// Wall area, m^2.
    pub area: f64,
}

impl SurfaceCheck {
    /// True if any defect is fatal.
    pub fn fatal(&self) -> bool {
        self.defects.iter().any(Defect::is_fatal)
    }
}

/// Tolerance scale: a fraction of the bounding-box diagonal.
fn length_scale(nodes: &[[f64; 3]]) -> f64 {
    let (lo, hi) = bounding_box(nodes);
    dist(lo, hi).max(f64::MIN_POSITIVE)
}

/// Runs all surface checks. `symmetry_planes_y` lists planes on which the
/// surface may be open (edges there are used by one triangle).
pub fn check_surface(surface: &SurfaceMesh) -> SurfaceCheck {
    let scale = length_scale(&surface.nodes);
    let mut defects = Vec::new();
    orphan_nodes(
        &surface.nodes,
        surface.triangles.iter().flatten(),
        &mut defects,
    );
    duplicate_nodes(&surface.nodes, 1e-9 * scale, &mut defects);
    degenerate_triangles(surface, 1e-14 * scale * scale, &mut defects);
    edge_topology(surface, 1e-9 * scale, &mut defects);
    self_intersections(surface, &mut defects);
    let enclosed_volume = surface.enclosed_volume();
    if enclosed_volume < 0.0 {
        defects.push(Defect::InwardOrientation {
            volume: enclosed_volume,
        });
    }
    SurfaceCheck {
        defects,
        enclosed_volume,
        area: surface.area(),
    }
}

fn orphan_nodes<'a>(
    nodes: &[[f64; 3]],
    used: impl Iterator<Item = &'a u32>,
    defects: &mut Vec<Defect>,
) {
    let mut seen = vec![false; nodes.len()];
    for &n in used {
        if let Some(s) = seen.get_mut(n as usize) {
            *s = true;
        }
    }
    for (node, _) in seen.iter().enumerate().filter(|(_, s)| !**s) {
        defects.push(Defect::OrphanNode {
            node: node as u32,
            at: nodes[node],
        });
    }
}

/// Cell key of a uniform hash grid with cell size `h`.
fn cell_of(p: [f64; 3], h: f64) -> [i64; 3] {
    p.map(|c| (c / h).floor() as i64)
}

fn duplicate_nodes(nodes: &[[f64; 3]], tol: f64, defects: &mut Vec<Defect>) {
    let h = tol * 4.0;
    let mut grid: HashMap<[i64; 3], Vec<u32>> = HashMap::new();
    for (i, &p) in nodes.iter().enumerate() {
        grid.entry(cell_of(p, h)).or_default().push(i as u32);
    }
    for (i, &p) in nodes.iter().enumerate() {
        let c = cell_of(p, h);
        for dx in -1..=1 {
            for dy in -1..=1 {
                for dz in -1..=1 {
                    let Some(list) = grid.get(&[c[0] + dx, c[1] + dy, c[2] + dz]) else {
                        continue;
                    };
                    for &j in list {
                        if (j as usize) > i && dist(p, nodes[j as usize]) <= tol {
                            defects.push(Defect::DuplicateNode {
                                nodes: [i as u32, j],
                                at: p,
                            });
                        }
                    }
                }
            }
        }
    }
}

fn centroid(corners: &[[f64; 3]]) -> [f64; 3] {
    let n = corners.len() as f64;
    let mut c = [0.0; 3];
    for p in corners {
        for k in 0..3 {
            c[k] += p[k] / n;
        }
    }
    c
}

fn degenerate_triangles(surface: &SurfaceMesh, min_area2: f64, defects: &mut Vec<Defect>) {
    for t in 0..surface.triangles.len() {
        let corners = surface.corners(t);
        let repeated = {
            let [a, b, c] = surface.triangles[t];
            a == b || b == c || a == c
        };
        if repeated || norm(normal_scaled(corners)) <= min_area2 {
            defects.push(Defect::DegenerateElement {
                element: t as u32,
                at: centroid(&corners),
            });
        }
    }
}

fn on_symmetry_plane(surface: &SurfaceMesh, a: [f64; 3], b: [f64; 3], tol: f64) -> bool {
    surface
        .symmetry_planes_y
        .iter()
        .any(|&y| (a[1] - y).abs() <= tol && (b[1] - y).abs() <= tol)
}

fn edge_topology(surface: &SurfaceMesh, tol: f64, defects: &mut Vec<Defect>) {
    // Undirected edge -> (triangle, traversed low-to-high?) uses.
    let mut uses: HashMap<(u32, u32), Vec<(u32, bool)>> = HashMap::new();
    for (t, tri) in surface.triangles.iter().enumerate() {
        for k in 0..3 {
            let (a, b) = (tri[k], tri[(k + 1) % 3]);
            uses.entry((a.min(b), a.max(b)))
                .or_default()
                .push((t as u32, a < b));
        }
    }
    let mut edges: Vec<_> = uses.into_iter().collect();
    edges.sort_by_key(|(e, _)| *e);
    for ((a, b), list) in edges {
        let (pa, pb) = (surface.nodes[a as usize], surface.nodes[b as usize]);
        let at = centroid(&[pa, pb]);
        let expected = if on_symmetry_plane(surface, pa, pb, tol) {
            1
        } else {
            2
        };
        if list.len() != expected {
            defects.push(Defect::NonManifoldEdge {
                nodes: [a, b],
                triangles: list.iter().map(|u| u.0).collect(),
                at,
            });
        } else if expected == 2 && list[0].1 == list[1].1 {
            defects.push(Defect::InconsistentOrientation {
                triangles: [list[0].0, list[1].0],
                at,
            });
        }
    }
}

/// Brute force over a uniform grid: every pair of triangles without a shared
/// node whose boxes overlap is tested edge-against-triangle. Coplanar overlaps
/// and crossings between triangles that share a node are not detected.
fn self_intersections(surface: &SurfaceMesh, defects: &mut Vec<Defect>) {
    let nt = surface.triangles.len();
    if nt == 0 {
        return;
    }
    let mean_edge = surface.area().sqrt() / (nt as f64).sqrt() * 2.0;
    let h = mean_edge.max(1e-12);
    let mut grid: HashMap<[i64; 3], Vec<u32>> = HashMap::new();
    let boxes: Vec<_> = (0..nt).map(|t| bounding_box(&surface.corners(t))).collect();
    for (t, (lo, hi)) in boxes.iter().enumerate() {
        let (cl, ch) = (cell_of(*lo, h), cell_of(*hi, h));
        for i in cl[0]..=ch[0] {
            for j in cl[1]..=ch[1] {
                for k in cl[2]..=ch[2] {
                    grid.entry([i, j, k]).or_default().push(t as u32);
                }
            }
        }
    }
    let mut tested = std::collections::HashSet::new();
    for list in grid.values() {
        for (ia, &ta) in list.iter().enumerate() {
            for &tb in &list[ia + 1..] {
                let key = (ta.min(tb), ta.max(tb));
                let (na, nb) = (
                    surface.triangles[ta as usize],
                    surface.triangles[tb as usize],
                );
                if na.iter().any(|n| nb.contains(n))
                    || !boxes_overlap(&boxes[ta as usize], &boxes[tb as usize])
                {
                    continue;
                }
                if !tested.insert(key) {
                    continue;
                }
                let (a, b) = (surface.corners(ta as usize), surface.corners(tb as usize));
                if let Some(at) = triangles_cross(&a, &b) {
                    defects.push(Defect::SelfIntersection {
                        triangles: [key.0, key.1],
                        at,
                    });
                }
            }
        }
    }
}

fn boxes_overlap(a: &([f64; 3], [f64; 3]), b: &([f64; 3], [f64; 3])) -> bool {
    (0..3).all(|k| a.0[k] <= b.1[k] && b.0[k] <= a.1[k])
}

fn triangles_cross(a: &[[f64; 3]; 3], b: &[[f64; 3]; 3]) -> Option<[f64; 3]> {
    for k in 0..3 {
        if let Some(p) = segment_hits_triangle(a[k], a[(k + 1) % 3], b) {
            return Some(p);
        }
        if let Some(p) = segment_hits_triangle(b[k], b[(k + 1) % 3], a) {
            return Some(p);
        }
    }
    None
}

/// Moller-Trumbore segment/triangle intersection (strict interior).
fn segment_hits_triangle(p: [f64; 3], q: [f64; 3], tri: &[[f64; 3]; 3]) -> Option<[f64; 3]> {
    let dir = sub(q, p);
    let e1 = sub(tri[1], tri[0]);
    let e2 = sub(tri[2], tri[0]);
    let h = cross(dir, e2);
    let det = dot(e1, h);
    let scale = norm(dir) * norm(e1) * norm(e2);
    if det.abs() <= 1e-12 * scale {
        return None;
    }
    let s = sub(p, tri[0]);
    let u = dot(s, h) / det;
    let qv = cross(s, e1);
    let v = dot(dir, qv) / det;
    let t = dot(e2, qv) / det;
    let eps = 1e-9;
    if u > eps && v > eps && u + v < 1.0 - eps && t > eps && t < 1.0 - eps {
        Some([p[0] + t * dir[0], p[1] + t * dir[1], p[2] + t * dir[2]])
    } else {
        None
    }
}

/// Volume quality statistics.
#[derive(Debug, Clone, Default, Serialize)]
pub struct VolumeQuality {
    /// Smallest dihedral angle over all tetrahedra, degrees.
    pub min_dihedral_deg: f64,
    /// Largest dihedral angle, degrees.
    pub max_dihedral_deg: f64,
    /// Largest aspect ratio (circumradius / (3 inradius); 1 for a regular tetrahedron).
    pub max_aspect_ratio: f64,
    /// Mean aspect ratio.
    pub mean_aspect_ratio: f64,
    /// Counts of tetrahedra by minimum dihedral angle: <5, 5-10, 10-20, 20-30, >=30 deg.
    pub min_dihedral_histogram: [usize; 5],
    /// Sum of tetrahedron volumes, m^3.
    pub volume: f64,
}

/// Result of the volume checks.
#[derive(Debug, Clone, Default, Serialize)]
pub struct VolumeCheck {
    /// Defects found.
    pub defects: Vec<Defect>,
    /// Quality statistics.
    pub quality: VolumeQuality,
}

impl VolumeCheck {
    /// True if any defect is fatal.
    pub fn fatal(&self) -> bool {
        self.defects.iter().any(Defect::is_fatal)
    }
}

/// Signed volume of a tetrahedron.
pub fn tet_volume(p: [[f64; 3]; 4]) -> f64 {
    dot(sub(p[1], p[0]), cross(sub(p[2], p[0]), sub(p[3], p[0]))) / 6.0
}

/// Minimum and maximum dihedral angles (rad) and aspect ratio of a tetrahedron.
pub fn tet_shape(p: [[f64; 3]; 4]) -> (f64, f64, f64) {
    const EDGES: [(usize, usize, usize, usize); 6] = [
        (0, 1, 2, 3),
        (0, 2, 1, 3),
        (0, 3, 1, 2),
        (1, 2, 0, 3),
        (1, 3, 0, 2),
        (2, 3, 0, 1),
    ];
    let mut min_angle = f64::INFINITY;
    let mut max_angle: f64 = 0.0;
    for (a, b, c, d) in EDGES {
        let axis = sub(p[b], p[a]);
        let n1 = cross(axis, sub(p[c], p[a]));
        let n2 = cross(axis, sub(p[d], p[a]));
        let cosine = dot(n1, n2) / (norm(n1) * norm(n2)).max(f64::MIN_POSITIVE);
        let angle = cosine.clamp(-1.0, 1.0).acos();
        min_angle = min_angle.min(angle);
        max_angle = max_angle.max(angle);
    }
    let volume = tet_volume(p).abs();
    let faces = [[0, 1, 2], [0, 1, 3], [0, 2, 3], [1, 2, 3]];
    let area: f64 = faces
        .iter()
        .map(|f| 0.5 * norm(normal_scaled([p[f[0]], p[f[1]], p[f[2]]])))
        .sum();
    let inradius = 3.0 * volume / area.max(f64::MIN_POSITIVE);
    let circumradius = circumradius(p);
    (
        min_angle,
        max_angle,
        circumradius / (3.0 * inradius).max(f64::MIN_POSITIVE),
    )
}

fn circumradius(p: [[f64; 3]; 4]) -> f64 {
    let (a, b, c) = (sub(p[1], p[0]), sub(p[2], p[0]), sub(p[3], p[0]));
    let denom = 2.0 * dot(a, cross(b, c));
    if denom.abs() <= f64::MIN_POSITIVE {
        return f64::INFINITY;
    }
    let num = [0, 1, 2].map(|k| {
        dot(a, a) * cross(b, c)[k] + dot(b, b) * cross(c, a)[k] + dot(c, c) * cross(a, b)[k]
    });
    norm(num) / denom.abs()
}

/// Runs the volume checks: orphan nodes, inverted and degenerate tetrahedra,
/// and domain watertightness (every tetrahedron face is shared by two
/// tetrahedra or is a tagged boundary triangle, and vice versa).
pub fn check_volume(mesh: &VolumeMesh) -> VolumeCheck {
    let mut defects = Vec::new();
    orphan_nodes(&mesh.nodes, mesh.tetrahedra.iter().flatten(), &mut defects);
    let mut quality = VolumeQuality {
        min_dihedral_deg: 180.0,
        ..VolumeQuality::default()
    };
    let mut aspect_sum = 0.0;
    for (e, tet) in mesh.tetrahedra.iter().enumerate() {
        let p = tet.map(|n| mesh.nodes[n as usize]);
        let v = tet_volume(p);
        let at = centroid(&p);
        // Degenerate relative to its own size: flat to 1e-12 of its longest edge cubed.
        let longest = (0..4)
            .flat_map(|i| (i + 1..4).map(move |j| (i, j)))
            .map(|(i, j)| dist(p[i], p[j]))
            .fold(0.0, f64::max);
        if v.abs() <= 1e-12 * longest.powi(3) {
            defects.push(Defect::DegenerateElement {
                element: e as u32,
                at,
            });
            continue;
        }
        if v < 0.0 {
            defects.push(Defect::InvertedElement {
                element: e as u32,
                at,
            });
        }
        quality.volume += v;
        let (min_a, max_a, aspect) = tet_shape(p);
        let min_deg = min_a.to_degrees();
        quality.min_dihedral_deg = quality.min_dihedral_deg.min(min_deg);
        quality.max_dihedral_deg = quality.max_dihedral_deg.max(max_a.to_degrees());
        quality.max_aspect_ratio = quality.max_aspect_ratio.max(aspect);
        aspect_sum += aspect;
        let bin = match min_deg {
            d if d < 5.0 => 0,
            d if d < 10.0 => 1,
            d if d < 20.0 => 2,
            d if d < 30.0 => 3,
            _ => 4,
        };
        quality.min_dihedral_histogram[bin] += 1;
    }
    quality.mean_aspect_ratio = aspect_sum / mesh.tetrahedra.len().max(1) as f64;
    domain_faces(mesh, &mut defects);
    VolumeCheck { defects, quality }
}

fn sorted3(f: [u32; 3]) -> [u32; 3] {
    let mut s = f;
    s.sort_unstable();
    s
}

fn domain_faces(mesh: &VolumeMesh, defects: &mut Vec<Defect>) {
    let mut count: HashMap<[u32; 3], u32> = HashMap::new();
    for tet in &mesh.tetrahedra {
        for f in tet_faces(*tet) {
            *count.entry(sorted3(f)).or_default() += 1;
        }
    }
    let mut tagged: HashMap<[u32; 3], u32> = HashMap::new();
    for face in &mesh.boundary_faces {
        *tagged.entry(sorted3(face.nodes)).or_default() += 1;
    }
    let at = |f: &[u32; 3]| centroid(&f.map(|n| mesh.nodes[n as usize]));
    let mut open: Vec<_> = count
        .iter()
        .filter(|(f, &c)| c == 1 && !tagged.contains_key(*f))
        .map(|(f, _)| *f)
        .collect();
    let mut stray: Vec<_> = tagged
        .iter()
        .filter(|(f, &c)| c != 1 || count.get(*f) != Some(&1))
        .map(|(f, _)| *f)
        .collect();
    open.sort_unstable();
    stray.sort_unstable();
    for f in open.iter().chain(stray.iter()) {
        defects.push(Defect::UntaggedBoundaryFace {
            nodes: *f,
            at: at(f),
        });
    }
    for (f, c) in &count {
        if *c > 2 {
            defects.push(Defect::NonManifoldEdge {
                nodes: [f[0], f[1]],
                triangles: vec![],
                at: at(f),
            });
        }
    }
}

/// The four faces of a tetrahedron, each ordered so its right-hand normal
/// points out of the (positively oriented) tetrahedron.
pub fn tet_faces(t: [u32; 4]) -> [[u32; 3]; 4] {
    [
        [t[1], t[2], t[3]],
        [t[0], t[3], t[2]],
        [t[0], t[1], t[3]],
        [t[0], t[2], t[1]],
    ]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::{BoundaryFace, BoundaryKind, BoundaryPatch};

    /// One positive unit tetrahedron with its four faces tagged as far field.
    fn single_tet() -> VolumeMesh {
        let tet = [0, 1, 2, 3];
        VolumeMesh {
            nodes: vec![
                [0.0, 0.0, 0.0],
                [1.0, 0.0, 0.0],
                [0.0, 1.0, 0.0],
                [0.0, 0.0, 1.0],
            ],
            tetrahedra: vec![tet],
            boundary_faces: tet_faces(tet)
                .iter()
                .map(|&nodes| BoundaryFace { nodes, patch: 0 })
                .collect(),
            patches: vec![BoundaryPatch {
                name: "farfield".into(),
                kind: BoundaryKind::FarField,
            }],
        }
    }

    #[test]
    fn clean_tetrahedron_has_no_defects_and_exact_quality() {
        let c = check_volume(&single_tet());
        assert!(c.defects.is_empty(), "{:?}", c.defects);
        // Reference: the corner tetrahedron has volume 1/6, dihedral angles 90 deg
        // (three edges at the origin) and acos(1/sqrt(3)) = 54.7356 deg (others).
        assert!((c.quality.volume - 1.0 / 6.0).abs() < 1e-15);
        assert!((c.quality.max_dihedral_deg - 90.0).abs() < 1e-9);
        assert!(
            (c.quality.min_dihedral_deg - (1.0f64 / 3.0f64.sqrt()).acos().to_degrees()).abs()
                < 1e-9
        );
    }

    #[test]
    fn regular_tetrahedron_has_aspect_ratio_one() {
        let p = [
            [1.0, 1.0, 1.0],
            [1.0, -1.0, -1.0],
            [-1.0, 1.0, -1.0],
            [-1.0, -1.0, 1.0],
        ];
        let (min_a, max_a, aspect) = tet_shape(p);
        // Regular tetrahedron: all dihedral angles acos(1/3) = 70.53 deg, R = 3 r.
        let expected = (1.0f64 / 3.0).acos();
        assert!((min_a - expected).abs() < 1e-12 && (max_a - expected).abs() < 1e-12);
        assert!((aspect - 1.0).abs() < 1e-12);
    }

    #[test]
    fn seeded_volume_defects_are_caught() {
        let mut inverted = single_tet();
        inverted.tetrahedra[0].swap(0, 1);
        assert!(check_volume(&inverted)
            .defects
            .iter()
            .any(|d| matches!(d, Defect::InvertedElement { element: 0, .. })));
        let mut open = single_tet();
        open.boundary_faces.pop();
        assert!(check_volume(&open)
            .defects
            .iter()
            .any(|d| matches!(d, Defect::UntaggedBoundaryFace { .. })));
        let mut orphan = single_tet();
        orphan.nodes.push([5.0, 5.0, 5.0]);
        let c = check_volume(&orphan);
        assert!(c
            .defects
            .iter()
            .any(|d| matches!(d, Defect::OrphanNode { node: 4, .. })));
        assert!(!c.fatal(), "an orphan node is a warning only");
        let mut flat = single_tet();
        flat.nodes[3] = [0.3, 0.3, 0.0];
        assert!(check_volume(&flat)
            .defects
            .iter()
            .any(|d| matches!(d, Defect::DegenerateElement { element: 0, .. })));
    }
}
