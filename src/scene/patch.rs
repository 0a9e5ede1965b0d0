//! Typed changes to a scene: one [`Setting`] per scene key, a
//! [`ScenePatch`] an ordered list of them. `--set KEY=VALUE` (docs/interface.md
//! §1: a dotted scene key and a YAML value) is parsed into one; ROS
//! parameters and bench grid points are built as one directly.
//!
//! A map value given for a group key (`--set solver={step: 1e-3}`,
//! `--set initial.positions={a: 0.1}`) sets each key it lists and leaves the
//! others as they were. `initial.floating.JOINT` and `initial.planar.JOINT`
//! are set as a whole entry.

use std::fmt;
use std::path::PathBuf;

use serde::de::DeserializeOwned;
use serde_json::{json, Value};

use super::{
    DriveKind, FloatingInitial, IntegratorKind, PlanarInitial, Scene, SceneError, StabilizationKind,
};

/// One scene key set to a typed value.
#[derive(Debug, Clone, PartialEq)]
pub enum Setting {
    Robot(PathBuf),
    Duration(f64),
    Gravity([f64; 3]),
    /// `None` = the default set.
    Effects(Option<Vec<String>>),
    /// `None` = the URDF's counts.
    Modes(Option<usize>),
    InitialPosition(String, f64),
    InitialVelocity(String, f64),
    /// `initial.floating.JOINT`: the whole entry (keys left out at their defaults).
    InitialFloating(String, FloatingInitial),
    /// `initial.planar.JOINT`: the whole entry (keys left out at their defaults).
    InitialPlanar(String, PlanarInitial),
    Drive(String, DriveKind),
    Integrator(IntegratorKind),
    Step(f64),
    Tolerance(f64),
    RhoInfinity(f64),
    Stabilization(StabilizationKind),
    BaumgarteAlpha(f64),
    BaumgarteBeta(f64),
    ProjectionTolerance(f64),
    ProjectionMaxIterations(u32),
    NodeName(String),
    Namespace(String),
    FramePrefix(String),
    PublishRate(f64),
    MarkerStrainScale(f64),
    RealtimeFactor(f64),
    /// `None` = no recording.
    RecordMcap(Option<PathBuf>),
    RecordRate(f64),
}

/// Keys whose value is a map of further keys.
const GROUPS: [&str; 11] = [
    "initial",
    "solver",
    "solver.baumgarte",
    "solver.projection",
    "ros",
    "record",
    "initial.positions",
    "initial.velocities",
    "initial.floating",
    "initial.planar",
    "drives",
];

/// Every leaf key, for the message about an unknown one.
const KEYS: [&str; 27] = [
    "robot",
    "duration",
    "gravity",
    "effects",
    "modes",
    "initial.positions.JOINT",
    "initial.velocities.JOINT",
    "initial.floating.JOINT",
    "initial.planar.JOINT",
    "drives.JOINT",
    "solver.integrator",
    "solver.step",
    "solver.tolerance",
    "solver.rho_infinity",
    "solver.stabilization",
    "solver.baumgarte.alpha",
    "solver.baumgarte.beta",
    "solver.projection.tolerance",
    "solver.projection.max_iterations",
    "ros.node_name",
    "ros.namespace",
    "ros.frame_prefix",
    "ros.publish_rate",
    "ros.marker_strain_scale",
    "ros.realtime_factor",
    "record.mcap",
    "record.rate",
];

