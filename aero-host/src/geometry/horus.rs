//! Parametric HORUS-2B wall surface.
//!
//! Construction (docs/geometry.md has the picture): the wing-body is one
//! structured surface over x stations (`i`) and, per station, a half section
//! from the top centre line out to the planform edge and back along the lower
//! side (`j`). At station x the section is the union of
//! - a convex superellipse fuselage of half-width `a(x)`, crown height
//!   `H_u(x)` and keel depth `H_l(x)` (both circular with the nose radius at the
//!   tip, tangent lines behind it), and
//! - a wing of local thickness `t/c * c(y) * naca00(xi)` about the wing plane,
//!   where `c(y)` and `xi` come from the cranked-delta planform edge `s(x)`,
//!   rounded at the planform edge (semicircular tip).
//!
//! Because `a(x)` and `s(x)` are constant aft of the tip leading edge, every
//! section there has the same spanwise node positions, so the body flap,
//! elevons and fin footprints are exact blocks of cells. The tip fins are
//! structured lofts standing on a two-cell-wide footprint on the wing tip;
//! the rudders are blocks of fin cells. The base is closed by a ladder of
//! vertical quads. Control surfaces rotate rigidly about their hinge lines;
//! the ring of neighbouring cells stretches to close the gap (a sealed hinge,
//! documented simplification).

use super::bodies::Symmetry;
use super::deflection::ControlSurface;
use super::surface::SurfaceMesh;
use super::GeometryError;
use serde::{Deserialize, Serialize};

/// The built-in default parameter file.
pub const DEFAULT_TOML: &str = include_str!("../../data/horus-2b.toml");

/// All HORUS-2B parameters (see `data/horus-2b.toml` for sources).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HorusParams {
    /// Vehicle name.
    pub name: String,
    /// Aerodynamic reference quantities.
    pub reference: ReferenceQuantities,
    /// Fuselage.
    pub fuselage: FuselageParams,
    /// Wing.
    pub wing: WingParams,
    /// Tip fins.
    pub fins: FinParams,
    /// Body flap.
    pub body_flap: BodyFlapParams,
    /// Elevons.
    pub elevons: ElevonParams,
    /// Rudders.
    pub rudders: RudderParams,
}

/// Reference quantities for coefficients.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ReferenceQuantities {
    /// S_ref, m^2.
    pub area: f64,
    /// c_ref, m.
    pub length: f64,
    /// b_ref, m.
    pub span: f64,
    /// Moment reference point x, m behind the nose tip.
    pub moment_x: f64,
    /// Moment reference point z, m.
    pub moment_z: f64,
}

/// Fuselage parameters, m.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
#[allow(missing_docs)]
pub struct FuselageParams {
    pub length: f64,
    pub nose_radius: f64,
    pub half_width: f64,
    pub full_width_x: f64,
    pub crown_height: f64,
    pub crown_x: f64,
    pub keel_depth: f64,
    pub keel_x: f64,
    pub section_exponent: f64,
    pub nose_part_length: f64,
}

/// Wing parameters, m.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
#[allow(missing_docs)]
pub struct WingParams {
    pub forebody_edge_y: f64,
    pub strake_x: f64,
    pub crank_x: f64,
    pub crank_y: f64,
    pub tip_leading_edge_x: f64,
    pub semi_span: f64,
    pub thickness_ratio: f64,
    pub plane_z: f64,
}

/// Tip-fin parameters, m.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
#[allow(missing_docs)]
pub struct FinParams {
    pub thickness: f64,
    pub thickness_taper: f64,
    pub top_z: f64,
    pub tip_chord: f64,
    pub inset: f64,
    /// Outward lean of the fin, deg (the top moves outboard by
    /// `(top_z - root z) tan(cant)`; the fin is sheared, not rotated, so its
    /// height and footprint stay). 0 (vertical) when absent.
    #[serde(default)]
    pub cant_deg: f64,
}

/// Body-flap parameters, m.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
#[allow(missing_docs)]
pub struct BodyFlapParams {
    pub chord: f64,
    pub span: f64,
}

/// Elevon parameters (m, m^2).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
#[allow(missing_docs)]
pub struct ElevonParams {
    pub chord: f64,
    pub inboard_y: f64,
    pub area_each: f64,
}

/// Rudder parameters.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
#[allow(missing_docs)]
pub struct RudderParams {
    pub chord: f64,
    pub lower_fraction: f64,
    pub upper_fraction: f64,
}

impl HorusParams {
    /// The built-in default (data/horus-2b.toml).
    pub fn default_horus() -> Self {
        // The embedded file is tested to parse; fall back loudly is impossible
        // without panicking, so the test `default_file_parses` guards it.
        Self::from_toml(DEFAULT_TOML, "built-in horus-2b.toml")
            .unwrap_or_else(|e| unreachable!("embedded default geometry is invalid: {e}"))
    }

    /// Parses and validates a parameter file.
    pub fn from_toml(text: &str, origin: &str) -> Result<Self, GeometryError> {
        let params: Self = toml::from_str(text).map_err(|e| GeometryError::Parse {
            origin: origin.to_owned(),
            message: e.to_string(),
        })?;
        params.validate()?;
        Ok(params)
    }

