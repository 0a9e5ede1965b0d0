//! Simeon's flexible slider-crank (issue 15 item 1): a flexible rod inside a
//! closed loop. B. Simeon, "Modelling a flexible slider crank mechanism by
//! a mixed system of DAEs and PDEs", Math. Modelling of Systems 2, 1-18
//! (1996); the IVP Test Set's `crank` problem (Simeon 1998, parameters and
//! the reference values at t = 0.1 s from its `crank.f`): crank
//! L1 = 0.15 m turned at Ω = 150 rad/s, steel rod L2 = 0.30 m, 8 × 8 mm,
//! E = 2e11 Pa, ρ = 7870 kg/m³, sliding block 0.075552 kg, no gravity.
//!
//! flexdyn's model (tests/data/slider_crank_flexible.urdf): a prescribed
//! crank, the rod from the FE beam with clamped modes in the x-y plane (its
//! frame is the tangent frame at the crank pin), a `<loop_joint>` to the
//! prismatic slider. The reference (tests/data/slider_crank_reference.py,
//! CSV in tests/data/) is an independent Ritz model of the same continuum in
//! the chord frame with the von Kármán strain u′ + ½w′² (4 axial and 8
//! lateral Ritz functions, scipy DOP853), started like flexdyn at dead
//! centre with the rod undeformed and the loop rates of a rigid rod.

use std::path::Path;

use flexdyn::sim::{Controls, Simulation, Snapshot};

use crate::common::scenes::simulation_at;

const L1: f64 = 0.15;
const L2: f64 = 0.30;
const OMEGA: f64 = 150.0;

/// One reference row: t, slider displacement from L1 + L2 (m), chord angle
/// (rad), lateral midspan deflection relative to the chord (m), axial
/// stretch of the rod (m).
type Row = [f64; 5];

fn reference() -> Vec<Row> {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/slider_crank_reference.csv");
    let text = std::fs::read_to_string(&path).expect("tests/data/slider_crank_reference.csv");
    text.lines()
        .filter(|l| !l.starts_with('#') && !l.starts_with("t_s"))
        .map(|l| {
            let v: Vec<f64> = l.split(',').map(|x| x.parse().expect("number")).collect();
            [v[0], v[1], v[2], v[3], v[4]]
        })
        .collect()
}

/// The scene with the test set's prescribed crank and `modes` clamped modes.
fn simeon(modes: usize, extra: &[&str]) -> Simulation {
    let scene = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/slider_crank_flexible.yaml");
    let modes = format!("modes={modes}");
    let drive = format!(
        "drives.crank_joint={{position: {{linear: {{position: 0.0, velocity: {OMEGA}}}}}}}"
    );
    let mut overrides = vec![modes.as_str(), drive.as_str(), "initial={}"];
    overrides.extend_from_slice(extra);
    simulation_at(&scene, &overrides)
}

/// (slider displacement, chord angle, midspan deflection relative to the
/// chord) of a snapshot. The chord joins the crank pin A (the rod's first
/// node, on its frame origin) and the loop joint B (its last node).
fn observed(snap: &Snapshot) -> [f64; 3] {
    let joint = |name: &str| {
        snap.joints
            .iter()
            .find(|j| j.name == name)
            .unwrap_or_else(|| panic!("joint {name}"))
            .position
    };
    let (theta, s) = (joint("crank_joint"), joint("slider_joint"));
    let chord = (-L1 * theta.sin()).atan2(L1 + L2 + s - L1 * theta.cos());
    let nodes = &snap.deformations[0].node_positions;
    assert_eq!(nodes.len() % 2, 1, "a node at midspan");
    let (a, b, m) = (nodes[0], nodes[nodes.len() - 1], nodes[nodes.len() / 2]);
    let e = (b - a).normalize();
    let d = m - a;
    [s, chord, e.x * d.y - e.y * d.x]
}

