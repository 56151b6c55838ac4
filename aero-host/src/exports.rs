//! Copies and exports of a stab-core coefficient table for people and for
//! other simulation tools: CSV, JSON, JSBSim `<table>` XML and Tudat
//! tabulated-coefficient text files. Every output carries the
//! [`ExportProvenance`] (as a comment header, a JSON member or a sidecar)
//! and is written atomically (temporary file, then rename).
//!
//! Angles are radians inside the table. The CSV and JSBSim outputs give
//! degrees (columns and properties ending `_deg` / `-deg`); the JSON copy
//! gives both; the Tudat files stay in radians because Tudat's independent
//! variables are SI.
//!
//! Invalid nodes (not computed or not published) are omitted from the CSV,
//! `null` in the JSON, and written as `nan` in the dense JSBSim and Tudat
//! formats, which have no validity mask: any interpolation touching them
//! yields NaN there instead of a silently invented number.

use crate::sweep::write_atomic;
use serde::{Deserialize, Serialize};
use serde_json::{json, Value};
use stab_core::table::{
    CoefficientSet, ControlSurface, GridAxes, GridId, Table, TableError, COEFFICIENT_COUNT,
};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// Where a table came from, carried by every export.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ExportProvenance {
    /// The simulation plan (as given or as resolved).
    pub plan: Value,
    /// Mesh statistics (cells, nodes, levels...).
    pub mesh_statistics: Value,
    /// Euler and boundary-layer solver settings.
    pub solver_settings: Value,
    /// Code version, e.g. `aero-host 0.1.0 (git abc123)`.
    pub code_version: String,
    /// Wall-clock time the sweep took, s.
    pub run_time_s: f64,
}

/// Why an export failed.
#[derive(Debug, thiserror::Error)]
pub enum ExportError {
    /// The table bytes do not decode.
    #[error("table rejected: {error}")]
    Table {
        /// What the decoder reported.
        error: TableError,
    },
    /// A file could not be written.
    #[error("cannot write {path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The I/O error.
        source: std::io::Error,
    },
}

impl From<TableError> for ExportError {
    fn from(error: TableError) -> Self {
        Self::Table { error }
    }
}

/// Short coefficient names in [`CoefficientSet`] order (drag, lift, side,
/// roll, pitch, yaw).
pub const COEFFICIENT_NAMES: [&str; COEFFICIENT_COUNT] = ["C_D", "C_L", "C_S", "C_l", "C_m", "C_n"];

/// File-name-safe name of a grid.
pub fn grid_slug(grid: GridId) -> &'static str {
    match grid {
        GridId::Clean => "clean",
        GridId::Surface(ControlSurface::BodyFlap) => "body_flap",
        GridId::Surface(ControlSurface::ElevonLeft) => "elevon_left",
        GridId::Surface(ControlSurface::ElevonRight) => "elevon_right",
        GridId::Surface(ControlSurface::Rudder) => "rudder",
    }
}

/// The grids a table holds, clean first, then the present surfaces in
/// [`ControlSurface`] order.
pub fn grids<'a>(table: &Table<'a>) -> Vec<(GridId, GridAxes<'a>)> {
    let axes = table.axes();
    let mut out = vec![(GridId::Clean, axes.clean)];
    for surface in ControlSurface::ALL {
        if let Some(grid) = axes.surfaces[surface.index()] {
            out.push((GridId::Surface(surface), grid));
        }
    }
    out
}

/// Axis values of a grid as vectors `[mach, alpha_rad, third_rad]`.
pub fn axis_values(axes: &GridAxes<'_>) -> [Vec<f64>; 3] {
    axes.as_array().map(|axis| axis.iter().collect())
}

/// One stored node.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Node {
    /// `[i_mach, i_alpha, i_beta_or_deflection]`.
    pub indices: [usize; 3],
    /// `[mach, alpha_rad, beta_or_deflection_rad]`.
    pub point: [f64; 3],
    /// Stored values, `None` at an invalid node.
    pub values: Option<CoefficientSet<f32>>,
    /// Stored sigma, `None` at an invalid node or without a sigma block.
    pub sigma: Option<CoefficientSet<f32>>,
}

