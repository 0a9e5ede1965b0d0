//! The parameters the node declares (docs/interface.md §1 `-p`, the parameter
//! services): each one's name, the scene key it stands for, its description,
//! whether it may change while running, and how its value is read off the
//! scene as run.
//!
//! Before the run, `-p` and params files set these as typed settings of
//! the scene keys they stand for ([`super::args::apply_parameters`]). While
//! running only `realtime_factor` may change; every other value is fixed
//! when the model and solver are built.

use crate::msgs::rcl_interfaces::{parameter_type, ParameterValue};
use crate::scene::{RealtimeFactor, Scene};

/// Why a value (of the declared type) is refused while running.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{0}")]
pub struct Refusal(pub String);

/// What an accepted value asks of the physics thread.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Change {
    RealtimeFactor(RealtimeFactor),
}

/// Whether (and how) a parameter may be set while the node runs.
#[derive(Clone, Copy)]
pub enum Access {
    ReadOnly,
    /// `accept` turns a value into the change it asks for, or says why it
    /// is refused.
    Writable {
        accept: fn(&ParameterValue) -> Result<Change, Refusal>,
    },
}

/// One declared parameter.
pub struct ParameterSpec {
    pub name: &'static str,
    /// The scene key `-p` / a params file sets; `None`: accepted and not
    /// applied (`use_sim_time`: this node is the clock source).
    pub scene_key: Option<&'static str>,
    /// One of [`parameter_type`].
    pub r#type: u8,
    pub description: &'static str,
    /// Constraints in words ("" when the type says it all).
    pub constraints: &'static str,
    pub access: Access,
    /// The value in the scene as run.
    pub value: fn(&Scene) -> ParameterValue,
}

/// A double parameter read off the scene.
macro_rules! double {
    ($($field:tt)+) => {
        |s: &Scene| ParameterValue::double(s.$($field)+)
    };
}

/// `realtime_factor` while running: within the bounds of [`RealtimeFactor`].
fn accept_realtime_factor(v: &ParameterValue) -> Result<Change, Refusal> {
    RealtimeFactor::new(v.double_value)
        .map(Change::RealtimeFactor)
        .map_err(|m| Refusal(format!("realtime_factor {m}")))
}

const FIXED: &str = "read-only while running: set it with -p or a params file";

