//! stab-core `eigen::decompose` (values + right vectors, f64 and f32) against
//! LAPACK `dgeev` (values + right vectors, system library) on the same 9x9
//! matrices. Each iteration decomposes a fixed set of 32 matrices from two
//! families (normal random and the re-entry-model sparsity pattern); criterion
//! reports time per iteration and, via the throughput, matrices per second.
//!
//! Run: `cargo bench -p integration-tests --bench eigen`.

#[path = "../tests/eigen_support/lapack.rs"]
#[allow(dead_code)]
mod lapack;
#[path = "../tests/eigen_support/matrices.rs"]
#[allow(dead_code)]
mod matrices;

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use matrices::{generate, Family, Rng, M9, N};
use nalgebra::SMatrix;
use stab_core::eigen::{decompose, eigenvalues, EigenOptions};
use std::hint::black_box;

const SET: usize = 32;

fn matrix_set() -> Vec<M9> {
    let mut rng = Rng::new(2024);
    (0..SET)
        .map(|k| {
            generate(
                if k % 2 == 0 {
                    Family::Normal
                } else {
                    Family::ReEntryPattern
                },
                &mut rng,
            )
        })
        .collect()
}

fn bench_eigen(c: &mut Criterion) {
    let set64 = matrix_set();
    let set32: Vec<SMatrix<f32, N, N>> = set64.iter().map(|a| a.map(|x| x as f32)).collect();
    let options = EigenOptions::default();
    let mut group = c.benchmark_group("eigen_9x9");
    group.throughput(Throughput::Elements(SET as u64));
    group.bench_function("stab_core_decompose_f64", |b| {
        b.iter(|| {
            for a in &set64 {
                black_box(decompose(black_box(a), &options).ok());
            }
        })
    });
    group.bench_function("stab_core_decompose_f32", |b| {
        b.iter(|| {
            for a in &set32 {
                black_box(decompose(black_box(a), &options).ok());
            }
        })
    });
    group.bench_function("lapack_dgeev_f64", |b| {
        b.iter(|| {
            for a in &set64 {
                black_box(lapack::dgeev(black_box(a)));
            }
        })
    });
    group.bench_function("stab_core_eigenvalues_only_f64", |b| {
        b.iter(|| {
            for a in &set64 {
                black_box(eigenvalues(black_box(a), &options).ok());
            }
        })
    });
    group.finish();
}

/// One TAEM point end to end, against dgeev on the same A matrix:
/// table evaluation, model build, eigen-decomposition with vectors, and the
/// whole analysis (look-up + model + eigenpairs + named modes), f32 and f64.
fn bench_point(c: &mut Criterion) {
    use integration_tests::fixtures::{linear_table, LinearAero};
    use stab_core::analysis::analyse_point;
    use stab_core::coefficients::{evaluate_derivatives, MomentReference};
    use stab_core::earth::Planet;
    use stab_core::model::{linearise, FlightPathRate, ReferenceState, Vehicle};
    use stab_core::table::{Deflections, DomainPolicy, Query, Table};
    use stab_core::Scalar;

    let bytes = linear_table(&LinearAero::horus_like(), [14.0, 0.0, 0.0]);
    let table = Table::parse(&bytes).expect("fixture table parses");
    let reference64 = ReferenceState {
        velocity: 2.0 * 295.0696,
        altitude: 20_000.0,
        density: 0.088_909_9,
        speed_of_sound: 295.0696,
        flight_path_angle: (-6f64).to_radians(),
        alpha: 10f64.to_radians(),
        beta: 0.0,
        bank_angle: 30f64.to_radians(),
        flight_path_rate: FlightPathRate::Equilibrium,
    };
    fn run<T: Scalar>(table: &Table<'_>, reference: &ReferenceState<T>) -> Option<usize> {
        let query = Query {
            mach: reference.velocity / reference.speed_of_sound,
            alpha: reference.alpha,
            beta: reference.beta,
            deflections: Deflections {
                body_flap: T::lit(-20f64.to_radians()),
                elevon_left: T::zero(),
                elevon_right: T::zero(),
                rudder: T::zero(),
            },
        };
        let (aero, _) =
            evaluate_derivatives(table, &query, DomainPolicy::Error, MomentReference::Table)
                .ok()?;
        let vehicle = Vehicle::<T>::from_f64(&Vehicle::HORUS_2B);
        let analysis = analyse_point(
            &vehicle,
            reference,
            &aero,
            &Planet::earth(),
            &EigenOptions::default(),
        )
        .ok()?;
        Some(analysis.modes.len())
    }
    let reference32 = reference64.map(|x| x as f32);
    let query64 = Query {
        mach: 2.0,
        alpha: reference64.alpha,
        beta: 0.0,
        deflections: Default::default(),
    };
    let query32 = Query {
        mach: 2.0f32,
        alpha: reference32.alpha,
        beta: 0.0,
        deflections: Default::default(),
    };
    let (aero64, _) = evaluate_derivatives(
        &table,
        &query64,
        DomainPolicy::Error,
        MomentReference::Table,
    )
    .expect("in domain");
    let aero32 = aero64.map(|x| x as f32);
    let vehicle64 = Vehicle::<f64>::HORUS_2B;
    let vehicle32 = Vehicle::<f32>::from_f64(&vehicle64);
    let model64 =
        linearise(&vehicle64, &reference64, &aero64, &Planet::earth()).expect("valid model");
    let options = EigenOptions::default();

    let mut group = c.benchmark_group("taem_point");
    group.bench_function("table_evaluate_f64", |b| {
        b.iter(|| {
            black_box(
                table
                    .evaluate(black_box(&query64), DomainPolicy::Error)
                    .ok(),
            )
        })
    });
    group.bench_function("table_evaluate_f32", |b| {
        b.iter(|| {
            black_box(
                table
                    .evaluate(black_box(&query32), DomainPolicy::Error)
                    .ok(),
            )
        })
    });
    group.bench_function("model_build_f64", |b| {
        b.iter(|| {
            black_box(
                linearise(
                    &vehicle64,
                    black_box(&reference64),
                    &aero64,
                    &Planet::earth(),
                )
                .ok(),
            )
        })
    });
    group.bench_function("model_build_f32", |b| {
        b.iter(|| {
            black_box(
                linearise(
                    &vehicle32,
                    black_box(&reference32),
                    &aero32,
                    &Planet::earth(),
                )
                .ok(),
            )
        })
    });
    let a32 = model64.a.map(|x| x as f32);
    group.bench_function("decompose_f64", |b| {
        b.iter(|| black_box(decompose(black_box(&model64.a), &options).ok()))
    });
    group.bench_function("decompose_f32", |b| {
        b.iter(|| black_box(decompose(black_box(&a32), &options).ok()))
    });
    group.bench_function("lapack_dgeev_f64_same_matrix", |b| {
        b.iter(|| black_box(lapack::dgeev(black_box(&model64.a))))
    });
    group.bench_function("whole_analysis_f64", |b| {
        b.iter(|| black_box(run(&table, black_box(&reference64))))
    });
    group.bench_function("whole_analysis_f32", |b| {
        b.iter(|| black_box(run(&table, black_box(&reference32))))
    });
    group.finish();
}

criterion_group!(benches, bench_eigen, bench_point);
criterion_main!(benches);