impl Setting {
    /// The settings `key` = `value` stands for (several for a group key).
    pub fn parse(key: &str, value: Value) -> Result<Vec<Setting>, SceneError> {
        if GROUPS.contains(&key) {
            let Value::Object(map) = value else {
                return Err(SceneError::new(
                    key,
                    format!("a map of keys is expected, got {value}"),
                ));
            };
            let mut out = Vec::new();
            for (k, v) in map {
                out.extend(Setting::parse(&format!("{key}.{k}"), v)?);
            }
            return Ok(out);
        }
        if let Some(joint) = key.strip_prefix("initial.positions.") {
            return Ok(vec![Setting::InitialPosition(
                joint.into(),
                typed(key, value)?,
            )]);
        }
        if let Some(joint) = key.strip_prefix("initial.velocities.") {
            return Ok(vec![Setting::InitialVelocity(
                joint.into(),
                typed(key, value)?,
            )]);
        }
        if let Some(joint) = key.strip_prefix("initial.floating.") {
            return Ok(vec![Setting::InitialFloating(
                joint.into(),
                typed(key, value)?,
            )]);
        }
        if let Some(joint) = key.strip_prefix("initial.planar.") {
            return Ok(vec![Setting::InitialPlanar(
                joint.into(),
                typed(key, value)?,
            )]);
        }
        if let Some(joint) = key.strip_prefix("drives.") {
            return Ok(vec![Setting::Drive(joint.into(), typed(key, value)?)]);
        }
        let v = value;
        let setting = match key {
            "robot" => Setting::Robot(typed(key, v)?),
            "duration" => Setting::Duration(typed(key, v)?),
            "gravity" => Setting::Gravity(typed(key, v)?),
            "effects" => Setting::Effects(typed(key, v)?),
            "modes" => Setting::Modes(typed(key, v)?),
            "solver.integrator" => Setting::Integrator(typed(key, v)?),
            "solver.step" => Setting::Step(typed(key, v)?),
            "solver.tolerance" => Setting::Tolerance(typed(key, v)?),
            "solver.rho_infinity" => Setting::RhoInfinity(typed(key, v)?),
            "solver.stabilization" => Setting::Stabilization(typed(key, v)?),
            "solver.baumgarte.alpha" => Setting::BaumgarteAlpha(typed(key, v)?),
            "solver.baumgarte.beta" => Setting::BaumgarteBeta(typed(key, v)?),
            "solver.projection.tolerance" => Setting::ProjectionTolerance(typed(key, v)?),
            "solver.projection.max_iterations" => Setting::ProjectionMaxIterations(typed(key, v)?),
            "ros.node_name" => Setting::NodeName(typed(key, v)?),
            "ros.namespace" => Setting::Namespace(typed(key, v)?),
            "ros.frame_prefix" => Setting::FramePrefix(typed(key, v)?),
            "ros.publish_rate" => Setting::PublishRate(typed(key, v)?),
            "ros.marker_strain_scale" => Setting::MarkerStrainScale(typed(key, v)?),
            "ros.realtime_factor" => Setting::RealtimeFactor(typed(key, v)?),
            "record.mcap" => Setting::RecordMcap(typed(key, v)?),
            "record.rate" => Setting::RecordRate(typed(key, v)?),
            _ => {
                return Err(SceneError::new(
                    key,
                    format!("unknown scene key (keys: {})", KEYS.join(", ")),
                ))
            }
        };
        Ok(vec![setting])
    }

    /// Set the key in `scene`.
    pub fn apply_to(&self, scene: &mut Scene) {
        let s = &mut scene.solver;
        match self {
            Setting::Robot(p) => scene.robot = p.clone(),
            Setting::Duration(x) => scene.duration = *x,
            Setting::Gravity(g) => scene.gravity = *g,
            Setting::Effects(e) => scene.effects = e.clone(),
            Setting::Modes(n) => scene.modes = *n,
            Setting::InitialPosition(j, x) => {
                scene.initial.positions.insert(j.clone(), *x);
            }
            Setting::InitialVelocity(j, x) => {
                scene.initial.velocities.insert(j.clone(), *x);
            }
            Setting::InitialFloating(j, f) => {
                scene.initial.floating.insert(j.clone(), f.clone());
            }
            Setting::InitialPlanar(j, p) => {
                scene.initial.planar.insert(j.clone(), p.clone());
            }
            Setting::Drive(j, d) => {
                scene.drives.insert(j.clone(), *d);
            }
            Setting::Integrator(k) => s.integrator = *k,
            Setting::Step(h) => s.step = *h,
            Setting::Tolerance(t) => s.tolerance = *t,
            Setting::RhoInfinity(r) => s.rho_infinity = *r,
            Setting::Stabilization(k) => s.stabilization = *k,
            Setting::BaumgarteAlpha(a) => s.baumgarte.alpha = *a,
            Setting::BaumgarteBeta(b) => s.baumgarte.beta = *b,
            Setting::ProjectionTolerance(t) => s.projection.tolerance = *t,
            Setting::ProjectionMaxIterations(n) => s.projection.max_iterations = *n,
            Setting::NodeName(n) => scene.ros.node_name = n.clone(),
            Setting::Namespace(n) => scene.ros.namespace = n.clone(),
            Setting::FramePrefix(p) => scene.ros.frame_prefix = p.clone(),
            Setting::PublishRate(r) => scene.ros.publish_rate = *r,
            Setting::MarkerStrainScale(e) => scene.ros.marker_strain_scale = *e,
            Setting::RealtimeFactor(r) => scene.ros.realtime_factor = *r,
            Setting::RecordMcap(p) => scene.record.mcap = p.clone(),
            Setting::RecordRate(r) => scene.record.rate = *r,
        }
    }

