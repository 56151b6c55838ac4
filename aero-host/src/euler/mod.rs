//! Steady inviscid flow on unstructured tetrahedral meshes.
//!
//! Vertex-centred finite volumes on the median dual, edge based (see
//! [`dual`]); Roe, HLLC or AUSM+-up fluxes ([`flux`]); second order by MUSCL
//! reconstruction of primitive variables with least-squares gradients and a
//! Venkatakrishnan or Barth-Jespersen limiter ([`gradient`]), after a
//! first-order start; implicit (DP-LUR) or explicit pseudo-time marching
//! with local time steps and CFL ramping ([`time`]); automatic convergence
//! ([`monitor`]). The method and its verification are described in
//! `docs/euler.md`.

// Fixed-size component loops over [f64; 3] and [f64; 5] read clearer with
// indices than with zipped iterators.
#![allow(clippy::needless_range_loop)]

pub mod boundary;
pub mod bounds;
pub mod dual;
pub mod flux;
pub mod gas;
pub mod gradient;
pub mod monitor;
pub mod output;
pub mod residual;
pub mod rotation;
mod solver;
pub mod time;

pub use bounds::{PhysicalBoundsLimits, PhysicalBoundsReport};
pub use dual::{DualMesh, DualMeshError};
pub use flux::FluxScheme;
pub use gas::Freestream;
pub use gradient::Limiter;
pub use monitor::{
    ConvergenceHistory, ConvergenceReason, ConvergenceSettings, IterationReport, RunVerdict,
};
pub use rotation::BodyRotation;
pub use solver::{solve, solve_observed, validate_inputs, validate_settings, IterationState};
pub use time::TimeIntegration;

use crate::forces::{ForceBreakdown, ForceReference};
use crate::mesh::NodeOrder;
use crate::surface::SurfaceFlow;
use serde::{Deserialize, Serialize};
use thiserror::Error;

/// CFL schedule: geometric ramp from `initial` to `max`, multiplied by
/// `backoff` after a failed update; below `min` the run stops.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct CflSettings {
    /// First CFL number.
    pub initial: f64,
    /// Largest CFL number.
    pub max: f64,
    /// Factor per iteration.
    pub growth: f64,
    /// Factor after a failed update (< 1).
    pub backoff: f64,
    /// Smallest CFL number before giving up.
    pub min: f64,
}

impl Default for CflSettings {
    fn default() -> Self {
        CflSettings {
            initial: 2.0,
            max: 200.0,
            growth: 1.15,
            backoff: 0.3,
            min: 0.05,
        }
    }
}

/// Solver settings.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct EulerSettings {
    /// Convective flux.
    pub flux: FluxScheme,
    /// Second-order reconstruction after the start-up.
    pub second_order: bool,
    /// Slope limiter.
    pub limiter: Limiter,
    /// Iterations at first order before switching to second order.
    pub first_order_iterations: usize,
    /// Or switch earlier once the residual dropped by this many orders.
    pub first_order_drop_orders: f64,
    /// Freeze the limiter once the residual dropped by this many orders
    /// (None: never), which removes limiter ringing from deep convergence.
    pub freeze_limiter_drop_orders: Option<f64>,
    /// Also freeze the limiter after this many second-order iterations
    /// (None: never). Limiter chatter can hold a run in a limit cycle short
    /// of the drop above; freezing removes that source of the cycle.
    /// (Left out of the serialized settings while unset, so sweep cache
    /// keys of runs that do not use it stay as they were.)
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub freeze_limiter_after_iterations: Option<usize>,
    /// Also freeze the limiter once the second-order residual drop has not
    /// improved by [`monitor::STALL_PROGRESS_ORDERS`] for this many
    /// iterations (None: never): a stall is the sign of the limiter limit
    /// cycle the iteration count above removes only at a fixed, late time.
    /// (Unset: not serialized, as above.)
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub freeze_limiter_on_stall_iterations: Option<usize>,
    /// Once a node's static temperature exceeds this multiple of the free
    /// stream's stagnation temperature, it and its edge neighbours are
    /// reconstructed at first order for the rest of the run (None: never).
    /// A steady adiabatic Euler flow keeps its total enthalpy, so no node
    /// of the converged solution is hotter than the stagnation temperature;
    /// a node far above it is a numerical near-vacuum pocket (seen in the
    /// base flow behind sharp trailing edges on medium meshes), which
    /// second-order reconstruction can feed until the run diverges.
    /// (Unset: not serialized, as above.)
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub first_order_above_stagnation_temperature: Option<f64>,
    /// Pseudo-time scheme.
    pub time: TimeIntegration,
    /// CFL schedule.
    pub cfl: CflSettings,
    /// Largest relative change of density and pressure per node and update.
    pub max_relative_change: f64,
    /// Convergence criteria.
    pub convergence: ConvergenceSettings,
    /// Reference quantities for the monitored coefficients and the forces.
    pub reference: ForceReference,
    /// Number of rayon threads (None: the global pool).
    pub threads: Option<usize>,
    /// Node numbering the mesh is given before the solve
    /// ([`crate::mesh::VolumeMesh::in_node_order`], applied by the callers
    /// that mesh: the sweep's chain and `solve`). Reverse Cuthill-McKee
    /// makes the edge loops faster and moves results at round-off only.
    /// (The mesher's order: not serialized, so cache keys stay as they
    /// were.)
    #[serde(default, skip_serializing_if = "NodeOrder::is_mesh")]
    pub node_order: NodeOrder,
    /// Steady body rotation for rate derivatives (None: the static body).
    /// (Unset: not serialized, so sweep cache keys of static cases stay
    /// as they were; set, the rates are part of every key.)
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rotation: Option<BodyRotation>,
}

