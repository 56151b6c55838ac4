//! The floating-point abstraction shared by every numerical routine, so that
//! flight software can pick f32 (FPU-native on Cortex-M4F) or f64.
//!
//! Besides `RealField` (nalgebra), [`Scalar`] has the few elementary
//! operations that stab-core's hot paths use, implemented so that the f32
//! build never leaves single precision: on a single-precision FPU such as
//! the Cortex-M4F's, every detour through f64 is software floating point,
//! and `RealField`'s `sqrt`, `max`, `min`, `sin`, `cos` for f32 go to
//! software routines of the `libm` crate (its `sinf`/`cosf` even evaluate
//! in f64).

use nalgebra::RealField;

/// A real floating-point type usable by all stab-core algorithms.
pub trait Scalar: RealField + Copy {
    /// Machine epsilon of the type.
    const EPS: Self;
    /// Converts from f64, rounding to the nearest representable value.
    fn lit(value: f64) -> Self;
    /// Widens (or copies) to f64.
    fn widen(self) -> f64;
    /// `true` unless NaN or infinite.
    fn is_finite_value(self) -> bool;
    /// Correctly rounded square root (IEEE 754), as `RealField::sqrt` but
    /// the FPU's own instruction where there is one.
    fn square_root(self) -> Self;
    /// `sin(self)` and `cos(self)`. f32: [`sin_cos_f32`], in f32 arithmetic
    /// (within 2 ulp plus 1e-11 of the exact values for |x| <= 6000,
    /// checked against f64); f64: `RealField::sin` and `cos`.
    fn sine_cosine(self) -> (Self, Self);

    /// `e^self` (libm's `exp`, or its all-f32 `expf`).
    fn exponential(self) -> Self;
    /// `self^exponent` (libm's `pow`, or its all-f32 `powf`).
    fn power(self, exponent: Self) -> Self;

    /// The larger of `self` and `other` in one comparison, without the
    /// library call that `f32::max` becomes on FPUs without a max
    /// instruction. A NaN `other` is ignored (as `f32::max`), so a fold
    /// `acc.larger(x)` from a number skips NaNs exactly like `f32::max`; a
    /// NaN `self` is returned.
    #[inline(always)]
    fn larger(self, other: Self) -> Self {
        if other > self {
            other
        } else {
            self
        }
    }

    /// The smaller of `self` and `other` in one comparison; NaNs as in
    /// [`Scalar::larger`].
    #[inline(always)]
    fn smaller(self, other: Self) -> Self {
        if other < self {
            other
        } else {
            self
        }
    }
}

impl Scalar for f32 {
    const EPS: Self = f32::EPSILON;
    #[inline(always)]
    fn lit(value: f64) -> Self {
        value as f32
    }
    #[inline(always)]
    fn widen(self) -> f64 {
        f64::from(self)
    }
    #[inline(always)]
    fn is_finite_value(self) -> bool {
        self.is_finite()
    }
    #[inline(always)]
    fn square_root(self) -> Self {
        sqrt_f32(self)
    }
    #[inline]
    fn sine_cosine(self) -> (Self, Self) {
        sin_cos_f32(self)
    }
    #[inline]
    fn exponential(self) -> Self {
        libm::expf(self)
    }
    #[inline]
    fn power(self, exponent: Self) -> Self {
        libm::powf(self, exponent)
    }
}

impl Scalar for f64 {
    const EPS: Self = f64::EPSILON;
    #[inline(always)]
    fn lit(value: f64) -> Self {
        value
    }
    #[inline(always)]
    fn widen(self) -> f64 {
        self
    }
    #[inline(always)]
    fn is_finite_value(self) -> bool {
        self.is_finite()
    }
    #[inline(always)]
    fn square_root(self) -> Self {
        <Self as nalgebra::ComplexField>::sqrt(self)
    }
    #[inline]
    fn sine_cosine(self) -> (Self, Self) {
        (
            <Self as nalgebra::ComplexField>::sin(self),
            <Self as nalgebra::ComplexField>::cos(self),
        )
    }
    #[inline]
    fn exponential(self) -> Self {
        libm::exp(self)
    }
    #[inline]
    fn power(self, exponent: Self) -> Self {
        libm::pow(self, exponent)
    }
}