    /// Whether the loader builds the model from this key (then a changed
    /// value needs a new model, not only a changed scene).
    pub fn changes_the_model(&self) -> bool {
        matches!(
            self,
            Setting::Robot(_)
                | Setting::Gravity(_)
                | Setting::Effects(_)
                | Setting::Modes(_)
                | Setting::Drive(..)
        )
    }
}

/// `KEY=VALUE` as `--set` takes it (the value as JSON, which is YAML), so
/// that a message or a printed command line shows what was set. A drive's
/// value is written as Rust's debug form.
impl fmt::Display for Setting {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let (key, value): (String, Value) = match self {
            Setting::Robot(p) => ("robot".into(), json!(p)),
            Setting::Duration(x) => ("duration".into(), json!(x)),
            Setting::Gravity(g) => ("gravity".into(), json!(g)),
            Setting::Effects(e) => ("effects".into(), json!(e)),
            Setting::Modes(n) => ("modes".into(), json!(n)),
            Setting::InitialPosition(j, x) => (format!("initial.positions.{j}"), json!(x)),
            Setting::InitialVelocity(j, x) => (format!("initial.velocities.{j}"), json!(x)),
            Setting::InitialFloating(j, x) => return write!(f, "initial.floating.{j}={x:?}"),
            Setting::InitialPlanar(j, x) => return write!(f, "initial.planar.{j}={x:?}"),
            Setting::Drive(j, d) => return write!(f, "drives.{j}={d:?}"),
            Setting::Integrator(k) => ("solver.integrator".into(), json!(k.as_str())),
            Setting::Step(h) => return write!(f, "solver.step={h:e}"),
            Setting::Tolerance(t) => return write!(f, "solver.tolerance={t:e}"),
            Setting::RhoInfinity(r) => ("solver.rho_infinity".into(), json!(r)),
            Setting::Stabilization(k) => ("solver.stabilization".into(), json!(k.as_str())),
            Setting::BaumgarteAlpha(a) => ("solver.baumgarte.alpha".into(), json!(a)),
            Setting::BaumgarteBeta(b) => ("solver.baumgarte.beta".into(), json!(b)),
            Setting::ProjectionTolerance(t) => {
                return write!(f, "solver.projection.tolerance={t:e}")
            }
            Setting::ProjectionMaxIterations(n) => {
                ("solver.projection.max_iterations".into(), json!(n))
            }
            Setting::NodeName(n) => ("ros.node_name".into(), json!(n)),
            Setting::Namespace(n) => ("ros.namespace".into(), json!(n)),
            Setting::FramePrefix(p) => ("ros.frame_prefix".into(), json!(p)),
            Setting::PublishRate(r) => ("ros.publish_rate".into(), json!(r)),
            Setting::MarkerStrainScale(e) => ("ros.marker_strain_scale".into(), json!(e)),
            Setting::RealtimeFactor(r) => ("ros.realtime_factor".into(), json!(r)),
            Setting::RecordMcap(p) => ("record.mcap".into(), json!(p)),
            Setting::RecordRate(r) => ("record.rate".into(), json!(r)),
        };
        match value {
            // Names print bare, as a user types them.
            Value::String(text) if key.starts_with("solver.") => write!(f, "{key}={text}"),
            value => write!(f, "{key}={value}"),
        }
    }
}

