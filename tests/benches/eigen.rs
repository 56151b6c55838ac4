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

use criterion::{black_box, criterion_group, criterion_main, Criterion, Throughput};
use matrices::{generate, Family, Rng, M9, N};
use nalgebra::SMatrix;
use stab_core::eigen::{decompose, eigenvalues, EigenOptions};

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

criterion_group!(benches, bench_eigen);
criterion_main!(benches);
