//! Solver behaviour: error paths, convergence bookkeeping, output files,
//! sideslip.

mod euler_common;
use aero_host::euler::output::{
    write_history_csv, write_history_png, write_surface_csv, write_surface_vtu, write_volume_vtu,
};
use aero_host::euler::{self, EulerError, EulerSettings, TimeIntegration};
use aero_host::mesh::structured::ConeSector;
use aero_host::mesh::VolumeMesh;
use euler_common::*;

fn small_cone() -> VolumeMesh {
    ConeSector {
        half_angle: 10f64.to_radians(),
        outer_angle: 36f64.to_radians(),
        length: 1.0,
        n_radial: 9,
        n_polar: 7,
        n_azimuth: 4,
    }
    .mesh()
    .unwrap()
}

#[test]
fn iteration_limit_is_an_error_that_keeps_the_solution() {
    let mut settings = EulerSettings::default();
    settings.convergence.max_iterations = 5;
    let result = euler::solve(&small_cone(), &freestream(2.0), &settings, &mut |_| {});
    match result {
        Err(EulerError::NotConverged {
            iterations,
            solution,
            ..
        }) => {
            assert_eq!(iterations, 5);
            assert_eq!(solution.history.reports.len(), 5);
        }
        other => panic!("expected NotConverged, got {other:?}"),
    }
}

#[test]
fn unstable_explicit_run_backs_off_then_fails_with_history() {
    // Explicit RK at CFL 50 is far beyond its stability limit (about 2.5);
    // with the CFL floor at 20 the back-off cannot rescue it.
    let mut settings = EulerSettings {
        time: TimeIntegration::ExplicitRungeKutta,
        ..EulerSettings::default()
    };
    settings.cfl.initial = 50.0;
    settings.cfl.max = 50.0;
    settings.cfl.backoff = 0.5;
    settings.cfl.min = 20.0;
    let result = euler::solve(&small_cone(), &freestream(2.0), &settings, &mut |_| {});
    match result {
        Err(EulerError::Diverged { history, cfl, .. }) => {
            assert!(cfl < 20.0);
            assert!(history.events.iter().any(|e| e.contains("CFL")));
        }
        other => panic!("expected Diverged, got {other:?}"),
    }
}

#[test]
fn invalid_settings_name_the_field() {
    let mut settings = EulerSettings::default();
    settings.cfl.backoff = 1.5;
    let err = euler::solve(&small_cone(), &freestream(2.0), &settings, &mut |_| {}).unwrap_err();
    assert!(err.to_string().contains("cfl.backoff"));
    let mut fs = freestream(2.0);
    fs.mach = -1.0;
    let err = euler::solve(&small_cone(), &fs, &EulerSettings::default(), &mut |_| {}).unwrap_err();
    assert!(err.to_string().contains("mach"));
}

#[test]
fn explicit_fallback_converges_and_outputs_are_written() {
    let mut settings = EulerSettings {
        time: TimeIntegration::ExplicitRungeKutta,
        ..EulerSettings::default()
    };
    settings.cfl.initial = 1.0;
    settings.cfl.max = 2.0;
    settings.convergence.residual_drop_orders = Some(3.0);
    let mesh = small_cone();
    let solution = run(&mesh, &freestream(2.0), &settings);
    let dir = std::env::temp_dir().join(format!("euler-out-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    write_history_csv(&solution.history, &dir.join("history.csv")).unwrap();
    write_history_png(&solution.history, &dir.join("history.png")).unwrap();
    write_surface_csv(solution.surface_flow(), &dir.join("surface.csv")).unwrap();
    write_surface_vtu(solution.surface_flow(), &dir.join("surface.vtu")).unwrap();
    write_volume_vtu(&mesh, &solution, &dir.join("volume.vtu")).unwrap();
    let vtu = std::fs::read_to_string(dir.join("volume.vtu")).unwrap();
    assert!(vtu.contains("UnstructuredGrid") && vtu.contains("mach"));
    let csv = std::fs::read_to_string(dir.join("history.csv")).unwrap();
    assert_eq!(csv.lines().count(), solution.history.reports.len() + 1);
    let png = std::fs::read(dir.join("history.png")).unwrap();
    assert_eq!(&png[1..4], b"PNG");
    let surface = std::fs::read_to_string(dir.join("surface.csv")).unwrap();
    assert_eq!(surface.lines().count(), solution.surface.nodes.len() + 1);
    std::fs::remove_dir_all(&dir).unwrap();
}

/// Sideslip bookkeeping. Reference: sign convention of docs/euler.md - at
/// positive beta the air comes from the right (v < 0 in the mesh frame), so
/// the windward y > 0 quarter sector is pushed to the left: C_S < 0. (The
/// sector's symmetry planes are not valid in sideslip; only the sign of the
/// frame bookkeeping is checked here. Full-model sideslip needs a full mesh.)
#[test]
fn sideslip_pushes_windward_sector_downwind() {
    let mut fs = freestream(2.0);
    fs.beta = 2f64.to_radians();
    let mut settings = EulerSettings::default();
    settings.convergence.residual_drop_orders = Some(3.0);
    let solution = run(&small_cone(), &fs, &settings);
    let cs = solution.forces.total.coefficients.c_s;
    assert!(cs.is_finite() && cs < 0.0, "C_S = {cs}");
}

/// Regression: a first-order-only run must be able to converge (the
/// monitor used to wait for a second-order phase that never came).
#[test]
fn first_order_only_run_converges() {
    let mut settings = EulerSettings {
        second_order: false,
        ..EulerSettings::default()
    };
    settings.convergence.residual_drop_orders = Some(3.0);
    let solution = run(&small_cone(), &freestream(2.0), &settings);
    assert!(solution.history.reports.iter().all(|r| !r.second_order));
}

/// The limiter is frozen by iteration count when asked: `n` iterations after
/// second order comes on, whatever the residual did, and not before.
/// Reference: the definition of `freeze_limiter_after_iterations`.
#[test]
fn limiter_freezes_after_the_requested_second_order_iterations() {
    let mut settings = EulerSettings {
        first_order_iterations: 10,
        first_order_drop_orders: 99.0,
        freeze_limiter_drop_orders: None,
        freeze_limiter_after_iterations: Some(7),
        ..EulerSettings::default()
    };
    settings.convergence.max_iterations = 30;
    let result = euler::solve(&small_cone(), &freestream(2.0), &settings, &mut |_| {});
    let history = match result {
        Ok(solution) => solution.history,
        Err(EulerError::NotConverged { solution, .. }) => solution.history,
        Err(other) => panic!("unexpected error {other}"),
    };
    let event = |text: &str| {
        history
            .events
            .iter()
            .find(|e| e.contains(text))
            .cloned()
            .unwrap_or_default()
    };
    assert!(
        event("second order on").starts_with("iteration 11:"),
        "{:?}",
        history.events
    );
    assert_eq!(
        event("limiter frozen"),
        "iteration 18: limiter frozen (iteration count)",
        "{:?}",
        history.events
    );
}
