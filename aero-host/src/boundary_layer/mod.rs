//! Boundary layer on the Euler wall solution (thesis chapters 4.6-4.8, 5.4).
//!
//! Stages, each in its own file, passing plain data:
//! 1. [`surface_interpolation`]: element interpolation and surface walking.
//! 2. [`stagnation`]: stagnation point, epsilon curve, attachment lines.
//! 3. [`streamline`]: RK4 backtracing from every wall node, origin classified.
//! 4. [`metric`]: metric coefficient (Hamilton integration or Parhizkar).
//! 5. [`propagation`]: Zoby laminar/turbulent momentum thickness with Eckert
//!    reference enthalpy ([`reference_state`], [`momentum_thickness`]),
//!    transition ([`transition`]), heating ([`heating`]) and skin friction
//!    ([`skin_friction`]).
//! 6. [`friction_force`]: element friction forces and load integration.
//!
//! [`analytic`] builds analytic surface flows (flat plate, bodies of
//! revolution) for verification, and [`run_flat_plate`] is the separate
//! entry point that runs the boundary layer on an analytic flat plate.

pub mod analytic;
pub mod error;
pub mod finite;
pub mod friction_force;
pub mod heating;
pub mod metric;
pub mod momentum_thickness;
pub mod propagation;
pub mod reference_state;
pub mod settings;
pub mod skin_friction;
pub mod stagnation;
pub mod streamline;
pub mod surface_interpolation;
pub mod transition;

use rayon::prelude::*;
use serde::{Deserialize, Serialize};

pub use analytic::{run_flat_plate, FlatPlate};
pub use error::BoundaryLayerError;
pub use friction_force::{integrate_loads, FlaggedWall, ForceMoment, LoadTotals};
pub use settings::{
    BoundaryLayerSettings, LaminarFriction, MetricMethod, StagnationSearch, TransitionModel,
    TurbulentFriction, WallTemperature,
};
pub use stagnation::StagnationPoint;
pub use streamline::{Streamline, StreamlineOrigin};

use crate::surface::SurfaceFlow;
use finite::max_keep_nan;
use propagation::{NodeResult, Physics, StreamlineState};
use reference_state::{EdgeState, GasProperties};
use stagnation::AttachmentElement;
use streamline::Tracer;
use surface_interpolation::{InterpolatedSurface, Vec3, Walk};

/// Speeds below this fraction of the reference speed count as zero.
const CRITICAL_SPEED_FRACTION: f64 = 1e-6;

/// Running lengths below this fraction of the element altitude count as zero.
const ZERO_LENGTH_FRACTION: f64 = 1e-6;

/// Offset of the Parhizkar adjacent streamline, in element altitudes.
const PARHIZKAR_OFFSET_FRACTION: f64 = 0.25;

/// Whether a node carries a boundary layer. Every status but `Valid` and
/// `NotOnSurface` means "no boundary layer here": the node's numeric results
/// are NaN (never a substitute number), and the triangles touching it are left
/// out of the friction integral and reported in
/// [`BoundaryLayerSolution::flagged`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum NodeStatus {
    /// Finite results from a streamline with a determined origin.
    Valid,
    /// The backtrace hit the step limit without reaching an origin, so the
    /// running length is the length walked. Not flagged, because such nodes
    /// cover up to some 40 % of the wall of the full HORUS models, whose
    /// walks are not yet diagnosed: finite values are kept, non-finite ones
    /// are NaN and their triangles left out of the friction integral, and
    /// the area is reported apart
    /// ([`friction_force::FlaggedWall::step_limit_share`]).
    StepLimit,
    /// A result came out NaN or infinite.
    NonFinite,
    /// Momentum thickness above the running length from an edge or critical
    /// point: the edge state is not a boundary-layer edge (e.g. a base or a
    /// trailing-edge singularity), the layer is not propagated there.
    Unbounded,
    /// The node belongs to no wall triangle (zero results, no wall area).
    NotOnSurface,
}

impl NodeStatus {
    /// All variants, for reports.
    pub const ALL: [NodeStatus; 5] = [
        NodeStatus::Valid,
        NodeStatus::StepLimit,
        NodeStatus::NonFinite,
        NodeStatus::Unbounded,
        NodeStatus::NotOnSurface,
    ];

    /// Whether the node has no boundary layer although it is on the wall.
    pub fn is_flagged(self) -> bool {
        matches!(self, NodeStatus::NonFinite | NodeStatus::Unbounded)
    }

    /// Name as written in `boundary_layer.csv`.
    pub fn name(self) -> &'static str {
        match self {
            NodeStatus::Valid => "valid",
            NodeStatus::StepLimit => "step_limit",
            NodeStatus::NonFinite => "non_finite",
            NodeStatus::Unbounded => "unbounded",
            NodeStatus::NotOnSurface => "not_on_surface",
        }
    }
}

