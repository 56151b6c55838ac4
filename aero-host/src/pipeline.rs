//! The main job: a plan through the sweep to derivatives, coefficient tables
//! (with provenance) and the stability summary along the TAEM trajectory.

use crate::chain::{ChainRunner, CHAIN_VERSION};
use crate::derivatives::{all_derivatives, ConditionDerivatives, ResultIndex};
use crate::plan::Plan;
use crate::production::executor::{run_cases, Executor};
use crate::production::quality::{grid_name, to_markdown, NodeOrigins, QualityReport};
use crate::sweep::{
    cache_key, run_one_case, write_atomic, CaseOutcome, CaseRunner, CaseStatus, SweepCounts,
    SweepOptions,
};
use crate::tables::{assemble_grids, encode_table, utc_date_today};
use crate::trajectory::{
    analyse_trajectory, parse_trajectory, TrajectoryReport, TrajectorySettings, BUILTIN_TAEM,
};
use serde_json::json;
use sha2::{Digest, Sha256};
use stab_core::coefficients::MomentReference;
use stab_core::model::ModelFidelity;
use stab_core::model::{MassProperties, ReferenceGeometry, Vehicle};
use stab_core::table::{GridId, Table};
use std::path::{Path, PathBuf};
use std::sync::atomic::AtomicBool;
use std::sync::Arc;
use std::time::Instant;

/// Options of the main job.
#[derive(Debug, Clone)]
pub struct JobOptions {
    /// Output directory (cache, tables, report).
    pub out_dir: PathBuf,
    /// Cases in parallel.
    pub jobs: usize,
    /// Read-only case caches to reuse results from (see
    /// [`SweepOptions::seed_caches`]).
    pub seed_caches: Vec<PathBuf>,
    /// Reuse seed-cache cases made by another code version (see
    /// [`SweepOptions::reuse_older_code`]).
    pub reuse_older_code: bool,
    /// Show progress bars.
    pub show_progress: bool,
    /// Where the cases that need computing run (this machine, or a Slurm
    /// job array); the tables are assembled here either way.
    pub executor: Executor,
}

/// The case cache of an output directory (`<out>/cache`), shared by the
/// sweep, `aero-host case` and the Slurm executor's tasks.
pub fn cache_dir(out_dir: &Path) -> PathBuf {
    out_dir.join("cache")
}

/// What the main job produced.
#[derive(Debug)]
pub struct JobReport {
    /// Case counts.
    pub counts: SweepCounts,
    /// Failed cases: label and message.
    pub failures: Vec<(String, String)>,
    /// Cases whose flow solution did not converge under the retry policy:
    /// label and verdict (their table nodes are invalid).
    pub unconverged: Vec<(String, String)>,
    /// Quality of the written table.
    pub quality: QualityReport,
    /// Written table.
    pub table_path: PathBuf,
    /// Written report directory.
    pub report_dir: PathBuf,
    /// Derivatives per condition, altitude and centre of mass.
    pub derivatives: Vec<ConditionDerivatives>,
    /// Trajectory analysis at the first centre of mass.
    pub trajectory: TrajectoryReport,
    /// Wall time, s.
    pub seconds: f64,
    /// Sum of the cases' own wall times, s, including cases reused from
    /// earlier (possibly interrupted) runs: the cost of the whole plan when
    /// it was computed in several sittings. With `jobs` cases at a time the
    /// run takes about this divided by `jobs`.
    pub case_seconds: f64,
}

/// Runs the whole job with the thesis's flow chain.
pub fn run_job(plan: &Plan, plan_text: &str, options: &JobOptions) -> Result<JobReport, String> {
    let runner = ChainRunner::from_plan(plan)?;
    run_job_with(plan, plan_text, options, &runner)
}

