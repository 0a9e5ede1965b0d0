//! Joints as constraint equations g(q, t) = 0 (docs/theory.md §6): the residual
//! g, the analytic Jacobian G = ∂ġ/∂v, ∂g/∂t, ġ = G v + ∂g/∂t and the
//! acceleration right-hand side γ of G v̇ = γ (everything of g̈ that does not
//! multiply v̇, with the sign flipped). No finite differences.
//!
//! Each joint uses three kinds of scalar equation between its parent frame
//! (axes p_k, origin P_p) and child frame (c_k, P_c), with (a₁, a₂, a) an
//! orthonormal basis of the joint frame, a the joint axis:
//! * point coincidence (P_c − P_p)_i = 0,
//! * perpendicularity u·w = 0 of a parent and a child vector,
//! * translation d·u = 0 (or = s(t)), d = P_c − P_p, u a parent vector.
//!
//! | joint | equations |
//! |---|---|
//! | revolute, continuous | P_c = P_p; p(a₁)·c(a) = 0, p(a₂)·c(a) = 0 |
//! | prismatic | d·p(a₁) = d·p(a₂) = 0; p(a₁)·c(a) = p(a₂)·c(a) = p(a₁)·c(a₂) = 0 |
//! | fixed | P_c = P_p; p(a₁)·c(a) = p(a₂)·c(a) = p(a₁)·c(a₂) = 0 |
//! | spherical | P_c = P_p |
//! | planar | d·p(a) = 0; p(a₁)·c(a) = p(a₂)·c(a) = 0 |
//! | floating | none |
//!
//! A prescribed revolute coordinate θ_d(t) adds c(a₁)·u(t) = 0 with
//! u(t) = p(a₂) cos θ_d − p(a₁) sin θ_d (= sin(θ − θ_d)); a prescribed
//! prismatic coordinate adds d·p(a) − s_d(t) = 0.
//!
//! A joint with Coulomb friction (effect `joint_friction`) owns one more
//! row, the stick lock (see `friction`): while the joint sticks it holds the
//! coordinate at its stick value with the same equation as a constant
//! prescribed coordinate; while it slips the row is empty (G row, g, γ = 0),
//! which the factorisation drops as a zero pivot, so its λ is 0.

use std::borrow::Cow;

use nalgebra::{DMatrix, DVector, DVectorViewMut, Vector3};

use crate::model::{Attachment, JointKind, Model, Profile};

use super::friction::FrictionMode;

use super::kinematics::{
    add_point_row, add_point_row_with, add_vector_row, frame_kinematics, node_shapes,
    BodyKinematics, FrameKinematics,
};

/// The equations of one joint (and its prescribed-position drive, if any).
#[derive(Debug, Clone)]
pub struct ConstraintBlock {
    pub joint: usize,
    /// First equation index in g.
    pub row0: usize,
    pub rows: usize,
    pub drive: Option<Profile>,
    /// The stick–slip mode of the joint's Coulomb friction, whose lock is
    /// the block's last row (`None`: no friction row).
    pub friction: Option<FrictionMode>,
    /// Bodies of the parent and child side (`None` = ground).
    pub bodies: [Option<usize>; 2],
    /// (a₁, a₂, a) in the joint frame.
    pub basis: [Vector3<f64>; 3],
    /// Gᵀ of the parent and the child body (dof × rows: column r is the
    /// gradient of equation r in that body's velocity coordinates); `None` for the ground.
    pub jacobian_t: [Option<DMatrix<f64>>; 2],
}

/// Orthonormal (a₁, a₂, a) with a the given unit axis, right-handed.
pub fn axis_basis(axis: &Vector3<f64>) -> [Vector3<f64>; 3] {
    let a = axis.normalize();
    let trial = if a.x.abs() < 0.9 {
        Vector3::x()
    } else {
        Vector3::y()
    };
    let a1 = (trial - a * a.dot(&trial)).normalize();
    let a2 = a.cross(&a1);
    [a1, a2, a]
}

/// Values of all constraint equations at one evaluation point.
#[derive(Debug, Clone)]
pub struct ConstraintValues {
    /// g
    pub g: DVector<f64>,
    /// ġ = G v + ∂g/∂t
    pub gdot: DVector<f64>,
    /// ∂g/∂t
    pub g_t: DVector<f64>,
    /// γ
    pub gamma: DVector<f64>,
}

