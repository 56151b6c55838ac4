//! One flow case from a case file: `aero-host solve --case case.toml`.
//!
//! ```toml
//! [geometry]       # geometry = "builtin:horus-2b" or a geometry TOML (HORUS
//!                  # parameters or a verification body), deflect = "body_flap=-20",
//!                  # full = false (half model), level = "coarse";
//!                  # or geometry = "builtin:cone-sector" with half_angle_deg
//!                  # (and optionally outer_angle_deg): see below
//! [freestream]     # mach, alpha_deg, beta_deg = 0, and altitude (US76) or
//!                  # pressure (Pa) + temperature (K)
//! [reference]      # optional s_ref, b_ref, c_ref, moment_point = [x, y, z]
//!                  # (default: the geometry's reference quantities)
//! [solver]         # Euler settings (absent keys: defaults)
//! [boundary_layer] # boundary-layer settings (absent keys: defaults)
//! [rotation]       # optional steady body rotation (rate derivatives,
//!                  # docs/damping.md): p_deg_s, q_deg_s, r_deg_s (deg/s,
//!                  # body axes x forward, y right, z down; absent: 0) and
//!                  # centre = [x, y, z] (mesh frame, m; default: the
//!                  # moment reference point)
//! [output]         # directory = "solve-out"
//! ```
//! With `[rotation]`, `forces.json` records the rates (deg/s and the
//! non-dimensional p b/2V, q c/2V, r b/2V) and the centre under `rotation`;
//! the wall velocity handed to the boundary layer is the body-relative one.
//! Writes `forces.json` (total, pressure and friction coefficients, per
//! part), `surface.csv`, `surface.vtu`, `volume.vtu`, `boundary_layer.csv` and
//! `boundary_layer.vtu` (wall fields of the boundary layer),
//! `history.csv` and `history.png` into the output directory.
//!
//! `forces.json` carries the convergence verdict (`convergence`: criterion
//! met or not and which, residual drop, coefficient spread over the
//! monitor's window) and the flow-field bounds check (`physical_bounds`:
//! nodes above 1.02 times the free-stream stagnation temperature or below
//! 1e-3 of the free-stream density, wall and volume separately, with the
//! worst nodes). An unconverged run writes every output all the same and
//! then fails (non-zero exit of `aero-host solve`).
//!
//! `geometry = "builtin:cone-sector"`: the structured quarter sector of a
//! sharp cone (1 m, tip at the origin, axis along +x) between the cone and
//! an outer inflow cone (`outer_angle_deg`, default the exact Taylor-Maccoll
//! shock angle plus 6 deg), closed by a spherical supersonic outflow; the
//! planes y = 0 and z = 0 are symmetry planes, so only zero incidence is
//! accepted, and `full`/`deflect` are rejected. `level` picks the grid
//! (radial x polar x azimuthal nodes): coarse 21 x 33 x 31, medium
//! 31 x 49 x 46, fine 41 x 65 x 61. The default reference is the full
//! cone's base area and length about the tip; loads are the quarter's.
//!
//! `geometry = "builtin:half-cone-sector"`: the same grid over the y >= 0
//! half (azimuth nodes 2 n - 1 of the quarter's n), one symmetry plane
//! y = 0, for the cone at incidence (`alpha_deg`; `beta_deg` must be 0; the
//! default outer cone adds |alpha| to the clearance). The wall ends on the
//! outflow sphere r = 1 m, so the default reference is the base of that
//! cone: area pi sin^2(theta), length cos(theta), about the tip; loads are
//! the half's (docs/validation.md).

use crate::boundary_layer::{friction_loads, solve_boundary_layer};
use crate::euler::{self, Freestream, RunVerdict};
use crate::forces::{coefficients, part_share, ForceReference};
use crate::geometry::{BodySpec, Deflections, GeometryKind, GeometrySpec, Symmetry};
use crate::mesh::gmsh::Domain;
use crate::mesh::job::{generate_volume_mesh_in, MeshLevel};
use crate::mesh::structured::{ConeSector, HalfConeSector};
use crate::surface::GasModel;
use crate::sweep::write_atomic;
use serde::Deserialize;
use serde_json::json;
use stab_core::atmosphere::us76;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// `[geometry]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CaseGeometry {
    /// `builtin:horus-2b`, `builtin:cone-sector` or a geometry TOML path
    /// (relative to the case file).
    pub geometry: String,
    /// Deflections, degrees (`body_flap=-20,elevon_left=5`).
    #[serde(default)]
    pub deflect: String,
    /// Full model instead of the half model.
    #[serde(default)]
    pub full: bool,
    /// Mesh level.
    #[serde(default)]
    pub level: MeshLevel,
    /// Cone half-angle, deg (`builtin:cone-sector` only).
    pub half_angle_deg: Option<f64>,
    /// Outer (inflow) cone half-angle, deg (`builtin:cone-sector` only;
    /// default: the exact conical shock angle plus 6 deg).
    pub outer_angle_deg: Option<f64>,
}

