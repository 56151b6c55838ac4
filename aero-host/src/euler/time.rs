//! Pseudo-time marching to steady state with local time steps.
//!
//! Implicit: backward Euler linearised with the first-order Rusanov-type
//! flux Jacobian split, solved approximately by Jacobi sweeps in the
//! data-parallel LU relaxation form (DP-LUR, Wright, Candler and Bose 1998):
//!
//! D_i dU_i = -R_i - sum_j 1/2 (dF_j . S_ij - w lambda_ij dU_j),
//! D_i = V_i / dt_i + w/2 sum_j lambda_ij + sum_b lambda_b,
//!
//! where dF_j = F(U_j + dU_j) - F(U_j) is evaluated matrix-free. Every
//! sweep is a per-node gather, so it parallelises without colouring and is
//! independent of the thread count.
//!
//! The same split Jacobian can instead be solved by one symmetric
//! Gauss-Seidel pass (LU-SGS, Yoon and Jameson 1988, in the matrix-free
//! unstructured form of Sharov and Nakahashi 1998): a forward sweep
//! (D + L) dU* = -R over the nodes in mesh order, then a backward sweep
//! (D + U) dU = D dU*. It is sequential (so trivially independent of the
//! thread count) and each node sees its neighbours' newest updates.
//!
//! Explicit: Jameson's four-stage scheme with local time steps.

// Fixed-size component loops over [f64; 3] and [f64; 5] read clearer with
// indices than with zipped iterators.
#![allow(clippy::needless_range_loop)]

use super::dual::{dot, DualMesh};
use super::gas::{Conserved, Gas};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

/// Pseudo-time scheme.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum TimeIntegration {
    /// Backward Euler with DP-LUR Jacobi sweeps.
    Implicit {
        /// Jacobi sweeps per iteration (2-8).
        sweeps: usize,
        /// Dissipation factor w of the split Jacobian (>= 1; larger is more
        /// robust, smaller converges faster).
        dissipation_factor: f64,
    },
    /// Backward Euler with one matrix-free LU-SGS pass.
    LuSgs {
        /// Dissipation factor w of the split Jacobian (>= 1).
        dissipation_factor: f64,
    },
    /// Jameson four-stage Runge-Kutta (CFL up to about 2.5).
    ExplicitRungeKutta,
}

impl TimeIntegration {
    /// The split-Jacobian dissipation factor of the implicit schemes.
    pub fn dissipation_factor(&self) -> Option<f64> {
        match *self {
            TimeIntegration::Implicit {
                dissipation_factor, ..
            }
            | TimeIntegration::LuSgs { dissipation_factor } => Some(dissipation_factor),
            TimeIntegration::ExplicitRungeKutta => None,
        }
    }
}

impl Default for TimeIntegration {
    fn default() -> Self {
        TimeIntegration::Implicit {
            sweeps: 4,
            dissipation_factor: 1.2,
        }
    }
}

/// Stage coefficients of the explicit scheme.
pub const RK_STAGES: [f64; 4] = [0.25, 1.0 / 3.0, 0.5, 1.0];

/// Physical flux tensor of a conserved state: row k holds the flux of
/// variable k along x, y and z. None if the state is not physical.
#[inline]
fn flux_tensor(gas: &Gas, u: &Conserved) -> Option<[[f64; 3]; 5]> {
    let w = gas.primitive(u);
    if !Gas::is_physical(&w) {
        return None;
    }
    let h = gas.total_enthalpy(&w);
    let v = [w[1], w[2], w[3]];
    let mut t = [[0.0; 3]; 5];
    for d in 0..3 {
        let mass = w[0] * v[d];
        t[0][d] = mass;
        for c in 0..3 {
            t[c + 1][d] = mass * v[c];
        }
        t[d + 1][d] += w[4];
        t[4][d] = mass * h;
    }
    Some(t)
}

/// Work arrays of the implicit solver.
pub struct ImplicitWork {
    flux_change: Vec<[[f64; 3]; 5]>,
    diagonal: Vec<f64>,
    previous: Vec<[f64; 5]>,
}

impl ImplicitWork {
    /// Allocates for `n` nodes.
    pub fn new(n: usize) -> Self {
        ImplicitWork {
            flux_change: vec![[[0.0; 3]; 5]; n],
            diagonal: vec![0.0; n],
            previous: vec![[0.0; 5]; n],
        }
    }
}

/// Inputs of one implicit solve.
pub struct ImplicitSystem<'a> {
    /// Dual mesh.
    pub dual: &'a DualMesh,
    /// Gas.
    pub gas: Gas,
    /// Current conserved state.
    pub state: &'a [Conserved],
    /// Residual at the current state.
    pub residual: &'a [[f64; 5]],
    /// Sum of spectral radii times areas per node.
    pub spectral: &'a [f64],
    /// Spectral radius times area per edge.
    pub edge_spectral: &'a [f64],
    /// Spectral radius times area per boundary vertex.
    pub boundary_spectral: &'a [f64],
}

/// D_i = V_i / dt_i + w/2 sum_j lambda_ij + sum_b lambda_b per node.
fn implicit_diagonal(system: &ImplicitSystem, cfl: f64, omega: f64, diagonal: &mut [f64]) {
    let dual = system.dual;
    diagonal.par_iter_mut().enumerate().for_each(|(i, d)| {
        let edges: f64 = dual
            .neighbours_of(i)
            .iter()
            .map(|nb| system.edge_spectral[nb.edge as usize])
            .sum();
        let boundary: f64 = dual
            .boundary_of(i)
            .map(|b| system.boundary_spectral[b])
            .sum();
        *d = system.spectral[i] / cfl + 0.5 * omega * edges + boundary;
    });
}

