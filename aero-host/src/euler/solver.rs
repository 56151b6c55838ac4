//! The pseudo-time loop: residual, monitor, update, divergence handling.

// Fixed-size component loops over [f64; 3] and [f64; 5] read clearer with
// indices than with zipped iterators.
#![allow(clippy::needless_range_loop)]

use super::dual::{cross, sub, DualMesh};
use super::gas::{Conserved, Freestream, Gas, Primitive};
use super::monitor::{ConvergenceHistory, IterationReport, Monitor, StallWatch};
use super::residual::{Accuracy, Discretisation};
use super::rotation::FaceMotion;
use super::time::{
    implicit_update, lu_sgs_update, positivity_relaxation, ImplicitSystem, ImplicitWork,
    TimeIntegration, RK_STAGES,
};
use super::{EulerError, EulerSettings, FlowSolution};
use crate::forces::{coefficients, integrate_pressure, AeroCoefficients};
use crate::mesh::{BoundaryKind, VolumeMesh};
use crate::surface::SurfaceFlow;
use rayon::prelude::*;
use std::time::Instant;

/// Chunk size of deterministic reductions: partial sums over fixed chunks,
/// combined in order, do not depend on the thread count.
const REDUCTION_CHUNK: usize = 4096;

/// Solves the steady Euler equations on `mesh`.
///
/// `progress` is called once per iteration. Returns the converged solution,
/// or an error that keeps the history (divergence) or the unconverged
/// solution (iteration limit).
pub fn solve(
    mesh: &VolumeMesh,
    freestream: &Freestream,
    settings: &EulerSettings,
    progress: &mut dyn FnMut(&IterationReport),
) -> Result<FlowSolution, EulerError> {
    solve_observed(mesh, freestream, settings, &mut |report, _| {
        progress(report)
    })
}

/// The flow state of one iteration (the state whose residual the report
/// describes), for observers that monitor more than the report, such as a
/// mean wall pressure over part of the wall.
pub struct IterationState<'a> {
    primitive: &'a [Primitive],
    pressure_scale: f64,
}

impl IterationState<'_> {
    /// Static pressure at mesh node `node`, Pa.
    pub fn pressure(&self, node: usize) -> f64 {
        self.primitive[node][4] * self.pressure_scale
    }
}

/// As [`solve`], with an observer that also sees the flow state once per
/// iteration.
pub fn solve_observed(
    mesh: &VolumeMesh,
    freestream: &Freestream,
    settings: &EulerSettings,
    observer: &mut dyn FnMut(&IterationReport, &IterationState),
) -> Result<FlowSolution, EulerError> {
    validate_inputs(freestream, settings)?;
    let pool = match settings.threads {
        Some(threads) => Some(
            rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .map_err(|e| EulerError::ThreadPool(e.to_string()))?,
        ),
        None => None,
    };
    let threads = Threads { pool };
    run(mesh, freestream, settings, observer, &threads)
}

/// Runs parallel work in the requested pool. The progress callback stays on
/// the caller's thread, so it need not be `Send`.
struct Threads {
    pool: Option<rayon::ThreadPool>,
}

impl Threads {
    fn install<R: Send>(&self, work: impl FnOnce() -> R + Send) -> R {
        match &self.pool {
            Some(pool) => pool.install(work),
            None => work(),
        }
    }
}

fn positive(field: &'static str, value: f64) -> Result<(), EulerError> {
    if value > 0.0 && value.is_finite() {
        Ok(())
    } else {
        Err(EulerError::InvalidSetting {
            field,
            value,
            reason: "must be positive and finite",
        })
    }
}

/// Checks the free stream and the settings before a solve (callers use it
/// to reject a case before meshing).
pub fn validate_inputs(
    freestream: &Freestream,
    settings: &EulerSettings,
) -> Result<(), EulerError> {
    for (field, value) in [
        ("mach", freestream.mach),
        ("pressure", freestream.pressure),
        ("temperature", freestream.temperature),
        ("gas_constant", freestream.gas.gas_constant),
    ] {
        if !(value > 0.0 && value.is_finite()) {
            return Err(EulerError::InvalidFreestream {
                field,
                value,
                reason: "must be positive and finite",
            });
        }
    }
    if !(freestream.gas.gamma > 1.0 && freestream.gas.gamma.is_finite()) {
        return Err(EulerError::InvalidFreestream {
            field: "gamma",
            value: freestream.gas.gamma,
            reason: "must exceed 1",
        });
    }
    for (field, value) in [("alpha", freestream.alpha), ("beta", freestream.beta)] {
        if value.is_nan() || value.abs() >= std::f64::consts::FRAC_PI_2 {
            return Err(EulerError::InvalidFreestream {
                field,
                value,
                reason: "must lie within +-90 deg",
            });
        }
    }
    validate_settings(settings)
}

