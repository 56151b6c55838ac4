//! Wall heating by Zoby's relations: laminar (4.51), turbulent (4.67).
//!
//! Both are computed as a Stanton number St = q_w / (rho_e u_e (H_aw - H_w)),
//! so that the Reynolds analogy stays defined on an adiabatic wall, where
//! q_w = 0 but St is not.

use super::momentum_thickness::TurbulentCoefficients;
use super::reference_state::{EdgeState, ReferenceState};

/// Laminar Stanton number from (4.51):
/// 0.22 Re_theta^-1 (rho*/rho_e)(mu*/mu_e) Pr^-0.6.
pub fn laminar_stanton(
    re_theta: f64,
    edge: &EdgeState,
    reference: &ReferenceState,
    prandtl: f64,
) -> f64 {
    if re_theta <= 0.0 {
        return 0.0;
    }
    0.22 / re_theta * reference.chapman_rubesin(edge) * prandtl.powf(-0.6)
}

/// Turbulent Stanton number from (4.67):
/// c1 Re_theta^-m (rho*/rho_e)(mu*/mu_e)^m Pr^-0.4.
pub fn turbulent_stanton(
    coefficients: &TurbulentCoefficients,
    re_theta: f64,
    edge: &EdgeState,
    reference: &ReferenceState,
    prandtl: f64,
) -> f64 {
    if re_theta <= 0.0 {
        return 0.0;
    }
    coefficients.c1
        * re_theta.powf(-coefficients.m)
        * (reference.density / edge.density)
        * (reference.viscosity / edge.viscosity).powf(coefficients.m)
        * prandtl.powf(-0.4)
}

/// Wall heat flux into the wall, W/m^2: St rho_e u_e (H_aw - H_w).
pub fn heat_flux(stanton: f64, edge: &EdgeState, reference: &ReferenceState) -> f64 {
    stanton
        * edge.density
        * edge.speed
        * (reference.adiabatic_wall_enthalpy - reference.wall_enthalpy)
}
