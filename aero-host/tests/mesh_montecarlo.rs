//! The committed mesh-uncertainty Monte Carlo
//! (`tables/horus-2b-thesis-mesh-montecarlo/`, every derivative uniform
//! between the medium and the coarse table) through the command a user
//! runs, and the `--fidelity` option of `montecarlo`.
//!
//! References: the committed files themselves (the command of its
//! `provenance.md` must reproduce `montecarlo.json` exactly; the run is
//! seeded and independent of the thread count), and the damped analysis
//! of the medium sweep's report (`stability.json`, made by `analyze`'s
//! trajectory code from the same table): the damped Monte Carlo's nominal
//! modes are that analysis's modes (relative 1e-9: two code paths, one
//! model), and the default's are the thesis model's, whose short-period
//! half time at Mach 2.5 the report's `damping-effect.md` lists as 11.28 s.

mod validation_common;

use serde_json::Value;
use std::path::PathBuf;
use validation_common::{aero_host, repo};

fn read_json(path: PathBuf) -> Value {
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    serde_json::from_str(&text).unwrap()
}

/// `aero-host montecarlo` of the medium table against the coarse one with
/// `extra` options; returns its montecarlo.json.
fn mesh_monte_carlo(name: &str, extra: &[&str]) -> Value {
    let out = std::env::temp_dir().join(format!("stab-mesh-mc-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&out);
    let out_text = out.display().to_string();
    let mut args = vec![
        "montecarlo",
        "--table",
        "tables/horus-2b-thesis-medium.stab",
        "--reference",
        "tables/horus-2b-thesis.stab",
    ];
    args.extend_from_slice(extra);
    args.extend_from_slice(&["--out", &out_text]);
    let output = aero_host(&args);
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let json = read_json(out.join("montecarlo.json"));
    let _ = std::fs::remove_dir_all(&out);
    json
}

/// The nominal mode labelled `label` (the first such) of the condition at
/// `mach` in a montecarlo.json.
fn nominal_mode<'a>(results: &'a Value, mach: f64, label: &str) -> &'a Value {
    let condition = format!("M{mach:.2}");
    let point = results
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["condition"] == condition.as_str())
        .unwrap_or_else(|| panic!("{condition} missing"));
    point["nominal"]
        .as_array()
        .unwrap()
        .iter()
        .find(|m| m["label"] == label)
        .unwrap_or_else(|| panic!("{condition}: no {label}"))
}

#[test]
fn the_committed_mesh_monte_carlo_is_reproduced_by_its_command() {
    let fresh = mesh_monte_carlo("committed", &[]);
    let committed =
        read_json(repo().join("tables/horus-2b-thesis-mesh-montecarlo/montecarlo.json"));
    assert_eq!(fresh, committed);
    let spo = nominal_mode(&committed, 2.5, "SPO");
    let half_time = spo["half_time_s"].as_f64().unwrap();
    assert_eq!(format!("{half_time:.2}"), "11.28", "{spo}");
}

#[test]
fn the_damped_monte_carlo_starts_from_the_damped_analysis() {
    let damped = mesh_monte_carlo("damped", &["--fidelity", "damped", "--samples", "20"]);
    let thesis = mesh_monte_carlo("thesis", &["--samples", "20"]);
    let analysis = read_json(repo().join("tables/horus-2b-thesis-medium-report/stability.json"));
    assert_eq!(analysis["model_fidelity"], "damped");
    let mut compared = 0;
    for point in analysis["points"].as_array().unwrap() {
        let mach = point["mach"].as_f64().unwrap();
        let Some(expected) = point["modes"]
            .as_array()
            .unwrap()
            .iter()
            .find(|m| m["label"] == "SPO")
        else {
            continue;
        };
        let expected_re = expected["re"].as_f64().unwrap();
        let damped_re = nominal_mode(&damped, mach, "SPO")["re"].as_f64().unwrap();
        let thesis_re = nominal_mode(&thesis, mach, "SPO")["re"].as_f64().unwrap();
        assert!(
            (damped_re / expected_re - 1.0).abs() < 1e-9,
            "M {mach}: damped Monte Carlo SPO {damped_re} against the analysis's {expected_re}"
        );
        // The table's pitch damping (C_m_q < 0) only adds damping.
        assert!(
            damped_re < thesis_re,
            "M {mach}: SPO {damped_re} damped, {thesis_re} without the rate derivatives"
        );
        compared += 1;
    }
    assert!(compared >= 10, "{compared} trajectory points compared");
}
