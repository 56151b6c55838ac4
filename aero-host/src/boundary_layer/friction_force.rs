//! Friction force per wall triangle and the generic force/moment accumulation.

use serde::{Deserialize, Serialize};

use super::surface_interpolation::{InterpolatedSurface, Vec3};
use super::NodeStatus;

/// Wall left out of the friction integral: triangles with a node that has no
/// boundary layer ([`NodeStatus::is_flagged`]).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct FlaggedWall {
    /// Flagged nodes.
    pub nodes: usize,
    /// Triangles left out.
    pub triangles: usize,
    /// Their area, m^2.
    pub area_m2: f64,
    /// Area of all wall triangles, m^2.
    pub wall_area_m2: f64,
    /// `area_m2 / wall_area_m2`.
    pub share: f64,
    /// Wall area of triangles touching a node whose backtrace hit the step
    /// limit (kept in the integral, see [`NodeStatus::StepLimit`]), m^2.
    pub step_limit_area_m2: f64,
    /// `step_limit_area_m2 / wall_area_m2`.
    pub step_limit_share: f64,
}

/// Per-node inputs of the friction integral.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NodeShear {
    /// Wall shear stress, Pa.
    pub shear: f64,
    /// Running length from the origin, m.
    pub running_length: f64,
    /// Turbulent at the node.
    pub turbulent: bool,
    /// The layer grows from zero thickness at the origin (open edge or
    /// critical point), so that tau_w ~ s^-p there.
    pub from_edge: bool,
    /// Status of the node.
    pub status: NodeStatus,
}

/// Exponent p of tau_w ~ s^-p near an edge origin: 1/2 laminar (Blasius),
/// 1/5 turbulent (c_f ~ Re_x^-1/5, 1/7-power law).
fn shear_decay_exponent(turbulent: bool) -> f64 {
    if turbulent {
        0.2
    } else {
        0.5
    }
}

/// Friction force on each triangle, N, mesh frame: the mean of the nodal wall
/// shear vectors (tau_w along the local velocity) times the area, projected
/// onto the element plane (thesis 5.4 result aggregation). Triangles with a
/// flagged node get zero force and are counted in the returned
/// [`FlaggedWall`] instead: a partial mean would hide the missing node.
///
/// Next to an edge origin (all nodes from an edge, the smallest running
/// length below the spread of running lengths over the triangle) tau_w ~
/// s^-p is singular, and the nodal mean misses most of the first cell (zero
/// shear at the edge node: 16 % of a laminar plate's friction on the coarse
/// plate mesh). There G = tau_w s^p is smooth: the force magnitude is the
/// mean G of the nodes away from the edge times the exact integral of s^-p over
/// the triangle with s linear ([`integral_of_power`]).
pub fn triangle_friction_forces(
    surface: &InterpolatedSurface,
    nodes: &[NodeShear],
) -> (Vec<[f64; 3]>, FlaggedWall) {
    let status: Vec<NodeStatus> = nodes.iter().map(|n| n.status).collect();
    let shear_vectors: Vec<Vec3> = surface
        .velocity
        .iter()
        .zip(nodes)
        .map(|(v, node)| {
            v.try_normalize(0.0)
                .map_or_else(Vec3::zeros, |direction| direction * node.shear)
        })
        .collect();
    let mut flagged = FlaggedWall {
        nodes: status.iter().filter(|s| s.is_flagged()).count(),
        ..FlaggedWall::default()
    };
    let forces = surface
        .triangles
        .iter()
        .enumerate()
        .map(|(t, tri)| {
            flagged.wall_area_m2 += surface.areas[t];
            if tri
                .iter()
                .any(|&node| status[node] == NodeStatus::StepLimit)
            {
                flagged.step_limit_area_m2 += surface.areas[t];
            }
            if tri.iter().any(|&node| status[node].is_flagged()) {
                flagged.triangles += 1;
                flagged.area_m2 += surface.areas[t];
                return [0.0; 3];
            }
            // A step-limit node whose values came out non-finite (counted
            // in the step-limit area above) contributes nothing.
            if tri.iter().any(|&node| !nodes[node].shear.is_finite()) {
                return [0.0; 3];
            }
            let mean =
                (shear_vectors[tri[0]] + shear_vectors[tri[1]] + shear_vectors[tri[2]]) / 3.0;
            let n = surface.normals[t];
            let in_plane = mean - n * mean.dot(&n);
            let force = match edge_origin_magnitude(tri, nodes, surface.areas[t]) {
                Some(magnitude) => in_plane
                    .try_normalize(0.0)
                    .map_or_else(Vec3::zeros, |direction| direction * magnitude),
                None => in_plane * surface.areas[t],
            };
            force.into()
        })
        .collect();
    let share = |area: f64| {
        if flagged.wall_area_m2 > 0.0 {
            area / flagged.wall_area_m2
        } else {
            0.0
        }
    };
    flagged.share = share(flagged.area_m2);
    flagged.step_limit_share = share(flagged.step_limit_area_m2);
    (forces, flagged)
}

