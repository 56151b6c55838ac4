//! Spheres: Mach 3 blunt body (stagnation pressure, shock stand-off) and
//! Mach 0.5 subsonic flow (fore-aft symmetry, drag, entropy error and the
//! observed order of accuracy).

mod euler_common;
use aero_host::euler::{EulerSettings, FlowSolution, FluxScheme};
use aero_host::exact;
use aero_host::mesh::checks::tet_volume;
use aero_host::mesh::job::generate_sphere_shell_mesh;
use aero_host::mesh::sphere_shell::SphereShellDomain;
use aero_host::mesh::structured::{SphereBluntBody, SphereBluntBodyAxisFree, SphereFarField};
use aero_host::mesh::VolumeMesh;
use euler_common::*;

fn blunt_mesh(n_radial: usize, n_polar: usize, n_azimuth: usize) -> VolumeMesh {
    SphereBluntBody {
        radius: 1.0,
        outer_on_axis: 1.6,
        outer_at_shoulder: 3.2,
        n_radial,
        n_polar,
        n_azimuth,
    }
    .mesh()
    .unwrap()
}

/// The same domain on the grid without the collapsed polar axis.
fn axis_free_mesh(n_radial: usize, n_side: usize) -> VolumeMesh {
    SphereBluntBodyAxisFree {
        radius: 1.0,
        outer_on_axis: 1.6,
        outer_at_shoulder: 3.2,
        n_radial,
        n_side,
    }
    .mesh()
    .unwrap()
}

/// (stagnation pressure / p_inf, stand-off / R).
fn blunt_body(n_radial: usize, n_polar: usize, n_azimuth: usize) -> (f64, f64) {
    blunt_body_on(&blunt_mesh(n_radial, n_polar, n_azimuth), n_radial)
}

/// (stagnation pressure / p_inf, stand-off / R) on a blunt-body mesh whose
/// nodes 0..n_radial are the stagnation line, from the wall outwards.
fn blunt_body_on(mesh: &VolumeMesh, n_radial: usize) -> (f64, f64) {
    let fs = freestream(3.0);
    let solution = run(
        mesh,
        &fs,
        &blunt_settings(FluxScheme::Roe { entropy_fix: 0.1 }),
    );
    // Both sphere meshes number the stagnation line first: nodes
    // 0..n_radial at x = -r, from the wall outwards.
    let p = |i: usize| solution.pressure[i] / fs.pressure;
    let stagnation = p(0);
    let behind_shock = exact::normal_shock(3.0, GAMMA).unwrap().pressure_ratio;
    let mid = 0.5 * (1.0 + behind_shock);
    let mut shock_radius = f64::NAN;
    for i in (1..n_radial).rev() {
        if p(i) < mid && p(i - 1) >= mid {
            let t = (mid - p(i)) / (p(i - 1) - p(i));
            let r = |k: usize| -mesh.nodes[k][0];
            shock_radius = r(i) + t * (r(i - 1) - r(i));
            break;
        }
    }
    (stagnation, shock_radius - 1.0)
}

/// Settings of every Mach-3 blunt-body run.
fn blunt_settings(flux: FluxScheme) -> EulerSettings {
    let mut settings = EulerSettings {
        flux,
        ..EulerSettings::default()
    };
    settings.cfl.initial = 1.0;
    settings.cfl.max = 50.0;
    settings.reference.area = std::f64::consts::PI / 4.0;
    settings
}

/// The gmsh half shell of the Mach-3 sphere; `size_on_axis` in radii, the
/// size growing by `size_growth` per radius of distance from the axis.
fn half_shell_mesh(size_on_axis: f64, size_growth: f64) -> VolumeMesh {
    generate_sphere_shell_mesh(&SphereShellDomain {
        radius: 1.0,
        outer_on_axis: 1.6,
        outer_at_shoulder: 3.2,
        size_on_axis,
        size_growth,
    })
    .unwrap()
}

