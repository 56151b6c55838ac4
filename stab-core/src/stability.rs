//! Static stability verdicts (thesis 3.3) and the trim solver.

use crate::model::AeroDerivatives;
use crate::Scalar;

/// The sign a static derivative should have for stability.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum PreferredSign {
    /// Negative is stabilising.
    Negative,
    /// Positive is stabilising.
    Positive,
    /// No preferred sign: ideally zero (symmetric vehicle), judged by size.
    Zero,
}

/// Verdict on one derivative.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum Verdict {
    /// Has the preferred sign.
    Stable,
    /// Has the opposite sign.
    Unstable,
    /// Exactly zero (or, for `PreferredSign::Zero`, small).
    Neutral,
    /// `PreferredSign::Zero` derivative that is not small: cross-coupling.
    Coupled,
}

/// One judged derivative.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct JudgedDerivative<T> {
    /// Value, per radian.
    pub value: T,
    /// Preferred sign.
    pub preferred: PreferredSign,
    /// Verdict.
    pub verdict: Verdict,
}

/// Static stability picture of one flight condition.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct StaticStability<T> {
    /// C_m_alpha: longitudinal (negative preferred).
    pub pitch_alpha: JudgedDerivative<T>,
    /// C_l_beta: lateral, dihedral effect (negative preferred).
    pub roll_beta: JudgedDerivative<T>,
    /// C_n_beta: directional, weathercock (positive preferred).
    pub yaw_beta: JudgedDerivative<T>,
    /// C_m_beta: pitch due to sideslip, ideally zero; "coupled" when larger
    /// than 10 % of |C_m_alpha|.
    pub pitch_beta: JudgedDerivative<T>,
}

impl<T: Scalar> StaticStability<T> {
    /// Every derivative zero and neutral (what [`static_stability`] gives
    /// for zero derivatives): a placeholder to be overwritten.
    pub fn zeroed() -> Self {
        let neutral = |preferred| JudgedDerivative {
            value: T::zero(),
            preferred,
            verdict: Verdict::Neutral,
        };
        Self {
            pitch_alpha: neutral(PreferredSign::Negative),
            roll_beta: neutral(PreferredSign::Negative),
            yaw_beta: neutral(PreferredSign::Positive),
            pitch_beta: neutral(PreferredSign::Zero),
        }
    }

    /// `true` when every signed derivative has its preferred sign.
    pub fn all_stable(&self) -> bool {
        [self.pitch_alpha, self.roll_beta, self.yaw_beta]
            .iter()
            .all(|d| d.verdict == Verdict::Stable)
    }
}

fn judge<T: Scalar>(value: T, preferred: PreferredSign) -> JudgedDerivative<T> {
    let verdict = if value == T::zero() {
        Verdict::Neutral
    } else {
        let positive = value > T::zero();
        match (preferred, positive) {
            (PreferredSign::Positive, true) | (PreferredSign::Negative, false) => Verdict::Stable,
            _ => Verdict::Unstable,
        }
    };
    JudgedDerivative {
        value,
        preferred,
        verdict,
    }
}

/// Judges the static derivatives of thesis 3.3.
pub fn static_stability<T: Scalar>(aero: &AeroDerivatives<T>) -> StaticStability<T> {
    let coupling_limit = T::lit(0.1) * aero.pitch_alpha.abs();
    let pitch_beta = JudgedDerivative {
        value: aero.pitch_beta,
        preferred: PreferredSign::Zero,
        verdict: if aero.pitch_beta.abs() <= coupling_limit {
            Verdict::Neutral
        } else {
            Verdict::Coupled
        },
    };
    StaticStability {
        pitch_alpha: judge(aero.pitch_alpha, PreferredSign::Negative),
        roll_beta: judge(aero.roll_beta, PreferredSign::Negative),
        yaw_beta: judge(aero.yaw_beta, PreferredSign::Positive),
        pitch_beta,
    }
}

/// A trim point.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Trim<T> {
    /// Trim value of the free variable (elevon deflection or alpha), rad.
    pub value: T,
    /// C_m left at the solution.
    pub residual: T,
    /// Function evaluations used.
    pub evaluations: u32,
}

/// Why trimming failed.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum TrimError<E> {
    /// C_m does not change sign between the limits: no trim there.
    NoTrimWithinLimits {
        /// C_m at the lower limit.
        at_lower: f64,
        /// C_m at the upper limit.
        at_upper: f64,
    },
    /// Limits not finite or not increasing.
    InvalidLimits,
    /// The moment function failed.
    Evaluation(E),
    /// Bracket found but not reduced to tolerance within the budget.
    NoConvergence,
}

/// Samples scanned for a sign change before the bracket is refined, so a
/// non-monotonic C_m curve still finds the root nearest the lower limit.
pub const TRIM_SCAN_SAMPLES: u32 = 16;
/// Refinement budget (Illinois false position converges superlinearly).
pub const TRIM_MAX_REFINEMENTS: u32 = 60;

