//! Scratch memory of the step pipeline, allocated once per model so that the
//! step allocates nothing (MuJoCo's mjData habit: derived quantities,
//! factorisations and counters live here, not in `State`).

use nalgebra::{DMatrix, DVector, Vector3};

use crate::model::{Drive, DriveKind, Effect, JointKind, Model, Profile};

use super::articulated_body::ArticulatedTree;
use super::constraints::{axis_basis, ConstraintBlock, ConstraintValues};
use super::friction::FrictionMode;
use super::kinematics::BodyKinematics;
use super::kkt::EnvelopeLdl;
use super::mass_matrix::{body_mass_matrix, mass_matrix_varies, BodyMassFactor, DeformedInertia};
use super::servo::Setpoint;
use super::Layout;

/// Where `Workspace::l_inv_gt` and `schur` were last factorised by
/// `saddle_point::factor_schur_at` (time, positions, friction modes), so
/// that a factorisation at the same point is reused.
#[derive(Debug, Clone)]
pub struct SchurKey {
    /// False until a `factor_schur_at`, and after any plain `factor_schur`.
    pub valid: bool,
    pub t: f64,
    pub q: DVector<f64>,
    pub friction: Vec<Option<FrictionMode>>,
    /// Whether that factorisation dropped a dependent equation.
    pub rank_deficient: bool,
}

/// The point (time, positions, velocities, friction modes) at which the
/// workspace's body kinematics, mass factors and constraint values were
/// last evaluated by `update_kinematics_and_constraints`, so that an
/// evaluation at the same point is skipped.
#[derive(Debug, Clone)]
pub struct EvaluationKey {
    /// False until then, and after any other update of those quantities.
    pub valid: bool,
    pub t: f64,
    pub q: DVector<f64>,
    pub v: DVector<f64>,
    pub friction: Vec<Option<FrictionMode>>,
}

impl EvaluationKey {
    /// Whether the key holds exactly `state` and the blocks' friction modes.
    pub fn holds(&self, state: &super::State, blocks: &[ConstraintBlock]) -> bool {
        let same = |a: &DVector<f64>, b: &DVector<f64>| {
            a.len() == b.len()
                && a.iter()
                    .zip(b.iter())
                    .all(|(x, y)| x.to_bits() == y.to_bits())
        };
        self.valid
            && self.t.to_bits() == state.t.to_bits()
            && same(&self.q, &state.q)
            && same(&self.v, &state.v)
            && blocks
                .iter()
                .zip(&self.friction)
                .all(|(b, f)| b.friction == *f)
    }

    pub fn record(&mut self, state: &super::State, blocks: &[ConstraintBlock]) {
        self.valid = true;
        self.t = state.t;
        self.q.copy_from(&state.q);
        self.v.copy_from(&state.v);
        for (f, b) in self.friction.iter_mut().zip(blocks) {
            *f = b.friction;
        }
    }
}

/// Two constraint blocks that act on the same body: (block j, side of j, block k, side of k, body), block j factorised no earlier than k (`ordering`).
pub type BlockPair = super::ordering::BlockPair;

#[derive(Debug, Clone)]
pub struct Workspace {
    pub layout: Layout,
    pub bodies: Vec<BodyKinematics>,
    pub inertia: Vec<DeformedInertia>,
    /// M̄ per body (body-frame mass matrix).
    pub mass_body: Vec<DMatrix<f64>>,
    pub mass_factor: Vec<BodyMassFactor>,
    /// Whether M̄ of a body is rebuilt every evaluation (`deformation_inertia`).
    pub mass_varies: Vec<bool>,
    pub blocks: Vec<ConstraintBlock>,
    /// The blocks with a Coulomb-friction lock row (fixed at construction;
    /// empty for most models, so friction costs them nothing).
    pub friction_blocks: Vec<usize>,
    /// The articulated-body recursion, for a tree of rigid bodies (it gives
    /// v̇ without λ; `forward_accelerations`).
    pub articulated: Option<ArticulatedTree>,
    pub constraints: ConstraintValues,
    /// (a₁, a₂, a) of every joint.
    pub joint_basis: Vec<[Vector3<f64>; 3]>,
    /// The drive on each joint, if any.
    pub joint_drive: Vec<Option<DriveKind>>,
    /// What `joint_commands` tells each joint (used by `command` drives).
    pub commanded: Vec<Setpoint>,
    pub pairs: Vec<BlockPair>,
    /// Z = L⁻¹ Tᵀ Gᵀ per block and side (dof × rows), M = (T L)(T L)ᵀ the
    /// body's Cholesky factor (see `saddle_point`).
    pub l_inv_gt: Vec<[Option<DMatrix<f64>>; 2]>,
    pub schur: EnvelopeLdl,
    /// The point `l_inv_gt` and `schur` belong to (see `SchurKey`).
    pub schur_key: SchurKey,
    /// The point the kinematics and constraints belong to (see `EvaluationKey`).
    pub evaluated_at: EvaluationKey,
    /// Generalized forces f.
    pub force: DVector<f64>,
    /// L⁻¹ Tᵀ f (see `forward`), then v̇.
    pub vdot: DVector<f64>,
    /// Lagrange multipliers λ.
    pub lambda: DVector<f64>,
    /// Evaluations in which a dependent constraint equation was dropped.
    pub rank_deficient_evaluations: u64,
    /// Dependent equations dropped in the last rank-deficient evaluation.
    pub dependent_equations: usize,
    /// Right-hand side evaluations (calls of `forward`).
    pub evaluations: u64,
}

impl Workspace {
    pub fn new(model: &Model) -> Self {
        Self::with_holds(model, &[])
    }

