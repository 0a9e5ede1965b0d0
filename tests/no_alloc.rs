//! The step allocates nothing: after warm-up, `Simulation::step` of the
//! double pendulum and of the flexible pendulum (rk4 + projection, and rk4
//! alone, and generalized-α with its Newton iterations; and with geometric
//! stiffening by a tip joint's reaction; and the N-four-bar, whose constraint
//! rows are factorised in the fill-reducing order)
//! performs zero heap allocations. Counted by a global allocator
//! that counts only on the thread that armed it, so tests running in
//! parallel do not disturb each other.

mod common;

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

use flexdyn::dynamics::Stabilization;
use flexdyn::integrate::Method;
use flexdyn::model::Model;
use flexdyn::sim::{Controls, InitialConditions, Simulation, SolverConfig};

struct Counting;

thread_local! {
    static ARMED: Cell<bool> = const { Cell::new(false) };
    static COUNT: Cell<u64> = const { Cell::new(0) };
}

fn note() {
    // `try_with`: the allocator may run while thread-locals are torn down.
    let _ = ARMED.try_with(|armed| {
        if armed.get() {
            let _ = COUNT.try_with(|c| c.set(c.get() + 1));
        }
    });
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        note();
        System.alloc(layout)
    }
    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        note();
        System.alloc_zeroed(layout)
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        note();
        System.realloc(ptr, layout, new_size)
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        System.dealloc(ptr, layout)
    }
}

#[global_allocator]
static ALLOCATOR: Counting = Counting;

/// Heap allocations (alloc, alloc_zeroed, realloc) made by `f` on this thread.
fn allocations(f: impl FnOnce()) -> u64 {
    COUNT.with(|c| c.set(0));
    ARMED.with(|a| a.set(true));
    f();
    ARMED.with(|a| a.set(false));
    COUNT.with(|c| c.get())
}

fn assert_steps_allocate_nothing(model: Model, stabilization: Stabilization) {
    assert_method_allocates_nothing(Method::Rk4, model, stabilization);
}

fn assert_method_allocates_nothing(method: Method, model: Model, stabilization: Stabilization) {
    let name = model.name.clone();
    let config = SolverConfig {
        method,
        step: 1e-4,
        stabilization,
    };
    let mut sim = Simulation::new(model, config, &InitialConditions::default()).expect("assembles");
    for _ in 0..10 {
        sim.step(&Controls::NONE).expect("no divergence");
    }
    let n = allocations(|| {
        for _ in 0..100 {
            sim.step(&Controls::NONE).expect("no divergence");
        }
    });
    assert_eq!(
        n, 0,
        "{name} ({method:?}, {stabilization:?}): {n} allocations in 100 steps"
    );
}

const PROJECTION: Stabilization = Stabilization::Projection {
    tolerance: 1e-12,
    max_iterations: 10,
};

#[test]
fn counter_sees_allocations() {
    let n = allocations(|| drop(std::hint::black_box(vec![1u8; 16])));
    assert_eq!(n, 1);
}

#[test]
fn double_pendulum_step_allocates_nothing() {
    assert_steps_allocate_nothing(common::double_pendulum(), PROJECTION);
    assert_steps_allocate_nothing(common::double_pendulum(), Stabilization::None);
}

#[test]
fn flexible_pendulum_step_allocates_nothing() {
    for modes in [4, 8] {
        assert_steps_allocate_nothing(common::flexible_pendulum(modes, 1.0), PROJECTION);
        assert_steps_allocate_nothing(common::flexible_pendulum(modes, 1.0), Stabilization::None);
    }
}

/// Geometric stiffening with a joint station (lagged reactions and origin
/// acceleration copied in place).
#[test]
fn geometric_stiffening_step_allocates_nothing() {
    let model = || common::flexible_pendulum_with_tip_mass(8);
    assert_steps_allocate_nothing(model(), PROJECTION);
    let galpha = Method::GeneralizedAlpha { rho_infinity: 0.8 };
    assert_method_allocates_nothing(galpha, model(), Stabilization::None);
}

#[test]
fn generalized_alpha_step_allocates_nothing() {
    let galpha = Method::GeneralizedAlpha { rho_infinity: 0.8 };
    assert_method_allocates_nothing(galpha, common::double_pendulum(), PROJECTION);
    assert_method_allocates_nothing(
        galpha,
        common::flexible_pendulum(8, 1.0),
        Stabilization::None,
    );
}

/// The other integrators of the one interface: explicit Euler, the
/// multistep ABM4 (past its RK4 start) and dopri5 with dense output.
#[test]
fn every_explicit_integrator_step_allocates_nothing() {
    let dopri5 = Method::Dopri5 {
        tolerance: 1e-8,
        max_step: f64::INFINITY,
    };
    for method in [Method::ExplicitEuler, Method::Abm4, dopri5] {
        assert_method_allocates_nothing(method, common::double_pendulum(), PROJECTION);
        assert_method_allocates_nothing(
            method,
            common::flexible_pendulum(4, 1.0),
            Stabilization::None,
        );
    }
}

/// The N-four-bar of `bench --scaling` with 8 loops, whose Schur complement
/// is factorised in the reordered (reverse Cuthill–McKee) row order, with
/// 24 dependent equations dropped each evaluation.
#[test]
fn reordered_loop_step_allocates_nothing() {
    let dir = std::env::temp_dir().join(format!("flexdyn-no-alloc-loops-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temporary directory");
    let n = 8;
    std::fs::write(dir.join("loops.urdf"), flexdyn::bench::n_four_bar::urdf(n)).expect("write");
    let scene = dir.join("loops.yaml");
    std::fs::write(
        &scene,
        flexdyn::bench::n_four_bar::scene("loops.urdf", n, 1.0),
    )
    .expect("write");
    let model = || flexdyn::load::load_scene(&scene, &[]).expect("loads").model;
    assert_steps_allocate_nothing(model(), PROJECTION);
    assert_steps_allocate_nothing(model(), Stabilization::None);
    let galpha = Method::GeneralizedAlpha { rho_infinity: 0.8 };
    assert_method_allocates_nothing(galpha, model(), Stabilization::None);
    let _ = std::fs::remove_dir_all(&dir);
}

/// Generalized-α with joint servos in its iteration matrix (the two-link
/// arm's two position servos, acting, held against gravity in the arm's
/// plane): the servo rows' Woodbury solve and factorisation reuse their
/// preallocated matrices.
#[test]
fn generalized_alpha_with_servos_allocates_nothing() {
    let scene = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("config/scenes/two_link_arm_servo.yaml");
    let overrides = [
        "gravity=[0.0, -9.81, 0.0]".to_string(),
        "solver.integrator=generalized_alpha".to_string(),
        "solver.step=1e-3".to_string(),
    ];
    let loaded = flexdyn::load::load_scene(&scene, &overrides).expect("loads");
    let config = loaded.scene.solver.config();
    let initial = loaded.initial_conditions();
    let mut sim = Simulation::new(loaded.model, config, &initial).expect("assembles");
    let mut controls = Controls::new(&sim.model);
    controls.servo.fill(true);
    for _ in 0..10 {
        sim.step(&controls).expect("no divergence");
    }
    let before = sim.integrator_counters().factorizations;
    let n = allocations(|| {
        for _ in 0..100 {
            sim.step(&controls).expect("no divergence");
        }
    });
    let factorizations = sim.integrator_counters().factorizations - before;
    assert_eq!(
        n, 0,
        "{n} allocations in 100 steps ({factorizations} factorisations)"
    );
}
