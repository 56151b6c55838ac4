//! Multilinear interpolation of one grid and its partial derivatives.
//!
//! Along each axis the query is turned into a one-dimensional *stencil*: up
//! to three nodes, each with a weight for the value and a weight for the
//! slope. The three-dimensional result is the tensor product of the three
//! stencils, so value and derivatives come from one pass over at most
//! 3 x 3 x 3 nodes.
//!
//! * Strictly inside a cell `[x_i, x_i+1]` (width `h`, `t = (x - x_i)/h`):
//!   value weights `(1 - t, t)`, slope weights `(-1/h, 1/h)`, i.e. the exact
//!   slope of the multilinear interpolant within the cell.
//! * Exactly on an interior node `x_i`: value weight 1 on `x_i`; the slope is
//!   the arithmetic mean of the slopes of the two adjacent cells, weights
//!   `(-1/(2 h_l), 1/(2 h_l) - 1/(2 h_r), 1/(2 h_r))` on `x_i-1, x_i, x_i+1`.
//! * Exactly on the first or last node: the one-sided slope of the only
//!   adjacent cell.
//! * Outside the axis range: see [`super::DomainPolicy`]. Clamping evaluates
//!   at the edge node (value and one-sided edge slope); extrapolation uses the
//!   edge cell's weights with `t < 0` or `t > 1`.

use super::error::TableError;
use super::grid::{Axis, GridView};
use super::{AxisId, DomainPolicy, Variable, COEFFICIENT_COUNT};
use crate::Scalar;

#[derive(Debug, Clone, Copy)]
struct StencilNode<T> {
    index: usize,
    value_weight: T,
    slope_weight: T,
}

/// Nodes and weights along one axis.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Stencil<T> {
    nodes: [StencilNode<T>; 3],
    len: usize,
}

impl<T: Scalar> Stencil<T> {
    fn nodes(&self) -> &[StencilNode<T>] {
        self.nodes.get(..self.len).unwrap_or(&[])
    }

    /// No nodes yet: a place for [`place`] to write to.
    pub fn unplaced() -> Self {
        Self {
            nodes: [StencilNode {
                index: 0,
                value_weight: T::zero(),
                slope_weight: T::zero(),
            }; 3],
            len: 0,
        }
    }

    fn new(nodes: &[(usize, T, T)]) -> Self {
        let mut stencil = Self::unplaced();
        for (slot, &(index, value_weight, slope_weight)) in stencil.nodes.iter_mut().zip(nodes) {
            *slot = StencilNode {
                index,
                value_weight,
                slope_weight,
            };
            stencil.len += 1;
        }
        stencil
    }
}

/// Axis value `index` in the evaluation type.
fn node<T: Scalar>(axis: &Axis<'_>, index: usize) -> Result<T, TableError> {
    axis.get(index)
        .map(T::lit)
        .ok_or(TableError::Malformed("stencil index outside its axis"))
}

/// `1 / (x_hi - x_lo)` for neighbouring axis values, rejecting cells that
/// collapse in type `T`.
fn inverse_width<T: Scalar>(x_lo: T, x_hi: T, id: AxisId) -> Result<T, TableError> {
    let width = x_hi - x_lo;
    if width > T::zero() {
        Ok(T::one() / width)
    } else {
        Err(TableError::AxisNotIncreasing { axis: id })
    }
}

/// Linear stencil of the cell `lo..=lo + 1` whose axis values are `x_lo`
/// and `x_hi`. (Callers pass the values they already converted: on an f32
/// target every conversion of a stored f64 axis value is a software call.)
fn cell_stencil<T: Scalar>(
    lo: usize,
    x_lo: T,
    x_hi: T,
    x: T,
    id: AxisId,
) -> Result<Stencil<T>, TableError> {
    let inv = inverse_width(x_lo, x_hi, id)?;
    let t = (x - x_lo) * inv;
    Ok(Stencil::new(&[(lo, T::one() - t, -inv), (lo + 1, t, inv)]))
}

fn node_stencil<T: Scalar>(
    axis: &Axis<'_>,
    at: usize,
    id: AxisId,
) -> Result<Stencil<T>, TableError> {
    let last = axis.len().saturating_sub(1);
    if at == 0 {
        let inv = inverse_width(node::<T>(axis, 0)?, node::<T>(axis, 1)?, id)?;
        Ok(Stencil::new(&[(0, T::one(), -inv), (1, T::zero(), inv)]))
    } else if at >= last {
        let inv = inverse_width(node::<T>(axis, last - 1)?, node::<T>(axis, last)?, id)?;
        Ok(Stencil::new(&[
            (last - 1, T::zero(), -inv),
            (last, T::one(), inv),
        ]))
    } else {
        let half = T::lit(0.5);
        let x_at = node::<T>(axis, at)?;
        let left = inverse_width(node::<T>(axis, at - 1)?, x_at, id)? * half;
        let right = inverse_width(x_at, node::<T>(axis, at + 1)?, id)? * half;
        Ok(Stencil::new(&[
            (at - 1, T::zero(), -left),
            (at, T::one(), left - right),
            (at + 1, T::zero(), right),
        ]))
    }
}

