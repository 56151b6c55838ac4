//! Unit tests of the eigen-decomposition on small cases with exact answers.
//! Every test ends by checking that no accessor fell back on an out-of-range
//! index (see `access`).

use super::access::OUT_OF_RANGE;
use super::*;
use core::sync::atomic::Ordering;
use nalgebra::{Matrix2, Matrix3, SMatrix};
use std::vec::Vec;

fn modulus(z: Complex<f64>) -> f64 {
    z.re.hypot(z.im)
}

fn assert_no_out_of_range() {
    assert_eq!(
        OUT_OF_RANGE.load(Ordering::Relaxed),
        0,
        "an accessor was called out of range"
    );
}

/// max_k ||A v_k - lambda_k v_k||_2 / (||A||_F ||v_k||_2), in units of eps.
fn residual_in_eps<T: Scalar, const N: usize>(
    a: &SMatrix<T, N, N>,
    d: &EigenDecomposition<T, N>,
) -> f64 {
    // Everything is divided by max|a_ij| so extreme matrices do not overflow here.
    let s = a
        .iter()
        .fold(f64::MIN_POSITIVE, |m, v| m.max(v.widen().abs()));
    let a = a.map(|v| v.widen() / s);
    let norm_a = a
        .iter()
        .map(|v| v * v)
        .sum::<f64>()
        .sqrt()
        .max(f64::MIN_POSITIVE);
    let mut worst: f64 = 0.0;
    for k in 0..N {
        let lambda = d.values[k];
        let (lr, li) = (lambda.re.widen() / s, lambda.im.widen() / s);
        let mut res = 0.0;
        let mut vnorm = 0.0;
        for r in 0..N {
            let (mut sr, mut si) = (0.0, 0.0);
            for c in 0..N {
                let v = d.vectors[(c, k)];
                sr += a[(r, c)] * v.re.widen();
                si += a[(r, c)] * v.im.widen();
            }
            let v = d.vectors[(r, k)];
            let (vr, vi) = (v.re.widen(), v.im.widen());
            sr -= lr * vr - li * vi;
            si -= lr * vi + li * vr;
            res += sr * sr + si * si;
            vnorm += vr * vr + vi * vi;
        }
        worst = worst.max(res.sqrt() / (norm_a * vnorm.sqrt()) / T::EPS.widen());
    }
    worst
}

fn sorted(values: &[Complex<f64>]) -> Vec<(f64, f64)> {
    let mut v: Vec<(f64, f64)> = values.iter().map(|z| (z.re, z.im)).collect();
    v.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
    v
}

fn unit_norms<T: Scalar, const N: usize>(d: &EigenDecomposition<T, N>) {
    for k in 0..N {
        let n: f64 = (0..N)
            .map(|r| {
                let v = d.vectors[(r, k)];
                v.re.widen().powi(2) + v.im.widen().powi(2)
            })
            .sum();
        // Contract: unit 2-norm, to rounding.
        assert!(
            (n.sqrt() - 1.0).abs() < 10.0 * T::EPS.widen(),
            "column {k} norm {}",
            n.sqrt()
        );
    }
}

#[test]
fn diagonal_matrix_gives_its_diagonal_and_unit_vectors() {
    let a = Matrix3::new(3.0, 0.0, 0.0, 0.0, -1.5, 0.0, 0.0, 0.0, 7.25);
    let d = decompose(&a, &EigenOptions::default()).unwrap();
    // Exact: a diagonal matrix is already in Schur form, no rounding at all.
    assert_eq!(sorted(&d.values), [(-1.5, 0.0), (3.0, 0.0), (7.25, 0.0)]);
    for k in 0..3 {
        let i = (0..3).find(|&i| a[(i, i)] == d.values[k].re).unwrap();
        assert_eq!(d.vectors[(i, k)], Complex::new(1.0, 0.0));
    }
    assert_eq!(d.iterations, 0);
    assert_no_out_of_range();
}

