//! Settings, input validation, load integration and the sensitivity study of
//! the boundary layer.

use aero_host::boundary_layer::analytic::{BodyOfRevolution, Meridian};
use aero_host::boundary_layer::{
    friction_loads, integrate_loads, run_flat_plate, solve_boundary_layer, BoundaryLayerError,
    BoundaryLayerSettings, FlatPlate, MetricMethod, TransitionModel, TurbulentFriction,
    WallTemperature,
};
use serde::Deserialize;

#[derive(Deserialize)]
struct Case {
    #[serde(default)]
    boundary_layer: BoundaryLayerSettings,
}

#[test]
fn settings_parse_from_toml_with_defaults() {
    let empty: Case = toml::from_str("").expect("empty case");
    assert_eq!(empty.boundary_layer, BoundaryLayerSettings::default());
    let text = r#"
        [boundary_layer]
        wall_temperature = { model = "fixed", temperature_k = 289.0 }
        epsilon_m = 0.002
        transition = { model = "user", reynolds_x = 5e5 }
        turbulent_friction = "zoby"
        metric = "parhizkar"
        turbulent_n_table = [[100.0, 4.0], [1000.0, 5.5], [10000.0, 7.0]]
        [boundary_layer.attachment_lines]
        min_convergence = 1.0
    "#;
    let case: Case = toml::from_str(text).expect("full case");
    let s = case.boundary_layer;
    assert_eq!(
        s.wall_temperature,
        WallTemperature::Fixed {
            temperature_k: 289.0
        }
    );
    assert_eq!(s.epsilon_m, Some(0.002));
    assert_eq!(s.transition, TransitionModel::User { reynolds_x: 5e5 });
    assert_eq!(s.turbulent_friction, TurbulentFriction::Zoby);
    assert_eq!(s.metric, MetricMethod::Parhizkar);
    assert_eq!(s.attachment_lines.min_convergence, 1.0);
    assert_eq!(
        s.attachment_lines.max_anisotropy, 0.5,
        "unset nested fields keep their default"
    );
    assert!(s.validate().is_ok());
    let wazzan: Case =
        toml::from_str("[boundary_layer]\ntransition = { model = \"wazzan\" }").expect("wazzan");
    assert_eq!(
        wazzan.boundary_layer.transition,
        TransitionModel::Wazzan {
            shape_factor: 2.5916
        }
    );
    assert!(
        toml::from_str::<Case>("[boundary_layer]\nepsilon = 1.0").is_err(),
        "unknown keys are rejected"
    );
}

#[test]
fn invalid_settings_name_the_field() {
    let bad = BoundaryLayerSettings {
        step_fraction: 0.0,
        ..Default::default()
    };
    match bad.validate() {
        Err(BoundaryLayerError::InvalidSetting { field, .. }) => assert_eq!(field, "step_fraction"),
        other => panic!("expected InvalidSetting, got {other:?}"),
    }
    let table = BoundaryLayerSettings {
        turbulent_n_table: Some(vec![[1000.0, 5.0], [100.0, 4.0]]),
        ..Default::default()
    };
    assert!(matches!(
        table.validate(),
        Err(BoundaryLayerError::InvalidSetting {
            field: "turbulent_n_table",
            ..
        })
    ));
}

fn small_plate() -> FlatPlate {
    FlatPlate {
        length: 1.0,
        width: 0.2,
        cells_x: 10,
        cells_y: 2,
        mach: 0.2,
        temperature: 288.15,
        pressure: 101_325.0,
    }
}

#[test]
fn bad_surface_flow_is_a_typed_error() {
    let settings = BoundaryLayerSettings::default();
    let mut flow = small_plate().surface_flow();
    flow.density.pop();
    assert!(matches!(
        solve_boundary_layer(&flow, &settings),
        Err(BoundaryLayerError::LengthMismatch {
            field: "density",
            ..
        })
    ));
    let mut flow = small_plate().surface_flow();
    flow.pressure[3] = -1.0;
    assert!(matches!(
        solve_boundary_layer(&flow, &settings),
        Err(BoundaryLayerError::NonPositive {
            field: "pressure",
            index: 3,
            ..
        })
    ));
    let mut flow = small_plate().surface_flow();
    flow.velocity[5][1] = f64::NAN;
    assert!(matches!(
        solve_boundary_layer(&flow, &settings),
        Err(BoundaryLayerError::NonFinite {
            field: "velocity",
            index: 5
        })
    ));
    let mut flow = small_plate().surface_flow();
    flow.triangles[2][1] = 10_000;
    assert!(matches!(
        solve_boundary_layer(&flow, &settings),
        Err(BoundaryLayerError::NodeIndexOutOfRange {
            triangle: 2,
            node: 10_000,
            ..
        })
    ));
    let mut flow = small_plate().surface_flow();
    flow.triangles[0][1] = flow.triangles[0][0];
    assert!(matches!(
        solve_boundary_layer(&flow, &settings),
        Err(BoundaryLayerError::DegenerateTriangle { triangle: 0, .. })
    ));
}

