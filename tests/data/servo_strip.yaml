# The steel strip of servo_strip.urdf on a position servo, commanded over
# joint_commands (tests/python/test_servo_flexible.py sets kp, kd and the
# recording). No gravity: the strip moves in the x-y plane unloaded.
robot: servo_strip.urdf
duration: 0.0
gravity: [0.0, 0.0, 0.0]
effects: [elasticity, modal_damping]
drives:
  hub: {command: {mode: position, kp: 486800.0, kd: 309.0}}
solver:
  integrator: rk4
  # rk4 at 1e-5 s: the servo's damper on the joint has a real root near
  # -kd / I_eff (I_eff = 2.9 % of I with the clamped mode taking the rest),
  # ~ -2e5 1/s for the test's gains (`flexdyn check` prints the limit).
  step: 1.0e-5
  stabilization: projection
ros:
  publish_rate: 100.0
  realtime_factor: 0.25
record:
  mcap: null
  rate: 1000.0
