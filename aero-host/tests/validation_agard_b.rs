//! The AGARD-B calibration model against NACA TN 3300 through the user
//! route: `aero-host solve --case` on the committed example cases
//! (`examples/cases/agard-b-m*-a+-2.toml`: the built-in `body = "agard_b"`
//! half model of `examples/geometry/agard-b.toml`, Euler plus the default
//! boundary-layer friction, Reynolds number 3e6 on the mean aerodynamic
//! chord).
//!
//! C_L_alpha (per deg on the wing's full triangle 4 sqrt(3) D^2, TN 3300's
//! quantity) is the odd part of the +-2 deg pair (C_L(+2) - C_L(-2)) / 4 deg:
//! the tetrahedral mesh is not mirror symmetric about z = 0, so it alone
//! gives a C_L at alpha 0 (measured -0.0014 to 0.0005 coarse), which a
//! one-sided slope would count. x_cp (body diameters from the nose) follows
//! from the odd parts of C_N and of C_m about the case's moment point (50 %
//! of the mean aerodynamic chord, 5.943 D): x_cp = 5.943 - (C_m / C_N) 2.309.
//!
//! Reference: `tests/data/validation/agard_b_naca_tn3300_lift_slope_cp.csv`
//! (Bromm 1954, Figs. 4-5, read by eye by a secondary source), read at run
//! time, with the file's reading-error estimate (+-0.001 /deg, +-0.1 D; no
//! measured scatter is published with it). Acceptance, as for the Basic
//! Finner (`validation_basic_finner.rs`): the measured value +- that
//! uncertainty, widened by issue #18's 5 % (C_L_alpha) and 0.05 D (x_cp).
//!
//! Measured on this commit (half model; docs/validation.md, "AGARD-B", has
//! the table, the medium mesh and the wall times):
//!
//! | Mach | mesh | C_L_alpha (/deg) | x_cp (D) | TN 3300 C_L_alpha | TN 3300 x_cp |
//! |---|---|---|---|---|---|
//! | 1.62 | coarse | 0.0399 | 5.606 | 0.044 +- 0.001 | 5.7 +- 0.1 |
//! | 1.62 | medium | 0.0415 | 5.683 | | |
//! | 1.62 | fine | 0.0418 | 5.697 | | |
//! | 1.94 | coarse | 0.0353 | 5.572 | 0.038 +- 0.001 | 5.6 +- 0.1 |
//! | 1.94 | medium | 0.0380 | 5.662 | | |
//! | 2.41 | coarse | 0.0305 | 5.464 | 0.032 +- 0.001 | 5.4 +- 0.1 |
//! | 2.41 | medium | 0.0325 | 5.527 | | |
//!
//! Everything is inside its band except C_L_alpha at Mach 1.62 on the
//! coarse mesh (-9.3 %, 0.0009 /deg short of the band's lower edge; -5.7 %
//! and inside on the medium mesh; -4.9 % on the fine mesh, which no test
//! here runs: 1.1 million tetrahedra, 5 to 6 min per solve). At Mach 1.94
//! coarse, C_L_alpha is inside by 0.0002 /deg only.
//!
//! The CI test runs Mach 2.41 coarse (the fastest pair: 32 000 tetrahedra,
//! about 8 s for both solves on one core). `cargo test --release -p
//! aero-host --test validation_agard_b -- --ignored` runs Mach 1.62 and
//! 1.94 coarse (about 30 s) and all three on the medium mesh (200 000 to
//! 310 000 tetrahedra, about 8 min on shared cores).

mod euler_common;
mod validation_common;

use serde_json::Value;
use std::collections::HashMap;
use std::process::Command;
use validation_common::{band_failures, csv_rows, repo};

/// Incidence of the pair, deg (the example case files').
const ALPHA_DEG: f64 = 2.0;
/// Moment reference of the case files (50 % MAC), diameters from the nose.
const MOMENT_REFERENCE_D: f64 = 5.943;
/// Mean aerodynamic chord, diameters (the case files' c_ref over D).
const MAC_D: f64 = 2.309_401_076_758_503;
/// Issue #18's tolerances where no scatter is published.
const CL_ALPHA_TOLERANCE: f64 = 0.05;
const X_CP_TOLERANCE_D: f64 = 0.05;

fn number(row: &HashMap<String, String>, key: &str) -> f64 {
    row[key].trim().parse().unwrap()
}

/// TN 3300 at `mach`: (C_L_alpha, its uncertainty) per deg and
/// (x_cp, its uncertainty) in D.
fn tn3300(mach: f64) -> ((f64, f64), (f64, f64)) {
    let row = csv_rows("agard_b_naca_tn3300_lift_slope_cp.csv")
        .into_iter()
        .find(|r| (number(r, "mach") - mach).abs() < 1e-9)
        .unwrap_or_else(|| panic!("no TN 3300 row at Mach {mach}"));
    (
        (
            number(&row, "c_l_alpha_per_deg"),
            number(&row, "c_l_alpha_uncertainty_per_deg"),
        ),
        (
            number(&row, "x_cp_over_d"),
            number(&row, "x_cp_uncertainty_d"),
        ),
    )
}

