//! The AGARD-B plan run through the sweep (`aero-host sweep --plan
//! examples/plans/agard-b.toml`, coarse, Roe with the HLLE fallback,
//! committed in `tables/validation/agard-b/`) against measured data,
//! through the commands a user runs: `compare` and `check-table`.
//!
//! Reference: `tests/data/validation/agard_b_vidanovic2014_vti_t38_coefficients.csv`
//! (Vidanovic et al. 2014, VTI T-38 tunnel, Mach 1.602, hand-read by a
//! secondary source; stated reading error +-0.01 in C_L, +-0.005 in C_m,
//! +-0.003 in C_D). The table's nearest Mach node is 1.62.
//!
//! Asserted: C_m inside the +-0.005 band at every compared alpha (-4 to
//! 8 deg). Measured gaps, printed and not asserted (docs/validation.md,
//! "AGARD-B through the sweep"): C_L 20 to 25 % below the series at
//! |alpha| >= 4 deg (the series' own slope, about 0.050 /deg, is 14 % above
//! NACA TN 3300's 0.044 at Mach 1.62, which the coarse mesh misses by 9 %),
//! and C_D outside its band at 5 of 7 angles.

mod validation_common;

use serde_json::Value;
use validation_common::{
    assert_check_table, compare_json_reproduces, compare_reproduces, csv_rows,
    VTI_T38_COMPARE_OPTIONS,
};

const TABLE: &str = "tables/validation/agard-b/agard-b.stab";

#[test]
fn the_committed_agard_b_sweep_matches_the_measured_pitching_moment_through_compare() {
    let fresh = compare_json_reproduces(
        TABLE,
        "agard_b_vidanovic2014_vti_t38_coefficients.csv",
        &VTI_T38_COMPARE_OPTIONS,
        "agard-b-compare",
        "docs/figures/agard-b-m1.6/comparison.json",
        &["c_l-M1.602.png", "c_m-M1.602.png", "c_d-M1.602.png"],
    );
    let points = fresh.as_array().unwrap();
    let compared: Vec<&Value> = points.iter().filter(|p| !p["computed"].is_null()).collect();
    // Every measured value at Mach 1.602 inside the table's alpha range
    // (-4 to 8 deg) is compared.
    let expected: usize = csv_rows("agard_b_vidanovic2014_vti_t38_coefficients.csv")
        .iter()
        .filter(|r| r["mach"] == "1.602")
        .filter(|r| (-4.0..=8.0).contains(&r["alpha_deg"].parse::<f64>().unwrap()))
        .map(|r| {
            ["c_l", "c_m", "c_d"]
                .iter()
                .filter(|q| !r[**q].is_empty())
                .count()
        })
        .sum();
    assert_eq!(compared.len(), expected, "points compared");
    for p in &compared {
        let quantity = p["measured"]["quantity"].as_str().unwrap();
        let alpha = p["measured"]["alpha_deg"].as_f64().unwrap();
        let difference = p["computed"].as_f64().unwrap() - p["measured"]["value"].as_f64().unwrap();
        println!("{quantity} at alpha {alpha:+}: computed - measured = {difference:+.4}");
        if quantity == "Pitch" {
            assert!(
                difference.abs() <= 0.005,
                "C_m at alpha {alpha}: {difference:+.4} outside the +-0.005 band"
            );
        }
    }
}

/// The committed AGARD-B table is complete (with plain Roe the Mach 1.62
/// full-model nodes were invalid: three cases whose boundary layer left more
/// than 1 % of the wall without friction, five that did not converge under
/// the retry policy) and no node fails a sanity check.
#[test]
fn the_committed_agard_b_table_has_no_unexplained_node() {
    assert_check_table(TABLE, &["54 of 54 nodes valid", "0 unexplained"]);
}

/// The slopes of the committed sweep against NACA TN 3300 through
/// `compare` (a slope file: C_L_alpha per deg and x_cp in D, D = 0.05 m):
/// the committed `slopes.md` is what the command makes, and the centre of
/// pressure is inside TN 3300's reading error widened by issue #18's
/// 0.05 D at all three Mach numbers. The coarse C_L_alpha gap (-9.3 % at
/// Mach 1.62) is printed; `validation_agard_b.rs` has the slope bands.
#[test]
fn the_committed_agard_b_slopes_through_compare() {
    let fresh = compare_reproduces(
        TABLE,
        "agard_b_naca_tn3300_lift_slope_cp.csv",
        &["--length-m", "0.05", "--label", "AGARD-B coarse"],
        "agard-b-slopes",
        "slopes.md",
        "docs/figures/agard-b-slopes/slopes.md",
    );
    let mut x_cp_rows = 0;
    for line in fresh
        .lines()
        .filter(|l| l.starts_with("| x_cp") || l.starts_with("| C_L_alpha"))
    {
        let cells: Vec<&str> = line.split('|').map(str::trim).collect();
        let (band, difference): (f64, f64) = (cells[4].parse().unwrap(), cells[6].parse().unwrap());
        println!("{line}");
        if line.starts_with("| x_cp") {
            x_cp_rows += 1;
            assert!(difference.abs() <= band + 0.05, "{line}");
        }
    }
    assert_eq!(x_cp_rows, 3);
}
