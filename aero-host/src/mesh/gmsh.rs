//! Volume meshing with gmsh (4.8, command line) from our own wall
//! triangulation.
//!
//! Why not OpenCASCADE: the HORUS surface with deflected, sealed control
//! surfaces is generated directly as a triangulation whose tags and hinge
//! rotations are exact by construction; re-creating it as CAD and tagging
//! the faces after boolean operations would be fragile. gmsh receives the wall
//! as built-in-kernel geometry in which every wall triangle is one plane
//! surface on one-segment transfinite curves, so the wall mesh passes
//! through unchanged, the symmetry plane is a plane surface whose holes are the
//! body's cut lines, and gmsh only meshes the far-field faces, the symmetry
//! plane and the volume (3-D Delaunay, then optimisation).
//!
//! Size control: wall points carry the local wall edge length (the wall
//! generators already cluster at the nose, leading edges, hinge lines and the
//! planform edge); a distance-threshold field from the wall grows the size
//! linearly over half a body length (the expected shock layer); far-field
//! points carry the outer size; `MeshSizeExtendFromBoundary` blends in between.

use crate::geometry::surface::{bounding_box, dist, SurfaceMesh};
use crate::geometry::user::{node_table, physical_names};
use crate::mesh::checks::tet_volume;
use crate::mesh::{BoundaryFace, BoundaryKind, BoundaryPatch, VolumeMesh};
use std::collections::HashMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::Command;

/// Outer boundary of the computational domain.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Domain {
    /// Box about 20 body lengths from the body on every side; all far field.
    Subsonic,
    /// Shock-enclosing box for a free stream of this Mach number along +x:
    /// half a body length upstream (supersonic inflow face), one length
    /// downstream (supersonic outflow face), lateral faces outside the Mach
    /// cone from the nose plus half a length.
    Supersonic {
        /// Free-stream Mach number (> 1).
        mach: f64,
    },
}

/// Sizes that drive gmsh.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VolumeSizing {
    /// Domain shape.
    pub domain: Domain,
    /// Size at the far-field faces as a fraction of the body length.
    pub far_size_fraction: f64,
    /// Linear size growth rate away from the wall (size increase per unit distance).
    pub growth: f64,
}

/// Errors of the gmsh stage.
#[derive(Debug, thiserror::Error)]
pub enum GmshError {
    /// gmsh is not installed or not runnable.
    #[error("gmsh executable '{program}' not runnable: {source} (install the Debian package gmsh or set STAB_GMSH)")]
    Missing {
        /// Program tried.
        program: String,
        /// Spawn error.
        source: std::io::Error,
    },
    /// gmsh ran but failed.
    #[error("gmsh failed on {geo} (status {status}); last output:\n{log}")]
    Failed {
        /// Input file.
        geo: PathBuf,
        /// Exit status.
        status: String,
        /// Tail of its output.
        log: String,
    },
    /// The result could not be read.
    #[error("reading gmsh output {path}: {message}")]
    Read {
        /// MSH file.
        path: PathBuf,
        /// What went wrong.
        message: String,
    },
    /// The wall surface cannot be passed to gmsh (e.g. symmetry boundary not closed).
    #[error("wall surface not meshable: {0}")]
    Surface(String),
    /// gmsh was stopped at a time or memory limit.
    #[error("gmsh stopped on {geo}: it {reason} (limits: STAB_GMSH_TIMEOUT_S, STAB_GMSH_MAX_MEMORY_MB); the geometry is probably degenerate or far too large")]
    LimitExceeded {
        /// Input file.
        geo: PathBuf,
        /// Which limit.
        reason: String,
    },
    /// A limit setting is malformed.
    #[error("gmsh limit: {0}")]
    Limit(String),
    /// Writing an intermediate file failed.
    #[error("writing {path}: {source}")]
    Io {
        /// File path.
        path: PathBuf,
        /// Underlying error.
        source: std::io::Error,
    },
}

/// The gmsh executable: `$STAB_GMSH` or `gmsh`.
pub fn gmsh_program() -> String {
    std::env::var("STAB_GMSH").unwrap_or_else(|_| "gmsh".to_owned())
}

/// True if gmsh can be started.
pub fn gmsh_available() -> bool {
    Command::new(gmsh_program())
        .arg("--version")
        .output()
        .map(|o| o.status.success())
        .unwrap_or(false)
}

/// gmsh's own version line (`gmsh --version`), for provenance: meshes, and so
/// every result, depend on it.
pub fn gmsh_version() -> Option<String> {
    let output = Command::new(gmsh_program())
        .arg("--version")
        .output()
        .ok()?;
    let text = String::from_utf8_lossy(&output.stdout).to_string()
        + &String::from_utf8_lossy(&output.stderr);
    let line = text.lines().map(str::trim).find(|l| !l.is_empty())?;
    output.status.success().then(|| line.to_string())
}

/// Axis-aligned outer box and the kind of each of its six faces
/// (-x, +x, -y, +y, -z, +z).
struct OuterBox {
    lo: [f64; 3],
    hi: [f64; 3],
    kinds: [BoundaryKind; 6],
}

