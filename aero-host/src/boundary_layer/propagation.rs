//! Forward propagation along a traced streamline: laminar momentum
//! thickness, transition, turbulent momentum thickness with the N iteration,
//! heating and skin friction at the wall node at its end (thesis 5.4).

use super::finite::max_keep_nan;
use super::heating::{heat_flux, laminar_stanton, turbulent_stanton};
use super::momentum_thickness::{
    laminar_theta, origin_region_integral, turbulent_integral_for_theta, turbulent_theta,
    ProfileExponent, TurbulentCoefficients,
};
use super::reference_state::{EdgeState, GasProperties, ReferenceState};
use super::settings::{
    BoundaryLayerSettings, LaminarFriction, TransitionModel, TurbulentFriction, WallTemperature,
    BLASIUS_SHAPE_FACTOR,
};
use super::skin_friction::{blasius_eckert, reynolds_analogy, van_driest_ii, zoby_turbulent};
use super::transition::transition_reynolds;

/// Starting value of N for the turbulent iteration (1/7 power law).
const INITIAL_PROFILE_EXPONENT: f64 = 7.0;

/// Model choices and constants shared by all nodes.
#[derive(Debug, Clone)]
pub struct Physics {
    /// Gas properties.
    pub gas: GasProperties,
    /// Wall temperature model.
    pub wall: WallTemperature,
    /// Running-length transition Reynolds number.
    pub transition_reynolds: f64,
    /// Turbulent from the origin.
    pub fully_turbulent: bool,
    /// Laminar shape factor reported (and used by Wazzan).
    pub laminar_shape_factor: f64,
    /// Laminar friction model.
    pub laminar_friction: LaminarFriction,
    /// Turbulent friction model.
    pub turbulent_friction: TurbulentFriction,
    /// N(Re_theta).
    pub exponent: ProfileExponent,
    /// Turbulent iteration tolerance and limit.
    pub tolerance: f64,
    /// Turbulent iteration limit.
    pub max_iterations: usize,
}

impl Physics {
    /// From gas properties and settings.
    pub fn new(gas: GasProperties, settings: &BoundaryLayerSettings) -> Self {
        let laminar_shape_factor = match settings.transition {
            TransitionModel::Wazzan { shape_factor } => shape_factor,
            _ => BLASIUS_SHAPE_FACTOR,
        };
        Self {
            gas,
            wall: settings.wall_temperature,
            transition_reynolds: transition_reynolds(&settings.transition),
            fully_turbulent: settings.transition == TransitionModel::Turbulent,
            laminar_shape_factor,
            laminar_friction: settings.laminar_friction,
            turbulent_friction: settings.turbulent_friction,
            exponent: ProfileExponent::new(
                settings.turbulent_n_table.clone(),
                settings.turbulent_n_floor,
            ),
            tolerance: settings.turbulent_tolerance,
            max_iterations: settings.turbulent_max_iterations,
        }
    }
}

/// Edge state and metric at the points of a streamline, origin first.
#[derive(Debug, Clone, PartialEq)]
pub struct StreamlineState {
    /// Running length from the (singular) origin, m.
    pub running_length: Vec<f64>,
    /// Edge state at each point.
    pub edge: Vec<EdgeState>,
    /// Metric coefficient at each point, m.
    pub metric: Vec<f64>,
    /// Growth exponent q of h in the origin region (1 stagnation point, 0
    /// line), None when the streamline starts without an origin region.
    pub origin_growth: Option<f64>,
    /// For a streamline reduced to its node inside the origin region: the
    /// speed of the linear origin-region model there (V = a s), used in theta.
    pub model_speed: Option<f64>,
    /// Running lengths up to this value (m) are zero: the node lies on the
    /// open edge its streamline starts from (a plate's leading edge), where
    /// theta = 0 and the wall shear is singular; the node gets zero results.
    pub zero_length: f64,
    /// Edge speeds up to this value (m/s) are zero: at such a node (a
    /// critical point other than the stagnation point) theta is undefined
    /// and the node gets zero results (no wall shear without flow).
    pub zero_speed: f64,
}

/// Boundary-layer result at one wall node.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NodeResult {
    /// Momentum thickness, m.
    pub theta: f64,
    /// Re_theta at edge conditions.
    pub re_theta: f64,
    /// Shape factor delta*/theta.
    pub shape_factor: f64,
    /// Stanton number.
    pub stanton: f64,
    /// Heat flux into the wall, W/m^2.
    pub heat_flux: f64,
    /// Skin-friction coefficient on edge dynamic pressure.
    pub skin_friction: f64,
    /// Wall shear stress, Pa.
    pub wall_shear: f64,
    /// Turbulent at the node.
    pub turbulent: bool,
    /// Wall temperature used, K.
    pub wall_temperature: f64,
    /// Running length to the node, m.
    pub running_length: f64,
    /// Running length at transition (if it occurred upstream), m.
    pub transition_length: Option<f64>,
    /// N used at the node (turbulent only).
    pub profile_exponent: Option<f64>,
    /// Turbulent iteration converged (true for laminar nodes).
    pub converged: bool,
}

