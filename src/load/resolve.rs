//! Scene settings resolved against the model: drives and initial values by
//! joint index.

use crate::model::{Drive, Model};
use crate::scene::Scene;
use crate::sim::{FloatingStart, InitialConditions, PlanarStart};

use super::Loaded;

/// The scene's drives by joint index (names were checked by `scene_check`).
pub fn drives(scene: &Scene, model: &Model) -> Vec<Drive> {
    scene
        .drives
        .iter()
        .filter_map(|(name, kind)| {
            model
                .joint_index(name)
                .map(|joint| Drive { joint, kind: *kind })
        })
        .collect()
}

impl Loaded {
    /// `initial.positions` / `initial.velocities` / `initial.floating` /
    /// `initial.planar` by joint index.
    pub fn initial_conditions(&self) -> InitialConditions {
        let by_index = |m: &std::collections::BTreeMap<String, f64>| {
            m.iter()
                .filter_map(|(name, v)| self.model.joint_index(name).map(|j| (j, *v)))
                .collect()
        };
        InitialConditions {
            positions: by_index(&self.scene.initial.positions),
            velocities: by_index(&self.scene.initial.velocities),
            floating: self
                .scene
                .initial
                .floating
                .iter()
                .filter_map(|(name, f)| {
                    let start = FloatingStart {
                        pose: f.pose(),
                        linear_velocity: f.linear_velocity.into(),
                        angular_velocity: f.angular_velocity.into(),
                    };
                    self.model.joint_index(name).map(|j| (j, start))
                })
                .collect(),
            planar: self
                .scene
                .initial
                .planar
                .iter()
                .filter_map(|(name, p)| {
                    let start = PlanarStart {
                        position: p.position,
                        angle: p.angle,
                        linear_velocity: p.linear_velocity,
                        angular_velocity: p.angular_velocity,
                    };
                    self.model.joint_index(name).map(|j| (j, start))
                })
                .collect(),
        }
    }

    /// The file scene errors are reported against (the scene, or the URDF given alone).
    pub fn scene_file(&self) -> &std::path::Path {
        self.scene_path.as_deref().unwrap_or(&self.urdf_path)
    }
}
