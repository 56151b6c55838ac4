//! Bounded real non-symmetric eigen-decomposition for small fixed-size
//! matrices (the 9-state re-entry model), without heap or panics.
//!
//! # Algorithm
//! The `dgeev` pipeline of LAPACK, re-implemented for `SMatrix<T, N, N>`:
//! 1. input check (NaN/inf -> [`EigenError::NonFiniteInput`]) and exact
//!    power-of-two scaling of A into `[sqrt(safmin)/eps, eps/sqrt(safmin)]`
//!    when its largest entry lies outside (as `dgeev`), undone on the values;
//! 2. optional balancing (`dgebal` 'B'): permutation isolating eigenvalues of
//!    rows/columns that are zero off the diagonal, then Parlett-Reinsch
//!    scaling with powers of two on the remaining window;
//! 3. Householder reduction to Hessenberg form, Q accumulated;
//! 4. Francis implicit double-shift QR (`dlahqr`): Ahues-Tisseur deflation,
//!    exceptional shifts after 10 and 20 stalled sweeps, at most
//!    `N * max_iterations_per_eigenvalue` sweeps in total, 2x2 blocks
//!    standardised (`dlanv2`) to real Schur form `A = Q T Q^T`;
//! 5. right eigenvectors of T by back-substitution (`dtrevc`: tiny pivots
//!    perturbed to `eps |lambda|`, overflow-safe rescaling), back-transformed
//!    by Q and the balancing diagonal, normalised to unit 2-norm with the
//!    largest component real.
//!
//! Every loop is bounded; non-convergence is an `Err`, as is any non-finite
//! result ([`EigenError::NonFiniteResult`], not observed in testing).
//!
//! # Accuracy (measured against LAPACK `dgeevx`, see `tests/tests/eigen_vs_lapack.rs`)
//! On 1150 (and, ignored test, 23 000) seeded 9x9 matrices in nine families
//! (random, log-uniform, defective, clustered, badly scaled, companion, zero
//! rows/columns, re-entry sparsity pattern):
//! * f64: well-conditioned eigenvalues agree with LAPACK to <= 5.1e-13
//!   relative (required 1e-10); all others of non-defective families within
//!   15 x LAPACK's first-order bound `eps ||A_bal||_1 / rconde`; eigenvalues
//!   of 3x3 Jordan blocks within 0.5 x `||A_bal||_1 eps^(1/3)`; eigenvectors
//!   within 5.4 x LAPACK's `rcondv` bound; residuals
//!   `||A v - lambda v|| / (||A||_F ||v||)` <= 25 eps (LAPACK: 40 eps).
//! * f32: well-conditioned eigenvalues (f32 bound <= 1e-3 |lambda|) <= 2.3e-4
//!   relative, all eigenvalues of non-defective families <= 4.2e-5
//!   `||A_bal||_1` absolute and within 10 x the f32 first-order bound, 3x3
//!   Jordan blocks <= 1.7e-3 `||A_bal||_1`; residuals <= 27 f32-eps.
//! * Matrices with entries spanning 1e-300..1e300 never panic and give finite
//!   results, but with balancing (as with LAPACK's) their normwise residual
//!   can be O(1): balancing trades normwise residuals for accuracy of the
//!   balanced problem there. `balance: false` restores rounding-level
//!   residuals on such inputs but may then exhaust the sweep budget (`Err`).

mod access;
mod balance;
mod hessenberg;
mod schur;
mod standardize;
mod vectors;

#[cfg(test)]
mod tests;

use crate::Scalar;
use access::{pow2, safe_min, ulp};
use nalgebra::{Complex, SMatrix};

/// Why a decomposition failed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum EigenError {
    /// The input held NaN or infinity.
    NonFiniteInput,
    /// QR iteration did not converge within the iteration budget.
    NoConvergence {
        /// Index of the eigenvalue that was being deflated.
        index: usize,
        /// Iterations spent in total.
        iterations: u32,
    },
    /// A computed eigenvalue or eigenvector component was not finite (only
    /// possible when eigenvalues exceed the range of the type).
    NonFiniteResult,
}

/// Iteration limits and switches.
#[derive(Debug, Clone, Copy)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct EigenOptions {
    /// QR sweep budget per eigenvalue; the `N` times larger total is shared
    /// by all eigenvalues (as EISPACK `hqr`'s 30 N).
    pub max_iterations_per_eigenvalue: u32,
    /// Apply diagonal balancing first.
    pub balance: bool,
}

impl Default for EigenOptions {
    fn default() -> Self {
        Self {
            max_iterations_per_eigenvalue: 30,
            balance: true,
        }
    }
}

/// Eigenvalues and right eigenvectors of a real N x N matrix.
#[derive(Debug, Clone)]
pub struct EigenDecomposition<T: Scalar, const N: usize> {
    /// Eigenvalues; complex pairs are adjacent, positive imaginary part first.
    pub values: [Complex<T>; N],
    /// Column k is the right eigenvector of `values[k]`, unit 2-norm, largest
    /// component real and positive.
    pub vectors: SMatrix<Complex<T>, N, N>,
    /// Total QR iterations used.
    pub iterations: u32,
}

impl<T: Scalar, const N: usize> EigenDecomposition<T, N> {
    /// All zeros: a place for [`decompose_into`] to write to.
    pub fn zeroed() -> Self {
        let zero = Complex::new(T::zero(), T::zero());
        Self {
            values: [zero; N],
            vectors: SMatrix::from_element(zero),
            iterations: 0,
        }
    }
}

