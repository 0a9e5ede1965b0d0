//! The equations of motion of the constrained flexible multibody system and
//! their evaluation: the stage functions of the step pipeline
//! (kinematics → mass matrix → forces → constraints → saddle-point solve).
//!
//! Nothing here knows about ROS or MCAP.

pub mod articulated_body;
mod compiled;
pub mod constraints;
pub mod energy;
mod error;
pub mod forces;
pub mod frequency;
pub mod friction;
pub mod geometric_stiffening;
pub mod joint_coordinates;
pub mod kinematics;
pub mod kkt;
mod layout;
pub mod mass_matrix;
mod ordering;
pub mod saddle_point;
pub mod servo;
mod state;
mod workspace;

pub use compiled::{Compiled, SolverPath};
pub use error::DynamicsError;
pub use kinematics::BodyKinematics;
pub use layout::Layout;
pub use state::State;
pub use workspace::Workspace;

use nalgebra::{DVector, Vector3};

use crate::model::{DriveKind, Effect, JointKind, Model};

use constraints::evaluate_constraints;
use geometric_stiffening::LaggedLoads;
use joint_coordinates::{joint_coordinate, parent_axis};
use kinematics::{frame_kinematics, update_body_kinematics};
use mass_matrix::update_body_mass_matrix;
use servo::Setpoint;

/// What the evaluations of a step read besides the point (t, q, v): the
/// lagged loads of geometric stiffening, which they feed (`forward`), and
/// the commanded setpoint of each joint (`command` drives), the step's
/// inputs (from `sim::Controls`; the integrators only pass them on).
pub struct Loads<'a> {
    pub lagged: &'a mut LaggedLoads,
    pub commanded: &'a [Setpoint],
}

/// How the constraint drift is treated (docs/theory.md §6). Projection acts after
/// each step (see `integrate::project`); in the evaluation it is `None`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Stabilization {
    None,
    /// g̈ + 2α ġ + β² g = 0.
    Baumgarte {
        alpha: f64,
        beta: f64,
    },
    /// Gauss–Newton projection of positions, then velocities, with the
    /// mass-weighted norm, to `tolerance` in at most `max_iterations`.
    Projection {
        tolerance: f64,
        max_iterations: usize,
    },
}

/// Stages 1–2: body kinematics and (where they vary) the body mass matrices.
pub fn update_kinematics_and_mass(
    model: &Model,
    state: &State,
    ws: &mut Workspace,
) -> Result<(), DynamicsError> {
    ws.evaluated_at.valid = false;
    update_body_kinematics(&ws.compiled.layout, state, &mut ws.bodies);
    for (b, body) in model.bodies.iter().enumerate() {
        if !ws.compiled.mass_varies[b] {
            continue;
        }
        ws.inertia[b].update(body, &ws.bodies[b].p);
        update_body_mass_matrix(&ws.inertia[b], &mut ws.mass_body[b]);
        if !ws.mass_factor[b].factor_unit_modal(&ws.mass_body[b]) {
            return Err(DynamicsError::MassNotPositiveDefinite {
                link: body.name.clone(),
                amplitude: ws.bodies[b].p.amax(),
            });
        }
    }
    Ok(())
}

