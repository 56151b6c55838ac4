//! Median-dual control volumes of a tetrahedral mesh, stored edge-wise.
//!
//! Each node owns the region of every tetrahedron where its barycentric
//! coordinate is the largest, so the face between nodes a and b inside one
//! tetrahedron is the planar quadrilateral (edge midpoint, face centroid,
//! tet centroid, other face centroid). Its area vector always has a positive
//! component along b - a, which fixes its orientation. A boundary triangle
//! gives one third of its area vector to each of its nodes.
//!
//! Residual assembly gathers per node over a compressed adjacency list (no
//! scatter), which keeps the sums in a fixed order: results do not depend on
//! the number of threads.

// Fixed-size component loops over [f64; 3] and [f64; 5] read clearer with
// indices than with zipped iterators.
#![allow(clippy::needless_range_loop)]

use crate::mesh::{BoundaryKind, VolumeMesh};
use std::collections::HashMap;
use thiserror::Error;

/// Why a mesh cannot be used by the solver.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum DualMeshError {
    /// The mesh has no tetrahedra.
    #[error("mesh has no tetrahedra")]
    Empty,
    /// A node index beyond the node list.
    #[error("{what} {index} references node {node}, but the mesh has {count} nodes")]
    NodeOutOfRange {
        /// "tetrahedron" or "boundary face".
        what: &'static str,
        /// Element index.
        index: usize,
        /// Node referenced.
        node: u32,
        /// Number of nodes.
        count: usize,
    },
    /// A tetrahedron with non-positive volume.
    #[error("tetrahedron {index} has non-positive volume {volume}")]
    InvertedCell {
        /// Tetrahedron index.
        index: usize,
        /// Its signed volume.
        volume: f64,
    },
    /// A boundary face references a missing patch.
    #[error("boundary face {index} references patch {patch}, but the mesh has {count} patches")]
    PatchOutOfRange {
        /// Face index.
        index: usize,
        /// Patch referenced.
        patch: u32,
        /// Number of patches.
        count: usize,
    },
    /// The dual volumes do not close: the boundary is not watertight.
    #[error("control volume of node {node} is not closed (relative imbalance {imbalance:e}); boundary faces missing?")]
    OpenControlVolume {
        /// Node index.
        node: usize,
        /// |sum of area vectors| / sum of areas.
        imbalance: f64,
    },
}

/// One entry of a node's adjacency: the edge, the neighbour, and the sign
/// that turns the edge's area vector into this node's outward one.
#[derive(Debug, Clone, Copy)]
pub struct Neighbour {
    /// Edge index.
    pub edge: u32,
    /// The other node.
    pub node: u32,
    /// +1 if this node is the edge's first node, -1 otherwise.
    pub sign: f64,
}

/// The boundary part of one node's control volume on one patch.
#[derive(Debug, Clone, Copy)]
pub struct BoundaryVertex {
    /// Node index.
    pub node: u32,
    /// Patch index.
    pub patch: u32,
    /// Condition of the patch.
    pub kind: BoundaryKind,
    /// Area vector, pointing out of the fluid.
    pub area: [f64; 3],
}

/// Edge-based median-dual mesh.
#[derive(Debug, Clone)]
pub struct DualMesh {
    /// Node coordinates, m.
    pub nodes: Vec<[f64; 3]>,
    /// Control volume per node, m^3.
    pub volume: Vec<f64>,
    /// Edges (a, b) with a < b.
    pub edges: Vec<[u32; 2]>,
    /// Dual-face area vector per edge, pointing from a to b.
    pub edge_area: Vec<[f64; 3]>,
    /// Offsets into `neighbours` per node (length nodes + 1).
    pub neighbour_offsets: Vec<u32>,
    /// Node adjacency, sorted by neighbour.
    pub neighbours: Vec<Neighbour>,
    /// Boundary vertices, sorted by node then patch.
    pub boundary: Vec<BoundaryVertex>,
    /// Offsets into `boundary` per node (length nodes + 1).
    pub boundary_offsets: Vec<u32>,
}

pub(crate) fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
pub(crate) fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
pub(crate) fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}
fn mean(points: &[[f64; 3]]) -> [f64; 3] {
    let mut m = [0.0; 3];
    for p in points {
        for d in 0..3 {
            m[d] += p[d];
        }
    }
    m.map(|v| v / points.len() as f64)
}

const TET_EDGES: [(usize, usize, usize, usize); 6] = [
    (0, 1, 2, 3),
    (0, 2, 1, 3),
    (0, 3, 1, 2),
    (1, 2, 0, 3),
    (1, 3, 0, 2),
    (2, 3, 0, 1),
];

