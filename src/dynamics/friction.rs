//! Coulomb joint friction (effect `joint_friction`, URDF `<dynamics
//! friction>` = μ, N·m or N) as a set-valued law, not a regularised one:
//!
//!   slip:  τ_f = −μ sign(θ̇)            (θ̇ ≠ 0)
//!   stick: θ̇ = 0 and |τ_f| ≤ μ          (τ_f is whatever holds the joint)
//!
//! The law is resolved as a hybrid system whose mode changes only between
//! steps (an event-driven, "switch model" treatment in the sense of Pfeiffer &
//! Glocker, *Multibody Dynamics with Unilateral Contacts*, 1996, ch. 5):
//! while slipping the friction is a constant generalized force opposing the
//! direction the joint slips in (fixed over a step, so every integrator sees
//! a smooth right-hand side); while sticking the joint's lock row (see
//! `constraints`) holds the coordinate, and its multiplier λ is the holding
//! effort. `sim::friction` switches slip → stick when θ̇ reverses during a
//! step, and stick → slip when |λ| exceeds μ. There is no regularising
//! velocity band and no creep: a stuck joint stays exactly where it stopped.

use nalgebra::Vector3;

use crate::model::Model;

use super::joint_coordinates::parent_axis;
use super::kinematics::frame_kinematics;
use super::Workspace;

/// The stick–slip mode of one Coulomb-friction joint.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum FrictionMode {
    /// Slipping in `direction` (±1): friction −μ·direction.
    Slip { direction: f64 },
    /// Stuck at joint coordinate `coordinate` (rad or m).
    Stick { coordinate: f64 },
}

/// The slip friction effort −μ·direction of constraint block `i` and the
/// world direction of its joint axis, as (joint, effort, axis); `None` when
/// the block has no friction or sticks.
pub fn slip_effort(model: &Model, ws: &Workspace, i: usize) -> Option<(usize, f64, Vector3<f64>)> {
    let blk = &ws.blocks[i];
    let Some(FrictionMode::Slip { direction }) = blk.friction else {
        return None;
    };
    let joint = &model.joints[blk.joint];
    let fp = frame_kinematics(model, &ws.bodies, &joint.parent);
    let axis = parent_axis(&fp, &ws.compiled.joint_basis[blk.joint]);
    Some((blk.joint, -joint.friction * direction, axis))
}
