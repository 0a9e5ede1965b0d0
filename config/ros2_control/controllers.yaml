# controller_manager for the flexible two-link arm simulated by flexdyn
# (hardware: config/ros2_control/two_link_arm.ros2_control.xacro, the
# topic_based_ros2_control TopicBasedSystem on flexdyn's joint_commands and
# joint_states). docs/ros.md "ros2_control".
controller_manager:
  ros__parameters:
    # 100 Hz: the rate of flexdyn's joint_states (ros.publish_rate), so
    # every read() sees a new state and every write() one command.
    update_rate: 100
    # flexdyn publishes /clock: controllers run in simulated time.
    use_sim_time: true

    joint_state_broadcaster:
      type: joint_state_broadcaster/JointStateBroadcaster

    arm_controller:
      type: joint_trajectory_controller/JointTrajectoryController

# The broadcaster publishes what the hardware read, on a topic of its own
# (flexdyn's joint_states is the hardware's input; the launch file remaps
# the broadcaster's output to controller_joint_states so the two never mix).
joint_state_broadcaster:
  ros__parameters:
    use_sim_time: true
    joints: [shoulder, elbow]
    interfaces: [position, velocity, effort]

arm_controller:
  ros__parameters:
    use_sim_time: true
    joints: [shoulder, elbow]
    # The scene's drives are position servos (two_link_arm_servo.yaml).
    command_interfaces: [position]
    state_interfaces: [position, velocity]
    # Hold the last point when a goal ends; no open-loop velocity terms.
    open_loop_control: false
    allow_nonzero_velocity_at_trajectory_end: false
    constraints:
      stopped_velocity_tolerance: 0.05
      goal_time: 0.5
      shoulder: {trajectory: 0.2, goal: 0.02}
      elbow: {trajectory: 0.2, goal: 0.02}
