//! The iteration matrix of the generalized-α Newton iteration (Arnold &
//! Brüls 2007, eq. 14; Brüls, Cardona & Arnold 2012, eq. 40), with the
//! constraint rows and multipliers scaled by β' (Bottasso, Bauchau &
//! Cardona, Multibody Syst. Dyn. 18 (2007)): dividing the dynamic rows by β'
//! and solving for μ = Δλ/β' gives
//!
//!   | Ĥ  Gᵀ | | ΔΔq |     | r_q/β' |
//!   | G  0  | | Δμ  | = − | g      |,   Ĥ = M + (γ'/β') C + K/β',
//!
//! whose blocks are all of the size of M, whatever h is.
//!
//! K and C are the cheap analytic parts: the modal stiffness diag ω² and
//! the modal damping diag 2ζω of every flexible link, and the joint servos
//! (below). Left out (the
//! Newton iteration is then a modified Newton method that still converges
//! to the same solution, only with a contraction rate instead of quadratic
//! convergence): the tangent of the quadratic velocity vector, spring and
//! joint-damping stiffness (they couple bodies and would spoil the
//! block-diagonal Ĥ), geometric stiffening, ∂(Gᵀλ)/∂q and the tangent
//! operator T(Δθ) of the rotation increments (I + O(hω)).
//!
//! Ĥ is block-diagonal per body, so the same range-space method as the
//! forward dynamics applies (`dynamics::saddle_point`): per-body Cholesky
//! Ĥ = (T L)(T L)ᵀ, Z = L⁻¹ Tᵀ Gᵀ, the envelope LDLᵀ of S = G Ĥ⁻¹ Gᵀ = Zᵀ Z
//! (dependent equations dropped as there), then with w = L⁻¹ Tᵀ b₁:
//! Δμ = S⁻¹(Zᵀ w − b₂), ΔΔq = T L⁻ᵀ (w − Z Δμ). The
//! factorisation is kept (with the body rotations it was built at) and
//! reused across iterations and steps.
//!
//! A joint servo (`dynamics::servo`) applies f = g_sᵀ τ(θ, θ̇), g_s = ∂θ/∂q
//! the joint coordinate's row (the generalized force of a unit effort,
//! `apply_joint_effort`), with local slope −∂τ/∂θ = k, −∂τ/∂θ̇ = d
//! (`servo_slope`): its tangent adds g_sᵀ c g_s to Ĥ, c = (k + γ' d)/β'.
//! A servo between two bodies couples them, so it is not put into Ĥ's
//! blocks but kept as a rank-one term per servo: with U = [√c₁ g_s₁ᵀ …]
//! (nv × n_s) the matrix is A + B Bᵀ, A the joint-row matrix above,
//! B = [U; 0]. That is the compliant-row system [Ĥ Gᵀ U; G 0 0; Uᵀ 0 −I]
//! (a servo row g_s with −1/c on its diagonal, scaled by √c) with the servo
//! rows eliminated after the joint rows: the same solution as adding them
//! to S = G Ĥ⁻¹ Gᵀ, while the envelope keeps its structure.
//! The Sherman–Morrison–Woodbury identity (Golub & Van Loan, Matrix
//! Computations, 4th ed., §2.1.4) gives
//!
//!   (A + B Bᵀ)⁻¹ b = y − Y (I + Bᵀ Y)⁻¹ Bᵀ y,  y = A⁻¹ b,  Y = A⁻¹ B,
//!
//! where Bᵀ Y = Uᵀ Y_x = Uᵀ P U with P = Ĥ⁻¹ − Ĥ⁻¹Gᵀ S⁻¹ G Ĥ⁻¹ ⪰ 0, so
//! W = I + Bᵀ Y is symmetric positive definite (a dense n_s × n_s Cholesky,
//! n_s the servos). Y costs n_s solves at factorisation, each Newton
//! correction n_s (2 nv + m) more multiply-adds. A saturated servo has
//! c = 0: its column is 0 and its row of W the identity.

use nalgebra::{DMatrix, DVector, Matrix3};

