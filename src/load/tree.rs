//! The standard URDF part (docs/interface.md §3): links and tree joints read with
//! urdf-rs, checked against the XML (for line numbers) and validated as one
//! tree rooted at the ground link.

use std::collections::HashMap;
use std::path::Path;

use roxmltree::{Document, Node};

use super::xml::{self, describe};
use crate::error::{Error, Result};

/// A `<link>` with the element it came from.
pub struct TreeLink<'a, 'i> {
    pub urdf: urdf_rs::Link,
    pub node: Node<'a, 'i>,
    /// Whether the link has an `<inertial>` element (urdf-rs fills a zero one in otherwise).
    pub has_inertial: bool,
}

/// A `<joint>` with the element it came from.
pub struct TreeJoint<'a, 'i> {
    pub urdf: urdf_rs::Joint,
    pub node: Node<'a, 'i>,
    /// Whether the joint has a `<limit>` element.
    pub has_limit: bool,
}

/// A validated kinematic tree: unique names, every joint between existing
/// links, each link with at most one parent, no cycles, one root.
pub struct RobotTree<'a, 'i> {
    pub name: String,
    /// The link fixed to the world: `world` if present, else the root link.
    pub ground: String,
    /// In URDF order.
    pub links: Vec<TreeLink<'a, 'i>>,
    /// In URDF order.
    pub joints: Vec<TreeJoint<'a, 'i>>,
}

impl<'a, 'i> RobotTree<'a, 'i> {
    /// Read the standard elements of `doc` (the parsed `text` of `file`).
    pub fn read(file: &Path, text: &str, doc: &'a Document<'i>) -> Result<Self> {
        let root = doc.root_element();
        if root.tag_name().name() != "robot" {
            return Err(Error::input(
                file,
                describe(root),
                "the root element must be <robot>",
            ));
        }
        let joint_nodes: Vec<Node> = xml::children(root, "joint").collect();
        for node in &joint_nodes {
            check_joint_element(file, *node)?;
        }
        check_poses_as_written(file, root)?;
        let robot = urdf_rs::read_from_string(text)
            .map_err(|e| Error::input(file, "", format!("invalid URDF: {e}")))?;
        let link_nodes: Vec<Node> = xml::children(root, "link").collect();
        if robot.links.len() != link_nodes.len() || robot.joints.len() != joint_nodes.len() {
            return Err(Error::input(
                file,
                "",
                "urdf-rs read a different number of links or joints than the XML holds",
            ));
        }
        let links: Vec<TreeLink> = robot
            .links
            .into_iter()
            .zip(link_nodes)
            .map(|(urdf, node)| TreeLink {
                urdf,
                node,
                has_inertial: xml::child(node, "inertial").is_some(),
            })
            .collect();
        let joints: Vec<TreeJoint> = robot
            .joints
            .into_iter()
            .zip(joint_nodes)
            .map(|(urdf, node)| TreeJoint {
                urdf,
                node,
                has_limit: xml::child(node, "limit").is_some(),
            })
            .collect();
        let ground = validate_tree(file, &links, &joints)?;
        Ok(RobotTree {
            name: robot.name,
            ground,
            links,
            joints,
        })
    }

    /// The link called `name`.
    pub fn link(&self, name: &str) -> Option<&TreeLink<'a, 'i>> {
        self.links.iter().find(|l| l.urdf.name == name)
    }
}

/// Structure of a `<joint>` element before urdf-rs reads it, so the messages
/// can name the joint and line: name, a supported type, parent and child.
fn check_joint_element(file: &Path, node: Node) -> Result<()> {
    let at = xml::Attributes::new(file, node);
    let name = at.string("name")?;
    let kind = at.string("type")?;
    match kind {
        "revolute" | "continuous" | "prismatic" | "fixed" | "spherical" | "floating"
        | "planar" => {}
        other => {
            return Err(at.error(format!(
                "joint '{name}': unknown type '{other}' (expected revolute, continuous, prismatic, fixed, spherical, floating or planar)"
            )))
        }
    }
    for side in ["parent", "child"] {
        let element = xml::child(node, side)
            .ok_or_else(|| at.error(format!("joint '{name}' has no <{side}> element")))?;
        xml::Attributes::new(file, element).string("link")?;
    }
    Ok(())
}

