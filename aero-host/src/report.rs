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
                    "phase_deg": entry.phase.to_degrees(),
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
                    " (table edge: clamped)"
                } else {
                    ""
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
    let points: Vec<Value> = report
        .points
        .iter()
        .map(|p| match p {
            Err(message) => json!({ "error": message }),
            Ok(p) => {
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
        })
        .collect();
    json!({ "points": points, "track_count": report.track_count, "corrected_label_swaps": report.corrected_swaps })
}