impl DualMesh {
    /// Builds the dual of `mesh` and checks that every control volume closes.
    pub fn new(mesh: &VolumeMesh) -> Result<Self, DualMeshError> {
        validate(mesh)?;
        let n = mesh.nodes.len();
        let x = &mesh.nodes;
        let mut volume = vec![0.0; n];
        let mut edge_index: HashMap<(u32, u32), u32> =
            HashMap::with_capacity(mesh.tetrahedra.len() * 2);
        let mut edges = Vec::new();
        let mut edge_area: Vec<[f64; 3]> = Vec::new();
        for (index, tet) in mesh.tetrahedra.iter().enumerate() {
            let p = tet.map(|v| x[v as usize]);
            let vol = dot(sub(p[1], p[0]), cross(sub(p[2], p[0]), sub(p[3], p[0]))) / 6.0;
            if vol.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) {
                return Err(DualMeshError::InvertedCell { index, volume: vol });
            }
            for v in tet {
                volume[*v as usize] += 0.25 * vol;
            }
            let centroid = mean(&p);
            for (a, b, c, d) in TET_EDGES {
                let mid = mean(&[p[a], p[b]]);
                let face_c = mean(&[p[a], p[b], p[c]]);
                let face_d = mean(&[p[a], p[b], p[d]]);
                // Area of a planar quadrilateral: half the cross product of
                // its diagonals.
                let mut s = cross(sub(centroid, mid), sub(face_d, face_c)).map(|v| 0.5 * v);
                let (mut na, mut nb) = (tet[a], tet[b]);
                if na > nb {
                    std::mem::swap(&mut na, &mut nb);
                }
                if dot(s, sub(x[nb as usize], x[na as usize])) < 0.0 {
                    s = s.map(|v| -v);
                }
                let id = *edge_index.entry((na, nb)).or_insert_with(|| {
                    edges.push([na, nb]);
                    edge_area.push([0.0; 3]);
                    (edges.len() - 1) as u32
                });
                let e = &mut edge_area[id as usize];
                for k in 0..3 {
                    e[k] += s[k];
                }
            }
        }
        // Renumber edges in (a, b) order so memory access is predictable and
        // the layout does not depend on the tetrahedron order.
        let mut order: Vec<usize> = (0..edges.len()).collect();
        order.sort_unstable_by_key(|&e| edges[e]);
        let edges: Vec<[u32; 2]> = order.iter().map(|&e| edges[e]).collect();
        let edge_area: Vec<[f64; 3]> = order.iter().map(|&e| edge_area[e]).collect();
        let (neighbour_offsets, neighbours) = adjacency(n, &edges);
        let (boundary_offsets, boundary) = boundary_vertices(mesh);
        let dual = DualMesh {
            nodes: mesh.nodes.clone(),
            volume,
            edges,
            edge_area,
            neighbour_offsets,
            neighbours,
            boundary,
            boundary_offsets,
        };
        dual.check_closure()?;
        Ok(dual)
    }

    /// Number of nodes.
    pub fn node_count(&self) -> usize {
        self.nodes.len()
    }

    /// Neighbours of node `i`.
    #[inline]
    pub fn neighbours_of(&self, i: usize) -> &[Neighbour] {
        &self.neighbours[self.neighbour_offsets[i] as usize..self.neighbour_offsets[i + 1] as usize]
    }

    /// Boundary vertices of node `i`.
    #[inline]
    pub fn boundary_of(&self, i: usize) -> std::ops::Range<usize> {
        self.boundary_offsets[i] as usize..self.boundary_offsets[i + 1] as usize
    }

    /// Outward area vector of node `i` towards neighbour entry `nb`.
    #[inline]
    pub fn outward_area(&self, nb: &Neighbour) -> [f64; 3] {
        self.edge_area[nb.edge as usize].map(|v| v * nb.sign)
    }

    fn check_closure(&self) -> Result<(), DualMeshError> {
        for i in 0..self.node_count() {
            let mut sum = [0.0; 3];
            let mut total = 0.0;
            let mut add = |s: [f64; 3]| {
                for d in 0..3 {
                    sum[d] += s[d];
                }
                total += dot(s, s).sqrt();
            };
            for nb in self.neighbours_of(i) {
                add(self.outward_area(nb));
            }
            for b in self.boundary_of(i) {
                add(self.boundary[b].area);
            }
            let imbalance = dot(sum, sum).sqrt() / total.max(f64::MIN_POSITIVE);
            if imbalance.is_nan() || imbalance >= 1e-9 {
                return Err(DualMeshError::OpenControlVolume { node: i, imbalance });
            }
        }
        Ok(())
    }
}