    /// Elevon outboard edge, m.
    pub fn elevon_outboard_y(&self) -> f64 {
        self.elevons.inboard_y + self.elevons.area_each / self.elevons.chord
    }

    /// Fin inboard and outboard face positions at the root, m.
    pub fn fin_faces_y(&self) -> (f64, f64) {
        let outboard = self.wing.semi_span - self.fins.inset;
        (outboard - self.fins.thickness, outboard)
    }

    /// Checks the ranges and ordering constraints the construction relies on.
    pub fn validate(&self) -> Result<(), GeometryError> {
        let f = &self.fuselage;
        let w = &self.wing;
        let bad = |field: &str, why: &str| {
            Err(GeometryError::Invalid {
                field: field.to_owned(),
                reason: why.to_owned(),
            })
        };
        let positive = [
            ("fuselage.length", f.length),
            ("fuselage.nose_radius", f.nose_radius),
            ("fuselage.half_width", f.half_width),
            ("fuselage.crown_height", f.crown_height),
            ("fuselage.keel_depth", f.keel_depth),
            ("fuselage.section_exponent", f.section_exponent),
            ("wing.thickness_ratio", w.thickness_ratio),
            ("fins.thickness", self.fins.thickness),
            ("fins.thickness_taper", self.fins.thickness_taper),
            ("fins.tip_chord", self.fins.tip_chord),
            ("body_flap.chord", self.body_flap.chord),
            ("body_flap.span", self.body_flap.span),
            ("elevons.chord", self.elevons.chord),
            ("elevons.area_each", self.elevons.area_each),
            ("rudders.chord", self.rudders.chord),
        ];
        for (name, v) in positive {
            if !(v.is_finite() && v > 0.0) {
                return bad(name, "must be a positive number");
            }
        }
        // The surface spacing is absolute (metres), so the node count grows
        // with the size: a 1e9 m fuselage would ask for billions of nodes.
        if f.length > MAX_FUSELAGE_LENGTH_M {
            return bad(
                "fuselage.length",
                &format!("{} m exceeds the {MAX_FUSELAGE_LENGTH_M} m limit", f.length),
            );
        }
        // Every other length is bounded by the fuselage length, so the node
        // count is bounded too (the input fuzz found an unbounded
        // nose_part_length taking over 20 GB).
        let stations = [
            ("fuselage.full_width_x", f.full_width_x),
            ("fuselage.crown_x", f.crown_x),
            ("fuselage.keel_x", f.keel_x),
            ("fuselage.nose_part_length", f.nose_part_length),
            ("wing.strake_x", w.strake_x),
            ("wing.crank_x", w.crank_x),
            ("wing.tip_leading_edge_x", w.tip_leading_edge_x),
        ];
        for (name, v) in stations {
            if !(v >= 0.0 && v <= f.length) {
                return bad(name, "must lie within [0, fuselage.length]");
            }
        }
        let sizes = [
            ("wing.semi_span", w.semi_span),
            ("wing.crank_y", w.crank_y),
            ("wing.forebody_edge_y", w.forebody_edge_y),
            ("wing.plane_z", w.plane_z),
            ("fuselage.nose_radius", f.nose_radius),
            ("fuselage.half_width", f.half_width),
            ("fuselage.crown_height", f.crown_height),
            ("fuselage.keel_depth", f.keel_depth),
            ("fins.top_z", self.fins.top_z),
            ("fins.thickness", self.fins.thickness),
            ("fins.inset", self.fins.inset),
            ("elevons.inboard_y", self.elevons.inboard_y),
        ];
        for (name, v) in sizes {
            if !(v.is_finite() && v.abs() <= f.length) {
                return bad(name, "must be finite and at most fuselage.length in size");
            }
        }
        if self.fins.thickness_taper.is_nan() || self.fins.thickness_taper > MAX_FIN_TAPER {
            return bad(
                "fins.thickness_taper",
                &format!("must not exceed {MAX_FIN_TAPER}"),
            );
        }
        // A wing thicker than this is no wing, and gmsh struggles for
        // minutes on the resulting slivers (thickness_ratio = 5 ran > 240 s).
        if w.thickness_ratio > MAX_THICKNESS_RATIO {
            return bad(
                "wing.thickness_ratio",
                &format!("must not exceed {MAX_THICKNESS_RATIO}"),
            );
        }
        if f.section_exponent > MAX_SECTION_EXPONENT {
            return bad(
                "fuselage.section_exponent",
                &format!("must not exceed {MAX_SECTION_EXPONENT}"),
            );
        }
        let r = f.nose_radius;
        if !(f.full_width_x > 2.0 * r && f.crown_x > 2.0 * r && f.keel_x > 2.0 * r) {
            return bad(
                "fuselage.full_width_x/crown_x/keel_x",
                "must lie behind two nose radii",
            );
        }
        if !(w.forebody_edge_y > f.half_width && w.forebody_edge_y > r) {
            return bad(
                "wing.forebody_edge_y",
                "must exceed fuselage.half_width and the nose radius",
            );
        }
        if !(f.full_width_x <= w.strake_x
            && w.strake_x < w.crank_x
            && w.crank_x < w.tip_leading_edge_x
            && w.tip_leading_edge_x < f.length)
        {
            return bad(
                "wing.crank_x",
                "need full_width_x <= strake_x < crank_x < tip_leading_edge_x < length",
            );
        }
        if !(w.forebody_edge_y <= w.crank_y && w.crank_y < w.semi_span) {
            return bad(
                "wing.crank_y",
                "need forebody_edge_y <= crank_y < semi_span",
            );
        }
        let (fin_in, _) = self.fin_faces_y();
        if self.body_flap.span / 2.0 >= f.half_width {
            return bad(
                "body_flap.span",
                "half span must be inside fuselage.half_width",
            );
        }
        if !(f.half_width < self.elevons.inboard_y && self.elevon_outboard_y() < fin_in) {
            return bad(
                "elevons",
                "need fuselage.half_width < inboard_y and outboard edge inboard of the fin",
            );
        }
        if f.length - self.elevons.chord <= w.tip_leading_edge_x {
            return bad(
                "elevons.chord",
                "the elevon hinge line must lie aft of wing.tip_leading_edge_x",
            );
        }
        if f.length - self.body_flap.chord <= w.strake_x {
            return bad(
                "body_flap.chord",
                "the body-flap hinge line must lie aft of wing.strake_x",
            );
        }
        if !(self.rudders.chord < self.fins.tip_chord
            && self.fins.tip_chord < f.length - w.tip_leading_edge_x)
        {
            return bad(
                "rudders.chord/fins.tip_chord",
                "need rudder chord < fin tip chord < wing tip chord",
            );
        }
        if !(0.0 < self.rudders.lower_fraction
            && self.rudders.lower_fraction < self.rudders.upper_fraction
            && self.rudders.upper_fraction < 1.0)
        {
            return bad(
                "rudders.lower_fraction/upper_fraction",
                "need 0 < lower < upper < 1",
            );
        }
        if self.fins.cant_deg.is_nan() || self.fins.cant_deg.abs() > MAX_FIN_CANT_DEG {
            return bad(
                "fins.cant_deg",
                &format!("must lie within +-{MAX_FIN_CANT_DEG} deg"),
            );
        }
        if !(self.fins.inset > 0.0 && self.fins.top_z > self.wing.plane_z + 0.5) {
            return bad(
                "fins.inset/top_z",
                "inset must be positive and the fin top at least 0.5 m above the wing plane",
            );
        }
        Ok(())
    }