/// Eigenvalues and right eigenvectors of `a`.
///
/// Eigenvalues appear in the order of the real Schur form's diagonal (no
/// sorting); a complex pair is adjacent with the positive imaginary part first
/// and its vectors are complex conjugates.
pub fn decompose<T: Scalar, const N: usize>(
    a: &SMatrix<T, N, N>,
    options: &EigenOptions,
) -> Result<EigenDecomposition<T, N>, EigenError> {
    let mut result = EigenDecomposition::zeroed();
    decompose_into(a, options, &mut result)?;
    Ok(result)
}

/// [`decompose`] writing into `out`, so that flight software keeps one
/// decomposition in place instead of moving it out of a `Result`. On `Err`
/// the contents of `out` are unspecified (finite or not, but initialised).
pub fn decompose_into<T: Scalar, const N: usize>(
    a: &SMatrix<T, N, N>,
    options: &EigenOptions,
    out: &mut EigenDecomposition<T, N>,
) -> Result<(), EigenError> {
    let mut h = *a;
    let (scale, balance) = prepare(&mut h, options)?;
    let mut q = SMatrix::<T, N, N>::identity();
    let (ilo, ihi) = (balance.ilo, balance.ihi);
    hessenberg::reduce(&mut h, Some(&mut q), ilo, ihi);
    let budget = options.max_iterations_per_eigenvalue;
    let job = schur::SchurJob {
        want_t: true,
        budget,
        ilo,
        ihi,
    };
    let (values, iterations) = schur::schur(&mut h, Some(&mut q), job)?;
    out.values = values;
    out.iterations = iterations;
    vectors::eigenvectors(&h, &q, &balance, &mut out.vectors);
    unscale(&mut out.values, scale);
    if !all_finite_complex(out.values.iter().chain(out.vectors.as_slice())) {
        return Err(EigenError::NonFiniteResult);
    }
    Ok(())
}

/// Eigenvalues of `a` only (no Schur vectors, no full T: about half the work
/// of [`decompose`]). Same order and pairing convention as [`decompose`].
pub fn eigenvalues<T: Scalar, const N: usize>(
    a: &SMatrix<T, N, N>,
    options: &EigenOptions,
) -> Result<[Complex<T>; N], EigenError> {
    let mut h = *a;
    let (scale, balance) = prepare(&mut h, options)?;
    let (ilo, ihi) = (balance.ilo, balance.ihi);
    hessenberg::reduce(&mut h, None, ilo, ihi);
    let budget = options.max_iterations_per_eigenvalue;
    let job = schur::SchurJob {
        want_t: false,
        budget,
        ilo,
        ihi,
    };
    let (mut values, _) = schur::schur(&mut h, None, job)?;
    unscale(&mut values, scale);
    if !all_finite_complex(values.iter()) {
        return Err(EigenError::NonFiniteResult);
    }
    Ok(values)
}

/// [`all_finite`](crate::scalar::all_finite) for complex values (both parts).
fn all_finite_complex<'z, T: Scalar>(values: impl Iterator<Item = &'z Complex<T>>) -> bool {
    values
        .fold(T::zero(), |sum, z| {
            sum + z.re * T::zero() + z.im * T::zero()
        })
        .is_finite_value()
}

/// Range-scales and balances `h` (a copy of A) in place: `h = D^-1 P^T
/// (scale A) P D`. Returns the power of two A was multiplied by and the
/// balancing similarity.
fn prepare<T: Scalar, const N: usize>(
    h: &mut SMatrix<T, N, N>,
    options: &EigenOptions,
) -> Result<(T, balance::Balancing<T, N>), EigenError> {
    let Some(scale) = range_scale(h) else {
        return Err(EigenError::NonFiniteInput);
    };
    if scale != T::one() {
        h.scale_mut(scale);
    }
    let balance = if options.balance {
        balance::balance(h)
    } else {
        balance::Balancing::identity()
    };
    Ok((scale, balance))
}

/// Power of two bringing max|a_ij| into `[smlnum, bignum]` with
/// `smlnum = sqrt(safmin)/eps` (`dgeev`'s range), or 1 if already inside;
/// `None` if an entry is not finite (tested in the same pass, as
/// [`all_finite`](crate::scalar::all_finite) does).
fn range_scale<T: Scalar, const N: usize>(a: &SMatrix<T, N, N>) -> Option<T> {
    let (anrm, probe) = a
        .as_slice()
        .iter()
        .fold((T::zero(), T::zero()), |(m, p), &v| {
            (m.larger(v.abs()), p + v * T::zero())
        });
    if !probe.is_finite_value() {
        return None;
    }
    let smlnum = safe_min::<T>().square_root() / ulp::<T>();
    let bignum = T::one() / smlnum;
    let target = if anrm > T::zero() && anrm < smlnum {
        smlnum
    } else if anrm > bignum {
        bignum
    } else {
        return Some(T::one());
    };
    // Exponents of anrm and target; a power of two keeps the scaling exact.
    let (_, e_a) = libm::frexp(anrm.widen());
    let (_, e_t) = libm::frexp(target.widen());
    Some(pow2::<T>(e_t - e_a))
}

fn unscale<T: Scalar, const N: usize>(values: &mut [Complex<T>; N], scale: T) {
    if scale != T::one() {
        let inv = T::one() / scale;
        values
            .iter_mut()
            .for_each(|z| *z = Complex::new(z.re * inv, z.im * inv));
    }
}
