//! Free bodies in 3-D (issue 15.2): floating and planar joints.
//!
//! * A free flexible beam (tests/data/free_beam_3d.{urdf,yaml}: 1 m,
//!   0.3 × 0.1 m, E = 5e7 Pa, 6 free-free modes from 14 to 68 Hz) thrown
//!   spinning near its intermediate principal axis, no gravity, no damping:
//!   the reference is conservation. Linear momentum, angular momentum about
//!   the centre of mass and energy are computed here from the body's shape
//!   integrals (docs/theory.md §2: ū = ū₀ + S p, r = R + A ū) with the
//!   formulas written out below, not with flexdyn's mass matrix or energy.
//! * A rigid box thrown near its intermediate axis (Dzhanibekov effect)
//!   against an independent RK4 integration of Euler's equations
//!   I ω̇ + ω × I ω = 0 in the body frame, and the same beam made stiff
//!   (the rigid limit) against Euler's equations with the block's
//!   analytic inertia.
//! * A rigid slab on a tilted planar joint under gravity: a free body in
//!   2-D, its centre of mass on the analytic parabola, its angle growing at
//!   the initial rate, the constraints held; and the same slab started by
//!   `initial.planar` off the origin, turned, moving and spinning, against
//!   the parabola and constant rate from that start.

use std::collections::BTreeMap;
use std::path::Path;

use nalgebra::{Matrix3, UnitQuaternion, Vector3};

use flexdyn::dynamics::BodyKinematics;
use flexdyn::model::{Body, EffectSet, FlexibleBody, Joint, JointKind, Model, RigidInertia};
use flexdyn::sim::{Controls, FloatingStart, InitialConditions, Simulation};

use crate::common;

fn data(name: &str) -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data")
        .join(name)
}

/// Momenta and energy of one flexible body from its shape integrals:
///   S_t = S̄₀ + S̄ p,  E_kl = E⁰_kl + J_kl·p + J_lk·p + pᵀ S_kl p,
///   I_O = tr(E) 1 − E,  h_f,k = ε_kij (J_ij + pᵀ S_ij)·ṗ  (= ∫ρ ū × S ṗ),
///   L = m Ṙ + A (ω̄ × S_t + S̄ ṗ),
///   H_world = R × L + A (S_t × Aᵀ Ṙ + I_O ω̄ + h_f),
///   T = ½ m |Ṙ|² + Ṙ·A(ω̄ × S_t + S̄ ṗ) + ½ ω̄ᵀ I_O ω̄ + ω̄·h_f + ½ ṗᵀ (Σ_k S_kk) ṗ,
///   U = ½ Σ ω_i² p_i².
/// Returns (L, H about the centre of mass R + A S_t / m, T + U).
fn flexible_momenta(flex: &FlexibleBody, bk: &BodyKinematics) -> (Vector3<f64>, Vector3<f64>, f64) {
    let ig = &flex.integrals;
    let (p, pd) = (&bk.p, &bk.pdot);
    let s_t = ig.first_moment + &ig.s_bar * p;
    let mut e = ig.second_moment;
    let mut c = Matrix3::zeros(); // c_ij = (J_ij + pᵀ S_ij)·ṗ
    for k in 0..3 {
        for l in 0..3 {
            e[(k, l)] += ig.j_kl[k][l].dot(p)
                + ig.j_kl[l][k].dot(p)
                + (p.transpose() * &ig.s_kl[k][l] * p)[0];
            c[(k, l)] = ig.j_kl[k][l].dot(pd) + (p.transpose() * &ig.s_kl[k][l] * pd)[0];
        }
    }
    let i_o = Matrix3::identity() * e.trace() - e;
    let h_f = Vector3::new(
        c[(1, 2)] - c[(2, 1)],
        c[(2, 0)] - c[(0, 2)],
        c[(0, 1)] - c[(1, 0)],
    );
    let a = bk.rotation;
    let w = bk.omega_body;
    let s_pd = &ig.s_bar * pd;
    let rel = w.cross(&s_t) + s_pd;
    let l = bk.rdot_world * ig.mass + a * rel;
    let h_world =
        bk.r_world.cross(&l) + a * (s_t.cross(&(a.transpose() * bk.rdot_world)) + i_o * w + h_f);
    let centre = bk.r_world + a * s_t / ig.mass;
    let h_c = h_world - centre.cross(&l);
    let mut sum_skk = ig.s_kl[0][0].clone();
    sum_skk += &ig.s_kl[1][1];
    sum_skk += &ig.s_kl[2][2];
    let kinetic = 0.5 * ig.mass * bk.rdot_world.norm_squared()
        + bk.rdot_world.dot(&(a * rel))
        + 0.5 * w.dot(&(i_o * w))
        + w.dot(&h_f)
        + 0.5 * (pd.transpose() * &sum_skk * pd)[0];
    let elastic: f64 = flex
        .omega
        .iter()
        .zip(p.iter())
        .map(|(om, q)| 0.5 * om * om * q * q)
        .sum();
    (l, h_c, kinetic + elastic)
}