impl Default for EulerSettings {
    fn default() -> Self {
        EulerSettings {
            flux: FluxScheme::default(),
            second_order: true,
            limiter: Limiter::default(),
            first_order_iterations: 100,
            first_order_drop_orders: 2.0,
            freeze_limiter_drop_orders: Some(3.0),
            freeze_limiter_after_iterations: None,
            freeze_limiter_on_stall_iterations: None,
            first_order_above_stagnation_temperature: None,
            time: TimeIntegration::default(),
            cfl: CflSettings::default(),
            max_relative_change: 0.2,
            convergence: ConvergenceSettings::default(),
            reference: ForceReference {
                area: 1.0,
                pitch_length: 1.0,
                lateral_length: 1.0,
                moment_point: [0.0; 3],
            },
            threads: None,
            node_order: NodeOrder::Mesh,
            rotation: None,
        }
    }
}

/// Converged flow, dimensional (SI), per mesh node.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct FlowSolution {
    /// Density, kg/m^3.
    pub density: Vec<f64>,
    /// Velocity, m/s, mesh frame.
    pub velocity: Vec<[f64; 3]>,
    /// Pressure, Pa.
    pub pressure: Vec<f64>,
    /// Local Mach number.
    pub mach: Vec<f64>,
    /// Wall solution for the boundary layer and the force integration.
    pub surface: SurfaceFlow,
    /// Pressure forces on the wall parts.
    pub forces: ForceBreakdown,
    /// Convergence history.
    pub history: ConvergenceHistory,
    /// Which criterion ended the run.
    pub converged_by: ConvergenceReason,
}

impl FlowSolution {
    /// The wall solution.
    pub fn surface_flow(&self) -> &SurfaceFlow {
        &self.surface
    }
}

