//! The mode switches of the Coulomb-friction joints, between steps (the
//! law and its lock rows: `dynamics::friction`).
//!
//! * slip → stick when the joint rate reverses during a step (θ̇·direction
//!   ≤ 0): the coordinate is held where it is, and the velocities are
//!   projected onto the new constraint set in the mass-weighted norm (the
//!   impulsive stop of the joint, v⁺ = v − M⁻¹Gᵀ(GM⁻¹Gᵀ)⁻¹ G v);
//! * stick → slip when the holding effort exceeds the friction, |λ| > μ: the
//!   joint slips in the direction the other forces push it, sign(λ) (the lock
//!   row is g = sin(θ − θ_s) or s − s_s, ∂g/∂θ = 1 at the lock, so the
//!   lock applies −λ to the joint coordinate and the rest of the system
//!   applies +λ).
//!
//! Events are located to the step: a joint stops at the end of the step in
//! which its rate reversed, with an overshoot of O(h) in velocity.

use crate::dynamics::friction::FrictionMode;
use crate::dynamics::joint_coordinates::joint_coordinate_at;
use crate::dynamics::servo::Setpoint;
use crate::dynamics::{forward, update_kinematics_and_mass, Loads, Stabilization, Workspace};
use crate::integrate::projection::project_velocities;
use crate::model::Model;

use super::{SimError, State};

/// A joint rate this small at the start counts as at rest (rad/s or m/s):
/// the initial velocity projection leaves round-off of ~1e-16. (Before the
/// first classification every friction joint is `Slip` with direction 0.)
const AT_REST: f64 = 1e-12;

/// Switch modes at the current state (`state.friction`, handed to the
/// workspace's blocks too); `Ok(true)` when any mode changed (the
/// right-hand side is then discontinuous: multistep methods restart).
pub fn update_modes(
    model: &Model,
    state: &mut State,
    commanded: &[Setpoint],
    ws: &mut Workspace,
) -> Result<bool, SimError> {
    if ws.compiled.friction_blocks.is_empty() {
        return Ok(false);
    }
    state.load_friction(ws);
    let changed = switch(model, state, commanded, ws);
    for (mode, blk) in state.friction.iter_mut().zip(&ws.blocks) {
        *mode = blk.friction;
    }
    changed
}

fn switch(
    model: &Model,
    state: &mut State,
    commanded: &[Setpoint],
    ws: &mut Workspace,
) -> Result<bool, SimError> {
    let State {
        dynamics: state,
        lagged_loads,
        ..
    } = state;
    update_kinematics_and_mass(model, state, ws)?;
    let mut changed = false;
    let mut stopped = false;
    for k in 0..ws.compiled.friction_blocks.len() {
        let i = ws.compiled.friction_blocks[k];
        let Some(FrictionMode::Slip { direction }) = ws.blocks[i].friction else {
            continue;
        };
        let (coordinate, rate) = joint_coordinate_at(model, ws, ws.blocks[i].joint)
            .expect("friction rows exist only on joints with one coordinate");
        let reversed = if direction == 0.0 {
            rate.abs() <= AT_REST
        } else {
            rate * direction <= 0.0
        };
        let mode = if reversed {
            stopped = true;
            FrictionMode::Stick { coordinate }
        } else {
            FrictionMode::Slip {
                direction: rate.signum(),
            }
        };
        changed |= Some(mode) != ws.blocks[i].friction;
        ws.blocks[i].friction = Some(mode);
    }
    if stopped {
        project_velocities(model, state, ws)?;
    }
    if !ws
        .compiled
        .friction_blocks
        .iter()
        .any(|&i| matches!(ws.blocks[i].friction, Some(FrictionMode::Stick { .. })))
    {
        return Ok(changed);
    }
    // The holding efforts at this state.
    let mut loads = Loads {
        lagged: lagged_loads,
        commanded,
    };
    forward(model, state, &mut loads, &Stabilization::None, ws)?;
    for k in 0..ws.compiled.friction_blocks.len() {
        let i = ws.compiled.friction_blocks[k];
        let blk = &ws.blocks[i];
        let Some(FrictionMode::Stick { .. }) = blk.friction else {
            continue;
        };
        let holding = ws.lambda[blk.row0 + blk.rows - 1];
        if holding.abs() > model.joints[blk.joint].friction {
            ws.blocks[i].friction = Some(FrictionMode::Slip {
                direction: holding.signum(),
            });
            changed = true;
        }
    }
    Ok(changed)
}