use super::super::NewtonReason;
use crate::dynamics::joint_coordinates::{joint_coordinate_at, parent_axis};
use crate::dynamics::kinematics::frame_kinematics;
use crate::dynamics::kkt::EnvelopeLdl;
use crate::dynamics::mass_matrix::BodyMassFactor;
use crate::dynamics::saddle_point::{add_y_times, factor_schur, yt_times};
use crate::dynamics::servo::{servo_slope, Setpoint};
use crate::dynamics::{apply_joint_effort, Workspace};
use crate::model::{DriveKind, Effect, JointKind, Model};

#[derive(Clone)]
pub struct IterationMatrix {
    /// Ĥ̄ per body (body-frame translational part, as M̄).
    h_body: Vec<DMatrix<f64>>,
    factors: Vec<BodyMassFactor>,
    /// Body rotations A at factorisation (Ĥ = T Ĥ̄ Tᵀ, T = diag(A, I, I)).
    rotations: Vec<Matrix3<f64>>,
    /// Z = L⁻¹ Tᵀ Gᵀ per block side (Ĥ = (T L)(T L)ᵀ).
    z: Vec<[Option<DMatrix<f64>>; 2]>,
    schur: EnvelopeLdl,
    servos: ServoRows,
    /// The step the matrix was built for (NaN: not built).
    pub step: f64,
}

/// The servo terms B Bᵀ of the iteration matrix (module doc), preallocated
/// for the joints whose drive is a `command` servo.
#[derive(Clone)]
struct ServoRows {
    joints: Vec<usize>,
    /// U = [√c g_sᵀ] per servo, nv × n_s.
    u: DMatrix<f64>,
    /// Y = A⁻¹ B, its velocity rows (nv × n_s) and multiplier rows (m × n_s).
    y_x: DMatrix<f64>,
    y_mu: DMatrix<f64>,
    /// The lower Cholesky factor of W = I + Uᵀ Y_x (n_s × n_s).
    w: DMatrix<f64>,
    /// Bᵀ y, then W⁻¹ Bᵀ y (n_s).
    coefficients: DVector<f64>,
    /// One column of B on entry to a solve (nv); a unit effort's force.
    column: DVector<f64>,
    /// The multipliers of that solve (m).
    column_mu: DVector<f64>,
}

impl ServoRows {
    fn new(ws: &Workspace) -> Self {
        let joints: Vec<usize> = (ws.compiled.joint_drive.iter().enumerate())
            .filter(|(_, d)| matches!(d, Some(DriveKind::Command(c)) if c.is_servo()))
            .map(|(ji, _)| ji)
            .collect();
        let (ns, nv, m) = (joints.len(), ws.compiled.layout.nv, ws.lambda.len());
        ServoRows {
            joints,
            u: DMatrix::zeros(nv, ns),
            y_x: DMatrix::zeros(nv, ns),
            y_mu: DMatrix::zeros(m, ns),
            w: DMatrix::zeros(ns, ns),
            coefficients: DVector::zeros(ns),
            column: DVector::zeros(nv),
            column_mu: DVector::zeros(m),
        }
    }
}

/// W = L Lᵀ in place (lower triangle; W symmetric positive definite, the
/// strict upper triangle is not read).
fn cholesky_in_place(w: &mut DMatrix<f64>) {
    let n = w.nrows();
    for j in 0..n {
        let d = (w[(j, j)] - (0..j).map(|k| w[(j, k)] * w[(j, k)]).sum::<f64>()).sqrt();
        w[(j, j)] = d;
        for i in j + 1..n {
            let s: f64 = (0..j).map(|k| w[(i, k)] * w[(j, k)]).sum();
            w[(i, j)] = (w[(i, j)] - s) / d;
        }
    }
}

/// z ← (L Lᵀ)⁻¹ z with the lower factor of `cholesky_in_place`.
fn cholesky_solve(l: &DMatrix<f64>, z: &mut DVector<f64>) {
    let n = l.nrows();
    for i in 0..n {
        let s: f64 = (0..i).map(|k| l[(i, k)] * z[k]).sum();
        z[i] = (z[i] - s) / l[(i, i)];
    }
    for i in (0..n).rev() {
        let s: f64 = (i + 1..n).map(|k| l[(k, i)] * z[k]).sum();
        z[i] = (z[i] - s) / l[(i, i)];
    }
}

