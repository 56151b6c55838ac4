//! `[boundary_layer]` settings of a case file. Every field has a default, so an
//! empty table (or no table) is a valid configuration.

use serde::{Deserialize, Serialize};

use super::error::BoundaryLayerError;

/// How the wall temperature is set (enters the Eckert reference enthalpy,
/// the heating rate and the van Driest II correction).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "model", rename_all = "snake_case", deny_unknown_fields)]
pub enum WallTemperature {
    /// Fixed wall temperature, K.
    Fixed {
        /// Wall temperature, K.
        temperature_k: f64,
    },
    /// Adiabatic wall: `T_w = T_aw` with the laminar or turbulent recovery
    /// factor (thesis (4.42)-(4.44)). No heating results (q_w = 0).
    Adiabatic,
    /// Wall at the local boundary-layer edge temperature.
    Edge,
}

/// Where the stagnation point comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum StagnationSearch {
    /// Highest-pressure node, refined to a critical point of the linear
    /// velocity field in the surrounding elements (thesis 5.4, Kenwright 4.8).
    #[default]
    Auto,
    /// No stagnation point (e.g. a flat plate whose streamlines start at the
    /// leading edge).
    None,
}

/// Laminar-turbulent transition criterion.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "model", rename_all = "snake_case", deny_unknown_fields)]
pub enum TransitionModel {
    /// Wazzan's e^9 correlation (4.58) for the given laminar shape factor.
    Wazzan {
        /// Laminar shape factor H = delta*/theta; the flat-plate (Blasius)
        /// value 2.5916 gives Re_x,tr = 4.8e6.
        #[serde(default = "default_laminar_shape_factor")]
        shape_factor: f64,
    },
    /// Transition where the running-length Reynolds number reaches this value.
    User {
        /// Transition Reynolds number based on streamline length.
        reynolds_x: f64,
    },
    /// Laminar everywhere.
    Laminar,
    /// Turbulent from the streamline origin.
    Turbulent,
}

/// Laminar skin-friction model.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum LaminarFriction {
    /// Blasius with the Eckert compressibility correction (4.55), written in
    /// terms of Re_theta so that it also holds on the equivalent body.
    #[default]
    BlasiusEckert,
    /// Reynolds analogy (4.57) on the Zoby laminar Stanton number (4.51).
    ReynoldsAnalogy,
}

/// Turbulent skin-friction model.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum TurbulentFriction {
    /// van Driest II transformation of the Karman-Schoenherr law in Re_theta.
    #[default]
    VanDriestII,
    /// Zoby's simple relation (4.68) with the reference-state factors.
    Zoby,
    /// Reynolds analogy (4.57) on the Zoby turbulent Stanton number (4.67).
    ReynoldsAnalogy,
}

/// How the metric coefficient h (equivalent radius) is obtained.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum MetricMethod {
    /// Hamilton: integrate d ln(V h)/ds = div_s(V)/V along the streamline.
    #[default]
    Hamilton,
    /// Parhizkar: local spacing to an adjacent streamline traced from a
    /// point offset perpendicular to the velocity.
    Parhizkar,
}

/// Criteria for an element to carry an attachment (stagnation) line.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct AttachmentLineSettings {
    /// Detect attachment lines at all.
    pub enabled: bool,
    /// Minimum convergence number lambda * L / |V_along| of the element
    /// (lambda: divergence rate away from the line, L: element size,
    /// V_along: velocity along the line). Rejects the weak divergence of
    /// radial flow on cones and spheres, which looks locally like a line.
    pub min_convergence: f64,
    /// Maximum ratio of the second eigenvalue to the first: a line needs a
    /// clearly dominant divergence direction (proper nodes are rejected).
    pub max_anisotropy: f64,
    /// Elements whose centroid lies within this many epsilons of the
    /// stagnation point belong to the stagnation point, not to a line.
    pub stagnation_exclusion_epsilons: f64,
}

impl Default for AttachmentLineSettings {
    fn default() -> Self {
        Self {
            enabled: true,
            min_convergence: 0.5,
            max_anisotropy: 0.5,
            stagnation_exclusion_epsilons: 3.0,
        }
    }
}

/// Everything the `[boundary_layer]` table can set.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct BoundaryLayerSettings {
    /// Wall temperature model.
    pub wall_temperature: WallTemperature,
    /// Stagnation point search.
    pub stagnation: StagnationSearch,
    /// Radius of the epsilon curve, m. `None`: automatic (see
    /// `epsilon_edge_lengths`), the automation asked for by thesis
    /// recommendation 8.2.
    pub epsilon_m: Option<f64>,
    /// Automatic epsilon = this many mean edge lengths around the stagnation
    /// node. Smaller values put the start of the metric integration where
    /// div/V ~ 2/s is poorly resolved by linear elements (2 edges: 2 % metric
    /// error on a cone, 3 edges: 0.9 %); larger ones stretch the analytic
    /// stagnation-region model. 3 is the measured compromise.
    pub epsilon_edge_lengths: f64,
    /// A node counts as a stagnation node if its speed is below this fraction
    /// of the free-stream speed (used when no critical point is found).
    pub stagnation_speed_fraction: f64,
    /// Attachment-line detection.
    pub attachment_lines: AttachmentLineSettings,
    /// Transition model.
    pub transition: TransitionModel,
    /// Laminar skin friction model.
    pub laminar_friction: LaminarFriction,
    /// Turbulent skin friction model.
    pub turbulent_friction: TurbulentFriction,
    /// Metric coefficient method.
    pub metric: MetricMethod,
    /// Streamline step as a fraction of the smallest altitude of the current
    /// element.
    pub step_fraction: f64,
    /// Maximum number of RK4 steps per streamline.
    pub max_steps: usize,
    /// Prandtl number (constant).
    pub prandtl: f64,
    /// Sutherland constant b, kg/(m s sqrt(K)) (4.49).
    pub sutherland_b: f64,
    /// Sutherland temperature S, K (4.49).
    pub sutherland_s_k: f64,
    /// Optional Re_theta -> N table (pairs, ascending Re_theta) for the
    /// turbulent velocity-profile exponent; beyond its end, and when absent,
    /// Zoby's fit (4.60) is used. Floor: `turbulent_n_floor`.
    pub turbulent_n_table: Option<Vec<[f64; 2]>>,
    /// Lower bound on N (thesis 5.4: N = 4).
    pub turbulent_n_floor: f64,
    /// Relative Re_theta change that ends the turbulent N iteration.
    pub turbulent_tolerance: f64,
    /// Maximum turbulent N iterations.
    pub turbulent_max_iterations: usize,
}