/// The body of a case: a geometry for gmsh, or a structured cone sector.
#[derive(Debug, Clone)]
enum CaseBody {
    Geometry(GeometrySpec),
    ConeSector(ConeSector),
    HalfConeSector(HalfConeSector),
}

/// Structured sector grids (radial x polar x azimuthal nodes of the
/// quarter; the half sector has twice the azimuthal spacings) per level.
/// The cross-flow of a cone at incidence needs the polar and azimuthal
/// resolution, not the radial one (a conical field does not vary along a
/// ray): at Mach 2 / 5 deg the normal-force slope was 4.8 % above Stone's
/// theory on 21 x 17 x 11, 5.8 % with twice the radial nodes, 2.9 % with
/// twice the azimuthal ones and 1.6 % on 21 x 33 x 31 (docs/validation.md,
/// "Sharp cones at incidence"). Medium and fine refine all three
/// directions by about 1.5 and 2.
fn cone_sector_nodes(level: MeshLevel) -> (usize, usize, usize) {
    match level {
        MeshLevel::Coarse => (21, 33, 31),
        MeshLevel::Medium => (31, 49, 46),
        MeshLevel::Fine => (41, 65, 61),
    }
}

/// Default outer (inflow) cone of the sector: this far outside the exact
/// conical shock, so the shock stays inside the domain.
const CONE_SECTOR_SHOCK_CLEARANCE_DEG: f64 = 6.0;

impl CaseBody {
    fn from_case(case: &CaseFile, base: &Path) -> Result<Self, String> {
        let g = &case.geometry;
        let half_sector = g.geometry == HALF_CONE_SECTOR;
        if g.geometry != CONE_SECTOR && !half_sector {
            for (field, set) in [
                ("half_angle_deg", g.half_angle_deg.is_some()),
                ("outer_angle_deg", g.outer_angle_deg.is_some()),
            ] {
                if set {
                    return Err(format!(
                        "geometry.{field}: only for geometry = \"{CONE_SECTOR}\" or \"{HALF_CONE_SECTOR}\""
                    ));
                }
            }
            let symmetry = if g.full {
                Symmetry::Full
            } else {
                Symmetry::Half
            };
            return if g.geometry == "builtin:horus-2b" {
                Ok(CaseBody::Geometry(GeometrySpec::default_horus(symmetry)))
            } else {
                GeometrySpec::from_file(&base.join(&g.geometry), symmetry)
                    .map(CaseBody::Geometry)
                    .map_err(|e| format!("geometry.geometry: {e}"))
            };
        }
        let reject = |field: &str, why: &str| Err(format!("geometry.{field}: {why}"));
        if g.full {
            return reject("full", "the cone sectors are always quarter or half models");
        }
        if !g.deflect.is_empty() {
            return reject("deflect", "the cone sector has no control surfaces");
        }
        let f = &case.freestream;
        if half_sector && f.beta_deg != 0.0 {
            return Err(
                "freestream.beta_deg: the half cone sector (symmetry plane y = 0) needs zero sideslip; incidence goes in alpha_deg"
                    .into(),
            );
        }
        if !half_sector && (f.alpha_deg != 0.0 || f.beta_deg != 0.0) {
            return Err(
                "freestream.alpha_deg, beta_deg: the cone sector (symmetry planes y = 0 and z = 0) needs zero incidence"
                    .into(),
            );
        }
        let Some(half_angle_deg) = g.half_angle_deg else {
            return reject("half_angle_deg", "required for the cone sector");
        };
        let half_angle = half_angle_deg.to_radians();
        let outer_angle = match g.outer_angle_deg {
            Some(deg) => deg.to_radians(),
            None => {
                let exact = crate::exact::taylor_maccoll(f.mach, half_angle, GasModel::default().gamma)
                    .map_err(|e| {
                        format!("geometry.half_angle_deg: no attached conical shock to size the sector ({e}); give outer_angle_deg")
                    })?;
                // At incidence the leeward shock stands off by about alpha more.
                exact.shock_angle
                    + (CONE_SECTOR_SHOCK_CLEARANCE_DEG + f.alpha_deg.abs()).to_radians()
            }
        };
        let (n_radial, n_polar, n_azimuth) = cone_sector_nodes(g.level);
        let sector = ConeSector {
            half_angle,
            outer_angle,
            length: 1.0,
            n_radial,
            n_polar,
            // Twice the quarter's azimuth spacing count over the half.
            n_azimuth: if half_sector {
                2 * n_azimuth - 1
            } else {
                n_azimuth
            },
        };
        let body = if half_sector {
            CaseBody::HalfConeSector(HalfConeSector(sector))
        } else {
            CaseBody::ConeSector(sector)
        };
        // Validate now, so a bad angle is reported as a case-file error.
        if let Some(Err(e)) = body.mesh_sector() {
            return Err(format!("geometry (cone sector): {e}"));
        }
        Ok(body)
    }

