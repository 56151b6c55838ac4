//! The AGARD-B subsonic plan run through the sweep (`aero-host sweep --plan
//! examples/plans/agard-b-subsonic.toml`, Mach 0.6, 0.8, 0.9, coarse,
//! committed in `tables/validation/agard-b-subsonic/`) against measured
//! data through `compare` and `check-table` (docs/validation.md, "AGARD-B
//! at subsonic speeds").
//!
//! References (`tests/data/validation/`, see its README):
//! - AEDC-TR-70-100 (Anderson 1970, AEDC 4T): least-squares C_L_alpha per
//!   Mach over |alpha| <= 6 deg, from an OCR'd table (no band stated);
//! - Vidanovic et al. 2014 (VTI T-38, Mach 0.596, hand-read, stated
//!   reading error +-0.01 in C_L, +-0.005 in C_m, +-0.003 in C_D).
//!
//! Asserted: the committed comparisons are what `compare` makes of the
//! committed table; C_L_alpha within the 5 % of AEDC at Mach 0.6
//! (no scatter published; measured -4.8 %); C_L inside the VTI band at
//! |alpha| <= 4 deg. Measured gaps, printed and not asserted: C_L_alpha
//! -6.4 % at 0.7 and -10 % at 0.8 and 0.9; C_L below the VTI curve at 6 and
//! 8 deg (the measured curve steepens); C_m slope about 20 % steeper than
//! the VTI series; C_D 2.5 to 3.5 times the measured, almost all of it base
//! drag: an inviscid dead-air base (docs/validation.md).

mod validation_common;

use validation_common::{
    agard_b_lift_slope_gaps, assert_check_table, compare_json_reproduces, VTI_T38_COMPARE_OPTIONS,
};

const TABLE: &str = "tables/validation/agard-b-subsonic/agard-b-subsonic.stab";

#[test]
fn the_committed_subsonic_agard_b_table_has_no_unexplained_node() {
    assert_check_table(TABLE, &["54 of 54 nodes valid", "0 unexplained"]);
}

#[test]
fn the_subsonic_lift_slope_against_aedc_tr_70_100() {
    let rows = agard_b_lift_slope_gaps(
        TABLE,
        "agard-b-subsonic-slopes",
        "docs/figures/agard-b-subsonic-slopes/slopes.md",
    );
    for &(mach, measured, computed) in &rows {
        if mach == 0.6 {
            let gap = computed / measured - 1.0;
            assert!(gap.abs() < 0.05, "Mach 0.6: {:+.1} %", 100.0 * gap);
        }
    }
    // Mach 0.6, 0.7 (between the nodes), 0.8 and 0.9.
    assert_eq!(rows.len(), 4, "{rows:?}");
}

#[test]
fn the_subsonic_curves_against_the_vti_series_at_mach_0_6() {
    let fresh = compare_json_reproduces(
        TABLE,
        "agard_b_vidanovic2014_vti_t38_coefficients.csv",
        &VTI_T38_COMPARE_OPTIONS,
        "agard-b-subsonic-compare",
        "docs/figures/agard-b-m0.6/comparison.json",
        &["c_l-M0.596.png", "c_m-M0.596.png", "c_d-M0.596.png"],
    );
    let mut lift_inside = 0;
    for p in fresh.as_array().unwrap() {
        let (Some(computed), Some(measured)) =
            (p["computed"].as_f64(), p["measured"]["value"].as_f64())
        else {
            continue;
        };
        let quantity = p["measured"]["quantity"].as_str().unwrap();
        let alpha = p["measured"]["alpha_deg"].as_f64().unwrap();
        let difference = computed - measured;
        println!("{quantity} at alpha {alpha:+}: computed - measured = {difference:+.4}");
        if quantity == "Lift" && alpha.abs() <= 4.0 {
            assert!(
                difference.abs() <= 0.01,
                "C_L at alpha {alpha}: {difference:+.4}"
            );
            lift_inside += 1;
        }
    }
    assert_eq!(lift_inside, 5, "C_L compared at -4, -2, 0, 2, 4 deg");
}
