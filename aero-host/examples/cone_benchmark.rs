//! The aero-host half of the same-mesh OpenFOAM benchmark of issue #4
//! (`scripts/openfoam-cone-benchmark.sh` drives it; see docs/euler.md):
//!
//! - `mesh`: the gmsh quarter-sector mesh of the M = 2, 10 deg cone, written
//!   as MSH 2.2 for `gmshToFoam` and for `solve`;
//! - `solve`: the Euler solver on that file, logging the aft-half mean wall
//!   pressure against wall-clock time;
//! - `report`: the identical convergence criterion and the error against
//!   Taylor-Maccoll for both histories, as a Markdown table.
//!
//! `cargo run --release -p aero-host --example cone_benchmark -- <command> --help`

use aero_host::euler::{self, EulerSettings, Freestream, IterationReport, IterationState};
use aero_host::exact::taylor_maccoll;
use aero_host::mesh::cone_sector::ConeSectorDomain;
use aero_host::mesh::job::generate_cone_sector_mesh;
use aero_host::mesh::msh2::{read_msh22, write_msh22};
use aero_host::peer::{
    process_cpu_seconds, read_openfoam_log, read_samples_csv, samples_csv, settled_sample,
    OpenFoamLog, Sample, WallRegion,
};
use aero_host::surface::GasModel;
use anyhow::{bail, Context, Result};
use clap::{Parser, Subcommand};
use std::path::PathBuf;
use std::time::Instant;

/// The case of verification-cases.md: M = 2 on a 10 deg cone, gamma = 1.4.
const MACH: f64 = 2.0;
const HALF_ANGLE_DEG: f64 = 10.0;
/// Outside the 31.2 deg shock, as in the existing cone tests.
const OUTER_ANGLE_DEG: f64 = 36.0;
const LENGTH: f64 = 1.0;
/// The monitored region: wall triangles with centroid x >= this.
const AFT_START: f64 = 0.5 * LENGTH;
const GAMMA: f64 = 1.4;
/// A run counts as long enough if it settled within this fraction of it.
const SETTLED_FRACTION_LIMIT: f64 = 0.8;

#[derive(Parser)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Mesh the cone sector with gmsh and write it as MSH 2.2.
    Mesh {
        /// Largest element size, m (0.0195: about 80 k tetrahedra).
        #[arg(long, default_value_t = 0.0195)]
        max_size: f64,
        /// Output MSH 2.2 file.
        #[arg(long)]
        out: PathBuf,
    },
    /// Solve on an MSH 2.2 mesh with the default Euler settings.
    Solve {
        /// MSH 2.2 mesh from `mesh`.
        #[arg(long)]
        mesh: PathBuf,
        /// Solver threads.
        #[arg(long, default_value_t = 2)]
        threads: usize,
        /// Stop when the density residual dropped by this many orders. The
        /// default C_L/C_D/C_m stability test is off: with the unit
        /// reference area it stops this case while the aft pressure still
        /// drifts by about 1e-4 in Cp, and the settling criterion needs a
        /// converged last value.
        #[arg(long, default_value_t = 5.0)]
        residual_drop_orders: f64,
        /// History CSV of aft-half mean p / p_inf against wall-clock seconds.
        #[arg(long)]
        history: PathBuf,
    },
    /// Apply the convergence criterion to both histories and print the table.
    Report {
        /// aero-host history CSV from `solve`.
        #[arg(long)]
        ours: PathBuf,
        /// rhoCentralFoam log (a `surfaceFieldValue` areaAverage monitor of p
        /// on the faceZone coneAft, normalised p_inf = 1); more than one for
        /// a run continued with `startFrom latestTime`, in order.
        #[arg(long, num_args = 1.., required = true)]
        openfoam_log: Vec<PathBuf>,
        /// MPI ranks of the rhoCentralFoam run.
        #[arg(long, default_value_t = 2)]
        openfoam_ranks: usize,
        /// Settling band in Cp.
        #[arg(long, default_value_t = 1e-4)]
        band_cp: f64,
    },
}

fn freestream() -> Freestream {
    Freestream {
        mach: MACH,
        alpha: 0.0,
        beta: 0.0,
        pressure: 101_325.0,
        temperature: 288.15,
        gas: GasModel::default(),
    }
}

/// Cp per unit of p / p_inf - 1: p_inf / q_inf.
fn cp_per_pressure_ratio() -> f64 {
    2.0 / (GAMMA * MACH * MACH)
}

fn mesh(max_size: f64, out: &PathBuf) -> Result<()> {
    let domain = ConeSectorDomain {
        half_angle: HALF_ANGLE_DEG.to_radians(),
        outer_angle: OUTER_ANGLE_DEG.to_radians(),
        length: LENGTH,
        max_size,
    };
    let mesh = generate_cone_sector_mesh(&domain)?;
    std::fs::write(out, write_msh22(&mesh)).with_context(|| out.display().to_string())?;
    let aft = WallRegion::downstream_of(&mesh, AFT_START);
    println!(
        "mesh: {} nodes, {} tetrahedra, {} boundary triangles, {} aft-half wall triangles -> {}",
        mesh.nodes.len(),
        mesh.tetrahedra.len(),
        mesh.boundary_faces.len(),
        aft.len(),
        out.display()
    );
    Ok(())
}

