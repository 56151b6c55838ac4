//! PNG and SVG plots for the report directory, drawn with plotters from
//! plain data structs: line charts (coefficient curves, mode
//! characteristics against Mach), scatter charts (eigenvalue maps like
//! thesis Figure 7.17), histograms (Monte Carlo) and bar charts
//! (skin-friction share).
//!
//! Text uses the bundled DejaVu Sans (`assets/`, licence alongside),
//! registered with plotters' ab_glyph backend, so plots render the same on
//! a machine without system fonts. The format follows the file extension
//! (`.png` or `.svg`); files are written atomically.

use crate::exports::grids;
use crate::montecarlo::{ConditionResult, Histogram, ModeSample};
use crate::sweep::write_atomic;
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::FontStyle;
use stab_core::modes::ModeLabel;
use stab_core::table::{GridId, Table, TableError};
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

/// The bundled font (DejaVu Sans, see `assets/DejaVuSans-LICENSE.txt`).
const FONT: &[u8] = include_bytes!("../assets/DejaVuSans.ttf");
/// Family name the plots ask for.
const FAMILY: &str = "sans-serif";
/// Default image size, px.
pub const DEFAULT_SIZE: (u32, u32) = (900, 600);

/// Why a plot failed.
#[derive(Debug, thiserror::Error)]
pub enum PlotError {
    /// Drawing failed.
    #[error("drawing {path}: {message}")]
    Draw {
        /// Output file.
        path: PathBuf,
        /// What plotters reported.
        message: String,
    },
    /// The output file could not be written.
    #[error("cannot write {path}: {source}")]
    Io {
        /// Output file.
        path: PathBuf,
        /// The I/O error.
        source: std::io::Error,
    },
    /// The extension is neither `png` nor `svg`.
    #[error("{0}: plot files must end in .png or .svg")]
    Format(PathBuf),
    /// The bundled font could not be registered.
    #[error("bundled font rejected by plotters")]
    Font,
    /// Table data for the plot could not be read.
    #[error("table: {0}")]
    Table(String),
}

impl From<TableError> for PlotError {
    fn from(e: TableError) -> Self {
        Self::Table(e.to_string())
    }
}

fn ensure_font() -> Result<(), PlotError> {
    static REGISTERED: OnceLock<bool> = OnceLock::new();
    let ok = *REGISTERED
        .get_or_init(|| plotters::style::register_font(FAMILY, FontStyle::Normal, FONT).is_ok());
    if ok {
        Ok(())
    } else {
        Err(PlotError::Font)
    }
}

/// Draw error as text (plotters' error types are backend-generic).
type DrawResult = Result<(), String>;

fn text<E: std::fmt::Display>(e: E) -> String {
    e.to_string()
}

/// Something that can be drawn onto any plotters backend.
pub trait Plot {
    /// Draws onto `root` (already filled white).
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult
    where
        DB::ErrorType: 'static;
}

/// Renders `plot` to `path` (`.png` or `.svg`) at `size` px, atomically.
pub fn save<P: Plot>(plot: &P, path: &Path, size: (u32, u32)) -> Result<(), PlotError> {
    ensure_font()?;
    let draw_error = |message: String| PlotError::Draw {
        path: path.to_path_buf(),
        message,
    };
    let extension = path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    match extension.as_deref() {
        Some("svg") => {
            let mut svg = String::new();
            {
                let root = SVGBackend::with_string(&mut svg, size).into_drawing_area();
                root.fill(&WHITE).map_err(text).map_err(draw_error)?;
                plot.draw(&root).map_err(draw_error)?;
                root.present().map_err(text).map_err(draw_error)?;
            }
            write_atomic(path, svg.as_bytes()).map_err(|source| PlotError::Io {
                path: path.to_path_buf(),
                source,
            })
        }
        Some("png") => {
            let dir = path.parent().unwrap_or(Path::new("."));
            std::fs::create_dir_all(dir).map_err(|source| PlotError::Io {
                path: path.to_path_buf(),
                source,
            })?;
            let stem = path
                .file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_default();
            // The bitmap encoder picks the format from the extension, so the
            // temporary file keeps `.png`.
            let temp = dir.join(format!(".{stem}.tmp-{}.png", std::process::id()));
            {
                let root = BitMapBackend::new(&temp, size).into_drawing_area();
                root.fill(&WHITE).map_err(text).map_err(draw_error)?;
                plot.draw(&root).map_err(draw_error)?;
                root.present().map_err(text).map_err(draw_error)?;
            }
            std::fs::rename(&temp, path).map_err(|source| PlotError::Io {
                path: path.to_path_buf(),
                source,
            })
        }
        _ => Err(PlotError::Format(path.to_path_buf())),
    }
}

