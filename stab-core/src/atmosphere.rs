//! U.S. Standard Atmosphere 1976, 0 to 86 km geometric altitude.
//!
//! Temperatures are the molecular-scale temperature T_M of the standard. Below
//! 80 km it equals the kinetic temperature; between 80 and 86 km the two differ
//! by at most 0.04 % (mean molecular weight ratio 0.999579 at 86 km), which is
//! below the accuracy any TAEM analysis needs, so the correction is not applied.

use crate::Scalar;

/// Sea-level gravity used to define geopotential altitude, m/s^2.
pub const STANDARD_GRAVITY: f64 = 9.806_65;
/// Effective Earth radius of the standard for the geopotential conversion, m.
pub const GEOPOTENTIAL_EARTH_RADIUS: f64 = 6_356_766.0;
/// Specific gas constant of air, J/(kg K) (R* / M0 of the standard).
pub const GAS_CONSTANT_AIR: f64 = 287.052_87;
/// Ratio of specific heats of air.
pub const GAMMA_AIR: f64 = 1.4;
/// Sutherland coefficient b, kg/(m s sqrt(K)).
pub const SUTHERLAND_B: f64 = 1.458e-6;
/// Sutherland temperature S, K.
pub const SUTHERLAND_S: f64 = 110.4;
/// Highest geometric altitude covered, m.
pub const MAX_ALTITUDE: f64 = 86_000.0;

/// Base geopotential altitude (m), base temperature (K), lapse rate (K/m) and
/// base pressure (Pa) of each layer, from the standard's Table 4.
const LAYERS: [(f64, f64, f64, f64); 7] = [
    (0.0, 288.15, -0.0065, 101_325.0),
    (11_000.0, 216.65, 0.0, 22_632.06),
    (20_000.0, 216.65, 0.001, 5_474.889),
    (32_000.0, 228.65, 0.0028, 868.018_7),
    (47_000.0, 270.65, 0.0, 110.906_3),
    (51_000.0, 270.65, -0.0028, 66.938_87),
    (71_000.0, 214.65, -0.002, 3.956_420),
];

/// Atmospheric state at one altitude, SI.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct AtmosphereState<T> {
    /// Temperature, K.
    pub temperature: T,
    /// Pressure, Pa.
    pub pressure: T,
    /// Density, kg/m^3.
    pub density: T,
    /// Speed of sound, m/s.
    pub speed_of_sound: T,
    /// Dynamic viscosity (Sutherland), Pa s.
    pub viscosity: T,
}

/// Why an atmosphere query failed.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum AtmosphereError {
    /// Altitude was NaN or infinite.
    NonFiniteAltitude,
    /// Altitude outside 0..=86 km (the value, m).
    OutOfRange(f64),
}

impl core::fmt::Display for AtmosphereError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            Self::NonFiniteAltitude => write!(f, "altitude is not a finite number"),
            Self::OutOfRange(h) => write!(
                f,
                "altitude {h} m is outside the US76 range 0..{MAX_ALTITUDE} m"
            ),
        }
    }
}

/// Geopotential altitude (m) of a geometric altitude (m).
pub fn geopotential_altitude(geometric: f64) -> f64 {
    geopotential::<f64>(geometric)
}

fn geopotential<T: Scalar>(geometric: T) -> T {
    let radius = T::lit(GEOPOTENTIAL_EARTH_RADIUS);
    radius * geometric / (radius + geometric)
}

/// Sutherland's law for air.
pub fn sutherland_viscosity(temperature: f64) -> f64 {
    sutherland::<f64>(temperature)
}

fn sutherland<T: Scalar>(temperature: T) -> T {
    T::lit(SUTHERLAND_B) * temperature * temperature.square_root()
        / (temperature + T::lit(SUTHERLAND_S))
}

