//! The generalized-α integrator (index-3, Lie-group form): observed order on
//! the smooth rigid double pendulum (scipy reference), stability and
//! numerical dissipation on a stiff flexible link, Andrews' squeezer against
//! the IVP Test Set, and a clear error when Newton cannot converge.

use crate::common;

use crate::common::andrews::{
    JOINTS as ANDREWS_JOINTS, REFERENCE as ANDREWS_REF, Y0 as ANDREWS_Y0,
};
use flexdyn::dynamics::Stabilization;
use flexdyn::integrate::{IntegratorCounters, Method};
use flexdyn::sim::{Controls, InitialConditions, Simulation, SolverConfig};

/// The double pendulum at t = 1 s, minimal-coordinate ODE integrated by
/// scipy at 1e-13 (dynamics_double_pendulum.rs, integrators.rs).
const REF_T1: [f64; 2] = [-2.7785125649855, 0.3933252150993];

const PROJECTION: Stabilization = Stabilization::Projection {
    tolerance: 1e-13,
    max_iterations: 10,
};

fn galpha(rho_infinity: f64) -> Method {
    Method::GeneralizedAlpha { rho_infinity }
}

fn config(method: Method, h: f64, stabilization: Stabilization) -> SolverConfig {
    SolverConfig {
        method,
        step: h,
        stabilization,
    }
}

fn pendulum_error_at_1s(rho: f64, h: f64, stabilization: Stabilization) -> f64 {
    let mut sim = Simulation::new(
        common::double_pendulum(),
        config(galpha(rho), h, stabilization),
        &InitialConditions::default(),
    )
    .expect("assembles");
    for _ in 0..(1.0 / h).round() as u64 {
        sim.step(&Controls::NONE)
            .unwrap_or_else(|d| panic!("{}", d.message));
    }
    let s = sim.observe(&Controls::NONE).expect("observable");
    (s.joints[0].position - REF_T1[0])
        .abs()
        .max((s.joints[1].position - REF_T1[1]).abs())
}

/// Observed order log₂(e(h)/e(h/2)) at h = 4e-3 → 2e-3 → 1e-3 s, with
/// and without projection, for two ρ∞. Measured: 2.00–2.01 in every case
/// (errors 2.6e-4 → 1.6e-5 rad for ρ∞ = 0.8 without projection).
#[test]
fn generalized_alpha_is_second_order() {
    for rho in [0.8, 0.5] {
        for stab in [Stabilization::None, PROJECTION] {
            let e: Vec<f64> = [4e-3, 2e-3, 1e-3]
                .iter()
                .map(|&h| pendulum_error_at_1s(rho, h, stab))
                .collect();
            for k in 0..2 {
                let p = (e[k] / e[k + 1]).log2();
                assert!(
                    (p - 2.0).abs() < 0.1,
                    "ρ∞ = {rho}, {stab:?}: order {p:.3} (errors {e:?})"
                );
            }
        }
    }
}

/// Energy of the flexible pendulum's current state, J.
fn energy(sim: &Simulation) -> f64 {
    flexdyn::dynamics::energy::energy(&sim.model, &sim.state.dynamics, &sim.ws).total()
}