/// Per-node and per-triangle boundary-layer results.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BoundaryLayerSolution {
    /// Momentum thickness per node, m.
    pub theta: Vec<f64>,
    /// Momentum-thickness Reynolds number per node (edge conditions).
    pub re_theta: Vec<f64>,
    /// Shape factor delta*/theta per node (laminar: the flat-plate value
    /// used by the transition model; turbulent: (N+2)/N).
    pub shape_factor: Vec<f64>,
    /// Heat flux into the wall per node, W/m^2 (0 on an adiabatic wall).
    pub heat_flux: Vec<f64>,
    /// Stanton number per node.
    pub stanton: Vec<f64>,
    /// Skin-friction coefficient per node (edge dynamic pressure).
    pub skin_friction: Vec<f64>,
    /// Wall shear stress per node, Pa.
    pub wall_shear: Vec<f64>,
    /// Wall temperature per node, K.
    pub wall_temperature: Vec<f64>,
    /// Turbulent flag per node.
    pub turbulent: Vec<bool>,
    /// Streamline origin per node.
    pub origin: Vec<StreamlineOrigin>,
    /// Boundary-layer status per node (flagged nodes have NaN results).
    pub status: Vec<NodeStatus>,
    /// Metric coefficient (equivalent radius) per node, m.
    pub metric_coefficient: Vec<f64>,
    /// Running length from the streamline origin per node, m.
    pub running_length: Vec<f64>,
    /// Friction force per triangle, N, mesh frame (zero on flagged triangles).
    pub triangle_friction_force: Vec<[f64; 3]>,
    /// Triangles left out of the friction integral (a flagged node) and
    /// their share of the wall area.
    pub flagged: FlaggedWall,
    /// Triangle centroids, m (application points of the forces).
    pub triangle_centroid: Vec<[f64; 3]>,
    /// Stagnation point, if one was found.
    #[serde(skip)]
    pub stagnation: Option<StagnationPoint>,
    /// Triangles carrying an attachment line.
    pub attachment_triangles: Vec<usize>,
    /// Counters of the backtracing and propagation.
    pub statistics: TraceStatistics,
}

/// Counters reported with a solution.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct TraceStatistics {
    /// Number of nodes per origin class, in [`StreamlineOrigin::ALL`] order.
    pub origin_counts: Vec<(StreamlineOrigin, usize)>,
    /// Total RK4 steps.
    pub total_steps: usize,
    /// Largest number of steps of one streamline.
    pub max_steps: usize,
    /// Nodes where Parhizkar's method fell back to Hamilton's.
    pub parhizkar_fallbacks: usize,
    /// Turbulent nodes whose N iteration did not converge.
    pub unconverged_turbulent: usize,
    /// Number of nodes per status, in [`NodeStatus::ALL`] order.
    pub status_counts: Vec<(NodeStatus, usize)>,
}

/// The prepared surface, stagnation point and attachment lines; exposes the
/// tracer so that streamlines can be inspected.
#[derive(Debug, Clone)]
pub struct BoundaryLayerContext {
    /// Interpolated surface.
    pub surface: InterpolatedSurface,
    /// Stagnation point, if any.
    pub stagnation: Option<StagnationPoint>,
    /// Attachment line per triangle.
    pub attachment: Vec<Option<AttachmentElement>>,
    /// Settings used.
    pub settings: BoundaryLayerSettings,
    critical_speed: f64,
}

impl BoundaryLayerContext {
    /// Validate inputs and run the preparation stages (1-2).
    pub fn new(
        flow: &SurfaceFlow,
        settings: &BoundaryLayerSettings,
    ) -> Result<Self, BoundaryLayerError> {
        settings.validate()?;
        let surface = InterpolatedSurface::new(flow)?;
        let freestream_speed = Vec3::from(flow.freestream.velocity).norm();
        let max_speed = surface
            .velocity
            .iter()
            .map(|v| v.norm())
            .fold(0.0, f64::max);
        let reference_speed = if freestream_speed > 0.0 {
            freestream_speed
        } else {
            max_speed
        };
        let stagnation = stagnation::find_stagnation_point(&surface, reference_speed, settings);
        let attachment = stagnation::find_attachment_elements(
            &surface,
            stagnation.as_ref(),
            &settings.attachment_lines,
        );
        Ok(Self {
            surface,
            stagnation,
            attachment,
            settings: settings.clone(),
            critical_speed: CRITICAL_SPEED_FRACTION * reference_speed.max(f64::MIN_POSITIVE),
        })
    }

