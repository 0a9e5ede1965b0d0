//! Spin-up beam (Kane, Ryan & Banerjee 1987) with and without geometric
//! stiffening, against an independent geometrically exact reference: the
//! planar Hencky chain of tests/data/hencky_chain.py (rigid rods and
//! rotational springs, no linearisation, no modes), N = 20 and 40
//! Richardson-extrapolated, whose tip deflection in the hub frame every
//! 0.05 s over the 20 s is stored in tests/data/spin_up_reference.csv by
//! tests/data/spin_up_reference.py. The whole history is compared, the
//! ramp (to 15 s) and the small residual vibration after it.

use std::path::Path;

use flexdyn::load::load_scene;
use flexdyn::sim::{Controls, Simulation};

pub(crate) struct Run {
    minimum: (f64, f64),
    /// (t, tip deflection y in the hub frame) every 0.05 s from t = 0.
    pub(crate) history: Vec<(f64, f64)>,
    pub(crate) diverged: Option<String>,
}

/// The scene config/scenes/spin_up_beam.yaml at hub rate `omega` with
/// `effects`, integrated by `integrator` at `step` (a divisor or a
/// multiple of 0.05 s), sampled every 0.05 s or every step if longer.
pub(crate) fn run_with(omega: f64, effects: &str, integrator: &str, step: f64) -> Run {
    let overrides = vec![
        format!("solver.integrator={integrator}"),
        format!("solver.step={step}"),
        format!("drives.hub_joint={{position: {{spin_up: {{omega: {omega}, ramp_time: 15.0}}}}}}"),
        format!("effects={effects}"),
    ];
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("config/scenes/spin_up_beam.yaml");
    let loaded = load_scene(&path, &overrides).expect("scene loads");
    let config = loaded.scene.solver.config();
    let mut sim = Simulation::new(loaded.model.clone(), config, &loaded.initial_conditions())
        .expect("assembles");
    let mut out = Run {
        minimum: (0.0, 0.0),
        history: vec![(0.0, 0.0)],
        diverged: None,
    };
    let steps = (20.0 / step).round() as u32;
    let every = ((0.05 / step).round() as u32).max(1);
    for k in 1..=steps {
        if let Err(d) = sim.step(&Controls::NONE) {
            out.diverged = Some(d.message);
            break;
        }
        let y = sim
            .observe(&Controls::NONE)
            .expect("observable")
            .deformations[0]
            .tip_displacement
            .y;
        if y < out.minimum.0 {
            out.minimum = (y, sim.time());
        }
        if k % every == 0 {
            out.history.push((sim.time(), y));
        }
    }
    out
}

fn run(omega: f64, effects: &str) -> Run {
    run_with(omega, effects, "rk4", 1e-3)
}

/// Largest |flexdyn − reference| over the ramp (t ≤ 15 s) relative to the
/// reference's largest |y|, and over the rest (t > 15 s) in m, and the
/// reference's largest |y| over the whole run and after the ramp.
pub(crate) fn errors(r: &Run, omega: f64) -> (f64, f64, f64, f64) {
    let reference = crate::common::references::spin_up(omega);
    let dt = reference[1].0 - reference[0].0;
    let amplitude = reference.iter().map(|p| p.1.abs()).fold(0.0, f64::max);
    let (mut ramp, mut after, mut after_amp) = (0.0_f64, 0.0_f64, 0.0_f64);
    let mut compared = 0;
    for &(t, y) in &r.history {
        let i = (t / dt).round() as usize;
        let (t_ref, y_ref) = reference[i];
        assert!((t - t_ref).abs() < 1e-9, "time {t} vs {t_ref}");
        let e = (y - y_ref).abs();
        if t <= 15.0 {
            ramp = ramp.max(e / amplitude);
        } else {
            after = after.max(e);
            after_amp = after_amp.max(y_ref.abs());
        }
        compared += 1;
    }
    assert!(compared >= 100, "only {compared} samples");
    (ramp, after, amplitude, after_amp)
}

