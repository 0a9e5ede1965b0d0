//! The articulated-body algorithm (Featherstone, Rigid Body Dynamics
//! Algorithms, 2008, §7.3) for a tree of rigid bodies, in the body
//! coordinates of the state: O(N) with small dense blocks, and no
//! constraint Jacobian. It gives the accelerations v̇ of the saddle-point
//! system [M Gᵀ; G 0][v̇; λ] = [f; γ] without λ, on the constraint manifold
//! (off it, the two differ by the drift they both leave to projection).
//! Pinocchio and RBDL use the same recursion in joint coordinates.
//!
//! Spatial vectors here are (angular; linear) at each body's origin, world
//! frame, with classical accelerations: V = (ω, Ṙ), V̇ = (ω̇, R̈). In the
//! state's coordinates v = (Ṙ, ω̄), ω̄ = Aᵀω, so V̇ = (A ω̄̇, R̈), the spatial
//! inertia is I = Q M̄ Qᵀ with Q = [[0, A], [A, 0]] (M̄ the body mass matrix,
//! translation in the body frame), and the spatial force F = (A f_ω̄, f_R)
//! from the generalized forces f.
//!
//! A joint j from parent p to child b, joint point J, d_p = J − R_p,
//! d_b = R_b − J, r = R_b − R_p, axis z (world, fixed in p), relates
//!   V̇_b = X V̇_p + S q̈ + c,  X = [[1, 0], [−r~, 1]],
//! revolute/continuous (q̇ = z·(ω_b − ω_p)):
//!   S = (z, z × d_b),  c = (ω_p × z q̇, (ω_p × z q̇) × d_b
//!       + ω_p × (ω_p × d_p) + ω_b × (ω_b × d_b)),
//! prismatic (q̇ = z·(Ṙ_b − Ṙ_p − ω_p × r)):
//!   S = (0, z),  c = (0, ω_p × (ω_p × r) + 2 ω_p × z q̇),
//! fixed: no S,  c = (0, ω_p × (ω_p × r)).
//! Joint efforts and damping are already body forces in f, so the joint
//! force along S is 0 in the recursion.
//!
//! The same recursion with no applied load and c = the joint's position
//! error correction e_j (`position_correction`) gives the Gauss–Newton step
//! of the position projection, Δ = argmin ‖Δ‖_M over Δ_b = X Δ_p + S δq + e_j
//! (Gauss's principle with Δ as the "acceleration"): the min-norm solution of
//! G Δ = −g, Δ = −M⁻¹Gᵀ(G M⁻¹ Gᵀ)⁻¹ g, up to O(|g|²) (the tree's motion
//! subspace is G's null space on the manifold, and e_j fixes the joint's
//! equations to first order). With the child frame's origin P_c, the parent
//! frame's P_p, e = P_c − P_p, and frame axes c_k, p_k (world):
//!   e_j = (δφ, −e⊥ + δφ × (R_b − P_c)),
//! revolute/continuous δφ = c_3 × p_3 (child axis onto the parent's), e⊥ = e;
//! fixed δφ = ½ Σ_k c_k × p_k (child frame onto the parent's: for
//! c_k = (1 + φ~) p_k, Σ_k p_k × c_k = 2φ + O(φ²)), e⊥ = e;
//! prismatic δφ as fixed, e⊥ = (e·p_1) p_1 + (e·p_2) p_2 (the part off the axis).

use nalgebra::{DVector, Matrix3, Matrix6, Vector3, Vector6};

use crate::model::{Attachment, DriveKind, JointKind, Model, RigidInertia};

use super::constraints::axis_basis;

use super::Workspace;

/// The tree in parent-first order, with the scratch of the recursion.
#[derive(Debug, Clone)]
pub struct ArticulatedTree {
    /// Every parent before its children.
    nodes: Vec<Node>,
    /// Whether the nodes' articulated inertias are those of the positions in
    /// their `key`s (set by the first pass 2 at them).
    articulated: bool,
}