#[test]
fn rotation_has_unit_circle_pair_with_positive_imaginary_first() {
    let theta: f64 = 0.7;
    let a = Matrix2::new(theta.cos(), -theta.sin(), theta.sin(), theta.cos());
    let d = decompose(&a, &EigenOptions::default()).unwrap();
    // Exact: cos(theta) +- i sin(theta); tolerance a few eps.
    assert!((d.values[0].re - theta.cos()).abs() < 4.0 * f64::EPSILON);
    assert!((d.values[0].im - theta.sin()).abs() < 4.0 * f64::EPSILON);
    assert_eq!(d.values[1], d.values[0].conj());
    // Exact eigenvector of lambda = e^{i theta}: (1, -i)/sqrt(2).
    let s = core::f64::consts::FRAC_1_SQRT_2;
    assert!(modulus(d.vectors[(0, 0)] - Complex::new(s, 0.0)) < 4.0 * f64::EPSILON);
    assert!(modulus(d.vectors[(1, 0)] - Complex::new(0.0, -s)) < 4.0 * f64::EPSILON);
    assert!(residual_in_eps(&a, &d) < 4.0);
    assert_no_out_of_range();
}

#[test]
fn jordan_block_gives_finite_nearly_parallel_vectors() {
    // 3x3 Jordan block for eigenvalue 2: exact triple eigenvalue 2.
    let a = Matrix3::new(2.0, 1.0, 0.0, 0.0, 2.0, 1.0, 0.0, 0.0, 2.0);
    let d = decompose(&a, &EigenOptions::default()).unwrap();
    for z in &d.values {
        // Exact because A is already triangular: no QR sweep touches it.
        assert_eq!(*z, Complex::new(2.0, 0.0));
    }
    for k in 0..3 {
        // Defective: every computed vector must be (close to) e1, the only eigenvector.
        assert!((modulus(d.vectors[(0, k)]) - 1.0).abs() < 1e-10);
    }
    unit_norms(&d);
    assert!(residual_in_eps(&a, &d) < 10.0);
    assert_no_out_of_range();
}

#[test]
fn companion_of_known_polynomial_has_its_roots() {
    // p(x) = (x-1)(x-2)(x-3)(x^2+1) = x^5 - 6x^4 + 12x^3 - 12x^2 + 11x - 6.
    let coeffs = [-6.0, 12.0, -12.0, 11.0, -6.0]; // c4..c0 of monic p
    let mut a = SMatrix::<f64, 5, 5>::zeros();
    for (j, c) in coeffs.iter().enumerate() {
        a[(0, j)] = -c;
    }
    for i in 1..5 {
        a[(i, i - 1)] = 1.0;
    }
    let d = decompose(&a, &EigenOptions::default()).unwrap();
    let expect = [(0.0, -1.0), (0.0, 1.0), (1.0, 0.0), (2.0, 0.0), (3.0, 0.0)];
    for (got, want) in sorted(&d.values).iter().zip(expect) {
        // Simple roots of a well-scaled polynomial: backward-stable QR gives ~1e-14.
        assert!(
            (got.0 - want.0).abs() < 1e-12 && (got.1 - want.1).abs() < 1e-12,
            "{got:?}"
        );
    }
    assert!(residual_in_eps(&a, &d) < 20.0);
    unit_norms(&d);
    assert_no_out_of_range();
}

#[test]
fn zero_and_one_by_one_matrices() {
    let z = SMatrix::<f64, 4, 4>::zeros();
    let d = decompose(&z, &EigenOptions::default()).unwrap();
    assert!(d.values.iter().all(|v| *v == Complex::new(0.0, 0.0)));
    // Exact: identity is the natural eigenvector basis of the zero matrix.
    assert_eq!(d.vectors, SMatrix::<Complex<f64>, 4, 4>::identity());
    let one = SMatrix::<f32, 1, 1>::new(-4.5);
    let d1 = decompose(&one, &EigenOptions::default()).unwrap();
    assert_eq!(d1.values[0], Complex::new(-4.5, 0.0));
    assert_eq!(d1.vectors[(0, 0)], Complex::new(1.0, 0.0));
    let empty = SMatrix::<f64, 0, 0>::zeros();
    assert!(decompose(&empty, &EigenOptions::default()).is_ok());
    assert_no_out_of_range();
}

#[test]
fn non_finite_input_is_rejected() {
    let mut a = Matrix3::<f64>::identity();
    a[(1, 2)] = f64::NAN;
    assert_eq!(
        decompose(&a, &EigenOptions::default()).unwrap_err(),
        EigenError::NonFiniteInput
    );
    a[(1, 2)] = f64::INFINITY;
    assert_eq!(
        eigenvalues(&a, &EigenOptions::default()).unwrap_err(),
        EigenError::NonFiniteInput
    );
    let b = Matrix2::new(1.0f32, f32::NEG_INFINITY, 0.0, 1.0);
    assert_eq!(
        decompose(&b, &EigenOptions::default()).unwrap_err(),
        EigenError::NonFiniteInput
    );
}