/// Every node of a grid in storage order (row-major Mach, alpha, third).
pub fn grid_nodes(table: &Table<'_>, grid: GridId) -> Result<Vec<Node>, TableError> {
    let axes = table.axes();
    let grid_axes = match grid {
        GridId::Clean => axes.clean,
        GridId::Surface(s) => axes.surfaces[s.index()].ok_or(TableError::NoSuchNode {
            grid,
            indices: [0; 3],
        })?,
    };
    let [mach, alpha, third] = axis_values(&grid_axes);
    let mut nodes = Vec::with_capacity(mach.len() * alpha.len() * third.len());
    for (i, &m) in mach.iter().enumerate() {
        for (j, &a) in alpha.iter().enumerate() {
            for (k, &t) in third.iter().enumerate() {
                let indices = [i, j, k];
                nodes.push(Node {
                    indices,
                    point: [m, a, t],
                    values: table.node_values(grid, indices)?,
                    sigma: table.node_sigma(grid, indices)?,
                });
            }
        }
    }
    Ok(nodes)
}

/// The table's own header provenance plus the export record, as JSON.
pub fn provenance_json(table: &Table<'_>, provenance: &ExportProvenance) -> Value {
    let header = table.provenance();
    let reference = table.reference();
    let hash: String = header
        .input_hash
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect();
    json!({
        "table": {
            "generator": header.generator,
            "input_hash": hash,
            "created": header.created,
            "note": header.note,
            "s_ref_m2": reference.s_ref,
            "b_ref_m": reference.b_ref,
            "c_ref_m": reference.c_ref,
            "moment_reference_m": reference.moment_reference,
        },
        "export": provenance,
    })
}

fn comment_block(prefix: &str, table: &Table<'_>, provenance: &ExportProvenance) -> String {
    format!(
        "{prefix} provenance: {}\n",
        provenance_json(table, provenance)
    )
}

/// CSV copy: `#` comment line with the provenance JSON, a header row, then
/// one row per **valid** node per grid (invalid nodes are omitted):
/// `grid,i_mach,i_alpha,i_third,mach,alpha_deg,beta_or_deflection_deg,`
/// the six coefficients (increments for surface grids), and the six sigmas
/// (empty where the grid has no sigma). Values are printed as the shortest
/// decimal that reads back to the same f32.
pub fn csv_string(table: &Table<'_>, provenance: &ExportProvenance) -> Result<String, TableError> {
    let mut out = comment_block("#", table, provenance);
    out.push_str("grid,i_mach,i_alpha,i_third,mach,alpha_deg,beta_or_deflection_deg");
    for name in COEFFICIENT_NAMES {
        let _ = write!(out, ",{name}");
    }
    for name in COEFFICIENT_NAMES {
        let _ = write!(out, ",sigma_{name}");
    }
    out.push('\n');
    for (grid, _) in grids(table) {
        for node in grid_nodes(table, grid)? {
            let Some(values) = node.values else { continue };
            let [i, j, k] = node.indices;
            let [m, a, t] = node.point;
            let _ = write!(
                out,
                "{},{i},{j},{k},{m},{},{}",
                grid_slug(grid),
                a.to_degrees(),
                t.to_degrees()
            );
            for v in values.to_array() {
                let _ = write!(out, ",{v}");
            }
            match node.sigma {
                Some(sigma) => sigma.to_array().iter().for_each(|s| {
                    let _ = write!(out, ",{s}");
                }),
                None => out.push_str(",,,,,,"),
            }
            out.push('\n');
        }
    }
    Ok(out)
}

fn nested<T>(shape: [usize; 3], nodes: &[Node], pick: impl Fn(&Node) -> Option<T>) -> Value
where
    T: Into<Value>,
{
    let [_, n_alpha, n_third] = shape;
    let at = |i: usize, j: usize, k: usize| &nodes[(i * n_alpha + j) * n_third + k];
    Value::Array(
        (0..shape[0])
            .map(|i| {
                Value::Array(
                    (0..n_alpha)
                        .map(|j| {
                            Value::Array(
                                (0..n_third)
                                    .map(|k| pick(at(i, j, k)).map_or(Value::Null, Into::into))
                                    .collect(),
                            )
                        })
                        .collect(),
                )
            })
            .collect(),
    )
}

