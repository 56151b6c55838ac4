//! Command-line definitions; each subcommand delegates to a library module.

use crate::point::{read_point_file, reference_state, PointError};
use crate::report::{modes_json, modes_text};
use clap::{Args, Parser, Subcommand};
use stab_core::analysis::analyse_point;
use stab_core::earth::Planet;
use stab_core::eigen::EigenOptions;
use std::path::PathBuf;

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
}

/// Errors of the command layer.
#[derive(Debug, thiserror::Error)]
pub enum CliError {
    /// Bad point file.
    #[error(transparent)]
    Point(#[from] PointError),
    /// Analysis failure.
    #[error("{path}: {message}")]
    Analysis {
        /// Input file.
        path: String,
        /// What failed.
        message: String,
    },
}

/// Runs `modes` and returns the text to print.
pub fn run_modes(args: &ModesArgs) -> Result<String, CliError> {
    let name = args.input.display().to_string();
    let point = read_point_file(&args.input)?;
    let reference = reference_state(&point.condition, &name)?;
    let coefficients = point
        .coefficients
        .as_ref()
        .ok_or_else(|| PointError::Invalid {
            path: name.clone(),
            field: "coefficients",
            reason: "section missing (or pass --table)".to_string(),
        })?;
    let analysis = analyse_point(
        &point.vehicle.to_vehicle(),
        &reference,
        &coefficients.to_derivatives(),
        &Planet::earth(),
        &EigenOptions::default(),
    )
    .map_err(|e| CliError::Analysis {
        path: name.clone(),
        message: e.to_string(),
    })?;
    Ok(if args.json {
        serde_json::to_string_pretty(&modes_json(&analysis)).unwrap_or_default()
    } else {
        modes_text(&analysis)
    })
}

/// Dispatches a parsed command line.
pub fn run(cli: &Cli) -> Result<String, CliError> {
    match &cli.command {
        Command::Modes(args) => run_modes(args),
    }
}
