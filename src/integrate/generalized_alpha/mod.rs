//! The generalized-α method (Chung & Hulbert 1993) for the index-3 DAE of
//! the constrained equations of motion, in the form of Arnold & Brüls
//! ("Convergence of the generalized-α scheme for constrained mechanical
//! systems", Multibody Syst. Dyn. 18 (2007)), on the Lie group of the
//! positions (Brüls, Cardona & Arnold, Mech. Mach. Theory 48 (2012)): the
//! quaternions with body-frame angular velocity are updated through
//! `State::retract`. One step from t_n to t_{n+1} = t_n + h solves
//!
//!   M(q_{n+1}) v̇_{n+1} + Gᵀ(q_{n+1}) λ_{n+1} = f(q_{n+1}, v_{n+1}, t_{n+1})
//!   g(q_{n+1}, t_{n+1}) = 0
//!   q_{n+1} = q_n ⊕ Δq,  Δq = h v_n + h²(½ − β) a_n + h² β a_{n+1}
//!   v_{n+1} = v_n + h (1 − γ) a_n + h γ a_{n+1}
//!   (1 − α_m) a_{n+1} + α_m a_n = (1 − α_f) v̇_{n+1} + α_f v̇_n
//!
//! with a the algorithmic acceleration, by Newton's method on (Δq, λ): each
//! correction ΔΔq changes v̇ by β' ΔΔq and v by γ' ΔΔq (`Parameters`). The
//! position constraints hold at every step (index 3), so no Baumgarte terms
//! enter; the velocity constraint G v + ∂g/∂t = 0 is not enforced and
//! carries an O(h²) error unless `projection` removes it after the step.
//!
//! The iteration matrix is factorised only when needed: at the first step,
//! after the step size changes, when the observed contraction rate
//! ‖ΔΔq_k‖/‖ΔΔq_{k−1}‖ exceeded `SLOW_CONTRACTION` in the last step, and
//! when an iteration with the old matrix fails (the step is then retried
//! from its predictor with a fresh matrix, refactorised again after every
//! slowly contracting correction). A failure of that attempt is an error
//! naming the time interval, the reason, the iterations and the residuals.

mod iteration_matrix;
mod parameters;

use parameters::Parameters;

use nalgebra::DVector;

use crate::dynamics::saddle_point::{add_gt_times, mass_times};
use crate::dynamics::{
    forward, generalized_forces, update_constraints, update_kinematics_and_mass, DynamicsError,
    Loads, Stabilization, State, Workspace,
};
use crate::model::{Effect, Model};

use super::{IntegrateError, Integrator, IntegratorCounters, NewtonReason};
use iteration_matrix::IterationMatrix;

/// Newton stops when the estimated remaining error of the accelerations,
/// β' θ/(1 − θ)‖ΔΔq‖∞ (the contraction estimate of Hairer & Wanner, Solving
/// ODEs II, §IV.8, eq. 8.10; β'‖ΔΔq‖ alone after the first correction), is
/// below this fraction of ‖v̇_{n+1}‖∞ (at least 1 m/s²). The test is on the
/// accelerations because an unconverged residual acts as a force error of
/// M β' ‖ΔΔq‖ in every step: a tolerance on ΔΔq itself would let a
/// systematic acceleration error ∝ 1/h² through (measured on Andrews'
/// squeezer: an absolute 1e-11 on ΔΔq gave errors that grew as h fell).
const NEWTON_TOLERANCE: f64 = 1e-9;
/// Corrections this small relative to the positions (‖ΔΔq‖∞ ≤ this ·
/// (1 + ‖q‖∞)) are round-off: the iterate cannot get better.
const ROUND_OFF: f64 = 16.0 * f64::EPSILON;
/// The iterate is accepted as it is when ‖r_q‖∞ ≤ NEWTON_TOLERANCE ·
/// max(‖M v̇‖∞, ‖Gᵀλ‖∞, ‖f‖∞) and ‖g‖∞ ≤ this (m, rad): near singular
/// configurations the corrections stall at an amplified round-off level
/// while the residuals are already at theirs.
const CONSTRAINT_TOLERANCE: f64 = 1e-12;
/// Iterations per attempt.
const MAX_ITERATIONS: u32 = 20;
/// A contraction rate above this marks the iteration matrix as stale: it is
/// refactorised at the start of the next step.
const SLOW_CONTRACTION: f64 = 0.2;

