//! Consistent initial conditions (docs/theory.md §6, issue 3 item 5): the
//! four-bar assembled from a requested crank angle and rate, against the
//! closed-form position and velocity analysis of the planar four-bar
//! (config/robots/four_bar.urdf: ground 0.30, crank 0.10, coupler 0.30,
//! rocker 0.25 m), and a request no configuration satisfies.

use crate::common::scenes::{simulation, simulation_at};
use flexdyn::sim::Controls;

const GROUND: f64 = 0.30;
const CRANK: f64 = 0.10;
const COUPLER: f64 = 0.30;
const ROCKER: f64 = 0.25;
/// World angles of crank and rocker at joint value 0 (the URDF origins).
const CRANK_ZERO: f64 = std::f64::consts::FRAC_PI_2;
const ROCKER_ZERO: f64 = 1.725_386_416_335_536_4;

/// Rocker world angle θ₄ of the open branch for crank world angle θ₂: C is
/// the upper intersection of the circles |C − B| = b about the crank pin B
/// and |C − O₄| = c about the rocker pivot.
fn rocker_angle(theta2: f64) -> f64 {
    let b = (CRANK * theta2.cos(), CRANK * theta2.sin());
    let o4 = (GROUND, 0.0);
    let (dx, dy) = (o4.0 - b.0, o4.1 - b.1);
    let d = dx.hypot(dy);
    // Distance from B along B→O₄ to the chord, and the half chord.
    let along = (COUPLER * COUPLER - ROCKER * ROCKER + d * d) / (2.0 * d);
    let half = (COUPLER * COUPLER - along * along).sqrt();
    let (ux, uy) = (dx / d, dy / d);
    let c = (b.0 + along * ux - half * uy, b.1 + along * uy + half * ux);
    (c.1 - o4.1).atan2(c.0 - o4.0)
}

/// (rocker joint, rocker joint rate) assembled by flexdyn.
fn assembled(crank: f64, crank_rate: f64) -> (f64, f64) {
    let p = format!("initial.positions.crank_joint={crank}");
    let v = format!("initial.velocities.crank_joint={crank_rate}");
    let mut sim = simulation("four_bar", &[&p, &v]);
    let snap = sim.observe(&Controls::NONE).expect("observable");
    let joint = |name: &str| {
        snap.joints
            .iter()
            .find(|j| j.name == name)
            .unwrap_or_else(|| panic!("joint {name}"))
    };
    let c = joint("crank_joint");
    assert!(
        (c.position - crank).abs() < 1e-12,
        "crank held: {}",
        c.position
    );
    assert!(
        (c.velocity - crank_rate).abs() < 1e-12,
        "crank rate held: {}",
        c.velocity
    );
    assert!(
        sim.ws.constraints.g.amax() < 1e-12,
        "loop residual {:.3e}",
        sim.ws.constraints.g.amax()
    );
    let r = joint("rocker_joint");
    (r.position, r.velocity)
}

/// The branch the URDF is drawn in is kept: one Newton solve from the tree
/// configuration put crank 1.0 on the crossed branch (rocker 2.1607 rad)
/// and did not converge for 2.5; the continuation of the assembly follows
/// the open branch through the crank's full turn.
#[test]
fn four_bar_assembles_from_a_crank_angle_and_rate_on_the_open_branch() {
    for (crank, rate) in [
        (0.5, 2.0),
        (-1.0, -3.0),
        (1.0, 1.0),
        (2.5, 0.7),
        (-3.0, 0.2),
    ] {
        let theta2 = CRANK_ZERO + crank;
        let expected = rocker_angle(theta2) - ROCKER_ZERO;
        // dθ₄/dθ₂ by a central difference of the closed form (error ~1e-10).
        let e = 1e-6;
        let ratio = (rocker_angle(theta2 + e) - rocker_angle(theta2 - e)) / (2.0 * e);
        let (position, velocity) = assembled(crank, rate);
        assert!(
            (position - expected).abs() < 1e-10,
            "crank {crank}: rocker {position} against {expected}"
        );
        assert!(
            (velocity - ratio * rate).abs() < 1e-8,
            "crank {crank}: rocker rate {velocity} against {}",
            ratio * rate
        );
    }
}

#[test]
fn an_unreachable_request_cannot_be_assembled_and_says_so() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("config/scenes/four_bar.yaml");
    // Crank and rocker both held, at angles no coupler of 0.30 m can join.
    let overrides = vec![
        "initial.positions.crank_joint=0.0".to_string(),
        "initial.positions.rocker_joint=1.5".to_string(),
    ];
    let loaded = flexdyn::load::load_scene(&path, &overrides).expect("scene loads");
    let config = loaded.scene.solver.config();
    let initial = loaded.initial_conditions();
    let err = match flexdyn::sim::Simulation::new(loaded.model, config, &initial) {
        Ok(_) => panic!("an impossible configuration was assembled"),
        Err(e) => e.to_string(),
    };
    assert!(
        err.contains("cannot be assembled") && err.contains("residual"),
        "{err}"
    );
}