/// The free flexible beam over 10 s (rk4, h = 1e-4 s: h ω_max = 0.043, so
/// the scheme's own energy error, O((h ω)⁴) per period, is far below the
/// bounds), spun at 3 rad/s about its intermediate axis (I = 0.675, 6.82,
/// 7.36 kg·m² about the centre; λ = 2.45 /s, so it tumbles within the
/// run) with 0.05 rad/s about the beam axis. Conservation is the
/// reference: L and H_c to 1e-10 relative, energy to 1e-9 relative
/// (measured 1.4e-13, 7.6e-14, 1.0e-10). The same beam without
/// `deformation_inertia` (the rotation–deformation coupling of the mass
/// matrix frozen at the undeformed body) drifts in H_c by 1.3e-6 and in
/// energy by 4.5e-8 within 1 s (measured): 10⁴ and 45 times the bounds.
/// A dropped gyroscopic term ω × I ω keeps ω̄ constant, so H = A I ω̄ turns
/// with the body and misses by O(|H_c|).
/// Largest relative drift of (L, H_c, E) over `steps` steps of the free
/// beam scene with `overrides`, and the largest tip deflection.
fn free_beam_drift(overrides: &[&str], steps: usize) -> ([f64; 3], f64) {
    let mut sim = common::scenes::simulation_at(&data("free_beam_3d.yaml"), overrides);
    assert_eq!(sim.model.joints[0].kind, JointKind::Floating);
    assert_eq!(sim.model.constraint_equation_count(), 0);
    let flex = sim.model.bodies[0].flexible.clone().expect("flexible");
    let snap = sim.observe(&Controls::NONE).expect("observable");
    assert!(
        snap.joints.is_empty(),
        "a floating joint has no joint_states entry"
    );
    let (l0, h0, e0) = flexible_momenta(&flex, &sim.ws.bodies[0]);
    let mut drift = [0.0f64; 3];
    let mut max_tip = 0.0f64;
    for _ in 0..steps {
        sim.step(&Controls::NONE).expect("no divergence");
        let snap = sim.observe(&Controls::NONE).expect("observable");
        max_tip = max_tip.max(snap.deformations[0].tip_displacement.norm());
        let (l, h, e) = flexible_momenta(&flex, &sim.ws.bodies[0]);
        drift[0] = drift[0].max((l - l0).norm() / l0.norm());
        drift[1] = drift[1].max((h - h0).norm() / h0.norm());
        drift[2] = drift[2].max((e - e0).abs() / e0);
    }
    (drift, max_tip)
}

