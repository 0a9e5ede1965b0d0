"""issue 14.2 without ROS: config/ros2_control/ and
launch_scripts/flexdyn_ros2_control.launch.py agree with the robot, the
servo scene and flexdyn's topics (docs/ros.md "ros2_control").

- the <ros2_control> element: topic_based_ros2_control's TopicBasedSystem
  on flexdyn's joint_commands / joint_states; its joints are the URDF's
  movable joints, each with the one command interface its scene drive's
  mode takes (config/scenes/two_link_arm_servo.yaml);
- controllers.yaml parses and its controllers name those joints and
  interfaces;
- the launch file imports under the stub launch modules of
  test_launch_file.py and starts flexdyn, ros2_control_node with a robot
  description that carries <ros2_control> and not <flexible>, and one
  spawner per controller; no robot_state_publisher.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

from ruamel.yaml import YAML

from test_launch_file import launch_all

REPO = Path(__file__).resolve().parents[2]
CONFIG = REPO / "config"
URDF = CONFIG / "robots" / "two_link_arm.urdf"
SNIPPET = CONFIG / "ros2_control" / "two_link_arm.ros2_control.xacro"
CONTROLLERS = CONFIG / "ros2_control" / "controllers.yaml"
SCENE = CONFIG / "scenes" / "two_link_arm_servo.yaml"
LAUNCH = REPO / "launch_scripts" / "flexdyn_ros2_control.launch.py"
XACRO = "{http://www.ros.org/wiki/xacro}"


def element() -> ET.Element:
    macro = ET.parse(SNIPPET).getroot().find(f"{XACRO}macro")
    assert macro is not None, "no xacro:macro"
    el = macro.find("ros2_control")
    assert el is not None and el.get("type") == "system"
    return el


def macro_defaults() -> dict:
    macro = ET.parse(SNIPPET).getroot().find(f"{XACRO}macro")
    return dict(p.split(":=") for p in macro.get("params").split())


def scene_modes() -> dict:
    drives = YAML(typ="safe").load(SCENE.read_text())["drives"]
    return {joint: d["command"]["mode"] for joint, d in drives.items()}


def urdf_movable_joints() -> list[str]:
    robot = ET.parse(URDF).getroot()
    return [j.get("name") for j in robot.findall("joint") if j.get("type") != "fixed"]


def test_the_hardware_is_topic_based_on_flexdyns_topics():
    hw = element().find("hardware")
    assert hw.findtext("plugin") == "topic_based_ros2_control/TopicBasedSystem"
    params = {p.get("name"): p.text for p in hw.findall("param")}
    defaults = macro_defaults()
    resolved = {k: defaults.get(v[2:-1], v) if v.startswith("${") else v for k, v in params.items()}
    # flexdyn's input and state topics (docs/interface.md §4).
    assert resolved["joint_commands_topic"] == "joint_commands"
    assert resolved["joint_states_topic"] == "joint_states"
    interface = (REPO / "docs" / "interface.md").read_text()
    assert "| `joint_commands` (input) |" in interface and "`joint_states`" in interface


def test_snippet_joints_are_the_urdfs_with_the_scenes_command_modes():
    joints = {j.get("name"): j for j in element().findall("joint")}
    assert sorted(joints) == sorted(urdf_movable_joints()) == ["elbow", "shoulder"]
    modes = scene_modes()
    assert set(modes) == set(joints)
    for name, joint in joints.items():
        commands = [c.get("name") for c in joint.findall("command_interface")]
        assert commands == [modes[name]], (name, commands, modes[name])
        states = [s.get("name") for s in joint.findall("state_interface")]
        # What flexdyn's joint_states carries (position, velocity, effort).
        assert states == ["position", "velocity", "effort"], (name, states)


def test_controllers_yaml_names_the_joints_and_interfaces():
    cfg = YAML(typ="safe").load(CONTROLLERS.read_text())
    cm = cfg["controller_manager"]["ros__parameters"]
    assert cm["joint_state_broadcaster"]["type"] == "joint_state_broadcaster/JointStateBroadcaster"
    assert cm["arm_controller"]["type"] == "joint_trajectory_controller/JointTrajectoryController"
    assert cm["update_rate"] == YAML(typ="safe").load(SCENE.read_text())["ros"]["publish_rate"]
    jtc = cfg["arm_controller"]["ros__parameters"]
    assert jtc["joints"] == ["shoulder", "elbow"]
    assert set(jtc["command_interfaces"]) == set(scene_modes().values()) == {"position"}
    assert set(jtc["state_interfaces"]) <= {"position", "velocity", "effort"}
    assert cfg["joint_state_broadcaster"]["ros__parameters"]["joints"] == ["shoulder", "elbow"]


def test_launch_file_starts_flexdyn_the_controller_manager_and_spawners():
    nodes = [n.kwargs for n in launch_all(LAUNCH)]
    by_exe = {}
    for n in nodes:
        by_exe.setdefault(n["executable"], []).append(n)
    assert sorted(by_exe) == ["flexdyn", "ros2_control_node", "spawner"]
    assert not any("robot_state_publisher" in n["package"] for n in nodes)
    flexdyn = by_exe["flexdyn"][0]
    assert flexdyn["arguments"] == ["run", str(SCENE)]
    cm = by_exe["ros2_control_node"][0]
    description = cm["parameters"][0]["robot_description"]
    robot = ET.fromstring(description)
    assert robot.find("flexible") is None
    control = robot.find("ros2_control")
    assert control is not None
    params = {p.get("name"): p.text for p in control.find("hardware").findall("param")}
    assert params["joint_commands_topic"] == "joint_commands"
    assert params["joint_states_topic"] == "joint_states"
    assert [j.get("name") for j in robot.findall("joint")] == urdf_movable_joints()
    assert cm["parameters"][1] == str(CONTROLLERS)
    # The broadcaster is moved off flexdyn's joint_states.
    assert "joint_state_broadcaster:joint_states:=controller_joint_states" in cm["ros_arguments"]
    spawned = sorted(n["arguments"][0] for n in by_exe["spawner"])
    cfg = YAML(typ="safe").load(CONTROLLERS.read_text())["controller_manager"]["ros__parameters"]
    assert spawned == sorted(k for k, v in cfg.items() if isinstance(v, dict) and "type" in v)


def test_launch_file_passes_the_realtime_factor():
    nodes = [n.kwargs for n in launch_all(LAUNCH, realtime_factor="0.25")]
    flexdyn = next(n for n in nodes if n["executable"] == "flexdyn")
    assert flexdyn["parameters"] == [{"realtime_factor": 0.25}]
