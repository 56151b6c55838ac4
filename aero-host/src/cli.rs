//! Command-line definitions; each subcommand delegates to a library module.

use crate::point::{read_point_file, reference_state, CoefficientsSection, PointError};
use crate::report::{modes_json, modes_text};
use clap::{Args, Parser, Subcommand};
use stab_core::analysis::analyse_point_with;
use stab_core::earth::Planet;
use stab_core::eigen::EigenOptions;
use stab_core::model::ModelFidelity;
use stab_core::table::DomainPolicy;
use std::path::{Path, PathBuf};

/// Stability toolkit for winged re-entry vehicles.
#[derive(Debug, Parser)]
#[command(name = "aero-host", version, about)]
pub struct Cli {
    /// What to do.
    #[command(subcommand)]
    pub command: Command,
}

/// Subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Analyse the dynamic and static stability of one flight condition.
    Modes(ModesArgs),
    /// Analyse stability along a TAEM trajectory from a coefficient table.
    Analyze(AnalyzeArgs),
    /// Mesh a geometry (default: built-in HORUS-2B) with gmsh: MSH, VTU and statistics.
    Mesh(MeshArgs),
    /// Solve one flow case (Euler, then boundary layer): forces.json, surface fields, VTU.
    Solve(SolveArgs),
    /// Run a plan (default: built-in HORUS-2B thesis plan): mesh, Euler and
    /// boundary layer per case, derivatives, tables and stability summary.
    Sweep(SweepArgs),
    /// Compute one case of a plan into the sweep's case cache (what each
    /// task of `sweep --executor slurm` runs).
    Case(CaseArgs),
    /// Monte Carlo sensitivity of the modes along a TAEM trajectory (thesis 7.4).
    Montecarlo(MonteCarloArgs),
    /// Check a coefficient table: how each node was made, invalid nodes and
    /// why, physical sanity checks (exit 1 on an unexplained failure).
    CheckTable(CheckTableArgs),
    /// Rate (damping) derivatives of one `solve` case by rotating-body Euler
    /// runs (docs/damping.md): prints them and a point file's `[damping]`.
    Rates(RatesArgs),
    /// Write the exports of an existing table (CSV, JSON, JSBSim aerodynamics
    /// and aircraft, Tudat files) from the table and its provenance JSON.
    Export(ExportArgs),
    /// Geometry-sensitivity study of a parametric vehicle (default: the
    /// built-in HORUS-2B study): each estimated parameter moved by its sigma,
    /// the change of the coefficients and derivatives, and optionally a copy
    /// of a table carrying the geometry sigma for `montecarlo --node-sigma`.
    GeometrySensitivity(GeometrySensitivityArgs),
    /// Compare a table's clean coefficients with measured data (a CSV of
    /// tests/data/validation): points, differences and plots.
    Compare(CompareArgs),
    /// What one plan case costs: computed from scratch once per flux scheme
    /// and thread count (iterations, attempts, residual drop, wall time,
    /// speed-ups); a measurement, written to `<out>/bench.md` and `.json`.
    Bench(BenchArgs),
}

/// `aero-host bench`.
#[derive(Debug, Args)]
pub struct BenchArgs {
    /// Plan TOML (default: the built-in HORUS-2B thesis plan).
    #[arg(long)]
    pub plan: Option<PathBuf>,
    /// Override the plan's mesh level (coarse, medium, fine).
    #[arg(long)]
    pub level: Option<String>,
    /// The case's index in the plan's case list (0-based).
    #[arg(long)]
    pub index: usize,
    /// Flux schemes, comma-separated: plan (the plan's own), roe, roe_hlle,
    /// hllc, ausm_plus_up.
    #[arg(long, value_delimiter = ',', default_value = "plan")]
    pub flux: Vec<String>,
    /// Thread counts, comma-separated.
    #[arg(long, value_delimiter = ',', default_value = "1,2", value_parser = clap::value_parser!(u64).range(1..))]
    pub threads: Vec<u64>,
    /// Directory of the runs and of bench.md / bench.json.
    #[arg(long, default_value = "bench")]
    pub out: PathBuf,
    /// No progress lines.
    #[arg(long)]
    pub quiet: bool,
}

/// `aero-host compare`.
#[derive(Debug, Args)]
pub struct CompareArgs {
    /// stab-core coefficient table.
    #[arg(long)]
    pub table: PathBuf,
    /// Measured CSV: columns mach, alpha_deg and any of c_l, c_d, c_m, c_n, c_a.
    #[arg(long)]
    pub measured: PathBuf,
    /// Half width of a quantity's measured band, e.g. `c_l=0.01`; repeatable.
    #[arg(long = "band", value_parser = parse_band)]
    pub bands: Vec<(crate::analysis::measured_comparison::Quantity, f64)>,
    /// Largest distance between a measured Mach number and the table's Mach node used.
    #[arg(long, default_value_t = 0.05)]
    pub mach_tolerance: f64,
    /// Output directory: comparison.md, comparison.json, one PNG per quantity and Mach.
    #[arg(long)]
    pub out: PathBuf,
    /// Name of the computed data in titles (default: the table's file stem).
    #[arg(long)]
    pub label: Option<String>,
    /// Length unit of a slope file's centre of pressure, m (the body
    /// diameter or calibre); needed when it has an x_cp column.
    #[arg(long)]
    pub length_m: Option<f64>,
}

fn parse_band(text: &str) -> Result<(crate::analysis::measured_comparison::Quantity, f64), String> {
    use crate::analysis::measured_comparison::Quantity;
    let (name, value) = text
        .split_once('=')
        .ok_or_else(|| format!("{text:?}: expected quantity=half-width, e.g. c_l=0.01"))?;
    let quantity = Quantity::from_column(name.trim())
        .ok_or_else(|| format!("{name:?}: the quantity must be one of c_l, c_d, c_m, c_n, c_a"))?;
    let band: f64 = value
        .trim()
        .parse()
        .ok()
        .filter(|b: &f64| b.is_finite() && *b >= 0.0)
        .ok_or_else(|| format!("{value:?}: the band must be a finite number >= 0"))?;
    Ok((quantity, band))
}

/// `aero-host geometry-sensitivity`.
#[derive(Debug, Args)]
pub struct GeometrySensitivityArgs {
    /// Study TOML (default: the built-in HORUS-2B study).
    #[arg(long)]
    pub study: Option<PathBuf>,
    /// Output directory: cache/, variants/, geometry-sensitivity.{md,json}.
    #[arg(long, default_value = "out-geometry")]
    pub out: PathBuf,
    /// Cases computed at the same time.
    #[arg(long, default_value_t = 2)]
    pub jobs: usize,
    /// Also reuse finished cases from this read-only case cache
    /// (e.g. tables/horus-2b-thesis-cases for the baseline); repeatable.
    #[arg(long = "seed-cache")]
    pub seed_caches: Vec<PathBuf>,
    /// Table whose clean grid gets the geometry sigma (with --write-sigma).
    #[arg(long, requires = "write_sigma")]
    pub table: Option<PathBuf>,
    /// Where to write the copy of --table carrying the geometry sigma.
    #[arg(long, requires = "table")]
    pub write_sigma: Option<PathBuf>,
    /// Compute nothing: every case must be in the caches (reproduces a
    /// committed study; fails naming the missing cases).
    #[arg(long)]
    pub cached_only: bool,
    /// No progress bars.
    #[arg(long)]
    pub quiet: bool,
}

/// `aero-host export`.
#[derive(Debug, Args)]
pub struct ExportArgs {
    /// stab-core coefficient table.
    pub table: PathBuf,
    /// The sweep's provenance JSON of the table (default:
    /// `<table stem>.provenance.json` beside it).
    #[arg(long)]
    pub provenance: Option<PathBuf>,
    /// Centre of mass of the JSBSim aircraft x,y,z in the mesh frame, m
    /// (default: the plan's first centre of mass).
    #[arg(long, allow_hyphen_values = true, value_parser = parse_point3)]
    pub center_of_mass: Option<[f64; 3]>,
    /// Output directory (default: `<table stem>-exports` beside the table).
    #[arg(long)]
    pub out: Option<PathBuf>,
}

