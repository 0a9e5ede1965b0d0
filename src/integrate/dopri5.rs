//! Dormand–Prince 5(4) with error control and dense output (Hairer, Nørsett
//! & Wanner, Solving ODEs I, §II.4–6, Table 5.2): the 5th-order solution is
//! propagated (local extrapolation), the embedded 4th-order one estimates the
//! error, err = RMS_i (x5_i − x4_i)/(tol (1 + max(|x_i|, |x5_i|))), and the
//! step is accepted when err ≤ 1, then h ← h·min(5, max(0.2, 0.9 err^(−1/5))),
//! at most `max_step`. The 7th stage is the first of the next step (FSAL).
//!
//! The method integrates its own state with steps of its own size (the
//! first one `solver.step`); `step(h)` returns the state h later by the
//! continuous extension (`dopri5_dense`), so the output instants never
//! shorten a step. With `projection` the internal state is projected after
//! every accepted step (and its first stage re-evaluated there); the
//! interpolated output copy is projected by the simulation as for every
//! integrator.

use nalgebra::DVector;

use crate::dynamics::Loads;
use crate::dynamics::{Stabilization, State, Workspace};
use crate::model::Model;

use super::dopri5_dense::DenseStep;
use super::projection::{project_evaluated_velocities, project_positions};
use super::{derivative, IntegrateError, Integrator, IntegratorCounters};

const C: [f64; 7] = [0.0, 1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0, 1.0, 1.0];
const A: [[f64; 6]; 7] = [
    [0.0; 6],
    [1.0 / 5.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0],
    [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0],
    [
        19372.0 / 6561.0,
        -25360.0 / 2187.0,
        64448.0 / 6561.0,
        -212.0 / 729.0,
        0.0,
        0.0,
    ],
    [
        9017.0 / 3168.0,
        -355.0 / 33.0,
        46732.0 / 5247.0,
        49.0 / 176.0,
        -5103.0 / 18656.0,
        0.0,
    ],
    [
        35.0 / 384.0,
        0.0,
        500.0 / 1113.0,
        125.0 / 192.0,
        -2187.0 / 6784.0,
        11.0 / 84.0,
    ],
];
/// b − b̂: 5th-order minus embedded 4th-order weights.
const E: [f64; 7] = [
    71.0 / 57600.0,
    0.0,
    -71.0 / 16695.0,
    71.0 / 1920.0,
    -17253.0 / 339200.0,
    22.0 / 525.0,
    -1.0 / 40.0,
];

/// Steps below this fraction of the first step mean the problem cannot be
/// resolved at the tolerance.
const MIN_STEP_FRACTION: f64 = 1e-12;

/// At most this many accepted internal steps per `step` call (one output
/// step): the work between two reads of the run's stop flag stays bounded
/// (a few seconds) even when the step size collapses towards
/// `MIN_STEP_FRACTION` of the first step. A problem that needs more is too
/// stiff for an explicit method at this tolerance.
const MAX_INTERNAL_STEPS: u64 = 100_000;

#[derive(Clone)]
pub struct Dopri5 {
    tolerance: f64,
    /// Largest internal step, s (Hairer's hmax).
    max_step: f64,
    kq: Vec<DVector<f64>>,
    kv: Vec<DVector<f64>>,
    stage: State,
    /// The integrated state, at the end of the last accepted step.
    current: State,
    /// The continuous extension of the last accepted step, which started
    /// at `step_start` with size `step_size`.
    dense_q: DenseStep,
    dense_v: DenseStep,
    step_start: f64,
    step_size: f64,
    /// `current` and k₁ are valid (false before the first step and after
    /// restart: the next call starts from the state it is given).
    started: bool,
    /// Internal step size to try next (0 = not started: use the first step).
    h_next: f64,
    first_step: f64,
    counters: IntegratorCounters,
}