/// Stage 3: generalized forces f of every effect the scene lists.
/// `lagged`: v̇ and λ of the previous evaluation (`geometric_stiffening`);
/// `commanded`: each joint's setpoint (`command` drives; none: zero, servo off).
pub fn generalized_forces(
    model: &Model,
    t: f64,
    lagged: &LaggedLoads,
    commanded: &[Setpoint],
    ws: &mut Workspace,
) {
    ws.force.as_mut_slice().fill(0.0);
    let effects = model.effects;
    for (b, body) in model.bodies.iter().enumerate() {
        let (o, dof) = (ws.compiled.layout.v_offset[b], ws.compiled.layout.dof(b));
        let bk = &ws.bodies[b];
        let inertia = &ws.inertia[b];
        forces::add_quadratic_velocity(body, bk, inertia, ws.force.rows_mut(o, dof));
        if effects.contains(Effect::Gravity) {
            forces::add_gravity(body, bk, inertia, &model.gravity, ws.force.rows_mut(o, dof));
        }
        if body.flexible.is_some() {
            forces::add_elastic(body, bk, ws.force.rows_mut(o, dof));
            if effects.contains(Effect::ModalDamping) {
                forces::add_modal_damping(body, bk, ws.force.rows_mut(o, dof));
            }
        }
    }
    if effects.contains(Effect::GeometricStiffening) {
        let loads = geometric_stiffening::StiffeningLoads {
            model,
            layout: &ws.compiled.layout,
            bodies: &ws.bodies,
            blocks: &ws.blocks,
            lagged,
            gravity: effects.contains(Effect::Gravity).then_some(&model.gravity),
            springs: effects.contains(Effect::Springs),
        };
        for b in 0..model.bodies.len() {
            let (o, dof) = (ws.compiled.layout.v_offset[b], ws.compiled.layout.dof(b));
            geometric_stiffening::add_geometric_stiffening(&loads, b, ws.force.rows_mut(o, dof));
        }
    }
    if effects.contains(Effect::Springs) {
        for spring in &model.springs {
            forces::add_spring(
                model,
                &ws.bodies,
                &ws.compiled.layout.v_offset,
                spring,
                &mut ws.force,
            );
        }
    }
    let damping = effects.contains(Effect::JointDamping);
    for (ji, joint) in model.joints.iter().enumerate() {
        let set = commanded.get(ji).copied().unwrap_or_default();
        // A servo's effort depends on the joint coordinate and rate.
        let servo = match ws.compiled.joint_drive[ji] {
            Some(DriveKind::Command(c)) if c.is_servo() && set.servo => Some(c),
            _ => None,
        };
        let mut effort = match ws.compiled.joint_drive[ji] {
            Some(DriveKind::Effort(signal)) => signal.value(t),
            Some(DriveKind::Command(_)) => set.effort,
            _ => 0.0,
        };
        let needs_rate = damping && joint.damping != 0.0;
        if effort == 0.0 && !needs_rate && servo.is_none() {
            continue;
        }
        let fp = frame_kinematics(model, &ws.bodies, &joint.parent);
        let fc = frame_kinematics(model, &ws.bodies, &joint.child);
        let basis = &ws.compiled.joint_basis[ji];
        if needs_rate || servo.is_some() {
            if let Some((q, rate)) = joint_coordinate(joint, basis, &fp, &fc) {
                if let Some(drive) = servo {
                    let rotational = joint.kind != JointKind::Prismatic;
                    effort = servo::servo_effort(
                        &drive,
                        joint.limit.as_ref(),
                        rotational,
                        &set,
                        q,
                        rate,
                    );
                }
                if needs_rate {
                    effort -= joint.damping * rate;
                }
            }
        }
        apply_joint_effort(model, ws, ji, effort, &parent_axis(&fp, basis));
    }
    if effects.contains(Effect::JointFriction) {
        // Slipping joints only; stuck ones are held by their lock row.
        for i in 0..ws.blocks.len() {
            if let Some((ji, effort, axis)) = friction::slip_effort(model, ws, i) {
                apply_joint_effort(model, ws, ji, effort, &axis);
            }
        }
    }
}

/// A generalized force `effort` along a joint's axis: a torque (revolute) or
/// a force (prismatic) on the child and its reaction on the parent.
pub(crate) fn apply_joint_effort(
    model: &Model,
    ws: &mut Workspace,
    ji: usize,
    effort: f64,
    axis_world: &Vector3<f64>,
) {
    let joint = &model.joints[ji];
    let v = axis_world * effort;
    match joint.kind {
        JointKind::Prismatic => {
            forces::add_point_force(
                model,
                &ws.bodies,
                &ws.compiled.layout.v_offset,
                &joint.child,
                &v,
                &mut ws.force,
            );
            forces::add_point_force(
                model,
                &ws.bodies,
                &ws.compiled.layout.v_offset,
                &joint.parent,
                &-v,
                &mut ws.force,
            );
        }
        JointKind::Revolute | JointKind::Continuous => {
            forces::add_frame_torque(
                model,
                &ws.bodies,
                &ws.compiled.layout.v_offset,
                &joint.child,
                &v,
                &mut ws.force,
            );
            forces::add_frame_torque(
                model,
                &ws.bodies,
                &ws.compiled.layout.v_offset,
                &joint.parent,
                &-v,
                &mut ws.force,
            );
        }
        JointKind::Fixed | JointKind::Spherical | JointKind::Floating | JointKind::Planar => {}
    }
}

