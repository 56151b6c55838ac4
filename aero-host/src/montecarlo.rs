//! Monte Carlo sensitivity of the stability picture to coefficient errors
//! (thesis 7.4).
//!
//! Two sampling models:
//!
//! * [`SamplingModel::BetweenTables`]: the thesis's method ("for each
//!   stability derivative a random value is chosen that lies between the
//!   simulation value and reference value"): at each flight condition both
//!   tables are evaluated and every model derivative of
//!   [`AeroDerivatives`] is drawn independently and uniformly between the
//!   two values.
//! * [`SamplingModel::NodeSigma`]: every valid node's stored coefficients
//!   are perturbed by independent Gaussian noise of the stored per-node
//!   sigma, the perturbed table is re-encoded, and the derivatives follow
//!   from its interpolant (so a derivative's spread reflects the node
//!   spacing as well as the sigma).
//!
//! * [`SamplingModel::CleanModes`]: correlated perturbations of the clean
//!   grid: each sample draws one N(0, 1) weight per mode and adds the
//!   weighted modes (one per-node change each, e.g. one geometry parameter
//!   moved by its sigma) to every node together, so the derivatives keep
//!   the correlation between nodes that independent node noise loses.
//!
//! Each sample runs [`analyse_point_with`] at the settings' model fidelity
//! ([`MonteCarloSettings::fidelity`]: the thesis's own model by default, as
//! in thesis 7.4; the damped model adds the table's rate derivatives, which
//! every sample keeps at their nominal values); the modes are aggregated per
//! [`ModeLabel`]: share of samples in which the mode is unstable, mean/std
//! and histograms of the signed half-amplitude time (positive: half time,
//! negative: minus the doubling time), damping ratio and natural frequency.
//!
//! Determinism: sample `n` draws from its own generator seeded from
//! `(seed, n)`, so results do not depend on rayon's thread count or
//! scheduling.
//!
//! [`sigma_between_tables`] writes the uniform model's standard deviation
//! `|a - b| / sqrt(12)` per node back into a table.

use rayon::prelude::*;
use serde_json::{json, Value};
use stab_core::analysis::{analyse_point_with, AnalysisError};
use stab_core::coefficients::{evaluate_derivatives, MomentReference};
use stab_core::earth::Planet;
use stab_core::eigen::EigenOptions;
use stab_core::model::{AeroDerivatives, ModelFidelity, ReferenceState, Vehicle};
use stab_core::modes::{HandlingRating, ModeLabel};
use stab_core::table::{
    encode, encoded_len, CoefficientSet, DomainPolicy, GridId, Provenance, Query,
    ReferenceQuantities, Table, TableError, TableSpec, SURFACE_COUNT,
};

/// Why a Monte Carlo run failed.
#[derive(Debug, thiserror::Error)]
pub enum MonteCarloError {
    /// A table does not decode, encode or evaluate.
    #[error("{what}: {error}")]
    Table {
        /// Which table or step.
        what: String,
        /// What stab-core reported.
        error: TableError,
    },
    /// The deterministic analysis of a condition failed.
    #[error("condition {condition}: nominal analysis failed: {error}")]
    Nominal {
        /// Condition name.
        condition: String,
        /// What stab-core reported.
        error: AnalysisError,
    },
    /// The two tables of [`sigma_between_tables`] differ in shape.
    #[error("tables differ in shape: {0}")]
    ShapeMismatch(String),
    /// The table has no sigma block for [`SamplingModel::NodeSigma`].
    #[error("the table has no sigma block (needed for node-sigma sampling)")]
    NoSigma,
    /// A relative band that is negative or not finite.
    #[error("relative band must be a finite fraction >= 0, got {0}")]
    InvalidBand(f64),
}

fn table_error(what: impl Into<String>) -> impl FnOnce(TableError) -> MonteCarloError {
    let what = what.into();
    move |error| MonteCarloError::Table { what, error }
}

/// SplitMix64 (Steele, Lea & Flood 2014): small, fast, statistically sound
/// for this use and fully reproducible.
#[derive(Debug, Clone)]
pub struct SampleRng {
    state: u64,
}

impl SampleRng {
    /// Generator of sample `index` of a run seeded with `seed`.
    pub fn for_sample(seed: u64, index: u64) -> Self {
        let mut mixer = Self {
            state: seed ^ 0x5851_f42d_4c95_7f2d,
        };
        let base = mixer.next_u64();
        Self {
            state: base.wrapping_add(index.wrapping_mul(0x9e37_79b9_7f4a_7c15)),
        }
    }

