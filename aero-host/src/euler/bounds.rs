//! Physical bounds of a steady Euler solution (issue #16).
//!
//! A steady adiabatic inviscid flow keeps the free stream's total enthalpy,
//! so no node of a converged solution is hotter than the free-stream
//! stagnation temperature T_0 = T_inf (1 + (gamma - 1) / 2 M^2). A node above
//! it, or a node whose density has collapsed to a small fraction of the free
//! stream, is a numerical artefact (a near-vacuum pocket behind a base
//! corner, typically) and makes the loads around it suspect. This module
//! counts and locates such nodes, and nodes whose pressure has collapsed
//! (the cold near-vacuum of an over-expansion), wall and volume separately.

use super::FlowSolution;
use crate::mesh::{BoundaryKind, VolumeMesh};
use serde::{Deserialize, Serialize};
use thiserror::Error;

/// What counts as a violation.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PhysicalBoundsLimits {
    /// A node is hot above (1 + margin) T_0. The margin absorbs the
    /// truncation error of a converged second-order solution (a few tenths
    /// of a percent of T_0 at stagnation points on the coarse meshes).
    pub temperature_margin: f64,
    /// A node is thin below this fraction of the free-stream density.
    pub density_floor: f64,
    /// A node is near vacuum below this fraction of the free-stream
    /// pressure (the cold form of the pocket: an over-expansion to Mach
    /// numbers far beyond any Prandtl-Meyer turn the body can impose).
    pub pressure_floor: f64,
    /// How many of the worst nodes to list.
    pub worst_count: usize,
}

impl Default for PhysicalBoundsLimits {
    fn default() -> Self {
        PhysicalBoundsLimits {
            temperature_margin: 0.02,
            density_floor: 1e-3,
            pressure_floor: 1e-3,
            worst_count: 5,
        }
    }
}

/// Counts over one set of nodes (wall or volume).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct BoundCounts {
    /// Nodes in the set.
    pub nodes: usize,
    /// Nodes above the temperature limit.
    pub above_temperature: usize,
    /// Nodes below the density floor.
    pub below_density: usize,
    /// Nodes below the pressure floor.
    pub below_pressure: usize,
}

/// One node outside the bounds.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct BoundViolation {
    /// Mesh node index.
    pub node: usize,
    /// Position, m, mesh frame.
    pub position: [f64; 3],
    /// On a wall patch.
    pub wall: bool,
    /// Static temperature, K.
    pub temperature: f64,
    /// Temperature over the free-stream stagnation temperature.
    pub temperature_ratio: f64,
    /// Density over the free-stream density.
    pub density_ratio: f64,
    /// Static pressure, Pa.
    pub pressure: f64,
}

/// The bounds check of one solution.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PhysicalBoundsReport {
    /// The limits used.
    pub limits: PhysicalBoundsLimits,
    /// Free-stream stagnation temperature, K.
    pub stagnation_temperature: f64,
    /// Temperature limit (1 + margin) T_0, K.
    pub temperature_limit: f64,
    /// Density limit, kg/m^3.
    pub density_limit: f64,
    /// Pressure limit, Pa.
    pub pressure_limit: f64,
    /// Wall nodes.
    pub wall: BoundCounts,
    /// Nodes off the wall.
    pub volume: BoundCounts,
    /// The worst violating nodes, most severe first (severity: the largest
    /// of T / T_limit, rho_limit / rho and p_limit / p).
    pub worst: Vec<BoundViolation>,
}

impl PhysicalBoundsReport {
    /// True if no node violates either bound.
    pub fn is_clean(&self) -> bool {
        self.worst.is_empty()
    }
}

/// Why the bounds could not be checked.
#[derive(Debug, Error, PartialEq)]
pub enum PhysicalBoundsError {
    /// The mesh is not the one the solution was computed on.
    #[error("the mesh has {mesh} nodes but the solution {solution}")]
    NodeCountMismatch {
        /// Mesh nodes.
        mesh: usize,
        /// Solution nodes.
        solution: usize,
    },
}

