//! Long runs and many loops at the steps a user would choose (issue 15.5),
//! each against an exact reference: a rigid pendulum over a thousand periods
//! against its elliptic-function solution, and a chain of tens of four-bar
//! loops through flat singular configurations against its exact 1-DOF
//! reduction.

use std::collections::BTreeMap;
use std::f64::consts::{FRAC_PI_2, PI};

use crate::common;
use common::scenes::simulation;
use flexdyn::model::Model;
use flexdyn::sim::{Controls, InitialConditions, Simulation};

/// Arithmetic–geometric mean of a and b (converges quadratically: 8
/// iterations reach round-off for these arguments; 30 are taken, as the
/// two means can stay one ulp apart for good).
fn agm(mut a: f64, mut b: f64) -> f64 {
    for _ in 0..30 {
        (a, b) = ((a + b) / 2.0, (a * b).sqrt());
    }
    a
}

/// Jacobi sn(u | m = k²) by the descending Landen (AGM) scheme, Abramowitz &
/// Stegun 16.4 (the values a_n, c_n of the AGM of 1 and √(1 − m), then
/// φ_N = 2^N a_N u and back down φ_{n−1} = (φ_n + asin(c_n sin φ_n / a_n))/2;
/// sn = sin φ_0).
fn jacobi_sn(u: f64, m: f64) -> f64 {
    let (mut a, mut b) = (1.0_f64, (1.0 - m).sqrt());
    let mut ca = vec![(a, m.sqrt())];
    while ca.last().expect("one").1.abs() > 1e-15 && ca.len() < 30 {
        let c = (a - b) / 2.0;
        (a, b) = ((a + b) / 2.0, (a * b).sqrt());
        ca.push((a, c));
    }
    let n = ca.len() - 1;
    let mut phi = 2f64.powi(n as i32) * ca[n].0 * u;
    for i in (1..=n).rev() {
        let (a_i, c_i) = ca[i];
        phi = (phi + (c_i * phi.sin() / a_i).asin()) / 2.0;
    }
    phi.sin()
}

/// The rigid pendulum of config/scenes/friction_pendulum.yaml without its
/// friction (`effects=[gravity]`): one uniform link, m = 1 kg, L = 1 m,
/// I_o = 1/3 kg m² about the pivot, released at rest 1 rad from hanging, the
/// scene's own solver (rk4, h = 1e-4 s, projection), 1000 periods.
///
/// Exact solution (e.g. Lawden, Elliptic Functions and Applications, §5.2):
/// with ω₀² = m g (L/2)/I_o, k = sin(θ₀/2), the angle from hanging is
/// θ(t) = 2 asin(k sn(K − ω₀ t | k²)), the period T = 4 K(k)/ω₀ and
/// K = π/(2 AGM(1, √(1 − k²))). Compared: θ at the 2000 quarter-period
/// passages through the bottom (where the speed is largest, so the phase
/// error shows at first order), the energy drift and the loop residual.
///
/// Measured (~50 s): period 1.746598537 s; worst angle error over the 2000
/// bottom passages 7.1e-7 rad (the last ones: a phase lag of 1.9e-7 s after
/// 1746 s, 1.1e-10 of the period), energy drift 2.6e-9 relative, residual
/// 0. Held to 2e-6 rad, 1e-8 at the end (a turning point) and 1e-8 in the
/// energy. A period wrong by 1e-6 relative would put the last passages
/// 6e-3 rad off, the small-angle period 2π/ω₀ (6.4 % short) radians.
#[test]
fn rigid_pendulum_keeps_its_phase_over_a_thousand_periods() {
    let mut sim = simulation("friction_pendulum", &["effects=[gravity]"]);
    let h = sim.config.step;
    assert_eq!(h, 1e-4, "the scene's own step");
    let (m, l, g): (f64, f64, f64) = (1.0, 1.0, 9.81);
    let i_o = m * l * l / 3.0;
    let w0 = (m * g * l / 2.0 / i_o).sqrt();
    let theta0: f64 = 1.0;
    let k = (theta0 / 2.0).sin();
    let big_k = PI / (2.0 * agm(1.0, (1.0 - k * k).sqrt()));
    let period = 4.0 * big_k / w0;
    let exact = |t: f64| 2.0 * (k * jacobi_sn(big_k - w0 * t, k * k)).asin();
    // joint coordinate = angle from +x; hanging is −π/2
    let angle = |sim: &mut Simulation| {
        sim.observe(&Controls::NONE).expect("observable").joints[0].position + FRAC_PI_2
    };
    assert!((angle(&mut sim) - theta0).abs() < 1e-12);

    let periods = 1000;
    let n = (periods as f64 * period / h).floor() as u64;
    let mut worst: f64 = 0.0;
    let mut next_quarter = 1u64; // passages at (2j − 1) T/4
    for step in 1..=n {
        sim.step(&Controls::NONE)
            .unwrap_or_else(|d| panic!("{}", d.message));
        let t_q = (2 * next_quarter - 1) as f64 * period / 4.0;
        let t = step as f64 * h;
        if t >= t_q - h / 2.0 {
            let err = (angle(&mut sim) - exact(t)).abs();
            worst = worst.max(err);
            next_quarter += 1;
        }
    }
    let t_end = n as f64 * h;
    let end_err = (angle(&mut sim) - exact(t_end)).abs();
    let drift = sim.stats.energy_max_drift / sim.stats.energy_initial.abs();
    println!(
        "period {period:.12} s; {} bottom passages, worst angle error {worst:.3e} rad; at {t_end:.1} s {end_err:.3e} rad; energy drift {drift:.3e} relative; residual {:.3e}",
        next_quarter - 1,
        sim.stats.residual_position_max
    );
    assert!(next_quarter > 2 * periods as u64 - 2);
    assert!(worst < 2e-6, "phase: worst angle error {worst:.3e} rad");
    assert!(end_err < 1e-8, "angle error at the end {end_err:.3e} rad");
    assert!(drift < 1e-8, "energy drift {drift:.3e} relative");
    assert!(sim.stats.residual_position_max < 1e-10);
}