/// Checks the solver settings alone, so callers can reject a bad case file
/// before any meshing starts.
pub fn validate_settings(settings: &EulerSettings) -> Result<(), EulerError> {
    let c = &settings.cfl;
    positive("cfl.initial", c.initial)?;
    positive("cfl.max", c.max)?;
    positive("cfl.growth", c.growth)?;
    positive("cfl.min", c.min)?;
    if !(c.backoff > 0.0 && c.backoff < 1.0) {
        return Err(EulerError::InvalidSetting {
            field: "cfl.backoff",
            value: c.backoff,
            reason: "must lie in (0, 1)",
        });
    }
    positive("max_relative_change", settings.max_relative_change)?;
    if let Some(ratio) = settings.first_order_above_stagnation_temperature {
        if !(ratio > 1.0 && ratio.is_finite()) {
            return Err(EulerError::InvalidSetting {
                field: "first_order_above_stagnation_temperature",
                value: ratio,
                reason: "must be > 1 (a multiple of the stagnation temperature)",
            });
        }
    }
    if let Some(dissipation_factor) = settings.time.dissipation_factor() {
        if !(dissipation_factor >= 1.0 && dissipation_factor.is_finite()) {
            return Err(EulerError::InvalidSetting {
                field: "time.dissipation_factor",
                value: dissipation_factor,
                reason: "must be >= 1",
            });
        }
    }
    if settings.convergence.max_iterations == 0 {
        return Err(EulerError::InvalidSetting {
            field: "convergence.max_iterations",
            value: 0.0,
            reason: "must be at least 1",
        });
    }
    if let Some(tol) = settings.convergence.coefficient_tolerance {
        positive("convergence.coefficient_tolerance", tol)?;
    }
    // A non-positive drop is met by the first residual, so the run would
    // "converge" at min_iterations on an unconverged flow.
    if let Some(drop) = settings.convergence.residual_drop_orders {
        positive("convergence.residual_drop_orders", drop)?;
    }
    if let Some(rotation) = &settings.rotation {
        const RATE: [&str; 3] = ["rotation.rate[0]", "rotation.rate[1]", "rotation.rate[2]"];
        const CENTRE: [&str; 3] = [
            "rotation.centre[0]",
            "rotation.centre[1]",
            "rotation.centre[2]",
        ];
        for (names, values) in [(RATE, rotation.rate), (CENTRE, rotation.centre)] {
            if let Some(k) = values.iter().position(|v| !v.is_finite()) {
                return Err(EulerError::InvalidSetting {
                    field: names[k],
                    value: values[k],
                    reason: "must be finite",
                });
            }
        }
    }
    for (k, value) in settings.reference.moment_point.iter().enumerate() {
        if !value.is_finite() {
            return Err(EulerError::InvalidSetting {
                field: ["moment_point[0]", "moment_point[1]", "moment_point[2]"][k],
                value: *value,
                reason: "must be finite",
            });
        }
    }
    Ok(())
}

/// RMS of residual / volume per equation, reduced deterministically.
fn residual_rms(residual: &[[f64; 5]], volume: &[f64]) -> [f64; 5] {
    let partial: Vec<[f64; 5]> = residual
        .par_chunks(REDUCTION_CHUNK)
        .zip(volume.par_chunks(REDUCTION_CHUNK))
        .map(|(r, v)| {
            let mut s = [0.0; 5];
            for (ri, vi) in r.iter().zip(v) {
                for k in 0..5 {
                    let x = ri[k] / vi;
                    s[k] += x * x;
                }
            }
            s
        })
        .collect();
    let mut total = [0.0; 5];
    for p in partial {
        for k in 0..5 {
            total[k] += p[k];
        }
    }
    total.map(|t| (t / residual.len() as f64).sqrt())
}