/// The steel flexible pendulum with E × 10 and 8 clamped modes (52.8, 331,
/// 927 and 1817 Hz, each twice): at h = 1e-3 s, h ω_max = 11.4, four times
/// rk4's stability limit 2√2. Released horizontally, without modal damping
/// (so every energy change is numerical), it runs 10 s (10⁴ steps) stably
/// under generalized-α for every ρ∞. The energy (0 at release; the swing
/// carries up to m g L/2 = 15.4 J) only falls, by the numerical
/// dissipation, measured at 10 s:
///
/// | ρ∞ | energy lost | of m g L/2 | Newton iterations / step |
/// |---|---|---|---|
/// | 1.0 | 9.7e-6 J | 6.3e-7 | 7.5 |
/// | 0.8 | 2.1e-5 J | 1.3e-6 | 2.7 |
/// | 0.5 | 2.8e-5 J | 1.8e-6 | 2.0 |
/// | 0.0 | 1.1e-4 J | 7.1e-6 | 2.0 |
///
/// The energy never rises by more than 1.0e-6 J (ρ∞ = 0, transiently).
/// The lost energy is that of the high modes the gravity release excites
/// (their modal amplitude at the end is halved for ρ∞ < 1) plus the O(h²)
/// error of the swing; the swing itself (0.6 Hz, h ω = 0.004) is not
/// damped measurably.
#[test]
fn generalized_alpha_is_stable_and_dissipates_little_on_stiff_modes() {
    use flexdyn::model::Effect;
    let mut model = common::flexible_pendulum(8, 10.0);
    model.effects.remove(Effect::ModalDamping);
    let omega_max = model.bodies[0].flexible.as_ref().expect("flexible").omega[7];
    assert!(1e-3 * omega_max > 4.0 * 2.0 * std::f64::consts::SQRT_2);
    let mut lost = Vec::new();
    for rho in [1.0, 0.8, 0.5, 0.0] {
        let mut sim = Simulation::new(
            model.clone(),
            config(galpha(rho), 1e-3, Stabilization::None),
            &InitialConditions::default(),
        )
        .expect("assembles");
        let e0 = sim.stats.energy_initial;
        let mut highest = f64::NEG_INFINITY;
        for _ in 0..10_000 {
            sim.step(&Controls::NONE)
                .unwrap_or_else(|d| panic!("ρ∞ = {rho}: {}", d.message));
            highest = highest.max(energy(&sim) - e0);
        }
        let loss = e0 - energy(&sim);
        let c = sim.integrator_counters();
        eprintln!(
            "ρ∞ = {rho}: energy lost {loss:.3e} J, highest gain {highest:.1e} J, \
             {:.2} Newton iterations/step, {} factorisations",
            c.newton_iterations as f64 / c.accepted as f64,
            c.factorizations
        );
        // Bounded: the largest transient gain is 1.0e-6 J (ρ∞ = 0; 9e-12 J
        // for ρ∞ = 1), 6.5e-8 of m g L/2.
        assert!(highest < 2e-6, "ρ∞ = {rho}: energy grew by {highest:.3e} J");
        assert!(loss < 2e-4, "ρ∞ = {rho}: energy lost {loss:.3e} J");
        assert!(sim.stats.residual_position_max < 1e-9);
        lost.push(loss);
    }
    assert!(
        lost[3] > lost[1],
        "ρ∞ = 0 dissipates more than 0.8: {lost:?}"
    );
}

/// Largest relative error of the seven angles at 0.03 s, and the
/// integrator's counters; observed every `every` steps (continuous joints
/// are unwrapped at each observation: under 0.1 rad between them).
fn andrews(overrides: &[&str], h: f64, every: u64) -> (f64, IntegratorCounters, u64) {
    let step = format!("solver.step={h}");
    let mut all = vec![step.as_str()];
    all.extend_from_slice(overrides);
    let mut sim = common::scenes::simulation("andrews_squeezer", &all);
    let n = (0.03 / h).round() as u64;
    let mut snap = sim.observe(&Controls::NONE).expect("observable");
    for k in 1..=n {
        sim.step(&Controls::NONE)
            .unwrap_or_else(|d| panic!("{}", d.message));
        if k % every == 0 || k == n {
            snap = sim.observe(&Controls::NONE).expect("observable");
        }
    }
    assert!((snap.time - 0.03).abs() < 1e-12);
    let mut worst: f64 = 0.0;
    for (i, name) in ANDREWS_JOINTS.iter().enumerate() {
        let j = snap.joints.iter().find(|j| j.name == *name).expect("joint");
        let y = ANDREWS_Y0[i] + j.position;
        worst = worst.max((y - ANDREWS_REF[i]).abs() / ANDREWS_REF[i].abs());
    }
    (worst, sim.integrator_counters(), sim.ws.evaluations)
}

/// Both reach the IVP Test Set reference to 1e-6 (largest relative error
/// over the seven angles). Measured (`cargo test --test suite
/// generalized_alpha::andrews -- --nocapture`): generalized_alpha (ρ∞ =
/// 0.8) at h = 1e-6 s: 1.7e-7 with 3·10⁴ steps, 1.18·10⁵ Newton iterations
/// and 76 factorisations (at h = 2e-6 s: 7.9e-7, too close to the limit);
/// dopri5 at tolerance 1e-8 (dense output every 1e-4 s): 1.1e-8 with 199
/// steps (27 rejected) and 1858 evaluations of the equations of motion.
#[test]
fn andrews_squeezer_reaches_the_ivp_test_set() {
    let (e, c, _) = andrews(&["solver.integrator=generalized_alpha"], 1e-6, 10);
    eprintln!(
        "generalized_alpha h = 1e-6 s: relative error {e:.3e}; {} steps, {} Newton iterations, {} factorisations",
        c.accepted, c.newton_iterations, c.factorizations
    );
    assert!(e < 1e-6, "generalized_alpha: relative error {e:.3e}");
    let (e, c, evaluations) = andrews(
        &["solver.integrator=dopri5", "solver.tolerance=1e-8"],
        1e-4,
        1,
    );
    eprintln!(
        "dopri5 tol 1e-8: relative error {e:.3e}; {} steps ({} rejected), {evaluations} evaluations",
        c.accepted, c.rejected
    );
    assert!(e < 1e-6, "dopri5: relative error {e:.3e}");
}

