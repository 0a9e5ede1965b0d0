//! Scratch memory of the step pipeline, allocated once per model so that the
//! step allocates nothing (MuJoCo's mjData habit: derived quantities,
//! factorisations and counters live here, not in `State`; the topology they
//! are sized for is `Compiled`).

use std::sync::Arc;

use nalgebra::{DMatrix, DVector};

use crate::model::{Model, Profile};

use super::articulated_body::ArticulatedTree;
use super::constraints::{ConstraintBlock, ConstraintValues};
use super::friction::FrictionMode;
use super::kinematics::BodyKinematics;
use super::kkt::EnvelopeLdl;
use super::mass_matrix::{body_mass_matrix, BodyMassFactor, DeformedInertia};
use super::Compiled;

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

#[derive(Debug, Clone)]
pub struct Workspace {
    /// The topology the buffers are sized for (shared, never changed).
    pub compiled: Arc<Compiled>,
    pub bodies: Vec<BodyKinematics>,
    pub inertia: Vec<DeformedInertia>,
    /// M̄ per body (body-frame mass matrix).
    pub mass_body: Vec<DMatrix<f64>>,
    pub mass_factor: Vec<BodyMassFactor>,
    /// The constraint blocks of `compiled` with their Jacobian buffers, the
    /// friction modes the evaluation reads and the holds' targets.
    pub blocks: Vec<ConstraintBlock>,
    /// The scratch of the articulated-body recursion (on that solver path,
    /// `Compiled::path`; it gives v̇ without λ: `forward_accelerations`).
    pub articulated: Option<ArticulatedTree>,
    pub constraints: ConstraintValues,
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
    /// The buffers and factorisations of `compiled`'s model.
    pub fn new(model: &Model, compiled: &Arc<Compiled>) -> Self {
        let layout = &compiled.layout;
        let nb = model.bodies.len();
        let bodies: Vec<BodyKinematics> = layout
            .modes
            .iter()
            .map(|&nm| BodyKinematics::new(nm))
            .collect();
        let inertia: Vec<DeformedInertia> = model.bodies.iter().map(DeformedInertia::new).collect();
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
        let blocks = compiled.blocks.clone();
        let m = compiled.rows;
        let l_inv_gt = blocks
            .iter()
            .map(|blk| {
                let y = |side: Option<usize>| side.map(|b| DMatrix::zeros(layout.dof(b), blk.rows));
                [y(blk.bodies[0]), y(blk.bodies[1])]
            })
            .collect();
        let nv = layout.nv;
        let key_friction: Vec<_> = blocks.iter().map(|b| b.friction).collect();
        Workspace {
            bodies,
            inertia,
            mass_body,
            mass_factor,
            blocks,
            articulated: compiled.articulated.clone(),
            constraints: ConstraintValues::new(m),
            l_inv_gt,
            schur: compiled.schur.clone(),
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
            compiled: Arc::clone(compiled),
        }
    }

    /// `Compiled::new(model)` and its workspace (for tools and tests that
    /// evaluate a model outside a `Simulation`).
    pub fn for_model(model: &Model) -> Self {
        Self::new(model, &Arc::new(Compiled::new(model)))
    }

    /// Move the target of the prescribed-position drive of `joint` (one of
    /// the holds of `Compiled::with_holds`, or a drive of the model) to
    /// `profile`; the constraint values held here are then stale.
    pub fn set_hold(&mut self, joint: usize, profile: Profile) {
        let blk = self.compiled.joint_block[joint]
            .map(|i| &mut self.blocks[i])
            .expect("a held joint has a constraint block");
        assert!(
            blk.drive.is_some(),
            "set_hold on a joint without a drive row"
        );
        blk.drive = Some(profile);
        self.evaluated_at.valid = false;
    }
}
