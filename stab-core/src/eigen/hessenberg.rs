//! Householder reduction to upper Hessenberg form (as LAPACK `dgehd2`), with
//! the orthogonal factor accumulated explicitly (as `dorghr` would).

use super::access::{at, column, hypot, norm2, put, safe_min, set, sign, ulp};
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

/// Reduces the window `ilo..=ihi` of `h` to upper Hessenberg form
/// `Q^T h Q` in place (the rest is already triangular after balancing),
/// multiplying `q` (if given) on the right by the reflectors.
pub(super) fn reduce<T: Scalar, const N: usize>(
    h: &mut SMatrix<T, N, N>,
    mut q: Option<&mut SMatrix<T, N, N>>,
    ilo: usize,
    ihi: usize,
) {
    let end = (ihi + 1).min(N);
    let mut v = [T::zero(); N];
    for k in ilo..end.saturating_sub(2) {
        // v occupies rows k+1..end; v[k+1] = 1 implicitly. Copying the whole
        // column (a fixed length) compiles to a few loads and stores, where
        // the variable-length part became a `memcpy` call; the entries
        // outside k+2..end are never read.
        if let Ok(column) = <&[T; N]>::try_from(column(h, k)) {
            v = *column;
        }
        let alpha = at(h, k + 1, k);
        let Some(tail) = v.get_mut(k + 2..end) else {
            continue;
        };
        let refl = reflector(alpha, tail);
        set(&mut v, k + 1, T::one());
        put(h, k + 1, k, refl.beta);
        for i in k + 2..end {
            put(h, i, k, T::zero());
        }
        if refl.tau == T::zero() {
            continue;
        }
        let window = k + 1..end;
        let tau = refl.tau;
        // Left: rows k+1..end, every column right of k, two columns at a
        // time (each column's sum still runs down its rows in order).
        let v_window = v.get(window.clone()).unwrap_or(&[]);
        let right_of_k = h.data.0.get_mut(k + 1..).unwrap_or_default();
        let mut pairs = right_of_k.chunks_exact_mut(2);
        for pair in pairs.by_ref() {
            if let [c0, c1] = pair {
                if let (Some(p0), Some(p1)) =
                    (c0.get_mut(window.clone()), c1.get_mut(window.clone()))
                {
                    reflect_two_columns(p0, p1, v_window, tau);
                }
            }
        }
        for column in pairs.into_remainder() {
            if let Some(part) = column.get_mut(window.clone()) {
                let s = part
                    .iter()
                    .zip(v_window)
                    .fold(T::zero(), |s, (&x, &vi)| s + vi * x);
                let ts = tau * s;
                part.iter_mut()
                    .zip(v_window)
                    .for_each(|(x, &vi)| *x -= ts * vi);
            }
        }
        // Right: all rows (below the window they are zero in these columns,
        // so the update leaves them unchanged).
        apply_right(h, &v, window.clone(), tau);
        if let Some(q) = q.as_deref_mut() {
            apply_right(q, &v, window, tau);
        }
    }
}

/// `[x0 x1] <- (I - tau v v^T) [x0 x1]` for two column parts of v's length.
fn reflect_two_columns<T: Scalar>(x0: &mut [T], x1: &mut [T], v: &[T], tau: T) {
    let (mut s0, mut s1) = (T::zero(), T::zero());
    for ((&a, &b), &vi) in x0.iter().zip(x1.iter()).zip(v) {
        s0 += vi * a;
        s1 += vi * b;
    }
    let (ts0, ts1) = (tau * s0, tau * s1);
    for ((a, b), &vi) in x0.iter_mut().zip(x1.iter_mut()).zip(v) {
        *a -= ts0 * vi;
        *b -= ts1 * vi;
    }
}

/// `m <- m (I - tau v v^T)` where v lives in `cols`.
///
/// First `w = m v`, each `w[i]` summed over the columns in increasing order
/// (as a row-wise dot product would), then `m[:, j] -= (tau w) v[j]`. Both
/// passes take whole columns two at a time, so each `w[i]` is loaded and
/// stored once per pair of columns.
fn apply_right<T: Scalar, const N: usize>(
    m: &mut SMatrix<T, N, N>,
    v: &[T; N],
    cols: core::ops::Range<usize>,
    tau: T,
) {
    let v_cols = v.get(cols.clone()).unwrap_or(&[]);
    let Some(columns) = m.data.0.get_mut(cols) else {
        return;
    };
    let mut w = [T::zero(); N];
    let pairs = columns.chunks_exact(2).zip(v_cols.chunks_exact(2));
    for (pair, vs) in pairs {
        if let ([c0, c1], [v0, v1]) = (pair, vs) {
            for ((wi, &x0), &x1) in w.iter_mut().zip(c0).zip(c1) {
                *wi = *wi + x0 * *v0 + x1 * *v1;
            }
        }
    }
    let single = columns.chunks_exact(2).remainder().iter();
    for (c0, v0) in single.zip(v_cols.chunks_exact(2).remainder()) {
        for (wi, &x0) in w.iter_mut().zip(c0) {
            *wi += x0 * *v0;
        }
    }
    w.iter_mut().for_each(|wi| *wi *= tau);
    let mut pairs = columns.chunks_exact_mut(2);
    for (pair, vs) in pairs.by_ref().zip(v_cols.chunks_exact(2)) {
        if let ([c0, c1], [v0, v1]) = (pair, vs) {
            for ((x0, x1), &twi) in c0.iter_mut().zip(c1.iter_mut()).zip(&w) {
                *x0 -= twi * *v0;
                *x1 -= twi * *v1;
            }
        }
    }
    let single = pairs.into_remainder().iter_mut();
    for (c0, v0) in single.zip(v_cols.chunks_exact(2).remainder()) {
        for (x0, &twi) in c0.iter_mut().zip(&w) {
            *x0 -= twi * *v0;
        }
    }
}