/// One body of the recursion and its joint to the parent.
#[derive(Debug, Clone)]
struct Node {
    body: usize,
    /// The parent's body and its index in `nodes` (None: the ground).
    parent: Option<(usize, usize)>,
    joint: usize,
    /// Articulated inertia and bias force, S, c, U = I S, D = Sᵀ U,
    /// u = −Sᵀ p, r = R_b − R_p, and V̇.
    inertia: Matrix6<f64>,
    bias: Vector6<f64>,
    s: Vector6<f64>,
    c: Vector6<f64>,
    u_vec: Vector6<f64>,
    d: f64,
    u: f64,
    r: Vector3<f64>,
    acc: Vector6<f64>,
    /// The position error correction e_j of the joint (`position_errors`).
    fix: Vector6<f64>,
    /// The position (R, A) of the body at the last pass 2 that computed the
    /// articulated inertia (`inertia` after it, U and D): a pass at
    /// bit-identical positions (the velocity projection, then the next
    /// step's first stage) reuses them, since they depend on nothing else.
    key: (Vector3<f64>, Matrix3<f64>),
    /// The joint frames in their bodies' frames (constant): origins s̄₀ and
    /// basis vectors C̄ a_k (columns) of the parent and the child side.
    origin: [Vector3<f64>; 2],
    basis: [Matrix3<f64>; 2],
}

impl ArticulatedTree {
    /// The recursion for `model`, if it applies: rigid bodies only, each the
    /// child of exactly one revolute, continuous, prismatic or fixed tree
    /// joint, no loop joints, no prescribed (position) drives and no joint
    /// friction rows (`friction_rows`). Otherwise the saddle-point solve.
    pub fn for_model(model: &Model, friction_rows: bool) -> Option<Self> {
        let nb = model.bodies.len();
        if nb == 0
            || friction_rows
            || model.bodies.iter().any(|b| b.flexible.is_some())
            || model
                .drives
                .iter()
                .any(|d| matches!(d.kind, DriveKind::Position(_)))
        {
            return None;
        }
        let mut parent = vec![None; nb];
        let mut joint = vec![usize::MAX; nb];
        for (ji, j) in model.joints.iter().enumerate() {
            let supported = matches!(
                j.kind,
                JointKind::Revolute
                    | JointKind::Continuous
                    | JointKind::Prismatic
                    | JointKind::Fixed
            );
            let child = j.child.body?;
            if j.is_loop || !supported || joint[child] != usize::MAX || j.parent.body == Some(child)
            {
                return None;
            }
            joint[child] = ji;
            parent[child] = j.parent.body;
        }
        if joint.contains(&usize::MAX) {
            return None;
        }
        // Parent-first order (the tree joints form a forest rooted at the ground).
        let mut order = Vec::with_capacity(nb);
        let mut placed = vec![false; nb];
        while order.len() < nb {
            let before = order.len();
            for b in 0..nb {
                if !placed[b] && parent[b].is_none_or(|p| placed[p]) {
                    placed[b] = true;
                    order.push(b);
                }
            }
            if order.len() == before {
                return None;
            }
        }
        let mut index = vec![0; nb];
        for (k, &b) in order.iter().enumerate() {
            index[b] = k;
        }
        let nodes = order
            .iter()
            .map(|&b| {
                let j = &model.joints[joint[b]];
                let basis = axis_basis(&j.axis);
                let side = |att: &Attachment| {
                    let [a1, a2, a] = basis.map(|d| att.frame.rotation * d);
                    Matrix3::from_columns(&[a1, a2, a])
                };
                (
                    b,
                    [
                        j.parent.frame.translation.vector,
                        j.child.frame.translation.vector,
                    ],
                    [side(&j.parent), side(&j.child)],
                )
            })
            .map(|(b, origin, basis)| Node {
                body: b,
                parent: parent[b].map(|p| (p, index[p])),
                joint: joint[b],
                inertia: Matrix6::zeros(),
                bias: Vector6::zeros(),
                s: Vector6::zeros(),
                c: Vector6::zeros(),
                u_vec: Vector6::zeros(),
                d: 0.0,
                u: 0.0,
                r: Vector3::zeros(),
                acc: Vector6::zeros(),
                fix: Vector6::zeros(),
                key: (Vector3::zeros(), Matrix3::zeros()),
                origin,
                basis,
            })
            .collect();
        Some(ArticulatedTree {
            nodes,
            articulated: false,
        })
    }

