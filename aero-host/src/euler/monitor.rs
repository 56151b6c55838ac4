//! Convergence monitor: residual drop and coefficient stabilisation.

// Fixed-size component loops over [f64; 3] and [f64; 5] read clearer with
// indices than with zipped iterators.
#![allow(clippy::needless_range_loop)]

use crate::forces::AeroCoefficients;
use serde::{Deserialize, Serialize};

/// When a run counts as converged. Either criterion that is set suffices;
/// neither is tested before the final accuracy (second order, if enabled)
/// is active and `min_iterations` have run.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ConvergenceSettings {
    /// Required drop of the density residual below its maximum, in orders
    /// of magnitude (None: not used).
    pub residual_drop_orders: Option<f64>,
    /// Window length (iterations) of the coefficient test.
    pub coefficient_window: usize,
    /// Largest max-min spread of C_L, C_D, C_m, C_S, C_l and C_n over the
    /// window (None: not used).
    pub coefficient_tolerance: Option<f64>,
    /// Iterations before any test.
    pub min_iterations: usize,
    /// Iteration limit; reaching it is an error.
    pub max_iterations: usize,
}

impl Default for ConvergenceSettings {
    fn default() -> Self {
        ConvergenceSettings {
            residual_drop_orders: Some(5.0),
            coefficient_window: 50,
            coefficient_tolerance: Some(1e-5),
            min_iterations: 20,
            max_iterations: 3000,
        }
    }
}

/// Per-iteration record passed to the progress callback and kept in the
/// history.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct IterationReport {
    /// Iteration number, from 1.
    pub iteration: usize,
    /// CFL number used for this iteration's update.
    pub cfl: f64,
    /// RMS over nodes of residual / volume for each conserved equation
    /// (non-dimensional).
    pub residual_rms: [f64; 5],
    /// Node with the largest density residual / volume (where convergence
    /// stalls, if it does).
    pub worst_node: usize,
    /// Orders of magnitude the density residual has dropped below its maximum.
    pub residual_drop_orders: f64,
    /// Wall-force coefficients of the current state.
    pub coefficients: AeroCoefficients,
    /// Whether the residual used second-order reconstruction.
    pub second_order: bool,
    /// Seconds since the start of the solve.
    pub elapsed_seconds: f64,
}

/// Why a run stopped successfully.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ConvergenceReason {
    /// The residual dropped by the requested orders.
    ResidualDrop,
    /// C_L, C_D and C_m stayed within tolerance over the window.
    CoefficientsStable,
}

/// Full record of a run.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct ConvergenceHistory {
    /// One report per iteration.
    pub reports: Vec<IterationReport>,
    /// Notable events (order switch, CFL back-off), with iteration numbers.
    pub events: Vec<String>,
    /// Nodes held at first order by the hot-node hold, neighbours included.
    #[serde(default)]
    pub held_first_order_nodes: usize,
}

/// Tracks the residual maximum and the coefficient window.
#[derive(Debug, Clone)]
pub struct Monitor {
    settings: ConvergenceSettings,
    max_residual: f64,
    final_accuracy_since: Option<usize>,
    second_order_expected: bool,
}

impl Monitor {
    /// New monitor; `second_order_expected` says whether the run will
    /// switch to second order (tests wait for it).
    pub fn new(settings: ConvergenceSettings, second_order_expected: bool) -> Self {
        Monitor {
            settings,
            max_residual: 0.0,
            final_accuracy_since: None,
            second_order_expected,
        }
    }

    /// Drop in orders of a density residual relative to the maximum so far.
    pub fn drop_orders(&mut self, density_residual: f64) -> f64 {
        self.max_residual = self.max_residual.max(density_residual);
        (self.max_residual / density_residual.max(f64::MIN_POSITIVE)).log10()
    }