/// F(U + dU) - F(U), zero when either state is not physical.
#[inline]
fn flux_change(gas: &Gas, u: &Conserved, du: &[f64; 5]) -> [[f64; 3]; 5] {
    let mut moved = *u;
    for k in 0..5 {
        moved[k] += du[k];
    }
    match (flux_tensor(gas, u), flux_tensor(gas, &moved)) {
        (Some(a), Some(b)) => {
            let mut d = [[0.0; 3]; 5];
            for k in 0..5 {
                for c in 0..3 {
                    d[k][c] = b[k][c] - a[k][c];
                }
            }
            d
        }
        _ => [[0.0; 3]; 5],
    }
}

/// `start` plus the sum over the neighbours j of node i that `include`
/// accepts of the split Jacobian's off-diagonal product
/// 1/2 (dF_j . S_ij - w lambda_ij dU_j), added in adjacency order.
#[inline]
fn off_diagonal_product(
    system: &ImplicitSystem,
    omega: f64,
    i: usize,
    (delta, change): (&[[f64; 5]], &[[[f64; 3]; 5]]),
    start: [f64; 5],
    include: impl Fn(usize) -> bool,
) -> [f64; 5] {
    let dual = system.dual;
    let mut sum = start;
    for nb in dual.neighbours_of(i) {
        let j = nb.node as usize;
        if !include(j) {
            continue;
        }
        let s = dual.outward_area(nb);
        let lambda = omega * system.edge_spectral[nb.edge as usize];
        for k in 0..5 {
            sum[k] += 0.5 * (dot(change[j][k], s) - lambda * delta[j][k]);
        }
    }
    sum
}

/// Solves for the update `delta` with one LU-SGS pass (forward then
/// backward Gauss-Seidel sweep over the nodes in mesh order).
pub fn lu_sgs_update(
    system: &ImplicitSystem,
    cfl: f64,
    dissipation_factor: f64,
    work: &mut ImplicitWork,
    delta: &mut [[f64; 5]],
) {
    let gas = system.gas;
    let omega = dissipation_factor;
    implicit_diagonal(system, cfl, omega, &mut work.diagonal);
    let n = delta.len();
    for i in 0..n {
        let rhs = off_diagonal_product(
            system,
            omega,
            i,
            (delta, &work.flux_change),
            system.residual[i],
            |j| j < i,
        );
        for k in 0..5 {
            delta[i][k] = -rhs[k] / work.diagonal[i];
        }
        work.flux_change[i] = flux_change(&gas, &system.state[i], &delta[i]);
    }
    for i in (0..n).rev() {
        let upper = off_diagonal_product(
            system,
            omega,
            i,
            (delta, &work.flux_change),
            [0.0; 5],
            |j| j > i,
        );
        for k in 0..5 {
            delta[i][k] -= upper[k] / work.diagonal[i];
        }
        work.flux_change[i] = flux_change(&gas, &system.state[i], &delta[i]);
    }
}

/// Solves for the update `delta` with `sweeps` Jacobi sweeps.
pub fn implicit_update(
    system: &ImplicitSystem,
    cfl: f64,
    sweeps: usize,
    dissipation_factor: f64,
    work: &mut ImplicitWork,
    delta: &mut [[f64; 5]],
) {
    let gas = system.gas;
    let omega = dissipation_factor;
    implicit_diagonal(system, cfl, omega, &mut work.diagonal);
    let diagonal = &work.diagonal;
    delta.par_iter_mut().enumerate().for_each(|(i, du)| {
        for k in 0..5 {
            du[k] = -system.residual[i][k] / diagonal[i];
        }
    });
    for _ in 0..sweeps {
        work.previous.copy_from_slice(delta);
        let previous = &work.previous;
        work.flux_change
            .par_iter_mut()
            .enumerate()
            .for_each(|(j, g)| {
                *g = flux_change(&gas, &system.state[j], &previous[j]);
            });
        let flux_change = &work.flux_change;
        let diagonal = &work.diagonal;
        delta.par_iter_mut().enumerate().for_each(|(i, du)| {
            let rhs = off_diagonal_product(
                system,
                omega,
                i,
                (previous, flux_change),
                system.residual[i],
                |_| true,
            );
            for k in 0..5 {
                du[k] = -rhs[k] / diagonal[i];
            }
        });
    }
}

/// Largest fraction (<= 1) of `delta` that keeps density and pressure
/// within a factor `1 +- max_change` of their current values.
#[inline]
pub fn positivity_relaxation(gas: &Gas, u: &Conserved, delta: &[f64; 5], max_change: f64) -> f64 {
    let w = gas.primitive(u);
    let mut factor: f64 = 1.0;
    for _ in 0..8 {
        let mut moved = *u;
        for k in 0..5 {
            moved[k] += factor * delta[k];
        }
        let m = gas.primitive(&moved);
        let ok = Gas::is_physical(&m)
            && (m[0] - w[0]).abs() <= max_change * w[0]
            && (m[4] - w[4]).abs() <= max_change * w[4];
        if ok {
            return factor;
        }
        factor *= 0.5;
    }
    0.0
}

#[cfg(test)]
mod tests {
    use super::*;

    // Reference: the `[solver] time` table of docs/euler.md selects LU-SGS.
    #[test]
    fn lu_sgs_is_selected_by_its_toml_name() {
        let time: TimeIntegration =
            toml::from_str("kind = \"lu_sgs\"\ndissipation_factor = 1.5").unwrap();
        assert_eq!(
            time,
            TimeIntegration::LuSgs {
                dissipation_factor: 1.5
            }
        );
        assert_eq!(time.dissipation_factor(), Some(1.5));
    }
}
