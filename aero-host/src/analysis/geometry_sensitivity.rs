//! Geometry-sensitivity study (issue #18): how much the estimated dimensions
//! of a parametric vehicle move its coefficients and derivatives, and the
//! per-node geometry sigma that follows for the Monte Carlo.
//!
//! Each estimated parameter is moved by its one-sigma uncertainty, one at a
//! time; the perturbed geometry runs the same cases as the baseline (the
//! plan's clean cases at every angle of attack, and the full-model base and
//! sideslip cases at the reference angle of attack) through the same case
//! chain and cache, and the plan's own derivative rules give the
//! coefficients at the reference angle of attack, their alpha derivatives
//! and the beta derivatives. The change per parameter is linear (one-sided)
//! and the parameters are taken as independent, so the geometry sigma is the
//! root sum of squares of the changes.

use crate::chain::ChainRunner;
use crate::derivatives::{condition_derivatives, ConditionDerivatives, ResultIndex};
use crate::geometry::horus::{HorusParams, DEFAULT_TOML};
use crate::montecarlo::OwnedTable;
use crate::plan::{CasePurpose, CaseSpec, Plan};
use crate::sweep::{run_sweep, CaseStatus, CoefficientRecord, SweepOptions};
use serde::{Deserialize, Serialize};
use stab_core::table::{CoefficientSet, Table};
use std::path::{Path, PathBuf};
use std::sync::atomic::AtomicBool;
use std::sync::Arc;

/// The built-in HORUS-2B study (`aero-host/data/studies/horus-2b-geometry.toml`).
pub const BUILTIN_HORUS_STUDY: &str = include_str!("../../data/studies/horus-2b-geometry.toml");

/// Mach numbers closer than this are the same condition.
const MACH_MATCH: f64 = 1e-9;

/// Why a study could not run or be used.
#[derive(Debug, thiserror::Error)]
pub enum StudyError {
    /// The study file is not valid TOML or has unknown or missing fields.
    #[error("{file}: {message}")]
    Parse {
        /// Study file.
        file: String,
        /// Parser message.
        message: String,
    },
    /// A parameter entry cannot be applied to the geometry.
    #[error("parameter {key}: {reason}")]
    Parameter {
        /// Dotted geometry key.
        key: String,
        /// Why.
        reason: String,
    },
    /// The study's plan or its geometry is unusable.
    #[error("plan: {0}")]
    Plan(String),
    /// The sweep of one variant stopped.
    #[error("variant {variant}: {message}")]
    Sweep {
        /// Variant label.
        variant: String,
        /// Message.
        message: String,
    },
    /// A file could not be written.
    #[error("{path}: {source}")]
    Io {
        /// Path.
        path: String,
        /// Cause.
        source: std::io::Error,
    },
    /// The geometry sigma needs every variant at every study Mach number.
    #[error("geometry sigma: {0}")]
    Incomplete(String),
    /// The table to carry the sigma was rejected or could not be encoded.
    #[error("table: {0}")]
    Table(String),
}

/// One estimated parameter and its uncertainty.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct StudyParameter {
    /// Dotted key in the geometry TOML, e.g. `fins.tip_chord`.
    pub key: String,
    /// One standard deviation of the estimate, in the key's unit.
    pub sigma: f64,
    /// The perturbed value is `value + direction * sigma` (+1 or -1; -1
    /// where +sigma would leave the geometry's valid range).
    #[serde(default = "plus_one")]
    pub direction: f64,
    /// Why this sigma (what the estimate was read from).
    pub basis: String,
}

fn plus_one() -> f64 {
    1.0
}

/// A study file.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Study {
    /// Study name.
    pub name: String,
    /// Plan whose settings, conditions and derivative rules the study uses
    /// (relative to the study file; absent: the built-in thesis plan, so the
    /// baseline cases are those of the committed coarse table).
    #[serde(default)]
    pub plan: Option<String>,
    /// Mach numbers studied, each one of the plan's conditions.
    pub mach: Vec<f64>,
    /// The estimated parameters.
    pub parameter: Vec<StudyParameter>,
}