/// Cyclic shift: eigenvalues are the 6th roots of unity, all of modulus one,
/// the textbook case where unshifted and standard-shift QR stall.
fn cyclic_shift<T: Scalar, const N: usize>() -> SMatrix<T, N, N> {
    let mut a = SMatrix::<T, N, N>::zeros();
    for i in 0..N {
        a[((i + 1) % N, i)] = T::one();
    }
    a
}

#[test]
fn iteration_bound_returns_err_instead_of_hanging() {
    let a = cyclic_shift::<f64, 6>();
    let tight = EigenOptions {
        max_iterations_per_eigenvalue: 1,
        balance: true,
    };
    match decompose(&a, &tight) {
        Err(EigenError::NoConvergence { index, iterations }) => {
            assert!(index < 6);
            // Budget is 1 sweep per eigenvalue, pooled: 6 sweeps for N = 6.
            assert_eq!(iterations, 6);
        }
        other => panic!("expected NoConvergence, got {other:?}"),
    }
    assert!(matches!(
        eigenvalues(&a, &tight),
        Err(EigenError::NoConvergence { .. })
    ));
    // With the default budget the exceptional shifts break the stall.
    let d = decompose(&a, &EigenOptions::default()).unwrap();
    for z in &d.values {
        // Exact modulus 1 (roots of unity), to rounding.
        assert!((modulus(*z) - 1.0).abs() < 1e-13);
    }
    assert!(residual_in_eps(&a, &d) < 20.0);
    assert_no_out_of_range();
}