    /// v̇ into `ws.vdot` from the kinematics, mass matrices and generalized
    /// forces in `ws`.
    pub fn accelerations(&mut self, model: &Model, ws: &mut Workspace) {
        let fresh = self.set_up(model, ws, Load::Forces);
        self.solve(fresh);
        let mut vdot = std::mem::take(&mut ws.vdot);
        self.write(ws, &mut vdot);
        ws.vdot = vdot;
    }

    /// The mass-weighted projection of the velocities onto the joints'
    /// motion, v ← argmin ‖v′ − v‖_M over v′ = J q̇′ (J the tree's motion
    /// subspace at the current positions): the recursion with the momenta
    /// I V as applied forces and no velocity terms gives J (Jᵀ M J)⁻¹ Jᵀ M V.
    /// It equals the saddle-point velocity projection on the manifold when
    /// ∂g/∂t = 0, which holds here (no prescribed joints).
    pub fn project_velocities(&mut self, model: &Model, ws: &Workspace, v: &mut DVector<f64>) {
        let fresh = self.set_up(model, ws, Load::Momenta);
        self.solve(fresh);
        self.write(ws, v);
    }

    /// The joints' position errors at the kinematics in `ws`: returns the
    /// largest |g_i| (NaN if any is not finite) of the joint equations (docs/theory.md §6: the rows of
    /// `constraints`, (P_c − P_p)_i, d·p_k and p_k·c_l, here from the frame
    /// origins and axes directly) and keeps each joint's correction e_j for
    /// `position_correction`.
    pub fn position_errors(&mut self, model: &Model, ws: &Workspace) -> f64 {
        let (mut max, mut finite) = (0.0_f64, true);
        for node in &mut self.nodes {
            let bk = &ws.bodies[node.body];
            let joint = &model.joints[node.joint];
            let (r_p, rot_p) = match node.parent {
                Some((p, _)) => (ws.bodies[p].r_world, ws.bodies[p].rotation),
                None => (Vector3::zeros(), Matrix3::identity()),
            };
            let [p_basis, c_basis] = &node.basis;
            let p_axis = |k: usize| rot_p * p_basis.column(k);
            let c_axis = |k: usize| bk.rotation * c_basis.column(k);
            let pc = bk.r_world + bk.rotation * node.origin[1];
            let e = pc - (r_p + rot_p * node.origin[0]);
            let (dphi, e_perp, worst) = match joint.kind {
                JointKind::Revolute | JointKind::Continuous => {
                    let (ca, pa) = (c_axis(2), p_axis(2));
                    let worst = e
                        .amax()
                        .max(p_axis(0).dot(&ca).abs())
                        .max(p_axis(1).dot(&ca).abs());
                    (ca.cross(&pa), e, worst)
                }
                JointKind::Fixed | JointKind::Prismatic => {
                    let p = [p_axis(0), p_axis(1), p_axis(2)];
                    let c = [c_axis(0), c_axis(1), c_axis(2)];
                    let angular = p[0]
                        .dot(&c[2])
                        .abs()
                        .max(p[1].dot(&c[2]).abs())
                        .max(p[0].dot(&c[1]).abs());
                    let dphi = (c[0].cross(&p[0]) + c[1].cross(&p[1]) + c[2].cross(&p[2])) * 0.5;
                    if joint.kind == JointKind::Fixed {
                        (dphi, e, e.amax().max(angular))
                    } else {
                        let (e1, e2) = (e.dot(&p[0]), e.dot(&p[1]));
                        let worst = e1.abs().max(e2.abs()).max(angular);
                        (dphi, p[0] * e1 + p[1] * e2, worst)
                    }
                }
                // `for_model` admits no other joint into the tree.
                JointKind::Spherical | JointKind::Floating | JointKind::Planar => {
                    unreachable!("not a tree joint of the recursion")
                }
            };
            node.fix = stack(&dphi, &(dphi.cross(&(bk.r_world - pc)) - e_perp));
            max = max.max(worst);
            finite &= worst.is_finite();
        }
        if finite {
            max
        } else {
            f64::NAN
        }
    }