    /// Default reference: the geometry's; the sector's is the full cone's
    /// base area and length (the loads are those of the quarter).
    fn reference(&self) -> ForceReference {
        match self {
            CaseBody::Geometry(spec) => {
                let r = spec.reference();
                ForceReference {
                    area: r.area,
                    pitch_length: r.length,
                    lateral_length: r.span,
                    moment_point: [r.moment_x, 0.0, r.moment_z],
                }
            }
            CaseBody::ConeSector(c) => {
                let radius = c.length * c.half_angle.tan();
                ForceReference {
                    area: std::f64::consts::PI * radius * radius,
                    pitch_length: c.length,
                    lateral_length: 2.0 * radius,
                    moment_point: [0.0; 3],
                }
            }
            // The wall ends on the outflow sphere r = length: base radius
            // length sin(theta) at x = length cos(theta).
            CaseBody::HalfConeSector(HalfConeSector(c)) => {
                let radius = c.length * c.half_angle.sin();
                ForceReference {
                    area: std::f64::consts::PI * radius * radius,
                    pitch_length: c.length * c.half_angle.cos(),
                    lateral_length: 2.0 * radius,
                    moment_point: [0.0; 3],
                }
            }
        }
    }

    /// The structured grid of a cone sector (`None` for a gmsh geometry).
    fn mesh_sector(&self) -> Option<Result<crate::mesh::VolumeMesh, String>> {
        let mesh = match self {
            CaseBody::Geometry(_) => return None,
            CaseBody::ConeSector(c) => c.mesh(),
            CaseBody::HalfConeSector(c) => c.mesh(),
        };
        Some(mesh.map_err(|e| e.to_string()))
    }

    fn mesh(
        &self,
        deflections: &Deflections,
        level: MeshLevel,
        domain: Domain,
    ) -> Result<crate::mesh::VolumeMesh, String> {
        match self {
            CaseBody::Geometry(spec) => generate_volume_mesh_in(spec, deflections, level, domain)
                .map_err(|e| format!("mesh: {e}")),
            CaseBody::ConeSector(_) | CaseBody::HalfConeSector(_) => self
                .mesh_sector()
                .unwrap_or_else(|| Err("not a sector".into()))
                .map_err(|e| format!("mesh: {e}")),
        }
    }

    /// A HORUS-type half model (symmetry plane y = 0 only; the cone sector
    /// has two planes and is not mirrored).
    fn is_half_model(&self) -> bool {
        matches!(self, CaseBody::Geometry(spec) if spec.symmetry == Symmetry::Half)
            || matches!(self, CaseBody::HalfConeSector(_))
    }

    /// Rejects a rotation that would move one of the body's symmetry planes
    /// (before meshing; the solver checks the mesh itself as well).
    fn check_rotation(&self, rotation: &CaseRotation) -> Result<(), String> {
        let lateral = rotation.p_deg_s != 0.0 || rotation.r_deg_s != 0.0;
        let why = match self {
            CaseBody::ConeSector(_) if lateral || rotation.q_deg_s != 0.0 => {
                "the cone sector's symmetry planes y = 0 and z = 0 admit no rotation"
            }
            // Its inflow face holds the free stream of the non-rotating frame.
            CaseBody::HalfConeSector(_) if lateral || rotation.q_deg_s != 0.0 => {
                "the half cone sector admits no rotation"
            }
            CaseBody::Geometry(spec)
                if lateral
                    && (spec.symmetry == Symmetry::Half
                        || matches!(
                            spec.kind,
                            GeometryKind::Body(BodySpec::Wedge { .. } | BodySpec::Ramp { .. })
                        )) =>
            {
                "roll and yaw rates move the symmetry plane y = 0: use a full model (geometry.full = true)"
            }
            _ => return Ok(()),
        };
        Err(format!("rotation: {why}"))
    }

    fn symmetry_label(&self) -> &'static str {
        match self {
            CaseBody::Geometry(spec) if spec.symmetry == Symmetry::Full => "full",
            CaseBody::Geometry(_) => "half (loads of the y >= 0 half)",
            CaseBody::ConeSector(_) => "quarter sector (loads of the y >= 0, z >= 0 quarter)",
            CaseBody::HalfConeSector(_) => "half cone sector (loads of the y >= 0 half)",
        }
    }
}

