//! AUSM+-up (Liou, J. Comput. Phys. 214, 2006) for all speeds.

// Fixed-size component loops over [f64; 3] and [f64; 5] read clearer with
// indices than with zipped iterators.
#![allow(clippy::needless_range_loop)]

use super::super::gas::{Gas, Primitive};
use super::unit_normal;

const K_P: f64 = 0.25;
const K_U: f64 = 0.75;
const SIGMA: f64 = 1.0;
const BETA: f64 = 0.125;

#[inline]
fn m2(m: f64, sign: f64) -> f64 {
    sign * 0.25 * (m + sign) * (m + sign)
}

#[inline]
fn m4(m: f64, sign: f64) -> f64 {
    if m.abs() >= 1.0 {
        0.5 * (m + sign * m.abs())
    } else {
        m2(m, sign) * (1.0 - sign * 16.0 * BETA * m2(m, -sign))
    }
}

#[inline]
fn p5(m: f64, sign: f64, alpha: f64) -> f64 {
    if m.abs() >= 1.0 {
        0.5 * (1.0 + sign * m.signum())
    } else {
        m2(m, sign) * ((sign * 2.0 - m) - sign * 16.0 * alpha * m * m2(m, -sign))
    }
}

/// AUSM+-up flux through `area` (left to right); `freestream_mach` sets the
/// low-Mach scaling.
#[inline]
pub fn ausm_plus_up(
    gas: &Gas,
    l: &Primitive,
    r: &Primitive,
    area: [f64; 3],
    freestream_mach: f64,
) -> [f64; 5] {
    let (n, magnitude) = unit_normal(area);
    let unl = l[1] * n[0] + l[2] * n[1] + l[3] * n[2];
    let unr = r[1] * n[0] + r[2] * n[1] + r[3] * n[2];
    // Arithmetic-mean interface sound speed (a simplification of Liou's
    // critical-speed form; it keeps the scheme consistent and upwind).
    let a = 0.5 * (gas.sound_speed(l) + gas.sound_speed(r));
    let ml = unl / a;
    let mr = unr / a;
    let mean_m2 = 0.5 * (unl * unl + unr * unr) / (a * a);
    let mo2 = mean_m2.max(freestream_mach * freestream_mach).min(1.0);
    let mo = mo2.sqrt();
    let fa = mo * (2.0 - mo);
    let alpha = 3.0 / 16.0 * (-4.0 + 5.0 * fa * fa);
    let rho_mid = 0.5 * (l[0] + r[0]);
    let m_half = m4(ml, 1.0) + m4(mr, -1.0)
        - K_P / fa * (1.0 - SIGMA * mean_m2).max(0.0) * (r[4] - l[4]) / (rho_mid * a * a);
    let pl = p5(ml, 1.0, alpha);
    let pr = p5(mr, -1.0, alpha);
    let p_half = pl * l[4] + pr * r[4] - K_U * pl * pr * (l[0] + r[0]) * fa * a * (unr - unl);
    let (w, mass) = if m_half > 0.0 {
        (l, a * m_half * l[0])
    } else {
        (r, a * m_half * r[0])
    };
    let h = gas.total_enthalpy(w);
    [
        mass * magnitude,
        (mass * w[1] + p_half * n[0]) * magnitude,
        (mass * w[2] + p_half * n[1]) * magnitude,
        (mass * w[3] + p_half * n[2]) * magnitude,
        mass * h * magnitude,
    ]
}
