//! One flight condition for the `modes` command: the `point.toml` schema, its
//! validation, and the conversion to stab-core inputs.
//!
//! ```toml
//! [vehicle]       # SI: mass (kg), s_ref (m^2), b_ref, c_ref (m), ixx, iyy, izz (kg m^2)
//! [condition]     # mach, altitude (m), optional density (kg/m^3) and temperature (K)
//!                 # (else US76), alpha_deg, gamma_deg, sigma_deg, beta_deg = 0,
//!                 # gamma_dot (rad/s) = 0 or gamma_dot_from_state = true
//! [coefficients]  # cd, cl, cd_alpha, cl_alpha, cs_beta, cm_alpha, cl_beta, cn_beta,
//!                 # cd_mach, cl_mach, cm_mach; optional cm_beta, cm_delta_e,
//!                 # cl_delta_a, cn_delta_a, cn_delta_r; angle derivatives per radian
//!                 # unless derivatives_per = "degree"
//! ```
//! `cl` is the lift coefficient C_L, `cl_beta` the rolling-moment derivative
//! C_l_beta (the usual lower-case spelling of both). `cs_beta` follows the
//! thesis equations' convention (side force positive to the left, see
//! `stab_core::model::AeroDerivatives::side_beta`), as in thesis Table 6.7.

use serde::{Deserialize, Serialize};
use stab_core::atmosphere::{us76, GAMMA_AIR, GAS_CONSTANT_AIR};
use stab_core::model::{
    AeroDerivatives, FlightPathRate, MassProperties, ReferenceGeometry, ReferenceState, Vehicle,
};
use std::path::Path;

/// Errors reading or validating a point file; each names the file and field.
#[derive(Debug, thiserror::Error)]
pub enum PointError {
    /// The file could not be read.
    #[error("cannot read {path}: {source}")]
    Io {
        /// File path.
        path: String,
        /// Cause.
        source: std::io::Error,
    },
    /// TOML syntax or schema error (the message names line and field).
    #[error("{path}: {message}")]
    Parse {
        /// File path.
        path: String,
        /// Parser message.
        message: String,
    },
    /// A value is out of its domain.
    #[error("{path}: field `{field}`: {reason}")]
    Invalid {
        /// File path.
        path: String,
        /// Field, e.g. `condition.mach`.
        field: &'static str,
        /// Why.
        reason: String,
    },
}

/// Mach numbers a point may have: below 0.05 the dimensional derivatives
/// vanish with the dynamic pressure; above 40 no re-entry vehicle flies.
pub const MACH_RANGE: (f64, f64) = (0.05, 40.0);
/// Altitudes a point may have, m: a few hundred metres below sea level to
/// the edge of the sensible atmosphere (a given density may go past US76).
pub const ALTITUDE_RANGE_M: (f64, f64) = (-500.0, 200_000.0);
/// Air temperatures, K (exclusive lower bound).
pub const TEMPERATURE_RANGE_K: (f64, f64) = (0.0, 5000.0);
/// Air densities, kg/m^3 (exclusive lower bound; sea level is 1.225).
pub const DENSITY_RANGE: (f64, f64) = (0.0, 10.0);

/// `[vehicle]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VehicleSection {
    /// kg.
    pub mass: f64,
    /// m^2.
    pub s_ref: f64,
    /// m.
    pub b_ref: f64,
    /// m.
    pub c_ref: f64,
    /// kg m^2.
    pub ixx: f64,
    /// kg m^2.
    pub iyy: f64,
    /// kg m^2.
    pub izz: f64,
    /// Centre of mass in the mesh frame (x aft of the nose, y right, z up),
    /// m; table moments are transferred to it. Default: the table's moment
    /// reference point.
    pub center_of_mass: Option<[f64; 3]>,
}

impl VehicleSection {
    /// As a stab-core vehicle.
    pub fn to_vehicle(&self) -> Vehicle<f64> {
        Vehicle {
            mass: MassProperties {
                mass: self.mass,
                ixx: self.ixx,
                iyy: self.iyy,
                izz: self.izz,
            },
            reference: ReferenceGeometry {
                s_ref: self.s_ref,
                b_ref: self.b_ref,
                c_ref: self.c_ref,
            },
        }
    }
}