    /// Analytic planform area of the full vehicle (both halves), m^2:
    /// twice the integral of the planform edge `s(x)`.
    pub fn planform_area(&self) -> f64 {
        let n = 20_000;
        let l = self.fuselage.length;
        let shape = Shape::new(self);
        let h = l / n as f64;
        // Simpson's rule; s(x) has a square-root behaviour only at the tip,
        // where the error is below 1e-6 m^2 at this n.
        let sum: f64 = (0..=n)
            .map(|k| {
                let wgt = if k == 0 || k == n {
                    1.0
                } else if k % 2 == 1 {
                    4.0
                } else {
                    2.0
                };
                wgt * shape.edge(k as f64 * h)
            })
            .sum();
        2.0 * sum * h / 3.0
    }
}

/// Smooth profile built from a circle of radius `r` at the origin side, a
/// tangent line to `(x1, y1)`, and the constant `y1` beyond.
#[derive(Debug, Clone, Copy)]
struct NoseProfile {
    r: f64,
    tangent_x: f64,
    tangent_y: f64,
    x1: f64,
    y1: f64,
}

impl NoseProfile {
    fn new(r: f64, x1: f64, y1: f64) -> Self {
        // Circle centre (r, 0); tangent from the external point (x1, y1).
        let (dx, dy) = (x1 - r, y1);
        let d = (dx * dx + dy * dy).sqrt();
        let alpha = dy.atan2(dx);
        let beta = (r / d).clamp(-1.0, 1.0).acos();
        let angle = alpha + beta;
        Self {
            r,
            tangent_x: r + r * angle.cos(),
            tangent_y: r * angle.sin(),
            x1,
            y1,
        }
    }

    fn at(&self, x: f64) -> f64 {
        if x <= 0.0 {
            0.0
        } else if x <= self.tangent_x {
            (self.r * self.r - (self.r - x).powi(2)).max(0.0).sqrt()
        } else if x < self.x1 {
            self.tangent_y
                + (self.y1 - self.tangent_y) * (x - self.tangent_x) / (self.x1 - self.tangent_x)
        } else {
            self.y1
        }
    }
}

/// Evaluates the surface functions of the construction.
#[derive(Debug, Clone)]
struct Shape {
    p: HorusParams,
    forebody_edge: NoseProfile,
    crown: NoseProfile,
    keel: NoseProfile,
}

