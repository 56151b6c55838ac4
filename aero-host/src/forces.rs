//! Pressure forces and moments on wall surfaces, per part and in total, as
//! coefficients in the body and the aerodynamic frame.
//!
//! Frames (see also `docs/euler.md`):
//! - mesh frame: origin at the nose tip, x aft, y right (starboard), z up;
//! - body frame: x forward, y right, z down (x_b = -x_m, y_b = y_m,
//!   z_b = -z_m), moments about the reference point (centre of mass);
//! - aerodynamic frame, expressed in body axes:
//!   x_a = (cos a cos b, sin b, sin a cos b) along the flight velocity,
//!   y_a = (-cos a sin b, cos b, -sin a sin b), z_a = (-sin a, 0, cos a).
//!   Drag D = -F.x_a, side force S = F.y_a (positive to the right),
//!   lift L = -F.z_a.
//!
//! Gauge pressure p - p_inf is integrated, so open surfaces (sectors, bodies
//! without a base) give the usual coefficients. Pressure varies linearly over
//! each triangle; force and moment integrals are exact for that field.

// Fixed-size component loops over [f64; 3] and [f64; 5] read clearer with
// indices than with zipped iterators.
#![allow(clippy::needless_range_loop)]

use crate::surface::{FreestreamState, SurfaceFlow};
use serde::{Deserialize, Serialize};
use thiserror::Error;

/// Reference quantities for the coefficients.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ForceReference {
    /// Reference area, m^2.
    pub area: f64,
    /// Pitch reference length (c_ref) for C_m, m.
    pub pitch_length: f64,
    /// Lateral reference length (b_ref) for C_l and C_n, m.
    pub lateral_length: f64,
    /// Moment reference point in the mesh frame, m.
    pub moment_point: [f64; 3],
}

impl ForceReference {
    fn validate(&self) -> Result<(), ForceError> {
        for (field, value) in [
            ("area", self.area),
            ("pitch_length", self.pitch_length),
            ("lateral_length", self.lateral_length),
        ] {
            if !(value > 0.0 && value.is_finite()) {
                return Err(ForceError::InvalidReference { field, value });
            }
        }
        Ok(())
    }
}

/// Force and moment coefficients.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct AeroCoefficients {
    /// Body-frame axial force coefficient (x forward).
    pub c_x: f64,
    /// Body-frame side force coefficient (y right).
    pub c_y: f64,
    /// Body-frame normal force coefficient (z down).
    pub c_z: f64,
    /// Drag coefficient.
    pub c_d: f64,
    /// Lift coefficient.
    pub c_l: f64,
    /// Side-force coefficient (aerodynamic frame, positive right).
    pub c_s: f64,
    /// Rolling moment coefficient (body x, with b_ref).
    pub c_roll: f64,
    /// Pitching moment coefficient (body y, with c_ref).
    pub c_m: f64,
    /// Yawing moment coefficient (body z, with b_ref).
    pub c_n: f64,
}

/// Loads on one part (or the total).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PartLoads {
    /// Part name (`total` for the sum).
    pub name: String,
    /// Pressure force on the part, N, mesh frame.
    pub force: [f64; 3],
    /// Moment about the reference point, N m, mesh frame.
    pub moment: [f64; 3],
    /// Coefficients.
    pub coefficients: AeroCoefficients,
}

/// Per-part and total loads.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ForceBreakdown {
    /// Sum over all parts.
    pub total: PartLoads,
    /// One entry per part, in `SurfaceFlow::part_names` order.
    pub parts: Vec<PartLoads>,
}

