//! Files written from a solution: convergence history (CSV and PNG), wall
//! solution (CSV). Every file is written to a temporary name and renamed.

// Fixed-size component loops over [f64; 3] and [f64; 5] read clearer with
// indices than with zipped iterators.
#![allow(clippy::needless_range_loop)]

use super::monitor::ConvergenceHistory;
use crate::surface::SurfaceFlow;
use std::path::{Path, PathBuf};
use thiserror::Error;

/// Failure to write an output file.
#[derive(Debug, Error)]
pub enum OutputError {
    /// File system error.
    #[error("writing {path}: {source}")]
    Io {
        /// File concerned.
        path: PathBuf,
        /// Cause.
        source: std::io::Error,
    },
    /// Plotting error.
    #[error("plotting {path}: {message}")]
    Plot {
        /// File concerned.
        path: PathBuf,
        /// Cause.
        message: String,
    },
}

fn temporary_path(path: &Path) -> PathBuf {
    let mut name = path.file_name().unwrap_or_default().to_os_string();
    name.push(".tmp");
    path.with_file_name(name)
}

/// Writes `contents` to `path` atomically.
pub fn write_atomic(path: &Path, contents: &[u8]) -> Result<(), OutputError> {
    crate::vtu::write_atomically(path, contents).map_err(|source| OutputError::Io {
        path: path.to_path_buf(),
        source,
    })
}

/// Convergence history as CSV.
pub fn history_csv(history: &ConvergenceHistory) -> String {
    let mut s = String::from(
        "iteration,cfl,res_rho,res_mom_x,res_mom_y,res_mom_z,res_energy,drop_orders,cl,cd,cs,cm,second_order,elapsed_s,worst_node\n",
    );
    for r in &history.reports {
        let c = &r.coefficients;
        s.push_str(&format!(
            "{},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e},{:.4},{:.8e},{:.8e},{:.8e},{:.8e},{},{:.3},{}\n",
            r.iteration,
            r.cfl,
            r.residual_rms[0],
            r.residual_rms[1],
            r.residual_rms[2],
            r.residual_rms[3],
            r.residual_rms[4],
            r.residual_drop_orders,
            c.c_l,
            c.c_d,
            c.c_s,
            c.c_m,
            u8::from(r.second_order),
            r.elapsed_seconds,
            r.worst_node
        ));
    }
    s
}

/// Writes the history CSV.
pub fn write_history_csv(history: &ConvergenceHistory, path: &Path) -> Result<(), OutputError> {
    write_atomic(path, history_csv(history).as_bytes())
}

/// Wall solution as CSV: x, y, z, rho, u, v, w, p, Cp, Mach per wall node.
pub fn surface_csv(surface: &SurfaceFlow) -> String {
    let gamma = surface.gas.gamma;
    let f = &surface.freestream;
    let q = 0.5 * f.density * f.velocity.iter().map(|v| v * v).sum::<f64>();
    let mut s = String::from("x,y,z,rho,u,v,w,p,cp,mach\n");
    for (i, x) in surface.nodes.iter().enumerate() {
        let v = surface.velocity[i];
        let speed = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
        let sound = (gamma * surface.pressure[i] / surface.density[i]).sqrt();
        s.push_str(&format!(
            "{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e}\n",
            x[0],
            x[1],
            x[2],
            surface.density[i],
            v[0],
            v[1],
            v[2],
            surface.pressure[i],
            (surface.pressure[i] - f.pressure) / q,
            speed / sound
        ));
    }
    s
}

/// Writes the wall solution CSV.
pub fn write_surface_csv(surface: &SurfaceFlow, path: &Path) -> Result<(), OutputError> {
    write_atomic(path, surface_csv(surface).as_bytes())
}

/// Path of the DejaVu font used for plot labels, if installed.
const FONT_PATH: &str = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

