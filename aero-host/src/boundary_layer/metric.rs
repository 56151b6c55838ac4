//! Metric coefficient h (Cooke's equivalent radius) along a streamline.
//!
//! * Hamilton (default): the streamline-spacing equation (4.30)/(4.36),
//!   d ln(V h) / ds = div_s(V) / V, integrated from the origin with the
//!   recovered nodal surface divergence (trapezoidal rule on the RK4
//!   samples). This is the integral form of Hamilton's (4.87).
//! * Parhizkar (option): h from the perpendicular distance to an adjacent
//!   streamline at equal distance from the origin, |d| sin(gamma) (4.88).
//!
//! Only the shape of h along a streamline enters theta (h appears with the
//! same power in numerator and denominator of (4.40) and (4.59)); the scale is
//! fixed so that h equals the body radius on an axisymmetric body: on the
//! epsilon curve h0 = L_eps/(2 pi) cos(psi), psi the angle between the flow
//! and the radial direction; 1 m at lines, open edges and undetermined origins.

use super::finite::max_keep_nan;
use super::stagnation::StagnationPoint;
use super::streamline::{Streamline, StreamlineOrigin};
use super::surface_interpolation::{InterpolatedSurface, Vec3};

/// Smallest |cos(psi)| accepted on the epsilon curve: a flow along the curve
/// means a poorly resolved stagnation region, not a zero metric.
const MIN_EPSILON_COSINE: f64 = 0.1;

/// Initial metric coefficient at the first point of a streamline, m.
pub fn initial_metric(
    surface: &InterpolatedSurface,
    streamline: &Streamline,
    stagnation: Option<&StagnationPoint>,
) -> f64 {
    match (streamline.origin, stagnation) {
        (StreamlineOrigin::EpsilonCurve, Some(stag)) => {
            let first = &streamline.points[0];
            // Radial direction in the tangent plane (the chord from the
            // stagnation point leaves the surface on a curved nose).
            let n = surface.normals[first.triangle];
            let chord = surface.position(first) - Vec3::from(stag.position);
            let radial = chord - n * chord.dot(&n);
            let v = surface.velocity_at(first);
            let cosine = match (radial.try_normalize(0.0), v.try_normalize(0.0)) {
                (Some(r), Some(v)) => max_keep_nan(r.dot(&v).abs(), MIN_EPSILON_COSINE),
                _ => 1.0,
            };
            stag.initial_metric * cosine
        }
        (StreamlineOrigin::InsideEpsilon, Some(stag)) => {
            stag.initial_metric * max_keep_nan(streamline.origin_offset / stag.epsilon, 1e-6)
        }
        _ => 1.0,
    }
}

/// Hamilton metric at every point of the streamline.
pub fn hamilton_metric(
    surface: &InterpolatedSurface,
    streamline: &Streamline,
    h0: f64,
    speed_floor: f64,
) -> Vec<f64> {
    let speeds: Vec<f64> = streamline
        .points
        .iter()
        .map(|p| max_keep_nan(surface.velocity_at(p).norm(), speed_floor))
        .collect();
    let ratio: Vec<f64> = streamline
        .points
        .iter()
        .zip(&speeds)
        .map(|(p, v)| surface.scalar(&surface.divergence, p) / v)
        .collect();
    let mut log_vh = (speeds[0] * h0).ln();
    let mut h = Vec::with_capacity(speeds.len());
    h.push(h0);
    for k in 1..speeds.len() {
        let ds = streamline.arc_length[k] - streamline.arc_length[k - 1];
        log_vh += 0.5 * (ratio[k] + ratio[k - 1]) * ds;
        h.push(log_vh.exp() / speeds[k]);
    }
    h
}

/// Parhizkar metric at every point of `main` from an adjacent streamline, or
/// None when the two do not share their origin type (the method needs both
/// to start on the same curve).
pub fn parhizkar_metric(
    surface: &InterpolatedSurface,
    main: &Streamline,
    adjacent: &Streamline,
    h0: f64,
) -> Option<Vec<f64>> {
    if main.origin != adjacent.origin || adjacent.points.len() < 2 || main.points.len() < 2 {
        return None;
    }
    let adjacent_positions: Vec<Vec3> = adjacent
        .points
        .iter()
        .map(|p| surface.position(p))
        .collect();
    let spacing: Vec<f64> = main
        .points
        .iter()
        .zip(&main.arc_length)
        .map(|(p, &s)| {
            let x = surface.position(p);
            let q = point_at_length(&adjacent_positions, &adjacent.arc_length, s);
            let tangent = surface
                .velocity_at(p)
                .try_normalize(0.0)
                .unwrap_or_else(Vec3::zeros);
            let d = q - x;
            (d - tangent * d.dot(&tangent)).norm()
        })
        .collect();
    let first = spacing[0];
    if first.is_nan() || first <= 0.0 {
        return None;
    }
    Some(spacing.iter().map(|s| s * h0 / first).collect())
}

fn point_at_length(points: &[Vec3], lengths: &[f64], s: f64) -> Vec3 {
    let upper = lengths.partition_point(|&l| l < s);
    if upper == 0 {
        return points[0];
    }
    if upper >= lengths.len() {
        return points[points.len() - 1];
    }
    let (l0, l1) = (lengths[upper - 1], lengths[upper]);
    let w = if l1 > l0 { (s - l0) / (l1 - l0) } else { 0.0 };
    points[upper - 1] * (1.0 - w) + points[upper] * w
}
