//! Ideal-gas state: conserved and primitive variables, conversions, physical
//! flux, and the free stream.
//!
//! The solver works in non-dimensional variables: density over the
//! free-stream density, velocity over the free-stream speed of sound and
//! pressure over rho_inf a_inf^2 (so p_inf = 1 / gamma). Lengths stay in
//! metres; only the local time step depends on them.

// Fixed-size component loops over [f64; 3] and [f64; 5] read clearer with
// indices than with zipped iterators.
#![allow(clippy::needless_range_loop)]

use crate::surface::{FreestreamState, GasModel};

/// Conserved variables (rho, rho u, rho v, rho w, E).
pub type Conserved = [f64; 5];
/// Primitive variables (rho, u, v, w, p).
pub type Primitive = [f64; 5];

/// Calorically perfect gas as seen by the flux kernels.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Gas {
    /// Ratio of specific heats.
    pub gamma: f64,
}

impl Gas {
    /// Primitive from conserved variables.
    #[inline]
    pub fn primitive(&self, u: &Conserved) -> Primitive {
        let rho = u[0];
        let inv = 1.0 / rho;
        let (vx, vy, vz) = (u[1] * inv, u[2] * inv, u[3] * inv);
        let kinetic = 0.5 * rho * (vx * vx + vy * vy + vz * vz);
        [rho, vx, vy, vz, (self.gamma - 1.0) * (u[4] - kinetic)]
    }

    /// Conserved from primitive variables.
    #[inline]
    pub fn conserved(&self, w: &Primitive) -> Conserved {
        let rho = w[0];
        let kinetic = 0.5 * rho * (w[1] * w[1] + w[2] * w[2] + w[3] * w[3]);
        [
            rho,
            rho * w[1],
            rho * w[2],
            rho * w[3],
            w[4] / (self.gamma - 1.0) + kinetic,
        ]
    }

    /// Speed of sound.
    #[inline]
    pub fn sound_speed(&self, w: &Primitive) -> f64 {
        (self.gamma * w[4] / w[0]).sqrt()
    }

    /// Total enthalpy per unit mass.
    #[inline]
    pub fn total_enthalpy(&self, w: &Primitive) -> f64 {
        self.gamma / (self.gamma - 1.0) * w[4] / w[0]
            + 0.5 * (w[1] * w[1] + w[2] * w[2] + w[3] * w[3])
    }

    /// Physical flux through the (not necessarily unit) normal `n`.
    #[inline]
    pub fn normal_flux(&self, w: &Primitive, n: [f64; 3]) -> [f64; 5] {
        let un = w[1] * n[0] + w[2] * n[1] + w[3] * n[2];
        let mass = w[0] * un;
        [
            mass,
            mass * w[1] + w[4] * n[0],
            mass * w[2] + w[4] * n[1],
            mass * w[3] + w[4] * n[2],
            mass * self.total_enthalpy(w),
        ]
    }

    /// True if density and pressure are positive and finite.
    #[inline]
    pub fn is_physical(w: &Primitive) -> bool {
        w[0] > 0.0 && w[4] > 0.0 && w.iter().all(|v| v.is_finite())
    }
}

/// Free-stream conditions as given by the user.
///
/// Angles follow the flight-mechanics convention with the body frame
/// (x forward, y right, z down): the vehicle's velocity relative to the air
/// is V (cos a cos b, sin b, sin a cos b) in body axes. The mesh frame is
/// x aft, y right, z up (x_mesh = -x_body, z_mesh = -z_body), so the air
/// velocity seen by the mesh is V (cos a cos b, -sin b, sin a cos b): at
/// positive alpha the air comes from below (w > 0, upward), at positive beta
/// from the right (v < 0).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Freestream {
    /// Mach number.
    pub mach: f64,
    /// Angle of attack, rad.
    pub alpha: f64,
    /// Sideslip angle, rad.
    pub beta: f64,
    /// Static pressure, Pa.
    pub pressure: f64,
    /// Static temperature, K.
    pub temperature: f64,
    /// Gas model.
    pub gas: GasModel,
}

impl Freestream {
    /// Unit vector of the air velocity in the mesh frame.
    pub fn direction(&self) -> [f64; 3] {
        let (sa, ca) = self.alpha.sin_cos();
        let (sb, cb) = self.beta.sin_cos();
        [ca * cb, -sb, sa * cb]
    }

    /// Dimensional state (SI) in the mesh frame.
    pub fn state(&self) -> FreestreamState {
        let density = self.pressure / (self.gas.gas_constant * self.temperature);
        let sound = (self.gas.gamma * self.gas.gas_constant * self.temperature).sqrt();
        let speed = self.mach * sound;
        FreestreamState {
            density,
            velocity: self.direction().map(|d| d * speed),
            pressure: self.pressure,
            temperature: self.temperature,
            mach: self.mach,
        }
    }

    /// Non-dimensional free-stream primitive state.
    pub fn primitive(&self) -> Primitive {
        let d = self.direction();
        [
            1.0,
            self.mach * d[0],
            self.mach * d[1],
            self.mach * d[2],
            1.0 / self.gas.gamma,
        ]
    }

    /// Scales from non-dimensional to SI: (density, velocity, pressure).
    pub fn scales(&self) -> (f64, f64, f64) {
        let s = self.state();
        let sound = (self.gas.gamma * self.gas.gas_constant * self.temperature).sqrt();
        (s.density, sound, s.density * sound * sound)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn conversions_round_trip() {
        let gas = Gas { gamma: 1.4 };
        let w = [1.3, 0.2, -0.4, 0.9, 0.8];
        let back = gas.primitive(&gas.conserved(&w));
        for k in 0..5 {
            assert!((back[k] - w[k]).abs() < 1e-14);
        }
    }

    // Reference: the sign convention documented on `Freestream`.
    #[test]
    fn angle_convention() {
        let f = Freestream {
            mach: 2.0,
            alpha: 0.2,
            beta: 0.1,
            pressure: 1e5,
            temperature: 300.0,
            gas: GasModel::default(),
        };
        let d = f.direction();
        assert!(d[0] > 0.0 && d[1] < 0.0 && d[2] > 0.0);
        assert!(((d[2] / d[0]).atan() - 0.2).abs() < 1e-14);
        let p = f.primitive();
        let gas = Gas { gamma: 1.4 };
        assert!((gas.sound_speed(&p) - 1.0).abs() < 1e-14);
    }
}