/// Renders `plot` into an RGB buffer (3 bytes per pixel, row-major), e.g.
/// to inspect pixels.
pub fn render_rgb<P: Plot>(plot: &P, size: (u32, u32)) -> Result<Vec<u8>, PlotError> {
    ensure_font()?;
    let mut buffer = vec![0u8; size.0 as usize * size.1 as usize * 3];
    {
        let draw_error = |message: String| PlotError::Draw {
            path: PathBuf::from("<buffer>"),
            message,
        };
        let root = BitMapBackend::with_buffer(&mut buffer, size).into_drawing_area();
        root.fill(&WHITE).map_err(text).map_err(draw_error)?;
        plot.draw(&root).map_err(draw_error)?;
        root.present().map_err(text).map_err(draw_error)?;
    }
    Ok(buffer)
}

/// One named curve or point group.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// Legend entry.
    pub label: String,
    /// (x, y) points; non-finite points are skipped.
    pub points: Vec<(f64, f64)>,
}

/// Lines with markers, one per series.
#[derive(Debug, Clone, PartialEq)]
pub struct LineChart {
    /// Caption.
    pub title: String,
    /// x-axis description.
    pub x_label: String,
    /// y-axis description.
    pub y_label: String,
    /// Curves.
    pub series: Vec<Series>,
    /// Fixed y range; points outside are clipped. `None`: fit the data.
    pub y_range: Option<(f64, f64)>,
}

/// Measured points with a band: (x, y, half width of the band).
#[derive(Debug, Clone, PartialEq)]
pub struct MeasuredSeries {
    /// Legend entry.
    pub label: String,
    /// (x, y, half band); a zero band draws the point alone.
    pub points: Vec<(f64, f64, f64)>,
}

/// Computed curves (lines) against measured points with vertical error
/// bars for their band.
#[derive(Debug, Clone, PartialEq)]
pub struct ComparisonChart {
    /// Caption.
    pub title: String,
    /// x-axis description.
    pub x_label: String,
    /// y-axis description.
    pub y_label: String,
    /// Computed curves.
    pub computed: Vec<Series>,
    /// Measured points.
    pub measured: Vec<MeasuredSeries>,
}

/// Markers only, a distinct marker and colour per series.
#[derive(Debug, Clone, PartialEq)]
pub struct ScatterChart {
    /// Caption.
    pub title: String,
    /// x-axis description.
    pub x_label: String,
    /// y-axis description.
    pub y_label: String,
    /// Point groups.
    pub series: Vec<Series>,
}

/// A histogram with a caption.
#[derive(Debug, Clone, PartialEq)]
pub struct HistogramChart {
    /// Caption.
    pub title: String,
    /// x-axis description.
    pub x_label: String,
    /// The counts.
    pub histogram: Histogram,
}

/// Several charts of one kind on a grid of panels, row by row.
#[derive(Debug, Clone, PartialEq)]
pub struct PanelGrid<P> {
    /// Panels per row.
    pub columns: usize,
    /// The panels.
    pub panels: Vec<P>,
}

impl<P> PanelGrid<P> {
    /// (rows, columns) of the layout: at least one of each.
    fn layout(&self) -> (usize, usize) {
        let columns = self.columns.clamp(1, self.panels.len().max(1));
        (self.panels.len().div_ceil(columns).max(1), columns)
    }

    /// Pixel size for panels of `panel` px each.
    pub fn size(&self, panel: (u32, u32)) -> (u32, u32) {
        let (rows, columns) = self.layout();
        (panel.0 * columns as u32, panel.1 * rows as u32)
    }
}

impl<P: Plot> Plot for PanelGrid<P> {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult
    where
        DB::ErrorType: 'static,
    {
        for (panel, area) in self.panels.iter().zip(root.split_evenly(self.layout())) {
            panel.draw(&area)?;
        }
        Ok(())
    }
}