/// `[condition]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ConditionSection {
    /// Mach number.
    pub mach: f64,
    /// Geometric altitude, m.
    pub altitude: f64,
    /// kg/m^3 (default US76).
    pub density: Option<f64>,
    /// K (default US76).
    pub temperature: Option<f64>,
    /// Angle of attack, deg.
    pub alpha_deg: f64,
    /// Flight-path angle, deg.
    pub gamma_deg: f64,
    /// Bank angle, deg.
    pub sigma_deg: f64,
    /// Sideslip, deg.
    #[serde(default)]
    pub beta_deg: f64,
    /// Reference flight-path rate, rad/s.
    #[serde(default)]
    pub gamma_dot: f64,
    /// Compute gamma_dot from the state instead.
    #[serde(default)]
    pub gamma_dot_from_state: bool,
}

/// Unit of the angle derivatives in `[coefficients]`.
#[derive(Debug, Clone, Copy, Default, Deserialize, Serialize, PartialEq, Eq)]
#[serde(rename_all = "lowercase")]
pub enum AngleUnit {
    /// Per radian (default, SI).
    #[default]
    Radian,
    /// Per degree (as the thesis tabulates).
    Degree,
}

/// `[coefficients]`.
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
#[allow(missing_docs)]
pub struct CoefficientsSection {
    pub cd: f64,
    pub cl: f64,
    pub cd_alpha: f64,
    pub cl_alpha: f64,
    pub cs_beta: f64,
    pub cm_alpha: f64,
    pub cl_beta: f64,
    pub cn_beta: f64,
    pub cd_mach: f64,
    pub cl_mach: f64,
    pub cm_mach: f64,
    #[serde(default)]
    pub cm_beta: f64,
    #[serde(default)]
    pub cm_delta_e: f64,
    #[serde(default)]
    pub cl_delta_a: f64,
    #[serde(default)]
    pub cn_delta_a: f64,
    #[serde(default)]
    pub cn_delta_r: f64,
    /// Unit of every angle derivative above.
    #[serde(default)]
    pub derivatives_per: AngleUnit,
}

impl CoefficientsSection {
    /// The section that reads back as `d` (angle derivatives per radian):
    /// what `modes --table` prints, ready to paste into a point file.
    pub fn from_derivatives(d: &AeroDerivatives<f64>) -> Self {
        Self {
            cd: d.drag,
            cl: d.lift,
            cd_alpha: d.drag_alpha,
            cl_alpha: d.lift_alpha,
            cs_beta: d.side_beta,
            cm_alpha: d.pitch_alpha,
            cl_beta: d.roll_beta,
            cn_beta: d.yaw_beta,
            cd_mach: d.drag_mach,
            cl_mach: d.lift_mach,
            cm_mach: d.pitch_mach,
            cm_beta: d.pitch_beta,
            cm_delta_e: d.pitch_elevator,
            cl_delta_a: d.roll_aileron,
            cn_delta_a: d.yaw_aileron,
            cn_delta_r: d.yaw_rudder,
            derivatives_per: AngleUnit::Radian,
        }
    }

    /// As stab-core derivatives, per radian.
    pub fn to_derivatives(&self) -> AeroDerivatives<f64> {
        let k = match self.derivatives_per {
            AngleUnit::Radian => 1.0,
            AngleUnit::Degree => 180.0 / std::f64::consts::PI,
        };
        AeroDerivatives {
            drag: self.cd,
            lift: self.cl,
            drag_alpha: self.cd_alpha * k,
            lift_alpha: self.cl_alpha * k,
            side_beta: self.cs_beta * k,
            pitch_alpha: self.cm_alpha * k,
            roll_beta: self.cl_beta * k,
            yaw_beta: self.cn_beta * k,
            pitch_beta: self.cm_beta * k,
            drag_mach: self.cd_mach,
            lift_mach: self.cl_mach,
            pitch_mach: self.cm_mach,
            pitch_elevator: self.cm_delta_e * k,
            roll_aileron: self.cl_delta_a * k,
            yaw_aileron: self.cn_delta_a * k,
            yaw_rudder: self.cn_delta_r * k,
            ..AeroDerivatives::default()
        }
    }
}