impl Shape {
    fn new(p: &HorusParams) -> Self {
        let f = &p.fuselage;
        Self {
            p: p.clone(),
            forebody_edge: NoseProfile::new(f.nose_radius, f.full_width_x, p.wing.forebody_edge_y),
            crown: NoseProfile::new(f.nose_radius, f.crown_x, f.crown_height),
            keel: NoseProfile::new(f.nose_radius, f.keel_x, f.keel_depth),
        }
    }

    /// Planform edge s(x): nose circle, forebody line, strake, outboard panel, tip chord.
    fn edge(&self, x: f64) -> f64 {
        let w = &self.p.wing;
        let fx = self.p.fuselage.full_width_x;
        let lerp = |x0: f64, y0: f64, x1: f64, y1: f64| y0 + (y1 - y0) * (x - x0) / (x1 - x0);
        if x <= fx {
            self.forebody_edge.at(x)
        } else if x <= w.strake_x {
            w.forebody_edge_y
        } else if x <= w.crank_x {
            lerp(w.strake_x, w.forebody_edge_y, w.crank_x, w.crank_y)
        } else if x <= w.tip_leading_edge_x {
            lerp(w.crank_x, w.crank_y, w.tip_leading_edge_x, w.semi_span)
        } else {
            w.semi_span
        }
    }

    /// Leading-edge station of the spanwise position y (inverse of s).
    fn leading_edge_x(&self, y: f64) -> f64 {
        let (mut lo, mut hi) = (0.0, self.p.wing.tip_leading_edge_x);
        if y >= self.p.wing.semi_span {
            return hi;
        }
        for _ in 0..60 {
            let mid = 0.5 * (lo + hi);
            if self.edge(mid) < y {
                lo = mid
            } else {
                hi = mid
            }
        }
        0.5 * (lo + hi)
    }

    /// Fuselage half-width a(x): a fixed fraction of the edge on the forebody.
    fn fuselage_half_width(&self, x: f64) -> f64 {
        let f = &self.p.fuselage;
        let ratio = f.half_width / self.p.wing.forebody_edge_y;
        if x <= f.full_width_x {
            self.edge(x) * ratio
        } else {
            f.half_width
        }
    }

    fn wing_plane_z(&self, x: f64) -> f64 {
        let t = (x / self.p.fuselage.full_width_x).clamp(0.0, 1.0);
        self.p.wing.plane_z * t * t * (3.0 - 2.0 * t)
    }

    /// Wing thickness at (x, y) with the semicircular rounding at the edge.
    fn wing_thickness(&self, x: f64, y: f64) -> f64 {
        let l = self.p.fuselage.length;
        let x_le = self.leading_edge_x(y);
        let chord = l - x_le;
        if chord <= 0.0 {
            return 0.0;
        }
        let xi = ((x - x_le) / chord).clamp(0.0, 1.0);
        let t = 10.0 * self.p.wing.thickness_ratio * chord * naca_half_thickness(xi);
        let s = self.edge(x);
        let r = 0.5 * t;
        let d = s - y;
        if r > 0.0 && d < r {
            let u = 1.0 - (d / r).max(0.0);
            t * (1.0 - u * u).max(0.0).sqrt()
        } else {
            t
        }
    }

    /// Upper and lower surface heights at (x, y), y in [0, s(x)].
    fn heights(&self, x: f64, y: f64) -> (f64, f64) {
        let a = self.fuselage_half_width(x);
        let dome = if y < a {
            let q = self.p.fuselage.section_exponent;
            (1.0 - (y / a).powf(q)).max(0.0).powf(1.0 / q)
        } else {
            0.0
        };
        let zw = self.wing_plane_z(x);
        let half_t = 0.5 * self.wing_thickness(x, y);
        // The fuselage halves stand on the wing plane, so at y = a they meet
        // the wing surface and each section stays a height field in y.
        let upper = (zw + (self.crown.at(x) - zw) * dome).max(zw + half_t);
        let lower = (zw - (self.keel.at(x) + zw) * dome).min(zw - half_t);
        (upper, lower)
    }
}

/// Thickness distribution per unit thickness ratio / 10: the NACA 4-digit
/// polynomial (round leading edge, maximum 0.1 at 30 % chord) plus `0.03 xi^2`,
/// which opens the trailing edge to about a third of the maximum thickness: a
/// blunt base as on re-entry vehicles, and no sliver cells at the base.
fn naca_half_thickness(xi: f64) -> f64 {
    0.2969 * xi.sqrt() - 0.1260 * xi - 0.3516 * xi.powi(2) + 0.2843 * xi.powi(3)
        - 0.1015 * xi.powi(4)
        + 0.03 * xi * xi
}

/// Largest fuselage length, m: twenty times HORUS-2B, far beyond any
/// winged re-entry vehicle, yet small enough to keep the surface bounded.
pub const MAX_FUSELAGE_LENGTH_M: f64 = 500.0;
/// Largest wing thickness ratio (thickest practical aerofoils are ~0.3).
pub const MAX_THICKNESS_RATIO: f64 = 0.3;
/// Largest fin tip/root thickness ratio.
pub const MAX_FIN_TAPER: f64 = 10.0;