/// JSON copy: provenance, reference quantities, and per grid its axes
/// (Mach; alpha and beta/deflection in rad and deg) and per coefficient a
/// nested array `[i_mach][i_alpha][i_third]` with `null` at invalid nodes;
/// `sigma` likewise or `null` when the grid has none.
pub fn json_value(table: &Table<'_>, provenance: &ExportProvenance) -> Result<Value, TableError> {
    let mut grids_json = Vec::new();
    for (grid, axes) in grids(table) {
        let [mach, alpha, third] = axis_values(&axes);
        let shape = [mach.len(), alpha.len(), third.len()];
        let nodes = grid_nodes(table, grid)?;
        let has_sigma = nodes.iter().any(|n| n.sigma.is_some());
        let mut coefficients = serde_json::Map::new();
        let mut sigma = serde_json::Map::new();
        for (c, name) in COEFFICIENT_NAMES.iter().enumerate() {
            coefficients.insert(
                (*name).to_string(),
                nested(shape, &nodes, |n| {
                    n.values.map(|v| f64::from(v.to_array()[c]))
                }),
            );
            if has_sigma {
                sigma.insert(
                    (*name).to_string(),
                    nested(shape, &nodes, |n| {
                        n.sigma.map(|v| f64::from(v.to_array()[c]))
                    }),
                );
            }
        }
        let degrees = |v: &[f64]| v.iter().map(|x| x.to_degrees()).collect::<Vec<_>>();
        grids_json.push(json!({
            "grid": grid_slug(grid),
            "axes": {
                "mach": mach,
                "alpha_rad": alpha,
                "alpha_deg": degrees(&alpha),
                "beta_or_deflection_rad": third,
                "beta_or_deflection_deg": degrees(&third),
            },
            "coefficients": coefficients,
            "sigma": if has_sigma { Value::Object(sigma) } else { Value::Null },
        }));
    }
    Ok(json!({
        "provenance": provenance_json(table, provenance),
        "node_order": "[i_mach][i_alpha][i_beta_or_deflection]",
        "grids": grids_json,
    }))
}

/// JSBSim property of a grid's third axis (degrees).
///
/// Mapping (documented for the flight-model author):
/// `velocities/mach` = Mach, `aero/alpha-deg` = alpha, `aero/beta-deg` =
/// beta, `fcs/bodyflap-pos-deg`, `fcs/left-elevon-pos-deg`,
/// `fcs/right-elevon-pos-deg`, `fcs/rudder-pos-deg` = deflections
/// (stab-core signs: flap and elevons trailing edge down positive, rudder
/// clockwise seen from above positive). The `fcs/` names are not JSBSim
/// built-ins: the FCS section must publish them.
pub fn jsbsim_third_property(grid: GridId) -> &'static str {
    match grid {
        GridId::Clean => "aero/beta-deg",
        GridId::Surface(ControlSurface::BodyFlap) => "fcs/bodyflap-pos-deg",
        GridId::Surface(ControlSurface::ElevonLeft) => "fcs/left-elevon-pos-deg",
        GridId::Surface(ControlSurface::ElevonRight) => "fcs/right-elevon-pos-deg",
        GridId::Surface(ControlSurface::Rudder) => "fcs/rudder-pos-deg",
    }
}

/// JSBSim coefficient name for [`COEFFICIENT_NAMES`] index `c`.
const JSBSIM_COEFFICIENTS: [&str; COEFFICIENT_COUNT] = ["CD", "CL", "CS", "Cl", "Cm", "Cn"];

/// Name of the JSBSim function holding coefficient `c` of `grid`:
/// `aero/coefficient/<CD|CL|CS|Cl|Cm|Cn>_<grid>`.
pub fn jsbsim_function_name(grid: GridId, c: usize) -> String {
    format!(
        "aero/coefficient/{}_{}",
        JSBSIM_COEFFICIENTS[c % COEFFICIENT_COUNT],
        grid_slug(grid)
    )
}

fn xml_escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace("--", "- -")
}

fn value_text(value: Option<f32>) -> String {
    value.map_or_else(|| "nan".to_string(), |v| v.to_string())
}

