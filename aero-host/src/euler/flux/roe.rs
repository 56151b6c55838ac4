//! Roe flux with Harten's entropy fix.

// Fixed-size component loops over [f64; 3] and [f64; 5] read clearer with
// indices than with zipped iterators.
#![allow(clippy::needless_range_loop)]

use super::super::gas::{Gas, Primitive};
use super::unit_normal;

/// Harten's smoothing of |lambda| inside a band of half-width `delta`.
#[inline]
fn harten(lambda: f64, delta: f64) -> f64 {
    let a = lambda.abs();
    if a < delta {
        0.5 * (a * a / delta + delta)
    } else {
        a
    }
}

/// Roe flux through `area` (left to right).
#[inline]
pub fn roe(gas: &Gas, l: &Primitive, r: &Primitive, area: [f64; 3], entropy_fix: f64) -> [f64; 5] {
    let (n, magnitude) = unit_normal(area);
    let fl = gas.normal_flux(l, n);
    let fr = gas.normal_flux(r, n);
    let hl = gas.total_enthalpy(l);
    let hr = gas.total_enthalpy(r);
    let sl = l[0].sqrt();
    let sr = r[0].sqrt();
    let wl = sl / (sl + sr);
    let wr = 1.0 - wl;
    let rho = sl * sr;
    let u = [
        wl * l[1] + wr * r[1],
        wl * l[2] + wr * r[2],
        wl * l[3] + wr * r[3],
    ];
    let h = wl * hl + wr * hr;
    let q2 = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
    let c2 = ((gas.gamma - 1.0) * (h - 0.5 * q2)).max(1e-12);
    let c = c2.sqrt();
    let un = u[0] * n[0] + u[1] * n[1] + u[2] * n[2];
    let d_rho = r[0] - l[0];
    let d_p = r[4] - l[4];
    let du = [r[1] - l[1], r[2] - l[2], r[3] - l[3]];
    let d_un = du[0] * n[0] + du[1] * n[1] + du[2] * n[2];
    let delta = entropy_fix * c;
    let lam_minus = harten(un - c, delta);
    let lam_plus = harten(un + c, delta);
    let lam_mid = un.abs();
    let a_minus = lam_minus * (d_p - rho * c * d_un) / (2.0 * c2);
    let a_plus = lam_plus * (d_p + rho * c * d_un) / (2.0 * c2);
    let a_entropy = lam_mid * (d_rho - d_p / c2);
    let shear = [
        du[0] - d_un * n[0],
        du[1] - d_un * n[1],
        du[2] - d_un * n[2],
    ];
    let a_shear = lam_mid * rho;
    let u_dot_shear = u[0] * shear[0] + u[1] * shear[1] + u[2] * shear[2];
    let mut out = [0.0; 5];
    out[0] = a_minus + a_plus + a_entropy;
    for d in 0..3 {
        out[d + 1] = a_minus * (u[d] - c * n[d])
            + a_plus * (u[d] + c * n[d])
            + a_entropy * u[d]
            + a_shear * shear[d];
    }
    out[4] = a_minus * (h - c * un)
        + a_plus * (h + c * un)
        + a_entropy * 0.5 * q2
        + a_shear * u_dot_shear;
    let mut flux = [0.0; 5];
    for k in 0..5 {
        flux[k] = 0.5 * (fl[k] + fr[k] - out[k]) * magnitude;
    }
    flux
}
