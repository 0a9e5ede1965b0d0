//! Loading: scene YAML + URDF (standard elements via urdf-rs, flexdyn
//! extension elements via a second roxmltree pass) → a validated `Model`.
//!
//! Entry points: [`load_file`] (by extension), [`load_scene`], [`load_robot`]
//! and [`embedded_default`] (the default scene compiled into the binary).
//! Every failure is an `Error::Input` naming the file, the element or key and
//! what is wrong (docs/interface.md §1).

mod extensions;
mod inertia;
mod input_file;
mod joints;
mod mass_check;
mod model_builder;
pub mod package_uri;
mod references;
mod resolve;
mod robot_description;
mod scene_check;
mod stations;
mod tree;
mod xml;

pub use input_file::{read_bounded, ReadError, MAX_ROBOT_BYTES, MAX_SCENE_BYTES};
pub use model_builder::FlexibleLink;

use std::path::{Path, PathBuf};

use crate::error::{Error, Result};
use crate::model::Model;
use crate::scene::Scene;

/// The default scene (the flexible two-link arm) and its robot, embedded so
/// `flexdyn run` without a scene works from any directory.
const DEFAULT_SCENE_TEXT: &str = include_str!("../../config/scenes/default.yaml");
const DEFAULT_ROBOT_TEXT: &str = include_str!("../../config/robots/two_link_arm.urdf");
/// How the embedded files are named in messages.
const DEFAULT_SCENE_NAME: &str = "(embedded) config/scenes/default.yaml";
const DEFAULT_ROBOT_NAME: &str = "(embedded) config/robots/two_link_arm.urdf";

/// Everything a run needs from its input files.
#[derive(Debug, Clone)]
pub struct Loaded {
    /// The scene with paths resolved against its directory.
    pub scene: Scene,
    pub model: Model,
    /// Notes for the user (the library never prints them).
    pub warnings: Vec<String>,
    /// `None` when a URDF was loaded alone (default scene).
    pub scene_path: Option<PathBuf>,
    /// The scene YAML as read ("" for a URDF alone).
    pub scene_text: String,
    pub urdf_path: PathBuf,
    pub urdf_text: String,
    /// The URDF without the flexdyn extension elements (docs/interface.md §4).
    pub robot_description: String,
    /// Every `<flexible>` link with its modes, in URDF order, also when the
    /// scene omits `elasticity` (then `model` holds them as rigid bodies).
    pub flexible_links: Vec<FlexibleLink>,
}

/// A scene if `path` ends in .yaml/.yml, a URDF alone if .urdf/.xml;
/// `overrides` are `--set KEY=VALUE` items (docs/interface.md §1).
pub fn load_file(path: &Path, overrides: &[String]) -> Result<Loaded> {
    let path = &package_uri::resolve(path).map_err(|e| Error::Usage(e.to_string()))?;
    let extension = path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    match extension.as_deref() {
        Some("yaml" | "yml") => load_scene(path, overrides),
        Some("urdf" | "xml") => load_robot(path, overrides),
        _ => Err(Error::input(
            path,
            "",
            "unknown file type: expected a scene (.yaml, .yml) or a robot (.urdf, .xml)",
        )),
    }
}

/// Load the scene file `path` and the robot it names (docs/interface.md §2, §3).
pub fn load_scene(path: &Path, overrides: &[String]) -> Result<Loaded> {
    let scene_text = read_text(path, MAX_SCENE_BYTES)?;
    let mut scene = Scene::parse(path, &scene_text, overrides)?;
    scene.robot = package_uri::resolve(&scene.robot)
        .map_err(|e| Error::input(path, "robot", e.to_string()))?;
    scene.resolve_paths(path.parent().unwrap_or(Path::new("")));
    let urdf_path = scene.robot.clone();
    let urdf_text = read_robot(path, &urdf_path)?;
    assemble(
        Some(path.to_path_buf()),
        scene_text,
        scene,
        urdf_path,
        urdf_text,
    )
}