    /// The Gauss–Newton position step Δ (state coordinates) into `delta`
    /// from the corrections of the last `position_errors`, at the same
    /// kinematics: the recursion with no load and c = e_j.
    pub fn position_correction(&mut self, model: &Model, ws: &Workspace, delta: &mut DVector<f64>) {
        let fresh = self.set_up(model, ws, Load::Correction);
        self.solve(fresh);
        self.write(ws, delta);
    }

    /// Pass 1 (any order): spatial inertia, the applied load as bias
    /// p = −F, and S, c and r of each body's joint.
    /// Returns whether the positions differ from those of the last pass 2
    /// (the articulated inertias are to be computed anew).
    fn set_up(&mut self, model: &Model, ws: &Workspace, load: Load) -> bool {
        let fresh = !self.articulated
            || self.nodes.iter().any(|n| {
                let bk = &ws.bodies[n.body];
                n.key != (bk.r_world, bk.rotation)
            });
        self.articulated = true;
        for node in &mut self.nodes {
            let b = node.body;
            let bk = &ws.bodies[b];
            let a = &bk.rotation;
            // The spatial inertia, for pass 2 and the momenta.
            let spatial = (fresh || matches!(load, Load::Momenta))
                .then(|| spatial_inertia(&model.bodies[b].inertia, a));
            let w_b = a * bk.omega_body;
            node.bias = -match load {
                Load::Forces => {
                    let o = ws.compiled.layout.v_offset[b];
                    let torque = a * ws.force.fixed_rows::<3>(o + 3);
                    stack(&torque, &ws.force.fixed_rows::<3>(o).into_owned())
                }
                Load::Momenta => {
                    spatial.expect("computed for the momenta") * stack(&w_b, &bk.rdot_world)
                }
                Load::Correction => Vector6::zeros(),
            };
            if let (true, Some(spatial)) = (fresh, spatial) {
                node.inertia = spatial;
                node.key = (bk.r_world, *a);
            }

            let joint = &model.joints[node.joint];
            let (r_p, w_p, v_p, rot_p) = match node.parent {
                Some((p, _)) => {
                    let pk = &ws.bodies[p];
                    (
                        pk.r_world,
                        pk.rotation * pk.omega_body,
                        pk.rdot_world,
                        pk.rotation,
                    )
                }
                None => (
                    Vector3::zeros(),
                    Vector3::zeros(),
                    Vector3::zeros(),
                    Matrix3::identity(),
                ),
            };
            let joint_point = bk.r_world + a * node.origin[1];
            let d_p = joint_point - r_p;
            let d_b = bk.r_world - joint_point;
            let r = bk.r_world - r_p;
            node.r = r;
            let z = rot_p * node.basis[0].column(2);
            let zero = Vector3::zeros();
            node.s = match joint.kind {
                JointKind::Revolute | JointKind::Continuous => stack(&z, &z.cross(&d_b)),
                JointKind::Prismatic => stack(&zero, &z),
                JointKind::Fixed
                | JointKind::Spherical
                | JointKind::Floating
                | JointKind::Planar => Vector6::zeros(),
            };
            // The velocity-product terms c; the momenta carry none, the
            // position correction its joint's e_j.
            node.c = match (load, joint.kind) {
                (Load::Momenta, _) => Vector6::zeros(),
                (Load::Correction, _) => node.fix,
                (Load::Forces, JointKind::Revolute | JointKind::Continuous) => {
                    let rate = z.dot(&(w_b - w_p));
                    let wz = w_p.cross(&z) * rate;
                    let lin =
                        wz.cross(&d_b) + w_p.cross(&w_p.cross(&d_p)) + w_b.cross(&w_b.cross(&d_b));
                    stack(&wz, &lin)
                }
                (Load::Forces, JointKind::Prismatic) => {
                    let rate = z.dot(&(bk.rdot_world - v_p - w_p.cross(&r)));
                    stack(
                        &zero,
                        &(w_p.cross(&w_p.cross(&r)) + 2.0 * rate * w_p.cross(&z)),
                    )
                }
                (
                    Load::Forces,
                    JointKind::Fixed
                    | JointKind::Spherical
                    | JointKind::Floating
                    | JointKind::Planar,
                ) => stack(&zero, &w_p.cross(&w_p.cross(&r))),
            };
        }
        fresh
    }

