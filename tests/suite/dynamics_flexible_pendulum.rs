//! Flexible pendulum against two independent geometrically nonlinear
//! references: the ANCF cable (32 elements; values given in the dynamics
//! issue): chord angle pin → tip −1.661126 rad at t = 0.5 s and −3.133443
//! rad at t = 1.0 s; tip deflection relative to the tangent at the pin
//! oscillating at 73.30 Hz with a peak of 0.2725 mm over the first second;
//! and the whole tip-deflection and chord-angle history of the Hencky chain
//! (tests/data/flexible_pendulum_reference.py: rigid rods and rotational
//! springs, no modes, no floating frame; N = 20/40 Richardson-extrapolated).

use crate::common;

use flexdyn::dynamics::Stabilization;
use flexdyn::integrate::Method;
use flexdyn::sim::{Controls, InitialConditions, Simulation, SolverConfig};

struct Run {
    chord_05: f64,
    chord_10: f64,
    /// (t, tip deflection) every step.
    deflection: Vec<(f64, f64)>,
    /// The unwrapped chord angle every step (at the times of `deflection`).
    chord: Vec<f64>,
}

fn run(model: flexdyn::model::Model) -> Run {
    let config = SolverConfig {
        method: Method::Rk4,
        step: 1e-4,
        stabilization: Stabilization::Projection {
            tolerance: 1e-12,
            max_iterations: 10,
        },
    };
    let mut sim = Simulation::new(model, config, &InitialConditions::default()).expect("assembles");
    let mut chord_prev = 0.0;
    let mut out = Run {
        chord_05: 0.0,
        chord_10: 0.0,
        deflection: Vec::new(),
        chord: Vec::new(),
    };
    for step in 1..=10_000u32 {
        sim.step(&Controls::NONE).expect("no divergence");
        let snap = sim.observe(&Controls::NONE).expect("observable");
        let d = &snap.deformations[0];
        let tip_link = d.node_positions.last().expect("nodes").coords;
        let link = &snap.links[0];
        let tip_world = link.position + link.orientation * tip_link;
        // unwrap the chord angle through ±π
        let raw = tip_world.y.atan2(tip_world.x);
        let chord = chord_prev
            + (raw - chord_prev + std::f64::consts::PI).rem_euclid(2.0 * std::f64::consts::PI)
            - std::f64::consts::PI;
        chord_prev = chord;
        out.deflection.push((snap.time, d.tip_displacement.y));
        out.chord.push(chord);
        if step == 5_000 {
            out.chord_05 = chord;
        }
        if step == 10_000 {
            out.chord_10 = chord;
        }
    }
    out
}

/// Frequency of the elastic oscillation and the peak |deflection|. The
/// deflection is a slow quasi-static part (gravity and centrifugal load
/// following the swing) plus the oscillation; the slow part is removed by a
/// moving average over one nominal period (1/73.3 s), and the frequency is
/// the count of upward zero crossings of the rest per unit time.
pub(crate) fn frequency_and_peak(series: &[(f64, f64)]) -> (f64, f64) {
    let h = series[1].0 - series[0].0;
    let w = (1.0 / (73.3 * h)).round() as usize;
    let mut crossings = Vec::new();
    let mut prev: Option<f64> = None;
    for i in w..series.len() - w {
        let mean: f64 = series[i - w / 2..i - w / 2 + w]
            .iter()
            .map(|p| p.1)
            .sum::<f64>()
            / w as f64;
        let r = series[i].1 - mean;
        if let Some(p) = prev {
            if p < 0.0 && r >= 0.0 {
                crossings.push(series[i].0);
            }
        }
        prev = Some(r);
    }
    let span = crossings[crossings.len() - 1] - crossings[0];
    let frequency = (crossings.len() - 1) as f64 / span;
    let peak = series.iter().map(|(_, d)| d.abs()).fold(0.0, f64::max);
    (frequency, peak)
}

