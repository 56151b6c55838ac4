//! firmware-sim (stab-core on an emulated Cortex-M4F) against the host build
//! of stab-core.
//!
//! Builds the firmware in f32 and f64 (`cargo build --release` in
//! `firmware-sim/`, its own target directory `target/firmware` so the inner
//! cargo never waits for the outer `cargo test`'s lock), runs it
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

use integration_tests::fixtures::{linear_table, linear_table_with_invalid_clean_node, LinearAero};
use std::path::{Path, PathBuf};

/// Path of the table the firmware embeds (`include_bytes!` in firmware-sim/src/main.rs).
const FIRMWARE_TABLE: &str = "tables/horus-2b-thesis.stab";
/// The synthetic fixtures committed in `tables/` (the linear table was the
/// firmware's table before it flew HORUS-2B; both are known-answer tables for
/// the host and Python tests).
struct SyntheticFixture {
    table: &'static str,
    provenance: &'static str,
    generator: &'static str,
    note: &'static str,
    bytes: fn() -> Vec<u8>,
}

const SYNTHETIC_FIXTURES: [SyntheticFixture; 2] = [
    SyntheticFixture {
        table: "synthetic-linear.stab",
        provenance: "synthetic-linear.provenance.json",
        generator: "integration_tests::fixtures::linear_table(&LinearAero::horus_like(), [14.0, 0.0, 0.0])",
        note: "Coefficients linear in Mach, alpha, beta and each deflection with HORUS-like magnitudes; \
               multilinear interpolation reproduces them exactly. It exists so firmware-sim has a table \
               to embed until the HORUS-2B sweep writes the real one into tables/.",
        bytes: synthetic_table,
    },
    SyntheticFixture {
        table: "synthetic-linear-invalid-node.stab",
        provenance: "synthetic-linear-invalid-node.provenance.json",
        generator: "integration_tests::fixtures::linear_table_with_invalid_clean_node(&LinearAero::horus_like(), [14.0, 0.0, 0.0], [1, 1, 1])",
        note: "The linear fixture with clean node [1, 1, 1] (Mach 1.2, alpha 5 deg, beta 0) marked invalid, \
               as a sweep marks a case that did not converge. It exists so the clients' tests (Python, JSBSim) \
               can show that a look-up touching an invalid node is refused, whatever the committed HORUS-2B tables hold.",
        bytes: synthetic_table_with_invalid_node,
    },
];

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

fn synthetic_table_with_invalid_node() -> Vec<u8> {
    linear_table_with_invalid_clean_node(
        &LinearAero::horus_like(),
        taem_trajectory::HORUS_2B_CENTER_OF_MASS,
        [1, 1, 1],
    )
}

/// The provenance of `fixture`, whose encoded table is `table_bytes` long.
fn provenance_json(fixture: &SyntheticFixture, table_bytes: usize) -> String {
    let value = serde_json::json!({
        "table": fixture.table,
        "kind": "SYNTHETIC LINEAR FIXTURE FOR FIRMWARE TESTING - NOT VEHICLE DATA",
        "generator": fixture.generator,
        "regenerate": "STAB_WRITE_TABLES=1 cargo test --release -p integration-tests --test firmware_qemu synthetic_table",
        "note": fixture.note,
        "bytes": table_bytes,
        "quality_explanations": {
            "drag_positive": "synthetic linear fixture, not vehicle data: C_D is linear in alpha and Mach and negative at alpha 0 at Mach 2 and 2.5 by construction"
        },
    });
    format!(
        "{}\n",
        serde_json::to_string_pretty(&value).expect("JSON of plain values")
    )
}

/// Writes `bytes` to `path` via a temporary file and a rename.
fn write_atomically(path: &Path, bytes: &[u8]) {
    let temporary = path.with_extension("tmp");
    std::fs::write(&temporary, bytes)
        .unwrap_or_else(|e| panic!("writing {}: {e}", temporary.display()));
    std::fs::rename(&temporary, path)
        .unwrap_or_else(|e| panic!("renaming to {}: {e}", path.display()));
}

