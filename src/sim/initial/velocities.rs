//! Completion of the initial velocities (docs/theory.md §10, step 3): the joint
//! rates a scene requests are kept, the elastic (modal) rates stay as given
//! (zero), and the remaining rigid-body velocities are solved from the
//! velocity constraints G v = −∂g/∂t.
//!
//! With v = v₀ + Δ (v₀: the tree kinematics of the requested rates, modal
//! rates 0), ġ(v₀) = G v₀ + ∂g/∂t = r and Δ acting on the rigid coordinates
//! only (Δ_modal = 0), split the rows of G into the hard rows H (joints,
//! loop joints and the model's prescribed drives) and the soft rows S (one
//! per requested joint rate, the hold of `Compiled::with_holds`):
//!
//! 1. H Δ = −r_H: the mechanism's own constraints, in least squares if they
//!    contradict each other (then a warning);
//! 2. among those Δ, the least-squares solution of S Δ = −r_S: the
//!    requested rates, kept exactly when they are compatible with the
//!    constraints, else as nearly as possible, with a warning naming the
//!    joints and their residuals;
//! 3. among those, the smallest Δ in the kinetic-energy norm Δᵀ M_rr Δ of
//!    the rigid coordinates (M_rr: each body's 6 × 6 rigid block): unique
//!    when the requested rates leave freedom (a redundant request), and
//!    Δ = 0 when v₀ is already consistent.
//!
//! With M_rr = T L Lᵀ Tᵀ per body (T turns Ṙ to the body frame, L the
//! Cholesky factor), Δ = T L⁻ᵀ y and the three steps are minimum-norm least
//! squares in y, done with the SVD: y = y_H + N z with y_H = −H̃⁺ r_H, N a
//! basis of null(H̃), z = −(S̃ N)⁺ (S̃ y_H + r_S).
//!
//! Unlike the mass-weighted projection over all coordinates, this puts no
//! velocity into the elastic modes: a flexible rod in a closed loop starts
//! moving as a rigid one would (issue 15, item 1).

use nalgebra::{DMatrix, DVector, Matrix3};

use crate::dynamics::joint_coordinates::joint_coordinate_at;
use crate::dynamics::kinematics::update_body_velocities;
use crate::dynamics::{update_constraints, update_kinematics_and_mass, State, Workspace};
use crate::model::{Drive, Model};

use super::super::SimError;

/// Relative size of a singular value below which it counts as zero (the
/// redundant equations of a planar mechanism modelled in 3-D are dependent
/// to round-off, ~1e-16 relative).
const RANK_TOLERANCE: f64 = 1e-10;
/// ġ(v₀) below this multiple of (1 + max |v₀|) is consistent to round-off:
/// v₀ is kept as it is (an open chain's tree kinematics, a mechanism at rest).
const CONSISTENT: f64 = 1e-13;
/// A requested rate (rad/s or m/s) is "kept" when the completed one is
/// within this multiple of (1 + |requested|).
const KEPT: f64 = 1e-9;

/// Complete `state.v` (its rigid part from the tree kinematics of the
/// requested rates, modal part as given) on the workspace `ws` built with the
/// holds `holds` of the requested rates. Returns the warnings for rates
/// that cannot be kept.
pub fn complete_velocities(
    model: &Model,
    state: &mut State,
    ws: &mut Workspace,
    holds: &[Drive],
    requested: &dyn Fn(usize) -> f64,
) -> Result<Vec<String>, SimError> {
    update_kinematics_and_mass(model, state, ws)?;
    update_constraints(model, state.t, ws);
    let r = ws.constraints.gdot.clone();
    if r.amax() <= CONSISTENT * (1.0 + state.v.amax()) {
        return Ok(Vec::new());
    }
    let (g, soft) = rigid_jacobian(ws, holds);
    let p = kinetic_metric(ws)?;
    let gp = &g * &p;
    let hard: Vec<usize> = (0..g.nrows()).filter(|i| !soft.contains(i)).collect();
    let h = gp.select_rows(&hard);
    let s = gp.select_rows(&soft);
    let r_h = DVector::from_iterator(hard.len(), hard.iter().map(|&i| r[i]));
    let r_s = DVector::from_iterator(soft.len(), soft.iter().map(|&i| r[i]));

    // 1. y_H = −H̃⁺ r_H and the null space N of H̃.
    let (y_h, n) = least_squares_and_null_space(&h, &r_h);
    let mut warnings = Vec::new();
    let hard_residual = (&h * &y_h + &r_h).amax();
    if hard_residual > KEPT * (1.0 + r_h.amax()) {
        warnings.push(format!(
            "the joints and prescribed drives contradict each other at the initial state: \
             their velocity constraints cannot all hold (residual {hard_residual:.3e}); the run \
             starts from the least-squares velocities"
        ));
    }
    // 2. The requested rates in least squares on null(H̃).
    let y = if n.ncols() > 0 && !soft.is_empty() {
        let sn = &s * &n;
        let (z, _) = least_squares_and_null_space(&sn, &(&s * &y_h + &r_s));
        &y_h + &n * z
    } else {
        y_h
    };
    let delta = &p * y;
    for b in 0..ws.compiled.layout.modes.len() {
        let o = ws.compiled.layout.v_offset[b];
        for k in 0..6 {
            state.v[o + k] += delta[6 * b + k];
        }
    }
    update_body_velocities(&ws.compiled.layout, state, &mut ws.bodies);
    for d in holds {
        let (want, got) = (
            requested(d.joint),
            joint_coordinate_at(model, ws, d.joint).map_or(f64::NAN, |(_, qd)| qd),
        );
        let kept = (got - want).abs() <= KEPT * (1.0 + want.abs());
        if !kept {
            warnings.push(format!(
                "the initial velocity of joint '{}' cannot be kept: {want} requested, {got:.9} \
                 is what the constraints allow with the other requested rates (residual {:.3e}); \
                 the run starts from the least-squares completion",
                model.joints[d.joint].name,
                got - want
            ));
        }
    }
    Ok(warnings)
}