/// `true` if every value is finite, in one multiply-add per value: `x * 0`
/// is zero for every finite x and NaN for an infinity or a NaN, and a sum
/// of zeros stays zero while a single NaN makes it NaN. Cheaper than
/// testing each value (compare, flag transfer and branch) on an FPU.
#[inline]
pub fn all_finite<T: Scalar>(values: impl IntoIterator<Item = T>) -> bool {
    values
        .into_iter()
        .fold(T::zero(), |sum, x| sum + x * T::zero())
        .is_finite_value()
}

/// Shorthand for `T::lit`.
#[inline]
pub fn c<T: Scalar>(value: f64) -> T {
    T::lit(value)
}

// On hard-float ARM targets (Cortex-M4F and up) `VSQRT.F32` is correctly
// rounded, so it gives the same bits as libm's software `sqrtf`. Stable Rust
// has no `f32::sqrt` in `core`, and inline `asm!` cannot name S registers on
// targets whose FPU Rust does not expose as a target feature, so the
// instruction lives in a two-instruction leaf function with the hard-float
// calling convention (argument and result in s0). It is spelled as its
// Thumb-2 encoding because the assembler, too, is not told about the FPU.
#[cfg(all(target_arch = "arm", target_abi = "eabihf"))]
core::arch::global_asm!(
    ".section .text.stab_core_vsqrt_f32,\"ax\",%progbits",
    ".global stab_core_vsqrt_f32",
    ".type stab_core_vsqrt_f32,%function",
    ".thumb_func",
    "stab_core_vsqrt_f32:",
    ".inst.w 0xeeb10ac0", // vsqrt.f32 s0, s0
    "bx lr",
    ".size stab_core_vsqrt_f32, . - stab_core_vsqrt_f32",
);

#[cfg(all(target_arch = "arm", target_abi = "eabihf"))]
extern "C" {
    fn stab_core_vsqrt_f32(x: f32) -> f32;
}

#[cfg(all(target_arch = "arm", target_abi = "eabihf"))]
#[inline(always)]
fn sqrt_f32(x: f32) -> f32 {
    // SAFETY: the function above reads s0 and writes s0 only (AAPCS-VFP,
    // which `extern "C"` uses on eabihf targets), touches no memory, and
    // every input, NaN and negative included, has a defined IEEE result.
    unsafe { stab_core_vsqrt_f32(x) }
}

#[cfg(not(all(target_arch = "arm", target_abi = "eabihf")))]
#[inline(always)]
fn sqrt_f32(x: f32) -> f32 {
    <f32 as nalgebra::ComplexField>::sqrt(x)
}

/// pi/2 as the sum of three f32 parts (Cody-Waite). The first two have
/// 12 significant bits, so `k * part` is exact for |k| < 2^12 and the first
/// subtraction is exact; the sum is pi/2 to 1.7e-15, so the reduced
/// argument is off by at most |k| * 2e-15 (below 1e-11 for |x| <= 6000).
const FRAC_PI_2_HI: f32 = 1.570_312_5; // 0x3FC9_0000
const FRAC_PI_2_MID: f32 = 4.837_513e-4; // 0x39FD_A000
const FRAC_PI_2_LO: f32 = 7.549_79e-8;

/// `sin(x)` and `cos(x)` in f32 arithmetic only: reduce to
/// `r = x - k pi/2`, |r| <= pi/4, then Taylor polynomials of sin (to r^11)
/// and cos (to r^12), whose truncation errors at pi/4 (6e-12 and 5e-13)
/// are far below f32 rounding; the quadrant k mod 4 maps them back.
pub fn sin_cos_f32(x: f32) -> (f32, f32) {
    if !x.is_finite() {
        return (f32::NAN, f32::NAN);
    }
    let k = round_half_away(x * core::f32::consts::FRAC_2_PI);
    let r = ((x - k * FRAC_PI_2_HI) - k * FRAC_PI_2_MID) - k * FRAC_PI_2_LO;
    let r2 = r * r;
    // 1/n! for the odd (sin) and even (cos) terms.
    let sin_r = r + r
        * r2
        * (-1.0 / 6.0
            + r2 * (1.0 / 120.0
                + r2 * (-1.0 / 5040.0 + r2 * (1.0 / 362_880.0 - r2 / 39_916_800.0))));
    let cos_r = 1.0
        + r2 * (-0.5
            + r2 * (1.0 / 24.0
                + r2 * (-1.0 / 720.0
                    + r2 * (1.0 / 40_320.0 + r2 * (-1.0 / 3_628_800.0 + r2 / 479_001_600.0)))));
    // Quadrant from the integer k (exact: |k| < 2^24 for finite x below 2.6e7;
    // larger |x| carry no phase information in f32 anyway).
    let quadrant = (k as i32) & 3;
    match quadrant {
        0 => (sin_r, cos_r),
        1 => (cos_r, -sin_r),
        2 => (-sin_r, -cos_r),
        _ => (-cos_r, sin_r),
    }
}

