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
//! `null` in the JSON and `nan` in the Tudat files (any interpolation
//! touching them yields NaN there instead of a silently invented number).
//! JSBSim rejects `nan` in table data, so its tables hold 0 there and a
//! companion property ([`JSBSIM_INVALID_WEIGHT`]) says when a lookup
//! touched such a node.
//!
//! A table with a rate grid (format version 2) also gets its nine rate
//! derivatives: a second CSV block, a `rate_grid` JSON member and JSBSim
//! damping functions; Tudat's tabulated coefficients have no rate
//! dependence, so the Tudat files leave them out. Without a rate grid every
//! output is byte-identical to the version-1 exports.
//!
//! Sign conventions differ between clients and are converted here: JSBSim's
//! SIDE axis points along +y of the wind frame like stab-core's C_S, Tudat's
//! C_S along -y (see [`tudat_value`]). The frames and the domain handling
//! are described for users in `docs/exports.md`.

use crate::sweep::write_atomic;
use serde::{Deserialize, Serialize};
use serde_json::{json, Value};
use stab_core::table::{
    CoefficientSet, ControlSurface, GridAxes, GridId, RateDerivativeSet, ReferenceQuantities,
    Table, TableError, COEFFICIENT_COUNT, RATE_DERIVATIVE_COUNT,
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
        GridId::Rates => "rates",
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
        // Nine values per node: see `rate_nodes`.
        GridId::Rates => {
            return Err(TableError::NoSuchNode {
                grid,
                indices: [0; 3],
            })
        }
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

/// Short rate-derivative names in [`RateDerivativeSet`] order, per unit
/// q c_ref/2V, p b_ref/2V, r b_ref/2V (side force along +y_a).
pub const RATE_DERIVATIVE_NAMES: [&str; RATE_DERIVATIVE_COUNT] = [
    "C_D_q", "C_L_q", "C_m_q", "C_S_p", "C_l_p", "C_n_p", "C_S_r", "C_l_r", "C_n_r",
];

/// One node of the rate grid.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RateNode {
    /// `[i_mach, i_alpha]`.
    pub indices: [usize; 2],
    /// `[mach, alpha_rad]`.
    pub point: [f64; 2],
    /// Stored derivatives, `None` at an invalid node.
    pub values: Option<RateDerivativeSet<f32>>,
}

/// The rate grid's axes `[mach, alpha_rad]` and its nodes.
pub type RateGridNodes = ([Vec<f64>; 2], Vec<RateNode>);

/// The rate grid's axes and every node in storage order (row-major Mach,
/// alpha); `None` for a table without a rate grid.
pub fn rate_nodes(table: &Table<'_>) -> Result<Option<RateGridNodes>, TableError> {
    let Some((mach_axis, alpha_axis)) = table.rate_axes() else {
        return Ok(None);
    };
    let mach: Vec<f64> = mach_axis.iter().collect();
    let alpha: Vec<f64> = alpha_axis.iter().collect();
    let mut nodes = Vec::with_capacity(mach.len() * alpha.len());
    for (i, &m) in mach.iter().enumerate() {
        for (j, &a) in alpha.iter().enumerate() {
            nodes.push(RateNode {
                indices: [i, j],
                point: [m, a],
                values: table.rate_node([i, j])?,
            });
        }
    }
    Ok(Some(([mach, alpha], nodes)))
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
    if let Some((_, nodes)) = rate_nodes(table)? {
        out.push_str(
            "# rate derivatives per unit q c_ref/2V, p b_ref/2V, r b_ref/2V (body axes x forward, y right, z down; C_S along +y_a), moments about the moment reference\n",
        );
        out.push_str("grid,i_mach,i_alpha,mach,alpha_deg");
        for name in RATE_DERIVATIVE_NAMES {
            let _ = write!(out, ",{name}");
        }
        out.push('\n');
        for node in nodes {
            let Some(values) = node.values else { continue };
            let [i, j] = node.indices;
            let [m, a] = node.point;
            let _ = write!(out, "rates,{i},{j},{m},{}", a.to_degrees());
            for v in values.to_array() {
                let _ = write!(out, ",{v}");
            }
            out.push('\n');
        }
    }
    Ok(out)
}

/// JSON member of the rate grid: axes, and per derivative an array
/// `[i_mach][i_alpha]` with `null` at invalid nodes.
fn rate_grid_json(axes: &[Vec<f64>; 2], nodes: &[RateNode]) -> Value {
    let [mach, alpha] = axes;
    let mut derivatives = serde_json::Map::new();
    for (d, name) in RATE_DERIVATIVE_NAMES.iter().enumerate() {
        let rows: Vec<Value> = nodes
            .chunks(alpha.len().max(1))
            .map(|row| {
                Value::Array(
                    row.iter()
                        .map(|n| {
                            n.values
                                .map_or(Value::Null, |v| f64::from(v.to_array()[d]).into())
                        })
                        .collect(),
                )
            })
            .collect();
        derivatives.insert((*name).to_string(), Value::Array(rows));
    }
    json!({
        "axes": {
            "mach": mach,
            "alpha_rad": alpha,
            "alpha_deg": alpha.iter().map(|a| a.to_degrees()).collect::<Vec<_>>(),
        },
        "per_unit": "q c_ref/2V, p b_ref/2V, r b_ref/2V; body axes x forward, y right, z down; C_S along +y_a",
        "node_order": "[i_mach][i_alpha]",
        "derivatives": derivatives,
    })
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
    let mut out = json!({
        "provenance": provenance_json(table, provenance),
        "node_order": "[i_mach][i_alpha][i_beta_or_deflection]",
        "grids": grids_json,
    });
    // Only with a rate grid, so that version-1 exports stay byte-identical.
    if let (Some((axes, nodes)), Some(object)) = (rate_nodes(table)?, out.as_object_mut()) {
        object.insert("rate_grid".to_string(), rate_grid_json(&axes, &nodes));
    }
    Ok(out)
}