/// `aero-host rates`.
#[derive(Debug, Args)]
pub struct RatesArgs {
    /// `solve` case file (TOML); its `[rotation]`, if any, is replaced.
    #[arg(long)]
    pub case: PathBuf,
    /// Axes to run: pitch (q), roll (p), yaw (r). Roll and yaw need a full
    /// model (`geometry.full = true`).
    #[arg(long, value_enum, value_delimiter = ',', default_values_t = [RateAxisArg::Pitch, RateAxisArg::Roll, RateAxisArg::Yaw])]
    pub axes: Vec<RateAxisArg>,
    /// Non-dimensional rate step of the central differences (q c/2V, p b/2V, r b/2V).
    #[arg(long, default_value_t = 0.005)]
    pub step: f64,
    /// Print JSON instead of text.
    #[arg(long)]
    pub json: bool,
}

/// `--axes` of `rates`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum RateAxisArg {
    /// Pitch rate q.
    Pitch,
    /// Roll rate p.
    Roll,
    /// Yaw rate r.
    Yaw,
}

impl From<RateAxisArg> for crate::production::rates::RateAxis {
    fn from(axis: RateAxisArg) -> Self {
        match axis {
            RateAxisArg::Pitch => Self::Pitch,
            RateAxisArg::Roll => Self::Roll,
            RateAxisArg::Yaw => Self::Yaw,
        }
    }
}

/// Runs `rates` and returns the text to print.
pub fn run_rates(args: &RatesArgs) -> Result<String, CliError> {
    let axes: Vec<crate::production::rates::RateAxis> =
        args.axes.iter().map(|&a| a.into()).collect();
    let name = args.case.display().to_string();
    let derivatives =
        crate::production::rates::rate_derivatives_of_case_file(&args.case, &axes, args.step)
            .map_err(|message| CliError::Analysis {
                path: name.clone(),
                message,
            })?;
    let damping = derivatives.damping_section();
    if args.json {
        let doc = serde_json::json!({
            "case": name,
            "step": args.step,
            "side_force_axis": "+y_a (tables' convention); the damping section uses -y_a",
            "rate_derivatives": derivatives,
            "damping": damping,
        });
        return Ok(serde_json::to_string_pretty(&doc).unwrap_or_default());
    }
    let mut text = format!(
        "rate derivatives of {name} (central differences, step {} in q c/2V, p b/2V, r b/2V; pressure only; C_S along +y_a)\n",
        args.step
    );
    let rows = [
        ("C_L_q", derivatives.C_L_q),
        ("C_m_q", derivatives.C_m_q),
        ("C_D_q", derivatives.C_D_q),
        ("C_S_p", derivatives.C_S_p),
        ("C_l_p", derivatives.C_l_p),
        ("C_n_p", derivatives.C_n_p),
        ("C_S_r", derivatives.C_S_r),
        ("C_l_r", derivatives.C_l_r),
        ("C_n_r", derivatives.C_n_r),
    ];
    for (label, value) in rows {
        if let Some(value) = value {
            text.push_str(&format!("  {label:6} {value:+.5}\n"));
        }
    }
    text.push_str("\n# for a point file of `modes` (side force along -y_a, as cs_beta):\n");
    text.push_str(
        &toml::to_string(&toml::Table::try_from(damping).unwrap_or_default())
            .map(|t| format!("[damping]\n{t}"))
            .unwrap_or_default(),
    );
    Ok(text)
}

/// `aero-host check-table`.
#[derive(Debug, Args)]
pub struct CheckTableArgs {
    /// stab-core coefficient table.
    pub table: PathBuf,
    /// The table's provenance JSON (default: `<table stem>.provenance.json`
    /// beside it, if present), which says how each node was made.
    #[arg(long)]
    pub provenance: Option<PathBuf>,
    /// Print the report as JSON instead of Markdown.
    #[arg(long)]
    pub json: bool,
}

/// `aero-host montecarlo`.
#[derive(Debug, Args)]
pub struct MonteCarloArgs {
    /// stab-core coefficient table.
    #[arg(long)]
    pub table: PathBuf,
    /// Sample every derivative uniformly between the table and this reference table.
    #[arg(long, conflicts_with_all = ["node_sigma", "relative_band"])]
    pub reference: Option<PathBuf>,
    /// Perturb every table node with the table's own per-node sigma.
    #[arg(long, conflicts_with = "relative_band")]
    pub node_sigma: bool,
    /// Move the clean grid by the correlated modes of a geometry-sensitivity
    /// study (its geometry-sensitivity.json): one N(0, 1) weight per
    /// parameter and sample.
    #[arg(long, conflicts_with_all = ["reference", "node_sigma", "relative_band"])]
    pub geometry_study: Option<PathBuf>,
    /// Sample every derivative uniformly within +-this fraction of its value.
    #[arg(long)]
    pub relative_band: Option<f64>,
    /// Trajectory CSV (mach,altitude_m,alpha_deg,gamma_deg,sigma_deg); default: built-in TAEM.
    #[arg(long)]
    pub trajectory: Option<PathBuf>,
    /// Only the trajectory points at these Mach numbers (nearest point each).
    #[arg(long, value_delimiter = ',')]
    pub mach: Vec<f64>,
    /// Centre of mass x,y,z in the mesh frame, m, e.g. `14.03,0,-0.2`
    /// (default: the table's moment reference).
    #[arg(long, allow_hyphen_values = true, value_parser = parse_point3)]
    pub center_of_mass: Option<[f64; 3]>,
    /// Samples per point (at least 1).
    #[arg(long, default_value_t = 1000, value_parser = clap::value_parser!(u64).range(1..=10_000_000))]
    pub samples: u64,
    /// Seed (same seed, same results, whatever the thread count).
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Histogram bins.
    #[arg(long, default_value_t = 30)]
    pub bins: usize,
    /// Output directory: montecarlo.json, montecarlo.md, histograms (SVG).
    #[arg(long, default_value = "montecarlo-out")]
    pub out: PathBuf,
    /// With --reference: also write the table with the per-node sigma
    /// |table - reference| / sqrt(12) to this file.
    #[arg(long, requires = "reference")]
    pub write_sigma: Option<PathBuf>,
    /// Which terms the linear model of each sample carries. The default is
    /// the thesis's own model, as in its Monte Carlo (7.4); `damped` adds the
    /// table's rate derivatives (kept at their nominal values in every
    /// sample), as `analyze` and `modes` do by default.
    #[arg(long, value_enum, default_value_t = FidelityArg::Thesis)]
    pub fidelity: FidelityArg,
}

/// `aero-host solve`.
#[derive(Debug, Args)]
pub struct SolveArgs {
    /// Case file (schema in `aero_host::case`).
    #[arg(long)]
    pub case: PathBuf,
    /// Skip the boundary layer.
    #[arg(long)]
    pub inviscid_only: bool,
    /// Apply the sweep's retry policy: a run that ends without converging is
    /// repeated with twice the iterations, half the largest CFL number and
    /// hot nodes held at first order, then also with the limiter frozen
    /// (docs/euler.md); without it the case's settings run once.
    #[arg(long)]
    pub retry: bool,
    /// No progress lines.
    #[arg(long)]
    pub quiet: bool,
}

/// `aero-host mesh`.
#[derive(Debug, Args)]
pub struct MeshArgs {
    /// Geometry TOML (HORUS parameters or a verification body); default built-in HORUS-2B.
    #[arg(long)]
    pub geometry: Option<PathBuf>,
    /// Deflections in degrees, e.g. `body_flap=-20,elevon_left=5`.
    #[arg(long, default_value = "", allow_hyphen_values = true)]
    pub deflect: String,
    /// Mesh level: coarse, medium or fine.
    #[arg(long, default_value = "coarse")]
    pub level: String,
    /// Mesh the full model instead of the half model.
    #[arg(long)]
    pub full: bool,
    /// Size a shock-enclosing domain for this supersonic Mach number.
    #[arg(long, value_parser = parse_mach)]
    pub mach: Option<f64>,
    /// Output directory.
    #[arg(long)]
    pub out: PathBuf,
}

