//! Exact (or classical closed-form) gas-dynamics references for verifying the
//! Euler solver, implemented independently of the solver: normal shock and
//! Rayleigh pitot, planar oblique shock (weak branch), Taylor-Maccoll conical
//! flow, and Billig's sphere stand-off correlation.
//!
//! All functions assume a calorically perfect gas with ratio of specific
//! heats `gamma`; angles are in radians.

// Fixed-size component loops over [f64; 3] and [f64; 5] read clearer with
// indices than with zipped iterators.
#![allow(clippy::needless_range_loop)]

use thiserror::Error;

/// Why an exact reference cannot be evaluated for the given input.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ExactError {
    /// The upstream Mach number must exceed one for a shock to exist.
    #[error("mach = {mach} must be > 1 for a shock")]
    Subsonic {
        /// The Mach number given.
        mach: f64,
    },
    /// The deflection exceeds the maximum for an attached shock.
    #[error("deflection {deflection_rad} rad exceeds the attached-shock limit {max_rad} rad at mach {mach}")]
    Detached {
        /// Requested wedge or cone half-angle.
        deflection_rad: f64,
        /// Largest deflection with an attached shock found.
        max_rad: f64,
        /// Upstream Mach number.
        mach: f64,
    },
    /// gamma must be > 1.
    #[error("gamma = {gamma} must be > 1")]
    InvalidGamma {
        /// The ratio of specific heats given.
        gamma: f64,
    },
    /// A negative or non-finite angle.
    #[error("{field} = {value} must be finite and positive")]
    InvalidAngle {
        /// Name of the input.
        field: &'static str,
        /// Its value.
        value: f64,
    },
}

fn check_inputs(mach: f64, gamma: f64) -> Result<(), ExactError> {
    if !(gamma > 1.0 && gamma.is_finite()) {
        return Err(ExactError::InvalidGamma { gamma });
    }
    if !(mach > 1.0 && mach.is_finite()) {
        return Err(ExactError::Subsonic { mach });
    }
    Ok(())
}

/// State behind a normal shock, as ratios to the upstream state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NormalShock {
    /// p2 / p1.
    pub pressure_ratio: f64,
    /// rho2 / rho1.
    pub density_ratio: f64,
    /// Mach number behind the shock.
    pub downstream_mach: f64,
    /// Total-pressure ratio p02 / p01.
    pub total_pressure_ratio: f64,
}

/// Rankine-Hugoniot relations for a normal shock at upstream Mach `mach`.
pub fn normal_shock(mach: f64, gamma: f64) -> Result<NormalShock, ExactError> {
    check_inputs(mach, gamma)?;
    let m2 = mach * mach;
    let pressure_ratio = 1.0 + 2.0 * gamma / (gamma + 1.0) * (m2 - 1.0);
    let density_ratio = (gamma + 1.0) * m2 / ((gamma - 1.0) * m2 + 2.0);
    let downstream_mach =
        ((1.0 + 0.5 * (gamma - 1.0) * m2) / (gamma * m2 - 0.5 * (gamma - 1.0))).sqrt();
    let total_pressure_ratio = pressure_ratio * isentropic_total_to_static(downstream_mach, gamma)
        / isentropic_total_to_static(mach, gamma);
    Ok(NormalShock {
        pressure_ratio,
        density_ratio,
        downstream_mach,
        total_pressure_ratio,
    })
}

/// p0 / p for isentropic flow at Mach `mach`.
pub fn isentropic_total_to_static(mach: f64, gamma: f64) -> f64 {
    (1.0 + 0.5 * (gamma - 1.0) * mach * mach).powf(gamma / (gamma - 1.0))
}

/// Rayleigh pitot formula: stagnation pressure behind a normal shock over the
/// upstream static pressure, p02 / p1.
pub fn rayleigh_pitot_ratio(mach: f64, gamma: f64) -> Result<f64, ExactError> {
    check_inputs(mach, gamma)?;
    let m2 = mach * mach;
    let g = gamma;
    let first = ((g + 1.0).powi(2) * m2 / (4.0 * g * m2 - 2.0 * (g - 1.0))).powf(g / (g - 1.0));
    Ok(first * (1.0 - g + 2.0 * g * m2) / (g + 1.0))
}

/// Pressure coefficient of a pressure ratio p/p_inf at free-stream Mach `mach`.
pub fn pressure_coefficient(pressure_ratio: f64, mach: f64, gamma: f64) -> f64 {
    (pressure_ratio - 1.0) / (0.5 * gamma * mach * mach)
}

/// Planar oblique shock (weak branch).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ObliqueShock {
    /// Shock angle to the upstream flow, rad.
    pub shock_angle: f64,
    /// p2 / p1.
    pub pressure_ratio: f64,
    /// rho2 / rho1.
    pub density_ratio: f64,
    /// Mach number behind the shock.
    pub downstream_mach: f64,
}