fn outer_box(surface: &SurfaceMesh, domain: Domain) -> OuterBox {
    let (blo, bhi) = bounding_box(&surface.nodes);
    let length = (0..3).map(|k| bhi[k] - blo[k]).fold(0.0, f64::max);
    let (upstream, downstream, lateral, inflow, outflow) = match domain {
        Domain::Subsonic => (
            20.0 * length,
            20.0 * length,
            20.0 * length,
            BoundaryKind::FarField,
            BoundaryKind::FarField,
        ),
        Domain::Supersonic { mach } => {
            let mu = (1.0 / mach.max(1.05)).asin();
            let lateral = (1.5 * length) * mu.tan() + 0.5 * length;
            (
                0.5 * length,
                1.0 * length,
                lateral,
                BoundaryKind::SupersonicInflow,
                BoundaryKind::SupersonicOutflow,
            )
        }
    };
    let mut lo = [blo[0] - upstream, blo[1] - lateral, blo[2] - lateral];
    let mut hi = [bhi[0] + downstream, bhi[1] + lateral, bhi[2] + lateral];
    let mut kinds = [
        inflow,
        outflow,
        BoundaryKind::FarField,
        BoundaryKind::FarField,
        BoundaryKind::FarField,
        BoundaryKind::FarField,
    ];
    let planes = &surface.symmetry_planes_y;
    if let Some(&y0) = planes.iter().min_by(|a, b| a.total_cmp(b)) {
        lo[1] = y0;
        kinds[2] = BoundaryKind::Symmetry;
        if planes.len() > 1 {
            let y1 = planes.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            hi[1] = y1;
            kinds[3] = BoundaryKind::Symmetry;
        }
    }
    OuterBox { lo, hi, kinds }
}

/// Unique undirected edges of the wall with ids starting at 1.
fn wall_edges(surface: &SurfaceMesh) -> HashMap<(u32, u32), usize> {
    let mut edges = HashMap::new();
    for t in &surface.triangles {
        for k in 0..3 {
            let (a, b) = (t[k], t[(k + 1) % 3]);
            let key = (a.min(b), a.max(b));
            let next = edges.len() + 1;
            edges.entry(key).or_insert(next);
        }
    }
    edges
}

/// Signed curve id of the directed edge a -> b.
fn signed(edges: &HashMap<(u32, u32), usize>, a: u32, b: u32) -> i64 {
    let id = edges[&(a.min(b), a.max(b))] as i64;
    if a < b {
        id
    } else {
        -id
    }
}

/// Closed loops of open wall edges on the plane y = `plane`, as directed node chains.
fn cut_loops(surface: &SurfaceMesh, plane: f64) -> Result<Vec<Vec<u32>>, GmshError> {
    let mut count: HashMap<(u32, u32), (u32, u32, u32)> = HashMap::new();
    for t in &surface.triangles {
        for k in 0..3 {
            let (a, b) = (t[k], t[(k + 1) % 3]);
            let e = count.entry((a.min(b), a.max(b))).or_insert((0, a, b));
            e.0 += 1;
        }
    }
    let on = |n: u32| (surface.nodes[n as usize][1] - plane).abs() < 1e-9;
    let mut next: HashMap<u32, u32> = HashMap::new();
    for (_, &(c, a, b)) in count.iter() {
        if c == 1 && on(a) && on(b) {
            // Follow the triangle's direction; any consistent direction is a loop.
            if next.insert(a, b).is_some() {
                return Err(GmshError::Surface(format!(
                    "node {a} starts two cut edges on y = {plane}"
                )));
            }
        }
    }
    let mut loops = Vec::new();
    let mut remaining: Vec<u32> = next.keys().copied().collect();
    remaining.sort_unstable();
    let mut used = std::collections::HashSet::new();
    for start in remaining {
        if used.contains(&start) {
            continue;
        }
        let mut chain = vec![start];
        used.insert(start);
        let mut cur = start;
        loop {
            let Some(&n) = next.get(&cur) else {
                return Err(GmshError::Surface(format!(
                    "cut line on y = {plane} is open at node {cur}"
                )));
            };
            if n == start {
                break;
            }
            if !used.insert(n) {
                return Err(GmshError::Surface(format!(
                    "cut line on y = {plane} branches at node {n}"
                )));
            }
            chain.push(n);
            cur = n;
        }
        loops.push(chain);
    }
    Ok(loops)
}

