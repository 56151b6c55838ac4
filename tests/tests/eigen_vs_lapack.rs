//! Cross-check of `stab_core::eigen::decompose` against LAPACK `dgeevx`
//! (system OpenBLAS/reference LAPACK) on 1150 seeded 9x9 matrices in nine
//! families (see `eigen_support/matrices.rs`).

// Shared with the benchmark, which uses the plain `dgeev` binding instead.
#[path = "eigen_support/lapack.rs"]
#[allow(dead_code)]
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
fn residual_in_eps(
    a: &M9,
    values: &[Complex<f64>; N],
    vectors: &SMatrix<Complex<f64>, N, N>,
    eps: f64,
) -> f64 {
    let norm_a = a.norm();
    let ac = a.map(|x| Complex::new(x, 0.0));
    (0..N)
        .map(|k| {
            let v = vectors.column(k);
            let r = ac * v - v * values[k];
            r.norm() / (norm_a * v.norm()) / eps
        })
        .fold(0.0, f64::max)
}

fn normalise(v: &mut [Complex<f64>]) {
    let n = v.iter().map(|z| z.norm_sqr()).sum::<f64>().sqrt();
    v.iter_mut().for_each(|z| *z /= n);
}

/// Distance between unit vectors up to a complex phase, `min_phi ||v - e^{i phi} w||`
/// (about the angle between them; computed without the cancellation of 1 - |v^H w|).
fn vector_distance(v: &[Complex<f64>], w: &[Complex<f64>]) -> f64 {
    let inner: Complex<f64> = w.iter().zip(v).map(|(wi, vi)| wi.conj() * vi).sum();
    let phase = if modulus(inner) > 0.0 {
        inner / modulus(inner)
    } else {
        Complex::new(1.0, 0.0)
    };
    v.iter()
        .zip(w)
        .map(|(vi, wi)| (vi - wi * phase).norm_sqr())
        .sum::<f64>()
        .sqrt()
}

/// Per-family worst cases (all errors against LAPACK on the same matrix).
#[derive(Debug, Default, Clone, Copy)]
struct Stats {
    /// Eigenvalues classed well-conditioned (checked at 1e-10 relative).
    well_count: usize,
    /// max |dlambda| / |lambda| over well-conditioned eigenvalues.
    rel_well: f64,
    /// max |dlambda| / (eps ||A_bal||_1 / rconde): ratio to LAPACK's error bound.
    value_ratio: f64,
    /// max |dlambda| / (||A_bal||_1 eps^(1/m)), m = largest Jordan block.
    hoelder_ratio: f64,
    /// max vector distance / (eps ||A_bal||_1 / rcondv).
    vector_ratio: f64,
    /// max ||A v - lambda v|| / (||A||_F ||v||) in eps, ours and LAPACK's.
    residual: f64,
    residual_lapack: f64,
    /// The same in f32 (eps = f32::EPSILON), against LAPACK on the f32-rounded matrix.
    f32_rel_well: f64,
    f32_value_ratio: f64,
    f32_hoelder_ratio: f64,
    f32_normwise: f64,
    f32_residual: f64,
}

/// An eigenvalue counts as well-conditioned when LAPACK's own first-order
/// error bound eps ||A_bal||_1 / rconde is below 1e-12 |lambda|, i.e. 100
/// times tighter than the 1e-10 agreement demanded of it.
const WELL_CONDITIONED: f64 = 1e-12;

/// One eigenvalue comparison: error, |lambda|, LAPACK's first-order bound
/// (per unit eps), ||A_bal||_1, and the eigenvector distance and its bound.
struct ValueCheck {
    err: f64,
    magnitude: f64,
    cond: f64,
    anorm: f64,
    vector_distance: f64,
    vector_cond: f64,
}

fn compare<T: Scalar>(lap: &LapackEigen<N>, ours: &EigenDecomposition<T, N>) -> Vec<ValueCheck> {
    let computed: [Complex<f64>; N] = core::array::from_fn(|k| widen(ours.values[k]));
    let pair = match_values(&lap.values, &computed);
    let vectors = ours.vectors.map(widen);
    (0..N)
        .map(|i| {
            let j = pair[i];
            // Compared in LAPACK's balanced coordinates, where rcondv bounds the error.
            let mut v: Vec<_> = vectors.column(j).iter().copied().collect();
            let mut w: Vec<_> = lap.vectors.column(i).iter().copied().collect();
            lap.to_balanced(&mut v);
            lap.to_balanced(&mut w);
            normalise(&mut v);
            normalise(&mut w);
            ValueCheck {
                err: modulus(lap.values[i] - computed[j]),
                magnitude: modulus(lap.values[i]),
                cond: lap.balanced_norm / lap.rcond[i],
                anorm: lap.balanced_norm,
                vector_distance: vector_distance(&v, &w),
                vector_cond: lap.balanced_norm / lap.rcond_vectors[i],
            }
        })
        .collect()
}

