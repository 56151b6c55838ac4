//! Laminar-turbulent transition (thesis 4.6.2).

use super::settings::TransitionModel;

/// Wazzan et al. e^9 correlation (4.58):
/// log10(Re_x,tr) = -40.4557 + 64.8066 H - 26.7538 H^2 + 3.3819 H^3.
pub fn wazzan_transition_reynolds(shape_factor: f64) -> f64 {
    let h = shape_factor;
    10f64.powf(-40.4557 + 64.8066 * h - 26.7538 * h * h + 3.3819 * h * h * h)
}

/// Running-length Reynolds number at which transition occurs: 0 for fully
/// turbulent, infinity for fully laminar.
pub fn transition_reynolds(model: &TransitionModel) -> f64 {
    match *model {
        TransitionModel::Wazzan { shape_factor } => wazzan_transition_reynolds(shape_factor),
        TransitionModel::User { reynolds_x } => reynolds_x,
        TransitionModel::Laminar => f64::INFINITY,
        TransitionModel::Turbulent => 0.0,
    }
}
