//! Right eigenvectors from the real Schur form (the method of LAPACK
//! `dtrevc`, right vectors, back-transformed).
//!
//! For each eigenvalue lambda of the quasi-triangular T, `(T - lambda I) x = 0`
//! is solved by back-substitution over the 1x1 and 2x2 diagonal blocks above
//! it, in real arithmetic for a real lambda and in complex arithmetic for a
//! complex pair (one code over [`Entry`]). As in `dtrevc`:
//! * a pivot smaller than `smin = max(eps |lambda|, smlnum)` is replaced by
//!   `smin`, so repeated or defective eigenvalues still give finite (nearly
//!   parallel) vectors instead of dividing by zero;
//! * the partial solution is rescaled whenever a division or a column update
//!   could overflow (the scale is irrelevant, vectors are normalised at the
//!   end).
//!
//! Then `v = P D Q x` (Schur vectors, then balancing), normalised to unit 2-norm
//! with its largest component real and positive, the normalisation `dgeev`
//! uses. This part too runs in real arithmetic for a real lambda (about half
//! of the modes), and for a complex one applies the real Q and D to the real
//! and imaginary parts of x in turn, with the same real kernel.

use super::access::{at, cadd, column, cscale, get, set, slot, small_number, ulp, Entry};
use super::balance::Balancing;
use crate::Scalar;
use nalgebra::{Complex, SMatrix};

/// Thresholds shared by all back-substitutions of one matrix.
#[derive(Debug, Clone, Copy)]
struct Limits<T> {
    smlnum: T,
    bignum: T,
}

/// Computes all right eigenvectors (columns of `out`) from Schur form `t`,
/// Schur vectors `q` and the balancing `d`.
pub(super) fn eigenvectors<T: Scalar, const N: usize>(
    t: &SMatrix<T, N, N>,
    q: &SMatrix<T, N, N>,
    d: &Balancing<T, N>,
    out: &mut SMatrix<Complex<T>, N, N>,
) {
    let ulp = ulp::<T>();
    let smlnum = small_number::<T>(N);
    let limits = Limits {
        smlnum,
        bignum: (T::one() - ulp) / smlnum,
    };
    // 1-norms of the strictly upper part of each column, for overflow checks.
    let mut col_norm = [T::zero(); N];
    for (j, cn) in col_norm.iter_mut().enumerate() {
        *cn = (0..j).fold(T::zero(), |s, r| s + at(t, r, j).abs());
    }
    let mut k = 0;
    while k < N {
        if k + 1 < N && at(t, k + 1, k) != T::zero() {
            let mut x = [Complex::from_real(T::zero()); N];
            solve_pair(t, k, &col_norm, limits, &mut x);
            let v = complex_vector(q, d, &x, k + 1);
            for (r, vr) in v.iter().enumerate() {
                put_c(out, r, k, *vr);
                put_c(out, r, k + 1, vr.conjugate());
            }
            k += 2;
        } else {
            let mut x = [T::zero(); N];
            solve_real(t, k, &col_norm, limits, &mut x);
            let v = real_vector(q, d, &x, k);
            for (r, vr) in v.iter().enumerate() {
                put_c(out, r, k, vr.to_complex());
            }
            k += 1;
        }
    }
}

fn put_c<T: Scalar, const N: usize>(
    m: &mut SMatrix<Complex<T>, N, N>,
    r: usize,
    c: usize,
    v: Complex<T>,
) {
    if let Some(e) = m.get_mut((r, c)) {
        *e = v;
    }
}

/// Eigenvector of T for the real eigenvalue `t[k][k]`, in real arithmetic.
fn solve_real<T: Scalar, const N: usize>(
    t: &SMatrix<T, N, N>,
    k: usize,
    col_norm: &[T; N],
    limits: Limits<T>,
    x: &mut [T; N],
) {
    set(x, k, T::one());
    for r in 0..k {
        set(x, r, -at(t, r, k));
    }
    back_substitute(t, at(t, k, k), k, col_norm, limits, x);
}