#[test]
fn free_flexible_beam_conserves_momenta_and_energy() {
    // The scene spins the beam about link y: check that y is the
    // intermediate principal axis (inertia about the centre, undeformed).
    let sim = common::scenes::simulation_at(&data("free_beam_3d.yaml"), &[]);
    let ig = &sim.model.bodies[0]
        .flexible
        .as_ref()
        .expect("flexible")
        .integrals;
    let c = ig.first_moment / ig.mass;
    let i_c = ig.inertia_origin()
        - (Matrix3::identity() * c.norm_squared() - c * c.transpose()) * ig.mass;
    println!("free beam: inertia about the centre {:.4}", i_c.diagonal());
    assert!(
        i_c[(0, 0)] < i_c[(1, 1)] && i_c[(1, 1)] < i_c[(2, 2)],
        "{i_c}"
    );
    let off = (i_c - Matrix3::from_diagonal(&i_c.diagonal())).amax();
    assert!(off < 1e-12 * i_c.amax(), "{i_c}");
    let ([dl, dh, de], max_tip) = free_beam_drift(&[], 100_000);
    println!("free beam 10 s: |ΔL|/|L| {dl:.2e}, |ΔH|/|H| {dh:.2e}, |ΔE|/E {de:.2e}, max tip deflection {max_tip:.2e} m");
    assert!(max_tip > 1e-5, "the beam must deform: {max_tip}");
    assert!(dl <= 1e-10, "linear momentum drifts by {dl:.2e}");
    assert!(dh <= 1e-10, "angular momentum drifts by {dh:.2e}");
    assert!(de <= 1e-9, "energy drifts by {de:.2e}");
    // The same beam without `deformation_inertia` (first moment, inertia
    // tensor and coupling integrals frozen at their undeformed values: the
    // rotation–deformation coupling of the mass matrix dropped) against the
    // same conservation laws over 1 s.
    let ([wl, wh, we], _) = free_beam_drift(&["effects=[elasticity]"], 10_000);
    println!(
        "without deformation_inertia, 1 s: |ΔL|/|L| {wl:.2e}, |ΔH|/|H| {wh:.2e}, |ΔE|/E {we:.2e}"
    );
    assert!(
        wh.max(wl).max(we) > 1e-8,
        "the bounds must see the dropped coupling"
    );
}

/// A rigid box on a floating joint from the world: mass 1 kg, principal
/// moments I = (1, 2, 3) kg·m² along the link axes.
fn tumbling_box() -> Model {
    Model {
        name: "tumbling_box".into(),
        ground_links: vec!["world".into()],
        bodies: vec![Body {
            name: "box".into(),
            inertia: RigidInertia {
                mass: 1.0,
                first_moment: Vector3::zeros(),
                inertia_origin: Matrix3::from_diagonal(&Vector3::new(1.0, 2.0, 3.0)),
            },
            flexible: None,
        }],
        joints: vec![Joint {
            name: "free".into(),
            kind: JointKind::Floating,
            parent: common::attach("world", None, 0.0),
            child: common::attach("box", Some(0), 0.0),
            axis: Vector3::x(),
            limit: None,
            damping: 0.0,
            friction: 0.0,
            is_loop: false,
        }],
        springs: vec![],
        drives: vec![],
        effects: EffectSet::default_set(),
        gravity: Vector3::zeros(),
    }
}

/// Euler's equations I ω̇ = −ω × I ω (principal axes, body frame) by
/// classical RK4 with step h, sampled every `every` steps.
fn euler_rk4(
    inertia: Vector3<f64>,
    w0: Vector3<f64>,
    h: f64,
    steps: usize,
    every: usize,
) -> Vec<Vector3<f64>> {
    let f = |w: &Vector3<f64>| -(w.cross(&inertia.component_mul(w))).component_div(&inertia);
    let mut w = w0;
    let mut out = vec![w];
    for k in 1..=steps {
        let k1 = f(&w);
        let k2 = f(&(w + k1 * (h / 2.0)));
        let k3 = f(&(w + k2 * (h / 2.0)));
        let k4 = f(&(w + k3 * h));
        w += (k1 + 2.0 * k2 + 2.0 * k3 + k4) * (h / 6.0);
        if k % every == 0 {
            out.push(w);
        }
    }
    out
}

