//! The thin rectangular wing of supersonic linear theory through the binary
//! (issue #22): the built-in `flat_plate` body (chord 1 m, span 2 m, aspect
//! ratio A = 2, 1 % thick, 5 % bevels, `span_spacing = "tip_cosine"`,
//! `tip_edge_size = 0.005` (volume cells of 5 mm round the tip edges), full
//! model, coarse gmsh mesh, 18.2 k nodes) at Mach 2, pressure loads only.
//!
//! Reference: Evvard's tip-region rule (NACA TN 1382) for a rectangular wing
//! with beta A >= 1, integrated in closed form:
//! - constant incidence, `aero-host solve`:
//!   C_L_alpha = (4/beta) (1 - 1/(2 beta A));
//! - rolling about the root chord (antisymmetric incidence alpha = p y / V),
//!   `aero-host rates --axes roll`, per p b/2V on S = b c and b:
//!   C_l_p = -(1/beta) [2/3 - 1/(beta A) + 1/(3 (beta A)^2) + 1/(12 (beta A)^3)]
//!   (checked independently by a finite-difference solution of the linear
//!   problem, docs/damping.md).
//!
//! Target of the issue: 10 %, for both. Measured on this mesh: C_L_alpha
//! 2.0336 against 1.9761 (+2.9 %), C_l_p -0.2535 against -0.2354 (+7.7 %).
//! Without `tip_edge_size` (the volume cells at the tip following the 1/16 c
//! chordwise wall spacing) the same plate gave +7.8 % and +23.8 %: the tip
//! relief was under-resolved (docs/damping.md).
//! Needs gmsh; skipped only with STAB_ALLOW_MISSING_GMSH=1.

mod euler_common;
use euler_common::gmsh_missing;
use std::path::{Path, PathBuf};
use std::process::Command;

const MACH: f64 = 2.0;
const ASPECT_RATIO: f64 = 2.0;
/// The issue's target for both derivatives.
const TOLERANCE: f64 = 0.10;

fn beta() -> f64 {
    (MACH * MACH - 1.0f64).sqrt()
}

/// Writes the wing and a case at `alpha_deg` into a fresh directory.
fn write_case(name: &str, alpha_deg: f64) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("stab-roll-lt-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(
        dir.join("wing.toml"),
        "body = \"flat_plate\"\nchord = 1.0\nspan = 2.0\nthickness = 0.01\n\
         span_spacing = \"tip_cosine\"\ntip_edge_size = 0.005\n",
    )
    .unwrap();
    let case = dir.join("case.toml");
    let text = format!(
        r#"
[geometry]
geometry = "wing.toml"
level = "coarse"
full = true
[freestream]
mach = {MACH}
alpha_deg = {alpha_deg}
pressure = 10000.0
temperature = 250.0
[reference]
s_ref = 2.0
b_ref = 2.0
c_ref = 1.0
moment_point = [0.5, 0.0, 0.0]
[solver.convergence]
residual_drop_orders = 5.0
max_iterations = 2000
[output]
directory = "{}"
"#,
        out_dir(&dir).display()
    );
    std::fs::write(&case, text).unwrap();
    case
}

fn out_dir(dir: &Path) -> PathBuf {
    dir.join("out")
}

fn aero_host(args: &[&str], case: &Path) -> std::process::Output {
    let out = Command::new(env!("CARGO_BIN_EXE_aero-host"))
        .args(args)
        .arg("--case")
        .arg(case)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

#[test]
fn lift_slope_of_the_rectangular_wing_meets_the_tip_rule() {
    if gmsh_missing() {
        return;
    }
    // One degree: the lift of the symmetric section is odd in alpha, so the
    // slope from a single incidence carries no thickness term; the
    // second-order (Busemann) terms cancel between the two sides.
    let alpha_deg = 1.0;
    let case = write_case("lift", alpha_deg);
    aero_host(&["solve"], &case);
    let dir = case.parent().unwrap();
    let forces: serde_json::Value =
        serde_json::from_slice(&std::fs::read(out_dir(dir).join("forces.json")).unwrap()).unwrap();
    let c_l = forces["pressure"]["total"]["c_l"].as_f64().unwrap();
    let slope = c_l / f64::to_radians(alpha_deg);
    let b = beta();
    let reference = 4.0 / b * (1.0 - 1.0 / (2.0 * b * ASPECT_RATIO));
    println!(
        "C_L_alpha {slope:.4} against the tip rule {reference:.4} ({:+.1} %)",
        100.0 * (slope / reference - 1.0)
    );
    assert!(
        (slope - reference).abs() < TOLERANCE * reference,
        "C_L_alpha {slope} against {reference}"
    );
}

#[test]
fn roll_damping_of_the_rectangular_wing_meets_linear_theory() {
    if gmsh_missing() {
        return;
    }
    let case = write_case("roll", 0.0);
    let out = aero_host(
        &["rates", "--axes", "roll", "--step", "0.005", "--json"],
        &case,
    );
    let doc: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let c_l_p = doc["rate_derivatives"]["C_l_p"].as_f64().unwrap();
    let m = beta() * ASPECT_RATIO;
    let reference =
        -(2.0 / 3.0 - 1.0 / m + 1.0 / (3.0 * m * m) + 1.0 / (12.0 * m * m * m)) / beta();
    println!(
        "C_l_p {c_l_p:.4} against the tip rule {reference:.4} ({:+.1} %)",
        100.0 * (c_l_p / reference - 1.0)
    );
    assert!(
        (c_l_p - reference).abs() < TOLERANCE * reference.abs(),
        "C_l_p {c_l_p} against {reference}"
    );
}