/// Eigenvector of T for `wr + i wi` of the standardised 2x2 block at (k, k+1).
fn solve_pair<T: Scalar, const N: usize>(
    t: &SMatrix<T, N, N>,
    k: usize,
    col_norm: &[T; N],
    limits: Limits<T>,
    x: &mut [Complex<T>; N],
) {
    let (p, q) = (k, k + 1);
    let upper = at(t, p, q);
    let lower = at(t, q, p);
    let wr = at(t, q, q);
    let wi = upper.abs().square_root() * lower.abs().square_root();
    let lambda = Complex::new(wr, wi);
    // Null vector of the block [wr b; c wr] - lambda I, built from the larger
    // off-diagonal entry for accuracy.
    let (xp, xq) = if upper.abs() >= lower.abs() {
        (
            Complex::new(T::one(), T::zero()),
            Complex::new(T::zero(), wi / upper),
        )
    } else {
        (
            Complex::new(-wi / lower, T::zero()),
            Complex::new(T::zero(), T::one()),
        )
    };
    set(x, p, xp);
    set(x, q, xq);
    for r in 0..p {
        let rhs = cadd(cscale(xp, at(t, r, p)), cscale(xq, at(t, r, q)));
        set(x, r, Complex::new(-rhs.re, -rhs.im));
    }
    back_substitute(t, lambda, p, col_norm, limits, x);
}

/// Solves rows `0..end` of `(T - lambda I) x = 0` given the right-hand side
/// already in `x[0..end]` (the contribution of the fixed components).
fn back_substitute<T: Scalar, E: Entry<T>, const N: usize>(
    t: &SMatrix<T, N, N>,
    lambda: E,
    end: usize,
    col_norm: &[T; N],
    limits: Limits<T>,
    x: &mut [E; N],
) {
    let smin = (ulp::<T>() * lambda.abs1()).larger(limits.smlnum);
    let diagonal = |i: usize| E::from_real(at(t, i, i)).minus(lambda);
    let mut j = end;
    while j > 0 {
        let jj = j - 1;
        if jj > 0 && at(t, jj, jj - 1) != T::zero() {
            let top = jj - 1;
            let block = [
                [diagonal(top), E::from_real(at(t, top, jj))],
                [E::from_real(at(t, jj, top)), diagonal(jj)],
            ];
            let rhs = [slot(x, top), slot(x, jj)];
            let (mut y, mut scale) = solve_2x2(block, rhs, smin, limits.bignum);
            let ynorm = y[0].abs1().larger(y[1].abs1());
            let cn = get(col_norm, top).larger(get(col_norm, jj));
            if ynorm > T::one() && cn > limits.bignum / ynorm {
                y = [y[0].scaled(T::one() / ynorm), y[1].scaled(T::one() / ynorm)];
                scale /= ynorm;
            }
            if scale != T::one() {
                rescale(x, scale);
            }
            set(x, top, y[0]);
            set(x, jj, y[1]);
            let above = x.iter_mut().zip(column(t, top)).zip(column(t, jj));
            for ((xr, &t_top), &t_jj) in above.take(top) {
                let upd = y[0].scaled(t_top).plus(y[1].scaled(t_jj));
                *xr = xr.minus(upd);
            }
            j -= 2;
        } else {
            let (mut y, mut scale) = solve_1x1(diagonal(jj), slot(x, jj), smin, limits.bignum);
            let ynorm = y.abs1();
            if ynorm > T::one() && get(col_norm, jj) > limits.bignum / ynorm {
                y = y.scaled(T::one() / ynorm);
                scale /= ynorm;
            }
            if scale != T::one() {
                rescale(x, scale);
            }
            set(x, jj, y);
            for (xr, &t_jj) in x.iter_mut().zip(column(t, jj)).take(jj) {
                *xr = xr.minus(y.scaled(t_jj));
            }
            j -= 1;
        }
    }
}

/// Multiplies x by `scale` (rarely needed, so kept out of line: one copy
/// instead of one per block kind).
#[inline(never)]
fn rescale<T: Scalar, E: Entry<T>, const N: usize>(x: &mut [E; N], scale: T) {
    x.iter_mut().for_each(|v| *v = v.scaled(scale));
}

