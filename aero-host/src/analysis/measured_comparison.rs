//! A table's clean coefficients against measured data (issue #18's
//! computed-against-measured plots): the measured points with their band,
//! the table's curve at the nearest Mach node, the difference at every
//! measured angle of attack, and one plot per quantity and Mach number.
//!
//! Measured files are the CSVs of `tests/data/validation/`: `#` comment
//! lines (source, units, uncertainty), one header row, then numbers. The
//! columns read are `mach`, `alpha_deg` and any of `c_l`, `c_d`, `c_m`,
//! `c_n` (normal force), `c_a` (axial force); the others are ignored, and
//! an empty cell is a value the source does not give. The
//! file's stated uncertainty is given per quantity by the caller, since the
//! files state it in prose.

use crate::plots::{ComparisonChart, MeasuredSeries, Series};
use serde::Serialize;
use stab_core::table::{GridId, Table};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// Why a comparison could not be made.
#[derive(Debug, thiserror::Error)]
pub enum ComparisonError {
    /// The measured file is malformed (file, line, what).
    #[error("{file}:{line}: {message}")]
    Measured {
        /// Measured file.
        file: String,
        /// 1-based line.
        line: usize,
        /// What is wrong.
        message: String,
    },
    /// The table cannot be read.
    #[error("table: {0}")]
    Table(String),
    /// An output could not be written.
    #[error("{0}")]
    Output(String),
}

/// A compared quantity.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize)]
pub enum Quantity {
    /// Lift coefficient.
    Lift,
    /// Drag coefficient.
    Drag,
    /// Pitching-moment coefficient (about the table's moment reference).
    Pitch,
    /// Normal-force coefficient, C_L cos(alpha) + C_D sin(alpha).
    Normal,
    /// Axial-force coefficient, C_D cos(alpha) - C_L sin(alpha).
    Axial,
}

impl Quantity {
    /// Every quantity, in report order.
    pub const ALL: [Self; 5] = [
        Self::Lift,
        Self::Drag,
        Self::Pitch,
        Self::Normal,
        Self::Axial,
    ];

    /// Position in [`Self::ALL`] (and in [`TableCurve::points`]).
    pub fn index(self) -> usize {
        self as usize
    }

    /// The CSV column name.
    pub fn column(self) -> &'static str {
        match self {
            Self::Lift => "c_l",
            Self::Drag => "c_d",
            Self::Pitch => "c_m",
            Self::Normal => "c_n",
            Self::Axial => "c_a",
        }
    }

    /// The symbol in reports and plots.
    pub fn symbol(self) -> &'static str {
        match self {
            Self::Lift => "C_L",
            Self::Drag => "C_D",
            Self::Pitch => "C_m",
            Self::Normal => "C_N",
            Self::Axial => "C_A",
        }
    }

    /// Parses a CSV column name.
    pub fn from_column(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|q| q.column() == name)
    }

    /// The quantity from a table node's (C_D, C_L, C_m) at alpha (rad).
    fn of_table_node(self, drag: f64, lift: f64, pitch: f64, alpha: f64) -> f64 {
        let (s, c) = alpha.sin_cos();
        match self {
            Self::Lift => lift,
            Self::Drag => drag,
            Self::Pitch => pitch,
            Self::Normal => lift * c + drag * s,
            Self::Axial => drag * c - lift * s,
        }
    }
}

/// One measured value.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct MeasuredPoint {
    /// Quantity.
    pub quantity: Quantity,
    /// Mach number.
    pub mach: f64,
    /// Angle of attack, deg.
    pub alpha_deg: f64,
    /// Value.
    pub value: f64,
}

/// A measured CSV: its header names and its numbered data rows (`#` and
/// empty lines skipped).
struct MeasuredCsv<'a> {
    file: &'a str,
    header_line: usize,
    names: Vec<&'a str>,
    rows: Vec<(usize, Vec<&'a str>)>,
}

