//! Verification bodies with known answers: sphere, sharp cone, sphere-cone,
//! ogive-cylinder with a rounded tip (the "shell" of thesis ch. 4 / 6.2.4),
//! flat plate, and 2-D wedge / ramp slabs between two symmetry planes.
//!
//! Bodies of revolution are built by revolving a meridian polyline `(x, r)`
//! about the x axis: `y = r sin(phi)`, `z = r cos(phi)`; half models use
//! `phi in [0, pi]` (the `y >= 0` half) and are open on `y = 0`.

use super::surface::SurfaceMesh;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Which part of a symmetric body to build.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Symmetry {
    /// The `y >= 0` half, open on the symmetry plane `y = 0`.
    #[default]
    Half,
    /// The whole body.
    Full,
}

/// A meridian point: axial position and radius, m.
pub type Meridian = Vec<[f64; 2]>;

/// Revolves `meridian` (first and optionally last point on the axis, r = 0)
/// into a surface with `azimuth_cells` cells over the built azimuth range.
pub fn revolve(
    meridian: &[[f64; 2]],
    azimuth_cells: usize,
    symmetry: Symmetry,
    part: &str,
) -> SurfaceMesh {
    revolve_parts(meridian, azimuth_cells, symmetry, &[(part, usize::MAX)])
}

/// As [`revolve`], with the meridian segments split into named parts in
/// order: `(name, segments)`; the last part takes any remaining segments.
/// Lets the loads of, e.g., a cone's conical surface be read apart from
/// its base.
pub fn revolve_parts(
    meridian: &[[f64; 2]],
    azimuth_cells: usize,
    symmetry: Symmetry,
    parts: &[(&str, usize)],
) -> SurfaceMesh {
    let mut mesh = SurfaceMesh::default();
    let mut segment_parts = Vec::with_capacity(meridian.len());
    for (name, segments) in parts {
        let pid = mesh.part(name);
        let room = meridian.len().saturating_sub(1 + segment_parts.len());
        segment_parts.extend(std::iter::repeat_n(pid, (*segments).min(room)));
    }
    if let Some(&last) = segment_parts.last() {
        segment_parts.resize(meridian.len().saturating_sub(1), last);
    }
    let (sweep, ring) = match symmetry {
        Symmetry::Half => (PI, azimuth_cells + 1),
        Symmetry::Full => (2.0 * PI, azimuth_cells),
    };
    if symmetry == Symmetry::Half {
        mesh.symmetry_planes_y.push(0.0);
    }
    let cells = azimuth_cells.max(3);
    let r_max = meridian.iter().map(|m| m[1].abs()).fold(0.0, f64::max);
    let rows: Vec<Vec<u32>> = meridian
        .iter()
        .map(|&[x, r]| {
            if r <= 1e-12 * r_max {
                let pole = mesh.push_node([x, 0.0, 0.0]);
                vec![pole; ring]
            } else {
                (0..ring)
                    .map(|k| {
                        let phi = sweep * k as f64 / cells as f64;
                        mesh.push_node([x, symmetric_zero(r * phi.sin()), r * phi.cos()])
                    })
                    .collect()
            }
        })
        .collect();
    for (w, &pid) in rows.windows(2).zip(&segment_parts) {
        for k in 0..cells {
            let k1 = (k + 1) % ring;
            // Increasing x then increasing phi (from +z towards +y): outward normal.
            mesh.push_quad([w[0][k], w[1][k], w[1][k1], w[0][k1]], pid);
        }
    }
    mesh
}

/// Exactly zero for values that are zero up to round-off of sin(pi).
fn symmetric_zero(v: f64) -> f64 {
    if v.abs() < 1e-12 {
        0.0
    } else {
        v
    }
}

/// Sphere of `radius`, leading point at the origin.
pub fn sphere_meridian(radius: f64, meridian_cells: usize) -> Meridian {
    (0..=meridian_cells)
        .map(|i| {
            let theta = PI * i as f64 / meridian_cells as f64;
            [radius * (1.0 - theta.cos()), radius * theta.sin()]
        })
        .collect()
}