/// Writes the `.geo` input for `surface` inside the outer box.
pub fn write_geo(surface: &SurfaceMesh, sizing: &VolumeSizing) -> Result<String, GmshError> {
    let bx = outer_box(surface, sizing.domain);
    let (blo, bhi) = bounding_box(&surface.nodes);
    let length = (0..3).map(|k| bhi[k] - blo[k]).fold(0.0, f64::max);
    let far_size = sizing.far_size_fraction * length;
    let edges = wall_edges(surface);
    let mut node_size = vec![0.0f64; surface.nodes.len()];
    for &(a, b) in edges.keys() {
        let l = dist(surface.nodes[a as usize], surface.nodes[b as usize]);
        node_size[a as usize] = node_size[a as usize].max(l);
        node_size[b as usize] = node_size[b as usize].max(l);
    }
    let mut geo = String::new();
    let w = &mut geo;
    let _ = writeln!(
        w,
        "// generated by aero-host (mesh::gmsh); wall triangles are plane surfaces"
    );
    let _ = writeln!(
        w,
        "Mesh.MshFileVersion = 4.1;\nMesh.Binary = 0;\nMesh.Algorithm = 6;\nMesh.Algorithm3D = 1;"
    );
    let _ = writeln!(w, "Mesh.MeshSizeFromPoints = 1;\nMesh.MeshSizeExtendFromBoundary = 1;\nMesh.MeshSizeFromCurvature = 0;");
    let _ = writeln!(
        w,
        "Mesh.Optimize = 1;\nMesh.SaveAll = 0;\nGeneral.NumThreads = 1;"
    );
    // Wall points 1..N, wall curves 1..E, wall surfaces 1..T.
    for (i, p) in surface.nodes.iter().enumerate() {
        let _ = writeln!(
            w,
            "Point({}) = {{{:.17e}, {:.17e}, {:.17e}, {:.6e}}};",
            i + 1,
            p[0],
            p[1],
            p[2],
            node_size[i].max(1e-9)
        );
    }
    let mut sorted_edges: Vec<_> = edges.iter().map(|(&k, &v)| (v, k)).collect();
    sorted_edges.sort_unstable();
    for (id, (a, b)) in &sorted_edges {
        let _ = writeln!(w, "Line({id}) = {{{}, {}}};", a + 1, b + 1);
    }
    let n_edges = sorted_edges.len();
    let _ = writeln!(w, "Transfinite Curve {{1:{n_edges}}} = 2;");
    for (t, tri) in surface.triangles.iter().enumerate() {
        let l: Vec<i64> = (0..3)
            .map(|k| signed(&edges, tri[k], tri[(k + 1) % 3]))
            .collect();
        let _ = writeln!(
            w,
            "Curve Loop({}) = {{{}, {}, {}}};\nPlane Surface({}) = {{{}}};",
            t + 1,
            l[0],
            l[1],
            l[2],
            t + 1,
            t + 1
        );
    }
    let n_tri = surface.triangles.len();
    let _ = writeln!(w, "Transfinite Surface {{1:{n_tri}}};");

    // Outer box: points, 12 lines, 6 faces; symmetry faces get the cut loops as holes.
    let p0 = surface.nodes.len() + 1;
    let corner = |i: usize| {
        [
            if i & 1 == 0 { bx.lo[0] } else { bx.hi[0] },
            if i & 2 == 0 { bx.lo[1] } else { bx.hi[1] },
            if i & 4 == 0 { bx.lo[2] } else { bx.hi[2] },
        ]
    };
    for i in 0..8 {
        let c = corner(i);
        let _ = writeln!(
            w,
            "Point({}) = {{{:.17e}, {:.17e}, {:.17e}, {:.6e}}};",
            p0 + i,
            c[0],
            c[1],
            c[2],
            far_size
        );
    }
    // Box edges between corner pairs differing in one bit.
    let mut box_lines: HashMap<(usize, usize), usize> = HashMap::new();
    let mut next_line = n_edges + 1;
    for i in 0..8 {
        for bit in [1, 2, 4] {
            let j = i | bit;
            if j != i {
                box_lines.insert((i, j), next_line);
                let _ = writeln!(w, "Line({next_line}) = {{{}, {}}};", p0 + i, p0 + j);
                next_line += 1;
            }
        }
    }
    let box_edge = |a: usize, b: usize| -> i64 {
        if let Some(&id) = box_lines.get(&(a, b)) {
            id as i64
        } else {
            -(box_lines[&(b, a)] as i64)
        }
    };
    // Faces as corner cycles: -x, +x, -y, +y, -z, +z.
    let faces: [[usize; 4]; 6] = [
        [0, 4, 6, 2],
        [1, 3, 7, 5],
        [0, 1, 5, 4],
        [2, 6, 7, 3],
        [0, 2, 3, 1],
        [4, 5, 7, 6],
    ];
    let mut next_loop = n_tri + 1;
    let mut face_surfaces = Vec::new();
    for (f, cyc) in faces.iter().enumerate() {
        let ids: Vec<String> = (0..4)
            .map(|k| box_edge(cyc[k], cyc[(k + 1) % 4]).to_string())
            .collect();
        let outer = next_loop;
        let _ = writeln!(w, "Curve Loop({outer}) = {{{}}};", ids.join(", "));
        next_loop += 1;
        let mut loops = vec![outer];
        if bx.kinds[f] == BoundaryKind::Symmetry {
            let plane = if f == 2 { bx.lo[1] } else { bx.hi[1] };
            for chain in cut_loops(surface, plane)? {
                let ids: Vec<String> = (0..chain.len())
                    .map(|k| signed(&edges, chain[k], chain[(k + 1) % chain.len()]).to_string())
                    .collect();
                let _ = writeln!(w, "Curve Loop({next_loop}) = {{{}}};", ids.join(", "));
                loops.push(next_loop);
                next_loop += 1;
            }
        }
        let sid = next_loop;
        next_loop += 1;
        let list: Vec<String> = loops.iter().map(|l| l.to_string()).collect();
        let _ = writeln!(w, "Plane Surface({sid}) = {{{}}};", list.join(", "));
        face_surfaces.push(sid);
    }
    let open_body = !surface.symmetry_planes_y.is_empty();
    let box_list: Vec<String> = face_surfaces.iter().map(|s| s.to_string()).collect();
    let shell = next_loop;
    if open_body {
        let _ = writeln!(
            w,
            "Surface Loop({shell}) = {{1:{n_tri}, {}}};",
            box_list.join(", ")
        );
        let _ = writeln!(w, "Volume(1) = {{{shell}}};");
    } else {
        let _ = writeln!(w, "Surface Loop({shell}) = {{{}}};", box_list.join(", "));
        let _ = writeln!(w, "Surface Loop({}) = {{1:{n_tri}}};", shell + 1);
        let _ = writeln!(w, "Volume(1) = {{{shell}, {}}};", shell + 1);
    }
    // Physical groups: wall parts, then outer faces by kind.
    for (pid, name) in surface.part_names.iter().enumerate() {
        let ids: Vec<String> = surface
            .triangle_part
            .iter()
            .enumerate()
            .filter(|(_, &p)| p as usize == pid)
            .map(|(t, _)| (t + 1).to_string())
            .collect();
        if !ids.is_empty() {
            let _ = writeln!(
                w,
                "Physical Surface(\"{name}\", {}) = {{{}}};",
                pid + 1,
                ids.join(", ")
            );
        }
    }
    let mut next_phys = surface.part_names.len() + 1;
    for kind in [
        BoundaryKind::FarField,
        BoundaryKind::Symmetry,
        BoundaryKind::SupersonicInflow,
        BoundaryKind::SupersonicOutflow,
    ] {
        let ids: Vec<String> = (0..6)
            .filter(|&f| bx.kinds[f] == kind)
            .map(|f| face_surfaces[f].to_string())
            .collect();
        if !ids.is_empty() {
            let _ = writeln!(
                w,
                "Physical Surface(\"{}\", {next_phys}) = {{{}}};",
                outer_patch_name(kind),
                ids.join(", ")
            );
            next_phys += 1;
        }
    }
    let _ = writeln!(w, "Physical Volume(\"fluid\", {next_phys}) = {{1}};");
    // Shock-layer size field: linear growth with distance from the wall.
    let mean_wall = node_size.iter().sum::<f64>() / node_size.len().max(1) as f64;
    let stride = (surface.nodes.len() / 4000).max(1);
    let pts: Vec<String> = (0..surface.nodes.len())
        .step_by(stride)
        .map(|i| (i + 1).to_string())
        .collect();
    let _ = writeln!(
        w,
        "Field[1] = Distance;\nField[1].PointsList = {{{}}};",
        pts.join(", ")
    );
    let _ = writeln!(w, "Field[2] = Threshold;\nField[2].InField = 1;\nField[2].SizeMin = {:.6e};\nField[2].SizeMax = {:.6e};", mean_wall, far_size);
    let dist_max = ((far_size - mean_wall) / sizing.growth.max(1e-3)).max(0.5 * length);
    let _ = writeln!(
        w,
        "Field[2].DistMin = 0;\nField[2].DistMax = {:.6e};",
        dist_max
    );
    let background = write_edge_refinements(w, surface, &edges, far_size, sizing.growth)?;
    let _ = writeln!(w, "Background Field = {background};");
    Ok(geo)
}