/// `aero-host sweep`.
#[derive(Debug, Args)]
pub struct SweepArgs {
    /// Plan TOML (default: the built-in HORUS-2B thesis plan).
    #[arg(long)]
    pub plan: Option<PathBuf>,
    /// Cases computed at the same time.
    #[arg(long, default_value_t = 2)]
    pub jobs: usize,
    /// Output directory: cache/, tables/, report/.
    #[arg(long, default_value = "out")]
    pub out: PathBuf,
    /// Override the plan's mesh level (coarse, medium, fine).
    #[arg(long)]
    pub level: Option<String>,
    /// Also reuse finished cases from this read-only case cache (a directory
    /// holding cases/<key>.json, such as a committed partial production
    /// run); repeatable.
    #[arg(long = "seed-cache")]
    pub seed_caches: Vec<PathBuf>,
    /// Also reuse seed-cache cases that an earlier code version made from
    /// otherwise identical inputs (reassembles a committed production run
    /// under today's table rules; the provenance names the version).
    #[arg(long, requires = "seed_caches")]
    pub reuse_older_code: bool,
    /// No progress bars.
    #[arg(long)]
    pub quiet: bool,
    /// Where the cases that need computing run: this machine, or one Slurm
    /// job array (one case per task; see docs/slurm.md).
    #[arg(long, value_enum, default_value_t = ExecutorArg::Local)]
    pub executor: ExecutorArg,
    /// Slurm partition of the job array (default: the cluster's default).
    #[arg(long)]
    pub partition: Option<String>,
    /// At most this many Slurm tasks at once (the array's %N throttle).
    #[arg(long, value_parser = clap::value_parser!(u64).range(1..))]
    pub max_concurrent: Option<u64>,
    /// Time limit of each Slurm task (a Slurm time: MM, HH:MM:SS, D-HH);
    /// default from the mesh level.
    #[arg(long)]
    pub time_per_case: Option<String>,
    /// Seconds between two polls of the Slurm queue.
    #[arg(long, default_value_t = 15.0)]
    pub poll_seconds: f64,
}

/// `--executor`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum ExecutorArg {
    /// This machine, `--jobs` cases at a time.
    Local,
    /// One Slurm job array; the tables are assembled here afterwards.
    Slurm,
}

/// `aero-host case`.
#[derive(Debug, Args)]
pub struct CaseArgs {
    /// Plan TOML (default: the built-in HORUS-2B thesis plan).
    #[arg(long)]
    pub plan: Option<PathBuf>,
    /// Override the plan's mesh level (coarse, medium, fine).
    #[arg(long)]
    pub level: Option<String>,
    /// The case's index in the plan's case list (0-based).
    #[arg(long)]
    pub index: Option<usize>,
    /// The case's cache key; with --index, checked to be that case's key.
    #[arg(long)]
    pub key: Option<String>,
    /// Output directory whose cache/ receives the case.
    #[arg(long, default_value = "out")]
    pub out: PathBuf,
    /// Threads of the case (default: the CPUs this process may use).
    #[arg(long, value_parser = clap::value_parser!(u64).range(1..))]
    pub threads: Option<u64>,
    /// No progress bars.
    #[arg(long)]
    pub quiet: bool,
}

/// `aero-host analyze`.
#[derive(Debug, Args)]
pub struct AnalyzeArgs {
    /// stab-core coefficient table.
    #[arg(long)]
    pub table: PathBuf,
    /// Trajectory CSV (mach,altitude_m,alpha_deg,gamma_deg,sigma_deg); default: built-in TAEM.
    #[arg(long)]
    pub trajectory: Option<PathBuf>,
    /// Centre of mass x,y,z in the mesh frame, m, e.g. `14.03,0,-0.2`
    /// (default: the table's moment reference).
    #[arg(long, allow_hyphen_values = true, value_parser = parse_point3)]
    pub center_of_mass: Option<[f64; 3]>,
    /// Body-flap deflection, deg.
    #[arg(long, default_value_t = -20.0, allow_hyphen_values = true)]
    pub body_flap_deg: f64,
    /// Do not trim the elevon (use zero deflection).
    #[arg(long)]
    pub no_trim: bool,
    /// Zero the Mach derivatives (thesis 7.3.4).
    #[arg(long)]
    pub neglect_mach: bool,
    /// Altitude offset applied to every point, m.
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    pub altitude_offset: f64,
    /// Out-of-domain policy for table queries.
    #[arg(long, value_enum, default_value_t = DomainArg::Clamp)]
    pub domain: DomainArg,
    /// Print JSON instead of the table.
    #[arg(long)]
    pub json: bool,
    /// Which terms the linear model carries (`thesis` for the thesis's own
    /// equations).
    #[arg(long, value_enum, default_value_t = FidelityArg::Damped)]
    pub fidelity: FidelityArg,
}

/// `aero-host modes`.
#[derive(Debug, Args)]
pub struct ModesArgs {
    /// Point file (TOML: [vehicle], [condition], [coefficients]).
    #[arg(long)]
    pub input: PathBuf,
    /// Print one JSON object instead of the table.
    #[arg(long)]
    pub json: bool,
    /// Take the coefficients from this stab-core table instead of [coefficients].
    #[arg(long)]
    pub table: Option<PathBuf>,
    /// Out-of-domain policy for table queries.
    #[arg(long, value_enum, default_value_t = DomainArg::Error)]
    pub domain: DomainArg,
    /// Which terms the linear model carries (`thesis` reproduces thesis
    /// Table 6.8).
    #[arg(long, value_enum, default_value_t = FidelityArg::Damped)]
    pub fidelity: FidelityArg,
}

/// `--fidelity`: stab-core's `ModelFidelity`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum FidelityArg {
    /// Exactly the thesis equations and Appendix A (errata fixed): no
    /// reference-rate terms, no aerodynamic damping.
    Thesis,
    /// Thesis plus the first-order reference-rate terms of banked flight.
    ReferenceRates,
    /// Reference-rate terms plus the rate (damping) derivatives, where the
    /// point file or table has them (the most faithful; default).
    Damped,
}

impl From<FidelityArg> for ModelFidelity {
    fn from(f: FidelityArg) -> Self {
        match f {
            FidelityArg::Thesis => ModelFidelity::Thesis,
            FidelityArg::ReferenceRates => ModelFidelity::WithReferenceRateTerms,
            FidelityArg::Damped => ModelFidelity::WithReferenceRatesAndDamping,
        }
    }
}

/// `--domain`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum DomainArg {
    /// Reject queries outside the table.
    Error,
    /// Clamp to the edge and flag.
    Clamp,
    /// Extrapolate linearly and flag.
    Extrapolate,
}

impl From<DomainArg> for DomainPolicy {
    fn from(d: DomainArg) -> Self {
        match d {
            DomainArg::Error => DomainPolicy::Error,
            DomainArg::Clamp => DomainPolicy::ClampAndFlag,
            DomainArg::Extrapolate => DomainPolicy::ExtrapolateAndFlag,
        }
    }
}

/// Errors of the command layer.
#[derive(Debug, thiserror::Error)]
pub enum CliError {
    /// Bad point file.
    #[error(transparent)]
    Point(#[from] PointError),
    /// The command ran but some requested results are missing (or, for
    /// `check-table`, the table has unexplained quality failures): `output`
    /// is still printed, the exit status is non-zero.
    #[error("{message}")]
    Incomplete {
        /// What was produced.
        output: String,
        /// What is missing.
        message: String,
    },
    /// Analysis failure.
    #[error("{path}: {message}")]
    Analysis {
        /// Input file.
        path: String,
        /// What failed.
        message: String,
    },
    /// Writing a streamed output failed (a closed pipe, a full disk).
    #[error("writing the output: {0}")]
    Output(std::io::Error),
}

/// The six looked-up coefficients as JSON (`moments_about` names the
/// moment reference).
/// Where the moments of a `modes` look-up are taken, as said in its output.
pub fn moments_about(point: &crate::point::PointFile) -> &'static str {
    if point.vehicle.center_of_mass.is_some() {
        "vehicle.center_of_mass"
    } else {
        "the table's moment reference point"
    }
}

