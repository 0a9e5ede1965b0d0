//! Consistent initial conditions (docs/theory.md §6): g(q₀, t₀) = 0 and
//! G q̇₀ = −∂g/∂t.
//!
//! 1. Forward kinematics of the tree (prescribed joints at their drive
//!    value), undeformed bodies.
//! 2. Newton (mass-weighted Gauss–Newton) on every constraint equation plus
//!    one equation per requested joint value, which holds those joints while
//!    the loops close. With loop joints, by continuation from the URDF
//!    configuration (requested joints at 0) to the requested values, so the
//!    assembly stays on the branch the mechanism is drawn in.
//! 3. Velocities: tree kinematics from the requested joint rates, then the
//!    remaining rigid-body velocities solved from the velocity constraints
//!    with the requested rates kept and the elastic rates zero
//!    (`velocities`), with a warning when a requested rate cannot be kept.

use std::collections::BTreeMap;
use std::sync::Arc;

use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};

use crate::dynamics::joint_coordinates::joint_coordinate_at;
use crate::dynamics::{update_kinematics_and_mass, Compiled, State, Workspace};
use crate::integrate::projection::{project_positions, ProjectionReport};
use crate::model::{Drive, DriveKind, JointKind, Linear, Model, Profile};

use super::SimError;

mod velocities;

/// Joint values requested by the scene, by joint index.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct InitialConditions {
    pub positions: BTreeMap<usize, f64>,
    pub velocities: BTreeMap<usize, f64>,
    /// Pose and twist of floating joints (others start at the URDF pose, at rest).
    pub floating: BTreeMap<usize, FloatingStart>,
    /// Pose and twist of planar joints in their plane (others as floating ones).
    pub planar: BTreeMap<usize, PlanarStart>,
}

/// The start of a floating joint's child, relative to the parent joint
/// frame (parent link frame × joint `<origin>`) and expressed in it
/// (docs/interface.md §2).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FloatingStart {
    /// Child link frame in the joint frame.
    pub pose: Isometry3<f64>,
    /// Velocity of the child link origin relative to the joint frame, m/s.
    pub linear_velocity: Vector3<f64>,
    /// Angular velocity of the child relative to the parent, rad/s.
    pub angular_velocity: Vector3<f64>,
}

/// The start of a planar joint's child in the plane spanned by the joint
/// basis (a₁, a₂) of its axis a, in the parent joint frame
/// (docs/interface.md §2).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlanarStart {
    /// Child link origin along (a₁, a₂), m.
    pub position: [f64; 2],
    /// Rotation of the child about a, rad.
    pub angle: f64,
    /// Velocity of the child link origin relative to the joint frame along (a₁, a₂), m/s.
    pub linear_velocity: [f64; 2],
    /// Angular velocity of the child relative to the parent about a, rad/s.
    pub angular_velocity: f64,
}

/// Iterations the assembly may take (far from the manifold, more than a step's projection).
const ASSEMBLY_ITERATIONS: usize = 100;
const ASSEMBLY_TOLERANCE: f64 = 1e-12;
/// Largest change of a requested joint value (rad or m) per continuation
/// increment of the assembly.
const ASSEMBLY_INCREMENT: f64 = 0.1;
/// Smallest continuation increment (fraction of the way) before giving up.
const MIN_ASSEMBLY_FRACTION: f64 = 1e-4;

