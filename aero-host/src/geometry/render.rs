//! PNG picture of a wall surface: flat-shaded triangles in painter's order
//! with mesh edges, one colour per part, two views (from above and from
//! below), legend and title. Text uses the bundled DejaVu Sans
//! (`assets/DejaVuSans.ttf`, DejaVu licence in `assets/DejaVuSans-LICENSE.txt`).

use super::surface::{bounding_box, cross, dot, norm, normal_scaled, SurfaceMesh};
use plotters::prelude::*;
use std::path::{Path, PathBuf};

const FONT: &[u8] = include_bytes!("../../assets/DejaVuSans.ttf");
const FONT_NAME: &str = "dejavu-sans";

/// Errors of the renderer.
#[derive(Debug, thiserror::Error)]
pub enum RenderError {
    /// Drawing or encoding failed.
    #[error("rendering {path}: {message}")]
    Draw {
        /// Target file.
        path: PathBuf,
        /// Backend message.
        message: String,
    },
}

/// A viewing direction: unit vector from the body towards the viewer.
#[derive(Debug, Clone, Copy)]
pub struct View {
    /// Towards the viewer, mesh frame.
    pub eye: [f64; 3],
    /// Panel caption.
    pub caption: &'static str,
}

fn unit(v: [f64; 3]) -> [f64; 3] {
    let n = norm(v).max(f64::MIN_POSITIVE);
    v.map(|c| c / n)
}

/// Part colours (colour-blind friendly first, then greys); the wing-body
/// parts are greys so that the control surfaces stand out.
fn part_colour(name: &str, index: usize) -> RGBColor {
    match name {
        "body_flap" => RGBColor(230, 97, 1),
        "elevon_left" | "elevon_right" => RGBColor(94, 60, 153),
        "rudder_left" | "rudder_right" => RGBColor(27, 158, 119),
        "fin_left" | "fin_right" => RGBColor(140, 180, 210),
        "nose" => RGBColor(200, 70, 70),
        "base" => RGBColor(120, 120, 120),
        "wing" => RGBColor(205, 205, 200),
        "fuselage" => RGBColor(175, 175, 170),
        _ => {
            const OTHERS: [RGBColor; 4] = [
                RGBColor(166, 206, 227),
                RGBColor(178, 223, 138),
                RGBColor(251, 154, 153),
                RGBColor(253, 191, 111),
            ];
            OTHERS[index % OTHERS.len()]
        }
    }
}

fn shade(c: RGBColor, intensity: f64) -> RGBColor {
    let f = |v: u8| (v as f64 * intensity).clamp(0.0, 255.0) as u8;
    RGBColor(f(c.0), f(c.1), f(c.2))
}

/// Renders `surface` in the given views side by side into a PNG at `path`
/// (written atomically).
pub fn render_surface_png(
    surface: &SurfaceMesh,
    path: &Path,
    views: &[View],
    title: &str,
) -> Result<(), RenderError> {
    let err = |message: String| RenderError::Draw {
        path: path.to_owned(),
        message,
    };
    // Registering twice is harmless (the first registration wins).
    let _ = plotters::style::register_font(FONT_NAME, FontStyle::Normal, FONT);
    let file_name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let tmp = path.with_file_name(format!(".{file_name}.tmp{}.png", std::process::id()));
    let panel = (1100u32, 520u32);
    let legend_h = 92u32;
    let size = (panel.0, panel.1 * views.len() as u32 + legend_h);
    {
        let root = BitMapBackend::new(&tmp, size).into_drawing_area();
        root.fill(&WHITE).map_err(|e| err(e.to_string()))?;
        let (lo, hi) = bounding_box(&surface.nodes);
        let centre = [0, 1, 2].map(|k| 0.5 * (lo[k] + hi[k]));
        let extent = (0..3)
            .map(|k| hi[k] - lo[k])
            .fold(0.0, f64::max)
            .max(f64::MIN_POSITIVE);
        for (v, view) in views.iter().enumerate() {
            let y0 = legend_h as i32 + (v as u32 * panel.1) as i32;
            draw_view(&root, surface, view, centre, extent, (0, y0), panel)
                .map_err(|e| err(e.to_string()))?;
        }
        let font = (FONT_NAME, 22).into_font();
        root.draw(&Text::new(title.to_owned(), (12, 10), font))
            .map_err(|e| err(e.to_string()))?;
        let (mut x, mut y) = (12, 42);
        for (i, name) in surface.part_names.iter().enumerate() {
            if !surface.triangle_part.contains(&(i as u32)) {
                continue;
            }
            let width = 30 + 9 * name.len() as i32;
            if x + width > panel.0 as i32 {
                (x, y) = (12, y + 22);
            }
            let c = part_colour(name, i);
            root.draw(&Rectangle::new([(x, y), (x + 14, y + 14)], c.filled()))
                .map_err(|e| err(e.to_string()))?;
            root.draw(&Text::new(
                name.clone(),
                (x + 18, y - 1),
                (FONT_NAME, 15).into_font(),
            ))
            .map_err(|e| err(e.to_string()))?;
            x += width;
        }
        root.present().map_err(|e| err(e.to_string()))?;
    }
    std::fs::rename(&tmp, path).map_err(|e| {
        let _ = std::fs::remove_file(&tmp);
        err(e.to_string())
    })
}

