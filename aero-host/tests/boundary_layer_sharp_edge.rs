//! Backtracing at a sharp edge the flow divides at (issue #16): a thin wedge
//! whose two faces meet at the leading edge x = 0, with the flow running
//! away from the edge on both faces, like the bevelled leading edge of the
//! bundled flat plate. Before the fix the walk straddled the edge for all
//! 20 000 steps (running length of kilometres, turbulent, NaN theta).

use aero_host::boundary_layer::{
    solve_boundary_layer, BoundaryLayerContext, BoundaryLayerSettings, NodeStatus,
    StagnationSearch, StreamlineOrigin,
};
use aero_host::surface::{FreestreamState, GasModel, SurfaceFlow};

/// Wedge half slope dz/dx of each face.
const SLOPE: f64 = 0.1;
const SPEED: f64 = 600.0;
const CELLS_X: usize = 10;
const CELLS_Y: usize = 4;

/// Node index of station (i, j) on the upper (`upper`) or lower face; the
/// edge nodes (i = 0) are shared.
fn node(i: usize, j: usize, upper: bool) -> usize {
    let edge = CELLS_Y + 1;
    if i == 0 {
        return j;
    }
    let face = CELLS_X * (CELLS_Y + 1);
    edge + usize::from(!upper) * face + (i - 1) * (CELLS_Y + 1) + j
}

fn wedge() -> SurfaceFlow {
    let mut nodes = Vec::new();
    let mut velocity = Vec::new();
    let along = (1.0 + SLOPE * SLOPE).sqrt();
    for j in 0..=CELLS_Y {
        nodes.push([0.0, j as f64 / CELLS_Y as f64, 0.0]);
        // The Euler wall velocity at a sharp edge is the free stream.
        velocity.push([SPEED, 0.0, 0.0]);
    }
    for sign in [1.0, -1.0] {
        for i in 1..=CELLS_X {
            for j in 0..=CELLS_Y {
                let x = i as f64 / CELLS_X as f64;
                nodes.push([x, j as f64 / CELLS_Y as f64, sign * SLOPE * x]);
                velocity.push([SPEED / along, 0.0, sign * SPEED * SLOPE / along]);
            }
        }
    }
    let mut triangles = Vec::new();
    for upper in [true, false] {
        for i in 0..CELLS_X {
            for j in 0..CELLS_Y {
                let (a, b) = (node(i, j, upper), node(i + 1, j, upper));
                let (c, d) = (node(i + 1, j + 1, upper), node(i, j + 1, upper));
                let quad = if upper {
                    [[a, b, c], [a, c, d]]
                } else {
                    [[a, c, b], [a, d, c]]
                };
                triangles.extend(quad.map(|t| t.map(|k| k as u32)));
            }
        }
    }
    let count = nodes.len();
    let gas = GasModel::default();
    let (pressure, temperature) = (5474.89, 216.65);
    let density = pressure / (gas.gas_constant * temperature);
    SurfaceFlow {
        triangle_part: vec![0; triangles.len()],
        triangles,
        part_names: vec!["wedge".into()],
        density: vec![density; count],
        velocity,
        pressure: vec![pressure; count],
        freestream: FreestreamState {
            density,
            velocity: [SPEED, 0.0, 0.0],
            pressure,
            temperature,
            mach: SPEED / (gas.gamma * gas.gas_constant * temperature).sqrt(),
        },
        gas,
        nodes,
    }
}

fn settings() -> BoundaryLayerSettings {
    BoundaryLayerSettings {
        stagnation: StagnationSearch::None,
        ..BoundaryLayerSettings::default()
    }
}

/// Reference: geometry. The streamline through a face node at x runs straight
/// to the edge, length x sqrt(1 + slope^2); the edge is located to 1/64 of a
/// step (step = 0.5 x smallest element altitude), far inside 1e-3 m.
#[test]
fn walk_into_a_sharp_edge_ends_there_as_open_edge() {
    let flow = wedge();
    let context = BoundaryLayerContext::new(&flow, &settings()).unwrap();
    let along = (1.0 + SLOPE * SLOPE).sqrt();
    for upper in [true, false] {
        for i in 1..=CELLS_X {
            let streamline = context.trace_node(node(i, 2, upper));
            let x = i as f64 / CELLS_X as f64;
            let length = *streamline.arc_length.last().unwrap();
            assert_eq!(streamline.origin, StreamlineOrigin::OpenEdge, "x = {x}");
            assert!(
                (length - x * along).abs() < 1e-3,
                "x = {x}: running length {length} m, expected {}",
                x * along
            );
            // 0.05 m altitude, 0.025 m steps: the walk to the edge plus the
            // refinement (6 halvings of a few steps each) stays far below
            // the step limit.
            assert!(
                streamline.steps < 200,
                "x = {x}: {} steps",
                streamline.steps
            );
        }
    }
}

