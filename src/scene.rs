//! The scene file (docs/interface.md §2): YAML → typed settings.
//!
//! Parsing is strict: unknown keys and wrong types are errors that name the
//! file, the key and the line/column. Every default is written once, in the
//! `Default` of its settings type (serde fills missing keys from it).
//! `--set KEY=VALUE` overrides, ROS parameters and bench grid points are
//! typed [`ScenePatch`]es applied to the parsed scene, which is then
//! validated again, so an override naming an unknown key, or a value out of
//! range, is an error naming it.

mod error;
mod floating;
mod names;
mod patch;
mod planar;
mod solver;
mod timing;

pub use crate::model::{DriveKind, Linear, Profile, ProfileSample, Signal, Sine, SpinUp};
pub use error::SceneError;
pub use floating::FloatingInitial;
pub use names::{absolute_namespace, check_node_identity};
pub use patch::{ScenePatch, Setting};
pub use planar::PlanarInitial;
pub use solver::{
    BaumgarteSettings, IntegratorKind, Named, ProjectionSettings, SolverSettings,
    StabilizationKind, UnknownName,
};
pub use timing::{check_step, BadRealtimeFactor, RealtimeFactor};

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use serde::Deserialize;

use crate::error::{Error, Result};

/// A scene: which robot, for how long, with which effects, drives and settings.
/// Every key but `robot` may be left out (its default is [`Scene::for_robot`]'s).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Scene {
    /// The URDF (with flexdyn extensions); relative paths are resolved
    /// against the scene file's directory by [`Scene::resolve_paths`].
    /// Required (empty = not given).
    pub robot: PathBuf,
    /// Simulated seconds; 0 = until stopped (ROS mode).
    pub duration: f64,
    /// World-frame gravitational acceleration, m/s².
    pub gravity: [f64; 3],
    /// Effect names (docs/interface.md §2.1); `None` = the default set.
    pub effects: Option<Vec<String>>,
    /// Modes kept per flexible link, replacing every `<modes count>` of the
    /// robot (`--set modes=8`); `None` = the counts the URDF gives.
    pub modes: Option<usize>,
    pub initial: Initial,
    /// Joint name → drive.
    pub drives: BTreeMap<String, DriveKind>,
    pub solver: SolverSettings,
    pub ros: RosSettings,
    pub record: RecordSettings,
}

impl Default for Scene {
    fn default() -> Self {
        Scene {
            robot: PathBuf::new(),
            duration: 5.0,
            gravity: [0.0, 0.0, -9.81],
            effects: None,
            modes: None,
            initial: Initial::default(),
            drives: BTreeMap::new(),
            solver: SolverSettings::default(),
            ros: RosSettings::default(),
            record: RecordSettings::default(),
        }
    }
}

/// Initial joint coordinates (rad or m) and rates; joints not listed start
/// at 0. Floating joints: pose and twist; planar joints: pose and twist in
/// the plane (not listed: the URDF pose, at rest).
#[derive(Debug, Clone, Default, PartialEq, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Initial {
    pub positions: BTreeMap<String, f64>,
    pub velocities: BTreeMap<String, f64>,
    pub floating: BTreeMap<String, FloatingInitial>,
    pub planar: BTreeMap<String, PlanarInitial>,
}

/// Outer-fibre bending strain the tube markers draw fully red (0 is blue),
/// when the scene gives none: 1e-4 (100 µm/m), so that a light arm sagging
/// and swinging under gravity (the default scene reaches about 5e-5) shows
/// its colours; the elastic limit of structural steel is about 1e-3.
pub const DEFAULT_MARKER_STRAIN_SCALE: f64 = 1e-4;

/// `ros`: the node and its pacing.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RosSettings {
    pub node_name: String,
    pub namespace: String,
    /// Hz
    pub publish_rate: f64,
    /// 1 = wall-clock pace; 0 = as fast as possible ([`RealtimeFactor`]).
    pub realtime_factor: f64,
    /// Put before every frame id on `/tf`, `/tf_static` and `markers`
    /// (robot_state_publisher's `frame_prefix`).
    pub frame_prefix: String,
    /// Outer-fibre bending strain drawn red by the tube markers (blue at 0).
    pub marker_strain_scale: f64,
}