/// `geometry` value of the structured cone sector.
const CONE_SECTOR: &str = "builtin:cone-sector";

/// `geometry` value of the structured half cone sector (cone at incidence).
const HALF_CONE_SECTOR: &str = "builtin:half-cone-sector";

/// `[freestream]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CaseFreestream {
    /// Mach number.
    pub mach: f64,
    /// Angle of attack, deg.
    pub alpha_deg: f64,
    /// Sideslip, deg.
    #[serde(default)]
    pub beta_deg: f64,
    /// Geometric altitude, m (US76).
    pub altitude: Option<f64>,
    /// Static pressure, Pa.
    pub pressure: Option<f64>,
    /// Static temperature, K.
    pub temperature: Option<f64>,
}

/// `[reference]`.
#[derive(Debug, Clone, Copy, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CaseReference {
    /// m^2.
    pub s_ref: f64,
    /// m.
    pub b_ref: f64,
    /// m.
    pub c_ref: f64,
    /// Mesh frame, m.
    pub moment_point: [f64; 3],
}

/// `[rotation]`: a steady body rotation.
#[derive(Debug, Clone, Copy, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CaseRotation {
    /// Roll rate, deg/s (body x forward).
    #[serde(default)]
    pub p_deg_s: f64,
    /// Pitch rate, deg/s (body y right; positive nose up).
    #[serde(default)]
    pub q_deg_s: f64,
    /// Yaw rate, deg/s (body z down; positive nose right).
    #[serde(default)]
    pub r_deg_s: f64,
    /// Centre of rotation, mesh frame, m (default: the moment reference point).
    pub centre: Option<[f64; 3]>,
}

impl CaseRotation {
    /// Rejects a non-finite rate or centre, naming the key.
    fn validate(&self) -> Result<(), String> {
        for (field, value) in [
            ("p_deg_s", self.p_deg_s),
            ("q_deg_s", self.q_deg_s),
            ("r_deg_s", self.r_deg_s),
        ] {
            if !value.is_finite() {
                return Err(format!("rotation.{field} = {value}: must be finite"));
            }
        }
        match self.centre {
            Some(centre) if centre.iter().any(|c| !c.is_finite()) => {
                Err(format!("rotation.centre = {centre:?}: must be finite"))
            }
            _ => Ok(()),
        }
    }

    /// The solver's rotation (SI, mesh frame) about `default_centre` unless
    /// a centre is given.
    pub fn body_rotation(&self, default_centre: [f64; 3]) -> euler::BodyRotation {
        euler::BodyRotation::from_body_rates(
            self.p_deg_s.to_radians(),
            self.q_deg_s.to_radians(),
            self.r_deg_s.to_radians(),
            self.centre.unwrap_or(default_centre),
        )
    }
}

/// The `rotation` entry of `forces.json`.
fn rotation_summary(
    rotation: &euler::BodyRotation,
    freestream: &Freestream,
    reference: &ForceReference,
) -> serde_json::Value {
    let [p, q, r] = rotation.body_rates();
    let speed = freestream.mach * freestream.scales().1;
    json!({
        "p_deg_s": p.to_degrees(),
        "q_deg_s": q.to_degrees(),
        "r_deg_s": r.to_degrees(),
        "p_hat": p * reference.lateral_length / (2.0 * speed),
        "q_hat": q * reference.pitch_length / (2.0 * speed),
        "r_hat": r * reference.lateral_length / (2.0 * speed),
        "centre_m": rotation.centre,
        "frame": "body axes x forward, y right, z down; centre in the mesh frame; p_hat = p b_ref/2V, q_hat = q c_ref/2V, r_hat = r b_ref/2V",
    })
}

/// `[output]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CaseOutput {
    /// Output directory.
    pub directory: PathBuf,
}

/// A case file.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CaseFile {
    /// Geometry and mesh.
    pub geometry: CaseGeometry,
    /// Free stream.
    pub freestream: CaseFreestream,
    /// Reference quantities.
    pub reference: Option<CaseReference>,
    /// Euler settings.
    #[serde(default)]
    pub solver: toml::Table,
    /// Boundary-layer settings.
    #[serde(default)]
    pub boundary_layer: toml::Table,
    /// Steady body rotation.
    pub rotation: Option<CaseRotation>,
    /// Output.
    pub output: CaseOutput,
}