/// Vertical bars, one per category.
#[derive(Debug, Clone, PartialEq)]
pub struct BarChart {
    /// Caption.
    pub title: String,
    /// y-axis description.
    pub y_label: String,
    /// (category, value).
    pub bars: Vec<(String, f64)>,
}

fn finite_points(series: &[Series]) -> impl Iterator<Item = (f64, f64)> + '_ {
    series
        .iter()
        .flat_map(|s| s.points.iter().copied())
        .filter(|(x, y)| x.is_finite() && y.is_finite())
}

/// Padded range of `values`; a degenerate range becomes +-1 (or +-10 %).
fn padded_range(values: impl Iterator<Item = f64>, include_zero: bool) -> (f64, f64) {
    let (mut lo, mut hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
        (lo.min(v), hi.max(v))
    });
    if include_zero {
        lo = lo.min(0.0);
        hi = hi.max(0.0);
    }
    if !lo.is_finite() || !hi.is_finite() {
        return (-1.0, 1.0);
    }
    if hi - lo <= f64::EPSILON * hi.abs().max(lo.abs()).max(1e-300) {
        let pad = if lo == 0.0 { 1.0 } else { 0.1 * lo.abs() };
        return (lo - pad, hi + pad);
    }
    let pad = 0.05 * (hi - lo);
    (lo - pad, hi + pad)
}

fn color(index: usize) -> RGBAColor {
    Palette99::pick(index).to_rgba()
}

fn draw_xy<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    title: &str,
    x_label: &str,
    y_label: &str,
    series: &[Series],
    lines: bool,
    y_range: Option<(f64, f64)>,
) -> DrawResult
where
    DB::ErrorType: 'static,
{
    let (x0, x1) = padded_range(finite_points(series).map(|p| p.0), false);
    let (y0, y1) = y_range
        .filter(|(lo, hi)| lo.is_finite() && hi.is_finite() && hi > lo)
        .unwrap_or_else(|| padded_range(finite_points(series).map(|p| p.1), !lines));
    let mut chart = ChartBuilder::on(root)
        .caption(title, (FAMILY, 22))
        .margin(12)
        .x_label_area_size(45)
        .y_label_area_size(70)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(text)?;
    chart
        .configure_mesh()
        .x_desc(x_label)
        .y_desc(y_label)
        .label_style((FAMILY, 14))
        .draw()
        .map_err(text)?;
    for (index, s) in series.iter().enumerate() {
        let c = color(index);
        // Points outside a fixed range are left out (plotters would pin
        // them to the edge), and lines are broken where they leave it.
        let inside = |(x, y): (f64, f64)| x.is_finite() && y.is_finite() && (y0..=y1).contains(&y);
        let points: Vec<(f64, f64)> = s.points.iter().copied().filter(|&p| inside(p)).collect();
        if lines {
            for run in s.points.split(|&p| !inside(p)).filter(|r| !r.is_empty()) {
                chart
                    .draw_series(LineSeries::new(run.to_vec(), c.stroke_width(2)))
                    .map_err(text)?;
            }
        }
        let label = s.label.clone();
        match index % 3 {
            0 => chart
                .draw_series(points.iter().map(|&p| Circle::new(p, 4, c.filled())))
                .map_err(text)?
                .label(label)
                .legend(move |(x, y)| Circle::new((x + 10, y), 4, c.filled())),
            1 => chart
                .draw_series(
                    points
                        .iter()
                        .map(|&p| TriangleMarker::new(p, 6, c.filled())),
                )
                .map_err(text)?
                .label(label)
                .legend(move |(x, y)| TriangleMarker::new((x + 10, y), 6, c.filled())),
            _ => chart
                .draw_series(points.iter().map(|&p| Cross::new(p, 5, c.stroke_width(2))))
                .map_err(text)?
                .label(label)
                .legend(move |(x, y)| Cross::new((x + 10, y), 5, c.stroke_width(2))),
        };
    }
    if !series.is_empty() {
        draw_legend(&mut chart, SeriesLabelPosition::UpperRight)?;
    }
    Ok(())
}

/// The chart type of the x-y plots.
type XyChart<'a, DB> = ChartContext<'a, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