/// Sharp cone, tip at the origin, with a flat base disk.
pub fn cone_meridian(half_angle: f64, length: f64, cells: usize) -> Meridian {
    let base_radius = length * half_angle.tan();
    let mut m = line(&[0.0, 0.0], &[length, base_radius], cells);
    m.extend(
        line(&[length, base_radius], &[length, 0.0], (cells / 3).max(2))
            .into_iter()
            .skip(1),
    );
    m
}

/// Sharp cone of `half_angle` and `cone_length`, tip at the origin, then a
/// cylinder of `cylinder_length` and a flat base. Returns the meridian and
/// its segment counts (cone, cylinder, base) for [`revolve_parts`]; the
/// cylinder's cells match the cone's axial spacing.
pub fn cone_cylinder_meridian(
    half_angle: f64,
    cone_length: f64,
    cylinder_length: f64,
    cells: usize,
) -> (Meridian, [usize; 3]) {
    let radius = cone_length * half_angle.tan();
    let cone_cells = cells.max(1);
    let cylinder_cells = ((cylinder_length / cone_length) * cone_cells as f64)
        .ceil()
        .max(1.0) as usize;
    let base_cells = (cells / 3).max(2);
    let shoulder = [cone_length, radius];
    let end = [cone_length + cylinder_length, radius];
    let mut m = line(&[0.0, 0.0], &shoulder, cone_cells);
    m.extend(line(&shoulder, &end, cylinder_cells).into_iter().skip(1));
    m.extend(line(&end, &[end[0], 0.0], base_cells).into_iter().skip(1));
    (m, [cone_cells, cylinder_cells, base_cells])
}

/// Sphere-cone: nose sphere of `nose_radius` tangent to a cone of
/// `half_angle`, up to `base_radius`, closed by a flat base.
pub fn sphere_cone_meridian(
    nose_radius: f64,
    half_angle: f64,
    base_radius: f64,
    cells: usize,
) -> Meridian {
    let tangent_theta = PI / 2.0 - half_angle;
    let nose_cells = (cells / 3).max(4);
    let mut m: Meridian = (0..=nose_cells)
        .map(|i| {
            let t = tangent_theta * i as f64 / nose_cells as f64;
            [nose_radius * (1.0 - t.cos()), nose_radius * t.sin()]
        })
        .collect();
    let start = *m.last().unwrap_or(&[0.0, 0.0]);
    let length = (base_radius - start[1]) / half_angle.tan();
    let end = [start[0] + length, base_radius];
    m.extend(line(&start, &end, cells).into_iter().skip(1));
    m.extend(
        line(&end, &[end[0], 0.0], (cells / 3).max(2))
            .into_iter()
            .skip(1),
    );
    m
}

/// Tangent ogive of `ogive_length` and `radius` with a spherical tip of
/// `tip_radius` tangent to it, followed by a cylinder of `cylinder_length`
/// and a flat base. Returns `None` if the tip does not fit the ogive.
pub fn ogive_cylinder_meridian(
    radius: f64,
    ogive_length: f64,
    tip_radius: f64,
    cylinder_length: f64,
    cells: usize,
) -> Option<Meridian> {
    let rho = (radius * radius + ogive_length * ogive_length) / (2.0 * radius);
    // Ogive arc: centre (L, R - rho), radius rho. Tip sphere centre on the axis
    // at distance rho - r_t from the arc centre (internal tangency).
    let arc_centre = [ogive_length, radius - rho];
    let reach = (rho - tip_radius).powi(2) - (rho - radius).powi(2);
    if tip_radius <= 0.0 || tip_radius >= radius || reach <= 0.0 {
        return None;
    }
    let tip_centre_x = ogive_length - reach.sqrt();
    let dir = [tip_centre_x - arc_centre[0], -arc_centre[1]];
    let dir_len = (dir[0] * dir[0] + dir[1] * dir[1]).sqrt();
    let tangent = [
        arc_centre[0] + rho * dir[0] / dir_len,
        arc_centre[1] + rho * dir[1] / dir_len,
    ];
    let tangent_theta = ((tangent[0] - tip_centre_x) / -tip_radius).acos();
    let shift = tip_centre_x - tip_radius;
    let nose_cells = (cells / 4).max(4);
    let mut m: Meridian = (0..=nose_cells)
        .map(|i| {
            let t = tangent_theta * i as f64 / nose_cells as f64;
            [
                tip_centre_x - tip_radius * t.cos() - shift,
                tip_radius * t.sin(),
            ]
        })
        .collect();
    let arc_start = (tangent[1] - arc_centre[1]).atan2(tangent[0] - arc_centre[0]);
    let arc_end = PI / 2.0;
    for i in 1..=cells {
        let a = arc_start + (arc_end - arc_start) * i as f64 / cells as f64;
        m.push([
            arc_centre[0] + rho * a.cos() - shift,
            arc_centre[1] + rho * a.sin(),
        ]);
    }
    let end = [ogive_length + cylinder_length - shift, radius];
    let cyl_cells = ((cylinder_length / ogive_length) * cells as f64)
        .ceil()
        .max(1.0) as usize;
    m.extend(
        line(&[ogive_length - shift, radius], &end, cyl_cells)
            .into_iter()
            .skip(1),
    );
    m.extend(
        line(&end, &[end[0], 0.0], (cells / 3).max(2))
            .into_iter()
            .skip(1),
    );
    Some(m)
}

