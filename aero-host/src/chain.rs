//! The thesis's flow chain for one sweep case: parametric geometry with the
//! case's deflections, gmsh volume mesh, Euler solution, boundary layer per
//! altitude, and pressure plus friction coefficients (thesis chapter 5).
//!
//! One Euler solution serves every altitude of a case: the inviscid
//! solution in coefficient form depends only on Mach, attitude, geometry
//! and gamma, so the wall state is rescaled to each altitude's free stream
//! (pressure and density by the pressure ratio, velocity by the
//! speed-of-sound ratio) before the boundary layer runs there.
//!
//! Half models: the integrated loads cover y >= 0, so C_D, C_L, C_m are
//! doubled and C_S, C_l, C_n are zero by symmetry.

use crate::boundary_layer::{friction_loads, solve_boundary_layer, BoundaryLayerSettings};
use crate::euler::{self, EulerSettings, Freestream};
use crate::forces::{coefficients, AeroCoefficients, ForceReference};
use crate::geometry::{Deflections, GeometrySpec, Symmetry as GeometrySymmetry};
use crate::mesh::gmsh::Domain;
use crate::mesh::job::generate_volume_mesh_in;
use crate::plan::{CaseSpec, Plan, Symmetry};
use crate::production::verdict::ConvergenceVerdict;
use crate::surface::{GasModel, SurfaceFlow};
use crate::sweep::{AltitudeResult, CaseResult, CaseRunner, CaseStats, CoefficientRecord};
use serde::de::DeserializeOwned;
use serde::Serialize;
use stab_core::atmosphere::us76;
use std::path::Path;

/// Code version entering every cache key.
/// Chain 2: no result accepted at the iteration limit on its coefficient
/// spread; three-attempt retry policy ([`attempt_settings`]).
/// Chain 3: the stagnation point's critical point is also searched in the
/// elements within epsilon of the highest-pressure node (full models: no
/// boundary-layer backtraces at the step limit any more, issue #16).
/// Chain 4: when the highest-pressure node has no stagnation point, the
/// lower pressure peaks within 10 % of it are searched too (full models in
/// sideslip, whose peak can be a swept fin leading edge, issue #16).
pub const CHAIN_VERSION: &str = concat!("aero-host ", env!("CARGO_PKG_VERSION"), " chain 4");

/// Overlays `overrides` on the serialised `defaults` and deserialises;
/// unknown keys are errors naming `section.key`.
pub fn overlay_settings<T: Serialize + DeserializeOwned>(
    defaults: &T,
    overrides: &toml::Table,
    section: &str,
) -> Result<T, String> {
    let mut base = toml::Table::try_from(defaults).map_err(|e| format!("{section}: {e}"))?;
    merge_table(&mut base, overrides, section)?;
    toml::Value::Table(base)
        .try_into()
        .map_err(|e| format!("{section}: {e}"))
}

fn merge_table(base: &mut toml::Table, overrides: &toml::Table, path: &str) -> Result<(), String> {
    for (key, value) in overrides {
        let field = format!("{path}.{key}");
        match (base.get_mut(key), value) {
            (Some(toml::Value::Table(inner)), toml::Value::Table(over)) => {
                merge_table(inner, over, &field)?
            }
            (Some(slot), _) => *slot = value.clone(),
            // Optional fields serialise as absent; accept them when the target type does.
            (None, _) => {
                base.insert(key.clone(), value.clone());
            }
        }
    }
    Ok(())
}

/// Cache-key text of the user surface (STL or MSH) a geometry file points
/// to: its SHA-256, so editing the surface invalidates the cached cases
/// (the geometry file's own text does not change). Empty for other bodies,
/// which keeps the keys of existing cases.
fn user_surface_key(spec: &GeometrySpec) -> Result<String, String> {
    use sha2::{Digest, Sha256};
    let crate::geometry::GeometryKind::Body(crate::geometry::BodySpec::User { path }) = &spec.kind
    else {
        return Ok(String::new());
    };
    let bytes = crate::input_file::read_bounded(path, crate::input_file::MAX_BINARY_INPUT_BYTES)
        .map_err(|e| format!("vehicle.geometry: {}: {e}", path.display()))?;
    let digest: [u8; 32] = Sha256::digest(&bytes).into();
    let hex: String = digest.iter().map(|b| format!("{b:02x}")).collect();
    Ok(format!("\nuser surface sha256 {hex}"))
}