impl Study {
    /// Parses a study; `file` names it in errors.
    pub fn parse(text: &str, file: &str) -> Result<Self, StudyError> {
        let study: Self = toml::from_str(text).map_err(|e| StudyError::Parse {
            file: file.to_owned(),
            message: e.to_string(),
        })?;
        if study.mach.is_empty() || study.parameter.is_empty() {
            return Err(StudyError::Parse {
                file: file.to_owned(),
                message: "mach and [[parameter]] must not be empty".into(),
            });
        }
        for p in &study.parameter {
            if !(p.sigma.is_finite() && p.sigma > 0.0) || p.direction.abs() != 1.0 {
                return Err(StudyError::Parameter {
                    key: p.key.clone(),
                    reason: format!(
                        "sigma = {} must be finite and positive, direction = {} must be +1 or -1",
                        p.sigma, p.direction
                    ),
                });
            }
        }
        Ok(study)
    }
}

/// Options of a study run.
#[derive(Debug, Clone)]
pub struct StudyOptions {
    /// Output directory (cache, variant geometries, report).
    pub out_dir: PathBuf,
    /// Cases in parallel.
    pub jobs: usize,
    /// Read-only case caches (e.g. the committed coarse run, for the baseline).
    pub seed_caches: Vec<PathBuf>,
    /// Show progress bars.
    pub show_progress: bool,
    /// Compute nothing: fail, naming the cases, when a case is in none of
    /// the caches (a reproduction of a committed study).
    pub cached_only: bool,
}

/// The derivatives of one variant at one Mach number.
#[derive(Debug, Clone, Copy, Serialize, Deserialize, PartialEq)]
pub struct StudyDerivatives {
    /// Coefficients at the reference angle of attack.
    pub reference: CoefficientRecord,
    /// d/dalpha there, per rad.
    pub alpha: CoefficientRecord,
    /// d/dbeta there, per rad.
    pub beta: CoefficientRecord,
}

impl StudyDerivatives {
    fn from_condition(d: &ConditionDerivatives) -> Option<Self> {
        Some(Self {
            reference: d.reference,
            alpha: d.alpha?,
            beta: d.beta?,
        })
    }

    fn minus(&self, other: &Self) -> Self {
        Self {
            reference: self.reference.minus(&other.reference),
            alpha: self.alpha.minus(&other.alpha),
            beta: self.beta.minus(&other.beta),
        }
    }

    /// The linear model's coefficients at (alpha, beta), rad.
    fn at(&self, alpha_from_reference: f64, beta: f64) -> [f64; 6] {
        let (r, a, b) = (
            self.reference.to_array(),
            self.alpha.to_array(),
            self.beta.to_array(),
        );
        std::array::from_fn(|c| r[c] + a[c] * alpha_from_reference + b[c] * beta)
    }
}

/// One variant at one Mach number.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct VariantAtMach {
    /// Mach number.
    pub mach: f64,
    /// Derivatives (absent when a needed case failed or did not converge).
    pub derivatives: Option<StudyDerivatives>,
    /// Cases that failed or did not converge.
    pub problems: Vec<String>,
}

/// One geometry variant (the baseline or one parameter moved).
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct VariantResult {
    /// The parameter moved (absent: the baseline).
    pub parameter: Option<StudyParameter>,
    /// Its baseline value and the value run.
    pub values: Option<[f64; 2]>,
    /// Planform area of the variant, m^2.
    pub planform_area_m2: f64,
    /// Per study Mach number.
    pub per_mach: Vec<VariantAtMach>,
}

/// The whole study.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct StudyResult {
    /// Study name.
    pub name: String,
    /// Reference angle of attack of the derivatives, deg.
    pub alpha_reference_deg: f64,
    /// Mach numbers.
    pub mach: Vec<f64>,
    /// The baseline.
    pub baseline: VariantResult,
    /// One per parameter, in the study's order.
    pub variants: Vec<VariantResult>,
    /// Summed case time, s (reused cases included).
    pub case_seconds: f64,
}

