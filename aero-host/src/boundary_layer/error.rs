//! Typed errors of the boundary-layer solver.

use thiserror::Error;

/// Everything that can stop [`super::solve_boundary_layer`] before it produces
/// a solution. Each variant names the offending field of the input.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum BoundaryLayerError {
    /// The surface has no nodes or no triangles.
    #[error("surface flow is empty: {field} has no entries")]
    EmptySurface {
        /// `nodes` or `triangles`.
        field: &'static str,
    },
    /// A per-node or per-triangle array has the wrong length.
    #[error("surface flow field `{field}` has {found} entries, expected {expected}")]
    LengthMismatch {
        /// Field name in `SurfaceFlow`.
        field: &'static str,
        /// Length required by `nodes` / `triangles`.
        expected: usize,
        /// Length found.
        found: usize,
    },
    /// A value is NaN or infinite.
    #[error("surface flow field `{field}` entry {index} is not finite")]
    NonFinite {
        /// Field name in `SurfaceFlow`.
        field: &'static str,
        /// Entry index.
        index: usize,
    },
    /// A value that must be strictly positive is not (density, pressure, ...).
    #[error("surface flow field `{field}` entry {index} must be > 0, found {value}")]
    NonPositive {
        /// Field name.
        field: &'static str,
        /// Entry index.
        index: usize,
        /// Offending value.
        value: f64,
    },
    /// A triangle references a node index outside `nodes`.
    #[error("triangle {triangle} references node {node}, but there are only {node_count} nodes")]
    NodeIndexOutOfRange {
        /// Triangle index.
        triangle: usize,
        /// Offending node index.
        node: u32,
        /// Number of nodes.
        node_count: usize,
    },
    /// A triangle has (near) zero area.
    #[error("triangle {triangle} is degenerate (area {area:e} m^2)")]
    DegenerateTriangle {
        /// Triangle index.
        triangle: usize,
        /// Its area.
        area: f64,
    },
    /// A setting is out of its valid range.
    #[error("boundary_layer setting `{field}` is invalid: {reason}")]
    InvalidSetting {
        /// Setting name as written in the `[boundary_layer]` table.
        field: &'static str,
        /// Why it was rejected.
        reason: String,
    },
}