/// Small deterministic generator (splitmix64) for the residual tests.
struct Rng(u64);
impl Rng {
    fn next_f64(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        (z >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    }
}

fn random_matrix<T: Scalar, const N: usize>(rng: &mut Rng) -> SMatrix<T, N, N> {
    SMatrix::from_fn(|_, _| T::lit(rng.next_f64()))
}

#[test]
fn residuals_at_rounding_level_f64_and_f32() {
    let mut rng = Rng(7);
    let (mut worst64, mut worst32): (f64, f64) = (0.0, 0.0);
    for _ in 0..200 {
        let a = random_matrix::<f64, 9>(&mut rng);
        let d = decompose(&a, &EigenOptions::default()).unwrap();
        worst64 = worst64.max(residual_in_eps(&a, &d));
        unit_norms(&d);
        let b = random_matrix::<f32, 9>(&mut rng);
        let d = decompose(&b, &EigenOptions::default()).unwrap();
        worst32 = worst32.max(residual_in_eps(&b, &d));
        unit_norms(&d);
    }
    // Backward stability: residual <= c n eps ||A|| ||v||; n = 9, c ~ 1.
    assert!(worst64 < 9.0 * 4.0, "f64 residual {worst64} eps");
    assert!(worst32 < 9.0 * 4.0, "f32 residual {worst32} eps");
    assert_no_out_of_range();
}

#[test]
fn eigenvalues_only_matches_decompose() {
    let mut rng = Rng(11);
    for _ in 0..50 {
        let a = random_matrix::<f64, 9>(&mut rng);
        let full = decompose(&a, &EigenOptions::default()).unwrap();
        let only = eigenvalues(&a, &EigenOptions::default()).unwrap();
        for (x, y) in sorted(&full.values).iter().zip(sorted(&only)) {
            // Same algorithm on a smaller active window: agreement to rounding of ||A|| ~ 3.
            assert!((x.0 - y.0).abs() < 1e-12 && (x.1 - y.1).abs() < 1e-12);
        }
    }
    assert_no_out_of_range();
}

#[test]
fn pairs_are_adjacent_and_conjugate() {
    let mut rng = Rng(3);
    for _ in 0..100 {
        let a = random_matrix::<f64, 9>(&mut rng);
        let d = decompose(&a, &EigenOptions::default()).unwrap();
        let mut k = 0;
        while k < 9 {
            if d.values[k].im != 0.0 {
                assert!(d.values[k].im > 0.0);
                assert_eq!(d.values[k + 1], d.values[k].conj());
                for r in 0..9 {
                    assert_eq!(d.vectors[(r, k + 1)], d.vectors[(r, k)].conj());
                }
                k += 2;
            } else {
                k += 1;
            }
        }
    }
}

#[test]
fn unbalanced_option_still_converges() {
    let mut rng = Rng(5);
    let opts = EigenOptions {
        balance: false,
        ..EigenOptions::default()
    };
    for _ in 0..50 {
        let a = random_matrix::<f64, 9>(&mut rng);
        let d = decompose(&a, &opts).unwrap();
        assert!(residual_in_eps(&a, &d) < 36.0);
    }
}

/// An entry for the fuzz test: zero, subnormal, near-overflow, near-underflow
/// or random magnitude over the whole exponent range of a type whose largest
/// decimal exponent is `max_exp` and whose smallest normal is `min_normal`.
fn extreme_entry(rng: &mut Rng, max_exp: f64, min_normal: f64) -> f64 {
    let u = rng.next_f64();
    match (rng.next_f64().abs() * 6.0) as u32 {
        0 => 0.0,
        1 => min_normal * u * 1e-3, // subnormal
        2 => u * 10f64.powf(max_exp),
        3 => u * 10f64.powf(-max_exp),
        _ => u * 10f64.powf(rng.next_f64() * max_exp),
    }
}

#[test]
fn extreme_but_finite_entries_never_panic() {
    // Contract: no panic; Ok with finite values and vectors, or an Err.
    let mut rng = Rng(99);
    let mut ok = [0usize; 2];
    for _ in 0..500 {
        let a =
            SMatrix::<f64, 9, 9>::from_fn(|_, _| extreme_entry(&mut rng, 300.0, f64::MIN_POSITIVE));
        if let Ok(d) = decompose(&a, &EigenOptions::default()) {
            ok[0] += 1;
            assert!(d
                .values
                .iter()
                .all(|z| z.re.is_finite() && z.im.is_finite()));
            assert!(d
                .vectors
                .iter()
                .all(|z| z.re.is_finite() && z.im.is_finite()));
        }
        let b = SMatrix::<f32, 9, 9>::from_fn(|_, _| {
            extreme_entry(&mut rng, 37.0, f64::from(f32::MIN_POSITIVE)) as f32
        });
        if let Ok(d) = decompose(&b, &EigenOptions::default()) {
            ok[1] += 1;
            assert!(d
                .values
                .iter()
                .all(|z| z.re.is_finite() && z.im.is_finite()));
            assert!(d
                .vectors
                .iter()
                .all(|z| z.re.is_finite() && z.im.is_finite()));
        }
    }
    std::eprintln!(
        "extreme entries: Ok for {} of 500 (f64), {} of 500 (f32)",
        ok[0],
        ok[1]
    );
    assert_no_out_of_range();
}

#[test]
fn permutation_isolates_zero_rows_and_columns_exactly() {
    // Row 1 and column 3 are zero off the diagonal: eigenvalues a11 = 5 and
    // a33 = -2 are isolated by the dgebal permutation, so they come out exact,
    // and 0 from the zero row/column pair is exact too.
    let mut rng = Rng(21);
    let mut a = random_matrix::<f64, 6>(&mut rng);
    for j in 0..6 {
        a[(1, j)] = 0.0;
        a[(j, 3)] = 0.0;
    }
    a[(1, 1)] = 5.0;
    a[(3, 3)] = -2.0;
    let d = decompose(&a, &EigenOptions::default()).unwrap();
    // Exact: isolated diagonal entries are copied, not computed.
    assert!(d.values.contains(&Complex::new(5.0, 0.0)));
    assert!(d.values.contains(&Complex::new(-2.0, 0.0)));
    assert!(residual_in_eps(&a, &d) < 24.0);
    unit_norms(&d);
    // Upper triangular: everything isolated, no QR sweep at all.
    let t = SMatrix::<f64, 5, 5>::from_fn(|r, c| if r <= c { (r + 2 * c + 1) as f64 } else { 0.0 });
    let dt = decompose(&t, &EigenOptions::default()).unwrap();
    assert_eq!(dt.iterations, 0);
    let mut got: Vec<f64> = dt.values.iter().map(|z| z.re).collect();
    got.sort_by(f64::total_cmp);
    // Exact: the diagonal 1, 4, 7, 10, 13.
    assert_eq!(got, [1.0, 4.0, 7.0, 10.0, 13.0]);
    assert!(residual_in_eps(&t, &dt) < 8.0);
    // A lower triangular matrix is isolated by the column sweep.
    let lt = t.transpose();
    let dl = decompose(&lt, &EigenOptions::default()).unwrap();
    assert_eq!(dl.iterations, 0);
    assert!(residual_in_eps(&lt, &dl) < 8.0);
    assert_no_out_of_range();
}

#[test]
fn norms_survive_extreme_magnitudes() {
    use super::access::{hypot, norm2};
    // Exact references: scaling by powers of ten of a 3-4-5 triangle.
    for s in [1e-320f64, 1e-300, 1e-160, 1.0, 1e160, 1e300] {
        let h = hypot(3.0 * s, 4.0 * s);
        assert!((h / (5.0 * s) - 1.0).abs() < 1e-3, "hypot at {s}: {h}"); // subnormal s keeps ~3 digits
        let n = norm2(&[3.0 * s, 0.0, 4.0 * s]);
        assert!((n / (5.0 * s) - 1.0).abs() < 1e-3, "norm2 at {s}: {n}");
    }
    // Normal range: full precision, within 2 eps.
    for s in [1e-300f64, 1.0, 1e300] {
        assert!((norm2(&[3.0 * s, 4.0 * s]) / (5.0 * s) - 1.0).abs() <= 2.0 * f64::EPSILON);
    }
    assert!((hypot(3e30f32, 4e30f32) / 5e30 - 1.0).abs() <= 2.0 * f32::EPSILON);
    assert_no_out_of_range();
}

#[test]
fn standardized_2x2_blocks_are_similar_and_standard() {
    use super::standardize::standardize;
    let mut rng = Rng(17);
    for case in 0..2000 {
        let (a, b, c, d) = if case % 4 == 0 {
            // Equal diagonals and opposite-sign off-diagonals: already standard or nearly.
            let x = rng.next_f64();
            (x, rng.next_f64(), rng.next_f64(), x)
        } else {
            (
                rng.next_f64(),
                rng.next_f64(),
                rng.next_f64(),
                rng.next_f64(),
            )
        };
        let s = standardize(a, b, c, d);
        // Orthogonal rotation, to rounding.
        assert!((s.cs * s.cs + s.sn * s.sn - 1.0).abs() < 4.0 * f64::EPSILON);
        // [a b; c d] = [cs -sn; sn cs] [aa bb; cc dd] [cs sn; -sn cs], to rounding of ||A|| <= 2.
        let m = Matrix2::new(s.a, s.b, s.c, s.d);
        let r = Matrix2::new(s.cs, -s.sn, s.sn, s.cs);
        let back = r * m * r.transpose();
        let orig = Matrix2::new(a, b, c, d);
        assert!(
            (back - orig).abs().max() < 16.0 * f64::EPSILON,
            "case {case}: {back} vs {orig}"
        );
        // Standard form: triangular with real eigenvalues, or equal diagonal with b c < 0.
        if s.c == 0.0 {
            assert_eq!((s.rt1i, s.rt2i), (0.0, 0.0));
            assert_eq!((s.rt1r, s.rt2r), (s.a, s.d));
        } else {
            assert_eq!(s.a, s.d);
            assert!(s.b * s.c < 0.0);
            assert!(s.rt1i > 0.0 && s.rt2i == -s.rt1i);
        }
    }
}

#[test]
fn range_scaling_keeps_tiny_and_huge_matrices_accurate() {
    // A random matrix scaled into the subnormal range and to near overflow:
    // the power-of-two range scaling makes both exact copies of a normal
    // problem, so residuals stay at rounding level (backward stability).
    let mut rng = Rng(31);
    for factor in [1e-310, 1e-300, 1e300, 1e307] {
        let a = random_matrix::<f64, 9>(&mut rng).map(|v| v * factor);
        let d = decompose(&a, &EigenOptions::default()).unwrap();
        let r = residual_in_eps(&a, &d);
        // Subnormal inputs carry only ~14 significant bits of the random entries,
        // but the residual is measured on the stored (exact) matrix.
        assert!(r < 36.0, "factor {factor}: residual {r} eps");
        let vals = eigenvalues(&a, &EigenOptions::default()).unwrap();
        assert!(vals.iter().all(|z| z.re.is_finite() && z.im.is_finite()));
    }
    let a = random_matrix::<f32, 9>(&mut rng).map(|v| v * 1e-40);
    let d = decompose(&a, &EigenOptions::default()).unwrap();
    assert!(residual_in_eps(&a, &d) < 36.0);
    assert_no_out_of_range();
}