/// JSBSim aerodynamics XML: an `<aerodynamics>` element holding one
/// `<function>` per coefficient and grid (names from
/// [`jsbsim_function_name`]). Each wraps a 3-D `<table>` with
/// `<independentVar lookup="row">aero/alpha-deg</independentVar>`,
/// `lookup="column"` `velocities/mach` and `lookup="table"` the beta or
/// deflection property ([`jsbsim_third_property`]); one `<tableData
/// breakPoint="...">` per beta/deflection breakpoint (deg) whose first line
/// lists the Mach breakpoints and each further line an alpha breakpoint
/// (deg) and its values. Surface grids are increments to add to the clean
/// function. The coefficients are the table's (C_S is stab-core's side
/// force coefficient, moments about the table's moment reference point):
/// the `<axis>` definitions must scale them by `aero/qbar-area` etc.
/// Provenance is an XML comment at the top.
pub fn jsbsim_xml(table: &Table<'_>, provenance: &ExportProvenance) -> Result<String, TableError> {
    let mut out = String::from("<?xml version=\"1.0\"?>\n");
    let _ = writeln!(
        out,
        "<!-- {}-->",
        xml_escape(&comment_block("", table, provenance))
    );
    out.push_str("<aerodynamics>\n");
    for (grid, axes) in grids(table) {
        let [mach, alpha, third] = axis_values(&axes);
        let nodes = grid_nodes(table, grid)?;
        let at = |i: usize, j: usize, k: usize| &nodes[(i * alpha.len() + j) * third.len() + k];
        for (c, name) in COEFFICIENT_NAMES.iter().enumerate() {
            let kind = if grid == GridId::Clean {
                "clean configuration"
            } else {
                "increment"
            };
            let _ = writeln!(
                out,
                "  <function name=\"{}\">",
                jsbsim_function_name(grid, c)
            );
            let _ = writeln!(
                out,
                "    <description>{name} {kind}, {} grid</description>",
                grid_slug(grid)
            );
            out.push_str("    <table>\n");
            out.push_str("      <independentVar lookup=\"row\">aero/alpha-deg</independentVar>\n");
            out.push_str(
                "      <independentVar lookup=\"column\">velocities/mach</independentVar>\n",
            );
            let _ = writeln!(
                out,
                "      <independentVar lookup=\"table\">{}</independentVar>",
                jsbsim_third_property(grid)
            );
            for (k, t) in third.iter().enumerate() {
                let _ = writeln!(out, "      <tableData breakPoint=\"{}\">", t.to_degrees());
                out.push_str("              ");
                for m in &mach {
                    let _ = write!(out, " {m}");
                }
                out.push('\n');
                for (j, a) in alpha.iter().enumerate() {
                    let _ = write!(out, "        {}", a.to_degrees());
                    for i in 0..mach.len() {
                        let v = at(i, j, k).values.map(|v| v.to_array()[c]);
                        let _ = write!(out, " {}", value_text(v));
                    }
                    out.push('\n');
                }
                out.push_str("      </tableData>\n");
            }
            out.push_str("    </table>\n  </function>\n");
        }
    }
    out.push_str("</aerodynamics>\n");
    Ok(out)
}

/// Tudat independent-variable names of a grid's axes, in file order.
pub fn tudat_independent_variables(grid: GridId) -> [&'static str; 3] {
    let third = if grid == GridId::Clean {
        "sideslip_dependent"
    } else {
        "control_surface_deflection_dependent"
    };
    ["mach_number_dependent", "angle_of_attack_dependent", third]
}

/// One Tudat coefficient file: `<grid>_<coefficient>.txt`.
#[derive(Debug, Clone, PartialEq)]
pub struct TudatFile {
    /// File name.
    pub name: String,
    /// File text.
    pub text: String,
}

