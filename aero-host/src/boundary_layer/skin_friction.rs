//! Skin-friction models (thesis 4.6.2), all as functions of the local
//! momentum-thickness Reynolds number so that they apply on the equivalent
//! body as well as on a flat plate.

use super::finite::max_keep_nan;
use super::momentum_thickness::{TurbulentCoefficients, LAMINAR_COEFFICIENT};
use super::reference_state::{EdgeState, ReferenceState};

/// Blasius with Eckert correction (4.55). On a flat plate
/// Re_theta = 0.664 sqrt(C* Re_x), so c_f = 0.664 sqrt(C*/Re_x) becomes
/// c_f = 0.664^2 C* / Re_theta.
pub fn blasius_eckert(re_theta: f64, edge: &EdgeState, reference: &ReferenceState) -> f64 {
    if re_theta <= 0.0 {
        return 0.0;
    }
    LAMINAR_COEFFICIENT * LAMINAR_COEFFICIENT * reference.chapman_rubesin(edge) / re_theta
}

/// Reynolds analogy (4.57): c_f = 2 St Pr^(2/3).
///
/// Measured against the van Driest II data at M = 2 on an adiabatic plate
/// (turbulent St from (4.67)): 17.6 % (Re_theta = 25 000) to 31.5 %
/// (Re_theta = 400) low, slightly beyond the thesis's ~30 % engineering
/// agreement; the laminar form is within 2.5 % of Colburn's analogy.
pub fn reynolds_analogy(stanton: f64, prandtl: f64) -> f64 {
    2.0 * stanton * prandtl.powf(2.0 / 3.0)
}

/// Zoby's simple turbulent relation (4.68), c_f = 2 c1 Re_theta^-m, with the
/// reference-state factors (rho*/rho_e)(mu*/mu_e)^m that make it the local
/// momentum-integral slope d theta/dx of (4.59) on a flat plate (the thesis
/// prints the incompressible form, which these factors reduce to).
pub fn zoby_turbulent(
    coefficients: &TurbulentCoefficients,
    re_theta: f64,
    edge: &EdgeState,
    reference: &ReferenceState,
) -> f64 {
    if re_theta <= 0.0 {
        return 0.0;
    }
    2.0 * coefficients.c1
        * re_theta.powf(-coefficients.m)
        * (reference.density / edge.density)
        * (reference.viscosity / edge.viscosity).powf(coefficients.m)
}

/// Incompressible Karman-Schoenherr law in Re_theta:
/// 1/c_f = 17.08 (log10 Re_theta)^2 + 25.11 log10 Re_theta + 6.012.
pub fn karman_schoenherr(re_theta: f64) -> f64 {
    let l = max_keep_nan(re_theta, 1.0).log10();
    1.0 / (17.08 * l * l + 25.11 * l + 6.012)
}

/// van Driest II (thesis (4.70)-(4.74) for A, B and the compressibility
/// factor F_c = (T_aw/T_e - 1) / (asin A + asin B)^2): the incompressible law
/// is evaluated at Re_theta mu_e/mu_w and divided by F_c. The thesis prints
/// White's Re_x form (4.69); the Re_theta form used here is the same
/// transformation applied to the Karman-Schoenherr law, which needs no
/// equivalent plate length on a general body.
pub fn van_driest_ii(re_theta: f64, edge: &EdgeState, reference: &ReferenceState) -> f64 {
    if re_theta <= 0.0 {
        return 0.0;
    }
    let fc = van_driest_compressibility_factor(edge, reference);
    karman_schoenherr(re_theta * edge.viscosity / reference.wall_viscosity) / fc
}

/// F_c of van Driest II with a^2 = (T_aw - T_e)/T_w (= r (gamma-1)/2 M_e^2
/// T_e/T_w) and b = T_aw/T_w - 1. At vanishing Mach number the 0/0 form is
/// replaced by its limit F_c = (sqrt(T_w/T_e) + 1)^2 / 4.
pub fn van_driest_compressibility_factor(edge: &EdgeState, reference: &ReferenceState) -> f64 {
    let tw = reference.wall_temperature;
    let te = edge.temperature;
    let taw = reference.adiabatic_wall_temperature;
    let a_sq = (taw - te) / tw;
    if a_sq < 1e-8 {
        let root = (tw / te).sqrt() + 1.0;
        return 0.25 * root * root;
    }
    let b = taw / tw - 1.0;
    let root = (b * b + 4.0 * a_sq).sqrt();
    let big_a = (2.0 * a_sq - b) / root;
    let big_b = b / root;
    let angle = big_a.clamp(-1.0, 1.0).asin() + big_b.clamp(-1.0, 1.0).asin();
    (taw / te - 1.0) / (angle * angle)
}
