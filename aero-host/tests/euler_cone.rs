//! Taylor-Maccoll cones, quarter sector between symmetry planes: M = 2,
//! half-angle 10 deg, and the other spot cases of verification-cases.md
//! (M = 3 / 10 deg, M = 2.5 / 15 deg). Reference:
//! aero_host::exact::taylor_maccoll (own RK4 integrator, itself checked
//! against verification-cases.md: Cp 0.10447, p_c/p_inf 1.55113, 1.80519).

mod euler_common;
use aero_host::euler::{EulerSettings, FlowSolution, TimeIntegration};
use aero_host::exact;
use aero_host::mesh::structured::ConeSector;
use aero_host::mesh::VolumeMesh;
use euler_common::*;

pub fn cone_mesh(n_radial: usize, n_polar: usize, n_azimuth: usize) -> VolumeMesh {
    cone_mesh_with_angle(10.0, n_radial, n_polar, n_azimuth)
}

fn cone_mesh_with_angle(
    half_angle_deg: f64,
    n_radial: usize,
    n_polar: usize,
    n_azimuth: usize,
) -> VolumeMesh {
    ConeSector {
        half_angle: half_angle_deg.to_radians(),
        outer_angle: 36f64.to_radians(),
        length: 1.0,
        n_radial,
        n_polar,
        n_azimuth,
    }
    .mesh()
    .unwrap()
}

/// Aft-half Cp: (mean, relative error of the mean, worst relative error of
/// the azimuthal mean at one radial station). The ring on the outflow
/// boundary (half control volumes, extrapolated state) is excluded.
fn aft_cp_error(mesh: &VolumeMesh, solution: &FlowSolution) -> (f64, f64, f64) {
    aft_cp_error_of(mesh, solution, 2.0, 10.0)
}

/// As [`aft_cp_error`] for the cone of `half_angle_deg` at `mach`.
fn aft_cp_error_of(
    mesh: &VolumeMesh,
    solution: &FlowSolution,
    mach: f64,
    half_angle_deg: f64,
) -> (f64, f64, f64) {
    let half_angle = half_angle_deg.to_radians();
    let exact = exact::taylor_maccoll(mach, half_angle, GAMMA).unwrap();
    let cp_exact = exact.surface_pressure_coefficient;
    let s = solution.surface_flow();
    let f = &s.freestream;
    let q = 0.5 * f.density * f.velocity.iter().map(|v| v * v).sum::<f64>();
    let length = 1.0;
    let cps: Vec<f64> = s
        .nodes
        .iter()
        .zip(&s.pressure)
        .filter(|(x, _)| x[0] >= 0.5 * length * half_angle.cos())
        .filter(|(x, _)| x.iter().map(|v| v * v).sum::<f64>().sqrt() < 0.999 * length)
        .map(|(_, p)| (p - f.pressure) / q)
        .collect();
    let mut stations: Vec<(f64, f64, usize)> = Vec::new();
    for (x, p) in s.nodes.iter().zip(&s.pressure) {
        let r = x.iter().map(|v| v * v).sum::<f64>().sqrt();
        if x[0] < 0.5 * length * half_angle.cos() || r >= 0.999 * length {
            continue;
        }
        let cp = (p - f.pressure) / q;
        match stations.iter_mut().find(|s| (s.0 - r).abs() < 1e-9) {
            Some(s) => {
                s.1 += cp;
                s.2 += 1;
            }
            None => stations.push((r, cp, 1)),
        }
    }
    assert!(!cps.is_empty() && mesh.nodes.len() > cps.len());
    if std::env::var_os("EULER_VERBOSE").is_some() {
        for (x, p) in s.nodes.iter().zip(&s.pressure) {
            let cp = (p - f.pressure) / q;
            if (cp - cp_exact).abs() > 0.02 * cp_exact {
                eprintln!("off: x {:.3} y {:.3} z {:.3} cp {cp:.5}", x[0], x[1], x[2]);
            }
        }
    }
    let mean = cps.iter().sum::<f64>() / cps.len() as f64;
    let worst = stations
        .iter()
        .map(|(_, sum, count)| (sum / *count as f64 - cp_exact).abs() / cp_exact)
        .fold(0.0, f64::max);
    (mean, (mean - cp_exact) / cp_exact, worst)
}

#[test]
fn cone_mach2_10deg_aft_cp_within_2_percent() {
    let mesh = cone_mesh(21, 17, 11);
    let solution = run(&mesh, &freestream(2.0), &EulerSettings::default());
    let (mean, mean_err, worst) = aft_cp_error(&mesh, &solution);
    eprintln!(
        "cone coarse ({} tets): aft Cp mean {mean:.5} (error {:+.2} %), worst station {:.2} %",
        mesh.tetrahedra.len(),
        100.0 * mean_err,
        100.0 * worst
    );
    // Tolerance: 2 % of the exact Cp (issue 4) for the azimuthal mean at
    // every aft-half station. Measured gap on this coarse mesh: single nodes
    // on the 90 deg symmetry plane read 2.2 % low (Kuhn-split asymmetry);
    // the mean is +0.25 %.
    assert!(worst < 0.02);
}