/// The chain with the plan's settings resolved.
#[derive(Debug, Clone)]
pub struct ChainRunner {
    geometry_half: GeometrySpec,
    geometry_full: GeometrySpec,
    level: crate::mesh::job::MeshLevel,
    euler: EulerSettings,
    boundary_layer: BoundaryLayerSettings,
    reference: ForceReference,
    /// Text identifying the geometry input in cache keys.
    geometry_key: String,
}

impl ChainRunner {
    /// Resolves geometry and settings of a plan; errors name the field.
    pub fn from_plan(plan: &Plan) -> Result<Self, String> {
        let (half, full, geometry_key) = if plan.vehicle.geometry == "builtin:horus-2b" {
            (
                GeometrySpec::default_horus(GeometrySymmetry::Half),
                GeometrySpec::default_horus(GeometrySymmetry::Full),
                "builtin:horus-2b".to_string(),
            )
        } else {
            let path = plan.base_dir.join(&plan.vehicle.geometry);
            let text = crate::input_file::read_text(&path)
                .map_err(|e| format!("vehicle.geometry {}: {e}", path.display()))?;
            let load =
                |s| GeometrySpec::from_file(&path, s).map_err(|e| format!("vehicle.geometry: {e}"));
            let half = load(GeometrySymmetry::Half)?;
            let key = text + &user_surface_key(&half)?;
            (half, load(GeometrySymmetry::Full)?, key)
        };
        let reference = ForceReference {
            area: plan.reference.s_ref,
            pitch_length: plan.reference.c_ref,
            lateral_length: plan.reference.b_ref,
            moment_point: plan.reference.moment_reference,
        };
        let mut euler = overlay_settings(&EulerSettings::default(), &plan.solver, "solver")?;
        euler.reference = reference;
        let boundary_layer = overlay_settings(
            &BoundaryLayerSettings::default(),
            &plan.boundary_layer,
            "boundary_layer",
        )?;
        Ok(Self {
            geometry_half: half,
            geometry_full: full,
            level: plan.mesh.level,
            euler,
            boundary_layer,
            reference,
            geometry_key,
        })
    }

    /// The plan's Euler settings with a rate case's body rotation about
    /// the moment reference point.
    fn case_settings(&self, case: &CaseSpec, freestream: &Freestream) -> EulerSettings {
        let rotation = case.rate.map(|rate| {
            crate::production::rates::rotation_for(rate.axis, rate.hat, freestream, &self.euler)
        });
        EulerSettings {
            rotation,
            ..self.euler
        }
    }

    fn deflections(case: &CaseSpec) -> Deflections {
        case.deflections_deg
            .iter()
            .fold(Deflections::none(), |d, (part, deg)| d.with_deg(part, *deg))
    }
}

fn record(c: &AeroCoefficients, symmetry: Symmetry) -> CoefficientRecord {
    match symmetry {
        Symmetry::Full => CoefficientRecord {
            drag: c.c_d,
            lift: c.c_l,
            side: c.c_s,
            roll: c.c_roll,
            pitch: c.c_m,
            yaw: c.c_n,
        },
        Symmetry::Half => CoefficientRecord {
            drag: 2.0 * c.c_d,
            lift: 2.0 * c.c_l,
            side: 0.0,
            roll: 0.0,
            pitch: 2.0 * c.c_m,
            yaw: 0.0,
        },
    }
}

/// The wall solution rescaled to another free-stream pressure and temperature.
fn rescale(flow: &SurfaceFlow, pressure: f64, temperature: f64) -> SurfaceFlow {
    let f = flow.freestream;
    let pressure_ratio = pressure / f.pressure;
    let speed_ratio = (temperature / f.temperature).sqrt();
    let density_ratio = pressure_ratio / (temperature / f.temperature);
    let mut out = flow.clone();
    out.pressure.iter_mut().for_each(|p| *p *= pressure_ratio);
    out.density.iter_mut().for_each(|r| *r *= density_ratio);
    out.velocity
        .iter_mut()
        .for_each(|v| v.iter_mut().for_each(|c| *c *= speed_ratio));
    out.freestream.pressure = pressure;
    out.freestream.temperature = temperature;
    out.freestream.density = f.density * density_ratio;
    out.freestream.velocity = f.velocity.map(|c| c * speed_ratio);
    out
}

/// An Euler solution under the retry policy, with the verdict of its
/// accepted (or last) run and the attempts it took.
#[derive(Debug)]
pub struct RetriedSolution {
    /// The accepted attempt's solution, or the last one's if none met a
    /// criterion; its history's events begin with one `retry:` note per
    /// rejected attempt.
    pub solution: euler::FlowSolution,
    /// How that run ended, under its attempt's settings.
    pub run: euler::RunVerdict,
    /// Attempts run (1: the given settings sufficed).
    pub attempts: usize,
}