impl StudyResult {
    /// The change of each variant from the baseline at study Mach index
    /// `m`, per parameter; errors when one is missing.
    pub fn changes_at(&self, m: usize) -> Result<Vec<StudyDerivatives>, StudyError> {
        let missing = |label: &str| {
            StudyError::Incomplete(format!(
                "{label} has no derivatives at Mach {}",
                self.mach.get(m).copied().unwrap_or(f64::NAN)
            ))
        };
        let base = self
            .baseline
            .per_mach
            .get(m)
            .and_then(|v| v.derivatives)
            .ok_or_else(|| missing("the baseline"))?;
        self.variants
            .iter()
            .map(|v| {
                let label = v.parameter.as_ref().map_or("a variant", |p| p.key.as_str());
                v.per_mach
                    .get(m)
                    .and_then(|x| x.derivatives)
                    .map(|d| d.minus(&base))
                    .ok_or_else(|| missing(label))
            })
            .collect()
    }
}

/// Parses the geometry TOML of `plan` (the built-in HORUS-2B text for
/// `builtin:horus-2b`).
fn base_geometry_text(plan: &Plan) -> Result<String, StudyError> {
    if plan.vehicle.geometry == "builtin:horus-2b" {
        return Ok(DEFAULT_TOML.to_owned());
    }
    let path = plan.base_dir.join(&plan.vehicle.geometry);
    crate::input_file::read_text(&path)
        .map_err(|e| StudyError::Plan(format!("vehicle.geometry {}: {e}", path.display())))
}

/// The geometry TOML with `parameter` moved; returns the text, the
/// baseline value and the validated parameters of the variant.
pub fn perturbed_geometry(
    base: &str,
    parameter: &StudyParameter,
) -> Result<(String, f64, HorusParams), StudyError> {
    let bad = |reason: String| StudyError::Parameter {
        key: parameter.key.clone(),
        reason,
    };
    let mut table: toml::Table =
        toml::from_str(base).map_err(|e| StudyError::Plan(format!("geometry TOML: {e}")))?;
    let (section, field) = parameter
        .key
        .split_once('.')
        .ok_or_else(|| bad("expected section.field".into()))?;
    let slot = table
        .get_mut(section)
        .and_then(|s| s.as_table_mut())
        .and_then(|s| s.get_mut(field))
        .ok_or_else(|| bad("not in the geometry".into()))?;
    let value = match slot {
        toml::Value::Float(v) => *v,
        toml::Value::Integer(v) => *v as f64,
        other => return Err(bad(format!("{other} is not a number"))),
    };
    let moved = value + parameter.direction * parameter.sigma;
    *slot = toml::Value::Float(moved);
    let body = toml::to_string(&table).map_err(|e| bad(e.to_string()))?;
    let text = format!(
        "# Geometry-sensitivity variant: {} = {value} {} {} = {moved}\n{body}",
        parameter.key,
        if parameter.direction > 0.0 { "+" } else { "-" },
        parameter.sigma
    );
    let params = HorusParams::from_toml(&text, &parameter.key).map_err(|e| bad(e.to_string()))?;
    Ok((text, value, params))
}

/// The cases a variant needs: the clean cases at every angle of attack and
/// the full-model base and sideslip cases at the reference angle of attack,
/// at the study's Mach numbers.
pub fn study_cases(plan: &Plan, mach: &[f64]) -> Vec<CaseSpec> {
    let a0 = plan.sweep.alpha_reference_deg;
    plan.cases()
        .into_iter()
        .filter(|c| mach.iter().any(|m| (m - c.mach).abs() < MACH_MATCH))
        .filter(|c| match c.purpose {
            CasePurpose::Clean => true,
            CasePurpose::CleanFull | CasePurpose::Sideslip => (c.alpha_deg - a0).abs() < 1e-9,
            _ => false,
        })
        .collect()
}