/// Flow deflection produced by a planar shock at angle `shock_angle`
/// (theta-beta-M relation).
pub fn oblique_deflection(mach: f64, shock_angle: f64, gamma: f64) -> f64 {
    let (s, c) = shock_angle.sin_cos();
    let m2 = mach * mach;
    let num = 2.0 * (c / s) * (m2 * s * s - 1.0);
    let den = m2 * (gamma + (2.0 * shock_angle).cos()) + 2.0;
    (num / den).atan()
}

/// Shock angle of maximum deflection (closed form).
fn max_deflection_shock_angle(mach: f64, gamma: f64) -> f64 {
    let m2 = mach * mach;
    let g = gamma;
    let root = ((g + 1.0) * (1.0 + 0.5 * (g - 1.0) * m2 + (g + 1.0) * m2 * m2 / 16.0)).sqrt();
    let sin2 = ((g + 1.0) * m2 / 4.0 - 1.0 + root) / (g * m2);
    sin2.sqrt().asin()
}

/// Weak oblique shock for a wedge (or ramp) of half-angle `deflection`.
pub fn oblique_shock(mach: f64, deflection: f64, gamma: f64) -> Result<ObliqueShock, ExactError> {
    check_inputs(mach, gamma)?;
    if !(deflection > 0.0 && deflection.is_finite()) {
        return Err(ExactError::InvalidAngle {
            field: "deflection",
            value: deflection,
        });
    }
    let mach_angle = (1.0 / mach).asin();
    let beta_max = max_deflection_shock_angle(mach, gamma);
    let max_deflection = oblique_deflection(mach, beta_max, gamma);
    if deflection >= max_deflection {
        return Err(ExactError::Detached {
            deflection_rad: deflection,
            max_rad: max_deflection,
            mach,
        });
    }
    // The deflection rises monotonically from 0 at the Mach angle to its
    // maximum at beta_max: bisection on the weak branch cannot miss the root.
    let shock_angle = bisect(mach_angle, beta_max, |b| {
        oblique_deflection(mach, b, gamma) - deflection
    });
    Ok(shock_state(mach, shock_angle, deflection, gamma))
}

fn shock_state(mach: f64, shock_angle: f64, deflection: f64, gamma: f64) -> ObliqueShock {
    let normal_mach = mach * shock_angle.sin();
    let mn2 = normal_mach * normal_mach;
    let pressure_ratio = 1.0 + 2.0 * gamma / (gamma + 1.0) * (mn2 - 1.0);
    let density_ratio = (gamma + 1.0) * mn2 / ((gamma - 1.0) * mn2 + 2.0);
    let downstream_normal =
        ((1.0 + 0.5 * (gamma - 1.0) * mn2) / (gamma * mn2 - 0.5 * (gamma - 1.0))).sqrt();
    ObliqueShock {
        shock_angle,
        pressure_ratio,
        density_ratio,
        downstream_mach: downstream_normal / (shock_angle - deflection).sin(),
    }
}

/// Bisection for a sign change of `f` on [lo, hi] down to machine precision.
fn bisect(mut lo: f64, mut hi: f64, f: impl Fn(f64) -> f64) -> f64 {
    let f_lo = f(lo);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if (f(mid) > 0.0) == (f_lo > 0.0) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// Surface and shock values of the Taylor-Maccoll conical flow.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ConicalFlow {
    /// Shock angle to the axis, rad.
    pub shock_angle: f64,
    /// Mach number on the cone surface.
    pub surface_mach: f64,
    /// Cone surface pressure over free-stream pressure.
    pub surface_pressure_ratio: f64,
    /// Surface pressure coefficient.
    pub surface_pressure_coefficient: f64,
}

/// Angular step of the Taylor-Maccoll RK4 integration, rad. With RK4 the
/// truncation error is far below 1e-8 in the surface pressure.
const TAYLOR_MACCOLL_STEP: f64 = 2.0e-5;

/// Taylor-Maccoll right-hand side: y = (v_r, v_theta) in units of the
/// maximum speed; returns dy/dtheta.
fn taylor_maccoll_rhs(theta: f64, y: [f64; 2], gamma: f64) -> [f64; 2] {
    let [vr, vt] = y;
    let a = 0.5 * (gamma - 1.0) * (1.0 - vr * vr - vt * vt);
    let dvt = (vt * vt * vr - a * (2.0 * vr + vt / theta.tan())) / (a - vt * vt);
    [vt, dvt]
}