impl<'a> MeasuredCsv<'a> {
    fn parse(text: &'a str, file: &'a str) -> Result<Self, ComparisonError> {
        let mut lines = text
            .lines()
            .enumerate()
            .map(|(i, l)| (i + 1, l.trim()))
            .filter(|(_, l)| !l.is_empty() && !l.starts_with('#'));
        let (header_line, header) = lines.next().ok_or_else(|| ComparisonError::Measured {
            file: file.to_owned(),
            line: 1,
            message: "no header row".into(),
        })?;
        let split = |l: &'a str| l.split(',').map(str::trim).collect::<Vec<_>>();
        Ok(Self {
            file,
            header_line,
            names: split(header),
            rows: lines.map(|(n, l)| (n, split(l))).collect(),
        })
    }

    fn error(&self, line: usize, message: String) -> ComparisonError {
        ComparisonError::Measured {
            file: self.file.to_owned(),
            line,
            message,
        }
    }

    fn column(&self, name: &str) -> Option<usize> {
        self.names.iter().position(|n| *n == name)
    }

    /// Cell `i` of a row: `None` when empty or absent (a value the source
    /// does not give), an error naming the line and column when not a
    /// finite number.
    fn cell(&self, line: usize, fields: &[&str], i: usize) -> Result<Option<f64>, ComparisonError> {
        match fields.get(i).copied() {
            None | Some("") => Ok(None),
            Some(text) => text
                .parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .map(Some)
                .ok_or_else(|| {
                    let name = self.names.get(i).copied().unwrap_or("?");
                    self.error(line, format!("{name} = {text:?} is not a finite number"))
                }),
        }
    }

    /// Like [`Self::cell`] for a value the row must have.
    fn required(&self, line: usize, fields: &[&str], i: usize) -> Result<f64, ComparisonError> {
        self.cell(line, fields, i)?.ok_or_else(|| {
            let name = self.names.get(i).copied().unwrap_or("?");
            self.error(line, format!("column {name} missing"))
        })
    }
}

/// Reads the measured points of a CSV (see the module docs).
pub fn read_measured(text: &str, file: &str) -> Result<Vec<MeasuredPoint>, ComparisonError> {
    let csv = MeasuredCsv::parse(text, file)?;
    let (Some(mach_column), Some(alpha_column)) = (csv.column("mach"), csv.column("alpha_deg"))
    else {
        return Err(csv.error(
            csv.header_line,
            "the header needs the columns mach and alpha_deg".into(),
        ));
    };
    let quantities: Vec<(usize, Quantity)> = csv
        .names
        .iter()
        .enumerate()
        .filter_map(|(i, n)| Quantity::from_column(n).map(|q| (i, q)))
        .collect();
    if quantities.is_empty() {
        return Err(csv.error(
            csv.header_line,
            "no column c_l, c_d, c_m, c_n or c_a to compare".into(),
        ));
    }
    let mut points = Vec::new();
    for (line, fields) in &csv.rows {
        let mach = csv.required(*line, fields, mach_column)?;
        let alpha_deg = csv.required(*line, fields, alpha_column)?;
        for &(i, quantity) in &quantities {
            if let Some(value) = csv.cell(*line, fields, i)? {
                points.push(MeasuredPoint {
                    quantity,
                    mach,
                    alpha_deg,
                    value,
                });
            }
        }
    }
    Ok(points)
}

/// One measured point against the table.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ComparedPoint {
    /// The measured point.
    pub measured: MeasuredPoint,
    /// Half width of its band (absent: the source states none).
    pub band: Option<f64>,
    /// The table's Mach node used.
    pub table_mach: f64,
    /// The table's value at the measured alpha (linear between valid alpha
    /// nodes at beta = 0); absent outside the table's alpha range.
    pub computed: Option<f64>,
}

impl ComparedPoint {
    /// Computed minus measured.
    pub fn difference(&self) -> Option<f64> {
        self.computed.map(|c| c - self.measured.value)
    }

    /// Whether the computed value lies inside the measured band.
    pub fn inside_band(&self) -> Option<bool> {
        self.difference().zip(self.band).map(|(d, b)| d.abs() <= b)
    }
}

/// The table's clean curve of every quantity at one Mach node: (alpha deg,
/// value) at the valid beta = 0 nodes.
#[derive(Debug, Clone, PartialEq)]
pub struct TableCurve {
    /// Mach node.
    pub mach: f64,
    /// Per quantity in [`Quantity::ALL`] order.
    pub points: [Vec<(f64, f64)>; 5],
}

