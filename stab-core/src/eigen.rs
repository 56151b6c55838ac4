//! Real non-symmetric eigen-decomposition (PLACEHOLDER: being implemented).

use crate::Scalar;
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
}

/// Iteration limits and switches.
#[derive(Debug, Clone, Copy)]
pub struct EigenOptions {
    /// Maximum QR sweeps per eigenvalue (LAPACK uses 30).
    pub max_iterations_per_eigenvalue: u32,
    /// Apply diagonal balancing first.
    pub balance: bool,
}

impl Default for EigenOptions {
    fn default() -> Self {
        Self { max_iterations_per_eigenvalue: 30, balance: true }
    }
}

/// Eigenvalues and right eigenvectors of a real N x N matrix.
#[derive(Debug, Clone)]
pub struct EigenDecomposition<T: Scalar, const N: usize> {
    /// Eigenvalues; complex pairs are adjacent, positive imaginary part first.
    pub values: [Complex<T>; N],
    /// Column k is the right eigenvector of `values[k]`, unit 2-norm.
    pub vectors: SMatrix<Complex<T>, N, N>,
    /// Total QR iterations used.
    pub iterations: u32,
}

/// Decomposes `a`.
pub fn decompose<T: Scalar, const N: usize>(
    a: &SMatrix<T, N, N>,
    options: &EigenOptions,
) -> Result<EigenDecomposition<T, N>, EigenError> {
    let _ = (a, options);
    Err(EigenError::NoConvergence { index: 0, iterations: 0 })
}