/// Every joint of the loop requested, consistently (as a user copying a
/// published state would): the values hold.
#[test]
fn a_consistent_request_of_both_crank_and_rocker_holds() {
    let crank = 0.5;
    let rocker = rocker_angle(CRANK_ZERO + crank) - ROCKER_ZERO;
    let p = format!("initial.positions.crank_joint={crank}");
    let r = format!("initial.positions.rocker_joint={rocker}");
    let mut sim = simulation("four_bar", &[&p, &r]);
    let snap = sim.observe(&Controls::NONE).expect("observable");
    let got = snap
        .joints
        .iter()
        .find(|j| j.name == "rocker_joint")
        .expect("rocker")
        .position;
    assert!(
        (got - rocker).abs() < 1e-12,
        "rocker {got} against {rocker}"
    );
}

/// Coupler world angle θ₃ of the open branch for crank world angle θ₂.
fn coupler_angle(theta2: f64) -> f64 {
    let theta4 = rocker_angle(theta2);
    let b = (CRANK * theta2.cos(), CRANK * theta2.sin());
    let c = (GROUND + ROCKER * theta4.cos(), ROCKER * theta4.sin());
    (c.1 - b.1).atan2(c.0 - b.0)
}

/// Every joint rate of the rigid four-bar from the crank rate alone: the
/// coupler's relative rate θ̇₃ − θ̇₂ and the loop joint's θ̇₄ − θ̇₃ from the
/// closed-form position analysis (central differences, error ~1e-10), and
/// no warning (one requested rate is always compatible with a 1-DOF loop).
#[test]
fn a_rigid_four_bar_given_the_crank_rate_gets_the_analytic_rates_of_every_joint() {
    for (crank, rate) in [(0.5, 2.0), (-1.0, -3.0), (2.5, 0.7)] {
        let p = format!("initial.positions.crank_joint={crank}");
        let v = format!("initial.velocities.crank_joint={rate}");
        let mut sim = simulation("four_bar", &[&p, &v]);
        assert!(
            sim.initial_warnings.is_empty(),
            "{:?}",
            sim.initial_warnings
        );
        let snap = sim.observe(&Controls::NONE).expect("observable");
        let rate_of = |name: &str| joint_rate(&snap, name);
        let theta2 = CRANK_ZERO + crank;
        let e = 1e-6;
        let d = |f: fn(f64) -> f64| (f(theta2 + e) - f(theta2 - e)) / (2.0 * e);
        let (w3, w4) = (d(coupler_angle) * rate, d(rocker_angle) * rate);
        for (name, expected) in [
            ("crank_joint", rate),
            ("crank_coupler", w3 - rate),
            ("rocker_joint", w4),
            ("coupler_rocker", w4 - w3),
        ] {
            let got = rate_of(name);
            assert!(
                (got - expected).abs() < 1e-8,
                "crank {crank}: {name} rate {got} against {expected}"
            );
        }
        assert!(sim.ws.constraints.gdot.amax() < 1e-12);
    }
}

/// Crank and rocker rates both requested, the rocker's inconsistent with the
/// crank's: the loop cannot keep both. The run starts on the velocity
/// constraints (every joint equation holds) with the least-squares rates,
/// and a warning names the joints and their residuals. The same request
/// with the consistent rocker rate keeps both and warns of nothing.
#[test]
fn an_inconsistent_rate_request_is_warned_of_naming_the_joints() {
    let (crank, rate) = (0.5, 2.0);
    let theta2 = CRANK_ZERO + crank;
    let e = 1e-6;
    let consistent = (rocker_angle(theta2 + e) - rocker_angle(theta2 - e)) / (2.0 * e) * rate;
    let p = format!("initial.positions.crank_joint={crank}");
    let v = format!("initial.velocities.crank_joint={rate}");
    let r = format!("initial.velocities.rocker_joint={consistent}");
    let sim = simulation("four_bar", &[&p, &v, &r]);
    assert!(
        sim.initial_warnings.is_empty(),
        "{:?}",
        sim.initial_warnings
    );

    let r = format!("initial.velocities.rocker_joint={}", consistent + 1.0);
    let mut sim = simulation("four_bar", &[&p, &v, &r]);
    let w = sim.initial_warnings.join("\n");
    assert!(
        w.contains("'crank_joint' cannot be kept") && w.contains("'rocker_joint' cannot be kept"),
        "{w}"
    );
    assert!(w.contains("residual"), "{w}");
    let snap = sim.observe(&Controls::NONE).expect("observable");
    assert!(
        sim.ws.constraints.gdot.amax() < 1e-12,
        "velocity residual {:.3e}",
        sim.ws.constraints.gdot.amax()
    );
    // Least squares of (ω₂ − 2)² + (ω₄ − ω₄*)² on ω₄ = k ω₂: between the two requests.
    let crank_rate = snap
        .joints
        .iter()
        .find(|j| j.name == "crank_joint")
        .expect("crank")
        .velocity;
    let k = consistent / rate;
    let expected = (rate + k * (consistent + 1.0)) / (1.0 + k * k);
    assert!(
        (crank_rate - expected).abs() < 1e-9,
        "crank rate {crank_rate} against the least-squares {expected}"
    );
}