fn draw_legend<'a, DB: DrawingBackend + 'a>(
    chart: &mut XyChart<'a, DB>,
    position: SeriesLabelPosition,
) -> DrawResult
where
    DB::ErrorType: 'static,
{
    chart
        .configure_series_labels()
        .label_font((FAMILY, 14))
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .position(position)
        .draw()
        .map_err(text)
}

impl Plot for LineChart {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult
    where
        DB::ErrorType: 'static,
    {
        draw_xy(
            root,
            &self.title,
            &self.x_label,
            &self.y_label,
            &self.series,
            true,
            self.y_range,
        )
    }
}

impl Plot for ComparisonChart {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult
    where
        DB::ErrorType: 'static,
    {
        let bars = self
            .measured
            .iter()
            .flat_map(|m| m.points.iter())
            .filter(|(x, y, e)| x.is_finite() && y.is_finite() && e.is_finite());
        let ends: Vec<(f64, f64)> = bars
            .clone()
            .flat_map(|&(x, y, e)| [(x, y - e.abs()), (x, y + e.abs())])
            .chain(finite_points(&self.computed))
            .collect();
        let (x0, x1) = padded_range(ends.iter().map(|p| p.0), false);
        let (y0, y1) = padded_range(ends.iter().map(|p| p.1), false);
        let mut chart = ChartBuilder::on(root)
            .caption(&self.title, (FAMILY, 22))
            .margin(12)
            .x_label_area_size(45)
            .y_label_area_size(70)
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(text)?;
        chart
            .configure_mesh()
            .x_desc(self.x_label.as_str())
            .y_desc(self.y_label.as_str())
            .label_style((FAMILY, 14))
            .draw()
            .map_err(text)?;
        for (index, s) in self.computed.iter().enumerate() {
            let c = color(index);
            let points: Vec<(f64, f64)> = s
                .points
                .iter()
                .copied()
                .filter(|(x, y)| x.is_finite() && y.is_finite())
                .collect();
            chart
                .draw_series(LineSeries::new(points.clone(), c.stroke_width(2)))
                .map_err(text)?
                .label(s.label.clone())
                .legend(move |(x, y)| PathElement::new([(x, y), (x + 20, y)], c.stroke_width(2)));
            chart
                .draw_series(points.iter().map(|&p| Circle::new(p, 3, c.filled())))
                .map_err(text)?;
        }
        for (index, m) in self.measured.iter().enumerate() {
            let c = color(self.computed.len() + index);
            let points: Vec<(f64, f64, f64)> = m
                .points
                .iter()
                .copied()
                .filter(|(x, y, e)| x.is_finite() && y.is_finite() && e.is_finite())
                .collect();
            chart
                .draw_series(points.iter().map(|&(x, y, e)| {
                    ErrorBar::new_vertical(x, y - e.abs(), y, y + e.abs(), c.stroke_width(2), 8)
                }))
                .map_err(text)?
                .label(m.label.clone())
                .legend(move |(x, y)| Cross::new((x + 10, y), 5, c.stroke_width(2)));
            chart
                .draw_series(
                    points
                        .iter()
                        .map(|&(x, y, _)| Cross::new((x, y), 5, c.stroke_width(2))),
                )
                .map_err(text)?;
        }
        // The legend goes into the upper corner with fewer points.
        let (x_mid, y_mid) = (0.5 * (x0 + x1), 0.5 * (y0 + y1));
        let upper = |left: bool| {
            ends.iter()
                .filter(|(x, y)| *y > y_mid && ((*x < x_mid) == left))
                .count()
        };
        let corner = if upper(true) <= upper(false) {
            SeriesLabelPosition::UpperLeft
        } else {
            SeriesLabelPosition::UpperRight
        };
        draw_legend(&mut chart, corner)
    }
}

impl Plot for ScatterChart {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult
    where
        DB::ErrorType: 'static,
    {
        draw_xy(
            root,
            &self.title,
            &self.x_label,
            &self.y_label,
            &self.series,
            false,
            None,
        )
    }
}