/// How `solve` runs a case file.
#[derive(Debug, Clone, Copy, Default)]
pub struct SolveOptions {
    /// Skip the boundary layer (pressure loads only).
    pub inviscid_only: bool,
    /// Apply the sweep's retry policy (`chain::attempt_settings`): a run
    /// that ends without meeting a criterion is repeated with the stronger
    /// settings of attempts 2 and 3, as every sweep case is. Without it the
    /// case's settings run once, as written.
    pub retry: bool,
}

/// What `solve` produced.
#[derive(Debug, Clone)]
pub struct SolveSummary {
    /// The forces document written to `forces.json`.
    pub forces: serde_json::Value,
    /// Output directory.
    pub directory: PathBuf,
}

/// The wall with the boundary-layer fields, for ParaView (field data
/// `part_names` and `units`, cell data `part`).
fn boundary_layer_grid(
    flow: &crate::surface::SurfaceFlow,
    layer: &crate::boundary_layer::BoundaryLayerSolution,
) -> crate::vtu::UnstructuredGrid {
    use crate::vtu::UnstructuredGrid;
    let mut grid = UnstructuredGrid::new(flow.nodes.clone());
    grid.add_triangles(&flow.triangles);
    grid.add_point_scalar("theta_m", layer.theta.clone());
    grid.add_point_scalar("re_theta", layer.re_theta.clone());
    grid.add_point_scalar("shape_factor", layer.shape_factor.clone());
    grid.add_point_scalar("heat_flux_W_m2", layer.heat_flux.clone());
    grid.add_point_scalar("skin_friction", layer.skin_friction.clone());
    grid.add_point_scalar(
        "turbulent",
        layer
            .turbulent
            .iter()
            .map(|t| f64::from(u8::from(*t)))
            .collect(),
    );
    grid.add_point_scalar("metric_coefficient", layer.metric_coefficient.clone());
    grid.add_point_scalar(
        "no_boundary_layer",
        layer
            .status
            .iter()
            .map(|s| f64::from(u8::from(s.is_flagged())))
            .collect(),
    );
    grid.add_cell_scalar(
        "part",
        flow.triangle_part.iter().map(|&p| f64::from(p)).collect(),
    );
    grid.add_field_strings("part_names", flow.part_names.clone());
    grid.add_field_strings(
        "units",
        [
            "points: m, mesh frame (x aft of the nose tip, y right, z up)",
            "theta_m: m (momentum thickness)",
            "re_theta: 1",
            "shape_factor: 1",
            "heat_flux_W_m2: W/m^2",
            "skin_friction: 1 (c_f)",
            "turbulent: 0 laminar, 1 turbulent",
            "metric_coefficient: m (equivalent radius)",
            "no_boundary_layer: 1 where the node has no result",
            "part: index into field data part_names",
        ]
        .map(str::to_string)
        .to_vec(),
    );
    grid
}

/// Writes `grid` to `<stem>.vtu` in `out` and, for a half model, its
/// mirrored full vehicle to `<stem>_full.vtu` beside it.
fn write_wall_vtu(
    grid: &crate::vtu::UnstructuredGrid,
    out: &Path,
    stem: &str,
    half_model: bool,
) -> Result<(), String> {
    let io = |e: euler::output::VtuOutputError| e.to_string();
    euler::output::write_grid(grid, &out.join(format!("{stem}.vtu"))).map_err(io)?;
    if half_model {
        let full = euler::output::mirrored_wall_grid(grid);
        euler::output::write_grid(&full, &out.join(format!("{stem}_full.vtu"))).map_err(io)?;
    }
    Ok(())
}

/// `boundary_layer.csv`: one row per wall node. Nodes without a boundary
/// layer (`status` other than `valid`/`not_on_surface`) have empty numeric
/// fields: no number stands in for a failed result.
fn boundary_layer_csv(
    flow: &crate::surface::SurfaceFlow,
    layer: &crate::boundary_layer::BoundaryLayerSolution,
) -> String {
    let mut csv = String::from(
        "x,y,z,status,theta_m,re_theta,shape_factor,q_w_W_m2,c_f,running_length_m,turbulent,origin\n",
    );
    for (k, node) in flow.nodes.iter().enumerate() {
        let status = layer.status[k];
        let values = if status.is_flagged() {
            ",,,,,,".to_string()
        } else {
            format!(
                "{},{},{},{},{},{},{}",
                layer.theta[k],
                layer.re_theta[k],
                layer.shape_factor[k],
                layer.heat_flux[k],
                layer.skin_friction[k],
                layer.running_length[k],
                layer.turbulent[k]
            )
        };
        let _ = writeln!(
            csv,
            "{},{},{},{},{values},{:?}",
            node[0],
            node[1],
            node[2],
            status.name(),
            layer.origin[k]
        );
    }
    csv
}