/// The plan's condition index of each study Mach number.
fn condition_indices(plan: &Plan, mach: &[f64]) -> Result<Vec<usize>, StudyError> {
    mach.iter()
        .map(|m| {
            plan.conditions
                .iter()
                .position(|c| (c.mach - m).abs() < MACH_MATCH)
                .ok_or_else(|| StudyError::Plan(format!("mach {m} is not a condition of the plan")))
        })
        .collect()
}

/// Runs one variant's cases and reads its derivatives.
fn run_variant(
    plan: &Plan,
    study: &Study,
    label: &str,
    options: &StudyOptions,
) -> Result<(Vec<VariantAtMach>, f64), StudyError> {
    let sweep_error = |message: String| StudyError::Sweep {
        variant: label.to_owned(),
        message,
    };
    let runner = ChainRunner::from_plan(plan).map_err(sweep_error)?;
    let cases = study_cases(plan, &study.mach);
    let sweep_options = SweepOptions {
        jobs: options.jobs,
        cache_dir: crate::pipeline::cache_dir(&options.out_dir),
        seed_caches: options.seed_caches.clone(),
        reuse_older_code: false,
        show_progress: options.show_progress,
        cancel: Arc::new(AtomicBool::new(false)),
    };
    if options.cached_only {
        let missing = crate::sweep::missing_cases(&cases, &runner, &sweep_options)
            .map_err(|e| sweep_error(e.to_string()))?;
        if !missing.is_empty() {
            let labels: Vec<String> = missing.into_iter().map(|m| m.label).collect();
            return Err(sweep_error(format!(
                "{} case(s) in no cache (cached-only run): {}",
                labels.len(),
                labels.join(", ")
            )));
        }
    }
    let (outcomes, _) =
        run_sweep(&cases, &runner, &sweep_options).map_err(|e| sweep_error(e.to_string()))?;
    let case_seconds = outcomes
        .iter()
        .filter_map(|o| o.result.as_ref())
        .map(|r| r.stats.wall_seconds)
        .sum();
    let index = ResultIndex::from_outcomes(&outcomes);
    let com = plan
        .vehicle
        .centers_of_mass
        .first()
        .copied()
        .unwrap_or(plan.reference.moment_reference);
    let per_mach = condition_indices(plan, &study.mach)?
        .into_iter()
        .zip(&study.mach)
        .map(|(condition, &mach)| {
            let problems = outcomes
                .iter()
                .filter(|o| (o.case.mach - mach).abs() < MACH_MATCH)
                .filter_map(|o| match (&o.status, &o.result) {
                    (CaseStatus::Failed(m), _) => Some(format!("{} failed: {m}", o.case.label())),
                    (_, Some(r)) if !r.stats.verdict().converged() => Some(format!(
                        "{}: {}",
                        o.case.label(),
                        r.stats.verdict().summary()
                    )),
                    _ => None,
                })
                .collect();
            VariantAtMach {
                mach,
                derivatives: condition_derivatives(plan, &index, condition, 0, com)
                    .as_ref()
                    .and_then(StudyDerivatives::from_condition),
                problems,
            }
        })
        .collect();
    Ok((per_mach, case_seconds))
}

fn write(path: &Path, bytes: &[u8]) -> Result<(), StudyError> {
    crate::sweep::write_atomic(path, bytes).map_err(|source| StudyError::Io {
        path: path.display().to_string(),
        source,
    })
}