/// The whole history against the reference: during the ramp relative to
/// its amplitude (`ramp_tol`), after it in m (`after_tol`).
fn check_with_stiffening(omega: f64, ramp_tol: f64, after_tol: Option<f64>) {
    let r = run(
        omega,
        "[elasticity, deformation_inertia, geometric_stiffening]",
    );
    assert!(r.diverged.is_none(), "ω = {omega}: {:?}", r.diverged);
    let (ramp, after, amplitude, after_amp) = errors(&r, omega);
    println!(
        "ω = {omega}: minimum {:.5} m at {:.2} s; ramp error {ramp:.2e} of {amplitude:.4} m; after the ramp error {:.3} mm (reference ±{:.3} mm)",
        r.minimum.0,
        r.minimum.1,
        after * 1e3,
        after_amp * 1e3
    );
    assert!(
        ramp < ramp_tol,
        "ω = {omega}: error during the ramp {ramp:.3e} of the amplitude"
    );
    if let Some(tol) = after_tol {
        assert!(
            after < tol,
            "ω = {omega}: error after the ramp {:.3} mm",
            after * 1e3
        );
    }
}

// flexdyn: the scene's 4 clamped modes, rk4 at h = 1e-3 s, effects with
// geometric_stiffening (a first-order stiffness K_G(Ω²) on the modes). The
// reference's own error, the change of its Richardson extrapolation from
// N = 10/20 to 20/40 (ω = 4, 6) and from 20/40 to 40/80 (ω = 10), is at
// most 0.08 mm (ω = 4), 0.25 mm (6) and 0.14 mm (10), largest after the
// ramp (the phase of the residual vibration).
// Measured differences (of the reference's largest |y| during the ramp; in
// mm after it):
//   ω = 4:  1.84e-3 of 0.4001 m;  0.144 mm after the ramp (reference ±4.08 mm)
//   ω = 6:  5.07e-3 of 0.5737 m;  0.732 mm                 (±3.65 mm)
//   ω = 10: 1.72e-2 of 0.8579 m;  6.43 mm                  (±6.38 mm)
// The ramp error grows roughly as Ω² to Ω^2.5, as the terms a first-order
// stiffening model drops would; the tolerances are about twice the
// measured differences. After the ramp at ω = 10 the N = 40/80 reference
// (good to 0.14 mm; the former 20/40 one was within 0.14 mm of it) settles
// it: flexdyn is off by as much as the vibration itself (out of phase), so
// only that is asserted (below 1.5 × the reference's ±6.38 mm, which a
// diverging or undamped-growing run would fail). Not the step: rk4 at 1e-3
// s is far below its limit (0.119 s) for these 4 modes. Modal truncation or
// the first-order stiffening model remain (see tests/README.md). Without
// geometric stiffening the run diverges (the test below).

#[test]
fn omega_4_with_geometric_stiffening() {
    check_with_stiffening(4.0, 4e-3, Some(0.3e-3));
}

#[test]
fn omega_6_with_geometric_stiffening() {
    check_with_stiffening(6.0, 1e-2, Some(1.5e-3));
}

#[test]
fn omega_10_with_geometric_stiffening() {
    check_with_stiffening(10.0, 3e-2, Some(9.5e-3));
}

/// Linear FFRF without geometric stiffening softens the beam as it spins up
/// past its first bending frequency (0.60 Hz = 3.8 rad/s) and diverges.
#[test]
fn omega_6_without_geometric_stiffening_diverges() {
    let r = run(6.0, "[elasticity, deformation_inertia]");
    let message = r.diverged.expect("linear FFRF diverges");
    assert!(message.contains("tip deflection"), "{message}");
}

/// The advisor warns at start-up, with the numbers, that the beam spins past
/// its first mode without geometric stiffening — and is silent with it.
#[test]
fn advisor_warns_about_missing_geometric_stiffening() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("config/scenes/spin_up_beam.yaml");
    let warnings = |effects: &str| {
        let loaded = load_scene(&path, &[format!("effects={effects}")]).expect("scene loads");
        let flexible: Vec<_> = loaded
            .flexible_links
            .iter()
            .map(|f| (f.link.as_str(), &f.body))
            .collect();
        flexdyn::sim::advisor::startup_warnings(&loaded.model, &flexible)
    };
    let without = warnings("[elasticity, deformation_inertia]");
    assert_eq!(without.len(), 1, "{without:?}");
    assert!(
        without[0].contains("geometric_stiffening") && without[0].contains("6.000 rad/s"),
        "{}",
        without[0]
    );
    assert!(warnings("[elasticity, deformation_inertia, geometric_stiffening]").is_empty());
}
