//! Human- and machine-readable renderings of analysis results.

use serde_json::{json, Value};
use stab_core::analysis::PointAnalysis;
use stab_core::model::{control, state};
use stab_core::modes::Mode;
use stab_core::stability::{JudgedDerivative, Verdict};
use std::fmt::Write as _;

/// JSON numbers cannot be infinite: those become `null`.
fn finite(x: f64) -> Value {
    if x.is_finite() {
        json!(x)
    } else {
        Value::Null
    }
}

fn matrix_rows<const R: usize, const C: usize>(m: &nalgebra::SMatrix<f64, R, C>) -> Value {
    Value::Array(
        (0..R)
            .map(|i| Value::Array((0..C).map(|j| json!(m[(i, j)])).collect()))
            .collect(),
    )
}

fn mode_json(mode: &Mode<f64>) -> Value {
    let c = &mode.characteristics;
    let eigenvector: serde_json::Map<String, Value> = state::NAMES
        .iter()
        .zip(mode.shape.iter())
        .map(|(name, entry)| {
            (
                (*name).to_string(),
                json!({
                    "modulus": entry.modulus,
                    "phase_deg": entry.phase().to_degrees(),
                    "dominance": entry.dominance,
                }),
            )
        })
        .collect();
    json!({
        "label": mode.label.abbreviation(),
        "name": mode.label.name(),
        "re": c.re,
        "im": c.im,
        "period_s": c.period.map(finite).unwrap_or(Value::Null),
        "half_time_s": finite(c.half_amplitude_time),
        "damping_ratio": c.damping_ratio,
        "natural_frequency_rad_s": c.natural_frequency,
        "time_constant_s": finite(c.time_constant),
        "stable": mode.stable,
        "rating": mode.rating.name(),
        "coupling_ratio": finite(mode.coupling_ratio),
        "eigenvector": eigenvector,
    })
}

fn judged_json(d: &JudgedDerivative<f64>) -> Value {
    json!({ "value_per_rad": d.value, "preferred": format!("{:?}", d.preferred).to_lowercase(),
            "verdict": verdict_name(d.verdict) })
}

fn verdict_name(v: Verdict) -> &'static str {
    match v {
        Verdict::Stable => "stable",
        Verdict::Unstable => "unstable",
        Verdict::Neutral => "neutral",
        Verdict::Coupled => "coupled",
    }
}

/// The `modes --json` document.
pub fn modes_json(analysis: &PointAnalysis<f64>) -> Value {
    let eigenvalues: Vec<Value> = analysis
        .decomposition
        .values
        .iter()
        .map(|z| json!({"re": z.re, "im": z.im}))
        .collect();
    let s = &analysis.static_stability;
    let rates = &analysis.model.reference_rates;
    json!({
        "state_order": state::NAMES,
        "control_order": control::NAMES,
        "eigenvalues": eigenvalues,
        "modes": analysis.modes.iter().map(mode_json).collect::<Vec<_>>(),
        "a_matrix": matrix_rows(&analysis.model.a),
        "b_matrix": matrix_rows(&analysis.model.b),
        "reference_rates": { "p": rates.p, "q": rates.q, "r": rates.r },
        "mach": analysis.model.mach,
        "dynamic_pressure_pa": analysis.model.dynamic_pressure,
        "static_stability": {
            "cm_alpha": judged_json(&s.pitch_alpha),
            "cl_beta": judged_json(&s.roll_beta),
            "cn_beta": judged_json(&s.yaw_beta),
            "cm_beta": judged_json(&s.pitch_beta),
        },
    })
}

fn optional(x: Option<f64>) -> String {
    match x {
        Some(v) if v.is_finite() => format!("{v:.4}"),
        _ => "-".to_string(),
    }
}