/// The document `modes --json` prints: the analysis, the model fidelity
/// and, for a table look-up, what was looked up.
pub fn modes_document(
    analysis: &stab_core::analysis::PointAnalysis<f64>,
    fidelity: ModelFidelity,
    looked_up: Option<&crate::tables::LookedUp>,
    derivatives: &stab_core::model::AeroDerivatives<f64>,
    moments_about: &str,
) -> serde_json::Value {
    let mut doc = modes_json(analysis);
    if let Some(object) = doc.as_object_mut() {
        object.insert("model_fidelity".to_string(), fidelity.name().into());
        if let Some(looked_up) = looked_up {
            object.insert(
                "table_lookup".to_string(),
                serde_json::Value::String(looked_up.note.clone()),
            );
            object.insert(
                "table_coefficients".to_string(),
                table_coefficients_json(looked_up, moments_about),
            );
            object.insert(
                "table_derivatives".to_string(),
                serde_json::to_value(CoefficientsSection::from_derivatives(derivatives))
                    .unwrap_or_default(),
            );
        }
    }
    doc
}

fn table_coefficients_json(
    looked_up: &crate::tables::LookedUp,
    moments_about: &str,
) -> serde_json::Value {
    let c = looked_up.coefficients;
    serde_json::json!({
        "C_D": c.drag,
        "C_L": c.lift,
        "C_S": c.side,
        "C_l": c.roll,
        "C_m": c.pitch,
        "C_n": c.yaw,
        "side_force_axis": "+y_a (table convention)",
        "moments_about": moments_about,
    })
}

/// The looked-up coefficients and the derivatives as a `[coefficients]`
/// section that a point file reads back unchanged.
fn table_coefficients_text(
    looked_up: &crate::tables::LookedUp,
    derivatives: &stab_core::model::AeroDerivatives<f64>,
    moments_about: &str,
) -> String {
    let c = looked_up.coefficients;
    let section = CoefficientsSection::from_derivatives(derivatives);
    let toml_text = toml::to_string(&section).unwrap_or_default();
    // A table with a rate grid also supplies the rate derivatives; without
    // them the pasted section would give an undamped model.
    let damping_text = crate::point::DampingSection::from_derivatives(derivatives)
        .and_then(|damping| toml::to_string(&damping).ok())
        .map(|text| format!("[damping]\n{text}"))
        .unwrap_or_default();
    format!(
        "table coefficients (C_S along +y_a; moments about {moments_about}):\n  \
         C_D {:.6}  C_L {:.6}  C_S {:.6}  C_l {:.6}  C_m {:.6}  C_n {:.6}\n\
         looked-up derivatives as a point-file section (per rad; cs_beta, cs_p and cs_r with the side force along -y_a, as the model uses it):\n\
         [coefficients]\n{toml_text}{damping_text}",
        c.drag, c.lift, c.side, c.roll, c.pitch, c.yaw
    )
}

/// Runs `export`: prints the files written.
pub fn run_export(args: &ExportArgs) -> Result<String, CliError> {
    let provenance = args
        .provenance
        .clone()
        .unwrap_or_else(|| args.table.with_extension("provenance.json"));
    let out = args.out.clone().unwrap_or_else(|| {
        let stem = args
            .table
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_default();
        args.table.with_file_name(format!("{stem}-exports"))
    });
    let written = crate::exports::export_from_files(&crate::exports::ExportRequest {
        table: &args.table,
        provenance: &provenance,
        out_dir: &out,
        center_of_mass: args.center_of_mass,
    })
    .map_err(|e| CliError::Analysis {
        path: args.table.display().to_string(),
        message: e.to_string(),
    })?;
    let mut lines = vec![
        written.csv.display().to_string(),
        written.json.display().to_string(),
        written.jsbsim.display().to_string(),
        written.jsbsim_metrics.display().to_string(),
    ];
    lines.extend(
        written
            .jsbsim_aircraft
            .iter()
            .map(|p| p.display().to_string()),
    );
    lines.extend(written.tudat_files.iter().map(|p| p.display().to_string()));
    Ok(lines.join("\n"))
}

/// Runs `check-table`.
pub fn run_check_table(args: &CheckTableArgs) -> Result<String, CliError> {
    let name = args.table.display().to_string();
    let io = |path: &Path| {
        let path = path.display().to_string();
        move |source| PointError::Io { path, source }
    };
    let bytes = std::fs::read(&args.table).map_err(io(&args.table))?;
    let analysis = |message: String| CliError::Analysis {
        path: name.clone(),
        message,
    };
    let table = stab_core::table::Table::parse(&bytes).map_err(|e| analysis(e.to_string()))?;
    let provenance_path = match &args.provenance {
        Some(path) => Some(path.clone()),
        None => {
            let sibling = args.table.with_extension("provenance.json");
            sibling.exists().then_some(sibling)
        }
    };
    let (origins, explanations) = match &provenance_path {
        Some(path) => {
            let (origins, explanations) = read_provenance_notes(path)?;
            (Some(origins), explanations)
        }
        None => (None, Default::default()),
    };
    let mut report = crate::production::quality::check_decoded_table(&table, origins.as_ref())
        .map_err(|e| analysis(e.to_string()))?;
    report.explain(&explanations);
    let output = if args.json {
        serde_json::to_string_pretty(&report).map_err(|e| analysis(e.to_string()))?
    } else {
        crate::production::quality::to_markdown(&report, &name)
    };
    match report.unexplained() {
        0 => Ok(output),
        n => Err(CliError::Incomplete {
            output,
            message: format!("{name}: {n} unexplained table-quality failure(s)"),
        }),
    }
}

/// Node origins and quality explanations of a provenance file.
type ProvenanceNotes = (
    crate::production::quality::NodeOrigins,
    std::collections::BTreeMap<String, String>,
);

/// The `nodes` (empty for tables made before node origins were recorded)
/// and `quality_explanations` (check name to reason) of a provenance file.
fn read_provenance_notes(path: &Path) -> Result<ProvenanceNotes, CliError> {
    let name = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|source| PointError::Io {
        path: name.clone(),
        source,
    })?;
    let value: serde_json::Value = serde_json::from_str(&text).map_err(|e| CliError::Analysis {
        path: name.clone(),
        message: e.to_string(),
    })?;
    let field = |key: &str| value.get(key).cloned();
    let parse_error = |key: &str, e: serde_json::Error| CliError::Analysis {
        path: name.clone(),
        message: format!("{key}: {e}"),
    };
    let origins = match field("nodes") {
        Some(v) => serde_json::from_value(v).map_err(|e| parse_error("nodes", e))?,
        None => Default::default(),
    };
    let explanations = match field("quality_explanations") {
        Some(v) => serde_json::from_value(v).map_err(|e| parse_error("quality_explanations", e))?,
        None => Default::default(),
    };
    Ok((origins, explanations))
}

