//! The step pipeline and the run loop: integrate → stabilise → monitor,
//! with divergence detection that says when, what and why.

pub mod advisor;
mod controls;
mod divergence;
mod error;
mod friction;
mod initial;
mod joint_tracking;
mod snapshot;
mod state;

pub use controls::Controls;
pub use divergence::{stability_estimate, StabilityEstimate};
pub use error::SimError;
pub use initial::{assemble_initial_state, FloatingStart, InitialConditions, PlanarStart};
use joint_tracking::JointTracking;
pub use joint_tracking::LimitExcursion;
pub use snapshot::{snapshot, DeformationSample, JointSample, LinkPose, ResidualSample, Snapshot};
pub use state::State;

use std::sync::Arc;

use crate::dynamics::energy::energy;
use crate::dynamics::frequency::highest_frequency;
use crate::dynamics::geometric_stiffening::LaggedLoads;
use crate::dynamics::servo::Setpoint;
use crate::dynamics::{
    forward_observing, update_kinematics_and_constraint_values, update_kinematics_and_constraints,
    update_kinematics_and_mass, Compiled, DynamicsError, Loads, Stabilization, Workspace,
};
use crate::integrate::projection::project;
use crate::integrate::{integrator_for, Method};
use crate::model::Model;

/// Resolved solver settings (scene `solver`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SolverConfig {
    pub method: Method,
    /// s
    pub step: f64,
    pub stabilization: Stabilization,
}

/// Quantities tracked over a run (for the summary and the status topic).
#[derive(Debug, Clone, PartialEq)]
pub struct RunStats {
    pub steps: u64,
    pub residual_position_max: f64,
    pub residual_velocity_max: f64,
    pub energy_initial: f64,
    pub energy_max_drift: f64,
    /// Per flexible body (in body order): max |tip displacement| so far.
    pub max_tip_displacement: Vec<f64>,
    /// Gauss–Newton iterations of the last position projection.
    pub projection_iterations: u32,
    /// The first step after which the constraint equations were found
    /// rank-deficient (redundant or singular), if any.
    pub rank_deficiency: Option<RankDeficiency>,
    /// Joints found outside their URDF limits (first time each).
    pub limit_excursions: Vec<LimitExcursion>,
}

/// Where a rank-deficient constraint set was first met.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RankDeficiency {
    /// Time and step at the end of the step in which it was met (step 0:
    /// the initial state).
    pub time: f64,
    pub step: u64,
    /// Dependent equations dropped there.
    pub dependent: usize,
}

pub struct Simulation {
    pub model: Model,
    /// The model's topology and solver path, built once (`dynamics::Compiled`).
    pub compiled: Arc<Compiled>,
    /// The setpoint of each joint from the controls of the last step or
    /// observation, handed to the force stage (`dynamics::Loads`); a change
    /// is a discontinuous input for the integrator.
    pub commanded: Vec<Setpoint>,
    pub config: SolverConfig,
    /// Everything that evolves (a clone is a snapshot: see `State`).
    pub state: State,
    pub ws: Workspace,
    pub stats: RunStats,
    /// Joint coordinates followed over the run (unwrapped angles, for the
    /// outputs; the trajectory does not depend on them).
    joints: JointTracking,
    /// The state the run started from (for reset).
    initial_state: State,
    /// ω_max of the jointed system at the initial state, rad/s
    /// (`dynamics::frequency`).
    highest_frequency: Option<f64>,
    /// Warnings of the initial assembly (requested joint rates that the
    /// constraints do not allow), for stderr and the summary.
    pub initial_warnings: Vec<String>,
}

/// Why a run stopped early: the message says when, which quantity and the likely cause.
#[derive(Debug, Clone, PartialEq)]
pub struct Divergence {
    pub time: f64,
    pub step: u64,
    pub message: String,
}

