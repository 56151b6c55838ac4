//! Balancing (Parlett & Reinsch 1969, as EISPACK `balanc` and LAPACK
//! `dgebal` with JOB = 'B').
//!
//! 1. Permutation: rows that are zero off the diagonal (within the active
//!    window) are swapped to the bottom, columns likewise to the top. Their
//!    diagonal entries are then eigenvalues, isolated exactly, and QR only
//!    runs on the window `ilo..=ihi`. Without this step a zero row plus a
//!    zero column (a defective zero eigenvalue) would cost sqrt(eps) accuracy.
//! 2. Scaling: the Parlett-Reinsch iteration for D = diag(2^k_i) on the
//!    window so that row i and column i of `D^-1 A D` have similar norms.
//!    Powers of the radix make the similarity exact in floating point, and it
//!    shrinks the norm that QR rounding errors scale with. The norms are 2-norms
//!    including the diagonal, as LAPACK >= 3.5 `dgebal` (after James, Langou &
//!    Lowery 2014): the classical off-diagonal 1-norms over-scale matrices
//!    with extreme entry ratios and ruin their eigenvector residuals (measured:
//!    254 vs 230 of 300 such matrices with residual > 100 eps; LAPACK 229).

use super::access::{
    at, column, norm2_and_max_of, plain_norm2, put, safe_min, set, swap_slots, ulp,
};
use crate::Scalar;
use nalgebra::SMatrix;

/// The similarity `P D` applied by [`balance`]: `h = D^-1 P^T A P D`.
#[derive(Debug, Clone, Copy)]
pub(super) struct Balancing<T, const N: usize> {
    /// Diagonal of D (one outside the window).
    pub scale: [T; N],
    /// `swap[i]`: row/column exchanged with i when i was isolated (i if none).
    pub swap: [usize; N],
    /// The window `ilo..=ihi` that still needs QR.
    pub ilo: usize,
    pub ihi: usize,
}

impl<T: Scalar, const N: usize> Balancing<T, N> {
    /// No balancing at all (QR on the whole matrix).
    pub fn identity() -> Self {
        Self {
            scale: [T::one(); N],
            swap: core::array::from_fn(|i| i),
            ilo: 0,
            ihi: N.saturating_sub(1),
        }
    }

    /// Maps `D y` (an eigenvector y of the balanced matrix, already scaled
    /// by D) to `P D y`, one of A (LAPACK `dgebak`: the scaling, then the
    /// swaps undone in reverse), for real and complex vectors alike.
    pub fn undo_swaps<E>(&self, v: &mut [E; N]) {
        let below = (0..self.ilo).rev();
        let above = self.ihi + 1..N;
        for i in below.chain(above) {
            let k = self.swap.get(i).copied().unwrap_or(i);
            swap_slots(v, i, k);
        }
    }
}

/// Sweeps over all rows before balancing gives up. Balancing is only a
/// conditioning heuristic, so stopping early is safe (any D is a valid
/// similarity); the bound just keeps the loop finite.
const MAX_SWEEPS: u32 = 64;
/// Bound on the radix steps for one row; far above the exponent range.
const MAX_RADIX_STEPS: u32 = 2200;
/// A rescaling is kept only if it reduces c + r below this fraction (dgebal).
const IMPROVEMENT: f64 = 0.95;
/// Radix steps of one leap in [`radix_factor`].
const LEAP_STEPS: u32 = 4;

/// Balances `a` in place (`a <- D^-1 P^T a P D`) and returns P, D and the window.
pub(super) fn balance<T: Scalar, const N: usize>(a: &mut SMatrix<T, N, N>) -> Balancing<T, N> {
    let mut bal = Balancing::identity();
    if N == 0 {
        return bal;
    }
    isolate_rows(a, &mut bal);
    isolate_columns(a, &mut bal);
    bal.scale = scale(a, bal.ilo, bal.ihi);
    bal
}

/// Swaps rows/columns i and j of `a`, restricted as `dgebal` does: columns
/// for rows `0..=last_row`, rows for columns `first_col..N`.
fn exchange<T: Scalar, const N: usize>(
    a: &mut SMatrix<T, N, N>,
    i: usize,
    j: usize,
    last_row: usize,
    first_col: usize,
) {
    if i == j {
        return;
    }
    for r in 0..=last_row {
        let (x, y) = (at(a, r, i), at(a, r, j));
        put(a, r, i, y);
        put(a, r, j, x);
    }
    for c in first_col..N {
        let (x, y) = (at(a, i, c), at(a, j, c));
        put(a, i, c, y);
        put(a, j, c, x);
    }
}