impl Plot for HistogramChart {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult
    where
        DB::ErrorType: 'static,
    {
        let h = &self.histogram;
        let width = h.bin_width();
        let (x0, x1) = padded_range([h.lower, h.upper].into_iter(), false);
        let top = h.counts.iter().copied().max().unwrap_or(0).max(1) as f64 * 1.08;
        let mut chart = ChartBuilder::on(root)
            .caption(&self.title, (FAMILY, 22))
            .margin(12)
            .x_label_area_size(45)
            .y_label_area_size(70)
            .build_cartesian_2d(x0..x1, 0.0..top)
            .map_err(text)?;
        chart
            .configure_mesh()
            .x_desc(self.x_label.as_str())
            .y_desc("samples")
            .max_light_lines(0)
            .label_style((FAMILY, 14))
            .draw()
            .map_err(text)?;
        let fill = color(0).mix(0.7).filled();
        chart
            .draw_series(h.counts.iter().enumerate().map(|(i, &n)| {
                let left = h.lower + i as f64 * width;
                Rectangle::new([(left, 0.0), (left + width, n as f64)], fill)
            }))
            .map_err(text)?;
        chart
            .draw_series(h.counts.iter().enumerate().map(|(i, &n)| {
                let left = h.lower + i as f64 * width;
                Rectangle::new(
                    [(left, 0.0), (left + width, n as f64)],
                    BLACK.stroke_width(1),
                )
            }))
            .map_err(text)?;
        Ok(())
    }
}

impl Plot for BarChart {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult
    where
        DB::ErrorType: 'static,
    {
        let n = self.bars.len().max(1);
        let (y0, y1) = padded_range(self.bars.iter().map(|b| b.1), true);
        let names: Vec<String> = self.bars.iter().map(|b| b.0.clone()).collect();
        let mut chart = ChartBuilder::on(root)
            .caption(&self.title, (FAMILY, 22))
            .margin(12)
            .x_label_area_size(45)
            .y_label_area_size(70)
            .build_cartesian_2d(-0.5..(n as f64 - 0.5), y0..y1)
            .map_err(text)?;
        chart
            .configure_mesh()
            .disable_x_mesh()
            .x_labels(n)
            .x_label_formatter(&|x: &f64| {
                let i = x.round();
                if (x - i).abs() < 1e-6 && i >= 0.0 {
                    names.get(i as usize).cloned().unwrap_or_default()
                } else {
                    String::new()
                }
            })
            .y_desc(self.y_label.as_str())
            .label_style((FAMILY, 14))
            .draw()
            .map_err(text)?;
        chart
            .draw_series(self.bars.iter().enumerate().map(|(i, (_, v))| {
                let x = i as f64;
                Rectangle::new([(x - 0.3, 0.0), (x + 0.3, *v)], color(i).filled())
            }))
            .map_err(text)?;
        Ok(())
    }
}

/// Stored curves of coefficient `coefficient` (index in
/// [`crate::exports::COEFFICIENT_NAMES`]) of the clean grid against alpha
/// (deg), one series per Mach, at the beta node nearest `beta_rad`.
/// Invalid nodes are left out of the curve.
pub fn coefficient_vs_alpha(
    table: &Table<'_>,
    coefficient: usize,
    beta_rad: f64,
) -> Result<Vec<Series>, TableError> {
    clean_curves(table, coefficient, beta_rad, Sweep::Alpha)
}

/// Stored curves of coefficient `coefficient` of the clean grid against
/// beta (deg), one series per Mach, at the alpha node nearest `alpha_rad`.
pub fn coefficient_vs_beta(
    table: &Table<'_>,
    coefficient: usize,
    alpha_rad: f64,
) -> Result<Vec<Series>, TableError> {
    clean_curves(table, coefficient, alpha_rad, Sweep::Beta)
}

#[derive(Clone, Copy, PartialEq)]
enum Sweep {
    Alpha,
    Beta,
}

fn nearest(axis: &[f64], value: f64) -> usize {
    axis.iter()
        .enumerate()
        .min_by(|a, b| (a.1 - value).abs().total_cmp(&(b.1 - value).abs()))
        .map_or(0, |(i, _)| i)
}

