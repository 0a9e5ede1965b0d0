//! The whole state of a run: what evolves from one step to the next.

use crate::dynamics::friction::FrictionMode;
use crate::dynamics::geometric_stiffening::LaggedLoads;
use crate::dynamics::Workspace;
use crate::integrate::Integrator;

/// Everything that evolves in a run, and nothing else (buffers and
/// factorisations live in `dynamics::Workspace`, fixed data in the Model):
///
/// * `dynamics`: the time t and the generalized positions q and velocities v;
/// * `steps`: the steps taken since the initial state (t = t₀ + n h);
/// * `friction`: the stick–slip mode of every constraint block
///   (`dynamics::friction`; `None` for a block without a friction row);
/// * `lagged_loads`: v̇ and λ of the last evaluation that fed them, read by
///   geometric stiffening (`dynamics::geometric_stiffening`);
/// * `integrator`: the method with its step history (ABM4's past
///   derivatives, dopri5's last step, continuous extension and step-size
///   controller, generalized-α's a, v̇, λ and iteration matrix) and its
///   counters.
///
/// A clone is a snapshot: a run restored to it (`Simulation::restore`)
/// continues bit for bit as the original did from there, and
/// `Simulation::reset` is the restore of the initial state.
#[derive(Debug, Clone)]
pub struct State {
    pub dynamics: crate::dynamics::State,
    pub steps: u64,
    pub friction: Vec<Option<FrictionMode>>,
    pub lagged_loads: LaggedLoads,
    pub integrator: Box<dyn Integrator>,
}

impl State {
    /// Hand the friction modes to the workspace's constraint blocks, which
    /// the evaluation reads them from.
    pub fn load_friction(&self, ws: &mut Workspace) {
        for (blk, mode) in ws.blocks.iter_mut().zip(&self.friction) {
            blk.friction = *mode;
        }
    }
}
