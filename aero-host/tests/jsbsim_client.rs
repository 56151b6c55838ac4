//! The exported HORUS-2B aircraft in the real JSBSim (peer code: the `jsbsim`
//! Python package, pinned below, installed from PyPI into a venv under
//! CARGO_TARGET_TMPDIR). `aero-host export` writes the aircraft from the
//! committed coarse table; JSBSim loads it, is put at four states (Mach 1.2,
//! 1.5, 2.0 with sideslip and deflected surfaces, and one outside the table)
//! and reports its own coefficients, forces and moments. Each must equal
//! stab-core's evaluation of the same table at the state JSBSim reports.
//!
//! Tolerance 1e-6 on every coefficient (issue #21): both sides interpolate
//! the same nodes multilinearly; they differ only by the f32 node value
//! against its shortest decimal read as f64 (relative ~1e-8) and by unit
//! conversions inside JSBSim (relative ~1e-15).
//!
//! Without Python, venv or PyPI the test fails with the reason: it never
//! skips.

use aero_host::exports::{jsbsim_damping_name, JSBSIM_RATE_CLAMPED};
use serde_json::{json, Value};
use stab_core::coefficients::{body_force, evaluate_derivatives, transfer_set, MomentReference};
use stab_core::table::{
    encode, encoded_len, CoefficientSet, ControlSurface, Deflections, DomainPolicy, GridAxes,
    GridId, GridSpec, Query, RateDerivativeSet, RateGridSpec, Table, TableSpec,
};
use std::path::{Path, PathBuf};
use std::process::Command;

/// The JSBSim release the test pins (1.3.x is the current series).
const JSBSIM_VERSION: &str = "1.3.3";
/// Issue #21's tolerance on coefficients.
const TOLERANCE: f64 = 1e-6;
/// A centre of mass away from the table's moment reference (thesis 7.3.3:
/// 61 % of 23 m), so that JSBSim's AERORP-to-CG transfer is exercised.
const CENTER_OF_MASS: [f64; 3] = [14.03, 0.0, -0.2];

fn repo_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn run(command: &mut Command, what: &str) -> String {
    let output = command
        .output()
        .unwrap_or_else(|e| panic!("{what}: cannot start {command:?}: {e}"));
    assert!(
        output.status.success(),
        "{what} failed ({}):\nstdout:\n{}\nstderr:\n{}",
        output.status,
        String::from_utf8_lossy(&output.stdout),
        String::from_utf8_lossy(&output.stderr)
    );
    String::from_utf8_lossy(&output.stdout).into_owned()
}

/// A venv with the pinned jsbsim, made once per target directory (and once
/// per test run: the tests of this file share it).
fn jsbsim_python() -> PathBuf {
    static PYTHON: std::sync::OnceLock<PathBuf> = std::sync::OnceLock::new();
    PYTHON.get_or_init(make_jsbsim_venv).clone()
}

fn make_jsbsim_venv() -> PathBuf {
    let venv = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("jsbsim-venv-{JSBSIM_VERSION}"));
    let python = venv.join("bin").join("python");
    let installed = Command::new(&python)
        .args(["-c", "import jsbsim; print(jsbsim.__version__)"])
        .output()
        .is_ok_and(|o| {
            o.status.success() && String::from_utf8_lossy(&o.stdout).trim() == JSBSIM_VERSION
        });
    if !installed {
        run(
            Command::new("python3")
                .arg("-m")
                .arg("venv")
                .arg("--clear")
                .arg(&venv),
            "creating the Python venv for JSBSim (python3 -m venv)",
        );
        run(
            Command::new(&python).args([
                "-m",
                "pip",
                "install",
                "--quiet",
                "--disable-pip-version-check",
                &format!("jsbsim=={JSBSIM_VERSION}"),
            ]),
            &format!("pip install jsbsim=={JSBSIM_VERSION} from PyPI (is PyPI reachable?)"),
        );
    }
    python
}

/// The committed coarse table and its provenance (the exports read the plan
/// and the per-case statistics from it).
fn coarse_table() -> (PathBuf, PathBuf) {
    let tables = repo_root().join("tables");
    (
        tables.join("horus-2b-thesis.stab"),
        tables.join("horus-2b-thesis.provenance.json"),
    )
}

