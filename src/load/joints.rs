//! Joints and spring ends as constraints between attachments: body index,
//! joint frame in the link frame, and the beam node on flexible bodies
//! (docs/interface.md §3).

use std::path::Path;

use nalgebra::{Isometry3, Vector3};

use super::stations::{station_of, ON_BEAM_TOLERANCE};
use super::tree::TreeJoint;
use super::xml::{describe, pose};
use crate::error::{Error, Result};
use crate::model::{Attachment, Body, FlexibleBody, Joint, JointKind, JointLimit};

/// Builds joint attachments: body index, frame, and beam node on flexible bodies.
pub struct Attacher<'a> {
    pub urdf: &'a Path,
    pub ground: &'a str,
    pub bodies: &'a [Body],
}

impl Attacher<'_> {
    /// The side of a joint or spring on `link` with the joint `frame` in the
    /// link frame. The ground link sits at the world origin, so its frame is
    /// already the world frame. `at` names the element for errors.
    pub fn attachment(&self, link: &str, frame: Isometry3<f64>, at: &str) -> Result<Attachment> {
        if link == self.ground {
            return Ok(Attachment {
                link: link.to_string(),
                body: None,
                frame,
                node: None,
            });
        }
        let index = self
            .bodies
            .iter()
            .position(|b| b.name == link)
            .ok_or_else(|| Error::input(self.urdf, at, format!("link '{link}' does not exist")))?;
        let node = match &self.bodies[index].flexible {
            Some(flex) => Some(node_at(self.urdf, at, flex, &frame.translation.vector)?),
            None => None,
        };
        Ok(Attachment {
            link: link.to_string(),
            body: Some(index),
            frame,
            node,
        })
    }
}

/// The beam node of `flex` nearest to `point` (link frame), within the
/// on-beam tolerance (stations closer than that were merged into one node).
fn node_at(urdf: &Path, at: &str, flex: &FlexibleBody, point: &Vector3<f64>) -> Result<usize> {
    let station =
        station_of(&flex.beam, point).map_err(|m| Error::input(urdf, at, m.to_string()))?;
    let tolerance = ON_BEAM_TOLERANCE * flex.beam.length;
    flex.node_stations
        .iter()
        .enumerate()
        .map(|(i, s)| (i, (s - station).abs()))
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .filter(|(_, distance)| *distance <= tolerance)
        .map(|(i, _)| i)
        .ok_or_else(|| {
            Error::input(
                urdf,
                at,
                format!("the beam mesh has no node at station {station} m"),
            )
        })
}

/// A URDF tree joint: parent side at `<origin>`, child side at the child link origin.
pub fn tree_joint(attach: &Attacher, j: &TreeJoint) -> Result<Joint> {
    let u = &j.urdf;
    let at = describe(j.node);
    let kind = match u.joint_type {
        urdf_rs::JointType::Revolute => JointKind::Revolute,
        urdf_rs::JointType::Continuous => JointKind::Continuous,
        urdf_rs::JointType::Prismatic => JointKind::Prismatic,
        urdf_rs::JointType::Fixed => JointKind::Fixed,
        urdf_rs::JointType::Spherical => JointKind::Spherical,
        urdf_rs::JointType::Floating => JointKind::Floating,
        urdf_rs::JointType::Planar => JointKind::Planar,
    };
    let origin = pose(Vector3::from(u.origin.xyz.0), Vector3::from(u.origin.rpy.0));
    let (damping, friction) = u
        .dynamics
        .as_ref()
        .map_or((0.0, 0.0), |d| (d.damping, d.friction));
    if damping < 0.0 || friction < 0.0 {
        return Err(Error::input(
            attach.urdf,
            at,
            format!(
                "joint '{}': <dynamics> damping and friction must be ≥ 0",
                u.name
            ),
        ));
    }
    Ok(Joint {
        name: u.name.clone(),
        kind,
        parent: attach.attachment(&u.parent.link, origin, &at)?,
        child: attach.attachment(&u.child.link, Isometry3::identity(), &at)?,
        axis: unit_axis(attach.urdf, &at, &u.name, kind, Vector3::from(u.axis.xyz.0))?,
        limit: j.has_limit.then_some(JointLimit {
            lower: u.limit.lower,
            upper: u.limit.upper,
            effort: u.limit.effort,
            velocity: u.limit.velocity,
        }),
        damping,
        friction,
        is_loop: false,
    })
}

/// The normalised joint axis; a zero axis is an error for joints that move
/// along it and for planar joints (their plane normal).
pub fn unit_axis(
    urdf: &Path,
    at: &str,
    name: &str,
    kind: JointKind,
    axis: Vector3<f64>,
) -> Result<Vector3<f64>> {
    let norm = axis.norm();
    if norm > 1e-12 {
        Ok(axis / norm)
    } else if kind.has_coordinate() || kind == JointKind::Planar {
        Err(Error::input(
            urdf,
            at,
            format!(
                "joint '{name}': <axis xyz=\"{} {} {}\"> has zero length",
                axis.x, axis.y, axis.z
            ),
        ))
    } else {
        Ok(Vector3::x())
    }
}