/// The clean grid's curves at beta = 0 (the beta node nearest 0), one per
/// Mach node.
pub fn table_curves(table: &Table<'_>) -> Result<Vec<TableCurve>, ComparisonError> {
    let error = |e: stab_core::table::TableError| ComparisonError::Table(e.to_string());
    let axes = table.axes().clean;
    let [mach, alpha, beta] = crate::exports::axis_values(&axes);
    let beta0 = beta
        .iter()
        .enumerate()
        .min_by(|a, b| a.1.abs().total_cmp(&b.1.abs()))
        .map_or(0, |(k, _)| k);
    let mut curves = Vec::new();
    for (i, &m) in mach.iter().enumerate() {
        let mut points: [Vec<(f64, f64)>; 5] = Default::default();
        for (j, &a) in alpha.iter().enumerate() {
            let Some(v) = table
                .node_values(GridId::Clean, [i, j, beta0])
                .map_err(error)?
            else {
                continue;
            };
            let (drag, lift, pitch) = (f64::from(v.drag), f64::from(v.lift), f64::from(v.pitch));
            for (slot, q) in points.iter_mut().zip(Quantity::ALL) {
                slot.push((a.to_degrees(), q.of_table_node(drag, lift, pitch, a)));
            }
        }
        curves.push(TableCurve { mach: m, points });
    }
    Ok(curves)
}

/// Linear interpolation in a curve sorted by x; `None` outside it.
fn interpolate(curve: &[(f64, f64)], x: f64) -> Option<f64> {
    curve.windows(2).find_map(|w| match w {
        [(x0, y0), (x1, y1)] if (*x0..=*x1).contains(&x) && x1 > x0 => {
            Some(y0 + (y1 - y0) * (x - x0) / (x1 - x0))
        }
        _ => None,
    })
}

/// Compares every measured point whose Mach number is within
/// `mach_tolerance` of a table Mach node with the table there; points
/// farther from every node are left out (counted by the caller).
pub fn compare(
    curves: &[TableCurve],
    measured: &[MeasuredPoint],
    bands: &[(Quantity, f64)],
    mach_tolerance: f64,
) -> Vec<ComparedPoint> {
    measured
        .iter()
        .filter_map(|p| {
            let curve = curves
                .iter()
                .min_by(|a, b| (a.mach - p.mach).abs().total_cmp(&(b.mach - p.mach).abs()))
                .filter(|c| (c.mach - p.mach).abs() <= mach_tolerance)?;
            let slot = p.quantity.index();
            Some(ComparedPoint {
                measured: *p,
                band: bands.iter().find(|b| b.0 == p.quantity).map(|b| b.1),
                table_mach: curve.mach,
                computed: curve
                    .points
                    .get(slot)
                    .and_then(|c| interpolate(c, p.alpha_deg)),
            })
        })
        .collect()
}

/// The plots of a comparison: per quantity and measured Mach number, the
/// table's curve and the measured points with their band.
pub fn comparison_charts(
    curves: &[TableCurve],
    compared: &[ComparedPoint],
    label: &str,
    source: &str,
) -> Vec<(String, ComparisonChart)> {
    let mut keys: Vec<(Quantity, u64, u64)> = compared
        .iter()
        .map(|c| {
            (
                c.measured.quantity,
                c.measured.mach.to_bits(),
                c.table_mach.to_bits(),
            )
        })
        .collect();
    keys.sort();
    keys.dedup();
    keys.into_iter()
        .map(|(q, mach_bits, table_bits)| {
            let (mach, table_mach) = (f64::from_bits(mach_bits), f64::from_bits(table_bits));
            let slot = q.index();
            let computed = curves
                .iter()
                .find(|c| c.mach == table_mach)
                .and_then(|c| c.points.get(slot))
                .cloned()
                .unwrap_or_default();
            let points = compared
                .iter()
                .filter(|c| c.measured.quantity == q && c.measured.mach == mach)
                .map(|c| {
                    (
                        c.measured.alpha_deg,
                        c.measured.value,
                        c.band.unwrap_or(0.0),
                    )
                })
                .collect();
            let chart = ComparisonChart {
                title: format!("{label}: {} at Mach {mach}", q.symbol()),
                x_label: "alpha [deg]".into(),
                y_label: q.symbol().into(),
                computed: vec![Series {
                    label: format!("computed (table, M = {table_mach})"),
                    points: computed,
                }],
                measured: vec![MeasuredSeries {
                    label: format!("measured ({source})"),
                    points,
                }],
            };
            (format!("{}-M{mach:.3}.png", q.column()), chart)
        })
        .collect()
}