/// Largest fin cant, deg: beyond it the sheared fin's cells flatten.
pub const MAX_FIN_CANT_DEG: f64 = 45.0;
/// Largest superellipse exponent of the fuselage section.
pub const MAX_SECTION_EXPONENT: f64 = 20.0;

/// Surface resolution: 1 = coarse; counts scale linearly with it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HorusResolution {
    /// Multiplies all node counts.
    pub refinement: f64,
}

/// A built vehicle surface with its control surfaces.
#[derive(Debug, Clone)]
pub struct BuiltBody {
    /// Wall surface.
    pub surface: SurfaceMesh,
    /// Deflectable parts with hinge lines.
    pub control_surfaces: Vec<ControlSurface>,
}

/// How points are spread inside one segment between knots.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Spread {
    /// Half uniform, half cosine: mild clustering at both knots (hinge lines, junctions).
    Mild,
    /// Clustered at the end knot (planform edge, leading edge); 40 % uniform
    /// so the last cell is not a needle.
    End,
}

impl Spread {
    fn map(self, t: f64) -> f64 {
        use std::f64::consts::FRAC_PI_2;
        match self {
            Spread::Mild => 0.5 * t + 0.25 * (1.0 - (2.0 * FRAC_PI_2 * t).cos()),
            Spread::End => 0.4 * t + 0.6 * (FRAC_PI_2 * t).sin(),
        }
    }
}

/// Points between knots: `segments[k] = (cells, spread)` in `[knots[k], knots[k+1]]`.
fn clustered(knots: &[f64], segments: &[(usize, Spread)]) -> Vec<f64> {
    let mut out = vec![knots[0]];
    for (k, &(n, spread)) in segments.iter().enumerate() {
        let (a, b) = (knots[k], knots[k + 1]);
        let n = n.max(1);
        for i in 1..=n {
            let c = if i == n {
                1.0
            } else {
                spread.map(i as f64 / n as f64)
            };
            out.push(a + (b - a) * c);
        }
    }
    out
}

/// Blends two increasing fraction lists of equal length (convex combination
/// stays increasing).
fn blend(smooth: &[f64], aligned: &[f64], w: f64) -> Vec<f64> {
    smooth
        .iter()
        .zip(aligned)
        .map(|(s, a)| (1.0 - w) * s + w * a)
        .collect()
}

/// Axial stations: the local spacing follows the section half-perimeter
/// divided by the `m` nodes of a section side (about twice the spanwise
/// spacing, so forebody cells are not needles), is refined towards the
/// hinge stations, and is bounded to [0.1, 1.2] m / refinement. Stations are
/// equidistributed in the integral of 1/spacing inside each knot segment, so
/// every knot is a station.
fn axial_stations(shape: &Shape, knots: &[f64], m: usize, r: f64, hinges: &[f64]) -> Vec<f64> {
    let spacing = |x: f64| {
        let perimeter = 2.0 * shape.edge(x) + shape.crown.at(x) + shape.keel.at(x);
        let mut h = (perimeter / m as f64).clamp(0.1 / r, 1.2 / r);
        for &xh in hinges {
            h = h.min(0.25 / r + 0.5 * (x - xh).abs());
        }
        h
    };
    let samples = 400;
    let mut out = vec![knots[0]];
    for win in knots.windows(2) {
        let (a, b) = (win[0], win[1]);
        let dx = (b - a) / samples as f64;
        // Cumulative integral of 1/h at the sample points (midpoint rule).
        let mut cumulative = vec![0.0];
        for k in 0..samples {
            let x = a + (k as f64 + 0.5) * dx;
            cumulative.push(cumulative[k] + dx / spacing(x));
        }
        let total = cumulative[samples];
        let cells = (total.round() as usize).max(1);
        for c in 1..cells {
            let target = total * c as f64 / cells as f64;
            let k = cumulative
                .partition_point(|&v| v < target)
                .clamp(1, samples);
            let frac = (target - cumulative[k - 1]) / (cumulative[k] - cumulative[k - 1]);
            out.push(a + (k as f64 - 1.0 + frac) * dx);
        }
        out.push(b);
    }
    out
}

fn cells_for(length: f64, spacing: f64) -> usize {
    ((length / spacing).ceil() as usize).max(2)
}

/// Index of `value` in `list` (exact knot positions are reproduced exactly).
fn index_of(list: &[f64], value: f64) -> usize {
    list.iter()
        .enumerate()
        .min_by(|a, b| (a.1 - value).abs().total_cmp(&(b.1 - value).abs()))
        .map(|(i, _)| i)
        .unwrap_or(0)
}