impl Default for RosSettings {
    fn default() -> Self {
        RosSettings {
            node_name: "flexdyn".into(),
            namespace: String::new(),
            publish_rate: 100.0,
            realtime_factor: 1.0,
            frame_prefix: String::new(),
            marker_strain_scale: DEFAULT_MARKER_STRAIN_SCALE,
        }
    }
}

/// `record`: MCAP recording.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RecordSettings {
    /// Output file; `None` (YAML `null`) = no recording. A relative path
    /// resolves against the working directory (as `ros2 bag record -o`).
    pub mcap: Option<PathBuf>,
    /// Hz
    pub rate: f64,
}

impl Default for RecordSettings {
    fn default() -> Self {
        RecordSettings {
            mcap: Some(PathBuf::from("flexdyn.mcap")),
            rate: 100.0,
        }
    }
}

impl Scene {
    /// The scene used for a URDF given alone (`flexdyn check robot.urdf`):
    /// every key at its default (docs/interface.md §2).
    pub fn for_robot(robot: &Path) -> Scene {
        Scene {
            robot: robot.to_path_buf(),
            ..Scene::default()
        }
    }

    /// Parse scene YAML `text` (read from `file`, used in messages), apply the
    /// `--set KEY=VALUE` `overrides` in order and check value ranges.
    ///
    /// Paths are left as written; see [`Scene::resolve_paths`].
    pub fn parse(file: &Path, text: &str, overrides: &[String]) -> Result<Scene> {
        let patch = ScenePatch::from_set_items(overrides).map_err(|e| e.in_file(file))?;
        Scene::parse_patched(file, text, &patch)
    }

    /// [`Scene::parse`] with a typed patch.
    pub fn parse_patched(file: &Path, text: &str, patch: &ScenePatch) -> Result<Scene> {
        // Parse the file as written first, so its own errors carry line and column.
        let mut scene: Scene =
            serde_saphyr::from_str(text).map_err(|e| yaml_error(file, text, &e))?;
        scene.apply(patch).map_err(|e| e.in_file(file))?;
        if scene.robot.as_os_str().is_empty() {
            return Err(Error::input(
                file,
                "robot",
                "missing: the URDF to simulate is required",
            ));
        }
        Ok(scene)
    }

    /// Apply `patch` and validate the result (errors name the key).
    pub fn apply(&mut self, patch: &ScenePatch) -> std::result::Result<(), SceneError> {
        patch.apply_to(self);
        self.validate()
    }

    /// Make `robot` absolute-or-relative to the scene file's directory `dir`
    /// (docs/interface.md §2: paths are relative to the scene file). The
    /// recording path stays as written: relative to the working directory,
    /// as `ros2 bag record -o` (an installed scene's directory is read-only).
    pub fn resolve_paths(&mut self, dir: &Path) {
        if self.robot.is_relative() {
            self.robot = dir.join(&self.robot);
        }
    }