/// Integrates from the shock towards the axis until v_theta = 0 and returns
/// (cone angle, surface speed over maximum speed), or None if the solution
/// never reaches v_theta = 0.
fn integrate_to_cone(mach: f64, shock_angle: f64, gamma: f64) -> Option<(f64, f64)> {
    let deflection = oblique_deflection(mach, shock_angle, gamma);
    let behind = shock_state(mach, shock_angle, deflection, gamma);
    let m2 = behind.downstream_mach;
    let speed = 1.0 / (2.0 / ((gamma - 1.0) * m2 * m2) + 1.0).sqrt();
    let turn = shock_angle - deflection;
    let mut y = [speed * turn.cos(), -speed * turn.sin()];
    let mut theta = shock_angle;
    let h = -TAYLOR_MACCOLL_STEP;
    while theta > 1.0e-6 {
        let k1 = taylor_maccoll_rhs(theta, y, gamma);
        let k2 = taylor_maccoll_rhs(
            theta + 0.5 * h,
            [y[0] + 0.5 * h * k1[0], y[1] + 0.5 * h * k1[1]],
            gamma,
        );
        let k3 = taylor_maccoll_rhs(
            theta + 0.5 * h,
            [y[0] + 0.5 * h * k2[0], y[1] + 0.5 * h * k2[1]],
            gamma,
        );
        let k4 = taylor_maccoll_rhs(theta + h, [y[0] + h * k3[0], y[1] + h * k3[1]], gamma);
        let next = [
            y[0] + h / 6.0 * (k1[0] + 2.0 * k2[0] + 2.0 * k3[0] + k4[0]),
            y[1] + h / 6.0 * (k1[1] + 2.0 * k2[1] + 2.0 * k3[1] + k4[1]),
        ];
        if !(next[0].is_finite() && next[1].is_finite()) {
            return None;
        }
        if next[1] >= 0.0 {
            // Linear interpolation of the zero crossing of v_theta; the
            // step is so small that the interpolation error is O(h^2).
            let fraction = y[1] / (y[1] - next[1]);
            let cone = theta + fraction * h;
            let vr = y[0] + fraction * (next[0] - y[0]);
            return Some((cone, vr));
        }
        y = next;
        theta += h;
    }
    None
}

/// Taylor-Maccoll solution for a cone of half-angle `cone_half_angle` at
/// zero incidence in a free stream of Mach `mach`.
pub fn taylor_maccoll(
    mach: f64,
    cone_half_angle: f64,
    gamma: f64,
) -> Result<ConicalFlow, ExactError> {
    check_inputs(mach, gamma)?;
    if !(cone_half_angle > 0.0 && cone_half_angle.is_finite()) {
        return Err(ExactError::InvalidAngle {
            field: "cone_half_angle",
            value: cone_half_angle,
        });
    }
    let mach_angle = (1.0 / mach).asin();
    let planar_limit = max_deflection_shock_angle(mach, gamma);
    let cone_of = |beta: f64| integrate_to_cone(mach, beta, gamma).map(|(c, _)| c);
    // The cone angle grows with the shock angle on the weak branch; scan for
    // an upper bracket below the planar detachment angle.
    let lo = mach_angle + 1.0e-7;
    let mut hi = lo;
    let mut best = 0.0_f64;
    let scan_steps = 400;
    for step in 1..=scan_steps {
        let beta = mach_angle + (planar_limit - mach_angle) * step as f64 / scan_steps as f64;
        match cone_of(beta) {
            Some(cone) if cone >= cone_half_angle => {
                hi = beta;
                break;
            }
            Some(cone) => best = best.max(cone),
            None => {}
        }
    }
    if hi <= lo {
        return Err(ExactError::Detached {
            deflection_rad: cone_half_angle,
            max_rad: best,
            mach,
        });
    }
    let shock_angle = bisect(lo, hi, |b| cone_of(b).unwrap_or(0.0) - cone_half_angle);
    let (_, surface_speed) =
        integrate_to_cone(mach, shock_angle, gamma).ok_or(ExactError::Detached {
            deflection_rad: cone_half_angle,
            max_rad: best,
            mach,
        })?;
    let v2 = surface_speed * surface_speed;
    let surface_mach = (2.0 / (gamma - 1.0) * v2 / (1.0 - v2)).sqrt();
    let deflection = oblique_deflection(mach, shock_angle, gamma);
    let behind = shock_state(mach, shock_angle, deflection, gamma);
    // Isentropic from just behind the shock to the surface.
    let surface_pressure_ratio = behind.pressure_ratio
        * isentropic_total_to_static(behind.downstream_mach, gamma)
        / isentropic_total_to_static(surface_mach, gamma);
    Ok(ConicalFlow {
        shock_angle,
        surface_mach,
        surface_pressure_ratio,
        surface_pressure_coefficient: pressure_coefficient(surface_pressure_ratio, mach, gamma),
    })
}