fn export_aircraft(table: &Path, provenance: &Path, out: &Path) {
    let _ = std::fs::remove_dir_all(out);
    let com = CENTER_OF_MASS.map(|v| v.to_string()).join(",");
    run(
        Command::new(env!("CARGO_BIN_EXE_aero-host"))
            .arg("export")
            .arg(table)
            .arg("--provenance")
            .arg(provenance)
            .arg("--out")
            .arg(out)
            .arg(format!("--center-of-mass={com}")),
        "aero-host export",
    );
}

/// JSBSim initial conditions: three in the table (Mach 1.2, 1.5, 2.0, all
/// with sideslip and deflected surfaces) and one beyond its alpha and beta
/// range, where both sides clamp and flag.
fn states() -> Value {
    json!([
        {"mach": 1.2, "alpha_deg": 8.0, "beta_deg": 1.5, "altitude_m": 12000.0,
         "deflections_deg": {"fcs/left-elevon-pos-deg": -10.0, "fcs/right-elevon-pos-deg": -6.0,
                             "fcs/bodyflap-pos-deg": -10.0}},
        {"mach": 1.5, "alpha_deg": 12.0, "beta_deg": -1.0, "altitude_m": 16000.0,
         "deflections_deg": {"fcs/left-elevon-pos-deg": -16.0, "fcs/right-elevon-pos-deg": -16.0,
                             "fcs/rudder-pos-deg": 3.0}},
        {"mach": 2.0, "alpha_deg": 10.0, "beta_deg": 0.5, "altitude_m": 20000.0,
         "deflections_deg": {"fcs/right-elevon-pos-deg": 4.0, "fcs/bodyflap-pos-deg": -20.0}},
        {"mach": 1.5, "alpha_deg": 18.0, "beta_deg": 3.0, "altitude_m": 16000.0,
         "deflections_deg": {"fcs/rudder-pos-deg": -2.0}}
    ])
}

fn number(state: &Value, key: &str) -> f64 {
    state[key]
        .as_f64()
        .unwrap_or_else(|| panic!("JSBSim output lacks {key}: {state}"))
}

fn close(what: &str, jsbsim: f64, stab: f64) {
    assert!(
        (jsbsim - stab).abs() <= TOLERANCE,
        "{what}: JSBSim {jsbsim} vs stab-core {stab} (difference {:e})",
        jsbsim - stab
    );
}

/// The largest |JSBSim - stab-core| over one state's 18 compared numbers.
fn compare_state(table: &Table<'_>, index: usize, s: &Value) -> f64 {
    let deg = |key: &str| number(s, key).to_radians();
    let query = Query {
        mach: number(s, "velocities/mach"),
        alpha: number(s, "aero/alpha-rad"),
        beta: number(s, "aero/beta-rad"),
        deflections: Deflections {
            body_flap: deg("fcs/bodyflap-pos-deg"),
            elevon_left: deg("fcs/left-elevon-pos-deg"),
            elevon_right: deg("fcs/right-elevon-pos-deg"),
            rudder: deg("fcs/rudder-pos-deg"),
        },
    };
    let policy = DomainPolicy::ClampAndFlag;
    let at_reference = table
        .evaluate(&query, policy)
        .expect("stab-core evaluation");
    let (_, at_com) = evaluate_derivatives(
        table,
        &query,
        policy,
        MomentReference::CenterOfMass(CENTER_OF_MASS),
    )
    .expect("stab-core evaluation about the CoM");
    let mut worst = 0.0f64;
    let mut check = |what: String, jsbsim: f64, stab: f64| {
        close(&format!("state {index}: {what}"), jsbsim, stab);
        worst = worst.max((jsbsim - stab).abs());
    };
    // The table lookups JSBSim summed (moments about the AERORP).
    let v = at_reference.value;
    for (name, stab) in [
        ("CD", v.drag),
        ("CS", v.side),
        ("CL", v.lift),
        ("Cl", v.roll),
        ("Cm", v.pitch),
        ("Cn", v.yaw),
    ] {
        check(
            format!("aero/coefficient/{name}"),
            number(s, &format!("aero/coefficient/{name}")),
            stab,
        );
    }
    // What JSBSim applies: body forces and moments about the CG.
    let q_s = number(s, "aero/qbar-psf") * number(s, "metrics/Sw-sqft");
    let [cx, cy, cz] = body_force(&v, query.alpha, query.beta);
    for (axis, stab) in [("x", cx), ("y", cy), ("z", cz)] {
        let force = number(s, &format!("forces/fb{axis}-aero-lbs"));
        check(format!("body force {axis} / (qbar S)"), force / q_s, stab);
    }
    let (b, c) = (number(s, "metrics/bw-ft"), number(s, "metrics/cbarw-ft"));
    let m = at_com.value;
    for (axis, length, stab) in [("l", b, m.roll), ("m", c, m.pitch), ("n", b, m.yaw)] {
        let moment = number(s, &format!("moments/{axis}-aero-lbsft"));
        check(
            format!("moment {axis} about the CG / (qbar S length)"),
            moment / (q_s * length),
            stab,
        );
    }
    let flagged = number(s, "aero/stab/out-of-domain");
    assert_eq!(
        flagged == 1.0,
        at_reference.flags.any(),
        "state {index}: JSBSim out-of-domain flag {flagged}, stab-core flags {:?}",
        at_reference.flags
    );
    assert_eq!(number(s, "aero/stab/invalid-node-weight"), 0.0);
    worst
}

