//! The compiled topology of a model: everything the step pipeline derives
//! from the Model once and never changes during a run (MuJoCo's mjModel
//! habit: structure apart from data). Where each body's coordinates sit,
//! the constraint blocks and their rows, the block pairs and the envelope of
//! S = G M⁻¹ Gᵀ in its fill-reducing order (`ordering`), the joint bases and
//! drives, which mass matrices vary, and the solver path: the
//! articulated-body recursion or the saddle-point solve, decided here.
//!
//! A Simulation builds it once beside the Model (`Compiled::new`); the
//! initial assembly builds its own with the temporary drives that hold the
//! requested joint values (`Compiled::with_holds`). `Workspace::new` takes
//! it and only allocates buffers and factorisations.

use nalgebra::{DMatrix, Vector3};

use crate::model::{Drive, DriveKind, Effect, JointKind, Model};

use super::articulated_body::ArticulatedTree;
use super::constraints::{axis_basis, ConstraintBlock};
use super::friction::FrictionMode;
use super::kkt::EnvelopeLdl;
use super::mass_matrix::mass_matrix_varies;
use super::ordering::{schur_structure, BlockPair};
use super::Layout;

/// How v̇ is computed (decided once, in `Compiled::with_holds`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SolverPath {
    /// The articulated-body recursion (`articulated_body`): a tree of rigid
    /// bodies without prescribed joints or friction rows; v̇ without λ.
    ArticulatedBody,
    /// The saddle-point system [M Gᵀ; G 0] by its Schur complement
    /// (`saddle_point`, `kkt`): every other model, and every evaluation
    /// that needs λ or the constraint equations (Baumgarte terms).
    SaddlePoint,
}

#[derive(Debug, Clone)]
pub struct Compiled {
    pub layout: Layout,
    /// The constraint blocks of the joints with equations (joint order;
    /// a floating joint has none and no block), with empty Jacobian
    /// buffers; a friction row's mode is `Slip` with direction 0 here
    /// (unknown until `sim::friction` classifies the initial state). The
    /// workspace works on its own copy.
    pub blocks: Vec<ConstraintBlock>,
    /// The block of each joint (`None`: a joint without equations).
    pub joint_block: Vec<Option<usize>>,
    /// The blocks with a Coulomb-friction lock row (empty for most models,
    /// so friction costs them nothing).
    pub friction_blocks: Vec<usize>,
    /// Two blocks that act on the same body (`ordering`).
    pub pairs: Vec<BlockPair>,
    /// The empty envelope LDLᵀ of S in the factorisation order.
    pub(crate) schur: EnvelopeLdl,
    /// Equations in all (length of g and λ).
    pub rows: usize,
    /// (a₁, a₂, a) of every joint.
    pub joint_basis: Vec<[Vector3<f64>; 3]>,
    /// The drive on each joint, if any (with the holds of `with_holds`).
    pub joint_drive: Vec<Option<DriveKind>>,
    /// Whether M̄ of a body is rebuilt every evaluation (`deformation_inertia`).
    pub mass_varies: Vec<bool>,
    pub path: SolverPath,
    /// The recursion's tree (structure and its empty scratch) on the
    /// articulated-body path.
    pub(crate) articulated: Option<ArticulatedTree>,
}

impl Compiled {
    pub fn new(model: &Model) -> Self {
        Self::with_holds(model, &[])
    }

    /// The topology of `model` with the prescribed-position drives `holds`
    /// added to its own (on joints without one): the initial assembly holds
    /// requested joint values this way, as data, without a changed Model.
    /// The holds' targets can be moved with `Workspace::set_hold`.
    pub fn with_holds(model: &Model, holds: &[Drive]) -> Self {
        let layout = Layout::new(model);
        let mass_varies = model
            .bodies
            .iter()
            .map(|b| mass_matrix_varies(model, b))
            .collect();
        let mut joint_drive = vec![None; model.joints.len()];
        for d in model.drives.iter().chain(holds) {
            joint_drive[d.joint] = Some(d.kind);
        }
        let joint_basis: Vec<[Vector3<f64>; 3]> =
            model.joints.iter().map(|j| axis_basis(&j.axis)).collect();
        let mut blocks = Vec::with_capacity(model.joints.len());
        let mut joint_block = vec![None; model.joints.len()];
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
            if rows == 0 {
                continue;
            }
            let jac = |side: Option<usize>| side.map(|b| DMatrix::zeros(layout.dof(b), rows));
            joint_block[ji] = Some(blocks.len());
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
        // The rows of S in a fill-reducing order (closed loops), once.
        let (pairs, schur) = schur_structure(&blocks);
        let friction_blocks = blocks
            .iter()
            .enumerate()
            .filter_map(|(i, b)| b.friction.is_some().then_some(i))
            .collect();
        // Held joints are prescribed ones: the saddle-point path.
        let articulated =
            ArticulatedTree::for_model(model, blocks.iter().any(|b| b.friction.is_some()))
                .filter(|_| holds.is_empty());
        Compiled {
            path: if articulated.is_some() {
                SolverPath::ArticulatedBody
            } else {
                SolverPath::SaddlePoint
            },
            articulated,
            layout,
            blocks,
            joint_block,
            friction_blocks,
            pairs,
            schur,
            rows: row0,
            joint_basis,
            joint_drive,
            mass_varies,
        }
    }

    /// Whether v̇ comes from the articulated-body recursion.
    pub fn articulated_body(&self) -> bool {
        self.path == SolverPath::ArticulatedBody
    }
}
