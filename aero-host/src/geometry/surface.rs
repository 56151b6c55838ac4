//! Closed (or symmetry-cut) triangulated wall surfaces with named parts.
//!
//! Every body generator produces a [`SurfaceMesh`]; the mesher turns it into a
//! volume mesh. Triangles are oriented with the right-hand normal pointing out
//! of the body (into the fluid). Surfaces of half models and 2-D slabs are open
//! only on their symmetry planes `y = const`.

use serde::{Deserialize, Serialize};

/// A triangulated wall surface.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct SurfaceMesh {
    /// Node coordinates, m, mesh frame (nose tip at origin, x aft, z up).
    pub nodes: Vec<[f64; 3]>,
    /// Triangles, outward (into the fluid) right-hand normal.
    pub triangles: Vec<[u32; 3]>,
    /// Part index of each triangle, into `part_names`.
    pub triangle_part: Vec<u32>,
    /// Wall part names.
    pub part_names: Vec<String>,
    /// Planes `y = value` on which the surface is deliberately open.
    pub symmetry_planes_y: Vec<f64>,
    /// Wall edges around which the volume mesh is made finer than the wall
    /// panels alone would make it (e.g. a wing's tip edges, where the
    /// cross-flow turns round the edge). Left out of the serialized form
    /// when empty.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub edge_refinements: Vec<EdgeRefinement>,
}

/// A volume cell size along a set of wall edges: the size is `size` at the
/// edges and grows linearly with the distance from them (at the mesh level's
/// growth rate) until it meets the size the mesh would have without it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct EdgeRefinement {
    /// Wall edges as node pairs (each an edge of some triangle).
    pub edges: Vec<[u32; 2]>,
    /// Cell size at the edges, m.
    pub size: f64,
}

impl SurfaceMesh {
    /// Index of part `name`, created if new.
    pub fn part(&mut self, name: &str) -> u32 {
        if let Some(i) = self.part_names.iter().position(|n| n == name) {
            return i as u32;
        }
        self.part_names.push(name.to_owned());
        (self.part_names.len() - 1) as u32
    }

    /// Index of part `name`, if present.
    pub fn find_part(&self, name: &str) -> Option<u32> {
        self.part_names
            .iter()
            .position(|n| n == name)
            .map(|i| i as u32)
    }

    /// Appends a node and returns its index.
    pub fn push_node(&mut self, p: [f64; 3]) -> u32 {
        self.nodes.push(p);
        (self.nodes.len() - 1) as u32
    }

    /// Appends a triangle unless two of its nodes coincide (collapsed pole rows).
    pub fn push_triangle(&mut self, t: [u32; 3], part: u32) {
        if t[0] == t[1] || t[1] == t[2] || t[0] == t[2] {
            return;
        }
        self.triangles.push(t);
        self.triangle_part.push(part);
    }

    /// Appends quad `a b c d` (counter-clockwise seen from outside) as two
    /// triangles, split along the diagonal that makes the fold convex seen
    /// from the fluid: a concave fold invites the volume mesher to fill it with
    /// a flat sliver tetrahedron.
    pub fn push_quad(&mut self, q: [u32; 4], part: u32) {
        let p = q.map(|n| self.nodes[n as usize]);
        let n_abc = normal_scaled([p[0], p[1], p[2]]);
        if dot(sub(p[3], p[0]), n_abc) <= 0.0 {
            self.push_triangle([q[0], q[1], q[2]], part);
            self.push_triangle([q[0], q[2], q[3]], part);
        } else {
            self.push_triangle([q[0], q[1], q[3]], part);
            self.push_triangle([q[1], q[2], q[3]], part);
        }
    }

    /// Corner coordinates of triangle `t`.
    pub fn corners(&self, t: usize) -> [[f64; 3]; 3] {
        self.triangles[t].map(|n| self.nodes[n as usize])
    }

    /// Total wall (wetted) area, m^2.
    pub fn area(&self) -> f64 {
        (0..self.triangles.len())
            .map(|t| triangle_area(self.corners(t)))
            .sum()
    }