impl FlowSolution {
    /// Bounds check with the default limits (2 % above T_0, 1e-3 of the
    /// free-stream density and pressure).
    pub fn physical_bounds(
        &self,
        mesh: &VolumeMesh,
    ) -> Result<PhysicalBoundsReport, PhysicalBoundsError> {
        self.physical_bounds_with(mesh, &PhysicalBoundsLimits::default())
    }

    /// Bounds check of every node of `mesh` (the mesh of this solution).
    pub fn physical_bounds_with(
        &self,
        mesh: &VolumeMesh,
        limits: &PhysicalBoundsLimits,
    ) -> Result<PhysicalBoundsReport, PhysicalBoundsError> {
        let n = self.density.len();
        if mesh.nodes.len() != n || self.pressure.len() != n {
            return Err(PhysicalBoundsError::NodeCountMismatch {
                mesh: mesh.nodes.len(),
                solution: n,
            });
        }
        let free = &self.surface.freestream;
        let gas = &self.surface.gas;
        let stagnation_temperature =
            free.temperature * (1.0 + 0.5 * (gas.gamma - 1.0) * free.mach * free.mach);
        let temperature_limit = (1.0 + limits.temperature_margin) * stagnation_temperature;
        let density_limit = limits.density_floor * free.density;
        let pressure_limit = limits.pressure_floor * free.pressure;
        let on_wall = wall_nodes(mesh);
        let mut wall = BoundCounts::default();
        let mut volume = BoundCounts::default();
        let mut violations: Vec<(f64, BoundViolation)> = Vec::new();
        for node in 0..n {
            let (rho, p) = (self.density[node], self.pressure[node]);
            let temperature = p / (rho * gas.gas_constant);
            let counts = if on_wall[node] {
                &mut wall
            } else {
                &mut volume
            };
            counts.nodes += 1;
            // NaN counts as a violation.
            let hot = temperature.is_nan() || temperature > temperature_limit;
            let thin = rho.is_nan() || rho < density_limit;
            let empty = p.is_nan() || p < pressure_limit;
            counts.above_temperature += usize::from(hot);
            counts.below_density += usize::from(thin);
            counts.below_pressure += usize::from(empty);
            if hot || thin || empty {
                let severity = (temperature / temperature_limit)
                    .max(density_limit / rho)
                    .max(pressure_limit / p);
                violations.push((
                    if severity.is_nan() {
                        f64::INFINITY
                    } else {
                        severity
                    },
                    BoundViolation {
                        node,
                        position: mesh.nodes[node],
                        wall: on_wall[node],
                        temperature,
                        temperature_ratio: temperature / stagnation_temperature,
                        density_ratio: rho / free.density,
                        pressure: p,
                    },
                ));
            }
        }
        violations.sort_by(|a, b| b.0.total_cmp(&a.0).then(a.1.node.cmp(&b.1.node)));
        violations.truncate(limits.worst_count);
        Ok(PhysicalBoundsReport {
            limits: *limits,
            stagnation_temperature,
            temperature_limit,
            density_limit,
            pressure_limit,
            wall,
            volume,
            worst: violations.into_iter().map(|(_, v)| v).collect(),
        })
    }
}

/// Per mesh node: on a wall patch.
fn wall_nodes(mesh: &VolumeMesh) -> Vec<bool> {
    let mut on_wall = vec![false; mesh.nodes.len()];
    for face in &mesh.boundary_faces {
        let is_wall = mesh
            .patches
            .get(face.patch as usize)
            .is_some_and(|p| p.kind == BoundaryKind::Wall);
        if is_wall {
            for &node in &face.nodes {
                if let Some(w) = on_wall.get_mut(node as usize) {
                    *w = true;
                }
            }
        }
    }
    on_wall
}

#[cfg(test)]
mod tests {
    use super::super::solver::extract_surface;
    use super::super::EulerSettings;
    use super::super::{ConvergenceHistory, ConvergenceReason, Freestream};
    use super::*;
    use crate::forces::integrate_pressure;
    use crate::surface::GasModel;