#[test]
fn load_integration_sums_forces_and_moments() {
    // Two unit x-forces at z = +1 and z = -1 and a z-force at x = 2, about the origin.
    let forces = [[1.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 3.0]];
    let points = [[0.0, 0.0, 1.0], [0.0, 0.0, -1.0], [2.0, 0.0, 0.0]];
    let loads = integrate_loads(&forces, &points, &[0, 0, 1], 2, [0.0; 3]);
    assert_eq!(loads.total.force, [2.0, 0.0, 3.0]);
    // r x F: (0,0,1)x(1,0,0) = (0,1,0); (0,0,-1)x(1,0,0) = (0,-1,0); (2,0,0)x(0,0,3) = (0,-6,0).
    assert_eq!(loads.total.moment, [0.0, -6.0, 0.0]);
    assert_eq!(loads.per_part[0].moment, [0.0, 0.0, 0.0]);
    assert_eq!(loads.per_part[1].force, [0.0, 0.0, 3.0]);
}

#[test]
fn flat_plate_friction_drag_against_blasius() {
    let plate = FlatPlate {
        length: 1.0,
        width: 0.2,
        cells_x: 400,
        cells_y: 2,
        mach: 0.05,
        temperature: 288.15,
        pressure: 101_325.0,
    };
    let settings = BoundaryLayerSettings {
        transition: TransitionModel::Laminar,
        wall_temperature: WallTemperature::Edge,
        ..Default::default()
    };
    let (flow, bl) = run_flat_plate(&plate, &settings).expect("plate");
    let loads = friction_loads(&flow, &bl, [0.0, 0.0, 1.0]);
    let f = &flow.freestream;
    let q = 0.5 * f.density * f.velocity[0] * f.velocity[0];
    let mu = 1.458e-6 * f.temperature.powf(1.5) / (f.temperature + 110.4);
    let re_l = f.density * f.velocity[0] * plate.length / mu;
    // Blasius drag of one side: D = 1.328 q W L / sqrt(Re_L).
    let blasius = 1.328 * q * plate.width * plate.length / re_l.sqrt();
    let drag = loads.total.force[0];
    println!(
        "plate friction drag {drag:.5e} N, Blasius {blasius:.5e} N, ratio {:.4}",
        drag / blasius
    );
    // Nodal c_f is exact (1 %); the leading-edge cell (tau = 0 at x = 0)
    // is integrated with tau ~ x^-1/2 (edge-singular quadrature, issue #16;
    // the nodal mean gave 0.9635, the expected 0.75 sqrt(dx / L) = 3.75 %
    // deficit). Measured 1.0004. Tolerance 1 %.
    assert!(
        (drag / blasius - 1.0).abs() < 0.01,
        "drag ratio {}",
        drag / blasius
    );
    assert!(loads.total.force[1].abs() < 1e-12 * drag && loads.total.force[2].abs() < 1e-12 * drag);
    // Forces in the plane z = 0, reference point at z = 1: M_y = -D exactly.
    assert!(
        (loads.total.moment[1] + drag).abs() < 1e-9 * drag,
        "moment {:?}",
        loads.total.moment
    );
    assert_eq!(loads.per_part.len(), 1);
}

fn mean_theta(flow: &aero_host::surface::SurfaceFlow, settings: &BoundaryLayerSettings) -> f64 {
    let bl = solve_boundary_layer(flow, settings).expect("sensitivity run");
    let nodes: Vec<usize> = (0..flow.nodes.len())
        .filter(|&n| flow.nodes[n][0] > 0.3)
        .collect();
    nodes.iter().map(|&n| bl.theta[n]).sum::<f64>() / nodes.len() as f64
}

