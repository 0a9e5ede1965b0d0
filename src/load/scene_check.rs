//! Scene against model: drive and initial-value names must be joints with a
//! coordinate (docs/interface.md §2), and notes on effects that the data asks for
//! but the scene does not list, or the other way round (§2.1).

use std::path::Path;

use super::model_builder::FlexibleLink;
use crate::error::{Error, Result};
use crate::model::{Effect, JointKind, Model};
use crate::scene::{DriveKind, Scene};

/// Every `drives` and `initial` key names a joint of `model` (from `urdf`)
/// that has a coordinate, every `initial.floating` key a floating joint,
/// every `initial.planar` key a planar one;
/// errors name the scene key and the joint.
pub fn check_joint_names(
    scene_file: &Path,
    urdf: &Path,
    scene: &Scene,
    model: &Model,
) -> Result<()> {
    let keyed = scene
        .drives
        .iter()
        .map(|(joint, drive)| (format!("drives.{joint}"), joint, Some(drive)))
        .chain(
            scene
                .initial
                .positions
                .keys()
                .map(|j| (format!("initial.positions.{j}"), j, None)),
        )
        .chain(
            scene
                .initial
                .velocities
                .keys()
                .map(|j| (format!("initial.velocities.{j}"), j, None)),
        );
    let starts = (scene
        .initial
        .floating
        .keys()
        .map(|j| (j, JointKind::Floating)))
    .chain(scene.initial.planar.keys().map(|j| (j, JointKind::Planar)));
    for (joint, wanted) in starts {
        let key = format!("initial.{}.{joint}", wanted.as_str());
        let Some(index) = model.joint_index(joint) else {
            return Err(Error::input(
                scene_file,
                key,
                format!("no joint named '{joint}' in {}", urdf.display()),
            ));
        };
        let kind = model.joints[index].kind;
        if kind != wanted {
            let wanted = wanted.as_str();
            return Err(Error::input(
                scene_file,
                key,
                format!(
                    "joint '{joint}' is {}, not {wanted}: this start is for {wanted} joints",
                    kind.as_str()
                ),
            ));
        }
    }
    for (key, joint, drive) in keyed {
        let Some(index) = model.joint_index(joint) else {
            return Err(Error::input(
                scene_file,
                key,
                format!("no joint named '{joint}' in {}", urdf.display()),
            ));
        };
        let kind = model.joints[index].kind;
        if !kind.has_coordinate() {
            let what = match drive {
                Some(DriveKind::Position(_)) => "a position drive",
                Some(_) => "a drive",
                None => "an initial value",
            };
            return Err(Error::input(
                scene_file,
                key,
                format!(
                    "joint '{joint}' is {} and has no coordinate for {what}",
                    kind.as_str()
                ),
            ));
        }
    }
    Ok(())
}

/// Effects listed without the data they act on, and data for effects not
/// listed; each noted once.
pub fn effect_warnings(
    scene: &Scene,
    model: &Model,
    flexible_links: &[FlexibleLink],
) -> Vec<String> {
    let on = |e| model.effects.contains(e);
    let damped: Vec<&str> = flexible_links
        .iter()
        .filter(|f| f.body.modes.damping_ratio.is_some())
        .map(|f| f.link.as_str())
        .collect();
    let mut warnings = Vec::new();
    let listed_explicitly = scene.effects.is_some();
    if listed_explicitly && on(Effect::ModalDamping) && damped.is_empty() {
        warnings.push(
            "effect modal_damping is listed but no <flexible> link has a damping_ratio".into(),
        );
    }
    if !on(Effect::ModalDamping) && !damped.is_empty() {
        warnings.push(format!(
            "links {} have a damping_ratio but effect modal_damping is not listed: their modes are undamped",
            quoted(&damped)
        ));
    }
    let with_damping: Vec<&str> = joints_where(model, |j| j.damping > 0.0);
    if !on(Effect::JointDamping) && !with_damping.is_empty() {
        warnings.push(format!(
            "joints {} have <dynamics damping> but effect joint_damping is not listed: it is ignored",
            quoted(&with_damping)
        ));
    }
    let with_friction: Vec<&str> = joints_where(model, |j| j.friction > 0.0);
    if !on(Effect::JointFriction) && !with_friction.is_empty() {
        warnings.push(format!(
            "joints {} have <dynamics friction> but effect joint_friction is not listed: it is ignored",
            quoted(&with_friction)
        ));
    }
    if !on(Effect::Springs) && !model.springs.is_empty() {
        let names: Vec<&str> = model.springs.iter().map(|s| s.name.as_str()).collect();
        warnings.push(format!(
            "<spring_damper> {} present but effect springs is not listed: ignored",
            quoted(&names)
        ));
    }
    warnings
}

fn joints_where(model: &Model, keep: impl Fn(&crate::model::Joint) -> bool) -> Vec<&str> {
    model
        .joints
        .iter()
        .filter(|j| keep(j))
        .map(|j| j.name.as_str())
        .collect()
}

fn quoted(names: &[&str]) -> String {
    names
        .iter()
        .map(|n| format!("'{n}'"))
        .collect::<Vec<_>>()
        .join(", ")
}
