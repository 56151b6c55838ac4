//! `Point`, `analyze_point`, `PointAnalysis`, `Mode`: the `aero-host modes`
//! command (with or without `--table`) as a function.

use crate::errors::{self, AnalysisError, InputError, TableError};
use crate::table::{parse_policy, Table};
use aero_host::point::{ConditionSection, ControlsSection, PointError, PointFile, VehicleSection};
use aero_host::tables::{LookedUp, LookupError, PointDerivativesError};
use numpy::ndarray::Array2;
use numpy::{Complex64, PyArray1, PyArray2};
use pyo3::prelude::*;
use pyo3::types::{PyComplex, PyDict, PyModule};
use stab_core::analysis::analyse_point_with;
use stab_core::earth::Planet;
use stab_core::eigen::EigenOptions;
use stab_core::model::{AeroDerivatives, ModelFidelity, Vehicle, AERO_DERIVATIVE_COUNT};
use std::collections::HashMap;
use std::path::PathBuf;

/// Names of [`AeroDerivatives`]' fields in `to_array` order.
const DERIVATIVE_NAMES: [&str; AERO_DERIVATIVE_COUNT] = [
    "drag",
    "lift",
    "drag_alpha",
    "lift_alpha",
    "side_beta",
    "pitch_alpha",
    "roll_beta",
    "yaw_beta",
    "pitch_beta",
    "drag_mach",
    "lift_mach",
    "pitch_mach",
    "pitch_elevator",
    "roll_aileron",
    "yaw_aileron",
    "yaw_rudder",
    "drag_q",
    "lift_q",
    "pitch_q",
    "side_p",
    "roll_p",
    "yaw_p",
    "side_r",
    "roll_r",
    "yaw_r",
];

/// Keys of a `vehicle` dictionary (SI), the `[vehicle]` section of a point file.
const VEHICLE_KEYS: [&str; 7] = ["mass", "s_ref", "b_ref", "c_ref", "ixx", "iyy", "izz"];

/// One flight condition with vehicle and controls: a `point.toml` of
/// `aero-host modes` (schema in aero-host/src/point.rs).
#[pyclass(module = "stab_toolkit", frozen)]
#[derive(Clone)]
pub struct Point {
    pub file: PointFile,
    pub name: String,
}

fn point_error(e: PointError) -> PyErr {
    InputError::new_err(e.to_string())
}

fn horus_vehicle(center_of_mass: Option<[f64; 3]>) -> VehicleSection {
    let v = Vehicle::HORUS_2B;
    VehicleSection {
        mass: v.mass.mass,
        s_ref: v.reference.s_ref,
        b_ref: v.reference.b_ref,
        c_ref: v.reference.c_ref,
        ixx: v.mass.ixx,
        iyy: v.mass.iyy,
        izz: v.mass.izz,
        center_of_mass,
    }
}

fn vehicle_from_dict(
    values: &HashMap<String, f64>,
    center_of_mass: Option<[f64; 3]>,
    name: &str,
) -> PyResult<VehicleSection> {
    if let Some(unknown) = values.keys().find(|k| !VEHICLE_KEYS.contains(&k.as_str())) {
        return Err(InputError::new_err(format!(
            "{name}: vehicle: unknown key `{unknown}`, expected {}",
            VEHICLE_KEYS.join(", ")
        )));
    }
    let get = |key: &str| {
        values
            .get(key)
            .copied()
            .ok_or_else(|| InputError::new_err(format!("{name}: vehicle: missing key `{key}`")))
    };
    Ok(VehicleSection {
        mass: get("mass")?,
        s_ref: get("s_ref")?,
        b_ref: get("b_ref")?,
        c_ref: get("c_ref")?,
        ixx: get("ixx")?,
        iyy: get("iyy")?,
        izz: get("izz")?,
        center_of_mass,
    })
}