/// A readable table in the layout of thesis Table 7.10.
pub fn modes_text(analysis: &PointAnalysis<f64>) -> String {
    let mut out = String::new();
    let m = &analysis.model;
    let _ = writeln!(
        out,
        "Mach {:.3}   dynamic pressure {:.1} Pa   g {:.4} m/s^2   p0 q0 r0 = {:.3e} {:.3e} {:.3e} rad/s",
        m.mach, m.dynamic_pressure, m.gravity, m.reference_rates.p, m.reference_rates.q, m.reference_rates.r
    );
    let _ = writeln!(
        out,
        "{:<5} {:>11} {:>11} {:>10} {:>11} {:>8} {:>10} {:<8} {:<12} dominant states",
        "mode",
        "Re [1/s]",
        "Im [rad/s]",
        "P [s]",
        "T1/2 [s]",
        "zeta",
        "wn [rad/s]",
        "stable",
        "rating"
    );
    for mode in &analysis.modes {
        let c = &mode.characteristics;
        let mut ranked: Vec<(usize, f64)> =
            mode.shape.iter().map(|e| e.dominance).enumerate().collect();
        ranked.sort_by(|a, b| b.1.total_cmp(&a.1));
        let dominant: Vec<String> = ranked
            .iter()
            .take(3)
            .filter(|(_, d)| *d > 0.05)
            .map(|(k, d)| format!("{}({:.2})", state::NAMES[*k], d))
            .collect();
        let _ = writeln!(
            out,
            "{:<5} {:>11.4e} {:>11.4e} {:>10} {:>11} {:>8.4} {:>10.4e} {:<8} {:<12} {}",
            mode.label.abbreviation(),
            c.re,
            c.im,
            optional(c.period),
            optional(Some(c.half_amplitude_time)),
            c.damping_ratio,
            c.natural_frequency,
            if mode.stable { "yes" } else { "no" },
            mode.rating.name(),
            dominant.join(" ")
        );
    }
    let s = &analysis.static_stability;
    let _ = writeln!(out, "static stability (per rad):");
    for (name, d) in [
        ("Cm_alpha", &s.pitch_alpha),
        ("Cl_beta", &s.roll_beta),
        ("Cn_beta", &s.yaw_beta),
        ("Cm_beta", &s.pitch_beta),
    ] {
        let _ = writeln!(
            out,
            "  {name:<9} {:>12.5e}  {}",
            d.value,
            verdict_name(d.verdict)
        );
    }
    out
}

/// Readable summary of a trajectory analysis: one block per point with trim,
/// static verdicts and the tracked modes.
pub fn trajectory_text(report: &crate::trajectory::TrajectoryReport) -> String {
    let mut out = String::new();
    let _ = writeln!(out, "model fidelity: {}", report.fidelity.name());
    let _ = writeln!(
        out,
        "{:>5} {:>8} {:>7} {:>9} {:>9} {:>9} | modes: label(track) Re+Im i [rating]",
        "Mach", "h [km]", "trim", "Cm_a/rad", "Cl_b/rad", "Cn_b/rad"
    );
    for point in &report.points {
        match point {
            Err(message) => {
                let _ = writeln!(out, "  point failed: {message}");
            }
            Ok(p) => {
                let s = &p.analysis.static_stability;
                let trim = p
                    .lookup
                    .trim_elevon
                    .map(|t| format!("{:.1}", t.to_degrees()))
                    .unwrap_or_else(|| "-".into());
                let flag = if p.lookup.out_of_domain {
                    format!(" ({})", report.out_of_domain_label)
                } else {
                    String::new()
                };
                let modes: Vec<String> = p
                    .analysis
                    .modes
                    .iter()
                    .zip(&p.tracks)
                    .map(|(m, t)| {
                        let c = &m.characteristics;
                        format!(
                            "{}({t}) {:.3e}{:+.3e}i [{}]",
                            m.label.abbreviation(),
                            c.re,
                            c.im,
                            m.rating.name()
                        )
                    })
                    .collect();
                let _ = writeln!(
                    out,
                    "{:>5.2} {:>8.1} {:>7} {:>9.4} {:>9.4} {:>9.4} | {}{flag}",
                    p.point.mach,
                    p.point.altitude / 1000.0,
                    trim,
                    s.pitch_alpha.value,
                    s.roll_beta.value,
                    s.yaw_beta.value,
                    modes.join("; ")
                );
            }
        }
    }
    if !report.corrected_swaps.is_empty() {
        let _ = writeln!(
            out,
            "label swaps corrected by tracking: {:?}",
            report.corrected_swaps
        );
    }
    out
}

/// JSON of a trajectory analysis.
pub fn trajectory_json(report: &crate::trajectory::TrajectoryReport) -> Value {
    serde_json::to_value(TrajectoryDocument::of(report)).unwrap_or(Value::Null)
}

/// Writes [`trajectory_json`]'s document, pretty-printed, to `out` one point
/// at a time, so memory does not grow with the document (100 000 points
/// built as one value took 12 GB).
pub fn write_trajectory_json(
    report: &crate::trajectory::TrajectoryReport,
    out: impl std::io::Write,
) -> serde_json::Result<()> {
    serde_json::to_writer_pretty(out, &TrajectoryDocument::of(report))
}

