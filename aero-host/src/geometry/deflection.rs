//! Control-surface deflections: parsing (`body_flap=-20,elevon_left=5`,
//! degrees at the user edge) and rigid rotation of tagged parts about their
//! hinge lines.
//!
//! Sign conventions (thesis ch. 3, horus-2b.md): body flap and elevons
//! positive trailing edge down; rudders positive clockwise seen from above.

use super::surface::{cross, dot, norm, sub, SurfaceMesh};
use super::GeometryError;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// How a control surface's positive deflection is defined.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ControlKind {
    /// Hinge roughly along y; positive = trailing edge down.
    Flap,
    /// Hinge roughly along z; positive = clockwise seen from above.
    Rudder,
}

/// A deflectable wall part and its hinge line.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ControlSurface {
    /// Part name in the surface mesh.
    pub part: String,
    /// A point on the hinge line, m.
    pub hinge_point: [f64; 3],
    /// Unit hinge direction: +y component for flaps, +z for rudders.
    pub hinge_axis: [f64; 3],
    /// Sign convention.
    pub kind: ControlKind,
}

impl ControlSurface {
    /// A flap-type surface (elevon, body flap) with a hinge along +y.
    pub fn flap(part: &str, hinge_point: [f64; 3]) -> Self {
        Self {
            part: part.to_owned(),
            hinge_point,
            hinge_axis: [0.0, 1.0, 0.0],
            kind: ControlKind::Flap,
        }
    }

    /// A rudder with a vertical hinge.
    pub fn rudder(part: &str, hinge_point: [f64; 3]) -> Self {
        Self {
            part: part.to_owned(),
            hinge_point,
            hinge_axis: [0.0, 0.0, 1.0],
            kind: ControlKind::Rudder,
        }
    }

    /// The surface mirrored to the other side (`y -> -y`), same sign convention.
    pub fn mirrored(&self, part: String) -> Self {
        let [px, py, pz] = self.hinge_point;
        let [ax, ay, az] = self.hinge_axis;
        let mut axis = [ax, -ay, az];
        let reference = match self.kind {
            ControlKind::Flap => 1,
            ControlKind::Rudder => 2,
        };
        if axis[reference] < 0.0 {
            axis = axis.map(|c| -c);
        }
        Self {
            part,
            hinge_point: [px, -py, pz],
            hinge_axis: axis,
            kind: self.kind,
        }
    }

    /// Right-hand rotation angle about `hinge_axis` for deflection `delta` (rad).
    pub fn rotation_angle(&self, delta: f64) -> f64 {
        match self.kind {
            // About +y, a positive right-hand rotation moves an aft point down.
            ControlKind::Flap => delta,
            // About +z, a positive right-hand rotation is counter-clockwise from above.
            ControlKind::Rudder => -delta,
        }
    }

    /// Rotates point `p` by deflection `delta` (rad).
    pub fn rotate(&self, p: [f64; 3], delta: f64) -> [f64; 3] {
        rotate_about(
            p,
            self.hinge_point,
            self.hinge_axis,
            self.rotation_angle(delta),
        )
    }
}

/// Rodrigues rotation of `p` by `angle` about the line through `origin` along unit `axis`.
pub fn rotate_about(p: [f64; 3], origin: [f64; 3], axis: [f64; 3], angle: f64) -> [f64; 3] {
    let k = axis.map(|c| c / norm(axis));
    let v = sub(p, origin);
    let (s, c) = angle.sin_cos();
    let kxv = cross(k, v);
    let kdv = dot(k, v);
    [0, 1, 2].map(|i| origin[i] + v[i] * c + kxv[i] * s + k[i] * kdv * (1.0 - c))
}

/// Requested deflections, radians, by part name.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Deflections {
    /// Part name -> deflection, rad.
    pub angles: BTreeMap<String, f64>,
}

impl Deflections {
    /// No deflection.
    pub fn none() -> Self {
        Self::default()
    }

    /// Parses `body_flap=-20,elevon_left=5` (degrees). Empty input means none.
    pub fn parse_deg(text: &str) -> Result<Self, GeometryError> {
        let mut angles = BTreeMap::new();
        for token in text.split(',').map(str::trim).filter(|t| !t.is_empty()) {
            let bad = |reason: &str| GeometryError::BadDeflection {
                token: token.to_owned(),
                reason: reason.to_owned(),
            };
            let (name, value) = token
                .split_once('=')
                .ok_or_else(|| bad("expected name=degrees"))?;
            let name = name.trim();
            if name.is_empty() || !name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_') {
                return Err(bad("part name must be letters, digits and '_'"));
            }
            let deg: f64 = value
                .trim()
                .parse()
                .map_err(|_| bad("degrees must be a number"))?;
            if !deg.is_finite() || deg.abs() > 60.0 {
                return Err(bad("deflection must be finite and within +-60 deg"));
            }
            if angles.insert(name.to_owned(), deg.to_radians()).is_some() {
                return Err(bad("part given twice"));
            }
        }
        Ok(Self { angles })
    }

    /// Sets one deflection in degrees (user edge).
    pub fn with_deg(mut self, part: &str, deg: f64) -> Self {
        self.angles.insert(part.to_owned(), deg.to_radians());
        self
    }

    /// Canonical text form, degrees (`body_flap=-20,elevon_left=5`).
    pub fn to_deg_string(&self) -> String {
        self.angles
            .iter()
            .map(|(k, v)| format!("{k}={}", v.to_degrees()))
            .collect::<Vec<_>>()
            .join(",")
    }
}