/// Runs the whole job with `runner` computing the cases (the chain, or a
/// stand-in for tests of everything downstream of the flow solvers).
pub fn run_job_with(
    plan: &Plan,
    plan_text: &str,
    options: &JobOptions,
    runner: &dyn CaseRunner,
) -> Result<JobReport, String> {
    let started = Instant::now();
    check_table_axes(plan)?;
    let _lock = OutputLock::acquire(&options.out_dir)?;
    let cases = plan.cases();
    let sweep_options = SweepOptions {
        jobs: options.jobs,
        cache_dir: cache_dir(&options.out_dir),
        seed_caches: options.seed_caches.clone(),
        reuse_older_code: options.reuse_older_code,
        show_progress: options.show_progress,
        cancel: Arc::new(AtomicBool::new(false)),
    };
    let (outcomes, counts) =
        run_cases(&options.executor, &cases, runner, &sweep_options).map_err(|e| e.to_string())?;
    let failures: Vec<(String, String)> = outcomes
        .iter()
        .filter_map(|o| match &o.status {
            CaseStatus::Failed(message) => Some((o.case.label(), message.clone())),
            _ => None,
        })
        .collect();
    let unconverged = unconverged_cases(&outcomes);
    let index = ResultIndex::from_outcomes(&outcomes);
    let derivatives = all_derivatives(plan, &index);
    let grids = assemble_grids(plan, &index);
    let origins = node_origins(&grids);

    let mut hasher = Sha256::new();
    hasher.update(plan_text.as_bytes());
    hasher.update(CHAIN_VERSION.as_bytes());
    // `--level` overrides the plan text: without it the coarse and medium
    // tables of one plan carried the same input hash.
    hasher.update(format!("mesh level {:?}", plan.mesh.level).as_bytes());
    let input_hash: [u8; 32] = hasher.finalize().into();
    let older_code = older_code_cases(&outcomes);
    let note = format!(
        "plan {}; {} cases, {} failed, {} not converged (their nodes invalid), {} made by an older code version",
        plan.name,
        cases.len(),
        failures.len(),
        unconverged.len(),
        older_code.len()
    );
    let bytes = encode_table(
        plan,
        &grids,
        CHAIN_VERSION,
        input_hash,
        &utc_date_today(),
        &note,
    )
    .map_err(|e| e.to_string())?;
    let (tables_dir, report_dir) = output_dirs(&options.out_dir, failures.len() + counts.cancelled);
    let table_path = tables_dir.join(format!("{}.stab", plan.name));
    write_atomic(&table_path, &bytes).map_err(|e| format!("{}: {e}", table_path.display()))?;
    let seconds = started.elapsed().as_secs_f64();
    let case_seconds: f64 = outcomes
        .iter()
        .filter_map(|o| o.result.as_ref())
        .map(|r| r.stats.wall_seconds)
        .sum();
    let case_stats: Vec<_> = outcomes
        .iter()
        .map(|o| {
            json!({
                "case": o.case.label(),
                "status": format!("{:?}", o.status),
                "convergence": o.result.as_ref().map(|r| r.stats.verdict().summary()),
                "stats": o.result.as_ref().map(|r| &r.stats),
            })
        })
        .collect();
    let table = Table::parse(&bytes).map_err(|e| format!("written table does not parse: {e}"))?;
    let quality = crate::production::quality::check_decoded_table(&table, Some(&origins))
        .map_err(|e| format!("written table: {e}"))?;
    let provenance = json!({
        "generator": CHAIN_VERSION,
        "input_hash_sha256": input_hash.iter().map(|b| format!("{b:02x}")).collect::<String>(),
        "created": utc_date_today(),
        "plan": plan_text,
        "mesh_level": plan.mesh.level,
        "solver_settings": runner_settings(runner),
        "cases": case_stats,
        "clean_nodes_valid": grids.clean.valid_nodes(),
        "clean_nodes_total": grids.clean.valid.len(),
        "failures": failures,
        "not_converged": unconverged,
        "made_by_older_code": older_code,
        "gmsh": crate::mesh::gmsh::gmsh_version(),
        "quality": {
            "nodes_valid": quality.nodes_valid,
            "nodes_total": quality.nodes_total,
            "check_failures": quality.failures.len(),
            "unexplained": quality.unexplained(),
        },
        "nodes": origins,
        "wall_time_s": seconds,
        "case_time_s": case_seconds,
    });
    write_json(
        &tables_dir.join(format!("{}.provenance.json", plan.name)),
        &provenance,
    )?;
    write_json(
        &tables_dir.join(format!("{}.derivatives.json", plan.name)),
        &serde_json::to_value(&derivatives).unwrap_or_default(),
    )?;

    let mut settings = TrajectorySettings::horus();
    settings.vehicle = Vehicle {
        mass: MassProperties {
            mass: plan.vehicle.mass,
            ixx: plan.vehicle.ixx,
            iyy: plan.vehicle.iyy,
            izz: plan.vehicle.izz,
        },
        reference: ReferenceGeometry {
            s_ref: plan.reference.s_ref,
            b_ref: plan.reference.b_ref,
            c_ref: plan.reference.c_ref,
        },
    };
    if let Some(com) = plan.vehicle.centers_of_mass.first() {
        settings.moments = MomentReference::CenterOfMass(*com);
    }
    let points = parse_trajectory(BUILTIN_TAEM, "builtin").map_err(|e| e.to_string())?;
    let trajectory = analyse_trajectory(&table, &points, &settings);
    let undamped = undamped_trajectory(&table, &points, &settings);
    let export_provenance = crate::exports::ExportProvenance {
        plan: json!(plan_text),
        mesh_statistics: json!({ "level": plan.mesh.level, "cases": provenance["cases"].clone() }),
        solver_settings: runner_settings(runner),
        code_version: CHAIN_VERSION.to_string(),
        run_time_s: seconds,
    };
    crate::exports::write_all(
        &bytes,
        &export_provenance,
        Some(&crate::exports::AircraftMass::from_plan(plan)),
        &tables_dir.join(format!("{}-exports", plan.name)),
    )
    .map_err(|e| format!("exports: {e}"))?;
    let clean = crate::report::clean_coefficients(plan, &index);
    let monte_carlo = if plan.monte_carlo.samples > 0 {
        Some(plan_monte_carlo(
            plan,
            &bytes,
            &table,
            &points,
            &settings,
            &report_dir.join("montecarlo"),
        )?)
    } else {
        None
    };
    write_quality_report(&report_dir, &quality, &plan.name)?;
    write_report(
        &report_dir,
        &ReportInputs {
            table: &table,
            trajectory: &trajectory,
            undamped: undamped.as_ref(),
            derivatives: &derivatives,
            clean: &clean,
            moment_reference: plan.reference.moment_reference,
            monte_carlo: monte_carlo.as_deref(),
        },
    )?;
    Ok(JobReport {
        counts,
        failures,
        unconverged,
        quality,
        table_path,
        report_dir,
        derivatives,
        trajectory,
        seconds,
        case_seconds,
    })
}