#[pymethods]
impl Point {
    /// A flight condition given by keywords (degrees in `_deg` names, SI
    /// otherwise), the fields of a point file's `[condition]` and
    /// `[controls]`. `vehicle` is a dict with mass, s_ref, b_ref, c_ref,
    /// ixx, iyy, izz (default HORUS-2B); `center_of_mass` (mesh frame, m)
    /// moves the table's moments to it. `name` labels error messages as
    /// the file name does on the command line.
    #[new]
    #[pyo3(signature = (*, mach, altitude, alpha_deg, gamma_deg = 0.0, sigma_deg = 0.0, beta_deg = 0.0,
        density = None, temperature = None, gamma_dot = 0.0, gamma_dot_from_state = false,
        body_flap_deg = 0.0, elevon_deg = 0.0, aileron_deg = 0.0, rudder_deg = 0.0,
        trim_elevon = false, elevon_limits_deg = None, vehicle = None, center_of_mass = None,
        name = "point".to_string()))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        mach: f64,
        altitude: f64,
        alpha_deg: f64,
        gamma_deg: f64,
        sigma_deg: f64,
        beta_deg: f64,
        density: Option<f64>,
        temperature: Option<f64>,
        gamma_dot: f64,
        gamma_dot_from_state: bool,
        body_flap_deg: f64,
        elevon_deg: f64,
        aileron_deg: f64,
        rudder_deg: f64,
        trim_elevon: bool,
        elevon_limits_deg: Option<[f64; 2]>,
        vehicle: Option<HashMap<String, f64>>,
        center_of_mass: Option<[f64; 3]>,
        name: String,
    ) -> PyResult<Self> {
        let vehicle = match vehicle {
            Some(values) => vehicle_from_dict(&values, center_of_mass, &name)?,
            None => horus_vehicle(center_of_mass),
        };
        let file = PointFile {
            vehicle,
            condition: ConditionSection {
                mach,
                altitude,
                density,
                temperature,
                alpha_deg,
                gamma_deg,
                sigma_deg,
                beta_deg,
                gamma_dot,
                gamma_dot_from_state,
            },
            coefficients: None,
            damping: None,
            controls: ControlsSection {
                body_flap_deg,
                elevon_deg,
                aileron_deg,
                rudder_deg,
                trim_elevon,
                elevon_limits_deg,
            },
        };
        Ok(Self { file, name })
    }

    /// Reads a point file (TOML: `[vehicle]`, `[condition]`, optional
    /// `[coefficients]` and `[controls]`), as `aero-host modes --input`.
    #[staticmethod]
    fn from_toml(path: PathBuf) -> PyResult<Self> {
        let file = aero_host::point::read_point_file(&path).map_err(point_error)?;
        Ok(Self {
            file,
            name: path.display().to_string(),
        })
    }

    /// Parses point-file text; `name` labels error messages.
    #[staticmethod]
    #[pyo3(signature = (text, name = "point".to_string()))]
    fn from_toml_string(text: &str, name: String) -> PyResult<Self> {
        let file = aero_host::point::parse_point(text, &name).map_err(point_error)?;
        Ok(Self { file, name })
    }

    /// The label of error messages (the file name for `from_toml`).
    #[getter]
    fn name(&self) -> String {
        self.name.clone()
    }

    fn __repr__(&self) -> String {
        let c = &self.file.condition;
        format!(
            "Point({:?}, mach={}, altitude={}, alpha_deg={}, gamma_deg={}, sigma_deg={}, beta_deg={})",
            self.name, c.mach, c.altitude, c.alpha_deg, c.gamma_deg, c.sigma_deg, c.beta_deg
        )
    }
}

/// The exception for a failed table look-up, by its cause.
pub fn lookup_error(py: Python<'_>, table: &Table, error: &LookupError) -> PyErr {
    let message = table.label(&error.to_string());
    match (error, error.table_error()) {
        (LookupError::Rejected(_), _) => TableError::new_err(message),
        (_, Some(table_error)) => errors::table_error(py, table_error, message),
        (LookupError::ReferenceMismatch(_), None) => InputError::new_err(message),
        (_, None) => AnalysisError::new_err(message),
    }
}