/// JSBSim property of a grid's third axis (degrees).
///
/// Mapping (documented for the flight-model author):
/// `velocities/mach` = Mach, `aero/alpha-deg` = alpha, `aero/beta-deg` =
/// beta, `fcs/bodyflap-pos-deg`, `fcs/left-elevon-pos-deg`,
/// `fcs/right-elevon-pos-deg`, `fcs/rudder-pos-deg` = deflections
/// (stab-core signs: flap and elevons trailing edge down positive, rudder
/// clockwise seen from above positive). Except `fcs/rudder-pos-deg`, which
/// is JSBSim's own FCS rudder property (read here in stab-core's sign), the
/// `fcs/` names are not JSBSim built-ins: the exported `<aerodynamics>`
/// declares them with `<property>` so that a flight control system (or a
/// script) can drive them.
pub fn jsbsim_third_property(grid: GridId) -> &'static str {
    match grid {
        GridId::Clean => "aero/beta-deg",
        GridId::Surface(ControlSurface::BodyFlap) => "fcs/bodyflap-pos-deg",
        GridId::Surface(ControlSurface::ElevonLeft) => "fcs/left-elevon-pos-deg",
        GridId::Surface(ControlSurface::ElevonRight) => "fcs/right-elevon-pos-deg",
        GridId::Surface(ControlSurface::Rudder) => "fcs/rudder-pos-deg",
        // The rate grid is Mach x alpha and has no third property
        // (`grids` lists only the static grids; see `jsbsim_rate_table`).
        GridId::Rates => "aero/alpha-deg",
    }
}

/// Deflection properties JSBSim's FCS already defines (FGFCS ties
/// `fcs/rudder-pos-deg`): declaring them again draws a warning and changes
/// nothing, so they are left out of the `<property>` declarations.
const JSBSIM_BUILT_IN: [&str; 1] = ["fcs/rudder-pos-deg"];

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

/// Name of the JSBSim function holding the total of coefficient `c` (clean
/// value plus every surface increment, as stab-core evaluates it):
/// `aero/coefficient/<CD|CL|CS|Cl|Cm|Cn>`.
pub fn jsbsim_total_name(c: usize) -> String {
    format!(
        "aero/coefficient/{}",
        JSBSIM_COEFFICIENTS[c % COEFFICIENT_COUNT]
    )
}

/// Property that is 1 while any table variable (Mach, alpha, beta or a
/// deflection) is outside the range of a grid that uses it, else 0. JSBSim
/// tables clamp at their edges, exactly like stab-core's
/// `DomainPolicy::ClampAndFlag`; this is that policy's flag.
pub const JSBSIM_OUT_OF_DOMAIN: &str = "aero/stab/out-of-domain";

/// Property that is 1 while Mach or alpha is outside the rate grid, else 0
/// (written only for a table with a rate grid). The rate derivatives then
/// take the nearest edge value, as stab-core's rate look-up does; this is
/// its `RateFlags::any`. It is apart from [`JSBSIM_OUT_OF_DOMAIN`] because
/// stab-core does not count a clamped rate look-up as out of domain: a rate
/// grid is often a single alpha.
pub const JSBSIM_RATE_CLAMPED: &str = "aero/stab/rate-grid-clamped";

/// Property holding the interpolation weight that falls on invalid nodes
/// (not computed or not published). JSBSim has no NaN in tables, so those
/// nodes are written as 0; a value above 0 means the lookup touched one,
/// where stab-core would fail with `TableError::InvalidCell`.
pub const JSBSIM_INVALID_WEIGHT: &str = "aero/stab/invalid-node-weight";

/// The six JSBSim axes: name, [`COEFFICIENT_NAMES`] index and the reference
/// length property multiplying qbar * S for moments. JSBSim's DRAG, SIDE and
/// LIFT are wind-axis forces along -x_w, +y_w and -z_w (FGAerodynamics
/// negates only drag and lift before rotating with Tw2b), so stab-core's
/// C_S, which points along +y_a, goes into SIDE unchanged. ROLL, PITCH and
/// YAW are body-axis moments about the AERORP, which JSBSim then transfers
/// to the CG.
const JSBSIM_AXES: [(&str, usize, Option<&str>); 6] = [
    ("DRAG", 0, None),
    ("SIDE", 2, None),
    ("LIFT", 1, None),
    ("ROLL", 3, Some("metrics/bw-ft")),
    ("PITCH", 4, Some("metrics/cbarw-ft")),
    ("YAW", 5, Some("metrics/bw-ft")),
];

fn xml_escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace("--", "- -")
}

/// One grid's 3-D JSBSim `<table>`: rows alpha (deg), columns Mach, one
/// `<tableData>` per beta/deflection breakpoint (deg); `value(i, j, k)`
/// gives the entry at `[i_mach][i_alpha][i_third]`.
fn jsbsim_table(
    out: &mut String,
    grid: GridId,
    axes: &GridAxes<'_>,
    value: impl Fn(usize, usize, usize) -> String,
) {
    let [mach, alpha, third] = axis_values(axes);
    out.push_str("    <table>\n");
    out.push_str("      <independentVar lookup=\"row\">aero/alpha-deg</independentVar>\n");
    out.push_str("      <independentVar lookup=\"column\">velocities/mach</independentVar>\n");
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
                let _ = write!(out, " {}", value(i, j, k));
            }
            out.push('\n');
        }
        out.push_str("      </tableData>\n");
    }
    out.push_str("    </table>\n");
}

/// JSBSim names of the rate derivatives, [`RATE_DERIVATIVE_NAMES`] order.
const JSBSIM_RATE_DERIVATIVES: [&str; RATE_DERIVATIVE_COUNT] = [
    "CDq", "CLq", "Cmq", "CSp", "Clp", "Cnp", "CSr", "Clr", "Cnr",
];

