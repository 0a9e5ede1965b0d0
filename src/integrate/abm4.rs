//! Adams–Bashforth–Moulton predictor–corrector of order 4 in PECE mode
//! (Hairer, Nørsett & Wanner, Solving ODEs I, §III.1), started with RK4:
//!   P: x* = x_n + h/24 (55 f_n − 59 f_{n−1} + 37 f_{n−2} − 9 f_{n−3})
//!   E: f* = f(x*)
//!   C: x_{n+1} = x_n + h/24 (9 f* + 19 f_n − 5 f_{n−1} + f_{n−2})
//!   E: f_{n+1} = f(x_{n+1}) — evaluated at the start of the next step, on
//!      the state after stabilisation, so a projection never leaves a stale
//!      derivative in the history.
//! Two evaluations per step once started; the history restarts (with RK4)
//! after `restart()` (reset, discontinuous inputs).

use nalgebra::DVector;

use crate::dynamics::Loads;
use crate::dynamics::{Stabilization, State, Workspace};
use crate::model::Model;

use super::explicit_rk::{ButcherTableau, ExplicitRungeKutta};
use super::{derivative, IntegrateError, Integrator, IntegratorCounters};

#[derive(Clone)]
pub struct Abm4 {
    /// f_n, f_{n−1}, f_{n−2}, f_{n−3} (newest first), as (q̇, v̇).
    history_q: [DVector<f64>; 4],
    history_v: [DVector<f64>; 4],
    /// Valid entries in the history.
    filled: usize,
    starter: ExplicitRungeKutta,
    predicted: State,
    fq: DVector<f64>,
    fv: DVector<f64>,
    counters: IntegratorCounters,
}

impl Abm4 {
    pub fn new(nq: usize, nv: usize) -> Self {
        Abm4 {
            history_q: std::array::from_fn(|_| DVector::zeros(nq)),
            history_v: std::array::from_fn(|_| DVector::zeros(nv)),
            filled: 0,
            starter: ExplicitRungeKutta::new("rk4", ButcherTableau::rk4(), nq, nv),
            predicted: State {
                t: 0.0,
                q: DVector::zeros(nq),
                v: DVector::zeros(nv),
            },
            fq: DVector::zeros(nq),
            fv: DVector::zeros(nv),
            counters: IntegratorCounters::default(),
        }
    }
}

impl Integrator for Abm4 {
    fn step(
        &mut self,
        model: &Model,
        stabilization: &Stabilization,
        state: &mut State,
        loads: &mut Loads<'_>,
        ws: &mut Workspace,
        h: f64,
    ) -> Result<(), IntegrateError> {
        // f_n at the current (stabilised) state, pushed onto the history.
        self.history_q.rotate_right(1);
        self.history_v.rotate_right(1);
        let (hq, hv) = (&mut self.history_q[0], &mut self.history_v[0]);
        derivative(model, stabilization, state, loads, ws, hq, hv)?;
        self.filled = (self.filled + 1).min(4);
        self.counters.accepted += 1;
        if self.filled < 4 {
            return self.starter.step(model, stabilization, state, loads, ws, h);
        }
        let (fq, fv) = (&self.history_q, &self.history_v);
        let p = &mut self.predicted;
        p.t = state.t + h;
        p.q.copy_from(&state.q);
        p.v.copy_from(&state.v);
        for (w, k) in [(55.0, 0), (-59.0, 1), (37.0, 2), (-9.0, 3)] {
            p.q.axpy(h * w / 24.0, &fq[k], 1.0);
            p.v.axpy(h * w / 24.0, &fv[k], 1.0);
        }
        derivative(
            model,
            stabilization,
            &self.predicted,
            loads,
            ws,
            &mut self.fq,
            &mut self.fv,
        )?;
        state.q.axpy(h * 9.0 / 24.0, &self.fq, 1.0);
        state.v.axpy(h * 9.0 / 24.0, &self.fv, 1.0);
        for (w, k) in [(19.0, 0), (-5.0, 1), (1.0, 2)] {
            state.q.axpy(h * w / 24.0, &self.history_q[k], 1.0);
            state.v.axpy(h * w / 24.0, &self.history_v[k], 1.0);
        }
        state.t += h;
        state.normalize_quaternions(&ws.compiled.layout);
        Ok(())
    }

    fn boxed_clone(&self) -> Box<dyn Integrator> {
        Box::new(self.clone())
    }

    fn name(&self) -> &'static str {
        "abm4"
    }

    fn counters(&self) -> IntegratorCounters {
        self.counters
    }

    fn restart(&mut self) {
        self.filled = 0;
    }
}
