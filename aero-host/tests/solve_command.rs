//! `aero-host solve --case`: one HORUS-2B coarse case through mesh, Euler and
//! boundary layer; outputs exist and the forces document is consistent
//! (total = pressure + friction; friction drag positive and a few percent of
//! the total, as the thesis's HORUS results and the sweep show).
//! Needs gmsh; fails unless STAB_ALLOW_MISSING_GMSH=1.

mod euler_common;

use aero_host::case::{solve_case_file, SolveOptions};
use std::path::PathBuf;

const INVISCID: SolveOptions = SolveOptions {
    inviscid_only: true,
    retry: false,
};

fn case_file(dir: &std::path::Path, extra: &str) -> PathBuf {
    let text = format!(
        r#"
[geometry]
geometry = "builtin:horus-2b"
level = "coarse"
[freestream]
mach = 2.0
alpha_deg = 10.0
altitude = 20000.0
[solver.convergence]
residual_drop_orders = 3.0
coefficient_tolerance = 1e-4
max_iterations = 1000
{extra}
[output]
directory = "out"
"#
    );
    let path = dir.join("case.toml");
    std::fs::write(&path, text).unwrap();
    path
}

#[test]
fn horus_case_writes_consistent_forces() {
    if euler_common::gmsh_missing() {
        return;
    }
    let dir = std::env::temp_dir().join(format!("stab-solve-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let summary =
        solve_case_file(&case_file(&dir, ""), SolveOptions::default(), &mut |_| {}).unwrap();
    for f in [
        "forces.json",
        "surface.csv",
        "surface.vtu",
        "volume.vtu",
        "boundary_layer.csv",
        "history.csv",
        "history.png",
    ] {
        assert!(
            summary
                .directory
                .join(f)
                .metadata()
                .map(|m| m.len() > 0)
                .unwrap_or(false),
            "{f} missing"
        );
    }
    let f = &summary.forces;
    for c in ["c_d", "c_l", "c_m"] {
        let sum = f["pressure"]["total"][c].as_f64().unwrap()
            + f["friction"]["total"][c].as_f64().unwrap();
        assert!((f["total"][c].as_f64().unwrap() - sum).abs() < 1e-12, "{c}");
        let share = f["friction_share"][c].as_f64().unwrap();
        let expected =
            f["friction"]["total"][c].as_f64().unwrap() / f["total"][c].as_f64().unwrap();
        assert!(
            (share - expected).abs() < 1e-12,
            "{c} share {share} vs {expected}"
        );
    }
    for stage in ["mesh", "euler", "boundary_layer"] {
        let seconds = f["wall_seconds"][stage].as_f64().unwrap();
        assert!(seconds > 0.0 && seconds.is_finite(), "{stage}: {seconds}");
    }
    let friction_drag = f["friction"]["total"]["c_d"].as_f64().unwrap();
    let total_drag = f["total"]["c_d"].as_f64().unwrap();
    assert!(
        friction_drag > 0.0 && friction_drag < 0.2 * total_drag,
        "friction {friction_drag} of {total_drag}"
    );

    let inviscid = solve_case_file(&case_file(&dir, ""), INVISCID, &mut |_| {}).unwrap();
    assert!(inviscid.forces.get("friction").is_none());
    let bad = case_file(&dir, "[boundary_layer]\nwall_temprature = 1\n");
    let err = solve_case_file(&bad, SolveOptions::default(), &mut |_| {}).unwrap_err();
    assert!(
        err.contains("wall_temprature") || err.contains("boundary_layer"),
        "{err}"
    );

    // An unconverged run fails, and still writes every output, with the
    // convergence verdict in forces.json.
    let path = case_file(&dir, "");
    let text = std::fs::read_to_string(&path).unwrap();
    std::fs::write(
        &path,
        text.replace("max_iterations = 1000", "max_iterations = 5"),
    )
    .unwrap();
    let err = solve_case_file(&path, INVISCID, &mut |_| {}).unwrap_err();
    assert!(err.contains("not converged after 5 iterations"), "{err}");
    assert!(err.contains("history.csv"), "{err}");
    let history = std::fs::read_to_string(dir.join("out").join("history.csv")).unwrap();
    assert_eq!(history.lines().count(), 6, "header and 5 iterations");
    assert!(dir.join("out").join("volume.vtu").metadata().unwrap().len() > 0);
    let forces: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(dir.join("out").join("forces.json")).unwrap(),
    )
    .unwrap();
    assert_eq!(forces["convergence"]["converged"], false);
    assert_eq!(forces["convergence"]["iterations"], 5);
    assert!(
        dir.join("out")
            .join("surface.csv")
            .metadata()
            .unwrap()
            .len()
            > 0
    );
    let _ = std::fs::remove_dir_all(&dir);
}
