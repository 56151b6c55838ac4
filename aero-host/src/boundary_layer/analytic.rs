//! Analytic wall solutions for verification, and the flat-plate entry point.
//!
//! * Flat plate: uniform free stream over the plate z = 0, 0 <= x <= L
//!   (leading edge at x = 0), optionally with a prescribed tangential
//!   velocity field (for streamline checks).
//! * Bodies of revolution about the x axis at zero incidence (sphere,
//!   sphere-cone, sharp cone): modified-Newtonian pressure
//!   p = p_inf + Cp_max q_inf sin^2(phi), phi the local angle between the
//!   meridian and the axis (Cp = 0 on leeward-facing parts), Cp_max from the
//!   Rayleigh pitot pressure p02; density and speed from an isentropic
//!   expansion from the stagnation state behind the normal shock
//!   (p02, T0), velocity along the meridian. This is a consistent,
//!   closed-form surface flow (not an Euler solution); the metric
//!   coefficient test depends only on its symmetry.

use std::f64::consts::PI;

use super::{
    solve_boundary_layer, BoundaryLayerError, BoundaryLayerSettings, BoundaryLayerSolution,
};
use crate::surface::{FreestreamState, GasModel, SurfaceFlow};

/// A rectangular flat plate in a uniform stream along +x.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FlatPlate {
    /// Plate length (x), m.
    pub length: f64,
    /// Plate width (y), m.
    pub width: f64,
    /// Cells along x.
    pub cells_x: usize,
    /// Cells along y.
    pub cells_y: usize,
    /// Free-stream Mach number.
    pub mach: f64,
    /// Free-stream static temperature, K.
    pub temperature: f64,
    /// Free-stream static pressure, Pa.
    pub pressure: f64,
}

impl FlatPlate {
    /// Free stream of this plate.
    pub fn freestream(&self, gas: &GasModel) -> FreestreamState {
        let speed = self.mach * (gas.gamma * gas.gas_constant * self.temperature).sqrt();
        FreestreamState {
            density: self.pressure / (gas.gas_constant * self.temperature),
            velocity: [speed, 0.0, 0.0],
            pressure: self.pressure,
            temperature: self.temperature,
            mach: self.mach,
        }
    }

    /// Uniform flow over the plate.
    pub fn surface_flow(&self) -> SurfaceFlow {
        let gas = GasModel::default();
        let u = self.freestream(&gas).velocity;
        self.surface_flow_with(|_| u)
    }

    /// The plate with a prescribed velocity field `velocity(position)`
    /// (density and pressure of the free stream).
    pub fn surface_flow_with(&self, velocity: impl Fn([f64; 3]) -> [f64; 3]) -> SurfaceFlow {
        let gas = GasModel::default();
        let freestream = self.freestream(&gas);
        let (nx, ny) = (self.cells_x.max(1), self.cells_y.max(1));
        let mut nodes = Vec::with_capacity((nx + 1) * (ny + 1));
        for j in 0..=ny {
            for i in 0..=nx {
                nodes.push([
                    self.length * i as f64 / nx as f64,
                    self.width * (j as f64 / ny as f64 - 0.5),
                    0.0,
                ]);
            }
        }
        let id = |i: usize, j: usize| (j * (nx + 1) + i) as u32;
        let mut triangles = Vec::with_capacity(2 * nx * ny);
        for j in 0..ny {
            for i in 0..nx {
                // Counter-clockwise seen from +z: normal into the fluid above.
                triangles.push([id(i, j), id(i + 1, j), id(i + 1, j + 1)]);
                triangles.push([id(i, j), id(i + 1, j + 1), id(i, j + 1)]);
            }
        }
        let count = nodes.len();
        SurfaceFlow {
            velocity: nodes.iter().map(|&p| velocity(p)).collect(),
            nodes,
            triangle_part: vec![0; triangles.len()],
            triangles,
            part_names: vec!["plate".into()],
            density: vec![freestream.density; count],
            pressure: vec![freestream.pressure; count],
            gas,
            freestream,
        }
    }
}

