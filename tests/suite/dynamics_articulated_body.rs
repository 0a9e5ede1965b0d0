//! The articulated-body recursion (dynamics/articulated_body.rs) against the
//! saddle-point solve it replaces for trees of rigid bodies: the same v̇ at
//! consistent states of spatial trees with revolute, continuous, prismatic
//! and fixed joints, springs, joint damping and effort drives; and the
//! models it must not take.

use std::collections::BTreeMap;

use flexdyn::dynamics::{forward, forward_accelerations, Loads, SolverPath, Stabilization};
use flexdyn::integrate::Method;
use flexdyn::model::{
    Attachment, Drive, DriveKind, Effect, EffectSet, JointKind, Model, Signal, SpringDamper,
};
use flexdyn::sim::{Controls, InitialConditions, Simulation};
use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};

use crate::common::{self, attach, projected, revolute_z, slender_link};

fn at(link: &str, body: Option<usize>, xyz: [f64; 3], rpy: [f64; 3]) -> Attachment {
    Attachment {
        link: link.into(),
        body,
        frame: Isometry3::from_parts(
            Translation3::new(xyz[0], xyz[1], xyz[2]),
            UnitQuaternion::from_euler_angles(rpy[0], rpy[1], rpy[2]),
        ),
        node: None,
    }
}

/// A branched spatial tree: world —revolute (tilted axis)→ a —prismatic→
/// slider —fixed→ block, and a —continuous (about y)→ b —revolute→ c, with
/// a spring from c to the world, joint damping, and effort drives.
fn branched_tree() -> Model {
    let mut j0 = revolute_z(
        "j0",
        at("world", None, [0.1, 0.2, 0.0], [0.3, 0.0, 0.0]),
        attach("a", Some(0), 0.0),
        false,
    );
    j0.axis = Vector3::new(0.2, 0.5, 1.0).normalize();
    j0.damping = 0.05;
    let mut j1 = revolute_z(
        "j1",
        at("a", Some(0), [1.0, 0.0, 0.0], [0.0, 0.2, 0.0]),
        attach("slider", Some(1), 0.0),
        false,
    );
    j1.kind = JointKind::Prismatic;
    j1.axis = Vector3::new(1.0, 0.3, 0.0).normalize();
    let mut j2 = revolute_z(
        "j2",
        at("slider", Some(1), [0.5, 0.1, 0.0], [0.0, 0.0, 0.4]),
        at("block", Some(2), [0.0, 0.0, 0.05], [0.1, 0.0, 0.0]),
        false,
    );
    j2.kind = JointKind::Fixed;
    let mut j3 = revolute_z(
        "j3",
        at("a", Some(0), [0.5, 0.0, 0.1], [0.0, 0.0, 0.0]),
        attach("b", Some(3), 0.0),
        false,
    );
    j3.kind = JointKind::Continuous;
    j3.axis = Vector3::y();
    let j4 = revolute_z(
        "j4",
        attach("b", Some(3), 1.0),
        at("c", Some(4), [0.0, 0.0, 0.0], [0.0, 0.0, 0.7]),
        false,
    );
    let spring = SpringDamper {
        name: "s".into(),
        stiffness: 20.0,
        damping: 0.3,
        rest_length: 0.5,
        ends: [attach("c", Some(4), 0.8), attach("world", None, 1.5)],
    };
    Model {
        name: "branched_tree".into(),
        ground_links: vec!["world".into()],
        bodies: vec![
            slender_link("a", 2.0, 1.0),
            slender_link("slider", 0.5, 0.5),
            slender_link("block", 0.3, 0.2),
            slender_link("b", 1.0, 1.0),
            slender_link("c", 0.7, 0.8),
        ],
        joints: vec![j0, j1, j2, j3, j4],
        springs: vec![spring],
        drives: vec![
            Drive {
                joint: 0,
                kind: DriveKind::Effort(Signal::Constant(1.5)),
            },
            Drive {
                joint: 1,
                kind: DriveKind::Effort(Signal::Constant(-2.0)),
            },
        ],
        effects: [Effect::Gravity, Effect::Springs, Effect::JointDamping]
            .into_iter()
            .collect(),
        gravity: Vector3::new(0.0, -9.81, 0.0),
    }
}

/// Max |v̇_tree − v̇_saddle| over the states of a run of `model` from the
/// initial joint rates `rates`, relative to max |v̇|.
fn largest_difference(model: Model, rates: &[(usize, f64)]) -> f64 {
    let initial = InitialConditions {
        positions: BTreeMap::new(),
        velocities: rates.iter().copied().collect(),
        ..Default::default()
    };
    let mut sim =
        Simulation::new(model, projected(Method::Rk4, 1e-3), &initial).expect("assembles");
    assert_eq!(
        sim.compiled.path,
        SolverPath::ArticulatedBody,
        "the recursion applies"
    );
    let mut worst: f64 = 0.0;
    for _ in 0..10 {
        for _ in 0..50 {
            sim.step(&Controls::NONE).expect("no divergence");
        }
        let s = &mut sim.state;
        let none = Stabilization::None;
        let mut loads = Loads {
            lagged: &mut s.lagged_loads,
            commanded: &sim.commanded,
        };
        forward(&sim.model, &s.dynamics, &mut loads, &none, &mut sim.ws).expect("saddle point");
        let saddle = sim.ws.vdot.clone();
        forward_accelerations(&sim.model, &s.dynamics, &mut loads, &none, &mut sim.ws)
            .expect("tree");
        let scale = saddle.amax().max(1.0);
        worst = worst.max((&sim.ws.vdot - &saddle).amax() / scale);
    }
    worst
}