#[test]
fn cone_spot_cases_aft_cp_within_2_percent() {
    for (mach, half_angle_deg) in [(3.0, 10.0), (2.5, 15.0)] {
        let mesh = cone_mesh_with_angle(half_angle_deg, 21, 17, 11);
        let solution = run(&mesh, &freestream(mach), &EulerSettings::default());
        let (mean, mean_err, worst) = aft_cp_error_of(&mesh, &solution, mach, half_angle_deg);
        eprintln!(
            "cone M{mach} / {half_angle_deg} deg ({} tets): aft Cp mean {mean:.5} (error {:+.2} %), worst station {:.2} %",
            mesh.tetrahedra.len(),
            100.0 * mean_err,
            100.0 * worst
        );
        // Tolerance: 2 % of the exact Cp (issue 4) for the azimuthal mean at
        // every aft-half station, as for the M2 / 10 deg case.
        assert!(worst < 0.02, "M{mach} / {half_angle_deg} deg");
    }
}

/// Both implicit solvers converge to the same discrete steady state.
/// Reference: the DP-LUR solution on the same mesh; tolerance 1e-4 relative
/// in the aft Cp mean, the level left by a 5-order residual drop.
#[test]
fn lu_sgs_reaches_the_dp_lur_solution() {
    let mesh = cone_mesh(21, 17, 11);
    let mut settings = EulerSettings::default();
    settings.convergence.residual_drop_orders = Some(5.0);
    settings.convergence.coefficient_tolerance = None;
    settings.convergence.max_iterations = 2000;
    let dp_lur = run(&mesh, &freestream(2.0), &settings);
    settings.time = TimeIntegration::LuSgs {
        dissipation_factor: 1.2,
    };
    let lu_sgs = run(&mesh, &freestream(2.0), &settings);
    let (cp_dp_lur, _, _) = aft_cp_error(&mesh, &dp_lur);
    let (cp_lu_sgs, error, _) = aft_cp_error(&mesh, &lu_sgs);
    let iterations = |s: &FlowSolution| s.history.reports.len();
    let seconds = |s: &FlowSolution| s.history.reports.last().map_or(0.0, |r| r.elapsed_seconds);
    eprintln!(
        "cone coarse: DP-LUR {} iterations {:.2} s, Cp {cp_dp_lur:.6}; LU-SGS {} iterations {:.2} s, Cp {cp_lu_sgs:.6} ({:+.2} % vs exact)",
        iterations(&dp_lur),
        seconds(&dp_lur),
        iterations(&lu_sgs),
        seconds(&lu_sgs),
        100.0 * error
    );
    assert!(((cp_lu_sgs - cp_dp_lur) / cp_dp_lur).abs() < 1e-4);
}

#[test]
fn results_do_not_depend_on_thread_count() {
    let mesh = cone_mesh(9, 7, 3);
    let mut settings = EulerSettings::default();
    settings.convergence.max_iterations = 200;
    settings.convergence.residual_drop_orders = Some(3.0);
    settings.threads = Some(1);
    let one = run(&mesh, &freestream(2.0), &settings);
    settings.threads = Some(2);
    let two = run(&mesh, &freestream(2.0), &settings);
    // Documented tolerance: bitwise identical (per-node gathers and
    // fixed-chunk reductions only).
    assert_eq!(one.history.reports.len(), two.history.reports.len());
    assert!(one.pressure == two.pressure);
}

/// Production-size run: about 78 k tetrahedra, as in the OpenFOAM
/// comparison of verification-cases.md. Run with
/// `cargo test -p aero-host --release --test euler_cone -- --ignored --nocapture`.
#[test]
#[ignore]
fn cone_mach2_10deg_fine() {
    let mesh = cone_mesh(41, 26, 14);
    let solution = run(&mesh, &freestream(2.0), &EulerSettings::default());
    let (mean, mean_err, worst) = aft_cp_error(&mesh, &solution);
    let last = solution.history.reports.last().unwrap();
    eprintln!(
        "cone fine ({} tets, {} nodes): aft Cp mean {mean:.5} (error {:+.2} %), worst {:.2} %, {} iterations, {:.1} s",
        mesh.tetrahedra.len(),
        mesh.nodes.len(),
        100.0 * mean_err,
        100.0 * worst,
        last.iteration,
        last.elapsed_seconds
    );
    assert!(worst < 0.02);
}