/// Polar-angle window of the stagnation-pressure fit.
const FIT_WINDOW_DEG: f64 = 15.0;

/// Stagnation pressure / p_inf of a sphere (centre at the origin, flow along
/// +x) from its wall nodes: least-squares fit of p = a + b sin^2(theta) over
/// theta <= FIT_WINDOW_DEG, returning a. A single wall node of an
/// unstructured surface carries the faceting of its triangles (up to +-2 %
/// here, as on the gmsh cone), so the fit, like the cone's azimuthal mean,
/// compares the surface pressure rather than one node; sin^2 is the
/// Newtonian shape, whose next term (sin^4) is below 0.05 % of p0 inside
/// the window.
fn fitted_stagnation_pressure(solution: &FlowSolution, p_inf: f64) -> f64 {
    let wall = solution.surface_flow();
    let window = FIT_WINDOW_DEG.to_radians().sin().powi(2);
    let (mut n, mut sx, mut sy, mut sxx, mut sxy) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for (x, p) in wall.nodes.iter().zip(&wall.pressure) {
        let r2 = x[0] * x[0] + x[1] * x[1] + x[2] * x[2];
        let sin2 = (x[1] * x[1] + x[2] * x[2]) / r2;
        if x[0] < 0.0 && sin2 <= window {
            let y = p / p_inf;
            n += 1.0;
            sx += sin2;
            sy += y;
            sxx += sin2 * sin2;
            sxy += sin2 * y;
        }
    }
    let slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
    (sy - slope * sx) / n
}

/// The tetrahedra whose bounding box meets the x axis (the stagnation line):
/// the only ones a point on it can lie in.
fn tetrahedra_on_axis(mesh: &VolumeMesh) -> Vec<[u32; 4]> {
    let brackets_zero =
        |values: [f64; 4]| values.iter().any(|&v| v <= 1e-9) && values.iter().any(|&v| v >= -1e-9);
    mesh.tetrahedra
        .iter()
        .filter(|t| {
            let v = t.map(|i| mesh.nodes[i as usize]);
            brackets_zero(v.map(|p| p[1])) && brackets_zero(v.map(|p| p[2]))
        })
        .copied()
        .collect()
}

/// Barycentric coordinates of `point` in the tetrahedron `v` if it lies
/// inside (boundary included, 1e-9 tolerance): the volumes of the
/// tetrahedra with one vertex moved to `point`, over the whole volume.
fn barycentric(v: [[f64; 3]; 4], point: [f64; 3]) -> Option<[f64; 4]> {
    let volume = tet_volume(v);
    let weights: [f64; 4] = std::array::from_fn(|k| {
        let mut moved = v;
        moved[k] = point;
        tet_volume(moved) / volume
    });
    weights.iter().all(|&w| w >= -1e-9).then_some(weights)
}

/// Shock stand-off / R on the stagnation line: where the pressure, sampled
/// every R/1000 from the inflow boundary (linear in the tetrahedron holding
/// the sample), first exceeds the mean of the free-stream and normal-shock
/// pressures.
fn standoff_on_axis(mesh: &VolumeMesh, solution: &FlowSolution, p_inf: f64) -> f64 {
    let behind_shock = exact::normal_shock(3.0, GAMMA).unwrap().pressure_ratio;
    let mid = 0.5 * (1.0 + behind_shock);
    let candidates = tetrahedra_on_axis(mesh);
    let pressure_at = |point: [f64; 3]| {
        candidates.iter().find_map(|t| {
            let weights = barycentric(t.map(|i| mesh.nodes[i as usize]), point)?;
            let p: f64 = (0..4)
                .map(|k| weights[k] * solution.pressure[t[k] as usize])
                .sum();
            Some(p / p_inf)
        })
    };
    let mut previous: Option<(f64, f64)> = None;
    for step in 0..=600 {
        let x = -1.6 + 0.001 * step as f64;
        let Some(p) = pressure_at([x, 0.0, 0.0]) else {
            continue;
        };
        if let Some((x0, p0)) = previous {
            if p0 < mid && p >= mid {
                return -(x0 + (mid - p0) / (p - p0) * (x - x0)) - 1.0;
            }
        }
        previous = Some((x, p));
    }
    f64::NAN
}

