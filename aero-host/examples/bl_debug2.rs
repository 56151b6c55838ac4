use aero_host::boundary_layer::analytic::{BodyOfRevolution, Meridian};
use aero_host::boundary_layer::{BoundaryLayerContext, BoundaryLayerSettings, StreamlineOrigin};
fn main() {
    let b = BodyOfRevolution {
        meridian: Meridian::Cone {
            half_angle: 10f64.to_radians(),
            length: 1.0,
        },
        rings: 50,
        azimuthal: 48,
        mach: 3.0,
        temperature: 220.0,
        pressure: 5000.0,
    };
    let flow = b.surface_flow();
    let settings = BoundaryLayerSettings::default();
    let ctx = BoundaryLayerContext::new(&flow, &settings).unwrap();
    for node in 0..flow.nodes.len() {
        let sl = ctx.trace_node(node);
        if sl.origin == StreamlineOrigin::StepLimit {
            let p = ctx.surface.position(&sl.points[0]);
            let q = ctx.surface.position(sl.points.last().unwrap());
            println!(
                "node {node} steps {} npts {} first {:?} {:?} last {:?} tri {} bary {:?}",
                sl.steps,
                sl.points.len(),
                p,
                q,
                flow.nodes[node],
                sl.points[0].triangle,
                sl.points[0].bary
            );
        }
    }
}