/// The `boundary_layer` entry of `forces.json`: how much of the wall has no
/// boundary layer (left out of the friction integral) and why.
fn boundary_layer_summary(
    layer: &crate::boundary_layer::BoundaryLayerSolution,
) -> serde_json::Value {
    let counts: serde_json::Map<String, serde_json::Value> = layer
        .statistics
        .status_counts
        .iter()
        .map(|(status, count)| (status.name().to_string(), json!(count)))
        .collect();
    json!({
        "flagged_nodes": layer.flagged.nodes,
        "flagged_triangles": layer.flagged.triangles,
        "flagged_area_m2": layer.flagged.area_m2,
        "wall_area_m2": layer.flagged.wall_area_m2,
        "flagged_area_share": layer.flagged.share,
        "step_limit_area_share": layer.flagged.step_limit_share,
        "node_status": counts,
    })
}

/// Rejects a reference whose area or lengths are not positive and finite or
/// whose moment point is not finite, before any meshing.
fn validate_reference(reference: &ForceReference) -> Result<(), String> {
    for (field, value) in [
        ("reference.s_ref", reference.area),
        ("reference.c_ref", reference.pitch_length),
        ("reference.b_ref", reference.lateral_length),
    ] {
        if !(value.is_finite() && value > 0.0) {
            return Err(format!("{field} = {value}: must be positive and finite"));
        }
    }
    if reference.moment_point.iter().any(|c| !c.is_finite()) {
        return Err(format!(
            "reference.moment_point = {:?}: must be finite",
            reference.moment_point
        ));
    }
    Ok(())
}

/// A case file read and checked: everything `solve` needs before meshing.
#[derive(Debug, Clone)]
pub struct PreparedCase {
    /// The file as parsed.
    pub case: CaseFile,
    /// The body to mesh.
    body: CaseBody,
    /// Control deflections.
    pub deflections: Deflections,
    /// Free stream.
    pub freestream: Freestream,
    /// Euler settings with the force reference.
    pub settings: crate::euler::EulerSettings,
    /// Boundary-layer settings.
    pub layer_settings: crate::boundary_layer::BoundaryLayerSettings,
    /// Output directory.
    pub out: PathBuf,
}

impl PreparedCase {
    /// Rejects a rotation that would move one of the body's symmetry planes.
    pub fn check_rotation(&self, rotation: &CaseRotation) -> Result<(), String> {
        self.body.check_rotation(rotation)
    }

    /// The case's volume mesh (gmsh for geometries), sized for its Mach number.
    pub fn mesh(&self) -> Result<crate::mesh::VolumeMesh, String> {
        self.body.mesh(
            &self.deflections,
            self.case.geometry.level,
            far_field_domain(&self.freestream),
        )
    }
}

fn far_field_domain(freestream: &Freestream) -> Domain {
    if freestream.mach > 1.0 {
        Domain::Supersonic {
            mach: freestream.mach,
        }
    } else {
        Domain::Subsonic
    }
}

/// Parses and checks case text (named `name`, relative paths from `base`)
/// completely, so that no bad input reaches the mesher; errors name the
/// file and field.
pub fn prepare_case(text: &str, name: &str, base: &Path) -> Result<PreparedCase, String> {
    let case: CaseFile = toml::from_str(text).map_err(|e| format!("{name}: {e}"))?;
    let body = CaseBody::from_case(&case, base).map_err(|e| format!("{name}: {e}"))?;
    let deflections = Deflections::parse_deg(&case.geometry.deflect)
        .map_err(|e| format!("{name}: geometry.deflect: {e}"))?;
    let f = &case.freestream;
    let (pressure, temperature) = match (f.pressure, f.temperature, f.altitude) {
        (Some(p), Some(t), _) => (p, t),
        (_, _, Some(h)) => {
            let air = us76(h).map_err(|e| format!("{name}: freestream.altitude: {e}"))?;
            (air.pressure, air.temperature)
        }
        _ => {
            return Err(format!(
                "{name}: freestream: give altitude, or pressure and temperature"
            ))
        }
    };
    let reference = match case.reference {
        Some(r) => ForceReference {
            area: r.s_ref,
            pitch_length: r.c_ref,
            lateral_length: r.b_ref,
            moment_point: r.moment_point,
        },
        None => body.reference(),
    };
    if case.solver.contains_key("rotation") {
        return Err(format!(
            "{name}: solver.rotation: give the rates in the [rotation] section (p_deg_s, q_deg_s, r_deg_s, centre)"
        ));
    }
    let mut settings =
        crate::settings_check::euler_settings(&case.solver).map_err(|e| format!("{name}: {e}"))?;
    settings.reference = reference;
    validate_reference(&reference).map_err(|e| format!("{name}: {e}"))?;
    if let Some(rotation) = &case.rotation {
        rotation
            .validate()
            .and_then(|()| body.check_rotation(rotation))
            .map_err(|e| format!("{name}: {e}"))?;
        settings.rotation = Some(rotation.body_rotation(reference.moment_point));
    }
    let freestream = Freestream {
        mach: f.mach,
        alpha: f.alpha_deg.to_radians(),
        beta: f.beta_deg.to_radians(),
        pressure,
        temperature,
        gas: GasModel::default(),
    };
    euler::validate_inputs(&freestream, &settings).map_err(|e| format!("{name}: {e}"))?;
    let layer_settings = crate::settings_check::boundary_layer_settings(&case.boundary_layer)
        .map_err(|e| format!("{name}: {e}"))?;
    let out = base.join(&case.output.directory);
    Ok(PreparedCase {
        case,
        body,
        deflections,
        freestream,
        settings,
        layer_settings,
        out,
    })
}