/// Applies `deflections` to `surface` in place. A half model (open on y = 0)
/// carries only the right-hand parts; a `_left` deflection is accepted there
/// only if it equals the `_right` one (symmetric), otherwise it is an error.
pub fn apply_deflections(
    surface: &mut SurfaceMesh,
    controls: &[ControlSurface],
    deflections: &Deflections,
) -> Result<(), GeometryError> {
    let half = surface.symmetry_planes_y.contains(&0.0);
    for (name, &delta) in &deflections.angles {
        if let Some(control) = controls.iter().find(|c| &c.part == name) {
            rotate_part(surface, control, delta)?;
            continue;
        }
        let mirror = name
            .strip_suffix("_left")
            .map(|base| format!("{base}_right"));
        match mirror {
            Some(right) if half && controls.iter().any(|c| c.part == right) => {
                let right_delta = deflections.angles.get(&right).copied().unwrap_or(0.0);
                if (right_delta - delta).abs() > 1e-12 {
                    return Err(GeometryError::AsymmetricOnHalfModel { part: name.clone() });
                }
            }
            _ => {
                return Err(GeometryError::UnknownControlSurface {
                    part: name.clone(),
                    known: controls
                        .iter()
                        .map(|c| c.part.clone())
                        .collect::<Vec<_>>()
                        .join(", "),
                })
            }
        }
    }
    Ok(())
}

/// Nodes used by triangles of `part`, sorted.
pub fn part_nodes(surface: &SurfaceMesh, part: u32) -> Vec<u32> {
    let mut nodes: Vec<u32> = surface
        .triangles
        .iter()
        .zip(&surface.triangle_part)
        .filter(|(_, &p)| p == part)
        .flat_map(|(t, _)| t.iter().copied())
        .collect();
    nodes.sort_unstable();
    nodes.dedup();
    nodes
}

fn rotate_part(
    surface: &mut SurfaceMesh,
    control: &ControlSurface,
    delta: f64,
) -> Result<(), GeometryError> {
    let part =
        surface
            .find_part(&control.part)
            .ok_or_else(|| GeometryError::UnknownControlSurface {
                part: control.part.clone(),
                known: surface.part_names.join(", "),
            })?;
    for n in part_nodes(surface, part) {
        let p = surface.nodes[n as usize];
        surface.nodes[n as usize] = control.rotate(p, delta);
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parse_reads_degrees_and_names_bad_tokens() {
        let d = Deflections::parse_deg("body_flap=-20, elevon_left=5").unwrap();
        assert!((d.angles["body_flap"] + 20f64.to_radians()).abs() < 1e-15);
        assert!((d.angles["elevon_left"] - 5f64.to_radians()).abs() < 1e-15);
        assert!(Deflections::parse_deg("").unwrap().angles.is_empty());
        for bad in [
            "body_flap",
            "body_flap=abc",
            "=5",
            "a b=3",
            "x=1,x=2",
            "x=100",
        ] {
            match Deflections::parse_deg(bad) {
                Err(GeometryError::BadDeflection { token, .. }) => {
                    assert!(bad.contains(token.as_str()))
                }
                other => panic!("{bad}: expected BadDeflection, got {other:?}"),
            }
        }
    }

    #[test]
    fn sign_conventions_match_horus_2b_md() {
        // horus-2b.md: flaps/elevons positive trailing edge down; rudders
        // positive clockwise seen from above (trailing edge towards -y, x aft).
        let flap = ControlSurface::flap("body_flap", [0.0; 3]);
        let te = flap.rotate([1.0, 0.0, 0.0], 10f64.to_radians());
        assert!(te[2] < 0.0 && te[0] > 0.9);
        let rudder = ControlSurface::rudder("rudder_right", [0.0; 3]);
        let te = rudder.rotate([1.0, 0.0, 0.0], 10f64.to_radians());
        assert!(
            te[1] < 0.0,
            "clockwise from above moves an aft point to -y: {te:?}"
        );
        let left = rudder.mirrored("rudder_left".into());
        assert_eq!(
            left.rotate([1.0, 0.0, 0.0], 0.1),
            rudder.rotate([1.0, 0.0, 0.0], 0.1)
        );
        let flap_left =
            ControlSurface::flap("elevon_right", [20.0, 4.0, 0.0]).mirrored("elevon_left".into());
        let te = flap_left.rotate([21.0, -4.0, 0.0], 0.1);
        assert!(te[2] < 0.0 && (te[1] + 4.0).abs() < 1e-12);
    }
}