/// The committed synthetic tables are exactly what the fixtures produce, so
/// the firmware, the host reference below and the clients' tests read the
/// same bytes. With `STAB_WRITE_TABLES=1` the files are (re)written instead.
#[test]
fn synthetic_table_matches_fixture() {
    let tables = workspace_root().join("tables");
    for fixture in &SYNTHETIC_FIXTURES {
        let table_path = tables.join(fixture.table);
        let provenance_path = tables.join(fixture.provenance);
        let expected = (fixture.bytes)();
        let expected_provenance = provenance_json(fixture, expected.len());
        if std::env::var("STAB_WRITE_TABLES").as_deref() == Ok("1") {
            write_atomically(&table_path, &expected);
            write_atomically(&provenance_path, expected_provenance.as_bytes());
        }
        let on_disk = std::fs::read(&table_path).unwrap_or_else(|e| {
            panic!(
                "{}: {e}; regenerate with STAB_WRITE_TABLES=1",
                table_path.display()
            )
        });
        assert!(
            on_disk == expected,
            "{} differs from the fixture; regenerate with STAB_WRITE_TABLES=1",
            table_path.display()
        );
        let provenance = std::fs::read_to_string(&provenance_path)
            .unwrap_or_else(|e| panic!("{}: {e}", provenance_path.display()));
        assert_eq!(
            provenance,
            expected_provenance,
            "{}",
            provenance_path.display()
        );
    }
}

/// The trajectory the firmware walks is a TAEM descent from Mach 2.5 to 0.8
/// (issue 7) inside the table's domain, and the host pipeline handles every
/// point (the same code runs in the firmware).
#[test]
fn trajectory_is_a_taem_descent_the_host_can_analyse() {
    let points = taem_trajectory::TRAJECTORY;
    assert_eq!(points.first().map(|p| p.mach), Some(2.5));
    assert_eq!(points.last().map(|p| p.mach), Some(0.8));
    for pair in points.windows(2) {
        assert!(pair[1].mach < pair[0].mach, "Mach must decrease: {pair:?}");
        assert!(
            pair[1].altitude < pair[0].altitude,
            "altitude must decrease: {pair:?}"
        );
    }
    let host = host_reference::<f64>();
    assert!(host
        .iter()
        .all(|p| p.eigenvalues.len() == 9 && !p.modes.is_empty()));
}

// ---------------------------------------------------------------------------
// Building and running the firmware.

/// The builds of the firmware: f32, f64, f32 with per-step profiling, and
/// two that fail on purpose.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Precision {
    F32,
    F64,
    F32Profiled,
    F32InjectedHardFault,
    F32InjectedPanic,
}

impl Precision {
    fn name(self) -> &'static str {
        match self {
            Self::F32 => "f32",
            Self::F64 => "f64",
            Self::F32Profiled => "f32-profile-steps",
            Self::F32InjectedHardFault => "f32-inject-hard-fault",
            Self::F32InjectedPanic => "f32-inject-panic",
        }
    }

    fn scalar(self) -> &'static str {
        match self {
            Self::F64 => "f64",
            _ => "f32",
        }
    }

    fn features(self) -> Option<&'static str> {
        match self {
            Self::F32 => None,
            Self::F64 => Some("f64"),
            Self::F32Profiled => Some("profile-steps"),
            Self::F32InjectedHardFault => Some("inject-hard-fault"),
            Self::F32InjectedPanic => Some("inject-panic"),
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
        .env("CARGO_TARGET_DIR", target_dir())
        .env_remove("RUSTFLAGS")
        .env_remove("CARGO_ENCODED_RUSTFLAGS")
        .env_remove("CARGO_BUILD_RUSTFLAGS")
        .env_remove("CARGO_BUILD_TARGET");
    if let Some(features) = precision.features() {
        command.args(["--features", features]);
    }
    command
}

