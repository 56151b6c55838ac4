//! `aero-host modes --table` prints (and `--json` includes) the coefficients
//! and derivatives it looked up.
//!
//! Reference: stab-core's own evaluation of the committed coarse table at
//! the point's state (`evaluate_derivatives`, moments about the point's
//! centre of mass). Tolerance: 1e-12 relative, since the printed section is
//! TOML with round-trip f64 numbers and the JSON likewise. A second check
//! feeds the printed `[coefficients]` section back as a point file: the
//! modes must come out identical to the `--table` run.

use aero_host::point::{read_point_file, reference_state, CoefficientsSection, DampingSection};
use serde_json::Value;
use stab_core::coefficients::{evaluate_derivatives, MomentReference};
use stab_core::table::{Deflections, DomainPolicy, Query, Table};
use std::path::{Path, PathBuf};
use std::process::Command;

const POINT: &str = r#"
[vehicle]
mass = 26029.2
s_ref = 110.0
b_ref = 13.0
c_ref = 23.0
ixx = 119180.0
iyy = 769210.0
izz = 805450.0
center_of_mass = [14.03, 0.0, 0.0]

[condition]
mach = 1.5
altitude = 16000.0
alpha_deg = 9.0
beta_deg = 1.0
gamma_deg = -5.0
sigma_deg = 0.0

[controls]
body_flap_deg = -20.0
elevon_deg = -10.0
aileron_deg = 1.0
rudder_deg = 2.0
"#;

fn table_path() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../tables/horus-2b-thesis.stab")
}

fn modes(point: &Path, extra: &[&str]) -> String {
    let output = Command::new(env!("CARGO_BIN_EXE_aero-host"))
        .arg("modes")
        .arg("--input")
        .arg(point)
        .args(extra)
        .output()
        .expect("run aero-host modes");
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    String::from_utf8(output.stdout).unwrap()
}

fn relative_close(what: &str, printed: f64, reference: f64) {
    let scale = reference.abs().max(1e-12);
    assert!(
        (printed - reference).abs() <= 1e-12 * scale,
        "{what}: printed {printed}, stab-core {reference}"
    );
}

#[test]
fn modes_table_prints_the_looked_up_coefficients_and_derivatives() {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("modes-table");
    std::fs::create_dir_all(&dir).unwrap();
    let point_path = dir.join("point.toml");
    std::fs::write(&point_path, POINT).unwrap();
    let table = table_path();
    let table_arg = table.to_str().unwrap();

    // Reference: stab-core at the point's state.
    let point = read_point_file(&point_path).unwrap();
    let state = reference_state(&point.condition, "point").unwrap();
    let (elevon, aileron) = (-10f64.to_radians(), 1f64.to_radians());
    let query = Query {
        mach: state.velocity / state.speed_of_sound,
        alpha: state.alpha,
        beta: state.beta,
        deflections: Deflections {
            body_flap: -20f64.to_radians(),
            elevon_left: elevon - aileron,
            elevon_right: elevon + aileron,
            rudder: 2f64.to_radians(),
        },
    };
    let bytes = std::fs::read(&table).unwrap();
    let parsed = Table::parse(&bytes).unwrap();
    let (derivatives, evaluation) = evaluate_derivatives(
        &parsed,
        &query,
        DomainPolicy::Error,
        MomentReference::CenterOfMass([14.03, 0.0, 0.0]),
    )
    .unwrap();
    let expected = CoefficientsSection::from_derivatives(&derivatives);

    // Text: the printed [coefficients] section reads back as the reference.
    let text = modes(&point_path, &["--table", table_arg]);
    assert!(
        text.contains("table coefficients (C_S along +y_a"),
        "{text}"
    );
    let section_start = text.find("[coefficients]").expect("section printed");
    let section: toml::Table = toml::from_str(&text[section_start..]).unwrap();
    let printed: CoefficientsSection = section["coefficients"].clone().try_into().unwrap();
    let to_json = |c: &CoefficientsSection| serde_json::to_value(c).unwrap();
    let (printed_json, expected_json) = (to_json(&printed), to_json(&expected));
    for (key, value) in expected_json.as_object().unwrap() {
        if let Some(reference) = value.as_f64() {
            relative_close(key, printed_json[key].as_f64().unwrap(), reference);
        }
    }

    // With a rate grid the table's rate derivatives are printed as
    // [damping] and read back as stab-core's; without one none is printed.
    match DampingSection::from_derivatives(&derivatives) {
        Some(expected_damping) => {
            let printed_damping: DampingSection = section["damping"].clone().try_into().unwrap();
            let printed_rates = serde_json::to_value(printed_damping).unwrap();
            let expected_rates = serde_json::to_value(expected_damping).unwrap();
            for (key, value) in expected_rates.as_object().unwrap() {
                relative_close(
                    key,
                    printed_rates[key].as_f64().unwrap(),
                    value.as_f64().unwrap(),
                );
            }
        }
        None => assert!(!section.contains_key("damping"), "{text}"),
    }

    // JSON: coefficients and derivatives.
    let doc: Value =
        serde_json::from_str(&modes(&point_path, &["--table", table_arg, "--json"])).unwrap();
    let coefficients = &doc["table_coefficients"];
    let v = evaluation.value;
    for (key, reference) in [
        ("C_D", v.drag),
        ("C_L", v.lift),
        ("C_S", v.side),
        ("C_l", v.roll),
        ("C_m", v.pitch),
        ("C_n", v.yaw),
    ] {
        relative_close(key, coefficients[key].as_f64().unwrap(), reference);
    }
    assert_eq!(coefficients["moments_about"], "vehicle.center_of_mass");
    for (key, value) in expected_json.as_object().unwrap() {
        if let Some(reference) = value.as_f64() {
            relative_close(
                key,
                doc["table_derivatives"][key].as_f64().unwrap(),
                reference,
            );
        }
    }

    // The printed section, pasted into the point file, gives the same modes.
    let pasted = dir.join("pasted.toml");
    let without_controls = POINT.split("[controls]").next().unwrap();
    std::fs::write(
        &pasted,
        format!("{without_controls}\n{}", &text[section_start..]),
    )
    .unwrap();
    let from_section = modes(&pasted, &[]);
    let modes_part = |t: &str| {
        t.split("table look-up")
            .next()
            .unwrap()
            .trim_end()
            .to_string()
    };
    assert_eq!(modes_part(&from_section), modes_part(&text));
}
