//! The Army-Navy Basic Finner against measured data through the user route:
//! `aero-host solve --case` on the committed example cases
//! (`examples/cases/basic-finner-m*-a+-2.toml`: the built-in
//! `body = "basic_finner"` half model of `examples/geometry/basic-finner.toml`,
//! coarse, Euler plus the default boundary-layer friction, range air).
//!
//! C_N_alpha (per rad on pi d^2/4) is the odd part of the +-2 deg pair
//! (C_N(+2) - C_N(-2)) / (2 x 2 deg): the tetrahedral mesh is not mirror
//! symmetric about z = 0, so it alone gives a C_N at alpha 0 (measured
//! 0.0125 at Mach 1.58, 0.002 at Mach 2, 0.004 at Mach 2.42, coarse), which
//! a one-sided slope would count. x_cp (calibres from the nose) follows from
//! the odd parts of C_N and of C_m about 5.5 d: x_cp = 5.5 - C_m / C_N.
//!
//! References (`tests/data/validation/`, read at run time, see its README):
//! - BRL 934 (MacAllister 1955) free-flight rounds within 0.065 of the case's
//!   Mach number whose C_N_alpha probable error is at most 5 %: each with its
//!   printed probable error; x_cp of a round is the file's computed value
//!   with the error propagated from the C_N_alpha and C_M_alpha errors
//!   through the lever x_cp - x_cg.
//! - NAVORD 4516 (Shantz and Groves 1960) tunnel values read by eye, with the
//!   file's reading-error estimate (+-5 %, +-0.2 d).
//!
//! Acceptance (issue #18 as the brief words it: the measured scatter
//! combined with the tolerance): the computed value must lie in the
//! envelope of the reference rows' value +- uncertainty, widened by the
//! issue's 5 % of the envelope's mean on C_N_alpha and 0.05 d on x_cp.
//!
//! Measured on this commit (coarse: 31 000 to 52 000 tetrahedra per half
//! model, 12 to 20 s per solve; medium: 199 000 to 318 000, 3 to 6 min per
//! solve; 2 cores shared with other jobs):
//!
//! | Mach | mesh | C_N_alpha | x_cp (d) | reference C_N_alpha | reference x_cp (d) |
//! |---|---|---|---|---|---|
//! | 1.58 | coarse | 12.79 | 7.76 | NAVORD 13.2 +- 0.7 | NAVORD 8.2 +- 0.2 |
//! | 1.58 | medium | 13.20 | 8.04 | | |
//! | 2.0  | coarse | 10.38 | 7.36 | BRL 10.3 +- 1.3 % (M 2.050), 11.2 +- 1.4 % (M 1.993) | BRL 7.73, 7.66 (+- 0.02) |
//! | 2.0  | medium | 10.53 | 7.59 | | |
//! | 2.42 | coarse | 9.00  | 7.01 | BRL 9.7 +- 1.3 %; NAVORD 9.7 +- 0.5 (M 2.48) | BRL 7.37; NAVORD 7.2 +- 0.2 |
//! | 2.42 | medium | 9.38  | 7.30 | | |
//!
//! C_N_alpha is inside its band everywhere. x_cp is outside its band on
//! the coarse mesh at Mach 1.58 (0.19 d short of the band's lower edge) and
//! 2.0 (0.24 d short), and inside at Mach 2.42. At 2.42 that is only because
//! NAVORD's by-eye reading widens the band: against BRL 934 round 3263
//! alone the coarse mesh is -7.2 % in C_N_alpha and -0.36 d in x_cp (medium
//! -3.3 % and -0.07 d). The gap closes with the mesh: on the medium mesh
//! x_cp moves aft by 0.23 to 0.29 d and is inside its band at 1.58 and 2.42,
//! and 0.009 d short of it at 2.0 (7.588 d against the edge 7.597 d). The
//! fine mesh (865 000 tetrahedra, +2 deg only, 19 min) gives 7.665 d
//! one-sided at Mach 2 (one-sided coarse 7.431, medium 7.595). So the
//! method falls short of the x_cp criterion on the coarse mesh.
//! docs/validation.md has the table and the component split.
//! The CI test runs Mach 2.0 coarse (the measured rounds with the smallest
//! probable errors); `cargo test --release -p aero-host --test
//! validation_basic_finner -- --ignored` runs Mach 1.58 and 2.42 coarse and
//! all three on the medium mesh.