/// The trajectory document. Fields in alphabetical order, as a JSON map
/// orders its keys, so the value and the streamed text agree.
#[derive(serde::Serialize)]
struct TrajectoryDocument<'a> {
    corrected_label_swaps: &'a [(usize, usize, usize)],
    model_fidelity: &'static str,
    points: TrajectoryPoints<'a>,
    track_count: usize,
}

impl<'a> TrajectoryDocument<'a> {
    fn of(report: &'a crate::trajectory::TrajectoryReport) -> Self {
        Self {
            corrected_label_swaps: &report.corrected_swaps,
            model_fidelity: report.fidelity.name(),
            points: TrajectoryPoints(&report.points),
            track_count: report.track_count,
        }
    }
}

/// The points, each made into JSON only while it is written.
struct TrajectoryPoints<'a>(&'a [Result<crate::trajectory::PointReport, String>]);

impl serde::Serialize for TrajectoryPoints<'_> {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeSeq;
        let mut seq = serializer.serialize_seq(Some(self.0.len()))?;
        for point in self.0 {
            seq.serialize_element(&trajectory_point_json(point))?;
        }
        seq.end()
    }
}

/// JSON of one trajectory point: its modes, look-up and tracks, or its error.
fn trajectory_point_json(point: &Result<crate::trajectory::PointReport, String>) -> Value {
    let p = match point {
        Err(message) => return json!({ "error": message }),
        Ok(p) => p,
    };
    let mut doc = modes_json(&p.analysis);
    if let Some(object) = doc.as_object_mut() {
        object.insert("point".into(), json!(p.point));
        object.insert(
            "trim_elevon_deg".into(),
            p.lookup
                .trim_elevon
                .map(|t| json!(t.to_degrees()))
                .unwrap_or(Value::Null),
        );
        object.insert("out_of_domain".into(), json!(p.lookup.out_of_domain));
        object.insert("table_lookup".into(), json!(p.lookup.note));
        object.insert("mode_tracks".into(), json!(p.tracks));
    }
    doc
}

/// Clean-configuration coefficients of one case (beta = 0, no deflection),
/// moments about the plan's moment reference point.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct CleanCoefficients {
    /// Mach number.
    pub mach: f64,
    /// Geometric altitude, m.
    pub altitude: f64,
    /// Angle of attack, deg.
    pub alpha_deg: f64,
    /// Pressure plus friction.
    pub total: crate::sweep::CoefficientRecord,
    /// Skin-friction part.
    pub friction: crate::sweep::CoefficientRecord,
}

/// Markdown table of each mode's damping ratio and half time along the
/// trajectory with the damping derivatives (`damped`) and without them
/// (`undamped`, same points, reference-rate terms only). Modes are matched
/// by label at each point; points that failed in either analysis are listed
/// with their error.
pub fn damping_effect_markdown(
    damped: &crate::trajectory::TrajectoryReport,
    undamped: &crate::trajectory::TrajectoryReport,
) -> String {
    let mut out = format!(
        "Model fidelity `{}` against `{}` (the same points without the table's rate derivatives).\n\n\
         | Mach | mode | damping ratio, undamped | damping ratio, damped | half time undamped [s] | half time damped [s] |\n\
         |---|---|---|---|---|---|\n",
        damped.fidelity.name(),
        undamped.fidelity.name()
    );
    let half_time = |t: f64| {
        if t.is_finite() && t.abs() < 1e6 {
            format!("{t:.2}")
        } else {
            "-".to_string()
        }
    };
    for (with, without) in damped.points.iter().zip(&undamped.points) {
        let (with, without) = match (with, without) {
            (Ok(a), Ok(b)) => (a, b),
            (Err(e), _) | (_, Err(e)) => {
                let _ = writeln!(out, "| - | failed: {} | | | | |", e.replace('|', "/"));
                continue;
            }
        };
        for mode in &with.analysis.modes {
            let Some(other) = without
                .analysis
                .modes
                .iter()
                .find(|m| m.label == mode.label)
            else {
                continue;
            };
            let (d, u) = (&mode.characteristics, &other.characteristics);
            let _ = writeln!(
                out,
                "| {:.2} | {} | {:.4} | {:.4} | {} | {} |",
                with.point.mach,
                mode.label.abbreviation(),
                u.damping_ratio,
                d.damping_ratio,
                half_time(u.half_amplitude_time),
                half_time(d.half_amplitude_time)
            );
        }
    }
    out
}