/// Reference: the same wedge through the whole solver; every node finite and
/// laminar (Re_x at most 3.7e6 < Wazzan's 4.7e6), theta below the running length.
#[test]
fn sharp_edge_nodes_get_a_finite_laminar_layer() {
    let flow = wedge();
    let bl = solve_boundary_layer(&flow, &settings()).unwrap();
    assert!(
        bl.status.iter().all(|s| *s == NodeStatus::Valid),
        "{:?}",
        bl.statistics
    );
    assert_eq!(bl.flagged.triangles, 0);
    for k in 0..flow.nodes.len() {
        assert!(bl.theta[k].is_finite() && bl.theta[k] <= bl.running_length[k]);
        assert!(!bl.turbulent[k], "node {k}");
    }
    assert!(bl.statistics.max_steps < 200, "{}", bl.statistics.max_steps);
}

/// Reference: the no-clamping rule. A NaN that reaches a node result is a
/// flag (NaN numbers, triangles left out and counted), never a bounded value.
#[test]
fn nan_result_is_flagged_not_clamped() {
    use aero_host::boundary_layer::node_status;
    use aero_host::boundary_layer::propagation::NodeResult;
    let finite = NodeResult {
        theta: 1e-4,
        re_theta: 300.0,
        shape_factor: 2.59,
        stanton: 1e-3,
        heat_flux: 0.0,
        skin_friction: 1e-3,
        wall_shear: 10.0,
        turbulent: false,
        wall_temperature: 300.0,
        running_length: 0.1,
        transition_length: None,
        profile_exponent: None,
        converged: true,
    };
    assert_eq!(
        node_status(StreamlineOrigin::OpenEdge, &finite),
        NodeStatus::Valid
    );
    let nan = NodeResult {
        re_theta: f64::NAN,
        ..finite
    };
    assert_eq!(
        node_status(StreamlineOrigin::OpenEdge, &nan),
        NodeStatus::NonFinite
    );
    let huge = NodeResult {
        theta: 7e9,
        ..finite
    };
    assert_eq!(
        node_status(StreamlineOrigin::OpenEdge, &huge),
        NodeStatus::Unbounded
    );
    assert_eq!(
        node_status(StreamlineOrigin::StepLimit, &finite),
        NodeStatus::StepLimit
    );
    let cleared = huge.without_values();
    assert!(cleared.theta.is_nan() && cleared.wall_shear.is_nan());

    // The correlations keep NaN instead of bounding it (Re_theta.max(1)
    // turned NaN into c_f = 0.083 before).
    use aero_host::boundary_layer::momentum_thickness::ProfileExponent;
    use aero_host::boundary_layer::skin_friction::karman_schoenherr;
    assert!(karman_schoenherr(f64::NAN).is_nan());
    assert!(ProfileExponent::new(None, 4.0).n(f64::NAN).is_nan());

    // A NaN wall state through the solver: the node is flagged and its
    // triangles are left out of the friction integral and reported.
    let mut flow = wedge();
    let bad = node(5, 2, true);
    let settings = settings();
    let good = solve_boundary_layer(&flow, &settings).unwrap();
    flow.density[bad] = 1e-300;
    let bl = solve_boundary_layer(&flow, &settings).unwrap();
    assert!(bl.status[bad].is_flagged(), "{:?}", bl.status[bad]);
    assert!(
        bl.flagged.share > 0.0 && bl.flagged.share < 0.5,
        "{:?}",
        bl.flagged
    );
    let flagged: Vec<usize> = (0..flow.nodes.len())
        .filter(|&k| bl.status[k].is_flagged())
        .collect();
    for &k in &flagged {
        assert!(bl.theta[k].is_nan() && bl.skin_friction[k].is_nan());
    }
    assert_eq!(bl.flagged.nodes, flagged.len());
    let touching = flow
        .triangles
        .iter()
        .filter(|t| t.iter().any(|&k| bl.status[k as usize].is_flagged()))
        .count();
    assert_eq!(bl.flagged.triangles, touching);
    assert!(bl
        .triangle_friction_force
        .iter()
        .flatten()
        .all(|f| f.is_finite()));
    assert_eq!(good.flagged.triangles, 0);
}