    /// Value ranges the types cannot express; each error names the key.
    pub fn validate(&self) -> std::result::Result<(), SceneError> {
        let positive = [
            ("ros.publish_rate", self.ros.publish_rate),
            ("ros.marker_strain_scale", self.ros.marker_strain_scale),
            ("record.rate", self.record.rate),
        ];
        for (key, value) in positive {
            if !(value > 0.0 && value.is_finite()) {
                return Err(SceneError::new(
                    key,
                    format!("must be a positive number, got {value}"),
                ));
            }
        }
        if !(self.duration >= 0.0 && self.duration.is_finite()) {
            return Err(SceneError::new(
                "duration",
                format!("must be a finite number ≥ 0, got {}", self.duration),
            ));
        }
        RealtimeFactor::new(self.ros.realtime_factor)
            .map_err(|e| SceneError::new("ros.realtime_factor", e.to_string()))?;
        self.solver.validate()?;
        if self.modes == Some(0) {
            return Err(SceneError::new("modes", "must be at least 1"));
        }
        if self.gravity.iter().any(|g| !g.is_finite()) {
            return Err(SceneError::new("gravity", "must be three finite numbers"));
        }
        for (joint, drive) in &self.drives {
            drive
                .validate()
                .map_err(|m| SceneError::new(format!("drives.{joint}"), m.to_string()))?;
        }
        let initial = [
            ("initial.positions", &self.initial.positions),
            ("initial.velocities", &self.initial.velocities),
        ];
        for (key, map) in initial {
            if let Some((joint, v)) = map.iter().find(|(_, v)| !v.is_finite()) {
                return Err(SceneError::new(
                    format!("{key}.{joint}"),
                    format!("must be finite, got {v}"),
                ));
            }
        }
        for (joint, start) in &self.initial.floating {
            start.validate(&format!("initial.floating.{joint}"))?;
        }
        for (joint, start) in &self.initial.planar {
            start.validate(&format!("initial.planar.{joint}"))?;
        }
        check_node_identity(&self.ros.node_name, &self.ros.namespace)
            .map_err(|(key, message)| SceneError::new(format!("ros.{key}"), message))
    }
}

/// A serde-saphyr error in `text` as `file: line L, column C: message (key `K`)`;
/// the key is the one the offending value belongs to, when the line shows it.
pub(crate) fn yaml_error(file: &Path, text: &str, e: &serde_saphyr::Error) -> Error {
    let mut message = plain_yaml_message(e);
    let Some(loc) = e.location() else {
        return Error::input(file, "", message);
    };
    if let Some(key) = key_before(text, loc.line(), loc.column()) {
        if !message.contains(&format!("`{key}`")) {
            message.push_str(&format!(" (key `{key}`)"));
        }
    }
    Error::input(
        file,
        format!("line {}, column {}", loc.line(), loc.column()),
        message,
    )
}

/// The mapping key written just before (1-based) `line`/`column` of `text`,
/// e.g. `duration` for the value in `duration: long`.
fn key_before(text: &str, line: u64, column: u64) -> Option<String> {
    let row = text
        .lines()
        .nth(usize::try_from(line).ok()?.checked_sub(1)?)?;
    let prefix: String = row
        .chars()
        .take(usize::try_from(column).ok()?.saturating_sub(1))
        .collect();
    let before_colon = prefix.trim_end().strip_suffix(':')?;
    let key: String = before_colon
        .chars()
        .rev()
        .take_while(|c| c.is_alphanumeric() || matches!(c, '_' | '-'))
        .collect::<Vec<_>>()
        .into_iter()
        .rev()
        .collect();
    (!key.is_empty()).then_some(key)
}