/// The Dzhanibekov flip: spun at Ω = 5 rad/s about the intermediate axis
/// (I₂ = 2) with 0.1 rad/s about the others, the box turns over three
/// times in 10 s (the perturbation grows as exp(λt), λ = Ω √((I₂−I₁)(I₃−I₂)/(I₁I₃)) =
/// 2.9 /s at Ω = 5 rad/s). Reference: RK4 of Euler's equations at h =
/// 2.5e-5 s. Its difference from h = 5e-5 s (1.6e-10 rad/s, measured and
/// bounded below by 1e-9) is not truncation, which RK4's h⁴ would make 16
/// times smaller than at 5e-5 s, but round-off that the instability
/// amplifies between flips: the floor of any reference in f64. flexdyn
/// integrates the floating body's Newton–Euler equations in R, A, ω̄ with
/// rk4 at h = 1e-3 s (h Ω = 5e-3); its body-frame ω̄ follows the reference
/// to 1.7e-10 rad/s over 10 s and three flips (measured), bounded by 1e-8,
/// 60 times the reference's floor. A dropped gyroscopic term ω × I ω
/// leaves ω constant and misses by the flip itself, 2Ω = 10 rad/s.
#[test]
fn rigid_box_flips_like_eulers_equations() {
    let omega0 = Vector3::new(0.1, 5.0, 0.1);
    let mut floating = BTreeMap::new();
    floating.insert(
        0,
        FloatingStart {
            pose: nalgebra::Isometry3::identity(),
            linear_velocity: Vector3::new(0.3, 0.0, 0.0),
            angular_velocity: omega0,
        },
    );
    let initial = InitialConditions {
        floating,
        ..Default::default()
    };
    let h = 1e-3;
    let mut sim = Simulation::new(
        tumbling_box(),
        common::projected(flexdyn::integrate::Method::Rk4, h),
        &initial,
    )
    .expect("assembles");
    let inertia = Vector3::new(1.0, 2.0, 3.0);
    let reference = euler_rk4(inertia, omega0, 2.5e-5, 400_000, 40);
    let coarser = euler_rk4(inertia, omega0, 5e-5, 200_000, 20);
    let reference_error = reference
        .iter()
        .zip(&coarser)
        .map(|(a, b)| (a - b).norm())
        .fold(0.0, f64::max);
    assert!(
        reference_error < 1e-9,
        "the reference is not converged: {reference_error:.2e}"
    );
    let mut error = 0.0f64;
    let mut flips = 0;
    let mut sign = 1.0;
    for w_ref in &reference[1..=10_000] {
        sim.step(&Controls::NONE).expect("no divergence");
        let w = sim.state.dynamics.v.fixed_rows::<3>(3).into_owned();
        error = error.max((w - w_ref).norm());
        if w.y * sign < 0.0 {
            flips += 1;
            sign = -sign;
        }
    }
    let gyroscopic_miss = reference
        .iter()
        .map(|w| (w - omega0).norm())
        .fold(0.0, f64::max);
    println!(
        "Dzhanibekov 10 s: max |ω̄ − ω_ref| {error:.2e} rad/s (reference error {reference_error:.2e}), {flips} sign changes of ω_y, ω constant would miss by {gyroscopic_miss:.2}"
    );
    let reference_flips = reference
        .windows(2)
        .filter(|w| w[0].y * w[1].y < 0.0)
        .count();
    assert_eq!(flips, reference_flips, "sign changes of ω_y");
    assert!(flips >= 3, "the box must flip: {flips} sign changes of ω_y");
    assert!(gyroscopic_miss > 3.0);
    assert!(
        error <= 1e-8,
        "ω̄ leaves Euler's equations by {error:.2e} rad/s"
    );
    // The free body's centre moves at its initial velocity, to the
    // round-off of 10⁴ additions reaching 3 m (10⁴ · 2.2e-16 · 3 m ≈ 7e-12 m).
    let x = sim.state.dynamics.position(&sim.compiled.layout, 0);
    let dx = (x - Vector3::new(3.0, 0.0, 0.0)).norm();
    assert!(dx < 1e-11, "the centre is {dx:.2e} m off x = v t");
}

