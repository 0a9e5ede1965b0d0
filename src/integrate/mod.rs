//! Time integration of the stabilised equations of motion (docs/theory.md §5–6).
//!
//! Every integrator implements `Integrator::step`, advancing a `State` by one
//! step through `dynamics::forward` evaluations; stabilisation by projection
//! runs after the step (`projection`), Baumgarte inside every evaluation.

mod abm4;
mod dopri5;
mod dopri5_dense;
mod error;
mod explicit_rk;
mod generalized_alpha;
pub mod projection;

pub use abm4::Abm4;
pub use dopri5::Dopri5;
pub use error::{IntegrateError, NewtonReason};
pub use explicit_rk::{ButcherTableau, ExplicitRungeKutta};
pub use generalized_alpha::GeneralizedAlpha;

use nalgebra::DVector;

use crate::dynamics::Loads;
use crate::dynamics::{forward_accelerations, position_rates, Stabilization, State, Workspace};
use crate::model::Model;

/// The integrators of docs/interface.md §2 `solver.integrator`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Method {
    ExplicitEuler,
    Rk4,
    /// Adaptive Dormand–Prince 5(4) with relative and absolute `tolerance`,
    /// internal steps at most `max_step` (s; infinite from a scene), dense
    /// output at the simulation's steps.
    Dopri5 {
        tolerance: f64,
        max_step: f64,
    },
    /// Adams–Bashforth–Moulton 4 (PECE), started with RK4.
    Abm4,
    /// Generalized-α (Chung–Hulbert) on the index-3 DAE (Arnold–Brüls,
    /// Lie-group form), with spectral radius `rho_infinity` at h ω → ∞.
    GeneralizedAlpha {
        rho_infinity: f64,
    },
}

impl Method {
    pub fn as_str(self) -> &'static str {
        match self {
            Method::ExplicitEuler => "explicit_euler",
            Method::Rk4 => "rk4",
            Method::Dopri5 { .. } => "dopri5",
            Method::Abm4 => "abm4",
            Method::GeneralizedAlpha { .. } => "generalized_alpha",
        }
    }

    /// Stability limit h·ω_max of a fixed-step method (Hairer & Wanner,
    /// Solving ODEs II, §IV.2 and §V.1): RK4's stability region reaches 2√2
    /// along the imaginary axis (undamped modes); explicit Euler's reaches 2
    /// along the negative real axis only (on an undamped mode it grows at
    /// every step size); ABM4 (PECE) reaches about 1.2 on the imaginary axis.
    /// `None` for dopri5, whose error control keeps its steps stable, and for
    /// generalized-α, which is unconditionally stable (A-stable, with
    /// dissipation set by ρ∞).
    pub fn stability_limit(self) -> Option<f64> {
        match self {
            Method::ExplicitEuler => Some(2.0),
            Method::Rk4 => Some(2.0 * std::f64::consts::SQRT_2),
            Method::Abm4 => Some(1.2),
            Method::Dopri5 { .. } | Method::GeneralizedAlpha { .. } => None,
        }
    }
}

/// One integration method behind one interface (fixed-step, adaptive,
/// multistep and implicit methods share it).
///
/// An integrator carries its step history (ABM4's past derivatives,
/// dopri5's last step, continuous extension and step-size controller,
/// generalized-α's a, v̇, λ and iteration matrix) and its counters: it is
/// part of `sim::State`, and a clone (`boxed_clone`) continues exactly as
/// the original would.
pub trait Integrator {
    /// Advance `state` by h (the method may take smaller internal steps);
    /// every evaluation reads the commanded setpoints of `loads` and feeds
    /// its lagged loads (`geometric_stiffening`).
    fn step(
        &mut self,
        model: &Model,
        stabilization: &Stabilization,
        state: &mut State,
        loads: &mut Loads<'_>,
        ws: &mut Workspace,
        h: f64,
    ) -> Result<(), IntegrateError>;

    /// A copy with the same history (a snapshot of the run).
    fn boxed_clone(&self) -> Box<dyn Integrator>;

    fn name(&self) -> &'static str;

    /// Step statistics (internal steps of adaptive methods).
    fn counters(&self) -> IntegratorCounters {
        IntegratorCounters::default()
    }

    /// Forget step history (after a reset or a discontinuous input).
    fn restart(&mut self) {}

    /// An input (a commanded effort) changed between steps. Methods that
    /// integrate ahead of the returned state (dopri5's internal steps may
    /// extend past it) restart from the returned state so that the new
    /// input acts from now on; the others need nothing.
    fn inputs_changed(&mut self) {}
}

impl Clone for Box<dyn Integrator> {
    fn clone(&self) -> Self {
        self.boxed_clone()
    }
}

impl std::fmt::Debug for dyn Integrator {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// Internal step statistics of an integrator.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IntegratorCounters {
    pub accepted: u64,
    pub rejected: u64,
    /// s; infinite before the first step.
    pub smallest_step: f64,
    /// Newton iterations (implicit methods).
    pub newton_iterations: u64,
    /// Factorisations of the iteration matrix (implicit methods).
    pub factorizations: u64,
}

impl Default for IntegratorCounters {
    fn default() -> Self {
        IntegratorCounters {
            accepted: 0,
            rejected: 0,
            smallest_step: f64::INFINITY,
            newton_iterations: 0,
            factorizations: 0,
        }
    }
}

/// The integrator for a method, sized for the model's state and workspace.
pub fn integrator_for(method: Method, state: &State, ws: &Workspace) -> Box<dyn Integrator> {
    let (nq, nv) = (state.q.len(), state.v.len());
    let name = method.as_str();
    match method {
        Method::ExplicitEuler => Box::new(ExplicitRungeKutta::new(
            name,
            ButcherTableau::explicit_euler(),
            nq,
            nv,
        )),
        Method::Rk4 => Box::new(ExplicitRungeKutta::new(name, ButcherTableau::rk4(), nq, nv)),
        Method::Dopri5 {
            tolerance,
            max_step,
        } => Box::new(Dopri5::new(tolerance, max_step, nq, nv)),
        Method::Abm4 => Box::new(Abm4::new(nq, nv)),
        Method::GeneralizedAlpha { rho_infinity } => {
            Box::new(GeneralizedAlpha::new(rho_infinity, state, ws))
        }
    }
}

/// ẋ = (q̇, v̇) at `state`: one evaluation of the equations of motion.
pub fn derivative(
    model: &Model,
    stabilization: &Stabilization,
    state: &State,
    loads: &mut Loads<'_>,
    ws: &mut Workspace,
    qdot: &mut DVector<f64>,
    vdot: &mut DVector<f64>,
) -> Result<(), IntegrateError> {
    forward_accelerations(model, state, loads, stabilization, ws)?;
    position_rates(&ws.compiled.layout, &state.q, &state.v, qdot);
    vdot.copy_from(&ws.vdot);
    Ok(())
}
