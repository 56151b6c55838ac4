//! Spherical, non-rotating Earth of the thesis (section 3.2.2, horus-2b.md).

use crate::Scalar;

/// Equatorial radius used as the sphere radius, m.
pub const EARTH_RADIUS: f64 = 6_378_137.0;
/// Gravitational parameter, m^3/s^2.
pub const EARTH_MU: f64 = 3.986_004_418e14;

/// A spherical planet.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Planet<T> {
    /// Sphere radius, m.
    pub radius: T,
    /// Gravitational parameter, m^3/s^2.
    pub mu: T,
}

impl<T: Scalar> Planet<T> {
    /// The Earth of horus-2b.md.
    pub fn earth() -> Self {
        Self {
            radius: T::lit(EARTH_RADIUS),
            mu: T::lit(EARTH_MU),
        }
    }

    /// Distance from the planet centre at an altitude, m.
    pub fn radial_distance(&self, altitude: T) -> T {
        self.radius + altitude
    }

    /// Inverse-square gravity at an altitude, m/s^2.
    pub fn gravity(&self, altitude: T) -> T {
        let r = self.radial_distance(altitude);
        self.mu / (r * r)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Reference: mu / R_e^2 = 9.7983 m/s^2 for the WGS84 radius (exact arithmetic).
    #[test]
    fn surface_gravity() {
        let g = Planet::<f64>::earth().gravity(0.0);
        assert!((g - 3.986_004_418e14 / 6_378_137.0f64.powi(2)).abs() < 1e-12);
        assert!((g - 9.7983).abs() < 1e-4);
    }
}
