use aero_host::boundary_layer::analytic::{BodyOfRevolution, Meridian};
use aero_host::boundary_layer::{solve_boundary_layer, BoundaryLayerSettings, MetricMethod};
fn main() {
    let args: Vec<f64> = std::env::args()
        .skip(1)
        .map(|a| a.parse().unwrap())
        .collect();
    let eps_edges = args.first().copied().unwrap_or(2.0);
    let b = BodyOfRevolution {
        meridian: Meridian::SphereCone {
            nose_radius: 0.1,
            half_angle: 15f64.to_radians(),
            cone_length: 1.0,
        },
        rings: 60,
        azimuthal: 48,
        mach: 3.0,
        temperature: 220.0,
        pressure: 5000.0,
    };
    let flow = b.surface_flow();
    let h = solve_boundary_layer(
        &flow,
        &BoundaryLayerSettings {
            epsilon_edge_lengths: eps_edges,
            ..Default::default()
        },
    )
    .unwrap();
    let p = solve_boundary_layer(
        &flow,
        &BoundaryLayerSettings {
            epsilon_edge_lengths: eps_edges,
            metric: MetricMethod::Parhizkar,
            ..Default::default()
        },
    )
    .unwrap();
    println!("fallbacks {}", p.statistics.parhizkar_fallbacks);
    for i in [1usize, 2, 3, 4, 5, 6, 8, 30, 60] {
        let n = 1 + (i - 1) * 48 + 5;
        let q = flow.nodes[n];
        let r = q[1].hypot(q[2]);
        println!(
            "ring {i} s {:.4} h/r ham {:.4} par {:.4} theta {:.3e} {:.3e} turb {}",
            b.ring_arc_length(i),
            h.metric_coefficient[n] / r,
            p.metric_coefficient[n] / r,
            h.theta[n],
            p.theta[n],
            h.turbulent[n]
        );
    }
}