    /// Next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.state;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    /// Uniform in [0, 1) with 53 random bits.
    pub fn uniform(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    /// Standard normal (Box-Muller; one of the pair is discarded for
    /// simplicity).
    pub fn normal(&mut self) -> f64 {
        let u1 = 1.0 - self.uniform(); // (0, 1]: ln is finite
        let u2 = self.uniform();
        (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
    }
}

/// Draws every field uniformly between `a` and `b` (`a + u (b - a)`, so
/// equal inputs give exactly that value).
pub fn sample_between(
    a: &AeroDerivatives<f64>,
    b: &AeroDerivatives<f64>,
    rng: &mut SampleRng,
) -> AeroDerivatives<f64> {
    let mut fields_a = derivative_fields(a);
    let fields_b = derivative_fields(b);
    for (x, y) in fields_a.iter_mut().zip(fields_b) {
        *x += rng.uniform() * (y - *x);
    }
    derivatives_from_fields(&fields_a)
}

/// Number of fields of [`AeroDerivatives`].
pub const DERIVATIVE_COUNT: usize = stab_core::model::AERO_DERIVATIVE_COUNT;

/// Field names of [`AeroDerivatives`] in [`derivative_fields`] order.
pub const DERIVATIVE_NAMES: [&str; DERIVATIVE_COUNT] = [
    "C_D",
    "C_L",
    "C_D_alpha",
    "C_L_alpha",
    "C_S_beta",
    "C_m_alpha",
    "C_l_beta",
    "C_n_beta",
    "C_m_beta",
    "C_D_M",
    "C_L_M",
    "C_m_M",
    "C_m_delta_e",
    "C_l_delta_a",
    "C_n_delta_a",
    "C_n_delta_r",
    "C_D_q",
    "C_L_q",
    "C_m_q",
    "C_S_p",
    "C_l_p",
    "C_n_p",
    "C_S_r",
    "C_l_r",
    "C_n_r",
];

/// The fields of `d` as an array (order of [`DERIVATIVE_NAMES`]).
pub fn derivative_fields(d: &AeroDerivatives<f64>) -> [f64; DERIVATIVE_COUNT] {
    d.to_array()
}

/// Inverse of [`derivative_fields`].
pub fn derivatives_from_fields(f: &[f64; DERIVATIVE_COUNT]) -> AeroDerivatives<f64> {
    AeroDerivatives::from_array(*f)
}

/// An owned copy of one grid, for perturbing and re-encoding (the table
/// builder's grid type).
pub use crate::tables::GridData as OwnedGrid;

/// An owned copy of a whole table.
#[derive(Debug, Clone, PartialEq)]
pub struct OwnedTable {
    /// Reference quantities.
    pub reference: ReferenceQuantities,
    /// Provenance: generator.
    pub generator: String,
    /// Provenance: input hash.
    pub input_hash: [u8; 32],
    /// Provenance: creation date.
    pub created: String,
    /// Provenance: note.
    pub note: String,
    /// Clean grid.
    pub clean: OwnedGrid,
    /// Surface grids by [`stab_core::table::ControlSurface::index`].
    pub surfaces: [Option<OwnedGrid>; SURFACE_COUNT],
    /// Rate (damping) grid, copied unperturbed: the rate derivatives carry
    /// no sigma block, so a sample keeps the nominal damping.
    pub rates: Option<OwnedRates>,
}

/// An owned copy of a table's rate grid (the table builder's rate grid type).
pub use crate::tables::RateGridData as OwnedRates;

fn owned_rates(table: &Table<'_>) -> Result<Option<OwnedRates>, TableError> {
    Ok(
        crate::exports::rate_nodes(table)?.map(|([mach, alpha], nodes)| OwnedRates {
            mach,
            alpha,
            values: nodes.iter().map(|n| n.values.unwrap_or_default()).collect(),
            valid: nodes.iter().map(|n| n.values.is_some()).collect(),
            origins: Vec::new(),
        }),
    )
}

fn owned_grid(table: &Table<'_>, grid: GridId) -> Result<OwnedGrid, TableError> {
    let nodes = crate::exports::grid_nodes(table, grid)?;
    let axes = crate::exports::grids(table)
        .into_iter()
        .find(|(id, _)| *id == grid)
        .map(|(_, axes)| crate::exports::axis_values(&axes))
        .ok_or(TableError::NoSuchNode {
            grid,
            indices: [0; 3],
        })?;
    let [mach, alpha, third] = axes;
    let has_sigma = nodes.iter().any(|n| n.sigma.is_some());
    let zero = CoefficientSet::from_array([0.0f32; 6]);
    Ok(OwnedGrid {
        mach,
        alpha,
        third,
        values: nodes.iter().map(|n| n.values.unwrap_or(zero)).collect(),
        valid: nodes.iter().map(|n| n.values.is_some()).collect(),
        sigma: has_sigma.then(|| nodes.iter().map(|n| n.sigma.unwrap_or(zero)).collect()),
        origins: Vec::new(),
    })
}

impl OwnedTable {
    /// Copies everything out of a decoded table.
    pub fn from_table(table: &Table<'_>) -> Result<Self, TableError> {
        let provenance = table.provenance();
        let mut surfaces: [Option<OwnedGrid>; SURFACE_COUNT] = Default::default();
        for (grid, _) in crate::exports::grids(table) {
            if let GridId::Surface(surface) = grid {
                surfaces[surface.index()] = Some(owned_grid(table, grid)?);
            }
        }
        Ok(Self {
            reference: table.reference(),
            generator: provenance.generator.to_string(),
            input_hash: provenance.input_hash,
            created: provenance.created.to_string(),
            note: provenance.note.to_string(),
            clean: owned_grid(table, GridId::Clean)?,
            surfaces,
            rates: owned_rates(table)?,
        })
    }

    /// All grids, clean first, mutable.
    pub fn grids_mut(&mut self) -> impl Iterator<Item = &mut OwnedGrid> {
        std::iter::once(&mut self.clean).chain(self.surfaces.iter_mut().flatten())
    }

    /// Encodes into stab-core's binary format.
    pub fn encode(&self) -> Result<Vec<u8>, TableError> {
        let spec = TableSpec {
            reference: self.reference,
            provenance: Provenance {
                generator: &self.generator,
                input_hash: self.input_hash,
                created: &self.created,
                note: &self.note,
            },
            clean: self.clean.spec(),
            surfaces: [0, 1, 2, 3].map(|s| self.surfaces[s].as_ref().map(OwnedGrid::spec)),
            rates: self.rates.as_ref().map(OwnedRates::spec),
        };
        let mut bytes = vec![0u8; encoded_len(&spec)?];
        let written = encode(&spec, &mut bytes)?;
        bytes.truncate(written);
        Ok(bytes)
    }
}

/// Adds independent N(0, sigma) noise to every valid node value of every
/// grid with a sigma block. Errors if no grid has one.
pub fn perturb_nodes(table: &mut OwnedTable, rng: &mut SampleRng) -> Result<(), MonteCarloError> {
    let mut any = false;
    for grid in table.grids_mut() {
        let Some(sigma) = &grid.sigma else { continue };
        any = true;
        for ((value, s), &valid) in grid.values.iter_mut().zip(sigma).zip(&grid.valid) {
            if !valid {
                continue;
            }
            let mut v = value.to_array();
            for (x, sd) in v.iter_mut().zip(s.to_array()) {
                *x = (f64::from(*x) + f64::from(sd) * rng.normal()) as f32;
            }
            *value = CoefficientSet::from_array(v);
        }
    }
    if any {
        Ok(())
    } else {
        Err(MonteCarloError::NoSigma)
    }
}

/// Adds `sum_i w_i mode_i` to every valid clean node, one N(0, 1) weight
/// `w_i` per mode; errors if a mode's length is not the clean grid's.
pub fn perturb_clean_modes(
    table: &mut OwnedTable,
    modes: &[Vec<[f64; 6]>],
    rng: &mut SampleRng,
) -> Result<(), MonteCarloError> {
    let grid = &mut table.clean;
    if let Some(bad) = modes.iter().find(|m| m.len() != grid.values.len()) {
        return Err(MonteCarloError::ShapeMismatch(format!(
            "a mode has {} nodes, the clean grid {}",
            bad.len(),
            grid.values.len()
        )));
    }
    let weights: Vec<f64> = modes.iter().map(|_| rng.normal()).collect();
    for (node, (value, &valid)) in grid.values.iter_mut().zip(&grid.valid).enumerate() {
        if !valid {
            continue;
        }
        let mut v = value.to_array().map(f64::from);
        for (mode, w) in modes.iter().zip(&weights) {
            if let Some(change) = mode.get(node) {
                for (x, c) in v.iter_mut().zip(change) {
                    *x += w * c;
                }
            }
        }
        *value = CoefficientSet::from_array(v.map(|x| x as f32));
    }
    Ok(())
}

/// Per-node standard deviation of the uniform-between-two-tables model,
/// `|a - b| / sqrt(12)`, written as the sigma block of a copy of `a`
/// (values of `a` kept). Both tables must have the same grids and axes; a
/// node invalid in either is invalid in the result.
pub fn sigma_between_tables(a: &Table<'_>, b: &Table<'_>) -> Result<OwnedTable, MonteCarloError> {
    let mut out = OwnedTable::from_table(a).map_err(table_error("table A"))?;
    let other = OwnedTable::from_table(b).map_err(table_error("table B"))?;
    let pairs = std::iter::once((&mut out.clean, Some(&other.clean))).chain(
        out.surfaces
            .iter_mut()
            .zip(other.surfaces.iter())
            .filter_map(|(x, y)| x.as_mut().map(|x| (x, y.as_ref()))),
    );
    let inv_sqrt12 = 1.0 / 12f64.sqrt();
    for (index, (grid, other_grid)) in pairs.enumerate() {
        let other_grid = other_grid.ok_or_else(|| {
            MonteCarloError::ShapeMismatch(format!("grid {index} missing in table B"))
        })?;
        if grid.mach != other_grid.mach
            || grid.alpha != other_grid.alpha
            || grid.third != other_grid.third
        {
            return Err(MonteCarloError::ShapeMismatch(format!(
                "grid {index}: axes differ"
            )));
        }
        let sigma = grid
            .values
            .iter()
            .zip(&other_grid.values)
            .map(|(x, y)| {
                let (x, y) = (x.to_array(), y.to_array());
                CoefficientSet::from_array(std::array::from_fn(|c| {
                    ((f64::from(x[c]) - f64::from(y[c])).abs() * inv_sqrt12) as f32
                }))
            })
            .collect();
        for (valid, other_valid) in grid.valid.iter_mut().zip(&other_grid.valid) {
            *valid &= other_valid;
        }
        grid.sigma = Some(sigma);
    }
    Ok(out)
}

/// One flight condition to analyse.
#[derive(Debug, Clone)]
pub struct Condition {
    /// Name used in reports, e.g. `M2.0`.
    pub name: String,
    /// Table query (Mach, angles, deflections), rad.
    pub query: Query<f64>,
    /// Reference state for the linear model.
    pub reference: ReferenceState<f64>,
    /// Where moments are taken.
    pub moments: MomentReference,
}

/// How coefficients are sampled.
#[derive(Debug, Clone, Copy)]
pub enum SamplingModel<'a> {
    /// Each derivative uniform between the main table's and this table's
    /// values (thesis 7.4).
    BetweenTables(&'a [u8]),
    /// Gaussian node perturbation with the main table's sigma.
    NodeSigma,
    /// Each derivative uniform within `value * (1 -+ band)`: an assumed
    /// relative uncertainty, for when no reference data or sigma exists.
    RelativeBand(f64),
    /// Clean-grid modes, each a change per node in storage order (six
    /// coefficients), weighted by independent N(0, 1) draws per sample.
    CleanModes(&'a [Vec<[f64; 6]>]),
}

impl SamplingModel<'_> {
    /// One line for reports.
    pub fn describe(&self) -> String {
        match self {
            Self::BetweenTables(_) => {
                "every model derivative uniform between the table and the reference table (thesis 7.4)"
                    .to_string()
            }
            Self::NodeSigma => {
                "every table node perturbed by N(0, sigma) with the table's per-node sigma".to_string()
            }
            Self::RelativeBand(band) => format!(
                "every model derivative uniform within +-{:.0} % of its value (assumed band)",
                100.0 * band
            ),
            Self::CleanModes(modes) => format!(
                "the clean grid moved by {} correlated modes, each weighted by an N(0, 1) draw per sample",
                modes.len()
            ),
        }
    }
}

/// The derivatives `d` scaled by `factor` field by field.
fn scaled(d: &AeroDerivatives<f64>, factor: f64) -> AeroDerivatives<f64> {
    let mut fields = derivative_fields(d);
    for x in &mut fields {
        *x *= factor;
    }
    derivatives_from_fields(&fields)
}

/// Run settings.
#[derive(Debug, Clone, Copy)]
pub struct MonteCarloSettings {
    /// Samples per condition.
    pub samples: usize,
    /// Seed of the run.
    pub seed: u64,
    /// Histogram bins.
    pub bins: usize,
    /// Domain policy of the table look-ups.
    pub policy: DomainPolicy,
    /// Terms of the linear model each sample is analysed with.
    pub fidelity: ModelFidelity,
}

/// One mode of one sample.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ModeSample {
    /// Label.
    pub label: ModeLabel,
    /// Real part, 1/s.
    pub re: f64,
    /// Imaginary part, rad/s.
    pub im: f64,
    /// Signed half-amplitude time ln(1/2)/Re, s: negative is minus the
    /// doubling time; infinite for a neutral (numerically zero) root, which
    /// keeps such roots out of the half-time statistics.
    pub half_time_s: f64,
    /// Damping ratio; NaN (undefined, left out of the statistics) for a
    /// neutral root.
    pub damping_ratio: f64,
    /// Natural frequency, rad/s.
    pub natural_frequency: f64,
    /// Re < 0 and not neutral.
    pub stable: bool,
    /// Handling rating (thesis 3.5).
    pub rating: HandlingRating,
}

impl ModeSample {
    /// The sample of one analysed mode.
    pub fn of(m: &stab_core::modes::Mode<f64>) -> Self {
        let c = m.characteristics;
        let neutral = m.rating == HandlingRating::Neutral;
        ModeSample {
            label: m.label,
            re: c.re,
            im: c.im,
            half_time_s: if neutral {
                f64::INFINITY
            } else {
                c.half_amplitude_time
            },
            damping_ratio: if neutral { f64::NAN } else { c.damping_ratio },
            natural_frequency: c.natural_frequency,
            stable: m.stable,
            rating: m.rating,
        }
    }

