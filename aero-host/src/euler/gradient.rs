//! Least-squares gradients of the primitive variables and slope limiters
//! for the MUSCL reconstruction.
//!
//! Gradients: inverse-distance-squared weighted least squares over the edge
//! neighbours, with the 3x3 normal matrices inverted once per mesh. Limiters
//! (per node and variable): Barth-Jespersen, or Venkatakrishnan's smooth
//! limiter with Wang's scale-invariant threshold eps^2 = (K * range)^2, where
//! range is the global range of the variable (dimensionless and independent
//! of the mesh size in metres).

// Fixed-size component loops over [f64; 3] and [f64; 5] read clearer with
// indices than with zipped iterators.
#![allow(clippy::needless_range_loop)]

use super::dual::{dot, sub, DualMesh};
use super::gas::Primitive;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

/// Gradient of each primitive variable.
pub type Gradient = [[f64; 3]; 5];

/// Slope limiter.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Limiter {
    /// Venkatakrishnan with Wang's threshold (K around 0.01-0.1).
    Venkatakrishnan {
        /// Threshold relative to the global range of each variable.
        k: f64,
    },
    /// Barth-Jespersen (strictly monotone, can stall convergence).
    BarthJespersen,
    /// No limiting (smooth flows only).
    None,
}

impl Default for Limiter {
    fn default() -> Self {
        Limiter::Venkatakrishnan { k: 0.05 }
    }
}

/// Pre-inverted least-squares matrices, one per node.
#[derive(Debug, Clone)]
pub struct LeastSquares {
    inverse: Vec<[[f64; 3]; 3]>,
}

fn invert(m: [[f64; 3]; 3]) -> Option<[[f64; 3]; 3]> {
    let c = [
        m[1][1] * m[2][2] - m[1][2] * m[2][1],
        m[1][2] * m[2][0] - m[1][0] * m[2][2],
        m[1][0] * m[2][1] - m[1][1] * m[2][0],
    ];
    let det = m[0][0] * c[0] + m[0][1] * c[1] + m[0][2] * c[2];
    let scale = m[0][0] * m[1][1] * m[2][2];
    if !det.is_finite() || det.abs() <= 1e-10 * scale.abs() {
        return None;
    }
    let inv_det = 1.0 / det;
    Some([
        [
            c[0] * inv_det,
            (m[0][2] * m[2][1] - m[0][1] * m[2][2]) * inv_det,
            (m[0][1] * m[1][2] - m[0][2] * m[1][1]) * inv_det,
        ],
        [
            c[1] * inv_det,
            (m[0][0] * m[2][2] - m[0][2] * m[2][0]) * inv_det,
            (m[0][2] * m[1][0] - m[0][0] * m[1][2]) * inv_det,
        ],
        [
            c[2] * inv_det,
            (m[0][1] * m[2][0] - m[0][0] * m[2][1]) * inv_det,
            (m[0][0] * m[1][1] - m[0][1] * m[1][0]) * inv_det,
        ],
    ])
}

impl LeastSquares {
    /// Builds the matrices; nodes with a singular stencil get a zero matrix,
    /// i.e. a zero gradient (first order there).
    pub fn new(dual: &DualMesh) -> Self {
        let inverse = (0..dual.node_count())
            .into_par_iter()
            .map(|i| {
                let mut m = [[0.0; 3]; 3];
                for nb in dual.neighbours_of(i) {
                    let d = sub(dual.nodes[nb.node as usize], dual.nodes[i]);
                    let w = 1.0 / dot(d, d);
                    for r in 0..3 {
                        for c in 0..3 {
                            m[r][c] += w * d[r] * d[c];
                        }
                    }
                }
                invert(m).unwrap_or([[0.0; 3]; 3])
            })
            .collect();
        LeastSquares { inverse }
    }

    /// Gradients of all primitive variables at all nodes.
    pub fn gradients(&self, dual: &DualMesh, prim: &[Primitive], out: &mut [Gradient]) {
        out.par_iter_mut().enumerate().for_each(|(i, g)| {
            let mut rhs = [[0.0; 3]; 5];
            for nb in dual.neighbours_of(i) {
                let j = nb.node as usize;
                let d = sub(dual.nodes[j], dual.nodes[i]);
                let w = 1.0 / dot(d, d);
                for k in 0..5 {
                    let dq = w * (prim[j][k] - prim[i][k]);
                    for c in 0..3 {
                        rhs[k][c] += dq * d[c];
                    }
                }
            }
            let inv = &self.inverse[i];
            for k in 0..5 {
                for r in 0..3 {
                    g[k][r] = inv[r][0] * rhs[k][0] + inv[r][1] * rhs[k][1] + inv[r][2] * rhs[k][2];
                }
            }
        });
    }
}