impl Dopri5 {
    pub fn new(tolerance: f64, max_step: f64, nq: usize, nv: usize) -> Self {
        let zero = State {
            t: 0.0,
            q: DVector::zeros(nq),
            v: DVector::zeros(nv),
        };
        Dopri5 {
            tolerance,
            max_step,
            kq: vec![DVector::zeros(nq); 7],
            kv: vec![DVector::zeros(nv); 7],
            stage: zero.clone(),
            current: zero,
            dense_q: DenseStep::new(nq),
            dense_v: DenseStep::new(nv),
            step_start: 0.0,
            step_size: 0.0,
            started: false,
            h_next: 0.0,
            first_step: 0.0,
            counters: IntegratorCounters::default(),
        }
    }

    /// Stage i's state x + h Σ_j a_ij k_j into `self.stage`.
    fn stage_state(&mut self, i: usize, h: f64) {
        let x = &self.current;
        self.stage.t = x.t + C[i] * h;
        self.stage.q.copy_from(&x.q);
        self.stage.v.copy_from(&x.v);
        for (j, a) in A[i].iter().enumerate().take(i) {
            if *a != 0.0 {
                self.stage.q.axpy(h * a, &self.kq[j], 1.0);
                self.stage.v.axpy(h * a, &self.kv[j], 1.0);
            }
        }
    }

    /// RMS of the scaled error estimate h Σ_i e_i k_i of the step to `self.stage`.
    fn error_norm(&self, h: f64) -> f64 {
        let x = &self.current;
        let mut sum = 0.0;
        let n = x.q.len() + x.v.len();
        let mut add = |x0: f64, x1: f64, k: &dyn Fn(usize) -> f64| {
            let err: f64 = (0..7).map(|i| E[i] * k(i)).sum::<f64>() * h;
            let scale = self.tolerance * (1.0 + x0.abs().max(x1.abs()));
            sum += (err / scale).powi(2);
        };
        for r in 0..x.q.len() {
            add(x.q[r], self.stage.q[r], &|i| self.kq[i][r]);
        }
        for r in 0..x.v.len() {
            add(x.v[r], self.stage.v[r], &|i| self.kv[i][r]);
        }
        (sum / n as f64).sqrt()
    }

    /// One accepted internal step from `current` (rejected tries repeat it
    /// with a smaller h); the continuous extension is kept for `step`.
    fn advance(
        &mut self,
        model: &Model,
        stabilization: &Stabilization,
        loads: &mut Loads<'_>,
        ws: &mut Workspace,
    ) -> Result<(), IntegrateError> {
        let mut h = self.h_next.min(self.max_step);
        loop {
            for i in 1..7 {
                self.stage_state(i, h);
                let (kq, kv) = (&mut self.kq[i], &mut self.kv[i]);
                derivative(model, stabilization, &self.stage, loads, ws, kq, kv)?;
            }
            // self.stage now holds the 5th-order solution (row 7 of A = B).
            let err = self.error_norm(h);
            let factor = if err > 0.0 {
                (0.9 * err.powf(-0.2)).clamp(0.2, 5.0)
            } else {
                5.0
            };
            if err <= 1.0 {
                self.dense_q
                    .build(&self.current.q, &self.stage.q, &self.kq, h);
                self.dense_v
                    .build(&self.current.v, &self.stage.v, &self.kv, h);
                self.step_start = self.current.t;
                self.step_size = h;
                self.current.q.copy_from(&self.stage.q);
                self.current.v.copy_from(&self.stage.v);
                self.current.t += h;
                self.current.normalize_quaternions(&ws.compiled.layout);
                self.counters.accepted += 1;
                self.counters.smallest_step = self.counters.smallest_step.min(h);
                self.h_next = h * factor;
                return self.start_next_step(model, stabilization, loads, ws);
            }
            self.counters.rejected += 1;
            h *= factor;
            if h < MIN_STEP_FRACTION * self.first_step {
                return Err(IntegrateError::Dopri5StepUnderflow {
                    tolerance: self.tolerance,
                    step: h,
                    t: self.current.t,
                });
            }
        }
    }