/// The slab of tests/data/planar_slab.urdf on its tilted planar joint,
/// gravity −z: started with an in-plane centre velocity v₀ and a rate ω
/// about the normal n, it moves as a free body in the plane: the centre on
/// c(t) = c₀ + v₀ t + ½ g_p t², g_p = g − (g·n) n, the orientation
/// Rot(n, ω t) A₀ (no torque about n acts about the centre: the constraint
/// force is along n and the constraint torques are normal to n, although
/// n is no principal axis). rk4 integrates the parabola exactly and the
/// rotation at h ω = 2e-3 to round-off; 1e-9 m and 1e-9 rad leave room for
/// the projection's 1e-12 per step. A planar joint that did not let the
/// body rotate, or that let it leave the plane, misses by the motion
/// itself (0.8 m, 2 rad); one that dropped gravity's in-plane part by
/// ½|g_p| t² = 8.2 m.
#[test]
fn slab_on_a_planar_joint_moves_as_a_free_body_in_the_plane() {
    let loaded = flexdyn::load::load_file(&data("planar_slab.urdf"), &[]).expect("loads");
    let model = loaded.model;
    assert_eq!(model.joints[0].kind, JointKind::Planar);
    assert_eq!(model.constraint_equation_count(), 3);
    let gravity = model.gravity;
    let c_bar = model.bodies[0].inertia.first_moment / model.bodies[0].inertia.mass;
    let h = 1e-3;
    let mut sim = Simulation::new(
        model,
        common::projected(flexdyn::integrate::Method::Rk4, h),
        &InitialConditions::default(),
    )
    .expect("assembles");
    let layout = sim.compiled.layout.clone();
    let a0 = sim.state.dynamics.orientation(&layout, 0);
    let n = a0 * Vector3::z();
    assert!((n - Vector3::new(0.0, -(0.5f64).sin(), 0.5f64.cos())).norm() < 1e-15);
    let c0 = sim.state.dynamics.position(&layout, 0) + a0 * c_bar;
    // v₀ in the plane, ω about n: the origin's velocity is v₀ + ω n × (c_origin − c).
    let omega = 2.0;
    let v0 = a0 * Vector3::new(0.4, -0.3, 0.0);
    let origin_velocity = v0 + (n * omega).cross(&-(a0 * c_bar));
    let o = layout.v_offset[0];
    sim.state
        .dynamics
        .v
        .fixed_rows_mut::<3>(o)
        .copy_from(&origin_velocity);
    sim.state
        .dynamics
        .v
        .fixed_rows_mut::<3>(o + 3)
        .copy_from(&(Vector3::z() * omega));
    let g_p = gravity - n * gravity.dot(&n);
    let (mut dc, mut dangle, mut residual) = (0.0f64, 0.0f64, 0.0f64);
    for k in 1..=2000 {
        sim.step(&Controls::NONE).expect("no divergence");
        let snap = sim.observe(&Controls::NONE).expect("observable");
        residual = residual
            .max(snap.residuals.position_norm)
            .max(snap.residuals.velocity_norm);
        let t = k as f64 * h;
        let a = sim.state.dynamics.orientation(&layout, 0);
        let c = sim.state.dynamics.position(&layout, 0) + a * c_bar;
        let c_exact = c0 + v0 * t + g_p * (0.5 * t * t);
        dc = dc.max((c - c_exact).norm());
        let a_exact = UnitQuaternion::from_scaled_axis(n * (omega * t)) * a0;
        dangle = dangle.max(a.angle_to(&a_exact));
    }
    println!("planar slab 2 s: centre {dc:.2e} m, angle {dangle:.2e} rad, residual {residual:.2e}");
    assert!(residual <= 1e-9, "constraint residual {residual:.2e}");
    assert!(dc <= 1e-9, "centre leaves the parabola by {dc:.2e} m");
    assert!(
        dangle <= 1e-9,
        "orientation leaves Rot(n, ωt) A₀ by {dangle:.2e} rad"
    );
}