/// `modes`: the label of the mode set in the messages.
fn check(modes: &str, model: flexdyn::model::Model, peak_tolerance: f64) {
    let r = run(model);
    assert!(
        (r.chord_05 - -1.661126).abs() < 2e-4,
        "{modes} modes: chord angle at 0.5 s {}",
        r.chord_05
    );
    assert!(
        (r.chord_10 - -3.133443).abs() < 2e-4,
        "{modes} modes: chord angle at 1.0 s {}",
        r.chord_10
    );
    let (f, peak) = frequency_and_peak(&r.deflection);
    assert!(
        (f / 73.30 - 1.0).abs() < 0.01,
        "{modes} modes: deflection frequency {f:.3} Hz"
    );
    assert!(
        (peak / 0.2725e-3 - 1.0).abs() < peak_tolerance,
        "{modes} modes: peak deflection {:.5} mm",
        peak * 1e3
    );
}

// The square section has pairs of equal bending modes (in plane and out of
// plane), so `count = 4` of the 3-D modes holds only two in-plane modes, `6`
// three and `8` four. Measured peaks: 0.2766 mm (4), 0.2712 (6), 0.2732
// (8), 0.2724 (12) against 0.2725: the 4-mode 3-D set is 1.5 % high from
// modal truncation, so its peak is held to 2 %. The 1 % for 4–8
// modes is met by spending the count on the swing plane (`plane="xy"`:
// four in-plane bending modes), and by the 3-D sets of 6 and 8. The
// in-plane set of 4 measures 0.2732 mm, the 3-D set of 8 to 1e-12: the
// out-of-plane modes it drops are not excited.

fn three_d(modes: usize) -> flexdyn::model::Model {
    common::flexible_pendulum(modes, 1.0)
}

#[test]
fn four_modes_match_ancf_reference() {
    check("4 (3-D)", three_d(4), 0.02);
}

#[test]
fn four_in_plane_modes_match_ancf_reference() {
    check("4 (plane xy)", common::flexible_pendulum_in_plane(4), 0.01);
}

#[test]
fn six_modes_match_ancf_reference() {
    check("6 (3-D)", three_d(6), 0.01);
}

#[test]
fn eight_modes_match_ancf_reference() {
    check("8 (3-D)", three_d(8), 0.01);
}

#[test]
fn eight_in_plane_modes_match_ancf_reference() {
    check("8 (plane xy)", common::flexible_pendulum_in_plane(8), 0.01);
}

/// Largest |deflection − reference| and |chord − reference| over the
/// samples of `series` (t, deflection, chord) that fall on the reference's
/// 1 ms grid, and the reference's peak |deflection|.
pub(crate) fn history_errors(series: &[(f64, f64, f64)]) -> (f64, f64, f64) {
    let reference = common::references::flexible_pendulum();
    let dt = reference[1].t - reference[0].t;
    let (mut deflection, mut chord, mut compared) = (0.0_f64, 0.0_f64, 0);
    for &(t, d, c) in series {
        let i = (t / dt).round() as usize;
        if (t - i as f64 * dt).abs() > 1e-9 || i >= reference.len() {
            continue;
        }
        let r = reference[i];
        assert!((r.t - t).abs() < 1e-9, "reference time {} vs {t}", r.t);
        deflection = deflection.max((d - r.deflection).abs());
        chord = chord.max((c - r.chord).abs());
        compared += 1;
    }
    assert!(
        compared >= 400,
        "only {compared} samples on the reference grid"
    );
    let peak = reference
        .iter()
        .map(|r| r.deflection.abs())
        .fold(0.0, f64::max);
    (deflection, chord, peak)
}

/// (t, deflection, chord) of `run` for `history_errors`.
fn series(r: &Run) -> Vec<(f64, f64, f64)> {
    r.deflection
        .iter()
        .zip(&r.chord)
        .map(|(&(t, d), &c)| (t, d, c))
        .collect()
}