    /// Passes 2 and 3 into each node's `acc`; the articulated inertias
    /// only if `fresh` (else those of the last pass at these positions).
    fn solve(&mut self, fresh: bool) {
        // Pass 2, children first: articulated inertias and bias forces,
        //   U = I S, D = Sᵀ U, u = −Sᵀ p,
        //   Iᵃ = I − U Uᵀ/D, pᵃ = p + Iᵃ c + U u/D, passed on as Xᵀ Iᵃ X, Xᵀ pᵃ.
        // The inertias (positions only) and the bias forces (the load) in
        // two sweeps, each sum in the same order as in one.
        if fresh {
            for k in (0..self.nodes.len()).rev() {
                let (before, rest) = self.nodes.split_at_mut(k);
                let node = &mut rest[0];
                let s = node.s;
                if s != Vector6::zeros() {
                    let u_vec = node.inertia * s;
                    let d = s.dot(&u_vec);
                    node.inertia -= u_vec * u_vec.transpose() / d;
                    (node.u_vec, node.d) = (u_vec, d);
                }
                if let Some((_, p)) = node.parent {
                    before[p].inertia += transform_inertia(&node.inertia, &node.r);
                }
            }
        }
        for k in (0..self.nodes.len()).rev() {
            let (before, rest) = self.nodes.split_at_mut(k);
            let node = &mut rest[0];
            let (ia, mut pa) = (&node.inertia, node.bias);
            let s = node.s;
            if s != Vector6::zeros() {
                let u = -s.dot(&pa);
                pa += ia * node.c + node.u_vec * (u / node.d);
                node.u = u;
            } else {
                pa += ia * node.c;
            }
            if let Some((_, p)) = node.parent {
                let r = node.r;
                // Xᵀ pᵃ = (pᵃ_ω + r × pᵃ_v, pᵃ_v).
                let (pw, pv) = split(&pa);
                before[p].bias += stack(&(pw + r.cross(&pv)), &pv);
            }
        }
        // Pass 3, parents first: V̇ = X V̇_p + c + S q̈, q̈ = (u − Uᵀ a′)/D.
        for k in 0..self.nodes.len() {
            let (before, rest) = self.nodes.split_at_mut(k);
            let node = &mut rest[0];
            let mut acc = node.c;
            if let Some((_, p)) = node.parent {
                let (aw, av) = split(&before[p].acc);
                acc += stack(&aw, &(av + aw.cross(&node.r)));
            }
            if node.s != Vector6::zeros() {
                let qdd = (node.u - node.u_vec.dot(&acc)) / node.d;
                acc += node.s * qdd;
            }
            node.acc = acc;
        }
    }

    /// The spatial result (ω̇, R̈) of every body as state coordinates
    /// (R̈, Aᵀω̇) into `out`.
    fn write(&self, ws: &Workspace, out: &mut DVector<f64>) {
        for node in &self.nodes {
            let (aw, av) = split(&node.acc);
            let o = ws.compiled.layout.v_offset[node.body];
            let body = ws.bodies[node.body].rotation.transpose() * aw;
            out.fixed_rows_mut::<3>(o).copy_from(&av);
            out.fixed_rows_mut::<3>(o + 3).copy_from(&body);
        }
    }
}

/// What the recursion is loaded with: the generalized forces (accelerations
/// out), the bodies' momenta (projected velocities out) or nothing but the
/// joints' position corrections (the Gauss–Newton step out).
#[derive(Debug, Clone, Copy)]
enum Load {
    Forces,
    Momenta,
    Correction,
}