/// The `<origin>` and `<axis>` of joints, inertials, visuals and
/// collisions, checked as written: urdf-rs reads `1e400` as infinity and
/// `nan` as NaN, which would then be reported (or pass) as other numbers.
fn check_poses_as_written(file: &Path, root: Node) -> Result<()> {
    const OWNERS: [&str; 4] = ["joint", "inertial", "visual", "collision"];
    for node in root.descendants().filter(|n| n.is_element()) {
        let name = node.tag_name().name();
        let owned = node
            .parent()
            .is_some_and(|p| OWNERS.contains(&p.tag_name().name()));
        if !owned || !(name == "origin" || name == "axis") {
            continue;
        }
        let at = xml::Attributes::new(file, node);
        at.vector3("xyz", nalgebra::Vector3::zeros())?;
        if name == "origin" {
            at.vector3("rpy", nalgebra::Vector3::zeros())?;
        }
    }
    Ok(())
}

/// Check the tree structure; returns the ground link's name.
fn validate_tree(file: &Path, links: &[TreeLink], joints: &[TreeJoint]) -> Result<String> {
    let mut link_at: HashMap<&str, &TreeLink> = HashMap::new();
    for link in links {
        if let Some(first) = link_at.insert(&link.urdf.name, link) {
            return Err(Error::input(
                file,
                describe(link.node),
                format!(
                    "duplicate link name '{}' (first defined on line {})",
                    link.urdf.name,
                    xml::line(first.node)
                ),
            ));
        }
    }
    let mut joint_at: HashMap<&str, &TreeJoint> = HashMap::new();
    for joint in joints {
        if let Some(first) = joint_at.insert(&joint.urdf.name, joint) {
            return Err(Error::input(
                file,
                describe(joint.node),
                format!(
                    "duplicate joint name '{}' (first defined on line {})",
                    joint.urdf.name,
                    xml::line(first.node)
                ),
            ));
        }
    }
    // parent_joint[child link] = the joint whose child it is.
    let mut parent_joint: HashMap<&str, &TreeJoint> = HashMap::new();
    for joint in joints {
        let j = &joint.urdf;
        for (side, link) in [("parent", &j.parent.link), ("child", &j.child.link)] {
            if !link_at.contains_key(link.as_str()) {
                return Err(Error::input(
                    file,
                    describe(joint.node),
                    format!("joint '{}': {side} link '{link}' does not exist", j.name),
                ));
            }
        }
        if j.parent.link == j.child.link {
            return Err(Error::input(
                file,
                describe(joint.node),
                format!(
                    "joint '{}' connects link '{}' to itself (a cycle in the tree)",
                    j.name, j.parent.link
                ),
            ));
        }
        if let Some(first) = parent_joint.insert(&j.child.link, joint) {
            return Err(Error::input(
                file,
                describe(joint.node),
                format!(
                    "link '{}' has two parents: joints '{}' and '{}' (close loops with <loop_joint>)",
                    j.child.link, first.urdf.name, j.name
                ),
            ));
        }
    }
    for joint in joints {
        let mut chain = vec![joint.urdf.name.as_str()];
        let mut link = joint.urdf.parent.link.as_str();
        while let Some(up) = parent_joint.get(link) {
            if up.urdf.name == joint.urdf.name {
                return Err(Error::input(
                    file,
                    describe(joint.node),
                    format!("joints {} form a cycle in the tree", chain.join(" → ")),
                ));
            }
            if chain.len() > joints.len() {
                break; // a cycle further up, reported from one of its own joints
            }
            chain.push(&up.urdf.name);
            link = &up.urdf.parent.link;
        }
    }
    let roots: Vec<&TreeLink> = links
        .iter()
        .filter(|l| !parent_joint.contains_key(l.urdf.name.as_str()))
        .collect();
    let ground = if let Some(world) = link_at.get("world") {
        if let Some(j) = parent_joint.get("world") {
            return Err(Error::input(
                file,
                describe(j.node),
                format!(
                    "joint '{}' makes link 'world' a child; 'world' is the fixed root",
                    j.urdf.name
                ),
            ));
        }
        world.urdf.name.clone()
    } else {
        match roots.first() {
            Some(root) => root.urdf.name.clone(),
            None => return Err(Error::input(file, "", "the URDF has no links")),
        }
    };
    if let Some(extra) = roots.iter().find(|l| l.urdf.name != ground) {
        return Err(Error::input(
            file,
            describe(extra.node),
            format!(
                "link '{}' is not connected to the root link '{ground}' (a URDF is one tree)",
                extra.urdf.name
            ),
        ));
    }
    Ok(ground)
}