/// Every declared parameter, in name order.
pub const PARAMETERS: &[ParameterSpec] = &[
    ParameterSpec {
        name: "duration",
        scene_key: Some("duration"),
        r#type: parameter_type::DOUBLE,
        description: "simulated seconds to run; 0 = until stopped",
        constraints: FIXED,
        access: Access::ReadOnly,
        value: double!(duration),
    },
    ParameterSpec {
        name: "frame_prefix",
        scene_key: Some("ros.frame_prefix"),
        r#type: parameter_type::STRING,
        description: "put before every frame id on /tf, /tf_static and markers (as robot_state_publisher's)",
        constraints: FIXED,
        access: Access::ReadOnly,
        value: |s| ParameterValue::string(s.ros.frame_prefix.as_str()),
    },
    ParameterSpec {
        name: "marker_strain_scale",
        scene_key: Some("ros.marker_strain_scale"),
        r#type: parameter_type::DOUBLE,
        description: "outer-fibre bending strain the tube markers draw red (blue at 0)",
        constraints: FIXED,
        access: Access::ReadOnly,
        value: double!(ros.marker_strain_scale),
    },
    ParameterSpec {
        name: "publish_rate",
        scene_key: Some("ros.publish_rate"),
        r#type: parameter_type::DOUBLE,
        description:
            "rate of every published topic except /diagnostics (1 Hz), Hz of simulated time",
        constraints: FIXED,
        access: Access::ReadOnly,
        value: double!(ros.publish_rate),
    },
    ParameterSpec {
        name: "realtime_factor",
        scene_key: Some("ros.realtime_factor"),
        r#type: parameter_type::DOUBLE,
        description:
            "simulated seconds per wall second to keep (1 = wall clock, 0 = as fast as possible)",
        constraints: "0 (as fast as possible), or between 1e-3 and 1e3; may be set while running, takes effect at the next step",
        access: Access::Writable {
            accept: accept_realtime_factor,
        },
        value: double!(ros.realtime_factor),
    },
    ParameterSpec {
        name: "solver.baumgarte.alpha",
        scene_key: Some("solver.baumgarte.alpha"),
        r#type: parameter_type::DOUBLE,
        description: "Baumgarte velocity gain α, 1/s (stabilization: baumgarte)",
        constraints: FIXED,
        access: Access::ReadOnly,
        value: double!(solver.baumgarte.alpha),
    },
    ParameterSpec {
        name: "solver.baumgarte.beta",
        scene_key: Some("solver.baumgarte.beta"),
        r#type: parameter_type::DOUBLE,
        description: "Baumgarte position gain β, 1/s (stabilization: baumgarte)",
        constraints: FIXED,
        access: Access::ReadOnly,
        value: double!(solver.baumgarte.beta),
    },
    ParameterSpec {
        name: "solver.integrator",
        scene_key: Some("solver.integrator"),
        r#type: parameter_type::STRING,
        description: "time integrator: explicit_euler | rk4 | dopri5 | abm4 | generalized_alpha",
        constraints: FIXED,
        access: Access::ReadOnly,
        value: |s| ParameterValue::string(s.solver.integrator.as_str()),
    },
    ParameterSpec {
        name: "solver.projection.max_iterations",
        scene_key: Some("solver.projection.max_iterations"),
        r#type: parameter_type::INTEGER,
        description: "Newton iterations per projection at most (stabilization: projection)",
        constraints: FIXED,
        access: Access::ReadOnly,
        value: |s| ParameterValue::integer(i64::from(s.solver.projection.max_iterations)),
    },
    ParameterSpec {
        name: "solver.projection.tolerance",
        scene_key: Some("solver.projection.tolerance"),
        r#type: parameter_type::DOUBLE,
        description: "projection stops when every constraint residual is below this",
        constraints: FIXED,
        access: Access::ReadOnly,
        value: double!(solver.projection.tolerance),
    },
    ParameterSpec {
        name: "solver.rho_infinity",
        scene_key: Some("solver.rho_infinity"),
        r#type: parameter_type::DOUBLE,
        description: "generalized_alpha spectral radius at infinite frequency, in [0, 1]",
        constraints: FIXED,
        access: Access::ReadOnly,
        value: double!(solver.rho_infinity),
    },
    ParameterSpec {
        name: "solver.stabilization",
        scene_key: Some("solver.stabilization"),
        r#type: parameter_type::STRING,
        description: "constraint stabilization: none | baumgarte | projection",
        constraints: FIXED,
        access: Access::ReadOnly,
        value: |s| ParameterValue::string(s.solver.stabilization.as_str()),
    },
    ParameterSpec {
        name: "solver.step",
        scene_key: Some("solver.step"),
        r#type: parameter_type::DOUBLE,
        description: "integration step, s (initial step for dopri5)",
        constraints: FIXED,
        access: Access::ReadOnly,
        value: double!(solver.step),
    },
    ParameterSpec {
        name: "solver.tolerance",
        scene_key: Some("solver.tolerance"),
        r#type: parameter_type::DOUBLE,
        description: "dopri5 relative and absolute tolerance",
        constraints: FIXED,
        access: Access::ReadOnly,
        value: double!(solver.tolerance),
    },
    ParameterSpec {
        name: "use_sim_time",
        scene_key: None,
        r#type: parameter_type::BOOL,
        description: "always false: this node is the clock source (it publishes /clock)",
        constraints: "accepted from launch files and ignored",
        access: Access::ReadOnly,
        value: |_| ParameterValue::bool(false),
    },
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn declared_in_name_order_with_matching_types() {
        let names: Vec<&str> = PARAMETERS.iter().map(|p| p.name).collect();
        let mut sorted = names.clone();
        sorted.sort_unstable();
        assert_eq!(names, sorted);
        let scene = Scene::for_robot(std::path::Path::new("robot.urdf"));
        for p in PARAMETERS {
            assert_eq!((p.value)(&scene).r#type, p.r#type, "{}", p.name);
        }
    }

    /// Parameters are applied to the loaded scene without building the model
    /// again, so none may stand for a key the model is built from.
    #[test]
    fn no_parameter_changes_the_model() {
        use crate::scene::Setting;
        let scene = Scene::for_robot(std::path::Path::new("robot.urdf"));
        for p in PARAMETERS {
            let Some(key) = p.scene_key else { continue };
            let value = serde_json::to_value(match (p.value)(&scene) {
                v if v.r#type == parameter_type::STRING => serde_json::json!(v.string_value),
                v if v.r#type == parameter_type::INTEGER => serde_json::json!(v.integer_value),
                v => serde_json::json!(v.double_value),
            })
            .unwrap();
            let settings = Setting::parse(key, value).unwrap();
            assert!(settings.iter().all(|s| !s.changes_the_model()), "{key}");
        }
    }
}