    /// k₁ of the next step: the FSAL stage, or, when the state was just
    /// projected, a fresh evaluation there.
    fn start_next_step(
        &mut self,
        model: &Model,
        stabilization: &Stabilization,
        loads: &mut Loads<'_>,
        ws: &mut Workspace,
    ) -> Result<(), IntegrateError> {
        if let Stabilization::Projection {
            tolerance,
            max_iterations,
        } = *stabilization
        {
            project_positions(model, &mut self.current, ws, tolerance, max_iterations)?;
            project_evaluated_velocities(&mut self.current, ws);
            let (kq, kv) = (&mut self.kq[0], &mut self.kv[0]);
            return derivative(model, stabilization, &self.current, loads, ws, kq, kv);
        }
        let (k0, k6) = (self.kq.split_at_mut(6), self.kv.split_at_mut(6));
        k0.0[0].copy_from(&k0.1[0]);
        k6.0[0].copy_from(&k6.1[0]);
        Ok(())
    }
}

impl Integrator for Dopri5 {
    /// The state at `state.t + h`: internal steps until one covers that
    /// time, then the continuous extension there (quaternions renormalised).
    fn step(
        &mut self,
        model: &Model,
        stabilization: &Stabilization,
        state: &mut State,
        loads: &mut Loads<'_>,
        ws: &mut Workspace,
        h: f64,
    ) -> Result<(), IntegrateError> {
        let t_out = state.t + h;
        if !self.started {
            self.current.t = state.t;
            self.current.q.copy_from(&state.q);
            self.current.v.copy_from(&state.v);
            self.step_start = state.t;
            self.step_size = 0.0;
            if self.h_next == 0.0 {
                self.first_step = h;
                self.h_next = h;
            }
            let (kq, kv) = (&mut self.kq[0], &mut self.kv[0]);
            derivative(model, stabilization, &self.current, loads, ws, kq, kv)?;
            self.started = true;
        }
        let mut taken = 0u64;
        while self.current.t < t_out - 1e-12 * h {
            if taken == MAX_INTERNAL_STEPS {
                return Err(IntegrateError::Dopri5WorkLimit {
                    tolerance: self.tolerance,
                    steps: taken,
                    t: self.current.t,
                    t_out,
                });
            }
            self.advance(model, stabilization, loads, ws)?;
            taken += 1;
        }
        let theta = if self.step_size > 0.0 {
            ((t_out - self.step_start) / self.step_size).clamp(0.0, 1.0)
        } else {
            0.0
        };
        self.dense_q.evaluate(theta, &mut state.q);
        self.dense_v.evaluate(theta, &mut state.v);
        state.t = t_out;
        state.normalize_quaternions(&ws.compiled.layout);
        Ok(())
    }

    fn boxed_clone(&self) -> Box<dyn Integrator> {
        Box::new(self.clone())
    }

    fn name(&self) -> &'static str {
        "dopri5"
    }

    fn counters(&self) -> IntegratorCounters {
        self.counters
    }

    /// Start again from the state of the next call (its step size guess is
    /// kept).
    fn restart(&mut self) {
        self.started = false;
    }

    fn inputs_changed(&mut self) {
        self.started = false;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The tableau's consistency conditions: Σ_j a_ij = c_i, Σ b = 1 (b =
    /// the last row of A, FSAL), Σ e = 0.
    #[test]
    fn tableau_is_consistent() {
        const B: [f64; 6] = [
            35.0 / 384.0,
            0.0,
            500.0 / 1113.0,
            125.0 / 192.0,
            -2187.0 / 6784.0,
            11.0 / 84.0,
        ];
        assert_eq!(A[6], B);
        for i in 0..7 {
            let row: f64 = A[i].iter().sum();
            assert!((row - C[i]).abs() < 1e-15, "row {i}");
        }
        assert!((B.iter().sum::<f64>() - 1.0).abs() < 1e-15);
        assert!(E.iter().sum::<f64>().abs() < 1e-15);
    }
}