/// The spatial inertia at the body origin, world frame, (ω, v) order:
///   I = [[A J̄ Aᵀ, h~], [−h~, m 1]],  h = A h̄,
/// with J̄ the inertia about the origin and h̄ = m c̄ the first moment (body
/// frame): the rigid body's M̄ in the coordinates of V (= Q M̄ Qᵀ).
fn spatial_inertia(inertia: &RigidInertia, a: &Matrix3<f64>) -> Matrix6<f64> {
    let j = a * inertia.inertia_origin * a.transpose();
    let h = (a * inertia.first_moment).cross_matrix();
    let mut out = Matrix6::zeros();
    out.fixed_view_mut::<3, 3>(0, 0).copy_from(&j);
    out.fixed_view_mut::<3, 3>(0, 3).copy_from(&h);
    out.fixed_view_mut::<3, 3>(3, 0).copy_from(&-h);
    out.fixed_view_mut::<3, 3>(3, 3)
        .copy_from(&(Matrix3::identity() * inertia.mass));
    out
}

fn stack(top: &Vector3<f64>, bottom: &Vector3<f64>) -> Vector6<f64> {
    Vector6::new(top.x, top.y, top.z, bottom.x, bottom.y, bottom.z)
}

fn split(v: &Vector6<f64>) -> (Vector3<f64>, Vector3<f64>) {
    (
        v.fixed_rows::<3>(0).into_owned(),
        v.fixed_rows::<3>(3).into_owned(),
    )
}

/// Xᵀ I X for X = [[1, 0], [K, 1]], K = −r~: with I = [[A, B], [Bᵀ, C]],
///   [[A + B′K + (B K)ᵀ, B′], [B′ᵀ, C]],  B′ = B + KᵀC
/// (A + B K + KᵀBᵀ + KᵀC K, with B′K = B K + KᵀC K). The products by the
/// skew K are cross products: row i of M K is (r × m_i)ᵀ (m_i row i of M),
/// column j of KᵀM = r~M is r × M_j.
fn transform_inertia(i: &Matrix6<f64>, r: &Vector3<f64>) -> Matrix6<f64> {
    let a = i.fixed_view::<3, 3>(0, 0);
    let b = i.fixed_view::<3, 3>(0, 3);
    let c = i.fixed_view::<3, 3>(3, 3);
    let times_k = |m: &Matrix3<f64>| {
        let row = |k: usize| r.cross(&m.row(k).transpose()).transpose();
        Matrix3::from_rows(&[row(0), row(1), row(2)])
    };
    let b: Matrix3<f64> = b.into_owned();
    let c: Matrix3<f64> = c.into_owned();
    let b_plus = b + Matrix3::from_columns(&[
        r.cross(&c.column(0)),
        r.cross(&c.column(1)),
        r.cross(&c.column(2)),
    ]);
    let bk = times_k(&b);
    let mut out = Matrix6::zeros();
    out.fixed_view_mut::<3, 3>(0, 0)
        .copy_from(&(a + times_k(&b_plus) + bk.transpose()));
    out.fixed_view_mut::<3, 3>(0, 3).copy_from(&b_plus);
    out.fixed_view_mut::<3, 3>(3, 0)
        .copy_from(&b_plus.transpose());
    out.fixed_view_mut::<3, 3>(3, 3).copy_from(&c);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `transform_inertia` against the dense product Xᵀ I X.
    #[test]
    fn transform_inertia_is_the_dense_congruence() {
        let m = Matrix6::from_fn(|i, j| ((i * 7 + j * 3) as f64 * 0.37).sin());
        let inertia = m * m.transpose() + Matrix6::identity();
        let r = Vector3::new(0.3, -1.2, 0.7);
        let mut x = Matrix6::identity();
        x.fixed_view_mut::<3, 3>(3, 0).copy_from(&-r.cross_matrix());
        let dense = x.transpose() * inertia * x;
        let d = (transform_inertia(&inertia, &r) - dense).amax();
        assert!(d < 1e-14 * dense.amax(), "differs by {d:.2e}");
    }
}
