//! Generalized-α on a flexible reference (issue 15.4): the flexible
//! pendulum of config/scenes/flexible_pendulum.yaml (4 clamped modes,
//! projection) at h = 2e-3 s, a step at which rk4 is unstable (its limit on
//! these modes, up to 2.9e3 rad/s in the swing plane, is h ω < 2.8, i.e.
//! h < 1e-3 s), against the ANCF reference of the flexible-pendulum tests:
//! chord angle pin → tip −1.661126 rad at 0.5 s and −3.133443 rad at 1 s.

use crate::common;
use common::scenes::simulation;
use flexdyn::sim::Controls;

/// The chord angle at 0.5 s and at 1 s of `pendulum_history`.
fn chord_angles(overrides: &[&str]) -> Result<[f64; 2], String> {
    let history = pendulum_history(overrides)?;
    Ok([
        history[history.len() / 2 - 1].2,
        history[history.len() - 1].2,
    ])
}

/// rk4 at h = 2e-3 s leaves its stability region and stops with a
/// divergence; generalized-α (ρ∞ of the scene default) at the same step
/// follows the ANCF chord angle. Measured: 1.19e-4 rad at 0.5 s, 8.6e-6 rad
/// at 1 s (rk4 at 1e-4 s: within 2e-4, the bound of the flexible-pendulum
/// tests, held here too). A rigid pendulum is 2.2e-5 rad from the
/// reference, so this checks the swing at a large step, not the bending
/// (the 73 Hz vibration has 7 steps a period at this step and is damped by
/// the method, as designed); the bending against a converged reference is
/// not yet tested with generalized-α.
#[test]
fn generalized_alpha_follows_the_flexible_pendulum_at_a_step_rk4_cannot_take() {
    let rk4 = chord_angles(&["solver.step=2e-3"]);
    assert!(rk4.is_err(), "rk4 at 2e-3 s did not diverge: {rk4:?}");
    let ga = chord_angles(&["solver.integrator=generalized_alpha", "solver.step=2e-3"])
        .expect("generalized-α runs");
    let err = [(ga[0] - -1.661126).abs(), (ga[1] - -3.133443).abs()];
    println!(
        "generalized-α h = 2e-3 s: chord {ga:?}, errors {:.3e} {:.3e} rad",
        err[0], err[1]
    );
    assert!(err[0] < 2e-4 && err[1] < 2e-4, "chord errors {err:?}");
}

/// (t, tip deflection, chord angle) of the flexible-pendulum scene every
/// step with `overrides`, or the divergence message.
fn pendulum_history(overrides: &[&str]) -> Result<Vec<(f64, f64, f64)>, String> {
    let mut sim = simulation("flexible_pendulum", overrides);
    let n = (1.0 / sim.config.step).round() as u64;
    let (mut prev, mut out) = (0.0_f64, Vec::new());
    for _ in 0..n {
        sim.step(&Controls::NONE).map_err(|d| d.message)?;
        let snap = sim.observe(&Controls::NONE).map_err(|d| d.message)?;
        let d = &snap.deformations[0];
        let link = &snap.links[0];
        let tip = link.position + link.orientation * d.node_positions.last().expect("nodes").coords;
        let raw = tip.y.atan2(tip.x);
        prev += (raw - prev + std::f64::consts::PI).rem_euclid(2.0 * std::f64::consts::PI)
            - std::f64::consts::PI;
        out.push((snap.time, d.tip_displacement.y, prev));
    }
    Ok(out)
}