/// Separate entry point: run the boundary layer on an analytic flat plate
/// (the thesis's verification case), returning the flow and the solution.
pub fn run_flat_plate(
    plate: &FlatPlate,
    settings: &BoundaryLayerSettings,
) -> Result<(SurfaceFlow, BoundaryLayerSolution), BoundaryLayerError> {
    let flow = plate.surface_flow();
    let solution = solve_boundary_layer(&flow, settings)?;
    Ok((flow, solution))
}

/// Meridian of a body of revolution about the x axis, nose at the origin.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Meridian {
    /// Sphere of radius `radius`, from the nose to polar angle `max_angle` (rad).
    Sphere {
        /// Radius, m.
        radius: f64,
        /// Last polar angle, rad.
        max_angle: f64,
    },
    /// Spherical nose tangent to a cone.
    SphereCone {
        /// Nose radius, m.
        nose_radius: f64,
        /// Cone half angle, rad.
        half_angle: f64,
        /// Cone generator length after the tangency point, m.
        cone_length: f64,
    },
    /// Sharp cone.
    Cone {
        /// Half angle, rad.
        half_angle: f64,
        /// Generator length, m.
        length: f64,
    },
}

/// A point of the meridian: axial position, radius, angle of the tangent to
/// the axis (rad).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MeridianPoint {
    /// x, m.
    pub x: f64,
    /// Radius, m.
    pub r: f64,
    /// Tangent angle to the axis, rad.
    pub slope: f64,
}

impl Meridian {
    /// Total arc length of the meridian, m.
    pub fn arc_length(&self) -> f64 {
        match *self {
            Meridian::Sphere { radius, max_angle } => radius * max_angle,
            Meridian::SphereCone {
                nose_radius,
                half_angle,
                cone_length,
            } => nose_radius * (0.5 * PI - half_angle) + cone_length,
            Meridian::Cone { length, .. } => length,
        }
    }

    /// Point at arc length `s` from the nose.
    pub fn at(&self, s: f64) -> MeridianPoint {
        match *self {
            Meridian::Sphere { radius, .. } => sphere_point(radius, s),
            Meridian::SphereCone {
                nose_radius,
                half_angle,
                ..
            } => {
                let s_tangent = nose_radius * (0.5 * PI - half_angle);
                if s <= s_tangent {
                    sphere_point(nose_radius, s)
                } else {
                    let t = sphere_point(nose_radius, s_tangent);
                    let l = s - s_tangent;
                    MeridianPoint {
                        x: t.x + l * half_angle.cos(),
                        r: t.r + l * half_angle.sin(),
                        slope: half_angle,
                    }
                }
            }
            Meridian::Cone { half_angle, .. } => MeridianPoint {
                x: s * half_angle.cos(),
                r: s * half_angle.sin(),
                slope: half_angle,
            },
        }
    }
}

fn sphere_point(radius: f64, s: f64) -> MeridianPoint {
    let angle = s / radius;
    MeridianPoint {
        x: radius * (1.0 - angle.cos()),
        r: radius * angle.sin(),
        slope: 0.5 * PI - angle,
    }
}

/// A body of revolution mesh and its Newtonian surface flow.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BodyOfRevolution {
    /// Meridian.
    pub meridian: Meridian,
    /// Node rings along the meridian (excluding the nose node).
    pub rings: usize,
    /// Nodes per ring.
    pub azimuthal: usize,
    /// Free-stream Mach number (> 1 for the pitot relation).
    pub mach: f64,
    /// Free-stream temperature, K.
    pub temperature: f64,
    /// Free-stream pressure, Pa.
    pub pressure: f64,
}

impl BodyOfRevolution {
    /// Arc length of node ring `i` (0 = nose node).
    pub fn ring_arc_length(&self, i: usize) -> f64 {
        self.meridian.arc_length() * i as f64 / self.rings.max(1) as f64
    }