impl ConstraintValues {
    pub fn new(m: usize) -> Self {
        ConstraintValues {
            g: DVector::zeros(m),
            gdot: DVector::zeros(m),
            g_t: DVector::zeros(m),
            gamma: DVector::zeros(m),
        }
    }
}

/// A joint-frame direction d carried by a frame: world value, velocity and
/// velocity-dependent acceleration. Its body-frame values (deformed and
/// undeformed) only enter the Jacobian, so `vector_row` forms them from `d`
/// when a body column is written.
#[derive(Debug, Clone, Copy)]
struct AttachedVector {
    d: Vector3<f64>,
    world: Vector3<f64>,
    vel: Vector3<f64>,
    acc_v: Vector3<f64>,
}

/// Σ_k v_k d_k: the combination of a frame's three axis vectors.
fn comb(v: &[Vector3<f64>; 3], d: &Vector3<f64>) -> Vector3<f64> {
    v[0] * d[0] + v[1] * d[1] + v[2] * d[2]
}

fn attached(fk: &FrameKinematics, d: &Vector3<f64>) -> AttachedVector {
    AttachedVector {
        d: *d,
        world: comb(&fk.axes, d),
        vel: comb(&fk.axes_vel, d),
        acc_v: comb(&fk.axes_acc_v, d),
    }
}

/// The attachment as the rows see it. A frame at a node whose mode shapes
/// are exactly zero (a clamped node: Φ_t = Φ_r = 0) has s̄ = s̄₀ and ē = c̄
/// at every deformation and zero modal Jacobian columns (docs/theory.md §1),
/// so it is evaluated as a rigid attachment: the same values without the
/// products with Φ.
fn rows_view<'m>(model: &Model, att: &'m Attachment) -> Cow<'m, Attachment> {
    match node_shapes(model, att) {
        Some((phi_t, phi_r)) if zero(phi_t.as_slice()) && zero(phi_r.as_slice()) => {
            Cow::Owned(Attachment {
                link: String::new(),
                node: None,
                ..*att
            })
        }
        _ => Cow::Borrowed(att),
    }
}

/// Every entry exactly 0.
fn zero(values: &[f64]) -> bool {
    values.iter().all(|x| *x == 0.0)
}

/// Writes the equations of one block row by row.
struct RowWriter<'a> {
    model: &'a Model,
    bodies: &'a [BodyKinematics],
    sides: [&'a Attachment; 2],
    frames: &'a [FrameKinematics; 2],
    /// None: values only (g, ġ, ∂g/∂t, γ), the Jacobian left as it is.
    jacobian_t: Option<&'a mut [Option<DMatrix<f64>>; 2]>,
    out: &'a mut ConstraintValues,
    row: usize,
    local: usize,
}

const PARENT: usize = 0;
const CHILD: usize = 1;

/// Body and Gᵀ column `local` of side `side`, when the Jacobian is written.
fn side_column<'j>(
    jacobian_t: &'j mut Option<&mut [Option<DMatrix<f64>>; 2]>,
    sides: &[&Attachment; 2],
    side: usize,
    local: usize,
) -> Option<(usize, DVectorViewMut<'j, f64>)> {
    let b = sides[side].body?;
    let jac = jacobian_t.as_mut()?[side].as_mut()?;
    Some((b, jac.column_mut(local)))
}