/// Field id of the wall-distance threshold field in [`write_geo`].
const WALL_SIZE_FIELD: usize = 2;

/// Writes a `Distance` + `Threshold` field pair per edge refinement of
/// `surface` (size `size` at the edges, growing at `growth` per metre up to
/// `far_size`) and a `Min` field over them and the wall field; returns the
/// id of the field that sizes the volume ([`WALL_SIZE_FIELD`] when there is
/// no refinement, so that such meshes keep their gmsh input to the byte).
fn write_edge_refinements(
    w: &mut String,
    surface: &SurfaceMesh,
    edges: &HashMap<(u32, u32), usize>,
    far_size: f64,
    growth: f64,
) -> Result<usize, GmshError> {
    let mut fields = vec![WALL_SIZE_FIELD];
    for (k, refinement) in surface.edge_refinements.iter().enumerate() {
        let curves = refinement_curves(refinement, edges)?;
        let size = refinement.size;
        if !(size.is_finite() && size > 0.0) {
            return Err(GmshError::Surface(format!(
                "edge refinement {k}: size {size} m is not a positive number"
            )));
        }
        let distance = WALL_SIZE_FIELD + 1 + 2 * k;
        let threshold = distance + 1;
        let list: Vec<String> = curves.iter().map(usize::to_string).collect();
        let _ = writeln!(
            w,
            "Field[{distance}] = Distance;\nField[{distance}].CurvesList = {{{}}};",
            list.join(", ")
        );
        let dist_max = ((far_size - size) / growth.max(1e-3)).max(size);
        let _ = writeln!(
            w,
            "Field[{threshold}] = Threshold;\nField[{threshold}].InField = {distance};\n\
             Field[{threshold}].SizeMin = {size:.6e};\nField[{threshold}].SizeMax = {far_size:.6e};\n\
             Field[{threshold}].DistMin = 0;\nField[{threshold}].DistMax = {dist_max:.6e};"
        );
        fields.push(threshold);
    }
    if fields.len() == 1 {
        return Ok(WALL_SIZE_FIELD);
    }
    let min = WALL_SIZE_FIELD + 1 + 2 * surface.edge_refinements.len();
    let list: Vec<String> = fields.iter().map(usize::to_string).collect();
    let _ = writeln!(
        w,
        "Field[{min}] = Min;\nField[{min}].FieldsList = {{{}}};",
        list.join(", ")
    );
    Ok(min)
}

