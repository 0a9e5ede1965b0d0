//! The highest natural frequency of the jointed system, linearised at a
//! configuration: the largest ω² of K φ = ω² M φ on the tangent space of
//! the constraints, G φ = 0, with K the modal stiffness (diag ω_i² on each
//! flexible link's modal coordinates, zero on the reference coordinates)
//! plus the stiffness of every joint servo (`dynamics::servo`).
//!
//! It bounds the step of an explicit method (h ω_max below the method's
//! limit) where the links' own clamped modes do not: a joint on a flexible
//! link couples the other links' inertia to its tip rotation, and the
//! coupled system can have modes well above every link's clamped modes (the
//! flexible two-link arm: 477 Hz clamped, > 1.8 kHz coupled).
//!
//! A position servo with gains k_p, k_d on joint j is the linear law
//! τ = −k_p q_j − k_d q̇_j about its setpoint: a joint spring k_p and a joint
//! damper k_d. With j the generalized force of a unit effort on the joint
//! (by virtual power jᵀv = q̇_j, so j is the joint's row of ∂q̇_j/∂v), the
//! spring adds k_p j jᵀ to K. Its damper is not in the undamped problem, so
//! each servo also gives the roots of I_eff s² + k_d s + k_p = 0 on its own,
//! I_eff = 1 / (jᵀ P M⁻¹ j) the inertia its joint sees with every other
//! joint free; the largest |s| counts as a frequency too. An overdamped or
//! velocity-mode servo (k_p = 0) has the real root
//! |s| = (k_d + √(k_d² − 4 k_p I_eff)) / (2 I_eff), above √(k_p / I_eff).
//! (For a prismatic joint j omits the turn of the axis with its parent, a
//! term proportional to the joint's offset: the estimate is a linearisation.)
//!
//! Power iteration (Golub & Van Loan, Matrix Computations, §7.3) on
//! A = P M⁻¹ K, P the M-orthogonal projection onto G φ = 0, applied by the
//! saddle-point solve with γ = 0 (A x is the constrained acceleration under
//! the force K x); the estimate is the Rayleigh quotient
//! R(φ) = φᵀKφ / φᵀMφ of the iterate, which approaches ω_max² from below.
//! Velocity terms and geometric stiffening are left out.

use nalgebra::DVector;

use super::joint_coordinates::parent_axis;
use super::kinematics::frame_kinematics;
use super::saddle_point::{apply_minv, factor_schur, g_times, mass_times, minv_gt_times};
use super::{
    apply_joint_effort, update_constraints, update_kinematics_and_mass, DynamicsError, State,
    Workspace,
};
use crate::model::{DriveKind, Model};

/// Iterations at most, and the relative change of R that ends them.
const MAX_ITERATIONS: usize = 300;
const TOLERANCE: f64 = 1e-8;

/// A joint servo linearised about its setpoint: gains and the generalized
/// force `j` of a unit effort on its joint.
struct ServoStiffness {
    kp: f64,
    kd: f64,
    j: DVector<f64>,
}

/// The scratch vectors of one constrained solve.
struct Scratch {
    lambda: DVector<f64>,
    correction: DVector<f64>,
}