/// Which case of a plan `aero-host case` computes: by its index in the
/// plan's case list, by its cache key, or by both (checked to agree).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct CaseSelection {
    /// Index in [`Plan::cases`].
    pub index: Option<usize>,
    /// Cache key (hex SHA-256).
    pub key: Option<String>,
}

/// Why a selected case cannot be found in the plan.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CaseSelectionError {
    /// Neither an index nor a key.
    #[error("select the case with --index N and/or --key KEY")]
    Nothing,
    /// The index is past the end of the case list.
    #[error("--index {index}: the plan has {cases} cases (0 to {last})", last = cases.saturating_sub(1))]
    IndexOutOfRange {
        /// Requested index.
        index: usize,
        /// Cases in the plan.
        cases: usize,
    },
    /// No case has this key.
    #[error(
        "--key {0}: no case of the plan has this cache key (plan, mesh level or code changed?)"
    )]
    UnknownKey(String),
    /// Index and key name different cases.
    #[error("--index {index} has cache key {actual}, not --key {expected}: the plan, mesh level or code changed since the job was written")]
    Mismatch {
        /// Requested index.
        index: usize,
        /// That case's key now.
        actual: String,
        /// The key asked for.
        expected: String,
    },
}

/// The index and case a selection names.
pub fn select_case(
    cases: &[crate::plan::CaseSpec],
    runner: &dyn CaseRunner,
    selection: &CaseSelection,
) -> Result<(usize, crate::plan::CaseSpec), CaseSelectionError> {
    let index = match (selection.index, &selection.key) {
        (None, None) => return Err(CaseSelectionError::Nothing),
        (Some(index), _) => index,
        (None, Some(key)) => cases
            .iter()
            .position(|c| cache_key(runner, c) == *key)
            .ok_or_else(|| CaseSelectionError::UnknownKey(key.clone()))?,
    };
    let case = cases
        .get(index)
        .ok_or(CaseSelectionError::IndexOutOfRange {
            index,
            cases: cases.len(),
        })?;
    if let Some(expected) = &selection.key {
        let actual = cache_key(runner, case);
        if actual != *expected {
            return Err(CaseSelectionError::Mismatch {
                index,
                actual,
                expected: expected.clone(),
            });
        }
    }
    Ok((index, case.clone()))
}