/// Exports `table` (with its `provenance`) into a work directory named by
/// `label`, runs the JSBSim script on `states` and returns JSBSim's report.
fn jsbsim_report(label: &str, table: &Path, provenance: &Path, states: Value) -> Value {
    let python = jsbsim_python();
    let work = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("jsbsim-client-{label}"));
    let exports = work.join("exports");
    export_aircraft(table, provenance, &exports);
    let job = json!({
        "aircraft_path": exports.join("jsbsim/aircraft"),
        "model": "horus-2b-thesis",
        "fly_seconds": 5.0,
        "states": states,
    });
    let job_path = work.join("job.json");
    std::fs::write(&job_path, job.to_string()).unwrap();
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/jsbsim_states.py");
    let stdout = run(
        Command::new(&python).arg(&script).arg(&job_path),
        "JSBSim script",
    );
    // JSBSim prints its banner on stdout before the JSON document.
    let start = stdout.find("{\"jsbsim_version\"").expect("JSON on stdout");
    let report: Value = serde_json::from_str(&stdout[start..]).expect("JSBSim report JSON");
    assert_eq!(report["jsbsim_version"], JSBSIM_VERSION);
    report
}

#[test]
fn jsbsim_flies_the_exported_aircraft_with_stab_core_coefficients() {
    let (table_path, provenance) = coarse_table();
    let report = jsbsim_report("coarse", &table_path, &provenance, states());
    let bytes = std::fs::read(&table_path).unwrap();
    let table = Table::parse(&bytes).unwrap();
    let reported = report["states"].as_array().expect("states");
    assert_eq!(reported.len(), 4);
    let mut worst = 0.0f64;
    for (index, state) in reported.iter().enumerate() {
        worst = worst.max(compare_state(&table, index, state));
    }
    for (index, expect_flag) in [(0, 0.0), (1, 0.0), (3, 1.0)] {
        assert_eq!(
            number(&reported[index], "aero/stab/out-of-domain"),
            expect_flag,
            "state {index}"
        );
    }
    eprintln!("largest |JSBSim - stab-core| over 4 states x 18 numbers: {worst:e}");

    // It flies: five seconds of gliding from the Mach 1.2 state stay finite.
    let flight = &report["flight"];
    assert_eq!(flight["finite"], true, "{flight}");
    assert!(number(flight, "time_s") >= 5.0, "{flight}");
    assert!(number(flight, "steps") > 0.0, "{flight}");
}