/// Runs the study: the baseline and every parameter variant, each through
/// the plan's case chain (cases cached under `<out>/cache`, so an
/// interrupted study resumes), and writes the report files.
pub fn run_study(
    study: &Study,
    plan: &Plan,
    options: &StudyOptions,
) -> Result<StudyResult, StudyError> {
    let base_text = base_geometry_text(plan)?;
    let base_params = HorusParams::from_toml(&base_text, "study base geometry").map_err(|e| {
        StudyError::Plan(format!("the study needs a parametric HORUS geometry: {e}"))
    })?;
    condition_indices(plan, &study.mach)?;
    // Every variant is built (and validated) before any case runs.
    let variants = study
        .parameter
        .iter()
        .map(|p| perturbed_geometry(&base_text, p).map(|v| (p, v)))
        .collect::<Result<Vec<_>, _>>()?;

    let (per_mach, mut case_seconds) = run_variant(plan, study, "baseline", options)?;
    let baseline = VariantResult {
        parameter: None,
        values: None,
        planform_area_m2: base_params.planform_area(),
        per_mach,
    };
    let variant_dir = options.out_dir.join("variants");
    let mut results = Vec::new();
    for (parameter, (text, value, params)) in variants {
        let path = variant_dir.join(format!("{}.toml", parameter.key));
        write(&path, text.as_bytes())?;
        let mut variant_plan = plan.clone();
        variant_plan.vehicle.geometry = path.display().to_string();
        variant_plan.base_dir = PathBuf::new();
        let (per_mach, seconds) = run_variant(&variant_plan, study, &parameter.key, options)?;
        case_seconds += seconds;
        results.push(VariantResult {
            parameter: Some(parameter.clone()),
            values: Some([value, value + parameter.direction * parameter.sigma]),
            planform_area_m2: params.planform_area(),
            per_mach,
        });
    }
    let result = StudyResult {
        name: study.name.clone(),
        alpha_reference_deg: plan.sweep.alpha_reference_deg,
        mach: study.mach.clone(),
        baseline,
        variants: results,
        case_seconds,
    };
    let json = serde_json::to_vec_pretty(&result).map_err(|e| StudyError::Io {
        path: "geometry-sensitivity.json".into(),
        source: std::io::Error::other(e),
    })?;
    write(&options.out_dir.join("geometry-sensitivity.json"), &json)?;
    write(
        &options.out_dir.join("geometry-sensitivity.md"),
        report_markdown(&result).as_bytes(),
    )?;
    Ok(result)
}

/// The quantities the report tabulates: (heading, which record, coefficient index).
const REPORTED: [(&str, Record, usize); 7] = [
    ("C_L", Record::Reference, 1),
    ("C_m", Record::Reference, 4),
    ("C_L_alpha /rad", Record::Alpha, 1),
    ("C_m_alpha /rad", Record::Alpha, 4),
    ("C_S_beta /rad", Record::Beta, 2),
    ("C_l_beta /rad", Record::Beta, 3),
    ("C_n_beta /rad", Record::Beta, 5),
];

#[derive(Debug, Clone, Copy)]
enum Record {
    Reference,
    Alpha,
    Beta,
}

fn pick(d: &StudyDerivatives, record: Record, coefficient: usize) -> f64 {
    let values = match record {
        Record::Reference => d.reference.to_array(),
        Record::Alpha => d.alpha.to_array(),
        Record::Beta => d.beta.to_array(),
    };
    values.get(coefficient).copied().unwrap_or(f64::NAN)
}