/// `value` as the key's type; a wrong type is serde's message.
fn typed<T: DeserializeOwned>(key: &str, value: Value) -> Result<T, SceneError> {
    serde_json::from_value(value).map_err(|e| SceneError::new(key, e.to_string()))
}

/// Settings applied in order (a later one wins).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ScenePatch(pub Vec<Setting>);

impl ScenePatch {
    /// `--set KEY=VALUE` items (the value YAML); errors name the item.
    pub fn from_set_items(items: &[String]) -> Result<Self, SceneError> {
        let mut settings = Vec::new();
        for item in items {
            let in_item = |m: String| SceneError::new(format!("--set {item}"), m);
            let (key, value) = item
                .split_once('=')
                .ok_or_else(|| in_item("expected KEY=VALUE".into()))?;
            if key.split('.').any(str::is_empty) {
                return Err(in_item(format!("'{key}' is not a dotted scene key")));
            }
            let value: Value = if value.trim().is_empty() {
                Value::String(String::new())
            } else {
                serde_saphyr::from_str(value)
                    .map_err(|e| in_item(format!("value is not YAML: {e}")))?
            };
            let parsed = Setting::parse(key, value)
                .map_err(|e| in_item(format!("{}: {}", e.key, e.message)))?;
            settings.extend(parsed);
        }
        Ok(ScenePatch(settings))
    }

    /// Set every key in order.
    pub fn apply_to(&self, scene: &mut Scene) {
        for s in &self.0 {
            s.apply_to(scene);
        }
    }

    pub fn is_empty(&self) -> bool {
        self.0.is_empty()
    }

    /// Whether any setting needs a new model ([`Setting::changes_the_model`]).
    pub fn changes_the_model(&self) -> bool {
        self.0.iter().any(Setting::changes_the_model)
    }
}