/// Runs `modes` and returns the text to print.
pub fn run_modes(args: &ModesArgs) -> Result<String, CliError> {
    let name = args.input.display().to_string();
    let point = read_point_file(&args.input)?;
    let reference = reference_state(&point.condition, &name)?;
    let table_bytes = match &args.table {
        Some(path) => Some(
            crate::input_file::read_bounded(path, crate::input_file::MAX_BINARY_INPUT_BYTES)
                .map_err(|source| PointError::Io {
                    path: path.display().to_string(),
                    source,
                })?,
        ),
        None => None,
    };
    let table = table_bytes.as_deref().map(|b| (b, args.domain.into()));
    let (derivatives, looked_up) = crate::tables::point_derivatives(
        &point, &name, &reference, table,
    )
    .map_err(|e| match e {
        crate::tables::PointDerivativesError::Point(e) => CliError::Point(e),
        crate::tables::PointDerivativesError::Lookup(e) => CliError::Analysis {
            path: args
                .table
                .as_ref()
                .map(|p| p.display().to_string())
                .unwrap_or_default(),
            message: e.to_string(),
        },
    })?;
    let moments_about = moments_about(&point);
    let fidelity = ModelFidelity::from(args.fidelity);
    let analysis = analyse_point_with(
        &point.vehicle.to_vehicle(),
        &reference,
        &derivatives,
        &Planet::earth(),
        &EigenOptions::default(),
        fidelity,
    )
    .map_err(|e| CliError::Analysis {
        path: name.clone(),
        message: analysis_failure_text(&e),
    })?;
    check_finite_modes(&analysis).map_err(|message| CliError::Analysis {
        path: name.clone(),
        message,
    })?;
    Ok(if args.json {
        let doc = modes_document(
            &analysis,
            fidelity,
            looked_up.as_ref(),
            &derivatives,
            moments_about,
        );
        serde_json::to_string_pretty(&doc).unwrap_or_default()
    } else {
        let mut text = format!("model fidelity: {}\n", fidelity.name());
        text.push_str(&modes_text(&analysis));
        if let Some(looked_up) = &looked_up {
            text.push_str(&looked_up.note);
            text.push('\n');
            text.push_str(&table_coefficients_text(
                looked_up,
                &derivatives,
                moments_about,
            ));
        }
        text
    })
}

/// An overflowed linear model (NaN or inf entries) fails in the
/// eigen-decomposition's input check; say what that means for the user.
fn analysis_failure_text(error: &stab_core::analysis::AnalysisError) -> String {
    match error {
        stab_core::analysis::AnalysisError::Eigen(stab_core::eigen::EigenError::NonFiniteInput) => {
            format!("{error}: the linear model overflowed; the vehicle, condition or coefficients are outside any physical range")
        }
        _ => error.to_string(),
    }
}

/// Largest eigenvalue magnitude accepted, 1/s: rigid-body modes of a
/// flight vehicle are far slower than 1e4 rad/s, so a larger one means
/// inputs outside any physical range.
pub const MAX_EIGENVALUE_MAGNITUDE: f64 = 1e4;

/// Extreme inputs (C_D 1e300, mass 1e-300) overflow the linear model to
/// huge, inf or NaN eigenvalues, which print as `inf` (null in JSON): an error.
pub fn check_finite_modes(
    analysis: &stab_core::analysis::PointAnalysis<f64>,
) -> Result<(), String> {
    let physical = |c: &stab_core::modes::MotionCharacteristics<f64>| {
        c.natural_frequency <= MAX_EIGENVALUE_MAGNITUDE && c.re.is_finite() && c.im.is_finite()
    };
    match analysis
        .modes
        .iter()
        .find(|m| !physical(&m.characteristics))
    {
        Some(mode) => Err(format!(
            "the {} eigenvalue {:e} {:+e}i is not finite or above {MAX_EIGENVALUE_MAGNITUDE:e} 1/s: the vehicle, condition or coefficients are outside any physical range",
            mode.label.abbreviation(),
            mode.characteristics.re,
            mode.characteristics.im
        )),
        None => Ok(()),
    }
}

/// Runs `analyze` and returns the text to print.
pub fn run_analyze(args: &AnalyzeArgs) -> Result<String, CliError> {
    let report = analyze_report(args)?;
    let output = if args.json {
        serde_json::to_string_pretty(&crate::report::trajectory_json(&report)).unwrap_or_default()
    } else {
        crate::report::trajectory_text(&report)
    };
    incomplete_unless(output, failed_points(&report))
}

/// Runs `analyze --json` writing the document to `out` point by point
/// (bounded memory however long the trajectory); an `Incomplete` error
/// carries no output, since it is already written.
pub fn run_analyze_json_to(
    args: &AnalyzeArgs,
    out: &mut dyn std::io::Write,
) -> Result<(), CliError> {
    let report = analyze_report(args)?;
    crate::report::write_trajectory_json(&report, &mut *out)
        .map_err(std::io::Error::from)
        .and_then(|()| writeln!(out))
        .map_err(CliError::Output)?;
    incomplete_unless(String::new(), failed_points(&report)).map(drop)
}

/// The trajectory analysis `analyze` asks for.
fn analyze_report(args: &AnalyzeArgs) -> Result<crate::trajectory::TrajectoryReport, CliError> {
    use crate::trajectory::analyse_trajectory;
    let table_name = args.table.display().to_string();
    let bytes = read_bytes(&args.table)?;
    let table = stab_core::table::Table::parse(&bytes).map_err(|e| CliError::Analysis {
        path: table_name.clone(),
        message: format!("table rejected: {e}"),
    })?;
    let points = read_trajectory(args.trajectory.as_deref())?;
    let mut settings = trajectory_settings(args.center_of_mass);
    settings.body_flap_deg = args.body_flap_deg;
    settings.trim_elevon = !args.no_trim;
    settings.neglect_mach = args.neglect_mach;
    settings.altitude_offset = args.altitude_offset;
    settings.policy = args.domain.into();
    settings.fidelity = args.fidelity.into();
    Ok(analyse_trajectory(&table, &points, &settings))
}

/// How many trajectory points failed, or None when all were analysed.
fn failed_points(report: &crate::trajectory::TrajectoryReport) -> Option<String> {
    let failed = report.points.iter().filter(|p| p.is_err()).count();
    (failed > 0).then(|| {
        format!(
            "{failed} of {} trajectory points could not be analysed (see the point failed lines)",
            report.points.len()
        )
    })
}

/// Runs `solve` and returns forces.json's content.
pub fn run_solve_command(args: &SolveArgs) -> Result<String, CliError> {
    let bar = indicatif::ProgressBar::new_spinner();
    if args.quiet {
        bar.set_draw_target(indicatif::ProgressDrawTarget::hidden());
    }
    let mut progress = |m: &str| {
        bar.set_message(m.to_string());
        bar.tick();
    };
    let options = crate::case::SolveOptions {
        inviscid_only: args.inviscid_only,
        retry: args.retry,
    };
    let summary =
        crate::case::solve_case_file(&args.case, options, &mut progress).map_err(|message| {
            CliError::Analysis {
                path: args.case.display().to_string(),
                message,
            }
        })?;
    bar.finish_and_clear();
    Ok(format!(
        "{}\nwritten to {}",
        serde_json::to_string_pretty(&summary.forces).unwrap_or_default(),
        summary.directory.display()
    ))
}

/// Runs `mesh` and returns the statistics (JSON) to print.
pub fn run_mesh_command(args: &MeshArgs) -> Result<String, CliError> {
    use crate::mesh::job::{run_mesh_job, MeshRequest};
    let fail = |message: String| CliError::Analysis {
        path: "mesh".into(),
        message,
    };
    let supersonic = args.mach.filter(|m| *m > 1.0);
    let request = MeshRequest::from_args(
        args.geometry.as_deref(),
        &args.deflect,
        &args.level,
        args.full,
        supersonic,
    )
    .map_err(|e| fail(e.to_string()))?;
    crate::interfaces::system_needs::ensure_gmsh().map_err(|e| fail(e.to_string()))?;
    let report = run_mesh_job(&request, &args.out).map_err(|e| fail(e.to_string()))?;
    serde_json::to_string_pretty(&report).map_err(|e| fail(e.to_string()))
}

fn analysis(path: &str, message: String) -> CliError {
    CliError::Analysis {
        path: path.to_string(),
        message,
    }
}