/// Computes one case of a plan with the thesis's chain into `<out>/cache`
/// (see [`run_case_with`]).
pub fn run_case(
    plan: &Plan,
    out_dir: &Path,
    selection: &CaseSelection,
    threads: usize,
    show_progress: bool,
) -> Result<(usize, CaseOutcome), String> {
    let runner = ChainRunner::from_plan(plan)?;
    run_case_with(plan, out_dir, selection, threads, show_progress, &runner)
}

/// Computes the selected case of a plan into `<out>/cache` exactly as a
/// sweep computes each case (reused when already stored), without taking
/// the output directory's lock: a sweep following a Slurm job holds it
/// while its tasks run this. `threads` is the size of the case's thread
/// pool.
pub fn run_case_with(
    plan: &Plan,
    out_dir: &Path,
    selection: &CaseSelection,
    threads: usize,
    show_progress: bool,
    runner: &dyn CaseRunner,
) -> Result<(usize, CaseOutcome), String> {
    let (index, case) = select_case(&plan.cases(), runner, selection).map_err(|e| e.to_string())?;
    let options = SweepOptions {
        jobs: threads.max(1),
        cache_dir: cache_dir(out_dir),
        seed_caches: Vec::new(),
        reuse_older_code: false,
        show_progress,
        cancel: Arc::new(AtomicBool::new(false)),
    };
    let outcome = run_one_case(&case, runner, &options).map_err(|e| e.to_string())?;
    Ok((index, outcome))
}

/// Cases reused from a seed cache made by another code version: label and
/// that version.
fn older_code_cases(outcomes: &[crate::sweep::CaseOutcome]) -> Vec<(String, String)> {
    outcomes
        .iter()
        .filter_map(|o| match &o.status {
            CaseStatus::ReusedOlderCode(version) => Some((o.case.label(), version.clone())),
            _ => None,
        })
        .collect()
}

/// Cases with a result whose verdict is not converged: label and verdict.
fn unconverged_cases(outcomes: &[crate::sweep::CaseOutcome]) -> Vec<(String, String)> {
    outcomes
        .iter()
        .filter_map(|o| {
            let verdict = o.result.as_ref()?.stats.verdict();
            (!verdict.converged()).then(|| (o.case.label(), verdict.summary()))
        })
        .collect()
}

/// The origins of every node, by grid name (the provenance's `nodes`, which
/// `check-table` reads).
pub fn node_origins(grids: &crate::tables::TableGrids) -> NodeOrigins {
    let surfaces = stab_core::table::ControlSurface::ALL
        .iter()
        .zip(&grids.surfaces)
        .filter_map(|(s, g)| Some((GridId::Surface(*s), g.as_ref()?)));
    let rates = grids
        .rates
        .as_ref()
        .map(|rates| (grid_name(GridId::Rates), rates.origins.clone()));
    std::iter::once((GridId::Clean, &grids.clean))
        .chain(surfaces)
        .map(|(id, grid)| (grid_name(id), grid.origins.clone()))
        .chain(rates)
        .collect()
}

/// Writes `table-quality.md` and `table-quality.json` into `dir`.
pub fn write_quality_report(
    dir: &Path,
    quality: &QualityReport,
    title: &str,
) -> Result<(), String> {
    let md = dir.join("table-quality.md");
    write_atomic(&md, to_markdown(quality, title).as_bytes())
        .map_err(|e| format!("{}: {e}", md.display()))?;
    write_json(
        &dir.join("table-quality.json"),
        &serde_json::to_value(quality).unwrap_or_default(),
    )
}

/// `<out>/sweep.lock`, held while a sweep writes into `<out>`: two sweeps
/// on one directory would compute the same cases and overwrite each
/// other's outputs. It holds the owner's process id; a lock whose process
/// is gone (killed with SIGKILL) is taken over.
#[derive(Debug)]
pub struct OutputLock(PathBuf);