/// Name of the JSBSim function holding rate derivative `d`
/// ([`RATE_DERIVATIVE_NAMES`] index): `aero/coefficient/<CDq|CLq|...|Cnr>`.
pub fn jsbsim_rate_function_name(d: usize) -> String {
    format!(
        "aero/coefficient/{}",
        JSBSIM_RATE_DERIVATIVES[d % RATE_DERIVATIVE_COUNT]
    )
}

/// JSBSim's non-dimensional pitch rate factor c/2V and roll/yaw factor
/// b/2V (FGAuxiliary), times the body rates relative to the air.
const JSBSIM_Q_HAT: [&str; 2] = ["velocities/q-aero-rad_sec", "aero/ci2vel"];
const JSBSIM_P_HAT: [&str; 2] = ["velocities/p-aero-rad_sec", "aero/bi2vel"];
const JSBSIM_R_HAT: [&str; 2] = ["velocities/r-aero-rad_sec", "aero/bi2vel"];

/// The damping terms of each [`JSBSIM_AXES`] entry (same order): rate
/// derivative index and the non-dimensional rate it multiplies. JSBSim's
/// p, q, r are about the flight-mechanics body axes (x forward, y right,
/// z down) like the table's, and DRAG, SIDE, LIFT take C_D, C_S (+y), C_L
/// with the static signs, so no term changes sign.
const JSBSIM_DAMPING: [&[(usize, [&str; 2])]; 6] = [
    &[(0, JSBSIM_Q_HAT)],
    &[(3, JSBSIM_P_HAT), (6, JSBSIM_R_HAT)],
    &[(1, JSBSIM_Q_HAT)],
    &[(4, JSBSIM_P_HAT), (7, JSBSIM_R_HAT)],
    &[(2, JSBSIM_Q_HAT)],
    &[(5, JSBSIM_P_HAT), (8, JSBSIM_R_HAT)],
];

/// Name of the JSBSim function holding the damping part of `axis` (a
/// [`JSBSIM_AXES`] name): `aero/force/<drag|side|lift>_damping` (lbs) or
/// `aero/moment/<roll|pitch|yaw>_damping` (lbs*ft).
pub fn jsbsim_damping_name(axis: &str) -> String {
    let kind = if matches!(axis, "DRAG" | "SIDE" | "LIFT") {
        "force"
    } else {
        "moment"
    };
    format!("aero/{kind}/{}_damping", axis.to_lowercase())
}

/// A rate-grid lookup in JSBSim form: a 2-D `<table>` (rows alpha deg,
/// columns Mach), a 1-D table in the one axis with more than one point, or
/// a `<value>` for a single node; `value(i, j)` gives the entry at
/// `[i_mach][i_alpha]`. JSBSim clamps at the edges and holds a single
/// point, as stab-core's rate look-up does.
fn jsbsim_rate_table(
    out: &mut String,
    axes: &[Vec<f64>; 2],
    value: impl Fn(usize, usize) -> String,
) {
    let [mach, alpha] = axes;
    let one_d = |out: &mut String, property: &str, points: &[f64], at: &dyn Fn(usize) -> String| {
        out.push_str("    <table>\n");
        let _ = writeln!(
            out,
            "      <independentVar lookup=\"row\">{property}</independentVar>\n      <tableData>"
        );
        for (n, x) in points.iter().enumerate() {
            let _ = writeln!(out, "        {x} {}", at(n));
        }
        out.push_str("      </tableData>\n    </table>\n");
    };
    match (mach.len(), alpha.len()) {
        (1, 1) => {
            let _ = writeln!(out, "    <value>{}</value>", value(0, 0));
        }
        (_, 1) => one_d(out, "velocities/mach", mach, &|i| value(i, 0)),
        (1, _) => {
            let degrees: Vec<f64> = alpha.iter().map(|a| a.to_degrees()).collect();
            one_d(out, "aero/alpha-deg", &degrees, &|j| value(0, j));
        }
        _ => {
            out.push_str("    <table>\n");
            out.push_str("      <independentVar lookup=\"row\">aero/alpha-deg</independentVar>\n");
            out.push_str(
                "      <independentVar lookup=\"column\">velocities/mach</independentVar>\n",
            );
            out.push_str("      <tableData>\n              ");
            for m in mach {
                let _ = write!(out, " {m}");
            }
            out.push('\n');
            for (j, a) in alpha.iter().enumerate() {
                let _ = write!(out, "        {}", a.to_degrees());
                for i in 0..mach.len() {
                    let _ = write!(out, " {}", value(i, j));
                }
                out.push('\n');
            }
            out.push_str("      </tableData>\n    </table>\n");
        }
    }
}

/// The rate-derivative functions ([`jsbsim_rate_function_name`]) and, if
/// the grid has invalid nodes, their indicator function; returns the
/// indicator's `<property>` for [`JSBSIM_INVALID_WEIGHT`].
fn jsbsim_rate_functions(
    out: &mut String,
    axes: &[Vec<f64>; 2],
    nodes: &[RateNode],
) -> Option<String> {
    let n_alpha = axes[1].len();
    let at = |i: usize, j: usize| &nodes[i * n_alpha + j];
    for (d, name) in RATE_DERIVATIVE_NAMES.iter().enumerate() {
        let _ = writeln!(
            out,
            "  <function name=\"{}\">\n    <description>{name}, rate grid, per unit q c/2V, p b/2V or r b/2V</description>",
            jsbsim_rate_function_name(d)
        );
        jsbsim_rate_table(out, axes, |i, j| {
            at(i, j)
                .values
                .map_or_else(|| "0".to_string(), |v| v.to_array()[d].to_string())
        });
        out.push_str("  </function>\n");
    }
    if nodes.iter().all(|n| n.values.is_some()) {
        return None;
    }
    let name = "aero/stab/invalid-nodes_rates";
    let _ = writeln!(
        out,
        "  <function name=\"{name}\">\n    <description>1 at invalid nodes of the rate grid, else 0</description>"
    );
    jsbsim_rate_table(out, axes, |i, j| {
        if at(i, j).values.is_some() { "0" } else { "1" }.to_string()
    });
    out.push_str("  </function>\n");
    Some(format!("<property>{name}</property>"))
}

