//! Right eigenvectors from the real Schur form (the method of LAPACK
//! `dtrevc`, right vectors, back-transformed).
//!
//! For each eigenvalue lambda of the quasi-triangular T, `(T - lambda I) x = 0`
//! is solved by back-substitution over the 1x1 and 2x2 diagonal blocks above
//! it, in complex arithmetic. As in `dtrevc`:
//! * a pivot smaller than `smin = max(eps |lambda|, smlnum)` is replaced by
//!   `smin`, so repeated or defective eigenvalues still give finite (nearly
//!   parallel) vectors instead of dividing by zero;
//! * the partial solution is rescaled whenever a division or a column update
//!   could overflow (the scale is irrelevant, vectors are normalised at the
//!   end).
//!
//! Then `v = P D Q x` (Schur vectors, then balancing), normalised to unit 2-norm
//! with its largest component real and positive, the normalisation `dgeev`
//! uses.

use super::access::{
    abs1, at, cadd, cdiv, cget, cmul, column, cscale, csub, czero, get, hypot, set, small_number,
    ulp,
};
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
        let pair = k + 1 < N && at(t, k + 1, k) != T::zero();
        let mut x = [czero::<T>(); N];
        if pair {
            solve_pair(t, k, &col_norm, limits, &mut x);
            let v = back_transform(q, d, &x, k + 1);
            for (r, vr) in v.iter().enumerate() {
                put_c(out, r, k, *vr);
                put_c(out, r, k + 1, Complex::new(vr.re, -vr.im));
            }
            k += 2;
        } else {
            solve_real(t, k, &col_norm, limits, &mut x);
            let v = back_transform(q, d, &x, k);
            for (r, vr) in v.iter().enumerate() {
                put_c(out, r, k, *vr);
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

/// Eigenvector of T for the real eigenvalue `t[k][k]`.
fn solve_real<T: Scalar, const N: usize>(
    t: &SMatrix<T, N, N>,
    k: usize,
    col_norm: &[T; N],
    limits: Limits<T>,
    x: &mut [Complex<T>; N],
) {
    let lambda = Complex::new(at(t, k, k), T::zero());
    set(x, k, Complex::new(T::one(), T::zero()));
    for r in 0..k {
        set(x, r, Complex::new(-at(t, r, k), T::zero()));
    }
    back_substitute(t, lambda, k, col_norm, limits, x);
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
fn back_substitute<T: Scalar, const N: usize>(
    t: &SMatrix<T, N, N>,
    lambda: Complex<T>,
    end: usize,
    col_norm: &[T; N],
    limits: Limits<T>,
    x: &mut [Complex<T>; N],
) {
    let smin = (ulp::<T>() * abs1(lambda)).larger(limits.smlnum);
    let mut j = end;
    while j > 0 {
        let jj = j - 1;
        if jj > 0 && at(t, jj, jj - 1) != T::zero() {
            let top = jj - 1;
            let block = [
                [sub_diag(at(t, top, top), lambda), real(at(t, top, jj))],
                [real(at(t, jj, top)), sub_diag(at(t, jj, jj), lambda)],
            ];
            let rhs = [cget(x, top), cget(x, jj)];
            let (mut y, mut scale) = solve_2x2(block, rhs, smin, limits.bignum);
            let ynorm = abs1(y[0]).larger(abs1(y[1]));
            let cn = get(col_norm, top).larger(get(col_norm, jj));
            if ynorm > T::one() && cn > limits.bignum / ynorm {
                y = [
                    cscale(y[0], T::one() / ynorm),
                    cscale(y[1], T::one() / ynorm),
                ];
                scale /= ynorm;
            }
            rescale(x, scale);
            set(x, top, y[0]);
            set(x, jj, y[1]);
            let above = x.iter_mut().zip(column(t, top)).zip(column(t, jj));
            for ((xr, &t_top), &t_jj) in above.take(top) {
                let upd = cadd(cscale(y[0], t_top), cscale(y[1], t_jj));
                *xr = csub(*xr, upd);
            }
            j -= 2;
        } else {
            let (mut y, mut scale) = solve_1x1(
                sub_diag(at(t, jj, jj), lambda),
                cget(x, jj),
                smin,
                limits.bignum,
            );
            let ynorm = abs1(y);
            if ynorm > T::one() && get(col_norm, jj) > limits.bignum / ynorm {
                y = cscale(y, T::one() / ynorm);
                scale /= ynorm;
            }
            rescale(x, scale);
            set(x, jj, y);
            for (xr, &t_jj) in x.iter_mut().zip(column(t, jj)).take(jj) {
                *xr = csub(*xr, cscale(y, t_jj));
            }
            j -= 1;
        }
    }
}

#[inline(always)]
fn cdiv_real<T: Scalar>(z: Complex<T>, d: T) -> Complex<T> {
    Complex::new(z.re / d, z.im / d)
}

#[inline(always)]
fn real<T: Scalar>(v: T) -> Complex<T> {
    Complex::new(v, T::zero())
}

#[inline(always)]
fn sub_diag<T: Scalar>(diag: T, lambda: Complex<T>) -> Complex<T> {
    Complex::new(diag - lambda.re, -lambda.im)
}

fn rescale<T: Scalar, const N: usize>(x: &mut [Complex<T>; N], scale: T) {
    if scale != T::one() {
        x.iter_mut().for_each(|v| *v = cscale(*v, scale));
    }
}

/// Solves `a y = scale b` with `|a| >= smin` enforced and `scale <= 1` chosen
/// so that y cannot overflow.
fn solve_1x1<T: Scalar>(a: Complex<T>, b: Complex<T>, smin: T, bignum: T) -> (Complex<T>, T) {
    let a = if abs1(a) < smin { real(smin) } else { a };
    let (b, scale) = protect(abs1(a), b, bignum);
    (cdiv(b, a), scale)
}

/// `scale` such that `scale * |b| / pivot` stays below bignum.
fn protect<T: Scalar>(pivot: T, b: Complex<T>, bignum: T) -> (Complex<T>, T) {
    let bn = abs1(b);
    if pivot < T::one() && bn > T::one() && bn > bignum * pivot {
        let s = T::one() / bn;
        (cscale(b, s), s)
    } else {
        (b, T::one())
    }
}

/// Solves the 2x2 complex system `a y = scale b` by Gaussian elimination with
/// complete pivoting, perturbing pivots below `smin` (as `dlaln2`).
fn solve_2x2<T: Scalar>(
    a: [[Complex<T>; 2]; 2],
    b: [Complex<T>; 2],
    smin: T,
    bignum: T,
) -> ([Complex<T>; 2], T) {
    let [[a00, a01], [a10, a11]] = a;
    let mags = [abs1(a00), abs1(a01), abs1(a10), abs1(a11)];
    let mut best = 0;
    for (idx, m) in mags.iter().enumerate() {
        if *m > get(&mags, best) {
            best = idx;
        }
    }
    if get(&mags, best) < smin {
        // The whole block is negligible: use smin * I.
        let (b0, s0) = protect(smin, b[0], bignum);
        let (b1, s1) = protect(smin, cscale(b[1], s0), bignum);
        let b0 = cscale(b0, s1);
        return (
            [cscale(b0, T::one() / smin), cscale(b1, T::one() / smin)],
            s0 * s1,
        );
    }
    // Pivot at (pr, pc); the other row/column are (or, oc).
    let (pr, pc) = (best / 2, best % 2);
    let (or, oc) = (1 - pr, 1 - pc);
    let entry = |r: usize, c: usize| match (r, c) {
        (0, 0) => a00,
        (0, _) => a01,
        (_, 0) => a10,
        _ => a11,
    };
    let pivot = entry(pr, pc);
    let mult = cdiv(entry(or, pc), pivot);
    let mut u22 = csub(entry(or, oc), cmul(mult, entry(pr, oc)));
    if abs1(u22) < smin {
        u22 = real(smin);
    }
    let (bp, bo) = if pr == 0 { (b[0], b[1]) } else { (b[1], b[0]) };
    let bo = csub(bo, cmul(mult, bp));
    // Scale so that the second unknown cannot overflow, then the first.
    let bmax = abs1(bp).larger(abs1(bo));
    let mut scale = T::one();
    let (mut bp, mut bo) = (bp, bo);
    if abs1(u22) < T::one() && bmax > T::one() && bmax > bignum * abs1(u22) {
        scale = T::one() / bmax;
        bp = cscale(bp, scale);
        bo = cscale(bo, scale);
    }
    let yo = cdiv(bo, u22);
    let rest = csub(bp, cmul(entry(pr, oc), yo));
    let yp = cdiv(rest, pivot);
    let mut y = [czero(); 2];
    set(&mut y, pc, yp);
    set(&mut y, oc, yo);
    (y, scale)
}

/// `v = P D Q x` for x nonzero in `0..=last`, normalised to unit 2-norm with
/// the largest component real and positive.
fn back_transform<T: Scalar, const N: usize>(
    q: &SMatrix<T, N, N>,
    d: &Balancing<T, N>,
    x: &[Complex<T>; N],
    last: usize,
) -> [Complex<T>; N] {
    // Normalise x first so Q x and D (Q x) cannot overflow. Divisions, not
    // reciprocals: a subnormal maximum has no finite reciprocal.
    let xmax = x.iter().fold(T::zero(), |m, v| m.larger(abs1(*v)));
    let xmax = if xmax > T::zero() { xmax } else { T::one() };
    // Column by column (contiguous in Q), two at a time, each v[r] still
    // summed over c in increasing order.
    let mut v = [czero::<T>(); N];
    let used = last + 1;
    let columns = q.data.0.get(..used).unwrap_or(&[]);
    let x_used = x.get(..used).unwrap_or(&[]);
    let pairs = columns.chunks_exact(2).zip(x_used.chunks_exact(2));
    for (pair, xs) in pairs {
        if let ([c0, c1], [x0, x1]) = (pair, xs) {
            let (x0, x1) = (cdiv_real(*x0, xmax), cdiv_real(*x1, xmax));
            for ((vr, &q0), &q1) in v.iter_mut().zip(c0).zip(c1) {
                *vr = cadd(cadd(*vr, cscale(x0, q0)), cscale(x1, q1));
            }
        }
    }
    let single = columns.chunks_exact(2).remainder().iter();
    for (column, &xc) in single.zip(x_used.chunks_exact(2).remainder()) {
        let xc = cdiv_real(xc, xmax);
        for (vr, &qrc) in v.iter_mut().zip(column) {
            *vr = cadd(*vr, cscale(xc, qrc));
        }
    }
    let vmax = v.iter().fold(T::zero(), |m, e| m.larger(abs1(*e)));
    let vmax = if vmax > T::zero() { vmax } else { T::one() };
    // v / vmax, then D, in one pass that also finds the largest magnitude
    // for the normalisation (the swaps that follow do not change it).
    let mut largest = T::zero();
    for (vr, &s) in v.iter_mut().zip(d.scale.iter()) {
        *vr = cscale(cdiv_real(*vr, vmax), s);
        largest = largest.larger(abs1(*vr));
    }
    d.undo_swaps(&mut v);
    normalise(&mut v, largest);
    v
}

/// Scales v to unit 2-norm and rotates its largest component onto the
/// positive real axis; `scale` is the largest `abs1` of its components.
fn normalise<T: Scalar, const N: usize>(v: &mut [Complex<T>; N], scale: T) {
    if scale == T::zero() || !scale.is_finite_value() {
        return;
    }
    let mut sum = T::zero();
    let mut big = 0;
    let mut big_mag = T::zero();
    for (r, e) in v.iter().enumerate() {
        let (re, im) = (e.re / scale, e.im / scale);
        let mag2 = re * re + im * im;
        sum += mag2;
        if mag2 > big_mag {
            big_mag = mag2;
            big = r;
        }
    }
    let norm = scale * sum.square_root();
    let lead = cget(v, big);
    let lead_abs = hypot(lead.re, lead.im);
    // conj(lead) / |lead| rotates the lead onto the positive real axis.
    let phase = Complex::new(lead.re / lead_abs, -lead.im / lead_abs);
    for e in v.iter_mut() {
        *e = cdiv_real(cmul(*e, phase), norm);
    }
    if let Some(e) = v.get_mut(big) {
        e.im = T::zero();
    }
}