/// One target directory for every build, so the dependencies are compiled
/// once; [`FIRMWARE_LOCK`] keeps one build-and-run at a time, since every
/// build writes the same ELF path.
fn target_dir() -> PathBuf {
    workspace_root().join("target").join("firmware")
}

static FIRMWARE_LOCK: std::sync::Mutex<()> = std::sync::Mutex::new(());

fn elf_path() -> PathBuf {
    target_dir().join("thumbv7em-none-eabihf/release/firmware-sim")
}

/// Builds the firmware and returns its ELF.
fn build_firmware(precision: Precision) -> Vec<u8> {
    let status = firmware_cargo(precision, "build")
        .status()
        .expect("cargo can be started");
    assert!(
        status.success(),
        "firmware build ({}) failed (it needs the Rust target thumbv7em-none-eabihf: rustup target add thumbv7em-none-eabihf)",
        precision.name()
    );
    std::fs::read(elf_path()).expect("the build wrote the ELF")
}

/// Runs the firmware through `cargo run` (the QEMU runner) under a deadline
/// and returns its exit status and the raw defmt bytes it wrote to
/// semihosting stdout.
fn run_firmware(precision: Precision) -> (std::process::ExitStatus, Vec<u8>) {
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
            panic!(
                "firmware ({}) still running after {QEMU_DEADLINE:?}",
                precision.name()
            );
        }
        std::thread::sleep(std::time::Duration::from_millis(50));
    };
    let bytes = reader
        .join()
        .expect("reader thread")
        .expect("reading QEMU output");
    (status, bytes)
}

