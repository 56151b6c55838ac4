//! Householder reduction to upper Hessenberg form (as LAPACK `dgehd2`), with
//! the orthogonal factor accumulated explicitly (as `dorghr` would).

use super::access::{at, get, hypot, norm2, put, safe_min, set, sign, ulp};
use crate::Scalar;
use nalgebra::SMatrix;

/// Bound on the rescaling steps for a tiny reflector (LAPACK `dlarfg` uses 20).
const MAX_RESCALE: u32 = 20;

/// An elementary reflector `H = I - tau v v^T` with `v[0] = 1`.
pub(super) struct Reflector<T> {
    /// Scalar factor; zero means H = I.
    pub tau: T,
    /// The value that replaces the leading entry (`H x = beta e1`).
    pub beta: T,
}

/// Generates a reflector mapping `(alpha, tail)` to `(beta, 0)`, like LAPACK
/// `dlarfg`. On return `tail` holds `v[1..]`.
pub(super) fn reflector<T: Scalar>(alpha: T, tail: &mut [T]) -> Reflector<T> {
    let mut xnorm = norm2(tail);
    if xnorm == T::zero() {
        return Reflector {
            tau: T::zero(),
            beta: alpha,
        };
    }
    let mut alpha = alpha;
    let mut beta = -sign(hypot(alpha, xnorm), alpha);
    let safmin = safe_min::<T>() / ulp::<T>();
    let mut rescales = 0;
    if beta.abs() < safmin {
        // The norm is near underflow: rescale so tau and v stay accurate.
        let inv = T::one() / safmin;
        while beta.abs() < safmin && rescales < MAX_RESCALE {
            tail.iter_mut().for_each(|x| *x *= inv);
            beta *= inv;
            alpha *= inv;
            rescales += 1;
        }
        xnorm = norm2(tail);
        beta = -sign(hypot(alpha, xnorm), alpha);
    }
    let tau = (beta - alpha) / beta;
    let factor = T::one() / (alpha - beta);
    tail.iter_mut().for_each(|x| *x *= factor);
    for _ in 0..rescales {
        beta *= safmin;
    }
    Reflector { tau, beta }
}

/// Reduces `h` to upper Hessenberg form `Q^T h Q` in place, multiplying `q`
/// (if given) on the right by the reflectors.
pub(super) fn reduce<T: Scalar, const N: usize>(
    h: &mut SMatrix<T, N, N>,
    mut q: Option<&mut SMatrix<T, N, N>>,
) {
    let mut v = [T::zero(); N];
    for k in 0..N.saturating_sub(2) {
        // v occupies rows k+1..N; v[k+1] = 1 implicitly.
        for i in k + 2..N {
            set(&mut v, i, at(h, i, k));
        }
        let alpha = at(h, k + 1, k);
        let Some(tail) = v.get_mut(k + 2..N) else {
            continue;
        };
        let refl = reflector(alpha, tail);
        set(&mut v, k + 1, T::one());
        put(h, k + 1, k, refl.beta);
        for i in k + 2..N {
            put(h, i, k, T::zero());
        }
        if refl.tau == T::zero() {
            continue;
        }
        let tau = refl.tau;
        // Left: rows k+1..N of columns k+1..N.
        for j in k + 1..N {
            let s = (k + 1..N).fold(T::zero(), |s, i| s + get(&v, i) * at(h, i, j));
            let ts = tau * s;
            for i in k + 1..N {
                put(h, i, j, at(h, i, j) - ts * get(&v, i));
            }
        }
        // Right: all rows, columns k+1..N.
        apply_right(h, &v, k + 1, tau);
        if let Some(q) = q.as_deref_mut() {
            apply_right(q, &v, k + 1, tau);
        }
    }
}

/// `m <- m (I - tau v v^T)` where v is nonzero only in `first..N`.
fn apply_right<T: Scalar, const N: usize>(
    m: &mut SMatrix<T, N, N>,
    v: &[T; N],
    first: usize,
    tau: T,
) {
    for i in 0..N {
        let s = (first..N).fold(T::zero(), |s, j| s + at(m, i, j) * get(v, j));
        let ts = tau * s;
        for j in first..N {
            put(m, i, j, at(m, i, j) - ts * get(v, j));
        }
    }
}