fn clean_curves(
    table: &Table<'_>,
    coefficient: usize,
    fixed_rad: f64,
    sweep: Sweep,
) -> Result<Vec<Series>, TableError> {
    let Some((_, axes)) = grids(table).into_iter().find(|(g, _)| *g == GridId::Clean) else {
        return Ok(Vec::new());
    };
    let [mach, alpha, beta] = crate::exports::axis_values(&axes);
    let (swept, fixed) = match sweep {
        Sweep::Alpha => (&alpha, nearest(&beta, fixed_rad)),
        Sweep::Beta => (&beta, nearest(&alpha, fixed_rad)),
    };
    let mut out = Vec::new();
    for (i, m) in mach.iter().enumerate() {
        let mut points = Vec::new();
        for (s, angle) in swept.iter().enumerate() {
            let indices = match sweep {
                Sweep::Alpha => [i, s, fixed],
                Sweep::Beta => [i, fixed, s],
            };
            if let Some(values) = table.node_values(GridId::Clean, indices)? {
                let v = values.to_array()[coefficient % 6];
                points.push((angle.to_degrees(), f64::from(v)));
            }
        }
        out.push(Series {
            label: format!("M = {m}"),
            points,
        });
    }
    Ok(out)
}

/// Eigenvalue map (thesis Figure 7.17): one marker group per mode label,
/// points (Re, Im) of every mode of every condition; complex pairs are
/// drawn with both members.
pub fn eigenvalue_map(title: &str, conditions: &[Vec<ModeSample>]) -> ScatterChart {
    let mut series: Vec<(ModeLabel, Series)> = Vec::new();
    for mode in conditions.iter().flatten() {
        let index = match series.iter().position(|(l, _)| *l == mode.label) {
            Some(i) => i,
            None => {
                series.push((
                    mode.label,
                    Series {
                        label: mode.label.abbreviation().to_string(),
                        points: Vec::new(),
                    },
                ));
                series.len() - 1
            }
        };
        let points = &mut series[index].1.points;
        points.push((mode.re, mode.im));
        if mode.im != 0.0 {
            points.push((mode.re, -mode.im));
        }
    }
    ScatterChart {
        title: title.to_string(),
        x_label: "Re(lambda) [1/s]".to_string(),
        y_label: "Im(lambda) [rad/s]".to_string(),
        series: series.into_iter().map(|(_, s)| s).collect(),
    }
}

/// Mode characteristic against Mach: one series per mode label with the
/// value `quantity` picks from each mode at each `(mach, modes)` point.
pub fn mode_characteristic_vs_mach(
    title: &str,
    y_label: &str,
    points: &[(f64, Vec<ModeSample>)],
    quantity: fn(&ModeSample) -> f64,
) -> LineChart {
    let mut series: Vec<((ModeLabel, usize), Series)> = Vec::new();
    for (mach, modes) in points {
        for (index, mode) in modes.iter().enumerate() {
            // Repeated labels (the two real roots of the former short
            // period) are separate curves, by rank within the label.
            let ordinal = modes[..index]
                .iter()
                .filter(|m| m.label == mode.label)
                .count();
            let key = (mode.label, ordinal);
            let value = (*mach, quantity(mode));
            match series.iter_mut().find(|(k, _)| *k == key) {
                Some((_, s)) => s.points.push(value),
                None => series.push((
                    key,
                    Series {
                        label: if ordinal == 0 {
                            mode.label.abbreviation().to_string()
                        } else {
                            format!("{} #{}", mode.label.abbreviation(), ordinal + 1)
                        },
                        points: vec![value],
                    },
                )),
            }
        }
    }
    LineChart {
        title: title.to_string(),
        x_label: "Mach".to_string(),
        y_label: y_label.to_string(),
        series: series.into_iter().map(|(_, s)| s).collect(),
        y_range: None,
    }
}

/// Monte Carlo histograms of one condition: for every mode, its signed
/// half-amplitude time (negative: minus the doubling time) and its damping
/// ratio, with the share of unstable samples in the caption. Returned with
/// a file-name stem, e.g. `M2.0_LO_half_time`.
pub fn mode_histograms(result: &ConditionResult) -> Vec<(String, HistogramChart)> {
    let mut out = Vec::new();
    for mode in &result.modes {
        let slug = mode.name().replace([' ', '#'], "");
        let unstable = 100.0 * mode.unstable_share;
        out.push((
            format!("{}_{slug}_half_time", result.name),
            HistogramChart {
                title: format!(
                    "{} {}: half time ({unstable:.0} % unstable)",
                    result.name,
                    mode.name()
                ),
                x_label: "t_1/2 [s] (negative: -doubling time)".to_string(),
                histogram: mode.half_time_s.histogram.clone(),
            },
        ));
        out.push((
            format!("{}_{slug}_damping", result.name),
            HistogramChart {
                title: format!(
                    "{} {}: damping ratio ({unstable:.0} % unstable)",
                    result.name,
                    mode.name()
                ),
                x_label: "damping ratio [-]".to_string(),
                histogram: mode.damping_ratio.histogram.clone(),
            },
        ));
    }
    out
}