mod euler_common;
mod validation_common;

use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use validation_common::{band_failures, csv_rows, repo};

/// Incidence of the pair, deg (the example case files').
const ALPHA_DEG: f64 = 2.0;
/// Moment reference of the case files, calibres from the nose.
const MOMENT_REFERENCE_CAL: f64 = 5.5;
/// Issue #18's tolerances where no scatter is published.
const CN_ALPHA_TOLERANCE: f64 = 0.05;
const X_CP_TOLERANCE_CAL: f64 = 0.05;
/// Largest Mach distance of a reference row from the case.
const MACH_WINDOW: f64 = 0.065;

fn number(row: &std::collections::HashMap<String, String>, key: &str) -> Option<f64> {
    row.get(key).and_then(|v| v.trim().parse().ok())
}

/// One measured value with its uncertainty, and where it comes from.
#[derive(Debug)]
struct Measured {
    source: String,
    c_n_alpha: (f64, f64),
    x_cp: Option<(f64, f64)>,
}

/// Reference rows near `mach` (see the module comment).
fn references(mach: f64) -> Vec<Measured> {
    let mut out = Vec::new();
    for row in csv_rows("basic_finner_brl934_range.csv") {
        let (Some(m), Some(cn), Some(pe)) = (
            number(&row, "mach"),
            number(&row, "c_n_alpha_per_rad"),
            number(&row, "c_n_alpha_pe_pct"),
        ) else {
            continue;
        };
        if (m - mach).abs() > MACH_WINDOW || pe > 5.0 {
            continue;
        }
        let x_cp = match (
            number(&row, "x_cp_cal_from_nose"),
            number(&row, "minus_c_m_alpha_per_rad"),
            number(&row, "c_m_alpha_pe_pct"),
        ) {
            (Some(x), Some(cm), Some(pe_m)) => {
                let lever = cm / cn;
                let rel = ((pe / 100.0).powi(2) + (pe_m / 100.0).powi(2)).sqrt();
                Some((x, lever * rel))
            }
            _ => None,
        };
        out.push(Measured {
            source: format!("BRL 934 round {} (M {m})", row["round"]),
            c_n_alpha: (cn, cn * pe / 100.0),
            x_cp,
        });
    }
    for row in csv_rows("basic_finner_navord4516_static.csv") {
        let m = number(&row, "mach").unwrap();
        if (m - mach).abs() > MACH_WINDOW {
            continue;
        }
        out.push(Measured {
            source: format!("NAVORD 4516 (M {m})"),
            c_n_alpha: (
                number(&row, "c_n_alpha_per_rad").unwrap(),
                number(&row, "c_n_alpha_uncertainty").unwrap(),
            ),
            x_cp: Some((
                number(&row, "x_cp_cal_from_nose").unwrap(),
                number(&row, "x_cp_uncertainty_cal").unwrap(),
            )),
        });
    }
    out
}

