//! Models built in code for the dynamics tests (independent of the loaders).
#![allow(dead_code)]

pub mod andrews;
pub mod four_bar_chain;
pub mod prestressed;
pub mod references;
pub mod scenes;

use nalgebra::{Isometry3, Matrix3, Translation3, UnitQuaternion, Vector3};

use flexdyn::model::{Attachment, Body, EffectSet, Joint, JointKind, Model, RigidInertia};

/// A uniform slender link along +x from its frame origin: mass m, length l,
/// I_zz = I_yy = m l²/12 about the centre, small I_xx.
pub fn slender_link(name: &str, m: f64, l: f64) -> Body {
    let c = Vector3::new(l / 2.0, 0.0, 0.0);
    let i_com = Matrix3::from_diagonal(&Vector3::new(1e-4, m * l * l / 12.0, m * l * l / 12.0));
    let inertia_origin = i_com + m * (Matrix3::identity() * c.norm_squared() - c * c.transpose());
    Body {
        name: name.into(),
        inertia: RigidInertia {
            mass: m,
            first_moment: c * m,
            inertia_origin,
        },
        flexible: None,
    }
}

pub fn attach(link: &str, body: Option<usize>, x: f64) -> Attachment {
    Attachment {
        link: link.into(),
        body,
        frame: Isometry3::from_parts(Translation3::new(x, 0.0, 0.0), UnitQuaternion::identity()),
        node: None,
    }
}

pub fn revolute_z(name: &str, parent: Attachment, child: Attachment, is_loop: bool) -> Joint {
    Joint {
        name: name.into(),
        kind: JointKind::Revolute,
        parent,
        child,
        axis: Vector3::z(),
        limit: None,
        damping: 0.0,
        friction: 0.0,
        is_loop,
    }
}

/// The rigid double pendulum of the dynamics issue: L = 1 m, m = 1 kg,
/// revolute joints about z at the origin and at x = 1 on link 1, gravity −y.
pub fn double_pendulum() -> Model {
    Model {
        name: "double_pendulum".into(),
        ground_links: vec!["world".into()],
        bodies: vec![
            slender_link("link1", 1.0, 1.0),
            slender_link("link2", 1.0, 1.0),
        ],
        joints: vec![
            revolute_z(
                "joint1",
                attach("world", None, 0.0),
                attach("link1", Some(0), 0.0),
                false,
            ),
            revolute_z(
                "joint2",
                attach("link1", Some(0), 1.0),
                attach("link2", Some(1), 0.0),
                false,
            ),
        ],
        springs: vec![],
        drives: vec![],
        effects: EffectSet::default_set(),
        gravity: Vector3::new(0.0, -9.81, 0.0),
    }
}

/// A steel beam link along +x (E = 2.1e11 Pa · `youngs_scale`, ρ = 7850
/// kg/m³, 0.02 × 0.02 m section) with `modes` clamped modes; its mass
/// properties come from the beam.
pub fn steel_beam(
    name: &str,
    length: f64,
    elements: usize,
    modes: usize,
    youngs_scale: f64,
) -> Body {
    steel_beam_with_stations(name, length, elements, modes, youngs_scale, vec![0.0])
}

/// The beam of `steel_beam`: along +x, E = 2.1e11 Pa · `youngs_scale`,
/// ρ = 7850 kg/m³, ν = 0.3, 0.02 × 0.02 m, with mesh `stations` (m).
pub fn steel_beam_spec(
    length: f64,
    elements: usize,
    youngs_scale: f64,
    stations: Vec<f64>,
) -> flexdyn::model::BeamSpec {
    use flexdyn::model::{BeamAxis, BeamSpec, Material, Section};
    BeamSpec {
        axis: BeamAxis::X,
        length,
        elements,
        material: Material {
            youngs_modulus: 2.1e11 * youngs_scale,
            density: 7850.0,
            poisson_ratio: 0.3,
        },
        section: Section::Rectangle {
            width: 0.02,
            height: 0.02,
        },
        point_masses: vec![],
        stations,
    }
}

/// `steel_beam` with joint stations (m) along the beam.
pub fn steel_beam_with_stations(
    name: &str,
    length: f64,
    elements: usize,
    modes: usize,
    youngs_scale: f64,
    stations: Vec<f64>,
) -> Body {
    use flexdyn::model::{ModalReference, ModesSpec};
    let beam = steel_beam_spec(length, elements, youngs_scale, stations);
    let spec = ModesSpec {
        count: modes,
        reference: ModalReference::Clamped,
        damping_ratio: None,
        plane: None,
    };
    beam_body(name, &beam, &spec)
}