/// A fidelity by the command line's `--fidelity` name.
pub fn parse_fidelity(fidelity: &str) -> PyResult<ModelFidelity> {
    ModelFidelity::ALL
        .into_iter()
        .find(|f| f.name() == fidelity)
        .ok_or_else(|| {
            let names: Vec<&str> = ModelFidelity::ALL.iter().map(|f| f.name()).collect();
            InputError::new_err(format!(
                "fidelity `{fidelity}`: expected one of {}",
                names.join(", ")
            ))
        })
}

/// Linear model, eigen-decomposition, named modes and static verdicts at
/// one point, as `aero-host modes --input POINT [--table TABLE] --json`.
///
/// With a `table` the coefficients are looked up there (trimming the
/// elevon first when the point asks for it, moments moved to its
/// `center_of_mass`); without one the point must carry `[coefficients]`.
/// `fidelity` is the command line's `--fidelity`: `"damped"` (default:
/// reference-rate terms plus the rate derivatives where the point has
/// them), `"reference-rates"` (the first-order reference-rate terms the
/// thesis drops in banked flight) or `"thesis"` (thesis ch. 3 and
/// Appendix A exactly). `domain` is the command line's
/// `--domain` (`error`, `clamp`, `extrapolate`).
#[pyfunction]
#[pyo3(signature = (point, table = None, *, fidelity = "damped", domain = "error"))]
pub fn analyze_point(
    py: Python<'_>,
    point: &Point,
    table: Option<&Table>,
    fidelity: &str,
    domain: &str,
) -> PyResult<PointAnalysis> {
    let fidelity = parse_fidelity(fidelity)?;
    let policy = parse_policy(domain)?;
    let name = &point.name;
    let file = &point.file;
    let reference =
        aero_host::point::reference_state(&file.condition, name).map_err(point_error)?;
    let (derivatives, lookup) = aero_host::tables::point_derivatives(
        file,
        name,
        &reference,
        table.map(|t| (t.bytes(), policy)),
    )
    .map_err(|e| match (e, table) {
        (PointDerivativesError::Lookup(e), Some(table)) => lookup_error(py, table, &e),
        (PointDerivativesError::Lookup(e), None) => AnalysisError::new_err(e.to_string()),
        (PointDerivativesError::Point(e), _) => point_error(e),
    })?;
    let analysis = analyse_point_with(
        &file.vehicle.to_vehicle(),
        &reference,
        &derivatives,
        &Planet::earth(),
        &EigenOptions::default(),
        fidelity,
    )
    .map_err(|e| AnalysisError::new_err(format!("{name}: {e}")))?;
    aero_host::cli::check_finite_modes(&analysis)
        .map_err(|message| AnalysisError::new_err(format!("{name}: {message}")))?;
    Ok(PointAnalysis {
        analysis,
        derivatives,
        lookup,
        fidelity,
        moments_about: aero_host::cli::moments_about(file),
    })
}

/// Everything known about one flight condition: A (9x9) and B (9x6) of the
/// linearised re-entry model (states `STATE_ORDER`, controls
/// `CONTROL_ORDER`), eigenvalues, named and rated modes, static verdicts
/// and, for table look-ups, how the coefficients were found.
#[pyclass(module = "stab_toolkit", frozen)]
pub struct PointAnalysis {
    pub analysis: stab_core::analysis::PointAnalysis<f64>,
    pub derivatives: AeroDerivatives<f64>,
    pub lookup: Option<LookedUp>,
    pub fidelity: ModelFidelity,
    /// Where looked-up moments are taken, as the command line says it.
    pub moments_about: &'static str,
}

/// A `serde_json` value as Python objects (through `json.loads`, so the
/// result equals parsing the command line's output).
pub fn json_to_python<'py>(
    py: Python<'py>,
    value: &serde_json::Value,
) -> PyResult<Bound<'py, PyAny>> {
    let text = serde_json::to_string(value)
        .map_err(|e| AnalysisError::new_err(format!("JSON rendering: {e}")))?;
    PyModule::import(py, "json")?.call_method1("loads", (text,))
}