impl Simulation {
    /// Build the workspace, assemble consistent initial conditions and
    /// evaluate the initial energy.
    pub fn new(
        model: Model,
        config: SolverConfig,
        initial: &InitialConditions,
    ) -> Result<Self, SimError> {
        let (dynamics, initial_warnings) = assemble_initial_state(&model, initial)?;
        let compiled = Arc::new(Compiled::new(&model));
        let mut ws = Workspace::new(&model, &compiled);
        // The integrator's buffers take only their sizes from here; its
        // history starts at the first step.
        let integrator = integrator_for(config.method, &dynamics, &ws);
        let mut state = State {
            lagged_loads: LaggedLoads::new(dynamics.v.len(), ws.lambda.len()),
            dynamics,
            steps: 0,
            friction: ws.blocks.iter().map(|b| b.friction).collect(),
            integrator,
        };
        let commanded = vec![Setpoint::default(); model.joints.len()];
        friction::update_modes(&model, &mut state, &commanded, &mut ws)?;
        let highest_frequency = highest_frequency(&model, &state.dynamics, &mut ws)?;
        update_kinematics_and_mass(&model, &state.dynamics, &mut ws)?;
        let e0 = energy(&model, &state.dynamics, &ws).total();
        let nflex = model.bodies.iter().filter(|b| b.flexible.is_some()).count();
        let joints = JointTracking::new(&model, &ws, initial);
        let mut sim = Simulation {
            stats: RunStats {
                steps: 0,
                residual_position_max: 0.0,
                residual_velocity_max: 0.0,
                energy_initial: e0,
                energy_max_drift: 0.0,
                max_tip_displacement: vec![0.0; nflex],
                projection_iterations: 0,
                rank_deficiency: None,
                limit_excursions: Vec::new(),
            },
            initial_state: state.clone(),
            highest_frequency,
            initial_warnings,
            model,
            compiled,
            commanded,
            config,
            state,
            ws,
            joints,
        };
        let e = sim.monitor(false)?;
        if let Some(message) = divergence::check_energy(e) {
            return Err(SimError::Diverged(sim.divergence(message)));
        }
        sim.observe(&Controls::NONE).map_err(SimError::Diverged)?;
        sim.note_rank_deficiency();
        // Observing reads the lagged loads and the initial evaluations may
        // have fed them: the run starts from none, as `initial_state` has.
        sim.state.lagged_loads.clear();
        Ok(sim)
    }

    /// The explicit step limit against the chosen step, from the highest
    /// natural frequency of the system at the start.
    pub fn stability_estimate(&self) -> Option<StabilityEstimate> {
        stability_estimate(
            &self.model,
            self.config.method,
            self.config.step,
            self.highest_frequency,
        )
    }

    /// ω_max of the jointed system at the initial state, rad/s.
    pub fn highest_frequency(&self) -> Option<f64> {
        self.highest_frequency
    }

    /// Internal step statistics of the integrator (adaptive methods).
    pub fn integrator_counters(&self) -> crate::integrate::IntegratorCounters {
        self.state.integrator.counters()
    }

    pub fn time(&self) -> f64 {
        self.state.dynamics.t
    }

    /// Continue from `snapshot` (a clone of `state` taken earlier in this
    /// run): the run then repeats bit for bit what followed it. The
    /// statistics go on from where they are, except the step count.
    pub fn restore(&mut self, snapshot: &State) {
        self.state = snapshot.clone();
        self.stats.steps = self.state.steps;
    }

    /// Back to the assembled initial state (statistics restart too).
    pub fn reset(&mut self) {
        self.state = self.initial_state.clone();
        self.stats.steps = 0;
        self.stats.residual_position_max = 0.0;
        self.stats.residual_velocity_max = 0.0;
        self.stats.energy_max_drift = 0.0;
        self.stats.max_tip_displacement.fill(0.0);
        self.stats.rank_deficiency = None;
        self.stats.limit_excursions.clear();
        self.ws.rank_deficient_evaluations = 0;
        self.joints.reset();
    }

    /// Take the commands of `controls` as the setpoints the force stage
    /// reads; a changed value is a discontinuous input for the integrator.
    fn apply_controls(&mut self, controls: &Controls) {
        for (joint, held) in self.commanded.iter_mut().enumerate() {
            let set = controls.setpoint(joint);
            if *held != set {
                *held = set;
                self.state.integrator.inputs_changed();
            }
        }
    }

    /// One step under `controls`: integrate, stabilise (projection), monitor.
    pub fn step(&mut self, controls: &Controls) -> Result<(), Divergence> {
        self.apply_controls(controls);
        let h = self.config.step;
        let stab = self.config.stabilization;
        let t0 = self.initial_state.dynamics.t;
        let steps = self.state.steps + 1;
        // Whether the workspace holds the kinematics, mass matrices and
        // constraint values (g, G, ġ; not γ) of the final state, so that
        // monitoring need not evaluate them again.
        let mut evaluated = false;
        self.state.load_friction(&mut self.ws);
        let State {
            dynamics,
            lagged_loads,
            integrator,
            ..
        } = &mut self.state;
        let mut loads = Loads {
            lagged: lagged_loads,
            commanded: &self.commanded,
        };
        let result = integrator
            .step(&self.model, &stab, dynamics, &mut loads, &mut self.ws, h)
            .map(|()| {
                // t = t₀ + n h, free of accumulated round-off.
                dynamics.t = t0 + steps as f64 * h;
            })
            .and_then(|()| match stab {
                Stabilization::Projection {
                    tolerance,
                    max_iterations,
                } => {
                    let (model, state, ws) = (&self.model, &mut *dynamics, &mut self.ws);
                    let r = project(model, state, ws, tolerance, max_iterations)?;
                    self.stats.projection_iterations = r.iterations;
                    evaluated = true;
                    Ok(())
                }
                _ => Ok(()),
            });
        self.state.steps += 1;
        self.stats.steps = self.state.steps;
        if let Err(message) = result {
            return Err(self.divergence(message));
        }
        if !self.ws.compiled.friction_blocks.is_empty() {
            // Mode switches may project the velocities and evaluate again.
            evaluated = false;
        }
        match friction::update_modes(&self.model, &mut self.state, &self.commanded, &mut self.ws) {
            Ok(true) => self.state.integrator.restart(),
            Ok(false) => {}
            Err(message) => return Err(self.divergence(message)),
        }
        let state = &self.state.dynamics;
        if let Some(message) = divergence::check_state(&self.model, state, &self.ws.compiled.layout)
        {
            return Err(self.divergence(message));
        }
        if let Some(message) =
            divergence::check_motion(&self.model, state, &self.ws.compiled.layout)
        {
            return Err(self.divergence(message));
        }
        let e = match self.monitor(evaluated) {
            Ok(e) => e,
            Err(e) => return Err(self.divergence(format!("monitoring failed: {e}"))),
        };
        if let Some(message) = divergence::check_energy(e) {
            return Err(self.divergence(message));
        }
        if let Some(message) = divergence::check_residuals(self.ws.constraints.g.amax()) {
            return Err(self.divergence(message));
        }
        Ok(())
    }