/// The IFToMM N-four-bar family generalised to `n` loops, as
/// `flexdyn::bench::n_four_bar` writes it (n + 1 cranks of length L pivoted
/// on the ground at x = i L, their tips joined by n couplers of length L,
/// every bar uniform of mass m; every loop a parallelogram, so the couplers
/// translate), loaded from a temporary directory like a user's file.
fn four_bar_chain(n: usize, m: f64, l: f64) -> Model {
    use flexdyn::bench::n_four_bar;
    let dir = std::env::temp_dir().join(format!("flexdyn-long-runs-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temporary directory");
    let bars = n_four_bar::Bars { length: l, mass: m };
    std::fs::write(dir.join("chain.urdf"), n_four_bar::urdf_with(n, bars)).expect("write");
    let scene = dir.join("chain.yaml");
    std::fs::write(&scene, n_four_bar::scene("chain.urdf", n, 1.0)).expect("write");
    let loaded = flexdyn::load::load_scene(&scene, &[]).unwrap_or_else(|e| panic!("{e}"));
    let _ = std::fs::remove_dir_all(&dir);
    loaded.model
}

/// A chain of 20 four-bar loops (21 cranks, 20 couplers of 0.2 m and
/// 0.2 kg) started upright at 6 rad/s, so it turns over and over, passing
/// the flat configuration (all bars on one line, where every loop is at its
/// change point and the constraint Jacobian loses 20 more ranks) three times
/// in 1 s, with rk4 + projection at h = 1e-3 s, the step of the shipped loop
/// scenes. (1 s only: the dense solve of 41 bodies costs ~10 ms a step on
/// a loaded machine. 10 loops, measured: angle error 2e-9 rad, cranks
/// equal to 1.5e-11 rad, energy drift 9.3e-10 relative, residual 1e-12 m.) Against the exact 1-DOF reduction: the crank angle, every crank
/// equal to the first (the parallelogram branch kept through every flat
/// passage), the energy and the loop residual. A chain that switched one
/// loop to its antiparallelogram branch at a flat passage would leave its
/// crank radians away; the reduction with a wrong count of bars (N instead
/// of N + 1 cranks) misses the angle by 0.1 rad within a turn.
#[test]
fn twenty_four_bar_loops_pass_their_flat_configurations() {
    let (n, m, l) = (20, 0.2, 0.2);
    let model = four_bar_chain(n, m, l);
    let crank_joints: Vec<usize> = (0..=n)
        .map(|i| {
            let name = format!("crank{i}");
            model
                .joints
                .iter()
                .position(|j| j.name == name)
                .expect("crank joint")
        })
        .collect();
    let mut velocities = BTreeMap::new();
    velocities.insert(crank_joints[0], 6.0);
    let initial = InitialConditions {
        positions: BTreeMap::new(),
        velocities,
        ..Default::default()
    };
    let config = common::projected(flexdyn::integrate::Method::Rk4, 1e-3);
    let mut sim = Simulation::new(model, config, &initial).expect("assembles");
    let rate0 = sim.observe(&Controls::NONE).expect("observable").joints[crank_joints[0]].velocity;
    assert!((rate0 - 6.0).abs() < 1e-12, "initial crank rate {rate0}");
    let t_end = 1.0;
    let steps = (t_end / 1e-3_f64).round() as u64;
    let (mut flat_passes, mut prev_sin, mut branch) = (0, 1.0_f64, 0.0_f64);
    let mut unwrapped = FRAC_PI_2;
    let mut prev_raw = 0.0_f64;
    for _ in 0..steps {
        sim.step(&Controls::NONE)
            .unwrap_or_else(|d| panic!("{}", d.message));
        let snap = sim.observe(&Controls::NONE).expect("observable");
        let raw = snap.joints[crank_joints[0]].position;
        unwrapped += (raw - prev_raw + PI).rem_euclid(2.0 * PI) - PI;
        prev_raw = raw;
        // sin φ changes sign at the flat configurations φ = jπ
        if unwrapped.sin() * prev_sin < 0.0 {
            flat_passes += 1;
        }
        prev_sin = unwrapped.sin();
        for &j in &crank_joints[1..] {
            let d = (snap.joints[j].position - raw + PI).rem_euclid(2.0 * PI) - PI;
            branch = branch.max(d.abs());
        }
    }
    let reference = crate::common::four_bar_chain::crank_angle(n, l, FRAC_PI_2, rate0, t_end);
    let drift = sim.stats.energy_max_drift / sim.stats.energy_initial.abs();
    println!(
        "{flat_passes} flat passages; crank {unwrapped:.9} vs {reference:.9} rad; branch {branch:.2e} rad; energy drift {drift:.2e} relative; residual {:.2e} m",
        sim.stats.residual_position_max
    );
    assert!(flat_passes >= 3, "{flat_passes} flat passages");
    assert!(
        (unwrapped - reference).abs() < 1e-6,
        "crank angle at {t_end} s: {unwrapped:.9} vs {reference:.9}"
    );
    assert!(branch < 1e-9, "a crank left the others by {branch:.3e} rad");
    assert!(drift < 1e-6, "energy drift {drift:.3e} relative");
    assert!(sim.stats.residual_position_max < 1e-10);
}