impl RetriedSolution {
    /// The case verdict a sweep stores.
    pub fn verdict(&self) -> ConvergenceVerdict {
        ConvergenceVerdict::from_run(
            &self.run,
            self.attempts,
            self.solution.history.held_first_order_nodes,
        )
    }
}

/// Euler solve under the retry policy ([`attempt_settings`]): `settings`
/// first, then up to [`ATTEMPTS`] - 1 stronger ones for a run that ends at
/// its iteration limit (or runs away) without meeting a criterion. The
/// history of each rejected attempt is kept in `work_dir` as
/// `history-attempt-N.csv`, so a case can be diagnosed. When the last
/// attempt also fails to converge, its solution is returned with a
/// not-converged verdict: a sweep stores the case (a resumed sweep does not
/// redo it) but never lets it into a table as a valid node. Shared by the
/// sweep's cases and `aero-host solve --retry`.
pub fn solve_with_retry_policy(
    settings: &EulerSettings,
    mesh: &crate::mesh::VolumeMesh,
    freestream: &Freestream,
    work_dir: &Path,
    on_iteration: &mut dyn FnMut(&euler::IterationReport),
) -> Result<RetriedSolution, String> {
    let mut rejected: Vec<String> = Vec::new();
    for attempt in 1..=ATTEMPTS {
        let this_attempt = attempt_settings(settings, attempt);
        let (mut solution, reason) =
            match euler::solve(mesh, freestream, &this_attempt, on_iteration) {
                Ok(solution) => {
                    let reason = solution.converged_by;
                    (solution, Some(reason))
                }
                Err(e) => {
                    let (solution, stop) = unconverged_stop(e, attempt)?;
                    let spread =
                        euler::RunVerdict::of(&solution.history, &this_attempt.convergence, None)
                            .coefficient_spread;
                    rejected.push(rejected_attempt(
                        &solution.history,
                        work_dir,
                        attempt,
                        &stop,
                        spread,
                    ));
                    if attempt < ATTEMPTS {
                        continue;
                    }
                    (solution, None)
                }
            };
        for (k, note) in rejected.iter().enumerate() {
            solution.history.events.insert(k, format!("retry: {note}"));
        }
        let run = euler::RunVerdict::of(&solution.history, &this_attempt.convergence, reason);
        return Ok(RetriedSolution {
            solution,
            run,
            attempts: attempt,
        });
    }
    Err("euler: retry policy ran no attempt".to_string())
}

/// The kept state of an attempt that ended without meeting a criterion,
/// with what stopped it (iteration limit or runaway) for the retry note;
/// any other failure ends the case.
fn unconverged_stop(
    error: euler::EulerError,
    attempt: usize,
) -> Result<(euler::FlowSolution, String), String> {
    match error {
        euler::EulerError::NotConverged {
            iterations,
            drop_orders,
            solution,
        } => Ok((
            *solution,
            format!("not converged after {iterations} iterations (attempt {attempt}, residual drop {drop_orders:.2} orders"),
        )),
        euler::EulerError::RanAway {
            iteration,
            node,
            temperature_ratio,
            drop_orders,
            solution,
        } => Ok((
            *solution,
            format!("ran away at iteration {iteration} (attempt {attempt}, node {node} at {temperature_ratio:.1e} times the stagnation temperature, residual drop {drop_orders:.2} orders"),
        )),
        other => Err(format!("euler: {other}")),
    }
}

/// Keeps the history of rejected attempt number `attempt` in `work_dir` and
/// says why it was rejected (`stop`: what ended it, from
/// [`unconverged_stop`]; `spread`: of the six coefficients).
fn rejected_attempt(
    history: &euler::ConvergenceHistory,
    work_dir: &Path,
    attempt: usize,
    stop: &str,
    spread: f64,
) -> String {
    let path = work_dir.join(format!("history-attempt-{attempt}.csv"));
    let kept = match euler::output::write_history_csv(history, &path) {
        Ok(()) => format!("history in {}", path.display()),
        Err(e) => format!("history not written: {e}"),
    };
    format!(
        "euler: {stop}, spread of the six coefficients {spread:.1e} over the coefficient window; {kept})"
    )
}

/// Attempts of the retry policy ([`attempt_settings`]).
pub const ATTEMPTS: usize = 3;