/// Billig's (1967) sphere correlation: shock stand-off distance over the
/// sphere radius, 0.143 exp(3.24 / M^2).
pub fn billig_sphere_standoff(mach: f64) -> f64 {
    0.143 * (3.24 / (mach * mach)).exp()
}

/// Billig's (1967) sphere correlation: shock radius of curvature at the axis
/// over the sphere radius, 1.143 exp(0.54 / (M - 1)^1.2).
pub fn billig_sphere_shock_radius(mach: f64) -> f64 {
    1.143 * (0.54 / (mach - 1.0).powf(1.2)).exp()
}

#[cfg(test)]
mod tests {
    use super::*;

    const GAMMA: f64 = 1.4;

    fn rel(a: f64, b: f64) -> f64 {
        (a - b).abs() / b.abs()
    }

    // Reference: verification-cases.md (Taylor-Maccoll cone spot values,
    // 6 significant digits); tolerance 2e-5 relative = printed precision.
    #[test]
    fn taylor_maccoll_matches_spot_values() {
        let m2 = taylor_maccoll(2.0, 10f64.to_radians(), GAMMA).unwrap();
        assert!(rel(m2.shock_angle.to_degrees(), 31.2061) < 2e-5);
        assert!(rel(m2.surface_mach, 1.83403) < 2e-5);
        assert!(rel(m2.surface_pressure_ratio, 1.29252) < 2e-5);
        assert!(rel(m2.surface_pressure_coefficient, 0.10447) < 1e-4);
        let m3 = taylor_maccoll(3.0, 10f64.to_radians(), GAMMA).unwrap();
        assert!(rel(m3.shock_angle.to_degrees(), 21.7147) < 2e-5);
        assert!(rel(m3.surface_pressure_ratio, 1.55113) < 2e-5);
        assert!(rel(m3.surface_pressure_coefficient, 0.08748) < 1e-4);
        let m25 = taylor_maccoll(2.5, 15f64.to_radians(), GAMMA).unwrap();
        assert!(rel(m25.surface_pressure_ratio, 1.80519) < 2e-5);
    }

    // Reference: verification-cases.md oblique-shock spot values.
    #[test]
    fn oblique_shock_matches_spot_values() {
        for (mach, wedge_deg, beta_deg, ratio) in [
            (2.0, 10.0, 39.3139, 1.70658),
            (2.0, 15.0, 45.3436, 2.19465),
            (5.0, 15.0, 24.3217, 4.78083),
        ] {
            let s = oblique_shock(mach, f64::to_radians(wedge_deg), GAMMA).unwrap();
            assert!(
                rel(s.shock_angle.to_degrees(), beta_deg) < 2e-6,
                "{mach} {wedge_deg}"
            );
            assert!(rel(s.pressure_ratio, ratio) < 2e-6, "{mach} {wedge_deg}");
        }
    }

    // Reference: verification-cases.md normal shock / Rayleigh pitot values.
    #[test]
    fn normal_shock_and_pitot_match_spot_values() {
        assert!(rel(rayleigh_pitot_ratio(2.0, GAMMA).unwrap(), 5.64044) < 2e-6);
        assert!(rel(normal_shock(2.0, GAMMA).unwrap().pressure_ratio, 4.5) < 1e-12);
        let pitot3 = rayleigh_pitot_ratio(3.0, GAMMA).unwrap();
        assert!(rel(pitot3, 12.06096) < 2e-6);
        assert!(rel(pressure_coefficient(pitot3, 3.0, GAMMA), 1.75571) < 2e-6);
        // The pitot formula must agree with normal shock + isentropic
        // compression (two independent routes; round-off tolerance).
        let ns = normal_shock(3.0, GAMMA).unwrap();
        let via_shock = ns.pressure_ratio * isentropic_total_to_static(ns.downstream_mach, GAMMA);
        assert!(rel(via_shock, pitot3) < 1e-12);
    }

    // Reference: verification-cases.md Billig values at M = 3 (4 digits).
    #[test]
    fn billig_matches_spot_values() {
        assert!(rel(billig_sphere_standoff(3.0), 0.2050) < 5e-4);
        assert!(rel(billig_sphere_shock_radius(3.0), 1.4459) < 5e-4);
    }

    #[test]
    fn invalid_inputs_are_errors() {
        assert!(matches!(
            oblique_shock(2.0, 30f64.to_radians(), GAMMA),
            Err(ExactError::Detached { .. })
        ));
        assert!(matches!(
            taylor_maccoll(0.8, 0.1, GAMMA),
            Err(ExactError::Subsonic { .. })
        ));
        assert!(matches!(
            taylor_maccoll(2.0, 60f64.to_radians(), GAMMA),
            Err(ExactError::Detached { .. })
        ));
    }
}