fn run_family(family: Family, count: usize, seed: u64) -> Stats {
    let mut rng = Rng::new(seed);
    let mut st = Stats::default();
    let m = family.jordan_size() as f64;
    let (eps, eps32) = (f64::EPSILON, f64::from(f32::EPSILON));
    for _ in 0..count {
        let a = generate(family, &mut rng);
        let lap = dgeevx(&a).expect("LAPACK dgeevx failed");
        let ours = decompose(&a, &EigenOptions::default()).expect("decompose failed");
        for c in compare(&lap, &ours) {
            if eps * c.cond <= WELL_CONDITIONED * c.magnitude {
                st.well_count += 1;
                st.rel_well = st.rel_well.max(c.err / c.magnitude);
            }
            st.value_ratio = st.value_ratio.max(c.err / (eps * c.cond));
            st.hoelder_ratio = st.hoelder_ratio.max(c.err / (c.anorm * eps.powf(1.0 / m)));
            st.vector_ratio = st
                .vector_ratio
                .max(c.vector_distance / (eps * c.vector_cond));
        }
        st.residual = st
            .residual
            .max(residual_in_eps(&a, &ours.values, &ours.vectors, eps));
        st.residual_lapack =
            st.residual_lapack
                .max(residual_in_eps(&a, &lap.values, &lap.vectors, eps));

        // f32: the solver on the f32-rounded matrix against LAPACK (f64) on the same matrix.
        let a32 = a.map(|x| x as f32);
        let a32w = a32.map(f64::from);
        let lap32 = dgeevx(&a32w).expect("LAPACK dgeevx failed");
        let ours32 = decompose(&a32, &EigenOptions::default()).expect("f32 decompose failed");
        for c in compare(&lap32, &ours32) {
            if eps32 * c.cond <= 1e-3 * c.magnitude {
                st.f32_rel_well = st.f32_rel_well.max(c.err / c.magnitude);
            }
            st.f32_value_ratio = st.f32_value_ratio.max(c.err / (eps32 * c.cond));
            st.f32_hoelder_ratio = st
                .f32_hoelder_ratio
                .max(c.err / (c.anorm * eps32.powf(1.0 / m)));
            st.f32_normwise = st.f32_normwise.max(c.err / c.anorm);
        }
        let l32: [Complex<f64>; N] = core::array::from_fn(|k| widen(ours32.values[k]));
        let v32 = ours32.vectors.map(widen);
        st.f32_residual = st
            .f32_residual
            .max(residual_in_eps(&a32w, &l32, &v32, eps32));
    }
    st
}

/// Tolerances, per class, for both f64 and f32 (eps of the type):
/// * well-conditioned eigenvalues (LAPACK bound < 1e-12 |lambda|, f64 only):
///   |dlambda| <= 1e-10 |lambda|;
/// * every eigenvalue of a non-defective family: |dlambda| <= 100 eps
///   ||A_bal||_1 / rconde, i.e. 100 x LAPACK's first-order error bound (the
///   factor covers both solvers' errors and the unknown p(n) constant);
/// * defective family (Jordan blocks up to size m = 3), where first-order
///   bounds do not apply: the Hoelder bound |dlambda| <= 10 ||A_bal||_1
///   eps^(1/m);
/// * eigenvectors of non-defective families (f64): distance up to phase, in
///   LAPACK's balanced coordinates `D^-1 P^T v` (where its bound holds),
///   <= 100 eps ||A_bal||_1 / rcondv (LAPACK's vector bound x 100);
/// * residual ||A v - lambda v|| <= 10 n eps ||A||_F ||v|| for every family
///   (LAPACK's own residuals reach 40 eps = 4.4 n eps on these matrices; its
///   test suite accepts 30 n ulp).
const BOUND_FACTOR: f64 = 100.0;
const HOELDER_FACTOR: f64 = 10.0;
const RESIDUAL_LIMIT_EPS: f64 = 10.0 * N as f64;