/// Thesis Table 6.6 / Figures 6.17-6.18, qualitatively, on a sphere-cone:
/// +10 % density lowers theta by less than 10 %, +10 % pressure raises it,
/// +100 K wall temperature lowers it, a 10x smaller step leaves it unchanged.
#[test]
fn sensitivity_like_thesis_table_6_6() {
    let body = BodyOfRevolution {
        meridian: Meridian::SphereCone {
            nose_radius: 0.05,
            half_angle: 12f64.to_radians(),
            cone_length: 1.0,
        },
        rings: 30,
        azimuthal: 16,
        mach: 1.7,
        temperature: 188.72,
        pressure: 48_201.0,
    };
    let base_flow = body.surface_flow();
    let base_settings = BoundaryLayerSettings {
        wall_temperature: WallTemperature::Fixed {
            temperature_k: 289.0,
        },
        transition: TransitionModel::Turbulent,
        ..Default::default()
    };
    let base = mean_theta(&base_flow, &base_settings);
    let mut dense = base_flow.clone();
    dense.density.iter_mut().for_each(|r| *r *= 1.1);
    let mut pressurised = base_flow.clone();
    pressurised.pressure.iter_mut().for_each(|p| *p *= 1.1);
    let hot = BoundaryLayerSettings {
        wall_temperature: WallTemperature::Fixed {
            temperature_k: 389.0,
        },
        ..base_settings.clone()
    };
    let fine = BoundaryLayerSettings {
        step_fraction: base_settings.step_fraction / 10.0,
        ..base_settings.clone()
    };
    let change = |theta: f64| theta / base - 1.0;
    let d_density = change(mean_theta(&dense, &base_settings));
    let d_pressure = change(mean_theta(&pressurised, &base_settings));
    let d_wall = change(mean_theta(&base_flow, &hot));
    let d_step = change(mean_theta(&base_flow, &fine));
    println!(
        "sensitivity of mean theta: rho +10 % -> {:+.2} %, p +10 % -> {:+.2} %, T_w +100 K -> {:+.2} %, step / 10 -> {:+.3} %",
        100.0 * d_density,
        100.0 * d_pressure,
        100.0 * d_wall,
        100.0 * d_step
    );
    // Signs and relative sizes as reported in thesis 6.2.4.
    assert!(d_density < 0.0 && d_density > -0.10, "density: {d_density}");
    assert!(d_pressure > 0.0, "pressure: {d_pressure}");
    assert!(d_wall < 0.0, "wall temperature: {d_wall}");
    assert!(d_step.abs() < 0.005, "step: {d_step}");
}

/// Cost on a ~10k-triangle surface. Run with
/// `cargo test -p aero-host --release --test boundary_layer_api -- --ignored --nocapture`.
#[test]
#[ignore]
fn cost_on_ten_thousand_triangles() {
    let body = BodyOfRevolution {
        meridian: Meridian::SphereCone {
            nose_radius: 0.1,
            half_angle: 15f64.to_radians(),
            cone_length: 2.0,
        },
        rings: 100,
        azimuthal: 50,
        mach: 3.0,
        temperature: 220.0,
        pressure: 5_000.0,
    };
    let flow = body.surface_flow();
    for metric in [MetricMethod::Hamilton, MetricMethod::Parhizkar] {
        let settings = BoundaryLayerSettings {
            metric,
            ..Default::default()
        };
        let start = std::time::Instant::now();
        let bl = solve_boundary_layer(&flow, &settings).expect("cost run");
        let elapsed = start.elapsed();
        println!(
            "{metric:?}: {} triangles, {} nodes, {} RK4 steps (max {} per streamline): {:.3} s on {} threads",
            flow.triangles.len(),
            flow.nodes.len(),
            bl.statistics.total_steps,
            bl.statistics.max_steps,
            elapsed.as_secs_f64(),
            rayon::current_num_threads()
        );
    }
}

#[test]
fn orphan_node_is_classified_and_gets_zero_results() {
    let mut flow = small_plate().surface_flow();
    flow.nodes.push([0.5, 5.0, 0.0]);
    flow.velocity.push([10.0, 0.0, 0.0]);
    flow.density.push(1.2);
    flow.pressure.push(101_325.0);
    let bl = solve_boundary_layer(&flow, &BoundaryLayerSettings::default())
        .expect("orphan node is not an error");
    let orphan = flow.nodes.len() - 1;
    assert_eq!(
        bl.origin[orphan],
        aero_host::boundary_layer::StreamlineOrigin::NotOnSurface
    );
    assert_eq!((bl.theta[orphan], bl.wall_shear[orphan]), (0.0, 0.0));
}

#[test]
fn zero_velocity_node_gives_finite_results() {
    let mut flow = small_plate().surface_flow();
    let middle = flow
        .nodes
        .iter()
        .position(|p| (p[0] - 0.5).abs() < 1e-9 && p[1].abs() < 1e-9)
        .expect("middle node");
    flow.velocity[middle] = [0.0; 3];
    let bl = solve_boundary_layer(&flow, &BoundaryLayerSettings::default())
        .expect("plate with a dead node");
    let finite = |v: &[f64]| v.iter().all(|x| x.is_finite());
    assert!(
        finite(&bl.theta)
            && finite(&bl.skin_friction)
            && finite(&bl.wall_shear)
            && finite(&bl.heat_flux)
    );
    assert!(bl
        .triangle_friction_force
        .iter()
        .flatten()
        .all(|f| f.is_finite()));
    assert_eq!(bl.wall_shear[middle], 0.0, "no shear without flow");
}