/// The comparison as Markdown: every point, and per quantity and Mach
/// number the largest difference and the share inside the band.
pub fn comparison_markdown(compared: &[ComparedPoint], label: &str, source: &str) -> String {
    let mut out = format!(
        "# {label} against {source}\n\nComputed: the table's clean grid at beta = 0 and the Mach node nearest the \
         measured Mach number, linear between alpha nodes. Band: the measured file's stated uncertainty (\"-\": none stated).\n\n\
         | quantity | Mach (measured / table) | alpha deg | measured | band | computed | computed - measured | inside band |\n\
         |---|---|---|---|---|---|---|---|\n"
    );
    for c in compared {
        let or_dash = |v: Option<f64>| v.map_or("-".to_string(), |v| format!("{v:+.4}"));
        let _ = writeln!(
            out,
            "| {} | {} / {} | {} | {:+.4} | {} | {} | {} | {} |",
            c.measured.quantity.symbol(),
            c.measured.mach,
            c.table_mach,
            c.measured.alpha_deg,
            c.measured.value,
            c.band.map_or("-".to_string(), |b| format!("{b}")),
            or_dash(c.computed),
            or_dash(c.difference()),
            match c.inside_band() {
                Some(true) => "yes",
                Some(false) => "**no**",
                None => "-",
            }
        );
    }
    out
}

/// Writes the slope comparison (`slopes.md`) and its plots into `out_dir`;
/// returns the written paths.
pub fn write_slope_comparison(
    out_dir: &Path,
    markdown: &str,
    charts: &[(String, ComparisonChart)],
) -> Result<Vec<PathBuf>, ComparisonError> {
    let output = |e: String| ComparisonError::Output(e);
    let md = out_dir.join("slopes.md");
    crate::sweep::write_atomic(&md, markdown.as_bytes())
        .map_err(|e| output(format!("{}: {e}", md.display())))?;
    let mut written = vec![md];
    for (name, chart) in charts {
        let path = out_dir.join(name);
        crate::plots::save(chart, &path, crate::plots::DEFAULT_SIZE)
            .map_err(|e| output(e.to_string()))?;
        written.push(path);
    }
    Ok(written)
}

/// Writes `comparison.md`, `comparison.json` and the plots into `out_dir`;
/// returns the written paths.
pub fn write_comparison(
    out_dir: &Path,
    curves: &[TableCurve],
    compared: &[ComparedPoint],
    label: &str,
    source: &str,
) -> Result<Vec<PathBuf>, ComparisonError> {
    let output = |e: String| ComparisonError::Output(e);
    let mut written = Vec::new();
    let md = out_dir.join("comparison.md");
    crate::sweep::write_atomic(&md, comparison_markdown(compared, label, source).as_bytes())
        .map_err(|e| output(format!("{}: {e}", md.display())))?;
    written.push(md);
    let json = out_dir.join("comparison.json");
    let bytes = serde_json::to_vec_pretty(compared).map_err(|e| output(e.to_string()))?;
    crate::sweep::write_atomic(&json, &bytes)
        .map_err(|e| output(format!("{}: {e}", json.display())))?;
    written.push(json);
    for (name, chart) in comparison_charts(curves, compared, label, source) {
        let path = out_dir.join(name);
        crate::plots::save(&chart, &path, crate::plots::DEFAULT_SIZE)
            .map_err(|e| output(e.to_string()))?;
        written.push(path);
    }
    Ok(written)
}

/// A slope quantity of a measured slope file (`mach` plus one of these
/// columns, with its uncertainty column when the file has one).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum Slope {
    /// Lift-curve slope at alpha 0, per deg (`c_l_alpha_per_deg`).
    LiftPerDeg,
    /// Normal-force slope at alpha 0, per rad (`c_n_alpha_per_rad`).
    NormalPerRad,
    /// Centre of pressure from the nose in body diameters (`x_cp_over_d`).
    CentreOfPressureD,
    /// Centre of pressure from the nose in calibres (`x_cp_cal_from_nose`).
    CentreOfPressureCal,
}

