//! Minimal FFI to the system LAPACK (Debian `liblapack-dev` / OpenBLAS), the
//! reference implementation the stab-core eigen-solver is checked against.
//! Only `dgeev` and `dgeevx` are bound; strings follow the gfortran ABI
//! (hidden `size_t` lengths appended after the regular arguments).

use core::ffi::c_char;
use nalgebra::{Complex, SMatrix};

#[link(name = "lapack")]
extern "C" {
    fn dgeev_(
        jobvl: *const c_char,
        jobvr: *const c_char,
        n: *const i32,
        a: *mut f64,
        lda: *const i32,
        wr: *mut f64,
        wi: *mut f64,
        vl: *mut f64,
        ldvl: *const i32,
        vr: *mut f64,
        ldvr: *const i32,
        work: *mut f64,
        lwork: *const i32,
        info: *mut i32,
        len_jobvl: usize,
        len_jobvr: usize,
    );
    fn dgeevx_(
        balanc: *const c_char,
        jobvl: *const c_char,
        jobvr: *const c_char,
        sense: *const c_char,
        n: *const i32,
        a: *mut f64,
        lda: *const i32,
        wr: *mut f64,
        wi: *mut f64,
        vl: *mut f64,
        ldvl: *const i32,
        vr: *mut f64,
        ldvr: *const i32,
        ilo: *mut i32,
        ihi: *mut i32,
        scale: *mut f64,
        abnrm: *mut f64,
        rconde: *mut f64,
        rcondv: *mut f64,
        work: *mut f64,
        lwork: *const i32,
        iwork: *mut i32,
        info: *mut i32,
        len_balanc: usize,
        len_jobvl: usize,
        len_jobvr: usize,
        len_sense: usize,
    );
}

/// LAPACK's answer for one matrix.
#[derive(Debug, Clone)]
pub struct LapackEigen<const N: usize> {
    pub values: [Complex<f64>; N],
    /// Right eigenvectors as `dgeev` normalises them (unit 2-norm, largest component real).
    pub vectors: SMatrix<Complex<f64>, N, N>,
    /// Reciprocal eigenvalue condition numbers (`dgeevx` RCONDE; empty for `dgeev`).
    pub rcond: [f64; N],
    /// Reciprocal eigenvector condition numbers (`dgeevx` RCONDV).
    pub rcond_vectors: [f64; N],
    /// 1-norm of the balanced matrix (`dgeevx` ABNRM).
    pub balanced_norm: f64,
    /// Balancing as `dgebal` reports it: window ilo..=ihi (0-based) and
    /// SCALE (swap partners, 1-based, outside the window; D inside).
    pub ilo: usize,
    pub ihi: usize,
    pub scale: [f64; N],
}

impl<const N: usize> LapackEigen<N> {
    /// Maps a vector v of A to LAPACK's balanced coordinates `D^-1 P^T v`
    /// (the inverse of `dgebak`), where LAPACK's condition numbers apply.
    pub fn to_balanced(&self, v: &mut [Complex<f64>]) {
        let swaps_above = (self.ihi + 1..N).rev();
        let swaps_below = 0..self.ilo;
        for i in swaps_above.chain(swaps_below) {
            let k = self.scale[i] as usize - 1;
            v.swap(i, k);
        }
        let window = self.ilo..=self.ihi;
        for (vi, d) in v[window.clone()].iter_mut().zip(&self.scale[window]) {
            *vi /= *d;
        }
    }
}

const WORK: usize = 1024;