fn solve(
    mesh_path: &PathBuf,
    threads: usize,
    residual_drop_orders: f64,
    history: &PathBuf,
) -> Result<()> {
    let start = Instant::now();
    let text =
        std::fs::read_to_string(mesh_path).with_context(|| mesh_path.display().to_string())?;
    let mesh = read_msh22(&text).with_context(|| mesh_path.display().to_string())?;
    let aft = WallRegion::downstream_of(&mesh, AFT_START);
    if aft.is_empty() {
        bail!(
            "{}: no wall triangle downstream of x = {AFT_START}",
            mesh_path.display()
        );
    }
    let fs = freestream();
    let mut settings = EulerSettings {
        threads: Some(threads),
        ..EulerSettings::default()
    };
    settings.convergence.residual_drop_orders = Some(residual_drop_orders);
    settings.convergence.coefficient_tolerance = None;
    let mut samples = Vec::new();
    let mut observer = |report: &IterationReport, state: &IterationState| {
        samples.push(Sample {
            wall_seconds: start.elapsed().as_secs_f64(),
            cpu_seconds: process_cpu_seconds().unwrap_or(f64::NAN),
            value: aft.mean(|n| state.pressure(n)) / fs.pressure,
        });
        if report.iteration.is_multiple_of(50) {
            eprintln!(
                "iteration {:5}  residual drop {:5.2}  aft p/p_inf {:.5}  {:.1} s",
                report.iteration,
                report.residual_drop_orders,
                samples.last().map_or(f64::NAN, |s| s.value),
                start.elapsed().as_secs_f64()
            );
        }
    };
    let solution = euler::solve_observed(&mesh, &fs, &settings, &mut observer)?;
    std::fs::write(history, samples_csv(&samples))
        .with_context(|| history.display().to_string())?;
    let final_ratio = aft.mean(|n| solution.pressure[n]) / fs.pressure;
    println!(
        "aero-host: {} tetrahedra, {threads} threads, {} iterations ({:?}), {:.1} s, aft p/p_inf {final_ratio:.5}",
        mesh.tetrahedra.len(),
        solution.history.reports.len(),
        solution.converged_by,
        start.elapsed().as_secs_f64()
    );
    Ok(())
}

struct Row {
    code: &'static str,
    settled: Sample,
    last: Sample,
}

fn row(code: &'static str, samples: &[Sample], band_ratio: f64) -> Result<Row> {
    match (settled_sample(samples, band_ratio), samples.last()) {
        (Some(settled), Some(&last)) => Ok(Row {
            code,
            settled,
            last,
        }),
        _ => bail!("{code}: empty history"),
    }
}

fn report(ours: &PathBuf, openfoam_logs: &[PathBuf], ranks: usize, band_cp: f64) -> Result<()> {
    let exact =
        taylor_maccoll(MACH, HALF_ANGLE_DEG.to_radians(), GAMMA).context("Taylor-Maccoll")?;
    let exact_ratio = exact.surface_pressure_ratio;
    let band_ratio = band_cp / cp_per_pressure_ratio();
    let ours_text = std::fs::read_to_string(ours).with_context(|| ours.display().to_string())?;
    let ours_samples = read_samples_csv(&ours_text).map_err(anyhow::Error::msg)?;
    let mut log = OpenFoamLog::default();
    for path in openfoam_logs {
        let text = std::fs::read_to_string(path).with_context(|| path.display().to_string())?;
        log.append_restart(read_openfoam_log(&text, "areaAverage(coneAft) of p", ranks));
    }
    let rows = [
        row("rhoCentralFoam", &log.samples, band_ratio)?,
        row("aero-host", &ours_samples, band_ratio)?,
    ];
    println!(
        "exact (Taylor-Maccoll): p/p_inf {exact_ratio:.5}, Cp {:.5}; settling band Cp +-{band_cp:e}",
        exact.surface_pressure_coefficient
    );
    println!(
        "rhoCentralFoam: {} steps to t = {}, ExecutionTime {:.1} s (CPU of the master rank)",
        log.steps, log.end_time, log.execution_seconds
    );
    println!(
        "| code | settled: wall s | settled: CPU s | run: wall s | run: CPU s | aft p/p_inf | error p/p_inf | Cp | error Cp |"
    );
    println!("|---|---|---|---|---|---|---|---|---|");
    for r in &rows {
        let cp = (r.last.value - 1.0) * cp_per_pressure_ratio();
        println!(
            "| {} | {:.1} | {:.1} | {:.1} | {:.1} | {:.5} | {:+.2} % | {:.5} | {:+.2} % |",
            r.code,
            r.settled.wall_seconds,
            r.settled.cpu_seconds,
            r.last.wall_seconds,
            r.last.cpu_seconds,
            r.last.value,
            100.0 * (r.last.value / exact_ratio - 1.0),
            cp,
            100.0 * (cp / exact.surface_pressure_coefficient - 1.0)
        );
    }
    println!(
        "(CPU s: all threads or ranks; rhoCentralFoam's is {ranks} x the master rank's ExecutionTime)"
    );
    for r in &rows {
        // The last value stands for the converged one only if the run went
        // on well past the settling time.
        if r.settled.wall_seconds > SETTLED_FRACTION_LIMIT * r.last.wall_seconds {
            println!(
                "WARNING: {} settled late in its run; run it longer (END_TIME) and repeat",
                r.code
            );
        }
    }
    let [theirs, ours] = &rows;
    println!(
        "time ratio rhoCentralFoam / aero-host to settle: wall {:.1}, CPU {:.1}",
        theirs.settled.wall_seconds / ours.settled.wall_seconds,
        theirs.settled.cpu_seconds / ours.settled.cpu_seconds
    );
    Ok(())
}

fn main() -> Result<()> {
    match Cli::parse().command {
        Command::Mesh { max_size, out } => mesh(max_size, &out),
        Command::Solve {
            mesh: path,
            threads,
            residual_drop_orders,
            history,
        } => solve(&path, threads, residual_drop_orders, &history),
        Command::Report {
            ours,
            openfoam_log,
            openfoam_ranks,
            band_cp,
        } => report(&ours, &openfoam_log, openfoam_ranks, band_cp),
    }
}