/// Node with the largest |density residual| / volume (first on ties, so the
/// answer does not depend on the thread count).
fn worst_node(residual: &[[f64; 5]], volume: &[f64]) -> usize {
    let mut best = (0usize, -1.0f64);
    for (i, (r, v)) in residual.iter().zip(volume).enumerate() {
        let x = (r[0] / v).abs();
        if x > best.1 {
            best = (i, x);
        }
    }
    best.0
}

/// Wall loads from the dual boundary faces (monitor only; the final forces
/// use `forces::integrate_pressure` on the surface triangles).
fn monitored_coefficients(
    dual: &DualMesh,
    prim: &[Primitive],
    freestream: &Freestream,
    settings: &EulerSettings,
) -> AeroCoefficients {
    let p_inf = 1.0 / freestream.gas.gamma;
    let mut force = [0.0; 3];
    let mut moment = [0.0; 3];
    for b in dual
        .boundary
        .iter()
        .filter(|b| b.kind == BoundaryKind::Wall)
    {
        let gauge = prim[b.node as usize][4] - p_inf;
        let f = b.area.map(|a| gauge * a);
        let m = cross(
            sub(dual.nodes[b.node as usize], settings.reference.moment_point),
            f,
        );
        for d in 0..3 {
            force[d] += f[d];
            moment[d] += m[d];
        }
    }
    let q = 0.5 * freestream.mach * freestream.mach;
    coefficients(
        force,
        moment,
        &settings.reference,
        q,
        freestream.alpha,
        freestream.beta,
    )
}

fn primitives(gas: &Gas, cons: &[Conserved], prim: &mut [Primitive]) {
    prim.par_iter_mut()
        .zip(cons.par_iter())
        .for_each(|(w, u)| *w = gas.primitive(u));
}

/// `p / rho` at the free stream's stagnation state (proportional to the
/// stagnation temperature, in the solver's non-dimensional units).
fn stagnation_temperature_measure(gas: &Gas, free: &Primitive) -> f64 {
    gas.total_enthalpy(free) * (gas.gamma - 1.0) / gas.gamma
}

/// Holds every node with `p / rho > bound`, and its edge neighbours, at
/// first order; logs the new ones.
fn hold_hot_nodes(
    disc: &mut Discretisation<'_>,
    dual: &DualMesh,
    prim: &[Primitive],
    bound: f64,
    iteration: usize,
    history: &mut ConvergenceHistory,
) {
    let hot = |w: &Primitive| w[4] / w[0] > bound;
    let seeds: Vec<u32> = prim
        .par_iter()
        .enumerate()
        .filter(|&(i, w)| hot(w) && !disc.is_held_first_order(i))
        .map(|(i, _)| i as u32)
        .collect();
    if seeds.is_empty() {
        return;
    }
    let mut is_seed = vec![false; prim.len()];
    for &node in &seeds {
        is_seed[node as usize] = true;
    }
    let mut neighbours: Vec<u32> = dual
        .edges
        .iter()
        .flat_map(|&[a, b]| [(a, b), (b, a)])
        .filter(|&(from, to)| {
            is_seed[from as usize]
                && !is_seed[to as usize]
                && !disc.is_held_first_order(to as usize)
        })
        .map(|(_, to)| to)
        .collect();
    neighbours.sort_unstable();
    neighbours.dedup();
    // A seed exists, so the hottest node of all is above the bound.
    let (hottest, measure) = hottest_node(prim);
    let ratio = measure / bound;
    let x = dual.nodes[hottest];
    history.events.push(format!(
        "iteration {iteration}: {} nodes above the temperature bound held at first order with {} neighbours (hottest node {hottest} at ({:.3}, {:.3}, {:.3}) m, {ratio:.1} x the bound)",
        seeds.len(),
        neighbours.len(),
        x[0],
        x[1],
        x[2],
    ));
    history.held_first_order_nodes += seeds.len() + neighbours.len();
    disc.hold_first_order(&seeds);
    disc.hold_first_order(&neighbours);
}