/// The gmsh curve ids (sorted, without repeats) of a refinement's edges;
/// an edge that is not a wall edge is an error.
fn refinement_curves(
    refinement: &crate::geometry::surface::EdgeRefinement,
    edges: &HashMap<(u32, u32), usize>,
) -> Result<Vec<usize>, GmshError> {
    let mut curves = refinement
        .edges
        .iter()
        .map(|&[a, b]| {
            edges.get(&(a.min(b), a.max(b))).copied().ok_or_else(|| {
                GmshError::Surface(format!(
                    "edge refinement names nodes {a}-{b}, which are not joined by a wall edge"
                ))
            })
        })
        .collect::<Result<Vec<_>, _>>()?;
    curves.sort_unstable();
    curves.dedup();
    if curves.is_empty() {
        return Err(GmshError::Surface(
            "edge refinement has no edges".to_string(),
        ));
    }
    Ok(curves)
}

/// Patch name of an outer face kind.
pub fn outer_patch_name(kind: BoundaryKind) -> &'static str {
    match kind {
        BoundaryKind::FarField => "farfield",
        BoundaryKind::Symmetry => "symmetry",
        BoundaryKind::SupersonicInflow => "inflow",
        BoundaryKind::SupersonicOutflow => "outflow",
        BoundaryKind::Wall => "wall",
    }
}

/// Time and memory gmsh may use before it is stopped: a degenerate input
/// (a NaN coordinate, a sliver wing) can keep gmsh busy or growing for as
/// long as it is let run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GmshLimits {
    /// Wall-clock limit, s (`STAB_GMSH_TIMEOUT_S`, default 2 h: the medium
    /// HORUS-2B full model meshes in minutes).
    pub seconds: f64,
    /// Resident-memory limit, bytes (`STAB_GMSH_MAX_MEMORY_MB`, default
    /// three quarters of the machine's memory).
    pub memory_bytes: u64,
}

const DEFAULT_GMSH_SECONDS: f64 = 7200.0;
/// Fallback when /proc/meminfo is unreadable.
const DEFAULT_GMSH_MEMORY_BYTES: u64 = 16 << 30;
/// How often a running gmsh is checked against its limits.
pub const GMSH_POLL: std::time::Duration = std::time::Duration::from_millis(100);

/// gmsh processes spawned and not yet reaped by their watcher; a signal
/// handler waits for this to reach zero so that no gmsh outlives aero-host.
pub static RUNNING_GMSH: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);

impl GmshLimits {
    /// The limits from the environment, defaults where unset.
    pub fn from_env() -> Result<Self, GmshError> {
        let read = |name: &str| -> Result<Option<f64>, GmshError> {
            match std::env::var(name) {
                Err(_) => Ok(None),
                Ok(text) => match text.trim().parse::<f64>() {
                    Ok(v) if v.is_finite() && v > 0.0 => Ok(Some(v)),
                    _ => Err(GmshError::Limit(format!(
                        "{name} = '{text}' must be a positive number"
                    ))),
                },
            }
        };
        let seconds = read("STAB_GMSH_TIMEOUT_S")?.unwrap_or(DEFAULT_GMSH_SECONDS);
        let memory_bytes = match read("STAB_GMSH_MAX_MEMORY_MB")? {
            Some(mb) => (mb * 1024.0 * 1024.0) as u64,
            None => machine_memory_bytes().map_or(DEFAULT_GMSH_MEMORY_BYTES, |m| m / 4 * 3),
        };
        Ok(Self {
            seconds,
            memory_bytes,
        })
    }
}