/// A consistent initial state and the warnings of its assembly (requested
/// rates that could not be kept), or a message saying why it cannot be
/// assembled.
pub fn assemble_initial_state(
    model: &Model,
    initial: &InitialConditions,
) -> Result<(State, Vec<String>), SimError> {
    let prescribed = |ji: usize| {
        model.drives.iter().find_map(|d| match d.kind {
            DriveKind::Position(p) if d.joint == ji => Some(p.at(0.0)),
            _ => None,
        })
    };
    let value = |ji: usize| {
        prescribed(ji).map_or_else(
            || initial.positions.get(&ji).copied().unwrap_or(0.0),
            |p| p.position,
        )
    };
    let rate = |ji: usize| {
        prescribed(ji).map_or_else(
            || initial.velocities.get(&ji).copied().unwrap_or(0.0),
            |p| p.velocity,
        )
    };

    // Positions: the requested joints held by temporary drives (data handed
    // to the workspace, not a changed Model) while Newton closes the loops.
    let held = |joints: &mut dyn Iterator<Item = usize>, anchor: &dyn Fn(usize) -> f64| {
        let mut holds: Vec<Drive> = Vec::new();
        for ji in joints {
            if model.drives.iter().chain(&holds).any(|d| d.joint == ji) {
                continue;
            }
            holds.push(Drive {
                joint: ji,
                kind: DriveKind::Position(Profile::Linear(Linear {
                    position: anchor(ji),
                    velocity: rate(ji),
                })),
            });
        }
        holds
    };
    let mut holds = held(&mut initial.positions.keys().copied(), &value);
    let mut ws = Workspace::new(model, &Arc::new(Compiled::with_holds(model, &holds)));
    let mut state = State::zero(&ws.compiled.layout);
    let by_continuation = model.joints.iter().any(|j| j.is_loop).then(|| {
        assemble_by_continuation(
            model, &mut ws, &mut holds, initial, &value, &rate, &mut state,
        )
    });
    if !matches!(by_continuation, Some(Ok(()))) {
        // Without loops, or with every joint of a loop requested (values
        // consistent only at the end of the path): one Newton solve from
        // the tree configuration at the requested values.
        tree_kinematics(model, &ws, &mut state, &value, &rate, initial)?;
        let report = close(model, &mut ws, &mut holds, &mut state, &|ji| {
            initial.positions.get(&ji).copied()
        })?;
        if !report.converged {
            return Err(match by_continuation {
                Some(Err(why)) => why,
                _ => not_assembled("at the requested joint values", &report),
            });
        }
    }

    // Velocities: hold the requested rates (and zero rates of the joints
    // whose position was requested), anchored at the assembled positions.
    update_kinematics_and_mass(model, &state, &mut ws)?;
    let assembled: Vec<f64> = (0..model.joints.len())
        .map(|ji| {
            joint_coordinate_at(model, &ws, ji)
                .map(|(q, _)| q)
                .unwrap_or(0.0)
        })
        .collect();
    let mut joints = initial
        .positions
        .keys()
        .chain(initial.velocities.keys())
        .copied();
    let vel_holds = held(&mut joints, &|ji| assembled[ji]);
    let mut ws = Workspace::new(model, &Arc::new(Compiled::with_holds(model, &vel_holds)));
    let warnings = velocities::complete_velocities(model, &mut state, &mut ws, &vel_holds, &rate)?;
    Ok((state, warnings))
}

/// Close the loops with the requested joints held at `target` (the
/// temporary drives `holds`, which `ws` was built with).
fn close(
    model: &Model,
    ws: &mut Workspace,
    holds: &mut [Drive],
    state: &mut State,
    target: &dyn Fn(usize) -> Option<f64>,
) -> Result<ProjectionReport, SimError> {
    for d in holds.iter_mut() {
        if let (DriveKind::Position(Profile::Linear(l)), Some(t)) = (&mut d.kind, target(d.joint)) {
            l.position = t;
            ws.set_hold(d.joint, Profile::Linear(*l));
        }
    }
    Ok(project_positions(
        model,
        state,
        ws,
        ASSEMBLY_TOLERANCE,
        ASSEMBLY_ITERATIONS,
    )?)
}

/// Positions by continuation: from the URDF configuration (requested joints
/// at 0, where a closed mechanism is drawn closed) to the requested values
/// in increments of at most ASSEMBLY_INCREMENT per joint, each closed by
/// Newton with the requested joints held; an increment that does not
/// converge is halved. One Newton solve from the far tree configuration can
/// land on another assembly branch (a four-bar's crossed one) or diverge;
/// this keeps the branch the mechanism is drawn in.
fn assemble_by_continuation(
    model: &Model,
    ws: &mut Workspace,
    holds: &mut [Drive],
    initial: &InitialConditions,
    value: &dyn Fn(usize) -> f64,
    rate: &dyn Fn(usize) -> f64,
    state: &mut State,
) -> Result<(), SimError> {
    let scaled = |ji: usize, s: f64| {
        if initial.positions.contains_key(&ji) {
            s * value(ji)
        } else {
            value(ji)
        }
    };
    let at = |s: f64| move |ji: usize| initial.positions.get(&ji).map(|_| scaled(ji, s));
    tree_kinematics(model, ws, state, &|ji| scaled(ji, 0.0), rate, initial)?;
    let report = close(model, ws, holds, state, &at(0.0))?;
    if !report.converged {
        return Err(not_assembled(
            "the loops do not close in the URDF configuration",
            &report,
        ));
    }
    let largest = initial
        .positions
        .keys()
        .map(|&ji| value(ji).abs())
        .fold(0.0, f64::max);
    let mut increment = (ASSEMBLY_INCREMENT / largest).min(1.0);
    let mut reached = 0.0;
    while reached < 1.0 {
        let s = (reached + increment).min(1.0);
        let before = state.clone();
        let report = close(model, ws, holds, state, &at(s))?;
        if report.converged {
            reached = s;
            continue;
        }
        *state = before;
        increment *= 0.5;
        if increment < MIN_ASSEMBLY_FRACTION {
            let where_ = format!(
                "beyond {:.2} % of the way from the URDF configuration to the requested joint values",
                100.0 * reached
            );
            return Err(not_assembled(&where_, &report));
        }
    }
    Ok(())
}

/// Why the positions could not be assembled: `where_` names the point of
/// the continuation at which Newton failed.
fn not_assembled(where_: &str, report: &ProjectionReport) -> SimError {
    SimError::NotAssembled {
        at: where_.to_string(),
        residual: report.residual,
        iterations: report.iterations,
    }
}