    /// Modified-Newtonian surface flow on the meshed body.
    pub fn surface_flow(&self) -> SurfaceFlow {
        let gas = GasModel::default();
        let g = gas.gamma;
        let speed_inf = self.mach * (g * gas.gas_constant * self.temperature).sqrt();
        let rho_inf = self.pressure / (gas.gas_constant * self.temperature);
        let q_inf = 0.5 * rho_inf * speed_inf * speed_inf;
        let m2 = self.mach * self.mach;
        let p02 = self.pressure
            * ((g + 1.0) * (g + 1.0) * m2 / (4.0 * g * m2 - 2.0 * (g - 1.0))).powf(g / (g - 1.0))
            * (1.0 - g + 2.0 * g * m2)
            / (g + 1.0);
        let t0 = self.temperature * (1.0 + 0.5 * (g - 1.0) * m2);
        let cp_max = (p02 - self.pressure) / q_inf;
        let cp_gas = g * gas.gas_constant / (g - 1.0);
        let state = |slope: f64| {
            let inclination = slope.max(0.0).sin();
            let p = self.pressure + cp_max * q_inf * inclination * inclination;
            let ratio = (p / p02).min(1.0);
            let speed = (2.0 * cp_gas * t0 * (1.0 - ratio.powf((g - 1.0) / g)))
                .max(0.0)
                .sqrt();
            let density = p02 / (gas.gas_constant * t0) * ratio.powf(1.0 / g);
            (p, speed, density)
        };
        let n_az = self.azimuthal.max(3);
        let mut nodes = vec![[0.0, 0.0, 0.0]];
        let (p_nose, _, rho_nose) = state(self.meridian.at(0.0).slope);
        let mut pressure = vec![p_nose];
        let mut density = vec![rho_nose];
        let mut velocity = vec![[0.0; 3]];
        for i in 1..=self.rings {
            let m = self.meridian.at(self.ring_arc_length(i));
            let (p, speed, rho) = state(m.slope);
            for k in 0..n_az {
                let psi = 2.0 * PI * k as f64 / n_az as f64;
                let (c, s) = (psi.cos(), psi.sin());
                nodes.push([m.x, m.r * c, m.r * s]);
                velocity.push([
                    speed * m.slope.cos(),
                    speed * m.slope.sin() * c,
                    speed * m.slope.sin() * s,
                ]);
                pressure.push(p);
                density.push(rho);
            }
        }
        let ring = |i: usize, k: usize| (1 + (i - 1) * n_az + k % n_az) as u32;
        let mut triangles = Vec::new();
        for k in 0..n_az {
            triangles.push([0, ring(1, k), ring(1, k + 1)]);
        }
        for i in 1..self.rings {
            for k in 0..n_az {
                triangles.push([ring(i, k), ring(i + 1, k), ring(i + 1, k + 1)]);
                triangles.push([ring(i, k), ring(i + 1, k + 1), ring(i, k + 1)]);
            }
        }
        orient_outward(&nodes, &mut triangles);
        SurfaceFlow {
            triangle_part: vec![0; triangles.len()],
            triangles,
            part_names: vec!["body".into()],
            density,
            velocity,
            pressure,
            freestream: FreestreamState {
                density: rho_inf,
                velocity: [speed_inf, 0.0, 0.0],
                pressure: self.pressure,
                temperature: self.temperature,
                mach: self.mach,
            },
            gas,
            nodes,
        }
    }
}

/// Flip triangles whose normal points towards the axis (into the body).
fn orient_outward(nodes: &[[f64; 3]], triangles: &mut [[u32; 3]]) {
    for tri in triangles.iter_mut() {
        let [a, b, c] = tri.map(|i| nodes[i as usize]);
        let e1 = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
        let e2 = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
        let n = [
            e1[1] * e2[2] - e1[2] * e2[1],
            e1[2] * e2[0] - e1[0] * e2[2],
            e1[0] * e2[1] - e1[1] * e2[0],
        ];
        let centroid_radial = [0.0, (a[1] + b[1] + c[1]) / 3.0, (a[2] + b[2] + c[2]) / 3.0];
        // Outward: away from the axis, or upstream (-x) at the nose cap.
        let outward = n[1] * centroid_radial[1] + n[2] * centroid_radial[2] - n[0] * 1e-12;
        if outward < 0.0 {
            tri.swap(1, 2);
        }
    }
}