/// (fitted stagnation pressure / p_inf, stand-off / R, nodes) on the half shell.
fn half_shell_blunt_body(mesh: &VolumeMesh, flux: FluxScheme) -> (f64, f64, usize) {
    let fs = freestream(3.0);
    let solution = run(mesh, &fs, &blunt_settings(flux));
    let stagnation = fitted_stagnation_pressure(&solution, fs.pressure);
    let standoff = standoff_on_axis(mesh, &solution, fs.pressure);
    (stagnation, standoff, mesh.nodes.len())
}

#[test]
fn sphere_shell_patches_follow_the_geometry() {
    let mesh = half_shell_mesh(0.08, 0.1);
    let mut names: Vec<&str> = mesh.patches.iter().map(|p| p.name.as_str()).collect();
    names.sort_unstable();
    assert_eq!(names, ["inflow", "outflow", "symmetry", "wall"]);
    // Reference: the geometry (outer sphere through x = -1.6 on the axis and
    // r = 3.2 in the plane x = 0: centre x = 2.4, radius 4). gmsh places every
    // node of a patch on its CAD surface; tolerance 1e-6 R (rounding of the
    // OpenCASCADE parametrisation).
    let distance =
        |x: [f64; 3], centre: f64| ((x[0] - centre).powi(2) + x[1] * x[1] + x[2] * x[2]).sqrt();
    for face in &mesh.boundary_faces {
        let patch = &mesh.patches[face.patch as usize];
        for x in face.nodes.map(|n| mesh.nodes[n as usize]) {
            let on = match patch.name.as_str() {
                "wall" => (distance(x, 0.0) - 1.0).abs() < 1e-6,
                "inflow" => (distance(x, 2.4) - 4.0).abs() < 1e-6,
                "outflow" => x[0].abs() < 1e-9,
                _ => x[2].abs() < 1e-9,
            };
            assert!(on, "{} node {x:?} off its surface", patch.name);
        }
    }
}

#[test]
fn sphere_mach3_stagnation_pressure_and_standoff() {
    let mesh = half_shell_mesh(0.014, 0.045);
    let (stagnation, standoff, nodes) = half_shell_blunt_body(&mesh, FluxScheme::AusmPlusUp);
    let pitot = exact::rayleigh_pitot_ratio(3.0, GAMMA).unwrap();
    let billig = exact::billig_sphere_standoff(3.0);
    eprintln!(
        "sphere M3, gmsh half shell ({nodes} nodes), AUSM+-up: p0/p_inf {stagnation:.4} (Rayleigh pitot {pitot:.4}, {:+.2} %), stand-off {standoff:.4} R (Billig {billig:.4}, {:+.1} %)",
        100.0 * (stagnation / pitot - 1.0),
        100.0 * (standoff / billig - 1.0)
    );
    // Tolerance 1 % against the Rayleigh pitot formula (issue 4).
    assert!((stagnation / pitot - 1.0).abs() < 0.01);
    // Billig's correlation is empirical (a few per cent scatter) and the
    // captured shock is two to three cells thick: 10 % tolerance.
    assert!((standoff / billig - 1.0).abs() < 0.10);
}

