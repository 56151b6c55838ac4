//! The Basic Finner plan run through the sweep (`aero-host sweep --plan
//! examples/plans/basic-finner.toml`, coarse, Roe with the HLLE fallback,
//! committed in `tables/validation/basic-finner/`), through the commands a
//! user runs.
//!
//! References:
//! - exact symmetry: the finner's four fins in the "x" arrangement make the
//!   body symmetric under a 90 deg roll, so sideslip is incidence turned by
//!   90 deg: C_Y_beta = -C_N_alpha and C_n_beta = -C_m_alpha (about the same
//!   point; c_ref = b_ref = d). The sideslip derivatives come from the full
//!   model and the incidence ones from the half model, two different
//!   tetrahedrisations. Tolerance 5 %: the coarse-to-medium change of
//!   C_N_alpha at Mach 1.58 is 3.2 % (12.79 to 13.20 /rad,
//!   docs/validation.md), so each mesh's own error is of that size.
//! - NAVORD 4516 (`basic_finner_navord4516_static.csv`, Mach 1.58): C_N_alpha
//!   inside its +-0.7 /rad widened by issue #18's 5 %, through `compare`.
//!   The coarse x_cp (-0.44 calibres) is a known gap, printed, not asserted.

mod validation_common;

use serde_json::Value;
use validation_common::{assert_check_table, compare_reproduces, csv_rows, repo};

const TABLE: &str = "tables/validation/basic-finner/basic-finner.stab";

#[test]
fn sideslip_derivatives_of_the_committed_sweep_equal_the_rolled_incidence_ones() {
    let text = std::fs::read_to_string(
        repo().join("tables/validation/basic-finner/basic-finner.derivatives.json"),
    )
    .unwrap();
    let conditions: Value = serde_json::from_str(&text).unwrap();
    let conditions = conditions.as_array().unwrap();
    assert_eq!(conditions.len(), 3);
    for c in conditions {
        let mach = c["mach"].as_f64().unwrap();
        let get = |record: &str, field: &str| c[record][field].as_f64().unwrap();
        // At alpha 0: C_N_alpha = C_L_alpha + C_D.
        let normal = get("alpha", "lift") + get("reference", "drag");
        let (side, pitch, yaw) = (
            get("beta", "side"),
            get("alpha", "pitch"),
            get("beta", "yaw"),
        );
        let gap = |a: f64, b: f64| (a + b) / b;
        println!(
            "Mach {mach}: C_N_alpha {normal:.3}, C_Y_beta {side:.3} ({:+.2} %); C_m_alpha {pitch:.3}, C_n_beta {yaw:.3} ({:+.2} %)",
            100.0 * gap(side, normal),
            100.0 * gap(yaw, pitch)
        );
        assert!(
            gap(side, normal).abs() < 0.05,
            "Mach {mach}: C_Y_beta {side} against -C_N_alpha {normal}"
        );
        assert!(
            gap(yaw, pitch).abs() < 0.05,
            "Mach {mach}: C_n_beta {yaw} against -C_m_alpha {pitch}"
        );
    }
}

#[test]
fn the_committed_finner_sweep_against_navord_4516_through_compare() {
    let fresh = compare_reproduces(
        TABLE,
        "basic_finner_navord4516_static.csv",
        &["--length-m", "0.02", "--label", "Basic Finner coarse"],
        "finner-compare",
        "slopes.md",
        "docs/figures/basic-finner-navord4516/slopes.md",
    );
    let row = fresh
        .lines()
        .find(|l| l.starts_with("| C_N_alpha") && l.contains("| 1.58 |"))
        .unwrap();
    let cells: Vec<&str> = row.split('|').map(str::trim).collect();
    let measured: f64 = csv_rows("basic_finner_navord4516_static.csv")
        .iter()
        .find(|r| r["mach"] == "1.58")
        .unwrap()["c_n_alpha_per_rad"]
        .parse()
        .unwrap();
    assert_eq!(cells[3].parse::<f64>().unwrap(), measured, "{row}");
    let (band, difference): (f64, f64) = (cells[4].parse().unwrap(), cells[6].parse().unwrap());
    println!("{row}");
    assert!(difference.abs() <= band + 0.05 * measured, "{row}");
    for line in fresh.lines().filter(|l| l.starts_with("| x_cp")) {
        println!("known coarse gap: {line}");
    }
}

#[test]
fn the_committed_finner_table_is_complete_and_passes_its_checks() {
    assert_check_table(TABLE, &["27 of 27 nodes valid"]);
}
