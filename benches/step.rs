//! Per-step cost of the explicit pipeline, and of its stages.
//!
//!   cargo bench --bench step                  # everything (≈ 4 min on 2 cores)
//!   cargo bench --bench step -- chain         # a subset, by name
//!   python3 benches/scaling_slope.py          # log–log slope of the chain scaling
//!
//! Groups:
//! * `step/<scene>/<stabilisation>`: one `Simulation::step` (rk4, h = 1e-4 s:
//!   four evaluations, then — with `projection` — the position and velocity
//!   projections, then the monitor: residuals, energy, tip deflection);
//!   `none` drops the projection so the difference is its share.
//! * `flexible_chain/<stabilisation>/<N>`: chains of N flexible links,
//!   N = 1 … 64, for the scaling slope.
//! * `hot_path/<stage>/<scene>`: the stages of one evaluation at a state
//!   reached by 100 steps.
//!
//! A run restarts from its initial state every `RESTART` steps (outside the
//! timed region), so every benchmark times the same stretch of motion, the
//! first 0.1 s after release, however many iterations criterion asks for.

mod models;

use std::time::{Duration, Instant};

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use flexdyn::dynamics::{
    forward, generalized_forces, saddle_point, update_constraints, update_kinematics_and_mass,
    Loads, Stabilization,
};
use flexdyn::model::Model;
use flexdyn::sim::{Controls, Simulation};
use nalgebra::DVector;

use models::{double_pendulum, flexible_chain, flexible_pendulum, rigid_chain, rk4, simulation};

/// Steps after which a timed run goes back to its initial state (0.1 s at h = 1e-4 s).
const RESTART: u64 = 1000;

/// Flexible chain lengths of the scaling measurement.
pub const CHAIN_LENGTHS: [usize; 7] = [1, 2, 4, 8, 16, 32, 64];

/// Time `iters` steps of `sim`, restarting every `RESTART` steps untimed.
fn time_steps(sim: &mut Simulation, iters: u64) -> Duration {
    let mut total = Duration::ZERO;
    let mut left = iters;
    while left > 0 {
        if sim.stats.steps >= RESTART {
            sim.reset();
        }
        let chunk = left.min(RESTART - sim.stats.steps);
        let start = Instant::now();
        for _ in 0..chunk {
            sim.step(&Controls::NONE).expect("no divergence");
        }
        total += start.elapsed();
        left -= chunk;
    }
    total
}

/// A named model builder.
type Scene = (&'static str, fn() -> Model);

fn scenes() -> Vec<Scene> {
    vec![
        ("double_pendulum", double_pendulum as fn() -> Model),
        ("rigid_chain_20", || rigid_chain(20)),
        ("flexible_pendulum_4", || flexible_pendulum(4, 1.0)),
        ("flexible_pendulum_8", || flexible_pendulum(8, 1.0)),
    ]
}

fn step(c: &mut Criterion) {
    let mut group = c.benchmark_group("step");
    for (name, build) in scenes() {
        for (stab, projection) in [("projection", true), ("none", false)] {
            let mut sim = simulation(build(), rk4(projection));
            group.bench_function(format!("{name}/{stab}"), |b| {
                b.iter_custom(|iters| time_steps(&mut sim, iters))
            });
        }
    }
    group.finish();
}

fn chain_scaling(c: &mut Criterion) {
    let mut group = c.benchmark_group("flexible_chain");
    for (stab, projection) in [("projection", true), ("none", false)] {
        for n in CHAIN_LENGTHS {
            let mut sim = simulation(flexible_chain(n), rk4(projection));
            group.bench_with_input(BenchmarkId::new(stab, n), &n, |b, _| {
                b.iter_custom(|iters| time_steps(&mut sim, iters))
            });
        }
    }
    group.finish();
}

/// The stages of `forward`, each timed alone at a state reached by 100
/// steps (inputs of a stage are current from the preceding stages).
fn hot_path(c: &mut Criterion) {
    let mut group = c.benchmark_group("hot_path");
    let models: [Scene; 3] = [
        ("double_pendulum", double_pendulum),
        ("flexible_pendulum_8", || flexible_pendulum(8, 1.0)),
        ("flexible_chain_16", || flexible_chain(16)),
    ];
    for (name, build) in models {
        let mut sim = simulation(build(), rk4(true));
        for _ in 0..100 {
            sim.step(&Controls::NONE).expect("no divergence");
        }
        let Simulation {
            model,
            state,
            ws,
            commanded,
            ..
        } = &mut sim;
        let flexdyn::sim::State {
            dynamics: state,
            lagged_loads: lagged,
            ..
        } = state;
        let stab = Stabilization::None;
        let mut loads = Loads { lagged, commanded };
        forward(model, state, &mut loads, &stab, ws).expect("forward");

        group.bench_function(format!("mass_and_forces/{name}"), |b| {
            b.iter(|| {
                update_kinematics_and_mass(model, state, ws).expect("mass");
                generalized_forces(model, state.t, loads.lagged, loads.commanded, ws);
            })
        });
        group.bench_function(format!("constraints/{name}"), |b| {
            b.iter(|| update_constraints(model, state.t, ws))
        });
        // The range-space solve of `forward`: Z = L⁻¹ Tᵀ Gᵀ and S = Zᵀ Z
        // factorised, then w = L⁻¹ Tᵀ f, S λ = Zᵀ w − γ, v̇ = T L⁻ᵀ (w − Z λ).
        let mut w = DVector::zeros(ws.compiled.layout.nv);
        let mut lambda = DVector::zeros(ws.lambda.len());
        group.bench_function(format!("saddle_point/{name}"), |b| {
            b.iter(|| {
                saddle_point::factor_schur(ws);
                w.copy_from(&ws.force);
                saddle_point::apply_l_inv(ws, &mut w);
                saddle_point::yt_times(ws, &ws.l_inv_gt, &w, &mut lambda);
                lambda -= &ws.constraints.gamma;
                ws.schur.solve_mut(&mut lambda);
                saddle_point::add_y_times(ws, &ws.l_inv_gt, &lambda, -1.0, &mut w);
                saddle_point::apply_l_inv_t(ws, &mut w);
            })
        });
        group.bench_function(format!("forward/{name}"), |b| {
            b.iter(|| forward(model, state, &mut loads, &stab, ws).expect("forward"))
        });
    }
    group.finish();
}

fn config() -> Criterion {
    Criterion::default()
        .warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(3))
        .sample_size(50)
}

criterion_group! {
    name = benches;
    config = config();
    targets = step, chain_scaling, hot_path
}
criterion_main!(benches);