fn line(a: &[f64; 2], b: &[f64; 2], cells: usize) -> Meridian {
    let n = cells.max(1);
    (0..=n)
        .map(|i| {
            let t = i as f64 / n as f64;
            [a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t]
        })
        .collect()
}

/// A closed 2-D profile in the x-z plane, counter-clockwise seen from +y,
/// split into an upper and a lower polyline with matching x stations (so the
/// side caps can be triangulated as ladders). Both start at the leading point
/// and end at the trailing station.
#[derive(Debug, Clone, PartialEq)]
pub struct Profile2d {
    /// Upper polyline (x, z).
    pub upper: Vec<[f64; 2]>,
    /// Lower polyline (x, z), same x values as `upper`.
    pub lower: Vec<[f64; 2]>,
}

impl Profile2d {
    /// Symmetric wedge of `half_angle` and `length` with a flat base.
    pub fn wedge(half_angle: f64, length: f64, cells: usize) -> Self {
        let h = length * half_angle.tan();
        let upper = line(&[0.0, 0.0], &[length, h], cells);
        let lower = upper.iter().map(|&[x, z]| [x, -z]).collect();
        Self { upper, lower }
    }

    /// Compression ramp: flat plate of `plate_length`, then a ramp of
    /// `ramp_angle` and `ramp_length`, over a flat lower side `thickness`
    /// below the plate, with a sharp (wedge) leading edge of `le_length`.
    pub fn ramp(
        plate_length: f64,
        ramp_angle: f64,
        ramp_length: f64,
        thickness: f64,
        cells: usize,
    ) -> Self {
        let le_length = 4.0 * thickness;
        let x_ramp = plate_length;
        let x_end = x_ramp + ramp_length * ramp_angle.cos();
        let n = cells.max(4);
        let xs: Vec<f64> = (0..=n).map(|i| x_end * i as f64 / n as f64).collect();
        let xs = with_station(xs, x_ramp);
        let xs = with_station(xs, le_length);
        let upper = xs
            .iter()
            .map(|&x| {
                [
                    x,
                    if x <= x_ramp {
                        0.0
                    } else {
                        (x - x_ramp) * ramp_angle.tan()
                    },
                ]
            })
            .collect();
        let lower = xs
            .iter()
            .map(|&x| [x, -thickness * (x / le_length).min(1.0)])
            .collect();
        Self { upper, lower }
    }

    /// Flat plate of `chord` and `thickness` with a sharp wedge leading and
    /// trailing edge over `bevel` (fraction of chord) each.
    pub fn flat_plate(chord: f64, thickness: f64, bevel: f64, cells: usize) -> Self {
        let n = cells.max(4);
        let xs: Vec<f64> = (0..=n).map(|i| chord * i as f64 / n as f64).collect();
        let xs = with_station(with_station(xs, bevel * chord), (1.0 - bevel) * chord);
        let half = |x: f64| {
            0.5 * thickness
                * (x / (bevel * chord))
                    .min((chord - x) / (bevel * chord))
                    .min(1.0)
        };
        let upper = xs.iter().map(|&x| [x, half(x)]).collect();
        let lower = xs.iter().map(|&x| [x, -half(x)]).collect();
        Self { upper, lower }
    }