fn validate(mesh: &VolumeMesh) -> Result<(), DualMeshError> {
    if mesh.tetrahedra.is_empty() {
        return Err(DualMeshError::Empty);
    }
    let count = mesh.nodes.len();
    for (index, tet) in mesh.tetrahedra.iter().enumerate() {
        if let Some(&node) = tet.iter().find(|&&v| v as usize >= count) {
            return Err(DualMeshError::NodeOutOfRange {
                what: "tetrahedron",
                index,
                node,
                count,
            });
        }
    }
    for (index, face) in mesh.boundary_faces.iter().enumerate() {
        if let Some(&node) = face.nodes.iter().find(|&&v| v as usize >= count) {
            return Err(DualMeshError::NodeOutOfRange {
                what: "boundary face",
                index,
                node,
                count,
            });
        }
        if face.patch as usize >= mesh.patches.len() {
            return Err(DualMeshError::PatchOutOfRange {
                index,
                patch: face.patch,
                count: mesh.patches.len(),
            });
        }
    }
    Ok(())
}

fn adjacency(n: usize, edges: &[[u32; 2]]) -> (Vec<u32>, Vec<Neighbour>) {
    let mut count = vec![0u32; n + 1];
    for [a, b] in edges {
        count[*a as usize + 1] += 1;
        count[*b as usize + 1] += 1;
    }
    for i in 0..n {
        count[i + 1] += count[i];
    }
    let mut fill = count.clone();
    let mut list = vec![
        Neighbour {
            edge: 0,
            node: 0,
            sign: 0.0
        };
        2 * edges.len()
    ];
    for (e, [a, b]) in edges.iter().enumerate() {
        list[fill[*a as usize] as usize] = Neighbour {
            edge: e as u32,
            node: *b,
            sign: 1.0,
        };
        fill[*a as usize] += 1;
        list[fill[*b as usize] as usize] = Neighbour {
            edge: e as u32,
            node: *a,
            sign: -1.0,
        };
        fill[*b as usize] += 1;
    }
    for i in 0..n {
        list[count[i] as usize..count[i + 1] as usize].sort_unstable_by_key(|nb| nb.node);
    }
    (count, list)
}

fn boundary_vertices(mesh: &VolumeMesh) -> (Vec<u32>, Vec<BoundaryVertex>) {
    let mut map: HashMap<(u32, u32), [f64; 3]> = HashMap::new();
    for face in &mesh.boundary_faces {
        let p = face.nodes.map(|v| mesh.nodes[v as usize]);
        let third = cross(sub(p[1], p[0]), sub(p[2], p[0])).map(|v| v / 6.0);
        for v in face.nodes {
            let e = map.entry((v, face.patch)).or_insert([0.0; 3]);
            for d in 0..3 {
                e[d] += third[d];
            }
        }
    }
    let mut list: Vec<BoundaryVertex> = map
        .into_iter()
        .map(|((node, patch), area)| BoundaryVertex {
            node,
            patch,
            kind: mesh.patches[patch as usize].kind,
            area,
        })
        .collect();
    list.sort_unstable_by_key(|b| (b.node, b.patch));
    let n = mesh.nodes.len();
    let mut offsets = vec![0u32; n + 1];
    for b in &list {
        offsets[b.node as usize + 1] += 1;
    }
    for i in 0..n {
        offsets[i + 1] += offsets[i];
    }
    (offsets, list)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::structured::ConeSector;

    // Reference: exact identities of the median dual - volumes sum to the
    // mesh volume, every control volume closes (checked in `new`).
    #[test]
    fn dual_of_cone_sector_is_consistent() {
        let mesh = ConeSector {
            half_angle: 10f64.to_radians(),
            outer_angle: 35f64.to_radians(),
            length: 1.0,
            n_radial: 7,
            n_polar: 5,
            n_azimuth: 4,
        }
        .mesh()
        .unwrap();
        let dual = DualMesh::new(&mesh).unwrap();
        let tet_total: f64 = mesh
            .tetrahedra
            .iter()
            .map(|t| {
                let p = t.map(|v| mesh.nodes[v as usize]);
                dot(sub(p[1], p[0]), cross(sub(p[2], p[0]), sub(p[3], p[0]))) / 6.0
            })
            .sum();
        let dual_total: f64 = dual.volume.iter().sum();
        assert!((tet_total - dual_total).abs() < 1e-12 * tet_total);
        assert_eq!(dual.neighbours.len(), 2 * dual.edges.len());
    }

    #[test]
    fn open_boundary_is_rejected() {
        let mut mesh = ConeSector {
            half_angle: 10f64.to_radians(),
            outer_angle: 35f64.to_radians(),
            length: 1.0,
            n_radial: 5,
            n_polar: 4,
            n_azimuth: 3,
        }
        .mesh()
        .unwrap();
        mesh.boundary_faces.pop();
        assert!(matches!(
            DualMesh::new(&mesh),
            Err(DualMeshError::OpenControlVolume { .. })
        ));
    }
}
