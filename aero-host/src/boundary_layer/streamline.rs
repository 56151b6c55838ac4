//! Streamline backtracing from wall nodes with classical Runge-Kutta 4
//! (thesis recommendation 8.2 replaces the Euler steps of the thesis code).
//!
//! The integration variable is arc length along the upstream direction
//! field -V/|V|, so the step is a length (a fraction of the current element's
//! smallest altitude). The four stage directions are evaluated at points
//! reached by walking over the surface (see
//! [`super::surface_interpolation::InterpolatedSurface::walk`]) and brought
//! back into the plane of the step's start element before they are combined.

use serde::{Deserialize, Serialize};

use super::stagnation::{element_critical_point, AttachmentElement, StagnationPoint};
use super::surface_interpolation::{InterpolatedSurface, SurfacePoint, Vec3, Walk};

/// Where a streamline through a wall node comes from (why its backtrace stopped).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum StreamlineOrigin {
    /// Reached the epsilon curve around the stagnation point.
    EpsilonCurve,
    /// The node lies inside the epsilon curve.
    InsideEpsilon,
    /// Entered an element carrying an attachment line.
    AttachmentLine,
    /// Left the surface through an open edge against the flow, or stalled
    /// at a sharp edge the flow divides at (a plate's leading edge: the walk
    /// doubles back over the edge or makes no progress). The streamline ends
    /// at the last point before the edge.
    OpenEdge,
    /// Reached a point where the velocity vanishes that is not the
    /// stagnation point.
    CriticalPoint,
    /// Hit the step limit (e.g. a leeward vortex) without reaching an
    /// origin: the node gets no boundary layer (flagged, see
    /// [`super::NodeStatus::StepLimit`]).
    StepLimit,
    /// The node belongs to no wall triangle; it gets zero results.
    NotOnSurface,
}

impl StreamlineOrigin {
    /// All variants, for reports.
    pub const ALL: [StreamlineOrigin; 7] = [
        StreamlineOrigin::EpsilonCurve,
        StreamlineOrigin::InsideEpsilon,
        StreamlineOrigin::AttachmentLine,
        StreamlineOrigin::OpenEdge,
        StreamlineOrigin::CriticalPoint,
        StreamlineOrigin::StepLimit,
        StreamlineOrigin::NotOnSurface,
    ];
}

/// A traced streamline, ordered from its origin down to the wall node.
#[derive(Debug, Clone, PartialEq)]
pub struct Streamline {
    /// Surface points, origin first, node last.
    pub points: Vec<SurfacePoint>,
    /// Arc length from the first point, m (same length as `points`).
    pub arc_length: Vec<f64>,
    /// Why the backtrace stopped.
    pub origin: StreamlineOrigin,
    /// Distance from the singular origin (stagnation point or attachment
    /// line) to the first point, m; 0 for other origins.
    pub origin_offset: f64,
    /// Number of RK4 steps taken.
    pub steps: usize,
}

/// Fixed inputs of the tracer.
#[derive(Debug, Clone, Copy)]
pub struct Tracer<'a> {
    /// The surface.
    pub surface: &'a InterpolatedSurface,
    /// Stagnation point, if any.
    pub stagnation: Option<&'a StagnationPoint>,
    /// Attachment line per element.
    pub attachment: &'a [Option<AttachmentElement>],
    /// Step as a fraction of the element's smallest altitude.
    pub step_fraction: f64,
    /// Step limit.
    pub max_steps: usize,
    /// Speeds below this are critical points, m/s.
    pub critical_speed: f64,
}

/// Cosine of the angle beyond which a walk that reaches an open edge counts
/// as leaving the surface (60 deg from the edge); shallower walks slide
/// along the edge (symmetry planes, side edges).
const LEAVE_COSINE: f64 = 0.5;

/// A step that moves less than this fraction of its length has stalled.
const STALL_FRACTION: f64 = 1e-6;

/// Two consecutive steps whose chord is below this fraction of their arc
/// have turned back by more than about 150 deg: the walk straddles a sharp
/// edge the flow divides at (upstream direction reverses across it). A
/// resolved streamline turns by a few degrees per step.
const DOUBLE_BACK_FRACTION: f64 = 0.25;

/// After a double-back the walk restarts before the edge with half the step,
/// down to this fraction of the normal step: the edge is then located to
/// within 1/64 step (without refinement the running length of a node near a
/// plate's leading edge was short by up to one step: c_f +43 % one cell
/// downstream on the coarse plate).
const MIN_EDGE_STEP_SCALE: f64 = 1.0 / 64.0;

/// Steps between checks that the walk still makes headway: a walk whose
/// net displacement over this many steps is below one step shuffles in place
/// (RK4 stage directions cancel around a critical point of the interpolated
/// flow; at the full HORUS-2B nose the steps shrank to 3e-6 m against 1.4e-2 m
/// nominal, and 1 764 walks ran to the step limit there). A healthy walk
/// covers about this many steps.
const HEADWAY_WINDOW: usize = 64;

