//! Boundary-layer edge state from the wall solution and the Eckert reference
//! enthalpy state (thesis (4.41)-(4.49)).
//!
//! One deliberate change from the thesis: (4.48) computes rho* with an
//! isentropic relation; the boundary layer has constant pressure across it
//! (4.21), so rho* = p_e / (R T*) is used instead (the Eckert/Zoby
//! reference-state definition). The two agree in the incompressible limit.

use crate::surface::GasModel;

use super::settings::{BoundaryLayerSettings, WallTemperature};

/// Gas properties the correlations need.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GasProperties {
    /// Ratio of specific heats.
    pub gamma: f64,
    /// Specific gas constant, J/(kg K).
    pub gas_constant: f64,
    /// c_p, J/(kg K).
    pub cp: f64,
    /// Prandtl number.
    pub prandtl: f64,
    /// Sutherland b, kg/(m s sqrt(K)).
    pub sutherland_b: f64,
    /// Sutherland S, K.
    pub sutherland_s: f64,
}

impl GasProperties {
    /// From the solver's gas model and the boundary-layer settings.
    pub fn new(gas: &GasModel, settings: &BoundaryLayerSettings) -> Self {
        Self {
            gamma: gas.gamma,
            gas_constant: gas.gas_constant,
            cp: gas.gamma * gas.gas_constant / (gas.gamma - 1.0),
            prandtl: settings.prandtl,
            sutherland_b: settings.sutherland_b,
            sutherland_s: settings.sutherland_s_k,
        }
    }

    /// Sutherland's law (4.49), Pa s.
    pub fn viscosity(&self, temperature: f64) -> f64 {
        self.sutherland_b * temperature.powf(1.5) / (temperature + self.sutherland_s)
    }

    /// Recovery factor: Pr^(1/2) laminar (4.43), Pr^(1/3) turbulent (4.44).
    pub fn recovery_factor(&self, turbulent: bool) -> f64 {
        if turbulent {
            self.prandtl.cbrt()
        } else {
            self.prandtl.sqrt()
        }
    }
}

/// Inviscid state at the boundary-layer edge.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EdgeState {
    /// Density, kg/m^3.
    pub density: f64,
    /// Speed, m/s.
    pub speed: f64,
    /// Pressure, Pa.
    pub pressure: f64,
    /// Static temperature p / (rho R), K.
    pub temperature: f64,
    /// Viscosity, Pa s.
    pub viscosity: f64,
}

impl EdgeState {
    /// Edge state from wall-solution density, speed and pressure.
    pub fn new(gas: &GasProperties, density: f64, speed: f64, pressure: f64) -> Self {
        let temperature = pressure / (density * gas.gas_constant);
        Self {
            density,
            speed,
            pressure,
            temperature,
            viscosity: gas.viscosity(temperature),
        }
    }

    /// Mach number.
    pub fn mach(&self, gas: &GasProperties) -> f64 {
        self.speed / (gas.gamma * gas.gas_constant * self.temperature).sqrt()
    }

    /// Reynolds number on a length, rho V L / mu.
    pub fn reynolds(&self, length: f64) -> f64 {
        self.density * self.speed * length / self.viscosity
    }
}

/// Wall and Eckert reference state for one flow regime at one point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ReferenceState {
    /// Adiabatic wall enthalpy (4.42), J/kg.
    pub adiabatic_wall_enthalpy: f64,
    /// Adiabatic wall temperature, K.
    pub adiabatic_wall_temperature: f64,
    /// Wall enthalpy, J/kg.
    pub wall_enthalpy: f64,
    /// Wall temperature, K.
    pub wall_temperature: f64,
    /// Wall viscosity, Pa s.
    pub wall_viscosity: f64,
    /// Reference temperature T* (4.47), K.
    pub temperature: f64,
    /// Reference density p_e / (R T*), kg/m^3.
    pub density: f64,
    /// Reference viscosity mu(T*) (4.49), Pa s.
    pub viscosity: f64,
}

impl ReferenceState {
    /// Eckert reference state (4.46): H* = 0.5 H_e + 0.5 H_w + 0.22 Rec V_e^2 / 2.
    pub fn new(
        gas: &GasProperties,
        edge: &EdgeState,
        wall: &WallTemperature,
        turbulent: bool,
    ) -> Self {
        let recovery = gas.recovery_factor(turbulent);
        let edge_enthalpy = gas.cp * edge.temperature;
        let dynamic_enthalpy = 0.5 * edge.speed * edge.speed;
        let adiabatic_wall_enthalpy = edge_enthalpy + recovery * dynamic_enthalpy;
        let wall_temperature = match *wall {
            WallTemperature::Fixed { temperature_k } => temperature_k,
            WallTemperature::Adiabatic => adiabatic_wall_enthalpy / gas.cp,
            WallTemperature::Edge => edge.temperature,
        };
        let wall_enthalpy = gas.cp * wall_temperature;
        let enthalpy =
            0.5 * edge_enthalpy + 0.5 * wall_enthalpy + 0.22 * recovery * dynamic_enthalpy;
        let temperature = enthalpy / gas.cp;
        Self {
            adiabatic_wall_enthalpy,
            adiabatic_wall_temperature: adiabatic_wall_enthalpy / gas.cp,
            wall_enthalpy,
            wall_temperature,
            wall_viscosity: gas.viscosity(wall_temperature),
            temperature,
            density: edge.pressure / (gas.gas_constant * temperature),
            viscosity: gas.viscosity(temperature),
        }
    }

    /// Chapman-Rubesin parameter C* = rho* mu* / (rho_e mu_e) (4.54), here
    /// evaluated exactly instead of the (T*/T_e)^(-1/3) approximation.
    pub fn chapman_rubesin(&self, edge: &EdgeState) -> f64 {
        self.density * self.viscosity / (edge.density * edge.viscosity)
    }
}