#[test]
fn the_recursion_equals_the_saddle_point_solve_on_spatial_trees() {
    let rates = [(0, 2.0), (1, -0.5), (3, 4.0), (4, -3.0)];
    let d = largest_difference(branched_tree(), &rates);
    assert!(d < 1e-10, "branched tree: {d:.2e}");
    let d = largest_difference(common::double_pendulum(), &[(0, 3.0), (1, -5.0)]);
    assert!(d < 1e-10, "double pendulum: {d:.2e}");
}

#[test]
fn loops_flexible_links_friction_and_prescribed_joints_take_the_saddle_point_path() {
    let path = |name: &str, overrides: &[&str]| {
        common::scenes::simulation(name, overrides)
            .ws
            .articulated
            .is_some()
    };
    assert!(path("double_pendulum", &[]));
    assert!(!path("four_bar", &[]), "loop joint");
    assert!(!path("flexible_pendulum", &[]), "flexible link");
    assert!(!path("friction_pendulum", &[]), "friction lock row");
    assert!(
        !path("spin_up_beam", &["effects=[elasticity]"]),
        "prescribed joint"
    );
    let mut rigid = common::double_pendulum();
    rigid.effects = EffectSet::empty();
    assert!(Simulation::new(
        rigid,
        projected(Method::Rk4, 1e-3),
        &InitialConditions::default()
    )
    .expect("assembles")
    .ws
    .articulated
    .is_some());
}

/// The branched tree set moving by four joint rates and run 300 steps of
/// rk4 + projection at 1e-3 s: a consistent, moving configuration.
fn moving_branched_tree() -> Simulation {
    let rates = [(0, 2.0), (1, -0.5), (3, 4.0), (4, -3.0)];
    let initial = InitialConditions {
        positions: BTreeMap::new(),
        velocities: rates.iter().copied().collect(),
        ..Default::default()
    };
    let mut sim = Simulation::new(branched_tree(), projected(Method::Rk4, 1e-3), &initial)
        .expect("assembles");
    for _ in 0..300 {
        sim.step(&Controls::NONE).expect("no divergence");
    }
    sim
}

/// The recursion's velocity projection (momenta as loads) equals the
/// saddle-point one, v − M⁻¹Gᵀ S⁻¹ G v, for velocities pushed off the
/// tangent space at a consistent configuration.
#[test]
fn the_recursion_projects_velocities_like_the_saddle_point() {
    use flexdyn::dynamics::update_kinematics_and_mass;
    use flexdyn::integrate::projection::project_velocities;
    let mut sim = moving_branched_tree();
    // Off the tangent space by up to 0.1 (m/s, rad/s) in every coordinate.
    for (i, v) in sim.state.dynamics.v.iter_mut().enumerate() {
        *v += 0.1 * ((i as f64 * 1.7).sin());
    }
    let mut saddle = sim.state.dynamics.clone();
    project_velocities(&sim.model, &mut saddle, &mut sim.ws).expect("saddle-point projection");
    let mut tree_v = sim.state.dynamics.v.clone();
    update_kinematics_and_mass(&sim.model, &sim.state.dynamics, &mut sim.ws).expect("kinematics");
    let mut tree = sim.ws.articulated.take().expect("tree");
    tree.project_velocities(&sim.model, &sim.ws, &mut tree_v);
    let d = (&tree_v - &saddle.v).amax() / saddle.v.amax();
    assert!(d < 1e-12, "velocity projections differ by {d:.2e}");
    assert!(
        (&tree_v - &sim.state.dynamics.v).amax() > 1e-3,
        "the projection moved v"
    );
}

/// The tree's position projection (the recursion's Gauss–Newton step, which
/// `project` takes on the articulated-body path) against the saddle-point Gauss–Newton iteration
/// (`project_positions`, Δ = −M⁻¹Gᵀ(G M⁻¹ Gᵀ)⁻¹ g) from configurations pushed
/// off the manifold by ε in every coordinate: both end within tolerance, and
/// they agree to O(ε²) (the two steps differ only at second order in g:
/// docs/theory.md §9), here within ε² (lengths ≈ 1 m).
#[test]
fn the_recursion_projects_positions_like_the_saddle_point() {
    use flexdyn::integrate::projection::{project, project_positions};
    use nalgebra::DVector;
    let mut sim = moving_branched_tree();
    assert!(
        sim.ws.compiled.articulated_body(),
        "the tree takes the articulated-body path"
    );
    let nv = sim.state.dynamics.v.len();
    for eps in [1e-4, 1e-6] {
        let push = DVector::from_fn(nv, |i, _| eps * (1.3 * i as f64 + 0.4).sin());
        let mut off = sim.state.dynamics.clone();
        off.retract(&sim.ws.compiled.layout, &push);
        let mut saddle = off.clone();
        let r = project_positions(&sim.model, &mut saddle, &mut sim.ws, 1e-12, 10)
            .expect("saddle-point projection");
        assert!(r.converged && r.iterations >= 1, "saddle point: {r:?}");
        let mut tree = off.clone();
        let r = project(&sim.model, &mut tree, &mut sim.ws, 1e-12, 10).expect("tree projection");
        assert!(r.converged && r.iterations >= 1, "tree: {r:?}");
        assert!(r.residual <= 1e-12, "tree residual {:.2e}", r.residual);
        let moved = (&tree.q - &off.q).amax();
        assert!(
            moved > 0.1 * eps,
            "ε = {eps:.0e}: the projection moved q by {moved:.2e}"
        );
        let d = (&tree.q - &saddle.q).amax();
        println!("ε = {eps:.0e}: moved {moved:.2e}, tree − saddle point {d:.2e}");
        assert!(
            d <= eps * eps,
            "ε = {eps:.0e}: projections differ by {d:.2e}"
        );
    }
}