/// Solves `a y = scale b` with `|a| >= smin` enforced and `scale <= 1` chosen
/// so that y cannot overflow.
fn solve_1x1<T: Scalar, E: Entry<T>>(a: E, b: E, smin: T, bignum: T) -> (E, T) {
    let a = if a.abs1() < smin {
        E::from_real(smin)
    } else {
        a
    };
    let (b, scale) = protect(a.abs1(), b, bignum);
    (b.over(a), scale)
}

/// `scale` such that `scale * |b| / pivot` stays below bignum.
fn protect<T: Scalar, E: Entry<T>>(pivot: T, b: E, bignum: T) -> (E, T) {
    let bn = b.abs1();
    if pivot < T::one() && bn > T::one() && bn > bignum * pivot {
        let s = T::one() / bn;
        (b.scaled(s), s)
    } else {
        (b, T::one())
    }
}

/// Solves the 2x2 system `a y = scale b` by Gaussian elimination with
/// complete pivoting, perturbing pivots below `smin` (as `dlaln2`).
fn solve_2x2<T: Scalar, E: Entry<T>>(a: [[E; 2]; 2], b: [E; 2], smin: T, bignum: T) -> ([E; 2], T) {
    let [[a00, a01], [a10, a11]] = a;
    let mags = [a00.abs1(), a01.abs1(), a10.abs1(), a11.abs1()];
    let mut best = 0;
    for (idx, m) in mags.iter().enumerate() {
        if *m > get(&mags, best) {
            best = idx;
        }
    }
    if get(&mags, best) < smin {
        // The whole block is negligible: use smin * I.
        let (b0, s0) = protect(smin, b[0], bignum);
        let (b1, s1) = protect(smin, b[1].scaled(s0), bignum);
        let b0 = b0.scaled(s1);
        return (
            [b0.scaled(T::one() / smin), b1.scaled(T::one() / smin)],
            s0 * s1,
        );
    }
    // Exchange rows and columns to bring the pivot to (0, 0).
    let ([[a00, a01], [a10, a11]], [bp, bo]) = if best >= 2 {
        ([[a10, a11], [a00, a01]], [b[1], b[0]])
    } else {
        ([[a00, a01], [a10, a11]], b)
    };
    let swap_columns = best % 2 == 1;
    let [[pivot, a01], [a10, a11]] = if swap_columns {
        [[a01, a00], [a11, a10]]
    } else {
        [[a00, a01], [a10, a11]]
    };
    let mult = a10.over(pivot);
    let mut u22 = a11.minus(mult.times(a01));
    if u22.abs1() < smin {
        u22 = E::from_real(smin);
    }
    let bo = bo.minus(mult.times(bp));
    // Scale so that the second unknown cannot overflow, then the first.
    let bmax = bp.abs1().larger(bo.abs1());
    let mut scale = T::one();
    let (mut bp, mut bo) = (bp, bo);
    if u22.abs1() < T::one() && bmax > T::one() && bmax > bignum * u22.abs1() {
        scale = T::one() / bmax;
        bp = bp.scaled(scale);
        bo = bo.scaled(scale);
    }
    let yo = bo.over(u22);
    let yp = bp.minus(a01.times(yo)).over(pivot);
    let y = if swap_columns { [yo, yp] } else { [yp, yo] };
    (y, scale)
}

/// `v = P D Q x` for the real eigenvector x (nonzero in `0..=last`),
/// normalised to unit 2-norm with its largest component positive.
fn real_vector<T: Scalar, const N: usize>(
    q: &SMatrix<T, N, N>,
    d: &Balancing<T, N>,
    x: &[T; N],
    last: usize,
) -> [T; N] {
    let mut v = q_times(q, d, x, divisor(largest_abs1(x)), last);
    d.undo_swaps(&mut v);
    normalise(&mut v);
    v
}