impl NodeResult {
    /// All numeric results finite (NaN and infinity are failures, never
    /// bounded into range).
    pub fn is_finite(&self) -> bool {
        let values = [
            self.theta,
            self.re_theta,
            self.shape_factor,
            self.stanton,
            self.heat_flux,
            self.skin_friction,
            self.wall_shear,
            self.wall_temperature,
            self.running_length,
        ];
        values.iter().all(|v| v.is_finite())
            && self.transition_length.is_none_or(f64::is_finite)
            && self.profile_exponent.is_none_or(f64::is_finite)
    }

    /// The result of a node without a boundary layer: every number NaN, so
    /// that nothing downstream can mistake it for a value.
    pub fn without_values(&self) -> Self {
        Self {
            theta: f64::NAN,
            re_theta: f64::NAN,
            shape_factor: f64::NAN,
            stanton: f64::NAN,
            heat_flux: f64::NAN,
            skin_friction: f64::NAN,
            wall_shear: f64::NAN,
            wall_temperature: f64::NAN,
            running_length: f64::NAN,
            transition_length: None,
            profile_exponent: None,
            ..*self
        }
    }
}

/// Propagate along one streamline and evaluate the node at its end.
pub fn propagate(state: &StreamlineState, physics: &Physics) -> NodeResult {
    let last = state.edge.len() - 1;
    let stagnant = state.edge[last].speed <= state.zero_speed && state.model_speed.is_none();
    if stagnant
        || (state.origin_growth.is_none() && state.running_length[last] <= state.zero_length)
    {
        let reference = ReferenceState::new(&physics.gas, &state.edge[last], &physics.wall, false);
        return laminar_node(0.0, &state.edge[last], &reference, 0.0, physics);
    }
    let laminar_refs: Vec<ReferenceState> = state
        .edge
        .iter()
        .map(|e| ReferenceState::new(&physics.gas, e, &physics.wall, false))
        .collect();
    let laminar_integrand: Vec<f64> = (0..=last)
        .map(|k| {
            laminar_refs[k].viscosity
                * laminar_refs[k].density
                * state.edge[k].speed
                * state.metric[k].powi(2)
        })
        .collect();
    let laminar_start = state.origin_growth.map_or(0.0, |q| {
        origin_region_integral(
            model_integrand(state, &laminar_integrand),
            state.running_length[0],
            2.0,
            q,
        )
    });
    let laminar_integral =
        cumulative_trapezoid(&state.running_length, &laminar_integrand, laminar_start);
    let theta_laminar =
        |k: usize| laminar_theta(laminar_integral[k], &theta_edge(state, k), state.metric[k]);

    let transition = if physics.fully_turbulent {
        Some(0)
    } else {
        (0..=last).find(|&k| {
            state.edge[k].reynolds(state.running_length[k]) >= physics.transition_reynolds
        })
    };
    let edge = state.edge[last];
    match transition {
        None => {
            let theta = theta_laminar(last);
            laminar_node(
                theta,
                &edge,
                &laminar_refs[last],
                state.running_length[last],
                physics,
            )
        }
        Some(k_tr) => {
            let theta_at_transition = (!physics.fully_turbulent).then(|| theta_laminar(k_tr));
            turbulent_node(state, k_tr, theta_at_transition, physics)
        }
    }
}

fn theta_edge(state: &StreamlineState, k: usize) -> EdgeState {
    let mut edge = state.edge[k];
    if let (Some(speed), 0) = (state.model_speed, k) {
        edge.speed = speed;
    }
    edge
}

/// Origin-region integrand at the first point, with the model speed if the
/// streamline is a single point inside the region.
fn model_integrand(state: &StreamlineState, integrand: &[f64]) -> f64 {
    match state.model_speed {
        Some(speed) if state.edge[0].speed > 0.0 => integrand[0] * speed / state.edge[0].speed,
        Some(speed) => integrand[0] * speed,
        None => integrand[0],
    }
}

fn cumulative_trapezoid(s: &[f64], f: &[f64], start: f64) -> Vec<f64> {
    let mut total = start;
    let mut out = Vec::with_capacity(f.len());
    out.push(total);
    for k in 1..f.len() {
        total += 0.5 * (f[k] + f[k - 1]) * (s[k] - s[k - 1]);
        out.push(total);
    }
    out
}

