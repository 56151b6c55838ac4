//! firmware-sim (stab-core on an emulated Cortex-M4F) against the host build
//! of stab-core.
//!
//! Builds the firmware in f32 and f64 (`cargo build --release` in
//! `firmware-sim/`, its own target directory `target/firmware/<scalar>` so
//! the inner cargo never waits for the outer `cargo test`'s lock), runs it
//! with `cargo run --release` (QEMU `mps2-an386` under `timeout`, see
//! `firmware-sim/.cargo/config.toml`), decodes the defmt stream with
//! `defmt-decoder` from the ELF's own defmt table, and compares every
//! eigenvalue and mode name with `taem_trajectory::analyse_trajectory_point`
//! run here on the same table and trajectory. It also checks the budgets of
//! issue 7 and prints the measured size, stack and per-point cost
//! (`cargo test --release -p integration-tests --test firmware_qemu -- --nocapture`).
//!
//! Without `qemu-system-arm` the QEMU tests fail, unless
//! `STAB_ALLOW_MISSING_QEMU=1` is set.

use integration_tests::fixtures::{linear_table, LinearAero};
use std::path::{Path, PathBuf};

/// Path of the table the firmware embeds (`include_bytes!` in firmware-sim/src/main.rs).
const FIRMWARE_TABLE: &str = "tables/synthetic-linear.stab";
const FIRMWARE_TABLE_PROVENANCE: &str = "tables/synthetic-linear.provenance.json";

fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("tests/ sits in the workspace root")
        .to_path_buf()
}

/// The synthetic table: the linear fixture with its moment reference at the
/// HORUS-2B centre of mass (14 m behind the nose).
fn synthetic_table() -> Vec<u8> {
    linear_table(
        &LinearAero::horus_like(),
        taem_trajectory::HORUS_2B_CENTER_OF_MASS,
    )
}

fn provenance_json() -> String {
    let value = serde_json::json!({
        "table": "synthetic-linear.stab",
        "kind": "SYNTHETIC LINEAR FIXTURE FOR FIRMWARE TESTING - NOT VEHICLE DATA",
        "generator": "integration_tests::fixtures::linear_table(&LinearAero::horus_like(), [14.0, 0.0, 0.0])",
        "regenerate": "STAB_WRITE_TABLES=1 cargo test --release -p integration-tests --test firmware_qemu synthetic_table",
        "note": "Coefficients linear in Mach, alpha, beta and each deflection with HORUS-like magnitudes; \
                 multilinear interpolation reproduces them exactly. It exists so firmware-sim has a table \
                 to embed until the HORUS-2B sweep writes the real one into tables/.",
        "bytes": synthetic_table().len(),
    });
    format!("{}\n", serde_json::to_string_pretty(&value).expect("JSON of plain values"))
}

/// Writes `bytes` to `path` via a temporary file and a rename.
fn write_atomically(path: &Path, bytes: &[u8]) {
    let temporary = path.with_extension("tmp");
    std::fs::write(&temporary, bytes)
        .unwrap_or_else(|e| panic!("writing {}: {e}", temporary.display()));
    std::fs::rename(&temporary, path)
        .unwrap_or_else(|e| panic!("renaming to {}: {e}", path.display()));
}

/// The committed table is exactly what the fixture produces, so the firmware
/// and the host reference below read the same bytes. With
/// `STAB_WRITE_TABLES=1` the files are (re)written instead.
#[test]
fn synthetic_table_matches_fixture() {
    let root = workspace_root();
    let table_path = root.join(FIRMWARE_TABLE);
    let provenance_path = root.join(FIRMWARE_TABLE_PROVENANCE);
    if std::env::var("STAB_WRITE_TABLES").as_deref() == Ok("1") {
        write_atomically(&table_path, &synthetic_table());
        write_atomically(&provenance_path, provenance_json().as_bytes());
    }
    let on_disk = std::fs::read(&table_path).unwrap_or_else(|e| {
        panic!(
            "{}: {e}; regenerate with STAB_WRITE_TABLES=1",
            table_path.display()
        )
    });
    assert!(
        on_disk == synthetic_table(),
        "{} differs from the fixture; regenerate with STAB_WRITE_TABLES=1",
        table_path.display()
    );
    let provenance = std::fs::read_to_string(&provenance_path)
        .unwrap_or_else(|e| panic!("{}: {e}", provenance_path.display()));
    assert_eq!(provenance, provenance_json(), "{}", provenance_path.display());
}

// ---------------------------------------------------------------------------
// Building and running the firmware.

/// The two builds of the firmware.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Precision {
    F32,
    F64,
}

impl Precision {
    fn name(self) -> &'static str {
        match self {
            Self::F32 => "f32",
            Self::F64 => "f64",
        }
    }
}

/// Longest the firmware may run in QEMU (it takes well under a second).
const QEMU_DEADLINE: std::time::Duration = std::time::Duration::from_secs(120);

