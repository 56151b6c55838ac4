//! Element interpolation of the wall solution and walking on the surface.
//!
//! Fields are interpolated linearly on the flat wall triangles (barycentric
//! weights). Instead of Hamilton's per-element quadric fit (4.77)-(4.82) the
//! surface divergence needed by the metric coefficient is recovered at the
//! nodes (area-weighted average of the element values) and then interpolated
//! linearly, which makes it continuous along a streamline. Displacements are
//! carried across element edges by unfolding them about the shared edge
//! (length and edge-relative angle preserved); this replaces the thesis's
//! "dead zone" double projection on convex edges, where no projection exists.

use std::collections::HashMap;

use nalgebra::Vector3;

use super::error::BoundaryLayerError;
use crate::surface::SurfaceFlow;

/// 3-vector in the mesh frame.
pub type Vec3 = Vector3<f64>;

/// Upper bound on element crossings in one walk (guards against cycling at
/// vertices of degenerate meshes).
const MAX_CROSSINGS: usize = 10_000;

/// Sine of the angle below which a displacement counts as parallel to an
/// element edge it lies on.
const EDGE_PARALLEL_TOLERANCE: f64 = 1e-9;

/// A point on the wall: an element and its barycentric coordinates.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SurfacePoint {
    /// Triangle index.
    pub triangle: usize,
    /// Barycentric coordinates (sum 1, each >= 0).
    pub bary: [f64; 3],
}

/// Result of walking a displacement over the surface.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Walk {
    /// The full displacement was applied.
    Inside(SurfacePoint),
    /// The walk reached an open edge of the surface before the end.
    Boundary {
        /// Point on the open edge.
        point: SurfacePoint,
        /// Unit outward in-plane normal of the open edge.
        outward: Vec3,
        /// Unit direction of the open edge.
        edge_direction: Vec3,
        /// Part of the displacement not applied.
        remaining: Vec3,
    },
}

/// Wall triangles with adjacency and the interpolated flow fields.
#[derive(Debug, Clone)]
pub struct InterpolatedSurface {
    /// Node positions, m.
    pub nodes: Vec<Vec3>,
    /// Triangle node indices.
    pub triangles: Vec<[usize; 3]>,
    /// Unit normals (out of the body).
    pub normals: Vec<Vec3>,
    /// Triangle areas, m^2.
    pub areas: Vec<f64>,
    /// Smallest altitude of each triangle, m (step size scale).
    pub min_altitude: Vec<f64>,
    /// Neighbour across the edge opposite local vertex i.
    pub neighbours: Vec<[Option<usize>; 3]>,
    /// Triangles incident to each node.
    pub node_triangles: Vec<Vec<usize>>,
    /// Gradients of the barycentric functions (in-plane), 1/m.
    bary_gradients: Vec<[Vec3; 3]>,
    /// Node velocity projected onto the node tangent plane, m/s.
    pub velocity: Vec<Vec3>,
    /// Node density, kg/m^3.
    pub density: Vec<f64>,
    /// Node pressure, Pa.
    pub pressure: Vec<f64>,
    /// Recovered nodal surface divergence of the velocity, 1/s.
    pub divergence: Vec<f64>,
}