    /// The profile as one closed loop: the upper line from the leading point
    /// aft, then the lower line forward, without repeating shared end points.
    /// Lower station `i` sits at loop index `(len - i) % len`.
    pub fn closed_loop(&self) -> Vec<[f64; 2]> {
        let n = self.upper.len();
        let trailing_shared = self.upper[n - 1] == self.lower[n - 1];
        let first_lower = if trailing_shared { n - 2 } else { n - 1 };
        let mut lp = self.upper.clone();
        lp.extend((1..=first_lower).rev().map(|i| self.lower[i]));
        lp
    }

    /// Cross-section area (m^2).
    pub fn area(&self) -> f64 {
        self.upper
            .windows(2)
            .zip(self.lower.windows(2))
            .map(|(u, l)| 0.5 * (u[1][0] - u[0][0]) * ((u[0][1] - l[0][1]) + (u[1][1] - l[1][1])))
            .sum()
    }
}

fn with_station(mut xs: Vec<f64>, x: f64) -> Vec<f64> {
    let tol = 1e-9 * xs.last().copied().unwrap_or(1.0).abs().max(1.0);
    if xs.iter().all(|&v| (v - x).abs() > tol) {
        xs.push(x);
        xs.sort_by(f64::total_cmp);
    }
    xs
}

/// Spanwise panel spacing of an extruded wing.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SpanSpacing {
    /// Equal panels.
    #[default]
    Uniform,
    /// Stations `y = s sin(pi i / 2n)`: the panels shrink towards the tip
    /// (the last is about `s pi^2 / 8n^2` wide), where the supersonic
    /// tip-relief load falls like a square root of the tip distance, and
    /// widen towards the root, where the load is two-dimensional.
    TipCosine,
}

impl SpanSpacing {
    /// True for the default (used to keep it out of serialized cases).
    pub fn is_uniform(&self) -> bool {
        *self == Self::Uniform
    }

    /// The `cells + 1` stations from the root (0) to the tip (`semispan`).
    pub fn stations(self, semispan: f64, cells: usize) -> Vec<f64> {
        let n = cells.max(1);
        (0..=n)
            .map(|i| match (self, i == n) {
                // The operation order the plate had before the option, so
                // that uniform plates keep their node coordinates to the bit.
                (Self::Uniform, _) => semispan * i as f64 / n as f64,
                (Self::TipCosine, true) => semispan,
                (Self::TipCosine, false) => semispan * (0.5 * PI * i as f64 / n as f64).sin(),
            })
            .collect()
    }
}

/// Shape of a wing's tip (the outer end of an extruded profile).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TipShape {
    /// The full profile, closed by a flat face.
    #[default]
    Flat,
    /// The thickness falls linearly to zero over the last spanwise panel: a
    /// knife edge, the thin wing of linear theory, with no blunt face for
    /// the cross-flow to turn round.
    Sharp,
}

impl TipShape {
    /// True for the default (used to keep it out of serialized cases).
    pub fn is_flat(&self) -> bool {
        *self == Self::Flat
    }
}

/// How an extrusion ends at its last station.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SpanEnd {
    /// Open on both end planes (a 2-D slab between symmetry planes).
    Open,
    /// Closed by a tip of this shape; the first end stays open (a half
    /// model's symmetry plane) when it is at y = 0.
    Tip(TipShape),
}

/// Extrudes `profile` from `y = y0` to `y = y1` with `span_cells` equal cells
/// (see [`extrude_at`]); with `open_sides` both ends stay open, otherwise the
/// `y1` end gets a flat cap.
pub fn extrude(
    profile: &Profile2d,
    y0: f64,
    y1: f64,
    span_cells: usize,
    open_sides: bool,
    part: &str,
) -> SurfaceMesh {
    let n_span = span_cells.max(1);
    let stations: Vec<f64> = (0..=n_span)
        .map(|s| y0 + (y1 - y0) * s as f64 / n_span as f64)
        .collect();
    let end = if open_sides {
        SpanEnd::Open
    } else {
        SpanEnd::Tip(TipShape::Flat)
    };
    extrude_at(profile, &stations, end, part)
}