fn laminar_node(
    theta: f64,
    edge: &EdgeState,
    reference: &ReferenceState,
    length: f64,
    physics: &Physics,
) -> NodeResult {
    let re_theta = edge.reynolds(theta);
    let stanton = laminar_stanton(re_theta, edge, reference, physics.gas.prandtl);
    let skin_friction = match physics.laminar_friction {
        LaminarFriction::BlasiusEckert => blasius_eckert(re_theta, edge, reference),
        LaminarFriction::ReynoldsAnalogy => reynolds_analogy(stanton, physics.gas.prandtl),
    };
    NodeResult {
        theta,
        re_theta,
        shape_factor: physics.laminar_shape_factor,
        stanton,
        heat_flux: heat_flux(stanton, edge, reference),
        skin_friction,
        wall_shear: skin_friction * 0.5 * edge.density * edge.speed * edge.speed,
        turbulent: false,
        wall_temperature: reference.wall_temperature,
        running_length: length,
        transition_length: None,
        profile_exponent: None,
        converged: true,
    }
}

fn turbulent_node(
    state: &StreamlineState,
    k_tr: usize,
    theta_at_transition: Option<f64>,
    physics: &Physics,
) -> NodeResult {
    let last = state.edge.len() - 1;
    let refs: Vec<ReferenceState> = state
        .edge
        .iter()
        .map(|e| ReferenceState::new(&physics.gas, e, &physics.wall, true))
        .collect();
    let edge = state.edge[last];
    // Logarithms once, so that each N iteration costs one exp per point.
    let log_terms: Vec<[f64; 3]> = (k_tr..=last)
        .map(|k| {
            [
                (refs[k].density * state.edge[k].speed).ln(),
                refs[k].viscosity.ln(),
                state.metric[k].ln(),
            ]
        })
        .collect();
    let theta_for = |coefficients: &TurbulentCoefficients| {
        let integrand: Vec<f64> = log_terms
            .iter()
            .map(|[a, mu, h]| (a + coefficients.m * mu + coefficients.c3 * h).exp())
            .collect();
        let start = match (theta_at_transition, state.origin_growth) {
            (Some(theta), _) => turbulent_integral_for_theta(
                coefficients,
                theta,
                &theta_edge(state, k_tr),
                state.metric[k_tr],
            ),
            (None, Some(q)) => origin_region_integral(
                model_integrand(state, &integrand),
                state.running_length[0],
                coefficients.c3,
                q,
            ),
            (None, None) => 0.0,
        };
        let integral = cumulative_trapezoid(&state.running_length[k_tr..], &integrand, start);
        let edge_for_theta = if last == 0 {
            theta_edge(state, 0)
        } else {
            edge
        };
        turbulent_theta(
            coefficients,
            integral[integral.len() - 1],
            &edge_for_theta,
            state.metric[last],
        )
    };
    let mut coefficients = TurbulentCoefficients::new(INITIAL_PROFILE_EXPONENT);
    let mut theta = theta_for(&coefficients);
    let mut re_theta = edge.reynolds(theta);
    let mut converged = false;
    for _ in 0..physics.max_iterations {
        coefficients = TurbulentCoefficients::new(physics.exponent.n(re_theta));
        theta = theta_for(&coefficients);
        let updated = edge.reynolds(theta);
        let change = (updated - re_theta).abs() / max_keep_nan(updated.abs(), f64::MIN_POSITIVE);
        re_theta = updated;
        if change <= physics.tolerance {
            converged = true;
            break;
        }
    }
    let reference = &refs[last];
    let prandtl = physics.gas.prandtl;
    let stanton = turbulent_stanton(&coefficients, re_theta, &edge, reference, prandtl);
    let skin_friction = match physics.turbulent_friction {
        TurbulentFriction::VanDriestII => van_driest_ii(re_theta, &edge, reference),
        TurbulentFriction::Zoby => zoby_turbulent(&coefficients, re_theta, &edge, reference),
        TurbulentFriction::ReynoldsAnalogy => reynolds_analogy(stanton, prandtl),
    };
    NodeResult {
        theta,
        re_theta,
        shape_factor: coefficients.shape_factor(),
        stanton,
        heat_flux: heat_flux(stanton, &edge, reference),
        skin_friction,
        wall_shear: skin_friction * 0.5 * edge.density * edge.speed * edge.speed,
        turbulent: true,
        wall_temperature: reference.wall_temperature,
        running_length: state.running_length[last],
        transition_length: Some(state.running_length[k_tr]),
        profile_exponent: Some(coefficients.n),
        converged,
    }
}