impl OutputLock {
    /// Takes the lock of `out_dir` (created if needed).
    pub fn acquire(out_dir: &Path) -> Result<Self, String> {
        use std::io::Write;
        std::fs::create_dir_all(out_dir).map_err(|e| format!("{}: {e}", out_dir.display()))?;
        let path = out_dir.join("sweep.lock");
        for _ in 0..2 {
            match std::fs::OpenOptions::new()
                .write(true)
                .create_new(true)
                .open(&path)
            {
                Ok(mut file) => {
                    write!(file, "{}", std::process::id())
                        .map_err(|e| format!("{}: {e}", path.display()))?;
                    return Ok(Self(path));
                }
                Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => {
                    let owner = std::fs::read_to_string(&path).unwrap_or_default();
                    let owner = owner.trim();
                    if process_alive(owner) {
                        return Err(format!(
                            "{} is in use by another sweep (process {owner}); wait for it or use another --out",
                            out_dir.display()
                        ));
                    }
                    // Stale: its owner is gone.
                    let _ = std::fs::remove_file(&path);
                }
                Err(e) => return Err(format!("{}: {e}", path.display())),
            }
        }
        Err(format!("{}: could not take the lock", path.display()))
    }
}

impl Drop for OutputLock {
    fn drop(&mut self) {
        let _ = std::fs::remove_file(&self.0);
    }
}

/// True if `pid` names a running process (Linux /proc); an unreadable or
/// empty lock (a writer killed mid-write) counts as stale.
fn process_alive(pid: &str) -> bool {
    pid.parse::<u32>()
        .is_ok_and(|pid| Path::new(&format!("/proc/{pid}")).exists())
}

/// Directory of the outputs of a run with failed cases, beside the good
/// ones.
pub const INCOMPLETE_DIR: &str = "incomplete";

/// Where the tables and the report go: `tables/` and `report/` when every
/// case succeeded, otherwise `incomplete/tables/` and `incomplete/report/`,
/// so that a run with failed cases never replaces the outputs of a good run.
pub fn output_dirs(out_dir: &Path, failed_cases: usize) -> (PathBuf, PathBuf) {
    let base = if failed_cases == 0 {
        out_dir.to_path_buf()
    } else {
        out_dir.join(INCOMPLETE_DIR)
    };
    (base.join("tables"), base.join("report"))
}

/// Encodes the plan's table with no case results, so a plan whose axes
/// cannot make a table (one condition, one alpha, beta only 0, two
/// conditions at one Mach) is rejected before the first case is computed.
fn check_table_axes(plan: &Plan) -> Result<(), String> {
    let grids = assemble_grids(plan, &ResultIndex::from_outcomes(&[]));
    encode_table(plan, &grids, CHAIN_VERSION, [0; 32], &utc_date_today(), "")
        .map(|_| ())
        .map_err(|e| format!("the plan's axes cannot make a table: {e}"))
}

/// The trajectory analysis without damping derivatives
/// (`ModelFidelity::WithReferenceRateTerms`), when the table carries them and
/// the analysis used them; None otherwise.
fn undamped_trajectory(
    table: &Table<'_>,
    points: &[crate::trajectory::TrajectoryPoint],
    settings: &TrajectorySettings,
) -> Option<TrajectoryReport> {
    let damped = settings.fidelity == stab_core::model::ModelFidelity::WithReferenceRatesAndDamping;
    (damped && table.rate_axes().is_some()).then(|| {
        let undamped = TrajectorySettings {
            fidelity: stab_core::model::ModelFidelity::WithReferenceRateTerms,
            ..*settings
        };
        analyse_trajectory(table, points, &undamped)
    })
}

/// What the report is made of.
#[derive(Debug, Clone, Copy)]
pub struct ReportInputs<'a> {
    /// The written table.
    pub table: &'a Table<'a>,
    /// Analysis along the TAEM trajectory.
    pub trajectory: &'a TrajectoryReport,
    /// The same analysis without the table's damping derivatives (present
    /// only when the table has a rate grid), for `damping-effect.md`.
    pub undamped: Option<&'a TrajectoryReport>,
    /// Derivatives per condition, altitude and centre of mass.
    pub derivatives: &'a [ConditionDerivatives],
    /// Clean-configuration coefficients per case.
    pub clean: &'a [crate::report::CleanCoefficients],
    /// Where the clean coefficients' moments are taken, mesh frame, m.
    pub moment_reference: [f64; 3],
    /// Monte Carlo summary table (Markdown), histograms in `montecarlo/`.
    pub monte_carlo: Option<&'a str>,
}