/// Stage 4: g, G, ∂g/∂t, ġ, γ.
pub fn update_constraints(model: &Model, t: f64, ws: &mut Workspace) {
    constraint_stage(model, t, ws, true);
}

/// Stage 4 without G: g, ġ, ∂g/∂t, γ at the kinematics in `ws`.
pub fn update_constraint_values(model: &Model, t: f64, ws: &mut Workspace) {
    constraint_stage(model, t, ws, false);
}

fn constraint_stage(model: &Model, t: f64, ws: &mut Workspace, jacobian: bool) {
    ws.evaluated_at.valid = false;
    let Workspace {
        bodies,
        blocks,
        constraints,
        ..
    } = ws;
    evaluate_constraints(model, bodies, blocks, t, constraints, jacobian);
}

/// Stages 1–2 and the constraint values g, ġ, ∂g/∂t, γ at `state`, without
/// the Jacobian G (kept as it was; monitoring needs only the residuals).
pub fn update_kinematics_and_constraint_values(
    model: &Model,
    state: &State,
    ws: &mut Workspace,
) -> Result<(), DynamicsError> {
    update_kinematics_and_mass(model, state, ws)?;
    update_constraint_values(model, state.t, ws);
    Ok(())
}

/// Stages 1–2 and 4 at `state`, unless the workspace already holds them at
/// exactly this point (see `EvaluationKey`): the monitoring after a step
/// without projection evaluates them at the state the next step's first
/// stage starts from. The reused values are bit-identical to new ones.
pub fn update_kinematics_and_constraints(
    model: &Model,
    state: &State,
    ws: &mut Workspace,
) -> Result<(), DynamicsError> {
    if ws.evaluated_at.holds(state, &ws.blocks) {
        return Ok(());
    }
    update_kinematics_and_mass(model, state, ws)?;
    update_constraints(model, state.t, ws);
    ws.evaluated_at.record(state, &ws.blocks);
    Ok(())
}

/// The right-hand side of the equations of motion at `state`: fills
///   `ws.vdot` (v̇) and `ws.lambda` (λ) from
///   [M Gᵀ; G 0][v̇; λ] = [f; γ − 2α ġ − β² g]   (Baumgarte terms if chosen),
/// and keeps them in `loads.lagged` for the next evaluation (`geometric_stiffening`).
pub fn forward(
    model: &Model,
    state: &State,
    loads: &mut Loads<'_>,
    stabilization: &Stabilization,
    ws: &mut Workspace,
) -> Result<(), DynamicsError> {
    evaluate(
        model,
        state,
        loads.lagged,
        loads.commanded,
        stabilization,
        ws,
    )?;
    if model.effects.contains(Effect::GeometricStiffening) {
        loads.lagged.record(&ws.vdot, &ws.lambda);
    }
    Ok(())
}

/// v̇ only (`ws.vdot`; λ is not computed) at `state`: by the articulated-body
/// recursion on that solver path (`Compiled::path`), which needs no
/// constraint Jacobian, else by `forward`. Baumgarte terms act on the
/// constraint equations, so they take the saddle-point path too. The
/// explicit integrators' stages need nothing more.
pub fn forward_accelerations(
    model: &Model,
    state: &State,
    loads: &mut Loads<'_>,
    stabilization: &Stabilization,
    ws: &mut Workspace,
) -> Result<(), DynamicsError> {
    let baumgarte = matches!(stabilization, Stabilization::Baumgarte { .. });
    let Some(mut tree) = ws.articulated.take().filter(|_| !baumgarte) else {
        return forward(model, state, loads, stabilization, ws);
    };
    ws.evaluations += 1;
    let result = update_kinematics_and_mass(model, state, ws);
    if result.is_ok() {
        generalized_forces(model, state.t, loads.lagged, loads.commanded, ws);
        tree.accelerations(model, ws);
    }
    ws.articulated = Some(tree);
    result
}

