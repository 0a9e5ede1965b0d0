//! Joints: tree joints from URDF and `<loop_joint>`s, all treated as
//! constraints between two bodies (or a body and the ground).

use nalgebra::{Isometry3, Vector3};

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum JointKind {
    Revolute,
    Continuous,
    Prismatic,
    Fixed,
    Spherical,
    /// A free body: no constraint equation (docs/interface.md §3).
    Floating,
    /// The child moves in the plane normal to the axis: two translations
    /// in the plane and the rotation about the axis.
    Planar,
}

impl JointKind {
    /// Scalar constraint equations the joint imposes.
    pub fn equation_count(self) -> usize {
        match self {
            JointKind::Revolute | JointKind::Continuous | JointKind::Prismatic => 5,
            JointKind::Fixed => 6,
            JointKind::Spherical | JointKind::Planar => 3,
            JointKind::Floating => 0,
        }
    }

    /// Whether the joint has one scalar coordinate (angle or displacement);
    /// floating and planar joints have several and are not in `joint_states`.
    pub fn has_coordinate(self) -> bool {
        matches!(
            self,
            JointKind::Revolute | JointKind::Continuous | JointKind::Prismatic
        )
    }

    pub fn as_str(self) -> &'static str {
        match self {
            JointKind::Revolute => "revolute",
            JointKind::Continuous => "continuous",
            JointKind::Prismatic => "prismatic",
            JointKind::Fixed => "fixed",
            JointKind::Spherical => "spherical",
            JointKind::Floating => "floating",
            JointKind::Planar => "planar",
        }
    }
}

/// One side of a joint: which body, and where the joint frame sits on it.
#[derive(Debug, Clone, PartialEq)]
pub struct Attachment {
    /// Link name (a ground link or a body).
    pub link: String,
    /// Body index, `None` for the ground (world-fixed links).
    pub body: Option<usize>,
    /// Joint frame in the link frame (undeformed configuration). For a ground
    /// link this is already the joint frame in the world frame.
    pub frame: Isometry3<f64>,
    /// Beam node carrying the joint frame when the link is flexible: the
    /// frame moves with the node's translation and small rotation.
    pub node: Option<usize>,
}

/// URDF `<limit>`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JointLimit {
    pub lower: f64,
    pub upper: f64,
    pub effort: f64,
    pub velocity: f64,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Joint {
    pub name: String,
    pub kind: JointKind,
    pub parent: Attachment,
    pub child: Attachment,
    /// Unit joint axis in the joint frame (revolute, continuous, prismatic;
    /// the plane normal of a planar joint).
    pub axis: Vector3<f64>,
    pub limit: Option<JointLimit>,
    /// Viscous damping from `<dynamics damping>`, N·m·s/rad or N·s/m.
    pub damping: f64,
    /// Coulomb friction from `<dynamics friction>`, N·m or N.
    pub friction: f64,
    /// A `<loop_joint>` (closes a kinematic loop) rather than a tree joint.
    pub is_loop: bool,
}