    /// The streamline tracer.
    pub fn tracer(&self) -> Tracer<'_> {
        Tracer {
            surface: &self.surface,
            stagnation: self.stagnation.as_ref(),
            attachment: &self.attachment,
            step_fraction: self.settings.step_fraction,
            max_steps: self.settings.max_steps,
            critical_speed: self.critical_speed,
        }
    }

    /// Backtrace the streamline through a wall node.
    pub fn trace_node(&self, node: usize) -> Streamline {
        self.tracer().trace_from_node(node)
    }
}

struct NodeOutcome {
    result: NodeResult,
    origin: StreamlineOrigin,
    status: NodeStatus,
    metric: f64,
    steps: usize,
    parhizkar_fallback: bool,
}

/// Run the boundary layer on a wall solution.
pub fn solve_boundary_layer(
    flow: &SurfaceFlow,
    settings: &BoundaryLayerSettings,
) -> Result<BoundaryLayerSolution, BoundaryLayerError> {
    let context = BoundaryLayerContext::new(flow, settings)?;
    let gas = GasProperties::new(&flow.gas, settings);
    let physics = Physics::new(gas, settings);
    let outcomes: Vec<NodeOutcome> = (0..context.surface.nodes.len())
        .into_par_iter()
        .map(|node| solve_node(&context, &physics, node))
        .collect();
    Ok(assemble(&context, outcomes))
}

fn solve_node(context: &BoundaryLayerContext, physics: &Physics, node: usize) -> NodeOutcome {
    let streamline = context.trace_node(node);
    let surface = &context.surface;
    let stagnation = context.stagnation.as_ref();
    let h0 = metric::initial_metric(surface, &streamline, stagnation);
    let hamilton = || metric::hamilton_metric(surface, &streamline, h0, context.critical_speed);
    let (metric_values, parhizkar_fallback) = match context.settings.metric {
        MetricMethod::Hamilton => (hamilton(), false),
        MetricMethod::Parhizkar => match parhizkar(context, node, &streamline, h0) {
            Some(values) => (values, false),
            None => (hamilton(), streamline.points.len() > 1),
        },
    };
    let state = streamline_state(context, physics, &streamline, metric_values);
    let computed = propagation::propagate(&state, physics);
    let status = node_status(streamline.origin, &computed);
    let result = if status.is_flagged() || !computed.is_finite() {
        computed.without_values()
    } else {
        computed
    };
    NodeOutcome {
        result,
        origin: streamline.origin,
        status,
        metric: *state.metric.last().unwrap_or(&h0),
        steps: streamline.steps,
        parhizkar_fallback,
    }
}

/// Classifies a node result; see [`NodeStatus`].
pub fn node_status(origin: StreamlineOrigin, result: &NodeResult) -> NodeStatus {
    match origin {
        StreamlineOrigin::NotOnSurface => return NodeStatus::NotOnSurface,
        StreamlineOrigin::StepLimit => return NodeStatus::StepLimit,
        _ => {}
    }
    if !result.is_finite() {
        return NodeStatus::NonFinite;
    }
    // From an edge or critical point theta grows from zero, and theta <= s
    // holds for any Re_s above about 0.5 (Blasius: theta/s = 0.664/sqrt(Re_s));
    // near a stagnation point or attachment line theta is finite at s = 0,
    // so the bound does not apply there.
    let grows_from_zero = matches!(
        origin,
        StreamlineOrigin::OpenEdge | StreamlineOrigin::CriticalPoint
    );
    if grows_from_zero && result.theta > result.running_length {
        return NodeStatus::Unbounded;
    }
    NodeStatus::Valid
}

fn parhizkar(
    context: &BoundaryLayerContext,
    node: usize,
    main: &Streamline,
    h0: f64,
) -> Option<Vec<f64>> {
    if main.points.len() < 2 {
        return None;
    }
    let surface = &context.surface;
    let end = main.points[main.points.len() - 1];
    let velocity = surface.velocity_at(&end);
    let sideways = surface.normals[end.triangle]
        .cross(&velocity)
        .try_normalize(0.0)?;
    let offset = sideways * (PARHIZKAR_OFFSET_FRACTION * surface.min_altitude[end.triangle]);
    let start = match surface.walk(surface.start_point(node, &offset), offset) {
        Walk::Inside(p) => p,
        Walk::Boundary { .. } => return None,
    };
    let adjacent = context.tracer().trace_from(start);
    metric::parhizkar_metric(surface, main, &adjacent, h0)
}

