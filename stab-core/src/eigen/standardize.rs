//! Standardisation of a real 2x2 block to Schur form (as LAPACK `dlanv2`).
//!
//! `[a b; c d] = [cs -sn; sn cs] [aa bb; cc dd] [cs sn; -sn cs]` where the
//! result is upper triangular (real eigenvalues) or has `aa = dd` and
//! `bb * cc < 0` (complex pair `aa +- sqrt(-bb cc) i`).

use super::access::{hypot, sign, ulp};
use crate::Scalar;

/// Bound on the rescaling loop (LAPACK uses 20).
const MAX_RESCALE: u32 = 20;
/// dlanv2's MULTPL: below `MULTPL * eps` the discriminant counts as complex.
const MULTPL: f64 = 4.0;

/// A standardised 2x2 block with the rotation that produced it.
#[derive(Debug, Clone, Copy)]
pub(super) struct Standard2x2<T> {
    pub a: T,
    pub b: T,
    pub c: T,
    pub d: T,
    /// Real parts of the eigenvalues.
    pub rt1r: T,
    pub rt2r: T,
    /// Imaginary parts; `rt1i >= 0`, `rt2i = -rt1i`.
    pub rt1i: T,
    pub rt2i: T,
    pub cs: T,
    pub sn: T,
}

/// Standardises `[a b; c d]`.
pub(super) fn standardize<T: Scalar>(a: T, b: T, c: T, d: T) -> Standard2x2<T> {
    let zero = T::zero();
    let one = T::one();
    let half = T::lit(0.5);
    let eps = ulp::<T>();
    let (mut a, mut b, mut c, mut d) = (a, b, c, d);
    let (mut cs, mut sn);
    if c == zero {
        cs = one;
        sn = zero;
    } else if b == zero {
        // Swap rows and columns.
        cs = zero;
        sn = one;
        core::mem::swap(&mut a, &mut d);
        b = -c;
        c = zero;
    } else if a - d == zero && sign(one, b) != sign(one, c) {
        cs = one;
        sn = zero;
    } else {
        let temp = a - d;
        let mut p = half * temp;
        let bcmax = b.abs().larger(c.abs());
        let bcmis = b.abs().smaller(c.abs()) * sign(one, b) * sign(one, c);
        let scale = p.abs().larger(bcmax);
        let mut z = (p / scale) * p + (bcmax / scale) * bcmis;
        if z >= T::lit(MULTPL) * eps {
            // Real eigenvalues: compute a and d.
            z = p + sign(scale.square_root() * z.square_root(), p);
            a = d + z;
            d -= (bcmax / z) * bcmis;
            let tau = hypot(c, z);
            cs = z / tau;
            sn = c / tau;
            b -= c;
            c = zero;
        } else {
            // Complex or almost equal real eigenvalues: make the diagonal equal.
            let (safmn2, safmx2) = rescale_bounds::<T>();
            let mut sigma = b + c;
            let mut temp = temp;
            for _ in 0..MAX_RESCALE {
                let scale = temp.abs().larger(sigma.abs());
                if scale >= safmx2 {
                    sigma *= safmn2;
                    temp *= safmn2;
                } else if scale <= safmn2 && scale > zero {
                    sigma *= safmx2;
                    temp *= safmx2;
                } else {
                    break;
                }
            }
            p = half * temp;
            let tau = hypot(sigma, temp);
            cs = (half * (one + sigma.abs() / tau)).square_root();
            sn = -(p / (tau * cs)) * sign(one, sigma);
            // [aa bb; cc dd] = [a b; c d] [cs -sn; sn cs]
            let aa = a * cs + b * sn;
            let bb = -a * sn + b * cs;
            let cc = c * cs + d * sn;
            let dd = -c * sn + d * cs;
            // [a b; c d] = [cs sn; -sn cs] [aa bb; cc dd]
            a = aa * cs + cc * sn;
            b = bb * cs + dd * sn;
            c = -aa * sn + cc * cs;
            d = -bb * sn + dd * cs;
            let temp = half * (a + d);
            a = temp;
            d = temp;
            if c != zero {
                if b != zero {
                    if sign(one, b) == sign(one, c) {
                        // Real eigenvalues: reduce to upper triangular form.
                        let sab = b.abs().square_root();
                        let sac = c.abs().square_root();
                        p = sign(sab * sac, c);
                        let tau = one / (b + c).abs().square_root();
                        a = temp + p;
                        d = temp - p;
                        b -= c;
                        c = zero;
                        let cs1 = sab * tau;
                        let sn1 = sac * tau;
                        let t = cs * cs1 - sn * sn1;
                        sn = cs * sn1 + sn * cs1;
                        cs = t;
                    }
                } else {
                    b = -c;
                    c = zero;
                    let t = cs;
                    cs = -sn;
                    sn = t;
                }
            }
        }
    }
    let (rt1i, rt2i) = if c == zero {
        (zero, zero)
    } else {
        let im = b.abs().square_root() * c.abs().square_root();
        (im, -im)
    };
    Standard2x2 {
        a,
        b,
        c,
        d,
        rt1r: a,
        rt2r: d,
        rt1i,
        rt2i,
        cs,
        sn,
    }
}

/// dlanv2's SAFMN2 = base^int(log_base(safmin / eps) / 2) and its inverse:
/// 2^int(-103 / 2) = 2^-51 for f32, 2^int(-970 / 2) = 2^-485 for f64.
fn rescale_bounds<T: Scalar>() -> (T, T) {
    let safmn2 = if T::EPS.widen() > 1e-10 {
        T::lit(4.440892098500626e-16)
    } else {
        T::lit(1.0010415475915505e-146)
    };
    (safmn2, T::one() / safmn2)
}