/// Builds the stencil for `x` on `axis` (at least two points) under
/// `policy` into `stencil`; returns whether `x` was out of domain. (Written
/// in place, as the other stencil and sample functions here: on a
/// Cortex-M4 every move out of a `Result` is a `memcpy`.)
pub(crate) fn place<T: Scalar>(
    axis: &Axis<'_>,
    x: T,
    policy: DomainPolicy,
    id: AxisId,
    stencil: &mut Stencil<T>,
) -> Result<bool, TableError> {
    let points = axis.len();
    if points < 2 {
        return Err(TableError::AxisTooShort { axis: id, points });
    }
    let last = points - 1;
    let first_value = node::<T>(axis, 0)?;
    let last_value = node::<T>(axis, last)?;
    let below = x < first_value;
    let above = x > last_value;
    if below || above {
        *stencil = match policy {
            DomainPolicy::Error => {
                return Err(TableError::OutOfDomain {
                    variable: id.variable,
                    value: x.widen(),
                    min: axis.min(),
                    max: axis.max(),
                })
            }
            DomainPolicy::ClampAndFlag => node_stencil(axis, if below { 0 } else { last }, id)?,
            DomainPolicy::ExtrapolateAndFlag if below => {
                cell_stencil(0, first_value, node::<T>(axis, 1)?, x, id)?
            }
            DomainPolicy::ExtrapolateAndFlag => {
                cell_stencil(last - 1, node::<T>(axis, last - 1)?, last_value, x, id)?
            }
        };
        return Ok(true);
    }
    if x == last_value {
        *stencil = node_stencil(axis, last, id)?;
        return Ok(false);
    }
    // Bisection keeping x_lo <= x < x_hi; it halves the bracket each step,
    // so it ends after at most log2(MAX_AXIS_POINTS) iterations.
    let (mut lo, mut hi) = (0, last);
    let (mut lo_value, mut hi_value) = (first_value, last_value);
    while hi - lo > 1 {
        let mid = lo + (hi - lo) / 2;
        let mid_value = node::<T>(axis, mid)?;
        if mid_value <= x {
            lo = mid;
            lo_value = mid_value;
        } else {
            hi = mid;
            hi_value = mid_value;
        }
    }
    *stencil = if x == lo_value {
        node_stencil(axis, lo, id)?
    } else {
        cell_stencil(lo, lo_value, hi_value, x, id)?
    };
    Ok(false)
}

/// Interpolated coefficients of one grid and their slopes along its axes.
#[derive(Debug, Clone, Copy)]
pub(crate) struct GridSample<T> {
    pub value: [T; COEFFICIENT_COUNT],
    /// Partial derivatives along Mach, alpha, and beta/deflection.
    pub slopes: [[T; COEFFICIENT_COUNT]; 3],
    /// Interpolated sigma, if the grid has a sigma block.
    pub sigma: Option<[T; COEFFICIENT_COUNT]>,
}

impl<T: Scalar> GridSample<T> {
    /// All zeros, no sigma: a place for [`sample`] to write to.
    pub fn zeroed() -> Self {
        let zero = [T::zero(); COEFFICIENT_COUNT];
        Self {
            value: zero,
            slopes: [zero; 3],
            sigma: None,
        }
    }
}

fn accumulate<T: Scalar>(
    sum: &mut [T; COEFFICIENT_COUNT],
    weight: T,
    node: &[f32; COEFFICIENT_COUNT],
) {
    for (acc, &v) in sum.iter_mut().zip(node) {
        *acc += weight * T::lit(f64::from(v));
    }
}

/// Adds one node's coefficients (`stored`: its little-endian f32 bytes) to
/// the value and the three slopes at once, decoding each coefficient once
/// (each sum still gets its terms in node order).
#[inline(always)]
fn accumulate_with_slopes<T: Scalar>(
    out: &mut GridSample<T>,
    value_weight: T,
    slope_weights: [T; 3],
    stored: &[u8],
) {
    let [w_mach, w_alpha, w_third] = slope_weights;
    let [s_mach, s_alpha, s_third] = &mut out.slopes;
    let sums = out
        .value
        .iter_mut()
        .zip(s_mach.iter_mut())
        .zip(s_alpha.iter_mut())
        .zip(s_third.iter_mut());
    for ((((value, mach), alpha), third), bytes) in sums.zip(stored.chunks_exact(4)) {
        let raw: [u8; 4] = bytes.try_into().unwrap_or_default();
        let v = T::lit(f64::from(f32::from_le_bytes(raw)));
        *value += value_weight * v;
        *mach += w_mach * v;
        *alpha += w_alpha * v;
        *third += w_third * v;
    }
}

