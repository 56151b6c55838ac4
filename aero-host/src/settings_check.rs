//! Checks on `[solver]` and `[boundary_layer]` sections before any work
//! starts: every key must be a setting (serde skips unknown keys of the
//! settings types, so a misspelt key would silently run with the default),
//! and the resolved values must pass the solvers' own range checks.

use crate::boundary_layer::BoundaryLayerSettings;
use crate::chain::overlay_settings;
use crate::euler::EulerSettings;
use serde::Serialize;

/// Names the first key of `overrides` that `resolved` did not take,
/// as `section.key.subkey`.
pub fn reject_unknown_keys<T: Serialize>(
    resolved: &T,
    overrides: &toml::Table,
    section: &str,
) -> Result<(), String> {
    let resolved = toml::Table::try_from(resolved).map_err(|e| format!("{section}: {e}"))?;
    first_unknown(&resolved, overrides, section).map_or(Ok(()), |field| {
        Err(format!("{field}: unknown setting (misspelt?)"))
    })
}

fn first_unknown(resolved: &toml::Table, overrides: &toml::Table, path: &str) -> Option<String> {
    overrides.iter().find_map(|(key, value)| {
        let field = format!("{path}.{key}");
        match (resolved.get(key), value) {
            (None, _) => Some(field),
            (Some(toml::Value::Table(inner)), toml::Value::Table(over)) => {
                first_unknown(inner, over, &field)
            }
            _ => None,
        }
    })
}

/// Resolves and checks Euler settings from a `[solver]` section.
pub fn euler_settings(overrides: &toml::Table) -> Result<EulerSettings, String> {
    let settings = overlay_settings(&EulerSettings::default(), overrides, "solver")?;
    reject_unknown_keys(&settings, overrides, "solver")?;
    crate::euler::validate_settings(&settings).map_err(|e| format!("solver: {e}"))?;
    Ok(settings)
}

/// Resolves and checks boundary-layer settings from a `[boundary_layer]` section.
pub fn boundary_layer_settings(overrides: &toml::Table) -> Result<BoundaryLayerSettings, String> {
    let settings = overlay_settings(
        &BoundaryLayerSettings::default(),
        overrides,
        "boundary_layer",
    )?;
    reject_unknown_keys(&settings, overrides, "boundary_layer")?;
    settings
        .validate()
        .map_err(|e| format!("boundary_layer: {e}"))?;
    Ok(settings)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn table(text: &str) -> toml::Table {
        toml::from_str(text).expect("test TOML")
    }

    #[test]
    fn misspelt_nested_key_is_named() {
        let err = euler_settings(&table("[convergence]\nmax_iteration = 5\n")).unwrap_err();
        assert!(err.contains("solver.convergence.max_iteration"), "{err}");
    }

    #[test]
    fn known_keys_and_options_pass() {
        let s = euler_settings(&table(
            "freeze_limiter_after_iterations = 10\n[convergence]\nmax_iterations = 5\nresidual_drop_orders = 3.0\n",
        ))
        .expect("valid settings");
        assert_eq!(s.convergence.max_iterations, 5);
        assert_eq!(s.freeze_limiter_after_iterations, Some(10));
    }

    #[test]
    fn non_positive_residual_drop_is_rejected() {
        let err =
            euler_settings(&table("[convergence]\nresidual_drop_orders = -3.0\n")).unwrap_err();
        assert!(err.contains("residual_drop_orders"), "{err}");
    }

    #[test]
    fn misspelt_boundary_layer_key_is_named() {
        let err = boundary_layer_settings(&table("wall_temprature = 300.0\n")).unwrap_err();
        // Caught by serde (the type denies unknown fields) or by the key check.
        assert!(err.contains("wall_temprature"), "{err}");
    }
}
