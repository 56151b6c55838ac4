//! Exact (or classical closed-form) gas-dynamics references for verifying the
//! Euler solver, implemented independently of the solver: normal shock and
//! Rayleigh pitot, planar oblique shock (weak branch), Taylor-Maccoll conical
//! flow, Stone's first-order theory of a cone at small incidence, and
//! Billig's sphere stand-off correlation.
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
    /// The reference cannot be evaluated to its stated precision for this
    /// input (e.g. first-order cone theory for a half-angle so small that
    /// the shock is nearly a Mach wave).
    #[error("{field} = {value}: outside the range where this reference is evaluated accurately")]
    Inaccurate {
        /// Name of the input.
        field: &'static str,
        /// Its value.
        value: f64,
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

/// One classical fourth-order Runge-Kutta step of dy/dx = f(x, y).
fn rk4_step<const N: usize>(
    f: impl Fn(f64, [f64; N]) -> [f64; N],
    x: f64,
    y: [f64; N],
    h: f64,
) -> [f64; N] {
    let shifted = |k: &[f64; N], scale: f64| {
        let mut out = y;
        for i in 0..N {
            out[i] += scale * k[i];
        }
        out
    };
    let k1 = f(x, y);
    let k2 = f(x + 0.5 * h, shifted(&k1, 0.5 * h));
    let k3 = f(x + 0.5 * h, shifted(&k2, 0.5 * h));
    let k4 = f(x + h, shifted(&k3, h));
    let mut next = y;
    for i in 0..N {
        next[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    }
    next
}

/// (v_r, v_theta) just behind a conical shock of angle `shock_angle`, in
/// units of the maximum speed.
fn velocity_behind_shock(mach: f64, shock_angle: f64, gamma: f64) -> [f64; 2] {
    let deflection = oblique_deflection(mach, shock_angle, gamma);
    let behind = shock_state(mach, shock_angle, deflection, gamma);
    let m2 = behind.downstream_mach;
    let speed = 1.0 / (2.0 / ((gamma - 1.0) * m2 * m2) + 1.0).sqrt();
    let turn = shock_angle - deflection;
    [speed * turn.cos(), -speed * turn.sin()]
}

/// Integrates from the shock towards the axis until v_theta = 0 and returns
/// (cone angle, surface speed over maximum speed), or None if the solution
/// never reaches v_theta = 0.
fn integrate_to_cone(mach: f64, shock_angle: f64, gamma: f64) -> Option<(f64, f64)> {
    let mut y = velocity_behind_shock(mach, shock_angle, gamma);
    let mut theta = shock_angle;
    let h = -TAYLOR_MACCOLL_STEP;
    while theta > 1.0e-6 {
        let next = rk4_step(|t, v| taylor_maccoll_rhs(t, v, gamma), theta, y, h);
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

/// A sharp cone at small incidence, to first order in the angle of attack.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ConeAtIncidence {
    /// The zero-incidence (Taylor-Maccoll) flow the perturbation is about.
    pub zero_incidence: ConicalFlow,
    /// Surface pressure slope over the zero-incidence surface pressure, per
    /// rad: p = p_c (1 + alpha * slope * cos(phi)) with the azimuth phi
    /// measured from the windward ray.
    pub surface_pressure_slope: f64,
    /// Tilt of the shock cone towards the free-stream direction over alpha:
    /// 0 if the shock stays coaxial with the cone, 1 if it turns with the
    /// free stream. The shock is theta_s - alpha * tilt * cos(phi) (phi from
    /// the windward ray).
    pub shock_tilt_ratio: f64,
    /// Normal-force slope dC_N/dalpha at alpha -> 0, per rad, on the base
    /// area pi (L tan theta)^2 of a cone of axial length L.
    pub normal_force_slope: f64,
}

/// RK4 steps of the first-order perturbation from the shock to the wall
/// (in the variable of `stone_integrate`). Ten times as many change the
/// normal-force slope by less than 1e-6 relative (measured at half-angles
/// of 1 to 20 deg, Mach 1.5 to 100; unit test
/// `stone_theory_is_step_converged`).
const STONE_STEPS: usize = 4000;

/// Angular gap, rad, at which the perturbation integration stops short of
/// the wall: there the basic-flow v_theta, which divides the w1 equation,
/// is still far from zero (-2 u0 gap, well resolved by the shock-angle
/// polish), and v1 and p1, regular at the wall, differ from their wall
/// values by O(gap): 1e-6 relative.
const STONE_WALL_GAP: f64 = 1.0e-7;

/// Right-hand side, d/dtheta, of the basic flow (u0, v0) and its
/// first-order perturbation at incidence: velocities in units of the
/// maximum speed, the perturbation per radian of alpha, with
/// u = u0 + alpha u1 cos(phi), v = v0 + alpha v1 cos(phi),
/// w = alpha w1 sin(phi), p = p0 (1 + alpha P cos(phi)), and the entropy
/// perturbation s1 / c_p = `entropy` cos(phi) constant (it is convected
/// along the basic-flow streamlines, which cross theta).
///
/// Derived from the steady Euler equations in spherical coordinates
/// (r, theta, phi) about the cone axis, with d/dr = 0 (conical flow):
/// r-momentum gives u1' = v1; theta-momentum and continuity give a linear
/// 2x2 system for (v1', P'), regular while the basic cross-flow
/// v0^2 < a0^2; phi-momentum gives
/// v0 w1' + u0 w1 + v0 w1 cot theta = P a0^2 / (gamma sin theta). The
/// density perturbation follows from P and the entropy:
/// rho1 / rho0 = P / gamma - s1 / c_p.
fn stone_rhs(theta: f64, y: [f64; 6], entropy: f64, gamma: f64) -> [f64; 6] {
    let [u0, v0, u1, v1, w1, p] = y;
    let [du0, dv0] = taylor_maccoll_rhs(theta, [u0, v0], gamma);
    let a2 = 0.5 * (gamma - 1.0) * (1.0 - u0 * u0 - v0 * v0);
    // dp0/dtheta over rho0, from the basic theta-momentum equation.
    let g = -v0 * (dv0 + u0);
    let r = p / gamma - entropy;
    let (sin, cos) = theta.sin_cos();
    let momentum = -(v1 * (dv0 + u0) + u1 * v0 + (p - r) * g);
    let continuity = -(2.0 * (u1 + r * u0)
        + cos / sin * (v1 + r * v0)
        + r * dv0
        + g / a2 * (v1 + r * v0)
        + w1 / sin);
    let det = v0 * v0 - a2;
    let dv1 = (momentum * v0 - a2 * continuity) / det;
    let dp = gamma * (v0 * continuity - momentum) / det;
    let dw1 = (p * a2 / (gamma * sin) - u0 * w1 - v0 * w1 * cos / sin) / v0;
    [du0, dv0, v1, dv1, dw1, dp]
}

/// State and entropy perturbation just behind the shock for a shock
/// displacement theta_s = beta + alpha * `shift` cos(phi) (phi from the
/// leeward ray), from the Rankine-Hugoniot relations linearised in alpha
/// and transferred to the unperturbed shock cone theta = beta by a Taylor
/// step of the basic flow. Free stream along (cos alpha, sin alpha) in the
/// (axis, phi = 0) plane.
fn stone_shock_values(mach: f64, beta: f64, shift: f64, gamma: f64) -> ([f64; 6], f64) {
    let [u0, v0] = velocity_behind_shock(mach, beta, gamma);
    let [_, dv0] = taylor_maccoll_rhs(beta, [u0, v0], gamma);
    let a2 = 0.5 * (gamma - 1.0) * (1.0 - u0 * u0 - v0 * v0);
    let dp0 = -gamma * v0 * (dv0 + u0) / a2;
    let k = 0.5 * (gamma - 1.0) * mach * mach;
    let speed = (k / (1.0 + k)).sqrt();
    let (sin, cos) = beta.sin_cos();
    let mn = mach * sin;
    let mn2 = mn * mn;
    let gp = gamma + 1.0;
    // Velocity ratio across the shock, v_n2 / v_n1 = rho1 / rho2.
    let f0 = ((gamma - 1.0) * mn2 + 2.0) / (gp * mn2);
    // The incidence and the shock shift both change the angle between the
    // free stream and the shock: only their difference enters.
    let free = 1.0 - shift;
    let d_mn = -mach * cos * free;
    let u_b = speed * sin * free;
    let v_b = speed * cos * free * ((gamma - 1.0) / gp - 2.0 / (gp * mn2));
    let w_b = speed * (shift * (1.0 - f0) - 1.0);
    let p_b = 4.0 * gamma / gp * mn * d_mn / (1.0 + 2.0 * gamma / gp * (mn2 - 1.0));
    let r_b = 4.0 * d_mn / (gp * mn2 * mn * f0);
    let state = [
        u0,
        v0,
        u_b - shift * v0,
        v_b - shift * dv0,
        w_b,
        p_b - shift * dp0,
    ];
    (state, p_b / gamma - r_b)
}

/// Integrates the first-order perturbation from the shock cone `beta` to the
/// wall of the cone `cone` and returns the state there and the entropy
/// perturbation. The independent variable is sigma in [0, 1] with
/// theta = cone + (beta - cone) sigma^2 (3 - 2 sigma): near the wall the
/// cross-flow w1 goes as W + C sqrt(theta - cone) (the basic-flow
/// v0 -> -2 u0 (theta - cone) divides its equation), which is smooth in
/// sigma, and near a weak shock, where v0^2 -> a0^2 makes the equations
/// stiff, the steps shrink as well.
fn stone_integrate(
    mach: f64,
    beta: f64,
    cone: f64,
    shift: f64,
    gamma: f64,
    steps: usize,
) -> ([f64; 6], f64) {
    let (mut y, entropy) = stone_shock_values(mach, beta, shift, gamma);
    let span = beta - cone;
    let theta_of = |sigma: f64| cone + span * sigma * sigma * (3.0 - 2.0 * sigma);
    // sigma at which theta - cone = STONE_WALL_GAP (sigma^2 (3 - 2 sigma)
    // is 3 sigma^2 to 1e-4 relative there).
    let sigma_wall = (STONE_WALL_GAP / (3.0 * span)).sqrt();
    let h = -(1.0 - sigma_wall) / steps as f64;
    let rhs = |sigma: f64, y: [f64; 6]| {
        let d = stone_rhs(theta_of(sigma), y, entropy, gamma);
        let dtheta = 6.0 * span * sigma * (1.0 - sigma);
        d.map(|x| dtheta * x)
    };
    for step in 0..steps {
        y = rk4_step(rhs, 1.0 + step as f64 * h, y, h);
    }
    (y, entropy)
}

/// Stone's first-order theory of a sharp cone at small incidence: the
/// surface pressure, shock tilt and normal-force slope to first order in
/// alpha, exact within that theory (inviscid, calorically perfect gas,
/// attached shock).
///
/// Theory: A. H. Stone, "On supersonic flow past a slightly yawing cone",
/// J. Math. Phys. 27 (1948) 67-81; tabulated by Z. Kopal, "Tables of
/// supersonic flow around yawing cones", MIT Tech. Rep. 3 (1947) and by
/// J. L. Sims, "Tables for supersonic flow around right circular cones at
/// small angle of attack", NASA SP-3007 (1964). The equations here were
/// derived afresh from the Euler equations (see `stone_rhs`) and integrated
/// from the linearised Rankine-Hugoniot conditions at the shock to the
/// wall, with the shock tilt fixed by the wall condition v1 = 0 (two
/// integrations, since everything is linear in the tilt).
///
/// The entropy (vortical) layer: first-order theory carries the shock's
/// entropy perturbation, constant along each basic-flow streamline, right
/// to the wall, whereas the true wall entropy is the same on every ray
/// (Ferri 1951). The density and temperature perturbations are therefore
/// wrong in a layer at the wall whose thickness vanishes with alpha; the
/// pressure is not, because it is continuous across that layer (the
/// theta-momentum balance across a vanishing thickness), so the surface
/// pressure, and with it the normal force, of this outer solution is the
/// correct first-order one. The remaining wall singularity of the outer
/// solution, a sqrt(theta - theta_c) behaviour of the cross-flow w1, is
/// removed by integrating in sqrt(theta - theta_c).
pub fn cone_at_small_incidence(
    mach: f64,
    cone_half_angle: f64,
    gamma: f64,
) -> Result<ConeAtIncidence, ExactError> {
    stone_theory(mach, cone_half_angle, gamma, STONE_STEPS)
}

fn stone_theory(
    mach: f64,
    cone_half_angle: f64,
    gamma: f64,
    steps: usize,
) -> Result<ConeAtIncidence, ExactError> {
    let zero_incidence = taylor_maccoll(mach, cone_half_angle, gamma)?;
    let beta = polish_shock_angle(
        mach,
        zero_incidence.shock_angle,
        cone_half_angle,
        gamma,
        steps,
    );
    let integrate = |shift| stone_integrate(mach, beta, cone_half_angle, shift, gamma, steps);
    let (coaxial, _) = integrate(0.0);
    let (turned, _) = integrate(1.0);
    check_basic_flow_reaches_wall(&coaxial, cone_half_angle)?;
    // Wall tangency v1 = 0, linear in the shock shift.
    let shift = coaxial[3] / (coaxial[3] - turned[3]);
    let leeward_slope = coaxial[5] + shift * (turned[5] - coaxial[5]);
    let surface_pressure_slope = -leeward_slope;
    // C_N = -(1/(q S_base)) * integral of p cos(phi) over the cone; with p
    // from above this is alpha * slope * p_c cos(theta) / (2 q sin(theta)).
    let normal_force_slope = surface_pressure_slope * zero_incidence.surface_pressure_ratio
        / (gamma * mach * mach * cone_half_angle.tan());
    Ok(ConeAtIncidence {
        zero_incidence,
        surface_pressure_slope,
        shock_tilt_ratio: shift,
        normal_force_slope,
    })
}

/// Secant refinement of the Taylor-Maccoll shock angle so that the basic
/// flow of `stone_integrate` itself has v0 = -2 u0 STONE_WALL_GAP where it
/// stops, i.e. its wall is at the cone. Near a weak shock (slender cones)
/// the cone angle is so sensitive to the shock angle that the two
/// integrators' walls would otherwise differ by more than the gap.
fn polish_shock_angle(mach: f64, beta: f64, cone: f64, gamma: f64, steps: usize) -> f64 {
    let residual = |b: f64| {
        let (wall, _) = stone_integrate(mach, b, cone, 0.0, gamma, steps);
        wall[1] / (2.0 * wall[0] * STONE_WALL_GAP) + 1.0
    };
    let (mut b0, mut r0) = (beta, residual(beta));
    let mut b1 = beta * (1.0 + 1.0e-10);
    for _ in 0..8 {
        if r0.abs() < 1.0e-3 {
            break;
        }
        let r1 = residual(b1);
        if !(r1.is_finite()) || r1 == r0 {
            break;
        }
        let next = b1 - r1 * (b1 - b0) / (r1 - r0);
        (b0, r0, b1) = (b1, r1, next);
    }
    b0
}

/// Guard on the polish: the basic flow must end at v0 = -2 u0 gap. Below
/// about 1 deg at Mach 2 the shock is so close to a Mach wave that the
/// polish fails; the w1 equation would then meet its singular point away
/// from the stopping point and the result would not be first-order theory:
/// refuse it.
fn check_basic_flow_reaches_wall(wall: &[f64; 6], cone_half_angle: f64) -> Result<(), ExactError> {
    let expected = -2.0 * wall[0] * STONE_WALL_GAP;
    let mismatch = (wall[1] - expected).abs() / expected.abs();
    if mismatch < 0.1 {
        Ok(())
    } else {
        Err(ExactError::Inaccurate {
            field: "cone_half_angle",
            value: cone_half_angle,
        })
    }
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

    /// Total-enthalpy perturbation of a first-order state, which the shock
    /// conserves and the Euler equations carry unchanged along streamlines:
    /// h1 + u0 u1 + v0 v1 with h1 = a0^2 (P / gamma + s1 / ((gamma - 1) c_p)).
    fn enthalpy_perturbation(y: &[f64; 6], entropy: f64) -> f64 {
        let [u0, v0, u1, v1, _, p] = *y;
        let a2 = 0.5 * (GAMMA - 1.0) * (1.0 - u0 * u0 - v0 * v0);
        a2 * (p / GAMMA + entropy / (GAMMA - 1.0)) + u0 * u1 + v0 * v1
    }

    // Reference: an exact solution of the linearised equations. With the
    // shock shifted fully with the free stream (shift 1) the perturbation
    // must be the zero-incidence flow about the free-stream axis seen from
    // the cone axis, whose wall values are v1 = -v0'(theta_c) = 2 u0(theta_c)
    // and P = -p0'/p0 = 0. Tolerance: the integration stops
    // STONE_WALL_GAP = 1e-7 rad off the wall, where these differ from the
    // wall values by O(gap) (measured 1e-6 relative in v1, P up to 4e-6).
    #[test]
    fn stone_shifted_shock_reproduces_the_turned_axisymmetric_flow() {
        for (mach, cone_deg) in [
            (1.5, 10.0),
            (2.0, 5.0),
            (2.0, 10.0),
            (3.0, 20.0),
            (5.0, 15.0),
        ] {
            let cone = f64::to_radians(cone_deg);
            let beta = taylor_maccoll(mach, cone, GAMMA).unwrap().shock_angle;
            let (wall, _) = stone_integrate(mach, beta, cone, 1.0, GAMMA, STONE_STEPS);
            assert!(
                rel(wall[3], 2.0 * wall[0]) < 1e-5,
                "M {mach} / {cone_deg}: v1 {}",
                wall[3]
            );
            assert!(wall[5].abs() < 2e-5, "M {mach} / {cone_deg}: P {}", wall[5]);
        }
    }

    // Reference: conservation of total enthalpy (an exact integral of the
    // Euler equations, not used in the integration). It checks the
    // linearised Rankine-Hugoniot values, computed from separate relations
    // for u1, v1, P and s1, and the perturbation equations, at the wall.
    // Tolerance: round-off and RK4 truncation (measured below 1e-10).
    #[test]
    fn stone_perturbation_conserves_total_enthalpy() {
        for (mach, cone_deg) in [(1.5, 10.0), (2.0, 15.0), (5.0, 15.0)] {
            let cone = f64::to_radians(cone_deg);
            let beta = taylor_maccoll(mach, cone, GAMMA).unwrap().shock_angle;
            for shift in [0.0, 0.5, 1.0] {
                let (shock, entropy) = stone_shock_values(mach, beta, shift, GAMMA);
                let (wall, _) = stone_integrate(mach, beta, cone, shift, GAMMA, STONE_STEPS);
                for (where_, y) in [("shock", shock), ("wall", wall)] {
                    let h1 = enthalpy_perturbation(&y, entropy);
                    assert!(
                        h1.abs() < 1e-8,
                        "M {mach} / {cone_deg} shift {shift} {where_}: {h1:e}"
                    );
                }
            }
        }
    }

    // Reference: slender-body theory (Munk; Tsien 1938 for the cone),
    // C_N_alpha = 2 per rad on the base area as theta -> 0. First-order
    // theory must approach it from below monotonically; at 1 deg it is
    // within 0.5 % (measured at Mach 2: 1.9928 at 1 deg, 1.9781 at 2 deg,
    // 1.9597 at 3 deg, 1.9182 at 5 deg; the deficit roughly triples per
    // doubling of theta, as a theta^2 ln theta correction does).
    #[test]
    fn stone_normal_force_slope_tends_to_slender_body_value() {
        let slopes: Vec<f64> = [5.0, 3.0, 2.0, 1.0]
            .iter()
            .map(|&d| {
                cone_at_small_incidence(2.0, f64::to_radians(d), GAMMA)
                    .unwrap()
                    .normal_force_slope
            })
            .collect();
        assert!(
            slopes.windows(2).all(|w| w[0] < w[1] && w[1] < 2.0),
            "{slopes:?}"
        );
        assert!((slopes[3] / 2.0 - 1.0).abs() < 0.005, "{slopes:?}");
    }

    // Reference: hypersonic trend. As M grows at fixed half-angle the
    // slope must settle (hypersonic independence) near the Newtonian
    // 2 cos^2(theta); Newtonian theory is itself approximate, so the
    // tolerance is 5 % (measured at 10 deg: 1.922 at M 10, 1.958 at M 20,
    // Newtonian 1.940) and the change from M 20 to M 40 below 1 %.
    #[test]
    fn stone_normal_force_slope_follows_hypersonic_trend() {
        let cone = 10f64.to_radians();
        let newtonian = 2.0 * cone.cos().powi(2);
        let slope = |m: f64| {
            cone_at_small_incidence(m, cone, GAMMA)
                .unwrap()
                .normal_force_slope
        };
        let (m10, m20, m40) = (slope(10.0), slope(20.0), slope(40.0));
        for s in [m10, m20, m40] {
            assert!(rel(s, newtonian) < 0.05, "{s} against {newtonian}");
        }
        assert!(rel(m40, m20) < 0.01, "M 20 {m20}, M 40 {m40}");
    }

    // Reference: the same theory with ten times the steps. Tolerance
    // 1e-6 relative (the documented step error of STONE_STEPS).
    #[test]
    fn stone_theory_is_step_converged() {
        for (mach, cone_deg) in [(1.5, 10.0), (2.0, 1.0), (2.0, 10.0), (5.0, 15.0)] {
            let cone = f64::to_radians(cone_deg);
            let coarse = stone_theory(mach, cone, GAMMA, STONE_STEPS).unwrap();
            let fine = stone_theory(mach, cone, GAMMA, 10 * STONE_STEPS).unwrap();
            assert!(
                rel(coarse.normal_force_slope, fine.normal_force_slope) < 1e-6,
                "M {mach} / {cone_deg}: {} against {}",
                coarse.normal_force_slope,
                fine.normal_force_slope
            );
        }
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
        assert!(matches!(
            cone_at_small_incidence(2.0, 60f64.to_radians(), GAMMA),
            Err(ExactError::Detached { .. })
        ));
        assert!(matches!(
            cone_at_small_incidence(0.9, 0.1, GAMMA),
            Err(ExactError::Subsonic { .. })
        ));
        assert!(matches!(
            cone_at_small_incidence(2.0, 0.5f64.to_radians(), GAMMA),
            Err(ExactError::Inaccurate { .. })
        ));
    }
}