/// Builds the HORUS wall surface (half model `y >= 0`, or full by mirroring).
pub fn build_horus(
    p: &HorusParams,
    res: HorusResolution,
    symmetry: Symmetry,
) -> Result<BuiltBody, GeometryError> {
    p.validate()?;
    let shape = Shape::new(p);
    let f = &p.fuselage;
    let w = &p.wing;
    let r = res.refinement.max(0.25);
    let l = f.length;

    // x stations: knots at every break and hinge line.
    let x_bf = l - p.body_flap.chord;
    let x_el = l - p.elevons.chord;
    let x_rud = l - p.rudders.chord;
    let mut x_knots = vec![
        0.0,
        f.nose_part_length,
        f.full_width_x,
        w.strake_x,
        w.crank_x,
        w.tip_leading_edge_x,
        x_bf,
        x_el,
        x_rud,
        l,
    ];
    x_knots.sort_by(f64::total_cmp);
    x_knots.dedup_by(|a, b| (*a - *b).abs() < 1e-9);

    // Spanwise fractions from the aft (constant) section: fuselage [0, a] and wing [a, s].
    let a_aft = f.half_width;
    let s_aft = w.semi_span;
    let (fin_in, fin_out) = p.fin_faces_y();
    let fus_knots = [0.0, p.body_flap.span / 2.0, a_aft];
    // Narrow gaps between knots (body-flap edge to fuselage side, fuselage side
    // to elevon) get as few cells as their width allows: each extra cell there
    // is a needle along the 0.5-1 m axial spacing.
    let gap_cells = |width: f64| ((width / (0.3 / r)).round() as usize).max(1);
    let fus_segments = [
        ((5.0 * r).ceil() as usize, Spread::Mild),
        (gap_cells(a_aft - p.body_flap.span / 2.0), Spread::Mild),
    ];
    let wing_knots = [
        a_aft,
        p.elevons.inboard_y,
        p.elevon_outboard_y(),
        fin_in,
        fin_out,
        s_aft,
    ];
    let wing_segments = [
        (gap_cells(p.elevons.inboard_y - a_aft), Spread::Mild),
        (
            cells_for(p.elevon_outboard_y() - p.elevons.inboard_y, 0.6 / r),
            Spread::Mild,
        ),
        (gap_cells(fin_in - p.elevon_outboard_y()), Spread::Mild),
        (1, Spread::Mild),
        ((2.0 * r).ceil() as usize, Spread::End),
    ];
    let fus_y = clustered(&fus_knots, &fus_segments);
    let mut wing_y = clustered(&wing_knots, &wing_segments);
    // Fin footprint: exactly two cells, split at the fin centre.
    let fin_j = index_of(&wing_y, fin_in);
    wing_y.insert(fin_j + 1, 0.5 * (fin_in + fin_out));
    let fus_frac: Vec<f64> = fus_y.iter().map(|y| y / a_aft).collect();
    let wing_frac: Vec<f64> = wing_y
        .iter()
        .map(|y| (y - a_aft) / (s_aft - a_aft))
        .collect();
    // Ahead of the strake the knots do not matter: blend from a spread over
    // the whole section (edge-clustered) to the aligned one, so the narrow
    // forebody gets no needle cells at the knots or in the chine.
    let n_fus = fus_frac.len() - 1; // last fuselage fraction == first wing fraction
    let n_wing = wing_frac.len() - 1;
    let section_smooth = clustered(&[0.0, 1.0], &[(n_fus + n_wing, Spread::End)]);
    let wing_smooth = clustered(&[0.0, 1.0], &[(n_wing, Spread::End)]);
    let smooth_step = |x: f64, x0: f64, x1: f64| {
        let t = ((x - x0) / (x1 - x0).max(1e-9)).clamp(0.0, 1.0);
        t * t * (3.0 - 2.0 * t)
    };
    // Forebody -> fuselage/wing split by the strake start; wing knots blend in
    // until the tip leading edge, where fins and elevons need them exactly.
    let split_weight = |x: f64| smooth_step(x, f.full_width_x, w.strake_x);
    let wing_weight = |x: f64| smooth_step(x, w.strake_x, w.tip_leading_edge_x);
    let m = n_fus + wing_frac.len() - 1; // edge index
    let xs = axial_stations(&shape, &x_knots, m, r, &[x_bf, x_el, x_rud]);

    let mut mesh = SurfaceMesh::default();
    mesh.symmetry_planes_y.push(0.0);
    let parts = Parts::new(&mut mesh);

    // Node grid: upper[i][j], lower[i][j] (j = m shared edge node); station 0 is the tip.
    let tip = mesh.push_node([0.0, 0.0, 0.0]);
    let mut upper: Vec<Vec<u32>> = vec![vec![tip; m + 1]];
    let mut lower: Vec<Vec<u32>> = vec![vec![tip; m + 1]];
    for &x in &xs[1..] {
        let a = shape.fuselage_half_width(x);
        let s = shape.edge(x);
        let wing_t = blend(&wing_smooth, &wing_frac, wing_weight(x));
        let split: Vec<f64> = fus_frac[..n_fus]
            .iter()
            .map(|t| t * a)
            .chain(wing_t.iter().map(|t| a + t * (s - a)))
            .collect();
        let whole: Vec<f64> = section_smooth.iter().map(|t| t * s).collect();
        let ys = blend(&whole, &split, split_weight(x));
        let mut up = Vec::with_capacity(m + 1);
        let mut lo = Vec::with_capacity(m + 1);
        for (j, &y) in ys.iter().enumerate() {
            let (zu, zl) = shape.heights(x, y);
            if j == m {
                let edge = mesh.push_node([x, y, shape.wing_plane_z(x)]);
                up.push(edge);
                lo.push(edge);
            } else {
                up.push(mesh.push_node([x, y, zu]));
                lo.push(mesh.push_node([x, y, zl]));
            }
        }
        upper.push(up);
        lower.push(lo);
    }
    let n = xs.len() - 1;
    let i_bf = index_of(&xs, x_bf);
    let i_el = index_of(&xs, x_el);
    let i_rud = index_of(&xs, x_rud);
    let i_fin = index_of(&xs, w.tip_leading_edge_x);
    let j_bf = index_of(&fus_y, p.body_flap.span / 2.0);
    let j_e0 = n_fus + index_of(&wing_y, p.elevons.inboard_y);
    let j_e1 = n_fus + index_of(&wing_y, p.elevon_outboard_y());
    let j_fin = n_fus + fin_j;
    // Wing cells lie outboard of the fuselage side a(x) (by their centre).
    let is_wing: Vec<Vec<bool>> = (0..n)
        .map(|i| {
            (0..m)
                .map(|j| {
                    let corners = [
                        upper[i][j],
                        upper[i + 1][j],
                        upper[i + 1][j + 1],
                        upper[i][j + 1],
                    ];
                    let (x, y) = corners.iter().fold((0.0, 0.0), |(sx, sy), &c| {
                        let p = mesh.nodes[c as usize];
                        (sx + 0.25 * p[0], sy + 0.25 * p[1])
                    });
                    y > shape.fuselage_half_width(x)
                })
                .collect()
        })
        .collect();
    let part_of = |i: usize, j: usize, is_upper: bool| -> u32 {
        let x_mid = 0.5 * (xs[i] + xs[i + 1]);
        if i >= i_el && (j_e0..j_e1).contains(&j) {
            parts.elevon
        } else if !is_upper && i >= i_bf && j < j_bf {
            parts.body_flap
        } else if x_mid < f.nose_part_length {
            parts.nose
        } else if is_wing[i][j] {
            parts.wing
        } else {
            parts.fuselage
        }
    };
    for i in 0..n {
        for j in 0..m {
            let fin_cell = i >= i_fin && (j_fin..j_fin + 2).contains(&j);
            if !fin_cell {
                // Upper side: increasing x then increasing y gives an upward normal.
                mesh.push_quad(
                    [
                        upper[i][j],
                        upper[i + 1][j],
                        upper[i + 1][j + 1],
                        upper[i][j + 1],
                    ],
                    part_of(i, j, true),
                );
            }
            mesh.push_quad(
                [
                    lower[i][j],
                    lower[i][j + 1],
                    lower[i + 1][j + 1],
                    lower[i + 1][j],
                ],
                part_of(i, j, false),
            );
        }
    }
    // Base: vertical ladder between upper and lower at the last station, normal +x.
    for j in 0..m {
        let part = if (j_e0..j_e1).contains(&j) {
            parts.elevon
        } else {
            parts.base
        };
        mesh.push_quad(
            [upper[n][j], lower[n][j], lower[n][j + 1], upper[n][j + 1]],
            part,
        );
    }

    let fin = FinBlock {
        i0: i_fin,
        i_rudder: i_rud,
        n,
        j_in: j_fin,
    };
    let rudder_hinge = build_fin(&mut mesh, p, &xs, &upper, &fin, &parts, res);

    let hinge_z_el = shape.wing_plane_z(x_el);
    let hinge_z_bf = shape.heights(x_bf, 0.0).1;
    let mut control_surfaces = vec![
        ControlSurface::flap("body_flap", [x_bf, 0.0, hinge_z_bf]),
        ControlSurface::flap("elevon_right", [x_el, 0.0, hinge_z_el]),
        ControlSurface::rudder("rudder_right", rudder_hinge),
    ];
    let surface = match symmetry {
        Symmetry::Half => mesh,
        Symmetry::Full => {
            let full = mesh.mirrored_about_y0(|name| name.replace("_right", "_left"));
            let mirrored: Vec<ControlSurface> = control_surfaces
                .iter()
                .filter(|c| c.part.ends_with("_right"))
                .map(|c| c.mirrored(c.part.replace("_right", "_left")))
                .collect();
            control_surfaces.extend(mirrored);
            full
        }
    };
    Ok(BuiltBody {
        surface,
        control_surfaces,
    })
}