impl RowWriter<'_> {
    fn point_row(&mut self, side: usize, c: &Vector3<f64>) {
        let column = side_column(&mut self.jacobian_t, &self.sides, side, self.local);
        if let Some((b, col)) = column {
            add_point_row(
                self.model,
                &self.bodies[b],
                self.sides[side],
                &self.frames[side],
                c,
                col,
            );
        }
    }

    /// `point_row` for c = σ e_i, whose body-frame value Aᵀc is σ times
    /// row i of A (no product needed; the same values).
    fn axis_point_row(&mut self, side: usize, i: usize, sigma: f64) {
        let column = side_column(&mut self.jacobian_t, &self.sides, side, self.local);
        if let Some((b, col)) = column {
            let c = Vector3::ith(i, sigma);
            let c_b = self.bodies[b].rotation.row(i).transpose() * sigma;
            add_point_row_with(
                self.model,
                self.sides[side],
                &self.frames[side],
                &c,
                &c_b,
                col,
            );
        }
    }

    fn vector_row(&mut self, side: usize, v: &AttachedVector, c: &Vector3<f64>) {
        let column = side_column(&mut self.jacobian_t, &self.sides, side, self.local);
        if let Some((b, col)) = column {
            let fk = &self.frames[side];
            let body = comb(&fk.axes_body, &v.d);
            // The undeformed value only enters the modal part, which a
            // frame not at a flexible node has not (and there ē = c̄).
            let reference = match node_shapes(self.model, self.sides[side]) {
                Some(_) => comb(&fk.axes_ref, &v.d),
                None => body,
            };
            add_vector_row(
                self.model,
                &self.bodies[b],
                self.sides[side],
                &body,
                &reference,
                c,
                col,
            );
        }
    }

    fn finish(&mut self, g: f64, gdot: f64, g_t: f64, gamma: f64) {
        self.out.g[self.row] = g;
        self.out.gdot[self.row] = gdot;
        self.out.g_t[self.row] = g_t;
        self.out.gamma[self.row] = gamma;
        self.row += 1;
        self.local += 1;
    }

    /// The joint coordinate equals s = (s, ṡ, s̈) at time t: for a prismatic
    /// joint d·p(a) − s = 0, otherwise c(a₁)·u(θ) = 0 with
    /// u(θ) = p(a₂) cos θ − p(a₁) sin θ, whose θ-derivatives give ∂g/∂t and
    /// the γ terms.
    fn prescribed(&mut self, kind: JointKind, basis: &[Vector3<f64>; 3], s: (f64, f64, f64)) {
        let [a1, a2, a] = *basis;
        let (th, thd, thdd) = s;
        if kind == JointKind::Prismatic {
            let u = attached(&self.frames[PARENT], &a);
            self.translation(&u, s);
        } else {
            let (sn, cs) = th.sin_cos();
            let du = -a2 * sn - a1 * cs;
            let ddu = -a2 * cs + a1 * sn;
            let dp_t = du * thd;
            let dp_tt = ddu * thd * thd + du * thdd;
            self.perpendicular(&(a2 * cs - a1 * sn), &a1, &dp_t, &dp_tt);
        }
    }

    /// (P_c − P_p)_i = 0.
    fn point_coincidence(&mut self, i: usize) {
        let [fp, fc] = self.frames;
        self.axis_point_row(CHILD, i, 1.0);
        self.axis_point_row(PARENT, i, -1.0);
        let g = (fc.pos - fp.pos)[i];
        let gdot = (fc.vel - fp.vel)[i];
        let gamma = -(fc.acc_v - fp.acc_v)[i];
        self.finish(g, gdot, 0.0, gamma);
    }

    /// u·w = 0 with u = p(dp) + time dependence (dp_t = ∂dp/∂t, dp_tt =
    /// ∂²dp/∂t²) and w = c(dc):
    /// g̈ = ü·w + 2u̇·ẇ + u·ẅ.
    fn perpendicular(
        &mut self,
        dp: &Vector3<f64>,
        dc: &Vector3<f64>,
        dp_t: &Vector3<f64>,
        dp_tt: &Vector3<f64>,
    ) {
        let [fp, fc] = self.frames;
        let u = attached(fp, dp);
        let w = attached(fc, dc);
        let ut = attached(fp, dp_t);
        let utt = comb(&fp.axes, dp_tt);
        self.vector_row(PARENT, &u, &w.world);
        self.vector_row(CHILD, &w, &u.world);
        let g = u.world.dot(&w.world);
        let g_t = ut.world.dot(&w.world);
        let udot = u.vel + ut.world;
        let gdot = udot.dot(&w.world) + u.world.dot(&w.vel);
        let uacc = u.acc_v + 2.0 * ut.vel + utt;
        let gamma = -(uacc.dot(&w.world) + 2.0 * udot.dot(&w.vel) + u.world.dot(&w.acc_v));
        self.finish(g, gdot, g_t, gamma);
    }

    /// `perpendicular` with a constant parent vector (dp_t = dp_tt = 0), the
    /// rows of the joints themselves: the same terms without the (zero)
    /// time-derivative ones, ∂g/∂t = 0. `u` = p(dp) and `w` = c(dc) come
    /// from the caller, which shares them between the joint's rows.
    fn perpendicular_fixed(&mut self, u: &AttachedVector, w: &AttachedVector) {
        self.vector_row(PARENT, u, &w.world);
        self.vector_row(CHILD, w, &u.world);
        let g = u.world.dot(&w.world);
        let gdot = u.vel.dot(&w.world) + u.world.dot(&w.vel);
        let gamma = -(u.acc_v.dot(&w.world) + 2.0 * u.vel.dot(&w.vel) + u.world.dot(&w.acc_v));
        self.finish(g, gdot, 0.0, gamma);
    }

    /// d·u − s(t) = 0, d = P_c − P_p, u = p(dp) given; `s` = (s, ṡ, s̈).
    fn translation(&mut self, u: &AttachedVector, s: (f64, f64, f64)) {
        let [fp, fc] = self.frames;
        let d = fc.pos - fp.pos;
        let ddot = fc.vel - fp.vel;
        self.point_row(CHILD, &u.world);
        self.point_row(PARENT, &-u.world);
        self.vector_row(PARENT, u, &d);
        let g = d.dot(&u.world) - s.0;
        let gdot = ddot.dot(&u.world) + d.dot(&u.vel) - s.1;
        let gamma =
            -((fc.acc_v - fp.acc_v).dot(&u.world) + 2.0 * ddot.dot(&u.vel) + d.dot(&u.acc_v)) + s.2;
        self.finish(g, gdot, -s.1, gamma);
    }
}

