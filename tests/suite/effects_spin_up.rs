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
    run_overriding(omega, effects, integrator, step, &[])
}

/// `run_with` with further scene overrides (`extra`, e.g. `modes=12`).
fn run_overriding(omega: f64, effects: &str, integrator: &str, step: f64, extra: &[&str]) -> Run {
    let mut overrides = vec![
        format!("solver.integrator={integrator}"),
        format!("solver.step={step}"),
        format!("drives.hub_joint={{position: {{spin_up: {{omega: {omega}, ramp_time: 15.0}}}}}}"),
        format!("effects={effects}"),
    ];
    overrides.extend(extra.iter().map(|e| e.to_string()));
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
// The ramp error grows with Ω; at ω = 10 it is mostly truncation too (12
// modes: 2.08e-3, the first-order model's own limit, see below). The
// tolerances are about twice the measured differences. After the ramp at ω = 10 the N = 40/80 reference
// (good to 0.14 mm) shows flexdyn's 4 modes off by as much as the vibration
// itself (out of phase). That is modal truncation (the tests below: the
// first-order model with the same 2 in-plane modes misses the chain by the
// same 6.430 mm, and 12 modes by 0.080 mm), so the bound after the ramp is
// that truncation plus the chain's own error, 6.43 + 0.14 → 6.6 mm. Not the
// step: rk4 at 1e-3 s is far below its limit (0.119 s) for these 4 modes.
// Without geometric stiffening the run diverges (the test below).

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
    check_with_stiffening(10.0, 3e-2, Some(6.6e-3));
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

/// tests/data/spin_up_first_order.csv: the Ω = 10 tip history of the
/// first-order stiffening model with `modes` in-plane modes (2, 4, 6, 8).
fn first_order(modes: usize) -> Vec<(f64, f64)> {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/spin_up_first_order.csv");
    let text = std::fs::read_to_string(&path).expect("tests/data/spin_up_first_order.csv");
    let mut lines = text.lines().filter(|l| !l.starts_with('#'));
    let header: Vec<&str> = lines.next().expect("header").split(',').collect();
    let col = header
        .iter()
        .position(|h| *h == format!("y_modes_{modes}"))
        .unwrap_or_else(|| panic!("no column for {modes} modes: {header:?}"));
    lines
        .map(|l| {
            let v: Vec<f64> = l.split(',').map(|x| x.parse().expect("number")).collect();
            (v[0], v[col])
        })
        .collect()
}

fn omega_10_with(modes: usize) -> Run {
    let m = format!("modes={modes}");
    let r = run_overriding(
        10.0,
        "[elasticity, deformation_inertia, geometric_stiffening]",
        "rk4",
        1e-3,
        &[m.as_str()],
    );
    assert!(r.diverged.is_none(), "{modes} modes: {:?}", r.diverged);
    r
}

// What limits Ω = 10 (issue 15): tests/data/spin_up_first_order.py
// integrates the first-order stiffening model of docs/theory.md §7 (linear
// FFRF, centrifugal softening −Ω² M, K_G of the undeformed beam's
// centrifugal tension) independently of flexdyn (its own Hermite FE on 80
// elements, 2–8 in-plane modes, DOP853 at 1e-10). flexdyn's 3-D sets of 4,
// 8 and 12 modes hold 2, 4 and 6 in-plane bending modes (the square section
// pairs them) and follow that model with as many modes to 1.4e-7, 5.6e-7
// and 8.6e-7 m over the 20 s (flexdyn's 20-element mesh, rk4 at 1e-3 s);
// the bound 2e-6 m is 2.3e-6 of the 0.86 m amplitude. Known wrong models
// miss it by far more: K_G 1 % too large by 1.5e-2 m, no centrifugal
// softening by 0.47 m (measured with the script's model, 6 modes).
//
// Against the exact Hencky chain the first-order model converges with the
// mode count after the ramp (2, 4, 6, 8 modes: 6.43, 0.61, 0.080, 0.026 mm,
// the chain itself good to 0.137 mm): the 6.43 mm of the scene's 4 modes
// are modal truncation. During the ramp it converges to 1.80e-3 m (2.1e-3
// of the amplitude; minimum −0.85966 m against −0.85786 m): the first-order
// model's own error at 8.6 % tip deflection, the terms of order (w/L)²
// that it drops, which no mode count removes.

/// flexdyn equals the first-order stiffening model mode for mode.
#[test]
fn omega_10_equals_the_first_order_model_at_each_mode_count() {
    for (modes, in_plane) in [(4usize, 2usize), (8, 4), (12, 6)] {
        let r = omega_10_with(modes);
        let model = first_order(in_plane);
        let mut worst = 0.0f64;
        for &(t, y) in &r.history {
            let i = (t / 0.05).round() as usize;
            assert!((model[i].0 - t).abs() < 1e-9, "time {t} vs {}", model[i].0);
            worst = worst.max((y - model[i].1).abs());
        }
        println!("ω = 10, {modes} modes vs the first-order model with {in_plane}: {worst:.3e} m");
        assert!(
            worst < 2e-6,
            "{modes} modes: {worst:.3e} m from the first-order model"
        );
    }
}

/// With 12 modes (6 in the plane) Ω = 10 follows the exact chain after the
/// ramp to 0.080 mm (bound 0.25 mm: the chain's own 0.137 mm plus the
/// first-order model's 6-mode truncation, 0.080 mm); the scene's 4 modes
/// miss by 6.43 mm. During the ramp 2.08e-3 of the amplitude (bound 3e-3:
/// the first-order model's limit, 2.1e-3, see above); 4 modes 1.72e-2.
#[test]
fn omega_10_with_twelve_modes_follows_the_chain_after_the_ramp() {
    let r = omega_10_with(12);
    let (ramp, after, amplitude, after_amp) = errors(&r, 10.0);
    println!(
        "ω = 10, 12 modes: ramp error {ramp:.3e} of {amplitude:.4} m; after the ramp {:.3} mm (reference ±{:.3} mm)",
        after * 1e3,
        after_amp * 1e3
    );
    assert!(ramp < 3e-3, "ramp error {ramp:.3e}");
    assert!(after < 0.25e-3, "after the ramp {:.3} mm", after * 1e3);
}