/// The study as Markdown: per Mach number, the baseline, each parameter's
/// change per sigma (and relative to the baseline), and the root sum of
/// squares.
pub fn report_markdown(result: &StudyResult) -> String {
    let mut out = format!(
        "# Geometry sensitivity: {}\n\nEach row moves one estimated parameter by one standard deviation (one-sided); \
         changes are variant minus baseline at alpha = {} deg (derivatives there by the plan's rules). \
         RSS: root sum of squares over the parameters (independent, linear). Case time {:.0} s.\n",
        result.name, result.alpha_reference_deg, result.case_seconds
    );
    let heading: Vec<&str> = REPORTED.iter().map(|r| r.0).collect();
    for (m, mach) in result.mach.iter().enumerate() {
        out.push_str(&format!(
            "\n## Mach {mach}\n\n| parameter | baseline -> run | planform m^2 | {} |\n|---|---|---|{}\n",
            heading.join(" | "),
            "---|".repeat(heading.len())
        ));
        let base = result.baseline.per_mach.get(m).and_then(|v| v.derivatives);
        let row_of = |d: Option<StudyDerivatives>, relative: bool| -> String {
            REPORTED
                .iter()
                .map(|&(_, record, c)| match (d, base) {
                    (Some(d), Some(b)) if relative => {
                        let (x, b) = (pick(&d, record, c), pick(&b, record, c));
                        format!("{x:+.4} ({:+.1} %)", 100.0 * x / b)
                    }
                    (Some(d), _) => format!("{:.4}", pick(&d, record, c)),
                    _ => "-".into(),
                })
                .collect::<Vec<_>>()
                .join(" | ")
        };
        out.push_str(&format!(
            "| baseline | - | {:.2} | {} |\n",
            result.baseline.planform_area_m2,
            row_of(base, false)
        ));
        let mut squares = [[0.0; 6]; 3];
        for v in &result.variants {
            let change = v
                .per_mach
                .get(m)
                .and_then(|x| x.derivatives)
                .zip(base)
                .map(|(d, b)| d.minus(&b));
            if let Some(c) = change {
                for (sum, record) in squares.iter_mut().zip([c.reference, c.alpha, c.beta]) {
                    for (s, x) in sum.iter_mut().zip(record.to_array()) {
                        *s += x * x;
                    }
                }
            }
            let (key, values) = match (&v.parameter, v.values) {
                (Some(p), Some([a, b])) => (p.key.as_str(), format!("{a} -> {b}")),
                _ => ("?", "-".into()),
            };
            out.push_str(&format!(
                "| {key} | {values} | {:+.2} | {} |\n",
                v.planform_area_m2 - result.baseline.planform_area_m2,
                row_of(change, true)
            ));
        }
        let rss = StudyDerivatives {
            reference: CoefficientSet::from_array(squares[0].map(f64::sqrt)),
            alpha: CoefficientSet::from_array(squares[1].map(f64::sqrt)),
            beta: CoefficientSet::from_array(squares[2].map(f64::sqrt)),
        };
        out.push_str(&format!("| **RSS** | | | {} |\n", row_of(Some(rss), true)));
        for v in std::iter::once(&result.baseline).chain(&result.variants) {
            for problem in v
                .per_mach
                .get(m)
                .map(|x| x.problems.as_slice())
                .unwrap_or(&[])
            {
                out.push_str(&format!("\n- problem: {problem}"));
            }
        }
        out.push('\n');
    }
    out.push_str("\n## Parameters\n\n| parameter | sigma | basis |\n|---|---|---|\n");
    for p in result.variants.iter().filter_map(|v| v.parameter.as_ref()) {
        out.push_str(&format!(
            "| {} | {}{} | {} |\n",
            p.key,
            if p.direction < 0.0 { "-" } else { "+" },
            p.sigma,
            p.basis
        ));
    }
    out
}