/// `[controls]`: deflections for table look-ups (degrees, SI sign
/// conventions of horus-2b.md) and the trim request.
#[derive(Debug, Clone, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct ControlsSection {
    /// Body flap, deg (TAEM schedule: -20).
    #[serde(default)]
    pub body_flap_deg: f64,
    /// Symmetric elevon, deg (ignored when `trim_elevon`).
    #[serde(default)]
    pub elevon_deg: f64,
    /// Differential elevon, deg: right = elevon + aileron, left = elevon - aileron.
    #[serde(default)]
    pub aileron_deg: f64,
    /// Rudder, deg.
    #[serde(default)]
    pub rudder_deg: f64,
    /// Solve the symmetric elevon for C_m = 0 before the analysis.
    #[serde(default)]
    pub trim_elevon: bool,
    /// Elevon limits for the trim search, deg (default: the table's elevon range).
    pub elevon_limits_deg: Option<[f64; 2]>,
}

/// A whole point file. `coefficients` may be absent when a table supplies them.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PointFile {
    /// Vehicle data.
    pub vehicle: VehicleSection,
    /// Flight condition.
    pub condition: ConditionSection,
    /// Coefficients and derivatives.
    pub coefficients: Option<CoefficientsSection>,
    /// Control deflections and trim (table look-ups only).
    #[serde(default)]
    pub controls: ControlsSection,
    /// Rate (damping) derivatives, added to the coefficients from
    /// `[coefficients]`, or replacing a table's rate derivatives.
    pub damping: Option<DampingSection>,
}

/// `[damping]`: rate derivatives per unit non-dimensional rate (q c_ref/2V,
/// p b_ref/2V, r b_ref/2V), quasi-steady. Side force along -y_a like
/// `[coefficients] cs_beta` (`aero-host rates` prints this section with the
/// sign already converted). Absent entries are zero.
#[derive(Debug, Clone, Copy, Default, Deserialize, serde::Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
#[allow(missing_docs)]
pub struct DampingSection {
    #[serde(default)]
    pub cd_q: f64,
    #[serde(default)]
    pub cl_q: f64,
    #[serde(default)]
    pub cm_q: f64,
    #[serde(default)]
    pub cs_p: f64,
    #[serde(default)]
    pub cl_p: f64,
    #[serde(default)]
    pub cn_p: f64,
    #[serde(default)]
    pub cs_r: f64,
    #[serde(default)]
    pub cl_r: f64,
    #[serde(default)]
    pub cn_r: f64,
}

impl DampingSection {
    /// The rate derivatives of `d` (side force along -y_a, as `d` has it),
    /// or None when all nine are zero (a table without a rate grid).
    pub fn from_derivatives(d: &AeroDerivatives<f64>) -> Option<Self> {
        let section = DampingSection {
            cd_q: d.drag_q,
            cl_q: d.lift_q,
            cm_q: d.pitch_q,
            cs_p: d.side_p,
            cl_p: d.roll_p,
            cn_p: d.yaw_p,
            cs_r: d.side_r,
            cl_r: d.roll_r,
            cn_r: d.yaw_r,
        };
        (section != DampingSection::default()).then_some(section)
    }

    /// `derivatives` with these rate derivatives.
    pub fn applied_to(&self, derivatives: AeroDerivatives<f64>) -> AeroDerivatives<f64> {
        AeroDerivatives {
            drag_q: self.cd_q,
            lift_q: self.cl_q,
            pitch_q: self.cm_q,
            side_p: self.cs_p,
            roll_p: self.cl_p,
            yaw_p: self.cn_p,
            side_r: self.cs_r,
            roll_r: self.cl_r,
            yaw_r: self.cn_r,
            ..derivatives
        }
    }
}

/// Reads and parses a point file.
pub fn read_point_file(path: &Path) -> Result<PointFile, PointError> {
    let name = path.display().to_string();
    let text = crate::input_file::read_text(path).map_err(|source| PointError::Io {
        path: name.clone(),
        source,
    })?;
    parse_point(&text, &name)
}

/// Parses point-file text; `name` labels errors.
pub fn parse_point(text: &str, name: &str) -> Result<PointFile, PointError> {
    toml::from_str(text).map_err(|e| PointError::Parse {
        path: name.to_string(),
        message: e.to_string(),
    })
}

