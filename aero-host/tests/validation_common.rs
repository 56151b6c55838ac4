//! What the validation tests against measured data share: the repository
//! root and the reader of the CSV files under `tests/data/validation/`.

use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// The workspace root.
pub fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// Rows of a validation CSV (`#` lines skipped) as header -> text maps.
#[allow(dead_code)]
pub fn csv_rows(name: &str) -> Vec<HashMap<String, String>> {
    let path = repo().join("tests/data/validation").join(name);
    let text = std::fs::read_to_string(&path).unwrap();
    let mut lines = text.lines().filter(|l| !l.starts_with('#'));
    let header: Vec<String> = lines
        .next()
        .unwrap()
        .split(',')
        .map(str::to_owned)
        .collect();
    lines
        .map(|l| {
            header
                .iter()
                .cloned()
                .zip(l.split(',').map(str::to_owned))
                .collect()
        })
        .collect()
}

/// Runs `aero-host` from the repository root.
#[allow(dead_code)]
pub fn aero_host(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_aero-host"))
        .current_dir(repo())
        .args(args)
        .output()
        .unwrap()
}

/// `aero-host compare --table TABLE --measured tests/data/validation/MEASURED
/// EXTRA... --out <temporary>` must succeed; returns the output directory.
#[allow(dead_code)]
pub fn compare(table: &str, measured: &str, extra: &[&str], name: &str) -> PathBuf {
    let out = std::env::temp_dir().join(format!("stab-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&out);
    let measured = format!("tests/data/validation/{measured}");
    let mut args = vec!["compare", "--table", table, "--measured", &measured];
    args.extend_from_slice(extra);
    let out_text = out.display().to_string();
    args.extend_from_slice(&["--out", &out_text]);
    let output = aero_host(&args);
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    out
}

/// Runs [`compare`] and requires its `file` to equal the committed one at
/// `committed` (relative to the repository root); returns the text.
#[allow(dead_code)]
pub fn compare_reproduces(
    table: &str,
    measured: &str,
    extra: &[&str],
    name: &str,
    file: &str,
    committed: &str,
) -> String {
    let out = compare(table, measured, extra, name);
    let fresh = std::fs::read_to_string(out.join(file)).unwrap();
    let _ = std::fs::remove_dir_all(&out);
    assert_eq!(
        fresh,
        std::fs::read_to_string(repo().join(committed)).unwrap(),
        "{committed} is not what compare makes of {table}"
    );
    fresh
}

/// The failures of one comparison against its bands: each `(quantity,
/// inside its band, expected to be)`. A quantity expected inside but outside
/// fails; a known gap (not expected) is printed, and one that has closed is
/// reported so the test and the docs get updated.
#[allow(dead_code)]
pub fn band_failures(text: &str, verdicts: &[(&str, bool, bool)]) -> Vec<String> {
    let mut failures = Vec::new();
    for &(name, inside, expected) in verdicts {
        if expected && !inside {
            failures.push(format!("{name} outside its band: {text}"));
        } else if !expected && inside {
            println!("{name} now inside its band (known gap closed: update this test and docs)");
        } else if !expected {
            println!("{name}: known gap, not asserted (docs/validation.md)");
        }
    }
    failures
}

/// Runs `check-table` on `table` and requires it to succeed with every one
/// of `phrases` (e.g. "54 of 54 nodes valid") in its report.
#[allow(dead_code)]
pub fn assert_check_table(table: &str, phrases: &[&str]) {
    let output = aero_host(&["check-table", table]);
    let text = String::from_utf8_lossy(&output.stdout);
    assert!(
        output.status.success(),
        "{text}{}",
        String::from_utf8_lossy(&output.stderr)
    );
    for phrase in phrases {
        assert!(text.contains(phrase), "{phrase:?} not in:\n{text}");
    }
}

/// `compare` options for the VTI T-38 AGARD-B series
/// (`agard_b_vidanovic2014_vti_t38_coefficients.csv`): its stated reading
/// error as bands (+-0.01 in C_L, +-0.005 in C_m, +-0.003 in C_D).
#[allow(dead_code)]
pub const VTI_T38_COMPARE_OPTIONS: [&str; 8] = [
    "--band",
    "c_l=0.01",
    "--band",
    "c_m=0.005",
    "--band",
    "c_d=0.003",
    "--label",
    "AGARD-B coarse",
];

/// Runs [`compare`] and requires its `comparison.json` to equal the
/// committed one at `committed` (relative to the repository root) and each
/// of `plots` to be written; returns the JSON, with the command's output
/// directory removed.
#[allow(dead_code)]
pub fn compare_json_reproduces(
    table: &str,
    measured: &str,
    extra: &[&str],
    name: &str,
    committed: &str,
    plots: &[&str],
) -> serde_json::Value {
    let out = compare(table, measured, extra, name);
    for plot in plots {
        assert!(out.join(plot).is_file(), "{plot} missing");
    }
    let read = |p: PathBuf| -> serde_json::Value {
        serde_json::from_str(&std::fs::read_to_string(p).unwrap()).unwrap()
    };
    let fresh = read(out.join("comparison.json"));
    let _ = std::fs::remove_dir_all(&out);
    assert_eq!(
        fresh,
        read(repo().join(committed)),
        "the committed {committed} is not what compare makes of {table}"
    );
    fresh
}

/// The AEDC-TR-70-100 lift-slope comparison of an AGARD-B table: runs
/// [`compare_reproduces`] against the committed `slopes.md` at
/// `committed`, prints each compared row's gap, and returns (Mach,
/// measured, computed) of the rows the table's Mach range covers.
#[allow(dead_code)]
pub fn agard_b_lift_slope_gaps(table: &str, name: &str, committed: &str) -> Vec<(f64, f64, f64)> {
    let fresh = compare_reproduces(
        table,
        "agard_b_aedc_tr70100_lift_slope.csv",
        &["--length-m", "0.05", "--label", "AGARD-B coarse"],
        name,
        "slopes.md",
        committed,
    );
    let mut rows = Vec::new();
    for line in fresh.lines().filter(|l| l.starts_with("| C_L_alpha")) {
        let cells: Vec<&str> = line.split('|').map(str::trim).collect();
        let (Ok(mach), Ok(measured), Ok(computed)) = (
            cells[2].parse::<f64>(),
            cells[3].parse::<f64>(),
            cells[5].parse::<f64>(),
        ) else {
            continue;
        };
        println!(
            "Mach {mach}: C_L_alpha {computed} against {measured} ({:+.1} %)",
            100.0 * (computed / measured - 1.0)
        );
        rows.push((mach, measured, computed));
    }
    rows
}