/// Plots log10 of the five residuals against the iteration as a PNG.
/// Axis labels are drawn only if the DejaVu font is installed.
pub fn write_history_png(history: &ConvergenceHistory, path: &Path) -> Result<(), OutputError> {
    use plotters::prelude::*;
    let plot_err = |message: String| OutputError::Plot {
        path: path.to_path_buf(),
        message,
    };
    let tmp = temporary_path(path).with_extension("tmp.png");
    let font = std::fs::read(FONT_PATH).ok();
    if let Some(bytes) = &font {
        // Leaked once per process: plotters requires a 'static font.
        let bytes: &'static [u8] = Box::leak(bytes.clone().into_boxed_slice());
        let _ = plotters::style::register_font("sans-serif", FontStyle::Normal, bytes);
    }
    {
        let root = BitMapBackend::new(&tmp, (900, 600)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| plot_err(e.to_string()))?;
        let n = history.reports.len().max(2);
        let series: Vec<Vec<(f64, f64)>> = (0..5)
            .map(|k| {
                history
                    .reports
                    .iter()
                    .map(|r| (r.iteration as f64, r.residual_rms[k].max(1e-300).log10()))
                    .collect()
            })
            .collect();
        let (lo, hi) = series
            .iter()
            .flatten()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
                (lo.min(p.1), hi.max(p.1))
            });
        let (lo, hi) = if lo.is_finite() && hi > lo {
            (lo.floor(), hi.ceil())
        } else {
            (-1.0, 1.0)
        };
        let mut builder = ChartBuilder::on(&root);
        builder.margin(20);
        if font.is_some() {
            builder.x_label_area_size(40).y_label_area_size(60);
        }
        let mut chart = builder
            .build_cartesian_2d(0.0..n as f64, lo..hi)
            .map_err(|e| plot_err(e.to_string()))?;
        let mut mesh = chart.configure_mesh();
        if font.is_some() {
            mesh.x_desc("iteration").y_desc("log10 residual");
        } else {
            mesh.disable_x_mesh()
                .disable_y_mesh()
                .x_labels(0)
                .y_labels(0);
        }
        mesh.draw().map_err(|e| plot_err(e.to_string()))?;
        let colours = [RED, BLUE, GREEN, MAGENTA, BLACK];
        for (k, s) in series.into_iter().enumerate() {
            chart
                .draw_series(LineSeries::new(s, colours[k]))
                .map_err(|e| plot_err(e.to_string()))?;
        }
        root.present().map_err(|e| plot_err(e.to_string()))?;
    }
    std::fs::rename(&tmp, path).map_err(|source| OutputError::Io {
        path: path.to_path_buf(),
        source,
    })
}

/// Failure to write a VTU file.
#[derive(Debug, Error)]
#[error("writing VTU {path}: {message}")]
pub struct VtuOutputError {
    /// File concerned.
    pub path: PathBuf,
    /// Cause.
    pub message: String,
}

/// Writes the wall solution as a VTU surface (triangles; point fields
/// density, velocity, pressure, Cp, Mach; cell field part index).
pub fn write_surface_vtu(surface: &SurfaceFlow, path: &Path) -> Result<(), VtuOutputError> {
    use crate::vtu::{UnstructuredGrid, VtuEncoding};
    let gamma = surface.gas.gamma;
    let f = &surface.freestream;
    let q = 0.5 * f.density * f.velocity.iter().map(|v| v * v).sum::<f64>();
    let mut grid = UnstructuredGrid::new(surface.nodes.clone());
    grid.add_triangles(&surface.triangles);
    grid.add_point_scalar("density", surface.density.clone());
    grid.add_point_vector("velocity", surface.velocity.clone());
    grid.add_point_scalar("pressure", surface.pressure.clone());
    grid.add_point_scalar(
        "cp",
        surface
            .pressure
            .iter()
            .map(|p| (p - f.pressure) / q)
            .collect(),
    );
    let mach = (0..surface.nodes.len())
        .map(|i| {
            let v = surface.velocity[i];
            (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt()
                / (gamma * surface.pressure[i] / surface.density[i]).sqrt()
        })
        .collect();
    grid.add_point_scalar("mach", mach);
    grid.add_cell_scalar(
        "part",
        surface.triangle_part.iter().map(|p| *p as f64).collect(),
    );
    grid.write(path, VtuEncoding::Base64)
        .map_err(|e| VtuOutputError {
            path: path.to_path_buf(),
            message: e.to_string(),
        })
}

/// Writes the volume solution as a VTU (tetrahedra; point fields density,
/// velocity, pressure, Mach).
pub fn write_volume_vtu(
    mesh: &crate::mesh::VolumeMesh,
    solution: &super::FlowSolution,
    path: &Path,
) -> Result<(), VtuOutputError> {
    use crate::vtu::{UnstructuredGrid, VtuEncoding};
    let mut grid = UnstructuredGrid::new(mesh.nodes.clone());
    grid.add_tetrahedra(&mesh.tetrahedra);
    grid.add_point_scalar("density", solution.density.clone());
    grid.add_point_vector("velocity", solution.velocity.clone());
    grid.add_point_scalar("pressure", solution.pressure.clone());
    grid.add_point_scalar("mach", solution.mach.clone());
    grid.write(path, VtuEncoding::Base64)
        .map_err(|e| VtuOutputError {
            path: path.to_path_buf(),
            message: e.to_string(),
        })
}