/// Why one Newton attempt stopped without converging.
struct NewtonFailure {
    iterations: u32,
    /// ‖r_q‖∞ (N, N·m) and ‖g‖∞ (m, rad) at the last iterate.
    dynamic_residual: f64,
    constraint_residual: f64,
    reason: NewtonReason,
}

#[derive(Clone)]
pub struct GeneralizedAlpha {
    rho_infinity: f64,
    params: Parameters,
    matrix: IterationMatrix,
    /// Refactorise before the next step.
    stale: bool,
    /// a_n, v̇_n, λ_n are valid (false before the first step and after restart).
    started: bool,
    a: DVector<f64>,
    vdot: DVector<f64>,
    lambda: DVector<f64>,
    // The iterate of the current step.
    q_start: DVector<f64>,
    v_start: DVector<f64>,
    dq: DVector<f64>,
    vdot_new: DVector<f64>,
    lambda_new: DVector<f64>,
    /// Newton correction (right-hand side b₁ on entry to the solve).
    correction: DVector<f64>,
    residual: DVector<f64>,
    mu: DVector<f64>,
    neg_g: DVector<f64>,
    counters: IntegratorCounters,
}

impl GeneralizedAlpha {
    pub fn new(rho_infinity: f64, state: &State, ws: &Workspace) -> Self {
        let (nq, nv, m) = (state.q.len(), state.v.len(), ws.lambda.len());
        GeneralizedAlpha {
            rho_infinity,
            params: Parameters::from_rho_infinity(rho_infinity),
            matrix: IterationMatrix::new(ws),
            stale: true,
            started: false,
            a: DVector::zeros(nv),
            vdot: DVector::zeros(nv),
            lambda: DVector::zeros(m),
            q_start: DVector::zeros(nq),
            v_start: DVector::zeros(nv),
            dq: DVector::zeros(nv),
            vdot_new: DVector::zeros(nv),
            lambda_new: DVector::zeros(m),
            correction: DVector::zeros(nv),
            residual: DVector::zeros(nv),
            mu: DVector::zeros(m),
            neg_g: DVector::zeros(m),
            counters: IntegratorCounters::default(),
        }
    }

    /// a₀ = v̇₀ and λ₀ from the index-1 equations at the initial state.
    fn start(
        &mut self,
        model: &Model,
        state: &State,
        loads: &mut Loads<'_>,
        ws: &mut Workspace,
    ) -> Result<(), DynamicsError> {
        forward(model, state, loads, &Stabilization::None, ws)?;
        self.vdot.copy_from(&ws.vdot);
        self.a.copy_from(&ws.vdot);
        self.lambda.copy_from(&ws.lambda);
        self.started = true;
        Ok(())
    }

    /// The predictor: v̇_{n+1} = v̇_n, λ_{n+1} = λ_n, and Δq, v_{n+1} from
    /// the update formulas with the a_{n+1} that this v̇_{n+1} implies.
    fn predict(&mut self, state: &mut State, h: f64) {
        let Parameters {
            alpha_m,
            gamma,
            beta,
            ..
        } = self.params;
        self.vdot_new.copy_from(&self.vdot);
        self.lambda_new.copy_from(&self.lambda);
        // a_{n+1} = (v̇_n − α_m a_n)/(1 − α_m), kept in `correction` for now.
        let a_new = &mut self.correction;
        a_new.copy_from(&self.vdot);
        a_new.axpy(-alpha_m, &self.a, 1.0);
        *a_new /= 1.0 - alpha_m;
        self.dq.copy_from(&self.v_start);
        self.dq *= h;
        self.dq.axpy(h * h * (0.5 - beta), &self.a, 1.0);
        self.dq.axpy(h * h * beta, a_new, 1.0);
        state.v.copy_from(&self.v_start);
        state.v.axpy(h * (1.0 - gamma), &self.a, 1.0);
        state.v.axpy(h * gamma, a_new, 1.0);
    }