/// G restricted to the rigid coordinates (6 per body, body b at columns
/// 6b..6b+6), and the rows of the holds (one per held joint: the row after
/// the joint's own equations).
fn rigid_jacobian(ws: &Workspace, holds: &[Drive]) -> (DMatrix<f64>, Vec<usize>) {
    let m = ws.constraints.g.len();
    let nb = ws.compiled.layout.modes.len();
    let mut g = DMatrix::zeros(m, 6 * nb);
    for blk in &ws.blocks {
        for s in 0..2 {
            let (Some(jac), Some(b)) = (blk.jacobian_t[s].as_ref(), blk.bodies[s]) else {
                continue;
            };
            for row in 0..blk.rows {
                for k in 0..6 {
                    g[(blk.row0 + row, 6 * b + k)] += jac[(k, row)];
                }
            }
        }
    }
    let soft = holds
        .iter()
        .filter_map(|d| {
            let blk = ws.blocks.iter().find(|b| b.joint == d.joint)?;
            Some(blk.row0 + blk.rows - 1 - usize::from(blk.friction.is_some()))
        })
        .collect();
    (g, soft)
}

/// P = blockdiag(T_b L_b⁻ᵀ): Δ = P y has Δᵀ M_rr Δ = |y|² (M_rr the rigid
/// 6 × 6 block of each body's mass matrix, body-frame Ṙ, so T_b = diag(A_b, I)).
fn kinetic_metric(ws: &Workspace) -> Result<DMatrix<f64>, SimError> {
    let nb = ws.compiled.layout.modes.len();
    let mut p = DMatrix::zeros(6 * nb, 6 * nb);
    for b in 0..nb {
        let m_rr = ws.mass_body[b].view((0, 0), (6, 6)).into_owned();
        let l = m_rr.cholesky().ok_or_else(|| SimError::NotAssembled {
            at: format!("body {b}: its rigid mass block is not positive definite"),
            residual: f64::NAN,
            iterations: 0,
        })?;
        let l_inv_t = l
            .l()
            .transpose()
            .try_inverse()
            .expect("a Cholesky factor is invertible");
        let mut t = DMatrix::<f64>::identity(6, 6);
        let a: &Matrix3<f64> = &ws.bodies[b].rotation;
        t.view_mut((0, 0), (3, 3)).copy_from(a);
        p.view_mut((6 * b, 6 * b), (6, 6)).copy_from(&(t * l_inv_t));
    }
    Ok(p)
}

/// x = −A⁺ b (minimum-norm least squares) and a basis of null(A) (columns),
/// by the SVD with singular values below RANK_TOLERANCE · σ_max dropped.
fn least_squares_and_null_space(
    a: &DMatrix<f64>,
    b: &DVector<f64>,
) -> (DVector<f64>, DMatrix<f64>) {
    let n = a.ncols();
    if a.nrows() == 0 {
        return (DVector::zeros(n), DMatrix::identity(n, n));
    }
    // The SVD of Aᵀ when A is wide keeps V square (nalgebra's thin SVD).
    let full = if a.nrows() < n {
        let mut padded = DMatrix::zeros(n, n);
        padded.view_mut((0, 0), (a.nrows(), n)).copy_from(a);
        padded
    } else {
        a.clone()
    };
    let rows = full.nrows();
    let svd = full.svd(true, true);
    let (u, v_t) = (svd.u.expect("U requested"), svd.v_t.expect("Vᵀ requested"));
    let sigma_max = svd.singular_values.max();
    let cut = RANK_TOLERANCE * sigma_max;
    let mut b_full = DVector::zeros(rows);
    b_full.rows_mut(0, b.len()).copy_from(b);
    let mut x = DVector::zeros(n);
    let mut null = Vec::new();
    for (k, &s) in svd.singular_values.iter().enumerate() {
        let vk = v_t.row(k).transpose();
        if s > cut && sigma_max > 0.0 {
            x -= &vk * (u.column(k).dot(&b_full) / s);
        } else {
            null.push(vk);
        }
    }
    let basis = if null.is_empty() {
        DMatrix::zeros(n, 0)
    } else {
        DMatrix::from_columns(&null)
    };
    (x, basis)
}