/// Part ids of the half model.
struct Parts {
    nose: u32,
    fuselage: u32,
    wing: u32,
    base: u32,
    body_flap: u32,
    elevon: u32,
    fin: u32,
    rudder: u32,
}

impl Parts {
    fn new(mesh: &mut SurfaceMesh) -> Self {
        Self {
            nose: mesh.part("nose"),
            fuselage: mesh.part("fuselage"),
            wing: mesh.part("wing"),
            base: mesh.part("base"),
            body_flap: mesh.part("body_flap"),
            elevon: mesh.part("elevon_right"),
            fin: mesh.part("fin_right"),
            rudder: mesh.part("rudder_right"),
        }
    }
}

/// Index ranges of the fin footprint on the wing grid.
struct FinBlock {
    i0: usize,
    i_rudder: usize,
    n: usize,
    j_in: usize,
}

/// Lofts the right tip fin on its footprint and returns the rudder hinge point.
fn build_fin(
    mesh: &mut SurfaceMesh,
    p: &HorusParams,
    xs: &[f64],
    upper: &[Vec<u32>],
    fin: &FinBlock,
    parts: &Parts,
    res: HorusResolution,
) -> [f64; 3] {
    let (fin_in, fin_out) = p.fin_faces_y();
    let y_c = 0.5 * (fin_in + fin_out);
    let l = p.fuselage.length;
    let x_rud = l - p.rudders.chord;
    let x_tip_le = l - p.fins.tip_chord;
    let j = fin.j_in;
    // Footprint loop, counter-clockwise seen from above: inboard side aft,
    // rear centre, outboard side forward, front centre.
    // Each entry: (root node, station index, side: -1 inboard, 0 centre, +1 outboard, is_front).
    let mut loop_nodes: Vec<(u32, usize, i32, bool)> = Vec::new();
    for (i, row) in upper.iter().enumerate().take(fin.n + 1).skip(fin.i0) {
        loop_nodes.push((row[j], i, -1, false));
    }
    loop_nodes.push((upper[fin.n][j + 1], fin.n, 0, false));
    for i in (fin.i0..=fin.n).rev() {
        loop_nodes.push((upper[i][j + 2], i, 1, false));
    }
    loop_nodes.push((upper[fin.i0][j + 1], fin.i0, 0, true));

    let lean = p.fins.cant_deg.to_radians().tan();
    let rows = ((6.0 * res.refinement).ceil() as usize).max(4);
    let m_r0 = ((p.rudders.lower_fraction * rows as f64).round() as usize).clamp(1, rows - 2);
    let m_r1 =
        ((p.rudders.upper_fraction * rows as f64).round() as usize).clamp(m_r0 + 1, rows - 1);
    let mut grid: Vec<Vec<u32>> = vec![loop_nodes.iter().map(|e| e.0).collect()];
    let x0 = xs[fin.i0];
    for row in 1..=rows {
        let tau = row as f64 / rows as f64;
        let half_t = 0.5 * p.fins.thickness * (1.0 - tau * (1.0 - p.fins.thickness_taper));
        let x_le = x0 + tau * (x_tip_le - x0);
        let ring: Vec<u32> = loop_nodes
            .iter()
            .map(|&(root, i, side, is_front)| {
                let root_p = mesh.nodes[root as usize];
                let z = root_p[2] + tau * (p.fins.top_z - root_p[2]);
                let x_i = xs[i];
                let x = if x_i >= x_rud {
                    x_i
                } else {
                    x_le + (x_i - x0) / (x_rud - x0) * (x_rud - x_le)
                };
                let y = y_c + side as f64 * half_t + (z - root_p[2]) * lean;
                let x = if is_front { x - half_t } else { x };
                mesh.push_node([x, y, z])
            })
            .collect();
        grid.push(ring);
    }
    let k_count = loop_nodes.len();
    let in_rudder = |k: usize| loop_nodes[k].1 >= fin.i_rudder && !loop_nodes[k].3;
    for row in 0..rows {
        for k in 0..k_count {
            let k1 = (k + 1) % k_count;
            let rudder = (m_r0..m_r1).contains(&row) && in_rudder(k) && in_rudder(k1);
            let part = if rudder { parts.rudder } else { parts.fin };
            mesh.push_quad(
                [
                    grid[row][k],
                    grid[row][k1],
                    grid[row + 1][k1],
                    grid[row + 1][k],
                ],
                part,
            );
        }
    }
    // Top cap: ladder between inboard (k = q) and outboard (k = k_count - 2 - q) stations.
    let top = &grid[rows];
    let stations = fin.n - fin.i0; // inboard k = 0..=stations
    let inboard = |q: usize| top[q];
    let outboard = |q: usize| top[2 * stations + 2 - q];
    let front = top[k_count - 1];
    let rear = top[stations + 1];
    mesh.push_triangle([inboard(0), outboard(0), front], parts.fin);
    for q in 0..stations - 1 {
        mesh.push_quad(
            [inboard(q), inboard(q + 1), outboard(q + 1), outboard(q)],
            parts.fin,
        );
    }
    let last = stations - 1;
    mesh.push_triangle([inboard(last), inboard(stations), rear], parts.fin);
    mesh.push_triangle([inboard(last), rear, outboard(stations)], parts.fin);
    mesh.push_triangle(
        [inboard(last), outboard(stations), outboard(last)],
        parts.fin,
    );
    [x_rud, y_c, 0.0]
}
