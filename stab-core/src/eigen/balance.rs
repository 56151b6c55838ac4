//! Diagonal balancing (Parlett & Reinsch 1969, as in EISPACK `balanc` and the
//! scaling half of LAPACK `dgebal`).
//!
//! Finds D = diag(2^k_i) so that `D^-1 A D` has rows and columns of similar
//! off-diagonal 1-norm. Powers of the radix make the similarity exact in
//! floating point, and it shrinks the norm the QR rounding errors scale with.
//! The permutation step of `dgebal` (isolating eigenvalues of rows/columns that
//! are zero off the diagonal) is not implemented: QR deflates those rows
//! itself, at the cost of a few iterations.

use super::access::{at, put, safe_min, set, ulp};
use crate::Scalar;
use nalgebra::SMatrix;

/// Sweeps over all rows before balancing gives up. Balancing is only a
/// conditioning heuristic, so stopping early is safe (any D is a valid
/// similarity); the bound just keeps the loop finite.
const MAX_SWEEPS: u32 = 64;
/// Bound on the radix steps for one row; far above the exponent range.
const MAX_RADIX_STEPS: u32 = 2200;
/// A rescaling is kept only if it reduces c + r below this fraction.
const IMPROVEMENT: f64 = 0.95;

/// Balances `a` in place and returns the diagonal of D (`a <- D^-1 a D`).
pub(super) fn balance<T: Scalar, const N: usize>(a: &mut SMatrix<T, N, N>) -> [T; N] {
    let mut scale = [T::one(); N];
    let radix = T::lit(2.0);
    let sfmin1 = safe_min::<T>() / ulp::<T>();
    let sfmax1 = T::one() / sfmin1;
    let sfmin2 = sfmin1 * radix;
    let sfmax2 = T::one() / sfmin2;

    for _ in 0..MAX_SWEEPS {
        let mut changed = false;
        for i in 0..N {
            let (mut c, mut r) = (T::zero(), T::zero());
            let (mut ca, mut ra) = (T::zero(), T::zero());
            for k in 0..N {
                let col = at(a, k, i).abs();
                let row = at(a, i, k).abs();
                ca = ca.max(col);
                ra = ra.max(row);
                if k != i {
                    c += col;
                    r += row;
                }
            }
            if c == T::zero() || r == T::zero() {
                continue;
            }
            let s = c + r;
            let mut f = T::one();
            let mut g = r / radix;
            let mut steps = 0;
            while c < g
                && f.max(c).max(ca) < sfmax2
                && r.min(g).min(ra) > sfmin2
                && steps < MAX_RADIX_STEPS
            {
                f *= radix;
                c *= radix;
                ca *= radix;
                r /= radix;
                g /= radix;
                ra /= radix;
                steps += 1;
            }
            g = c / radix;
            while g >= r
                && r.max(ra) < sfmax2
                && f.min(c).min(g).min(ca) > sfmin2
                && steps < MAX_RADIX_STEPS
            {
                f /= radix;
                c /= radix;
                g /= radix;
                ca /= radix;
                r *= radix;
                ra *= radix;
                steps += 1;
            }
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
            for k in 0..N {
                put(a, i, k, at(a, i, k) * g);
            }
            for k in 0..N {
                put(a, k, i, at(a, k, i) * f);
            }
        }
        if !changed {
            break;
        }
    }
    scale
}