/// Invalid input to the force integration.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ForceError {
    /// A reference quantity is not positive.
    #[error("reference {field} = {value} must be positive and finite")]
    InvalidReference {
        /// Field name.
        field: &'static str,
        /// Value.
        value: f64,
    },
    /// Arrays of the surface solution disagree in length.
    #[error("surface field {field} has {found} entries, expected {expected}")]
    LengthMismatch {
        /// Field name.
        field: &'static str,
        /// Entries found.
        found: usize,
        /// Entries expected.
        expected: usize,
    },
    /// A triangle references a missing node or part.
    #[error("triangle {triangle} references {what} {index} beyond {count}")]
    IndexOutOfRange {
        /// Triangle index.
        triangle: usize,
        /// "node" or "part".
        what: &'static str,
        /// Index referenced.
        index: u32,
        /// Number available.
        count: usize,
    },
    /// The free stream has no dynamic pressure.
    #[error("free-stream dynamic pressure must be positive")]
    NoDynamicPressure,
}

/// Angle of attack and sideslip (rad) of an air velocity given in the mesh
/// frame (inverse of `euler::Freestream::direction`).
pub fn aero_angles(velocity_mesh: [f64; 3]) -> (f64, f64) {
    let speed = (velocity_mesh.iter().map(|v| v * v).sum::<f64>()).sqrt();
    if speed == 0.0 {
        return (0.0, 0.0);
    }
    let beta = (-velocity_mesh[1] / speed).clamp(-1.0, 1.0).asin();
    let alpha = velocity_mesh[2].atan2(velocity_mesh[0]);
    (alpha, beta)
}

/// Mesh-frame vector to body frame.
pub fn mesh_to_body(v: [f64; 3]) -> [f64; 3] {
    [-v[0], v[1], -v[2]]
}