fn draw_view<DB: DrawingBackend>(
    root: &DrawingArea<DB, plotters::coord::Shift>,
    surface: &SurfaceMesh,
    view: &View,
    centre: [f64; 3],
    extent: f64,
    origin: (i32, i32),
    panel: (u32, u32),
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let eye = unit(view.eye);
    let up_world = [0.0, 0.0, 1.0];
    let up = unit(sub3(up_world, eye.map(|c| c * dot(up_world, eye))));
    let right = cross(up, eye);
    // Fit the projected bounding box into the panel with a margin.
    let screen = |p: [f64; 3]| {
        let d = sub3(p, centre);
        (dot(d, right), dot(d, up))
    };
    let (mut u0, mut u1, mut v0, mut v1) = (
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
    );
    for &p in &surface.nodes {
        let (u, v) = screen(p);
        (u0, u1, v0, v1) = (u0.min(u), u1.max(u), v0.min(v), v1.max(v));
    }
    let span_u = (u1 - u0).max(1e-9 * extent);
    let span_v = (v1 - v0).max(1e-9 * extent);
    let scale = (0.92 * panel.0 as f64 / span_u).min(0.85 * panel.1 as f64 / span_v);
    let cx = origin.0 as f64 + 0.5 * panel.0 as f64 - scale * 0.5 * (u0 + u1);
    let cy = origin.1 as f64 + 0.5 * panel.1 as f64 + scale * 0.5 * (v0 + v1);
    let project = |p: [f64; 3]| {
        let (u, v) = screen(p);
        ((cx + scale * u) as i32, (cy - scale * v) as i32)
    };
    let light = unit([eye[0] - 0.3, eye[1] + 0.2, eye[2] + 0.5]);
    let mut order: Vec<(f64, usize)> = (0..surface.triangles.len())
        .filter_map(|t| {
            let c = surface.corners(t);
            let n = normal_scaled(c);
            // Back faces are hidden by the closed surface in front of them.
            (dot(n, eye) > 0.0)
                .then(|| ((dot(c[0], eye) + dot(c[1], eye) + dot(c[2], eye)) / 3.0, t))
        })
        .collect();
    order.sort_by(|a, b| a.0.total_cmp(&b.0));
    for (_, t) in order {
        let c = surface.corners(t);
        let n = unit(normal_scaled(c));
        let part = surface.triangle_part[t] as usize;
        let base = part_colour(&surface.part_names[part], part);
        let intensity = 0.45 + 0.55 * dot(n, light).abs();
        let pts: Vec<(i32, i32)> = c.iter().map(|&p| project(p)).collect();
        root.draw(&Polygon::new(pts.clone(), shade(base, intensity).filled()))?;
        let mut outline = pts.clone();
        outline.push(pts[0]);
        root.draw(&PathElement::new(outline, shade(base, 0.55 * intensity)))?;
    }
    root.draw(&Text::new(
        view.caption.to_owned(),
        (origin.0 + 12, origin.1 + 8),
        (FONT_NAME, 16).into_font(),
    ))?;
    Ok(())
}

fn sub3(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/// The two standard views of the docs picture.
pub const STANDARD_VIEWS: [View; 2] = [
    View {
        eye: [-0.55, -0.45, 0.70],
        caption: "from above, front left",
    },
    View {
        eye: [-0.45, 0.55, -0.70],
        caption: "from below, front right",
    },
];