impl FromIterator<Setting> for ScenePatch {
    fn from_iter<I: IntoIterator<Item = Setting>>(iter: I) -> Self {
        ScenePatch(iter.into_iter().collect())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::CommandDrive;
    use std::path::Path;

    #[test]
    fn a_floating_start_is_set_as_a_whole_and_checked() {
        let s =
            scene(&["initial.floating.base={position: [1, 2, 3], angular_velocity: [0, 1, 0]}"])
                .unwrap();
        let f = &s.initial.floating["base"];
        assert_eq!(f.position, [1.0, 2.0, 3.0]);
        assert_eq!(f.angular_velocity, [0.0, 1.0, 0.0]);
        assert_eq!(f.quaternion, None);
        let e = scene(&["initial.floating.base={quaternion: [0, 0, 0, 2]}"]).unwrap_err();
        assert!(
            e.to_string().contains("initial.floating.base.quaternion"),
            "{e}"
        );
        let e = scene(&["initial.floating.base={spin: 1}"]).unwrap_err();
        assert!(e.to_string().contains("unknown field `spin`"), "{e}");
    }

    #[test]
    fn a_planar_start_is_set_as_a_whole_and_checked() {
        let s = scene(&[
            "initial.planar.table={position: [0.5, -1], angle: 0.25}",
            "initial.planar.table={linear_velocity: [0.4, 0], angular_velocity: 2}",
        ])
        .unwrap();
        let p = &s.initial.planar["table"];
        assert_eq!(p.linear_velocity, [0.4, 0.0]);
        assert_eq!(p.angular_velocity, 2.0);
        assert_eq!(p.position, [0.0, 0.0], "the later entry replaces the whole");
        let e = scene(&["initial.planar.table={position: [1, 2, 3]}"]).unwrap_err();
        assert!(e.to_string().contains("initial.planar.table"), "{e}");
        let e = scene(&["initial.planar.table={angle: [0, 1]}"]).unwrap_err();
        assert!(e.to_string().contains("initial.planar.table"), "{e}");
        let e = scene(&["initial.planar.table={spin: 1}"]).unwrap_err();
        assert!(e.to_string().contains("unknown field `spin`"), "{e}");
    }

    fn scene(overrides: &[&str]) -> crate::error::Result<Scene> {
        let o: Vec<String> = overrides.iter().map(|s| s.to_string()).collect();
        Scene::parse(
            Path::new("s.yaml"),
            "robot: r.urdf\nsolver: {step: 1e-3, tolerance: 1e-6}\n",
            &o,
        )
    }

    #[test]
    fn overrides_set_nested_keys() {
        let s = scene(&[
            "solver.step=1e-4",
            "solver.integrator=dopri5",
            "effects=[gravity]",
            "initial.positions.shoulder=0.3",
            "record.mcap=null",
            "duration=2",
            "drives.pivot=command",
        ])
        .unwrap();
        assert_eq!(s.solver.step, 1e-4);
        assert_eq!(s.solver.integrator, IntegratorKind::Dopri5);
        assert_eq!(s.effects, Some(vec!["gravity".to_string()]));
        assert_eq!(s.initial.positions["shoulder"], 0.3);
        assert_eq!(s.record.mcap, None);
        assert_eq!(s.duration, 2.0);
        assert_eq!(s.drives["pivot"], DriveKind::Command(CommandDrive::EFFORT));
    }

    #[test]
    fn a_group_value_sets_the_keys_it_lists() {
        let s = scene(&["solver={step: 2e-4}", "initial.positions={a: 0.1, b: 0.2}"]).unwrap();
        assert_eq!(s.solver.step, 2e-4);
        assert_eq!(s.solver.tolerance, 1e-6, "not listed: as the file says");
        assert_eq!(s.initial.positions.len(), 2);
        assert!(scene(&["solver=3"]).is_err());
    }

    #[test]
    fn override_of_unknown_key_is_an_error_naming_it() {
        let e = scene(&["solver.stepp=1e-4"]).unwrap_err().to_string();
        assert!(e.contains("stepp"), "{e}");
        assert!(e.contains("s.yaml"), "{e}");
    }

    #[test]
    fn override_with_wrong_type_is_an_error() {
        let e = scene(&["solver.step=fast"]).unwrap_err().to_string();
        assert!(e.contains("solver.step=fast"), "{e}");
        let e = scene(&["solver.integrator=rk5"]).unwrap_err().to_string();
        assert!(e.contains("unknown integrator `rk5`"), "{e}");
    }

    #[test]
    fn override_without_equals_is_an_error() {
        let e = scene(&["solver.step"]).unwrap_err().to_string();
        assert!(e.contains("KEY=VALUE"), "{e}");
    }

    #[test]
    fn an_override_out_of_range_names_the_key() {
        let e = scene(&["ros.realtime_factor=1e-300"])
            .unwrap_err()
            .to_string();
        assert!(e.contains("ros.realtime_factor"), "{e}");
    }

    #[test]
    fn a_setting_prints_as_the_set_item_that_gives_it_back() {
        let settings = [
            Setting::Integrator(IntegratorKind::Dopri5),
            Setting::Step(2.5e-4),
            Setting::Effects(Some(vec!["gravity".into(), "springs".into()])),
            Setting::Modes(Some(4)),
            Setting::RecordMcap(None),
        ];
        let items: Vec<String> = settings.iter().map(|s| s.to_string()).collect();
        assert_eq!(items[0], "solver.integrator=dopri5");
        assert_eq!(items[1], "solver.step=2.5e-4");
        assert_eq!(
            ScenePatch::from_set_items(&items).unwrap(),
            ScenePatch(settings.to_vec())
        );
    }

    #[test]
    fn model_keys_are_known() {
        assert!(Setting::Modes(Some(4)).changes_the_model());
        assert!(!Setting::Step(1e-3).changes_the_model());
    }
}
