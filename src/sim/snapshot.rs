//! One observation of the system at the current state.

use nalgebra::{Matrix3, Point3, Rotation3, UnitQuaternion, Vector3};

use crate::dynamics::energy::{energy, Energy};
use crate::dynamics::joint_coordinates::joint_coordinate_at;
use crate::dynamics::kinematics::frame_kinematics;
use crate::dynamics::servo::{servo_effort, Setpoint};
use crate::dynamics::{State, Workspace};
use crate::model::{DriveKind, JointKind, Model};

#[derive(Debug, Clone, PartialEq)]
pub struct JointSample {
    pub name: String,
    /// rad or m (revolute angles in (−π, π]; the simulation unwraps continuous joints).
    pub position: f64,
    pub velocity: f64,
    /// Applied drive effort; for a prescribed joint the constraint reaction along its axis.
    pub effort: f64,
}

#[derive(Debug, Clone, PartialEq)]
pub struct LinkPose {
    pub name: String,
    pub position: Vector3<f64>,
    pub orientation: UnitQuaternion<f64>,
}

/// A floating joint's child relative to the parent joint frame (parent
/// link frame × joint `<origin>`), expressed in that frame: the quantities
/// of the scene's `initial.floating` keys (docs/interface.md §2, §5).
#[derive(Debug, Clone, PartialEq)]
pub struct FloatingSample {
    pub joint: String,
    /// Child link origin, m.
    pub position: Vector3<f64>,
    pub orientation: UnitQuaternion<f64>,
    /// Velocity of the child link origin relative to the joint frame, m/s.
    pub linear_velocity: Vector3<f64>,
    /// Angular velocity of the child relative to the parent, rad/s.
    pub angular_velocity: Vector3<f64>,
}

/// A planar joint's child in its plane: the quantities of the scene's
/// `initial.planar` keys (docs/interface.md §2, §5), along the joint basis
/// (a₁, a₂) of the axis a in the parent joint frame.
#[derive(Debug, Clone, PartialEq)]
pub struct PlanarSample {
    pub joint: String,
    /// Child joint frame origin along (a₁, a₂), m.
    pub position: [f64; 2],
    /// Rotation of the child about a, rad in (−π, π].
    pub angle: f64,
    /// Velocity of the child origin relative to the joint frame along (a₁, a₂), m/s.
    pub linear_velocity: [f64; 2],
    /// Angular velocity of the child relative to the parent about a, rad/s.
    pub angular_velocity: f64,
}

#[derive(Debug, Clone, PartialEq)]
pub struct DeformationSample {
    pub link: String,
    pub reference: &'static str,
    pub natural_frequencies_hz: Vec<f64>,
    pub modal_coordinates: Vec<f64>,
    pub modal_velocities: Vec<f64>,
    /// Deformed beam nodes, link frame, m.
    pub node_positions: Vec<Point3<f64>>,
    /// Elastic displacement of the beam end, link frame, m.
    pub tip_displacement: Vector3<f64>,
    /// ½ Σ ω_i² p_i², J.
    pub strain_energy: f64,
}