    /// A uniform free stream is clean; one planted hot wall node and one
    /// planted thin volume node are counted in their sets and listed worst
    /// first. Reference: the definition of the bounds (T_0 of M 2 air at
    /// 250 K is 450 K exactly).
    #[test]
    fn planted_violations_are_counted_and_located() {
        let mesh = super::super::small_cone_sector();
        let freestream = Freestream {
            mach: 2.0,
            alpha: 0.0,
            beta: 0.0,
            pressure: 1e4,
            temperature: 250.0,
            gas: GasModel::default(),
        };
        let s = freestream.state();
        let n = mesh.nodes.len();
        let mut density = vec![s.density; n];
        let velocity = vec![s.velocity; n];
        let mut pressure = vec![s.pressure; n];
        let walls = wall_nodes(&mesh);
        let hot = walls.iter().position(|&w| w).unwrap();
        let thin = walls.iter().position(|&w| !w).unwrap();
        let solution = |density: &[f64], pressure: &[f64]| {
            let surface = extract_surface(&mesh, &freestream, density, &velocity, pressure);
            let forces = integrate_pressure(&surface, &EulerSettings::default().reference).unwrap();
            FlowSolution {
                density: density.to_vec(),
                velocity: velocity.clone(),
                pressure: pressure.to_vec(),
                mach: vec![2.0; n],
                surface,
                forces,
                history: ConvergenceHistory::default(),
                converged_by: ConvergenceReason::ResidualDrop,
            }
        };
        let clean = solution(&density, &pressure)
            .physical_bounds(&mesh)
            .unwrap();
        assert!((clean.stagnation_temperature - 450.0).abs() < 1e-9);
        assert!(clean.is_clean());
        assert_eq!(clean.wall.nodes + clean.volume.nodes, n);
        // 3 T_0 at the wall node; 1e-4 of the free-stream density and
        // 0.5e-4 of its pressure (so 0.5 T_inf, not hot) at the volume node.
        density[hot] /= 3.0 * 1.8;
        density[thin] *= 1e-4;
        pressure[thin] *= 1e-4 * 0.5;
        let report = solution(&density, &pressure)
            .physical_bounds(&mesh)
            .unwrap();
        assert_eq!(report.wall.above_temperature, 1);
        assert_eq!(report.wall.below_density, 0);
        assert_eq!(report.volume.above_temperature, 0);
        assert_eq!(report.volume.below_density, 1);
        // 0.5e-4 of the free-stream pressure there too.
        assert_eq!(report.volume.below_pressure, 1);
        assert_eq!(report.worst.len(), 2);
        assert_eq!(report.worst[0].node, thin);
        assert!(!report.worst[0].wall);
        assert!((report.worst[0].density_ratio - 1e-4).abs() < 1e-12);
        assert_eq!(report.worst[1].node, hot);
        assert!(report.worst[1].wall);
        assert!((report.worst[1].temperature_ratio - 3.0).abs() < 1e-9);
        assert_eq!(report.worst[1].position, mesh.nodes[hot]);
        // 1e-4 of the free-stream pressure at a cold wall node: below the
        // pressure floor only.
        let empty = walls.iter().rposition(|&w| w).unwrap();
        assert_ne!(empty, hot);
        pressure[empty] *= 1e-4;
        let report = solution(&density, &pressure)
            .physical_bounds(&mesh)
            .unwrap();
        assert_eq!(report.wall.below_pressure, 1);
        assert_eq!(report.wall.above_temperature, 1);
        assert_eq!(report.worst.len(), 3);
        // Severities: thin 20 (pressure), empty 10, hot 2.9.
        assert_eq!(report.worst[0].node, thin);
        assert_eq!(report.worst[1].node, empty);
        assert_eq!(report.worst[2].node, hot);
        let mut wrong = mesh.clone();
        wrong.nodes.push([0.0; 3]);
        assert!(matches!(
            solution(&density, &pressure).physical_bounds(&wrong),
            Err(PhysicalBoundsError::NodeCountMismatch { .. })
        ));
    }
}