/// The damping function of axis `index` of [`JSBSIM_AXES`]: qbar * S
/// (* length) * sum of derivative * rate * (length / 2V).
fn jsbsim_damping_function(index: usize) -> String {
    let (axis, _, length) = JSBSIM_AXES[index];
    let terms: Vec<String> = JSBSIM_DAMPING[index]
        .iter()
        .map(|(d, [rate, factor])| {
            format!(
                "<product>{}</product>",
                property_list(&[
                    jsbsim_rate_function_name(*d),
                    (*rate).to_string(),
                    (*factor).to_string()
                ])
            )
        })
        .collect();
    let mut factors = vec!["aero/qbar-psf".to_string(), "metrics/Sw-sqft".to_string()];
    factors.extend(length.map(str::to_string));
    let unit = if length.is_some() { "lbs*ft" } else { "lbs" };
    format!(
        "    <function name=\"{}\">\n      <description>{axis} damping (rate derivatives), {unit}</description>\n      <product>{}{}</product>\n    </function>\n",
        jsbsim_damping_name(axis),
        property_list(&factors),
        sum_of(&terms)
    )
}

fn property_list(names: &[String]) -> String {
    names
        .iter()
        .map(|n| format!("<property>{n}</property>"))
        .collect()
}

/// `<sum>` of the given elements, or the element itself when there is one
/// (JSBSim's `<sum>` wants at least one argument, and a single one reads
/// better bare).
fn sum_of(terms: &[String]) -> String {
    match terms {
        [] => "<value>0</value>".to_string(),
        [one] => one.clone(),
        many => format!("<sum>{}</sum>", many.concat()),
    }
}

fn min_of(values: &[f64]) -> f64 {
    values.iter().copied().fold(f64::INFINITY, f64::min)
}

fn max_of(values: &[f64]) -> f64 {
    values.iter().copied().fold(f64::NEG_INFINITY, f64::max)
}

/// The `<lt>` and `<gt>` tests for `property` leaving `[low, high]`.
fn range_exit_terms(property: &str, low: f64, high: f64) -> [String; 2] {
    [("lt", low), ("gt", high)].map(|(op, bound)| {
        format!("<{op}><property>{property}</property><value>{bound}</value></{op}>")
    })
}

/// The `<lt>`/`<gt>` tests for leaving every grid's range, deduplicated.
fn out_of_domain_terms(table: &Table<'_>) -> Vec<String> {
    let mut terms: Vec<String> = Vec::new();
    let mut push = |property: &str, low: f64, high: f64| {
        for term in range_exit_terms(property, low, high) {
            if !terms.contains(&term) {
                terms.push(term);
            }
        }
    };
    let present = grids(table);
    for (grid, axes) in &present {
        push("velocities/mach", axes.mach.min(), axes.mach.max());
        push(
            "aero/alpha-deg",
            axes.alpha.min().to_degrees(),
            axes.alpha.max().to_degrees(),
        );
        let third = &axes.beta_or_deflection;
        push(
            jsbsim_third_property(*grid),
            third.min().to_degrees(),
            third.max().to_degrees(),
        );
    }
    // A surface without a grid has the single-point domain {0} in stab-core.
    for surface in ControlSurface::ALL {
        let grid = GridId::Surface(surface);
        if !present.iter().any(|(g, _)| *g == grid) {
            push(jsbsim_third_property(grid), 0.0, 0.0);
        }
    }
    terms
}