/// Refinement series on the gmsh half shell with both fluxes. Run with
/// `--ignored`; the measured table is in docs/euler.md.
#[test]
#[ignore]
fn sphere_mach3_half_shell_series() {
    let pitot = exact::rayleigh_pitot_ratio(3.0, GAMMA).unwrap();
    let billig = exact::billig_sphere_standoff(3.0);
    let mut finest = Vec::new();
    for (size, growth) in [(0.03, 0.08), (0.02, 0.06), (0.014, 0.045), (0.01, 0.035)] {
        let mesh = half_shell_mesh(size, growth);
        finest.clear();
        for flux in [FluxScheme::AusmPlusUp, FluxScheme::Roe { entropy_fix: 0.1 }] {
            let (stagnation, standoff, nodes) = half_shell_blunt_body(&mesh, flux);
            eprintln!(
                "half shell h {size} + {growth} r ({nodes} nodes), {flux:?}: p0/p_inf {stagnation:.4} ({:+.2} %), stand-off {standoff:.4} R ({:+.1} %)",
                100.0 * (stagnation / pitot - 1.0),
                100.0 * (standoff / billig - 1.0)
            );
            finest.push((stagnation / pitot - 1.0).abs());
        }
    }
    // Tolerance 1 % against the Rayleigh pitot formula on the finest mesh,
    // for both fluxes (issue 4).
    assert!(finest.iter().all(|e| *e < 0.01), "{finest:?}");
}

/// The structured polar quarter-sector grid (collapsed axis on the edge of
/// the two symmetry planes). Run with `--ignored`.
///
/// Measured 2026-12-13 (Roe, wall node on the axis): 25 x 19 x 7 gives
/// 12.121 (+0.50 %) and a stand-off of 0.190 R (-7.4 %); the agreement is
/// error cancellation, see `sphere_mach3_fine`.
#[test]
#[ignore]
fn sphere_mach3_polar_grid() {
    let (stagnation, standoff) = blunt_body(25, 19, 7);
    let pitot = exact::rayleigh_pitot_ratio(3.0, GAMMA).unwrap();
    let billig = exact::billig_sphere_standoff(3.0);
    eprintln!(
        "sphere M3 polar grid: p0/p_inf {stagnation:.4} ({:+.2} %), stand-off {standoff:.4} R ({:+.1} %)",
        100.0 * (stagnation / pitot - 1.0),
        100.0 * (standoff / billig - 1.0)
    );
    assert!((stagnation / pitot - 1.0).abs() < 0.01);
}

fn subsonic_mesh(scale: usize) -> VolumeMesh {
    SphereFarField {
        radius: 1.0,
        outer_radius: 12.0,
        n_radial: 4 * scale + 1,
        n_polar: 8 * scale + 1,
        n_azimuth: 2 * scale + 1,
        radial_growth: 1.0 + 0.6 / scale as f64,
    }
    .mesh()
    .unwrap()
}

fn subsonic_sphere(mesh: &VolumeMesh) -> FlowSolution {
    // Smooth flow: no limiter, so the scheme keeps its second-order accuracy.
    let mut settings = EulerSettings {
        limiter: aero_host::euler::Limiter::None,
        ..EulerSettings::default()
    };
    settings.reference.area = std::f64::consts::PI / 4.0;
    settings.convergence.residual_drop_orders = Some(6.0);
    settings.convergence.coefficient_tolerance = None;
    settings.convergence.max_iterations = 4000;
    run(mesh, &freestream(0.5), &settings)
}

/// Volume-weighted RMS of the entropy error s/s_inf - 1 (exactly zero for
/// smooth inviscid subsonic flow), the usual accuracy measure of Euler
/// codes on smooth problems.
fn entropy_error(mesh: &VolumeMesh, solution: &FlowSolution) -> f64 {
    let fs = freestream(0.5);
    let rho_inf = fs.pressure / (fs.gas.gas_constant * fs.temperature);
    let s_inf = fs.pressure / rho_inf.powf(GAMMA);
    // Control volumes are not exposed; weight by the tetrahedra instead.
    let mut sum = 0.0;
    let mut volume = 0.0;
    for t in &mesh.tetrahedra {
        let vol = tet_volume(t.map(|v| mesh.nodes[v as usize]));
        for v in t {
            let i = *v as usize;
            let e = solution.pressure[i] / solution.density[i].powf(GAMMA) / s_inf - 1.0;
            sum += 0.25 * vol * e * e;
        }
        volume += vol;
    }
    (sum / volume).sqrt()
}