fn matrix<'py, const R: usize, const C: usize>(
    py: Python<'py>,
    m: &nalgebra::SMatrix<f64, R, C>,
) -> Bound<'py, PyArray2<f64>> {
    PyArray2::from_owned_array(py, Array2::from_shape_fn((R, C), |(i, j)| m[(i, j)]))
}

#[pymethods]
impl PointAnalysis {
    /// System matrix A, 9x9 (rows and columns in `STATE_ORDER`).
    #[getter]
    fn a<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        matrix(py, &self.analysis.model.a)
    }

    /// Control matrix B, 9x6 (columns in `CONTROL_ORDER`).
    #[getter]
    fn b<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        matrix(py, &self.analysis.model.b)
    }

    /// The nine eigenvalues of A, 1/s, as complex numbers.
    #[getter]
    fn eigenvalues<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<Complex64>> {
        let values: Vec<Complex64> = self
            .analysis
            .decomposition
            .values
            .iter()
            .map(|z| Complex64::new(z.re, z.im))
            .collect();
        PyArray1::from_vec(py, values)
    }

    /// The named modes (a complex pair is one mode).
    #[getter]
    fn modes(&self) -> Vec<Mode> {
        self.analysis
            .modes
            .iter()
            .map(|m| Mode { mode: *m })
            .collect()
    }

    /// Mach number of the reference state.
    #[getter]
    fn mach(&self) -> f64 {
        self.analysis.model.mach
    }

    /// Dynamic pressure, Pa.
    #[getter]
    fn dynamic_pressure(&self) -> f64 {
        self.analysis.model.dynamic_pressure
    }

    /// Gravity at the reference state, m/s^2.
    #[getter]
    fn gravity(&self) -> f64 {
        self.analysis.model.gravity
    }

    /// Reference body rates (p, q, r), rad/s.
    #[getter]
    fn reference_rates(&self) -> (f64, f64, f64) {
        let r = &self.analysis.model.reference_rates;
        (r.p, r.q, r.r)
    }

    /// The model derivatives used (per radian; rate derivatives per unit
    /// non-dimensional rate; Mach derivatives per unit
    /// Mach; moments about the centre of mass; `side_beta` in the thesis
    /// equations' convention, side force positive to the left).
    #[getter]
    fn derivatives(&self) -> HashMap<&'static str, f64> {
        DERIVATIVE_NAMES
            .iter()
            .copied()
            .zip(self.derivatives.to_array())
            .collect()
    }

    /// Static stability verdicts (`cm_alpha`, `cl_beta`, `cn_beta`,
    /// `cm_beta`: value per rad, preferred sign, verdict).
    #[getter]
    fn static_stability<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let doc = aero_host::report::modes_json(&self.analysis);
        json_to_python(py, &doc["static_stability"])
    }

    /// How the table look-up went (deflections, trim, domain flags), as
    /// the command line prints it; `None` without a table.
    #[getter]
    fn table_lookup(&self) -> Option<String> {
        self.lookup.as_ref().map(|l| l.note.clone())
    }

    /// Trimmed symmetric elevon, rad, when the trim was asked for.
    #[getter]
    fn trim_elevon(&self) -> Option<f64> {
        self.lookup.as_ref().and_then(|l| l.trim_elevon)
    }

    /// Some query variable was outside the table (clamped or extrapolated).
    #[getter]
    fn out_of_domain(&self) -> bool {
        self.lookup.as_ref().is_some_and(|l| l.out_of_domain)
    }

    /// The table query evaluated (trimmed elevons included), radians:
    /// a dict with mach, alpha, beta, body_flap, elevon_left, elevon_right,
    /// rudder; `None` without a table.
    #[getter]
    fn query<'py>(&self, py: Python<'py>) -> PyResult<Option<Bound<'py, PyDict>>> {
        let Some(lookup) = &self.lookup else {
            return Ok(None);
        };
        let q = &lookup.query;
        let dict = PyDict::new(py);
        dict.set_item("mach", q.mach)?;
        dict.set_item("alpha", q.alpha)?;
        dict.set_item("beta", q.beta)?;
        dict.set_item("body_flap", q.deflections.body_flap)?;
        dict.set_item("elevon_left", q.deflections.elevon_left)?;
        dict.set_item("elevon_right", q.deflections.elevon_right)?;
        dict.set_item("rudder", q.deflections.rudder)?;
        Ok(Some(dict))
    }

    /// The document `aero-host modes --json` prints for this point.
    fn to_json<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let doc = aero_host::cli::modes_document(
            &self.analysis,
            self.fidelity,
            self.lookup.as_ref(),
            &self.derivatives,
            self.moments_about,
        );
        json_to_python(py, &doc)
    }

    fn __repr__(&self) -> String {
        let labels: Vec<&str> = self
            .analysis
            .modes
            .iter()
            .map(|m| m.label.abbreviation())
            .collect();
        format!(
            "PointAnalysis(mach={}, modes=[{}])",
            self.analysis.model.mach,
            labels.join(", ")
        )
    }
}