/// Whole-model C_L, C_N (up) and C_m of one example case, solved through
/// the binary with its output sent to a scratch directory.
fn solve_example(mach: &str, alpha: &str, level: &str) -> [f64; 3] {
    let name = format!("agard-b-m{mach}-a{alpha}.toml");
    let case_path = repo().join("examples/cases").join(&name);
    let text = std::fs::read_to_string(&case_path).unwrap();
    let dir = std::env::temp_dir().join(format!(
        "stab-agard-b-{mach}-{alpha}-{level}-{}",
        std::process::id()
    ));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let geometry = repo().join("examples/geometry/agard-b.toml");
    let mut rewritten = String::new();
    for line in text.lines() {
        let line = if line.starts_with("geometry = ") {
            format!("geometry = {:?}", geometry.display().to_string())
        } else if line.starts_with("level = ") {
            format!("level = {level:?}")
        } else if line.starts_with("directory = ") {
            "directory = \"out\"".to_owned()
        } else {
            line.to_owned()
        };
        rewritten.push_str(&line);
        rewritten.push('\n');
    }
    let path = dir.join(&name);
    std::fs::write(&path, rewritten).unwrap();
    let output = Command::new(env!("CARGO_BIN_EXE_aero-host"))
        .args(["solve", "--quiet", "--case"])
        .arg(&path)
        .output()
        .expect("aero-host starts");
    assert!(
        output.status.success(),
        "{name}: {}",
        String::from_utf8_lossy(&output.stderr)
    );
    let forces: Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("out/forces.json")).unwrap())
            .unwrap();
    assert_eq!(forces["convergence"]["converged"], Value::Bool(true));
    let total = &forces["total"];
    let _ = std::fs::remove_dir_all(&dir);
    let get = |key: &str| total[key].as_f64().unwrap();
    // Body z points down; the normal force of positive alpha is up.
    [get("c_l"), -get("c_z"), get("c_m")]
}

/// What one Mach number and mesh level gave against TN 3300.
struct Comparison {
    slope_in_band: bool,
    x_cp_in_band: bool,
    text: String,
}

/// Computed C_L_alpha and x_cp at `mach` on `level` against TN 3300.
fn compare(mach: &str, level: &str) -> Comparison {
    let up = solve_example(mach, "2", level);
    let down = solve_example(mach, "-2", level);
    let odd = |k: usize| 0.5 * (up[k] - down[k]);
    let slope = odd(0) / ALPHA_DEG;
    let x_cp = MOMENT_REFERENCE_D - odd(2) / odd(1) * MAC_D;
    let ((s_ref, s_unc), (x_ref, x_unc)) = tn3300(mach.parse().unwrap());
    let s_half = s_unc + CL_ALPHA_TOLERANCE * s_ref;
    let x_half = x_unc + X_CP_TOLERANCE_D;
    let text = format!(
        "Mach {mach} {level}: C_L_alpha {slope:.4} per deg against TN 3300 {s_ref} +- {s_unc} \
         ({:+.1} %, band {:.4} to {:.4}), x_cp {x_cp:.3} D against {x_ref} +- {x_unc} \
         ({:+.3} D, band {:.3} to {:.3}); C_L(0) {:.4}",
        100.0 * (slope / s_ref - 1.0),
        s_ref - s_half,
        s_ref + s_half,
        x_cp - x_ref,
        x_ref - x_half,
        x_ref + x_half,
        0.5 * (up[0] + down[0]),
    );
    println!("{text}");
    Comparison {
        slope_in_band: (slope - s_ref).abs() <= s_half,
        x_cp_in_band: (x_cp - x_ref).abs() <= x_half,
        text,
    }
}

/// Asserts the quantities `meets` says the method meets at `mach` and
/// `level` ([C_L_alpha, x_cp]); a known gap (false) is printed, not asserted.
fn check(mach: &str, level: &str, meets: [bool; 2]) -> Vec<String> {
    let c = compare(mach, level);
    band_failures(
        &c.text,
        &[
            ("C_L_alpha", c.slope_in_band, meets[0]),
            ("x_cp", c.x_cp_in_band, meets[1]),
        ],
    )
}

/// Mach 2.41, coarse: C_L_alpha and x_cp asserted against TN 3300.
#[test]
fn agard_b_at_mach_2_41_matches_tn3300_lift_slope_and_centre_of_pressure() {
    if euler_common::gmsh_missing() {
        return;
    }
    let failures = check("2.41", "coarse", [true, true]);
    assert!(failures.is_empty(), "{failures:#?}");
}

/// Mach 1.62 and 1.94, coarse: both asserted at 1.94 and x_cp at 1.62; the
/// coarse mesh's C_L_alpha at 1.62 (0.0399 /deg, 9.3 % below TN 3300's
/// 0.044, 0.0009 /deg short of the band's lower edge) is a known gap,
/// printed. Not in CI (four more solves, about 30 s).
#[test]
#[ignore = "four more solves; run with --ignored"]
fn agard_b_at_mach_1_62_and_1_94_coarse() {
    if euler_common::gmsh_missing() {
        return;
    }
    let mut failures = check("1.62", "coarse", [false, true]);
    failures.extend(check("1.94", "coarse", [true, true]));
    assert!(failures.is_empty(), "{failures:#?}");
}

/// All three Mach numbers on the medium mesh (six solves, 35 to 70 s each
/// on a shared core): everything asserted.
#[test]
#[ignore = "medium mesh, six solves (about 8 min); run with --ignored"]
fn agard_b_on_the_medium_mesh() {
    if euler_common::gmsh_missing() {
        return;
    }
    let mut failures = check("1.62", "medium", [true, true]);
    failures.extend(check("1.94", "medium", [true, true]));
    failures.extend(check("2.41", "medium", [true, true]));
    assert!(failures.is_empty(), "{failures:#?}");
}