/// The message of a serde-saphyr error without its location suffix or snippet.
fn plain_yaml_message(e: &serde_saphyr::Error) -> String {
    let text = e
        .without_snippet()
        .render_with_options(serde_saphyr::render_options! {
            snippets: serde_saphyr::SnippetMode::Off,
        });
    // The plain rendering appends " at line L, column C"; the location is reported separately.
    match text.rfind(" at line ") {
        Some(i) => text[..i].to_string(),
        None => text,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(text: &str) -> Result<Scene> {
        Scene::parse(Path::new("s.yaml"), text, &[])
    }

    #[test]
    fn defaults_follow_interface_md() {
        let s = parse("robot: r.urdf\n").unwrap();
        assert_eq!(s.duration, 5.0);
        assert_eq!(s.gravity, [0.0, 0.0, -9.81]);
        assert_eq!(s.effects, None);
        assert_eq!(s.solver, SolverSettings::default());
        assert_eq!(s.solver.integrator, IntegratorKind::Rk4);
        assert_eq!(s.solver.stabilization, StabilizationKind::Projection);
        assert_eq!(s.ros.node_name, "flexdyn");
        assert_eq!(s.ros.namespace, "");
        assert_eq!(s.record.mcap, Some(PathBuf::from("flexdyn.mcap")));
        assert_eq!(s.record.rate, 100.0);
    }

    #[test]
    fn every_documented_key_parses() {
        let text = r#"
robot: ../robots/flexible_pendulum.urdf
duration: 5.0
gravity: [0.0, 0.0, -9.81]
effects: [gravity, elasticity, modal_damping]
initial:
  positions:  {shoulder: 0.3}
  velocities: {shoulder: 0.0}
drives:
  shoulder: {effort: 0.5}
  elbow:    {effort: {sine: {amplitude: 1.0, frequency: 2.0, offset: 0.0}}}
  hub:      {position: {spin_up: {omega: 6.0, ramp_time: 15.0}}}
  wrist:    {position: {sine: {amplitude: 0.1, frequency: 1.0, offset: 0.0}}}
  gripper:  command
solver:
  integrator: dopri5
  step: 1.0e-4
  tolerance: 1.0e-8
  rho_infinity: 0.8
  stabilization: baumgarte
  baumgarte: {alpha: 10.0, beta: 10.0}
  projection: {tolerance: 1.0e-12, max_iterations: 10}
ros:
  node_name: flexdyn
  namespace: ""
  publish_rate: 100.0
  realtime_factor: 1.0
record:
  mcap: null
  rate: 100.0
"#;
        let s = parse(text).unwrap();
        assert_eq!(
            s.drives["shoulder"],
            DriveKind::Effort(Signal::Constant(0.5))
        );
        assert_eq!(
            s.drives["elbow"],
            DriveKind::Effort(Signal::Sine(Sine {
                amplitude: 1.0,
                frequency: 2.0,
                offset: 0.0
            }))
        );
        assert_eq!(
            s.drives["hub"],
            DriveKind::Position(Profile::SpinUp(SpinUp {
                omega: 6.0,
                ramp_time: 15.0
            }))
        );
        assert_eq!(
            s.drives["gripper"],
            DriveKind::Command(crate::model::CommandDrive::EFFORT)
        );
        assert!(matches!(
            s.drives["wrist"],
            DriveKind::Position(Profile::Sine(_))
        ));
        // dopri5, not generalized_alpha: baumgarte has no meaning with the
        // latter, which `validate` refuses (issue 16: `check` as `run`).
        assert_eq!(s.solver.integrator, IntegratorKind::Dopri5);
        assert_eq!(s.solver.stabilization, StabilizationKind::Baumgarte);
        assert_eq!(s.record.mcap, None);
        assert_eq!(s.initial.positions["shoulder"], 0.3);
    }

    #[test]
    fn modes_replaces_the_urdf_counts_and_must_be_positive() {
        assert_eq!(parse("robot: r.urdf\n").unwrap().modes, None);
        assert_eq!(parse("robot: r.urdf\nmodes: 8\n").unwrap().modes, Some(8));
        let e = parse("robot: r.urdf\nmodes: 0\n").unwrap_err().to_string();
        assert!(e.contains("modes: must be at least 1"), "{e}");
    }

    #[test]
    fn unknown_key_names_key_and_line() {
        let e = parse("robot: r.urdf\nsolver:\n  stepsize: 1e-3\n")
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("s.yaml: line 3"), "{e}");
        assert!(e.contains("stepsize"), "{e}");
    }

    #[test]
    fn wrong_type_names_line() {
        let e = parse("robot: r.urdf\nduration: long\n")
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("s.yaml: line 2"), "{e}");
        assert!(e.contains("`duration`"), "{e}");
    }

    #[test]
    fn out_of_range_value_names_key() {
        let e = parse("robot: r.urdf\nsolver: {step: -1}\n")
            .unwrap_err()
            .to_string();
        assert!(e.contains("solver.step"), "{e}");
    }

    #[test]
    fn robot_resolves_against_the_scene_directory_and_the_recording_does_not() {
        let mut s = parse("robot: ../robots/a.urdf\nrecord: {mcap: out.mcap}\n").unwrap();
        s.resolve_paths(Path::new("/x/scenes"));
        assert_eq!(s.robot, PathBuf::from("/x/scenes/../robots/a.urdf"));
        // docs/interface.md §2: the recording resolves against the working directory.
        assert_eq!(s.record.mcap, Some(PathBuf::from("out.mcap")));
    }
}