/// Evaluate every constraint block: g, G, ∂g/∂t, ġ and γ at time t; with
/// `jacobian` false the values only (G kept as it was: monitoring).
pub fn evaluate_constraints(
    model: &Model,
    bodies: &[BodyKinematics],
    blocks: &mut [ConstraintBlock],
    t: f64,
    out: &mut ConstraintValues,
    jacobian: bool,
) {
    for block in blocks.iter_mut() {
        let joint = &model.joints[block.joint];
        if jacobian {
            for jac in block.jacobian_t.iter_mut().flatten() {
                jac.as_mut_slice().fill(0.0);
            }
        }
        let parent = rows_view(model, &joint.parent);
        let child = rows_view(model, &joint.child);
        let frames = [
            frame_kinematics(model, bodies, &parent),
            frame_kinematics(model, bodies, &child),
        ];
        let [a1, a2, a] = block.basis;
        let mut w = RowWriter {
            model,
            bodies,
            sides: [&parent, &child],
            frames: &frames,
            jacobian_t: jacobian.then_some(&mut block.jacobian_t),
            out,
            row: block.row0,
            local: 0,
        };
        // Each attached vector once per joint, shared by the rows using it.
        let [fp, fc] = &frames;
        match joint.kind {
            JointKind::Revolute | JointKind::Continuous => {
                (0..3).for_each(|i| w.point_coincidence(i));
                let c_a = attached(fc, &a);
                w.perpendicular_fixed(&attached(fp, &a1), &c_a);
                w.perpendicular_fixed(&attached(fp, &a2), &c_a);
            }
            JointKind::Prismatic => {
                let (p_a1, p_a2) = (attached(fp, &a1), attached(fp, &a2));
                let c_a = attached(fc, &a);
                w.translation(&p_a1, (0.0, 0.0, 0.0));
                w.translation(&p_a2, (0.0, 0.0, 0.0));
                w.perpendicular_fixed(&p_a1, &c_a);
                w.perpendicular_fixed(&p_a2, &c_a);
                w.perpendicular_fixed(&p_a1, &attached(fc, &a2));
            }
            JointKind::Fixed => {
                (0..3).for_each(|i| w.point_coincidence(i));
                let p_a1 = attached(fp, &a1);
                let c_a = attached(fc, &a);
                w.perpendicular_fixed(&p_a1, &c_a);
                w.perpendicular_fixed(&attached(fp, &a2), &c_a);
                w.perpendicular_fixed(&p_a1, &attached(fc, &a2));
            }
            JointKind::Spherical => (0..3).for_each(|i| w.point_coincidence(i)),
            JointKind::Planar => {
                w.translation(&attached(fp, &a), (0.0, 0.0, 0.0));
                let c_a = attached(fc, &a);
                w.perpendicular_fixed(&attached(fp, &a1), &c_a);
                w.perpendicular_fixed(&attached(fp, &a2), &c_a);
            }
            JointKind::Floating => {}
        }
        if let Some(profile) = block.drive {
            let sample = profile.at(t);
            w.prescribed(
                joint.kind,
                &block.basis,
                (sample.position, sample.velocity, sample.acceleration),
            );
        }
        match block.friction {
            Some(FrictionMode::Stick { coordinate }) => {
                w.prescribed(joint.kind, &block.basis, (coordinate, 0.0, 0.0));
            }
            Some(FrictionMode::Slip { .. }) => w.finish(0.0, 0.0, 0.0, 0.0),
            None => {}
        }
    }
}
