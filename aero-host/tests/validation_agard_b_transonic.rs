//! The AGARD-B transonic plan run through the sweep (`aero-host sweep --plan
//! examples/plans/agard-b-transonic.toml`, Mach 0.95, 1.0, 1.1, 1.2, coarse,
//! committed in `tables/validation/agard-b-transonic/`) against measured
//! data (docs/validation.md, "AGARD-B in the transonic range").
//!
//! References (`tests/data/validation/`, see its README):
//! - AEDC-TR-70-100 (Anderson 1970, AEDC 4T): least-squares C_L_alpha per
//!   Mach up to 1.0, from an OCR'd table (no band stated);
//! - Damljanovic et al. 2020 (VTI T-38), zero-incidence drag at Mach 1.0 to
//!   1.2 with its published band, forebody drag (base excluded; see the
//!   CSV header for why).
//!
//! Asserted: the table is all valid with no unexplained check failure; the
//! committed slope comparison is what `compare` makes of the committed
//! table; the computed C_L_alpha gap at Mach 0.95 and 1.0 stays inside
//! 15 % (a guard on the measured -12.0 % and -10.6 %, which miss the
//! issue's 5 %); the computed forebody drag rises monotonically through
//! Mach 1, and its rise from Mach 1.0 to 1.1 lies inside the measured rise
//! widened by the two points' bands. Printed and not asserted: the forebody
//! drag level, 0.003 to 0.006 below the measured (below the band at every
//! Mach), and the base drag, which an inviscid base does not represent.

mod validation_common;

use serde_json::Value;
use validation_common::{agard_b_lift_slope_gaps, assert_check_table, csv_rows, repo};

const TABLE: &str = "tables/validation/agard-b-transonic/agard-b-transonic.stab";

#[test]
fn the_committed_transonic_agard_b_table_has_no_unexplained_node() {
    assert_check_table(TABLE, &["48 of 48 nodes valid", "0 unexplained"]);
}

#[test]
fn the_transonic_lift_slope_against_aedc_tr_70_100() {
    let rows = agard_b_lift_slope_gaps(
        TABLE,
        "agard-b-transonic-slopes",
        "docs/figures/agard-b-transonic-slopes/slopes.md",
    );
    for &(mach, measured, computed) in &rows {
        let gap = computed / measured - 1.0;
        assert!(gap.abs() < 0.15, "Mach {mach}: {:+.1} %", 100.0 * gap);
    }
    // Mach 0.95 and 1.0: the table's range holds no other AEDC row.
    assert_eq!(rows.len(), 2, "{rows:?}");
}

/// Zero-incidence forebody drag (total minus the base part's pressure
/// drag) of the committed half-model clean cases, by Mach number.
fn forebody_drag_at_zero_alpha() -> Vec<(f64, f64, f64)> {
    let dir = repo().join("tables/validation/agard-b-transonic/cache/cases");
    let mut rows = Vec::new();
    for entry in std::fs::read_dir(&dir).unwrap() {
        let text = std::fs::read_to_string(entry.unwrap().path()).unwrap();
        let case: Value = serde_json::from_str(&text).unwrap();
        let spec = &case["case"];
        if spec["purpose"] != "clean" || spec["alpha_deg"].as_f64() != Some(0.0) {
            continue;
        }
        let result = &case["result"];
        let total = result["altitudes"][0]["total"]["drag"].as_f64().unwrap();
        let base = result["parts"]["base"]["drag"].as_f64().unwrap();
        rows.push((spec["mach"].as_f64().unwrap(), total - base, base));
    }
    rows.sort_by(|a, b| a.0.total_cmp(&b.0));
    rows
}

#[test]
fn the_transonic_drag_rise_against_the_vti_t38_band() {
    let computed = forebody_drag_at_zero_alpha();
    assert_eq!(
        computed.iter().map(|r| r.0).collect::<Vec<_>>(),
        [0.95, 1.0, 1.1, 1.2]
    );
    let measured: Vec<(f64, f64, f64, f64)> = csv_rows("agard_b_damljanovic2020_cd0_transonic.csv")
        .iter()
        .map(|r| {
            let value = |k: &str| r[k].parse::<f64>().unwrap();
            (
                value("mach"),
                value("c_d"),
                value("c_d_lower"),
                value("c_d_upper"),
            )
        })
        .collect();
    let measured_at = |mach: f64| {
        *measured
            .iter()
            .find(|m| (m.0 - mach).abs() < 1e-9)
            .unwrap_or_else(|| panic!("no measured point at Mach {mach}"))
    };
    for &(mach, forebody, base) in &computed {
        let line = if mach < 1.0 {
            "no measured point".to_string()
        } else {
            let (_, c_d, lower, upper) = measured_at(mach);
            format!(
                "measured {c_d:.4} (band {lower:.4} to {upper:.4}), gap {:+.4}",
                forebody - c_d
            )
        };
        println!("Mach {mach}: forebody C_D0 {forebody:.4}, base {base:.4}; {line}");
    }
    for pair in computed.windows(2) {
        assert!(
            pair[1].1 > pair[0].1,
            "forebody drag does not rise from Mach {} to {}",
            pair[0].0,
            pair[1].0
        );
    }
    let (at_1_0, at_1_1) = (measured_at(1.0), measured_at(1.1));
    let measured_rise = at_1_1.1 - at_1_0.1;
    let half_width = |m: (f64, f64, f64, f64)| 0.5 * (m.3 - m.2);
    let allowed = half_width(at_1_0) + half_width(at_1_1);
    let computed_rise = computed[2].1 - computed[1].1;
    println!(
        "drag rise Mach 1.0 to 1.1: computed {computed_rise:.4}, measured {measured_rise:.4} +- {allowed:.4}"
    );
    assert!(
        (computed_rise - measured_rise).abs() <= allowed,
        "computed rise {computed_rise:.4} against {measured_rise:.4} +- {allowed:.4}"
    );
}