/// Every finished clean case of `plan` at its nominal altitude, in plan
/// order (conditions, then angles of attack).
pub fn clean_coefficients(
    plan: &crate::plan::Plan,
    index: &crate::derivatives::ResultIndex,
) -> Vec<CleanCoefficients> {
    use crate::derivatives::{MomentTransfer, ResultKey};
    use crate::plan::CasePurpose;
    let reference = plan.reference.moment_reference;
    let identity = MomentTransfer {
        from: reference,
        to: reference,
        b_ref: plan.reference.b_ref,
        c_ref: plan.reference.c_ref,
    };
    let mut rows = Vec::new();
    for (condition, c) in plan.conditions.iter().enumerate() {
        for &alpha_deg in &plan.sweep.alpha_deg {
            let key = ResultKey::new(CasePurpose::Clean, condition, alpha_deg, 0.0, None);
            if let (Some(total), Some(friction)) = (
                index.total(&key, 0, &identity),
                index.friction(&key, 0, &identity),
            ) {
                rows.push(CleanCoefficients {
                    mach: c.mach,
                    altitude: c.altitude,
                    alpha_deg,
                    total,
                    friction,
                });
            }
        }
    }
    rows
}

/// Markdown table of [`clean_coefficients`] with the friction share of
/// C_D, C_L and C_m (blank where undefined).
pub fn clean_coefficients_markdown(
    rows: &[CleanCoefficients],
    moment_reference: [f64; 3],
) -> String {
    let share = |part: f64, total: f64| {
        crate::forces::part_share(part, total)
            .map(|s| format!("{:.2} %", 100.0 * s))
            .unwrap_or_default()
    };
    let mut text = format!(
        "Clean configuration (beta = 0, no deflection), total = pressure + skin friction, \
         moments about x = {:.3} m, z = {:.3} m (mesh frame).\n\n\
         | Mach | altitude [km] | alpha [deg] | C_L | C_D | C_m | friction share C_L | C_D | C_m |\n\
         |---|---|---|---|---|---|---|---|---|\n",
        moment_reference[0], moment_reference[2]
    );
    for r in rows {
        let _ = writeln!(
            text,
            "| {:.2} | {:.1} | {:.1} | {:.4} | {:.4} | {:.4} | {} | {} | {} |",
            r.mach,
            r.altitude / 1000.0,
            r.alpha_deg,
            r.total.lift,
            r.total.drag,
            r.total.pitch,
            share(r.friction.lift, r.total.lift),
            share(r.friction.drag, r.total.drag),
            share(r.friction.pitch, r.total.pitch),
        );
    }
    text
}

/// Markdown summary of a Monte Carlo run: per condition and mode, the
/// nominal half time, the sampled mean and spread of half time and damping
/// ratio, and the share of samples in which the mode is unstable.
pub fn monte_carlo_markdown(
    results: &[crate::montecarlo::ConditionResult],
    model_description: &str,
) -> String {
    let number = |x: f64, digits: usize| {
        if x.is_finite() {
            format!("{x:.digits$}")
        } else {
            "-".to_string()
        }
    };
    let mut text = format!(
        "Sampling: {model_description}. Half time t_1/2 is signed: negative values are minus \
         the doubling time of an unstable mode; near-neutral modes jump between large \
         positive and negative half times, so their real part is the quantity to read.\n\n\
         | condition | mode | nominal Re [1/s] | Re mean +- std [1/s] | nominal t_1/2 [s] | t_1/2 median [5 %, 95 %] [s] | damping ratio mean +- std | unstable share | samples |\n\
         |---|---|---|---|---|---|---|---|---|\n"
    );
    for r in results {
        for m in &r.modes {
            let nominal = r
                .nominal
                .iter()
                .filter(|n| n.label == m.label)
                .nth(m.ordinal);
            let nominal_re = nominal.map_or("-".to_string(), |n| format!("{:.4e}", n.re));
            let nominal_half = nominal.map_or("-".to_string(), |n| number(n.half_time_s, 2));
            let [p05, median, p95] = m.half_time_s.percentiles;
            let _ = writeln!(
                text,
                "| {} | {} | {} | {:.4e} +- {:.1e} | {} | {} [{}, {}] | {} +- {} | {:.1} % | {} |",
                r.name,
                m.name(),
                nominal_re,
                m.real_part.mean,
                m.real_part.std,
                nominal_half,
                number(median, 2),
                number(p05, 2),
                number(p95, 2),
                number(m.damping_ratio.mean, 3),
                number(m.damping_ratio.std, 3),
                100.0 * m.unstable_share,
                m.samples_with_mode,
            );
        }
        if r.failed_samples > 0 {
            let _ = writeln!(
                text,
                "| {} | (failed samples) | | | | | | | {} |",
                r.name, r.failed_samples
            );
        }
    }
    text
}