/// The body of a complete JSBSim `<aerodynamics>` element (no XML header):
///
/// * `<property>` declarations (initial value 0) for the deflection
///   properties of [`jsbsim_third_property`] JSBSim does not define itself;
/// * one function per coefficient and grid ([`jsbsim_function_name`]),
///   each a 3-D table (rows alpha deg, columns Mach, one block per beta or
///   deflection breakpoint in deg), surface grids holding increments;
///   invalid nodes are written as 0 (JSBSim rejects `nan` in table data)
///   and reported through [`JSBSIM_INVALID_WEIGHT`];
/// * the totals ([`jsbsim_total_name`]), clean plus increments;
/// * [`JSBSIM_OUT_OF_DOMAIN`] and, with a rate grid, [`JSBSIM_RATE_CLAMPED`];
/// * the six `<axis>` elements: qbar * S * C for DRAG, SIDE, LIFT and
///   qbar * S * b * C_l, qbar * S * c * C_m, qbar * S * b * C_n for ROLL,
///   PITCH, YAW (metrics from [`jsbsim_metrics_xml`]);
/// * with a rate grid, the nine derivatives ([`jsbsim_rate_function_name`],
///   tables over the rate grid's axes, see `jsbsim_rate_table`) and in each
///   axis a second function [`jsbsim_damping_name`], e.g. qbar * S * c *
///   C_m_q * q * c/2V (`velocities/q-aero-rad_sec` * `aero/ci2vel`). Without
///   a rate grid the output is what it was before rate grids existed.
pub fn jsbsim_aerodynamics_element(table: &Table<'_>) -> Result<String, TableError> {
    let mut out = String::from("<aerodynamics>\n");
    out.push_str(
        "  <!-- Control surface deflections, deg, stab-core signs: body flap and \
         elevons trailing edge down positive, rudder clockwise seen from above positive. -->\n",
    );
    for surface in ControlSurface::ALL {
        let property = jsbsim_third_property(GridId::Surface(surface));
        if !JSBSIM_BUILT_IN.contains(&property) {
            let _ = writeln!(out, "  <property value=\"0\">{property}</property>");
        }
    }
    let mut invalid_terms = Vec::new();
    for (grid, axes) in grids(table) {
        let [_, alpha, third] = axis_values(&axes);
        let nodes = grid_nodes(table, grid)?;
        let at = |i: usize, j: usize, k: usize| &nodes[(i * alpha.len() + j) * third.len() + k];
        let kind = if grid == GridId::Clean {
            "clean configuration"
        } else {
            "increment"
        };
        for (c, name) in COEFFICIENT_NAMES.iter().enumerate() {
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
            jsbsim_table(&mut out, grid, &axes, |i, j, k| {
                at(i, j, k)
                    .values
                    .map_or_else(|| "0".to_string(), |v| v.to_array()[c].to_string())
            });
            out.push_str("  </function>\n");
        }
        if nodes.iter().any(|n| n.values.is_none()) {
            let name = format!("aero/stab/invalid-nodes_{}", grid_slug(grid));
            let _ = writeln!(out, "  <function name=\"{name}\">");
            out.push_str(
                "    <description>1 at invalid nodes of this grid, else 0</description>\n",
            );
            jsbsim_table(&mut out, grid, &axes, |i, j, k| {
                if at(i, j, k).values.is_some() {
                    "0"
                } else {
                    "1"
                }
                .to_string()
            });
            out.push_str("  </function>\n");
            invalid_terms.push(format!("<property>{name}</property>"));
        }
    }
    let rates = rate_nodes(table)?;
    if let Some((axes, nodes)) = &rates {
        invalid_terms.extend(jsbsim_rate_functions(&mut out, axes, nodes));
    }
    let present: Vec<GridId> = grids(table).into_iter().map(|(g, _)| g).collect();
    for (c, name) in COEFFICIENT_NAMES.iter().enumerate() {
        let terms: Vec<String> = present
            .iter()
            .map(|g| jsbsim_function_name(*g, c))
            .collect();
        let _ = writeln!(
            out,
            "  <function name=\"{}\">\n    <description>{} total: clean plus increments</description>\n    <sum>{}</sum>\n  </function>",
            jsbsim_total_name(c),
            name,
            property_list(&terms)
        );
    }
    let _ = writeln!(
        out,
        "  <function name=\"{JSBSIM_OUT_OF_DOMAIN}\">\n    <description>1 while a table variable is outside its grid (JSBSim clamps to the edge value), else 0</description>\n    <or>{}</or>\n  </function>",
        out_of_domain_terms(table).concat()
    );
    if let Some(([mach, alpha], _)) = &rates {
        let degrees: Vec<f64> = alpha.iter().map(|a| a.to_degrees()).collect();
        let mut terms = range_exit_terms("velocities/mach", min_of(mach), max_of(mach)).to_vec();
        terms.extend(range_exit_terms(
            "aero/alpha-deg",
            min_of(&degrees),
            max_of(&degrees),
        ));
        let _ = writeln!(
            out,
            "  <function name=\"{JSBSIM_RATE_CLAMPED}\">\n    <description>1 while Mach or alpha is outside the rate grid (the rate derivatives take the edge value), else 0</description>\n    <or>{}</or>\n  </function>",
            terms.concat()
        );
    }
    let _ = writeln!(
        out,
        "  <function name=\"{JSBSIM_INVALID_WEIGHT}\">\n    <description>interpolation weight on invalid nodes (written as 0); above 0 the coefficients are not the table's</description>\n    {}\n  </function>",
        sum_of(&invalid_terms)
    );
    for (index, (axis, c, length)) in JSBSIM_AXES.into_iter().enumerate() {
        let mut factors = vec!["aero/qbar-psf".to_string(), "metrics/Sw-sqft".to_string()];
        factors.extend(length.map(str::to_string));
        factors.push(jsbsim_total_name(c));
        let unit = if length.is_some() { "lbs*ft" } else { "lbs" };
        let _ = writeln!(
            out,
            "  <axis name=\"{axis}\">\n    <function name=\"aero/{}/{}\">\n      <description>{axis}, {unit}</description>\n      <product>{}</product>\n    </function>",
            if length.is_some() { "moment" } else { "force" },
            axis.to_lowercase(),
            property_list(&factors)
        );
        if rates.is_some() {
            out.push_str(&jsbsim_damping_function(index));
        }
        out.push_str("  </axis>\n");
    }
    out.push_str("</aerodynamics>\n");
    Ok(out)
}

/// JSBSim `<metrics>` element for the table: S, b and c from the table's
/// reference quantities and the AERORP at the table's moment reference
/// point. JSBSim's structural frame (x aft, y right, z up) has the same
/// axes as the mesh frame (x aft of the nose tip, y right, z up), so the
/// point is written unchanged, in metres.
pub fn jsbsim_metrics_xml(table: &Table<'_>) -> String {
    let r = table.reference();
    let [x, y, z] = r.moment_reference;
    format!(
        "<metrics>\n  <wingarea unit=\"M2\">{}</wingarea>\n  <wingspan unit=\"M\">{}</wingspan>\n  <chord unit=\"M\">{}</chord>\n  <location name=\"AERORP\" unit=\"M\">\n    <x>{x}</x>\n    <y>{y}</y>\n    <z>{z}</z>\n  </location>\n</metrics>\n",
        r.s_ref, r.b_ref, r.c_ref
    )
}

/// JSBSim aerodynamics XML document: the provenance as an XML comment, then
/// the `<aerodynamics>` element of [`jsbsim_aerodynamics_element`] (to
/// include in an aircraft file, with the `<metrics>` of
/// [`jsbsim_metrics_xml`]; [`jsbsim_aircraft_xml`] does both).
pub fn jsbsim_xml(table: &Table<'_>, provenance: &ExportProvenance) -> Result<String, TableError> {
    let mut out = String::from("<?xml version=\"1.0\"?>\n");
    let _ = writeln!(
        out,
        "<!-- {}-->",
        xml_escape(&comment_block("", table, provenance))
    );
    out.push_str(&jsbsim_aerodynamics_element(table)?);
    Ok(out)
}