    /// Re > 0 and not numerically zero (neutral roots are neither stable
    /// nor unstable).
    pub fn unstable(&self) -> bool {
        !matches!(
            self.rating,
            HandlingRating::Stable | HandlingRating::Neutral
        )
    }
}

/// A histogram over `[lower, upper]` with equal bins.
#[derive(Debug, Clone, PartialEq)]
pub struct Histogram {
    /// Lower edge.
    pub lower: f64,
    /// Upper edge.
    pub upper: f64,
    /// Counts per bin.
    pub counts: Vec<u64>,
}

impl Histogram {
    /// Histogram of the finite values (range from their min and max; a
    /// zero-width range is widened by 1e-9 relative so the bin is valid).
    pub fn of(values: &[f64], bins: usize) -> Self {
        let finite: Vec<f64> = values.iter().copied().filter(|v| v.is_finite()).collect();
        let bins = bins.max(1);
        let lower = finite.iter().copied().fold(f64::INFINITY, f64::min);
        let upper = finite.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        if finite.is_empty() {
            return Self {
                lower: 0.0,
                upper: 0.0,
                counts: vec![0; bins],
            };
        }
        let (lower, upper) = if upper > lower {
            (lower, upper)
        } else {
            let pad = lower.abs().max(1.0) * 1e-9;
            (lower - pad, upper + pad)
        };
        let mut counts = vec![0u64; bins];
        let width = (upper - lower) / bins as f64;
        for v in finite {
            let bin = (((v - lower) / width) as usize).min(bins - 1);
            counts[bin] += 1;
        }
        Self {
            lower,
            upper,
            counts,
        }
    }