    /// Area of one part, m^2 (0 if absent).
    pub fn part_area(&self, name: &str) -> f64 {
        let Some(part) = self.find_part(name) else {
            return 0.0;
        };
        (0..self.triangles.len())
            .filter(|&t| self.triangle_part[t] == part)
            .map(|t| triangle_area(self.corners(t)))
            .sum()
    }

    /// Enclosed volume, m^3, by the divergence theorem. Valid for surfaces open
    /// only on planes `y = 0` (the missing face has `x . n = 0` there); for a
    /// slab open on `y = w` as well, use [`SurfaceMesh::slab_cross_section`].
    pub fn enclosed_volume(&self) -> f64 {
        (0..self.triangles.len())
            .map(|t| {
                let [a, b, c] = self.corners(t);
                dot(a, cross(b, c)) / 6.0
            })
            .sum()
    }

    /// Projected area on the plane z = 0 of the upward-facing triangles: the
    /// planform area of a body (m^2).
    pub fn planform_area(&self) -> f64 {
        (0..self.triangles.len())
            .map(|t| normal_scaled(self.corners(t))[2] * 0.5)
            .filter(|&a| a > 0.0)
            .sum()
    }

    /// Axis-aligned bounding box (min, max).
    pub fn bounding_box(&self) -> ([f64; 3], [f64; 3]) {
        bounding_box(&self.nodes)
    }

    /// The full model from a half model open on `y = 0`: mirrored copy with
    /// parts renamed by `rename` (e.g. `_right` -> `_left`), reversed triangles,
    /// and nodes on `y = 0` shared.
    pub fn mirrored_about_y0(&self, rename: impl Fn(&str) -> String) -> SurfaceMesh {
        let mut full = self.clone();
        full.symmetry_planes_y.retain(|&y| y != 0.0);
        let mut mirror_of = Vec::with_capacity(self.nodes.len());
        for p in &self.nodes {
            if p[1] == 0.0 {
                mirror_of.push(mirror_of.len() as u32);
            } else {
                mirror_of.push(full.push_node([p[0], -p[1], p[2]]));
            }
        }
        for (t, tri) in self.triangles.iter().enumerate() {
            let name = rename(&self.part_names[self.triangle_part[t] as usize]);
            let part = full.part(&name);
            let m = tri.map(|n| mirror_of[n as usize]);
            full.push_triangle([m[0], m[2], m[1]], part);
        }
        full.edge_refinements = self
            .edge_refinements
            .iter()
            .map(|r| EdgeRefinement {
                edges: r
                    .edges
                    .iter()
                    .flat_map(|&e| [e, e.map(|n| mirror_of[n as usize])])
                    .collect::<std::collections::BTreeSet<_>>()
                    .into_iter()
                    .collect(),
                size: r.size,
            })
            .collect();
        full
    }
}

/// Bounding box of points (min, max); zeros for an empty set.
pub fn bounding_box(points: &[[f64; 3]]) -> ([f64; 3], [f64; 3]) {
    if points.is_empty() {
        return ([0.0; 3], [0.0; 3]);
    }
    let mut lo = [f64::INFINITY; 3];
    let mut hi = [f64::NEG_INFINITY; 3];
    for p in points {
        for k in 0..3 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    (lo, hi)
}

/// `a - b`.
pub fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/// Dot product.
pub fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// Cross product.
pub fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// Euclidean norm.
pub fn norm(a: [f64; 3]) -> f64 {
    dot(a, a).sqrt()
}

/// Distance between two points.
pub fn dist(a: [f64; 3], b: [f64; 3]) -> f64 {
    norm(sub(a, b))
}

/// `(b - a) x (c - a)`: twice the area times the unit normal.
pub fn normal_scaled([a, b, c]: [[f64; 3]; 3]) -> [f64; 3] {
    cross(sub(b, a), sub(c, a))
}

/// Triangle area.
pub fn triangle_area(corners: [[f64; 3]; 3]) -> f64 {
    0.5 * norm(normal_scaled(corners))
}