/// A table with an invalid node (a case that did not converge), which
/// JSBSim holds as 0: the committed coarse table with its clean node Mach
/// 1.2, alpha 5 deg, beta 2 deg marked invalid. A state whose cell touches it
/// (Mach 1.2, alpha 8 deg, beta 1 deg) must raise
/// `aero/stab/invalid-node-weight` where stab-core refuses the lookup; a
/// state whose cells are all valid must match stab-core as above.
#[test]
fn jsbsim_flags_lookups_that_touch_invalid_nodes() {
    let work = Path::new(env!("CARGO_TARGET_TMPDIR")).join("jsbsim-invalid-node");
    let _ = std::fs::remove_dir_all(&work);
    std::fs::create_dir_all(&work).unwrap();
    let table_path = work.join("invalid-node.stab");
    write_table_variant(&table_path, None, Some((1.2, 5.0, 2.0)));
    let (_, provenance) = coarse_table();
    let report = jsbsim_report(
        "invalid-node",
        &table_path,
        &provenance,
        json!([
            {"mach": 1.97, "alpha_deg": 8.0, "beta_deg": 1.0, "altitude_m": 20000.0,
             "deflections_deg": {"fcs/left-elevon-pos-deg": 2.0, "fcs/right-elevon-pos-deg": 3.0}},
            {"mach": 1.2, "alpha_deg": 8.0, "beta_deg": 1.0, "altitude_m": 12000.0,
             "deflections_deg": {}}
        ]),
    );
    let bytes = std::fs::read(&table_path).unwrap();
    let table = Table::parse(&bytes).unwrap();
    let reported = report["states"].as_array().expect("states");
    compare_state(&table, 0, &reported[0]);
    let touching = &reported[1];
    let weight = number(touching, "aero/stab/invalid-node-weight");
    assert!(weight > 0.01, "invalid-node weight {weight}");
    let query = Query {
        mach: number(touching, "velocities/mach"),
        alpha: number(touching, "aero/alpha-rad"),
        beta: number(touching, "aero/beta-rad"),
        deflections: Deflections::default(),
    };
    let refused = table.evaluate(&query, DomainPolicy::ClampAndFlag);
    assert!(
        matches!(
            refused,
            Err(stab_core::table::TableError::InvalidCell { .. })
        ),
        "stab-core must refuse the lookup: {refused:?}"
    );
}

/// One static grid of a decoded table as owned encoder input.
struct OwnedGrid {
    axes: [Vec<f64>; 3],
    values: Vec<CoefficientSet<f32>>,
    valid: Vec<bool>,
    sigma: Option<Vec<CoefficientSet<f32>>>,
}

impl OwnedGrid {
    fn read(table: &Table<'_>, grid: GridId, axes: GridAxes<'_>) -> Self {
        let axes = axes.as_array().map(|a| a.iter().collect::<Vec<f64>>());
        let (mut values, mut valid, mut sigma) = (Vec::new(), Vec::new(), Vec::new());
        for i in 0..axes[0].len() {
            for j in 0..axes[1].len() {
                for k in 0..axes[2].len() {
                    let node = table.node_values(grid, [i, j, k]).unwrap();
                    valid.push(node.is_some());
                    values.push(node.unwrap_or_default());
                    sigma.push(table.node_sigma(grid, [i, j, k]).unwrap());
                }
            }
        }
        let sigma = sigma
            .iter()
            .all(Option::is_some)
            .then(|| sigma.into_iter().flatten().collect());
        Self {
            axes,
            values,
            valid,
            sigma,
        }
    }

    fn spec(&self) -> GridSpec<'_> {
        GridSpec {
            mach: &self.axes[0],
            alpha: &self.axes[1],
            beta_or_deflection: &self.axes[2],
            values: &self.values,
            valid: &self.valid,
            sigma: self.sigma.as_deref(),
        }
    }
}

/// Test rate derivatives at rate node (`i`, `j`): signs and sizes of a
/// slender lifting body (damping negative, cross terms smaller), varied
/// with both indices so that JSBSim's interpolation over the rate grid is
/// exercised. They are test data, not HORUS-2B results: the reference of
/// the test is stab-core's evaluation of the same table.
fn test_rate_node(i: usize, j: usize) -> RateDerivativeSet<f32> {
    let base = [0.05, 1.8, -0.9, 0.12, -0.35, -0.04, 0.3, 0.09, -0.6];
    let scale = 1.0 + 0.25 * i as f32 - 0.15 * j as f32;
    RateDerivativeSet::from_array(base.map(|v| v * scale + 0.01 * j as f32))
}