/// The same slab started by the scene key `initial.planar.table` (given by
/// `--set`) off the joint origin, turned, moving and spinning: the plane
/// axes are the joint basis of the axis z, i.e. the joint frame's x and y,
/// J = Rot(x, 0.5). From the start (origin o₀ = J (x₀, y₀, 0), A₀ = J
/// Rot(z, θ₀), origin velocity J (vx, vy, 0), rate ω about n = J z) the
/// free body in the plane has the centre c(t) = c₀ + ċ₀ t + ½ g_p t² with
/// ċ₀ = J (vx, vy, 0) + ω n × A₀ c̄, and A(t) = Rot(n, ω t) A₀ (the slab
/// test above says why). The planar sample (the summary's `planar`
/// section) is checked against the same reference: o = c − A c̄ along J x
/// and J y, θ₀ + ω t, ȯ = ċ − ω n × A c̄, ω. Tolerances as above (rk4's
/// round-off and the projection's 1e-12 per step). A start that put the
/// position along the wrong plane axes or dropped the ω n × A₀ c̄ part of
/// the centre's velocity misses by ≥ 0.1 m at the start, one that ignored
/// the spin by 4 rad in 2 s.
#[test]
fn slab_started_by_initial_planar_follows_the_parabola_from_its_start() {
    let (x0, y0, theta0, vx, vy, omega) = (0.3, -0.2, 0.7, 0.4, -0.3, 2.0);
    let set = format!(
        "initial.planar.table={{position: [{x0}, {y0}], angle: {theta0}, \
         linear_velocity: [{vx}, {vy}], angular_velocity: {omega}}}"
    );
    let loaded = flexdyn::load::load_file(&data("planar_slab.urdf"), &[set]).expect("loads");
    let initial = loaded.initial_conditions();
    let model = loaded.model;
    let gravity = model.gravity;
    let c_bar = model.bodies[0].inertia.first_moment / model.bodies[0].inertia.mass;
    let h = 1e-3;
    let mut sim = Simulation::new(
        model,
        common::projected(flexdyn::integrate::Method::Rk4, h),
        &initial,
    )
    .expect("assembles");
    let layout = sim.compiled.layout.clone();
    let j = UnitQuaternion::from_scaled_axis(Vector3::x() * 0.5);
    let n = j * Vector3::z();
    let a0 = j * UnitQuaternion::from_scaled_axis(Vector3::z() * theta0);
    let c0 = j * Vector3::new(x0, y0, 0.0) + a0 * c_bar;
    let cd0 = j * Vector3::new(vx, vy, 0.0) + (n * omega).cross(&(a0 * c_bar));
    let g_p = gravity - n * gravity.dot(&n);
    let a_start = sim.state.dynamics.orientation(&layout, 0);
    assert!(a_start.angle_to(&a0) < 1e-15, "start orientation");
    let (mut dc, mut dangle, mut dsample, mut residual) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
    for k in 0..=2000 {
        if k > 0 {
            sim.step(&Controls::NONE).expect("no divergence");
        }
        let snap = sim.observe(&Controls::NONE).expect("observable");
        residual = residual
            .max(snap.residuals.position_norm)
            .max(snap.residuals.velocity_norm);
        let t = k as f64 * h;
        let a = sim.state.dynamics.orientation(&layout, 0);
        let c = sim.state.dynamics.position(&layout, 0) + a * c_bar;
        let c_exact = c0 + cd0 * t + g_p * (0.5 * t * t);
        dc = dc.max((c - c_exact).norm());
        let a_exact = UnitQuaternion::from_scaled_axis(n * (omega * t)) * a0;
        dangle = dangle.max(a.angle_to(&a_exact));
        // The planar sample against the same reference, in J.
        let o = j.inverse() * (c_exact - a_exact * c_bar);
        let od = j.inverse() * (cd0 + g_p * t - (n * omega).cross(&(a_exact * c_bar)));
        let theta = flexdyn::dynamics::joint_coordinates::unwrap_angle(0.0, theta0 + omega * t);
        let p = &snap.planar[0];
        assert_eq!(p.joint, "table");
        let off = [
            p.position[0] - o.x,
            p.position[1] - o.y,
            flexdyn::dynamics::joint_coordinates::unwrap_angle(0.0, p.angle - theta),
            p.linear_velocity[0] - od.x,
            p.linear_velocity[1] - od.y,
            p.angular_velocity - omega,
        ];
        dsample = off.iter().fold(dsample, |m, x| m.max(x.abs()));
        if k == 0 {
            assert!(dsample < 1e-14, "start sample {p:?}");
        }
    }
    println!(
        "planar start 2 s: centre {dc:.2e} m, angle {dangle:.2e} rad, sample {dsample:.2e}, residual {residual:.2e}"
    );
    assert!(residual <= 1e-9, "constraint residual {residual:.2e}");
    assert!(dc <= 1e-9, "centre leaves the parabola by {dc:.2e} m");
    assert!(
        dangle <= 1e-9,
        "orientation leaves Rot(n, ωt) A₀ by {dangle:.2e} rad"
    );
    assert!(
        dsample <= 1e-9,
        "planar sample off the reference by {dsample:.2e}"
    );
}