fn machine_memory_bytes() -> Option<u64> {
    let text = std::fs::read_to_string("/proc/meminfo").ok()?;
    kib_field(&text, "MemTotal:").map(|k| k * 1024)
}

/// A `Name:   1234 kB` field of a /proc status file, kB.
fn kib_field(text: &str, name: &str) -> Option<u64> {
    text.lines()
        .find_map(|l| l.strip_prefix(name))
        .and_then(|rest| rest.split_whitespace().next())
        .and_then(|v| v.parse().ok())
}

/// Resident memory of a running process, bytes (None where /proc is absent).
fn resident_bytes(pid: u32) -> Option<u64> {
    let text = std::fs::read_to_string(format!("/proc/{pid}/status")).ok()?;
    kib_field(&text, "VmRSS:").map(|k| k * 1024)
}

/// Runs gmsh on `geo_path`, writing `msh_path` (MSH 4.1 ASCII), within the
/// limits of [`GmshLimits::from_env`].
pub fn run_gmsh(geo_path: &Path, msh_path: &Path) -> Result<(), GmshError> {
    run_gmsh_limited(geo_path, msh_path, &GmshLimits::from_env()?)
}

/// As [`run_gmsh`] with explicit limits. gmsh's output goes to
/// `<geo>.log` (a file, not a pipe, so a chatty run cannot block on a
/// full pipe while it is being watched).
pub fn run_gmsh_limited(
    geo_path: &Path,
    msh_path: &Path,
    limits: &GmshLimits,
) -> Result<(), GmshError> {
    let program = gmsh_program();
    let log_path = geo_path.with_extension("log");
    let log_file = std::fs::File::create(&log_path).map_err(|source| GmshError::Io {
        path: log_path.clone(),
        source,
    })?;
    let log_err = log_file.try_clone().map_err(|source| GmshError::Io {
        path: log_path.clone(),
        source,
    })?;
    let mut child = Command::new(&program)
        .arg(geo_path)
        .args(["-3", "-nt", "1", "-format", "msh41", "-v", "3", "-o"])
        .arg(msh_path)
        .stdin(std::process::Stdio::null())
        .stdout(log_file)
        .stderr(log_err)
        .spawn()
        .map_err(|source| GmshError::Missing {
            program: program.clone(),
            source,
        })?;
    RUNNING_GMSH.fetch_add(1, std::sync::atomic::Ordering::SeqCst);
    let watched = watch_child(&mut child, limits, geo_path);
    RUNNING_GMSH.fetch_sub(1, std::sync::atomic::Ordering::SeqCst);
    let status = watched?;
    let log = read_log_tail(&log_path);
    let has_error = log.lines().any(|l| l.starts_with("Error"));
    if !status.success() || has_error || !msh_path.exists() {
        return Err(GmshError::Failed {
            geo: geo_path.to_owned(),
            status: status.to_string(),
            log: log_tail(&log),
        });
    }
    Ok(())
}

/// Waits for `child`, killing it once it exceeds a limit.
fn watch_child(
    child: &mut std::process::Child,
    limits: &GmshLimits,
    geo_path: &Path,
) -> Result<std::process::ExitStatus, GmshError> {
    let started = std::time::Instant::now();
    let io = |source| GmshError::Io {
        path: geo_path.to_owned(),
        source,
    };
    loop {
        if let Some(status) = child.try_wait().map_err(io)? {
            return Ok(status);
        }
        let exceeded = if crate::mesh::job::terminating() {
            Some("stopped: aero-host is terminating (signal received)".to_string())
        } else if started.elapsed().as_secs_f64() > limits.seconds {
            Some(format!("ran longer than {:.0} s", limits.seconds))
        } else {
            resident_bytes(child.id())
                .filter(|&rss| rss > limits.memory_bytes)
                .map(|rss| {
                    format!(
                        "used {} MB, more than the {} MB allowed",
                        rss >> 20,
                        limits.memory_bytes >> 20
                    )
                })
        };
        if let Some(reason) = exceeded {
            // Already exited between the checks is fine: the limit still applies.
            let _ = child.kill();
            let _ = child.wait();
            return Err(GmshError::LimitExceeded {
                geo: geo_path.to_owned(),
                reason,
            });
        }
        std::thread::sleep(GMSH_POLL);
    }
}

/// The end of gmsh's log (at most 1 MB: a runaway run can log gigabytes).
fn read_log_tail(path: &Path) -> String {
    use std::io::{Read, Seek, SeekFrom};
    const TAIL_BYTES: u64 = 1 << 20;
    let Ok(mut file) = std::fs::File::open(path) else {
        return String::new();
    };
    let len = file.metadata().map(|m| m.len()).unwrap_or(0);
    let _ = file.seek(SeekFrom::Start(len.saturating_sub(TAIL_BYTES)));
    let mut bytes = Vec::new();
    let _ = file.take(TAIL_BYTES).read_to_end(&mut bytes);
    String::from_utf8_lossy(&bytes).into_owned()
}

fn log_tail(log: &str) -> String {
    let tail: Vec<&str> = log.lines().rev().take(25).collect();
    tail.into_iter().rev().collect::<Vec<_>>().join("\n")
}