/// Generalized-α (ρ∞ of the scene default) on the flexible pendulum's
/// elastic response against the Hencky chain (tests/data/
/// flexible_pendulum_reference.py). ω_max = 2188 rad/s: rk4's limit is
/// 2.83/ω_max = 1.29e-3 s. Measured deflection-history errors (of the
/// 0.2738 mm peak) and chord-history errors:
///   h = 2e-3 s: 2.48e-4 m (0.91), 7.4e-5 rad; 1e-3: 2.61e-4 m (0.95);
///   5e-4: 2.20e-4 m (0.80), 5.8e-5 rad; 2.5e-4: 6.4e-5 m (0.23), 1.6e-5 rad.
/// At a step rk4 cannot take (2e-3 s, 7 steps a period of the 73 Hz
/// vibration, h ω₁ = 0.92) the method damps and detunes the vibration (its
/// period error ~(h ω)²/12 accumulates over 73 periods), so the elastic
/// history is not followed; only the swing is (chord 7.4e-5 rad against a
/// line mass's 1.4e-4). The deflection converges at second order once the
/// drift is below a period: 5e-4 → 2.5e-4 s cuts it 3.4×, and at 2.5e-4 s
/// it is as far from the chain as rk4's (5.1e-5 m). Bounds: chord 1e-4 rad
/// at 2e-3 s; deflection 8e-5 m at 2.5e-4 s and a ratio above 3.
#[test]
fn generalized_alpha_follows_the_flexible_pendulum_deflection_history() {
    let sim = simulation("flexible_pendulum", &[]);
    let w_max = sim.highest_frequency().expect("ω_max");
    assert!(2.83 / w_max < 2e-3, "rk4 limit {:.3e} s", 2.83 / w_max);
    let errors = |h: &str| {
        let step = format!("solver.step={h}");
        let ga = pendulum_history(&["solver.integrator=generalized_alpha", &step])
            .expect("generalized-α runs");
        let e = crate::dynamics_flexible_pendulum::history_errors(&ga);
        println!(
            "generalized-α h = {h}: deflection {:.3e} m, chord {:.2e} rad",
            e.0, e.1
        );
        e
    };
    let coarse = errors("2e-3");
    assert!(
        coarse.1 < 1e-4,
        "chord history at 2e-3 s: {:.3e} rad",
        coarse.1
    );
    let half = errors("5e-4");
    let quarter = errors("2.5e-4");
    assert!(
        quarter.0 < 8e-5,
        "deflection at 2.5e-4 s: {:.3e} m",
        quarter.0
    );
    assert!(
        half.0 / quarter.0 > 3.0,
        "order: {:.3e} → {:.3e}",
        half.0,
        quarter.0
    );
}

/// Generalized-α on the spin-up beam with geometric stiffening (ω = 4, 6)
/// against tests/data/spin_up_reference.csv at h = 0.2 s, where rk4
/// diverges (its limit 2.83/ω_max = 0.119 s, ω_max = 23.8 rad/s; it stops
/// at 1.4 s). Measured ramp errors (of the reference's amplitude), the
/// model's own error being rk4's at 1e-3 s (1.84e-3, 5.07e-3):
///   ω = 4: h = 0.2: 1.30e-2, 0.1: 5.13e-3, 0.05: 2.63e-3, 0.025: 1.99e-3
///   ω = 6: h = 0.2: 1.60e-2, 0.1: 8.32e-3, 0.05: 5.73e-3, 0.025: 5.10e-3
/// The time error (above the model's) falls 3.4× from 0.2 to 0.1 s (second
/// order, with ρ∞'s damping). After the ramp the 0.2 s step (5 steps a
/// period of the stiffened first mode) damps the residual vibration away:
/// 4.6 and 7.9 mm against ±4.1 and ±3.7 mm, so it is not asserted there;
/// at 0.05 s it is 0.65 and 0.41 mm. Bounds: ramp 2e-2 and 2.5e-2 at 0.2 s,
/// the time-error ratio above 2.8.
#[test]
fn generalized_alpha_follows_the_spin_up_reference() {
    let effects = "[elasticity, deformation_inertia, geometric_stiffening]";
    for (omega, tol) in [(4.0, 2e-2), (6.0, 2.5e-2)] {
        let rk4 = crate::effects_spin_up::run_with(omega, effects, "rk4", 0.2);
        assert!(rk4.diverged.is_some(), "ω = {omega}: rk4 at 0.2 s ran");
        let ramp = |integrator: &str, h: f64| {
            let r = crate::effects_spin_up::run_with(omega, effects, integrator, h);
            assert!(
                r.diverged.is_none(),
                "ω = {omega}, h = {h}: {:?}",
                r.diverged
            );
            crate::effects_spin_up::errors(&r, omega).0
        };
        let model = ramp("rk4", 1e-3);
        let (coarse, half) = (
            ramp("generalized_alpha", 0.2),
            ramp("generalized_alpha", 0.1),
        );
        println!("ω = {omega}: ramp errors {coarse:.3e} (0.2 s), {half:.3e} (0.1 s), rk4 1e-3 s {model:.3e}");
        assert!(coarse < tol, "ω = {omega}: ramp error {coarse:.3e}");
        let ratio = (coarse - model) / (half - model);
        assert!(ratio > 2.8, "ω = {omega}: time-error ratio {ratio:.2}");
    }
}