/// Tudat tabulated-coefficient files, one per coefficient and grid, in the
/// multi-dimensional format read by Tudat's
/// `input_output::MultiArrayFileReader<3>` (used by
/// `readTabulatedAerodynamicCoefficientsFromFiles` for the clean grid and
/// `readTabulatedControlIncrementAerodynamicCoefficientsFromFiles` for the
/// surface increments; tudatpy `tabulated_from_files` /
/// `tabulated_from_files_control_surface`):
///
/// ```text
/// 3                      number of independent variables
///                        (blank line)
/// M_0 M_1 ...            Mach
/// a_0 a_1 ...            angle of attack, rad
/// b_0 b_1 ...            sideslip (clean) or deflection (surface), rad
///                        (blank line)
/// then for each third-variable index k: n_mach rows (Mach index i) of
/// n_alpha values (alpha index j), followed by a blank line.
/// ```
///
/// The reader takes one file per component: force files (C_D, C_S, C_L)
/// with `areCoefficientsInAerodynamicFrame = true` and negative axis
/// direction, moment files (C_l, C_m, C_n) about the table's moment
/// reference point (in [`provenance_json`]). The reader skips empty lines
/// and lines starting with `#` (`readCoefficientsFile`), so each file
/// opens with `#` lines naming its content and the provenance; the sidecar
/// `PROVENANCE.json` written by [`write_all`] repeats it. Invalid nodes are
/// `nan` (read by `std::stod` as NaN).
pub fn tudat_files(
    table: &Table<'_>,
    provenance: &ExportProvenance,
) -> Result<Vec<TudatFile>, TableError> {
    let provenance_line = comment_block("#", table, provenance);
    let mut files = Vec::new();
    for (grid, axes) in grids(table) {
        let [mach, alpha, third] = axis_values(&axes);
        let nodes = grid_nodes(table, grid)?;
        let at = |i: usize, j: usize, k: usize| &nodes[(i * alpha.len() + j) * third.len() + k];
        for (c, name) in COEFFICIENT_NAMES.iter().enumerate() {
            let [v1, v2, v3] = tudat_independent_variables(grid);
            let mut text = format!(
                "# {name} {} grid; independent variables {v1}, {v2} (rad), {v3} (rad)\n\
                 # blocks: one per {v3} value, rows = Mach, columns = angle of attack\n\
                 {provenance_line}3\n\n",
                grid_slug(grid)
            );
            for axis in [&mach, &alpha, &third] {
                let line: Vec<String> = axis.iter().map(|x| x.to_string()).collect();
                text.push_str(&line.join(" "));
                text.push('\n');
            }
            text.push('\n');
            for k in 0..third.len() {
                for i in 0..mach.len() {
                    let row: Vec<String> = (0..alpha.len())
                        .map(|j| value_text(at(i, j, k).values.map(|v| v.to_array()[c])))
                        .collect();
                    text.push_str(&row.join(" "));
                    text.push('\n');
                }
                text.push('\n');
            }
            files.push(TudatFile {
                name: format!("{}_{name}.txt", grid_slug(grid)),
                text,
            });
        }
    }
    Ok(files)
}

/// Paths written by [`write_all`].
#[derive(Debug, Clone, PartialEq)]
pub struct ExportedFiles {
    /// `coefficients.csv`.
    pub csv: PathBuf,
    /// `coefficients.json`.
    pub json: PathBuf,
    /// `jsbsim_aerodynamics.xml`.
    pub jsbsim: PathBuf,
    /// `tudat/` holding the coefficient files and `PROVENANCE.json`.
    pub tudat_dir: PathBuf,
    /// Every Tudat file, provenance sidecar last.
    pub tudat_files: Vec<PathBuf>,
}

fn write_file(path: &Path, text: &str) -> Result<(), ExportError> {
    write_atomic(path, text.as_bytes()).map_err(|source| ExportError::Io {
        path: path.to_path_buf(),
        source,
    })
}

/// Decodes `table_bytes` and writes every export into `out_dir` (created
/// if missing), each file atomically.
pub fn write_all(
    table_bytes: &[u8],
    provenance: &ExportProvenance,
    out_dir: &Path,
) -> Result<ExportedFiles, ExportError> {
    let table = Table::parse(table_bytes)?;
    let csv = out_dir.join("coefficients.csv");
    write_file(&csv, &csv_string(&table, provenance)?)?;
    let json_path = out_dir.join("coefficients.json");
    let json_text = serde_json::to_string_pretty(&json_value(&table, provenance)?)
        .unwrap_or_else(|e| format!("{{\"error\": \"{e}\"}}"));
    write_file(&json_path, &json_text)?;
    let jsbsim = out_dir.join("jsbsim_aerodynamics.xml");
    write_file(&jsbsim, &jsbsim_xml(&table, provenance)?)?;
    let tudat_dir = out_dir.join("tudat");
    let mut tudat_paths = Vec::new();
    for file in tudat_files(&table, provenance)? {
        let path = tudat_dir.join(&file.name);
        write_file(&path, &file.text)?;
        tudat_paths.push(path);
    }
    let sidecar = tudat_dir.join("PROVENANCE.json");
    let sidecar_json = json!({
        "provenance": provenance_json(&table, provenance),
        "format": "Tudat MultiArrayFileReader<3>: Mach; alpha rad; beta or deflection rad",
        "independent_variables": {
            "clean": tudat_independent_variables(GridId::Clean),
            "surfaces": tudat_independent_variables(GridId::Surface(ControlSurface::BodyFlap)),
        },
    });
    write_file(
        &sidecar,
        &serde_json::to_string_pretty(&sidecar_json).unwrap_or_default(),
    )?;
    tudat_paths.push(sidecar);
    Ok(ExportedFiles {
        csv,
        json: json_path,
        jsbsim,
        tudat_dir,
        tudat_files: tudat_paths,
    })
}