/// Each variant's change at every clean node of `table`, in storage order
/// (the modes of a correlated Monte Carlo, see
/// [`crate::montecarlo::SamplingModel::CleanModes`]).
///
/// Each node takes the study Mach number nearest its own and the linear
/// model of each variant's change there: the change of the coefficients at
/// the reference angle of attack, plus the change of the alpha derivative
/// times the node's distance from it, plus the change of the beta
/// derivative times the node's sideslip. Nodes below (above) the study's
/// Mach range take its lowest (highest) Mach number: an extrapolation.
pub fn clean_node_changes(
    table: &Table<'_>,
    result: &StudyResult,
) -> Result<Vec<Vec<[f64; 6]>>, StudyError> {
    let changes = (0..result.mach.len())
        .map(|m| result.changes_at(m))
        .collect::<Result<Vec<_>, _>>()?;
    let alpha_reference = result.alpha_reference_deg.to_radians();
    let [mach, alpha, beta] = crate::exports::axis_values(&table.axes().clean);
    let mut nodes = Vec::with_capacity(mach.len() * alpha.len() * beta.len());
    for &m in &mach {
        for &a in &alpha {
            nodes.extend(beta.iter().map(|&b| (m, a, b)));
        }
    }
    Ok((0..result.variants.len())
        .map(|variant| {
            nodes
                .iter()
                .map(|&(m, a, b)| {
                    let nearest = result
                        .mach
                        .iter()
                        .enumerate()
                        .min_by(|x, y| (x.1 - m).abs().total_cmp(&(y.1 - m).abs()))
                        .map_or(0, |(i, _)| i);
                    changes
                        .get(nearest)
                        .and_then(|c| c.get(variant))
                        .map_or([0.0; 6], |c| c.at(a - alpha_reference, b))
                })
                .collect()
        })
        .collect())
}