/// The node with the largest p / rho (first on ties, so the answer does not
/// depend on the thread count) and that value.
fn hottest_node(prim: &[Primitive]) -> (usize, f64) {
    prim.par_iter()
        .enumerate()
        .map(|(i, w)| (i, w[4] / w[0]))
        .reduce(
            || (usize::MAX, f64::NEG_INFINITY),
            |a, b| {
                if b.1 > a.1 || (b.1 == a.1 && b.0 < a.0) {
                    b
                } else {
                    a
                }
            },
        )
}

/// First node whose state is not physical, with a description.
fn find_unphysical(prim: &[Primitive]) -> Option<String> {
    let bad = prim.par_iter().position_first(|w| !Gas::is_physical(w))?;
    let w = prim[bad];
    let what = if w.iter().any(|v| !v.is_finite()) {
        "non-finite state"
    } else if w[0] <= 0.0 {
        "negative density"
    } else {
        "negative pressure"
    };
    Some(format!("{what} at node {bad}"))
}

fn run(
    mesh: &VolumeMesh,
    freestream: &Freestream,
    settings: &EulerSettings,
    observer: &mut dyn FnMut(&IterationReport, &IterationState),
    threads: &Threads,
) -> Result<FlowSolution, EulerError> {
    let start = Instant::now();
    let dual = DualMesh::new(mesh)?;
    let n = dual.node_count();
    let gas = Gas {
        gamma: freestream.gas.gamma,
    };
    let free = freestream.primitive();
    let mut disc = Discretisation::new(
        &dual,
        gas,
        settings.flux,
        settings.limiter,
        free,
        freestream.mach,
    );
    if let Some(motion) = face_motion(mesh, &dual, freestream, settings)? {
        disc = disc.with_motion(motion);
    }
    let mut cons = vec![gas.conserved(&free); n];
    let mut prim = vec![free; n];
    let mut last_good = cons.clone();
    let mut residual = vec![[0.0; 5]; n];
    let mut spectral = vec![0.0; n];
    let mut delta = vec![[0.0; 5]; n];
    let mut stage_start = cons.clone();
    let mut work = ImplicitWork::new(n);
    let mut monitor = Monitor::new(settings.convergence, settings.second_order);
    let mut history = ConvergenceHistory::default();
    let mut cfl = settings.cfl.initial;
    let mut second_order = false;
    let mut second_order_since = 0;
    let mut stall_watch = None;
    let mut stalled = false;
    let mut limiter_frozen = false;
    let mut drop = 0.0;
    for iteration in 1..=settings.convergence.max_iterations {
        if settings.second_order
            && !second_order
            && (iteration > settings.first_order_iterations
                || drop >= settings.first_order_drop_orders)
        {
            second_order = true;
            second_order_since = iteration;
            stall_watch = settings
                .freeze_limiter_on_stall_iterations
                .map(|window| StallWatch::new(window, iteration));
            history
                .events
                .push(format!("iteration {iteration}: second order on"));
        }
        if second_order && !limiter_frozen {
            let dropped = settings
                .freeze_limiter_drop_orders
                .is_some_and(|orders| drop >= orders);
            let waited = settings
                .freeze_limiter_after_iterations
                .is_some_and(|n| iteration - second_order_since >= n);
            if dropped || waited || stalled {
                limiter_frozen = true;
                let why = if dropped {
                    "residual drop"
                } else if waited {
                    "iteration count"
                } else {
                    "residual stall"
                };
                history
                    .events
                    .push(format!("iteration {iteration}: limiter frozen ({why})"));
            }
        }
        let accuracy = match (second_order, limiter_frozen) {
            (false, _) => Accuracy::FirstOrder,
            (true, false) => Accuracy::SecondOrder,
            (true, true) => Accuracy::SecondOrderFrozenLimiter,
        };
        let rms = threads.install(|| {
            disc.evaluate(&prim, accuracy, &mut residual, &mut spectral);
            residual_rms(&residual, &dual.volume)
        });
        if !rms.iter().all(|r| r.is_finite()) {
            cfl = back_off(
                &mut history,
                iteration,
                cfl,
                settings,
                "non-finite residual",
            )?;
            cons.copy_from_slice(&last_good);
            primitives(&gas, &cons, &mut prim);
            continue;
        }
        drop = monitor.drop_orders(rms[0]);
        // Watched from the switch to second order on (None before).
        stalled = stall_watch
            .as_mut()
            .is_some_and(|watch| watch.stalled(iteration, drop));
        let report = IterationReport {
            iteration,
            cfl,
            residual_rms: rms,
            worst_node: worst_node(&residual, &dual.volume),
            residual_drop_orders: drop,
            coefficients: monitored_coefficients(&dual, &prim, freestream, settings),
            second_order,
            elapsed_seconds: start.elapsed().as_secs_f64(),
        };
        let state = IterationState {
            primitive: &prim,
            pressure_scale: freestream.scales().2,
        };
        observer(&report, &state);
        history.reports.push(report);
        if let Some(reason) = monitor.check(&history) {
            history
                .events
                .push(format!("iteration {iteration}: converged ({reason:?})"));
            return finish(mesh, freestream, settings, &prim, history, reason);
        }
        last_good.copy_from_slice(&cons);
        let unphysical = threads.install(|| {
            let implicit_system = || ImplicitSystem {
                dual: &dual,
                gas,
                state: &cons,
                residual: &residual,
                spectral: &spectral,
                edge_spectral: &disc.edge_spectral,
                boundary_spectral: &disc.boundary_spectral,
            };
            match settings.time {
                TimeIntegration::Implicit {
                    sweeps,
                    dissipation_factor,
                } => {
                    let system = implicit_system();
                    implicit_update(
                        &system,
                        cfl,
                        sweeps,
                        dissipation_factor,
                        &mut work,
                        &mut delta,
                    );
                    apply_update(&gas, &mut cons, &delta, settings.max_relative_change);
                }
                TimeIntegration::LuSgs { dissipation_factor } => {
                    let system = implicit_system();
                    lu_sgs_update(&system, cfl, dissipation_factor, &mut work, &mut delta);
                    apply_update(&gas, &mut cons, &delta, settings.max_relative_change);
                }
                TimeIntegration::ExplicitRungeKutta => {
                    stage_start.copy_from_slice(&cons);
                    for (stage, alpha) in RK_STAGES.iter().enumerate() {
                        if stage > 0 {
                            primitives(&gas, &cons, &mut prim);
                            disc.evaluate(&prim, accuracy, &mut residual, &mut spectral);
                        }
                        let factor = alpha * cfl;
                        delta.par_iter_mut().enumerate().for_each(|(i, d)| {
                            for k in 0..5 {
                                d[k] = stage_start[i][k]
                                    - cons[i][k]
                                    - factor * residual[i][k] / spectral[i];
                            }
                        });
                        apply_update(&gas, &mut cons, &delta, f64::INFINITY);
                    }
                }
            }
            primitives(&gas, &cons, &mut prim);
            find_unphysical(&prim)
        });
        if let Some(reason) = unphysical {
            cfl = back_off(&mut history, iteration, cfl, settings, &reason)?;
            cons.copy_from_slice(&last_good);
            primitives(&gas, &cons, &mut prim);
            continue;
        }
        if let Some(ratio) = settings.first_order_above_stagnation_temperature {
            let bound = ratio * stagnation_temperature_measure(&gas, &free);
            hold_hot_nodes(&mut disc, &dual, &prim, bound, iteration, &mut history);
        }
        let (node, temperature_ratio) = threads.install(|| hottest_node(&prim));
        let temperature_ratio = temperature_ratio / stagnation_temperature_measure(&gas, &free);
        if temperature_ratio > super::RUNAWAY_TEMPERATURE_RATIO {
            let x = dual.nodes[node];
            history.events.push(format!(
                "iteration {iteration}: runaway, node {node} at ({:.3}, {:.3}, {:.3}) m is {temperature_ratio:.3e} times the stagnation temperature",
                x[0], x[1], x[2]
            ));
            let reason = super::ConvergenceReason::ResidualDrop;
            let solution = finish(mesh, freestream, settings, &prim, history, reason)?;
            return Err(EulerError::RanAway {
                iteration,
                node,
                temperature_ratio,
                drop_orders: drop,
                solution: Box::new(solution),
            });
        }
        cfl = (cfl * settings.cfl.growth).min(settings.cfl.max);
    }
    let reason = super::ConvergenceReason::ResidualDrop;
    let solution = finish(mesh, freestream, settings, &prim, history, reason)?;
    Err(EulerError::NotConverged {
        iterations: settings.convergence.max_iterations,
        drop_orders: drop,
        solution: Box::new(solution),
    })
}

