# The flexible two-link arm with position servos on both joints, driven over
# joint_commands: by ros2_control through topic_based_ros2_control
# (config/ros2_control/, launch_scripts/flexdyn_ros2_control.launch.py) or
# any publisher of sensor_msgs/JointState positions. Runs until stopped.
#
# Gains: critically damped for the rigid inertia each joint moves with the
# other one locked (from two_link_arm.urdf): shoulder I = 0.293 kg m^2
# (upper arm 0.0225 + forearm 0.2707), elbow I = 0.0435 kg m^2; servo
# natural frequency omega_n = 50 rad/s (8 Hz, below the arm's first bending
# mode near 20 Hz: a compliant servo, so that a 100 Hz controller's
# staircase setpoints stay within the URDF's 20 N m): kp = I omega_n^2,
# kd = 2 I omega_n.
robot: ../robots/two_link_arm.urdf
duration: 0.0
gravity: [0.0, 0.0, -9.81]
drives:
  shoulder: {command: {mode: position, kp: 732.5, kd: 29.3}}
  elbow: {command: {mode: position, kp: 108.75, kd: 4.35}}
solver:
  integrator: rk4
  # 1e-5 s: each servo damper kd acts on the inertia its joint sees with the
  # links' modes free, far below the rigid one (kd / I_eff ~ 2.5e5 1/s for
  # the elbow), so rk4 needs h < 1.1e-5 s (`flexdyn check` prints it; at
  # 1e-4 s the loop chatters against the effort limit instead of settling).
  step: 1.0e-5
  stabilization: projection
ros:
  publish_rate: 100.0
  realtime_factor: 0.25
record:
  mcap: null