impl InterpolatedSurface {
    /// Check the surface flow and build adjacency and nodal fields.
    pub fn new(flow: &SurfaceFlow) -> Result<Self, BoundaryLayerError> {
        validate_flow(flow)?;
        let nodes: Vec<Vec3> = flow.nodes.iter().map(|p| Vec3::from(*p)).collect();
        let triangles: Vec<[usize; 3]> = flow
            .triangles
            .iter()
            .map(|t| [t[0] as usize, t[1] as usize, t[2] as usize])
            .collect();
        let mut normals = Vec::with_capacity(triangles.len());
        let mut areas = Vec::with_capacity(triangles.len());
        let mut min_altitude = Vec::with_capacity(triangles.len());
        let mut bary_gradients = Vec::with_capacity(triangles.len());
        let scale = bounding_diagonal(&nodes);
        for (index, tri) in triangles.iter().enumerate() {
            let [a, b, c] = tri.map(|i| nodes[i]);
            let cross = (b - a).cross(&(c - a));
            let area = 0.5 * cross.norm();
            if area.is_nan() || area <= 1e-14 * scale * scale {
                return Err(BoundaryLayerError::DegenerateTriangle {
                    triangle: index,
                    area,
                });
            }
            let normal = cross / (2.0 * area);
            let vertices = [a, b, c];
            let gradients = [0, 1, 2].map(|i| {
                let j = vertices[(i + 1) % 3];
                let k = vertices[(i + 2) % 3];
                normal.cross(&(k - j)) / (2.0 * area)
            });
            let longest = (b - a).norm().max((c - b).norm()).max((a - c).norm());
            normals.push(normal);
            areas.push(area);
            min_altitude.push(2.0 * area / longest);
            bary_gradients.push(gradients);
        }
        let neighbours = build_neighbours(&triangles);
        let mut node_triangles = vec![Vec::new(); nodes.len()];
        for (t, tri) in triangles.iter().enumerate() {
            for &n in tri {
                node_triangles[n].push(t);
            }
        }
        let velocity = tangential_node_velocity(flow, &normals, &areas, &node_triangles);
        let mut surface = Self {
            nodes,
            triangles,
            normals,
            areas,
            min_altitude,
            neighbours,
            node_triangles,
            bary_gradients,
            velocity,
            density: flow.density.clone(),
            pressure: flow.pressure.clone(),
            divergence: Vec::new(),
        };
        surface.divergence = surface.recover_nodal_divergence();
        Ok(surface)
    }

    /// Position of a surface point.
    pub fn position(&self, p: &SurfacePoint) -> Vec3 {
        let tri = self.triangles[p.triangle];
        (0..3).fold(Vec3::zeros(), |acc, i| acc + self.nodes[tri[i]] * p.bary[i])
    }

    /// Linear interpolation of a nodal scalar.
    pub fn scalar(&self, values: &[f64], p: &SurfacePoint) -> f64 {
        let tri = self.triangles[p.triangle];
        (0..3).map(|i| values[tri[i]] * p.bary[i]).sum()
    }

    /// Interpolated velocity, projected onto the element plane, m/s.
    pub fn velocity_at(&self, p: &SurfacePoint) -> Vec3 {
        let tri = self.triangles[p.triangle];
        let v = (0..3).fold(Vec3::zeros(), |acc, i| {
            acc + self.velocity[tri[i]] * p.bary[i]
        });
        let n = self.normals[p.triangle];
        v - n * v.dot(&n)
    }

    /// Element-constant surface divergence of the linearly interpolated velocity.
    pub fn element_divergence(&self, triangle: usize) -> f64 {
        let tri = self.triangles[triangle];
        (0..3)
            .map(|i| self.bary_gradients[triangle][i].dot(&self.velocity[tri[i]]))
            .sum()
    }

    /// Nodal divergence: area-weighted mean of the element values at interior
    /// nodes; a weighted least-squares linear fit of the velocity over the
    /// neighbour nodes at nodes on open edges, where the one-sided element
    /// mean is biased (measured: 9 % metric error along a symmetry edge).
    fn recover_nodal_divergence(&self) -> Vec<f64> {
        let element: Vec<f64> = (0..self.triangles.len())
            .map(|t| self.element_divergence(t))
            .collect();
        (0..self.nodes.len())
            .map(|node| {
                let mean = || self.element_mean(&element, node);
                if self.on_open_edge(node) {
                    self.least_squares_divergence(node).unwrap_or_else(mean)
                } else {
                    mean()
                }
            })
            .collect()
    }