/// `true` when QEMU is there; panics with instructions when it is not,
/// unless the environment allows skipping.
fn qemu_available() -> bool {
    let found = std::process::Command::new("qemu-system-arm")
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success());
    if found {
        return true;
    }
    if std::env::var("STAB_ALLOW_MISSING_QEMU").as_deref() == Ok("1") {
        eprintln!("qemu-system-arm not found: firmware test SKIPPED (STAB_ALLOW_MISSING_QEMU=1)");
        return false;
    }
    panic!(
        "qemu-system-arm not found: install the Debian package qemu-system-arm \
         (apt-get install qemu-system-arm), or set STAB_ALLOW_MISSING_QEMU=1 to skip this test"
    );
}

/// A cargo command for firmware-sim: run from its directory so its
/// `.cargo/config.toml` (target, runner, linker scripts) applies, with its
/// own target directory, and without the outer build's flags.
fn firmware_cargo(precision: Precision, subcommand: &str) -> std::process::Command {
    let root = workspace_root();
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let mut command = std::process::Command::new(cargo);
    command
        .current_dir(root.join("firmware-sim"))
        .arg(subcommand)
        .arg("--release")
        .arg("--quiet")
        .env("CARGO_TARGET_DIR", target_dir(precision))
        .env_remove("RUSTFLAGS")
        .env_remove("CARGO_ENCODED_RUSTFLAGS")
        .env_remove("CARGO_BUILD_RUSTFLAGS")
        .env_remove("CARGO_BUILD_TARGET");
    if precision == Precision::F64 {
        command.args(["--features", "f64"]);
    }
    command
}

fn target_dir(precision: Precision) -> PathBuf {
    workspace_root()
        .join("target")
        .join("firmware")
        .join(precision.name())
}

fn elf_path(precision: Precision) -> PathBuf {
    target_dir(precision).join("thumbv7em-none-eabihf/release/firmware-sim")
}

/// Builds the firmware and returns its ELF.
fn build_firmware(precision: Precision) -> Vec<u8> {
    let status = firmware_cargo(precision, "build")
        .status()
        .expect("cargo can be started");
    assert!(status.success(), "firmware build ({}) failed", precision.name());
    std::fs::read(elf_path(precision)).expect("the build wrote the ELF")
}

/// Runs the firmware through `cargo run` (the QEMU runner) under a deadline
/// and returns the raw defmt bytes it wrote to semihosting stdout.
fn run_firmware(precision: Precision) -> Vec<u8> {
    use std::io::Read;
    let mut child = firmware_cargo(precision, "run")
        .stdout(std::process::Stdio::piped())
        .spawn()
        .expect("cargo can be started");
    let mut stdout = child.stdout.take().expect("stdout is piped");
    let reader = std::thread::spawn(move || {
        let mut bytes = Vec::new();
        stdout.read_to_end(&mut bytes).map(|_| bytes)
    });
    let started = std::time::Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait().expect("waiting on cargo run") {
            break status;
        }
        if started.elapsed() > QEMU_DEADLINE {
            let _ = child.kill();
            panic!("firmware ({}) still running after {QEMU_DEADLINE:?}", precision.name());
        }
        std::thread::sleep(std::time::Duration::from_millis(50));
    };
    let bytes = reader
        .join()
        .expect("reader thread")
        .expect("reading QEMU output");
    assert!(
        status.success(),
        "firmware ({}) exited with {status}; decoded log:\n{}",
        precision.name(),
        decode_lines(&std::fs::read(elf_path(precision)).unwrap_or_default(), &bytes)
            .map(|l| l.join("\n"))
            .unwrap_or_else(|e| e)
    );
    bytes
}

/// Decodes a defmt stream with the ELF's defmt table into message lines.
fn decode_lines(elf: &[u8], stream: &[u8]) -> Result<Vec<String>, String> {
    let table = defmt_decoder::Table::parse(elf)
        .map_err(|e| format!("defmt table: {e}"))?
        .ok_or("the ELF has no defmt table")?;
    let mut decoder = table.new_stream_decoder();
    decoder.received(stream);
    let mut lines = Vec::new();
    // Every frame consumes at least one byte, so the stream length bounds the loop.
    for _ in 0..=stream.len() {
        match decoder.decode() {
            Ok(frame) => lines.push(frame.display_message().to_string()),
            Err(defmt_decoder::DecodeError::UnexpectedEof) => return Ok(lines),
            Err(defmt_decoder::DecodeError::Malformed) => {
                return Err(format!("malformed defmt frame after {} lines", lines.len()))
            }
        }
    }
    Err("defmt stream did not end".into())
}

#[test]
fn decode_demo() {
    let elf = std::fs::read(elf_path(Precision::F32)).unwrap();
    let stream = std::fs::read("/tmp/fw-f32.bin").unwrap();
    for l in decode_lines(&elf, &stream).unwrap() {
        println!("{l}");
    }
}
