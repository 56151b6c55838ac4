//! Node order of a volume mesh. gmsh leaves the nodes of a volume mesh in
//! a nearly random order (on a coarse HORUS mesh the two ends of an edge
//! lie 7 770 indices apart on average, 12 768 when shuffled), so the
//! solver's edge loops read node data from all over memory. Reverse
//! Cuthill-McKee keeps neighbours close in memory; the mesh is the same,
//! only its numbering changes (docs/euler.md, "Speed").

use super::types::VolumeMesh;
use serde::{Deserialize, Serialize};
use std::collections::VecDeque;

/// How the solver numbers the nodes of a mesh it is given.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum NodeOrder {
    /// The mesher's order, unchanged.
    #[default]
    Mesh,
    /// Reverse Cuthill-McKee order of the edge graph.
    #[serde(rename = "reverse_cuthill_mckee")]
    ReverseCuthillMcKee,
}

impl NodeOrder {
    /// Whether this is the mesher's order (then it is left out of cache
    /// keys, which keeps the keys of cases computed before the option).
    pub fn is_mesh(&self) -> bool {
        *self == NodeOrder::Mesh
    }
}

/// Edge neighbours of every node (from the tetrahedra), sorted, as
/// compressed rows: neighbours of node `v` are
/// `neighbours[offsets[v]..offsets[v + 1]]`.
fn edge_graph(mesh: &VolumeMesh) -> (Vec<usize>, Vec<u32>) {
    let n = mesh.nodes.len();
    let mut pairs: Vec<(u32, u32)> = Vec::with_capacity(mesh.tetrahedra.len() * 12);
    for tet in &mesh.tetrahedra {
        for a in 0..4 {
            for b in 0..4 {
                if a != b {
                    pairs.push((tet[a], tet[b]));
                }
            }
        }
    }
    pairs.sort_unstable();
    pairs.dedup();
    let mut offsets = vec![0usize; n + 1];
    for &(from, _) in &pairs {
        offsets[from as usize + 1] += 1;
    }
    for v in 0..n {
        offsets[v + 1] += offsets[v];
    }
    (offsets, pairs.into_iter().map(|(_, to)| to).collect())
}

/// New index of every node in reverse Cuthill-McKee order: breadth-first
/// from a node of least degree, each node's unvisited neighbours by
/// increasing degree (ties by index, so the order is deterministic), the
/// whole sequence reversed; every connected component in turn.
pub fn reverse_cuthill_mckee(mesh: &VolumeMesh) -> Vec<u32> {
    let n = mesh.nodes.len();
    let (offsets, neighbours) = edge_graph(mesh);
    let degree = |v: u32| offsets[v as usize + 1] - offsets[v as usize];
    let mut order: Vec<u32> = Vec::with_capacity(n);
    let mut seen = vec![false; n];
    let mut queue = VecDeque::new();
    let mut by_degree: Vec<u32> = (0..n as u32).collect();
    by_degree.sort_by_key(|&v| (degree(v), v));
    for root in by_degree {
        if std::mem::replace(&mut seen[root as usize], true) {
            continue;
        }
        queue.push_back(root);
        while let Some(v) = queue.pop_front() {
            order.push(v);
            let mut next: Vec<u32> = neighbours[offsets[v as usize]..offsets[v as usize + 1]]
                .iter()
                .copied()
                .filter(|&w| !seen[w as usize])
                .collect();
            next.sort_by_key(|&w| (degree(w), w));
            for w in next {
                seen[w as usize] = true;
                queue.push_back(w);
            }
        }
    }
    order.reverse();
    new_indices(&order)
}

/// Inverts "position -> old node" into "old node -> new index".
pub fn new_indices(order: &[u32]) -> Vec<u32> {
    let mut new_index = vec![0u32; order.len()];
    for (new, &old) in order.iter().enumerate() {
        new_index[old as usize] = new as u32;
    }
    new_index
}

impl VolumeMesh {
    /// The same mesh with node `v` renumbered `new_index[v]` (a
    /// permutation); tetrahedra and boundary faces keep their order.
    pub fn renumbered(&self, new_index: &[u32]) -> VolumeMesh {
        let mut out = self.clone();
        for (old, &new) in new_index.iter().enumerate() {
            out.nodes[new as usize] = self.nodes[old];
        }
        let map = |v: u32| new_index[v as usize];
        for tet in &mut out.tetrahedra {
            *tet = tet.map(map);
        }
        for face in &mut out.boundary_faces {
            face.nodes = face.nodes.map(map);
        }
        out
    }

