//! `initial.floating.<joint>`: the start pose and twist of a floating
//! joint's child (docs/interface.md §2), relative to the parent joint frame
//! (parent link frame × joint `<origin>`) and expressed in it.

use nalgebra::{Isometry3, Quaternion, Translation3, UnitQuaternion, Vector3};
use serde::Deserialize;

use super::SceneError;

/// How far |q| may be from 1 (a quaternion written with about seven
/// significant digits); it is then normalised.
pub const UNIT_QUATERNION_TOLERANCE: f64 = 1e-6;

/// One floating joint's start, as written in the scene.
#[derive(Debug, Clone, Default, PartialEq, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct FloatingInitial {
    /// Child link origin in the joint frame, m [0, 0, 0].
    pub position: [f64; 3],
    /// Fixed-axis roll, pitch, yaw as URDF `rpy`, rad (at most one of
    /// `orientation_rpy` and `quaternion`) [identity].
    pub orientation_rpy: Option<[f64; 3]>,
    /// Unit quaternion [x, y, z, w] (ROS order).
    pub quaternion: Option<[f64; 4]>,
    /// Velocity of the child link origin relative to the joint frame,
    /// expressed in it, m/s [0, 0, 0].
    pub linear_velocity: [f64; 3],
    /// Angular velocity of the child relative to the parent, expressed in
    /// the joint frame, rad/s [0, 0, 0].
    pub angular_velocity: [f64; 3],
}

impl FloatingInitial {
    /// Finite numbers, one orientation form, a unit quaternion; `key` is
    /// the scene key of this joint (`initial.floating.JOINT`).
    pub fn validate(&self, key: &str) -> Result<(), SceneError> {
        let finite = |name: &str, v: &[f64]| {
            if v.iter().all(|x| x.is_finite()) {
                Ok(())
            } else {
                Err(SceneError::new(
                    format!("{key}.{name}"),
                    format!("must be finite numbers, got {v:?}"),
                ))
            }
        };
        finite("position", &self.position)?;
        finite("linear_velocity", &self.linear_velocity)?;
        finite("angular_velocity", &self.angular_velocity)?;
        if let Some(rpy) = &self.orientation_rpy {
            finite("orientation_rpy", rpy)?;
        }
        if let Some(q) = &self.quaternion {
            finite("quaternion", q)?;
            let norm = q.iter().map(|x| x * x).sum::<f64>().sqrt();
            if (norm - 1.0).abs() > UNIT_QUATERNION_TOLERANCE {
                return Err(SceneError::new(
                    format!("{key}.quaternion"),
                    format!(
                        "must be a unit quaternion [x, y, z, w], got norm {norm} \
                         (allowed 1 ± {UNIT_QUATERNION_TOLERANCE:e})"
                    ),
                ));
            }
        }
        if self.orientation_rpy.is_some() && self.quaternion.is_some() {
            return Err(SceneError::new(
                key,
                "give the orientation once: orientation_rpy or quaternion, not both",
            ));
        }
        Ok(())
    }

    /// The child link frame in the joint frame (after `validate`).
    pub fn pose(&self) -> Isometry3<f64> {
        let rotation = match (&self.orientation_rpy, &self.quaternion) {
            (Some([r, p, y]), _) => UnitQuaternion::from_euler_angles(*r, *p, *y),
            (None, Some([x, y, z, w])) => {
                UnitQuaternion::from_quaternion(Quaternion::new(*w, *x, *y, *z))
            }
            (None, None) => UnitQuaternion::identity(),
        };
        Isometry3::from_parts(Translation3::from(Vector3::from(self.position)), rotation)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rpy_and_quaternion_give_the_same_pose() {
        let (r, p, y) = (0.3, -0.2, 1.1);
        let by_rpy = FloatingInitial {
            orientation_rpy: Some([r, p, y]),
            ..Default::default()
        };
        // q = q_z(y) q_y(p) q_x(r), written out (URDF fixed-axis rpy).
        let (cr, sr) = ((r / 2.0).cos(), (r / 2.0).sin());
        let (cp, sp) = ((p / 2.0).cos(), (p / 2.0).sin());
        let (cy, sy) = ((y / 2.0).cos(), (y / 2.0).sin());
        let q = [
            sr * cp * cy - cr * sp * sy,
            cr * sp * cy + sr * cp * sy,
            cr * cp * sy - sr * sp * cy,
            cr * cp * cy + sr * sp * sy,
        ];
        let by_q = FloatingInitial {
            quaternion: Some(q),
            ..Default::default()
        };
        by_q.validate("k").unwrap();
        let angle = by_rpy.pose().rotation.angle_to(&by_q.pose().rotation);
        assert!(angle < 1e-15, "{angle}");
    }

    #[test]
    fn hostile_values_name_the_key() {
        let nan = FloatingInitial {
            position: [0.0, f64::NAN, 0.0],
            ..Default::default()
        };
        let e = nan.validate("initial.floating.base").unwrap_err();
        assert_eq!(e.key, "initial.floating.base.position");
        let long = FloatingInitial {
            quaternion: Some([0.0, 0.0, 0.0, 1.01]),
            ..Default::default()
        };
        let e = long.validate("initial.floating.base").unwrap_err();
        assert_eq!(e.key, "initial.floating.base.quaternion");
        assert!(e.message.contains("unit quaternion"), "{}", e.message);
        let both = FloatingInitial {
            orientation_rpy: Some([0.0; 3]),
            quaternion: Some([0.0, 0.0, 0.0, 1.0]),
            ..Default::default()
        };
        let e = both.validate("initial.floating.base").unwrap_err();
        assert!(e.message.contains("not both"), "{}", e.message);
    }
}