/// The committed coarse table, written to `path`, with a rate grid of test
/// derivatives over `rates` = (Mach, alpha in deg) in place of its own
/// (format version 2; `None`: no rate grid), and with the clean node at
/// `invalid_clean_node` = (Mach, alpha deg, beta deg) marked invalid.
fn write_table_variant(
    path: &Path,
    rates: Option<(&[f64], &[f64])>,
    invalid_clean_node: Option<(f64, f64, f64)>,
) {
    let bytes = std::fs::read(coarse_table().0).unwrap();
    let table = Table::parse(&bytes).unwrap();
    let axes = table.axes();
    let mut clean = OwnedGrid::read(&table, GridId::Clean, axes.clean);
    if let Some((mach, alpha_deg, beta_deg)) = invalid_clean_node {
        let index = |axis: usize, value: f64| {
            clean.axes[axis]
                .iter()
                .position(|v| (v - value).abs() < 1e-9)
                .unwrap_or_else(|| panic!("{value} is not a node of clean axis {axis}"))
        };
        let [i, j, k] = [
            index(0, mach),
            index(1, alpha_deg.to_radians()),
            index(2, beta_deg.to_radians()),
        ];
        let flat = (i * clean.axes[1].len() + j) * clean.axes[2].len() + k;
        clean.valid[flat] = false;
    }
    let surfaces = ControlSurface::ALL
        .map(|s| axes.surfaces[s.index()].map(|a| OwnedGrid::read(&table, GridId::Surface(s), a)));
    let (rate_mach, alpha): (&[f64], Vec<f64>) = match rates {
        Some((mach, alpha_deg)) => (mach, alpha_deg.iter().map(|a| a.to_radians()).collect()),
        None => (&[], Vec::new()),
    };
    let mut values = Vec::new();
    for i in 0..rate_mach.len() {
        for j in 0..alpha.len() {
            values.push(test_rate_node(i, j));
        }
    }
    let valid = vec![true; values.len()];
    let spec = TableSpec {
        reference: table.reference(),
        provenance: table.provenance(),
        clean: clean.spec(),
        surfaces: [0, 1, 2, 3].map(|s| surfaces[s].as_ref().map(OwnedGrid::spec)),
        rates: rates.map(|_| RateGridSpec {
            mach: rate_mach,
            alpha: &alpha,
            values: &values,
            valid: &valid,
        }),
    };
    let mut out = vec![0u8; encoded_len(&spec).unwrap()];
    let written = encode(&spec, &mut out).unwrap();
    out.truncate(written);
    std::fs::write(path, out).unwrap();
}

/// Puts JSBSim at each state with body rates (`ic/p-rad_sec` ...) and
/// reports the properties the damping check needs.
const JSBSIM_RATES_SCRIPT: &str = r#"
import json, sys
import jsbsim
job = json.load(open(sys.argv[1]))
fdm = jsbsim.FGFDMExec(None)
fdm.set_debug_level(0)
fdm.set_aircraft_path(job["aircraft_path"])
if not fdm.load_model(job["model"]):
    raise SystemExit("JSBSim could not load " + job["model"])
read = job["read"]
out = []
for s in job["states"]:
    fdm["ic/h-sl-ft"] = s["altitude_m"] / 0.3048
    fdm["ic/mach"] = s["mach"]
    fdm["ic/alpha-deg"] = s["alpha_deg"]
    fdm["ic/beta-deg"] = s["beta_deg"]
    for axis in "pqr":
        fdm["ic/" + axis + "-rad_sec"] = s[axis + "_rad_s"]
    if not fdm.run_ic():
        raise SystemExit("JSBSim run_ic failed")
    out.append({name: fdm[name] for name in read})
json.dump({"jsbsim_version": jsbsim.__version__, "states": out}, sys.stdout)
"#;

/// Properties the damping check reads from JSBSim.
fn rate_properties() -> Vec<String> {
    let mut read: Vec<String> = [
        "velocities/mach",
        "aero/alpha-rad",
        "aero/beta-rad",
        "aero/qbar-psf",
        "velocities/vt-fps",
        "velocities/p-aero-rad_sec",
        "velocities/q-aero-rad_sec",
        "velocities/r-aero-rad_sec",
        "metrics/Sw-sqft",
        "metrics/bw-ft",
        "metrics/cbarw-ft",
        JSBSIM_RATE_CLAMPED,
        "forces/fbx-aero-lbs",
        "forces/fby-aero-lbs",
        "forces/fbz-aero-lbs",
        "moments/l-aero-lbsft",
        "moments/m-aero-lbsft",
        "moments/n-aero-lbsft",
    ]
    .map(str::to_string)
    .to_vec();
    read.extend(
        ["DRAG", "SIDE", "LIFT", "ROLL", "PITCH", "YAW"]
            .iter()
            .map(|axis| jsbsim_damping_name(axis)),
    );
    read
}