#[derive(Debug, Clone, PartialEq)]
pub struct ResidualSample {
    /// max |g_i| over all equations.
    pub position_norm: f64,
    /// max |ġ_i|.
    pub velocity_norm: f64,
    /// Per joint with equations (tree then loop): max |g| and max |ġ| of them.
    pub names: Vec<String>,
    pub position: Vec<f64>,
    pub velocity: Vec<f64>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Snapshot {
    pub time: f64,
    /// Every joint with a coordinate (tree joints in URDF order, then loop joints).
    pub joints: Vec<JointSample>,
    pub links: Vec<LinkPose>,
    /// Every floating joint, in joint order.
    pub floating: Vec<FloatingSample>,
    /// Every planar joint, in joint order.
    pub planar: Vec<PlanarSample>,
    pub deformations: Vec<DeformationSample>,
    pub residuals: ResidualSample,
    pub energy: Energy,
}

/// Observe the state. `ws` must hold the kinematics, constraints and λ of a
/// `dynamics::forward` call at this state with the setpoints `commanded`.
pub fn snapshot(model: &Model, state: &State, commanded: &[Setpoint], ws: &Workspace) -> Snapshot {
    let mut joints = Vec::new();
    for (ji, joint) in model.joints.iter().enumerate() {
        let Some((position, velocity)) = joint_coordinate_at(model, ws, ji) else {
            continue;
        };
        let effort = match ws.compiled.joint_drive[ji] {
            Some(DriveKind::Effort(s)) => s.value(state.t),
            // What the servo applies at this state (dynamics::servo).
            Some(DriveKind::Command(drive)) => servo_effort(
                &drive,
                joint.limit.as_ref(),
                joint.kind != JointKind::Prismatic,
                &commanded.get(ji).copied().unwrap_or_default(),
                position,
                velocity,
            ),
            Some(DriveKind::Position(_)) => {
                let blk = &ws.blocks
                    [ws.compiled.joint_block[ji].expect("a prescribed joint has a block")];
                -ws.lambda[blk.row0 + blk.rows - 1]
            }
            None => 0.0,
        };
        joints.push(JointSample {
            name: joint.name.clone(),
            position,
            velocity,
            effort,
        });
    }
    let links = model
        .bodies
        .iter()
        .enumerate()
        .map(|(b, body)| LinkPose {
            name: body.name.clone(),
            position: state.position(&ws.compiled.layout, b),
            orientation: state.orientation(&ws.compiled.layout, b),
        })
        .collect();
    let mut deformations = Vec::new();
    for (b, body) in model.bodies.iter().enumerate() {
        let Some(flex) = &body.flexible else { continue };
        let bk = &ws.bodies[b];
        let axis = flex.beam.axis.beam_to_link();
        let node_positions = flex
            .node_stations
            .iter()
            .zip(&flex.node_translation)
            .map(|(s, phi)| Point3::from(axis * Vector3::new(*s, 0.0, 0.0) + phi * &bk.p))
            .collect();
        deformations.push(DeformationSample {
            link: body.name.clone(),
            reference: flex.modes.reference.as_str(),
            natural_frequencies_hz: flex.frequencies_hz(),
            modal_coordinates: bk.p.iter().copied().collect(),
            modal_velocities: bk.pdot.iter().copied().collect(),
            node_positions,
            tip_displacement: &flex.node_translation[flex.tip_node()] * &bk.p,
            strain_energy: flex
                .omega
                .iter()
                .zip(bk.p.iter())
                .map(|(w, p)| 0.5 * w * w * p * p)
                .sum(),
        });
    }
    let c = &ws.constraints;
    let mut residuals = ResidualSample {
        position_norm: c.g.amax(),
        velocity_norm: c.gdot.amax(),
        names: Vec::with_capacity(ws.blocks.len()),
        position: Vec::with_capacity(ws.blocks.len()),
        velocity: Vec::with_capacity(ws.blocks.len()),
    };
    // A floating joint has no equation and no block: nothing to report.
    for blk in &ws.blocks {
        residuals.names.push(model.joints[blk.joint].name.clone());
        residuals.position.push(c.g.rows(blk.row0, blk.rows).amax());
        residuals
            .velocity
            .push(c.gdot.rows(blk.row0, blk.rows).amax());
    }
    Snapshot {
        time: state.t,
        joints,
        links,
        floating: floating_samples(model, ws),
        planar: planar_samples(model, ws),
        deformations,
        residuals,
        energy: energy(model, state, ws),
    }
}

/// The floating joints' children in their joint frames J (origin P, axes
/// e_k, world): pose Jᵀ(R − P), JᵀA; twist Jᵀ(Ṙ − Ṗ − ω_J × (R − P)),
/// Jᵀ(ω − ω_J) with the frame's angular velocity ω_J = ½ Σ_k e_k × ė_k
/// (ė_k = ω_J × e_k for orthonormal e_k).
fn floating_samples(model: &Model, ws: &Workspace) -> Vec<FloatingSample> {
    model
        .joints
        .iter()
        .filter(|j| j.kind == JointKind::Floating)
        .filter_map(|j| {
            let bk = &ws.bodies[j.child.body?];
            let fp = frame_kinematics(model, &ws.bodies, &j.parent);
            let axes = Matrix3::from_columns(&fp.axes);
            let w_frame = (0..3)
                .map(|k| fp.axes[k].cross(&fp.axes_vel[k]))
                .sum::<Vector3<f64>>()
                * 0.5;
            let d = bk.r_world - fp.pos;
            let rotation = Rotation3::from_matrix(&(axes.transpose() * bk.rotation));
            Some(FloatingSample {
                joint: j.name.clone(),
                position: axes.transpose() * d,
                orientation: UnitQuaternion::from_rotation_matrix(&rotation),
                linear_velocity: axes.transpose() * (bk.rdot_world - fp.vel - w_frame.cross(&d)),
                angular_velocity: axes.transpose() * (bk.rotation * bk.omega_body - w_frame),
            })
        })
        .collect()
}

/// The planar joints' children in their planes. With p_k = J a_k and c₁ =
/// C a₁ (J, C the parent and child joint frames' world axes, d = P_c − P
/// their origins' offset): x = p₁·d, y = p₂·d, θ = atan2(c₁·p₂, c₁·p₁) (the
/// revolute joint's angle), and their rates by the product rule
/// (ẋ = ṗ₁·d + p₁·ḋ, θ̇ = (X Ẏ − Y Ẋ)/(X² + Y²) with X = c₁·p₁, Y = c₁·p₂).
fn planar_samples(model: &Model, ws: &Workspace) -> Vec<PlanarSample> {
    model
        .joints
        .iter()
        .enumerate()
        .filter(|(_, j)| j.kind == JointKind::Planar)
        .map(|(ji, j)| {
            let fp = frame_kinematics(model, &ws.bodies, &j.parent);
            let fc = frame_kinematics(model, &ws.bodies, &j.child);
            // A joint-frame vector u in world, and its rate.
            let along = |axes: &[Vector3<f64>; 3], u: &Vector3<f64>| {
                axes[0] * u[0] + axes[1] * u[1] + axes[2] * u[2]
            };
            let [a1, a2, _] = &ws.compiled.joint_basis[ji];
            let (p1, p1d) = (along(&fp.axes, a1), along(&fp.axes_vel, a1));
            let (p2, p2d) = (along(&fp.axes, a2), along(&fp.axes_vel, a2));
            let (c1, c1d) = (along(&fc.axes, a1), along(&fc.axes_vel, a1));
            let (d, dd) = (fc.pos - fp.pos, fc.vel - fp.vel);
            let (x, y) = (c1.dot(&p1), c1.dot(&p2));
            let xd = c1d.dot(&p1) + c1.dot(&p1d);
            let yd = c1d.dot(&p2) + c1.dot(&p2d);
            PlanarSample {
                joint: j.name.clone(),
                position: [p1.dot(&d), p2.dot(&d)],
                angle: y.atan2(x),
                linear_velocity: [p1d.dot(&d) + p1.dot(&dd), p2d.dot(&d) + p2.dot(&dd)],
                angular_velocity: (x * yd - y * xd) / (x * x + y * y),
            }
        })
        .collect()
}