/// Mass data of the example JSBSim aircraft.
#[derive(Debug, Clone, PartialEq)]
pub struct AircraftMass {
    /// Model name: the aircraft is `jsbsim/aircraft/<name>/<name>.xml`.
    pub name: String,
    /// Mass, kg.
    pub mass_kg: f64,
    /// Principal moments of inertia (Ixx, Iyy, Izz) in body axes, kg m^2
    /// (products of inertia zero).
    pub inertia_kg_m2: [f64; 3],
    /// Centre of mass in the mesh frame (x aft of the nose tip, y right,
    /// z up), m.
    pub center_of_mass: [f64; 3],
}

/// A complete JSBSim aircraft file (`<fdm_config>`): file header, the
/// table's [`jsbsim_metrics_xml`], mass and CG from `mass`, three
/// structural ground contacts (JSBSim refuses an aircraft without
/// `<ground_reactions>`), no propulsion (a glider, as HORUS-2B in TAEM),
/// and the [`jsbsim_aerodynamics_element`].
pub fn jsbsim_aircraft_xml(
    table: &Table<'_>,
    provenance: &ExportProvenance,
    mass: &AircraftMass,
) -> Result<String, TableError> {
    let mut out = String::from("<?xml version=\"1.0\"?>\n");
    let _ = writeln!(
        out,
        "<!-- {}-->",
        xml_escape(&comment_block("", table, provenance))
    );
    let name = xml_escape(&mass.name);
    let _ = writeln!(
        out,
        "<fdm_config name=\"{name}\" version=\"2.0\" release=\"ALPHA\">"
    );
    let _ = writeln!(
        out,
        "<fileheader>\n  <author>aero-host export</author>\n  <description>{name}: stab-core coefficient table as a JSBSim glider. Mesh frame = JSBSim structural frame (x aft of the nose tip, y right, z up), metres.</description>\n</fileheader>"
    );
    out.push_str(&jsbsim_metrics_xml(table));
    let [ixx, iyy, izz] = mass.inertia_kg_m2;
    let [cx, cy, cz] = mass.center_of_mass;
    let _ = writeln!(
        out,
        "<mass_balance>\n  <ixx unit=\"KG*M2\">{ixx}</ixx>\n  <iyy unit=\"KG*M2\">{iyy}</iyy>\n  <izz unit=\"KG*M2\">{izz}</izz>\n  <emptywt unit=\"KG\">{}</emptywt>\n  <location name=\"CG\" unit=\"M\">\n    <x>{cx}</x>\n    <y>{cy}</y>\n    <z>{cz}</z>\n  </location>\n</mass_balance>",
        mass.mass_kg
    );
    out.push_str(&jsbsim_ground_contacts(table));
    out.push_str(&jsbsim_aerodynamics_element(table)?);
    out.push_str("</fdm_config>\n");
    Ok(out)
}

/// Three STRUCTURE contacts (nose and two aft points, 1 m below the
/// reference line), placed from the reference lengths: they only keep
/// JSBSim from rejecting the file and the vehicle from sinking through the
/// ground on a test; they model no landing gear.
fn jsbsim_ground_contacts(table: &Table<'_>) -> String {
    let r = table.reference();
    let aft = 0.9 * r.c_ref;
    let half_span = 0.4 * r.b_ref;
    let mut out = String::from("<ground_reactions>\n");
    for (name, x, y) in [
        ("NOSE", 0.1 * r.c_ref, 0.0),
        ("LEFT_AFT", aft, -half_span),
        ("RIGHT_AFT", aft, half_span),
    ] {
        let _ = writeln!(
            out,
            "  <contact type=\"STRUCTURE\" name=\"{name}\">\n    <location unit=\"M\"><x>{x}</x><y>{y}</y><z>-1</z></location>\n    <static_friction>0.8</static_friction>\n    <dynamic_friction>0.5</dynamic_friction>\n    <spring_coeff unit=\"LBS/FT\">200000</spring_coeff>\n    <damping_coeff unit=\"LBS/FT/SEC\">20000</damping_coeff>\n  </contact>"
        );
    }
    out.push_str("</ground_reactions>\n");
    out
}

/// Tudat (C++) independent-variable names of a grid's axes, in file order
/// (`AerodynamicCoefficientsIndependentVariables` in
/// `tudat/astro/aerodynamics/aerodynamics.h`).
pub fn tudat_independent_variables(grid: GridId) -> [&'static str; 3] {
    let third = if grid == GridId::Clean {
        "angle_of_sideslip_dependent"
    } else {
        "control_surface_deflection_dependent"
    };
    ["mach_number_dependent", "angle_of_attack_dependent", third]
}

/// The same variables as tudatpy spells them
/// (`environment_setup.aerodynamic_coefficients.*`).
pub fn tudatpy_independent_variables(grid: GridId) -> [&'static str; 3] {
    let third = if grid == GridId::Clean {
        "sideslip_angle_dependent"
    } else {
        "control_surface_deflection_dependent"
    };
    ["mach_number_dependent", "angle_of_attack_dependent", third]
}

/// Tudat's single moment reference length: the table's c_ref. Tudat
/// multiplies all three moment coefficients by one length
/// (`AerodynamicCoefficientInterface::referenceLengths_` is a constant
/// vector of `referenceLength`), so C_l and C_n, which stab-core scales
/// with b_ref, are written multiplied by b_ref / c_ref; C_m is unchanged.
pub fn tudat_reference_length(table: &Table<'_>) -> f64 {
    table.reference().c_ref
}

/// Moment reference point in Tudat's body frame (x forward, y right,
/// z down, origin at the nose tip, the mesh frame's origin): the mesh
/// point (x aft, y right, z up) with x and z negated.
pub fn tudat_moment_reference_point(table: &Table<'_>) -> [f64; 3] {
    let [x, y, z] = table.reference().moment_reference;
    [-x, y, -z]
}

