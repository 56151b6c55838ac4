//! Non-panicking element access, machine constants and small complex helpers
//! shared by the eigen-decomposition steps.
//!
//! Library code may not index with `[]` (it could panic), so every step goes
//! through [`at`] and [`put`]. An out-of-range access reads zero and drops the
//! write; in unit-test builds it is also counted, and every eigen unit test
//! asserts the count stays zero, which proves the fallback never fires.

use crate::Scalar;
use nalgebra::{Complex, SMatrix};

#[cfg(test)]
pub(super) static OUT_OF_RANGE: core::sync::atomic::AtomicUsize =
    core::sync::atomic::AtomicUsize::new(0);

#[inline(always)]
fn note_out_of_range() {
    #[cfg(test)]
    OUT_OF_RANGE.fetch_add(1, core::sync::atomic::Ordering::Relaxed);
}

/// Reads element (row, col), or zero when out of range.
///
/// The storage is column-major, so flight builds check only the flat index
/// (one comparison; nalgebra's `get((row, col))` costs several times more in
/// the inner loops): a row past N there would read the next column instead
/// of zero, never out of bounds. Test builds also check the row, and count,
/// so the eigen tests prove that no access is out of range.
#[inline(always)]
pub(super) fn at<T: Scalar, const N: usize>(m: &SMatrix<T, N, N>, row: usize, col: usize) -> T {
    #[cfg(test)]
    if row >= N {
        note_out_of_range();
        return T::zero();
    }
    match m.as_slice().get(col * N + row) {
        Some(v) => *v,
        None => {
            note_out_of_range();
            T::zero()
        }
    }
}

/// Writes element (row, col); out-of-range writes are dropped (the row is
/// checked in test builds only, as in [`at`]).
#[inline(always)]
pub(super) fn put<T: Scalar, const N: usize>(
    m: &mut SMatrix<T, N, N>,
    row: usize,
    col: usize,
    value: T,
) {
    #[cfg(test)]
    if row >= N {
        note_out_of_range();
        return;
    }
    match m.as_mut_slice().get_mut(col * N + row) {
        Some(v) => *v = value,
        None => note_out_of_range(),
    }
}

/// Column `col` as a slice (empty when out of range).
#[inline(always)]
pub(super) fn column<T: Scalar, const N: usize>(m: &SMatrix<T, N, N>, col: usize) -> &[T] {
    m.as_slice().get(col * N..col * N + N).unwrap_or(&[])
}

/// Reads a slot of a real array, or zero when out of range.
#[inline(always)]
pub(super) fn get<T: Scalar>(v: &[T], i: usize) -> T {
    match v.get(i) {
        Some(x) => *x,
        None => {
            note_out_of_range();
            T::zero()
        }
    }
}

/// Reads a slot of a real or complex array, or zero when out of range.
#[inline(always)]
pub(super) fn slot<T: Scalar, E: Entry<T>>(v: &[E], i: usize) -> E {
    match v.get(i) {
        Some(x) => *x,
        None => {
            note_out_of_range();
            E::from_real(T::zero())
        }
    }
}

/// Writes a slot of a fixed array; out-of-range writes are dropped.
#[inline(always)]
pub(super) fn set<T>(v: &mut [T], i: usize, value: T) {
    match v.get_mut(i) {
        Some(x) => *x = value,
        None => note_out_of_range(),
    }
}

/// Exchanges two slots of an array; nothing happens when either is out of
/// range.
#[inline(always)]
pub(super) fn swap_slots<T>(v: &mut [T], i: usize, k: usize) {
    if i < v.len() && k < v.len() {
        v.swap(i, k);
    } else {
        note_out_of_range();
    }
}

/// Rounding unit as LAPACK's `dlamch('P')` (= eps * base).
#[inline(always)]
pub(super) fn ulp<T: Scalar>() -> T {
    T::EPS
}

/// Smallest positive normalised number (`dlamch('S')`).
#[inline(always)]
pub(super) fn safe_min<T: Scalar>() -> T {
    // `Scalar` exposes no minimum; the two implementors are told apart by EPS.
    if T::EPS.widen() > 1e-10 {
        T::lit(f64::from(f32::MIN_POSITIVE))
    } else {
        T::lit(f64::MIN_POSITIVE)
    }
}

/// LAPACK's SMLNUM = safmin (n / ulp) for an n x n problem: below it a
/// subdiagonal or pivot is indistinguishable from zero.
#[inline(always)]
pub(super) fn small_number<T: Scalar>(n: usize) -> T {
    safe_min::<T>() * (T::lit(n as f64) / ulp::<T>())
}

/// Exact power of two `2^k` (k within the exponent range of `T`).
#[inline(always)]
pub(super) fn pow2<T: Scalar>(k: i32) -> T {
    T::lit(libm::ldexp(1.0, k))
}

/// Fortran `SIGN(a, b)`: |a| with the sign of b (b = 0 counts as positive).
#[inline(always)]
pub(super) fn sign<T: Scalar>(a: T, b: T) -> T {
    if b >= T::zero() {
        a.abs()
    } else {
        -a.abs()
    }
}