/// Names meshers give to outer boundaries (OpenFOAM's `inlet`/`outlet`,
/// `symY`, `farField`, ...). A patch name not in [`patch_kind`]'s list is a
/// wall, so such a name in a mesh or user surface is refused rather than
/// silently turned into a wall.
pub fn looks_like_outer_boundary(name: &str) -> bool {
    let lower = name.to_ascii_lowercase();
    [
        "inlet",
        "outlet",
        "inflow",
        "outflow",
        "sym",
        "farfield",
        "far_field",
        "far-field",
        "freestream",
        "free_stream",
    ]
    .iter()
    .any(|prefix| lower.starts_with(prefix))
}

/// The kind of a patch in a volume mesh; an error for a name that looks like
/// an outer boundary but is not one of ours.
pub(crate) fn checked_patch_kind(name: &str) -> Result<BoundaryKind, String> {
    let kind = patch_kind(name);
    if kind == BoundaryKind::Wall && looks_like_outer_boundary(name) {
        return Err(format!(
            "patch '{name}' looks like an outer boundary but would be treated as a wall; \
             name outer patches farfield, symmetry, inflow or outflow"
        ));
    }
    Ok(kind)
}

pub(crate) fn patch_kind(name: &str) -> BoundaryKind {
    match name {
        "farfield" => BoundaryKind::FarField,
        "symmetry" => BoundaryKind::Symmetry,
        "inflow" => BoundaryKind::SupersonicInflow,
        "outflow" => BoundaryKind::SupersonicOutflow,
        _ => BoundaryKind::Wall,
    }
}

/// Reads a gmsh MSH 4.1 volume mesh into a [`VolumeMesh`]: positively oriented
/// tetrahedra, boundary triangles oriented out of the fluid, patches from the
/// physical surface groups.
pub fn read_volume_msh(bytes: &[u8], path: &Path) -> Result<VolumeMesh, GmshError> {
    let err = |message: String| GmshError::Read {
        path: path.to_owned(),
        message,
    };
    let msh = mshio::parse_msh_bytes(bytes).map_err(|e| err(format!("not MSH 4.1: {e}")))?;
    let names = physical_names(&String::from_utf8_lossy(bytes));
    let nodes = msh
        .data
        .nodes
        .as_ref()
        .ok_or_else(|| err("no $Nodes".into()))?;
    let table = node_table(nodes);
    let entities = msh
        .data
        .entities
        .as_ref()
        .ok_or_else(|| err("no $Entities".into()))?;
    let surface_group: HashMap<i32, i32> = entities
        .surfaces
        .iter()
        .filter_map(|s| s.physical_tags.first().map(|&p| (s.tag, p)))
        .collect();
    let elements = msh
        .data
        .elements
        .as_ref()
        .ok_or_else(|| err("no $Elements".into()))?;
    let mut mesh = VolumeMesh::default();
    let mut index: HashMap<u64, u32> = HashMap::new();
    let mut node_of = |mesh: &mut VolumeMesh, tag: u64| -> Result<u32, GmshError> {
        if let Some(&i) = index.get(&tag) {
            return Ok(i);
        }
        let p = table
            .get(&tag)
            .ok_or_else(|| err(format!("element uses unknown node {tag}")))?;
        mesh.nodes.push(*p);
        let i = (mesh.nodes.len() - 1) as u32;
        index.insert(tag, i);
        Ok(i)
    };
    let mut patch_of_group: HashMap<i32, u32> = HashMap::new();
    let mut raw_faces = Vec::new();
    for block in &elements.element_blocks {
        match (block.entity_dim, block.element_type) {
            (3, mshio::ElementType::Tet4) => {
                for el in &block.elements {
                    let mut t = [0u32; 4];
                    for (slot, &tag) in t.iter_mut().zip(&el.nodes) {
                        *slot = node_of(&mut mesh, tag)?;
                    }
                    let p = t.map(|n| mesh.nodes[n as usize]);
                    if tet_volume(p) < 0.0 {
                        t.swap(2, 3);
                    }
                    mesh.tetrahedra.push(t);
                }
            }
            (2, mshio::ElementType::Tri3) => {
                let group = *surface_group.get(&block.entity_tag).ok_or_else(|| {
                    err(format!(
                        "surface {} has no physical group",
                        block.entity_tag
                    ))
                })?;
                let next = patch_of_group.len() as u32;
                let patch = *patch_of_group.entry(group).or_insert_with(|| {
                    let name = names
                        .get(&(2, group))
                        .cloned()
                        .unwrap_or_else(|| format!("group_{group}"));
                    mesh.patches.push(BoundaryPatch {
                        kind: patch_kind(&name),
                        name,
                    });
                    next
                });
                let name = &mesh.patches[patch as usize].name;
                checked_patch_kind(name).map_err(&err)?;
                for el in &block.elements {
                    let mut f = [0u32; 3];
                    for (slot, &tag) in f.iter_mut().zip(&el.nodes) {
                        *slot = node_of(&mut mesh, tag)?;
                    }
                    raw_faces.push((f, patch));
                }
            }
            (d, other) if d >= 2 => {
                return Err(err(format!(
                    "unsupported element type {other:?} in dimension {d}"
                )));
            }
            _ => {}
        }
    }
    orient_boundary_faces(&mut mesh, raw_faces);
    Ok(mesh)
}