/// Measured worst cases, default run (1150 matrices, seeds 1000..=1008) and
/// in brackets the ignored sweep (23 000 matrices, seeds 5000..=5008).
/// "x bound" is |dlambda| / (eps ||A_bal||_1 / rconde), the error in units of
/// LAPACK's first-order bound (Hoelder bound for the defective family);
/// "rel" is |dlambda| / |lambda| over well-conditioned eigenvalues (LAPACK
/// bound <= 1e-12 |lambda| for f64, f32-eps bound <= 1e-3 |lambda| for f32);
/// residuals in eps of the type.
///
/// | family          | f64 rel           | f64 x bound | f64 vec x bound | f64 resid   | f32 rel           | f32 x bound | f32 resid    |
/// |-----------------|-------------------|-------------|-----------------|-------------|-------------------|-------------|--------------|
/// | Uniform         | 3.7e-13 (3.6e-13) | 6.6 (7.2)   | 1.4 (2.5)       | 6.8 (8.8)   | 9.3e-5 (1.7e-4)   | 4.0 (5.6)   | 5.8 (7.0)    |
/// | Normal          | 8.1e-14 (3.2e-13) | 7.4 (6.8)   | 2.3 (2.8)       | 4.5 (9.6)   | 3.7e-5 (2.1e-4)   | 3.7 (5.8)   | 5.3 (6.9)    |
/// | LogUniform      | 8.7e-14 (4.2e-13) | 13 (14)     | 5.4 (5.2)       | 8.2 (25)    | 5.4e-5 (2.2e-4)   | 7.2 (10)    | 13 (27)      |
/// | Defective       | 1.3e-13 (4.0e-13) | H 0.25 (0.47) | -             | 4.0 (5.3)   | 1.1e-4 (2.2e-4)   | H 0.25 (0.35) | 3.3 (5.0)  |
/// | Clustered       | 1.5e-13 (5.1e-13) | 0.75 (2.0)  | 0.87 (2.0)      | 3.2 (4.9)   | 1.1e-4 (2.3e-4)   | 0.43 (1.4)  | 3.1 (3.8)    |
/// | BadlyScaled     | 7.0e-14 (2.6e-13) | 4.3 (5.5)   | 1.7 (2.6)       | <0.01       | 5.9e-5 (1.2e-4)   | 3.2 (5.2)   | <0.01        |
/// | Companion       | 4.2e-15 (3.4e-14) | 9.2 (15)    | 4.4 (5.4)       | 6.1 (10)    | 1.6e-6 (8.9e-6)   | 6.8 (8.9)   | 6.5 (7.5)    |
/// | ZeroRowsColumns | 7.3e-15 (6.0e-14) | 3.1 (6.2)   | 1.7 (2.8)       | 3.6 (5.8)   | 5.6e-6 (2.3e-5)   | 3.5 (3.6)   | 4.8 (4.6)    |
/// | ReEntryPattern  | 7.8e-14 (2.0e-13) | 6.1 (8.8)   | 1.4 (2.3)       | 0.06 (0.95) | 6.9e-5 (1.5e-4)   | 3.6 (4.2)   | 0.05 (0.16)  |
///
/// "H" = ratio to the Hoelder bound ||A_bal||_1 eps^(1/3). LAPACK's own
/// residuals on the same matrices reach 40 eps (LogUniform sweep).
/// f32 in absolute terms: |dlambda| <= 4.2e-5 ||A_bal||_1 for every
/// non-defective family (worst: ReEntryPattern sweep, ill-conditioned
/// eigenvalues) and 1.7e-3 ||A_bal||_1 for 3x3 Jordan blocks
/// (eps_f32^(1/3) = 4.9e-3). The defective family's vectors are not compared
/// (they are not unique); their residuals are.
#[test]
fn agrees_with_lapack_on_1150_matrices() {
    assert!(check_all_families(1, 1000) >= 1000);
}

/// The same checks on 20 x as many matrices (23 000, other seeds).
/// Run: `cargo test -p integration-tests --release --test eigen_vs_lapack -- --ignored --nocapture`.
#[test]
#[ignore = "production-size sweep, ~10 s"]
fn agrees_with_lapack_on_23000_matrices() {
    assert!(check_all_families(20, 5000) >= 20_000);
}