/// The plan of `--plan` (or the built-in one) with `--level` applied: the
/// plan, its text and its name for messages.
fn load_plan(
    plan: Option<&Path>,
    level: Option<&str>,
) -> Result<(crate::plan::Plan, String, String), CliError> {
    use crate::plan::{Plan, BUILTIN_HORUS_PLAN};
    let (mut plan, text, name) = match plan {
        Some(path) => {
            let name = path.display().to_string();
            let text = read_text_file(path)?;
            (
                Plan::read(path).map_err(|e| analysis(&name, e.to_string()))?,
                text,
                name,
            )
        }
        None => (
            Plan::builtin_horus().map_err(|e| analysis("builtin", e.to_string()))?,
            BUILTIN_HORUS_PLAN.to_string(),
            "builtin:horus-2b-thesis".to_string(),
        ),
    };
    if let Some(level) = level {
        plan.mesh.level = crate::mesh::job::MeshLevel::parse(level)
            .map_err(|e| analysis("--level", e.to_string()))?;
    }
    Ok((plan, text, name))
}

/// Runs `case` and returns its one-line summary.
pub fn run_case_command(args: &CaseArgs) -> Result<String, CliError> {
    let (plan, _, name) = load_plan(args.plan.as_deref(), args.level.as_deref())?;
    let selection = crate::pipeline::CaseSelection {
        index: args.index,
        key: args.key.clone(),
    };
    let threads = args
        .threads
        .map(|t| usize::try_from(t).unwrap_or(usize::MAX))
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, usize::from));
    let (index, outcome) =
        crate::pipeline::run_case(&plan, &args.out, &selection, threads, !args.quiet)
            .map_err(|m| analysis(&name, m))?;
    let label = outcome.case.label();
    let cache = crate::pipeline::cache_dir(&args.out);
    let summary = format!(
        "case {index} {label} key {}: {:?}",
        outcome.key, outcome.status
    );
    match &outcome.status {
        crate::sweep::CaseStatus::Failed(message) => Err(CliError::Incomplete {
            output: summary,
            message: format!(
                "case {index} {label} failed (log in {}): {message}",
                cache.join("failed").display()
            ),
        }),
        _ => Ok(format!(
            "{summary}, stored in {}",
            cache
                .join("cases")
                .join(format!("{}.json", outcome.key))
                .display()
        )),
    }
}

/// The executor a sweep's arguments ask for.
fn executor(
    args: &SweepArgs,
    plan: &crate::plan::Plan,
) -> Result<crate::production::executor::Executor, CliError> {
    use crate::production::executor::{slurm, Executor};
    let slurm_only = [
        ("--partition", args.partition.is_some()),
        ("--max-concurrent", args.max_concurrent.is_some()),
        ("--time-per-case", args.time_per_case.is_some()),
    ];
    match args.executor {
        ExecutorArg::Local => match slurm_only.iter().find(|(_, given)| *given) {
            Some((flag, _)) => Err(analysis(flag, "needs --executor slurm".into())),
            None => Ok(Executor::Local),
        },
        ExecutorArg::Slurm => {
            // Both go into `#SBATCH` lines of the job script.
            for (flag, value) in [
                ("--partition", &args.partition),
                ("--time-per-case", &args.time_per_case),
            ] {
                if let Some(v) = value.as_deref().filter(|v| {
                    v.is_empty() || v.chars().any(|c| c.is_whitespace() || c.is_control())
                }) {
                    return Err(analysis(
                        flag,
                        format!("`{v}`: must be one word without spaces"),
                    ));
                }
            }
            if !(args.poll_seconds.is_finite() && args.poll_seconds > 0.0) {
                return Err(analysis(
                    "--poll-seconds",
                    format!("{}: must be a positive number", args.poll_seconds),
                ));
            }
            let absolute = |path: &Path, what: &str| {
                std::path::absolute(path)
                    .map_err(|e| analysis(what, format!("{}: {e}", path.display())))
            };
            let program = std::env::current_exe()
                .map_err(|e| analysis("aero-host", format!("own path: {e}")))?;
            Ok(Executor::Slurm(slurm::SlurmSettings {
                partition: args.partition.clone(),
                max_concurrent: args
                    .max_concurrent
                    .map(|n| usize::try_from(n).unwrap_or(usize::MAX)),
                time_per_case: args.time_per_case.clone(),
                poll_interval: std::time::Duration::from_secs_f64(args.poll_seconds),
                job_name: plan.name.clone(),
                level: plan.mesh.level,
                task: slurm::TaskCommand {
                    program,
                    plan: args
                        .plan
                        .as_deref()
                        .map(|p| absolute(p, "--plan"))
                        .transpose()?,
                    level: args.level.clone(),
                },
            }))
        }
    }
}

/// Runs `sweep` and returns the summary to print.
pub fn run_sweep_command(args: &SweepArgs) -> Result<String, CliError> {
    let (plan, text, name) = load_plan(args.plan.as_deref(), args.level.as_deref())?;
    if let Some(missing) = args.seed_caches.iter().find(|d| !d.is_dir()) {
        return Err(analysis(
            "--seed-cache",
            format!("{} is not a directory", missing.display()),
        ));
    }
    let options = crate::pipeline::JobOptions {
        out_dir: args.out.clone(),
        jobs: args.jobs,
        seed_caches: args.seed_caches.clone(),
        reuse_older_code: args.reuse_older_code,
        show_progress: !args.quiet,
        executor: executor(args, &plan)?,
    };
    let report =
        crate::pipeline::run_job(&plan, &text, &options).map_err(|m| analysis(&name, m))?;
    let mut out = crate::report::trajectory_text(&report.trajectory);
    out.push_str(&format!(
        "\nplan {name}: {} cases computed, {} reused, {} failed in {:.0} s (case time {:.0} s summed over every case, reused ones included)\ntable: {}\nreport: {}\n",
        report.counts.computed,
        report.counts.reused,
        report.counts.failed,
        report.seconds,
        report.case_seconds,
        report.table_path.display(),
        report.report_dir.display()
    ));
    for (label, message) in &report.failures {
        out.push_str(&format!("FAILED {label}: {message}\n"));
    }
    for (label, verdict) in &report.unconverged {
        out.push_str(&format!(
            "NOT CONVERGED {label}: {verdict} (its table nodes are invalid)\n"
        ));
    }
    out.push_str(&format!(
        "table quality: {} of {} nodes valid, {} check failure(s), {} unexplained (report/table-quality.md)\n",
        report.quality.nodes_valid,
        report.quality.nodes_total,
        report.quality.failures.len(),
        report.quality.unexplained()
    ));
    incomplete_unless(out, sweep_shortfall(&report, &args.out))
}

/// What a sweep left undone, or None when every case succeeded.
fn sweep_shortfall(
    report: &crate::pipeline::JobReport,
    out_dir: &std::path::Path,
) -> Option<String> {
    let c = &report.counts;
    let missing = c.failed + c.cancelled;
    (missing > 0).then(|| {
        format!(
            "{missing} of {} cases failed or were not run; the table and report were written to {} and the outputs in {} were left as they were",
            missing + c.computed + c.reused,
            out_dir.join(crate::pipeline::INCOMPLETE_DIR).display(),
            out_dir.display()
        )
    })
}

/// `Ok(output)`, or [`CliError::Incomplete`] carrying it when something
/// requested is missing (the command then exits non-zero).
fn incomplete_unless(output: String, shortfall: Option<String>) -> Result<String, CliError> {
    match shortfall {
        None => Ok(output),
        Some(message) => Err(CliError::Incomplete { output, message }),
    }
}

/// HORUS trajectory settings with moments about `--center-of-mass` when given.
fn trajectory_settings(center_of_mass: Option<[f64; 3]>) -> crate::trajectory::TrajectorySettings {
    let mut settings = crate::trajectory::TrajectorySettings::horus();
    if let Some(point) = center_of_mass {
        settings.moments = stab_core::coefficients::MomentReference::CenterOfMass(point);
    }
    settings
}

