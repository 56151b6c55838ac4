//! HLLC flux (Toro, Spruce and Speares 1994) with Einfeldt wave speeds.

// Fixed-size component loops over [f64; 3] and [f64; 5] read clearer with
// indices than with zipped iterators.
#![allow(clippy::needless_range_loop)]

use super::super::gas::{Gas, Primitive};
use super::unit_normal;

/// Star-region conserved state of side `w` for a wave of speed `s` and a
/// contact of speed `s_star`.
#[inline]
fn star_state(gas: &Gas, w: &Primitive, un: f64, n: [f64; 3], s: f64, s_star: f64) -> [f64; 5] {
    let factor = w[0] * (s - un) / (s - s_star);
    let energy = gas.conserved(w)[4] / w[0];
    let shift = s_star - un;
    [
        factor,
        factor * (w[1] + shift * n[0]),
        factor * (w[2] + shift * n[1]),
        factor * (w[3] + shift * n[2]),
        factor * (energy + shift * (s_star + w[4] / (w[0] * (s - un)))),
    ]
}

/// HLLC flux through `area` (left to right).
#[inline]
pub fn hllc(gas: &Gas, l: &Primitive, r: &Primitive, area: [f64; 3]) -> [f64; 5] {
    let (n, magnitude) = unit_normal(area);
    let unl = l[1] * n[0] + l[2] * n[1] + l[3] * n[2];
    let unr = r[1] * n[0] + r[2] * n[1] + r[3] * n[2];
    let cl = gas.sound_speed(l);
    let cr = gas.sound_speed(r);
    // Roe averages for the Einfeldt bounds.
    let sl_w = l[0].sqrt();
    let sr_w = r[0].sqrt();
    let wl = sl_w / (sl_w + sr_w);
    let wr = 1.0 - wl;
    let un_roe = wl * unl + wr * unr;
    let u_roe = [
        wl * l[1] + wr * r[1],
        wl * l[2] + wr * r[2],
        wl * l[3] + wr * r[3],
    ];
    let h_roe = wl * gas.total_enthalpy(l) + wr * gas.total_enthalpy(r);
    let q2 = u_roe[0] * u_roe[0] + u_roe[1] * u_roe[1] + u_roe[2] * u_roe[2];
    let c_roe = ((gas.gamma - 1.0) * (h_roe - 0.5 * q2)).max(1e-12).sqrt();
    let s_left = (unl - cl).min(un_roe - c_roe);
    let s_right = (unr + cr).max(un_roe + c_roe);
    let scale = |f: [f64; 5]| f.map(|v| v * magnitude);
    if s_left >= 0.0 {
        return scale(gas.normal_flux(l, n));
    }
    if s_right <= 0.0 {
        return scale(gas.normal_flux(r, n));
    }
    let s_star = (r[4] - l[4] + l[0] * unl * (s_left - unl) - r[0] * unr * (s_right - unr))
        / (l[0] * (s_left - unl) - r[0] * (s_right - unr));
    let (w, un, s) = if s_star >= 0.0 {
        (l, unl, s_left)
    } else {
        (r, unr, s_right)
    };
    let f = gas.normal_flux(w, n);
    let u = gas.conserved(w);
    let star = star_state(gas, w, un, n, s, s_star);
    let mut flux = [0.0; 5];
    for k in 0..5 {
        flux[k] = (f[k] + s * (star[k] - u[k])) * magnitude;
    }
    flux
}
