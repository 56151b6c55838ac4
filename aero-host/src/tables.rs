//! Host side of the stab-core coefficient tables: look-ups for the CLI and,
//! with the sweep, the writer.

use crate::point::PointFile;
use stab_core::coefficients::{evaluate_derivatives, trim_elevon, MomentReference};
use stab_core::model::{AeroDerivatives, ReferenceState};
use stab_core::table::{ControlSurface, Deflections, DomainPolicy, Query, Table};

/// Coefficients looked up for one point, with a line saying how.
#[derive(Debug, Clone)]
pub struct LookedUp {
    /// Model derivatives about the centre of mass.
    pub derivatives: AeroDerivatives<f64>,
    /// Human-readable summary: deflections used, trim, domain flags.
    pub note: String,
}

/// Evaluates `table_bytes` at the point's condition and controls, trimming
/// the elevon first when asked. Errors are messages naming what failed.
pub fn derivatives_at_point(
    table_bytes: &[u8],
    point: &PointFile,
    reference: &ReferenceState<f64>,
    policy: DomainPolicy,
) -> Result<LookedUp, String> {
    let table = Table::parse(table_bytes).map_err(|e| format!("table rejected: {e}"))?;
    let controls = &point.controls;
    let aileron = controls.aileron_deg.to_radians();
    let mut query = Query {
        mach: reference.velocity / reference.speed_of_sound,
        alpha: reference.alpha,
        beta: reference.beta,
        deflections: Deflections {
            body_flap: controls.body_flap_deg.to_radians(),
            elevon_left: controls.elevon_deg.to_radians() - aileron,
            elevon_right: controls.elevon_deg.to_radians() + aileron,
            rudder: controls.rudder_deg.to_radians(),
        },
    };
    let moments = match point.vehicle.center_of_mass {
        Some(com) => MomentReference::CenterOfMass(com),
        None => MomentReference::Table,
    };
    let mut note = String::new();
    if controls.trim_elevon {
        let limits = match controls.elevon_limits_deg {
            Some([lo, hi]) => (lo.to_radians(), hi.to_radians()),
            None => elevon_range(&table).ok_or(
                "trim_elevon: the table has no elevon grids; give controls.elevon_limits_deg",
            )?,
        };
        let trim = trim_elevon(&table, &query, policy, moments, limits, 1e-6)
            .map_err(|e| format!("controls.trim_elevon: no trim: {e:?}"))?;
        query.deflections.elevon_left = trim.value - aileron;
        query.deflections.elevon_right = trim.value + aileron;
        note.push_str(&format!(
            "trimmed elevon {:.3} deg (C_m residual {:.2e}); ",
            trim.value.to_degrees(),
            trim.residual
        ));
    }
    let (derivatives, evaluation) = evaluate_derivatives(&table, &query, policy, moments)
        .map_err(|e| format!("table look-up: {e}"))?;
    note.push_str(&format!(
        "table look-up at Mach {:.3}, alpha {:.2} deg, beta {:.2} deg, body flap {:.1} deg, elevons L/R {:.2}/{:.2} deg, rudder {:.1} deg",
        query.mach,
        query.alpha.to_degrees(),
        query.beta.to_degrees(),
        query.deflections.body_flap.to_degrees(),
        query.deflections.elevon_left.to_degrees(),
        query.deflections.elevon_right.to_degrees(),
        query.deflections.rudder.to_degrees(),
    ));
    if evaluation.flags.any() {
        note.push_str(&format!("; OUT OF DOMAIN: {:?}", evaluation.flags));
    }
    Ok(LookedUp { derivatives, note })
}

/// The deflection range both elevon grids cover, rad.
fn elevon_range(table: &Table<'_>) -> Option<(f64, f64)> {
    let axes = table.axes();
    let range = |s: ControlSurface| {
        axes.surfaces
            .get(s.index())
            .copied()
            .flatten()
            .map(|g| (g.as_array()[2].min(), g.as_array()[2].max()))
    };
    let (l_lo, l_hi) = range(ControlSurface::ElevonLeft)?;
    let (r_lo, r_hi) = range(ControlSurface::ElevonRight)?;
    Some((l_lo.max(r_lo), l_hi.min(r_hi)))
}