/// The grid motion of a rotating case (None for the static body and for a
/// rotation of exactly zero rate, which runs the static solver unchanged).
/// A rotation that moves a symmetry plane is rejected: the mirror image of a
/// rolling or yawing half model is not the other half of the flow.
fn face_motion(
    mesh: &VolumeMesh,
    dual: &DualMesh,
    freestream: &Freestream,
    settings: &EulerSettings,
) -> Result<Option<FaceMotion>, EulerError> {
    let Some(rotation) = settings.rotation.filter(|r| !r.is_zero()) else {
        return Ok(None);
    };
    let sound = freestream.scales().1;
    let free = freestream.primitive();
    let motion = FaceMotion::new(
        mesh,
        dual,
        rotation.rate.map(|w| w / sound),
        rotation.centre,
        [free[1], free[2], free[3]],
    );
    let symmetry = motion.largest_normal_speed(dual, BoundaryKind::Symmetry);
    let wall = motion.largest_normal_speed(dual, BoundaryKind::Wall);
    if symmetry > 1e-9 * wall.max(freestream.mach) {
        return Err(EulerError::InvalidSetting {
            field: "rotation",
            value: symmetry * sound,
            reason: "moves a symmetry plane (value: its largest normal speed, m/s); roll and yaw rates need a full model",
        });
    }
    Ok(Some(motion))
}