/// The settings of attempt `attempt` (from 1) of the retry policy:
/// 1. the plan's settings;
/// 2. twice the iterations, half the maximum CFL, and nodes hotter than
///    [`RETRY_TEMPERATURE_BOUND`] times the stagnation temperature held at
///    first order (a bound the plan set is kept);
/// 3. as 2, with the limiter frozen after the plan's iteration limit, which
///    removes limiter chatter, the usual cause of a residual limit cycle.
///
/// Settings that converge at attempt 1 keep their cache keys.
pub fn attempt_settings(plan: &EulerSettings, attempt: usize) -> EulerSettings {
    let mut settings = *plan;
    if attempt >= 2 {
        settings.convergence.max_iterations *= 2;
        settings.cfl.max *= 0.5;
        settings
            .first_order_above_stagnation_temperature
            .get_or_insert(RETRY_TEMPERATURE_BOUND);
    }
    if attempt >= 3 {
        settings
            .freeze_limiter_after_iterations
            .get_or_insert(plan.convergence.max_iterations);
    }
    settings
}

/// Temperature bound of the retry, as a multiple of the free stream's
/// stagnation temperature (see
/// [`EulerSettings::first_order_above_stagnation_temperature`]). Measured on
/// the medium-mesh Mach 1.95, alpha 5 deg case, whose plan settings end in
/// a limit cycle and, at half the CFL, in a runaway from a near-vacuum
/// pocket behind the winglet base (nodes at 10^6 K): with this bound it
/// converges in 196 iterations.
pub const RETRY_TEMPERATURE_BOUND: f64 = 1.5;

/// Largest wall-area share whose friction may be non-finite before the case
/// fails (such triangles are left out of the friction integral).
pub const MAX_NONFINITE_FRICTION_AREA: f64 = 0.01;

/// Returns the number of triangles the boundary layer left out of the
/// friction integral (a node without a boundary layer, see
/// `boundary_layer::NodeStatus`); fails when they cover more than
/// [`MAX_NONFINITE_FRICTION_AREA`] of the wall.
fn drop_nonfinite_friction(
    layer: &crate::boundary_layer::BoundaryLayerSolution,
) -> Result<usize, String> {
    let flagged = &layer.flagged;
    if flagged.share > MAX_NONFINITE_FRICTION_AREA {
        return Err(format!(
            "boundary layer: friction non-finite on {} triangles ({:.1} % of the wall)",
            flagged.triangles,
            100.0 * flagged.share
        ));
    }
    Ok(flagged.triangles)
}

impl CaseRunner for ChainRunner {
    fn key_material(&self, case: &CaseSpec) -> String {
        let settings = serde_json::json!({
            "version": CHAIN_VERSION,
            "geometry": self.geometry_key,
            "level": self.level,
            "euler": self.euler,
            "boundary_layer": self.boundary_layer,
            "case": case,
        });
        settings.to_string()
    }

    /// gmsh must run (installed first when the machine allows).
    fn ready(&self) -> Result<(), String> {
        crate::interfaces::system_needs::ensure_gmsh().map_err(|e| e.to_string())
    }

    /// A stored result that did not converge is recomputed unless the
    /// whole retry policy ran on it (entries from before the policy had
    /// [`ATTEMPTS`] attempts).
    fn reusable(&self, result: &CaseResult) -> bool {
        let verdict = result.stats.verdict();
        verdict.converged() || verdict.attempts >= ATTEMPTS
    }