/// Hostile `initial.planar` entries are errors naming the key: a non-finite
/// number, a vector of the wrong length, an unknown joint, a joint of
/// another kind (and a planar joint's start under `initial.floating`).
#[test]
fn hostile_planar_starts_name_the_key() {
    let cases = [
        // The YAML reader refuses .nan itself, naming the --set item.
        ("initial.planar.table={angle: .nan}", "initial.planar.table"),
        (
            "initial.planar.table={position: [1]}",
            "initial.planar.table",
        ),
        (
            "initial.planar.table={linear_velocity: 1}",
            "initial.planar.table",
        ),
        ("initial.planar.table={omega: 1}", "unknown field `omega`"),
        ("initial.planar.tabel={}", "no joint named 'tabel'"),
        (
            "initial.floating.table={}",
            "joint 'table' is planar, not floating",
        ),
    ];
    for (set, expected) in cases {
        let e = flexdyn::load::load_file(&data("planar_slab.urdf"), &[set.to_string()])
            .err()
            .unwrap_or_else(|| panic!("{set} loads"));
        let message = e.to_string();
        assert!(message.contains(expected), "{set}: {message}");
    }
    let Err(e) = flexdyn::load::load_file(
        &data("free_beam_3d.yaml"),
        &["initial.planar.free={angle: 1}".to_string()],
    ) else {
        panic!("a floating joint takes no planar start");
    };
    let message = e.to_string();
    assert!(
        message.contains("initial.planar.free") && message.contains("floating, not planar"),
        "{message}"
    );
}

/// `/tf` carries the floating joint as a dynamic transform world → beam
/// equal to the link pose, and the summary's floating section returns the
/// scene's initial pose and twist at the start.
#[test]
fn floating_joint_on_tf_and_in_the_summary() {
    let mut sim = common::scenes::simulation_at(&data("free_beam_3d.yaml"), &[]);
    let snap = sim.observe(&Controls::NONE).expect("observable");
    let f = &snap.floating[0];
    assert_eq!(f.joint, "free");
    assert!((f.linear_velocity - Vector3::new(0.1, 0.0, 0.0)).norm() < 1e-15);
    assert!((f.angular_velocity - Vector3::new(0.05, 3.0, 0.0)).norm() < 1e-15);
    for _ in 0..100 {
        sim.step(&Controls::NONE).expect("no divergence");
    }
    let snap = sim.observe(&Controls::NONE).expect("observable");
    let tf = flexdyn::topics::tf(&sim.model, &snap);
    assert_eq!(tf.transforms.len(), 1);
    let t = &tf.transforms[0];
    assert_eq!(
        (t.header.frame_id.as_str(), t.child_frame_id.as_str()),
        ("world", "beam")
    );
    let link = &snap.links[0];
    assert_eq!(t.transform.translation.x, link.position.x);
    assert_eq!(t.transform.rotation.w, link.orientation.coords[3]);
    // With the world as parent, the floating sample is the link pose.
    assert!((snap.floating[0].position - link.position).norm() < 1e-15);
}

