//! `initial.planar.<joint>`: the start of a planar joint's child in the
//! joint's plane (docs/interface.md §2). The plane is spanned by the joint
//! basis (a₁, a₂) of the joint axis a (`dynamics::constraints::axis_basis`,
//! the axes of the joint's constraint equations, docs/theory.md §6.2), all
//! in the parent joint frame (parent link frame × joint `<origin>`).

use serde::Deserialize;

use super::SceneError;

/// One planar joint's start, as written in the scene.
#[derive(Debug, Clone, Default, PartialEq, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct PlanarInitial {
    /// Child link origin along (a₁, a₂), m [0, 0].
    pub position: [f64; 2],
    /// Rotation of the child about a, rad [0].
    pub angle: f64,
    /// Velocity of the child link origin relative to the joint frame along
    /// (a₁, a₂), m/s [0, 0].
    pub linear_velocity: [f64; 2],
    /// Angular velocity of the child relative to the parent about a, rad/s [0].
    pub angular_velocity: f64,
}

impl PlanarInitial {
    /// Finite numbers; `key` is the scene key of this joint
    /// (`initial.planar.JOINT`).
    pub fn validate(&self, key: &str) -> Result<(), SceneError> {
        let fields: [(&str, &[f64]); 4] = [
            ("position", &self.position),
            ("angle", &[self.angle]),
            ("linear_velocity", &self.linear_velocity),
            ("angular_velocity", &[self.angular_velocity]),
        ];
        for (name, v) in fields {
            if !v.iter().all(|x| x.is_finite()) {
                return Err(SceneError::new(
                    format!("{key}.{name}"),
                    format!("must be finite numbers, got {v:?}"),
                ));
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn non_finite_values_name_the_key() {
        let inf = PlanarInitial {
            angular_velocity: f64::INFINITY,
            ..Default::default()
        };
        let e = inf.validate("initial.planar.table").unwrap_err();
        assert_eq!(e.key, "initial.planar.table.angular_velocity");
        let nan = PlanarInitial {
            position: [0.0, f64::NAN],
            ..Default::default()
        };
        let e = nan.validate("initial.planar.table").unwrap_err();
        assert_eq!(e.key, "initial.planar.table.position");
        PlanarInitial::default().validate("k").unwrap();
    }
}