impl IterationMatrix {
    /// Sized like the workspace's mass matrices and constraint blocks.
    pub fn new(ws: &Workspace) -> Self {
        IterationMatrix {
            h_body: ws.mass_body.clone(),
            factors: ws.mass_factor.clone(),
            rotations: ws.bodies.iter().map(|b| b.rotation).collect(),
            z: ws.l_inv_gt.clone(),
            schur: ws.schur.clone(),
            servos: ServoRows::new(ws),
            step: f64::NAN,
        }
    }

    /// Build and factorise the matrix at the workspace's current kinematics,
    /// mass matrices and constraint Jacobians, for step h with β', γ'.
    pub fn factor(
        &mut self,
        model: &Model,
        commanded: &[Setpoint],
        ws: &mut Workspace,
        h: f64,
        beta_prime: f64,
        gamma_prime: f64,
    ) -> Result<(), NewtonReason> {
        let damping = model.effects.contains(Effect::ModalDamping);
        for (b, body) in model.bodies.iter().enumerate() {
            let hb = &mut self.h_body[b];
            hb.copy_from(&ws.mass_body[b]);
            if let Some(flex) = &body.flexible {
                let zeta = flex.modes.damping_ratio.filter(|_| damping).unwrap_or(0.0);
                for (i, w) in flex.omega.iter().enumerate() {
                    hb[(6 + i, 6 + i)] += (w * w + gamma_prime * 2.0 * zeta * w) / beta_prime;
                }
            }
            if !self.factors[b].factor(hb) {
                return Err(NewtonReason::IterationMatrix {
                    link: body.name.clone(),
                });
            }
            self.rotations[b] = ws.bodies[b].rotation;
        }
        // The Schur complement of the forward dynamics with Ĥ in place of M:
        // the workspace's factors, Z and S are lent out for the assembly and
        // swapped back (O(1), no copies); the workspace's Z and S are scratch
        // that every solve rebuilds. A dropped pivot here is counted in
        // `rank_deficient_evaluations` as in a forward evaluation.
        std::mem::swap(&mut ws.mass_factor, &mut self.factors);
        factor_schur(ws);
        std::mem::swap(&mut ws.mass_factor, &mut self.factors);
        std::mem::swap(&mut ws.l_inv_gt, &mut self.z);
        std::mem::swap(&mut ws.schur, &mut self.schur);
        if !self.servos.joints.is_empty() {
            self.factor_servos(model, commanded, ws, beta_prime, gamma_prime);
        }
        self.step = h;
        Ok(())
    }