/// Largest |flexdyn − reference| of each observed quantity over the
/// reference samples up to `until`; also the run's position residual.
fn errors(sim: &mut Simulation, reference: &[Row], until: f64) -> ([f64; 3], f64) {
    let h = sim.config.step;
    let mut worst = [0.0f64; 3];
    let from = sim.time();
    for row in reference
        .iter()
        .filter(|r| r[0] > from + 1e-12 && r[0] <= until + 1e-12)
    {
        let steps = ((row[0] - sim.time()) / h).round() as usize;
        for _ in 0..steps {
            sim.step(&Controls::NONE).expect("steps");
        }
        assert!((sim.time() - row[0]).abs() < 1e-12);
        let snap = sim.observe(&Controls::NONE).expect("observable");
        let got = observed(&snap);
        for k in 0..3 {
            worst[k] = worst[k].max((got[k] - row[k + 1]).abs());
        }
    }
    (worst, sim.stats.residual_position_max)
}

/// The test set's 4-Ritz solution at t = 0.1 s (IVP Test Set, `crank.f`,
/// subroutine `solut`): chord angle φ₂ = −0.331173498825626 rad, block
/// x₃ = 0.169737332842786 m. Its model differs from this one in the start
/// (the test set's `init` starts with elastic coordinates and rates that are
/// not zero, q̇₁ = 0.445 m/s: a free lateral vibration of ~0.35 mm; this
/// scene starts undeformed), in its axial ansatz (one quadratic element) and
/// in its two lateral functions. Those change the elastic part of x₃ and φ₂
/// (the axial stretch, ~1e-5 m, and its effect on the chord angle), not the
/// rigid kinematics. Measured: flexdyn (6 modes) is 4.9e-6 rad and 4.6e-6 m
/// from the test set, the rigid kinematics 9.6e-6 rad and 8.8e-6 m: the
/// five digits that agree are the rigid motion plus about half the test
/// set's elastic correction. So this comparison alone cannot tell flexdyn
/// from a rigid rod (which the convergence test above does); it catches a
/// wrong loop closure (the slider off the rod end, the crossed branch, a
/// crank phase error), which misses by 1e-3 and more. 1e-5 holds it to
/// the digits the models share.
#[test]
fn the_test_sets_solution_at_0_1_s_is_reproduced_to_the_rigid_kinematics_digits() {
    let (phi2, x3) = (-0.331173498825626, 0.169737332842786);
    let mut sim = simeon(6, &["solver.step=5e-6"]);
    let steps = (0.1 / sim.config.step).round() as usize;
    for _ in 0..steps {
        sim.step(&Controls::NONE).expect("steps");
    }
    let snap = sim.observe(&Controls::NONE).expect("observable");
    let [s, chord, _] = observed(&snap);
    let x = L1 + L2 + s;
    let theta: f64 = OMEGA * 0.1;
    let rigid_phi = -(L1 / L2 * theta.sin()).asin();
    let rigid_x = L1 * theta.cos() + L2 * rigid_phi.cos();
    eprintln!(
        "t = 0.1 s: chord {chord:.9} (test set {phi2}, rigid {rigid_phi:.9}), \
         x3 {x:.9} (test set {x3}, rigid {rigid_x:.9})"
    );
    assert!((chord - phi2).abs() < 1e-5, "chord angle {chord}");
    assert!((x - x3).abs() < 1e-5, "x3 {x}");
}