/// Adds `delta` to `cons`, relaxed per node to keep density and pressure
/// changes within `max_change` (infinite: only positivity is enforced by the
/// caller's check).
fn apply_update(gas: &Gas, cons: &mut [Conserved], delta: &[[f64; 5]], max_change: f64) {
    cons.par_iter_mut()
        .zip(delta.par_iter())
        .for_each(|(u, d)| {
            let factor = if max_change.is_finite() {
                positivity_relaxation(gas, u, d, max_change)
            } else {
                1.0
            };
            for k in 0..5 {
                u[k] += factor * d[k];
            }
        });
}

fn back_off(
    history: &mut ConvergenceHistory,
    iteration: usize,
    cfl: f64,
    settings: &EulerSettings,
    reason: &str,
) -> Result<f64, EulerError> {
    let next = cfl * settings.cfl.backoff;
    history.events.push(format!(
        "iteration {iteration}: {reason}; CFL {cfl:.3} -> {next:.3}"
    ));
    if next < settings.cfl.min {
        return Err(EulerError::Diverged {
            iteration,
            reason: reason.to_string(),
            cfl: next,
            history: Box::new(history.clone()),
        });
    }
    Ok(next)
}

fn finish(
    mesh: &VolumeMesh,
    freestream: &Freestream,
    settings: &EulerSettings,
    prim: &[Primitive],
    history: ConvergenceHistory,
    converged_by: super::ConvergenceReason,
) -> Result<FlowSolution, EulerError> {
    let (rho_ref, u_ref, p_ref) = freestream.scales();
    let gamma = freestream.gas.gamma;
    let density: Vec<f64> = prim.iter().map(|w| w[0] * rho_ref).collect();
    let rotating = settings.rotation.is_some_and(|r| !r.is_zero());
    let velocity: Vec<[f64; 3]> = match settings.rotation.filter(|r| !r.is_zero()) {
        // The body-relative velocity u - omega x (r - centre): what the wall
        // (slip condition, boundary layer) and the outputs see.
        Some(rotation) => prim
            .iter()
            .zip(&mesh.nodes)
            .map(|(w, x)| {
                let grid = cross(rotation.rate, sub(*x, rotation.centre));
                [0, 1, 2].map(|d| w[d + 1] * u_ref - grid[d])
            })
            .collect(),
        None => prim
            .iter()
            .map(|w| [w[1] * u_ref, w[2] * u_ref, w[3] * u_ref])
            .collect(),
    };
    let pressure: Vec<f64> = prim.iter().map(|w| w[4] * p_ref).collect();
    let mach = prim
        .iter()
        .zip(&velocity)
        .map(|(w, v)| {
            let speed = if rotating {
                (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt() / u_ref
            } else {
                (w[1] * w[1] + w[2] * w[2] + w[3] * w[3]).sqrt()
            };
            speed / (gamma * w[4] / w[0]).sqrt()
        })
        .collect();
    let surface = extract_surface(mesh, freestream, &density, &velocity, &pressure);
    let forces = integrate_pressure(&surface, &settings.reference)?;
    Ok(FlowSolution {
        density,
        velocity,
        pressure,
        mach,
        surface,
        forces,
        history,
        converged_by,
    })
}

/// Wall nodes and triangles (re-oriented out of the body) with their flow.
pub(crate) fn extract_surface(
    mesh: &VolumeMesh,
    freestream: &Freestream,
    density: &[f64],
    velocity: &[[f64; 3]],
    pressure: &[f64],
) -> SurfaceFlow {
    let mut part_of_patch = vec![None; mesh.patches.len()];
    let mut part_names: Vec<String> = Vec::new();
    for (p, patch) in mesh.patches.iter().enumerate() {
        if patch.kind == BoundaryKind::Wall {
            let existing = part_names.iter().position(|n| *n == patch.name);
            let index = existing.unwrap_or_else(|| {
                part_names.push(patch.name.clone());
                part_names.len() - 1
            });
            part_of_patch[p] = Some(index as u32);
        }
    }
    let mut local = vec![u32::MAX; mesh.nodes.len()];
    let mut surface = SurfaceFlow {
        part_names,
        gas: freestream.gas,
        freestream: freestream.state(),
        ..SurfaceFlow::default()
    };
    for face in &mesh.boundary_faces {
        let Some(part) = part_of_patch[face.patch as usize] else {
            continue;
        };
        let mut tri = [0u32; 3];
        for (slot, &node) in tri.iter_mut().zip(&face.nodes) {
            let g = node as usize;
            if local[g] == u32::MAX {
                local[g] = surface.nodes.len() as u32;
                surface.nodes.push(mesh.nodes[g]);
                surface.density.push(density[g]);
                surface.velocity.push(velocity[g]);
                surface.pressure.push(pressure[g]);
            }
            *slot = local[g];
        }
        // Mesh boundary faces point out of the fluid (into the body).
        surface.triangles.push([tri[0], tri[2], tri[1]]);
        surface.triangle_part.push(part);
    }
    surface
}

#[cfg(test)]
mod tests {
    use super::super::flux::FluxScheme;
    use super::super::gradient::Limiter;
    use super::*;

    /// Exactly the node above the bound and its edge neighbours are held,
    /// once. Reference: the definition of `first_order_above_stagnation_temperature`.
    #[test]
    fn hot_node_and_its_neighbours_are_held_once() {
        let mesh = super::super::small_cone_sector();
        let dual = DualMesh::new(&mesh).unwrap();
        let gas = Gas { gamma: 1.4 };
        let free = [1.0, 2.0, 0.0, 0.0, 1.0 / 1.4];
        let mut disc = Discretisation::new(
            &dual,
            gas,
            FluxScheme::AusmPlusUp,
            Limiter::default(),
            free,
            2.0,
        );
        let bound = 1.5 * stagnation_temperature_measure(&gas, &free);
        // Stagnation p/rho of M2 air: (1 + 0.2 * 4) p/rho = 1.8 / 1.4.
        assert!((bound / 1.5 - 1.8 / 1.4).abs() < 1e-12);
        let mut prim = vec![free; dual.node_count()];
        let hot = 10;
        prim[hot][0] = 1e-3;
        let mut history = ConvergenceHistory::default();
        hold_hot_nodes(&mut disc, &dual, &prim, bound, 5, &mut history);
        let mut expected: Vec<u32> = dual
            .edges
            .iter()
            .filter_map(|&[a, b]| match (a as usize == hot, b as usize == hot) {
                (true, _) => Some(b),
                (_, true) => Some(a),
                _ => None,
            })
            .chain([hot as u32])
            .collect();
        expected.sort_unstable();
        expected.dedup();
        assert_eq!(disc.first_order_nodes(), expected);
        assert_eq!(history.events.len(), 1);
        assert!(
            history.events[0].starts_with("iteration 5: 1 nodes above"),
            "{:?}",
            history.events
        );
        hold_hot_nodes(&mut disc, &dual, &prim, bound, 6, &mut history);
        assert_eq!(disc.first_order_nodes().len(), expected.len());
        assert_eq!(history.events.len(), 1);
    }
}