/// ω_max in rad/s at `state`; `None` when the model has neither modal
/// coordinates nor a joint servo.
pub fn highest_frequency(
    model: &Model,
    state: &State,
    ws: &mut Workspace,
) -> Result<Option<f64>, DynamicsError> {
    let has_modes = ws.compiled.layout.modes.iter().any(|&n| n != 0);
    let servo_joints: Vec<_> = ws
        .compiled
        .joint_drive
        .iter()
        .enumerate()
        .filter_map(|(ji, d)| match d {
            Some(DriveKind::Command(c)) if c.is_servo() => Some((ji, *c)),
            _ => None,
        })
        .collect();
    if !has_modes && servo_joints.is_empty() {
        return Ok(None);
    }
    update_kinematics_and_mass(model, state, ws)?;
    update_constraints(model, state.t, ws);
    factor_schur(ws);
    let nv = ws.compiled.layout.nv;
    let servos: Vec<ServoStiffness> = servo_joints
        .into_iter()
        .map(|(ji, c)| {
            let joint = &model.joints[ji];
            let axis = parent_axis(
                &frame_kinematics(model, &ws.bodies, &joint.parent),
                &ws.compiled.joint_basis[ji],
            );
            let saved = std::mem::replace(&mut ws.force, DVector::zeros(nv));
            apply_joint_effort(model, ws, ji, 1.0, &axis);
            let j = std::mem::replace(&mut ws.force, saved);
            ServoStiffness {
                kp: c.kp,
                kd: c.kd,
                j,
            }
        })
        .collect();
    let mut scratch = Scratch {
        lambda: DVector::zeros(ws.constraints.g.len()),
        correction: DVector::zeros(nv),
    };
    let mut omega: f64 = 0.0;
    let mut y = DVector::zeros(nv);
    for s in &servos {
        y.copy_from(&s.j);
        constrained_acceleration(ws, &mut y, &mut scratch);
        let inverse_inertia = s.j.dot(&y);
        if inverse_inertia > 0.0 {
            omega = omega.max(largest_root(1.0 / inverse_inertia, s.kd, s.kp));
        }
    }
    // A start with a component along every mode and servo (weights not in
    // any symmetry the modes could be orthogonal to).
    let mut x = DVector::zeros(nv);
    for_each_mode(model, ws, |i, k, _| x[i] = 1.0 + 0.37 * k as f64);
    for (k, s) in servos.iter().enumerate() {
        x.axpy(1.0 + 0.29 * k as f64, &s.j, 1.0);
    }
    let mut mx = DVector::zeros(nv);
    let mut rayleigh = 0.0;
    for _ in 0..MAX_ITERATIONS {
        // y = P M⁻¹ K x
        stiffness_times(model, ws, &servos, &x, &mut y);
        constrained_acceleration(ws, &mut y, &mut scratch);
        let norm = y.norm();
        if norm == 0.0 || !norm.is_finite() {
            break;
        }
        y /= norm;
        mass_times(ws, &y, &mut mx);
        let mut kyy = 0.0;
        for_each_mode(model, ws, |i, _, w2| kyy += w2 * y[i] * y[i]);
        kyy += servos
            .iter()
            .map(|s| s.kp * s.j.dot(&y).powi(2))
            .sum::<f64>();
        let r = kyy / y.dot(&mx);
        std::mem::swap(&mut x, &mut y);
        let converged = (r - rayleigh).abs() <= TOLERANCE * r;
        rayleigh = r;
        if converged {
            break;
        }
    }
    let omega = omega.max(rayleigh.sqrt());
    Ok((omega > 0.0).then_some(omega))
}

/// out = K x: ω_i² x_i on the modal coordinates, k_p j (jᵀx) per servo.
fn stiffness_times(
    model: &Model,
    ws: &Workspace,
    servos: &[ServoStiffness],
    x: &DVector<f64>,
    out: &mut DVector<f64>,
) {
    out.fill(0.0);
    for_each_mode(model, ws, |i, _, w2| out[i] = w2 * x[i]);
    for s in servos {
        out.axpy(s.kp * s.j.dot(x), &s.j, 1.0);
    }
}

/// f ← P M⁻¹ f = M⁻¹(f − Gᵀ S⁻¹ G M⁻¹ f): the constrained acceleration
/// under the force f (γ = 0).
fn constrained_acceleration(ws: &Workspace, f: &mut DVector<f64>, s: &mut Scratch) {
    apply_minv(ws, f);
    g_times(ws, f, &mut s.lambda);
    ws.schur.solve_mut(&mut s.lambda);
    minv_gt_times(ws, &s.lambda, -1.0, &mut s.correction);
    *f += &s.correction;
}

/// The largest |s| of I s² + k_d s + k_p = 0: √(k_p / I) for complex roots,
/// (k_d + √(k_d² − 4 k_p I)) / (2 I) for real ones.
fn largest_root(inertia: f64, kd: f64, kp: f64) -> f64 {
    let disc = kd * kd - 4.0 * kp * inertia;
    if disc < 0.0 {
        (kp / inertia).sqrt()
    } else {
        (kd + disc.sqrt()) / (2.0 * inertia)
    }
}

/// f(velocity index, running mode number, ω_i²) for every modal coordinate.
fn for_each_mode(model: &Model, ws: &Workspace, mut f: impl FnMut(usize, usize, f64)) {
    let mut k = 0;
    for (b, body) in model.bodies.iter().enumerate() {
        let Some(flex) = &body.flexible else { continue };
        let o = ws.compiled.layout.v_offset[b] + 6;
        for (i, w) in flex
            .omega
            .iter()
            .enumerate()
            .take(ws.compiled.layout.modes[b])
        {
            f(o + i, k, w * w);
            k += 1;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::largest_root;

    #[test]
    fn servo_roots() {
        // Critically damped: the double root −√(k_p/I).
        let (i, w) = (0.5_f64, 20.0_f64);
        let r = largest_root(i, 2.0 * i * w, i * w * w);
        assert!((r - w).abs() < 1e-9 * w, "{r}");
        // Underdamped: |s| = ω_n.
        assert!((largest_root(i, 0.1, i * w * w) - w).abs() < 1e-12 * w);
        // Damper alone (velocity mode): s = −k_d / I.
        assert!((largest_root(i, 3.0, 0.0) - 6.0).abs() < 1e-12);
    }
}