/// Builds the reference state: US76 fills density and temperature unless given.
pub fn reference_state(
    condition: &ConditionSection,
    name: &str,
) -> Result<ReferenceState<f64>, PointError> {
    let invalid = |field: &'static str, reason: String| PointError::Invalid {
        path: name.to_string(),
        field,
        reason,
    };
    let (lo, hi) = MACH_RANGE;
    if !(condition.mach >= lo && condition.mach <= hi) {
        return Err(invalid(
            "condition.mach",
            format!("must lie in [{lo}, {hi}], got {}", condition.mach),
        ));
    }
    let (lo, hi) = ALTITUDE_RANGE_M;
    if !(condition.altitude >= lo && condition.altitude <= hi) {
        return Err(invalid(
            "condition.altitude",
            format!("must lie in [{lo}, {hi}] m, got {}", condition.altitude),
        ));
    }
    let needs_atmosphere = condition.density.is_none() || condition.temperature.is_none();
    let atmosphere = if needs_atmosphere {
        Some(us76(condition.altitude).map_err(|e| invalid("condition.altitude", e.to_string()))?)
    } else {
        None
    };
    let temperature = condition
        .temperature
        .or(atmosphere.map(|a| a.temperature))
        .unwrap_or(f64::NAN);
    let (lo, hi) = TEMPERATURE_RANGE_K;
    if !(temperature > lo && temperature <= hi) {
        return Err(invalid(
            "condition.temperature",
            format!("must lie in ({lo}, {hi}] K, got {temperature}"),
        ));
    }
    let density = condition
        .density
        .or(atmosphere.map(|a| a.density))
        .unwrap_or(f64::NAN);
    let (lo, hi) = DENSITY_RANGE;
    if !(density > lo && density <= hi) {
        return Err(invalid(
            "condition.density",
            format!("must lie in ({lo}, {hi}] kg/m^3, got {density}"),
        ));
    }
    let speed_of_sound = (GAMMA_AIR * GAS_CONSTANT_AIR * temperature).sqrt();
    let flight_path_rate = if condition.gamma_dot_from_state {
        FlightPathRate::FromState
    } else if condition.gamma_dot != 0.0 {
        FlightPathRate::Given(condition.gamma_dot)
    } else {
        FlightPathRate::Equilibrium
    };
    Ok(ReferenceState {
        velocity: condition.mach * speed_of_sound,
        altitude: condition.altitude,
        density,
        speed_of_sound,
        flight_path_angle: condition.gamma_deg.to_radians(),
        alpha: condition.alpha_deg.to_radians(),
        beta: condition.beta_deg.to_radians(),
        bank_angle: condition.sigma_deg.to_radians(),
        flight_path_rate,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    const GOOD: &str = r#"
[vehicle]
mass = 26029.2
s_ref = 110.0
b_ref = 13.0
c_ref = 23.0
ixx = 119180.0
iyy = 769210.0
izz = 805450.0
[condition]
mach = 2.0
altitude = 20000.0
alpha_deg = 10.0
gamma_deg = -5.0
sigma_deg = 0.0
[coefficients]
cd = 0.2
cl = 0.4
cd_alpha = 1.0
cl_alpha = 2.0
cs_beta = -1.0
cm_alpha = -0.01
cl_beta = -0.07
cn_beta = 0.03
cd_mach = 0.0
cl_mach = 0.0
cm_mach = 0.0
"#;

    /// US76 at 20 km (verification-cases.md): rho 0.0889099, a 295.0696 m/s.
    #[test]
    fn fills_atmosphere_from_us76() {
        let p = parse_point(GOOD, "t.toml").unwrap();
        let r = reference_state(&p.condition, "t.toml").unwrap();
        assert!((r.density - 0.088_909_9).abs() / 0.088_909_9 < 2e-5);
        assert!((r.velocity - 2.0 * 295.0696).abs() < 0.01);
    }

    #[test]
    fn unknown_field_is_named() {
        let bad = GOOD.replace("mach = 2.0", "mach = 2.0\nmahc = 3.0");
        let e = parse_point(&bad, "t.toml").unwrap_err().to_string();
        assert!(e.contains("mahc"), "{e}");
    }

    #[test]
    fn missing_field_is_named() {
        let bad = GOOD.replace("cm_alpha = -0.01\n", "");
        let e = parse_point(&bad, "t.toml").unwrap_err().to_string();
        assert!(e.contains("cm_alpha"), "{e}");
    }

    #[test]
    fn nonpositive_mach_is_rejected() {
        let p = parse_point(&GOOD.replace("mach = 2.0", "mach = -1.0"), "t.toml").unwrap();
        let e = reference_state(&p.condition, "t.toml")
            .unwrap_err()
            .to_string();
        assert!(e.contains("condition.mach"), "{e}");
    }
}