/// Finds x in [lower, upper] with `pitch_moment(x) = 0` to `tolerance` in x.
pub fn solve_trim<T: Scalar, E>(
    mut pitch_moment: impl FnMut(T) -> Result<T, E>,
    lower: T,
    upper: T,
    tolerance: T,
) -> Result<Trim<T>, TrimError<E>> {
    if !(lower.is_finite_value() && upper.is_finite_value()) || lower >= upper {
        return Err(TrimError::InvalidLimits);
    }
    let mut evaluations = 0u32;
    let mut eval = |x: T, count: &mut u32| {
        *count += 1;
        pitch_moment(x).map_err(TrimError::Evaluation)
    };
    let step = (upper - lower) / T::lit(f64::from(TRIM_SCAN_SAMPLES));
    let (mut a, mut fa) = (lower, eval(lower, &mut evaluations)?);
    let at_lower = fa.widen();
    let mut bracket = None;
    for k in 1..=TRIM_SCAN_SAMPLES {
        let b = if k == TRIM_SCAN_SAMPLES {
            upper
        } else {
            lower + step * T::lit(f64::from(k))
        };
        let fb = eval(b, &mut evaluations)?;
        if fa == T::zero() {
            return Ok(Trim {
                value: a,
                residual: fa,
                evaluations,
            });
        }
        if (fa < T::zero()) != (fb < T::zero()) || fb == T::zero() {
            bracket = Some((a, fa, b, fb));
            break;
        }
        a = b;
        fa = fb;
    }
    let Some((mut a, mut fa, mut b, mut fb)) = bracket else {
        return Err(TrimError::NoTrimWithinLimits {
            at_lower,
            at_upper: fa.widen(),
        });
    };
    let mut side = 0i8;
    for _ in 0..TRIM_MAX_REFINEMENTS {
        let x = (a * fb - b * fa) / (fb - fa);
        let fx = eval(x, &mut evaluations)?;
        if fx == T::zero() || (b - a).abs() <= tolerance {
            return Ok(Trim {
                value: x,
                residual: fx,
                evaluations,
            });
        }
        if (fx < T::zero()) == (fb < T::zero()) {
            b = x;
            fb = fx;
            if side == -1 {
                fa /= T::lit(2.0);
            }
            side = -1;
        } else {
            a = x;
            fa = fx;
            if side == 1 {
                fb /= T::lit(2.0);
            }
            side = 1;
        }
        if (b - a).abs() <= tolerance {
            let (value, residual) = if fa.abs() < fb.abs() {
                (a, fa)
            } else {
                (b, fb)
            };
            return Ok(Trim {
                value,
                residual,
                evaluations,
            });
        }
    }
    Err(TrimError::NoConvergence)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Exact root of a linear C_m(delta) = -0.01 (delta - 0.1): delta = 0.1.
    #[test]
    fn trims_linear_moment() {
        let trim = solve_trim(|d: f64| Ok::<_, ()>(-0.01 * (d - 0.1)), -0.5, 0.5, 1e-10).unwrap();
        assert!((trim.value - 0.1).abs() < 1e-9);
    }

    /// Root of a cubic C_m = x^3 - 0.2 (exact: 0.2^(1/3)).
    #[test]
    fn trims_nonlinear_moment() {
        let trim = solve_trim(|x: f64| Ok::<_, ()>(x * x * x - 0.2), -1.0, 1.0, 1e-12).unwrap();
        assert!((trim.value - 0.2f64.cbrt()).abs() < 1e-10);
    }

    #[test]
    fn reports_missing_trim() {
        let err = solve_trim(|x: f64| Ok::<_, ()>(0.05 + 0.01 * x), -0.3, 0.3, 1e-9).unwrap_err();
        assert!(matches!(err, TrimError::NoTrimWithinLimits { .. }));
        let err = solve_trim(|_x: f64| Err::<f64, _>("table"), -0.3, 0.3, 1e-9).unwrap_err();
        assert_eq!(err, TrimError::Evaluation("table"));
        assert_eq!(
            solve_trim(|x: f64| Ok::<_, ()>(x), 1.0, -1.0, 1e-9),
            Err(TrimError::InvalidLimits)
        );
    }

    /// Thesis 3.3: C_m_alpha < 0, C_l_beta < 0, C_n_beta > 0 are stabilising.
    /// Table 6.7 has C_m_alpha > 0 and C_n_beta < 0: both unstable.
    #[test]
    fn verdicts_follow_thesis_signs() {
        let aero = AeroDerivatives {
            pitch_alpha: 0.00072,
            roll_beta: -0.0013594,
            yaw_beta: -0.000484,
            ..AeroDerivatives::default()
        };
        let s = static_stability(&aero);
        assert_eq!(s.pitch_alpha.verdict, Verdict::Unstable);
        assert_eq!(s.roll_beta.verdict, Verdict::Stable);
        assert_eq!(s.yaw_beta.verdict, Verdict::Unstable);
        assert_eq!(s.pitch_beta.verdict, Verdict::Neutral);
        assert!(!s.all_stable());
    }
}