impl Default for BoundaryLayerSettings {
    fn default() -> Self {
        Self {
            wall_temperature: WallTemperature::Adiabatic,
            stagnation: StagnationSearch::Auto,
            epsilon_m: None,
            epsilon_edge_lengths: 3.0,
            stagnation_speed_fraction: 0.05,
            attachment_lines: AttachmentLineSettings::default(),
            transition: TransitionModel::Wazzan {
                shape_factor: default_laminar_shape_factor(),
            },
            laminar_friction: LaminarFriction::BlasiusEckert,
            turbulent_friction: TurbulentFriction::VanDriestII,
            metric: MetricMethod::Hamilton,
            step_fraction: 0.5,
            max_steps: 20_000,
            prandtl: 0.71,
            sutherland_b: 1.458e-6,
            sutherland_s_k: 110.4,
            turbulent_n_table: None,
            turbulent_n_floor: 4.0,
            turbulent_tolerance: 1e-7,
            turbulent_max_iterations: 100,
        }
    }
}

fn default_laminar_shape_factor() -> f64 {
    BLASIUS_SHAPE_FACTOR
}

/// Blasius flat-plate shape factor delta*/theta = 1.7208 / 0.6641.
pub const BLASIUS_SHAPE_FACTOR: f64 = 2.5916;

impl BoundaryLayerSettings {
    /// Reject values outside their physical range, naming the setting.
    pub fn validate(&self) -> Result<(), BoundaryLayerError> {
        let positive = |field: &'static str, value: f64| {
            if value.is_finite() && value > 0.0 {
                Ok(())
            } else {
                Err(BoundaryLayerError::InvalidSetting {
                    field,
                    reason: format!("must be finite and > 0, got {value}"),
                })
            }
        };
        if let WallTemperature::Fixed { temperature_k } = self.wall_temperature {
            positive("wall_temperature.temperature_k", temperature_k)?;
        }
        if let Some(epsilon) = self.epsilon_m {
            positive("epsilon_m", epsilon)?;
        }
        positive("epsilon_edge_lengths", self.epsilon_edge_lengths)?;
        positive("stagnation_speed_fraction", self.stagnation_speed_fraction)?;
        positive(
            "attachment_lines.min_convergence",
            self.attachment_lines.min_convergence,
        )?;
        positive(
            "attachment_lines.max_anisotropy",
            self.attachment_lines.max_anisotropy,
        )?;
        positive(
            "attachment_lines.stagnation_exclusion_epsilons",
            self.attachment_lines.stagnation_exclusion_epsilons,
        )?;
        match self.transition {
            TransitionModel::Wazzan { shape_factor } => {
                positive("transition.shape_factor", shape_factor)?
            }
            TransitionModel::User { reynolds_x } => positive("transition.reynolds_x", reynolds_x)?,
            TransitionModel::Laminar | TransitionModel::Turbulent => {}
        }
        positive("step_fraction", self.step_fraction)?;
        if self.step_fraction > 1.0 {
            return Err(BoundaryLayerError::InvalidSetting {
                field: "step_fraction",
                reason: format!(
                    "must be <= 1 (one element altitude per step), got {}",
                    self.step_fraction
                ),
            });
        }
        if self.max_steps == 0 {
            return Err(BoundaryLayerError::InvalidSetting {
                field: "max_steps",
                reason: "must be >= 1".into(),
            });
        }
        positive("prandtl", self.prandtl)?;
        positive("sutherland_b", self.sutherland_b)?;
        positive("sutherland_s_k", self.sutherland_s_k)?;
        positive("turbulent_n_floor", self.turbulent_n_floor)?;
        positive("turbulent_tolerance", self.turbulent_tolerance)?;
        if self.turbulent_max_iterations == 0 {
            return Err(BoundaryLayerError::InvalidSetting {
                field: "turbulent_max_iterations",
                reason: "must be >= 1".into(),
            });
        }
        if let Some(table) = &self.turbulent_n_table {
            let ascending = table.windows(2).all(|pair| pair[1][0] > pair[0][0]);
            let valid = table
                .iter()
                .all(|row| row[0] > 0.0 && row[1] > 0.0 && row.iter().all(|v| v.is_finite()));
            if table.is_empty() || !ascending || !valid {
                return Err(BoundaryLayerError::InvalidSetting {
                    field: "turbulent_n_table",
                    reason: "needs at least one [re_theta, n] row, re_theta strictly ascending, all values > 0".into(),
                });
            }
        }
        Ok(())
    }
}