/// Friction force magnitude of a triangle next to an edge origin, or None
/// when the nodal mean applies (see [`triangle_friction_forces`]).
fn edge_origin_magnitude(tri: &[usize; 3], nodes: &[NodeShear], area: f64) -> Option<f64> {
    let corner = tri.map(|k| nodes[k]);
    if !corner.iter().all(|c| c.from_edge) {
        return None;
    }
    let s = corner.map(|c| c.running_length);
    let (lo, hi) = (
        s.iter().copied().fold(f64::INFINITY, f64::min),
        s.iter().copied().fold(0.0, f64::max),
    );
    if lo >= hi - lo {
        return None;
    }
    let p = shear_decay_exponent(corner.iter().any(|c| c.turbulent));
    // G is taken from the nodes in the far half of the triangle's running
    // lengths: closer to the edge (Re_theta -> 0) the correlations leave
    // their power law (Karman-Schoenherr in Re_theta: c_f = 0.048 at a plate
    // tip corner 0.8 mm from the edge, G 7.6 times the value 0.5 m
    // downstream, +2 % on the whole plate's friction).
    let off_edge: Vec<f64> = corner
        .iter()
        .filter(|c| c.running_length >= 0.5 * hi)
        .map(|c| c.shear * c.running_length.powf(p))
        .collect();
    let mean_g = off_edge.iter().sum::<f64>() / off_edge.len() as f64;
    Some(mean_g * integral_of_power(s, -p, area))
}

/// Integral of s^q over a triangle of `area` on which s >= 0 is linear with
/// corner values `s`, for q > -1: 2 area [s1, s2, s3]F with F'' = s^q
/// (divided differences; Hermite-Genocchi), confluent values by derivatives.
pub fn integral_of_power(s: [f64; 3], q: f64, area: f64) -> f64 {
    let mut s = s;
    s.sort_by(f64::total_cmp);
    let f2 = |x: f64| x.powf(q + 2.0) / ((q + 1.0) * (q + 2.0));
    let f1 = |x: f64| x.powf(q + 1.0) / (q + 1.0);
    let f0 = |x: f64| x.powf(q);
    let close = |a: f64, b: f64| b - a <= 1e-9 * b.abs().max(f64::MIN_POSITIVE);
    let first = |a: f64, b: f64| {
        if close(a, b) {
            f1(0.5 * (a + b))
        } else {
            (f2(b) - f2(a)) / (b - a)
        }
    };
    let [a, b, c] = s;
    let second = if close(a, c) {
        0.5 * f0(0.5 * (a + c))
    } else {
        (first(b, c) - first(a, b)) / (c - a)
    };
    2.0 * area * second
}

/// Force and moment, N and N m, mesh frame.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct ForceMoment {
    /// Force, N.
    pub force: [f64; 3],
    /// Moment about the reference point, N m.
    pub moment: [f64; 3],
}

/// Totals and per-part breakdown of an integrated load.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct LoadTotals {
    /// Reference point of the moments, m.
    pub reference_point: [f64; 3],
    /// Sum over all elements.
    pub total: ForceMoment,
    /// Sum per part index (length = number of parts).
    pub per_part: Vec<ForceMoment>,
}

/// Accumulate per-element force vectors applied at element centroids into a
/// total and a per-part force and moment about `reference_point`. Elements
/// whose part index is not below `part_count` only enter the total.
pub fn integrate_loads(
    forces: &[[f64; 3]],
    application_points: &[[f64; 3]],
    parts: &[u32],
    part_count: usize,
    reference_point: [f64; 3],
) -> LoadTotals {
    let mut totals = LoadTotals {
        reference_point,
        total: ForceMoment::default(),
        per_part: vec![ForceMoment::default(); part_count],
    };
    let reference = Vec3::from(reference_point);
    for ((f, x), &part) in forces.iter().zip(application_points).zip(parts) {
        let force = Vec3::from(*f);
        let moment = (Vec3::from(*x) - reference).cross(&force);
        add(&mut totals.total, &force, &moment);
        if let Some(entry) = totals.per_part.get_mut(part as usize) {
            add(entry, &force, &moment);
        }
    }
    totals
}

fn add(target: &mut ForceMoment, force: &Vec3, moment: &Vec3) {
    for i in 0..3 {
        target.force[i] += force[i];
        target.moment[i] += moment[i];
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Reference: closed forms. s = x on the triangle (0,0),(1,0),(0,1):
    /// int_0^1 x^q (1 - x) dx = 1/((q+1)(q+2)); q = 0 gives the area.
    #[test]
    fn power_integral_over_linear_field() {
        for q in [0.0, -0.5, -0.2, 1.0] {
            let exact = 1.0 / ((q + 1.0) * (q + 2.0));
            let got = integral_of_power([0.0, 1.0, 0.0], q, 0.5);
            assert!((got - exact).abs() < 1e-12, "q {q}: {got} vs {exact}");
        }
        assert!((integral_of_power([2.0, 2.0, 2.0], -0.5, 3.0) - 3.0 / 2f64.sqrt()).abs() < 1e-12);
        // s = 1 + x on the same triangle, q = 1: int (1 + x)(1 - x) dx = 2/3.
        let got = integral_of_power([1.0, 2.0, 1.0], 1.0, 0.5);
        assert!((got - 2.0 / 3.0).abs() < 1e-12, "{got}");
    }
}