/// Pushes rows that are zero off the diagonal (in columns ilo..=ihi) to the
/// bottom of the window, shrinking it. Each restart shrinks ihi, so at most N.
fn isolate_rows<T: Scalar, const N: usize>(a: &mut SMatrix<T, N, N>, bal: &mut Balancing<T, N>) {
    let mut restarts = 0;
    while restarts <= N {
        restarts += 1;
        let ihi = bal.ihi;
        let isolated = (bal.ilo..=ihi)
            .rev()
            .find(|&i| (bal.ilo..=ihi).all(|j| j == i || at(a, i, j) == T::zero()));
        let Some(i) = isolated else { return };
        set(&mut bal.swap, ihi, i);
        exchange(a, i, ihi, ihi, bal.ilo);
        if ihi == bal.ilo {
            return;
        }
        bal.ihi = ihi - 1;
    }
}

/// Pushes columns that are zero off the diagonal (in rows ilo..=ihi) to the
/// top of the window. Each restart raises ilo, so at most N.
fn isolate_columns<T: Scalar, const N: usize>(a: &mut SMatrix<T, N, N>, bal: &mut Balancing<T, N>) {
    let mut restarts = 0;
    while restarts <= N && bal.ilo < bal.ihi {
        restarts += 1;
        let (ilo, ihi) = (bal.ilo, bal.ihi);
        let isolated =
            (ilo..=ihi).find(|&j| (ilo..=ihi).all(|i| i == j || at(a, i, j) == T::zero()));
        let Some(j) = isolated else { return };
        set(&mut bal.swap, ilo, j);
        exchange(a, j, ilo, ihi, ilo);
        bal.ilo = ilo + 1;
    }
}

/// Parlett-Reinsch scaling of the window `ilo..=ihi`; returns D.
fn scale<T: Scalar, const N: usize>(a: &mut SMatrix<T, N, N>, ilo: usize, ihi: usize) -> [T; N] {
    let mut scale = [T::one(); N];
    let radix = T::lit(2.0);
    let sfmin1 = safe_min::<T>() / ulp::<T>();
    let sfmax1 = T::one() / sfmin1;
    let sfmin2 = sfmin1 * radix;
    let sfmax2 = T::one() / sfmin2;

    for _ in 0..MAX_SWEEPS {
        let mut changed = false;
        for i in ilo..=ihi {
            let (c, r, ca, ra) = norms_and_largest(a, i, ilo, ihi, sfmin2);
            if c == T::zero() || r == T::zero() {
                continue;
            }
            let s = c + r;
            let (f, c, r) = radix_factor::<T, LEAP_STEPS>([c, r, ca, ra], sfmin2, sfmax2);
            if c + r >= T::lit(IMPROVEMENT) * s {
                continue;
            }
            let si = scale.get(i).copied().unwrap_or_else(T::one);
            if f < T::one() && si < T::one() && f * si <= sfmin1 {
                continue;
            }
            if f > T::one() && si > T::one() && si >= sfmax1 / f {
                continue;
            }
            set(&mut scale, i, si * f);
            changed = true;
            let g = T::one() / f;
            // Through the column arrays: a strided walk over the flat slice
            // costs several times the multiplications on a Cortex-M4.
            let columns = &mut a.data.0;
            for x in columns
                .iter_mut()
                .skip(ilo)
                .filter_map(|col| col.get_mut(i))
            {
                *x *= g;
            }
            if let Some(col) = columns.get_mut(i).and_then(|col| col.get_mut(..=ihi)) {
                col.iter_mut().for_each(|x| *x *= f);
            }
        }
        if !changed {
            break;
        }
    }
    scale
}

/// The radix power f of one row's Parlett-Reinsch step, with the column and
/// row norms it leaves (`c f`, `r / f`), from the norms and largest
/// magnitudes `[c, r, ca, ra]` of [`norms_and_largest`].
///
/// The steps are taken `LEAP` at a time (0: one at a time) while the
/// single-step loop would take all of them: its condition and guards are
/// monotone along the steps, so holding before the leap's last step they
/// hold before each, and power-of-two scaling of normal numbers is exact, so
/// the result is bit for bit that of single steps (test below).
#[inline(always)]
fn radix_factor<T: Scalar, const LEAP: u32>(
    [mut c, mut r, mut ca, mut ra]: [T; 4],
    sfmin2: T,
    sfmax2: T,
) -> (T, T, T) {
    let radix = T::lit(2.0);
    // (2^n, 2^(n - 1), n) for the leaps of n = LEAP steps, then single steps;
    // each loop tests its condition and guards at the state before its last
    // step.
    let leap = (
        T::lit(f64::from(1u32 << LEAP)),
        T::lit(f64::from(1u32 << LEAP.saturating_sub(1))),
        LEAP,
    );
    let sizes = [leap, (radix, T::one(), 1)];
    let sizes = sizes.iter().skip(usize::from(LEAP == 0));
    let mut f = T::one();
    let mut steps = 0;
    let mut g = r / radix;
    for &(factor, last, n) in sizes.clone() {
        while c * last < g / last
            && f.larger(c).larger(ca) * last < sfmax2
            && r.smaller(g).smaller(ra) / last > sfmin2
            && steps + n <= MAX_RADIX_STEPS
        {
            f *= factor;
            c *= factor;
            ca *= factor;
            r /= factor;
            g /= factor;
            ra /= factor;
            steps += n;
        }
    }
    g = c / radix;
    for &(factor, last, n) in sizes {
        while g / last >= r * last
            && r.larger(ra) * last < sfmax2
            && f.smaller(c).smaller(g).smaller(ca) / last > sfmin2
            && steps + n <= MAX_RADIX_STEPS
        {
            f /= factor;
            c /= factor;
            g /= factor;
            ca /= factor;
            r *= factor;
            ra *= factor;
            steps += n;
        }
    }
    (f, c, r)
}