/// Through the stiff start (the axial mode at 4.2 kHz and the bending
/// modes, excited at t = 0 by the crank pin's centripetal acceleration
/// ω² L1 = 3375 m/s² along the rod) every integrator with projection, and
/// generalized-α on its own index-3 iteration, stays on the constraint
/// manifold: max |g| ≤ 1e-9 over 0.01 s (the crank's first 1.5 rad).
///
/// Over the first millisecond, while the deflection is small (0.11 mm),
/// each also follows the reference: the midspan deflection within 3 % of its
/// 1 ms value (rk4 measured 1.14 %: these runs leave out the stiffening,
/// which the von Kármán reference has and which changes its 1 ms value by
/// 0.84 %) and the slider within 1e-5 m (the axial stretch the reference
/// carries is 3.3e-5 m). Later the stiffening matters (tens of per cent):
/// the convergence test below.
#[test]
fn every_integrator_stays_on_the_manifold_through_the_stiff_start() {
    let reference = reference();
    let early = reference
        .iter()
        .find(|r| (r[0] - 0.001).abs() < 1e-12)
        .expect("a sample at 1 ms")[3]
        .abs();
    for extra in [
        &["solver.integrator=rk4", "solver.step=5e-6"][..],
        &[
            "solver.integrator=dopri5",
            "solver.tolerance=1e-9",
            "solver.step=5e-5",
        ][..],
        &["solver.integrator=generalized_alpha", "solver.step=1e-5"][..],
    ] {
        let mut sim = simeon(6, extra);
        let (e, _) = errors(&mut sim, &reference, 0.001);
        let (_, residual) = errors(&mut sim, &reference, 0.01);
        eprintln!(
            "{extra:?}: residual {residual:.1e}; to 1 ms: midspan error {:.3e} m ({:.2} % of {early:.3e}), slider {:.3e} m",
            e[2],
            100.0 * e[2] / early,
            e[0]
        );
        assert!(residual <= 1e-9, "{extra:?}: residual {residual:e}");
        assert!(e[2] < 0.03 * early, "{extra:?}: midspan error {:e}", e[2]);
        assert!(e[0] < 1e-5, "{extra:?}: slider error {:e}", e[0]);
    }
}

/// The rigid rod's kinematics at t: (slider displacement, chord angle).
fn rigid(t: f64) -> [f64; 2] {
    let theta = OMEGA * t;
    let phi = -(L1 / L2 * theta.sin()).asin();
    [L1 * theta.cos() + L2 * phi.cos() - (L1 + L2), phi]
}