/// Nearest integer to `x`, halves away from zero, for |x| < 2^23 (larger
/// values are already integers in f32).
#[inline(always)]
fn round_half_away(x: f32) -> f32 {
    const TWO_POW_23: f32 = 8_388_608.0;
    if x.abs() >= TWO_POW_23 {
        return x;
    }
    let shifted = x.abs() + 0.5;
    let truncated = (shifted as i32) as f32;
    if x < 0.0 {
        -truncated
    } else {
        truncated
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The three parts add up to pi/2 within 2e-15 (f64 reference, itself
    /// within 1e-16), and the first two have 12 trailing zero bits.
    #[test]
    fn pi_over_two_split_is_exact_enough() {
        let sum = f64::from(FRAC_PI_2_HI) + f64::from(FRAC_PI_2_MID) + f64::from(FRAC_PI_2_LO);
        assert!((sum - core::f64::consts::FRAC_PI_2).abs() < 2e-15);
        assert_eq!(FRAC_PI_2_HI.to_bits() & 0xFFF, 0);
        assert_eq!(FRAC_PI_2_MID.to_bits() & 0xFFF, 0);
    }

    /// One unit in the last place of f32 at the magnitude of `x`.
    fn ulp_f32(x: f64) -> f64 {
        let a = (x as f32).abs();
        f64::from(f32::from_bits(a.to_bits() + 1) - a)
    }

    /// f32 sine and cosine within 2 ulp (of f32) plus 1e-11 of std's f64
    /// sin/cos (< 1 ulp of f64, the reference), on a dense sweep of
    /// [-100, 100] and a sparse one out to 6000; the 1e-11 is the reduction
    /// error, which only shows within 1e-4 of a zero.
    #[test]
    fn sin_cos_f32_within_two_ulp_of_f64() {
        let check = |x: f32| {
            let (s, c) = sin_cos_f32(x);
            let xs = f64::from(x);
            for (got, want) in [(s, xs.sin()), (c, xs.cos())] {
                let allowed = 2.0 * ulp_f32(want) + 1e-11;
                assert!(
                    (f64::from(got) - want).abs() <= allowed,
                    "x = {x}: got {got}, want {want}"
                );
            }
        };
        for i in -200_000..=200_000 {
            check(i as f32 * 5e-4);
        }
        for i in -6000..=6000 {
            check(i as f32 + 0.3);
        }
        assert!(sin_cos_f32(f32::NAN).0.is_nan());
        assert!(sin_cos_f32(f32::INFINITY).1.is_nan());
    }

    /// The hardware (or library) square root is correctly rounded: equal to
    /// the f64 square root rounded to f32, which is exact rounding because
    /// f64 has more than 2 x 24 + 2 bits.
    #[test]
    fn square_root_is_correctly_rounded() {
        for bits in (0x0000_0001u32..0x7F80_0000).step_by(9973) {
            let x = f32::from_bits(bits);
            assert_eq!(x.square_root(), f64::from(x).sqrt() as f32, "x = {x:e}");
        }
        assert!((-1.0f32).square_root().is_nan());
    }

    /// `larger` and `smaller` agree with `f32::max`/`min` unless `self` is
    /// NaN, which they return.
    #[test]
    fn larger_and_smaller_match_max_and_min() {
        let values = [-2.0f32, -0.5, 0.0, 1.0, 3.5, f32::NAN, f32::INFINITY];
        for &a in &values {
            for &b in &values {
                if a.is_nan() {
                    assert!(a.larger(b).is_nan() && a.smaller(b).is_nan());
                    continue;
                }
                assert_eq!(a.larger(b), a.max(b), "{a} {b}");
                assert_eq!(a.smaller(b), a.min(b), "{a} {b}");
            }
        }
    }
}
