//! Explicit Runge–Kutta methods given by their Butcher tableau (Hairer,
//! Nørsett & Wanner, Solving ODEs I, §II.1):
//!   k_i = f(t + c_i h, x + h Σ_j a_ij k_j),  x_{n+1} = x_n + h Σ_i b_i k_i.
//! Quaternion components are integrated as plain coordinates and renormalised
//! after the step (a projection that keeps the order of the method).

use nalgebra::DVector;

use crate::dynamics::Loads;
use crate::dynamics::{Stabilization, State, Workspace};
use crate::model::Model;

use super::{derivative, IntegrateError, Integrator};

#[derive(Debug, Clone, PartialEq)]
pub struct ButcherTableau {
    pub a: Vec<Vec<f64>>,
    pub b: Vec<f64>,
    pub c: Vec<f64>,
}

impl ButcherTableau {
    /// x_{n+1} = x_n + h f(x_n, t_n), order 1.
    pub fn explicit_euler() -> Self {
        ButcherTableau {
            a: vec![vec![]],
            b: vec![1.0],
            c: vec![0.0],
        }
    }

    /// The classical fourth-order Runge–Kutta method.
    pub fn rk4() -> Self {
        ButcherTableau {
            a: vec![vec![], vec![0.5], vec![0.0, 0.5], vec![0.0, 0.0, 1.0]],
            b: vec![1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0],
            c: vec![0.0, 0.5, 0.5, 1.0],
        }
    }

    pub fn stages(&self) -> usize {
        self.b.len()
    }
}

#[derive(Clone)]
pub struct ExplicitRungeKutta {
    name: &'static str,
    tableau: ButcherTableau,
    kq: Vec<DVector<f64>>,
    kv: Vec<DVector<f64>>,
    stage: State,
}

impl ExplicitRungeKutta {
    pub fn new(name: &'static str, tableau: ButcherTableau, nq: usize, nv: usize) -> Self {
        let s = tableau.stages();
        ExplicitRungeKutta {
            name,
            kq: vec![DVector::zeros(nq); s],
            kv: vec![DVector::zeros(nv); s],
            stage: State {
                t: 0.0,
                q: DVector::zeros(nq),
                v: DVector::zeros(nv),
            },
            tableau,
        }
    }
}

impl Integrator for ExplicitRungeKutta {
    fn step(
        &mut self,
        model: &Model,
        stabilization: &Stabilization,
        state: &mut State,
        loads: &mut Loads<'_>,
        ws: &mut Workspace,
        h: f64,
    ) -> Result<(), IntegrateError> {
        let tab = &self.tableau;
        for i in 0..tab.stages() {
            self.stage.t = state.t + tab.c[i] * h;
            self.stage.q.copy_from(&state.q);
            self.stage.v.copy_from(&state.v);
            for (j, a) in tab.a[i].iter().enumerate() {
                if *a != 0.0 {
                    self.stage.q.axpy(h * a, &self.kq[j], 1.0);
                    self.stage.v.axpy(h * a, &self.kv[j], 1.0);
                }
            }
            derivative(
                model,
                stabilization,
                &self.stage,
                loads,
                ws,
                &mut self.kq[i],
                &mut self.kv[i],
            )?;
        }
        for (i, b) in tab.b.iter().enumerate() {
            state.q.axpy(h * b, &self.kq[i], 1.0);
            state.v.axpy(h * b, &self.kv[i], 1.0);
        }
        state.t += h;
        state.normalize_quaternions(&ws.compiled.layout);
        Ok(())
    }

    fn boxed_clone(&self) -> Box<dyn Integrator> {
        Box::new(self.clone())
    }

    fn name(&self) -> &'static str {
        self.name
    }
}