/// A stab-core coefficient (index `c` of [`COEFFICIENT_NAMES`]) as Tudat
/// reads it. Forces: Tudat's `negative_aerodynamic_frame_coefficients`
/// give F = -q S (C_D, C_S, C_L) in the aerodynamic frame (x along the
/// airspeed, y right, z down for zero bank; the same frame as stab-core),
/// so Tudat's C_S points left and is stab-core's C_S negated. Moments:
/// `body_fixed_frame_coefficients`, M = q S L (C_l, C_m, C_n) with the one
/// length of [`tudat_reference_length`].
pub fn tudat_value(c: usize, value: f64, reference: &ReferenceQuantities) -> f64 {
    let lateral = reference.b_ref / reference.c_ref;
    match c {
        2 => -value,
        3 | 5 => value * lateral,
        _ => value,
    }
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
/// Values are converted to Tudat's conventions by [`tudat_value`]: C_S is
/// negated (force frame `negative_aerodynamic_frame_coefficients`), C_l
/// and C_n are rescaled to the single reference length
/// [`tudat_reference_length`] (moment frame
/// `body_fixed_frame_coefficients`), about
/// [`tudat_moment_reference_point`]. The reader skips empty lines and
/// lines starting with `#` (`readCoefficientsFile`), so each file opens
/// with `#` lines naming its content, the conversion and the provenance;
/// the sidecar `PROVENANCE.json` written by [`write_all`] repeats them with
/// the settings to pass. Invalid nodes are `nan` (read by `std::stod` as
/// NaN).
pub fn tudat_files(
    table: &Table<'_>,
    provenance: &ExportProvenance,
) -> Result<Vec<TudatFile>, TableError> {
    let provenance_line = comment_block("#", table, provenance);
    let reference = table.reference();
    let mut files = Vec::new();
    for (grid, axes) in grids(table) {
        let [mach, alpha, third] = axis_values(&axes);
        let nodes = grid_nodes(table, grid)?;
        let at = |i: usize, j: usize, k: usize| &nodes[(i * alpha.len() + j) * third.len() + k];
        for (c, name) in COEFFICIENT_NAMES.iter().enumerate() {
            let [v1, v2, v3] = tudat_independent_variables(grid);
            let mut text = format!(
                "# {name} {} grid in Tudat's convention ({}); independent variables {v1}, {v2} (rad), {v3} (rad)\n\
                 # blocks: one per {v3} value, rows = Mach, columns = angle of attack\n\
                 {provenance_line}3\n\n",
                grid_slug(grid),
                tudat_conversion_note(c),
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
                        .map(|j| {
                            at(i, j, k).values.map_or_else(
                                || "nan".to_string(),
                                |v| {
                                    tudat_value(c, f64::from(v.to_array()[c]), &reference)
                                        .to_string()
                                },
                            )
                        })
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

fn tudat_conversion_note(c: usize) -> &'static str {
    match c {
        2 => "stab-core C_S negated: Tudat's C_S points along -y of the aerodynamic frame",
        3 | 5 => "stab-core value times b_ref / c_ref: Tudat's single reference length is c_ref",
        4 => "stab-core value, reference length c_ref",
        _ => "stab-core value",
    }
}

/// The Tudat settings matching [`tudat_files`], as JSON (the sidecar's
/// `tudat` member).
pub fn tudat_settings_json(table: &Table<'_>) -> Value {
    let r = table.reference();
    let surface = GridId::Surface(ControlSurface::BodyFlap);
    json!({
        "reference_area_m2": r.s_ref,
        "reference_length_m": tudat_reference_length(table),
        "moment_reference_point_body_m": tudat_moment_reference_point(table),
        "body_frame": "x forward, y right, z down, origin at the nose tip (mesh frame with x and z negated); give the centre of mass in the same frame",
        "force_coefficients_frame": "negative_aerodynamic_frame_coefficients",
        "moment_coefficients_frame": "body_fixed_frame_coefficients",
        "force_coefficient_files": {"0": "C_D", "1": "C_S", "2": "C_L"},
        "moment_coefficient_files": {"0": "C_l", "1": "C_m", "2": "C_n"},
        "independent_variables": {
            "clean": tudat_independent_variables(GridId::Clean),
            "surfaces": tudat_independent_variables(surface),
        },
        "independent_variables_tudatpy": {
            "clean": tudatpy_independent_variables(GridId::Clean),
            "surfaces": tudatpy_independent_variables(surface),
        },
        "conversions": {
            "C_S": "negated (stab-core C_S points along +y of the aerodynamic frame)",
            "C_l": format!("multiplied by b_ref / c_ref = {}", r.b_ref / r.c_ref),
            "C_n": format!("multiplied by b_ref / c_ref = {}", r.b_ref / r.c_ref),
        },
    })
}

/// Paths written by [`write_all`].
#[derive(Debug, Clone, PartialEq)]
pub struct ExportedFiles {
    /// `coefficients.csv`.
    pub csv: PathBuf,
    /// `coefficients.json`.
    pub json: PathBuf,
    /// `jsbsim_aerodynamics.xml` (the `<aerodynamics>` element).
    pub jsbsim: PathBuf,
    /// `jsbsim_metrics.xml` (the `<metrics>` element).
    pub jsbsim_metrics: PathBuf,
    /// `jsbsim/aircraft/<name>/<name>.xml`, when mass data was given.
    pub jsbsim_aircraft: Option<PathBuf>,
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
/// if missing), each file atomically; with `aircraft`, also the example
/// JSBSim aircraft of [`jsbsim_aircraft_xml`] under
/// `out_dir/jsbsim/aircraft/<name>/` (the layout JSBSim's `aircraft_path`
/// expects).
pub fn write_all(
    table_bytes: &[u8],
    provenance: &ExportProvenance,
    aircraft: Option<&AircraftMass>,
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
    let jsbsim_metrics = out_dir.join("jsbsim_metrics.xml");
    write_file(
        &jsbsim_metrics,
        &format!("<?xml version=\"1.0\"?>\n{}", jsbsim_metrics_xml(&table)),
    )?;
    let jsbsim_aircraft = match aircraft {
        Some(mass) => {
            let path = out_dir
                .join("jsbsim")
                .join("aircraft")
                .join(&mass.name)
                .join(format!("{}.xml", mass.name));
            write_file(&path, &jsbsim_aircraft_xml(&table, provenance, mass)?)?;
            Some(path)
        }
        None => None,
    };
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
        "tudat": tudat_settings_json(&table),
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
        jsbsim_metrics,
        jsbsim_aircraft,
        tudat_dir,
        tudat_files: tudat_paths,
    })
}

impl AircraftMass {
    /// The plan's vehicle: its mass and inertia, its first centre of mass
    /// (the one the sweep analyses with) or, without one, the plan's moment
    /// reference; named after the plan.
    pub fn from_plan(plan: &crate::plan::Plan) -> Self {
        Self {
            name: plan.name.clone(),
            mass_kg: plan.vehicle.mass,
            inertia_kg_m2: [plan.vehicle.ixx, plan.vehicle.iyy, plan.vehicle.izz],
            center_of_mass: plan
                .vehicle
                .centers_of_mass
                .first()
                .copied()
                .unwrap_or(plan.reference.moment_reference),
        }
    }
}

/// Why `aero-host export` failed, naming the file.
#[derive(Debug, thiserror::Error)]
pub enum ExportCommandError {
    /// A file could not be read.
    #[error("cannot read {path}: {source}")]
    Read {
        /// The file.
        path: PathBuf,
        /// The I/O error.
        source: std::io::Error,
    },
    /// The provenance JSON lacks a field or does not parse.
    #[error("{path}: {message}")]
    Provenance {
        /// The provenance file.
        path: PathBuf,
        /// What is wrong.
        message: String,
    },
    /// The plan held by the provenance does not parse.
    #[error("{path}: field `plan`: {source}")]
    Plan {
        /// The provenance file.
        path: PathBuf,
        /// The plan error.
        source: crate::plan::PlanError,
    },
    /// Writing the exports failed (or the table does not decode).
    #[error("{path}: {source}")]
    Export {
        /// The table file.
        path: PathBuf,
        /// The export error.
        source: ExportError,
    },
}

/// What `aero-host export` reads: the table, the sweep's provenance JSON
/// beside it (`<name>.provenance.json`, holding the plan text, the solver
/// settings and the per-case statistics) and an optional centre of mass
/// overriding the plan's for the JSBSim aircraft.
#[derive(Debug, Clone)]
pub struct ExportRequest<'a> {
    /// The `.stab` table.
    pub table: &'a Path,
    /// The provenance JSON.
    pub provenance: &'a Path,
    /// Output directory.
    pub out_dir: &'a Path,
    /// Centre of mass of the JSBSim aircraft, mesh frame, m.
    pub center_of_mass: Option<[f64; 3]>,
}

/// Writes every export of an existing table, as the sweep would have: the
/// [`ExportProvenance`] is rebuilt from the provenance JSON (plan text,
/// `mesh_level` and `cases`, `solver_settings`, the table's `generator` and
/// `wall_time_s`), the aircraft mass data from the plan.
pub fn export_from_files(request: &ExportRequest<'_>) -> Result<ExportedFiles, ExportCommandError> {
    let read = |path: &Path| {
        std::fs::read(path).map_err(|source| ExportCommandError::Read {
            path: path.to_path_buf(),
            source,
        })
    };
    let bytes = read(request.table)?;
    let provenance_path = request.provenance.to_path_buf();
    let bad = |message: String| ExportCommandError::Provenance {
        path: provenance_path.clone(),
        message,
    };
    let text = String::from_utf8(read(request.provenance)?)
        .map_err(|_| bad("not UTF-8 text".to_string()))?;
    let value: Value = serde_json::from_str(&text).map_err(|e| bad(e.to_string()))?;
    let field = |key: &str| {
        value
            .get(key)
            .cloned()
            .ok_or_else(|| bad(format!("field `{key}` missing")))
    };
    let plan_text = field("plan")?
        .as_str()
        .map(str::to_string)
        .ok_or_else(|| bad("field `plan`: expected the plan text".to_string()))?;
    let generator = field("generator")?
        .as_str()
        .map(str::to_string)
        .ok_or_else(|| bad("field `generator`: expected text".to_string()))?;
    let run_time_s = field("wall_time_s")?
        .as_f64()
        .ok_or_else(|| bad("field `wall_time_s`: expected a number".to_string()))?;
    let plan = crate::plan::Plan::parse(
        &plan_text,
        &provenance_path.display().to_string(),
        request.provenance.parent().unwrap_or(Path::new(".")),
    )
    .map_err(|source| ExportCommandError::Plan {
        path: provenance_path.clone(),
        source,
    })?;
    let provenance = ExportProvenance {
        plan: json!(plan_text),
        mesh_statistics: json!({ "level": field("mesh_level")?, "cases": field("cases")? }),
        solver_settings: field("solver_settings")?,
        code_version: format!(
            "{generator} (table); exported by aero-host {} export",
            env!("CARGO_PKG_VERSION")
        ),
        run_time_s,
    };
    let mut aircraft = AircraftMass::from_plan(&plan);
    if let Some(com) = request.center_of_mass {
        aircraft.center_of_mass = com;
    }
    write_all(&bytes, &provenance, Some(&aircraft), request.out_dir).map_err(|source| {
        ExportCommandError::Export {
            path: request.table.to_path_buf(),
            source,
        }
    })
}