/// `v = P D Q x` for the complex eigenvector x (nonzero in `0..=last`),
/// normalised to unit 2-norm with its largest component real and positive.
/// Q and D are real: they act on the real and imaginary parts separately.
fn complex_vector<T: Scalar, const N: usize>(
    q: &SMatrix<T, N, N>,
    d: &Balancing<T, N>,
    x: &[Complex<T>; N],
    last: usize,
) -> [Complex<T>; N] {
    let xmax = divisor(largest_abs1(x));
    let re = q_times(q, d, &x.map(|z| z.re), xmax, last);
    let im = q_times(q, d, &x.map(|z| z.im), xmax, last);
    let mut v = [Complex::from_real(T::zero()); N];
    for ((vr, &a), &b) in v.iter_mut().zip(&re).zip(&im) {
        *vr = Complex::new(a, b);
    }
    d.undo_swaps(&mut v);
    normalise(&mut v);
    v
}

/// The largest `abs1` of the entries.
fn largest_abs1<T: Scalar, E: Entry<T>>(v: &[E]) -> T {
    v.iter().fold(T::zero(), |m, e| m.larger(e.abs1()))
}

/// `m`, or one where it is zero (a vector's largest entry, to divide by).
fn divisor<T: Scalar>(m: T) -> T {
    if m > T::zero() {
        m
    } else {
        T::one()
    }
}

/// `D Q (x / xmax)` for one real part x, nonzero in `0..=last`, with xmax
/// the largest `abs1` of the vector's entries (out of line: real vectors
/// call it once, complex ones twice).
///
/// Dividing by xmax first (a division, not a reciprocal: a subnormal
/// maximum has none) bounds the 2-norm of each part of `x / xmax` by
/// sqrt(N), and so, Q being orthogonal, every entry of `Q x / xmax`: Q x
/// cannot overflow, and D Q x only where D is within a factor sqrt(N) of
/// overflowing itself. (Dividing `Q x` by its own largest entry before
/// applying D would gain no more than that factor, so it is not done.)
#[inline(never)]
fn q_times<T: Scalar, const N: usize>(
    q: &SMatrix<T, N, N>,
    d: &Balancing<T, N>,
    x: &[T; N],
    xmax: T,
    last: usize,
) -> [T; N] {
    // Column by column (contiguous in Q), two at a time, each v[r] still
    // summed over c in increasing order.
    let mut v = [T::zero(); N];
    let used = last + 1;
    let columns = q.data.0.get(..used).unwrap_or(&[]);
    let x_used = x.get(..used).unwrap_or(&[]);
    let pairs = columns.chunks_exact(2).zip(x_used.chunks_exact(2));
    for (pair, xs) in pairs {
        if let ([c0, c1], [x0, x1]) = (pair, xs) {
            let (x0, x1) = (*x0 / xmax, *x1 / xmax);
            for ((vr, &q0), &q1) in v.iter_mut().zip(c0).zip(c1) {
                *vr = *vr + x0 * q0 + x1 * q1;
            }
        }
    }
    let single = columns.chunks_exact(2).remainder().iter();
    for (column, &xc) in single.zip(x_used.chunks_exact(2).remainder()) {
        let xc = xc / xmax;
        for (vr, &qrc) in v.iter_mut().zip(column) {
            *vr += xc * qrc;
        }
    }
    for (vr, &s) in v.iter_mut().zip(d.scale.iter()) {
        *vr *= s;
    }
    v
}

/// Scales v to unit 2-norm and rotates its largest component onto the
/// positive real axis (for a real vector: makes it positive).
fn normalise<T: Scalar, E: Entry<T>, const N: usize>(v: &mut [E; N]) {
    // Every entry is divided by the largest first, so the sum of squares
    // lies in [1, N]: it can neither overflow nor underflow.
    let scale = largest_abs1(v);
    if scale == T::zero() || !scale.is_finite_value() {
        return;
    }
    let mut sum = T::zero();
    let mut big = 0;
    let mut big_mag = T::zero();
    for (r, e) in v.iter().enumerate() {
        let mag2 = e.divided(scale).squared_modulus();
        sum += mag2;
        if mag2 > big_mag {
            big_mag = mag2;
            big = r;
        }
    }
    let norm = scale * sum.square_root();
    let lead = slot(v, big);
    // conj(lead) / |lead| rotates the lead onto the positive real axis.
    let phase = lead.conjugate().divided(lead.modulus());
    for e in v.iter_mut() {
        *e = e.times(phase).divided(norm);
    }
    if let Some(e) = v.get_mut(big) {
        *e = e.real_part();
    }
}