    /// One Newton attempt from the predictor; `fresh`: factorise the
    /// iteration matrix at the first iterate; the step h ends at t_new.
    /// Returns the largest contraction rate observed.
    fn newton(
        &mut self,
        model: &Model,
        state: &mut State,
        loads: &Loads<'_>,
        ws: &mut Workspace,
        (h, t_new): (f64, f64),
        fresh: bool,
    ) -> Result<f64, NewtonFailure> {
        let (bp, gp) = (self.params.beta_prime(h), self.params.gamma_prime(h));
        self.predict(state, h);
        state.t = t_new;
        let mut previous = f64::NAN;
        let mut slowest: f64 = 0.0;
        // Contraction rate of the last correction, and how many corrections
        // in a row grew.
        let mut rate: f64 = 0.0;
        let mut growing = 0;
        fn failure(
            iterations: u32,
            ws: &Workspace,
            r: &DVector<f64>,
            reason: NewtonReason,
        ) -> NewtonFailure {
            NewtonFailure {
                iterations,
                dynamic_residual: r.amax(),
                constraint_residual: ws.constraints.g.amax(),
                reason,
            }
        }
        for k in 0..MAX_ITERATIONS {
            state.q.copy_from(&self.q_start);
            state.retract(&ws.compiled.layout, &self.dq);
            if let Err(e) = update_kinematics_and_mass(model, state, ws) {
                return Err(failure(k, ws, &self.residual, e.into()));
            }
            generalized_forces(model, t_new, loads.lagged, loads.commanded, ws);
            update_constraints(model, t_new, ws);
            // r_q = M v̇ + Gᵀλ − f
            mass_times(ws, &self.vdot_new, &mut self.residual);
            self.correction.fill(0.0);
            add_gt_times(ws, &self.lambda_new, 1.0, &mut self.correction);
            let force_scale = (self.residual.amax())
                .max(self.correction.amax())
                .max(ws.force.amax());
            self.residual += &self.correction;
            self.residual -= &ws.force;
            if !self.residual.iter().all(|x| x.is_finite()) {
                let why = NewtonReason::ResidualNotFinite;
                return Err(failure(k, ws, &self.residual, why));
            }
            // The iterate already satisfies the equations (its corrections
            // may be round-off amplified by a nearly singular S).
            if k > 0
                && self.residual.amax() <= NEWTON_TOLERANCE * force_scale
                && ws.constraints.g.amax() <= CONSTRAINT_TOLERANCE
            {
                return Ok(slowest);
            }
            // A fresh attempt factorises at the first iterate, and again
            // after every slowly contracting correction (full Newton where
            // the frozen matrix is not good enough, e.g. close to a
            // singular configuration).
            let refactor = fresh && (k == 0 || rate > SLOW_CONTRACTION);
            if refactor {
                if let Err(e) = self.matrix.factor(model, loads.commanded, ws, h, bp, gp) {
                    return Err(failure(k, ws, &self.residual, e));
                }
                self.counters.factorizations += 1;
                // A contraction rate compares corrections of one matrix.
                previous = f64::NAN;
                rate = 0.0;
            }
            // b₁ = −r_q/β', b₂ = −g; ΔΔq = x, Δλ = β' μ.
            self.correction.copy_from(&self.residual);
            self.correction *= -1.0 / bp;
            self.neg_g.copy_from(&ws.constraints.g);
            self.neg_g *= -1.0;
            self.matrix
                .solve(ws, &mut self.correction, &self.neg_g, &mut self.mu);
            self.dq += &self.correction;
            state.v.axpy(gp, &self.correction, 1.0);
            self.vdot_new.axpy(bp, &self.correction, 1.0);
            self.lambda_new.axpy(bp, &self.mu, 1.0);
            // A dropped (dependent) equation carries no multiplier, as in the
            // forward dynamics: the λ it had from an earlier factorisation
            // with another drop pattern goes to the equations that imply it.
            for (i, l) in self.lambda_new.iter_mut().enumerate() {
                if self.matrix.is_dropped(i) {
                    *l = 0.0;
                }
            }
            self.counters.newton_iterations += 1;
            let norm = self.correction.amax();
            if !norm.is_finite() {
                let why = NewtonReason::CorrectionNotFinite;
                return Err(failure(k + 1, ws, &self.residual, why));
            }
            let tolerance = NEWTON_TOLERANCE * self.vdot_new.amax().max(1.0) / bp;
            let converged = if norm <= ROUND_OFF * (1.0 + state.q.amax()) {
                true
            } else if previous.is_nan() {
                norm <= tolerance
            } else {
                rate = norm / previous;
                slowest = slowest.max(rate);
                // Diverging: with a frozen matrix the step is retried fresh;
                // a fresh attempt gets a second chance, since one growing
                // correction follows a change of the drop pattern (a
                // multiplier handed to the equations that imply it).
                growing = if rate >= 1.0 { growing + 1 } else { 0 };
                if growing > usize::from(fresh) {
                    let why = NewtonReason::Diverges(rate);
                    return Err(failure(k + 1, ws, &self.residual, why));
                }
                rate < 1.0 && rate / (1.0 - rate) * norm <= tolerance
            };
            if converged {
                state.q.copy_from(&self.q_start);
                state.retract(&ws.compiled.layout, &self.dq);
                return Ok(slowest);
            }
            previous = norm;
        }
        let why = NewtonReason::NoConvergence(previous);
        Err(failure(MAX_ITERATIONS, ws, &self.residual, why))
    }
}