/// Reads, solves and writes one case; errors name the file and field.
pub fn solve_case_file(
    path: &Path,
    options: SolveOptions,
    progress: &mut dyn FnMut(&str),
) -> Result<SolveSummary, String> {
    let name = path.display().to_string();
    let text = crate::input_file::read_text(path).map_err(|e| format!("{name}: {e}"))?;
    let base = path.parent().unwrap_or(Path::new("."));
    let PreparedCase {
        case,
        body,
        deflections,
        freestream,
        settings,
        layer_settings,
        out,
    } = prepare_case(&text, &name, base)?;
    let reference = settings.reference;
    std::fs::create_dir_all(&out).map_err(|e| format!("{}: {e}", out.display()))?;

    progress("meshing");
    let mesh_started = Instant::now();
    let mesh = body
        .mesh(
            &deflections,
            case.geometry.level,
            far_field_domain(&freestream),
        )?
        .in_node_order(settings.node_order);
    let mesh_seconds = mesh_started.elapsed().as_secs_f64();
    let mut on_iteration = |r: &euler::IterationReport| {
        if r.iteration.is_multiple_of(25) {
            progress(&format!(
                "Euler iteration {} residual drop {:.2} C_L {:.5}",
                r.iteration, r.residual_drop_orders, r.coefficients.c_l
            ));
        }
    };
    let euler_started = Instant::now();
    let EulerRun {
        solution,
        run,
        attempts,
        failure,
    } = run_euler(
        &mesh,
        &freestream,
        &settings,
        options.retry,
        &out,
        &mut on_iteration,
    )?;
    let euler_seconds = euler_started.elapsed().as_secs_f64();
    let io = |e: &dyn std::fmt::Display| e.to_string();
    write_history_and_volume(&mesh, &solution, &out)?;
    euler::output::write_surface_csv(solution.surface_flow(), &out.join("surface.csv"))
        .map_err(|e| io(&e))?;
    let half_model = body.is_half_model();
    write_wall_vtu(
        &euler::output::surface_grid(solution.surface_flow()),
        &out,
        "surface",
        half_model,
    )?;
    let bounds = solution
        .physical_bounds(&mesh)
        .map_err(|e| format!("physical bounds: {e}"))?;
    let pressure_doc = json!({ "total": solution.forces.total.coefficients, "parts": solution.forces.parts.iter().map(|p| json!({"part": p.name, "coefficients": p.coefficients})).collect::<Vec<_>>() });
    let mut forces = json!({
        "symmetry": body.symmetry_label(),
        "mesh": { "nodes": mesh.nodes.len(), "tetrahedra": mesh.tetrahedra.len() },
        "iterations": solution.history.reports.len(),
        "convergence": run,
        "attempts": attempts,
        "physical_bounds": bounds,
        "solver_events": solution.history.events,
        "pressure": pressure_doc,
        "wall_seconds": { "mesh": mesh_seconds, "euler": euler_seconds },
    });
    if let Some(rotation) = &settings.rotation {
        forces["rotation"] = rotation_summary(rotation, &freestream, &reference);
    }
    if !options.inviscid_only {
        progress("boundary layer");
        let layer_started = Instant::now();
        let flow = solution.surface_flow();
        let layer = solve_boundary_layer(flow, &layer_settings)
            .map_err(|e| format!("boundary layer: {e}"))?;
        forces["wall_seconds"]["boundary_layer"] = json!(layer_started.elapsed().as_secs_f64());
        let loads = friction_loads(flow, &layer, reference.moment_point);
        let v = flow.freestream.velocity;
        let q = 0.5 * flow.freestream.density * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
        let friction = coefficients(
            loads.total.force,
            loads.total.moment,
            &reference,
            q,
            freestream.alpha,
            freestream.beta,
        );
        let p = solution.forces.total.coefficients;
        let total = json!({
            "c_x": p.c_x + friction.c_x, "c_y": p.c_y + friction.c_y, "c_z": p.c_z + friction.c_z,
            "c_d": p.c_d + friction.c_d, "c_l": p.c_l + friction.c_l, "c_s": p.c_s + friction.c_s,
            "c_roll": p.c_roll + friction.c_roll, "c_m": p.c_m + friction.c_m, "c_n": p.c_n + friction.c_n,
        });
        let parts: Vec<_> = loads
            .per_part
            .iter()
            .zip(&flow.part_names)
            .map(|(l, n)| json!({ "part": n, "coefficients": coefficients(l.force, l.moment, &reference, q, freestream.alpha, freestream.beta) }))
            .collect();
        forces["friction"] = json!({ "total": friction, "parts": parts });
        forces["friction_share"] = json!({
            "c_d": part_share(friction.c_d, p.c_d + friction.c_d),
            "c_l": part_share(friction.c_l, p.c_l + friction.c_l),
            "c_m": part_share(friction.c_m, p.c_m + friction.c_m),
        });
        forces["total"] = total;
        forces["boundary_layer"] = boundary_layer_summary(&layer);
        let csv = boundary_layer_csv(flow, &layer);
        write_atomic(&out.join("boundary_layer.csv"), csv.as_bytes()).map_err(|e| e.to_string())?;
        write_wall_vtu(
            &boundary_layer_grid(flow, &layer),
            &out,
            "boundary_layer",
            half_model,
        )?;
    } else {
        forces["total"] = json!(solution.forces.total.coefficients);
    }
    let text = serde_json::to_vec_pretty(&forces).map_err(|e| e.to_string())?;
    write_atomic(&out.join("forces.json"), &text).map_err(|e| e.to_string())?;
    if let Some(failure) = failure {
        return Err(format!(
            "{failure}; all outputs (forces.json with the convergence verdict, surface.csv, VTU, history.csv) are in {}",
            out.display()
        ));
    }
    Ok(SolveSummary {
        forces,
        directory: out,
    })
}