/// Coefficients of a force and a moment (mesh frame) at the given dynamic
/// pressure and aerodynamic angles.
pub fn coefficients(
    force_mesh: [f64; 3],
    moment_mesh: [f64; 3],
    reference: &ForceReference,
    dynamic_pressure: f64,
    alpha: f64,
    beta: f64,
) -> AeroCoefficients {
    let f = mesh_to_body(force_mesh);
    let m = mesh_to_body(moment_mesh);
    let qs = dynamic_pressure * reference.area;
    let (sa, ca) = alpha.sin_cos();
    let (sb, cb) = beta.sin_cos();
    let x_a = [ca * cb, sb, sa * cb];
    let y_a = [-ca * sb, cb, -sa * sb];
    let z_a = [-sa, 0.0, ca];
    let dot = |a: [f64; 3], b: [f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    AeroCoefficients {
        c_x: f[0] / qs,
        c_y: f[1] / qs,
        c_z: f[2] / qs,
        c_d: -dot(f, x_a) / qs,
        c_l: -dot(f, z_a) / qs,
        c_s: dot(f, y_a) / qs,
        c_roll: m[0] / (qs * reference.lateral_length),
        c_m: m[1] / (qs * reference.pitch_length),
        c_n: m[2] / (qs * reference.lateral_length),
    }
}

fn dynamic_pressure(free: &FreestreamState) -> f64 {
    0.5 * free.density * free.velocity.iter().map(|v| v * v).sum::<f64>()
}

fn check_lengths(surface: &SurfaceFlow) -> Result<(), ForceError> {
    let n = surface.nodes.len();
    for (field, found, expected) in [
        ("pressure", surface.pressure.len(), n),
        (
            "triangle_part",
            surface.triangle_part.len(),
            surface.triangles.len(),
        ),
    ] {
        if found != expected {
            return Err(ForceError::LengthMismatch {
                field,
                found,
                expected,
            });
        }
    }
    for (triangle, (tri, part)) in surface
        .triangles
        .iter()
        .zip(&surface.triangle_part)
        .enumerate()
    {
        if let Some(&index) = tri.iter().find(|&&v| v as usize >= n) {
            return Err(ForceError::IndexOutOfRange {
                triangle,
                what: "node",
                index,
                count: n,
            });
        }
        if *part as usize >= surface.part_names.len() {
            return Err(ForceError::IndexOutOfRange {
                triangle,
                what: "part",
                index: *part,
                count: surface.part_names.len(),
            });
        }
    }
    Ok(())
}

/// Integrates the gauge pressure of `surface` over its wall triangles.
pub fn integrate_pressure(
    surface: &SurfaceFlow,
    reference: &ForceReference,
) -> Result<ForceBreakdown, ForceError> {
    reference.validate()?;
    check_lengths(surface)?;
    let q = dynamic_pressure(&surface.freestream);
    if q.is_nan() || q <= 0.0 {
        return Err(ForceError::NoDynamicPressure);
    }
    let (alpha, beta) = aero_angles(surface.freestream.velocity);
    let p_inf = surface.freestream.pressure;
    let mut force = vec![[0.0; 3]; surface.part_names.len()];
    let mut moment = vec![[0.0; 3]; surface.part_names.len()];
    let x0 = reference.moment_point;
    for (tri, part) in surface.triangles.iter().zip(&surface.triangle_part) {
        let x = tri.map(|v| surface.nodes[v as usize]);
        let p = tri.map(|v| surface.pressure[v as usize] - p_inf);
        let e1 = [x[1][0] - x[0][0], x[1][1] - x[0][1], x[1][2] - x[0][2]];
        let e2 = [x[2][0] - x[0][0], x[2][1] - x[0][1], x[2][2] - x[0][2]];
        // Half the cross product: area vector out of the body.
        let area = [
            0.5 * (e1[1] * e2[2] - e1[2] * e2[1]),
            0.5 * (e1[2] * e2[0] - e1[0] * e2[2]),
            0.5 * (e1[0] * e2[1] - e1[1] * e2[0]),
        ];
        let p_sum = p[0] + p[1] + p[2];
        // Exact integrals of a linear p and p (x - x0) over the triangle,
        // per unit area: mean(p) and (sum p_i r_i + sum p sum r) / 12.
        let mut lever = [0.0; 3];
        for d in 0..3 {
            let r = [x[0][d] - x0[d], x[1][d] - x0[d], x[2][d] - x0[d]];
            lever[d] =
                (p[0] * r[0] + p[1] * r[1] + p[2] * r[2] + p_sum * (r[0] + r[1] + r[2])) / 12.0;
        }
        let f = area.map(|a| -a * p_sum / 3.0);
        let m = [
            -(lever[1] * area[2] - lever[2] * area[1]),
            -(lever[2] * area[0] - lever[0] * area[2]),
            -(lever[0] * area[1] - lever[1] * area[0]),
        ];
        let k = *part as usize;
        for d in 0..3 {
            force[k][d] += f[d];
            moment[k][d] += m[d];
        }
    }
    let loads = |name: &str, f: [f64; 3], m: [f64; 3]| PartLoads {
        name: name.to_string(),
        force: f,
        moment: m,
        coefficients: coefficients(f, m, reference, q, alpha, beta),
    };
    let mut total_f = [0.0; 3];
    let mut total_m = [0.0; 3];
    let mut parts = Vec::with_capacity(force.len());
    for (k, name) in surface.part_names.iter().enumerate() {
        for d in 0..3 {
            total_f[d] += force[k][d];
            total_m[d] += moment[k][d];
        }
        parts.push(loads(name, force[k], moment[k]));
    }
    Ok(ForceBreakdown {
        total: loads("total", total_f, total_m),
        parts,
    })
}

/// The share `part / total`, or `None` where it is undefined (zero or
/// non-finite total): a share of nothing is not zero.
pub fn part_share(part: f64, total: f64) -> Option<f64> {
    (total != 0.0 && total.is_finite() && part.is_finite()).then(|| part / total)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::surface::GasModel;

    fn plate(pressure: [f64; 4], velocity: [f64; 3]) -> SurfaceFlow {
        // Unit square in the mesh x-y plane at z = 0, normal +z (the body
        // lies below), split in two parts.
        SurfaceFlow {
            nodes: vec![
                [0.0, 0.0, 0.0],
                [1.0, 0.0, 0.0],
                [1.0, 1.0, 0.0],
                [0.0, 1.0, 0.0],
            ],
            triangles: vec![[0, 1, 2], [0, 2, 3]],
            triangle_part: vec![0, 1],
            part_names: vec!["a".into(), "b".into()],
            density: vec![1.0; 4],
            velocity: vec![[0.0; 3]; 4],
            pressure: pressure.to_vec(),
            gas: GasModel::default(),
            freestream: FreestreamState {
                density: 1.0,
                velocity,
                pressure: 0.0,
                temperature: 300.0,
                mach: 1.0,
            },
        }
    }

    // Reference: hand calculation. Uniform gauge pressure 2 on a unit square
    // facing up pushes down with 2 N; with q = 0.5, S = 1: CZ(body, down) = 4,
    // CL = -4 at alpha = 0; moment about (0.5, 0.5, 0) vanishes.
    #[test]
    fn uniform_pressure_on_plate() {
        let s = plate([2.0; 4], [1.0, 0.0, 0.0]);
        let r = ForceReference {
            area: 1.0,
            pitch_length: 1.0,
            lateral_length: 1.0,
            moment_point: [0.5, 0.5, 0.0],
        };
        let f = integrate_pressure(&s, &r).unwrap();
        assert!((f.total.force[2] + 2.0).abs() < 1e-14);
        assert!((f.total.coefficients.c_z - 4.0).abs() < 1e-14);
        assert!((f.total.coefficients.c_l + 4.0).abs() < 1e-14);
        assert!(f.total.moment.iter().all(|m| m.abs() < 1e-14));
        assert!((f.parts[0].force[2] + 1.0).abs() < 1e-14);
    }

    // Reference: linear pressure p = x on the unit square: force -1/2 z,
    // centre of pressure at x = 2/3 (exact integral), so the moment about
    // the origin is r x F = (2/3, 1/2, 0) x (0, 0, -1/2).
    #[test]
    fn linear_pressure_centre_of_pressure() {
        let s = plate([0.0, 1.0, 1.0, 0.0], [1.0, 0.0, 0.0]);
        let r = ForceReference {
            area: 1.0,
            pitch_length: 1.0,
            lateral_length: 1.0,
            moment_point: [0.0; 3],
        };
        let f = integrate_pressure(&s, &r).unwrap();
        assert!((f.total.force[2] + 0.5).abs() < 1e-14);
        assert!((f.total.moment[0] + 0.25).abs() < 1e-14);
        assert!((f.total.moment[1] - 1.0 / 3.0).abs() < 1e-14);
    }

    // Reference: frame conventions in the module doc. At alpha = 90 deg the
    // free stream flows up (+z mesh); an upward force is pure drag.
    #[test]
    fn aerodynamic_frame_rotates_with_alpha() {
        let (a, b) = aero_angles([0.0, 0.0, 1.0]);
        assert!((a - std::f64::consts::FRAC_PI_2).abs() < 1e-14 && b == 0.0);
        let r = ForceReference {
            area: 1.0,
            pitch_length: 1.0,
            lateral_length: 1.0,
            moment_point: [0.0; 3],
        };
        let c = coefficients([0.0, 0.0, 1.0], [0.0; 3], &r, 1.0, a, b);
        assert!((c.c_d - 1.0).abs() < 1e-14 && c.c_l.abs() < 1e-14);
        // Sideslip: air from the right (v < 0); a force to the left (-y)
        // is drag.
        let (a, b) = aero_angles([0.0, -1.0, 0.0]);
        let c = coefficients([0.0, -1.0, 0.0], [0.0; 3], &r, 1.0, a, b);
        assert!((c.c_d - 1.0).abs() < 1e-12, "{c:?}");
    }

    #[test]
    fn bad_input_is_an_error() {
        let mut s = plate([1.0; 4], [1.0, 0.0, 0.0]);
        s.pressure.pop();
        let r = ForceReference {
            area: 1.0,
            pitch_length: 1.0,
            lateral_length: 1.0,
            moment_point: [0.0; 3],
        };
        assert!(matches!(
            integrate_pressure(&s, &r),
            Err(ForceError::LengthMismatch { .. })
        ));
        let s = plate([1.0; 4], [1.0, 0.0, 0.0]);
        let bad = ForceReference { area: 0.0, ..r };
        assert!(matches!(
            integrate_pressure(&s, &bad),
            Err(ForceError::InvalidReference { field: "area", .. })
        ));
    }
}