impl Slope {
    /// Every slope quantity with its value column, its absolute
    /// uncertainty column and its percentage (probable-error) column.
    pub const COLUMNS: [(Self, &'static str, &'static str, &'static str); 4] = [
        (
            Self::LiftPerDeg,
            "c_l_alpha_per_deg",
            "c_l_alpha_uncertainty_per_deg",
            "c_l_alpha_pe_pct",
        ),
        (
            Self::NormalPerRad,
            "c_n_alpha_per_rad",
            "c_n_alpha_uncertainty",
            "c_n_alpha_pe_pct",
        ),
        (
            Self::CentreOfPressureD,
            "x_cp_over_d",
            "x_cp_uncertainty_d",
            "x_cp_pe_pct",
        ),
        (
            Self::CentreOfPressureCal,
            "x_cp_cal_from_nose",
            "x_cp_uncertainty_cal",
            "x_cp_pe_pct",
        ),
    ];

    /// Position in [`Self::COLUMNS`] (and in [`table_slopes`]' arrays).
    fn index(self) -> usize {
        self as usize
    }

    fn symbol(self) -> &'static str {
        match self {
            Self::LiftPerDeg => "C_L_alpha [1/deg]",
            Self::NormalPerRad => "C_N_alpha [1/rad]",
            Self::CentreOfPressureD => "x_cp [D from the nose]",
            Self::CentreOfPressureCal => "x_cp [calibres from the nose]",
        }
    }

    fn file_stem(self) -> &'static str {
        Self::COLUMNS.get(self.index()).map_or("slope", |c| c.1)
    }
}

/// One measured slope with its band (absent: the file states none).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct MeasuredSlope {
    /// Quantity.
    pub slope: Slope,
    /// Mach number.
    pub mach: f64,
    /// Value.
    pub value: f64,
    /// Half width of the band.
    pub band: Option<f64>,
}

/// Whether a measured file is a slope file (its header has a slope
/// column), rather than one of coefficients against alpha.
pub fn is_slope_file(text: &str) -> bool {
    text.lines()
        .map(str::trim)
        .find(|l| !l.is_empty() && !l.starts_with('#'))
        .is_some_and(|header| {
            header
                .split(',')
                .any(|name| Slope::COLUMNS.iter().any(|c| c.1 == name.trim()))
        })
}

/// Reads a slope file: `mach` and any of [`Slope::COLUMNS`]; an empty
/// cell is a value the source does not give. The band is the absolute
/// uncertainty column, else the percentage column (a range report's
/// probable error) times the value.
pub fn read_measured_slopes(text: &str, file: &str) -> Result<Vec<MeasuredSlope>, ComparisonError> {
    let csv = MeasuredCsv::parse(text, file)?;
    let mach_column = csv
        .column("mach")
        .ok_or_else(|| csv.error(csv.header_line, "the header needs the column mach".into()))?;
    let slopes: Vec<(Slope, usize, Option<usize>, Option<usize>)> = Slope::COLUMNS
        .iter()
        .filter_map(|&(slope, value, band, percent)| {
            csv.column(value)
                .map(|v| (slope, v, csv.column(band), csv.column(percent)))
        })
        .collect();
    if slopes.is_empty() {
        return Err(csv.error(csv.header_line, "no slope column to compare".into()));
    }
    let mut out = Vec::new();
    for (line, fields) in &csv.rows {
        let mach = csv.required(*line, fields, mach_column)?;
        for &(slope, value_column, band_column, percent_column) in &slopes {
            let Some(value) = csv.cell(*line, fields, value_column)? else {
                continue;
            };
            let optional = |column: Option<usize>| match column {
                Some(i) => csv.cell(*line, fields, i),
                None => Ok(None),
            };
            let percent = optional(percent_column)?.map(|p| p / 100.0 * value.abs());
            out.push(MeasuredSlope {
                slope,
                mach,
                value,
                band: optional(band_column)?.or(percent),
            });
        }
    }
    Ok(out)
}

