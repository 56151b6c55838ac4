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
}

/// Friction force on each triangle, N, mesh frame: the mean of the nodal wall
/// shear vectors (tau_w along the local velocity) times the area, projected
/// onto the element plane (thesis 5.4 result aggregation). Triangles with a
/// flagged node get zero force and are counted in the returned
/// [`FlaggedWall`] instead: a partial mean would hide the missing node.
pub fn triangle_friction_forces(
    surface: &InterpolatedSurface,
    wall_shear: &[f64],
    status: &[NodeStatus],
) -> (Vec<[f64; 3]>, FlaggedWall) {
    let shear_vectors: Vec<Vec3> = surface
        .velocity
        .iter()
        .zip(wall_shear)
        .map(|(v, &tau)| {
            v.try_normalize(0.0)
                .map_or_else(Vec3::zeros, |direction| direction * tau)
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
            if tri.iter().any(|&node| status[node].is_flagged()) {
                flagged.triangles += 1;
                flagged.area_m2 += surface.areas[t];
                return [0.0; 3];
            }
            let mean =
                (shear_vectors[tri[0]] + shear_vectors[tri[1]] + shear_vectors[tri[2]]) / 3.0;
            let n = surface.normals[t];
            ((mean - n * mean.dot(&n)) * surface.areas[t]).into()
        })
        .collect();
    flagged.share = if flagged.wall_area_m2 > 0.0 {
        flagged.area_m2 / flagged.wall_area_m2
    } else {
        0.0
    };
    (forces, flagged)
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