/// Simeon's slider-crank (tests/data/slider_crank_flexible.urdf: crank
/// L1 = 0.15 m, steel rod L2 = 0.30 m, 8 × 8 mm, 6 clamped modes, no
/// gravity) at dead centre with only the crank rate ω = 150 rad/s given.
/// With the crank pin A = L1(cos θ, sin θ) and the slider B = (x, 0) on the
/// rod's chord at angle φ, A + L2(cos φ, sin φ) = B; its y component
/// L1 sin θ + L2 sin φ = 0 differentiated at θ = φ = 0 gives
/// φ̇ = −(L1/L2) ω = −75 rad/s, so the rod joint turns at φ̇ − θ̇ = −225 rad/s
/// relative to the crank; the x component gives ẋ = −L1 sin θ θ̇ − L2 sin φ φ̇
/// = 0. The elastic rates stay zero (none were given).
///
/// The mass-weighted projection over all coordinates this replaces put the
/// missing loop velocity into the rod's modes: its tip deflected 9 cm within
/// 1 ms and the slider passed L1 + L2 (issue 15).
#[test]
fn a_flexible_rod_in_a_slider_crank_starts_with_the_rigid_loop_rates() {
    let scene = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data/slider_crank_flexible.yaml");
    let (l1, l2, omega) = (0.15, 0.30, 150.0);
    let mut sim = simulation_at(&scene, &[]);
    assert!(
        sim.initial_warnings.is_empty(),
        "{:?}",
        sim.initial_warnings
    );
    let snap = sim.observe(&Controls::NONE).expect("observable");
    let rate_of = |name: &str| joint_rate(&snap, name);
    let phi_dot = -(l1 / l2) * omega;
    for (name, expected) in [
        ("crank_joint", omega),
        ("rod_joint", phi_dot - omega),
        ("slider_joint", 0.0),
        ("rod_slider", -phi_dot),
    ] {
        let got = rate_of(name);
        assert!(
            (got - expected).abs() < 1e-9,
            "{name} rate {got} against {expected}"
        );
    }
    let rod = sim
        .model
        .bodies
        .iter()
        .position(|b| b.name == "rod")
        .expect("rod");
    let (o, nm) = (
        sim.compiled.layout.v_offset[rod],
        sim.compiled.layout.modes[rod],
    );
    assert_eq!(nm, 6);
    let modal = sim.state.dynamics.v.rows(o + 6, nm).amax();
    assert!(modal == 0.0, "modal rates {modal:e}");

    // 1 ms (the crank turns 0.15 rad). The rod's transverse inertia load
    // grows from 0 at dead centre as ω² L1 sin ωt ρA (a triangle along the
    // rod): its static deflection at ωt = 0.15 is ~0.2 mm at midspan,
    // ~0.6 mm at the tip in the rod's tangent frame; a suddenly started
    // elastic response at most doubles it. 2 mm bounds it well below the
    // 9 cm of the old completion.
    let mut slider_max = f64::NEG_INFINITY;
    for _ in 0..1000 {
        sim.step(&Controls::NONE).expect("steps");
        let s = sim.observe(&Controls::NONE).expect("observable");
        let x = s
            .joints
            .iter()
            .find(|j| j.name == "slider_joint")
            .expect("slider")
            .position;
        slider_max = slider_max.max(x);
    }
    let tip = sim.stats.max_tip_displacement[0];
    eprintln!("max tip {tip:e}, slider max {slider_max:e}");
    assert!(tip < 2e-3, "tip deflection {tip:e} m");
    // The slider never passes L1 + L2 by more than the rod's axial
    // stretch (EA = 1.28e7 N against inertia loads of a few hundred N: < 1e-4 m).
    assert!(slider_max < 1e-5, "slider {slider_max:e} m beyond L1 + L2");
}

/// The rate of the joint `name` in `snap`.
fn joint_rate(snap: &flexdyn::sim::Snapshot, name: &str) -> f64 {
    snap.joints
        .iter()
        .find(|j| j.name == name)
        .unwrap_or_else(|| panic!("joint {name}"))
        .velocity
}