/// `dgeev` with right vectors only: the call the benchmark times.
pub fn dgeev<const N: usize>(a: &SMatrix<f64, N, N>) -> Option<LapackEigen<N>> {
    let n = N as i32;
    let mut m = *a; // column-major, as Fortran expects
    let (mut wr, mut wi) = ([0.0; N], [0.0; N]);
    let mut vr = SMatrix::<f64, N, N>::zeros();
    let mut vl = [0.0f64; 1];
    let mut work = [0.0f64; WORK];
    let mut info = 0;
    // SAFETY: every pointer refers to a live buffer of the size LAPACK reads or
    // writes for this N (lda = ldvr = N, ldvl = 1 because JOBVL = 'N', lwork = WORK >= 4N).
    unsafe {
        dgeev_(
            c"N".as_ptr(),
            c"V".as_ptr(),
            &n,
            m.as_mut_ptr(),
            &n,
            wr.as_mut_ptr(),
            wi.as_mut_ptr(),
            vl.as_mut_ptr(),
            &1,
            vr.as_mut_ptr(),
            &n,
            work.as_mut_ptr(),
            &(WORK as i32),
            &mut info,
            1,
            1,
        );
    }
    (info == 0).then(|| LapackEigen {
        values: core::array::from_fn(|k| Complex::new(wr[k], wi[k])),
        vectors: unpack_vectors(&vr, &wi),
        rcond: [f64::NAN; N],
        rcond_vectors: [f64::NAN; N],
        balanced_norm: f64::NAN,
        ilo: 0,
        ihi: N - 1,
        scale: [1.0; N],
    })
}

/// `dgeevx` with full balancing and eigenvalue and eigenvector condition numbers.
pub fn dgeevx<const N: usize>(a: &SMatrix<f64, N, N>) -> Option<LapackEigen<N>> {
    let n = N as i32;
    let mut m = *a;
    let (mut wr, mut wi) = ([0.0; N], [0.0; N]);
    let mut vr = SMatrix::<f64, N, N>::zeros();
    let mut vl = SMatrix::<f64, N, N>::zeros();
    let (mut ilo, mut ihi) = (0, 0);
    let mut scale = [0.0; N];
    let mut abnrm = 0.0;
    let (mut rconde, mut rcondv) = ([0.0; N], [0.0; N]);
    let mut work = [0.0f64; WORK];
    let mut iwork = [0i32; 64];
    let mut info = 0;
    // SAFETY: buffers sized for this N (lda = ldvl = ldvr = N); SENSE = 'B'
    // needs lwork >= N (N + 6), WORK = 1024 covers N <= 28; iwork (2N - 2) covers N <= 33.
    unsafe {
        dgeevx_(
            c"B".as_ptr(),
            c"V".as_ptr(),
            c"V".as_ptr(),
            c"B".as_ptr(),
            &n,
            m.as_mut_ptr(),
            &n,
            wr.as_mut_ptr(),
            wi.as_mut_ptr(),
            vl.as_mut_ptr(),
            &n,
            vr.as_mut_ptr(),
            &n,
            &mut ilo,
            &mut ihi,
            scale.as_mut_ptr(),
            &mut abnrm,
            rconde.as_mut_ptr(),
            rcondv.as_mut_ptr(),
            work.as_mut_ptr(),
            &(WORK as i32),
            iwork.as_mut_ptr(),
            &mut info,
            1,
            1,
            1,
            1,
        );
    }
    (info == 0).then(|| LapackEigen {
        values: core::array::from_fn(|k| Complex::new(wr[k], wi[k])),
        vectors: unpack_vectors(&vr, &wi),
        rcond: rconde,
        rcond_vectors: rcondv,
        balanced_norm: abnrm,
        ilo: ilo as usize - 1,
        ihi: ihi as usize - 1,
        scale,
    })
}

/// LAPACK stores a complex pair's vector as (re, im) in columns k, k+1.
fn unpack_vectors<const N: usize>(
    vr: &SMatrix<f64, N, N>,
    wi: &[f64; N],
) -> SMatrix<Complex<f64>, N, N> {
    let mut out = SMatrix::<Complex<f64>, N, N>::zeros();
    let mut k = 0;
    while k < N {
        if wi[k] != 0.0 && k + 1 < N {
            for r in 0..N {
                out[(r, k)] = Complex::new(vr[(r, k)], vr[(r, k + 1)]);
                out[(r, k + 1)] = Complex::new(vr[(r, k)], -vr[(r, k + 1)]);
            }
            k += 2;
        } else {
            for r in 0..N {
                out[(r, k)] = Complex::new(vr[(r, k)], 0.0);
            }
            k += 1;
        }
    }
    out
}