/// The report directory: stability summary (text, JSON), clean-configuration
/// coefficients with their friction share (Markdown, JSON), coefficient
/// curves, eigenvalue map, mode characteristics against Mach, skin-friction
/// share, and an index page.
pub fn write_report(dir: &Path, inputs: &ReportInputs<'_>) -> Result<(), String> {
    let ReportInputs {
        table,
        trajectory,
        undamped,
        derivatives,
        clean,
        moment_reference,
        monte_carlo,
    } = *inputs;
    use crate::montecarlo::ModeSample;
    use crate::plots::{
        coefficient_charts, eigenvalue_map, mode_characteristic_charts, save, BarChart,
        DEFAULT_SIZE,
    };
    let summary = crate::report::trajectory_text(trajectory);
    write_atomic(&dir.join("stability.txt"), summary.as_bytes()).map_err(|e| e.to_string())?;
    write_json(
        &dir.join("stability.json"),
        &crate::report::trajectory_json(trajectory),
    )?;
    let mut figures = Vec::new();
    let mut plot =
        |name: String, result: Result<(), crate::plots::PlotError>| -> Result<(), String> {
            result.map_err(|e| format!("plot {name}: {e}"))?;
            figures.push(name);
            Ok(())
        };
    let charts = coefficient_charts(table, 10f64.to_radians()).map_err(|e| e.to_string())?;
    for (name, chart) in &charts {
        let file = format!("{name}.png");
        plot(file.clone(), save(chart, &dir.join(&file), DEFAULT_SIZE))?;
    }
    let per_point: Vec<(f64, Vec<ModeSample>)> = trajectory
        .points
        .iter()
        .flatten()
        .map(|p| {
            (
                p.point.mach,
                p.analysis.modes.iter().map(ModeSample::of).collect(),
            )
        })
        .collect();
    let samples: Vec<Vec<ModeSample>> = per_point.iter().map(|p| p.1.clone()).collect();
    let map = eigenvalue_map("Eigenvalues along the TAEM trajectory", &samples);
    plot(
        "eigenvalue-map.png".into(),
        save(&map, &dir.join("eigenvalue-map.png"), DEFAULT_SIZE),
    )?;
    for (name, chart) in mode_characteristic_charts(&per_point) {
        let file = format!("{name}.png");
        plot(file.clone(), save(&chart, &dir.join(&file), DEFAULT_SIZE))?;
    }
    let mut bars = Vec::new();
    for d in derivatives
        .iter()
        .filter(|d| d.center_of_mass == derivatives[0].center_of_mass)
    {
        let share = |f: f64, t: f64| 100.0 * crate::forces::part_share(f, t).unwrap_or(0.0);
        let f = &d.reference_friction;
        let t = &d.reference;
        for (name, part, total) in [
            ("CD", f.drag, t.drag),
            ("CL", f.lift, t.lift),
            ("Cm", f.pitch, t.pitch),
        ] {
            bars.push((
                format!("{name} M{:.1} {:.0}km", d.mach, d.altitude / 1000.0),
                share(part, total),
            ));
        }
    }
    let friction = BarChart {
        title: "Skin-friction share at alpha_ref [%]".into(),
        y_label: "%".into(),
        bars,
    };
    plot(
        "friction-share.png".into(),
        save(&friction, &dir.join("friction-share.png"), DEFAULT_SIZE),
    )?;
    let clean_table = crate::report::clean_coefficients_markdown(clean, moment_reference);
    write_atomic(&dir.join("clean-coefficients.md"), clean_table.as_bytes())
        .map_err(|e| e.to_string())?;
    write_json(
        &dir.join("clean-coefficients.json"),
        &serde_json::to_value(clean).unwrap_or_default(),
    )?;
    let mut index = String::from("# Stability report\n\n```text\n");
    index.push_str(&summary);
    index.push_str("```\n\n## Clean-configuration coefficients\n\n");
    index.push_str(&clean_table);
    index.push('\n');
    if let Some(undamped) = undamped {
        let effect = crate::report::damping_effect_markdown(trajectory, undamped);
        write_atomic(&dir.join("damping-effect.md"), effect.as_bytes())
            .map_err(|e| e.to_string())?;
        index.push_str("## Effect of the damping derivatives\n\n");
        index.push_str(&effect);
        index.push('\n');
    }
    if let Some(table) = monte_carlo {
        index.push_str("## Monte Carlo sensitivity\n\n");
        index.push_str(table);
        if dir.join("montecarlo/README.md").is_file() {
            index.push_str("\nHistograms: [montecarlo/README.md](montecarlo/README.md)\n\n");
        }
    }
    for f in &figures {
        index.push_str(&format!("![{f}]({f})\n\n"));
    }
    write_atomic(&dir.join("README.md"), index.as_bytes()).map_err(|e| e.to_string())
}

