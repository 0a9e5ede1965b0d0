//! Joint coordinates derived from the body states (docs/interface.md §3):
//! revolute/continuous = angle of the child joint frame about the axis
//! relative to the parent joint frame, θ = atan2(c(a₁)·p(a₂), c(a₁)·p(a₁));
//! prismatic = displacement d·p(a) along the axis.

use nalgebra::Vector3;

use crate::model::{Joint, JointKind, Model};

use super::kinematics::{frame_kinematics, frame_pose, FrameKinematics};
use super::Workspace;

fn along(fk: &FrameKinematics, d: &Vector3<f64>) -> (Vector3<f64>, Vector3<f64>) {
    (
        fk.axes[0] * d[0] + fk.axes[1] * d[1] + fk.axes[2] * d[2],
        fk.axes_vel[0] * d[0] + fk.axes_vel[1] * d[1] + fk.axes_vel[2] * d[2],
    )
}

/// (coordinate, rate) of a joint with one coordinate, from its two frames;
/// `None` for fixed, spherical, floating and planar joints. The angle is in (−π, π]; callers
/// unwrap it (`unwrap_angle`).
pub fn joint_coordinate(
    joint: &Joint,
    basis: &[Vector3<f64>; 3],
    parent: &FrameKinematics,
    child: &FrameKinematics,
) -> Option<(f64, f64)> {
    let [a1, a2, a] = basis;
    match joint.kind {
        JointKind::Revolute | JointKind::Continuous => {
            let (p1, p1d) = along(parent, a1);
            let (p2, p2d) = along(parent, a2);
            let (c1, c1d) = along(child, a1);
            let (x, y) = (c1.dot(&p1), c1.dot(&p2));
            let xd = c1d.dot(&p1) + c1.dot(&p1d);
            let yd = c1d.dot(&p2) + c1.dot(&p2d);
            Some((y.atan2(x), (x * yd - y * xd) / (x * x + y * y)))
        }
        JointKind::Prismatic => {
            let (u, ud) = along(parent, a);
            let d = child.pos - parent.pos;
            let dd = child.vel - parent.vel;
            Some((d.dot(&u), dd.dot(&u) + d.dot(&ud)))
        }
        JointKind::Fixed | JointKind::Spherical | JointKind::Floating | JointKind::Planar => None,
    }
}

/// `joint_coordinate` of joint `ji` at the kinematics in `ws`.
pub fn joint_coordinate_at(model: &Model, ws: &Workspace, ji: usize) -> Option<(f64, f64)> {
    let joint = &model.joints[ji];
    let fp = frame_kinematics(model, &ws.bodies, &joint.parent);
    let fc = frame_kinematics(model, &ws.bodies, &joint.child);
    joint_coordinate(joint, &ws.compiled.joint_basis[ji], &fp, &fc)
}

/// The coordinate of joint `ji` alone (no rate), from the frame poses:
/// `joint_coordinate_at`'s first value at less cost.
pub fn joint_position_at(model: &Model, ws: &Workspace, ji: usize) -> Option<f64> {
    let joint = &model.joints[ji];
    let (pos_p, axes_p) = frame_pose(model, &ws.bodies, &joint.parent);
    let (pos_c, axes_c) = frame_pose(model, &ws.bodies, &joint.child);
    let along = |axes: &[Vector3<f64>; 3], d: &Vector3<f64>| {
        axes[0] * d[0] + axes[1] * d[1] + axes[2] * d[2]
    };
    let [a1, a2, a] = &ws.compiled.joint_basis[ji];
    match joint.kind {
        JointKind::Revolute | JointKind::Continuous => {
            let c1 = along(&axes_c, a1);
            Some(
                c1.dot(&along(&axes_p, a2))
                    .atan2(c1.dot(&along(&axes_p, a1))),
            )
        }
        JointKind::Prismatic => Some((pos_c - pos_p).dot(&along(&axes_p, a))),
        JointKind::Fixed | JointKind::Spherical | JointKind::Floating | JointKind::Planar => None,
    }
}

/// The angle θ + 2πk nearest to `previous`: a rotation joint's coordinate
/// followed continuously (steps between calls turn it by less than π).
pub fn unwrap_angle(previous: f64, angle: f64) -> f64 {
    use std::f64::consts::PI;
    previous + (angle - previous + PI).rem_euclid(2.0 * PI) - PI
}

/// The world direction of the joint axis on the parent side, p(a).
pub fn parent_axis(parent: &FrameKinematics, basis: &[Vector3<f64>; 3]) -> Vector3<f64> {
    along(parent, &basis[2]).0
}