/// Extrudes `profile` through the increasing spanwise `stations` (at least
/// two; fewer give an empty surface), ending as `end` says.
pub fn extrude_at(profile: &Profile2d, stations: &[f64], end: SpanEnd, part: &str) -> SurfaceMesh {
    let mut mesh = SurfaceMesh::default();
    let pid = mesh.part(part);
    let (Some(&y0), Some(&y1)) = (stations.first(), stations.last()) else {
        return mesh;
    };
    if stations.len() < 2 {
        return mesh;
    }
    let lp = profile.closed_loop();
    let n_upper = profile.upper.len();
    let last = stations.len() - 1;
    let columns: Vec<Vec<u32>> = stations
        .iter()
        .enumerate()
        .map(|(s, &y)| {
            if s == last && end == SpanEnd::Tip(TipShape::Sharp) {
                knife_edge_column(&mut mesh, &lp, n_upper, y)
            } else {
                lp.iter().map(|&[x, z]| mesh.push_node([x, y, z])).collect()
            }
        })
        .collect();
    let n = lp.len();
    for w in columns.windows(2) {
        for k in 0..n {
            let k1 = (k + 1) % n;
            mesh.push_quad([w[0][k], w[0][k1], w[1][k1], w[1][k]], pid);
        }
    }
    match end {
        SpanEnd::Open => mesh.symmetry_planes_y.extend([y0, y1]),
        SpanEnd::Tip(shape) => {
            if y0 == 0.0 {
                mesh.symmetry_planes_y.push(0.0);
            }
            if shape == TipShape::Flat {
                ladder_cap(&mut mesh, &columns[last], n_upper, pid);
            }
        }
    }
    mesh
}

/// The wall edges (node pairs, smaller id first, sorted) with both ends on
/// the span station `y` (compared exactly: extrusions place a station's
/// nodes at the station value itself), e.g. a wing's tip outline and cap.
pub fn edges_on_station(mesh: &SurfaceMesh, y: f64) -> Vec<[u32; 2]> {
    let on = |n: u32| mesh.nodes[n as usize][1] == y;
    let mut edges = std::collections::BTreeSet::new();
    for t in &mesh.triangles {
        for k in 0..3 {
            let (a, b) = (t[k], t[(k + 1) % 3]);
            if a != b && on(a) && on(b) {
                edges.insert([a.min(b), a.max(b)]);
            }
        }
    }
    edges.into_iter().collect()
}

/// The loop `lp` flattened onto z = 0 at span station `y`: each lower
/// station shares the node of the upper station at the same x, so the upper
/// and lower panels of the last bay meet in a closed knife edge.
fn knife_edge_column(mesh: &mut SurfaceMesh, lp: &[[f64; 2]], n_upper: usize, y: f64) -> Vec<u32> {
    let upper: Vec<u32> = lp[..n_upper]
        .iter()
        .map(|&[x, _]| mesh.push_node([x, y, 0.0]))
        .collect();
    let n = lp.len();
    // Lower station i sits at loop index (n - i) % n (Profile2d::closed_loop).
    (0..n)
        .map(|k| if k < n_upper { upper[k] } else { upper[n - k] })
        .collect()
}

/// Caps the loop `ring` (see [`Profile2d::closed_loop`]) by quads between
/// matching upper and lower stations, facing +y.
fn ladder_cap(mesh: &mut SurfaceMesh, ring: &[u32], n_upper: usize, part: u32) {
    let n = ring.len();
    let lower_of = |i: usize| ring[(n - i) % n];
    for i in 0..n_upper - 1 {
        let (u0, u1) = (ring[i], ring[i + 1]);
        let (l0, l1) = (lower_of(i), lower_of(i + 1));
        mesh.push_quad([u0, u1, l1, l0], part);
    }
}
