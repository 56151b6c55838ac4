//! Numerical fluxes through a dual face: pure functions of the left and
//! right primitive states, the gas and the face area vector (pointing from
//! left to right). Each returns the flux integrated over the face.

// Fixed-size component loops over [f64; 3] and [f64; 5] read clearer with
// indices than with zipped iterators.
#![allow(clippy::needless_range_loop)]

mod ausm;
mod hllc;
mod roe;

pub use ausm::ausm_plus_up;
pub use hllc::hllc;
pub use roe::roe;

use super::gas::{Gas, Primitive};
use serde::{Deserialize, Serialize};

/// Choice of the convective flux, fixed for a run.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum FluxScheme {
    /// Roe's approximate Riemann solver with Harten's entropy fix; the fix
    /// width is `entropy_fix` times the Roe-averaged speed of sound.
    Roe {
        /// Harten entropy-fix width relative to the sound speed (0.05-0.2).
        entropy_fix: f64,
    },
    /// HLLC (Toro, Spruce and Speares) with Einfeldt/Roe wave-speed bounds.
    Hllc,
    /// AUSM+-up (Liou 2006), robust at low Mach number.
    AusmPlusUp,
}

impl Default for FluxScheme {
    fn default() -> Self {
        FluxScheme::Roe { entropy_fix: 0.1 }
    }
}

/// Splits an area vector into (unit normal, area).
#[inline]
pub(crate) fn unit_normal(area: [f64; 3]) -> ([f64; 3], f64) {
    let magnitude = (area[0] * area[0] + area[1] * area[1] + area[2] * area[2]).sqrt();
    let inv = 1.0 / magnitude;
    ([area[0] * inv, area[1] * inv, area[2] * inv], magnitude)
}

/// Evaluates the chosen scheme.
#[inline]
pub fn numerical_flux(
    scheme: FluxScheme,
    gas: &Gas,
    left: &Primitive,
    right: &Primitive,
    area: [f64; 3],
    freestream_mach: f64,
) -> [f64; 5] {
    match scheme {
        FluxScheme::Roe { entropy_fix } => roe(gas, left, right, area, entropy_fix),
        FluxScheme::Hllc => hllc(gas, left, right, area),
        FluxScheme::AusmPlusUp => ausm_plus_up(gas, left, right, area, freestream_mach),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const SCHEMES: [FluxScheme; 3] = [
        FluxScheme::Roe { entropy_fix: 0.1 },
        FluxScheme::Hllc,
        FluxScheme::AusmPlusUp,
    ];

    // Reference: consistency F(w, w) = physical flux (exact identity;
    // round-off tolerance).
    #[test]
    fn fluxes_are_consistent() {
        let gas = Gas { gamma: 1.4 };
        let area = [0.3, -0.2, 0.5];
        for w in [
            [1.0, 0.5, 0.1, -0.2, 0.7],
            [0.8, 2.5, 0.0, 0.3, 0.6],
            [1.2, -1.9, 0.2, 0.1, 0.9],
        ] {
            let exact = gas.normal_flux(&w, area);
            for scheme in SCHEMES {
                let f = numerical_flux(scheme, &gas, &w, &w, area, 0.5);
                for k in 0..5 {
                    assert!((f[k] - exact[k]).abs() < 1e-12, "{scheme:?} {k}");
                }
            }
        }
    }

    // Reference: a stationary contact (equal pressure, zero normal velocity)
    // is resolved exactly by Roe and HLLC: zero mass flux.
    #[test]
    fn stationary_contact_is_exact() {
        let gas = Gas { gamma: 1.4 };
        let l = [1.0, 0.0, 0.3, 0.0, 0.7];
        let r = [0.4, 0.0, -0.2, 0.0, 0.7];
        for scheme in [FluxScheme::Roe { entropy_fix: 0.1 }, FluxScheme::Hllc] {
            let f = numerical_flux(scheme, &gas, &l, &r, [1.0, 0.0, 0.0], 0.5);
            assert!(f[0].abs() < 1e-14, "{scheme:?}");
            assert!((f[1] - 0.7).abs() < 1e-14, "{scheme:?}");
        }
    }

    // Reference: supersonic upwinding, F = F(left) when both states move
    // faster than sound to the right.
    #[test]
    fn supersonic_flux_is_upwind() {
        let gas = Gas { gamma: 1.4 };
        let l = [1.0, 3.0, 0.0, 0.0, 1.0 / 1.4];
        let r = [1.5, 2.6, 0.1, 0.0, 1.0];
        let exact = gas.normal_flux(&l, [1.0, 0.0, 0.0]);
        for scheme in SCHEMES {
            let f = numerical_flux(scheme, &gas, &l, &r, [1.0, 0.0, 0.0], 3.0);
            for k in 0..5 {
                assert!((f[k] - exact[k]).abs() < 1e-12, "{scheme:?} {k}");
            }
        }
    }
}