    fn element_mean(&self, element: &[f64], node: usize) -> f64 {
        let tris = &self.node_triangles[node];
        let area: f64 = tris.iter().map(|&t| self.areas[t]).sum();
        tris.iter()
            .map(|&t| element[t] * self.areas[t])
            .sum::<f64>()
            / area.max(f64::MIN_POSITIVE)
    }

    /// Whether `node` lies on an edge with a single element.
    pub fn on_open_edge(&self, node: usize) -> bool {
        self.node_triangles[node].iter().any(|&t| {
            let local = self.triangles[t]
                .iter()
                .position(|&n| n == node)
                .unwrap_or(0);
            self.neighbours[t][(local + 1) % 3].is_none()
                || self.neighbours[t][(local + 2) % 3].is_none()
        })
    }

    fn least_squares_divergence(&self, node: usize) -> Option<f64> {
        let normal = self.node_triangles[node]
            .iter()
            .fold(Vec3::zeros(), |acc, &t| {
                acc + self.normals[t] * self.areas[t]
            })
            .try_normalize(0.0)?;
        let seed = if normal.x.abs() < 0.9 {
            Vec3::x()
        } else {
            Vec3::y()
        };
        let t1 = normal.cross(&seed).normalize();
        let t2 = normal.cross(&t1);
        let mut neighbours: Vec<usize> = self.node_triangles[node]
            .iter()
            .flat_map(|&t| self.triangles[t])
            .filter(|&n| n != node)
            .collect();
        neighbours.sort_unstable();
        neighbours.dedup();
        let (x0, v0) = (self.nodes[node], self.velocity[node]);
        let (mut m, mut r1, mut r2) = ([0.0; 3], [0.0; 2], [0.0; 2]);
        for j in neighbours {
            let d = self.nodes[j] - x0;
            let (a, b) = (d.dot(&t1), d.dot(&t2));
            let w = 1.0 / d.norm_squared().max(f64::MIN_POSITIVE);
            let dv = self.velocity[j] - v0;
            let (du1, du2) = (dv.dot(&t1), dv.dot(&t2));
            m[0] += w * a * a;
            m[1] += w * a * b;
            m[2] += w * b * b;
            r1[0] += w * a * du1;
            r1[1] += w * b * du1;
            r2[0] += w * a * du2;
            r2[1] += w * b * du2;
        }
        let det = m[0] * m[2] - m[1] * m[1];
        if det <= 1e-12 * (m[0] + m[2]).powi(2) {
            return None;
        }
        let du1_da = (m[2] * r1[0] - m[1] * r1[1]) / det;
        let du2_db = (m[0] * r2[1] - m[1] * r2[0]) / det;
        Some(du1_da + du2_db)
    }

    /// Barycentric coordinates of a point lying in the plane of `triangle`.
    pub fn bary_of(&self, triangle: usize, x: &Vec3) -> [f64; 3] {
        let tri = self.triangles[triangle];
        let g = &self.bary_gradients[triangle];
        [0, 1, 2].map(|i| g[i].dot(&(x - self.nodes[tri[(i + 1) % 3]])))
    }

    /// Rate of change of the barycentric coordinates along `direction`.
    pub fn bary_rate(&self, triangle: usize, direction: &Vec3) -> [f64; 3] {
        let g = &self.bary_gradients[triangle];
        [
            g[0].dot(direction),
            g[1].dot(direction),
            g[2].dot(direction),
        ]
    }

    /// The surface point at node `node`, in the incident element into which
    /// `direction` points (thesis 5.4 start-element selection; a vertex lies in
    /// all its elements, the right one is where the first step goes).
    pub fn start_point(&self, node: usize, direction: &Vec3) -> SurfacePoint {
        let mut best: Option<(f64, usize, usize)> = None;
        for &t in &self.node_triangles[node] {
            let local = self.triangles[t]
                .iter()
                .position(|&n| n == node)
                .unwrap_or(0);
            let d = self.project_keep_length(t, direction);
            let rate = self.bary_rate(t, &d);
            // Entering the element from its vertex: both other coordinates grow.
            let score = rate[(local + 1) % 3].min(rate[(local + 2) % 3]) * self.min_altitude[t];
            if best.is_none_or(|(s, _, _)| score > s) {
                best = Some((score, t, local));
            }
        }
        let (_, triangle, local) = best.unwrap_or((0.0, 0, 0));
        let mut bary = [0.0; 3];
        bary[local] = 1.0;
        SurfacePoint { triangle, bary }
    }