    /// Checks convergence after `report` was appended to `history`.
    pub fn check(&mut self, history: &ConvergenceHistory) -> Option<ConvergenceReason> {
        let report = history.reports.last()?;
        let final_accuracy = report.second_order || !self.second_order_expected;
        if final_accuracy && self.final_accuracy_since.is_none() {
            self.final_accuracy_since = Some(report.iteration);
        }
        let since = self.final_accuracy_since?;
        if report.iteration < self.settings.min_iterations {
            return None;
        }
        if let Some(orders) = self.settings.residual_drop_orders {
            if report.residual_drop_orders >= orders {
                return Some(ConvergenceReason::ResidualDrop);
            }
        }
        let window = self.settings.coefficient_window.max(2);
        if let Some(tolerance) = self.settings.coefficient_tolerance {
            if report.iteration + 1 >= since + window && history.reports.len() >= window {
                let recent = &history.reports[history.reports.len() - window..];
                if coefficient_spread(recent) <= tolerance {
                    return Some(ConvergenceReason::CoefficientsStable);
                }
            }
        }
        None
    }
}

/// Least improvement of the best residual drop, in orders, that counts as
/// progress for [`StallWatch`]. The Mach 2 rate cases of the HORUS-2B plan
/// wander by 0.3 orders around a level they reached 100 iterations after
/// second order came on (a limiter limit cycle); real progress on the
/// plan's cases is 0.1 orders in a few tens of iterations.
pub const STALL_PROGRESS_ORDERS: f64 = 0.1;

/// Tells when the residual drop has stopped making progress: its best value
/// has not grown by [`STALL_PROGRESS_ORDERS`] for `window` iterations.
/// Reference: this definition (unit tests below on drop sequences).
#[derive(Debug, Clone, Copy)]
pub struct StallWatch {
    window: usize,
    best_drop: f64,
    best_iteration: usize,
}

impl StallWatch {
    /// Starts watching at `iteration`; the first recorded drop is the first
    /// best (the drop reached before, at first order, is not the bar).
    pub fn new(window: usize, iteration: usize) -> Self {
        StallWatch {
            window,
            best_drop: f64::NEG_INFINITY,
            best_iteration: iteration,
        }
    }

    /// Records the drop of `iteration`; true once the run has stalled.
    pub fn stalled(&mut self, iteration: usize, drop_orders: f64) -> bool {
        if drop_orders >= self.best_drop + STALL_PROGRESS_ORDERS {
            self.best_drop = drop_orders;
            self.best_iteration = iteration;
        }
        iteration.saturating_sub(self.best_iteration) >= self.window
    }
}

/// Largest spread (max - min) of the six load coefficients (C_L, C_D,
/// C_m and the lateral C_S, C_l, C_n) over `reports`. The lateral ones are
/// in because a sideslip or roll/yaw-rate case can hold C_L, C_D and C_m
/// steady while its rolling moment still drifts by 10 % (a rolling plate at
/// Mach 2 stopped at -0.263 per p b/2V against -0.2355 from linear theory).
pub fn coefficient_spread(reports: &[IterationReport]) -> f64 {
    // No iteration is no evidence of steady loads.
    if reports.is_empty() {
        return f64::INFINITY;
    }
    let spread = |f: fn(&AeroCoefficients) -> f64| {
        let (lo, hi) = reports
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), r| {
                let v = f(&r.coefficients);
                (lo.min(v), hi.max(v))
            });
        (hi - lo).max(0.0)
    };
    spread(|c| c.c_l)
        .max(spread(|c| c.c_d))
        .max(spread(|c| c.c_m))
        .max(spread(|c| c.c_s))
        .max(spread(|c| c.c_roll))
        .max(spread(|c| c.c_n))
}

/// How one solver run ended, for the output documents. A sweep case,
/// which may take several runs under its retry policy, records
/// `production::verdict::ConvergenceVerdict`, built from the accepted run's.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RunVerdict {
    /// A criterion was met.
    pub converged: bool,
    /// The criterion met (None: the iteration limit ended the run).
    pub criterion: Option<ConvergenceReason>,
    /// Iterations run.
    pub iterations: usize,
    /// Density residual drop of the last iteration, orders.
    pub residual_drop_orders: f64,
    /// Required drop (None: not a criterion).
    pub residual_drop_target: Option<f64>,
    /// Largest spread of the six coefficients over the last `coefficient_window`
    /// iterations (or all, if fewer).
    pub coefficient_spread: f64,
    /// Required spread (None: not a criterion).
    pub coefficient_tolerance: Option<f64>,
    /// Window of the spread.
    pub coefficient_window: usize,
}