/// Orients each boundary triangle so its normal leaves the fluid: away from
/// the fourth node of the tetrahedron it bounds.
pub(crate) fn orient_boundary_faces(mesh: &mut VolumeMesh, faces: Vec<([u32; 3], u32)>) {
    let mut opposite: HashMap<[u32; 3], u32> = HashMap::new();
    for t in &mesh.tetrahedra {
        for k in 0..4 {
            let mut f = [t[(k + 1) % 4], t[(k + 2) % 4], t[(k + 3) % 4]];
            f.sort_unstable();
            opposite.insert(f, t[k]);
        }
    }
    for (mut f, patch) in faces {
        let mut key = f;
        key.sort_unstable();
        if let Some(&inner) = opposite.get(&key) {
            let p = f.map(|n| mesh.nodes[n as usize]);
            if tet_volume([p[0], p[1], p[2], mesh.nodes[inner as usize]]) > 0.0 {
                // Positive volume with the inner node means the normal points
                // towards the fluid: flip.
                f.swap(1, 2);
            }
        }
        mesh.boundary_faces.push(BoundaryFace { nodes: f, patch });
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::bodies::{SpanSpacing, Symmetry, TipShape};
    use crate::geometry::{build_surface, BodySpec, GeometryKind, GeometrySpec, Resolution};

    fn plate(tip_edge_size: Option<f64>) -> SurfaceMesh {
        let spec = GeometrySpec {
            kind: GeometryKind::Body(BodySpec::FlatPlate {
                chord: 1.0,
                span: 2.0,
                thickness: 0.01,
                span_spacing: SpanSpacing::TipCosine,
                tip: TipShape::Flat,
                tip_edge_size,
            }),
            symmetry: Symmetry::Full,
        };
        build_surface(&spec, Resolution(1.0)).unwrap().surface
    }

    fn sizing() -> VolumeSizing {
        VolumeSizing {
            domain: Domain::Supersonic { mach: 2.0 },
            far_size_fraction: 0.15,
            growth: 0.3,
        }
    }

    #[test]
    fn a_surface_without_refinements_is_sized_by_the_wall_field_alone() {
        let geo = write_geo(&plate(None), &sizing()).unwrap();
        assert!(
            geo.ends_with("Background Field = 2;\n"),
            "{}",
            &geo[geo.len() - 200..]
        );
        assert!(!geo.contains("Field[3]"));
    }

    #[test]
    fn an_edge_refinement_adds_its_fields_and_changes_nothing_else() {
        let plain = write_geo(&plate(None), &sizing()).unwrap();
        let surface = plate(Some(0.01));
        let refined = write_geo(&surface, &sizing()).unwrap();
        // Same wall, box and wall field: the refined input is the plain one
        // with the background line replaced by the new fields.
        let head = plain.strip_suffix("Background Field = 2;\n").unwrap();
        let tail = refined.strip_prefix(head).unwrap();
        let curves = surface.edge_refinements[0].edges.len();
        let distance = tail.lines().nth(1).unwrap();
        assert!(distance.starts_with("Field[3].CurvesList = {"), "{tail}");
        assert_eq!(distance.matches(',').count() + 1, curves, "{distance}");
        // Size 0.01 at the edges, growing at 0.3 per metre to the far-field
        // size 0.15 x 2 (the span is the body length): DistMax = (0.3 -
        // 0.01) / 0.3.
        for line in [
            "Field[4] = Threshold;",
            "Field[4].InField = 3;",
            "Field[4].SizeMin = 1.000000e-2;",
            "Field[4].SizeMax = 3.000000e-1;",
            "Field[4].DistMin = 0;",
            "Field[4].DistMax = 9.666667e-1;",
            "Field[5] = Min;",
            "Field[5].FieldsList = {2, 4};",
        ] {
            assert!(tail.lines().any(|l| l == line), "{line} missing in\n{tail}");
        }
        assert!(tail.ends_with("Background Field = 5;\n"), "{tail}");
    }

    #[test]
    fn a_refinement_off_the_wall_edges_is_refused_with_its_nodes() {
        let mut surface = plate(Some(0.01));
        let far = surface.nodes.len() as u32 - 1;
        surface.edge_refinements[0].edges.push([0, far]);
        let err = write_geo(&surface, &sizing()).unwrap_err().to_string();
        assert!(err.contains(&format!("nodes 0-{far}")), "{err}");
        surface.edge_refinements[0].edges.clear();
        let err = write_geo(&surface, &sizing()).unwrap_err().to_string();
        assert!(err.contains("no edges"), "{err}");
    }
}