#[test]
fn sphere_mach05_symmetry_and_drag() {
    let mesh = subsonic_mesh(3);
    let solution = subsonic_sphere(&mesh);
    let s = solution.surface_flow();
    let f = &s.freestream;
    let q = 0.5 * f.density * f.velocity.iter().map(|v| v * v).sum::<f64>();
    let cp = |i: usize| (s.pressure[i] - f.pressure) / q;
    // Fore-aft mirror pairs (x -> -x) of wall nodes.
    let mut worst: f64 = 0.0;
    let mut square_sum = 0.0;
    let mut pairs = 0;
    for (i, x) in s.nodes.iter().enumerate() {
        if x[0] >= 0.0 {
            continue;
        }
        if let Some(j) = s.nodes.iter().position(|y| {
            (y[0] + x[0]).abs() < 1e-9 && (y[1] - x[1]).abs() < 1e-9 && (y[2] - x[2]).abs() < 1e-9
        }) {
            worst = worst.max((cp(i) - cp(j)).abs());
            square_sum += (cp(i) - cp(j)).powi(2);
            pairs += 1;
        }
    }
    let cd = solution.forces.total.coefficients.c_d;
    let min_cp = (0..s.nodes.len()).map(cp).fold(f64::INFINITY, f64::min);
    eprintln!(
        "sphere M0.5 ({} nodes): |Cp(front) - Cp(back)| max {worst:.4}, rms {:.4} over {pairs} pairs, CD {cd:.5}, min Cp {min_cp:.3}, entropy error {:.3e}",
        mesh.nodes.len(),
        (square_sum / pairs.max(1) as f64).sqrt(),
        entropy_error(&mesh, &solution)
    );
    assert!(pairs > 10);
    // Exact inviscid subsonic flow is fore-aft symmetric with zero drag
    // (d'Alembert); the gap measures numerical dissipation. Measured on this
    // coarse mesh (2119 nodes): max gap 0.70 (at the rear stagnation point,
    // where the entropy error collects), CD 0.103; CD halves per refinement
    // (0.233, 0.103, 0.052 on the series of `sphere_mach05_observed_order`).
    // The bounds below guard against regressions, not against the exact 0.
    assert!(worst < 0.8);
    assert!(cd.abs() < 0.15);
}

/// Mesh-refinement series of the subsonic sphere: observed order of the
/// entropy error. Run with `cargo test -p aero-host --release --test
/// euler_sphere -- --ignored --nocapture`.
#[test]
#[ignore]
fn sphere_mach05_observed_order() {
    let mut results = Vec::new();
    for scale in [2usize, 3, 4] {
        let mesh = subsonic_mesh(scale);
        let solution = subsonic_sphere(&mesh);
        let h = (mesh.nodes.len() as f64).powf(-1.0 / 3.0);
        let e = entropy_error(&mesh, &solution);
        eprintln!(
            "scale {scale}: {} nodes, h ~ {h:.4}, entropy error {e:.4e}, CD {:.5}",
            mesh.nodes.len(),
            solution.forces.total.coefficients.c_d
        );
        results.push((h, e));
    }
    for w in results.windows(2) {
        let order = (w[0].1 / w[1].1).ln() / (w[0].0 / w[1].0).ln();
        eprintln!("observed order {order:.2}");
    }
    let last = results.len() - 1;
    // A second-order scheme should show an order near 2 on smooth flow;
    // at least 1.2 is required (limiter and wall/axis effects reduce it).
    let order =
        (results[last - 1].1 / results[last].1).ln() / (results[last - 1].0 / results[last].0).ln();
    assert!(order > 1.2);
}

