//! Deterministic 9x9 test-matrix families for the eigen-solver cross-check
//! and benchmark. All generators are seeded (splitmix64), so failures replay.

use nalgebra::SMatrix;

pub const N: usize = 9;
pub type M9 = SMatrix<f64, N, N>;

/// splitmix64 (Steele, Lea & Flood 2014): tiny, deterministic, good enough here.
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Self {
        Self(seed)
    }
    fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform in [0, 1).
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
    /// Uniform in [-1, 1).
    pub fn sym(&mut self) -> f64 {
        2.0 * self.unit() - 1.0
    }
    /// Standard normal (Box-Muller).
    pub fn normal(&mut self) -> f64 {
        let u = self.unit().max(f64::MIN_POSITIVE);
        (-2.0 * u.ln()).sqrt() * (core::f64::consts::TAU * self.unit()).cos()
    }
    pub fn below(&mut self, n: usize) -> usize {
        (self.unit() * n as f64) as usize % n
    }
}

/// The matrix families, each with a documented construction.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Family {
    /// Entries uniform in [-1, 1].
    Uniform,
    /// Entries standard normal.
    Normal,
    /// Entries with log-uniform magnitude in [1e-3, 1e3] and random sign.
    LogUniform,
    /// S J S^-1 with J holding Jordan blocks (sizes 3, 2, 2 and two 1x1) and
    /// S normal random: exactly defective.
    Defective,
    /// S B S^-1: five real eigenvalues 1 + k 1e-6 and two complex pairs
    /// 0.5 +- 2i and (0.5 + 1e-7) +- 2i.
    Clustered,
    /// D A D^-1 with A normal and D = diag(10^u), u uniform in [-8, 8].
    BadlyScaled,
    /// Companion matrix of a monic polynomial with normal coefficients.
    Companion,
    /// Normal matrix with 1..3 rows and 1..3 columns set exactly to zero.
    ZeroRowsColumns,
    /// Sparsity pattern of the linearised 9-state re-entry model (state order
    /// V, gamma, R, p, q, r, alpha, beta, sigma; Annega App. A), random
    /// coefficients, scaled by typical state magnitudes.
    ReEntryPattern,
}

pub const FAMILIES: [(Family, usize); 9] = [
    (Family::Uniform, 200),
    (Family::Normal, 150),
    (Family::LogUniform, 100),
    (Family::Defective, 150),
    (Family::Clustered, 100),
    (Family::BadlyScaled, 150),
    (Family::Companion, 100),
    (Family::ZeroRowsColumns, 100),
    (Family::ReEntryPattern, 100),
];

impl Family {
    /// Largest Jordan block in this family (1 = not defective by construction).
    pub fn jordan_size(self) -> usize {
        match self {
            Family::Defective => 3,
            _ => 1,
        }
    }
}

pub fn generate(family: Family, rng: &mut Rng) -> M9 {
    match family {
        Family::Uniform => M9::from_fn(|_, _| rng.sym()),
        Family::Normal => M9::from_fn(|_, _| rng.normal()),
        Family::LogUniform => M9::from_fn(|_, _| {
            let sign = if rng.unit() < 0.5 { -1.0 } else { 1.0 };
            sign * 10f64.powf(6.0 * rng.unit() - 3.0)
        }),
        Family::Defective => {
            let mut j = M9::zeros();
            // Blocks: [0..3) size 3, [3..5) size 2, [5..7) size 2, 7, 8 single.
            let starts = [(0, 3), (3, 2), (5, 2), (7, 1), (8, 1)];
            for (start, size) in starts {
                let lambda = 2.0 * rng.sym();
                for i in start..start + size {
                    j[(i, i)] = lambda;
                    if i + 1 < start + size {
                        j[(i, i + 1)] = 1.0;
                    }
                }
            }
            similar(&j, rng)
        }
        Family::Clustered => {
            let mut d = M9::zeros();
            for k in 0..5 {
                d[(k, k)] = 1.0 + 1e-6 * k as f64;
            }
            // Two complex pairs 0.5 +- 2i and (0.5 + 1e-7) +- 2i as 2x2 blocks.
            for (base, re) in [(5usize, 0.5), (7, 0.5 + 1e-7)] {
                d[(base, base)] = re;
                d[(base + 1, base + 1)] = re;
                d[(base, base + 1)] = 2.0;
                d[(base + 1, base)] = -2.0;
            }
            similar(&d, rng)
        }
        Family::BadlyScaled => {
            let a = M9::from_fn(|_, _| rng.normal());
            let d: [f64; N] = core::array::from_fn(|_| 10f64.powf(16.0 * rng.unit() - 8.0));
            M9::from_fn(|r, c| d[r] * a[(r, c)] / d[c])
        }
        Family::Companion => {
            let mut a = M9::zeros();
            for c in 0..N {
                a[(0, c)] = rng.normal();
            }
            for r in 1..N {
                a[(r, r - 1)] = 1.0;
            }
            a
        }
        Family::ZeroRowsColumns => {
            let mut a = M9::from_fn(|_, _| rng.normal());
            for _ in 0..1 + rng.below(3) {
                let r = rng.below(N);
                a.row_mut(r).fill(0.0);
            }
            for _ in 0..1 + rng.below(3) {
                let c = rng.below(N);
                a.column_mut(c).fill(0.0);
            }
            a
        }
        Family::ReEntryPattern => re_entry_like(rng),
    }
}

/// `S m S^-1` with S normal random, retried until S is well-conditioned
/// enough to invert (so the construction stays exact to ~1e-13).
fn similar(m: &M9, rng: &mut Rng) -> M9 {
    loop {
        let s = M9::from_fn(|_, _| rng.normal());
        if let Some(inv) = s.try_inverse() {
            let cond = s.norm() * inv.norm();
            if cond < 1e3 {
                return s * m * inv;
            }
        }
    }
}

/// Nonzero pattern of Annega App. A (rows: derivative of state; columns: state).
/// Order V, gamma, R, p, q, r, alpha, beta, sigma.
const RE_ENTRY_PATTERN: [[u8; N]; N] = [
    // V  g  R  p  q  r  a  b  s
    [1, 1, 1, 0, 0, 0, 1, 0, 0], // V
    [1, 1, 1, 0, 0, 0, 1, 1, 1], // gamma
    [1, 1, 0, 0, 0, 0, 0, 0, 0], // R
    [0, 0, 0, 0, 0, 0, 0, 1, 0], // p
    [1, 0, 0, 0, 0, 0, 1, 0, 0], // q
    [0, 0, 0, 0, 0, 0, 0, 1, 0], // r
    [1, 1, 1, 0, 1, 0, 1, 1, 1], // alpha
    [0, 1, 0, 1, 0, 1, 0, 1, 1], // beta
    [1, 1, 0, 1, 0, 1, 1, 1, 1], // sigma
];

/// Typical perturbation sizes of each state (m/s, rad, m, rad/s, ...), so the
/// entries span the orders of magnitude the physical model has.
const STATE_SCALE: [f64; N] = [700.0, 0.1, 2.7e4, 0.1, 0.1, 0.1, 0.3, 0.05, 1.0];

fn re_entry_like(rng: &mut Rng) -> M9 {
    M9::from_fn(|r, c| {
        if RE_ENTRY_PATTERN[r][c] == 0 {
            0.0
        } else {
            rng.normal() * STATE_SCALE[r] / STATE_SCALE[c]
        }
    })
}
