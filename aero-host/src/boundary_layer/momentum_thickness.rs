//! Zoby momentum thickness on the equivalent axisymmetric body: laminar
//! (4.40) and turbulent (4.59)-(4.66).
//!
//! Both integrals are accumulated along a streamline from its origin; the
//! metric coefficient h plays the role of the body radius r.

use super::finite::max_keep_nan;
use super::reference_state::EdgeState;

/// Blasius coefficient of the laminar momentum thickness (4.40).
pub const LAMINAR_COEFFICIENT: f64 = 0.664;

/// Coefficients of the turbulent power-law profile u/U = (y/delta)^(1/N).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TurbulentCoefficients {
    /// Profile exponent N.
    pub n: f64,
    /// m = 2 / (N + 1) (4.61).
    pub m: f64,
    /// c1 (4.62).
    pub c1: f64,
    /// c2 = (1 + m) c1 (4.63).
    pub c2: f64,
    /// c3 = 1 + m (4.64).
    pub c3: f64,
    /// c4 = 1 / c3 (4.65).
    pub c4: f64,
    /// c5 = 2.2433 + 0.93 N (4.66).
    pub c5: f64,
}

impl TurbulentCoefficients {
    /// Coefficients for profile exponent `n`.
    ///
    /// (4.62) is taken as c1 = (1/c5)^(2N/(N+1)) [N / ((N+1)(N+2))]^m, Zoby's
    /// form: for N = 7 it gives c_f/2 = 0.0125 Re_theta^(-1/4), the classical
    /// 1/7-power-law friction law. (The exponent printed in the thesis text,
    /// m/(N+1), gives 0.43 Re_theta^(-1/4), 35 times too large, so it is
    /// read as a transcription error.)
    pub fn new(n: f64) -> Self {
        let m = 2.0 / (n + 1.0);
        let c5 = 2.2433 + 0.93 * n;
        let c1 = (1.0 / c5).powf(2.0 * n / (n + 1.0)) * (n / ((n + 1.0) * (n + 2.0))).powf(m);
        let c3 = 1.0 + m;
        Self {
            n,
            m,
            c1,
            c2: (1.0 + m) * c1,
            c3,
            c4: 1.0 / c3,
            c5,
        }
    }

    /// Incompressible shape factor of the power-law profile, (N + 2) / N.
    pub fn shape_factor(&self) -> f64 {
        (self.n + 2.0) / self.n
    }
}

/// N as a function of Re_theta: an optional table (log-linear
/// interpolation), Zoby's fit (4.60) beyond it or without it, floored.
#[derive(Debug, Clone, PartialEq)]
pub struct ProfileExponent {
    table: Option<Vec<[f64; 2]>>,
    floor: f64,
}

impl ProfileExponent {
    /// From the settings' table and floor.
    pub fn new(table: Option<Vec<[f64; 2]>>, floor: f64) -> Self {
        Self { table, floor }
    }

    /// N(Re_theta).
    pub fn n(&self, re_theta: f64) -> f64 {
        let re = max_keep_nan(re_theta, 1.0);
        let value = match &self.table {
            Some(table) if re <= table[table.len() - 1][0] => interpolate_log(table, re),
            _ => zoby_exponent_fit(re),
        };
        max_keep_nan(value, self.floor)
    }
}

fn interpolate_log(table: &[[f64; 2]], re: f64) -> f64 {
    if re <= table[0][0] {
        return table[0][1];
    }
    let upper = table
        .iter()
        .position(|row| row[0] >= re)
        .unwrap_or(table.len() - 1);
    let [r0, n0] = table[upper - 1];
    let [r1, n1] = table[upper];
    let w = (re.log10() - r0.log10()) / (r1.log10() - r0.log10());
    n0 + w * (n1 - n0)
}

/// Zoby's nozzle-wall fit (4.60), log = log10.
pub fn zoby_exponent_fit(re_theta: f64) -> f64 {
    let l = re_theta.log10();
    12.67 - 6.5 * l + 1.21 * l * l
}

/// Laminar momentum thickness (4.40) from the running integral of
/// mu* rho* V_e h^2 ds.
pub fn laminar_theta(integral: f64, edge: &EdgeState, h: f64) -> f64 {
    LAMINAR_COEFFICIENT * max_keep_nan(integral, 0.0).sqrt() / (edge.density * edge.speed * h)
}

/// Turbulent momentum thickness (4.59) from the running integral of
/// rho* V_e mu*^m h^c3 ds.
pub fn turbulent_theta(
    coefficients: &TurbulentCoefficients,
    integral: f64,
    edge: &EdgeState,
    h: f64,
) -> f64 {
    (coefficients.c2 * max_keep_nan(integral, 0.0)).powf(coefficients.c4)
        / (edge.density * edge.speed * h)
}

/// Turbulent integral that reproduces momentum thickness `theta` at a point
/// (inverse of (4.59)); used to start the turbulent integral at transition
/// with a continuous theta.
pub fn turbulent_integral_for_theta(
    coefficients: &TurbulentCoefficients,
    theta: f64,
    edge: &EdgeState,
    h: f64,
) -> f64 {
    (theta * edge.density * edge.speed * h).powf(coefficients.c3) / coefficients.c2
}

/// Integral over the region between the singular origin (stagnation point or
/// attachment line) and the start of the traced streamline, length `s0`.
/// There the edge speed grows linearly from zero and h grows like
/// (s/s0)^q (q = 1 near a stagnation point, 0 near a line); the integrand
/// is `integrand_at_start` * (s/s0)^(1 + p q) for h^p, so the integral is
/// `integrand_at_start * s0 / (2 + p q)`.
pub fn origin_region_integral(
    integrand_at_start: f64,
    s0: f64,
    h_power: f64,
    h_growth: f64,
) -> f64 {
    integrand_at_start * s0 / (2.0 + h_power * h_growth)
}
