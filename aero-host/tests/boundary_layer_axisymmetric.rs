//! Axisymmetric checks (thesis 4.6.1): on a body of revolution at zero
//! incidence Cooke's equivalent radius is the body radius, so the metric
//! coefficient must follow r(s). Surface flows are modified Newtonian (see
//! `boundary_layer::analytic`).

use aero_host::boundary_layer::analytic::{BodyOfRevolution, Meridian};
use aero_host::boundary_layer::{
    solve_boundary_layer, BoundaryLayerSettings, MetricMethod, StreamlineOrigin,
};

fn body(meridian: Meridian, rings: usize, azimuthal: usize) -> BodyOfRevolution {
    BodyOfRevolution {
        meridian,
        rings,
        azimuthal,
        mach: 3.0,
        temperature: 220.0,
        pressure: 5_000.0,
    }
}

/// Max and RMS relative error of h against the node radius, over nodes
/// farther than `skip` (m) from the nose.
fn metric_error(body: &BodyOfRevolution, method: MetricMethod, skip: f64) -> (f64, f64, usize) {
    let flow = body.surface_flow();
    let settings = BoundaryLayerSettings {
        metric: method,
        ..Default::default()
    };
    let bl = solve_boundary_layer(&flow, &settings).expect("boundary layer");
    let stag = bl.stagnation.as_ref().expect("nose stagnation point");
    println!(
        "stagnation at {:?} (refined {}), epsilon {:.4e} m, curve length {:.4e} m closed {}, h0 {:.4e}",
        stag.position, stag.refined, stag.epsilon, stag.epsilon_curve_length, stag.epsilon_curve_closed, stag.initial_metric
    );
    println!(
        "origins: {:?}, attachment elements {}",
        bl.statistics.origin_counts,
        bl.attachment_triangles.len()
    );
    let mut worst: f64 = 0.0;
    let mut sum_sq = 0.0;
    let mut count = 0;
    let mut worst_node = (0, [0.0; 3]);
    for (n, p) in flow.nodes.iter().enumerate() {
        let distance = (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt();
        if distance < skip {
            continue;
        }
        let r = p[1].hypot(p[2]);
        let e = bl.metric_coefficient[n] / r - 1.0;
        if e.abs() > worst {
            worst_node = (n, *p);
        }
        worst = worst.max(e.abs());
        sum_sq += e * e;
        count += 1;
        assert!(
            matches!(
                bl.origin[n],
                StreamlineOrigin::EpsilonCurve | StreamlineOrigin::InsideEpsilon
            ),
            "node {n} at {p:?}: origin {:?}",
            bl.origin[n]
        );
    }
    println!("worst node {} at {:?}", worst_node.0, worst_node.1);
    (worst, (sum_sq / count as f64).sqrt(), count)
}

#[test]
fn metric_follows_radius_on_sphere_cone() {
    let b = body(
        Meridian::SphereCone {
            nose_radius: 0.1,
            half_angle: 15f64.to_radians(),
            cone_length: 1.0,
        },
        60,
        48,
    );
    let (max, rms, count) = metric_error(&b, MetricMethod::Hamilton, 0.05);
    println!(
        "sphere-cone Hamilton: h/r - 1 over {count} nodes: max {:.2} %, rms {:.2} %",
        100.0 * max,
        100.0 * rms
    );
    // Exact axisymmetric analogue (h = r). Measured: rms 0.75 %, max 4.1 % on
    // the ring at the sphere-cone tangency (curvature jump, where the
    // recovered nodal divergence is least accurate). Tolerance 5 %.
    assert!(max < 0.05, "Hamilton: {max}");
    assert!(rms < 0.02, "Hamilton rms: {rms}");
}

#[test]
fn parhizkar_momentum_thickness_agrees_with_hamilton_on_sphere_cone() {
    let b = body(
        Meridian::SphereCone {
            nose_radius: 0.1,
            half_angle: 15f64.to_radians(),
            cone_length: 1.0,
        },
        40,
        32,
    );
    let flow = b.surface_flow();
    let hamilton =
        solve_boundary_layer(&flow, &BoundaryLayerSettings::default()).expect("Hamilton");
    let settings = BoundaryLayerSettings {
        metric: MetricMethod::Parhizkar,
        ..Default::default()
    };
    let parhizkar = solve_boundary_layer(&flow, &settings).expect("Parhizkar");
    let (max_h, max_theta) = (0..flow.nodes.len())
        .filter(|&n| flow.nodes[n][0] > 0.05)
        .map(|n| {
            let r = flow.nodes[n][1].hypot(flow.nodes[n][2]);
            (
                (parhizkar.metric_coefficient[n] / r - 1.0).abs(),
                (parhizkar.theta[n] / hamilton.theta[n] - 1.0).abs(),
            )
        })
        .fold((0.0f64, 0.0f64), |acc, e| (acc.0.max(e.0), acc.1.max(e.1)));
    println!(
        "Parhizkar: max |h/r - 1| = {:.2} %, max |theta_P/theta_H - 1| = {:.2} %, fallbacks to Hamilton {}",
        100.0 * max_h,
        100.0 * max_theta,
        parhizkar.statistics.parhizkar_fallbacks
    );
    // theta depends on the shape of h only; Hamilton as the peer method.
    // Measured 6.2 % worst node (the local spacing of two nearby traced
    // streamlines is noisy, as in thesis 4.7); tolerance 10 %.
    assert!(max_theta < 0.10, "theta Parhizkar vs Hamilton: {max_theta}");
    // The local spacing is noisier (thesis 4.7 found the same); 15 %.
    assert!(max_h < 0.15, "Parhizkar h/r: {max_h}");
}

#[test]
fn metric_follows_radius_on_cone() {
    let b = body(
        Meridian::Cone {
            half_angle: 10f64.to_radians(),
            length: 1.0,
        },
        50,
        48,
    );
    let (max, rms, count) = metric_error(&b, MetricMethod::Hamilton, 0.1);
    println!(
        "cone Hamilton: h/r - 1 over {count} nodes: max {:.2} %, rms {:.2} %",
        100.0 * max,
        100.0 * rms
    );
    // Exact analogue. Measured 0.86 % (the 1/s divergence near the apex is
    // integrated with linear elements, a constant offset); tolerance 2 %.
    assert!(max < 0.02, "{max}");
}

#[test]
fn half_model_with_symmetry_edge() {
    // Keep only the elements with z > 0: the meridians at z = 0 become open
    // (symmetry) edges; nodes below become orphans.
    let b = body(
        Meridian::SphereCone {
            nose_radius: 0.1,
            half_angle: 15f64.to_radians(),
            cone_length: 1.0,
        },
        60,
        48,
    );
    let mut flow = b.surface_flow();
    let keep: Vec<usize> = (0..flow.triangles.len())
        .filter(|&t| {
            flow.triangles[t]
                .iter()
                .map(|&n| flow.nodes[n as usize][2])
                .sum::<f64>()
                > 0.0
        })
        .collect();
    flow.triangles = keep.iter().map(|&t| flow.triangles[t]).collect();
    flow.triangle_part = vec![0; flow.triangles.len()];
    let bl = solve_boundary_layer(&flow, &BoundaryLayerSettings::default()).expect("half model");
    let stag = bl.stagnation.as_ref().expect("stagnation point");
    println!(
        "half model: epsilon curve closed {}, h0 {:.4e} m (r(eps) {:.4e} m); origins {:?}",
        stag.epsilon_curve_closed,
        stag.initial_metric,
        0.1 * (stag.epsilon / 0.1).sin(),
        bl.statistics.origin_counts
    );
    assert!(
        !stag.epsilon_curve_closed,
        "the curve ends on the symmetry edges"
    );
    let mut worst: f64 = 0.0;
    let mut worst_edge: f64 = 0.0;
    for (n, p) in flow.nodes.iter().enumerate() {
        if p[2] < -1e-12 {
            assert_eq!(bl.origin[n], StreamlineOrigin::NotOnSurface);
            continue;
        }
        assert!(
            matches!(
                bl.origin[n],
                StreamlineOrigin::EpsilonCurve | StreamlineOrigin::InsideEpsilon
            ),
            "node {n} at {p:?}: {:?}",
            bl.origin[n]
        );
        if p[0] > 0.05 {
            let e = (bl.metric_coefficient[n] / p[1].hypot(p[2]) - 1.0).abs();
            if p[2].abs() < 1e-12 {
                worst_edge = worst_edge.max(e);
            } else {
                worst = worst.max(e);
            }
        }
    }
    println!(
        "half model: max |h/r - 1| = {:.2} % inside, {:.2} % on the symmetry edges",
        100.0 * worst,
        100.0 * worst_edge
    );
    // Same tolerance as the full model (5 %) off the edges; the half curve
    // gives h0 = L/pi. On the symmetry edges the stencils are one-sided:
    // measured 6.3 % with the least-squares recovery (9.2 % with the element
    // mean); tolerance 8 %.
    assert!(worst < 0.05, "half model h/r: {worst}");
    assert!(
        worst_edge < 0.08,
        "half model h/r on the symmetry edges: {worst_edge}"
    );
}
