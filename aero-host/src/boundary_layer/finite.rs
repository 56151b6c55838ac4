//! NaN-preserving bounds. `f64::max`/`f64::min` return the other operand when
//! one is NaN, so `nan.max(1.0) == 1.0`: a failed intermediate result would
//! silently become a plausible number (issue #16: NaN Re_theta became 1 and
//! gave c_f = 0.083). Every bound on a computed boundary-layer quantity goes
//! through these, so that a NaN reaches the per-node status check instead.

/// `value.max(floor)`, but NaN stays NaN.
pub fn max_keep_nan(value: f64, floor: f64) -> f64 {
    if value.is_nan() {
        value
    } else {
        value.max(floor)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Reference: IEEE 754 semantics of `f64::max` (returns the non-NaN operand).
    #[test]
    fn nan_is_not_clamped() {
        assert_eq!(f64::NAN.max(1.0), 1.0, "the trap this helper avoids");
        assert!(max_keep_nan(f64::NAN, 1.0).is_nan());
        assert_eq!(max_keep_nan(0.5, 1.0), 1.0);
        assert_eq!(max_keep_nan(2.0, 1.0), 2.0);
        assert_eq!(max_keep_nan(f64::INFINITY, 1.0), f64::INFINITY);
    }
}