    /// Width of one bin.
    pub fn bin_width(&self) -> f64 {
        (self.upper - self.lower) / self.counts.len().max(1) as f64
    }
}

/// Mean, standard deviation (n - 1) and histogram of one quantity.
#[derive(Debug, Clone, PartialEq)]
pub struct Summary {
    /// Finite values counted.
    pub count: usize,
    /// Mean.
    pub mean: f64,
    /// Sample standard deviation.
    pub std: f64,
    /// 5th, 50th and 95th percentile (NaN without values).
    pub percentiles: [f64; 3],
    /// Histogram.
    pub histogram: Histogram,
}

impl Summary {
    /// Summary of the finite values.
    pub fn of(values: &[f64], bins: usize) -> Self {
        let (mean, std, count) = mean_std(values);
        let mut sorted: Vec<f64> = values.iter().copied().filter(|v| v.is_finite()).collect();
        sorted.sort_by(f64::total_cmp);
        Self {
            count,
            mean,
            std,
            percentiles: [0.05, 0.5, 0.95].map(|q| percentile(&sorted, q)),
            histogram: Histogram::of(values, bins),
        }
    }
}

/// Linear-interpolation percentile (`q` in 0..=1) of sorted finite values;
/// NaN for none.
pub fn percentile(sorted: &[f64], q: f64) -> f64 {
    match sorted.len() {
        0 => f64::NAN,
        n => {
            let position = q.clamp(0.0, 1.0) * (n - 1) as f64;
            let low = position.floor() as usize;
            let high = (low + 1).min(n - 1);
            let weight = position - low as f64;
            sorted[low] + weight * (sorted[high] - sorted[low])
        }
    }
}

/// Mean, sample standard deviation and count of the finite values.
pub fn mean_std(values: &[f64]) -> (f64, f64, usize) {
    let finite: Vec<f64> = values.iter().copied().filter(|v| v.is_finite()).collect();
    let n = finite.len();
    if n == 0 {
        return (f64::NAN, f64::NAN, 0);
    }
    // Shifted by the first value: exact zero spread for identical values
    // and no cancellation when the spread is small against the mean.
    let shift = finite[0];
    let offset = finite.iter().map(|v| v - shift).sum::<f64>() / n as f64;
    let var = if n > 1 {
        finite
            .iter()
            .map(|v| (v - shift - offset).powi(2))
            .sum::<f64>()
            / (n - 1) as f64
    } else {
        0.0
    };
    (shift + offset, var.sqrt(), n)
}

/// Aggregate of one mode over the samples of a condition. A label can
/// occur more than once in a sample (the former short period is two real
/// roots); its occurrences are told apart by `ordinal`, their rank within
/// the label in the mode set's order (decreasing natural frequency).
#[derive(Debug, Clone, PartialEq)]
pub struct ModeStatistics {
    /// Label.
    pub label: ModeLabel,
    /// Rank among the modes of this label in a sample (0 first).
    pub ordinal: usize,
    /// Samples in which this (label, ordinal) occurs.
    pub samples_with_mode: usize,
    /// Share of the successful samples in which this mode is unstable
    /// (Re > 0, not neutral).
    pub unstable_share: f64,
    /// Real part of the eigenvalue, 1/s (smooth through neutral, unlike
    /// the half time).
    pub real_part: Summary,
    /// Signed half-amplitude time, s.
    pub half_time_s: Summary,
    /// Damping ratio.
    pub damping_ratio: Summary,
    /// Natural frequency, rad/s.
    pub natural_frequency: Summary,
}

impl ModeStatistics {
    /// Report name: the abbreviation, with `#2`, `#3`... for later
    /// occurrences.
    pub fn name(&self) -> String {
        if self.ordinal == 0 {
            self.label.abbreviation().to_string()
        } else {
            format!("{} #{}", self.label.abbreviation(), self.ordinal + 1)
        }
    }
}

/// Result for one condition.
#[derive(Debug, Clone)]
pub struct ConditionResult {
    /// Condition name.
    pub name: String,
    /// Modes of the main table without sampling.
    pub nominal: Vec<ModeSample>,
    /// Modes per successful sample, in sample order.
    pub samples: Vec<Vec<ModeSample>>,
    /// Samples whose analysis failed (e.g. eigen-decomposition).
    pub failed_samples: usize,
    /// Per-label aggregates, in order of first appearance.
    pub modes: Vec<ModeStatistics>,
}

fn mode_samples(
    vehicle: &Vehicle<f64>,
    reference: &ReferenceState<f64>,
    aero: &AeroDerivatives<f64>,
    fidelity: ModelFidelity,
) -> Result<Vec<ModeSample>, AnalysisError> {
    let analysis = analyse_point_with(
        vehicle,
        reference,
        aero,
        &Planet::earth(),
        &EigenOptions::default(),
        fidelity,
    )?;
    Ok(analysis.modes.iter().map(ModeSample::of).collect())
}

/// The `ordinal`-th mode labelled `label` in `sample`.
fn nth_mode(sample: &[ModeSample], label: ModeLabel, ordinal: usize) -> Option<&ModeSample> {
    sample.iter().filter(|m| m.label == label).nth(ordinal)
}

/// Aggregates samples per (label, ordinal), in order of first appearance.
pub fn aggregate(samples: &[Vec<ModeSample>], bins: usize) -> Vec<ModeStatistics> {
    let mut keys: Vec<(ModeLabel, usize)> = Vec::new();
    for sample in samples {
        for (index, mode) in sample.iter().enumerate() {
            let ordinal = sample[..index]
                .iter()
                .filter(|m| m.label == mode.label)
                .count();
            if !keys.contains(&(mode.label, ordinal)) {
                keys.push((mode.label, ordinal));
            }
        }
    }
    let total = samples.len().max(1) as f64;
    keys.into_iter()
        .map(|(label, ordinal)| {
            let modes: Vec<&ModeSample> = samples
                .iter()
                .filter_map(|s| nth_mode(s, label, ordinal))
                .collect();
            let unstable = modes.iter().filter(|m| m.unstable()).count();
            let collect =
                |f: fn(&ModeSample) -> f64| modes.iter().map(|m| f(m)).collect::<Vec<_>>();
            ModeStatistics {
                label,
                ordinal,
                samples_with_mode: modes.len(),
                unstable_share: unstable as f64 / total,
                real_part: Summary::of(&collect(|m| m.re), bins),
                half_time_s: Summary::of(&collect(|m| m.half_time_s), bins),
                damping_ratio: Summary::of(&collect(|m| m.damping_ratio), bins),
                natural_frequency: Summary::of(&collect(|m| m.natural_frequency), bins),
            }
        })
        .collect()
}

fn derivatives_at(
    bytes: &[u8],
    condition: &Condition,
    policy: DomainPolicy,
    what: &str,
) -> Result<AeroDerivatives<f64>, MonteCarloError> {
    let table = Table::parse(bytes).map_err(table_error(what))?;
    evaluate_derivatives(&table, &condition.query, policy, condition.moments)
        .map(|(d, _)| d)
        .map_err(table_error(format!("{what} at {}", condition.name)))
}

/// Runs the Monte Carlo analysis of `table` at every condition.
pub fn run(
    table: &[u8],
    model: SamplingModel<'_>,
    vehicle: &Vehicle<f64>,
    conditions: &[Condition],
    settings: &MonteCarloSettings,
) -> Result<Vec<ConditionResult>, MonteCarloError> {
    let owned = match model {
        SamplingModel::NodeSigma => {
            let parsed = Table::parse(table).map_err(table_error("table"))?;
            let owned = OwnedTable::from_table(&parsed).map_err(table_error("table"))?;
            if !std::iter::once(&owned.clean)
                .chain(owned.surfaces.iter().flatten())
                .any(|g| g.sigma.is_some())
            {
                return Err(MonteCarloError::NoSigma);
            }
            Some(owned)
        }
        SamplingModel::CleanModes(_) => {
            let parsed = Table::parse(table).map_err(table_error("table"))?;
            Some(OwnedTable::from_table(&parsed).map_err(table_error("table"))?)
        }
        SamplingModel::BetweenTables(_) => None,
        SamplingModel::RelativeBand(band) => {
            if !(band.is_finite() && band >= 0.0) {
                return Err(MonteCarloError::InvalidBand(band));
            }
            None
        }
    };
    conditions
        .iter()
        .enumerate()
        .map(|(condition_index, condition)| {
            let nominal_aero = derivatives_at(table, condition, settings.policy, "table")?;
            let nominal = mode_samples(
                vehicle,
                &condition.reference,
                &nominal_aero,
                settings.fidelity,
            )
            .map_err(|error| MonteCarloError::Nominal {
                condition: condition.name.clone(),
                error,
            })?;
            let bounds = match model {
                SamplingModel::BetweenTables(other) => Some((
                    nominal_aero,
                    derivatives_at(other, condition, settings.policy, "reference table")?,
                )),
                SamplingModel::RelativeBand(band) => Some((
                    scaled(&nominal_aero, 1.0 - band),
                    scaled(&nominal_aero, 1.0 + band),
                )),
                SamplingModel::NodeSigma | SamplingModel::CleanModes(_) => None,
            };
            let condition_seed = settings
                .seed
                .wrapping_add((condition_index as u64).wrapping_mul(0xd1b5_4a32_d192_ed03));
            let outcomes: Vec<Option<Vec<ModeSample>>> = (0..settings.samples)
                .into_par_iter()
                .map(|n| {
                    let mut rng = SampleRng::for_sample(condition_seed, n as u64);
                    let aero = match (&bounds, &owned) {
                        (Some((low, high)), _) => sample_between(low, high, &mut rng),
                        (None, Some(owned)) => {
                            let mut perturbed = owned.clone();
                            match model {
                                SamplingModel::CleanModes(modes) => {
                                    perturb_clean_modes(&mut perturbed, modes, &mut rng).ok()?
                                }
                                _ => perturb_nodes(&mut perturbed, &mut rng).ok()?,
                            }
                            let bytes = perturbed.encode().ok()?;
                            derivatives_at(&bytes, condition, settings.policy, "sample").ok()?
                        }
                        (None, None) => return None,
                    };
                    mode_samples(vehicle, &condition.reference, &aero, settings.fidelity).ok()
                })
                .collect();
            let failed_samples = outcomes.iter().filter(|o| o.is_none()).count();
            let samples: Vec<Vec<ModeSample>> = outcomes.into_iter().flatten().collect();
            Ok(ConditionResult {
                name: condition.name.clone(),
                modes: aggregate(&samples, settings.bins),
                nominal,
                samples,
                failed_samples,
            })
        })
        .collect()
}

fn finite_or_null(x: f64) -> Value {
    if x.is_finite() {
        json!(x)
    } else {
        Value::Null
    }
}

fn summary_json(s: &Summary) -> Value {
    json!({
        "count": s.count,
        "mean": finite_or_null(s.mean),
        "std": finite_or_null(s.std),
        "p05": finite_or_null(s.percentiles[0]),
        "median": finite_or_null(s.percentiles[1]),
        "p95": finite_or_null(s.percentiles[2]),
        "histogram": {
            "lower": finite_or_null(s.histogram.lower),
            "upper": finite_or_null(s.histogram.upper),
            "counts": s.histogram.counts,
        },
    })
}

/// Machine-readable summary of a run (per condition: nominal modes,
/// sample counts and per-mode statistics), for the report directory.
pub fn results_json(results: &[ConditionResult]) -> Value {
    Value::Array(
        results
            .iter()
            .map(|r| {
                json!({
                    "condition": r.name,
                    "samples": r.samples.len(),
                    "failed_samples": r.failed_samples,
                    "nominal": r.nominal.iter().map(|m| json!({
                        "label": m.label.abbreviation(),
                        "re": m.re,
                        "im": m.im,
                        "half_time_s": finite_or_null(m.half_time_s),
                        "damping_ratio": finite_or_null(m.damping_ratio),
                        "natural_frequency_rad_s": m.natural_frequency,
                        "stable": m.stable,
                        "rating": m.rating.name(),
                    })).collect::<Vec<_>>(),
                    "modes": r.modes.iter().map(|m| json!({
                        "mode": m.name(),
                        "label": m.label.abbreviation(),
                        "ordinal": m.ordinal,
                        "samples_with_mode": m.samples_with_mode,
                        "unstable_share": m.unstable_share,
                        "real_part_1_s": summary_json(&m.real_part),
                        "half_time_s": summary_json(&m.half_time_s),
                        "damping_ratio": summary_json(&m.damping_ratio),
                        "natural_frequency_rad_s": summary_json(&m.natural_frequency),
                    })).collect::<Vec<_>>(),
                })
            })
            .collect(),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every finite value lands in a bin (the maximum in the last one);
    /// non-finite values are not counted.
    #[test]
    fn histogram_counts_every_finite_value() {
        let h = Histogram::of(&[0.0, 0.5, 1.0, 1.0, f64::INFINITY, f64::NAN], 4);
        assert_eq!(h.counts, vec![1, 0, 1, 2]);
        assert_eq!((h.lower, h.upper), (0.0, 1.0));
        // Identical values: one valid, non-degenerate range.
        let same = Histogram::of(&[2.0; 5], 3);
        assert!(same.upper > same.lower);
        assert_eq!(same.counts.iter().sum::<u64>(), 5);
    }

    /// Uniform draws stay in [0, 1); generators of different samples
    /// differ, the same (seed, index) repeats.
    #[test]
    fn sample_generators_are_reproducible_and_distinct() {
        let draw = |seed, index| {
            let mut rng = SampleRng::for_sample(seed, index);
            (0..100).map(|_| rng.uniform()).collect::<Vec<_>>()
        };
        let a = draw(1, 0);
        assert_eq!(a, draw(1, 0));
        assert_ne!(a, draw(1, 1));
        assert_ne!(a, draw(2, 0));
        assert!(a.iter().all(|u| (0.0..1.0).contains(u)));
    }

    /// mean_std against the textbook values of {2, 4, 4, 4, 5, 5, 7, 9}:
    /// mean 5, sample variance 32/7.
    #[test]
    fn mean_std_matches_the_textbook_example() {
        let (mean, std, n) = mean_std(&[2.0, 4.0, 4.0, 4.0, 5.0, 5.0, 7.0, 9.0]);
        assert_eq!(n, 8);
        assert!((mean - 5.0).abs() < 1e-15);
        assert!((std - (32.0f64 / 7.0).sqrt()).abs() < 1e-15);
    }
}