    /// U at the workspace's kinematics and the servos' local slopes, then
    /// Y = A⁻¹ [U; 0] with the joint-row factorisation just built, and the
    /// Cholesky factor of W = I + Uᵀ Y_x.
    fn factor_servos(
        &mut self,
        model: &Model,
        commanded: &[Setpoint],
        ws: &mut Workspace,
        bp: f64,
        gp: f64,
    ) {
        let ns = self.servos.joints.len();
        for k in 0..ns {
            let ji = self.servos.joints[k];
            let joint = &model.joints[ji];
            let set = commanded[ji];
            let slope = match (
                ws.compiled.joint_drive[ji],
                joint_coordinate_at(model, ws, ji),
            ) {
                (Some(DriveKind::Command(drive)), Some((q, rate))) => {
                    let rotational = joint.kind != JointKind::Prismatic;
                    servo_slope(&drive, joint.limit.as_ref(), rotational, &set, q, rate)
                }
                _ => (0.0, 0.0),
            };
            let c = (slope.0 + gp * slope.1) / bp;
            // g_sᵀ: the generalized force of a unit effort, built in the
            // workspace's force vector lent out and swapped back.
            let axis = parent_axis(
                &frame_kinematics(model, &ws.bodies, &joint.parent),
                &ws.compiled.joint_basis[ji],
            );
            let rows = &mut self.servos.column;
            std::mem::swap(&mut ws.force, rows);
            ws.force.fill(0.0);
            apply_joint_effort(model, ws, ji, 1.0, &axis);
            std::mem::swap(&mut ws.force, rows);
            self.servos.u.column_mut(k).copy_from(rows);
            self.servos.u.column_mut(k).scale_mut(c.sqrt());
        }
        // The columns of Y, one joint-row solve each (b₂ = 0).
        // (The scratch vectors are moved out and back: no allocation.)
        let mut x = std::mem::take(&mut self.servos.column);
        let mut mu = std::mem::take(&mut self.servos.column_mu);
        for k in 0..ns {
            x.copy_from(&self.servos.u.column(k));
            self.solve_joint_rows(ws, &mut x, None, &mut mu);
            self.servos.y_x.column_mut(k).copy_from(&x);
            self.servos.y_mu.column_mut(k).copy_from(&mu);
        }
        self.servos.column = x;
        self.servos.column_mu = mu;
        let ServoRows { u, y_x, w, .. } = &mut self.servos;
        u.tr_mul_to(y_x, w);
        for i in 0..ns {
            w[(i, i)] += 1.0;
        }
        cholesky_in_place(w);
    }

    /// Whether constraint equation i is dropped as dependent in this matrix.
    pub fn is_dropped(&self, i: usize) -> bool {
        self.schur.is_dropped(i)
    }

    /// Solve [Ĥ + U Uᵀ  Gᵀ; G 0][x; μ] = [b₁; b₂]: `x` holds b₁ on entry
    /// and the solution on return, `mu` receives μ.
    pub fn solve(
        &mut self,
        ws: &Workspace,
        x: &mut DVector<f64>,
        b2: &DVector<f64>,
        mu: &mut DVector<f64>,
    ) {
        self.solve_joint_rows(ws, x, Some(b2), mu);
        if self.servos.joints.is_empty() {
            return;
        }
        // [x; μ] −= Y W⁻¹ Uᵀ x
        let ServoRows {
            u,
            y_x,
            y_mu,
            w,
            coefficients,
            ..
        } = &mut self.servos;
        u.tr_mul_to(x, coefficients);
        cholesky_solve(w, coefficients);
        x.gemv(-1.0, y_x, coefficients, 1.0);
        mu.gemv(-1.0, y_mu, coefficients, 1.0);
    }

    /// Solve [Ĥ Gᵀ; G 0][x; μ] = [b₁; b₂] (b₂ = 0 for `None`): `x` holds b₁
    /// on entry and the solution on return, `mu` receives μ.
    fn solve_joint_rows(
        &self,
        ws: &Workspace,
        x: &mut DVector<f64>,
        b2: Option<&DVector<f64>>,
        mu: &mut DVector<f64>,
    ) {
        // w = L⁻¹ Tᵀ b₁; Zᵀ w = G Ĥ⁻¹ b₁, then S μ = G Ĥ⁻¹ b₁ − b₂;
        // x = Ĥ⁻¹ (b₁ − Gᵀ μ) = T L⁻ᵀ (w − Z μ).
        let xs = x.as_mut_slice();
        for (b, f) in self.factors.iter().enumerate() {
            let (o, dof) = (ws.compiled.layout.v_offset[b], ws.compiled.layout.dof(b));
            f.forward_world(&self.rotations[b], &mut xs[o..o + dof]);
        }
        yt_times(ws, &self.z, x, mu);
        if let Some(b2) = b2 {
            *mu -= b2;
        }
        self.schur.solve_mut(mu);
        add_y_times(ws, &self.z, mu, -1.0, x);
        let xs = x.as_mut_slice();
        for (b, f) in self.factors.iter().enumerate() {
            let (o, dof) = (ws.compiled.layout.v_offset[b], ws.compiled.layout.dof(b));
            f.backward_world(&self.rotations[b], &mut xs[o..o + dof]);
        }
    }
}
