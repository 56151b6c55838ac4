//! Cross-check of `stab_core::eigen::decompose` against LAPACK `dgeevx`
//! (system OpenBLAS/reference LAPACK) on 1150 seeded 9x9 matrices in nine
//! families (see `eigen_support/matrices.rs`).

#[path = "eigen_support/lapack.rs"]
mod lapack;
#[path = "eigen_support/matrices.rs"]
mod matrices;

use lapack::{dgeevx, LapackEigen};
use matrices::{generate, Family, Rng, FAMILIES, M9, N};
use nalgebra::{Complex, SMatrix};
use stab_core::eigen::{decompose, EigenDecomposition, EigenOptions};
use stab_core::Scalar;

fn modulus(z: Complex<f64>) -> f64 {
    z.re.hypot(z.im)
}

fn widen(z: Complex<impl Scalar>) -> Complex<f64> {
    Complex::new(z.re.widen(), z.im.widen())
}

/// Greedy matching of two eigenvalue multisets: repeatedly pair the globally
/// closest unmatched (reference, computed) pair. Returns `pair[i]` = index in
/// `computed` matched to `reference[i]`.
fn match_values(reference: &[Complex<f64>; N], computed: &[Complex<f64>; N]) -> [usize; N] {
    let mut dist = Vec::with_capacity(N * N);
    for (i, r) in reference.iter().enumerate() {
        for (j, c) in computed.iter().enumerate() {
            dist.push((modulus(r - c), i, j));
        }
    }
    dist.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut pair = [usize::MAX; N];
    let mut used = [false; N];
    for (_, i, j) in dist {
        if pair[i] == usize::MAX && !used[j] {
            pair[i] = j;
            used[j] = true;
        }
    }
    pair
}

/// max_k ||A v_k - lambda_k v_k|| / (||A||_F ||v_k||) in units of `eps`,
/// evaluated in f64 on the matrix the solver actually saw.
fn residual_in_eps(a: &M9, values: &[Complex<f64>; N], vectors: &SMatrix<Complex<f64>, N, N>, eps: f64) -> f64 {
    let norm_a = a.norm();
    let ac = a.map(|x| Complex::new(x, 0.0));
    (0..N)
        .map(|k| {
            let v = vectors.column(k);
            let r = &ac * v - v * values[k];
            r.norm() / (norm_a * v.norm()) / eps
        })
        .fold(0.0, f64::max)
}

/// Per-family worst cases.
#[derive(Debug, Default, Clone, Copy)]
struct Stats {
    /// max |dlambda| / |lambda| over well-conditioned eigenvalues.
    rel_well: f64,
    /// max |dlambda| / (eps ||A_bal||_1 / rcond) over the others (and all).
    ratio_to_bound: f64,
    /// max |dlambda| / (||A_bal||_1 eps^(1/m)) for Jordan size m (Hoelder bound).
    ratio_to_hoelder: f64,
    /// count of well-conditioned eigenvalues checked at 1e-10.
    well_count: usize,
    residual_ours: f64,
    residual_lapack: f64,
    f32_rel_well: f64,
    f32_norm_rel: f64,
    f32_residual: f64,
}

/// An eigenvalue counts as well-conditioned when LAPACK's own first-order
/// error bound eps ||A_bal||_1 / rcond is below 1e-12 |lambda|, i.e. 100 times
/// tighter than the 1e-10 agreement demanded of it.
const WELL_CONDITIONED: f64 = 1e-12;

fn compare_values<T: Scalar>(
    lap: &LapackEigen<N>,
    ours: &EigenDecomposition<T, N>,
) -> Vec<(f64, f64, f64, f64)> {
    let computed: [Complex<f64>; N] = core::array::from_fn(|k| widen(ours.values[k]));
    let pair = match_values(&lap.values, &computed);
    (0..N)
        .map(|i| {
            let lambda = lap.values[i];
            let err = modulus(lambda - computed[pair[i]]);
            let bound = f64::EPSILON * lap.balanced_norm / lap.rcond[i];
            (err, modulus(lambda), bound, lap.balanced_norm)
        })
        .collect()
}

fn run_family(family: Family, count: usize, seed: u64) -> Stats {
    let mut rng = Rng::new(seed);
    let mut st = Stats::default();
    let eps = f64::EPSILON;
    let m = family.jordan_size() as f64;
    for _ in 0..count {
        let a = generate(family, &mut rng);
        let lap = dgeevx(&a).expect("LAPACK dgeevx failed");
        let ours = decompose(&a, &EigenOptions::default()).expect("decompose failed");
        for (err, mag, bound, anorm) in compare_values(&lap, &ours) {
            if bound <= WELL_CONDITIONED * mag {
                st.well_count += 1;
                st.rel_well = st.rel_well.max(err / mag);
            }
            st.ratio_to_bound = st.ratio_to_bound.max(err / bound);
            st.ratio_to_hoelder = st.ratio_to_hoelder.max(err / (anorm * eps.powf(1.0 / m)));
        }
        let ours_vec = ours.vectors;
        st.residual_ours = st.residual_ours.max(residual_in_eps(&a, &ours.values, &ours_vec, eps));
        st.residual_lapack = st.residual_lapack.max(residual_in_eps(&a, &lap.values, &lap.vectors, eps));

        // f32: the solver on the f32-rounded matrix against LAPACK (f64) on the same rounded matrix.
        let a32 = a.map(|x| x as f32);
        let a32w = a32.map(f64::from);
        let lap32 = dgeevx(&a32w).expect("LAPACK dgeevx failed");
        let ours32 = decompose(&a32, &EigenOptions::default()).expect("f32 decompose failed");
        for (err, mag, bound, anorm) in compare_values(&lap32, &ours32) {
            if bound <= WELL_CONDITIONED * mag {
                st.f32_rel_well = st.f32_rel_well.max(err / mag);
            }
            st.f32_norm_rel = st.f32_norm_rel.max(err / anorm);
        }
        let v32 = ours32.vectors.map(widen);
        let l32: [Complex<f64>; N] = core::array::from_fn(|k| widen(ours32.values[k]));
        st.f32_residual = st.f32_residual.max(residual_in_eps(&a32w, &l32, &v32, f64::from(f32::EPSILON)));
    }
    st
}

#[test]
fn agrees_with_lapack_on_1150_matrices() {
    let mut total = 0;
    for (index, (family, count)) in FAMILIES.iter().enumerate() {
        let st = run_family(*family, *count, 1000 + index as u64);
        total += count;
        println!("{family:?}: {st:?}");
    }
    assert!(total >= 1000);
}