/// A copy of `table` whose clean grid carries the geometry sigma of
/// `result`: the root sum of squares of [`clean_node_changes`] at each node,
/// combined in quadrature with a sigma the table already has. The
/// control-surface increments and the rate derivatives get no geometry
/// sigma (the study does not deflect or rotate the variants).
pub fn geometry_sigma_table(
    table: &Table<'_>,
    result: &StudyResult,
) -> Result<OwnedTable, StudyError> {
    let mut out = OwnedTable::from_table(table).map_err(|e| StudyError::Table(e.to_string()))?;
    let modes = clean_node_changes(table, result)?;
    let grid = &mut out.clean;
    let mut sigma = grid
        .sigma
        .clone()
        .unwrap_or_else(|| vec![CoefficientSet::default(); grid.values.len()]);
    for (node, slot) in sigma.iter_mut().enumerate() {
        let mut squares = slot.to_array().map(|s| f64::from(s).powi(2));
        for change in modes.iter().filter_map(|m| m.get(node)) {
            for (s, x) in squares.iter_mut().zip(change) {
                *s += x * x;
            }
        }
        *slot = CoefficientSet::from_array(squares.map(|s| s.sqrt() as f32));
    }
    grid.sigma = Some(sigma);
    out.note = format!(
        "{}; clean-grid sigma includes the geometry sigma of study {}",
        out.note, result.name
    );
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parameter(key: &str, sigma: f64) -> StudyParameter {
        StudyParameter {
            key: key.into(),
            sigma,
            direction: 1.0,
            basis: "test".into(),
        }
    }

    #[test]
    fn the_builtin_study_parses_and_every_variant_is_a_valid_geometry() {
        let study = Study::parse(BUILTIN_HORUS_STUDY, "builtin").unwrap();
        for p in &study.parameter {
            let (text, value, params) = perturbed_geometry(DEFAULT_TOML, p).unwrap();
            let base = HorusParams::from_toml(DEFAULT_TOML, "base").unwrap();
            assert_ne!(params, base, "{} did not change the geometry", p.key);
            let (section, field) = p.key.split_once('.').unwrap();
            let moved: toml::Table = toml::from_str(&text).unwrap();
            let now = moved[section][field].as_float().unwrap();
            assert!(
                (now - value - p.direction * p.sigma).abs() < 1e-12,
                "{}",
                p.key
            );
        }
        let plan = Plan::builtin_horus().unwrap();
        condition_indices(&plan, &study.mach).unwrap();
    }

    #[test]
    fn a_parameter_outside_the_geometry_is_named() {
        let e = perturbed_geometry(DEFAULT_TOML, &parameter("fins.colour", 1.0)).unwrap_err();
        assert!(e.to_string().contains("fins.colour"), "{e}");
        let e = perturbed_geometry(DEFAULT_TOML, &parameter("name", 1.0)).unwrap_err();
        assert!(e.to_string().contains("section.field"), "{e}");
        // Beyond the geometry's valid range: the validation message is passed on.
        let e =
            perturbed_geometry(DEFAULT_TOML, &parameter("wing.thickness_ratio", 1.0)).unwrap_err();
        assert!(e.to_string().contains("wing.thickness_ratio"), "{e}");
    }

    #[test]
    fn study_cases_are_the_clean_cases_and_the_sideslip_pair_at_the_reference_alpha() {
        let plan = Plan::builtin_horus().unwrap();
        let cases = study_cases(&plan, &[2.0]);
        let purposes: Vec<(CasePurpose, f64)> =
            cases.iter().map(|c| (c.purpose, c.alpha_deg)).collect();
        assert_eq!(
            purposes,
            vec![
                (CasePurpose::Clean, 5.0),
                (CasePurpose::Clean, 10.0),
                (CasePurpose::CleanFull, 10.0),
                (CasePurpose::Sideslip, 10.0),
                (CasePurpose::Clean, 15.0),
            ]
        );
        assert!(cases.iter().all(|c| c.mach == 2.0));
    }

    fn derivatives(reference: f64, alpha: f64, beta: f64) -> StudyDerivatives {
        StudyDerivatives {
            reference: CoefficientSet::from_array([reference; 6]),
            alpha: CoefficientSet::from_array([alpha; 6]),
            beta: CoefficientSet::from_array([beta; 6]),
        }
    }

    /// Exact arithmetic: two independent parameters whose changes are 3 and 4
    /// at a node give a sigma of 5 there.
    #[test]
    fn the_node_sigma_is_the_root_sum_of_squares_of_the_linear_changes() {
        let at_mach = |d: StudyDerivatives| VariantAtMach {
            mach: 2.0,
            derivatives: Some(d),
            problems: Vec::new(),
        };
        let variant = |d| VariantResult {
            parameter: Some(parameter("fins.top_z", 0.1)),
            values: Some([0.0, 0.1]),
            planform_area_m2: 0.0,
            per_mach: vec![at_mach(d)],
        };
        let result = StudyResult {
            name: "t".into(),
            alpha_reference_deg: 10.0,
            mach: vec![2.0],
            baseline: variant(derivatives(1.0, 1.0, 1.0)),
            variants: vec![
                variant(derivatives(4.0, 1.0, 1.0)),
                variant(derivatives(1.0, 1.0 + 4.0 / 0.1, 1.0)),
            ],
            case_seconds: 0.0,
        };
        let changes = result.changes_at(0).unwrap();
        let alpha_offset = 0.1;
        let values: Vec<f64> = changes.iter().map(|c| c.at(alpha_offset, 0.0)[0]).collect();
        assert_eq!(values, vec![3.0, 4.0]);
        let bytes = std::fs::read(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../tables/horus-2b-thesis.stab"
        ))
        .unwrap();
        let table = Table::parse(&bytes).unwrap();
        let before = OwnedTable::from_table(&table).unwrap();
        let after = geometry_sigma_table(&table, &result).unwrap();
        let grid = &after.clean;
        let sigma = grid.sigma.as_ref().unwrap();
        let (n_alpha, n_beta) = (grid.alpha.len(), grid.third.len());
        for (node, s) in sigma.iter().enumerate() {
            let alpha = grid.alpha[(node / n_beta) % n_alpha];
            let second = 40.0 * (alpha - 10f64.to_radians());
            let old = before
                .clean
                .sigma
                .as_ref()
                .map_or(0.0, |o| f64::from(o[node].drag));
            let expected = (old * old + 9.0 + second * second).sqrt();
            assert!(
                (f64::from(s.drag) - expected).abs() < 1e-5 * expected,
                "node {node}: {} against {expected}",
                s.drag
            );
        }
        assert_eq!(grid.values, before.clean.values, "values are kept");
        assert!(after
            .surfaces
            .iter()
            .flatten()
            .zip(before.surfaces.iter().flatten())
            .all(|(a, b)| a.sigma == b.sigma));
    }
}