/// Tolerance on the damping terms as coefficients (qbar S and qbar S
/// length divided out). The terms are ~1e-3; both sides multiply the same
/// interpolated derivative by the same non-dimensional rate and differ by
/// the f32 node value against its shortest decimal (relative ~6e-8) and
/// JSBSim's unit conversions (relative ~1e-15): 1e-9 leaves a factor ~10.
const DAMPING_TOLERANCE: f64 = 1e-9;

/// Exports a v2 table with the given rate grid, runs JSBSim at states with
/// body rates and checks, per state, (a) each axis' damping function
/// against stab-core's rate derivatives (from `Table::evaluate`) times the
/// non-dimensional rate, and (b) JSBSim's total body forces and moments
/// about the CG against stab-core's static plus damping coefficients moved
/// to the CG (`transfer_set`), tolerance [`TOLERANCE`]. Returns the largest
/// damping-term difference.
fn check_damping(name: &str, rate_mach: &[f64], rate_alpha_deg: &[f64]) -> f64 {
    let python = jsbsim_python();
    let work = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("jsbsim-rates-{name}"));
    let _ = std::fs::remove_dir_all(&work);
    std::fs::create_dir_all(&work).unwrap();
    let table_path = work.join(format!("{name}.stab"));
    write_table_variant(&table_path, Some((rate_mach, rate_alpha_deg)), None);
    let exports = work.join("exports");
    export_aircraft(&table_path, &coarse_table().1, &exports);
    // Rates of a few deg/s, as in a TAEM manoeuvre; one state past the rate
    // grid's Mach range, where both sides clamp.
    let states = json!([
        {"mach": 1.3, "alpha_deg": 8.0, "beta_deg": 1.0, "altitude_m": 14000.0,
         "p_rad_s": 0.10, "q_rad_s": 0.05, "r_rad_s": -0.03},
        {"mach": 1.7, "alpha_deg": 12.0, "beta_deg": -0.5, "altitude_m": 18000.0,
         "p_rad_s": -0.2, "q_rad_s": -0.08, "r_rad_s": 0.06},
        {"mach": 2.0, "alpha_deg": 10.0, "beta_deg": 0.0, "altitude_m": 20000.0,
         "p_rad_s": 0.05, "q_rad_s": 0.1, "r_rad_s": 0.02}
    ]);
    let job = json!({
        "aircraft_path": exports.join("jsbsim/aircraft"),
        "model": "horus-2b-thesis",
        "states": states,
        "read": rate_properties(),
    });
    let job_path = work.join("job.json");
    std::fs::write(&job_path, job.to_string()).unwrap();
    let script = work.join("jsbsim_rates.py");
    std::fs::write(&script, JSBSIM_RATES_SCRIPT).unwrap();
    let stdout = run(
        Command::new(&python).arg(&script).arg(&job_path),
        "JSBSim rates script",
    );
    let start = stdout.find("{\"jsbsim_version\"").expect("JSON on stdout");
    let report: Value = serde_json::from_str(&stdout[start..]).expect("JSBSim report JSON");
    assert_eq!(report["jsbsim_version"], JSBSIM_VERSION);

    let bytes = std::fs::read(&table_path).unwrap();
    let table = Table::parse(&bytes).unwrap();
    let reference = table.reference();
    let mut worst = 0.0f64;
    let mut clamp_checks = 0;
    for (index, s) in report["states"].as_array().unwrap().iter().enumerate() {
        let query = Query {
            mach: number(s, "velocities/mach"),
            alpha: number(s, "aero/alpha-rad"),
            beta: number(s, "aero/beta-rad"),
            deflections: Deflections::default(),
        };
        let evaluation = table
            .evaluate(&query, DomainPolicy::ClampAndFlag)
            .expect("stab-core evaluation");
        let rate_evaluation = evaluation.rates.expect("a v2 table evaluates rates");
        let d = rate_evaluation.value;
        // The clamp flag is exact away from the grid's edges; on an edge
        // (the single alpha point, say) a last-bit difference between
        // JSBSim's alpha-deg and stab-core's radians decides it either way.
        let near_edge =
            |value: f64, points: &[f64]| points.iter().any(|p| (value - p).abs() < 1e-6);
        let alpha_deg = query.alpha.to_degrees();
        if !near_edge(query.mach, rate_mach) && !near_edge(alpha_deg, rate_alpha_deg) {
            let jsbsim_clamped = number(s, JSBSIM_RATE_CLAMPED) > 0.5;
            assert_eq!(
                jsbsim_clamped,
                rate_evaluation.flags.any(),
                "{name} state {index} (Mach {}, alpha {alpha_deg} deg): JSBSim {JSBSIM_RATE_CLAMPED} \
                 against stab-core's rate flags {:?}",
                query.mach,
                rate_evaluation.flags
            );
            clamp_checks += 1;
        }
        let (b, c) = (number(s, "metrics/bw-ft"), number(s, "metrics/cbarw-ft"));
        let v = number(s, "velocities/vt-fps");
        let rate = |axis: &str| number(s, &format!("velocities/{axis}-aero-rad_sec"));
        let p_hat = rate("p") * b / (2.0 * v);
        let q_hat = rate("q") * c / (2.0 * v);
        let r_hat = rate("r") * b / (2.0 * v);
        assert!(p_hat.abs() > 1e-4 && q_hat.abs() > 1e-4 && r_hat.abs() > 1e-4);
        let damping = CoefficientSet {
            drag: d.drag_q * q_hat,
            lift: d.lift_q * q_hat,
            side: d.side_p * p_hat + d.side_r * r_hat,
            roll: d.roll_p * p_hat + d.roll_r * r_hat,
            pitch: d.pitch_q * q_hat,
            yaw: d.yaw_p * p_hat + d.yaw_r * r_hat,
        };
        let q_s = number(s, "aero/qbar-psf") * number(s, "metrics/Sw-sqft");
        for (axis, scale, stab) in [
            ("DRAG", q_s, damping.drag),
            ("SIDE", q_s, damping.side),
            ("LIFT", q_s, damping.lift),
            ("ROLL", q_s * b, damping.roll),
            ("PITCH", q_s * c, damping.pitch),
            ("YAW", q_s * b, damping.yaw),
        ] {
            let jsbsim = number(s, &jsbsim_damping_name(axis)) / scale;
            let gap = (jsbsim - stab).abs();
            assert!(
                gap <= DAMPING_TOLERANCE && stab.abs() > 1e-5,
                "{name} state {index}: {axis} damping JSBSim {jsbsim} vs stab-core {stab} (gap {gap:e})"
            );
            worst = worst.max(gap);
        }
        // The whole axis as JSBSim applies it: static + damping about the
        // AERORP, moved to the CG.
        let mut total = evaluation.value.plus(&damping);
        transfer_set(
            &mut total,
            query.alpha,
            query.beta,
            reference.moment_reference,
            CENTER_OF_MASS,
            reference.b_ref,
            reference.c_ref,
        );
        let [fx, fy, fz] = body_force(&total, query.alpha, query.beta);
        for (axis, stab) in [("x", fx), ("y", fy), ("z", fz)] {
            let force = number(s, &format!("forces/fb{axis}-aero-lbs"));
            close(
                &format!("{name} state {index}: body force {axis} / (qbar S)"),
                force / q_s,
                stab,
            );
        }
        for (axis, length, stab) in [
            ("l", b, total.roll),
            ("m", c, total.pitch),
            ("n", b, total.yaw),
        ] {
            let moment = number(s, &format!("moments/{axis}-aero-lbsft"));
            close(
                &format!("{name} state {index}: moment {axis} about the CG / (qbar S length)"),
                moment / (q_s * length),
                stab,
            );
        }
    }
    assert!(
        clamp_checks >= 2,
        "{name}: only {clamp_checks} states away from the rate grid's edges checked the clamp flag"
    );
    worst
}

/// A v2 table whose rate grid spans Mach and alpha (2-D JSBSim tables):
/// JSBSim's damping terms and totals at non-zero p, q, r equal stab-core's.
#[test]
fn jsbsim_damping_terms_match_stab_core_rate_derivatives() {
    let worst = check_damping("rates-2d", &[1.2, 1.5, 1.8], &[5.0, 10.0, 15.0]);
    eprintln!("largest |JSBSim - stab-core| damping term (2-D rate grid): {worst:e}");
}

/// A rate grid with a single alpha point (damping computed at one angle of
/// attack) becomes a 1-D JSBSim table in Mach that holds its value in alpha.
#[test]
fn jsbsim_damping_terms_with_a_single_alpha_rate_point() {
    let worst = check_damping("rates-1d", &[1.2, 2.0], &[10.0]);
    eprintln!("largest |JSBSim - stab-core| damping term (1-D rate grid): {worst:e}");
}