/// `sqrt(x^2 + y^2)` without needless overflow or underflow.
#[inline]
pub(super) fn hypot<T: Scalar>(x: T, y: T) -> T {
    let (xa, ya) = (x.abs(), y.abs());
    let w = xa.larger(ya);
    if w >= square_safe_min::<T>() && w <= square_safe_max::<T>() {
        // Squares can neither overflow nor lose the larger term: direct formula.
        return (xa * xa + ya * ya).square_root();
    }
    let z = xa.smaller(ya);
    if z == T::zero() || w > safe_max::<T>() {
        w
    } else {
        let r = z / w;
        w * (T::one() + r * r).square_root()
    }
}

/// Below this magnitude a square may underflow (`sqrt(safmin)`, a power of two).
#[inline(always)]
fn square_safe_min<T: Scalar>() -> T {
    // 2^-63 (f32) and 2^-511 (f64), exact.
    if T::EPS.widen() > 1e-10 {
        T::lit(1.0842021724855044e-19)
    } else {
        T::lit(1.4916681462400413e-154)
    }
}

/// Above this magnitude a sum of up to 1024 squares may overflow
/// (`sqrt(safmax) / 32`, a power of two).
#[inline(always)]
fn square_safe_max<T: Scalar>() -> T {
    // 2^59 (f32) and 2^507 (f64), exact.
    if T::EPS.widen() > 1e-10 {
        T::lit(5.764607523034235e17)
    } else {
        T::lit(4.189939978107062e152)
    }
}

/// Largest finite value.
#[inline(always)]
pub(super) fn safe_max<T: Scalar>() -> T {
    T::max_value().unwrap_or_else(|| T::one() / safe_min::<T>())
}

/// Euclidean norm of a slice (up to 1024 entries): [`plain_norm2`] when it
/// applies, otherwise [`norm2_of`] (the same value wherever both apply).
pub(super) fn norm2<T: Scalar>(x: &[T]) -> T {
    plain_norm2(x.iter().copied(), x.len()).unwrap_or_else(|| norm2_of(x.iter().copied()))
}

/// The square root of the plain sum of squares of `len` values, when that
/// sum lies in `[2 len ssmin^2, ssmax^2 / 2]` (ssmin and ssmax from
/// [`square_safe_min`] and [`square_safe_max`]). The largest magnitude then
/// lies in `[ssmin, ssmax]`, where [`norm2_of`] returns this same square
/// root, so the caller gets its value without the search for the largest
/// entry; `None` otherwise.
#[inline]
pub(super) fn plain_norm2<T: Scalar>(values: impl Iterator<Item = T>, len: usize) -> Option<T> {
    let sum = values.fold(T::zero(), |s, v| s + v * v);
    let ssmin = square_safe_min::<T>();
    let ssmax = square_safe_max::<T>();
    let lowest = T::lit(2.0) * T::lit(len as f64) * (ssmin * ssmin);
    (sum >= lowest && sum <= T::lit(0.5) * (ssmax * ssmax)).then(|| sum.square_root())
}

/// Euclidean norm of up to 1024 values, scaled so it neither overflows nor
/// underflows. One pass takes the largest magnitude and the plain sum of
/// squares together; that sum is the answer whenever the largest entry
/// makes it safe, and only otherwise does a second pass rescale.
#[inline]
pub(super) fn norm2_of<T: Scalar, I: Iterator<Item = T> + Clone>(values: I) -> T {
    norm2_and_max_of(values).0
}

/// [`norm2_of`] and the largest magnitude, which it finds on the way.
#[inline]
pub(super) fn norm2_and_max_of<T: Scalar, I: Iterator<Item = T> + Clone>(values: I) -> (T, T) {
    let (scale, sum) = values.clone().fold((T::zero(), T::zero()), |(m, s), v| {
        (m.larger(v.abs()), s + v * v)
    });
    if scale >= square_safe_min::<T>() && scale <= square_safe_max::<T>() {
        return (sum.square_root(), scale);
    }
    if scale == T::zero() || !scale.is_finite_value() {
        return (scale, scale);
    }
    // Divide rather than multiply by 1/scale: for a subnormal scale the
    // reciprocal overflows.
    let sum = values.fold(T::zero(), |s, v| {
        let r = v / scale;
        s + r * r
    });
    (scale * sum.square_root(), scale)
}

/// `|re| + |im|`, the cheap complex magnitude LAPACK uses for pivoting and scaling.
#[inline(always)]
pub(super) fn abs1<T: Scalar>(z: Complex<T>) -> T {
    z.re.abs() + z.im.abs()
}

#[inline(always)]
pub(super) fn cadd<T: Scalar>(a: Complex<T>, b: Complex<T>) -> Complex<T> {
    Complex::new(a.re + b.re, a.im + b.im)
}

#[inline(always)]
pub(super) fn csub<T: Scalar>(a: Complex<T>, b: Complex<T>) -> Complex<T> {
    Complex::new(a.re - b.re, a.im - b.im)
}

#[inline(always)]
pub(super) fn cmul<T: Scalar>(a: Complex<T>, b: Complex<T>) -> Complex<T> {
    Complex::new(a.re * b.re - a.im * b.im, a.re * b.im + a.im * b.re)
}

