"""The flexible two-link arm under ros2_control, with flexdyn as the
hardware (docs/ros.md "ros2_control").

    ros2 launch flexdyn flexdyn_ros2_control.launch.py [realtime_factor:=0.25] [scene:=...]

Starts:
- flexdyn on config/scenes/two_link_arm_servo.yaml (position servos on
  shoulder and elbow; it publishes joint_states, /tf, /clock and takes
  joint_commands);
- ros2_control_node (controller_manager) with the robot description =
  config/robots/two_link_arm.urdf without its <flexible> elements plus the
  <ros2_control> element of config/ros2_control/two_link_arm.ros2_control.xacro
  (topic_based_ros2_control/TopicBasedSystem: commands on joint_commands,
  states from joint_states), and config/ros2_control/controllers.yaml;
- spawners for joint_state_broadcaster and arm_controller
  (joint_trajectory_controller).

The broadcaster's output is remapped to controller_joint_states, so that
flexdyn stays the only publisher of joint_states (the hardware's input).
No robot_state_publisher: flexdyn publishes /tf itself, from the deformed
links (rigid-link TF from joint angles cannot carry the deformation), and a
second publisher would give every link two parents.

The description goes to the controller manager as its `robot_description`
parameter (Humble, Iron). Distributions whose controller manager reads the
`~/robot_description` topic instead need it published there (transient
local); flexdyn's own robot_description topic carries no <ros2_control>.
"""

import re
import xml.etree.ElementTree as ET
from pathlib import Path

from launch import LaunchDescription
from launch.actions import DeclareLaunchArgument, OpaqueFunction
from launch.substitutions import LaunchConfiguration
from launch_ros.actions import Node

# <repo>/launch_scripts beside <repo>/config; installed:
# <prefix>/share/flexdyn/launch beside <prefix>/share/flexdyn/config.
CONFIG = Path(__file__).resolve().parent.parent / "config"
URDF = CONFIG / "robots" / "two_link_arm.urdf"
ROS2_CONTROL = CONFIG / "ros2_control" / "two_link_arm.ros2_control.xacro"
CONTROLLERS = CONFIG / "ros2_control" / "controllers.yaml"
SCENE = CONFIG / "scenes" / "two_link_arm_servo.yaml"
XACRO = "http://www.ros.org/wiki/xacro"

ARGUMENTS = {
    "scene": (str(SCENE), "flexdyn scene with position servos on shoulder and elbow"),
    "realtime_factor": ("", "flexdyn's real-time factor (empty: the scene's)"),
}
# The broadcaster's topic, apart from flexdyn's joint_states.
BROADCAST = "controller_joint_states"


def ros2_control_element(path: Path = ROS2_CONTROL) -> ET.Element:
    """The <ros2_control> element of the xacro macro in `path`, its
    ${param} placeholders replaced by the macro's defaults (the one macro
    is simple enough not to need xacro itself)."""
    root = ET.parse(path).getroot()
    macro = root.find(f"{{{XACRO}}}macro")
    defaults = dict(re.findall(r"(\w+):=(\S+)", macro.get("params")))
    text = ET.tostring(macro.find("ros2_control"), encoding="unicode")
    return ET.fromstring(re.sub(r"\$\{(\w+)\}", lambda m: defaults[m.group(1)], text))


def robot_description(urdf: Path = URDF) -> str:
    """The URDF without flexdyn's <flexible> extension, with <ros2_control>."""
    robot = ET.parse(urdf).getroot()
    for flexible in robot.findall("flexible"):
        robot.remove(flexible)
    robot.append(ros2_control_element())
    return ET.tostring(robot, encoding="unicode")


def nodes(given: dict) -> list:
    """The launch_ros Nodes for the launch arguments `given` (non-empty ones)."""
    flexdyn_args = ["run", given.get("scene", str(SCENE))]
    flexdyn_params = []
    if "realtime_factor" in given:
        flexdyn_params.append({"realtime_factor": float(given["realtime_factor"])})
    return [
        Node(package="flexdyn", executable="flexdyn", arguments=flexdyn_args,
             parameters=flexdyn_params, output="screen"),
        Node(package="controller_manager", executable="ros2_control_node",
             parameters=[{"robot_description": robot_description(), "use_sim_time": True},
                         str(CONTROLLERS)],
             # Only the broadcaster's joint_states (node-prefixed rule), not
             # the hardware's subscription to flexdyn's.
             ros_arguments=["-r", f"joint_state_broadcaster:joint_states:={BROADCAST}"],
             output="screen"),
        Node(package="controller_manager", executable="spawner",
             arguments=["joint_state_broadcaster", "--controller-manager", "/controller_manager"],
             output="screen"),
        Node(package="controller_manager", executable="spawner",
             arguments=["arm_controller", "--controller-manager", "/controller_manager"],
             output="screen"),
    ]


def _nodes(context):
    given = {}
    for name in ARGUMENTS:
        text = LaunchConfiguration(name).perform(context)
        if text != "":
            given[name] = text
    return nodes(given)


def generate_launch_description():
    return LaunchDescription(
        [DeclareLaunchArgument(name, default_value=default, description=text)
         for name, (default, text) in ARGUMENTS.items()]
        + [OpaqueFunction(function=_nodes)]
    )