fn streamline_state(
    context: &BoundaryLayerContext,
    physics: &Physics,
    streamline: &Streamline,
    metric: Vec<f64>,
) -> StreamlineState {
    let surface = &context.surface;
    let edge: Vec<EdgeState> = streamline
        .points
        .iter()
        .map(|p| {
            EdgeState::new(
                &physics.gas,
                surface.scalar(&surface.density, p),
                surface.velocity_at(p).norm(),
                surface.scalar(&surface.pressure, p),
            )
        })
        .collect();
    let s0 = streamline.origin_offset;
    let running_length = streamline.arc_length.iter().map(|s| s + s0).collect();
    let origin_growth = match streamline.origin {
        StreamlineOrigin::EpsilonCurve | StreamlineOrigin::InsideEpsilon => Some(1.0),
        StreamlineOrigin::AttachmentLine => Some(0.0),
        _ => None,
    };
    let model_speed = match streamline.origin {
        StreamlineOrigin::InsideEpsilon => context.stagnation.as_ref().map(|stag| {
            let gradient = if stag.velocity_gradient > 0.0 {
                stag.velocity_gradient
            } else {
                edge[0].speed / stag.epsilon
            };
            gradient * max_keep_nan(s0, 1e-6 * stag.epsilon)
        }),
        StreamlineOrigin::AttachmentLine if streamline.points.len() == 1 => context.attachment
            [streamline.points[0].triangle]
            .map(|line| line.divergence_rate * max_keep_nan(s0, f64::MIN_POSITIVE)),
        _ => None,
    };
    let start = streamline.points[streamline.points.len() - 1];
    let zero_length = ZERO_LENGTH_FRACTION * surface.min_altitude[start.triangle];
    StreamlineState {
        running_length,
        edge,
        metric,
        origin_growth,
        model_speed,
        zero_length,
        zero_speed: context.critical_speed,
    }
}

fn assemble(context: &BoundaryLayerContext, outcomes: Vec<NodeOutcome>) -> BoundaryLayerSolution {
    let surface = &context.surface;
    let wall_shear: Vec<f64> = outcomes.iter().map(|o| o.result.wall_shear).collect();
    let status: Vec<NodeStatus> = outcomes.iter().map(|o| o.status).collect();
    let node_shear: Vec<friction_force::NodeShear> = outcomes
        .iter()
        .map(|o| friction_force::NodeShear {
            shear: o.result.wall_shear,
            running_length: o.result.running_length,
            turbulent: o.result.turbulent,
            from_edge: matches!(
                o.origin,
                StreamlineOrigin::OpenEdge | StreamlineOrigin::CriticalPoint
            ),
            status: o.status,
        })
        .collect();
    let (triangle_friction_force, flagged) =
        friction_force::triangle_friction_forces(surface, &node_shear);
    let statistics = TraceStatistics {
        origin_counts: StreamlineOrigin::ALL
            .iter()
            .map(|&kind| (kind, outcomes.iter().filter(|o| o.origin == kind).count()))
            .collect(),
        total_steps: outcomes.iter().map(|o| o.steps).sum(),
        max_steps: outcomes.iter().map(|o| o.steps).max().unwrap_or(0),
        parhizkar_fallbacks: outcomes.iter().filter(|o| o.parhizkar_fallback).count(),
        unconverged_turbulent: outcomes.iter().filter(|o| !o.result.converged).count(),
        status_counts: NodeStatus::ALL
            .iter()
            .map(|&kind| (kind, outcomes.iter().filter(|o| o.status == kind).count()))
            .collect(),
    };
    let field =
        |f: fn(&NodeResult) -> f64| outcomes.iter().map(|o| f(&o.result)).collect::<Vec<f64>>();
    BoundaryLayerSolution {
        theta: field(|r| r.theta),
        re_theta: field(|r| r.re_theta),
        shape_factor: field(|r| r.shape_factor),
        heat_flux: field(|r| r.heat_flux),
        stanton: field(|r| r.stanton),
        skin_friction: field(|r| r.skin_friction),
        wall_temperature: field(|r| r.wall_temperature),
        running_length: field(|r| r.running_length),
        turbulent: outcomes.iter().map(|o| o.result.turbulent).collect(),
        origin: outcomes.iter().map(|o| o.origin).collect(),
        status,
        metric_coefficient: outcomes.iter().map(|o| o.metric).collect(),
        triangle_friction_force,
        flagged,
        triangle_centroid: (0..surface.triangles.len())
            .map(|t| surface.centroid(t).into())
            .collect(),
        wall_shear,
        stagnation: context.stagnation.clone(),
        attachment_triangles: context
            .attachment
            .iter()
            .enumerate()
            .filter_map(|(t, a)| a.map(|_| t))
            .collect(),
        statistics,
    }
}

/// Total friction force and moment about `reference_point`, with the
/// breakdown per wall part of `flow`.
pub fn friction_loads(
    flow: &SurfaceFlow,
    solution: &BoundaryLayerSolution,
    reference_point: [f64; 3],
) -> LoadTotals {
    integrate_loads(
        &solution.triangle_friction_force,
        &solution.triangle_centroid,
        &flow.triangle_part,
        flow.part_names.len(),
        reference_point,
    )
}