/// Load a URDF alone with the default scene (every key at its default),
/// plus `overrides`.
pub fn load_robot(path: &Path, overrides: &[String]) -> Result<Loaded> {
    let urdf_text = read_text(path, MAX_ROBOT_BYTES)?;
    let scene = if overrides.is_empty() {
        Scene::for_robot(path)
    } else {
        // The default scene as YAML, so overrides go through the same checks.
        let quoted = serde_json::to_string(&path.to_string_lossy())
            .map_err(|e| Error::input(path, "", e.to_string()))?;
        let mut s = Scene::parse(path, &format!("robot: {quoted}\n"), overrides)?;
        s.robot = path.to_path_buf();
        s
    };
    assemble(None, String::new(), scene, path.to_path_buf(), urdf_text)
}

/// The embedded default scene (the flexible two-link arm) with `overrides`.
/// Its recording path stays relative to the working directory; an override
/// of `robot` reads that file (relative to the working directory).
pub fn embedded_default(overrides: &[String]) -> Result<Loaded> {
    let scene_path = Path::new(DEFAULT_SCENE_NAME);
    let as_written = Scene::parse(scene_path, DEFAULT_SCENE_TEXT, &[])?;
    let mut scene = Scene::parse(scene_path, DEFAULT_SCENE_TEXT, overrides)?;
    scene.robot = package_uri::resolve(&scene.robot)
        .map_err(|e| Error::input(scene_path, "robot", e.to_string()))?;
    let (urdf_path, urdf_text) = if scene.robot == as_written.robot {
        (
            PathBuf::from(DEFAULT_ROBOT_NAME),
            DEFAULT_ROBOT_TEXT.to_string(),
        )
    } else {
        let text = read_robot(scene_path, &scene.robot)?;
        (scene.robot.clone(), text)
    };
    scene.robot = urdf_path.clone();
    assemble(
        Some(scene_path.to_path_buf()),
        DEFAULT_SCENE_TEXT.to_string(),
        scene,
        urdf_path,
        urdf_text,
    )
}

/// The input file `path` (a regular file of at most `limit` bytes); a long
/// path is shortened in the message.
fn read_text(path: &Path, limit: u64) -> Result<String> {
    input_file::read_bounded(path, limit)
        .map_err(|e| Error::input(Path::new(&input_file::shown(path)), "", e.to_string()))
}

/// The robot file `urdf` that the scene `scene_file` names in `robot`.
fn read_robot(scene_file: &Path, urdf: &Path) -> Result<String> {
    input_file::read_bounded(urdf, MAX_ROBOT_BYTES).map_err(|ReadError(e)| {
        Error::input(
            scene_file,
            "robot",
            format!("cannot read robot file {}: {e}", input_file::shown(urdf)),
        )
    })
}

/// Parse the URDF, build the model and check the scene against it.
fn assemble(
    scene_path: Option<PathBuf>,
    scene_text: String,
    scene: Scene,
    urdf_path: PathBuf,
    urdf_text: String,
) -> Result<Loaded> {
    let scene_file = scene_path.clone().unwrap_or_else(|| urdf_path.clone());
    let doc = xml::parse(&urdf_path, &urdf_text)?;
    let robot_tree = tree::RobotTree::read(&urdf_path, &urdf_text, &doc)?;
    let ext = extensions::Extensions::read(&urdf_path, &doc)?;
    let mut built = model_builder::build_model(&urdf_path, &scene_file, &robot_tree, &ext, &scene)?;
    mass_check::factorise_body_mass_matrices(&urdf_path, &robot_tree, &built.model)?;
    scene_check::check_joint_names(&scene_file, &urdf_path, &scene, &built.model)?;
    built.model.drives = resolve::drives(&scene, &built.model);
    let mut warnings = extensions::unknown_top_level_elements(&urdf_path, &doc);
    warnings.extend(built.warnings);
    warnings.extend(scene_check::effect_warnings(
        &scene,
        &built.model,
        &built.flexible_links,
    ));
    let robot_description = robot_description::strip_extensions(&urdf_text, &doc);
    Ok(Loaded {
        scene,
        model: built.model,
        warnings,
        scene_path,
        scene_text,
        urdf_path,
        urdf_text,
        robot_description,
        flexible_links: built.flexible_links,
    })
}