/// Tensor-product evaluation of `grid` over the three axis stencils.
///
/// A node takes part when any of its value or slope weights is non-zero;
/// such a node must be valid, otherwise the evaluation fails with
/// [`TableError::InvalidCell`] naming it. Sigma is interpolated with the
/// absolute value weights, which inside the domain is ordinary multilinear
/// interpolation and under extrapolation grows instead of turning negative.
pub(crate) fn sample<T: Scalar>(
    grid: &GridView<'_>,
    stencils: &[Stencil<T>; 3],
    out: &mut GridSample<T>,
) -> Result<(), TableError> {
    let zero = [T::zero(); COEFFICIENT_COUNT];
    out.value = zero;
    out.slopes = [zero; 3];
    out.sigma = grid.has_sigma().then_some(zero);
    let [s_mach, s_alpha, s_third] = stencils;
    let [mach_points, alpha_points, third_points] = grid.points();
    for a in s_mach.nodes() {
        for b in s_alpha.nodes() {
            let row = (a.index * alpha_points + b.index) * third_points;
            // The (Mach, alpha) factors of the four weights, shared by the
            // row (same products, same order as weighting each node whole).
            let ab_value = a.value_weight * b.value_weight;
            let ab_mach = a.slope_weight * b.value_weight;
            let ab_alpha = a.value_weight * b.slope_weight;
            let row_on_grid = a.index < mach_points && b.index < alpha_points;
            for c in s_third.nodes() {
                let value_weight = ab_value * c.value_weight;
                let slope_weights = [
                    ab_mach * c.value_weight,
                    ab_alpha * c.value_weight,
                    ab_value * c.slope_weight,
                ];
                let [w_mach, w_alpha, w_third] = slope_weights;
                if value_weight == T::zero()
                    && w_mach == T::zero()
                    && w_alpha == T::zero()
                    && w_third == T::zero()
                {
                    continue;
                }
                let indices = [a.index, b.index, c.index];
                let node = (row_on_grid && c.index < third_points).then_some(row + c.index);
                let Some(stored) = node.and_then(|node| grid.valid_value_bytes(node)) else {
                    return Err(grid.unreadable_node(indices));
                };
                accumulate_with_slopes(out, value_weight, slope_weights, stored);
                if let Some(sigma_sum) = out.sigma.as_mut() {
                    if let Some(sigma) = grid.sigma_at(indices)? {
                        accumulate(sigma_sum, value_weight.abs(), &sigma);
                    }
                }
            }
        }
    }
    Ok(())
}

/// The placements of a query on the clean grid, for [`place_all`] on the
/// surface grids: `shared[k]` says whether the grid's axis k (0 Mach,
/// 1 alpha) stores the same values as the clean grid's (see
/// [`super::Table::parse`]).
pub(crate) struct CleanPlacements<'s, T> {
    pub stencils: &'s [Stencil<T>; 3],
    pub flags: &'s [bool; 3],
    pub shared: [bool; 2],
}

/// The three stencils of `grid` for the query `coordinates` (Mach, alpha,
/// beta or deflection), and whether each coordinate was out of domain.
///
/// Where `clean` says an axis stores the same values as the clean grid's,
/// its placement there is taken over instead of searching the axis again:
/// a placement depends on nothing but the axis values, the coordinate and
/// the policy.
pub(crate) fn place_all<T: Scalar>(
    grid: &GridView<'_>,
    coordinates: [T; 3],
    policy: DomainPolicy,
    clean: Option<&CleanPlacements<'_, T>>,
    stencils: &mut [Stencil<T>; 3],
) -> Result<[bool; 3], TableError> {
    let [mach_axis, alpha_axis, third_axis] = grid.axes.as_array();
    let [mach_variable, alpha_variable, third_variable] = super::format::grid_variables(grid.id);
    let [mach, alpha, third] = coordinates;
    let id = |variable| AxisId {
        grid: grid.id,
        variable,
    };
    let reused = |k: usize| {
        let clean = clean.filter(|clean| clean.shared.get(k).copied().unwrap_or(false))?;
        Some((clean.stencils.get(k)?, *clean.flags.get(k)?))
    };
    let [s_mach, s_alpha, s_third] = stencils;
    let f_mach = place_or_reuse(
        &mach_axis,
        mach,
        policy,
        id(mach_variable),
        reused(0),
        s_mach,
    )?;
    let f_alpha = place_or_reuse(
        &alpha_axis,
        alpha,
        policy,
        id(alpha_variable),
        reused(1),
        s_alpha,
    )?;
    let f_third = place_or_reuse(
        &third_axis,
        third,
        policy,
        id(third_variable),
        None,
        s_third,
    )?;
    Ok([f_mach, f_alpha, f_third])
}

/// `known` if given, else the placement of `x` on `axis`, into `stencil`;
/// returns whether `x` was out of domain.
#[inline(never)]
fn place_or_reuse<T: Scalar>(
    axis: &Axis<'_>,
    x: T,
    policy: DomainPolicy,
    id: AxisId,
    known: Option<(&Stencil<T>, bool)>,
    stencil: &mut Stencil<T>,
) -> Result<bool, TableError> {
    match known {
        Some((placed, out_of_domain)) => {
            *stencil = *placed;
            Ok(out_of_domain)
        }
        None => place(axis, x, policy, id, stencil),
    }
}

/// Checks a query variable for NaN and infinity.
pub(crate) fn check_finite<T: Scalar>(x: T, variable: Variable) -> Result<T, TableError> {
    if x.is_finite_value() {
        Ok(x)
    } else {
        Err(TableError::NonFiniteQuery { variable })
    }
}