    /// Project `d` onto the plane of `triangle`, keeping its length.
    pub fn project_keep_length(&self, triangle: usize, d: &Vec3) -> Vec3 {
        let n = self.normals[triangle];
        let tangential = d - n * d.dot(&n);
        let norm = tangential.norm();
        if norm > 0.0 {
            tangential * (d.norm() / norm)
        } else {
            tangential
        }
    }

    /// Walk the displacement `d` (metres, in the plane of the start element)
    /// over the surface, unfolding it across edges.
    pub fn walk(&self, start: SurfacePoint, d: Vec3) -> Walk {
        let mut point = start;
        let mut remaining = self.project_keep_length(start.triangle, &d);
        for _ in 0..MAX_CROSSINGS {
            remaining = self.slide_along_touched_edges(&point, remaining);
            let rate = self.bary_rate(point.triangle, &remaining);
            let mut t_exit = 1.0;
            let mut exit_edge = None;
            let g = &self.bary_gradients[point.triangle];
            for i in 0..3 {
                let parallel_to_touched_edge = point.bary[i] <= 1e-12
                    && -rate[i] <= EDGE_PARALLEL_TOLERANCE * remaining.norm() * g[i].norm();
                if rate[i] < 0.0 && !parallel_to_touched_edge {
                    let t = point.bary[i].max(0.0) / -rate[i];
                    if t < t_exit {
                        t_exit = t;
                        exit_edge = Some(i);
                    }
                }
            }
            let mut bary = [0, 1, 2].map(|i| (point.bary[i] + t_exit * rate[i]).max(0.0));
            if let Some(i) = exit_edge {
                bary[i] = 0.0;
            }
            let sum: f64 = bary.iter().sum();
            bary.iter_mut().for_each(|b| *b /= sum);
            let here = SurfacePoint {
                triangle: point.triangle,
                bary,
            };
            let Some(edge) = exit_edge else {
                return Walk::Inside(here);
            };
            let rest = remaining * (1.0 - t_exit);
            let (edge_direction, outward) = self.edge_frame(point.triangle, edge);
            match self.neighbours[point.triangle][edge] {
                None => {
                    return Walk::Boundary {
                        point: here,
                        outward,
                        edge_direction,
                        remaining: rest,
                    }
                }
                Some(next) => {
                    let x = self.position(&here);
                    let inward = -self.edge_frame_from(next, point.triangle).1;
                    remaining =
                        edge_direction * rest.dot(&edge_direction) + inward * rest.dot(&outward);
                    let mut nb = self.bary_of(next, &x).map(|b| b.max(0.0));
                    let s: f64 = nb.iter().sum();
                    nb.iter_mut().for_each(|b| *b /= s);
                    point = SurfacePoint {
                        triangle: next,
                        bary: nb,
                    };
                    if remaining.norm() <= 1e-14 * self.min_altitude[next] {
                        return Walk::Inside(point);
                    }
                }
            }
        }
        Walk::Inside(point)
    }

    /// On an edge of the element (zero barycentric coordinate), a
    /// displacement that leaves through that edge only by round-off is made
    /// exactly parallel to it; otherwise a walk along a mesh edge ping-pongs
    /// between the two elements sharing it without moving.
    fn slide_along_touched_edges(&self, point: &SurfacePoint, mut d: Vec3) -> Vec3 {
        for (gradient, &b) in self.bary_gradients[point.triangle].iter().zip(&point.bary) {
            let rate = gradient.dot(&d);
            let tangential_scale = d.norm() * gradient.norm();
            if b <= 1e-12 && rate < 0.0 && -rate <= EDGE_PARALLEL_TOLERANCE * tangential_scale {
                d -= gradient * (rate / gradient.norm_squared());
            }
        }
        d
    }