impl Integrator for GeneralizedAlpha {
    /// Baumgarte terms have no place in the index-3 formulation and are not
    /// applied (the scene loader rejects the combination); projection runs
    /// after the step as for every integrator.
    fn step(
        &mut self,
        model: &Model,
        _stabilization: &Stabilization,
        state: &mut State,
        loads: &mut Loads<'_>,
        ws: &mut Workspace,
        h: f64,
    ) -> Result<(), IntegrateError> {
        if !self.started {
            self.start(model, state, loads, ws)?;
        }
        let t_start = state.t;
        self.q_start.copy_from(&state.q);
        self.v_start.copy_from(&state.v);
        let mut fresh = self.stale || self.matrix.step != h;
        let slowest = loop {
            match self.newton(model, state, loads, ws, (h, t_start + h), fresh) {
                Ok(slowest) => break slowest,
                Err(_) if !fresh => {
                    self.counters.rejected += 1;
                    fresh = true;
                }
                Err(f) => {
                    state.q.copy_from(&self.q_start);
                    state.v.copy_from(&self.v_start);
                    state.t = t_start;
                    return Err(IntegrateError::Newton {
                        rho_infinity: self.rho_infinity,
                        t_start,
                        t_end: t_start + h,
                        reason: f.reason,
                        iterations: f.iterations,
                        dynamic_residual: f.dynamic_residual,
                        constraint_residual: f.constraint_residual,
                    });
                }
            }
        };
        self.stale = slowest > SLOW_CONTRACTION;
        // a_{n+1} from the converged v̇_{n+1}.
        let Parameters {
            alpha_m, alpha_f, ..
        } = self.params;
        self.a *= -alpha_m;
        self.a.axpy(alpha_f, &self.vdot, 1.0);
        self.a.axpy(1.0 - alpha_f, &self.vdot_new, 1.0);
        self.a /= 1.0 - alpha_m;
        std::mem::swap(&mut self.vdot, &mut self.vdot_new);
        std::mem::swap(&mut self.lambda, &mut self.lambda_new);
        if model.effects.contains(Effect::GeometricStiffening) {
            // The Newton iterations do not call `forward`: the lagged loads
            // of the next step are those of this converged one.
            loads.lagged.record(&self.vdot, &self.lambda);
        }
        self.counters.accepted += 1;
        self.counters.smallest_step = self.counters.smallest_step.min(h);
        Ok(())
    }

    fn boxed_clone(&self) -> Box<dyn Integrator> {
        Box::new(self.clone())
    }

    fn name(&self) -> &'static str {
        "generalized_alpha"
    }

    fn counters(&self) -> IntegratorCounters {
        self.counters
    }

    fn restart(&mut self) {
        self.started = false;
        self.stale = true;
    }
}
