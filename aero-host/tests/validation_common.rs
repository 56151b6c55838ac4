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