/// The Euler solution of a `solve`, how its accepted (or last) run ended,
/// the attempts it took, and why it failed if no run met a criterion.
struct EulerRun {
    solution: euler::FlowSolution,
    run: RunVerdict,
    attempts: usize,
    failure: Option<String>,
}

/// One run with the case's settings, or the sweep's retry policy (rejected
/// attempts' histories kept in `out`).
fn run_euler(
    mesh: &crate::mesh::VolumeMesh,
    freestream: &Freestream,
    settings: &euler::EulerSettings,
    retry: bool,
    out: &Path,
    on_iteration: &mut dyn FnMut(&euler::IterationReport),
) -> Result<EulerRun, String> {
    if retry {
        let retried =
            crate::chain::solve_with_retry_policy(settings, mesh, freestream, out, on_iteration)?;
        let failure = (!retried.run.converged).then(|| {
            format!(
                "euler: not converged in {} attempts of the retry policy (the last: {} iterations, residual drop {:.2} orders, coefficient spread {:.1e}; each rejected attempt is named in forces.json's solver_events)",
                retried.attempts,
                retried.run.iterations,
                retried.run.residual_drop_orders,
                retried.run.coefficient_spread
            )
        });
        return Ok(EulerRun {
            solution: retried.solution,
            run: retried.run,
            attempts: retried.attempts,
            failure,
        });
    }
    let (solution, failure) = match euler::solve(mesh, freestream, settings, on_iteration) {
        Ok(solution) => (solution, None),
        Err(e) => {
            let (solution, reason) = e.into_unconverged().map_err(|e| format!("euler: {e}"))?;
            (solution, Some(reason))
        }
    };
    let criterion = failure.is_none().then_some(solution.converged_by);
    let run = RunVerdict::of(&solution.history, &settings.convergence, criterion);
    Ok(EulerRun {
        solution,
        run,
        attempts: 1,
        failure,
    })
}

/// `history.csv`, `history.png` and `volume.vtu` of `solution` in `out`.
fn write_history_and_volume(
    mesh: &crate::mesh::VolumeMesh,
    solution: &euler::FlowSolution,
    out: &Path,
) -> Result<(), String> {
    euler::output::write_history_csv(&solution.history, &out.join("history.csv"))
        .map_err(|e| e.to_string())?;
    euler::output::write_history_png(&solution.history, &out.join("history.png"))
        .map_err(|e| e.to_string())?;
    euler::output::write_volume_vtu(mesh, solution, &out.join("volume.vtu"))
        .map_err(|e| e.to_string())
}