/// Venkatakrishnan's limiter function for one edge projection `delta2` and
/// the admissible change `delta1` (max or min neighbour difference).
#[inline]
fn venkatakrishnan(delta1: f64, delta2: f64, eps2: f64) -> f64 {
    let d1sq = delta1 * delta1;
    let d2sq = delta2 * delta2;
    (d1sq + eps2 + 2.0 * delta1 * delta2) / (d1sq + 2.0 * d2sq + delta1 * delta2 + eps2)
}

/// Global range of each primitive variable (order-independent min/max).
pub fn variable_ranges(prim: &[Primitive]) -> [f64; 5] {
    let (lo, hi) = prim
        .par_iter()
        .fold(
            || ([f64::INFINITY; 5], [f64::NEG_INFINITY; 5]),
            |(mut lo, mut hi), w| {
                for k in 0..5 {
                    lo[k] = lo[k].min(w[k]);
                    hi[k] = hi[k].max(w[k]);
                }
                (lo, hi)
            },
        )
        .reduce(
            || ([f64::INFINITY; 5], [f64::NEG_INFINITY; 5]),
            |(mut lo, mut hi), (l2, h2)| {
                for k in 0..5 {
                    lo[k] = lo[k].min(l2[k]);
                    hi[k] = hi[k].max(h2[k]);
                }
                (lo, hi)
            },
        );
    let mut range = [0.0; 5];
    for k in 0..5 {
        range[k] = (hi[k] - lo[k]).max(0.0);
    }
    range
}

/// Limiter value per node and variable.
pub fn limit(
    limiter: Limiter,
    dual: &DualMesh,
    prim: &[Primitive],
    grad: &[Gradient],
    out: &mut [[f64; 5]],
) {
    let eps2 = match limiter {
        Limiter::None => {
            out.par_iter_mut().for_each(|phi| *phi = [1.0; 5]);
            return;
        }
        Limiter::BarthJespersen => [0.0; 5],
        Limiter::Venkatakrishnan { k } => {
            let range = variable_ranges(prim);
            // A floor keeps the threshold finite when a variable is uniform.
            range.map(|r| (k * r).powi(2) + 1e-30)
        }
    };
    out.par_iter_mut().enumerate().for_each(|(i, phi)| {
        let mut lo = prim[i];
        let mut hi = prim[i];
        let nbs = dual.neighbours_of(i);
        for nb in nbs {
            let w = &prim[nb.node as usize];
            for k in 0..5 {
                lo[k] = lo[k].min(w[k]);
                hi[k] = hi[k].max(w[k]);
            }
        }
        *phi = [1.0; 5];
        for nb in nbs {
            let half = sub(dual.nodes[nb.node as usize], dual.nodes[i]).map(|v| 0.5 * v);
            for k in 0..5 {
                let delta2 = dot(grad[i][k], half);
                if delta2.abs() < 1e-300 {
                    continue;
                }
                let delta1 = if delta2 > 0.0 {
                    hi[k] - prim[i][k]
                } else {
                    lo[k] - prim[i][k]
                };
                let value = match limiter {
                    Limiter::BarthJespersen => (delta1 / delta2).min(1.0),
                    _ => venkatakrishnan(delta1, delta2, eps2[k]),
                };
                phi[k] = phi[k].min(value.max(0.0));
            }
        }
    });
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::structured::WedgeSlab;

    // Reference: least squares reproduces linear fields exactly.
    #[test]
    fn linear_field_gradient_is_exact() {
        let mesh = WedgeSlab {
            wedge_angle: 10f64.to_radians(),
            upstream_length: 0.3,
            ramp_length: 0.6,
            height: 0.8,
            thickness: 0.1,
            nx: 8,
            nz: 6,
        }
        .mesh()
        .unwrap();
        let dual = DualMesh::new(&mesh).unwrap();
        let prim: Vec<Primitive> = dual
            .nodes
            .iter()
            .map(|x| [1.0 + x[0], 2.0 * x[1], -x[2], 0.5, 3.0 + x[0] - x[2]])
            .collect();
        let ls = LeastSquares::new(&dual);
        let mut g = vec![[[0.0; 3]; 5]; prim.len()];
        ls.gradients(&dual, &prim, &mut g);
        for gi in &g {
            let exact = [
                [1.0, 0.0, 0.0],
                [0.0, 2.0, 0.0],
                [0.0, 0.0, -1.0],
                [0.0; 3],
                [1.0, 0.0, -1.0],
            ];
            for k in 0..5 {
                for d in 0..3 {
                    assert!((gi[k][d] - exact[k][d]).abs() < 1e-9);
                }
            }
        }
        // Limiter values are bounded by construction (property check).
        let mut phi = vec![[0.0; 5]; prim.len()];
        limit(Limiter::BarthJespersen, &dual, &prim, &g, &mut phi);
        assert!(phi.iter().flatten().all(|v| (0.0..=1.0).contains(v)));
    }
}
