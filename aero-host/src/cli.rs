//! Command-line definitions; each subcommand delegates to a library module.

use crate::point::{read_point_file, reference_state, PointError};
use crate::report::{modes_json, modes_text};
use clap::{Args, Parser, Subcommand};
use stab_core::analysis::analyse_point;
use stab_core::earth::Planet;
use stab_core::eigen::EigenOptions;
use stab_core::table::DomainPolicy;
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
    /// Take the coefficients from this stab-core table instead of [coefficients].
    #[arg(long)]
    pub table: Option<PathBuf>,
    /// Out-of-domain policy for table queries.
    #[arg(long, value_enum, default_value_t = DomainArg::Error)]
    pub domain: DomainArg,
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
    let (derivatives, table_note) = match &args.table {
        Some(path) => {
            let table_name = path.display().to_string();
            let bytes = std::fs::read(path).map_err(|source| PointError::Io {
                path: table_name.clone(),
                source,
            })?;
            let looked_up =
                crate::tables::derivatives_at_point(&bytes, &point, &reference, args.domain.into())
                    .map_err(|message| CliError::Analysis {
                        path: table_name,
                        message,
                    })?;
            (looked_up.derivatives, Some(looked_up.note))
        }
        None => {
            let coefficients = point
                .coefficients
                .as_ref()
                .ok_or_else(|| PointError::Invalid {
                    path: name.clone(),
                    field: "coefficients",
                    reason: "section missing (or pass --table)".to_string(),
                })?;
            (coefficients.to_derivatives(), None)
        }
    };
    let analysis = analyse_point(
        &point.vehicle.to_vehicle(),
        &reference,
        &derivatives,
        &Planet::earth(),
        &EigenOptions::default(),
    )
    .map_err(|e| CliError::Analysis {
        path: name.clone(),
        message: e.to_string(),
    })?;
    Ok(if args.json {
        let mut doc = modes_json(&analysis);
        if let (Some(note), Some(object)) = (table_note, doc.as_object_mut()) {
            object.insert("table_lookup".to_string(), serde_json::Value::String(note));
        }
        serde_json::to_string_pretty(&doc).unwrap_or_default()
    } else {
        let mut text = modes_text(&analysis);
        if let Some(note) = table_note {
            text.push_str(&note);
            text.push('\n');
        }
        text
    })
}

/// Dispatches a parsed command line.
pub fn run(cli: &Cli) -> Result<String, CliError> {
    match &cli.command {
        Command::Modes(args) => run_modes(args),
    }
}