/// `x,y,z` (finite numbers, m).
pub fn parse_point3(text: &str) -> Result<[f64; 3], String> {
    let values: Vec<f64> = text
        .split(',')
        .map(|v| v.trim().parse::<f64>().ok().filter(|x| x.is_finite()))
        .collect::<Option<_>>()
        .ok_or_else(|| format!("`{text}`: expected three finite numbers x,y,z"))?;
    <[f64; 3]>::try_from(values)
        .map_err(|v| format!("`{text}`: expected three numbers x,y,z, got {}", v.len()))
}

/// A finite, positive Mach number.
pub fn parse_mach(text: &str) -> Result<f64, String> {
    match text.trim().parse::<f64>() {
        Ok(m) if m.is_finite() && m > 0.0 && m <= crate::trajectory::MAX_TRAJECTORY_MACH => Ok(m),
        _ => Err(format!(
            "`{text}`: Mach must be a number in (0, {}]",
            crate::trajectory::MAX_TRAJECTORY_MACH
        )),
    }
}

/// A text input file, its I/O error naming the path.
fn read_text_file(path: &std::path::Path) -> Result<String, CliError> {
    crate::input_file::read_text(path).map_err(|source| {
        CliError::Point(PointError::Io {
            path: path.display().to_string(),
            source,
        })
    })
}

fn read_bytes(path: &std::path::Path) -> Result<Vec<u8>, CliError> {
    crate::input_file::read_bounded(path, crate::input_file::MAX_BINARY_INPUT_BYTES).map_err(
        |source| {
            CliError::Point(PointError::Io {
                path: path.display().to_string(),
                source,
            })
        },
    )
}

fn read_trajectory(
    path: Option<&std::path::Path>,
) -> Result<Vec<crate::trajectory::TrajectoryPoint>, CliError> {
    use crate::trajectory::{parse_trajectory, BUILTIN_TAEM};
    let (text, file) = match path {
        Some(path) => (read_text_file(path)?, path.display().to_string()),
        None => (
            BUILTIN_TAEM.to_string(),
            "builtin:taem-trajectory.csv".to_string(),
        ),
    };
    parse_trajectory(&text, &file).map_err(|e| CliError::Analysis {
        path: file,
        message: e.to_string(),
    })
}

/// Runs `montecarlo` and returns the summary table to print.
pub fn run_monte_carlo_command(args: &MonteCarloArgs) -> Result<String, CliError> {
    use crate::montecarlo::{run, sigma_between_tables, MonteCarloSettings, SamplingModel};
    use crate::trajectory::{monte_carlo_condition, points_nearest};
    let table_name = args.table.display().to_string();
    let fail = |path: &str, message: String| CliError::Analysis {
        path: path.to_string(),
        message,
    };
    let bytes = read_bytes(&args.table)?;
    let table = stab_core::table::Table::parse(&bytes)
        .map_err(|e| fail(&table_name, format!("table rejected: {e}")))?;
    if args.write_sigma.is_some() && args.reference.is_none() {
        return Err(fail(
            "--write-sigma",
            "needs --reference (the sigma is |table - reference| / sqrt(12))".into(),
        ));
    }
    let reference = args.reference.as_deref().map(read_bytes).transpose()?;
    let modes = match &args.geometry_study {
        Some(path) => {
            let name = path.display().to_string();
            let text = read_text_file(path)?;
            let study: crate::analysis::geometry_sensitivity::StudyResult =
                serde_json::from_str(&text).map_err(|e| fail(&name, e.to_string()))?;
            Some(
                crate::analysis::geometry_sensitivity::clean_node_changes(&table, &study)
                    .map_err(|e| fail(&name, e.to_string()))?,
            )
        }
        None => None,
    };
    let model = match (&modes, &reference, args.node_sigma, args.relative_band) {
        (Some(modes), _, _, _) => SamplingModel::CleanModes(modes),
        (None, Some(other), _, _) => SamplingModel::BetweenTables(other),
        (None, None, true, _) => SamplingModel::NodeSigma,
        (None, None, false, Some(band)) => SamplingModel::RelativeBand(band),
        (None, None, false, None) => {
            return Err(fail(
                "montecarlo",
                "choose a sampling model: --reference FILE, --node-sigma, --geometry-study FILE or --relative-band F"
                    .into(),
            ))
        }
    };
    let mut points = read_trajectory(args.trajectory.as_deref())?;
    if !args.mach.is_empty() {
        points = points_nearest(&points, &args.mach);
    }
    let settings = trajectory_settings(args.center_of_mass);
    let conditions = points
        .iter()
        .map(|point| monte_carlo_condition(&table, point, &settings))
        .collect::<Result<Vec<_>, _>>()
        .map_err(|m| fail(&table_name, m))?;
    let run_settings = MonteCarloSettings {
        samples: usize::try_from(args.samples).unwrap_or(usize::MAX),
        seed: args.seed,
        bins: args.bins.max(1),
        policy: settings.policy,
        fidelity: args.fidelity.into(),
    };
    let results = run(&bytes, model, &settings.vehicle, &conditions, &run_settings)
        .map_err(|e| fail(&table_name, e.to_string()))?;
    let summary = crate::pipeline::write_monte_carlo_report(&args.out, &results, &model.describe())
        .map_err(|m| fail(&args.out.display().to_string(), m))?;
    let mut out = summary;
    if let (Some(path), Some(other)) = (&args.write_sigma, &reference) {
        let other_name = args
            .reference
            .as_ref()
            .map(|p| p.display().to_string())
            .unwrap_or_default();
        let other_table = stab_core::table::Table::parse(other)
            .map_err(|e| fail(&other_name, format!("table rejected: {e}")))?;
        let with_sigma = sigma_between_tables(&table, &other_table)
            .and_then(|t| {
                t.encode()
                    .map_err(|error| crate::montecarlo::MonteCarloError::Table {
                        what: "table with sigma".into(),
                        error,
                    })
            })
            .map_err(|e| fail(&other_name, e.to_string()))?;
        crate::sweep::write_atomic(path, &with_sigma)
            .map_err(|e| fail(&path.display().to_string(), e.to_string()))?;
        out.push_str(&format!("table with per-node sigma: {}\n", path.display()));
    }
    out.push_str(&format!(
        "report: {}\n",
        args.out.join("README.md").display()
    ));
    Ok(out)
}

/// Dispatches a parsed command line.
/// Runs the command and writes its output to `out`: `analyze --json` as
/// it is made, every other command's text when it is done. An `Incomplete`
/// error's output is written too and left empty in the error.
pub fn run_to(cli: &Cli, out: &mut dyn std::io::Write) -> Result<(), CliError> {
    let text = match &cli.command {
        Command::Analyze(args) if args.json => return run_analyze_json_to(args, out),
        _ => run(cli),
    };
    let (text, shortfall) = match text {
        Ok(text) => (text, None),
        Err(CliError::Incomplete { output, message }) => (output, Some(message)),
        Err(e) => return Err(e),
    };
    writeln!(out, "{text}").map_err(CliError::Output)?;
    match shortfall {
        None => Ok(()),
        Some(message) => Err(CliError::Incomplete {
            output: String::new(),
            message,
        }),
    }
}

/// Runs the command and returns the text to print.
pub fn run(cli: &Cli) -> Result<String, CliError> {
    match &cli.command {
        Command::Modes(args) => run_modes(args),
        Command::Analyze(args) => run_analyze(args),
        Command::Sweep(args) => run_sweep_command(args),
        Command::Case(args) => run_case_command(args),
        Command::Mesh(args) => run_mesh_command(args),
        Command::Solve(args) => run_solve_command(args),
        Command::Montecarlo(args) => run_monte_carlo_command(args),
        Command::CheckTable(args) => run_check_table(args),
        Command::Rates(args) => run_rates(args),
        Command::Export(args) => run_export(args),
        Command::GeometrySensitivity(args) => run_geometry_sensitivity(args),
        Command::Compare(args) => run_compare(args),
        Command::Bench(args) => run_bench(args),
    }
}

