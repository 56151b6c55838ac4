//! The committed HORUS-2B geometry-sensitivity study (issue #18) through the
//! command a user runs, `aero-host geometry-sensitivity`.
//!
//! References:
//! - the committed study (`tables/horus-2b-geometry-sensitivity/`): its case
//!   cache reproduces its report and geometry-sigma table exactly (same
//!   JSON, same table bytes), and one of its variant cases recomputed by
//!   today's chain gives the stored coefficients to 1e-12 (ordered
//!   reductions: bit-identical on the same gmsh and thread count);
//! - physics, not a number: more tip-fin area (a longer tip chord) adds side
//!   area far behind the moment point (fins at x = 23 to 25 m, moment point
//!   14 m), so it must make C_S_beta more negative and C_n_beta more
//!   positive (more weathercock stability) at both Mach numbers; so must a
//!   taller fin at Mach 1.2. At Mach 2 the taller fin's change is a measured
//!   gap, printed and documented rather than asserted.
//!
//! Needs gmsh for the recomputed case (CI installs it).

use aero_host::chain::ChainRunner;
use aero_host::plan::{CasePurpose, Plan};
use aero_host::sweep::{cache_key, CaseResult, CaseRunner};
use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::Command;

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// Runs `aero-host` from the repository root; fails the test with its stderr.
fn run_aero_host(command: &mut Command) {
    let output = command.current_dir(repo()).output().unwrap();
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
}

fn read_json(path: PathBuf) -> Value {
    serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap()
}

fn study_dir() -> PathBuf {
    repo().join("tables/horus-2b-geometry-sensitivity")
}

fn variant_change(
    result: &Value,
    key: &str,
    mach_index: usize,
    record: &str,
    coefficient: &str,
) -> f64 {
    let value = |v: &Value| {
        v["per_mach"][mach_index]["derivatives"][record][coefficient]
            .as_f64()
            .unwrap_or_else(|| panic!("{key}: no {record}.{coefficient}"))
    };
    let variant = result["variants"]
        .as_array()
        .unwrap()
        .iter()
        .find(|v| v["parameter"]["key"] == key)
        .unwrap_or_else(|| panic!("no variant {key}"));
    value(variant) - value(&result["baseline"])
}

/// Equal JSON, numbers to 1e-12 relative: the committed run summed and
/// differenced results fresh from the solver, the reproduction reads them
/// back from their JSON entries (serde_json's float parsing may differ in
/// the last bit).
fn assert_close(a: &Value, b: &Value, path: &str) {
    match (a, b) {
        (Value::Number(x), Value::Number(y)) => {
            let (x, y) = (x.as_f64().unwrap(), y.as_f64().unwrap());
            assert!(
                (x - y).abs() <= 1e-12 * x.abs().max(y.abs()),
                "{path}: {x} against {y}"
            );
        }
        (Value::Array(x), Value::Array(y)) => {
            assert_eq!(x.len(), y.len(), "{path}: lengths");
            for (i, (x, y)) in x.iter().zip(y).enumerate() {
                assert_close(x, y, &format!("{path}[{i}]"));
            }
        }
        (Value::Object(x), Value::Object(y)) => {
            assert_eq!(
                x.keys().collect::<Vec<_>>(),
                y.keys().collect::<Vec<_>>(),
                "{path}: keys"
            );
            for (key, x) in x {
                assert_close(x, &y[key], &format!("{path}.{key}"));
            }
        }
        _ => assert_eq!(a, b, "{path}"),
    }
}

