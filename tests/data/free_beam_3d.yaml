robot: free_beam_3d.urdf
duration: 1.0
gravity: [0.0, 0.0, 0.0]
effects: [elasticity, deformation_inertia]
initial:
  floating:
    free:
      position: [0.0, 0.0, 0.0]
      linear_velocity: [0.1, 0.0, 0.0]
      angular_velocity: [0.05, 3.0, 0.0]
solver:
  integrator: rk4
  step: 1.0e-4
record:
  mcap: null