    /// Unit direction and unit outward in-plane normal of the edge opposite
    /// local vertex `edge` of `triangle`.
    pub fn edge_frame(&self, triangle: usize, edge: usize) -> (Vec3, Vec3) {
        let tri = self.triangles[triangle];
        let a = self.nodes[tri[(edge + 1) % 3]];
        let b = self.nodes[tri[(edge + 2) % 3]];
        let direction = (b - a).normalize();
        // The barycentric gradient of the opposite vertex points inward.
        let outward = -self.bary_gradients[triangle][edge].normalize();
        (direction, outward)
    }

    /// Edge frame of `triangle` for the edge it shares with `other`.
    fn edge_frame_from(&self, triangle: usize, other: usize) -> (Vec3, Vec3) {
        let edge = (0..3)
            .find(|&i| self.neighbours[triangle][i] == Some(other))
            .unwrap_or(0);
        self.edge_frame(triangle, edge)
    }

    /// Centroid of a triangle.
    pub fn centroid(&self, triangle: usize) -> Vec3 {
        let tri = self.triangles[triangle];
        (self.nodes[tri[0]] + self.nodes[tri[1]] + self.nodes[tri[2]]) / 3.0
    }

    /// Mean length of the edges incident to `node`.
    pub fn mean_edge_length(&self, node: usize) -> f64 {
        let mut total = 0.0;
        let mut count = 0usize;
        for &t in &self.node_triangles[node] {
            for &other in &self.triangles[t] {
                if other != node {
                    total += (self.nodes[other] - self.nodes[node]).norm();
                    count += 1;
                }
            }
        }
        if count == 0 {
            0.0
        } else {
            total / count as f64
        }
    }
}

fn bounding_diagonal(nodes: &[Vec3]) -> f64 {
    let mut lo = Vec3::repeat(f64::INFINITY);
    let mut hi = Vec3::repeat(f64::NEG_INFINITY);
    for p in nodes {
        lo = lo.inf(p);
        hi = hi.sup(p);
    }
    (hi - lo).norm().max(f64::MIN_POSITIVE)
}

fn build_neighbours(triangles: &[[usize; 3]]) -> Vec<[Option<usize>; 3]> {
    let mut edges: HashMap<(usize, usize), Vec<(usize, usize)>> =
        HashMap::with_capacity(triangles.len() * 2);
    for (t, tri) in triangles.iter().enumerate() {
        for i in 0..3 {
            let a = tri[(i + 1) % 3];
            let b = tri[(i + 2) % 3];
            edges.entry((a.min(b), a.max(b))).or_default().push((t, i));
        }
    }
    let mut neighbours = vec![[None; 3]; triangles.len()];
    for sharing in edges.values() {
        // Non-manifold edges (more than two elements) are treated as open.
        if let [(t0, i0), (t1, i1)] = sharing[..] {
            neighbours[t0][i0] = Some(t1);
            neighbours[t1][i1] = Some(t0);
        }
    }
    neighbours
}

/// A node whose area-weighted mean normal is shorter than this fraction of
/// the incident area is a sharp edge or tip (a plate's bevelled leading or
/// trailing edge: 0.1): its mean "tangent plane" is across the surface, and
/// projecting the wall velocity onto it removes most of the speed (issue #16:
/// near-zero edge speed at a plate's edges gave negative cold-wall heating at
/// the leading edge and theta of 1e9 m at the trailing edge).
const RIDGE_NORMAL_FRACTION: f64 = 0.5;