/// `forward` for an observer (snapshots): the same evaluation, but it only
/// reads the lagged loads of `geometric_stiffening` (a shared borrow), so
/// that when and how often a run is observed does not change its trajectory.
pub fn forward_observing(
    model: &Model,
    state: &State,
    lagged: &LaggedLoads,
    commanded: &[Setpoint],
    stabilization: &Stabilization,
    ws: &mut Workspace,
) -> Result<(), DynamicsError> {
    evaluate(model, state, lagged, commanded, stabilization, ws)
}

fn evaluate(
    model: &Model,
    state: &State,
    lagged: &LaggedLoads,
    commanded: &[Setpoint],
    stabilization: &Stabilization,
    ws: &mut Workspace,
) -> Result<(), DynamicsError> {
    ws.evaluations += 1;
    update_kinematics_and_constraints(model, state, ws)?;
    generalized_forces(model, state.t, lagged, commanded, ws);
    saddle_point::factor_schur_at(ws, state);
    // With M = (T L)(T L)ᵀ and Z = L⁻¹ Tᵀ Gᵀ: w = L⁻¹ Tᵀ f,
    // r = G M⁻¹ f − γ̂ = Zᵀ w − γ̂, S λ = r, v̇ = T L⁻ᵀ (w − Z λ).
    let mut w = std::mem::take(&mut ws.vdot);
    w.copy_from(&ws.force);
    saddle_point::apply_l_inv(ws, &mut w);
    let mut rhs = std::mem::take(&mut ws.lambda);
    saddle_point::yt_times(ws, &ws.l_inv_gt, &w, &mut rhs);
    rhs -= &ws.constraints.gamma;
    if let Stabilization::Baumgarte { alpha, beta } = *stabilization {
        rhs.axpy(2.0 * alpha, &ws.constraints.gdot, 1.0);
        rhs.axpy(beta * beta, &ws.constraints.g, 1.0);
    }
    ws.schur.solve_mut(&mut rhs);
    saddle_point::add_y_times(ws, &ws.l_inv_gt, &rhs, -1.0, &mut w);
    saddle_point::apply_l_inv_t(ws, &mut w);
    ws.vdot = w;
    ws.lambda = rhs;
    Ok(())
}

/// q̇ from v: Ṙ, quaternion rate ½ q ⊗ (ω̄, 0), ṗ.
pub fn position_rates(
    layout: &Layout,
    q: &DVector<f64>,
    v: &DVector<f64>,
    qdot: &mut DVector<f64>,
) {
    let (q, v, qdot) = (q.as_slice(), v.as_slice(), qdot.as_mut_slice());
    for b in 0..layout.q_offset.len() {
        let (qo, vo, nm) = (layout.q_offset[b], layout.v_offset[b], layout.modes[b]);
        let (qb, vb) = (&q[qo..qo + 7], &v[vo..vo + 6 + nm]);
        let out = &mut qdot[qo..qo + 7 + nm];
        out[..3].copy_from_slice(&vb[..3]);
        let (x, y, z, w) = (qb[3], qb[4], qb[5], qb[6]);
        let (wx, wy, wz) = (vb[3], vb[4], vb[5]);
        out[3] = 0.5 * (w * wx + y * wz - z * wy);
        out[4] = 0.5 * (w * wy + z * wx - x * wz);
        out[5] = 0.5 * (w * wz + x * wy - y * wx);
        out[6] = -0.5 * (x * wx + y * wy + z * wz);
        out[7..].copy_from_slice(&vb[6..]);
    }
}
