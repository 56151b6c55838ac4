//! Turns `../data/taem-trajectory.csv` into a const table, so the firmware
//! carries no float parser and host and firmware read the same points.

use std::{env, fs, path::PathBuf};

const CSV: &str = "../data/taem-trajectory.csv";
const HEADER: &str = "mach,altitude_m,alpha_deg,gamma_deg,bank_deg,body_flap_deg,elevon_deg";
const COLUMNS: usize = 7;

fn main() {
    println!("cargo:rerun-if-changed={CSV}");
    println!("cargo:rerun-if-changed=build.rs");
    let manifest =
        PathBuf::from(env::var_os("CARGO_MANIFEST_DIR").expect("cargo sets CARGO_MANIFEST_DIR"));
    let text = fs::read_to_string(manifest.join(CSV)).unwrap_or_else(|e| panic!("{CSV}: {e}"));
    let mut rows = Vec::new();
    let mut header_seen = false;
    for (number, line) in text.lines().enumerate().map(|(i, l)| (i + 1, l.trim())) {
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        if !header_seen {
            assert_eq!(line, HEADER, "{CSV}:{number}: expected the header {HEADER}");
            header_seen = true;
            continue;
        }
        let fields: Vec<f64> = line
            .split(',')
            .map(|f| {
                f.trim()
                    .parse::<f64>()
                    .unwrap_or_else(|e| panic!("{CSV}:{number}: field {f:?}: {e}"))
            })
            .collect();
        assert_eq!(
            fields.len(),
            COLUMNS,
            "{CSV}:{number}: expected {COLUMNS} fields"
        );
        assert!(
            fields.iter().all(|x| x.is_finite()),
            "{CSV}:{number}: non-finite field"
        );
        rows.push(fields);
    }
    assert!(!rows.is_empty(), "{CSV}: no trajectory points");
    let mut out = String::from("[\n");
    for r in &rows {
        out.push_str(&format!(
            "    TrajectoryPoint {{ mach: {:?}, altitude: {:?}, alpha_deg: {:?}, gamma_deg: {:?}, bank_deg: {:?}, body_flap_deg: {:?}, elevon_deg: {:?} }},\n",
            r[0], r[1], r[2], r[3], r[4], r[5], r[6]
        ));
    }
    out.push(']');
    let dir = PathBuf::from(env::var_os("OUT_DIR").expect("cargo sets OUT_DIR"));
    fs::write(dir.join("trajectory.rs"), out).expect("OUT_DIR is writable");
}