/// The table's slopes at alpha 0 per Mach node: the odd parts
/// (C(+a) - C(-a)) / 2a over the smallest alpha node pair +-a with valid
/// values (the odd part removes a mesh's zero-alpha offset); x_cp from the
/// odd parts of C_N and C_m about the table's moment reference,
/// x_cp = x_ref - (C_m / C_N) c_ref, in units of `length_m`.
pub fn table_slopes(
    table: &Table<'_>,
    curves: &[TableCurve],
    length_m: f64,
) -> Vec<(f64, [Option<f64>; 4])> {
    let reference = table.reference();
    curves
        .iter()
        .map(|curve| {
            let value_at = |q: Quantity, alpha: f64| {
                curve.points.get(q.index()).and_then(|points| {
                    points
                        .iter()
                        .find(|(a, _)| (a - alpha).abs() < 1e-9)
                        .map(|p| p.1)
                })
            };
            let pair = curve.points.get(Quantity::Lift.index()).and_then(|points| {
                points
                    .iter()
                    .map(|p| p.0)
                    .filter(|&a| a > 0.0 && value_at(Quantity::Lift, -a).is_some())
                    .min_by(f64::total_cmp)
            });
            let odd = |q: Quantity| {
                pair.and_then(|a| {
                    Some((value_at(q, a)? - value_at(q, -a)?) / (2.0 * a.to_radians()))
                })
            };
            let (lift, normal, pitch) = (
                odd(Quantity::Lift),
                odd(Quantity::Normal),
                odd(Quantity::Pitch),
            );
            let x_cp = normal
                .zip(pitch)
                .map(|(n, m)| (reference.moment_reference[0] - m / n * reference.c_ref) / length_m);
            (
                curve.mach,
                [lift.map(|l| l.to_radians()), normal, x_cp, x_cp],
            )
        })
        .collect()
}