/// Finer structured polar grid. Run with `--ignored`.
///
/// Known gap (measured 2026-12-13): p0/p_inf 11.839, -1.84 % against the
/// Rayleigh pitot value (fails the 1 % tolerance), while the stand-off
/// improves to 0.2072 R (+1.1 % against Billig). Converging to 5 orders
/// gives -1.83 %. The shock layer on the stagnation line carries +1.7 % too
/// much entropy and +0.7 % too much total enthalpy, produced behind the
/// shock where the axis nodes, on the edge of the two symmetry planes, carry
/// a cross-flow through them (docs/euler.md, `euler_sphere_diag`); the gmsh
/// half shell, whose stagnation line lies in one symmetry plane, meets the
/// tolerance (`sphere_mach3_stagnation_pressure_and_standoff`).
#[test]
#[ignore]
fn sphere_mach3_fine() {
    let (stagnation, standoff) = blunt_body(49, 37, 13);
    let pitot = exact::rayleigh_pitot_ratio(3.0, GAMMA).unwrap();
    let billig = exact::billig_sphere_standoff(3.0);
    eprintln!(
        "sphere M3 fine: p0/p_inf {stagnation:.4} ({:+.2} %), stand-off {standoff:.4} R ({:+.1} % vs Billig)",
        100.0 * (stagnation / pitot - 1.0),
        100.0 * (standoff / billig - 1.0)
    );
    assert!((stagnation / pitot - 1.0).abs() < 0.01);
}

/// Mesh-refinement series on the grid without the polar singularity
/// (`SphereBluntBodyAxisFree`). Run with `--ignored`.
///
/// Known gap (measured 2026-12-13, Roe, settings of `blunt_body_on`), wall
/// node on the stagnation line against the Rayleigh pitot value 12.061 and
/// stand-off against Billig 0.2050 R:
///
/// | mesh | nodes | p0/p_inf | stand-off |
/// |---|---|---|---|
/// | 25 x 13 x 13 | 4 225 | 11.402 (-5.47 %) | 0.1894 R (-7.6 %) |
/// | 37 x 19 x 19 | 13 357 | 11.695 (-3.03 %) | 0.1931 R (-5.8 %) |
/// | 49 x 25 x 25 | 30 625 | 11.695 (-3.03 %) | 0.2065 R (+0.7 %) |
///
/// The series fails the 1 % tolerance and is worse than the polar grid, so
/// the collapsed axis alone is not the cause of the gap of
/// `sphere_mach3_fine`: on both topologies the stagnation line is the edge
/// of the two symmetry planes, the shock layer on it carries too much
/// entropy (+1.7 to +1.8 % in p/rho^gamma against the normal-shock value)
/// and a total-enthalpy error of +0.5 to +0.7 %, and the wall node on the
/// axis keeps a cross-flow (up to 90 m/s) through the symmetry planes.
#[test]
#[ignore]
fn sphere_mach3_axis_free_series() {
    let pitot = exact::rayleigh_pitot_ratio(3.0, GAMMA).unwrap();
    let billig = exact::billig_sphere_standoff(3.0);
    let mut worst: f64 = 0.0;
    for (n_radial, n_side) in [(25, 13), (37, 19), (49, 25)] {
        let mesh = axis_free_mesh(n_radial, n_side);
        let (stagnation, standoff) = blunt_body_on(&mesh, n_radial);
        eprintln!(
            "sphere M3 axis-free {n_radial} x {n_side} x {n_side} ({} nodes): p0/p_inf {stagnation:.4} ({:+.2} %), stand-off {standoff:.4} R ({:+.1} % vs Billig)",
            mesh.nodes.len(),
            100.0 * (stagnation / pitot - 1.0),
            100.0 * (standoff / billig - 1.0)
        );
        worst = worst.max((stagnation / pitot - 1.0).abs());
    }
    // Tolerance 1 % against the Rayleigh pitot formula (issue 4).
    assert!(worst < 0.01);
}
