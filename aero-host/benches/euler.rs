//! Euler solver speed: second-order residual evaluation and a full solve of
//! the M = 2, 10 deg cone quarter sector (76.7 k tetrahedra, 14.6 k nodes).
//! Run with `cargo bench -p aero-host --bench euler`.

use aero_host::euler::dual::DualMesh;
use aero_host::euler::gas::Gas;
use aero_host::euler::residual::{Accuracy, Discretisation};
use aero_host::euler::{self, EulerSettings, FluxScheme, Freestream, Limiter};
use aero_host::mesh::structured::ConeSector;
use aero_host::mesh::VolumeMesh;
use aero_host::surface::GasModel;
use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;

fn cone_mesh() -> VolumeMesh {
    ConeSector {
        half_angle: 10f64.to_radians(),
        outer_angle: 36f64.to_radians(),
        length: 1.0,
        n_radial: 41,
        n_polar: 26,
        n_azimuth: 14,
    }
    .mesh()
    .expect("valid cone parameters")
}

fn freestream() -> Freestream {
    Freestream {
        mach: 2.0,
        alpha: 0.0,
        beta: 0.0,
        pressure: 101_325.0,
        temperature: 288.15,
        gas: GasModel::default(),
    }
}

fn residual(c: &mut Criterion) {
    let mesh = cone_mesh();
    let dual = DualMesh::new(&mesh).expect("closed mesh");
    let fs = freestream();
    let free = fs.primitive();
    let n = dual.node_count();
    // A non-uniform state so that the limiter does real work.
    let prim: Vec<_> = (0..n)
        .map(|i| {
            let mut w = free;
            w[4] *= 1.0 + 0.01 * (i % 7) as f64;
            w
        })
        .collect();
    let mut res = vec![[0.0; 5]; n];
    let mut spec = vec![0.0; n];
    for (name, scheme) in [
        ("roe", FluxScheme::default()),
        ("hllc", FluxScheme::Hllc),
        ("ausm_plus_up", FluxScheme::AusmPlusUp),
    ] {
        let mut disc = Discretisation::new(
            &dual,
            Gas { gamma: 1.4 },
            scheme,
            Limiter::default(),
            free,
            2.0,
        );
        c.bench_function(&format!("residual_2nd_order_{name}_cone_14k_nodes"), |b| {
            b.iter(|| disc.evaluate(black_box(&prim), Accuracy::SecondOrder, &mut res, &mut spec))
        });
    }
}

fn full_solve(c: &mut Criterion) {
    let mesh = cone_mesh();
    let fs = freestream();
    let settings = EulerSettings::default();
    let mut group = c.benchmark_group("solve");
    group.sample_size(10);
    group.bench_function("cone_m2_10deg_77k_tets", |b| {
        b.iter(|| euler::solve(black_box(&mesh), &fs, &settings, &mut |_| {}).expect("converges"))
    });
    group.finish();
}

criterion_group!(benches, residual, full_solve);
criterion_main!(benches);