/// A step far too large for Newton's method (the double pendulum at
/// h = 0.5 s: the iteration diverges from the first step) is a simulation
/// failure with the time, the residuals and the iterations — not a panic,
/// no NaN in the message, and the state is left finite at the start of the
/// failed step.
#[test]
fn newton_failure_is_a_clear_error() {
    let mut sim = Simulation::new(
        common::double_pendulum(),
        config(galpha(0.8), 0.5, Stabilization::None),
        &InitialConditions::default(),
    )
    .expect("assembles");
    let d = sim
        .step(&Controls::NONE)
        .expect_err("Newton cannot converge at h = 0.5 s");
    for part in [
        "at t = 0.000000 s (step 1)",
        "Newton failed in the step from t = 0.000000 s to 0.500000 s",
        "iterations",
        "dynamic residual",
        "reduce solver.step",
    ] {
        assert!(d.message.contains(part), "{part:?} not in {}", d.message);
    }
    assert!(!d.message.contains("NaN"), "{}", d.message);
    assert!(sim
        .state
        .dynamics
        .q
        .iter()
        .chain(sim.state.dynamics.v.iter())
        .all(|x| x.is_finite()));
    assert_eq!(sim.state.dynamics.t, 0.0);
}

/// Baumgarte terms have no meaning for the index-3 formulation: the scene
/// is rejected, naming the key (by the scene's validation, so `check`
/// refuses it as `run` does).
#[test]
fn baumgarte_with_generalized_alpha_is_rejected() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("config/scenes/four_bar.yaml");
    let overrides = [
        "solver.integrator=generalized_alpha".to_string(),
        "solver.stabilization=baumgarte".to_string(),
    ];
    let e = flexdyn::load::load_scene(&path, &overrides)
        .expect_err("rejected")
        .to_string();
    assert!(
        e.contains("solver.stabilization") && e.contains("generalized_alpha"),
        "{e}"
    );
}

/// Max energy drift and loop residual of Bricard's mechanism
/// (config/scenes/bricard.yaml) over 2.5 s under generalized_alpha.
fn bricard(h: f64) -> (f64, f64) {
    let step = format!("solver.step={h}");
    let mut sim =
        common::scenes::simulation("bricard", &["solver.integrator=generalized_alpha", &step]);
    for _ in 0..(2.5 / h).round() as u64 {
        sim.step(&Controls::NONE)
            .unwrap_or_else(|d| panic!("h = {h}: {}", d.message));
    }
    (sim.stats.energy_max_drift, sim.stats.residual_position_max)
}

/// Redundant constraints and a near-singular passage: Bricard's mechanism
/// (one redundant equation; near the flat configuration at t ≈ 0.89 s a
/// second one nearly drops out, dynamics_hard_cases.rs). The reference is
/// the benchmark's energy conservation (29.43 J). Newton must pass where
/// the drop pattern of the iteration matrix changes (a dropped equation
/// then hands its multiplier to the equations that imply it). Measured: max
/// drift 5.8e-4 J at h = 1e-3 s, 1.45e-4 J at 5e-4 s (ratio 4.0: second
/// order; rk4 drifts 6.9 J at 1e-3 s), loop closed to 1e-13.
#[test]
fn bricard_passes_its_near_singular_configuration() {
    let (e1, r1) = bricard(1e-3);
    let (e2, r2) = bricard(5e-4);
    eprintln!(
        "Bricard: drift {e1:.3e} J at 1e-3 s, {e2:.3e} J at 5e-4 s; residual {:.1e}",
        r1.max(r2)
    );
    let ratio = e1 / e2;
    assert!(
        (3.5..4.5).contains(&ratio),
        "drift {e1:.3e} J, {e2:.3e} J (ratio {ratio:.2})"
    );
    assert!(e1 < 1e-3, "drift {e1:.3e} J at 1e-3 s");
    assert!(r1.max(r2) < 1e-11, "loop residual {:.3e}", r1.max(r2));
}
