//! Projection onto the constraint manifold (docs/theory.md §6, "predictor–
//! corrector"), with the mass-weighted norm:
//! positions  q ← q ⊕ Δ, Δ = −M⁻¹Gᵀ(G M⁻¹ Gᵀ)⁻¹ g, iterated (Gauss–Newton);
//! velocities v ← v − M⁻¹Gᵀ(G M⁻¹ Gᵀ)⁻¹(G v + ∂g/∂t), one linear step.

use super::IntegrateError;
use crate::dynamics::articulated_body::ArticulatedTree;
use crate::dynamics::kinematics::update_body_velocities;
use crate::dynamics::saddle_point::g_times;
use crate::dynamics::saddle_point::{factor_schur_at, minv_gt_times};
use crate::dynamics::{
    update_constraint_values, update_constraints, update_kinematics_and_mass, State, Workspace,
};
use crate::model::Model;

/// Result of a position projection.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ProjectionReport {
    pub iterations: u32,
    /// max |g| after the projection.
    pub residual: f64,
    pub converged: bool,
}

/// Gauss–Newton iterations until max |g| ≤ tolerance (at most `max_iterations`).
/// On return (`Ok`) the workspace holds the kinematics, mass matrices and
/// constraint values of `state` as it is returned: every exit follows an
/// evaluation at the current positions, and v is not changed
/// (`project_evaluated_velocities` relies on it).
pub fn project_positions(
    model: &Model,
    state: &mut State,
    ws: &mut Workspace,
    tolerance: f64,
    max_iterations: usize,
) -> Result<ProjectionReport, IntegrateError> {
    let mut delta = std::mem::take(&mut ws.vdot);
    let mut report = ProjectionReport {
        iterations: 0,
        residual: f64::INFINITY,
        converged: false,
    };
    loop {
        update_kinematics_and_mass(model, state, ws)?;
        update_constraints(model, state.t, ws);
        report.residual = ws.constraints.g.amax();
        if report.residual <= tolerance {
            report.converged = true;
            break;
        }
        if report.iterations as usize >= max_iterations || !report.residual.is_finite() {
            break;
        }
        factor_schur_at(ws, state);
        let mut lambda = std::mem::take(&mut ws.lambda);
        lambda.copy_from(&ws.constraints.g);
        ws.schur.solve_mut(&mut lambda);
        minv_gt_times(ws, &lambda, -1.0, &mut delta);
        ws.lambda = lambda;
        state.retract(&ws.compiled.layout, &delta);
        report.iterations += 1;
    }
    ws.vdot = delta;
    Ok(report)
}

/// Remove the velocity residual G v + ∂g/∂t (kinematics and constraints of
/// `state`'s positions are evaluated here).
pub fn project_velocities(
    model: &Model,
    state: &mut State,
    ws: &mut Workspace,
) -> Result<(), IntegrateError> {
    update_kinematics_and_mass(model, state, ws)?;
    update_constraints(model, state.t, ws);
    project_evaluated_velocities(state, ws);
    Ok(())
}

/// `project_velocities` for a workspace that already holds the kinematics,
/// mass matrices and constraints of `state` (as `project_positions` leaves
/// them). Afterwards the bodies' velocities and ġ = G v + ∂g/∂t are those of
/// the projected v; g, G and ∂g/∂t do not depend on v, γ is left at the
/// velocities before the projection (every `forward` recomputes it).
pub fn project_evaluated_velocities(state: &mut State, ws: &mut Workspace) {
    // v, the bodies' velocities and ġ change below.
    ws.evaluated_at.valid = false;
    factor_schur_at(ws, state);
    let mut lambda = std::mem::take(&mut ws.lambda);
    lambda.copy_from(&ws.constraints.gdot);
    ws.schur.solve_mut(&mut lambda);
    let mut dv = std::mem::take(&mut ws.vdot);
    minv_gt_times(ws, &lambda, -1.0, &mut dv);
    state.v += &dv;
    ws.vdot = dv;
    ws.lambda = lambda;
    update_body_velocities(&ws.compiled.layout, state, &mut ws.bodies);
    let mut gdot = std::mem::take(&mut ws.constraints.gdot);
    g_times(ws, &state.v, &mut gdot);
    gdot += &ws.constraints.g_t;
    ws.constraints.gdot = gdot;
}

/// The projection after a step on the workspace's solver path
/// (`Compiled::path`, decided once when compiling): on the articulated-body
/// path the tree's own projection (`project_tree`), else the saddle-point
/// Gauss–Newton iteration (`project_positions`) followed by the velocity
/// projection at the positions it evaluated last
/// (`project_evaluated_velocities`), which leaves ġ of the projected v.
/// Afterwards the workspace holds the kinematics and the constraint values
/// of the projected state (and G on the saddle-point path), as monitoring
/// needs.
pub fn project(
    model: &Model,
    state: &mut State,
    ws: &mut Workspace,
    tolerance: f64,
    max_iterations: usize,
) -> Result<ProjectionReport, IntegrateError> {
    match ws.articulated.take() {
        Some(mut tree) => {
            let report = project_tree(&mut tree, model, state, ws, tolerance, max_iterations);
            ws.articulated = Some(tree);
            report
        }
        None => {
            let report = project_positions(model, state, ws, tolerance, max_iterations)?;
            project_evaluated_velocities(state, ws);
            Ok(report)
        }
    }
}

/// The projection of a tree of rigid bodies (`tree`, lent out of
/// `ws.articulated`), without the saddle-point factorisation: the joints'
/// position errors are checked at the kinematics of `state`; while they
/// are outside tolerance the positions take the recursion's Gauss–Newton
/// step (`ArticulatedTree::position_correction`, the same mass-weighted
/// step as `project_positions` up to O(|g|²)); then the velocities are
/// projected by the recursion (`ArticulatedTree::project_velocities`, the
/// same mass-weighted projection) and one evaluation of the constraint
/// values gives the reported residual max |g| (should round-off put it
/// above tolerance where the joints' errors were not, the iteration goes
/// on). Afterwards the workspace holds the kinematics and the constraint
/// values (not G) of the projected state.
fn project_tree(
    tree: &mut ArticulatedTree,
    model: &Model,
    state: &mut State,
    ws: &mut Workspace,
    tolerance: f64,
    max_iterations: usize,
) -> Result<ProjectionReport, IntegrateError> {
    let mut iterations = 0;
    update_kinematics_and_mass(model, state, ws)?;
    loop {
        let error = tree.position_errors(model, ws);
        let last = iterations as usize >= max_iterations || !error.is_finite();
        if error <= tolerance || last {
            tree.project_velocities(model, ws, &mut state.v);
            update_body_velocities(&ws.compiled.layout, state, &mut ws.bodies);
            update_constraint_values(model, state.t, ws);
            let residual = ws.constraints.g.amax();
            if residual <= tolerance || last || !residual.is_finite() {
                return Ok(ProjectionReport {
                    iterations,
                    residual,
                    converged: residual <= tolerance,
                });
            }
        }
        let mut delta = std::mem::take(&mut ws.vdot);
        tree.position_correction(model, ws, &mut delta);
        state.retract(&ws.compiled.layout, &delta);
        ws.vdot = delta;
        iterations += 1;
        update_kinematics_and_mass(model, state, ws)?;
    }
}