/// The half-time and damping-ratio histograms of every mode of one
/// condition as two panel grids (file stems `<condition>_half_time`,
/// `<condition>_damping`).
pub fn mode_histogram_grids(result: &ConditionResult) -> Vec<(String, PanelGrid<HistogramChart>)> {
    let (half, damping): (Vec<_>, Vec<_>) = mode_histograms(result)
        .into_iter()
        .partition(|(stem, _)| stem.ends_with("_half_time"));
    let grid = |charts: Vec<(String, HistogramChart)>| PanelGrid {
        columns: 3,
        panels: charts.into_iter().map(|(_, chart)| chart).collect(),
    };
    vec![
        (format!("{}_half_time", result.name), grid(half)),
        (format!("{}_damping", result.name), grid(damping)),
    ]
}

/// The standard coefficient charts of a report, with file-name stems:
/// C_L, C_D and C_m against alpha per Mach at the beta node nearest 0, and
/// C_S, C_l and C_n against beta per Mach at the alpha node nearest
/// `lateral_alpha_rad`.
pub fn coefficient_charts(
    table: &Table<'_>,
    lateral_alpha_rad: f64,
) -> Result<Vec<(String, LineChart)>, TableError> {
    let names = crate::exports::COEFFICIENT_NAMES;
    let mut out = Vec::new();
    for c in [1usize, 0, 4] {
        out.push((
            format!("{}_vs_alpha", names[c]),
            LineChart {
                title: format!("{} against alpha (clean, beta = 0)", names[c]),
                x_label: "alpha [deg]".to_string(),
                y_label: names[c].to_string(),
                series: coefficient_vs_alpha(table, c, 0.0)?,
                y_range: None,
            },
        ));
    }
    for c in [2usize, 3, 5] {
        out.push((
            format!("{}_vs_beta", names[c]),
            LineChart {
                title: format!(
                    "{} against beta (clean, alpha = {:.1} deg node)",
                    names[c],
                    lateral_alpha_rad.to_degrees()
                ),
                x_label: "beta [deg]".to_string(),
                y_label: names[c].to_string(),
                series: coefficient_vs_beta(table, c, lateral_alpha_rad)?,
                y_range: None,
            },
        ));
    }
    Ok(out)
}

/// Window of the half-time chart, s: the handling ratings change at 1 and
/// 10 s doubling time (thesis 3.5); slow modes of hundreds of seconds would
/// flatten everything else, so they run off the chart (their values are in
/// the JSON results).
pub const HALF_TIME_WINDOW_S: f64 = 60.0;

/// Half-amplitude time (clipped to [`HALF_TIME_WINDOW_S`]), damping ratio
/// and natural frequency against Mach per mode, with file-name stems.
pub fn mode_characteristic_charts(points: &[(f64, Vec<ModeSample>)]) -> Vec<(String, LineChart)> {
    vec![
        (
            "modes_half_time".to_string(),
            LineChart {
                y_range: Some((-HALF_TIME_WINDOW_S, HALF_TIME_WINDOW_S)),
                ..mode_characteristic_vs_mach(
                    &format!(
                        "Half-amplitude time (negative: -doubling time), clipped to +-{HALF_TIME_WINDOW_S} s"
                    ),
                    "t_1/2 [s]",
                    points,
                    |m| m.half_time_s,
                )
            },
        ),
        (
            "modes_damping".to_string(),
            mode_characteristic_vs_mach("Damping ratio", "zeta [-]", points, |m| m.damping_ratio),
        ),
        (
            "modes_frequency".to_string(),
            mode_characteristic_vs_mach("Natural frequency", "omega_n [rad/s]", points, |m| {
                m.natural_frequency
            }),
        ),
    ]
}