// Over the test set's 0.1 s, against the von Kármán reference (the CSV:
// tests/data/slider_crank_reference.py, strain u′ + ½w′², 4 axial and 8
// lateral functions; 3/6 functions change it by 6.3e-6 m in the slider,
// 1.1e-5 rad in the chord angle and 4.5e-6 m in the midspan deflection),
// flexdyn with `geometric_stiffening` (docs/theory.md §7: first order, the
// loop joint's reaction lagged) at h = 2e-6 s (1e-6 s changes the 6-mode
// errors by 2.5e-6 m at most: not the step).
//
// Midspan deflection relative to the chord (peak 1.86 mm): through its
// first peak (to 5 ms) it converges with the mode count: 3.6e-5, 5.6e-6,
// 5.2e-6 m with 2, 4, 6 modes (at 4 ms 1.635 mm, the reference 1.6346 mm;
// without stiffening flexdyn has 2.156 mm there), bound 1e-5 m (twice the
// reference's own change). Over 0.1 s the
// errors grow to 2.9e-4, 1.3e-4 and 1.8e-4 m (2, 4, 6 modes): the
// kinematics below shift the phase. Bound 3.5e-4 m; 6 modes without
// stiffening miss by 9.7e-4 m, a rigid rod by the 1.86e-3 m peak.
//
// Slider and chord angle do not converge to the reference: flexdyn is
// 1.0e-4 to 1.2e-4 m and 1.4e-4 to 1.6e-4 rad off with every mode count,
// more than a rigid rod (4.1e-5 m, 6.6e-5 rad). That is the chord's
// length: flexdyn's deformation is linear in the modal coordinates, so in
// its tangent frame the end's lateral displacement w_B lengthens the chord
// by w_B²/2L (up to 6.5e-5 m) and bending does not shorten it, whereas the
// von Kármán rod shortens by ½∫w′² (~2e-5 m). The chord-length difference,
// measured, is 1.06e-4 m and tracks the slider error sample by sample.
// First-order stiffening has no foreshortening (docs/theory.md §7), so only
// that size is asserted: 1.3e-4 m and 1.8e-4 rad (6 modes without
// stiffening: 1.49e-4 m, 1.97e-4 rad).
//
// The lagged loop-joint reaction gives the explicit coupling a step limit
// far below the integrator's (rk4's is ~1e-4 s here): with stiffening,
// 4 modes run at h ≤ 3e-6 s and diverge at 4e-6 and 1e-5 s; 6 modes run at
// 5e-6 and diverge at 1e-5 and 2e-5 s; 8 modes run at 1e-6 s and diverge
// from 2e-6 s (generalized-α at 1e-5 s too); 2 modes run at 2e-5 s; without
// stiffening every count runs at 5e-6 s. The limit is roughly ω_max h ≈ 0.1
// for the highest mode. This is a defect of the lagged coupling, reported
// in tests/README.md and not fixed here. h = 2e-6 s is below the limit for
// 2, 4 and 6 modes.
#[test]
fn the_rod_converges_with_the_mode_count_toward_the_von_karman_reference() {
    let reference = reference();
    let mut rigid_err = [0.0f64; 3];
    for r in &reference {
        let [s, c] = rigid(r[0]);
        rigid_err[0] = rigid_err[0].max((s - r[1]).abs());
        rigid_err[1] = rigid_err[1].max((c - r[2]).abs());
        rigid_err[2] = rigid_err[2].max(r[3].abs());
    }
    println!(
        "rigid rod: slider {:.3e} m, chord {:.3e} rad, midspan {:.3e} m",
        rigid_err[0], rigid_err[1], rigid_err[2]
    );
    let stiff = "effects=[elasticity, deformation_inertia, geometric_stiffening]";
    let mut first_peak = Vec::new();
    for modes in [2usize, 4, 6] {
        let mut sim = simeon(modes, &[stiff, "solver.step=2e-6"]);
        let (early, _) = errors(&mut sim, &reference, 0.005);
        let (late, residual) = errors(&mut sim, &reference, 0.1);
        let e: Vec<f64> = (0..3).map(|k| early[k].max(late[k])).collect();
        println!(
            "{modes} modes with stiffening: to 5 ms midspan {:.3e} m; to 0.1 s slider {:.3e} m, chord {:.3e} rad, midspan {:.3e} m, residual {residual:.1e}",
            early[2], e[0], e[1], e[2]
        );
        assert!(residual <= 1e-9, "{modes} modes: residual {residual:e}");
        assert!(e[2] < 3.5e-4, "{modes} modes: midspan {:.3e} m", e[2]);
        assert!(e[0] < 1.3e-4, "{modes} modes: slider {:.3e} m", e[0]);
        assert!(e[1] < 1.8e-4, "{modes} modes: chord {:.3e} rad", e[1]);
        first_peak.push(early[2]);
    }
    assert!(
        first_peak[2] < first_peak[1] && first_peak[1] < first_peak[0],
        "the first peak does not converge with the mode count: {first_peak:?}"
    );
    assert!(
        first_peak[2] < 1e-5,
        "6 modes, first peak: {:.3e} m",
        first_peak[2]
    );
    let mut sim = simeon(6, &["solver.step=2e-6"]);
    let (linear, _) = errors(&mut sim, &reference, 0.1);
    println!(
        "6 modes without stiffening: slider {:.3e} m, chord {:.3e} rad, midspan {:.3e} m",
        linear[0], linear[1], linear[2]
    );
    assert!(
        linear[2] > 3.5e-4,
        "without stiffening {:.3e} m would pass",
        linear[2]
    );
    assert!(rigid_err[2] > 3.5e-4, "a rigid rod would pass");
}