/// Column and row 2-norms of index i over the window, and the largest
/// magnitudes of column i (rows `0..=ihi`) and row i (columns `ilo..N`): the
/// parts the scaling multiplies, which guard the radix steps.
///
/// When the window is the whole matrix and both norms come from
/// [`plain_norm2`] with `min(c, r) > 16 N sfmin2`, the norms themselves are
/// returned as the largest magnitudes, which leaves every guard decision as
/// it is: a largest entry never exceeds its 2-norm (`sqrt` of a sum that
/// holds its exact square), so the `larger` guards are unchanged, and during
/// the radix steps the norm the scaling divides stays above `min(c, r) / 4`,
/// so its largest entry, at least that over `sqrt(N)`, stays above `sfmin2`
/// and the `smaller` guards are unchanged too.
fn norms_and_largest<T: Scalar, const N: usize>(
    a: &SMatrix<T, N, N>,
    i: usize,
    ilo: usize,
    ihi: usize,
    sfmin2: T,
) -> (T, T, T, T) {
    // Column i is one of the column arrays; row i takes entry i of each.
    let col = column(a, i).get(..=ihi).unwrap_or(&[]);
    let row = || {
        a.data
            .0
            .iter()
            .skip(ilo)
            .map(move |col| col.get(i).copied().unwrap_or_else(T::zero))
    };
    let window = ihi + 1 - ilo;
    if ilo == 0 && window == N {
        let c = plain_norm2(col.iter().copied(), N);
        let r = plain_norm2(row(), N);
        if let (Some(c), Some(r)) = (c, r) {
            if c.smaller(r) > T::lit(16.0) * T::lit(N as f64) * sfmin2 {
                return (c, r, c, r);
            }
        }
    }
    let (c, col_window_max) = norm2_and_max_of(col.iter().skip(ilo).copied());
    let (r, row_window_max) = norm2_and_max_of(row().take(window));
    // Largest entries of the parts that the scaling multiplies: the
    // window's, found with the norms, and those outside it.
    let ca = col
        .iter()
        .take(ilo)
        .fold(col_window_max, |m, x| m.larger(x.abs()));
    let ra = row()
        .skip(window)
        .fold(row_window_max, |m, x| m.larger(x.abs()));
    (c, r, ca, ra)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Leaps give single steps' bits. Reference: `radix_factor` with
    /// `LEAP = 0` (one step at a time, the loop as EISPACK and LAPACK run
    /// it). Norm pairs over 2^-1000 to 2^1000 (f64) and 2^-120 to 2^120
    /// (f32), with largest magnitudes at and below the norms, cover both
    /// loops, the guards (extreme ratios stop on sfmin2 / sfmax2, about
    /// 2^-967 and 2^-102) and rows needing no step.
    #[test]
    fn radix_leaps_reproduce_single_steps_bit_for_bit() {
        fn check<T: Scalar + core::fmt::Debug>(span: i32, stride: usize) {
            let sfmin1 = safe_min::<T>() / ulp::<T>();
            let sfmin2 = sfmin1 * T::lit(2.0);
            let sfmax2 = T::one() / sfmin2;
            let value = |k: i32, m: f64| T::lit(libm::ldexp(m, k));
            let mut compared = 0;
            for kc in (-span..=span).step_by(stride) {
                for kr in (-span..=span).step_by(stride + 2) {
                    for (mc, mr) in [(1.0, 1.0), (1.37, 0.71), (0.93, 1.91)] {
                        let (c, r) = (value(kc, mc), value(kr, mr));
                        let norms = [c, r, c * T::lit(0.6), r * T::lit(0.3)];
                        let leaps = radix_factor::<T, LEAP_STEPS>(norms, sfmin2, sfmax2);
                        let single = radix_factor::<T, 0>(norms, sfmin2, sfmax2);
                        assert_eq!(leaps, single, "c {c:?}, r {r:?}");
                        compared += 1;
                    }
                }
            }
            assert!(compared > 1000);
        }
        check::<f64>(1000, 23);
        check::<f32>(120, 3);
    }
}