// The Hencky chain of tests/data/flexible_pendulum_reference.py carries the
// section's rotary inertia ρI, as flexdyn's beam does (a line-mass chain,
// like the ANCF cable, swings 1.4e-4 rad ahead at 0.5 s). Its own error,
// the change of its Richardson extrapolation from N = 5/10 to 10/20, is
// 1.6e-5 m in the deflection and 2.8e-6 rad in the chord (the 10/20
// extrapolation itself is closer: N = 20 is 3.4e-6 m from it); its time
// error (h/2) 1e-8 m. Measured, flexdyn with 8 clamped 3-D modes (rk4 at
// 1e-4 s): chord history within 1.23e-5 rad, deflection history within
// 5.09e-5 m (18.6 % of the 0.2738 mm peak). The deflection error grows
// with time: a phase drift of the 73 Hz vibration (flexdyn 73.17 Hz, the
// chain 73.25 Hz), the same with 4 and 8 in-plane modes (so not modal
// truncation) and larger than the reference's error: the default effects
// leave out the geometric stiffness that the chain has built in (the test
// below, which adds it and bounds the history to 2e-5 m). A rigid
// pendulum misses the deflection by its peak, 2.74e-4 m, and a line mass
// the chord by 1.4e-4 rad. Bounds: 6e-5 m and 2.5e-5 rad.
#[test]
fn eight_modes_follow_the_hencky_chain_deflection_history() {
    let r = run(three_d(8));
    let (deflection, chord, peak) = history_errors(&series(&r));
    println!(
        "8 modes vs Hencky chain: deflection {:.3e} m ({:.2e} of the peak {:.4} mm), chord {chord:.2e} rad",
        deflection,
        deflection / peak,
        peak * 1e3
    );
    assert!(deflection < 6e-5, "deflection history {deflection:.3e} m");
    assert!(chord < 2.5e-5, "chord history {chord:.3e} rad");
    assert!(
        peak > 4.0 * 6e-5,
        "a rigid pendulum would pass: peak {peak:.3e} m"
    );
}

// What the deflection drift was (issue 15): flexdyn's default effects carry
// the deformation inertia, whose −ω² M part softens the bending under the
// swing, but not the geometric stiffness of the axial tension (gravity and
// the swing's centrifugal load) that the geometrically exact Hencky chain
// has built in: the two belong together (docs/theory.md §7). Measured
// (8 in-plane modes, rk4 at 1e-4 s; history errors against the chain):
//   deformation_inertia + geometric_stiffening: 73.256 Hz, deflection
//     1.25e-5 m, chord 3.2e-6 rad;
//   default (no stiffening):                    73.222 Hz, 5.37e-5 m, 1.40e-5 rad;
//   no deformation_inertia, no stiffening:      73.260 Hz, 2.68e-5 m, 4.35e-5 rad;
//   stiffening, no deformation_inertia:         73.302 Hz, 3.29e-5 m, 4.46e-5 rad.
// The chain's frequency by the same counter on its 1 ms grid is 73.298 Hz,
// quantised by the grid to about ±0.1 Hz, so the frequency cannot tell these
// models apart (they differ by 0.08 Hz at most); the deflection history,
// which integrates the phase over 73 periods, can. With both effects flexdyn
// is within the chain's own error (1.6e-5 m, the change of its Richardson
// extrapolation); the bound 2e-5 m is that error plus a quarter, and every
// model above without both effects fails it (the nearest by 2.68e-5 m), as
// the chord bound 1e-5 rad fails the runs without deformation inertia.
#[test]
fn with_geometric_stiffening_the_deflection_history_follows_the_hencky_chain() {
    use flexdyn::model::Effect;
    let variant = |add: &[Effect], drop: &[Effect]| {
        let mut model = common::flexible_pendulum_in_plane(8);
        for &e in add {
            model.effects.insert(e);
        }
        for &e in drop {
            model.effects.remove(e);
        }
        let r = run(model);
        let (f, _) = frequency_and_peak(&r.deflection);
        let (deflection, chord, _) = history_errors(&series(&r));
        println!("{add:?} without {drop:?}: {f:.4} Hz, deflection history {deflection:.3e} m, chord {chord:.3e} rad");
        (deflection, chord)
    };
    let (deflection, chord) = variant(&[Effect::GeometricStiffening], &[]);
    assert!(deflection < 2e-5, "deflection history {deflection:.3e} m");
    assert!(chord < 1e-5, "chord history {chord:.3e} rad");
    let (deflection, _) = variant(&[], &[Effect::DeformationInertia]);
    assert!(
        deflection > 2e-5,
        "without deformation_inertia: {deflection:.3e} m would pass"
    );
    let (deflection, _) = variant(&[], &[]);
    assert!(
        deflection > 2e-5,
        "without geometric_stiffening: {deflection:.3e} m would pass"
    );
}
