//! The floating-point abstraction shared by every numerical routine, so that
//! flight software can pick f32 (FPU-native on Cortex-M4F) or f64.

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
    fn is_finite_value(self) -> bool {
        self.widen().is_finite()
    }
}

impl Scalar for f32 {
    const EPS: Self = f32::EPSILON;
    fn lit(value: f64) -> Self {
        value as f32
    }
    fn widen(self) -> f64 {
        f64::from(self)
    }
}

impl Scalar for f64 {
    const EPS: Self = f64::EPSILON;
    fn lit(value: f64) -> Self {
        value
    }
    fn widen(self) -> f64 {
        self
    }
}

/// Shorthand for `T::lit`.
#[inline]
pub fn c<T: Scalar>(value: f64) -> T {
    T::lit(value)
}