    fn run(
        &self,
        case: &CaseSpec,
        work_dir: &Path,
        progress: &(dyn Fn(f64, &str) + Sync),
    ) -> Result<CaseResult, String> {
        let spec = match case.symmetry {
            Symmetry::Half => &self.geometry_half,
            Symmetry::Full => &self.geometry_full,
        };
        let domain = if case.mach > 1.0 {
            Domain::Supersonic { mach: case.mach }
        } else {
            Domain::Subsonic
        };
        progress(0.0, "meshing");
        let mesh = generate_volume_mesh_in(spec, &Self::deflections(case), self.level, domain)
            .map_err(|e| format!("mesh: {e}"))?
            .in_node_order(self.euler.node_order);
        let nominal = *case.altitudes.first().ok_or("case without altitude")?;
        let atmosphere = us76(nominal).map_err(|e| format!("altitude: {e}"))?;
        let freestream = Freestream {
            mach: case.mach,
            alpha: case.alpha_deg.to_radians(),
            beta: case.beta_deg.to_radians(),
            pressure: atmosphere.pressure,
            temperature: atmosphere.temperature,
            gas: GasModel::default(),
        };
        let max_iterations = self.euler.convergence.max_iterations.max(1) as f64;
        let mut on_iteration = |r: &euler::IterationReport| {
            if r.iteration.is_multiple_of(10) {
                progress(
                    0.1 + 0.7 * (r.iteration as f64 / max_iterations).min(1.0),
                    &format!(
                        "Euler it {} drop {:.2} CL {:.4}",
                        r.iteration, r.residual_drop_orders, r.coefficients.c_l
                    ),
                );
            }
        };
        let settings = self.case_settings(case, &freestream);
        let retried =
            solve_with_retry_policy(&settings, &mesh, &freestream, work_dir, &mut on_iteration)?;
        let verdict = retried.verdict();
        let solution = retried.solution;
        let _ = euler::output::write_history_csv(&solution.history, &work_dir.join("history.csv"));
        let pressure = record(&solution.forces.total.coefficients, case.symmetry);
        let parts = solution
            .forces
            .parts
            .iter()
            .map(|p| (p.name.clone(), record(&p.coefficients, case.symmetry)))
            .collect();
        let mut altitudes = Vec::new();
        let mut nonfinite_nominal = 0;
        let mut step_limit_share = 0.0;
        for (k, &altitude) in case.altitudes.iter().enumerate() {
            progress(
                0.8 + 0.2 * k as f64 / case.altitudes.len() as f64,
                &format!("boundary layer at {altitude} m"),
            );
            let air = us76(altitude).map_err(|e| format!("altitude: {e}"))?;
            let flow = rescale(solution.surface_flow(), air.pressure, air.temperature);
            let layer = solve_boundary_layer(&flow, &self.boundary_layer)
                .map_err(|e| format!("boundary layer at {altitude} m: {e}"))?;
            let nonfinite = drop_nonfinite_friction(&layer)?;
            if k == 0 {
                nonfinite_nominal = nonfinite;
                step_limit_share = layer.flagged.step_limit_share;
            }
            let loads = friction_loads(&flow, &layer, self.reference.moment_point);
            let v = flow.freestream.velocity;
            let q = 0.5 * flow.freestream.density * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
            let friction = record(
                &coefficients(
                    loads.total.force,
                    loads.total.moment,
                    &self.reference,
                    q,
                    freestream.alpha,
                    freestream.beta,
                ),
                case.symmetry,
            );
            let total = CoefficientRecord::from_array(std::array::from_fn(|i| {
                pressure.to_array()[i] + friction.to_array()[i]
            }));
            altitudes.push(AltitudeResult {
                altitude,
                total,
                pressure,
                friction,
            });
        }
        Ok(CaseResult {
            altitudes,
            parts,
            stats: CaseStats {
                mesh_nodes: mesh.nodes.len(),
                mesh_cells: mesh.tetrahedra.len(),
                iterations: solution.history.reports.len(),
                residual_drop: solution
                    .history
                    .reports
                    .last()
                    .map(|r| r.residual_drop_orders)
                    .unwrap_or(0.0),
                wall_seconds: 0.0,
                friction_nonfinite_triangles: nonfinite_nominal,
                friction_step_limit_share: Some(step_limit_share),
                unconverged_coefficient_spread: None,
                convergence: Some(verdict),
                flow_bounds: solution
                    .physical_bounds(&mesh)
                    .ok()
                    .and_then(|report| serde_json::to_value(report).ok()),
                solver_events: solution.history.events.clone(),
            },
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Reference: the retry policy documented on `attempt_settings`.
    #[test]
    fn attempts_strengthen_step_by_step() {
        let plan = EulerSettings::default();
        assert_eq!(attempt_settings(&plan, 1), plan);
        let retry = attempt_settings(&plan, 2);
        assert_eq!(
            retry.convergence.max_iterations,
            2 * plan.convergence.max_iterations
        );
        assert_eq!(retry.cfl.max, 0.5 * plan.cfl.max);
        assert_eq!(
            retry.first_order_above_stagnation_temperature,
            Some(RETRY_TEMPERATURE_BOUND)
        );
        assert_eq!(retry.freeze_limiter_after_iterations, None);
        let last = attempt_settings(&plan, 3);
        assert_eq!(
            last.freeze_limiter_after_iterations,
            Some(plan.convergence.max_iterations)
        );
        assert_eq!(
            last.convergence.max_iterations,
            retry.convergence.max_iterations
        );
        let planned = EulerSettings {
            first_order_above_stagnation_temperature: Some(3.0),
            ..plan
        };
        assert_eq!(
            attempt_settings(&planned, 2).first_order_above_stagnation_temperature,
            Some(3.0)
        );
    }
}
