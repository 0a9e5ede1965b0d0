# Simeon's flexible slider-crank (tests/data/slider_crank_flexible.urdf),
# started at dead centre with the crank turning at 150 rad/s. Without
# `drives` the crank is free (only its initial rate given); the tests add
# `drives.crank_joint` for the test set's prescribed crank.
robot: slider_crank_flexible.urdf
duration: 0.1
gravity: [0.0, 0.0, 0.0]
effects: [elasticity, deformation_inertia]
initial:
  velocities: {crank_joint: 150.0}
solver:
  integrator: rk4
  step: 1.0e-6
  stabilization: projection
record:
  mcap: null