/// Runs `bench`, writes `bench.md` and `bench.json` into `--out` and
/// returns the table.
pub fn run_bench(args: &BenchArgs) -> Result<String, CliError> {
    let (plan, _, name) = load_plan(args.plan.as_deref(), args.level.as_deref())?;
    crate::interfaces::system_needs::ensure_gmsh().map_err(|e| analysis(&name, e.to_string()))?;
    let selection = crate::pipeline::CaseSelection {
        index: Some(args.index),
        key: None,
    };
    let quiet = args.quiet;
    let mut progress = |line: &str| {
        if !quiet {
            eprintln!("bench: {line}");
        }
    };
    let threads: Vec<usize> = args
        .threads
        .iter()
        .map(|&t| usize::try_from(t).unwrap_or(usize::MAX))
        .collect();
    let report = crate::production::bench::bench_case(
        &plan,
        &selection,
        &args.flux,
        &threads,
        &args.out,
        &mut progress,
    )
    .map_err(|m| analysis(&name, m))?;
    let markdown = report.markdown();
    let json = serde_json::to_string_pretty(&report).map_err(|e| analysis(&name, e.to_string()))?;
    for (file, bytes) in [
        ("bench.md", markdown.as_bytes()),
        ("bench.json", json.as_bytes()),
    ] {
        let path = args.out.join(file);
        crate::sweep::write_atomic(&path, bytes).map_err(|e| CliError::Analysis {
            path: path.display().to_string(),
            message: e.to_string(),
        })?;
    }
    Ok(markdown)
}

/// Runs `compare` and returns the summary to print.
pub fn run_compare(args: &CompareArgs) -> Result<String, CliError> {
    use crate::analysis::measured_comparison::{
        compare, read_measured, table_curves, write_comparison,
    };
    let table_name = args.table.display().to_string();
    let measured_name = args.measured.display().to_string();
    let bytes = read_bytes(&args.table)?;
    let table = stab_core::table::Table::parse(&bytes)
        .map_err(|e| analysis(&table_name, format!("table rejected: {e}")))?;
    let text = read_text_file(&args.measured)?;
    if crate::analysis::measured_comparison::is_slope_file(&text) {
        return run_compare_slopes(args, &table, &text);
    }
    let measured = read_measured(&text, &measured_name).map_err(|e| CliError::Analysis {
        path: "--measured".into(),
        message: e.to_string(),
    })?;
    let curves = table_curves(&table).map_err(|e| analysis(&table_name, e.to_string()))?;
    let compared = compare(&curves, &measured, &args.bands, args.mach_tolerance);
    let (label, source) = compare_names(args);
    let written = write_comparison(&args.out, &curves, &compared, &label, &source)
        .map_err(|e| analysis(&args.out.display().to_string(), e.to_string()))?;
    let outside = measured.len() - compared.len();
    let off_band = compared
        .iter()
        .filter(|c| c.inside_band() == Some(false))
        .count();
    let mut out = format!(
        "{} measured points compared ({} outside the Mach tolerance {}, {} outside the table's alpha range); {} outside their band\n",
        compared.len(),
        outside,
        args.mach_tolerance,
        compared.iter().filter(|c| c.computed.is_none()).count(),
        off_band
    );
    for path in written {
        out.push_str(&format!("wrote {}\n", path.display()));
    }
    Ok(out)
}

/// The names `compare` puts in titles: the computed data's (`--label`, else
/// the table's file stem) and the measured file's stem.
fn compare_names(args: &CompareArgs) -> (String, String) {
    let stem = |p: &Path| {
        p.file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_default()
    };
    let label = args.label.clone().unwrap_or_else(|| stem(&args.table));
    (label, stem(&args.measured))
}

/// `compare` on a slope file: slopes and centre of pressure against Mach.
fn run_compare_slopes(
    args: &CompareArgs,
    table: &stab_core::table::Table<'_>,
    text: &str,
) -> Result<String, CliError> {
    use crate::analysis::measured_comparison::{
        compare_slopes, read_measured_slopes, table_curves, table_slopes, write_slope_comparison,
        Slope,
    };
    let table_name = args.table.display().to_string();
    let measured_name = args.measured.display().to_string();
    let measured = read_measured_slopes(text, &measured_name).map_err(|e| CliError::Analysis {
        path: "--measured".into(),
        message: e.to_string(),
    })?;
    let wants_length = measured.iter().any(|m| {
        matches!(
            m.slope,
            Slope::CentreOfPressureD | Slope::CentreOfPressureCal
        )
    });
    let length_m = match args.length_m {
        Some(l) if l.is_finite() && l > 0.0 => l,
        Some(l) => return Err(analysis("--length-m", format!("{l}: must be a positive length"))),
        None if wants_length => {
            return Err(analysis(
                "--length-m",
                format!("{measured_name} has a centre of pressure: give its length unit (body diameter) in m"),
            ))
        }
        None => 1.0,
    };
    let curves = table_curves(table).map_err(|e| analysis(&table_name, e.to_string()))?;
    let slopes = table_slopes(table, &curves, length_m);
    let (label, source) = compare_names(args);
    let (markdown, charts) = compare_slopes(&slopes, &measured, &label, &source);
    let written = write_slope_comparison(&args.out, &markdown, &charts)
        .map_err(|e| analysis(&args.out.display().to_string(), e.to_string()))?;
    let mut out = markdown;
    for path in written {
        out.push_str(&format!("wrote {}\n", path.display()));
    }
    Ok(out)
}

/// Runs `geometry-sensitivity` and returns the summary to print.
pub fn run_geometry_sensitivity(args: &GeometrySensitivityArgs) -> Result<String, CliError> {
    use crate::analysis::geometry_sensitivity::{
        geometry_sigma_table, report_markdown, run_study, Study, StudyOptions, BUILTIN_HORUS_STUDY,
    };
    let (study_text, study_name, study_dir) = match &args.study {
        Some(path) => (
            read_text_file(path)?,
            path.display().to_string(),
            path.parent().map(Path::to_path_buf).unwrap_or_default(),
        ),
        None => (
            BUILTIN_HORUS_STUDY.to_string(),
            "builtin:horus-2b-geometry".to_string(),
            PathBuf::new(),
        ),
    };
    let study =
        Study::parse(&study_text, &study_name).map_err(|e| analysis(&study_name, e.to_string()))?;
    let plan_path = study.plan.as_ref().map(|p| study_dir.join(p));
    let (plan, _, _) = load_plan(plan_path.as_deref(), None)?;
    if let Some(missing) = args.seed_caches.iter().find(|d| !d.is_dir()) {
        return Err(analysis(
            "--seed-cache",
            format!("{} is not a directory", missing.display()),
        ));
    }
    let options = StudyOptions {
        out_dir: args.out.clone(),
        jobs: args.jobs,
        seed_caches: args.seed_caches.clone(),
        show_progress: !args.quiet,
        cached_only: args.cached_only,
    };
    let result =
        run_study(&study, &plan, &options).map_err(|e| analysis(&study_name, e.to_string()))?;
    let mut out = report_markdown(&result);
    if let (Some(table_path), Some(sigma_path)) = (&args.table, &args.write_sigma) {
        let table_name = table_path.display().to_string();
        let bytes = read_bytes(table_path)?;
        let table = stab_core::table::Table::parse(&bytes)
            .map_err(|e| analysis(&table_name, format!("table rejected: {e}")))?;
        let encoded = geometry_sigma_table(&table, &result)
            .map_err(|e| analysis(&table_name, e.to_string()))?
            .encode()
            .map_err(|e| analysis(&table_name, format!("table with sigma: {e}")))?;
        crate::sweep::write_atomic(sigma_path, &encoded)
            .map_err(|e| analysis(&sigma_path.display().to_string(), e.to_string()))?;
        out.push_str(&format!(
            "\ntable with the geometry sigma: {}\n",
            sigma_path.display()
        ));
    }
    out.push_str(&format!(
        "\nreport: {}\n",
        args.out.join("geometry-sensitivity.md").display()
    ));
    Ok(out)
}
