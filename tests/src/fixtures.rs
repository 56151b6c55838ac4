//! Synthetic coefficient tables whose exact answers are known: coefficients
//! linear in Mach, alpha, beta and each deflection, which multilinear
//! interpolation reproduces exactly (value and slope) everywhere.

use stab_core::table::{
    encode, encoded_len, CoefficientSet, GridSpec, Provenance, RateDerivativeSet, RateGridSpec,
    ReferenceQuantities, TableSpec,
};

/// Slopes of the linear synthetic aerodynamics; per radian and per Mach.
#[derive(Debug, Clone, Copy)]
pub struct LinearAero {
    /// Values at Mach 0, alpha 0, beta 0, zero deflection.
    pub base: [f64; 6],
    /// d/dMach.
    pub d_mach: [f64; 6],
    /// d/dalpha.
    pub d_alpha: [f64; 6],
    /// d/dbeta.
    pub d_beta: [f64; 6],
    /// d/ddeflection per surface (body flap, left elevon, right elevon, rudder).
    pub d_deflection: [[f64; 6]; 4],
}

impl LinearAero {
    /// A HORUS-like set of magnitudes (not HORUS data: a fixture).
    pub fn horus_like() -> Self {
        Self {
            base: [0.05, -0.05, 0.0, 0.0, 0.004, 0.0],
            d_mach: [-0.03, -0.08, 0.0, 0.0, 0.01, 0.0],
            d_alpha: [0.9, 1.9, 0.0, 0.0, -0.05, 0.0],
            d_beta: [0.0, 0.0, -1.0, -0.08, 0.0, 0.03],
            d_deflection: [
                [0.05, 0.2, 0.0, 0.0, -0.02, 0.0],
                [0.03, 0.15, 0.0, -0.04, -0.03, 0.005],
                [0.03, 0.15, 0.0, 0.04, -0.03, -0.005],
                [0.01, 0.0, 0.1, 0.01, 0.0, -0.04],
            ],
        }
    }

    fn clean(&self, mach: f64, alpha: f64, beta: f64) -> CoefficientSet<f32> {
        let v: Vec<f32> = (0..6)
            .map(|k| {
                (self.base[k]
                    + self.d_mach[k] * mach
                    + self.d_alpha[k] * alpha
                    + self.d_beta[k] * beta) as f32
            })
            .collect();
        CoefficientSet::from_array([v[0], v[1], v[2], v[3], v[4], v[5]])
    }

    fn increment(&self, surface: usize, deflection: f64) -> CoefficientSet<f32> {
        let d = self.d_deflection[surface];
        CoefficientSet::from_array(d.map(|x| (x * deflection) as f32))
    }
}

/// Axes of the synthetic table.
pub const MACH: [f64; 4] = [0.6, 1.2, 2.0, 2.5];

fn radians(deg: &[f64]) -> Vec<f64> {
    deg.iter().map(|d| d.to_radians()).collect()
}

fn grid<'a>(
    alpha: &'a [f64],
    values: &'a [CoefficientSet<f32>],
    third: &'a [f64],
    valid: &'a [bool],
) -> GridSpec<'a> {
    GridSpec {
        mach: &MACH,
        alpha,
        beta_or_deflection: third,
        values,
        valid,
        sigma: None,
    }
}

/// Encodes the linear aerodynamics into a stab-core table.
pub fn linear_table(aero: &LinearAero, moment_reference: [f64; 3]) -> Vec<u8> {
    encode_linear(aero, moment_reference, None, None)
}

/// The same table with one clean node (indices Mach, alpha, beta) marked
/// invalid in the validity mask, as a sweep marks a case that did not
/// converge: its stored values stay the linear ones, and every look-up whose
/// cell touches it must be refused.
pub fn linear_table_with_invalid_clean_node(
    aero: &LinearAero,
    moment_reference: [f64; 3],
    invalid_node: [usize; 3],
) -> Vec<u8> {
    encode_linear(aero, moment_reference, None, Some(invalid_node))
}

/// The same table with a rate (damping) grid of constant derivatives
/// (format 2), over the fixture's Mach values and alpha 0 and 20 deg.
pub fn linear_table_with_rates(
    aero: &LinearAero,
    moment_reference: [f64; 3],
    rates: RateDerivativeSet<f32>,
) -> Vec<u8> {
    encode_linear(aero, moment_reference, Some(rates), None)
}

fn encode_linear(
    aero: &LinearAero,
    moment_reference: [f64; 3],
    rates: Option<RateDerivativeSet<f32>>,
    invalid_clean_node: Option<[usize; 3]>,
) -> Vec<u8> {
    let rate_alpha = radians(&[0.0, 20.0]);
    let rate_values = vec![rates.unwrap_or_default(); MACH.len() * rate_alpha.len()];
    let rate_valid = vec![true; rate_values.len()];
    let alpha = radians(&[0.0, 5.0, 10.0, 15.0, 20.0]);
    let beta = radians(&[-4.0, 0.0, 4.0]);
    let deflection = radians(&[-30.0, -10.0, 0.0, 10.0, 30.0]);
    let mut clean = Vec::new();
    for &m in &MACH {
        for &a in &alpha {
            for &b in &beta {
                clean.push(aero.clean(m, a, b));
            }
        }
    }
    let surface_values: Vec<Vec<CoefficientSet<f32>>> = (0..4)
        .map(|s| {
            let mut v = Vec::new();
            for _ in &MACH {
                for _ in &alpha {
                    for &d in &deflection {
                        v.push(aero.increment(s, d));
                    }
                }
            }
            v
        })
        .collect();
    let mut valid_clean = vec![true; clean.len()];
    if let Some([i, j, k]) = invalid_clean_node {
        valid_clean[(i * alpha.len() + j) * beta.len() + k] = false;
    }
    let valid_surface = vec![true; surface_values[0].len()];
    let spec = TableSpec {
        reference: ReferenceQuantities {
            s_ref: 110.0,
            b_ref: 13.0,
            c_ref: 23.0,
            moment_reference,
        },
        provenance: Provenance {
            generator: "integration-tests fixture",
            input_hash: [0; 32],
            created: "2026-12-13",
            note: "linear synthetic aerodynamics",
        },
        clean: grid(&alpha, &clean, &beta, &valid_clean),
        surfaces: [
            Some(grid(
                &alpha,
                &surface_values[0],
                &deflection,
                &valid_surface,
            )),
            Some(grid(
                &alpha,
                &surface_values[1],
                &deflection,
                &valid_surface,
            )),
            Some(grid(
                &alpha,
                &surface_values[2],
                &deflection,
                &valid_surface,
            )),
            Some(grid(
                &alpha,
                &surface_values[3],
                &deflection,
                &valid_surface,
            )),
        ],
        rates: rates.map(|_| RateGridSpec {
            mach: &MACH,
            alpha: &rate_alpha,
            values: &rate_values,
            valid: &rate_valid,
        }),
    };
    let mut bytes = vec![0u8; encoded_len(&spec).expect("fixture fits")];
    let written = encode(&spec, &mut bytes).expect("fixture encodes");
    bytes.truncate(written);
    bytes
}