#[test]
fn the_committed_study_is_reproduced_from_its_cases_by_the_command() {
    let out = std::env::temp_dir().join(format!("stab-geometry-study-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&out);
    let sigma = out.join("sigma.stab");
    run_aero_host(
        Command::new(env!("CARGO_BIN_EXE_aero-host"))
            .args(["geometry-sensitivity", "--quiet", "--cached-only", "--out"])
            .arg(&out)
            .arg("--seed-cache")
            .arg(study_dir().join("cache"))
            .args(["--seed-cache", "tables/horus-2b-thesis-cases"])
            .args(["--table", "tables/horus-2b-thesis.stab", "--write-sigma"])
            .arg(&sigma),
    );
    let fresh = read_json(out.join("geometry-sensitivity.json"));
    let committed = read_json(study_dir().join("geometry-sensitivity.json"));
    assert_close(&fresh, &committed, "geometry-sensitivity.json");
    assert_eq!(
        std::fs::read(&sigma).unwrap(),
        std::fs::read(repo().join("tables/horus-2b-thesis-geometry-sigma.stab")).unwrap(),
        "the geometry-sigma table differs from the committed one"
    );
    let _ = std::fs::remove_dir_all(&out);

    for (m, mach) in [(0, 1.2), (1, 2.0)] {
        let side = variant_change(&committed, "fins.tip_chord", m, "beta", "side");
        let yaw = variant_change(&committed, "fins.tip_chord", m, "beta", "yaw");
        println!("Mach {mach}: a longer fin tip chord changes C_S_beta by {side:+.4} and C_n_beta by {yaw:+.4} /rad");
        assert!(
            side < 0.0,
            "Mach {mach}: more fin area made C_S_beta less negative ({side})"
        );
        assert!(
            yaw > 0.0,
            "Mach {mach}: more fin area made C_n_beta less positive ({yaw})"
        );
        let side = variant_change(&committed, "fins.top_z", m, "beta", "side");
        let yaw = variant_change(&committed, "fins.top_z", m, "beta", "yaw");
        println!(
            "Mach {mach}: taller fins change C_S_beta by {side:+.4} and C_n_beta by {yaw:+.4} /rad"
        );
        // Measured gap (not asserted): at Mach 2 the taller fin changes
        // C_S_beta by +0.0001 /rad, where fin area alone predicts about
        // -0.01; see docs/geometry.md, "Geometry sensitivity".
        if mach < 1.5 {
            assert!(
                side < 0.0,
                "Mach {mach}: taller fins made C_S_beta less negative ({side})"
            );
            assert!(
                yaw > 0.0,
                "Mach {mach}: taller fins made C_n_beta less positive ({yaw})"
            );
        }
    }
}

#[test]
fn a_committed_variant_case_is_what_todays_chain_computes() {
    let mut plan = Plan::builtin_horus().unwrap();
    plan.vehicle.geometry = study_dir()
        .join("variants/fins.top_z.toml")
        .display()
        .to_string();
    let runner = ChainRunner::from_plan(&plan).unwrap();
    let case = plan
        .cases()
        .into_iter()
        .find(|c| c.purpose == CasePurpose::Sideslip && c.mach == 2.0 && c.alpha_deg == 10.0)
        .unwrap();
    let key = cache_key(&runner, &case);
    let path = study_dir().join(format!("cache/cases/{key}.json"));
    let entry: Value =
        serde_json::from_str(&std::fs::read_to_string(&path).unwrap_or_else(|e| {
            panic!("no committed entry {} for today's key: {e}", path.display())
        }))
        .unwrap();
    let stored: CaseResult = serde_json::from_value(entry["result"].clone()).unwrap();
    let work = std::env::temp_dir().join(format!("stab-geometry-case-{}", std::process::id()));
    std::fs::create_dir_all(&work).unwrap();
    let fresh = runner.run(&case, &work, &|_, _| {}).unwrap();
    let _ = std::fs::remove_dir_all(&work);
    assert_eq!(fresh.stats.iterations, stored.stats.iterations);
    for (a, b) in fresh.altitudes.iter().zip(&stored.altitudes) {
        for (x, y) in a.total.to_array().iter().zip(b.total.to_array()) {
            assert!((x - y).abs() < 1e-12, "{x} against {y}");
        }
    }
}

/// The committed correlated Monte Carlo (`montecarlo --geometry-study`) is
/// what the command computes from the committed study and table: the same
/// seed gives the same samples on any thread count, so the summary JSON
/// must be identical. Physics check: one geometry sigma cannot change the
/// verdict of the fast longitudinal mode, the Mach 1.2 short period stays
/// stable in every sample.
#[test]
fn the_committed_correlated_monte_carlo_is_reproduced_by_the_command() {
    let out = std::env::temp_dir().join(format!("stab-geometry-mc-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&out);
    run_aero_host(
        Command::new(env!("CARGO_BIN_EXE_aero-host"))
            .args([
                "montecarlo",
                "--table",
                "tables/horus-2b-thesis.stab",
                "--geometry-study",
                "tables/horus-2b-geometry-sensitivity/geometry-sensitivity.json",
                "--samples",
                "1000",
                "--seed",
                "1",
                "--out",
            ])
            .arg(&out),
    );
    let fresh = read_json(out.join("montecarlo.json"));
    let committed =
        read_json(repo().join("tables/horus-2b-thesis-geometry-modes-montecarlo/montecarlo.json"));
    assert_eq!(fresh, committed);
    let _ = std::fs::remove_dir_all(&out);
    let m12 = committed
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["condition"] == "M1.20")
        .unwrap();
    let spo = m12["modes"]
        .as_array()
        .unwrap()
        .iter()
        .find(|m| m["label"] == "SPO")
        .unwrap();
    assert_eq!(spo["unstable_share"].as_f64().unwrap(), 0.0, "{spo}");
}
