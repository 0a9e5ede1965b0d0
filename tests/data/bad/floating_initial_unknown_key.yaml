robot: ../free_beam_3d.urdf
initial:
  floating:
    free:
      position: [0.0, 0.0, 1.0]
      angular_rate: [0.0, 1.0, 0.0]