/// A flexible body of `beam` reduced to the modes of `spec`.
pub fn beam_body(
    name: &str,
    beam: &flexdyn::model::BeamSpec,
    spec: &flexdyn::model::ModesSpec,
) -> Body {
    let flex = flexdyn::modal::reduce_beam(beam, spec).expect("beam reduces");
    let ig = &flex.integrals;
    Body {
        name: name.into(),
        inertia: RigidInertia {
            mass: ig.mass,
            first_moment: ig.first_moment,
            inertia_origin: ig.inertia_origin(),
        },
        flexible: Some(flex),
    }
}

/// The steel flexible pendulum of the model and dynamics issues: L = 1 m,
/// 0.02 × 0.02 m, E = 2.1e11 Pa, ρ = 7850 kg/m³, 16 elements, `modes`
/// clamped modes, pinned at the world origin about z, gravity −y.
pub fn flexible_pendulum(modes: usize, youngs_scale: f64) -> Model {
    let body = steel_beam("beam", 1.0, 16, modes, youngs_scale);
    let mut child = attach("beam", Some(0), 0.0);
    child.node = Some(0);
    Model {
        name: "flexible_pendulum".into(),
        ground_links: vec!["world".into()],
        bodies: vec![body],
        joints: vec![revolute_z("pin", attach("world", None, 0.0), child, false)],
        springs: vec![],
        drives: vec![],
        effects: EffectSet::default_set(),
        gravity: Vector3::new(0.0, -9.81, 0.0),
    }
}

/// `flexible_pendulum` with only the modes in the swing plane xy
/// (`<modes plane="xy">`): axial and in-plane bending.
pub fn flexible_pendulum_in_plane(modes: usize) -> Model {
    use flexdyn::model::{ModalPlane, ModalReference, ModesSpec};
    let mut model = flexible_pendulum(modes, 1.0);
    let spec = ModesSpec {
        count: modes,
        reference: ModalReference::Clamped,
        damping_ratio: None,
        plane: Some(ModalPlane::Xy),
    };
    model.bodies[0] = beam_body("beam", &steel_beam_spec(1.0, 16, 1.0, vec![]), &spec);
    model
}

/// The flexible pendulum with a 1 kg point mass held at the beam tip by a
/// spherical joint, effects including `geometric_stiffening` (the tip
/// joint's reaction loads the beam axially).
pub fn flexible_pendulum_with_tip_mass(modes: usize) -> Model {
    let mut model = flexible_pendulum(modes, 1.0);
    let beam = steel_beam_with_stations("beam", 1.0, 16, modes, 1.0, vec![0.0, 1.0]);
    let tip = beam.flexible.as_ref().expect("flexible").tip_node();
    model.bodies[0] = beam;
    model.bodies.push(Body {
        name: "tip".into(),
        inertia: RigidInertia {
            mass: 1.0,
            first_moment: Vector3::zeros(),
            inertia_origin: Matrix3::identity() * 1e-4,
        },
        flexible: None,
    });
    let mut parent = attach("beam", Some(0), 1.0);
    parent.node = Some(tip);
    let mut tip_joint = revolute_z("tip", parent, attach("tip", Some(1), 0.0), false);
    tip_joint.kind = JointKind::Spherical;
    model.joints.push(tip_joint);
    model.name = "flexible_pendulum_with_tip_mass".into();
    model
        .effects
        .insert(flexdyn::model::Effect::GeometricStiffening);
    model
}

/// Solver settings with the projection used throughout the tests (to
/// 1e-12, at most 10 Gauss–Newton iterations).
pub fn projected(method: flexdyn::integrate::Method, step: f64) -> flexdyn::sim::SolverConfig {
    flexdyn::sim::SolverConfig {
        method,
        step,
        stabilization: flexdyn::dynamics::Stabilization::Projection {
            tolerance: 1e-12,
            max_iterations: 10,
        },
    }
}

/// One slender link (1 kg, 1 m: `slender_link`) on the joint `pin` from the
/// world origin, with `drives` and `effects`, gravity `gravity`.
pub fn pinned_link(
    pin: Joint,
    drives: Vec<flexdyn::model::Drive>,
    effects: EffectSet,
    gravity: Vector3<f64>,
) -> Model {
    Model {
        name: "pinned_link".into(),
        ground_links: vec!["world".into()],
        bodies: vec![slender_link("link", 1.0, 1.0)],
        joints: vec![pin],
        springs: vec![],
        drives,
        effects,
        gravity,
    }
}

/// The pin of `pinned_link`: a revolute joint about z.
pub fn pin() -> Joint {
    revolute_z(
        "pin",
        attach("world", None, 0.0),
        attach("link", Some(0), 0.0),
        false,
    )
}