/// Measured slopes against the table's (per Mach node, linear in Mach
/// between nodes; absent outside the table's Mach range): rows for the
/// report, and one plot per slope quantity against Mach.
pub fn compare_slopes(
    slopes: &[(f64, [Option<f64>; 4])],
    measured: &[MeasuredSlope],
    label: &str,
    source: &str,
) -> (String, Vec<(String, ComparisonChart)>) {
    let computed_curve = |s: Slope| -> Vec<(f64, f64)> {
        slopes
            .iter()
            .filter_map(|(m, v)| v.get(s.index()).copied().flatten().map(|x| (*m, x)))
            .collect()
    };
    let mut md = format!(
        "# {label}: slopes against {source}\n\nComputed: odd parts at alpha 0 of the table's clean grid (beta 0), linear in Mach between nodes.\n\n\
         | quantity | Mach | measured | band | computed | computed - measured | inside band |\n|---|---|---|---|---|---|---|\n"
    );
    let mut charts = Vec::new();
    for (slope, _, _, _) in Slope::COLUMNS {
        let rows: Vec<&MeasuredSlope> = measured.iter().filter(|m| m.slope == slope).collect();
        if rows.is_empty() {
            continue;
        }
        let curve = computed_curve(slope);
        for m in &rows {
            let computed = interpolate(&curve, m.mach);
            let difference = computed.map(|c| c - m.value);
            let _ = writeln!(
                md,
                "| {} | {} | {:.4} | {} | {} | {} | {} |",
                slope.symbol(),
                m.mach,
                m.value,
                m.band.map_or("-".into(), |b| format!("{b:.3}")),
                computed.map_or("-".into(), |c| format!("{c:.4}")),
                difference.map_or("-".into(), |d| format!("{d:+.4}")),
                match difference.zip(m.band).map(|(d, b)| d.abs() <= b) {
                    Some(true) => "yes",
                    Some(false) => "**no**",
                    None => "-",
                }
            );
        }
        charts.push((
            format!("{}-vs-mach.png", slope.file_stem()),
            ComparisonChart {
                title: format!("{label}: {}", slope.symbol()),
                x_label: "Mach".into(),
                y_label: slope.symbol().into(),
                computed: vec![Series {
                    label: format!("computed ({label})"),
                    points: curve,
                }],
                measured: vec![MeasuredSeries {
                    label: format!("measured ({source})"),
                    points: rows
                        .iter()
                        .map(|m| (m.mach, m.value, m.band.unwrap_or(0.0)))
                        .collect(),
                }],
            },
        ));
    }
    (md, charts)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn measured_rows_are_read_by_column_name_and_bad_cells_are_located() {
        let text = "# source: test\nmach,alpha_deg,c_l,other,c_m\n1.6,2.0,0.1,x,-0.01\n1.6,4.0,0.2,y,-0.02\n";
        let points = read_measured(text, "t.csv").unwrap();
        assert_eq!(points.len(), 4);
        assert_eq!(points[3].quantity, Quantity::Pitch);
        assert_eq!((points[3].alpha_deg, points[3].value), (4.0, -0.02));
        let gap = read_measured("mach,alpha_deg,c_l,c_d\n1.6,12.0,,0.155\n", "t.csv").unwrap();
        assert_eq!(gap.len(), 1, "the empty c_l cell is skipped");
        assert_eq!(gap[0].quantity, Quantity::Drag);
        let e = read_measured("mach,alpha_deg,c_l\n1.6,2.0,nan\n", "t.csv").unwrap_err();
        assert!(e.to_string().starts_with("t.csv:2:"), "{e}");
        assert!(e.to_string().contains("c_l"), "{e}");
        let e = read_measured("mach,c_l\n1.6,0.1\n", "t.csv").unwrap_err();
        assert!(e.to_string().contains("alpha_deg"), "{e}");
    }

    /// Exact: a linear curve is interpolated exactly, points outside the
    /// alpha range or the Mach tolerance get no computed value.
    #[test]
    fn points_are_compared_at_the_nearest_mach_node_between_alpha_nodes() {
        let line = vec![(0.0, 0.0), (4.0, 0.2), (8.0, 0.4)];
        let curve = TableCurve {
            mach: 1.62,
            points: [line.clone(), Vec::new(), Vec::new(), Vec::new(), Vec::new()],
        };
        let point = |mach, alpha_deg| MeasuredPoint {
            quantity: Quantity::Lift,
            mach,
            alpha_deg,
            value: 0.1,
        };
        let compared = compare(
            &[curve],
            &[point(1.602, 3.0), point(1.602, 10.0), point(2.0, 3.0)],
            &[(Quantity::Lift, 0.01)],
            0.05,
        );
        assert_eq!(compared.len(), 2, "Mach 2 is outside the tolerance");
        assert!((compared[0].computed.unwrap() - 0.15).abs() < 1e-15);
        assert_eq!(compared[0].inside_band(), Some(false));
        assert_eq!(compared[1].computed, None);
    }

    #[test]
    fn slope_files_are_read_with_their_uncertainty_columns() {
        let text = "# x\nmach,c_l_alpha_per_deg,c_l_alpha_uncertainty_per_deg,x_cp_over_d,x_cp_uncertainty_d\n1.62,0.044,0.001,5.7,\n";
        let slopes = read_measured_slopes(text, "s.csv").unwrap();
        assert_eq!(slopes.len(), 2);
        assert_eq!(
            (slopes[0].slope, slopes[0].band),
            (Slope::LiftPerDeg, Some(0.001))
        );
        assert_eq!(
            (slopes[1].slope, slopes[1].band),
            (Slope::CentreOfPressureD, None)
        );
        let e = read_measured_slopes("mach,c_n_alpha_per_rad\n2.0,abc\n", "s.csv").unwrap_err();
        assert!(e.to_string().starts_with("s.csv:2:"), "{e}");
    }

    #[test]
    fn indices_follow_the_listing_order() {
        for (i, q) in Quantity::ALL.into_iter().enumerate() {
            assert_eq!(q.index(), i);
        }
        for (i, c) in Slope::COLUMNS.iter().enumerate() {
            assert_eq!(c.0.index(), i);
        }
    }

    #[test]
    fn normal_and_axial_force_follow_from_lift_and_drag() {
        let alpha = 0.3_f64;
        let (drag, lift) = (0.05, 0.4);
        let n = Quantity::Normal.of_table_node(drag, lift, 0.0, alpha);
        let a = Quantity::Axial.of_table_node(drag, lift, 0.0, alpha);
        // Rotating back to wind axes returns lift and drag.
        assert!((n * alpha.cos() - a * alpha.sin() - lift).abs() < 1e-15);
        assert!((n * alpha.sin() + a * alpha.cos() - drag).abs() < 1e-15);
    }
}
