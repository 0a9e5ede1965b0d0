//! `sim::State` is the whole state of a run: a clone taken at step k,
//! restored after the run went on to step n, reruns to step n bit for bit
//! (q, v, t, friction modes, lagged loads and integrator history all come
//! back), and `reset` reruns the first steps bit for bit. The reference is
//! the run itself, uninterrupted: any evolving quantity left out of the
//! State (in the workspace or the integrator's scratch) would make the
//! rerun differ.

use flexdyn::dynamics::friction::FrictionMode;
use flexdyn::sim::{Controls, Simulation};

use crate::common::scenes::simulation;

fn bits(x: &nalgebra::DVector<f64>) -> Vec<u64> {
    x.iter().map(|v| v.to_bits()).collect()
}

fn step_to(sim: &mut Simulation, n: u64) {
    while sim.stats.steps < n {
        sim.step(&Controls::NONE).expect("no divergence");
    }
}

/// (t, q, v) as bits at step n.
fn point(sim: &Simulation) -> (u64, Vec<u64>, Vec<u64>) {
    let s = &sim.state.dynamics;
    (s.t.to_bits(), bits(&s.q), bits(&s.v))
}

/// Run `scene` to step k, snapshot, run to n, restore, rerun to n; then
/// reset and rerun to k. Returns the simulation at the end.
fn rerun(scene: &str, overrides: &[&str], k: u64, n: u64) -> Simulation {
    let mut sim = simulation(scene, overrides);
    step_to(&mut sim, k);
    let at_k = sim.state.clone();
    let point_k = point(&sim);
    step_to(&mut sim, n);
    let point_n = point(&sim);
    assert_ne!(point_k, point_n, "{scene}: the run moved between k and n");
    sim.restore(&at_k);
    assert_eq!(point(&sim), point_k, "{scene}: restored to step {k}");
    step_to(&mut sim, n);
    assert_eq!(point(&sim), point_n, "{scene}: rerun from step {k} to {n}");
    sim.reset();
    step_to(&mut sim, k);
    assert_eq!(
        point(&sim),
        point_k,
        "{scene}: rerun from reset to step {k}"
    );
    sim
}

/// Friction modes switch between k and n (the pendulum, released at rest,
/// slips one way, stops where its rate reverses and, gravity exceeding the
/// friction there, slips back), and the multistep method restarts at each
/// switch.
#[test]
fn friction_pendulum_reruns_from_a_snapshot() {
    let (k, n) = (400, 1500);
    for integrator in ["rk4", "abm4"] {
        let set = format!("solver.integrator={integrator}");
        let overrides = [set.as_str(), "solver.step=1.0e-3"];
        let mut sim = simulation("friction_pendulum", &overrides);
        step_to(&mut sim, k);
        let mut switches = 0;
        let mut mode = sim.state.friction.clone();
        while sim.stats.steps < n {
            sim.step(&Controls::NONE).expect("no divergence");
            switches += usize::from(sim.state.friction != mode);
            mode.clone_from(&sim.state.friction);
        }
        assert!(
            switches > 0 && matches!(mode[..], [.., Some(FrictionMode::Slip { .. })]),
            "{integrator}: the friction mode switches between steps {k} and {n}"
        );
        rerun("friction_pendulum", &overrides, k, n);
    }
}

/// Geometric stiffening reads the lagged loads of the previous evaluation
/// (the flexible two-link arm: the elbow's reaction on the upper arm, the
/// forearm's origin acceleration); generalized-α reuses its iteration
/// matrix across steps, ABM4 its past derivatives, dopri5 its last step and
/// step size.
#[test]
fn stiffened_arm_reruns_from_a_snapshot() {
    let effects = "effects=[gravity, elasticity, deformation_inertia, geometric_stiffening]";
    for integrator in ["generalized_alpha", "abm4", "dopri5"] {
        let set = format!("solver.integrator={integrator}");
        // Below ABM4's stability limit 1.2/ω_max ≈ 9.9e-5 s on this arm.
        let sim = rerun(
            "two_link_arm",
            &[&set, effects, "solver.step=5.0e-5"],
            300,
            600,
        );
        assert!(
            sim.state.lagged_loads.lambda.amax() > 0.0,
            "{integrator}: the lagged loads are in use"
        );
    }
}