    fn divergence(&self, what: impl std::fmt::Display) -> Divergence {
        let cause = self
            .stability_estimate()
            .filter(|e| e.exceeded)
            .map_or_else(
                || divergence::likely_cause(&self.model, &self.commanded, self.config.step),
                |e| e.message,
            );
        let t = self.state.dynamics.t;
        Divergence {
            time: t,
            step: self.stats.steps,
            message: format!(
                "at t = {:.6} s (step {}): {}; likely cause: {}",
                t, self.stats.steps, what, cause
            ),
        }
    }

    /// Residuals, energy and tip deflection at the current state (kinematics,
    /// mass matrices and constraints, unless `evaluated`: the workspace
    /// already holds them, with ġ of the current velocities; no solve).
    /// Returns the mechanical energy; a failed evaluation is an error, never
    /// a stale residual read as fine.
    fn monitor(&mut self, evaluated: bool) -> Result<f64, DynamicsError> {
        if !evaluated {
            // The saddle-point path reuses this evaluation in the next
            // step's first stage; the articulated-body path needs no G.
            let (model, state, ws) = (&self.model, &self.state.dynamics, &mut self.ws);
            if ws.compiled.articulated_body() {
                update_kinematics_and_constraint_values(model, state, ws)?;
            } else {
                update_kinematics_and_constraints(model, state, ws)?;
            }
        }
        self.note_rank_deficiency();
        self.joints.update(
            &self.model,
            &self.ws,
            self.state.dynamics.t,
            &mut self.stats.limit_excursions,
        );
        let c = &self.ws.constraints;
        self.stats.residual_position_max = self.stats.residual_position_max.max(c.g.amax());
        self.stats.residual_velocity_max = self.stats.residual_velocity_max.max(c.gdot.amax());
        let e = energy(&self.model, &self.state.dynamics, &self.ws).total();
        self.stats.energy_max_drift = self
            .stats
            .energy_max_drift
            .max((e - self.stats.energy_initial).abs());
        let mut i = 0;
        for (b, body) in self.model.bodies.iter().enumerate() {
            let Some(flex) = &body.flexible else { continue };
            let tip = &flex.node_translation[flex.tip_node()] * &self.ws.bodies[b].p;
            self.stats.max_tip_displacement[i] = self.stats.max_tip_displacement[i].max(tip.norm());
            i += 1;
        }
        Ok(e)
    }

    /// Record where the constraint equations were first found dependent.
    fn note_rank_deficiency(&mut self) {
        if self.stats.rank_deficiency.is_none() && self.ws.rank_deficient_evaluations > 0 {
            self.stats.rank_deficiency = Some(RankDeficiency {
                time: self.state.dynamics.t,
                step: self.stats.steps,
                dependent: self.ws.dependent_equations,
            });
        }
    }

    /// Everything a run reports at the current state (one extra evaluation
    /// of the equations of motion for the multipliers), with revolute and
    /// continuous joints unwrapped.
    pub fn observe(&mut self, controls: &Controls) -> Result<Snapshot, Divergence> {
        self.apply_controls(controls);
        let stab = match self.config.stabilization {
            Stabilization::Projection { .. } => Stabilization::None,
            s => s,
        };
        self.state.load_friction(&mut self.ws);
        let state = &self.state;
        let observed = forward_observing(
            &self.model,
            &state.dynamics,
            &state.lagged_loads,
            &self.commanded,
            &stab,
            &mut self.ws,
        );
        if let Err(m) = observed {
            return Err(self.divergence(m));
        }
        let mut snap = snapshot(&self.model, &self.state.dynamics, &self.commanded, &self.ws);
        self.joints.unwrap(&self.model, &mut snap);
        Ok(snap)
    }
}