/// Place every body by the tree joints (breadth first from the ground), with
/// joint values `value` and rates `rate`, floating and planar joints at
/// `initial.floating` and `initial.planar` (those not listed at the joint
/// frame, at rest relative to the parent); bodies undeformed.
fn tree_kinematics(
    model: &Model,
    ws: &Workspace,
    state: &mut State,
    value: &dyn Fn(usize) -> f64,
    rate: &dyn Fn(usize) -> f64,
    initial: &InitialConditions,
) -> Result<(), SimError> {
    let floating = &initial.floating;
    let layout = &ws.compiled.layout;
    let nb = model.bodies.len();
    let mut placed = vec![false; nb];
    // world pose, world linear and angular velocity of each body origin
    let mut pose = vec![Isometry3::identity(); nb];
    let mut vel = vec![(Vector3::zeros(), Vector3::zeros()); nb];
    let mut progress = true;
    while progress {
        progress = false;
        for (ji, joint) in model.joints.iter().enumerate() {
            if joint.is_loop {
                continue;
            }
            let Some(c) = joint.child.body else { continue };
            if placed[c] {
                continue;
            }
            let (parent_pose, (v_p, w_p)) = match joint.parent.body {
                None => (Isometry3::identity(), (Vector3::zeros(), Vector3::zeros())),
                Some(p) if placed[p] => (pose[p], vel[p]),
                Some(_) => continue,
            };
            let basis = ws.compiled.joint_basis[ji];
            let axis = basis[2];
            let planar = initial
                .planar
                .get(&ji)
                .filter(|_| joint.kind == JointKind::Planar);
            let (q, qd) = (value(ji), rate(ji));
            let motion = match joint.kind {
                JointKind::Revolute | JointKind::Continuous => Isometry3::from_parts(
                    Translation3::identity(),
                    UnitQuaternion::from_scaled_axis(axis * q),
                ),
                JointKind::Prismatic => {
                    Isometry3::from_parts(Translation3::from(axis * q), UnitQuaternion::identity())
                }
                JointKind::Floating => floating.get(&ji).map_or(Isometry3::identity(), |f| f.pose),
                // d = a₁ x + a₂ y, rotation Rot(a, θ)
                JointKind::Planar => planar.map_or(Isometry3::identity(), |p| {
                    Isometry3::from_parts(
                        Translation3::from(basis[0] * p.position[0] + basis[1] * p.position[1]),
                        UnitQuaternion::from_scaled_axis(axis * p.angle),
                    )
                }),
                JointKind::Fixed | JointKind::Spherical => Isometry3::identity(),
            };
            let joint_world = parent_pose * joint.parent.frame;
            let child_pose = joint_world * motion * joint.child.frame.inverse();
            let axis_w = joint_world.rotation * axis;
            let r_c = child_pose.translation.vector;
            let r_p = parent_pose.translation.vector;
            let mut v_c = v_p + w_p.cross(&(r_c - r_p));
            let mut w_c = w_p;
            match joint.kind {
                JointKind::Revolute | JointKind::Continuous => {
                    w_c += axis_w * qd;
                    let pj = (joint_world * motion).translation.vector;
                    v_c += (axis_w * qd).cross(&(r_c - pj));
                }
                JointKind::Prismatic => v_c += axis_w * qd,
                // Ṙ_c = Ṙ_p + ω_p × (R_c − R_p) + J v_rel, ω_c = ω_p + J ω_rel
                // with J the joint frame's world rotation.
                JointKind::Floating => {
                    if let Some(f) = floating.get(&ji) {
                        v_c += joint_world.rotation * f.linear_velocity;
                        w_c += joint_world.rotation * f.angular_velocity;
                    }
                }
                // as revolute about a, plus J (a₁ ẋ + a₂ ẏ)
                JointKind::Planar => {
                    if let Some(p) = planar {
                        let [vx, vy] = p.linear_velocity;
                        let w_rel = axis_w * p.angular_velocity;
                        let pj = (joint_world * motion).translation.vector;
                        v_c += joint_world.rotation * (basis[0] * vx + basis[1] * vy)
                            + w_rel.cross(&(r_c - pj));
                        w_c += w_rel;
                    }
                }
                JointKind::Fixed | JointKind::Spherical => {}
            }
            pose[c] = child_pose;
            vel[c] = (v_c, w_c);
            placed[c] = true;
            progress = true;
        }
    }
    if let Some(b) = placed.iter().position(|p| !p) {
        return Err(SimError::NotConnected(model.bodies[b].name.clone()));
    }
    for b in 0..nb {
        state.set_pose(layout, b, &pose[b].translation.vector, &pose[b].rotation);
        let o = layout.v_offset[b];
        let w_body = pose[b].rotation.inverse() * vel[b].1;
        state.v.fixed_rows_mut::<3>(o).copy_from(&vel[b].0);
        state.v.fixed_rows_mut::<3>(o + 3).copy_from(&w_body);
    }
    Ok(())
}
