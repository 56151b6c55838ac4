//! The convergence verdict every case result carries.
//!
//! A table node is only as good as the flow solutions behind it, and a
//! flight-software engineer who links the table cannot see how each node was
//! made. So every case records which criterion ended its accepted run (or
//! that none did), how far its residual fell, how steady its coefficients
//! were at the end, how many attempts the retry policy needed and how many
//! nodes it held at first order. A case whose verdict is not converged is
//! kept in the cache (so a resumed sweep does not redo it) but never enters
//! a table as a valid node.

use crate::euler::{ConvergenceReason, RunVerdict};
use serde::{Deserialize, Serialize};

/// Which convergence criterion the accepted run met.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Criterion {
    /// The density residual dropped by the requested orders.
    ResidualDrop,
    /// C_L, C_D and C_m stayed within the tolerance over the window.
    CoefficientsStable,
    /// Met, but the entry predates verdicts and did not record which
    /// (entries written before the verdict existed).
    Unrecorded,
    /// No attempt of the retry policy met a criterion.
    NotMet,
}

/// How a case's flow solution converged.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ConvergenceVerdict {
    /// The criterion met by the accepted attempt.
    pub criterion: Criterion,
    /// Orders of magnitude the density residual dropped (last iteration).
    pub residual_drop_orders: f64,
    /// Largest max-min spread of the six load coefficients over the plan's
    /// coefficient window at the end of the run (NaN if unknown).
    pub coefficient_spread: f64,
    /// Attempts the retry policy ran (1: the plan's settings sufficed).
    pub attempts: usize,
    /// Mesh nodes held at first order (hot-node hold), with neighbours.
    pub held_nodes: usize,
}

impl Criterion {
    /// The criterion that ended a solver run (None: none did).
    pub fn of_run(reason: Option<ConvergenceReason>) -> Self {
        match reason {
            Some(ConvergenceReason::ResidualDrop) => Criterion::ResidualDrop,
            Some(ConvergenceReason::CoefficientsStable) => Criterion::CoefficientsStable,
            None => Criterion::NotMet,
        }
    }
}

impl ConvergenceVerdict {
    /// The case's verdict from its accepted solver run, the attempts the
    /// retry policy needed and the nodes held at first order.
    pub fn from_run(run: &RunVerdict, attempts: usize, held_nodes: usize) -> Self {
        ConvergenceVerdict {
            criterion: Criterion::of_run(run.criterion),
            residual_drop_orders: run.residual_drop_orders,
            coefficient_spread: run.coefficient_spread,
            attempts,
            held_nodes,
        }
    }

    /// Whether the case may enter a table.
    pub fn converged(&self) -> bool {
        self.criterion != Criterion::NotMet
    }

    /// One line for logs, reports and the provenance.
    pub fn summary(&self) -> String {
        let criterion = match self.criterion {
            Criterion::ResidualDrop => "residual drop met",
            Criterion::CoefficientsStable => "coefficients stable",
            Criterion::Unrecorded => "converged (criterion not recorded)",
            Criterion::NotMet => "NOT CONVERGED",
        };
        format!(
            "{criterion}: residual drop {:.2} orders, coefficient spread {:.1e}, {} attempt(s), {} node(s) held at first order",
            self.residual_drop_orders, self.coefficient_spread, self.attempts, self.held_nodes
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_not_met_is_rejected() {
        let verdict = |criterion| ConvergenceVerdict {
            criterion,
            residual_drop_orders: 2.0,
            coefficient_spread: 1e-4,
            attempts: 1,
            held_nodes: 0,
        };
        assert!(verdict(Criterion::ResidualDrop).converged());
        assert!(verdict(Criterion::CoefficientsStable).converged());
        assert!(verdict(Criterion::Unrecorded).converged());
        assert!(!verdict(Criterion::NotMet).converged());
        assert!(verdict(Criterion::NotMet)
            .summary()
            .contains("NOT CONVERGED"));
    }
}