#[inline(always)]
pub(super) fn cscale<T: Scalar>(a: Complex<T>, s: T) -> Complex<T> {
    Complex::new(a.re * s, a.im * s)
}

/// Complex division by Smith's algorithm (avoids forming |b|^2, which would
/// overflow or underflow far earlier than the quotient itself).
#[inline]
pub(super) fn cdiv<T: Scalar>(a: Complex<T>, b: Complex<T>) -> Complex<T> {
    if b.im.abs() <= b.re.abs() {
        let r = b.im / b.re;
        let d = b.re + b.im * r;
        Complex::new((a.re + a.im * r) / d, (a.im - a.re * r) / d)
    } else {
        let r = b.re / b.im;
        let d = b.im + b.re * r;
        Complex::new((a.re * r + a.im) / d, (a.im * r - a.re) / d)
    }
}

/// The arithmetic of one eigenvector entry: `T` itself for a real
/// eigenvalue, `Complex<T>` for a complex pair, so that code written once
/// over it skips the imaginary parts (which would be exactly zero) for real
/// eigenvalues. With zero imaginary parts each complex operation below
/// rounds exactly as its real counterpart.
pub(super) trait Entry<T: Scalar>: Copy {
    fn from_real(value: T) -> Self;
    fn plus(self, other: Self) -> Self;
    fn minus(self, other: Self) -> Self;
    fn times(self, other: Self) -> Self;
    /// Quotient without forming squared magnitudes (see [`cdiv`]).
    fn over(self, other: Self) -> Self;
    fn scaled(self, factor: T) -> Self;
    /// Division by a real number (not multiplication by its reciprocal,
    /// which does not exist for a subnormal divisor).
    fn divided(self, divisor: T) -> Self;
    fn conjugate(self) -> Self;
    /// `|re| + |im|` ([`abs1`]).
    fn abs1(self) -> T;
    fn squared_modulus(self) -> T;
    /// The modulus, by [`hypot`] for complex entries.
    fn modulus(self) -> T;
    /// The same entry with its imaginary part set to zero.
    fn real_part(self) -> Self;
    fn to_complex(self) -> Complex<T>;
}

impl<T: Scalar> Entry<T> for T {
    #[inline(always)]
    fn from_real(value: T) -> Self {
        value
    }
    #[inline(always)]
    fn plus(self, other: Self) -> Self {
        self + other
    }
    #[inline(always)]
    fn minus(self, other: Self) -> Self {
        self - other
    }
    #[inline(always)]
    fn times(self, other: Self) -> Self {
        self * other
    }
    #[inline(always)]
    fn over(self, other: Self) -> Self {
        self / other
    }
    #[inline(always)]
    fn scaled(self, factor: T) -> Self {
        self * factor
    }
    #[inline(always)]
    fn divided(self, divisor: T) -> Self {
        self / divisor
    }
    #[inline(always)]
    fn conjugate(self) -> Self {
        self
    }
    #[inline(always)]
    fn abs1(self) -> T {
        self.abs()
    }
    #[inline(always)]
    fn squared_modulus(self) -> T {
        self * self
    }
    #[inline(always)]
    fn modulus(self) -> T {
        // hypot(x, 0): the square root of the rounded square is |x| again in
        // binary floating point, and |x| is what hypot returns outside its
        // safe range.
        self.abs()
    }
    #[inline(always)]
    fn real_part(self) -> Self {
        self
    }
    #[inline(always)]
    fn to_complex(self) -> Complex<T> {
        Complex::new(self, T::zero())
    }
}

impl<T: Scalar> Entry<T> for Complex<T> {
    #[inline(always)]
    fn from_real(value: T) -> Self {
        Complex::new(value, T::zero())
    }
    #[inline(always)]
    fn plus(self, other: Self) -> Self {
        cadd(self, other)
    }
    #[inline(always)]
    fn minus(self, other: Self) -> Self {
        csub(self, other)
    }
    #[inline(always)]
    fn times(self, other: Self) -> Self {
        cmul(self, other)
    }
    #[inline(always)]
    fn over(self, other: Self) -> Self {
        cdiv(self, other)
    }
    #[inline(always)]
    fn scaled(self, factor: T) -> Self {
        cscale(self, factor)
    }
    #[inline(always)]
    fn divided(self, divisor: T) -> Self {
        Complex::new(self.re / divisor, self.im / divisor)
    }
    #[inline(always)]
    fn conjugate(self) -> Self {
        Complex::new(self.re, -self.im)
    }
    #[inline(always)]
    fn abs1(self) -> T {
        abs1(self)
    }
    #[inline(always)]
    fn squared_modulus(self) -> T {
        self.re * self.re + self.im * self.im
    }
    #[inline(always)]
    fn modulus(self) -> T {
        hypot(self.re, self.im)
    }
    #[inline(always)]
    fn real_part(self) -> Self {
        Complex::new(self.re, T::zero())
    }
    #[inline(always)]
    fn to_complex(self) -> Complex<T> {
        self
    }
}