    /// This mesh in the node order `order`.
    pub fn in_node_order(self, order: NodeOrder) -> VolumeMesh {
        match order {
            NodeOrder::Mesh => self,
            NodeOrder::ReverseCuthillMcKee => self.renumbered(&reverse_cuthill_mckee(&self)),
        }
    }

    /// Mean index distance between the two ends of an edge (each edge
    /// once): a measure of how far apart in memory neighbouring nodes are.
    pub fn mean_edge_span(&self) -> f64 {
        let (offsets, neighbours) = edge_graph(self);
        let mut sum = 0.0;
        let mut count = 0usize;
        for v in 0..self.nodes.len() {
            for &w in &neighbours[offsets[v]..offsets[v + 1]] {
                if w as usize > v {
                    sum += (w as usize - v) as f64;
                    count += 1;
                }
            }
        }
        sum / count.max(1) as f64
    }
}

/// New index of every node in a fixed pseudo-random order of `n` nodes
/// (seeded, so repeatable): the worst case that orderings are measured
/// against.
pub fn shuffled(n: usize) -> Vec<u32> {
    let mut order: Vec<u32> = (0..n as u32).collect();
    let mut rng = crate::montecarlo::SampleRng::for_sample(1, 0);
    for i in (1..n).rev() {
        order.swap(i, (rng.next_u64() % (i as u64 + 1)) as usize);
    }
    new_indices(&order)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::structured::ConeSector;

    fn sector() -> VolumeMesh {
        ConeSector {
            half_angle: 10f64.to_radians(),
            outer_angle: 35f64.to_radians(),
            length: 1.0,
            n_radial: 16,
            n_polar: 12,
            n_azimuth: 10,
        }
        .mesh()
        .unwrap()
    }

    /// A shuffled copy of `mesh`.
    fn shuffled_mesh(mesh: &VolumeMesh) -> VolumeMesh {
        mesh.renumbered(&shuffled(mesh.nodes.len()))
    }

    // Reference: the definition of a permutation, and of renumbering (the
    // same node coordinates and cells, under new names).
    #[test]
    fn reverse_cuthill_mckee_is_a_permutation_that_keeps_the_mesh() {
        let mesh = shuffled_mesh(&sector());
        let new_index = reverse_cuthill_mckee(&mesh);
        let mut sorted = new_index.clone();
        sorted.sort_unstable();
        assert_eq!(sorted, (0..mesh.nodes.len() as u32).collect::<Vec<_>>());
        let ordered = mesh.renumbered(&new_index);
        for (tet, new_tet) in mesh.tetrahedra.iter().zip(&ordered.tetrahedra) {
            for k in 0..4 {
                assert_eq!(
                    mesh.nodes[tet[k] as usize],
                    ordered.nodes[new_tet[k] as usize]
                );
            }
        }
        for (face, new_face) in mesh.boundary_faces.iter().zip(&ordered.boundary_faces) {
            assert_eq!(face.patch, new_face.patch);
            for k in 0..3 {
                assert_eq!(
                    mesh.nodes[face.nodes[k] as usize],
                    ordered.nodes[new_face.nodes[k] as usize]
                );
            }
        }
    }

    // Reference: what the ordering is for. Reverse Cuthill-McKee on a
    // shuffled structured grid of 1 920 nodes brings neighbours at least
    // five times closer than the shuffle (a breadth-first front spans
    // about a grid plane, a shuffle a third of the nodes), and at least as
    // close as the grid's own lexicographic numbering.
    #[test]
    fn reverse_cuthill_mckee_brings_neighbours_together() {
        let grid = sector();
        let mesh = shuffled_mesh(&grid);
        let ordered = mesh.clone().in_node_order(NodeOrder::ReverseCuthillMcKee);
        let (shuffled_span, ordered_span) = (mesh.mean_edge_span(), ordered.mean_edge_span());
        assert!(
            ordered_span * 5.0 < shuffled_span,
            "{ordered_span} against {shuffled_span} shuffled"
        );
        assert!(
            ordered_span <= grid.mean_edge_span(),
            "{ordered_span} against the grid's {}",
            grid.mean_edge_span()
        );
        assert_eq!(
            mesh.clone().in_node_order(NodeOrder::Mesh).nodes,
            mesh.nodes
        );
    }
}