/// Bisection steps used to place the epsilon-curve crossing.
const CROSSING_BISECTIONS: usize = 40;

enum StepEnd {
    Continue(SurfacePoint, f64),
    LeftSurface(SurfacePoint, f64),
    Critical,
}

impl Tracer<'_> {
    /// Trace upstream from a wall node.
    pub fn trace_from_node(&self, node: usize) -> Streamline {
        let surface = self.surface;
        let upstream = -surface.velocity[node];
        let start = surface.start_point(node, &upstream);
        if surface.node_triangles[node].is_empty() {
            return single_point(start, StreamlineOrigin::NotOnSurface, 0.0);
        }
        if let Some(stag) = self.stagnation {
            let distance = (surface.nodes[node] - Vec3::from(stag.position)).norm();
            if distance <= stag.epsilon {
                return single_point(start, StreamlineOrigin::InsideEpsilon, distance);
            }
        }
        if let Some(line) = self.attachment[start.triangle] {
            let offset = line.distance(&surface.nodes[node]);
            return single_point(start, StreamlineOrigin::AttachmentLine, offset);
        }
        self.trace_from(start)
    }

    /// Trace upstream from any surface point.
    pub fn trace_from(&self, start: SurfacePoint) -> Streamline {
        let mut points = vec![start];
        let mut lengths = vec![0.0];
        let mut origin = StreamlineOrigin::StepLimit;
        let mut origin_offset = 0.0;
        let mut current = start;
        let mut steps = 0;
        let mut step_scale = 1.0;
        while steps < self.max_steps {
            steps += 1;
            let h = step_scale * self.step_fraction * self.surface.min_altitude[current.triangle];
            match self.rk4_step(current, h) {
                StepEnd::Critical => {
                    origin = StreamlineOrigin::CriticalPoint;
                    break;
                }
                StepEnd::LeftSurface(edge_point, length) => {
                    push(&mut points, &mut lengths, edge_point, length);
                    origin = StreamlineOrigin::OpenEdge;
                    break;
                }
                StepEnd::Continue(next, length) => {
                    if let Some((crossing, length)) = self.epsilon_crossing(current, next, length) {
                        push(&mut points, &mut lengths, crossing, length);
                        origin = StreamlineOrigin::EpsilonCurve;
                        origin_offset = self.stagnation.map_or(0.0, |s| s.epsilon);
                        break;
                    }
                    let moved =
                        (self.surface.position(&next) - self.surface.position(&current)).norm();
                    if moved <= STALL_FRACTION * h {
                        // No progress: at a critical point, or stuck in a
                        // corner of open edges.
                        origin = self.stuck_origin(&current);
                        break;
                    }
                    push(&mut points, &mut lengths, next, length);
                    if self.doubled_back(&points, &lengths) {
                        // The edge lies between the last three points: go
                        // back to the point before it and approach the edge
                        // with shorter steps.
                        points.truncate(points.len() - 2);
                        lengths.truncate(lengths.len() - 2);
                        current = points[points.len() - 1];
                        step_scale *= 0.5;
                        if step_scale < MIN_EDGE_STEP_SCALE {
                            // The upstream direction reverses across a sharp
                            // edge, or around a critical point.
                            origin = self.stuck_origin(&current);
                            break;
                        }
                        continue;
                    }
                    if let Some(line) = self.attachment[next.triangle] {
                        origin = StreamlineOrigin::AttachmentLine;
                        origin_offset = line.distance(&self.surface.position(&next));
                        break;
                    }
                    current = next;
                    if steps % HEADWAY_WINDOW == 0
                        && self.lost_headway(&points, h)
                        && self.next_to_critical_point(&current)
                    {
                        origin = StreamlineOrigin::CriticalPoint;
                        break;
                    }
                }
            }
        }
        points.reverse();
        let total = *lengths.last().unwrap_or(&0.0);
        let arc_length = lengths.iter().rev().map(|l| total - l).collect();
        Streamline {
            points,
            arc_length,
            origin,
            origin_offset,
            steps,
        }
    }

    /// Origin of a walk that cannot go on from `current`: the critical point
    /// of the interpolated flow if one lies next to it, else the open edge it
    /// is stuck at. The streamline ends at `current`, not at the critical
    /// point: there the speed vanishes and the Hamilton metric, which
    /// integrates div(V)/V, overflows (1 231 non-finite nodes on the full
    /// HORUS-2B model at alpha 5 deg, beta 2 deg).
    fn stuck_origin(&self, current: &SurfacePoint) -> StreamlineOrigin {
        if self.next_to_critical_point(current) {
            StreamlineOrigin::CriticalPoint
        } else {
            StreamlineOrigin::OpenEdge
        }
    }

    /// Whether an element sharing a vertex with p's element holds a critical
    /// point of the interpolated flow.
    fn next_to_critical_point(&self, p: &SurfacePoint) -> bool {
        let surface = self.surface;
        surface.triangles[p.triangle].iter().any(|&n| {
            surface.node_triangles[n]
                .iter()
                .any(|&t| element_critical_point(surface, t).is_some())
        })
    }

    /// Whether the walk moved less than one step `h` over the last
    /// [`HEADWAY_WINDOW`] points.
    fn lost_headway(&self, points: &[SurfacePoint], h: f64) -> bool {
        let n = points.len();
        n > HEADWAY_WINDOW
            && (self.surface.position(&points[n - 1])
                - self.surface.position(&points[n - 1 - HEADWAY_WINDOW]))
            .norm()
                < h
    }

    /// Whether the last two steps turned back onto themselves.
    fn doubled_back(&self, points: &[SurfacePoint], lengths: &[f64]) -> bool {
        let n = points.len();
        if n < 3 {
            return false;
        }
        let chord =
            (self.surface.position(&points[n - 1]) - self.surface.position(&points[n - 3])).norm();
        chord < DOUBLE_BACK_FRACTION * (lengths[n - 1] - lengths[n - 3])
    }

    /// Unit upstream direction at a point, or None at a critical point.
    fn upstream_direction(&self, p: &SurfacePoint) -> Option<Vec3> {
        let v = self.surface.velocity_at(p);
        let speed = v.norm();
        (speed > self.critical_speed).then(|| -v / speed)
    }

    fn stage_point(&self, from: SurfacePoint, d: Vec3) -> SurfacePoint {
        match self.surface.walk(from, d) {
            Walk::Inside(p) => p,
            Walk::Boundary { point, .. } => point,
        }
    }

    fn rk4_step(&self, p0: SurfacePoint, h: f64) -> StepEnd {
        let surface = self.surface;
        let plane = p0.triangle;
        let in_plane = |d: Vec3| {
            let projected = surface.project_keep_length(plane, &d);
            projected.try_normalize(0.0).unwrap_or(projected)
        };
        let Some(k1) = self.upstream_direction(&p0) else {
            return StepEnd::Critical;
        };
        let Some(k2) = self
            .upstream_direction(&self.stage_point(p0, k1 * (0.5 * h)))
            .map(in_plane)
        else {
            return StepEnd::Critical;
        };
        let Some(k3) = self
            .upstream_direction(&self.stage_point(p0, k2 * (0.5 * h)))
            .map(in_plane)
        else {
            return StepEnd::Critical;
        };
        let Some(k4) = self
            .upstream_direction(&self.stage_point(p0, k3 * h))
            .map(in_plane)
        else {
            return StepEnd::Critical;
        };
        let d = (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0);
        let length = d.norm();
        match surface.walk(p0, d) {
            Walk::Inside(p) => StepEnd::Continue(p, length),
            Walk::Boundary {
                point,
                outward,
                edge_direction,
                remaining,
            } => {
                let rest = remaining.norm();
                let applied = length - rest;
                if rest > 0.0 && remaining.dot(&outward) > LEAVE_COSINE * rest {
                    return StepEnd::LeftSurface(point, applied);
                }
                // Slide along the open edge with the tangential part.
                let slide = edge_direction * remaining.dot(&edge_direction);
                match surface.walk(point, slide) {
                    Walk::Inside(p) => StepEnd::Continue(p, applied + slide.norm()),
                    Walk::Boundary {
                        point: p,
                        remaining: r,
                        ..
                    } => StepEnd::Continue(p, applied + slide.norm() - r.norm()),
                }
            }
        }
    }

    /// If the step from `from` to `to` enters the epsilon curve, the crossing
    /// point and the arc length to it.
    fn epsilon_crossing(
        &self,
        from: SurfacePoint,
        to: SurfacePoint,
        length: f64,
    ) -> Option<(SurfacePoint, f64)> {
        let stag = self.stagnation?;
        let centre = Vec3::from(stag.position);
        let inside = |p: &SurfacePoint| (self.surface.position(p) - centre).norm() <= stag.epsilon;
        if !inside(&to) {
            return None;
        }
        let chord = self.surface.position(&to) - self.surface.position(&from);
        let direction = self.surface.project_keep_length(from.triangle, &chord);
        let (mut lo, mut hi) = (0.0, 1.0);
        let mut crossing = to;
        for _ in 0..CROSSING_BISECTIONS {
            let mid = 0.5 * (lo + hi);
            let p = self.stage_point(from, direction * mid);
            if inside(&p) {
                hi = mid;
                crossing = p;
            } else {
                lo = mid;
            }
        }
        Some((crossing, length * hi))
    }
}

fn push(points: &mut Vec<SurfacePoint>, lengths: &mut Vec<f64>, p: SurfacePoint, step: f64) {
    let last = *lengths.last().unwrap_or(&0.0);
    points.push(p);
    lengths.push(last + step);
}

fn single_point(p: SurfacePoint, origin: StreamlineOrigin, offset: f64) -> Streamline {
    Streamline {
        points: vec![p],
        arc_length: vec![0.0],
        origin,
        origin_offset: offset,
        steps: 0,
    }
}