/// Writes a Monte Carlo run into `dir`: `montecarlo.json`, `montecarlo.md`,
/// per condition one SVG of half-time and one of damping-ratio histograms
/// (a panel per mode), and `README.md` linking them. Returns the summary
/// table (Markdown).
pub fn write_monte_carlo_report(
    dir: &Path,
    results: &[crate::montecarlo::ConditionResult],
    model_description: &str,
) -> Result<String, String> {
    use crate::plots::{mode_histogram_grids, save};
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let mut doc = crate::montecarlo::results_json(results);
    if let Some(list) = doc.as_array_mut() {
        for entry in list {
            entry["sampling"] = json!(model_description);
        }
    }
    write_json(&dir.join("montecarlo.json"), &doc)?;
    let table = crate::report::monte_carlo_markdown(results, model_description);
    write_atomic(&dir.join("montecarlo.md"), table.as_bytes())
        .map_err(|e| format!("{}: {e}", dir.display()))?;
    let mut index = format!("# Monte Carlo sensitivity\n\n{table}\n");
    for result in results {
        for (stem, grid) in mode_histogram_grids(result) {
            // SVG: a grid of histograms is a few tens of kB as text, against
            // close to 1 MB as PNG.
            let file = format!("{stem}.svg");
            save(&grid, &dir.join(&file), grid.size((420, 300)))
                .map_err(|e| format!("plot {file}: {e}"))?;
            index.push_str(&format!("![{file}]({file})\n\n"));
        }
    }
    write_atomic(&dir.join("README.md"), index.as_bytes())
        .map_err(|e| format!("{}: {e}", dir.display()))?;
    Ok(table)
}

/// The plan's Monte Carlo study: at the trajectory points nearest the plan's
/// Mach numbers, every model derivative uniform within the plan's relative
/// band. Returns the summary table (Markdown).
fn plan_monte_carlo(
    plan: &Plan,
    bytes: &[u8],
    table: &Table<'_>,
    points: &[crate::trajectory::TrajectoryPoint],
    settings: &TrajectorySettings,
    dir: &Path,
) -> Result<String, String> {
    use crate::montecarlo::{run, MonteCarloSettings, SamplingModel};
    let machs: Vec<f64> = plan.conditions.iter().map(|c| c.mach).collect();
    // A point without trim or table coverage is left out and named; the
    // trajectory summary reports the same failure.
    let mut conditions = Vec::new();
    let mut skipped = String::new();
    for point in crate::trajectory::points_nearest(points, &machs) {
        match crate::trajectory::monte_carlo_condition(table, &point, settings) {
            Ok(condition) => conditions.push(condition),
            Err(e) => skipped.push_str(&format!("\nLeft out: {e}.\n")),
        }
    }
    if conditions.is_empty() {
        return Ok(format!(
            "No Monte Carlo: no trajectory point could be analysed.\n{skipped}"
        ));
    }
    let mc = &plan.monte_carlo;
    let model = SamplingModel::RelativeBand(mc.relative_band);
    let run_settings = MonteCarloSettings {
        samples: mc.samples,
        seed: mc.seed,
        bins: mc.bins,
        policy: settings.policy,
        // The report's Monte Carlo is thesis 7.4's, on the thesis model; the
        // report's damped modes are in its damping-effect table.
        fidelity: ModelFidelity::Thesis,
    };
    let results = run(bytes, model, &settings.vehicle, &conditions, &run_settings)
        .map_err(|e| format!("monte carlo: {e}"))?;
    let mut text = write_monte_carlo_report(dir, &results, &model.describe())?;
    text.push_str(&skipped);
    Ok(text)
}

fn runner_settings(runner: &dyn CaseRunner) -> serde_json::Value {
    serde_json::from_str(&runner.key_material(&Plan::placeholder_case())).unwrap_or_default()
}

fn write_json(path: &Path, value: &serde_json::Value) -> Result<(), String> {
    let text = serde_json::to_vec_pretty(value).map_err(|e| e.to_string())?;
    write_atomic(path, &text).map_err(|e| format!("{}: {e}", path.display()))
}