/// Why a solve failed.
#[derive(Debug, Error)]
pub enum EulerError {
    /// The mesh cannot be used.
    #[error("invalid mesh: {0}")]
    Mesh(#[from] DualMeshError),
    /// A setting is out of range.
    #[error("setting {field} = {value} is invalid: {reason}")]
    InvalidSetting {
        /// Setting name.
        field: &'static str,
        /// Its value.
        value: f64,
        /// What is required.
        reason: &'static str,
    },
    /// The free stream is invalid.
    #[error("free stream {field} = {value} is invalid: {reason}")]
    InvalidFreestream {
        /// Field name.
        field: &'static str,
        /// Its value.
        value: f64,
        /// What is required.
        reason: &'static str,
    },
    /// The rayon pool could not be built.
    #[error("thread pool: {0}")]
    ThreadPool(String),
    /// The solution kept diverging although the CFL was backed off.
    #[error("diverged at iteration {iteration}: {reason} (CFL backed off to {cfl}); history kept")]
    Diverged {
        /// Iteration of the last failure.
        iteration: usize,
        /// What went wrong (NaN, negative density or pressure).
        reason: String,
        /// CFL at the last attempt.
        cfl: f64,
        /// History up to the failure.
        history: Box<ConvergenceHistory>,
    },
    /// The iteration limit was reached; the last state is kept.
    #[error("not converged after {iterations} iterations (residual drop {drop_orders:.2} orders)")]
    NotConverged {
        /// Iterations run.
        iterations: usize,
        /// Residual drop reached.
        drop_orders: f64,
        /// The unconverged solution with its history.
        solution: Box<FlowSolution>,
    },
    /// The state ran away without a non-finite value or a negative density
    /// or pressure: a node grew hotter than [`RUNAWAY_TEMPERATURE_RATIO`]
    /// times the free-stream stagnation temperature, which no steady
    /// adiabatic flow (nor a transient that recovers) comes near. The run
    /// stops there instead of at its iteration limit; the state is kept.
    #[error("ran away at iteration {iteration}: node {node} reached {temperature_ratio:.3e} times the stagnation temperature (residual drop {drop_orders:.2} orders); stopped early, last state kept")]
    RanAway {
        /// Iteration of the stop.
        iteration: usize,
        /// The hottest node.
        node: usize,
        /// Its temperature over the stagnation temperature.
        temperature_ratio: f64,
        /// Residual drop reached.
        drop_orders: f64,
        /// The unconverged solution with its history.
        solution: Box<FlowSolution>,
    },
    /// Force integration failed.
    #[error("force integration: {0}")]
    Forces(#[from] crate::forces::ForceError),
}

/// Temperature, as a multiple of the free-stream stagnation temperature,
/// above which a node counts as a runaway ([`EulerError::RanAway`]). Runs
/// that converge can hold isolated pockets far above T_0: the flat-based
/// cone at Mach 3.3 / 17 deg converges (coarse, plain Roe) with one wake
/// node at 3 952 T_0 after passing 1 114 T_0 at iteration 144, so the bound
/// sits three orders above that; the Basic Finner base at alpha 0 under
/// plain Roe grows without bound (10^10 T_0 by iteration 2 000).
pub const RUNAWAY_TEMPERATURE_RATIO: f64 = 1e6;

impl EulerError {
    /// The kept state of a run that ended without meeting a criterion (the
    /// iteration limit or a runaway), with a one-line reason; any other
    /// error is handed back.
    pub fn into_unconverged(self) -> Result<(FlowSolution, String), EulerError> {
        let reason = format!("euler: {self}");
        match self {
            EulerError::NotConverged { solution, .. } | EulerError::RanAway { solution, .. } => {
                Ok((*solution, reason))
            }
            other => Err(other),
        }
    }
}

/// A 10 deg cone quarter sector of 6 x 4 x 4 nodes, for unit tests.
#[cfg(test)]
fn small_cone_sector() -> crate::mesh::VolumeMesh {
    crate::mesh::structured::ConeSector {
        half_angle: 10f64.to_radians(),
        outer_angle: 35f64.to_radians(),
        length: 1.0,
        n_radial: 6,
        n_polar: 4,
        n_azimuth: 4,
    }
    .mesh()
    .unwrap()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A rotation of exactly zero rate runs the static solver: the solution
    /// is bit-identical to a run without rotation. Reference: the
    /// requirement that static results do not change (issue #22).
    #[test]
    fn zero_rotation_is_bit_identical_to_the_static_solver() {
        let mesh = small_cone_sector();
        let freestream = Freestream {
            mach: 2.0,
            alpha: 0.0,
            beta: 0.0,
            pressure: 1e4,
            temperature: 250.0,
            gas: crate::surface::GasModel::default(),
        };
        let mut settings = EulerSettings::default();
        settings.convergence.max_iterations = 60;
        let run = |settings: &EulerSettings| match solve(&mesh, &freestream, settings, &mut |_| {})
        {
            Ok(s) => s,
            Err(EulerError::NotConverged { solution, .. }) => *solution,
            Err(e) => panic!("{e}"),
        };
        let reference = run(&settings);
        let zero = run(&EulerSettings {
            rotation: Some(BodyRotation {
                rate: [0.0; 3],
                centre: [0.5, 0.0, 0.0],
            }),
            ..settings
        });
        assert_eq!(reference.pressure, zero.pressure);
        assert_eq!(reference.velocity, zero.velocity);
        assert_eq!(reference.mach, zero.mach);
        assert_eq!(
            reference.forces.total.coefficients,
            zero.forces.total.coefficients
        );
    }

    /// A rotation that moves a symmetry plane is refused: a pitch rate q
    /// about the tip moves the cone sector's plane z = 0 at the normal
    /// speed q x. Reference: the mirror condition holds only on a plane at
    /// rest.
    #[test]
    fn rotation_moving_a_symmetry_plane_is_refused() {
        let mesh = small_cone_sector();
        let freestream = Freestream {
            mach: 2.0,
            alpha: 0.0,
            beta: 0.0,
            pressure: 1e4,
            temperature: 250.0,
            gas: crate::surface::GasModel::default(),
        };
        let settings = EulerSettings {
            rotation: Some(BodyRotation {
                rate: [0.0, 1.0, 0.0],
                centre: [0.0; 3],
            }),
            ..EulerSettings::default()
        };
        let error = solve(&mesh, &freestream, &settings, &mut |_| {}).unwrap_err();
        assert!(
            matches!(
                error,
                EulerError::InvalidSetting {
                    field: "rotation",
                    ..
                }
            ),
            "{error}"
        );
    }

    /// Sweep cache keys hash the serialized settings: an option added later
    /// must not appear there while unset, or every cached case of an earlier
    /// run would be recomputed. Set, it must appear (and change the key).
    #[test]
    fn unset_optional_settings_are_not_serialized() {
        let default = serde_json::to_string(&EulerSettings::default()).unwrap();
        for option in [
            "freeze_limiter_after_iterations",
            "first_order_above_stagnation_temperature",
            "rotation",
        ] {
            assert!(!default.contains(option), "{default}");
        }
        let set = EulerSettings {
            freeze_limiter_after_iterations: Some(200),
            ..EulerSettings::default()
        };
        let text = serde_json::to_string(&set).unwrap();
        assert!(
            text.contains("\"freeze_limiter_after_iterations\":200"),
            "{text}"
        );
    }
}