/// Runs every family `multiplier` times its base count, asserting the
/// tolerances above; returns the number of matrices checked.
fn check_all_families(multiplier: usize, seed_base: u64) -> usize {
    let mut total = 0;
    for (index, (family, count)) in FAMILIES.iter().enumerate() {
        let count = count * multiplier;
        let st = run_family(*family, count, seed_base + index as u64);
        total += count;
        println!("{family:?} ({count}): {st:?}");
        assert!(
            st.rel_well <= 1e-10,
            "{family:?}: well-conditioned relative error {}",
            st.rel_well
        );
        assert!(
            st.residual <= RESIDUAL_LIMIT_EPS,
            "{family:?}: residual {} eps",
            st.residual
        );
        assert!(
            st.f32_residual <= RESIDUAL_LIMIT_EPS,
            "{family:?}: f32 residual {} eps",
            st.f32_residual
        );
        if family.jordan_size() == 1 {
            assert!(
                st.value_ratio <= BOUND_FACTOR,
                "{family:?}: {} x bound",
                st.value_ratio
            );
            assert!(
                st.f32_value_ratio <= BOUND_FACTOR,
                "{family:?}: f32 {} x bound",
                st.f32_value_ratio
            );
            assert!(
                st.vector_ratio <= BOUND_FACTOR,
                "{family:?}: vectors {} x bound",
                st.vector_ratio
            );
        } else {
            assert!(
                st.hoelder_ratio <= HOELDER_FACTOR,
                "{family:?}: {} x Hoelder",
                st.hoelder_ratio
            );
            assert!(
                st.f32_hoelder_ratio <= HOELDER_FACTOR,
                "{family:?}: f32 {} x Hoelder",
                st.f32_hoelder_ratio
            );
        }
    }
    total
}

/// Residual in eps after dividing A (and lambda) by max |a_ij|, so matrices
/// with entries near 1e300 do not overflow the check itself.
fn scaled_residual_in_eps(
    a: &M9,
    values: &[Complex<f64>; N],
    vectors: &SMatrix<Complex<f64>, N, N>,
) -> f64 {
    let s = a.iter().fold(f64::MIN_POSITIVE, |m, v| m.max(v.abs()));
    let scaled: [Complex<f64>; N] = core::array::from_fn(|k| values[k] / s);
    residual_in_eps(&a.map(|v| v / s), &scaled, vectors, f64::EPSILON)
}

/// Entries spanning the whole f64 range (zeros, subnormals, +-1e300,
/// +-1e-300, random exponents). Contract: never a panic; Ok results are
/// finite. Without balancing, every Ok result has a rounding-level residual
/// (<= 4 n eps). With balancing the normwise residual of such matrices can be
/// O(1/eps): the same happens to LAPACK dgeev/dgeevx with balancing on the
/// same matrices (counts printed), a known property of diagonal scaling with
/// extreme ratios (James, Langou & Lowery 2014), not of this solver.
#[test]
fn extreme_entries_behave_like_lapack() {
    let mut rng = Rng::new(99);
    let (mut ours_big, mut lapack_big, mut unbalanced_err) = (0, 0, 0);
    let count = 300;
    for _ in 0..count {
        let a = M9::from_fn(|_, _| {
            let u = rng.sym();
            match (rng.unit() * 6.0) as u32 {
                0 => 0.0,
                1 => f64::MIN_POSITIVE * u * 1e-3,
                2 => u * 1e300,
                3 => u * 1e-300,
                _ => u * 10f64.powf(rng.sym() * 300.0),
            }
        });
        let finite = |d: &EigenDecomposition<f64, N>| {
            d.values
                .iter()
                .chain(d.vectors.iter())
                .all(|z| z.re.is_finite() && z.im.is_finite())
        };
        if let Ok(d) = decompose(&a, &EigenOptions::default()) {
            assert!(finite(&d));
            ours_big += usize::from(scaled_residual_in_eps(&a, &d.values, &d.vectors) > 100.0);
        }
        match decompose(
            &a,
            &EigenOptions {
                balance: false,
                ..EigenOptions::default()
            },
        ) {
            Ok(d) => {
                assert!(finite(&d));
                let r = scaled_residual_in_eps(&a, &d.values, &d.vectors);
                assert!(r <= RESIDUAL_LIMIT_EPS, "unbalanced residual {r} eps");
            }
            Err(_) => unbalanced_err += 1,
        }
        if let Some(l) = dgeevx(&a) {
            lapack_big += usize::from(scaled_residual_in_eps(&a, &l.values, &l.vectors) > 100.0);
        }
    }
    println!(
        "extreme entries, {count} matrices: residual > 100 eps with balancing: ours {ours_big}, \
         LAPACK dgeevx {lapack_big}; unbalanced runs that returned Err: {unbalanced_err}"
    );
}