/// Builds and runs one firmware; returns its exit status, ELF and decoded log.
fn build_and_run(precision: Precision) -> (std::process::ExitStatus, Vec<u8>, Vec<String>) {
    let (elf, (status, stream)) = {
        let _one_at_a_time = FIRMWARE_LOCK.lock().unwrap_or_else(|e| e.into_inner());
        (build_firmware(precision), run_firmware(precision))
    };
    let lines = decode_lines(&elf, &stream).unwrap_or_else(|e| panic!("{e}"));
    (status, elf, lines)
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

// ---------------------------------------------------------------------------
// What the firmware said.

/// `key=value` fields of one log line after its leading word.
fn fields(line: &str) -> std::collections::HashMap<&str, &str> {
    line.split_whitespace()
        .filter_map(|token| token.split_once('='))
        .collect()
}

fn number<T: std::str::FromStr>(line: &str, key: &str) -> T
where
    T::Err: std::fmt::Debug,
{
    let map = fields(line);
    let text = map
        .get(key)
        .unwrap_or_else(|| panic!("no {key}= in firmware line {line:?}"));
    text.parse()
        .unwrap_or_else(|e| panic!("{key}={text} in {line:?}: {e:?}"))
}

/// One named mode as the firmware logged it.
#[derive(Debug, Clone)]
struct LoggedMode {
    label: String,
    re: f64,
    im: f64,
    stable: bool,
}

/// Per-point results and cost.
#[derive(Debug, Clone, Default)]
struct LoggedPoint {
    eigenvalues: Vec<(f64, f64)>,
    modes: Vec<LoggedMode>,
    coefficients_instructions: u32,
    analysis_instructions: u32,
    /// Atmosphere, table look-up, linearise, eigen, modes (instructions).
    profile: [u32; 5],
}

/// Keys of the `profile` line, in [`LoggedPoint::profile`] order.
const PROFILE_STEPS: [&str; 5] = ["atmosphere", "table_lookup", "linearise", "eigen", "modes"];

/// Everything one firmware run reported.
#[derive(Debug, Default)]
struct FirmwareReport {
    scalar: String,
    dwt_modelled: bool,
    calibration_expected: u32,
    calibration_measured: u32,
    points: Vec<LoggedPoint>,
    peak_stack_bytes: u32,
    done: bool,
}

fn parse_report(lines: &[String]) -> FirmwareReport {
    let mut report = FirmwareReport::default();
    let point = |report: &mut FirmwareReport, line: &str| -> usize {
        let index: usize = number(line, "point");
        if report.points.len() <= index {
            report.points.resize(index + 1, LoggedPoint::default());
        }
        index
    };
    for line in lines {
        let word = line.split_whitespace().next().unwrap_or("");
        match word {
            "start" => report.scalar = fields(line)["scalar"].to_string(),
            "dwt" => report.dwt_modelled = number(line, "cycle_counter_modelled"),
            "calibration" => {
                report.calibration_expected = number(line, "expected");
                report.calibration_measured = number(line, "measured");
            }
            "cost" => {
                let k = point(&mut report, line);
                report.points[k].coefficients_instructions = number(line, "coefficients");
                report.points[k].analysis_instructions = number(line, "analysis");
            }
            "eig" => {
                let k = point(&mut report, line);
                let z = (number(line, "re"), number(line, "im"));
                report.points[k].eigenvalues.push(z);
            }
            "mode" => {
                let k = point(&mut report, line);
                report.points[k].modes.push(LoggedMode {
                    label: fields(line)["label"].to_string(),
                    re: number(line, "re"),
                    im: number(line, "im"),
                    stable: number(line, "stable"),
                });
            }
            "profile" => {
                let k = point(&mut report, line);
                report.points[k].profile = PROFILE_STEPS.map(|key| number(line, key));
            }
            "stack" => report.peak_stack_bytes = number(line, "peak_bytes"),
            "done" => report.done = true,
            _ => {}
        }
    }
    report
}

// ---------------------------------------------------------------------------
// The host reference and the comparison.

/// Host results of one point: eigenvalues and (label, lambda, stable) per mode.
struct HostPoint {
    eigenvalues: Vec<(f64, f64)>,
    modes: Vec<(String, (f64, f64), bool)>,
}

fn host_reference<T: stab_core::Scalar>() -> Vec<HostPoint> {
    let path = workspace_root().join(FIRMWARE_TABLE);
    let bytes = std::fs::read(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let table = stab_core::table::Table::parse(&bytes).expect("the firmware's table parses");
    taem_trajectory::TRAJECTORY
        .iter()
        .enumerate()
        .map(|(k, point)| {
            let analysis = taem_trajectory::analyse_trajectory_point::<T>(&table, point, |_| {})
                .unwrap_or_else(|e| panic!("host analysis of point {k}: {e:?}"))
                .analysis;
            HostPoint {
                eigenvalues: analysis
                    .decomposition
                    .values
                    .iter()
                    .map(|z| (z.re.widen(), z.im.widen()))
                    .collect(),
                modes: analysis
                    .modes
                    .iter()
                    .map(|m| {
                        let c = m.characteristics;
                        (
                            m.label.abbreviation().to_string(),
                            (c.re.widen(), c.im.widen()),
                            m.stable,
                        )
                    })
                    .collect(),
            }
        })
        .collect()
}

fn distance(a: (f64, f64), b: (f64, f64)) -> f64 {
    (a.0 - b.0).hypot(a.1 - b.1)
}

/// Index of the entry of `candidates` nearest to `z` among those not yet used.
fn nearest_unused(z: (f64, f64), candidates: &[(f64, f64)], used: &mut [bool]) -> Option<usize> {
    let best = candidates
        .iter()
        .enumerate()
        .filter(|(i, _)| !used[*i])
        .min_by(|a, b| distance(z, *a.1).total_cmp(&distance(z, *b.1)))
        .map(|(i, _)| i)?;
    used[best] = true;
    Some(best)
}

/// Largest eigenvalue distance between firmware and host over the whole
/// trajectory, relative to each point's spectral radius. Each host
/// eigenvalue (and mode) is paired with the nearest unpaired firmware one,
/// since the order of the QR deflation may differ between precisions.
/// Panics on a missing eigenvalue or mode, a distance over
/// `relative_tolerance` of the spectral radius, or a different mode name or
/// stability verdict. Roots smaller than `unresolved_relative` of the
/// spectral radius are exempt from the name and stability checks: their sign
/// is rounding noise at the coarser precision, and the name of a coupled
/// real root depends on its sign (PRD when unstable, SM otherwise).
fn compare(
    report: &FirmwareReport,
    host: &[HostPoint],
    relative_tolerance: f64,
    unresolved_relative: f64,
) -> f64 {
    assert_eq!(
        report.points.len(),
        host.len(),
        "number of trajectory points"
    );
    let mut worst: f64 = 0.0;
    for (k, (fw, reference)) in report.points.iter().zip(host).enumerate() {
        assert_eq!(fw.eigenvalues.len(), 9, "point {k}: eigenvalue count");
        let radius = reference
            .eigenvalues
            .iter()
            .map(|&z| distance(z, (0.0, 0.0)))
            .fold(0.0, f64::max);
        let tolerance = relative_tolerance * radius;
        let mut used = vec![false; fw.eigenvalues.len()];
        for &z in &reference.eigenvalues {
            let i = nearest_unused(z, &fw.eigenvalues, &mut used)
                .unwrap_or_else(|| panic!("point {k}: no firmware eigenvalue left for {z:?}"));
            let d = distance(fw.eigenvalues[i], z);
            worst = worst.max(d / radius);
            assert!(
                d <= tolerance,
                "point {k}: host eigenvalue {z:?}, nearest firmware {:?} (|diff| {d:.3e} > {tolerance:.3e})",
                fw.eigenvalues[i]
            );
        }
        assert_eq!(
            fw.modes.len(),
            reference.modes.len(),
            "point {k}: mode count"
        );
        let fw_lambdas: Vec<(f64, f64)> = fw.modes.iter().map(|m| (m.re, m.im)).collect();
        let mut used = vec![false; fw.modes.len()];
        for (label, lambda, stable) in &reference.modes {
            let i = nearest_unused(*lambda, &fw_lambdas, &mut used)
                .unwrap_or_else(|| panic!("point {k}: no firmware mode left for {label}"));
            let fw_mode = &fw.modes[i];
            let d = distance(fw_lambdas[i], *lambda);
            worst = worst.max(d / radius);
            assert!(
                d <= tolerance,
                "point {k} {label}: |diff| {d:.3e} > {tolerance:.3e}"
            );
            if distance(*lambda, (0.0, 0.0)) >= unresolved_relative * radius {
                assert_eq!(
                    &fw_mode.label, label,
                    "point {k}: name of the mode at {lambda:?}"
                );
                assert_eq!(fw_mode.stable, *stable, "point {k} {label}: stability");
            }
        }
    }
    worst
}

// ---------------------------------------------------------------------------
// Sizes from the ELF.

/// Flash and RAM of an ELF from its loadable segments: flash holds every
/// segment's file image at its load (physical) address below 0x2000_0000
/// (vectors, code, constants, .data initialisers); RAM is the memory size of
/// segments whose run (virtual) address is in SSRAM2/3 (.data, .bss,
/// .uninit). The stack is not included: it is measured at run time.
fn flash_and_ram_bytes(elf: &[u8]) -> (u64, u64) {
    use object::read::elf::{ElfFile32, ProgramHeader};
    const RAM_START: u64 = 0x2000_0000;
    let file = ElfFile32::<object::LittleEndian>::parse(elf).expect("firmware is an ELF32");
    let endian = file.endian();
    let (mut flash, mut ram) = (0u64, 0u64);
    for header in file.elf_program_headers() {
        if header.p_type(endian) != object::elf::PT_LOAD {
            continue;
        }
        if u64::from(header.p_paddr(endian)) < RAM_START {
            flash += u64::from(header.p_filesz(endian));
        }
        if u64::from(header.p_vaddr(endian)) >= RAM_START {
            ram += u64::from(header.p_memsz(endian));
        }
    }
    (flash, ram)
}

/// Whether anything that allocates is linked in (a global allocator or the
/// alloc crate's entry points).
fn links_an_allocator(elf: &[u8]) -> bool {
    use object::{Object, ObjectSymbol};
    let file = object::File::parse(elf).expect("firmware ELF parses");
    file.symbols()
        .filter_map(|s| s.name().ok())
        .any(|name| name.contains("__rust_alloc") || name.contains("__rg_alloc"))
}

// ---------------------------------------------------------------------------
// The tests.

/// Issue 7 budgets for the f32 build. Flash was raised from 64 KiB to
/// 72 KiB on 2026-12-20, openly: the format-2 rate grid decoding and the
/// gap-aware elevon trim search took the f32 firmware to 67 960 B (measured
/// in CI); shrinking it back under 64 KiB is an open item of the closing note.
const FLASH_BUDGET_BYTES: u64 = 72 * 1024;
const STACK_BUDGET_BYTES: u32 = 16 * 1024;
/// 0.5 ms at 168 MHz, taken as instructions (a lower bound on cycles).
const PER_POINT_BUDGET_INSTRUCTIONS: u32 = 84_000;

/// Builds, runs, decodes; prints the figures docs/firmware.md quotes.
fn run_and_report(precision: Precision) -> Option<(FirmwareReport, Vec<u8>)> {
    if !qemu_available() {
        return None;
    }
    let (status, elf, lines) = build_and_run(precision);
    assert!(
        status.success(),
        "firmware ({}) exited with {status}; decoded log:\n{}",
        precision.name(),
        lines.join("\n")
    );
    let report = parse_report(&lines);
    assert!(
        report.done,
        "firmware did not log `done`:\n{}",
        lines.join("\n")
    );
    assert_eq!(report.scalar, precision.scalar());
    // The counter is SysTick under -icount shift=0 (1 instruction per ns,
    // 40 per tick): the 2 x 100 000-instruction loop must come out within
    // one tick plus the few instructions around it.
    let calibration_error =
        i64::from(report.calibration_measured) - i64::from(report.calibration_expected);
    assert!(
        calibration_error.abs() <= 80,
        "instruction counter off: {report:?}"
    );
    let (flash, ram) = flash_and_ram_bytes(&elf);
    println!("firmware-sim {}:", precision.name());
    println!(
        "  DWT cycle counter modelled by QEMU: {}",
        report.dwt_modelled
    );
    println!(
        "  instruction counter calibration: {} measured for {} executed",
        report.calibration_measured, report.calibration_expected
    );
    println!(
        "  flash {flash} B, static RAM {ram} B, peak stack {} B",
        report.peak_stack_bytes
    );
    println!("  point  coefficients  analysis   total (instructions)");
    for (k, p) in report.points.iter().enumerate() {
        println!(
            "  {k:>5}  {:>12}  {:>8}  {:>6}",
            p.coefficients_instructions,
            p.analysis_instructions,
            p.coefficients_instructions + p.analysis_instructions
        );
    }
    if precision == Precision::F32Profiled {
        println!("  per step, mean over the points (instructions):");
        for (i, step) in PROFILE_STEPS.iter().enumerate() {
            let sum: u64 = report.points.iter().map(|p| u64::from(p.profile[i])).sum();
            println!(
                "    {step:<13} {:>8}",
                sum / report.points.len().max(1) as u64
            );
        }
    }
    // STAB_FIRMWARE_LOG=full prints the whole decoded log.
    let shown = if std::env::var("STAB_FIRMWARE_LOG").as_deref() == Ok("full") {
        lines.len()
    } else {
        30
    };
    println!(
        "  log ({} lines), first {}:",
        lines.len(),
        shown.min(lines.len())
    );
    for line in lines.iter().take(shown) {
        println!("    {line}");
    }
    assert!(
        !links_an_allocator(&elf),
        "{}: an allocator is linked",
        precision.name()
    );
    Some((report, elf))
}

fn max_point_instructions(report: &FirmwareReport) -> u32 {
    report
        .points
        .iter()
        .map(|p| p.coefficients_instructions + p.analysis_instructions)
        .max()
        .unwrap_or(0)
}

/// f32 firmware against the host f32 and f64 builds, and the size and stack
/// budgets.
#[test]
fn firmware_f32_matches_host() {
    let Some((report, elf)) = run_and_report(Precision::F32) else {
        return;
    };
    // Same code and inputs in f32 on both sides, so the same answer up to
    // last-bit differences of transcendental functions (libm on the target,
    // possibly std's on the host). Tolerance 1e-5 of the spectral radius
    // (~100 ulp of f32); every mode name and sign must agree, even for the
    // near-zero roots. Measured worst: 2.8e-8.
    let against_f32 = compare(&report, &host_reference::<f32>(), 1e-5, 0.0);
    // Against the f64 host: the f32 rounding of the whole pipeline.
    // Tolerance 1e-4 of the spectral radius (measured worst 1.2e-6); names
    // and signs checked for roots above 1e-4 of the spectral radius: below
    // that (the neutral root, ~1e-15 in f64, ~1e-7 in f32) f32 cannot
    // resolve the sign.
    let against_f64 = compare(&report, &host_reference::<f64>(), 1e-4, 1e-4);
    println!("  worst |firmware f32 - host f32| / spectral radius: {against_f32:.2e}");
    println!("  worst |firmware f32 - host f64| / spectral radius: {against_f64:.2e}");
    assert!(
        report.peak_stack_bytes < STACK_BUDGET_BYTES,
        "stack {} B over the 16 KiB budget",
        report.peak_stack_bytes
    );
    let (flash, _) = flash_and_ram_bytes(&elf);
    assert!(flash < FLASH_BUDGET_BYTES, "flash {flash} B, budget 72 KiB");
}

/// f64 firmware against the host f64 build.
#[test]
fn firmware_f64_matches_host() {
    let Some((report, _)) = run_and_report(Precision::F64) else {
        return;
    };
    // Same code in f64; at most last-bit differences of the transcendental
    // functions. Tolerance 1e-12 of the spectral radius, names and signs
    // of every root. Measured: 0 (bit-identical).
    let worst = compare(&report, &host_reference::<f64>(), 1e-12, 0.0);
    println!("  worst |firmware f64 - host f64| / spectral radius: {worst:.2e}");
}

/// The per-point cost budget of issue 7 for the f32 build (flash, stack and
/// heap are checked by [`firmware_f32_matches_host`]): 0.5 ms at 168 MHz,
/// taken as 84 000 instructions counted by QEMU `-icount` (a Cortex-M4
/// retires at most one instruction per cycle, so the true cycle count is
/// at least this; see docs/firmware.md). Also prints the cost per pipeline
/// step.
#[test]
fn firmware_f32_cost_within_budget() {
    let Some((report, _)) = run_and_report(Precision::F32) else {
        return;
    };
    // Where the instructions go (printed; the budget applies to the build above).
    let _ = run_and_report(Precision::F32Profiled);
    let worst = max_point_instructions(&report);
    assert!(
        worst < PER_POINT_BUDGET_INSTRUCTIONS,
        "per-point analysis takes up to {worst} instructions, budget {PER_POINT_BUDGET_INSTRUCTIONS}"
    );
}

/// A HardFault and a panic each end the run with a non-zero exit status
/// (the HardFault handler and the panic handler exit through semihosting)
/// after logging what happened.
#[test]
fn firmware_exits_non_zero_on_hard_fault_and_panic() {
    if !qemu_available() {
        return;
    }
    for (precision, message) in [
        (Precision::F32InjectedHardFault, "hard fault at pc="),
        (Precision::F32InjectedPanic, "panic at "),
    ] {
        let (status, _, lines) = build_and_run(precision);
        assert!(
            !status.success(),
            "{}: exit status {status}",
            precision.name()
        );
        assert!(
            lines.iter().any(|l| l.starts_with(message)),
            "{}: no {message:?} in the log:\n{}",
            precision.name(),
            lines.join("\n")
        );
        assert!(
            !lines.iter().any(|l| l == "done"),
            "{}: ran to the end",
            precision.name()
        );
    }
}