impl RunVerdict {
    /// The verdict on `history` under `settings`; `criterion` is the
    /// criterion that ended the run, if one did.
    pub fn of(
        history: &ConvergenceHistory,
        settings: &ConvergenceSettings,
        criterion: Option<ConvergenceReason>,
    ) -> Self {
        let window = settings.coefficient_window.max(2);
        let recent = &history.reports[history.reports.len().saturating_sub(window)..];
        RunVerdict {
            converged: criterion.is_some(),
            criterion,
            iterations: history.reports.len(),
            residual_drop_orders: history
                .reports
                .last()
                .map_or(0.0, |r| r.residual_drop_orders),
            residual_drop_target: settings.residual_drop_orders,
            coefficient_spread: coefficient_spread(recent),
            coefficient_tolerance: settings.coefficient_tolerance,
            coefficient_window: window,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn report(iteration: usize, c_roll: f64) -> IterationReport {
        IterationReport {
            iteration,
            cfl: 1.0,
            residual_rms: [1.0; 5],
            worst_node: 0,
            residual_drop_orders: 1.0,
            coefficients: AeroCoefficients {
                c_l: 0.3,
                c_d: 0.05,
                c_m: -0.01,
                c_roll,
                ..AeroCoefficients::default()
            },
            second_order: true,
            elapsed_seconds: 0.0,
        }
    }

    /// A rolling-moment drift of 1e-4 over the window (ten times the
    /// default tolerance) with C_L, C_D and C_m frozen: exactly the state of
    /// a roll-rate or sideslip case whose lateral loads still move.
    #[test]
    fn a_drifting_rolling_moment_is_not_converged() {
        let drifting: Vec<IterationReport> =
            (0..50).map(|i| report(i + 1, 2e-6 * i as f64)).collect();
        assert!(coefficient_spread(&drifting) >= 9.8e-5);
        let steady: Vec<IterationReport> = (0..50).map(|i| report(i + 1, 0.02)).collect();
        assert_eq!(coefficient_spread(&steady), 0.0);
    }

    /// The watch fires `window` iterations after the last progress of
    /// [`STALL_PROGRESS_ORDERS`], not before; steady progress never fires
    /// it, and small gains below the bar do not reset it.
    #[test]
    fn stall_watch_fires_a_window_after_the_last_real_progress() {
        let mut watch = StallWatch::new(10, 1);
        // 0.25 orders per iteration: a new best every iteration.
        assert!((1..=40).all(|i| !watch.stalled(i, 0.25 * i as f64)));
        // From iteration 41 the drop creeps by 0.001 per iteration, below
        // the bar: the best stays at iteration 40 (10 orders).
        let creeping = |i: usize| 10.0 + 0.001 * (i - 40) as f64;
        assert!((41..50).all(|i| !watch.stalled(i, creeping(i))));
        assert!(watch.stalled(50, creeping(50)));
        // Real progress resets it.
        assert!(!watch.stalled(51, 10.2));
        assert!(!watch.stalled(60, 10.2));
        assert!(watch.stalled(61, 10.2));
    }

    /// The first recorded drop is the first best, whatever it is: a
    /// second-order phase that starts below the first-order drop is not
    /// measured against it.
    #[test]
    fn stall_watch_starts_from_its_first_drop() {
        let mut watch = StallWatch::new(5, 100);
        assert!(!watch.stalled(101, -0.5));
        assert!(!watch.stalled(102, -0.35));
        assert!(!watch.stalled(106, -0.35));
        assert!(watch.stalled(107, -0.35));
    }
}