/// US76 state at a geometric altitude (m), computed in `T`.
///
/// In f64 this is the standard to rounding. In f32 (all-f32 `powf`/`expf`,
/// so a single-precision FPU never falls back to software f64) the
/// exponentials amplify the rounding of their arguments, most where the
/// exponent `g0 / (R lapse)` is large (34 in 20-32 km): pressure and density
/// stay within 1e-5 relative of the f64 values over 0-86 km (test
/// `f32_matches_f64_over_the_whole_range`), far below what any TAEM
/// analysis resolves.
pub fn us76<T: Scalar>(geometric_altitude: T) -> Result<AtmosphereState<T>, AtmosphereError> {
    if !geometric_altitude.is_finite_value() {
        return Err(AtmosphereError::NonFiniteAltitude);
    }
    if geometric_altitude < T::zero() || geometric_altitude > T::lit(MAX_ALTITUDE) {
        return Err(AtmosphereError::OutOfRange(geometric_altitude.widen()));
    }
    let h = geopotential(geometric_altitude);
    let (base_h, base_t, lapse, base_p) = LAYERS
        .iter()
        .rev()
        .find(|layer| h >= T::lit(layer.0))
        .copied()
        .unwrap_or(LAYERS[0]);
    let dh = h - T::lit(base_h);
    let base_t_value = T::lit(base_t);
    let temperature = base_t_value + T::lit(lapse) * dh;
    let exponent = STANDARD_GRAVITY / GAS_CONSTANT_AIR;
    let pressure = if lapse == 0.0 {
        T::lit(base_p) * (-T::lit(exponent) * dh / base_t_value).exponential()
    } else {
        T::lit(base_p) * (base_t_value / temperature).power(T::lit(exponent / lapse))
    };
    let density = pressure / (T::lit(GAS_CONSTANT_AIR) * temperature);
    Ok(AtmosphereState {
        temperature,
        pressure,
        density,
        speed_of_sound: (T::lit(GAMMA_AIR * GAS_CONSTANT_AIR) * temperature).square_root(),
        viscosity: sutherland(temperature),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rel(a: f64, b: f64) -> f64 {
        (a - b).abs() / b.abs()
    }

    /// Reference: US76 tables as quoted in verification-cases.md (5, 12, 20, 25 km).
    /// Tolerance 2e-5 relative: the table values carry 6-7 significant digits.
    #[test]
    fn matches_published_us76_values() {
        let cases = [
            (5_000.0, 255.6755, 54_048.29, 0.736_428, 320.5455),
            (12_000.0, 216.65, 19_399.45, 0.311_938, 295.0696),
            (20_000.0, 216.65, 5_529.31, 0.088_909_9, 295.0696),
            (25_000.0, 221.5521, 2_549.22, 0.040_083_9, 298.3891),
        ];
        for (h, t, p, rho, a) in cases {
            let s = us76(h).unwrap();
            assert!(rel(s.temperature, t) < 2e-5, "T at {h}: {}", s.temperature);
            assert!(rel(s.pressure, p) < 2e-5, "p at {h}: {}", s.pressure);
            assert!(rel(s.density, rho) < 2e-5, "rho at {h}: {}", s.density);
            assert!(
                rel(s.speed_of_sound, a) < 2e-5,
                "a at {h}: {}",
                s.speed_of_sound
            );
        }
    }

    /// Reference: sea level of the standard, mu = 1.7894e-5 Pa s (US76 Table I).
    #[test]
    fn sea_level_viscosity() {
        let s = us76(0.0f64).unwrap();
        assert!(rel(s.viscosity, 1.7894e-5) < 1e-4);
        assert!(rel(s.density, 1.225) < 1e-4);
    }

    /// Layer tops must be continuous (pressure base values are consistent).
    #[test]
    fn continuous_across_layer_boundaries() {
        for &(base_h, ..) in LAYERS.iter().skip(1) {
            let z = base_h * GEOPOTENTIAL_EARTH_RADIUS / (GEOPOTENTIAL_EARTH_RADIUS - base_h);
            let below = us76(z - 1e-3).unwrap();
            let above = us76(z + 1e-3).unwrap();
            assert!(rel(below.pressure, above.pressure) < 1e-5, "at {base_h}");
            assert!(rel(below.temperature, above.temperature) < 1e-6);
        }
    }

    #[test]
    fn rejects_bad_altitudes() {
        assert_eq!(us76(f64::NAN), Err(AtmosphereError::NonFiniteAltitude));
        assert!(matches!(us76(-1.0f64), Err(AtmosphereError::OutOfRange(_))));
        assert!(matches!(
            us76(86_001.0f64),
            Err(AtmosphereError::OutOfRange(_))
        ));
        let f = us76(20_000.0f32).unwrap();
        assert!(rel(f64::from(f.density), 0.088_909_9) < 1e-5);
    }

    /// The f32 atmosphere against the f64 one (itself checked against the
    /// standard above) every 10 m from 0 to 86 km: temperature and speed of
    /// sound within 1e-6, pressure and density within 1e-5 relative (the
    /// bound the docs of `us76` state).
    #[test]
    fn f32_matches_f64_over_the_whole_range() {
        let mut worst = [0.0f64; 4];
        for step in 0..=8_600 {
            let h = f64::from(step) * 10.0;
            let single = us76(h as f32).unwrap();
            let double = us76(f64::from(h as f32)).unwrap();
            let errors = [
                rel(f64::from(single.temperature), double.temperature),
                rel(f64::from(single.speed_of_sound), double.speed_of_sound),
                rel(f64::from(single.pressure), double.pressure),
                rel(f64::from(single.density), double.density),
            ];
            for (w, e) in worst.iter_mut().zip(errors) {
                *w = w.max(e);
            }
        }
        std::println!(
            "worst relative errors (T, a, p, rho): {:.2e} {:.2e} {:.2e} {:.2e}",
            worst[0],
            worst[1],
            worst[2],
            worst[3]
        );
        assert!(worst[0] < 1e-6 && worst[1] < 1e-6, "{worst:?}");
        assert!(worst[2] < 1e-5 && worst[3] < 1e-5, "{worst:?}");
    }
}