/// A copy of example case `name` in a scratch directory, on mesh `level`,
/// with its geometry path made absolute and its output sent next to it;
/// `edit` may change each line. Returns the directory and the case path.
fn scratch_example(
    name: &str,
    level: &str,
    edit: &dyn Fn(&str) -> Option<String>,
) -> (PathBuf, PathBuf) {
    let case_path = repo().join("examples/cases").join(name);
    let text = std::fs::read_to_string(&case_path).unwrap();
    let dir =
        std::env::temp_dir().join(format!("stab-finner-{name}-{level}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let geometry = repo().join("examples/geometry/basic-finner.toml");
    let mut rewritten = String::new();
    for line in text.lines() {
        let line = if let Some(edited) = edit(line) {
            edited
        } else if line.starts_with("geometry = ") {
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
    let path = dir.join(name);
    std::fs::write(&path, rewritten).unwrap();
    (dir, path)
}

/// The binary with `args` and then the case file `case`.
fn run(args: &[&str], case: &Path) -> Output {
    Command::new(env!("CARGO_BIN_EXE_aero-host"))
        .args(args)
        .arg(case)
        .output()
        .expect("aero-host starts")
}

/// As [`run`], failing the test with the binary's message unless it
/// succeeds.
fn run_successfully(args: &[&str], case: &Path) -> Output {
    let output = run(args, case);
    assert!(
        output.status.success(),
        "{}: {}",
        case.display(),
        String::from_utf8_lossy(&output.stderr)
    );
    output
}

/// Whole-body C_N (up) and C_m about 5.5 d of one example case, solved
/// through the binary with its output sent to a scratch directory.
fn solve_example(mach: &str, alpha: &str, level: &str) -> (f64, f64) {
    let name = format!("basic-finner-m{mach}-a{alpha}.toml");
    let (dir, path) = scratch_example(&name, level, &|_| None);
    run_successfully(&["solve", "--quiet", "--case"], &path);
    let forces: Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("out/forces.json")).unwrap())
            .unwrap();
    assert_eq!(forces["convergence"]["converged"], Value::Bool(true));
    let total = &forces["total"];
    let _ = std::fs::remove_dir_all(&dir);
    // Body z points down; the normal force of positive alpha is up.
    (
        -total["c_z"].as_f64().unwrap(),
        total["c_m"].as_f64().unwrap(),
    )
}

/// The band of the references' values +- uncertainties, widened by `widen`.
fn band(values: &[(f64, f64)], widen: f64) -> (f64, f64) {
    let lo = values
        .iter()
        .map(|(v, u)| v - u)
        .fold(f64::INFINITY, f64::min);
    let hi = values
        .iter()
        .map(|(v, u)| v + u)
        .fold(f64::NEG_INFINITY, f64::max);
    (lo - widen, hi + widen)
}

/// What one Mach number and mesh level gave against the references.
struct Comparison {
    slope_in_band: bool,
    x_cp_in_band: bool,
    text: String,
}

/// Computed C_N_alpha and x_cp at `mach` on `level` against the references.
fn compare(mach: &str, level: &str) -> Comparison {
    let (cn_up, cm_up) = solve_example(mach, "2", level);
    let (cn_down, cm_down) = solve_example(mach, "-2", level);
    let c_n = 0.5 * (cn_up - cn_down);
    let c_m = 0.5 * (cm_up - cm_down);
    let slope = c_n / ALPHA_DEG.to_radians();
    let x_cp = MOMENT_REFERENCE_CAL - c_m / c_n;
    let refs = references(mach.parse().unwrap());
    assert!(!refs.is_empty(), "no reference near Mach {mach}");
    let slopes: Vec<(f64, f64)> = refs.iter().map(|r| r.c_n_alpha).collect();
    let mean = slopes.iter().map(|s| s.0).sum::<f64>() / slopes.len() as f64;
    let (s_lo, s_hi) = band(&slopes, CN_ALPHA_TOLERANCE * mean);
    let centres: Vec<(f64, f64)> = refs.iter().filter_map(|r| r.x_cp).collect();
    let (x_lo, x_hi) = band(&centres, X_CP_TOLERANCE_CAL);
    let sources: Vec<&str> = refs.iter().map(|r| r.source.as_str()).collect();
    let text = format!(
        "Mach {mach} {level}: C_N_alpha {slope:.3} per rad (band {s_lo:.3} to {s_hi:.3}), \
         x_cp {x_cp:.3} d (band {x_lo:.3} to {x_hi:.3}); C_N(0) {:.4}; references {sources:?}",
        0.5 * (cn_up + cn_down)
    );
    println!("{text}");
    Comparison {
        slope_in_band: (s_lo..=s_hi).contains(&slope),
        x_cp_in_band: (x_lo..=x_hi).contains(&x_cp),
        text,
    }
}

/// Asserts the quantities `meets` says the method meets at `mach` and
/// `level` ([C_N_alpha, x_cp]); a known gap (false) is printed, not asserted.
fn check(mach: &str, level: &str, meets: [bool; 2]) -> Vec<String> {
    let c = compare(mach, level);
    band_failures(
        &c.text,
        &[
            ("C_N_alpha", c.slope_in_band, meets[0]),
            ("x_cp", c.x_cp_in_band, meets[1]),
        ],
    )
}

/// Mach 2.0, coarse, against BRL 934 rounds 3249 (M 2.050) and 3256
/// (M 1.993): C_N_alpha asserted; x_cp is the known coarse-mesh gap
/// (7.36 d against the band 7.60 to 7.80 d; 7.59 d on the medium mesh,
/// see the ignored tests below).
#[test]
fn basic_finner_at_mach_2_matches_free_flight_normal_force_slope() {
    if euler_common::gmsh_missing() {
        return;
    }
    let failures = check("2.0", "coarse", [true, false]);
    assert!(failures.is_empty(), "{failures:#?}");
}

/// Mach 1.58 (NAVORD 4516) and 2.42 (BRL 934 round 3263, NAVORD 4516 at
/// 2.48), coarse: both asserted at 2.42, C_N_alpha at 1.58; the x_cp gap
/// at 1.58 (7.76 d against the band 7.95 to 8.45 d) is printed. Not in CI
/// (four more solves, about 1 min).
#[test]
#[ignore = "four more solves; run with --ignored"]
fn basic_finner_at_mach_1_58_and_2_42_coarse() {
    if euler_common::gmsh_missing() {
        return;
    }
    let mut failures = check("1.58", "coarse", [true, false]);
    failures.extend(check("2.42", "coarse", [true, true]));
    assert!(failures.is_empty(), "{failures:#?}");
}

/// All three Mach numbers on the medium mesh (six solves of 3 to 6 min on
/// 2 shared cores): everything asserted except x_cp at Mach 2.0, which
/// (7.588 d on this commit) is 0.009 d short of the band's lower edge, a
/// known gap, printed.
#[test]
#[ignore = "medium mesh, about 30 min; run with --ignored"]
fn basic_finner_on_the_medium_mesh() {
    if euler_common::gmsh_missing() {
        return;
    }
    let mut failures = check("1.58", "medium", [true, true]);
    failures.extend(check("2.0", "medium", [true, false]));
    failures.extend(check("2.42", "medium", [true, true]));
    assert!(failures.is_empty(), "{failures:#?}");
}

/// Rounds of BRL 934 whose pitch damping is read for the comparison: the
/// small-yaw rounds (mean squared yaw below this, deg^2; the report's
/// linear reduction, and the secondary's phase-1 selection, go to 5.6).
const DAMPING_MAX_MEAN_SQUARED_YAW_DEG2: f64 = 10.0;

/// -(C_mq + C_malpha_dot) +- probable error of the BRL 934 rounds within
/// `MACH_WINDOW` of `mach` whose c.g. is `cg_cal_from_base` and whose yaw
/// was small (see above), with their round numbers.
fn measured_damping(mach: f64, cg_cal_from_base: f64) -> Vec<(String, f64, f64)> {
    csv_rows("basic_finner_brl934_range.csv")
        .iter()
        .filter_map(|row| {
            let m = number(row, "mach")?;
            let cg = number(row, "cg_cal_from_base")?;
            let damping = number(row, "minus_cmq_plus_cmadot")?;
            let pe = number(row, "damping_pe_pct")?;
            let yaw = number(row, "mean_sq_yaw_deg2")?;
            ((m - mach).abs() <= MACH_WINDOW
                && (cg - cg_cal_from_base).abs() < 1e-9
                && yaw < DAMPING_MAX_MEAN_SQUARED_YAW_DEG2)
                .then(|| (row["round"].clone(), damping, damping * pe / 100.0))
        })
        .collect()
}

/// C_m_q (per q d/2V, about the case's moment point) of an example case by
/// `aero-host rates --axes pitch` through the binary.
fn pitch_damping_of_example(name: &str) -> f64 {
    let (dir, path) = scratch_example(name, "coarse", &|_| None);
    let output = run_successfully(&["rates", "--axes", "pitch", "--json", "--case"], &path);
    let doc: Value = serde_json::from_slice(&output.stdout).unwrap();
    let _ = std::fs::remove_dir_all(&dir);
    doc["rate_derivatives"]["C_m_q"].as_f64().unwrap()
}

/// Pitch damping at Mach 1.8, alpha 0, about the c.g. of BRL 934 rounds
/// 2588, 2589 and 2595 (6.07 d from the nose, 3.93 cal from the base),
/// coarse, pressure only, against the rounds' -(C_mq + C_malpha_dot).
///
/// Reference: BRL 934 Table III via `tests/data/validation/
/// basic_finner_brl934_range.csv` (rate taken as q d/(2V): not printed in
/// the secondary; the level agrees with DREV-TM-9703's q d/(2V) values,
/// see docs/validation.md). The steady pitch rate gives C_mq alone; the
/// range measures C_mq + C_malpha_dot, and |C_malpha_dot| is at most about
/// 8 % of |C_mq| on this shape at Mach 1.5 to 2.5 (Sznajder 2025, CFD), so
/// the acceptance band is the rounds' envelope of value +- probable error
/// (205 to 367 here), not widened further.
///
/// Measured on this commit: -C_mq = 298.2 against the rounds' 266 +- 14 %,
/// 340 +- 8 %, 238 +- 14 % (mean 281, +6 %). The other c.g. groups at
/// Mach 1.8 and the Mach 2.05 round are in docs/validation.md (4.97 d:
/// 434 against round 2591's 548 +- 8 %, -21 %; 7.24 d: 214 against 163 to
/// 216; Mach 2.05, 6.10 d: 262 against round 3249's 304 +- 3 %, -14 %).
#[test]
fn basic_finner_pitch_damping_at_mach_1_8_is_inside_the_range_scatter() {
    if euler_common::gmsh_missing() {
        return;
    }
    let rounds = measured_damping(1.8, 3.93);
    assert_eq!(rounds.len(), 3, "{rounds:?}");
    let (lo, hi) = band(
        &rounds.iter().map(|(_, v, u)| (*v, *u)).collect::<Vec<_>>(),
        0.0,
    );
    let damping = -pitch_damping_of_example("basic-finner-m1.8-a0-damping.toml");
    println!(
        "-C_m_q {damping:.1} about 6.07 d against BRL 934 {rounds:?}: band {lo:.0} to {hi:.0}"
    );
    assert!(
        (lo..=hi).contains(&damping),
        "-C_m_q {damping} outside {lo} to {hi}"
    );
}

/// The case that made the Euler solver's runaway visible: the Basic Finner
/// at Mach 2.05, alpha 0, with the plain Roe flux. Its base pocket heats
/// without bound while no state turns negative or non-finite (10^10 times
/// the stagnation temperature by iteration 2 000 before the runaway stop;
/// stopped now at 1e6 T_0, iteration 644 on this commit).
/// Through `solve`: the run must end early as a runaway, with an error
/// that says so and every output written with the not-converged verdict;
/// with the case's own flux (Roe with the HLLE fallback) the same case
/// stays bounded: no node above 5 times the stagnation temperature.
/// Reference: a steady adiabatic flow is nowhere hotter than the
/// stagnation temperature (the bound of `euler::bounds`); the factor 5
/// leaves room for the base pocket, measured at 2.1 with the fallback (2.9
/// when run on to 2 000 iterations at the static cases' tolerance).
#[test]
fn plain_roe_runaway_is_stopped_and_the_fallback_stays_bounded() {
    if euler_common::gmsh_missing() {
        return;
    }
    let name = "basic-finner-m2.05-a0-damping.toml";
    let solve = |edit: &dyn Fn(&str) -> Option<String>| {
        let (dir, path) = scratch_example(name, "coarse", edit);
        let output = run(&["solve", "--quiet", "--inviscid-only", "--case"], &path);
        let forces: Value =
            serde_json::from_str(&std::fs::read_to_string(dir.join("out/forces.json")).unwrap())
                .unwrap();
        let _ = std::fs::remove_dir_all(&dir);
        (output, forces)
    };
    let plain = |line: &str| line.starts_with("flux = ").then(String::new);
    let (output, forces) = solve(&plain);
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(!output.status.success());
    assert!(stderr.contains("ran away at iteration"), "{stderr}");
    assert_eq!(forces["convergence"]["converged"], Value::Bool(false));
    let iterations = forces["iterations"].as_u64().unwrap();
    assert!(iterations < 2000, "stopped at {iterations}");
    let (_, forces) = solve(&|_| None);
    let hottest = forces["physical_bounds"]["worst"]
        .as_array()
        .unwrap()
        .iter()
        .map(|w| w["temperature_ratio"].as_f64().unwrap())
        .fold(0.0, f64::max);
    println!("plain Roe stopped at iteration {iterations}; with the fallback the hottest node is {hottest:.2} x T_0");
    assert!(hottest < 5.0, "hottest node {hottest} x T_0");
}