    /// The workspace of `model` with the prescribed-position drives `holds`
    /// added to its own (on joints without one): the initial assembly holds
    /// requested joint values this way, as data, without a changed Model.
    /// The holds' targets can be moved with `set_hold`.
    pub fn with_holds(model: &Model, holds: &[Drive]) -> Self {
        let layout = Layout::new(model);
        let nb = model.bodies.len();
        let bodies: Vec<BodyKinematics> = layout
            .modes
            .iter()
            .map(|&nm| BodyKinematics::new(nm))
            .collect();
        let inertia: Vec<DeformedInertia> = model.bodies.iter().map(DeformedInertia::new).collect();
        let mass_varies: Vec<bool> = model
            .bodies
            .iter()
            .map(|b| mass_matrix_varies(model, b))
            .collect();
        let mut mass_body = Vec::with_capacity(nb);
        let mut mass_factor = Vec::with_capacity(nb);
        for (b, body) in model.bodies.iter().enumerate() {
            let dof = layout.dof(b);
            let mut m = DMatrix::zeros(dof, dof);
            body_mass_matrix(body, &inertia[b], &mut m);
            let mut factor = BodyMassFactor::new(dof);
            factor.factor(&m);
            mass_body.push(m);
            mass_factor.push(factor);
        }

        let mut joint_drive = vec![None; model.joints.len()];
        for d in model.drives.iter().chain(holds) {
            joint_drive[d.joint] = Some(d.kind);
        }
        let joint_basis: Vec<[Vector3<f64>; 3]> =
            model.joints.iter().map(|j| axis_basis(&j.axis)).collect();
        let mut blocks = Vec::with_capacity(model.joints.len());
        let mut row0 = 0;
        for (ji, joint) in model.joints.iter().enumerate() {
            let drive = match joint_drive[ji] {
                Some(DriveKind::Position(p)) => Some(p),
                _ => None,
            };
            // A lock row for Coulomb friction on a joint whose motion is free
            // (a prescribed joint's friction only adds to its reaction).
            // Slipping, direction still unknown, until `sim::friction` sets
            // the mode from the initial state.
            let friction = (model.effects.contains(Effect::JointFriction)
                && joint.friction > 0.0
                && drive.is_none()
                && matches!(
                    joint.kind,
                    JointKind::Revolute | JointKind::Continuous | JointKind::Prismatic
                ))
            .then_some(FrictionMode::Slip { direction: 0.0 });
            let rows = joint.kind.equation_count()
                + usize::from(drive.is_some())
                + usize::from(friction.is_some());
            let jac = |side: Option<usize>| side.map(|b| DMatrix::zeros(layout.dof(b), rows));
            blocks.push(ConstraintBlock {
                joint: ji,
                row0,
                rows,
                drive,
                friction,
                bodies: [joint.parent.body, joint.child.body],
                basis: joint_basis[ji],
                jacobian_t: [jac(joint.parent.body), jac(joint.child.body)],
            });
            row0 += rows;
        }
        let m = row0;
        // The rows of S in a fill-reducing order (closed loops), once.
        let (pairs, schur) = super::ordering::schur_structure(&blocks);
        let l_inv_gt = blocks
            .iter()
            .map(|blk| {
                let j = &model.joints[blk.joint];
                let y = |side: Option<usize>| side.map(|b| DMatrix::zeros(layout.dof(b), blk.rows));
                [y(j.parent.body), y(j.child.body)]
            })
            .collect();
        let nv = layout.nv;
        let key_friction: Vec<_> = blocks.iter().map(|b| b.friction).collect();
        // Held joints are prescribed ones: the saddle-point path.
        let articulated =
            ArticulatedTree::for_model(model, blocks.iter().any(|b| b.friction.is_some()))
                .filter(|_| holds.is_empty());
        Workspace {
            bodies,
            inertia,
            mass_body,
            mass_factor,
            mass_varies,
            friction_blocks: blocks
                .iter()
                .enumerate()
                .filter_map(|(i, b)| b.friction.is_some().then_some(i))
                .collect(),
            blocks,
            articulated,
            constraints: ConstraintValues::new(m),
            joint_basis,
            joint_drive,
            commanded: vec![Setpoint::default(); model.joints.len()],
            pairs,
            l_inv_gt,
            schur,
            schur_key: SchurKey {
                valid: false,
                t: f64::NAN,
                q: DVector::zeros(layout.nq),
                friction: key_friction.clone(),
                rank_deficient: false,
            },
            evaluated_at: EvaluationKey {
                valid: false,
                t: f64::NAN,
                q: DVector::zeros(layout.nq),
                v: DVector::zeros(nv),
                friction: key_friction,
            },
            force: DVector::zeros(nv),
            vdot: DVector::zeros(nv),
            lambda: DVector::zeros(m),
            rank_deficient_evaluations: 0,
            dependent_equations: 0,
            evaluations: 0,
            layout,
        }
    }

    /// Move the target of the prescribed-position drive of `joint` (one of
    /// the `holds` of `with_holds`, or a drive of the model) to `profile`;
    /// the constraint values held here are then stale.
    pub fn set_hold(&mut self, joint: usize, profile: Profile) {
        let blk = self
            .blocks
            .iter_mut()
            .find(|b| b.joint == joint)
            .expect("every joint has a constraint block");
        assert!(
            blk.drive.is_some(),
            "set_hold on a joint without a drive row"
        );
        blk.drive = Some(profile);
        self.joint_drive[joint] = Some(DriveKind::Position(profile));
        self.evaluated_at.valid = false;
    }
}