/// The beam of tests/data/free_beam_3d.urdf (1 m, 0.3 × 0.1 m, ρ = 2700
/// kg/m³, 12 elements, 6 free-free modes) with Young's modulus `youngs`,
/// on a floating joint from the world, no gravity.
fn free_beam(youngs: f64) -> Model {
    use flexdyn::model::{BeamAxis, BeamSpec, Material, ModalReference, ModesSpec, Section};
    let beam = BeamSpec {
        axis: BeamAxis::X,
        length: 1.0,
        elements: 12,
        material: Material {
            youngs_modulus: youngs,
            density: 2700.0,
            poisson_ratio: 0.3,
        },
        section: Section::Rectangle {
            width: 0.3,
            height: 0.1,
        },
        point_masses: vec![],
        stations: vec![],
    };
    let spec = ModesSpec {
        count: 6,
        reference: ModalReference::Free,
        damping_ratio: None,
        plane: None,
    };
    let mut model = tumbling_box();
    model.bodies[0] = common::beam_body("beam", &beam, &spec);
    model.joints[0].child.link = "beam".into();
    model.effects = EffectSet::default_set();
    model
}

/// The rigid limit of the free flexible beam: at E = 5e10 Pa (first mode
/// 440 Hz against a 3 rad/s spin: centrifugal deformation changes the
/// inertia by (Ω/ω₁)² ≈ 1e-6) its body-frame ω̄ follows Euler's equations
/// of the rigid box with the analytic inertia of a 1 × 0.3 × 0.1 m block of
/// 81 kg, I = m (b² + h², L² + h², L² + b²)/12 (the Euler–Bernoulli beam
/// with its section's rotary inertia has exactly these moments), through the
/// tumble near the intermediate axis. Measured against the RK4 reference
/// of `rigid_box_flips_like_eulers_equations` (floor 1.6e-10 rad/s). The
/// difference is the elastic coupling, of order (Ω/ω₁)² ∝ 1/E: measured
/// 3.3e-6 rad/s at E = 5e10 Pa and 3.3e-3 rad/s for the scene's soft beam
/// (E = 5e7 Pa), so the rigid limit converges at first order in 1/E (ratio
/// 1000 within 20 %). Bound 1e-4 rad/s on the stiff beam, 30 times the
/// measured coupling; a rigid-body solver would pass it, but not the
/// ratio, and a flexible body with a wrong rotational inertia or gyroscopic
/// term misses by the flip itself (10 rad/s in the box test).
#[test]
fn stiff_free_beam_tumbles_like_a_rigid_body() {
    let (m, l, b, h) = (81.0, 1.0, 0.3, 0.1);
    let inertia = Vector3::new(b * b + h * h, l * l + h * h, l * l + b * b) * (m / 12.0);
    let omega0 = Vector3::new(0.05, 3.0, 0.0);
    let reference = euler_rk4(inertia, omega0, 2.5e-5, 400_000, 40);
    let deviation = |youngs: f64| {
        let model = free_beam(youngs);
        let mut floating = BTreeMap::new();
        floating.insert(
            0,
            FloatingStart {
                pose: nalgebra::Isometry3::identity(),
                linear_velocity: Vector3::zeros(),
                angular_velocity: omega0,
            },
        );
        let initial = InitialConditions {
            floating,
            ..Default::default()
        };
        let ig = &model.bodies[0]
            .flexible
            .as_ref()
            .expect("flexible")
            .integrals;
        assert!((ig.mass - m).abs() < 1e-9 * m, "mass {}", ig.mass);
        let mut sim = Simulation::new(
            model,
            common::projected(flexdyn::integrate::Method::Rk4, 1e-4),
            &initial,
        )
        .expect("assembles");
        let mut error = 0.0f64;
        for w_ref in &reference[1..] {
            for _ in 0..10 {
                sim.step(&Controls::NONE).expect("no divergence");
            }
            let w = sim.state.dynamics.v.fixed_rows::<3>(3).into_owned();
            error = error.max((w - w_ref).norm());
        }
        error
    };
    let stiff = deviation(5e10);
    let soft = deviation(5e7);
    println!("free beam against the rigid Euler solution over 10 s: E = 5e10 Pa {stiff:.2e} rad/s, E = 5e7 Pa {soft:.2e} rad/s");
    assert!(
        stiff <= 1e-4,
        "the stiff beam leaves the rigid solution by {stiff:.2e} rad/s"
    );
    let ratio = soft / stiff;
    assert!(
        (ratio / 1000.0 - 1.0).abs() < 0.2,
        "the coupling does not scale as 1/E: ratio {ratio:.1}"
    );
}
