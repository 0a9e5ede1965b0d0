<?xml version="1.0"?>
<!-- The <ros2_control> element for the flexible two-link arm
     (config/robots/two_link_arm.urdf) with flexdyn as the hardware, through
     PickNik's topic_based_ros2_control (github.com/PickNikRobotics/
     topic_based_ros2_control, doc/user.md): TopicBasedSystem::write
     publishes a sensor_msgs/JointState with every joint's name and one
     array per command interface on `joint_commands_topic`, read() takes
     position, velocity and effort from `joint_states_topic`.

     The topics are flexdyn's (docs/ros.md "ros2_control"): commands go to
     joint_commands, states come from joint_states, both relative, so they
     follow the node's namespace. Each joint has the one command interface
     its scene drive's mode takes: `position` for the position servos of
     config/scenes/two_link_arm_servo.yaml (a `velocity` or `effort` mode
     would need that interface instead). flexdyn reports the servo's effort
     in joint_states.effort, so the effort state interface is the applied
     torque.

     Use it inside the robot description given to ros2_control_node:
       <xacro:include filename="two_link_arm.ros2_control.xacro"/>
       <xacro:two_link_arm_ros2_control/>
     (launch_scripts/flexdyn_ros2_control.launch.py does this for you). -->
<robot xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="two_link_arm_ros2_control"
               params="name:=flexdyn_two_link_arm commands:=joint_commands states:=joint_states">
    <ros2_control name="${name}" type="system">
      <hardware>
        <plugin>topic_based_ros2_control/TopicBasedSystem</plugin>
        <param name="joint_commands_topic">${commands}</param>
        <param name="joint_states_topic">${states}</param>
        <!-- Publish every period, also at rest: flexdyn holds the last
             setpoint anyway, and a steady stream keeps a `timeout` of the
             scene's command drive from firing. -->
        <param name="trigger_joint_command_threshold">-1</param>
      </hardware>
      <joint name="shoulder">
        <command_interface name="position"/>
        <state_interface name="position">
          <param name="initial_value">0.0</param>
        </state_interface>
        <state_interface name="velocity"/>
        <state_interface name="effort"/>
      </joint>
      <joint name="elbow">
        <command_interface name="position"/>
        <state_interface name="position">
          <param name="initial_value">0.0</param>
        </state_interface>
        <state_interface name="velocity"/>
        <state_interface name="effort"/>
      </joint>
    </ros2_control>
  </xacro:macro>
</robot>