fn tangential_node_velocity(
    flow: &SurfaceFlow,
    normals: &[Vec3],
    areas: &[f64],
    node_triangles: &[Vec<usize>],
) -> Vec<Vec3> {
    flow.velocity
        .iter()
        .enumerate()
        .map(|(node, v)| {
            let v = Vec3::from(*v);
            let incident = &node_triangles[node];
            let n = incident
                .iter()
                .fold(Vec3::zeros(), |acc, &t| acc + normals[t] * areas[t]);
            let area: f64 = incident.iter().map(|&t| areas[t]).sum();
            if n.norm() < RIDGE_NORMAL_FRACTION * area {
                return ridge_velocity(&v, incident, normals);
            }
            match n.try_normalize(0.0) {
                Some(n) => v - n * v.dot(&n),
                None => v,
            }
        })
        .collect()
}

/// Velocity at a sharp-edge node: the wall velocity in the plane of the
/// incident element it is most nearly tangent to, with its speed kept (the
/// Euler wall state there is the flow just off the edge on that side).
fn ridge_velocity(v: &Vec3, incident: &[usize], normals: &[Vec3]) -> Vec3 {
    let speed = v.norm();
    let best = incident
        .iter()
        .map(|&t| normals[t])
        .min_by(|a, b| a.dot(v).abs().total_cmp(&b.dot(v).abs()));
    match best {
        Some(normal) => {
            let tangential = v - normal * v.dot(&normal);
            tangential
                .try_normalize(0.0)
                .map_or(tangential, |direction| direction * speed)
        }
        None => *v,
    }
}

fn validate_flow(flow: &SurfaceFlow) -> Result<(), BoundaryLayerError> {
    let node_count = flow.nodes.len();
    if node_count == 0 {
        return Err(BoundaryLayerError::EmptySurface { field: "nodes" });
    }
    if flow.triangles.is_empty() {
        return Err(BoundaryLayerError::EmptySurface { field: "triangles" });
    }
    let lengths = [
        ("density", flow.density.len(), node_count),
        ("velocity", flow.velocity.len(), node_count),
        ("pressure", flow.pressure.len(), node_count),
        (
            "triangle_part",
            flow.triangle_part.len(),
            flow.triangles.len(),
        ),
    ];
    for (field, found, expected) in lengths {
        if found != expected {
            return Err(BoundaryLayerError::LengthMismatch {
                field,
                expected,
                found,
            });
        }
    }
    for (triangle, tri) in flow.triangles.iter().enumerate() {
        if let Some(&node) = tri.iter().find(|&&n| n as usize >= node_count) {
            return Err(BoundaryLayerError::NodeIndexOutOfRange {
                triangle,
                node,
                node_count,
            });
        }
    }
    for (index, p) in flow.nodes.iter().enumerate() {
        if p.iter().any(|c| !c.is_finite()) {
            return Err(BoundaryLayerError::NonFinite {
                field: "nodes",
                index,
            });
        }
    }
    for (index, v) in flow.velocity.iter().enumerate() {
        if v.iter().any(|c| !c.is_finite()) {
            return Err(BoundaryLayerError::NonFinite {
                field: "velocity",
                index,
            });
        }
    }
    for (field, values) in [("density", &flow.density), ("pressure", &flow.pressure)] {
        for (index, &value) in values.iter().enumerate() {
            if !value.is_finite() {
                return Err(BoundaryLayerError::NonFinite { field, index });
            }
            if value <= 0.0 {
                return Err(BoundaryLayerError::NonPositive {
                    field,
                    index,
                    value,
                });
            }
        }
    }
    let gas = &flow.gas;
    for (field, value) in [
        ("gas.gamma", gas.gamma - 1.0),
        ("gas.gas_constant", gas.gas_constant),
    ] {
        if !(value.is_finite() && value > 0.0) {
            return Err(BoundaryLayerError::NonPositive {
                field,
                index: 0,
                value,
            });
        }
    }
    Ok(())
}