/// One named mode: a real root or a complex pair (the +Im member).
#[pyclass(module = "stab_toolkit", frozen)]
pub struct Mode {
    mode: stab_core::modes::Mode<f64>,
}

#[pymethods]
impl Mode {
    /// Thesis abbreviation: SPO, FSPO, PM, HM, LO, FLO, ARM, SM, PPR, PRD.
    #[getter]
    fn label(&self) -> &'static str {
        self.mode.label.abbreviation()
    }

    /// Full name, e.g. "lateral oscillation".
    #[getter]
    fn name(&self) -> &'static str {
        self.mode.label.name()
    }

    /// The eigenvalue, 1/s (Im >= 0).
    #[getter]
    fn eigenvalue<'py>(&self, py: Python<'py>) -> Bound<'py, PyComplex> {
        let c = &self.mode.characteristics;
        PyComplex::from_doubles(py, c.re, c.im)
    }

    /// Period, s; `None` for a real root.
    #[getter]
    fn period(&self) -> Option<f64> {
        self.mode.characteristics.period
    }

    /// Time to half amplitude ln(1/2)/Re, s: negative is a doubling time,
    /// infinite for Re = 0.
    #[getter]
    fn half_time(&self) -> f64 {
        self.mode.characteristics.half_amplitude_time
    }

    /// Time to double amplitude, s, for an unstable mode; else `None`.
    #[getter]
    fn doubling_time(&self) -> Option<f64> {
        self.mode.characteristics.doubling_time()
    }

    /// Damping ratio -Re/|lambda| (+1 / -1 for stable / unstable real roots).
    #[getter]
    fn damping_ratio(&self) -> f64 {
        self.mode.characteristics.damping_ratio
    }

    /// |lambda|, rad/s.
    #[getter]
    fn natural_frequency(&self) -> f64 {
        self.mode.characteristics.natural_frequency
    }

    /// -1/Re, s.
    #[getter]
    fn time_constant(&self) -> f64 {
        self.mode.characteristics.time_constant
    }

    /// Re < 0 (and not neutral).
    #[getter]
    fn stable(&self) -> bool {
        self.mode.stable
    }

    /// Handling rating (thesis 3.5): stable, neutral, controllable,
    /// hazardous or critical.
    #[getter]
    fn rating(&self) -> &'static str {
        self.mode.rating.name()
    }

    /// Lateral/longitudinal coupling ratio used for naming.
    #[getter]
    fn coupling_ratio(&self) -> f64 {
        self.mode.coupling_ratio
    }

    /// Mode shape per state (`STATE_ORDER`): (modulus, phase in rad,
    /// dominance), largest modulus and dominance 1.
    #[getter]
    fn shape(&self) -> HashMap<&'static str, (f64, f64, f64)> {
        stab_core::model::state::NAMES
            .iter()
            .copied()
            .zip(
                self.mode
                    .shape
                    .iter()
                    .map(|e| (e.modulus, e.phase(), e.dominance)),
            )
            .collect()
    }

    fn __repr__(&self) -> String {
        let c = &self.mode.characteristics;
        format!(
            "Mode({}, {:+.6}{:+.6}j, rating={})",
            self.mode.label.abbreviation(),
            c.re,
            c.im,
            self.mode.rating.name()
        )
    }
}
