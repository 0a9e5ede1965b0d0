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
//! K and C are the cheap analytic parts only: the modal stiffness diag ω²
//! and the modal damping diag 2ζω of every flexible link. Left out (the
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

use nalgebra::{DMatrix, DVector, Matrix3};

use super::super::NewtonReason;
use crate::dynamics::kkt::EnvelopeLdl;
use crate::dynamics::mass_matrix::BodyMassFactor;
use crate::dynamics::saddle_point::{add_y_times, factor_schur, yt_times};
use crate::dynamics::Workspace;
use crate::model::{Effect, Model};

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
    /// The step the matrix was built for (NaN: not built).
    pub step: f64,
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
            step: f64::NAN,
        }
    }

    /// Build and factorise the matrix at the workspace's current kinematics,
    /// mass matrices and constraint Jacobians, for step h with β', γ'.
    pub fn factor(
        &mut self,
        model: &Model,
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
        self.step = h;
        Ok(())
    }

    /// Whether constraint equation i is dropped as dependent in this matrix.
    pub fn is_dropped(&self, i: usize) -> bool {
        self.schur.is_dropped(i)
    }

    /// Solve [Ĥ Gᵀ; G 0][x; μ] = [b₁; b₂]: `x` holds b₁ on entry and the
    /// solution on return, `mu` receives μ.
    pub fn solve(
        &self,
        ws: &Workspace,
        x: &mut DVector<f64>,
        b2: &DVector<f64>,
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
        *mu -= b2;
        self.schur.solve_mut(mu);
        add_y_times(ws, &self.z, mu, -1.0, x);
        let xs = x.as_mut_slice();
        for (b, f) in self.factors.iter().enumerate() {
            let (o, dof) = (ws.compiled.layout.v_offset[b], ws.compiled.layout.dof(b));
            f.backward_world(&self.rotations[b], &mut xs[o..o + dof]);
        }
    }
}
